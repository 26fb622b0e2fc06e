// Joints: ball (swing cone + twist range), hinge (range) and weld, each a point
// constraint plus angular rows, with an optional drive of finite torque.
//
// Rows are soft constraints in Box2D v3's form: impulse = -massScale * m * (Cdot + bias)
// - impulseScale * accumulated, but for the point rows, which are rigid (ww_SolvePoint).
// Limits are speculative while inside their range (bias = C / h lets the joint reach the
// limit within the substep, no further) and soft once past it. A drive is a soft spring toward its target whose accumulated impulse is
// clamped every substep to maxTorque * h: that clamp is the joint's strength.
#include "phys_core.h"

#define WW_PI 3.14159265358979323846

static double ww_WrapAngle(double a)
{
	while (a > WW_PI)
		a -= 2.0 * WW_PI;
	while (a < -WW_PI)
		a += 2.0 * WW_PI;
	return a;
}

// Twist of a relative rotation about its x axis (swing-twist decomposition), in [-pi, pi].
static double ww_TwistAngle(wwQuat q)
{
	if (q.w < 0.0)
		q = (wwQuat){ -q.x, -q.y, -q.z, -q.w };
	return ww_WrapAngle(2.0 * wwAtan2(q.x, q.w));
}

int32_t wwPhysWorld_CreateJoint(wwPhysWorld* w, const wwJointDef* def)
{
	if (!w || !def || w->jointCount >= w->def.jointCapacity || def->bodyA < 0 || def->bodyA >= w->bodyCount || def->bodyB < 0 ||
		def->bodyB >= w->bodyCount || def->bodyA == def->bodyB)
		return -1;
	if (def->type != WW_JOINT_BALL && def->type != WW_JOINT_HINGE && def->type != WW_JOINT_WELD)
		return -1;
	double numbers[] = { def->anchor.x, def->anchor.y, def->anchor.z, def->frameA.x, def->frameA.y, def->frameA.z, def->frameA.w,
		def->frameB.x, def->frameB.y, def->frameB.z, def->frameB.w, def->coneAngle, def->twistLower, def->twistUpper,
		def->driveHertz, def->driveDampingRatio, def->maxTorque, def->maxForce, def->driveInertia };
	for (size_t i = 0; i < sizeof(numbers) / sizeof(numbers[0]); ++i)
		if (!isfinite(numbers[i]))
			return -1;
	if (def->coneAngle < 0.0 || def->coneAngle > WW_PI || def->twistLower > def->twistUpper || def->twistLower < -WW_PI ||
		def->twistUpper > WW_PI || def->maxTorque < 0.0 || def->maxForce < 0.0 || def->driveInertia < 0.0 ||
		def->driveHertz < 0.0 || def->driveDampingRatio < 0.0)
		return -1;
	int32_t ia = w->bodies[def->bodyA].parent >= 0 ? w->bodies[def->bodyA].parent : def->bodyA;
	int32_t ib = w->bodies[def->bodyB].parent >= 0 ? w->bodies[def->bodyB].parent : def->bodyB;
	if (ia == ib)
		return -1;
	const wwPhysBody* a = w->bodies + ia;
	const wwPhysBody* b = w->bodies + ib;
	wwPhysJoint* j = w->joints + w->jointCount;
	memset(j, 0, sizeof(*j));
	j->type = def->type;
	j->a = ia;
	j->b = ib;
	j->localA = wwQuatRotate(wwQuatConj(a->q), ww_Sub3(def->anchor, a->p));
	j->localB = wwQuatRotate(wwQuatConj(b->q), ww_Sub3(def->anchor, b->p));
	j->frameA = wwQuatNormalize(wwQuatMul(wwQuatConj(a->q), wwQuatNormalize(def->frameA)));
	j->frameB = wwQuatNormalize(wwQuatMul(wwQuatConj(b->q), wwQuatNormalize(def->frameB)));
	j->enableLimits = def->enableLimits;
	j->coneAngle = def->coneAngle;
	j->twistLower = def->twistLower;
	j->twistUpper = def->twistUpper;
	j->enableDrive = def->enableDrive;
	j->driveHertz = def->driveHertz;
	j->driveDampingRatio = def->driveDampingRatio;
	j->maxTorque = def->maxTorque;
	j->maxForce = def->maxForce;
	j->driveInertia = def->driveInertia;
	j->target = ww_JointRelative(w, j);
	ww_SetJointCoefficients(w, j);
	w->jointOrder[w->jointCount] = w->jointCount;
	return w->jointCount++;
}

static bool ww_ShareBody(const wwPhysJoint* x, const wwPhysJoint* y)
{
	return x->a == y->a || x->a == y->b || x->b == y->a || x->b == y->b;
}

// The order the passes that move bodies (warm start, solve, projection) visit the joints
// joint0 .. joint1 - 1 in: each next joint the earliest, in creation order, whose earlier
// joints on the same bodies are placed, and where one is, one that shares no body with the
// joint placed just before it. A pass is Gauss-Seidel: each joint reads and writes only its
// two bodies, so an order that keeps the order of the joints on each body gives the same
// numbers, bit for bit, as creation order; and two joints in a row on different bodies are
// two chains of arithmetic the processor overlaps, where a skeleton's chain of joints in
// creation order (pelvis-spine, spine-chest, chest-head, ...) waits on each one's result.
void ww_ScheduleJoints(wwPhysWorld* w, int32_t joint0, int32_t joint1)
{
	enum
	{
		WW_SCHEDULE_MOST = 64
	};
	int32_t n = joint1 - joint0;
	if (n < 2 || n > WW_SCHEDULE_MOST)
		return;
	const wwPhysJoint* j = w->joints + joint0;
	bool placed[WW_SCHEDULE_MOST] = { false };
	int32_t last = -1;
	for (int32_t step = 0; step < n; ++step)
	{
		int32_t pick = -1, first = -1;
		for (int32_t i = 0; i < n && pick < 0; ++i)
		{
			bool ready = !placed[i];
			for (int32_t m = 0; ready && m < i; ++m)
				ready = placed[m] || !ww_ShareBody(j + m, j + i);
			if (!ready)
				continue;
			if (first < 0)
				first = i;
			if (last < 0 || !ww_ShareBody(j + i, j + last))
				pick = i;
		}
		pick = pick >= 0 ? pick : first;
		placed[pick] = true;
		w->jointOrder[joint0 + step] = joint0 + pick;
		last = pick;
	}
}

wwQuat ww_JointRelative(const wwPhysWorld* w, const wwPhysJoint* j)
{
	wwQuat fa = wwQuatMul(w->bodies[j->a].q, j->frameA);
	wwQuat fb = wwQuatMul(w->bodies[j->b].q, j->frameB);
	return wwQuatNormalize(wwQuatMul(wwQuatConj(fa), fb));
}

void wwPhysWorld_SetJointTarget(wwPhysWorld* w, int32_t joint, wwQuat target)
{
	if (w && joint >= 0 && joint < w->jointCount && isfinite(target.x) && isfinite(target.y) && isfinite(target.z) &&
		isfinite(target.w))
		w->joints[joint].target = wwQuatNormalize(target);
}

void wwPhysWorld_SetJointMaxTorque(wwPhysWorld* w, int32_t joint, double maxTorque)
{
	if (w && joint >= 0 && joint < w->jointCount && maxTorque >= 0.0 && isfinite(maxTorque))
		w->joints[joint].maxTorque = maxTorque;
}

// K = (mA + mB) I - [rA]x IA^-1 [rA]x - [rB]x IB^-1 [rB]x, the point constraint's mass,
// written out for the symmetric inverse inertias: [r]x I [r]x^T entry by entry.
static void ww_AddArmTerm(double* k, const double* I, wwVec3 r)
{
	// M = S I S^T with S = [r]x; S rows: (0, -z, y), (z, 0, -x), (-y, x, 0).
	double x = r.x, y = r.y, z = r.z;
	// T = S I (rows of S times I).
	double t00 = -z * I[3] + y * I[6], t01 = -z * I[4] + y * I[7], t02 = -z * I[5] + y * I[8];
	double t10 = z * I[0] - x * I[6], t11 = z * I[1] - x * I[7], t12 = z * I[2] - x * I[8];
	double t20 = -y * I[0] + x * I[3], t21 = -y * I[1] + x * I[4];
	// M = T S^T: M_ij = T_i . S_j.
	double m00 = -z * t01 + y * t02, m01 = z * t00 - x * t02, m02 = -y * t00 + x * t01;
	double m11 = z * t10 - x * t12, m12 = -y * t10 + x * t11, m22 = -y * t20 + x * t21;
	k[0] += m00;
	k[1] += m01;
	k[2] += m02;
	k[3] += m01;
	k[4] += m11;
	k[5] += m12;
	k[6] += m02;
	k[7] += m12;
	k[8] += m22;
}

static wwMat3 ww_PointMassMatrix(const wwPhysBody* a, const wwPhysBody* b, wwVec3 rA, wwVec3 rB)
{
	wwMat3 k;
	double m = a->invMass + b->invMass;
	for (int i = 0; i < 9; ++i)
		k.m[i] = (i % 4 == 0) ? m : 0.0;
	ww_AddArmTerm(k.m, a->invIw.m, rA);
	ww_AddArmTerm(k.m, b->invIw.m, rB);
	return ww_Mat3InverseSym(&k);
}

static double ww_AxisMass(const wwMat3* sum, wwVec3 n)
{
	double k = ww_Dot3(n, ww_Mat3MulV(sum, n));
	return k > 0.0 ? 1.0 / k : 0.0;
}

// The drive's spring: with driveInertia I the stiffness k = I w^2 and damping
// c = 2 zeta I w are absolute, and the row is the soft constraint of Catto's "Soft
// Constraints" (GDC 2011): impulse = -(K + gamma)^-1 (Cdot + beta C + gamma accumulated)
// with gamma = 1 / (h (c + h k)), beta = k / (c + h k), K the two bodies' inverse
// inertia. It stays stable however heavy the chain the drive carries is, which the
// local-mass form (Box2D's b2Softness, used when driveInertia is 0) is not when the
// mass it is given exceeds the bodies' own. Both depend only on the joint's definition
// and the substep, so they are computed once.
void ww_SetJointCoefficients(const wwPhysWorld* w, wwPhysJoint* j)
{
	double omega = 2.0 * WW_PI * j->driveHertz;
	double k = j->driveInertia * omega * omega, c = 2.0 * j->driveDampingRatio * j->driveInertia * omega;
	double denom = c + w->h * k;
	j->driveGamma = denom > 0.0 ? 1.0 / (w->h * denom) : 1e300;
	j->driveBeta = denom > 0.0 ? k / denom : 0.0;
	j->driveSoft = ww_MakeSoft(j->driveHertz, j->driveDampingRatio, w->h);
	j->lowerCos = wwCos(0.5 * j->twistLower);
	j->lowerSin = wwSin(0.5 * j->twistLower);
	j->upperCos = wwCos(0.5 * j->twistUpper);
	j->upperSin = wwSin(0.5 * j->twistUpper);
	j->coneCos = wwCos(j->coneAngle);
	j->coneSin = wwSin(j->coneAngle);
	double nearUpper = j->twistUpper - WW_LIMIT_MARGIN, nearLower = j->twistLower + WW_LIMIT_MARGIN;
	j->nearTwistAlways = nearLower >= nearUpper;
	j->nearUpperCos = wwCos(0.5 * nearUpper);
	j->nearUpperSin = wwSin(0.5 * nearUpper);
	j->nearLowerCos = wwCos(0.5 * nearLower);
	j->nearLowerSin = wwSin(0.5 * nearLower);
	j->nearConeCos = j->coneAngle > WW_LIMIT_MARGIN ? wwCos(j->coneAngle - WW_LIMIT_MARGIN) : 2.0;
}

// Whether a joint's limits need their rows this substep: within WW_LIMIT_MARGIN of a
// limit (half-angle and cosine tests, no arctangent), turning fast enough to cover a
// good part of it within the substep, or holding an impulse from the last one. A row
// farther out is speculative with nothing to do, so it is neither measured nor solved.
static void ww_NearLimits(const wwPhysWorld* w, const wwPhysJoint* j, wwJointSolve* s, wwQuat rel, double swingCos)
{
	s->twistNear = s->coneNear = false;
	if (!j->enableLimits)
		return;
	const wwPhysBody* a = w->bodies + j->a;
	const wwPhysBody* b = w->bodies + j->b;
	wwVec3 dw = ww_Sub3(b->w, a->w);
	bool fast = ww_Dot3(dw, dw) * w->h * w->h > WW_LIMIT_FAST * WW_LIMIT_FAST;
	if (rel.w < 0.0)
		rel = (wwQuat){ -rel.x, -rel.y, -rel.z, -rel.w };
	s->twistNear = fast || j->nearTwistAlways || j->lowerImpulse != 0.0 || j->upperImpulse != 0.0 ||
		rel.x * j->nearUpperCos - rel.w * j->nearUpperSin > 0.0 || rel.x * j->nearLowerCos - rel.w * j->nearLowerSin < 0.0;
	s->coneNear = j->type == WW_JOINT_BALL && (fast || j->coneImpulse != 0.0 || swingCos < j->nearConeCos);
}

// The joint's world frames, angles and drive error where the bodies are now; a limit's
// angle and axis only when it is near (ww_NearLimits), else its rows are off.
static void ww_JointAngles(const wwPhysWorld* w, const wwPhysJoint* j, wwJointSolve* s, wwQuat qa, wwQuat qb)
{
	wwQuat fa = wwQuatMul(qa, j->frameA), fb = wwQuatMul(qb, j->frameB);
	// Not normalised: the twist (an arctangent of two of its parts) and the drive error
	// (the arctangent of its vector part's length over w, along its direction) do not
	// depend on its scale, which is one to rounding anyway.
	wwQuat rel = wwQuatMul(wwQuatConj(fa), fb);
	s->axisA = ww_QAxisX(fa);
	s->axisB = ww_QAxisX(fb);
	if (j->type == WW_JOINT_WELD)
	{
		s->twistNear = s->coneNear = false;
		s->driveError = wwQuatToRotationVector(wwQuatMul(fb, wwQuatConj(fa))); // weld error, world
		return;
	}
	double swingCos = ww_Dot3(s->axisA, s->axisB);
	ww_NearLimits(w, j, s, rel, swingCos);
	if (s->twistNear || (j->enableDrive && j->type == WW_JOINT_HINGE))
		s->twist = ww_TwistAngle(rel);
	if (j->type == WW_JOINT_BALL)
	{
		s->twistAxis = ww_V3(0, 0, 0);
		if (s->twistNear)
		{
			wwVec3 mid = ww_Add3(s->axisA, s->axisB);
			s->twistAxis = ww_Length3(mid) > 1e-6 ? ww_Normalize3(mid) : s->axisB;
		}
		s->swing = 0.0;
		s->coneAxis = ww_V3(0, 0, 0);
		if (s->coneNear)
		{
			wwVec3 c = ww_Cross3(s->axisA, s->axisB);
			double sc = ww_Length3(c);
			if (sc > 0.0)
			{
				s->swing = wwAtan2(sc, swingCos);
				s->coneAxis = ww_Scale3(1.0 / sc, c);
			}
		}
		if (j->enableDrive)
			s->driveError = wwQuatRotate(fa, wwQuatToRotationVector(wwQuatMul(rel, wwQuatConj(j->target))));
	}
	else
	{
		s->lockY = ww_QAxisY(fa);
		s->lockZ = ww_QAxisZ(fa);
		s->twistAxis = s->axisA;
		if (j->enableDrive)
			s->driveError = ww_V3(ww_WrapAngle(s->twist - j->targetTwist), 0.0, 0.0);
	}
}

// rad: a joint whose two bodies each turn less than this in a substep keeps its point
// block's mass through the move (it was taken at the tick's first substep or at a later
// move), and its angles through a substep start that follows no projection. The mass
// only scales an impulse the next pass corrects, and turned by at most four times this
// in a tick it is under a tenth off; a faster body's is taken again after every move
// (kept for the whole tick, the whipped 10:1 chain blew up). At 0.01 rad the bench move's
// gap, overshoot and every test measured the same for 2% more instructions; at 0.03
// another 0.5% fewer.
#define WW_MASS_TURN 0.02

// Whether either body of the joint turns by more than WW_MASS_TURN in a substep.
static bool ww_TurnsFast(const wwPhysWorld* w, const wwPhysBody* a, const wwPhysBody* b)
{
	double most = (WW_MASS_TURN / w->h) * (WW_MASS_TURN / w->h); // |w|^2
	return ww_Dot3(a->w, a->w) > most || ww_Dot3(b->w, b->w) > most;
}

// Once per tick, after the targets are set: what depends on the target alone.
void ww_PrepareJointsTick(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		if (j->type == WW_JOINT_HINGE && j->enableDrive)
			j->targetTwist = ww_TwistAngle(j->target);
	}
}

// At the substep's start: arms, angles, and every row's effective mass (kept for the
// substep's passes; the point rows' mass is refreshed with the arms after the move).
// After the first substep the point rows keep the mass of the last refresh: the pose
// it was computed at differs from this one only by the projection's small corrections.
// `armsKept`: no body has turned since ww_RefreshJoints took the arms (the substep before
// was not projected), so they are still exact; and a slowly turning joint's angles, which
// it moved on by the substep's turn to first order (under WW_MASS_TURN: off by under
// 4e-4 rad, the square of the turn), are kept too. They are measured
// again at every substep that follows a projection, whose turns they have not seen, and
// at the tick's first.
void ww_PrepareJoints(wwPhysWorld* w, const wwIsland* island, bool firstSubstep, bool armsKept)
{
	for (int32_t i = island->joint0; i < island->joint1; ++i)
	{
		const wwPhysJoint* j = w->joints + i;
		wwJointSolve* s = w->solve + i;
		const wwPhysBody* a = w->bodies + j->a;
		const wwPhysBody* b = w->bodies + j->b;
		// Or the projection before this substep moved neither body (every joint of both was
		// within WW_PROJECT_SLOP): the arms and angles of the move are still theirs.
		bool kept = armsKept || (!firstSubstep && a->movedAt <= 1 && b->movedAt <= 1);
		if (!kept)
		{
			s->rA = wwQuatRotate(a->q, j->localA);
			s->rB = wwQuatRotate(b->q, j->localB);
		}
		if (firstSubstep)
			s->pointMass = ww_PointMassMatrix(a, b, s->rA, s->rB);
		if (!kept || ww_TurnsFast(w, a, b))
			ww_JointAngles(w, j, s, a->q, b->q);
		// The angular masses below are taken at the tick's first substep and for a near
		// limit; most joints in most substeps need none.
		if (!firstSubstep && !s->twistNear && !s->coneNear)
			continue;
		wwMat3 sum;
		for (int k = 0; k < 9; ++k)
			sum.m[k] = a->invIw.m[k] + b->invIw.m[k];
		bool drive = j->enableDrive && j->maxTorque > 0.0;
		// The locks' and drives' masses are kept for the tick, as Box2D v3 keeps its joint
		// masses for the step: they scale an impulse that the next pass corrects, while a
		// near limit's, whose axis can swing far within the tick, is taken every substep.
		if (firstSubstep && (j->type == WW_JOINT_WELD || (drive && j->driveInertia == 0.0 && j->type == WW_JOINT_BALL)))
			s->angularMass = ww_Mat3InverseSym(&sum);
		if (j->type == WW_JOINT_BALL)
		{
			if (s->twistNear)
				s->twistMass = ww_AxisMass(&sum, s->twistAxis);
			if (s->coneNear)
				s->coneMass = ww_AxisMass(&sum, s->coneAxis);
			if (firstSubstep && drive && j->driveInertia > 0.0)
			{
				wwMat3 k = sum;
				k.m[0] += j->driveGamma;
				k.m[4] += j->driveGamma;
				k.m[8] += j->driveGamma;
				s->driveMass = ww_Mat3InverseSym(&k);
			}
		}
		else if (j->type == WW_JOINT_HINGE)
		{
			if (firstSubstep || s->twistNear)
				s->twistMass = ww_AxisMass(&sum, s->twistAxis);
			if (firstSubstep)
			{
				s->lockYMass = ww_AxisMass(&sum, s->lockY);
				s->lockZMass = ww_AxisMass(&sum, s->lockZ);
				double kinv = s->twistMass > 0.0 ? 1.0 / s->twistMass : 0.0;
				s->hingeDriveMass = 1.0 / (kinv + j->driveGamma);
			}
		}
	}
}

// After the positions moved, before the relax pass: the arms and the point rows' mass
// where the bodies now are (stale arms leave a gap that grows with the spin; the mass
// only where a body turned by more than WW_MASS_TURN), and the limits' angles and
// drives' errors moved on by the substep's relative rotation, to first order (a
// speculative limit measured before the move would let the joint close the old gap a
// second time). The angular rows' axes and masses stay the substep's; the projection
// that follows measures the limits exactly.
void ww_RefreshJoints(wwPhysWorld* w, const wwIsland* island)
{
	double h = w->h;
	for (int32_t i = island->joint0; i < island->joint1; ++i)
	{
		const wwPhysJoint* j = w->joints + i;
		wwJointSolve* s = w->solve + i;
		const wwPhysBody* a = w->bodies + j->a;
		const wwPhysBody* b = w->bodies + j->b;
		s->rA = wwQuatRotate(a->q, j->localA);
		s->rB = wwQuatRotate(b->q, j->localB);
		if (ww_TurnsFast(w, a, b))
			s->pointMass = ww_PointMassMatrix(a, b, s->rA, s->rB);
		if (j->type == WW_JOINT_WELD)
			continue;
		wwVec3 turn = ww_Scale3(h, ww_Sub3(b->w, a->w));
		double twist = ww_Dot3(turn, s->twistAxis); // 0 for a ball joint far from its twist limits
		s->twist += twist;
		if (j->type == WW_JOINT_BALL)
		{
			if (s->swing > 0.0)
				s->swing += ww_Dot3(turn, s->coneAxis);
			s->driveError = ww_Add3(s->driveError, turn);
		}
		else
			s->driveError.x += twist;
	}
}

void ww_WarmStartJoints(wwPhysWorld* w, const wwIsland* island)
{
	for (int32_t k = island->joint0; k < island->joint1; ++k)
	{
		int32_t i = w->jointOrder[k];
		const wwPhysJoint* j = w->joints + i;
		const wwJointSolve* s = w->solve + i;
		wwPhysBody* a = w->bodies + j->a;
		wwPhysBody* b = w->bodies + j->b;
		wwVec3 ang = j->driveImpulse; // world, on B
		if (j->type == WW_JOINT_HINGE)
			ang = ww_Add3(ww_Scale3(j->driveImpulse.x + j->lowerImpulse - j->upperImpulse, s->twistAxis),
				ww_Add3(ww_Scale3(j->lockImpulse.y, s->lockY), ww_Scale3(j->lockImpulse.z, s->lockZ)));
		else if (j->type == WW_JOINT_BALL)
			ang = ww_Add3(ang,
				ww_Add3(ww_Scale3(j->lowerImpulse - j->upperImpulse, s->twistAxis), ww_Scale3(-j->coneImpulse, s->coneAxis)));
		else
			ang = j->lockImpulse;
		wwVec3 p = j->pointImpulse;
		a->v = ww_MulAdd3(a->v, -a->invMass, p);
		a->w = ww_Sub3(a->w, ww_Mat3MulV(&a->invIw, ww_Add3(ww_Cross3(s->rA, p), ang)));
		b->v = ww_MulAdd3(b->v, b->invMass, p);
		b->w = ww_Add3(b->w, ww_Mat3MulV(&b->invIw, ww_Add3(ww_Cross3(s->rB, p), ang)));
	}
}

// A joint's two bodies while a pass solves its rows: their velocities in locals, written
// back once the joint is done. Through the bodies' own fields each row's update went
// out to memory and came back for the next row (the two pointers may alias, so the
// compiler keeps every store and reload): the same arithmetic, a longer wait.
typedef struct wwSolverBody
{
	wwVec3 v, w;
	const wwPhysBody* body;
} wwSolverBody;

// The row helpers a joint's solve calls are inlined into it, or the bodies' locals would
// have to live in memory again for the call.
#define WW_SOLVER_INLINE static inline __attribute__((always_inline))

// An angular impulse on B (and its negative on A).
WW_SOLVER_INLINE void ww_ApplyAngular(wwSolverBody* a, wwSolverBody* b, wwVec3 impulse)
{
	a->w = ww_Sub3(a->w, ww_Mat3MulV(&a->body->invIw, impulse));
	b->w = ww_Add3(b->w, ww_Mat3MulV(&b->body->invIw, impulse));
}

// A one-sided limit row: keeps C >= 0 where C grows with dot(wB - wA, axis). A row far
// from its limit (speculative, nothing accumulated, not closing the gap this substep)
// changes nothing and costs one dot product.
WW_SOLVER_INLINE void ww_SolveLimit(
	const wwPhysWorld* w, wwSolverBody* a, wwSolverBody* b, wwVec3 axis, double mass, double C, double* accumulated, bool useBias)
{
	double cdot = ww_Dot3(ww_Sub3(b->w, a->w), axis);
	if (*accumulated == 0.0 && C > 0.0 && cdot + C * w->invH >= 0.0)
		return;
	wwSoft row = ww_OneSidedRow(&w->jointSoft, C, w->invH, useBias, INFINITY);
	double impulse = -mass * row.massScale * (cdot + row.biasRate) - row.impulseScale * *accumulated;
	double next = *accumulated + impulse;
	if (next < 0.0)
		next = 0.0;
	impulse = next - *accumulated;
	*accumulated = next;
	if (impulse != 0.0)
		ww_ApplyAngular(a, b, ww_Scale3(impulse, axis));
}

// An equality row along axis: C = 0.
WW_SOLVER_INLINE void ww_SolveLock(
	const wwPhysWorld* w, wwSolverBody* a, wwSolverBody* b, wwVec3 axis, double mass, double C, double* accumulated, bool useBias)
{
	double bias = 0.0, massScale = 1.0, impulseScale = 0.0;
	if (useBias)
	{
		bias = w->jointSoft.biasRate * C;
		massScale = w->jointSoft.massScale;
		impulseScale = w->jointSoft.impulseScale;
	}
	double cdot = ww_Dot3(ww_Sub3(b->w, a->w), axis);
	double impulse = -mass * massScale * (cdot + bias) - impulseScale * *accumulated;
	*accumulated += impulse;
	ww_ApplyAngular(a, b, ww_Scale3(impulse, axis));
}

WW_SOLVER_INLINE void ww_SolveDrive(const wwPhysWorld* w, wwPhysJoint* j, const wwJointSolve* s, wwSolverBody* a, wwSolverBody* b)
{
	double budget = j->maxTorque * w->h;
	if (j->type == WW_JOINT_HINGE)
	{
		double cdot = ww_Dot3(ww_Sub3(b->w, a->w), s->twistAxis), impulse;
		if (j->driveInertia > 0.0)
			impulse = -(cdot + j->driveBeta * s->driveError.x + j->driveGamma * j->driveImpulse.x) * s->hingeDriveMass;
		else
		{
			const wwSoft* soft = &j->driveSoft;
			impulse = -soft->massScale * s->twistMass * (cdot + soft->biasRate * s->driveError.x) -
				soft->impulseScale * j->driveImpulse.x;
		}
		double next = ww_ClampD(j->driveImpulse.x + impulse, -budget, budget);
		impulse = next - j->driveImpulse.x;
		j->driveImpulse.x = next;
		ww_ApplyAngular(a, b, ww_Scale3(impulse, s->twistAxis));
		return;
	}
	wwVec3 cdot = ww_Sub3(b->w, a->w), impulse;
	if (j->driveInertia > 0.0)
	{
		wwVec3 rhs = ww_Add3(cdot, ww_Add3(ww_Scale3(j->driveBeta, s->driveError), ww_Scale3(j->driveGamma, j->driveImpulse)));
		impulse = ww_Scale3(-1.0, ww_Mat3MulV(&s->driveMass, rhs));
	}
	else
	{
		const wwSoft* soft = &j->driveSoft;
		wwVec3 v = ww_Add3(cdot, ww_Scale3(soft->biasRate, s->driveError));
		impulse =
			ww_Sub3(ww_Scale3(-soft->massScale, ww_Mat3MulV(&s->angularMass, v)), ww_Scale3(soft->impulseScale, j->driveImpulse));
	}
	wwVec3 next = ww_Add3(j->driveImpulse, impulse);
	double len2 = ww_Dot3(next, next);
	if (len2 > budget * budget)
		next = ww_Scale3(budget / sqrt(len2), next);
	impulse = ww_Sub3(next, j->driveImpulse);
	j->driveImpulse = next;
	ww_ApplyAngular(a, b, impulse);
}

// The three point rows as one block with the pass's arms and mass. They are rigid in
// every pass (the biased one steers toward the anchor at the soft bias rate, without the
// soft rows' leak of the accumulated impulse): the projection closes the anchor gap after
// each move, so a soft row never saw the gap that should have balanced its leak, and a
// standing figure's joints lost about a tenth of the weight they carry every substep for
// the relax passes to put back through the chain (with two passes 11 mm/s of velocity
// left in a figure that does not move, 2.8 mm/s with rigid rows).
WW_SOLVER_INLINE void ww_SolvePoint(
	const wwPhysWorld* w, wwPhysJoint* j, const wwJointSolve* s, wwSolverBody* a, wwSolverBody* b, bool useBias)
{
	wwVec3 dv = ww_Sub3(ww_Add3(b->v, ww_Cross3(b->w, s->rB)), ww_Add3(a->v, ww_Cross3(a->w, s->rA)));
	if (useBias)
	{
		wwVec3 c = ww_Sub3(ww_Add3(b->body->p, s->rB), ww_Add3(a->body->p, s->rA));
		dv = ww_MulAdd3(dv, w->jointSoft.biasRate, c);
	}
	wwVec3 impulse = ww_Scale3(-1.0, ww_Mat3MulV(&s->pointMass, dv));
	if (j->maxForce > 0.0)
	{
		wwVec3 next = ww_Add3(j->pointImpulse, impulse);
		double len = ww_Length3(next), most = j->maxForce * w->h;
		if (len > most)
			next = ww_Scale3(most / len, next);
		impulse = ww_Sub3(next, j->pointImpulse);
	}
	j->pointImpulse = ww_Add3(j->pointImpulse, impulse);
	a->v = ww_MulAdd3(a->v, -a->body->invMass, impulse);
	a->w = ww_Sub3(a->w, ww_Mat3MulV(&a->body->invIw, ww_Cross3(s->rA, impulse)));
	b->v = ww_MulAdd3(b->v, b->body->invMass, impulse);
	b->w = ww_Add3(b->w, ww_Mat3MulV(&b->body->invIw, ww_Cross3(s->rB, impulse)));
}

void ww_SolveJoints(wwPhysWorld* w, const wwIsland* island, bool useBias, bool drives)
{
	for (int32_t k = island->joint0; k < island->joint1; ++k)
	{
		int32_t i = w->jointOrder[k];
		wwPhysJoint* j = w->joints + i;
		const wwJointSolve* s = w->solve + i;
		wwPhysBody* bodyA = w->bodies + j->a;
		wwPhysBody* bodyB = w->bodies + j->b;
		wwSolverBody sa = { bodyA->v, bodyA->w, bodyA }, sb = { bodyB->v, bodyB->w, bodyB };
		wwSolverBody *a = &sa, *b = &sb;
		if (drives && j->enableDrive && j->type != WW_JOINT_WELD && j->maxTorque > 0.0)
			ww_SolveDrive(w, j, s, a, b);
		if (j->type == WW_JOINT_WELD)
		{
			// Three locked angular rows solved as one block.
			wwVec3 cdot = ww_Sub3(b->w, a->w);
			wwVec3 bias = { 0.0, 0.0, 0.0 };
			double massScale = 1.0, impulseScale = 0.0;
			if (useBias)
			{
				bias = ww_Scale3(w->jointSoft.biasRate, s->driveError);
				massScale = w->jointSoft.massScale;
				impulseScale = w->jointSoft.impulseScale;
			}
			wwVec3 impulse = ww_Sub3(ww_Scale3(-massScale, ww_Mat3MulV(&s->angularMass, ww_Add3(cdot, bias))),
				ww_Scale3(impulseScale, j->lockImpulse));
			j->lockImpulse = ww_Add3(j->lockImpulse, impulse);
			ww_ApplyAngular(a, b, impulse);
		}
		else if (j->type == WW_JOINT_HINGE)
		{
			wwVec3 c = ww_Cross3(s->axisA, s->axisB);
			ww_SolveLock(w, a, b, s->lockY, s->lockYMass, ww_Dot3(c, s->lockY), &j->lockImpulse.y, useBias);
			ww_SolveLock(w, a, b, s->lockZ, s->lockZMass, ww_Dot3(c, s->lockZ), &j->lockImpulse.z, useBias);
		}
		if (s->twistNear)
		{
			ww_SolveLimit(w, a, b, s->twistAxis, s->twistMass, s->twist - j->twistLower, &j->lowerImpulse, useBias);
			// The upper limit's C = upper - twist grows with -dot(wB - wA, axis).
			ww_SolveLimit(
				w, a, b, ww_Scale3(-1.0, s->twistAxis), s->twistMass, j->twistUpper - s->twist, &j->upperImpulse, useBias);
		}
		if (s->coneNear && s->swing > 0.0)
			ww_SolveLimit(w, a, b, ww_Scale3(-1.0, s->coneAxis), s->coneMass, j->coneAngle - s->swing, &j->coneImpulse, useBias);
		ww_SolvePoint(w, j, s, a, b, useBias);
		bodyA->v = sa.v;
		bodyA->w = sa.w;
		bodyB->v = sb.v;
		bodyB->w = sb.w;
	}
}

// Turn a body by the small rotation vector theta (world). Not normalised here: the
// projection's turns are small (|q| moves by theta^2 / 8) and the bodies are normalised
// once when it ends, not after every turn (the square roots were a third of its cost).
static void ww_Turn(wwPhysBody* b, wwVec3 theta)
{
	wwQuat t = { theta.x, theta.y, theta.z, 0.0 };
	wwQuat d = wwQuatMul(t, b->q);
	b->q = (wwQuat){ b->q.x + 0.5 * d.x, b->q.y + 0.5 * d.y, b->q.z + 0.5 * d.z, b->q.w + 0.5 * d.w };
}

// Whether a joint is past one of its limits, without an arctangent: the twist's half
// angle atan2(x, w) (w >= 0) against the limits' half angles, the swing's against the
// cone by the sign of sin(swing - cone).
static bool ww_PastLimit(const wwPhysJoint* j, wwQuat rel, wwVec3 ax, wwVec3 bx)
{
	if (rel.w < 0.0)
		rel = (wwQuat){ -rel.x, -rel.y, -rel.z, -rel.w };
	if (rel.x * j->upperCos - rel.w * j->upperSin > 0.0 || rel.x * j->lowerCos - rel.w * j->lowerSin < 0.0)
		return true;
	if (j->type != WW_JOINT_BALL)
		return false;
	double sc = ww_Length3(ww_Cross3(ax, bx)), cc = ww_Dot3(ax, bx);
	return sc * j->coneCos - cc * j->coneSin > 0.0;
}

// Anchor gaps the projection leaves alone (m): below this a sweep, the first too, skips
// the joint, and a body no joint moved keeps its arms and floor rows into the next
// substep (half the first sweeps' joints are open by under 0.16 mm on the bench move).
// A quarter of the millimetre a joint may open: at 0.1 mm the last substep's sweeps went
// on longer, chasing gaps a tenth of the goal (the bench move's worst gap the same).
#define WW_PROJECT_SLOP 2.5e-4
// rad: how far past a limit the projection leaves a joint (its linearised turn leaves a
// residual of this order, which would otherwise keep every later sweep busy).
#define WW_LIMIT_SLOP 1e-4
// Selective sweeps after the first: none in a tick's first substeps (their soft rows and
// the next substep's own sweep take up what one sweep leaves), in its last until no joint
// is open past the slop or past a limit, at most WW_FINAL_SWEEPS: the tick's pose is the
// one the views, the hash and the next tick see. Gauss-Seidel along a whipped chain takes
// tens; most ticks need two to four.
#define WW_FINAL_SWEEPS 32

// Solves the small symmetric positive definite system K x = b in place (n <= 5, K row
// major n x n) by Cholesky; false when K is not positive definite.
static inline __attribute__((always_inline)) bool ww_SolveSpd(double* k, double* b, int n)
{
	for (int c = 0; c < n; ++c)
	{
		double d = k[c * n + c];
		for (int m = 0; m < c; ++m)
			d -= k[c * n + m] * k[c * n + m];
		if (!(d > 1e-300))
			return false;
		d = sqrt(d);
		k[c * n + c] = d;
		for (int r = c + 1; r < n; ++r)
		{
			double v = k[r * n + c];
			for (int m = 0; m < c; ++m)
				v -= k[r * n + m] * k[c * n + m];
			k[r * n + c] = v / d;
		}
	}
	for (int r = 0; r < n; ++r)
	{
		double v = b[r];
		for (int m = 0; m < r; ++m)
			v -= k[r * n + m] * b[m];
		b[r] = v / k[r * n + r];
	}
	for (int r = n - 1; r >= 0; --r)
	{
		double v = b[r];
		for (int m = r + 1; m < n; ++m)
			v -= k[m * n + r] * b[m];
		b[r] = v / k[r * n + r];
	}
	return true;
}

// The rows of a limit past its range, for the projection: each an axis along which B's
// turn relative to A opens the limit, and the turn it needs (rad). At most two (a twist
// limit and the cone).
static int ww_PastLimitRows(const wwPhysJoint* j, wwQuat rel, wwVec3 ax, wwVec3 bx, wwVec3* axis, double* fix)
{
	int n = 0;
	double twist = ww_TwistAngle(rel);
	double f = twist < j->twistLower ? j->twistLower - twist : (twist > j->twistUpper ? j->twistUpper - twist : 0.0);
	if (fabs(f) > WW_LIMIT_SLOP)
	{
		wwVec3 mid = ww_Add3(ax, bx);
		axis[n] = j->type == WW_JOINT_HINGE ? ax : (ww_Length3(mid) > 1e-6 ? ww_Normalize3(mid) : bx);
		fix[n++] = f;
	}
	if (j->type == WW_JOINT_BALL)
	{
		wwVec3 c = ww_Cross3(ax, bx);
		double sc = ww_Length3(c), swing = wwAtan2(sc, ww_Dot3(ax, bx));
		if (swing > j->coneAngle + WW_LIMIT_SLOP && sc > 1e-9)
		{
			axis[n] = ww_Scale3(1.0 / sc, c);
			fix[n++] = j->coneAngle - swing;
		}
	}
	return n;
}

// Projects a joint past a limit as one block: its three point rows and its limit rows
// together (K = J M^-1 J^T of the 3 + n rows), so closing the limit, which turns both
// bodies about their centres of mass, does not reopen the anchor, nor the anchor's fix
// the limit. Row by row the two fight and a whip into a stop converges slowly.
static void ww_ProjectBlock(
	wwPhysBody* a, wwPhysBody* b, wwVec3 rA, wwVec3 rB, wwVec3 c, const wwVec3* axis, const double* fix, int rows, bool point)
{
	int n = (point ? 3 : 0) + rows, p = point ? 3 : 0;
	double k[25], x[5];
	memset(k, 0, sizeof(double) * (size_t)(n * n));
	if (point)
	{
		double m = a->invMass + b->invMass;
		double kp[9] = { m, 0, 0, 0, m, 0, 0, 0, m };
		ww_AddArmTerm(kp, a->invIw.m, rA);
		ww_AddArmTerm(kp, b->invIw.m, rB);
		for (int r = 0; r < 3; ++r)
			for (int q = 0; q < 3; ++q)
				k[r * n + q] = kp[3 * r + q];
		x[0] = -c.x;
		x[1] = -c.y;
		x[2] = -c.z;
	}
	wwVec3 ia[2], ib[2];
	for (int r = 0; r < rows; ++r)
	{
		ia[r] = ww_Mat3MulV(&a->invIw, axis[r]);
		ib[r] = ww_Mat3MulV(&b->invIw, axis[r]);
		if (point)
		{
			// Point row against angular row: -(rA x IA^-1 n) - (rB x IB^-1 n).
			wwVec3 kpn = ww_Scale3(-1.0, ww_Add3(ww_Cross3(rA, ia[r]), ww_Cross3(rB, ib[r])));
			k[0 * n + p + r] = k[(p + r) * n + 0] = kpn.x;
			k[1 * n + p + r] = k[(p + r) * n + 1] = kpn.y;
			k[2 * n + p + r] = k[(p + r) * n + 2] = kpn.z;
		}
		for (int q = 0; q <= r; ++q)
			k[(p + r) * n + p + q] = k[(p + q) * n + p + r] = ww_Dot3(axis[q], ww_Add3(ia[r], ib[r]));
		x[p + r] = fix[r];
	}
	// The block's size as a constant for each case: the solve's loops unrolled (the same
	// arithmetic in the same order).
	bool solved = false;
	switch (n)
	{
		case 1:
			solved = ww_SolveSpd(k, x, 1);
			break;
		case 2:
			solved = ww_SolveSpd(k, x, 2);
			break;
		case 4:
			solved = ww_SolveSpd(k, x, 4);
			break;
		case 5:
			solved = ww_SolveSpd(k, x, 5);
			break;
		default:
			solved = ww_SolveSpd(k, x, n);
			break;
	}
	if (!solved)
		return;
	wwVec3 lp = point ? ww_V3(x[0], x[1], x[2]) : ww_V3(0, 0, 0), ang = { 0, 0, 0 };
	for (int r = 0; r < rows; ++r)
		ang = ww_MulAdd3(ang, x[p + r], axis[r]);
	if (point)
	{
		a->p = ww_MulAdd3(a->p, -a->invMass, lp);
		b->p = ww_MulAdd3(b->p, b->invMass, lp);
	}
	// A limit's turn can be large (a whip into a stop): normalised at once, or the
	// scaled rotation would move the anchors it has just closed.
	ww_Turn(a, ww_Scale3(-1.0, ww_Mat3MulV(&a->invIw, ww_Add3(ww_Cross3(rA, lp), ang))));
	ww_Turn(b, ww_Mat3MulV(&b->invIw, ww_Add3(ww_Cross3(rB, lp), ang)));
	if (a->invMass > 0.0)
		a->q = wwQuatNormalize(a->q);
	if (b->invMass > 0.0)
		b->q = wwQuatNormalize(b->q);
}

// After the relax pass: Gauss-Seidel position projection of the anchor points and the
// limits (Box2D v2's position solver, non-linear Gauss-Seidel), which the soft velocity
// rows leave behind in a whip: velocities are untouched, so it adds no energy; a limit is
// projected only past its range, as one block with its anchor (ww_ProjectBlock). The
// point rows alone use the mass of the relax pass (the same pose but for the
// projection's own small turns). The first sweep visits every joint (and moves those open past the slop); the later ones only
// the joints the sweep before left open (the later joints of a chain reopen the earlier
// ones) and the limits it found past. Returns how many joints it moved.
static int32_t ww_ProjectSweep(wwPhysWorld* w, const wwIsland* island, bool second)
{
	int32_t moved = 0;
	for (int32_t k = island->joint0; k < island->joint1; ++k)
	{
		int32_t i = w->jointOrder[k];
		wwPhysJoint* j = w->joints + i;
		wwJointSolve* s = w->solve + i;
		wwPhysBody* a = w->bodies + j->a;
		wwPhysBody* b = w->bodies + j->b;
		// Closed when last seen and neither body moved since: still closed, nothing to measure.
		if (second && !s->pastLimit && s->closedAt >= a->movedAt && s->closedAt >= b->movedAt)
			continue;
		wwVec3 axis[2];
		double fix[2];
		int rows = 0;
		if ((s->twistNear || s->coneNear) && (!second || s->pastLimit))
		{
			wwQuat fa = wwQuatMul(a->q, j->frameA), fb = wwQuatMul(b->q, j->frameB);
			wwQuat rel = wwQuatMul(wwQuatConj(fa), fb); // scale-free uses, as in ww_JointAngles
			wwVec3 ax = ww_QAxisX(fa), bx = ww_QAxisX(fb);
			s->pastLimit = ww_PastLimit(j, rel, ax, bx);
			if (s->pastLimit)
				rows = ww_PastLimitRows(j, rel, ax, bx, axis, fix);
		}
		else if (!second)
			s->pastLimit = false;
		bool point = j->maxForce <= 0.0; // a grip may stretch
		// The arms of the relax pass while no sweep has moved either body (the same numbers).
		wwVec3 rA = s->rA, rB = s->rB;
		if (a->movedAt > 1)
			rA = wwQuatRotate(a->q, j->localA);
		if (b->movedAt > 1)
			rB = wwQuatRotate(b->q, j->localB);
		wwVec3 c = ww_Sub3(ww_Add3(b->p, rB), ww_Add3(a->p, rA));
		if (rows > 0)
		{
			moved++;
			a->movedAt = b->movedAt = ++w->projectMoves;
			ww_ProjectBlock(a, b, rA, rB, c, axis, fix, rows, point);
			continue;
		}
		if (!point)
			continue;
		if (ww_Dot3(c, c) < WW_PROJECT_SLOP * WW_PROJECT_SLOP)
		{
			s->closedAt = w->projectMoves;
			continue;
		}
		wwVec3 p = ww_Scale3(-1.0, ww_Mat3MulV(&s->pointMass, c));
		moved++;
		a->movedAt = b->movedAt = ++w->projectMoves;
		a->p = ww_MulAdd3(a->p, -a->invMass, p);
		b->p = ww_MulAdd3(b->p, b->invMass, p);
		ww_Turn(a, ww_Scale3(-1.0, ww_Mat3MulV(&a->invIw, ww_Cross3(rA, p))));
		ww_Turn(b, ww_Mat3MulV(&b->invIw, ww_Cross3(rB, p)));
	}
	return moved;
}

void ww_ProjectJoints(wwPhysWorld* w, const wwIsland* island, bool lastSubstep)
{
	// A new count for this projection: every joint is open until a later sweep finds it closed.
	for (int32_t i = island->joint0; i < island->joint1; ++i)
		w->solve[i].closedAt = 0;
	for (int32_t i = island->body0; i < island->body1; ++i)
		w->bodies[i].movedAt = 1;
	w->projectMoves = 1;
	ww_ProjectSweep(w, island, false);
	for (int k = 0; lastSubstep && k < WW_FINAL_SWEEPS; ++k)
		if (ww_ProjectSweep(w, island, true) == 0)
			break;
	for (int32_t i = island->body0; i < island->body1; ++i)
		if (w->bodies[i].invMass > 0.0 && w->bodies[i].movedAt > 1)
			w->bodies[i].q = wwQuatNormalize(w->bodies[i].q);
}

void ww_FinishJointsSubstep(wwPhysWorld* w, const wwIsland* island)
{
	for (int32_t i = island->joint0; i < island->joint1; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		if (!j->enableDrive || j->type == WW_JOINT_WELD || j->maxTorque <= 0.0)
			continue;
		double used = j->type == WW_JOINT_HINGE ? fabs(j->driveImpulse.x) : ww_Length3(j->driveImpulse);
		double torque = used * w->invH;
		j->effortSum += torque / j->maxTorque;
		if (torque > j->torqueMax)
			j->torqueMax = torque;
	}
}

void ww_FinishJointsTick(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		j->effort = j->effortSum / w->def.substeps;
		j->torqueMaxTick = j->torqueMax;
		j->effortSum = 0.0;
		j->torqueMax = 0.0;
	}
}

wwJointStats wwPhysWorld_GetJointStats(const wwPhysWorld* w, int32_t joint)
{
	wwJointStats st;
	memset(&st, 0, sizeof(st));
	st.relative = wwQuatIdentity();
	if (!w || joint < 0 || joint >= w->jointCount)
		return st;
	const wwPhysJoint* j = w->joints + joint;
	const wwPhysBody* a = w->bodies + j->a;
	const wwPhysBody* b = w->bodies + j->b;
	wwVec3 pa = ww_Add3(a->p, wwQuatRotate(a->q, j->localA)), pb = ww_Add3(b->p, wwQuatRotate(b->q, j->localB));
	st.anchorGap = ww_Length3(ww_Sub3(pb, pa));
	st.driveEffort = j->effort;
	st.driveTorqueMax = j->torqueMaxTick;
	wwQuat rel = ww_JointRelative(w, j);
	st.relative = rel;
	st.limitExcess = ww_LimitExcess(j, rel);
	return st;
}

double ww_LimitExcess(const wwPhysJoint* j, wwQuat rel)
{
	if (!j->enableLimits || j->type == WW_JOINT_WELD)
		return 0.0;
	double twist = ww_TwistAngle(rel);
	double excess = twist < j->twistLower ? j->twistLower - twist : (twist > j->twistUpper ? twist - j->twistUpper : 0.0);
	if (j->type == WW_JOINT_BALL)
	{
		// The swing: the angle between frame A's x axis and frame B's, seen from A.
		wwVec3 bx = wwQuatRotate(rel, ww_V3(1, 0, 0));
		double swing = wwAtan2(ww_Length3(ww_Cross3(ww_V3(1, 0, 0), bx)), bx.x);
		if (swing - j->coneAngle > excess)
			excess = swing - j->coneAngle;
	}
	return excess;
}
