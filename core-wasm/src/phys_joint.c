// Joints: ball (swing cone + twist range), hinge (range) and weld, each a point
// constraint plus angular rows, with an optional drive of finite torque.
//
// Rows are soft constraints in Box2D v3's form: impulse = -massScale * m * (Cdot + bias)
// - impulseScale * accumulated. Limits are speculative while inside their range
// (bias = C / h lets the joint reach the limit within the substep, no further) and soft
// once past it. A drive is a soft spring toward its target whose accumulated impulse is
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
	return w->jointCount++;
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

// K = (mA + mB) I - [rA]x IA^-1 [rA]x - [rB]x IB^-1 [rB]x, the point constraint's mass.
static wwMat3 ww_PointK(const wwPhysBody* a, const wwPhysBody* b, wwVec3 rA, wwVec3 rB)
{
	wwMat3 k;
	double m = a->invMass + b->invMass;
	for (int i = 0; i < 9; ++i)
		k.m[i] = (i % 4 == 0) ? m : 0.0;
	const wwPhysBody* bodies[2] = { a, b };
	wwVec3 arms[2] = { rA, rB };
	for (int s = 0; s < 2; ++s)
	{
		wwVec3 r = arms[s];
		const double* I = bodies[s]->invIw.m;
		double S[9] = { 0, -r.z, r.y, r.z, 0, -r.x, -r.y, r.x, 0 };
		// -S I S = S I S^T (S^T = -S)
		double SI[9];
		for (int i = 0; i < 3; ++i)
			for (int c = 0; c < 3; ++c)
				SI[3 * i + c] = S[3 * i] * I[c] + S[3 * i + 1] * I[3 + c] + S[3 * i + 2] * I[6 + c];
		for (int i = 0; i < 3; ++i)
			for (int c = 0; c < 3; ++c)
				k.m[3 * i + c] -= SI[3 * i] * S[c] + SI[3 * i + 1] * S[3 + c] + SI[3 * i + 2] * S[6 + c];
	}
	return k;
}

static double ww_AxisMass(const wwMat3* sum, wwVec3 n)
{
	double k = ww_Dot3(n, ww_Mat3MulV(sum, n));
	return k > 0.0 ? 1.0 / k : 0.0;
}

void ww_PrepareJoints(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		const wwPhysJoint* j = w->joints + i;
		wwJointSolve* s = w->solve + i;
		const wwPhysBody* a = w->bodies + j->a;
		const wwPhysBody* b = w->bodies + j->b;
		s->rA = wwQuatRotate(a->q, j->localA);
		s->rB = wwQuatRotate(b->q, j->localB);
		wwQuat fa = wwQuatMul(a->q, j->frameA), fb = wwQuatMul(b->q, j->frameB);
		wwQuat rel = wwQuatNormalize(wwQuatMul(wwQuatConj(fa), fb));
		s->axisA = wwQuatRotate(fa, ww_V3(1, 0, 0));
		s->axisB = wwQuatRotate(fb, ww_V3(1, 0, 0));
		wwMat3 sum;
		for (int k = 0; k < 9; ++k)
			sum.m[k] = a->invIw.m[k] + b->invIw.m[k];
		s->angularMass = ww_Mat3InverseSym(&sum);
		s->twist = ww_TwistAngle(rel);
		wwVec3 mid = ww_Add3(s->axisA, s->axisB);
		s->twistAxis = ww_Length3(mid) > 1e-6 ? ww_Normalize3(mid) : s->axisB;
		s->twistMass = ww_AxisMass(&sum, s->twistAxis);
		if (j->type == WW_JOINT_BALL)
		{
			wwVec3 c = ww_Cross3(s->axisA, s->axisB);
			s->swing = wwAtan2(ww_Length3(c), ww_Dot3(s->axisA, s->axisB));
			s->coneAxis = ww_Normalize3(c);
			s->coneMass = ww_AxisMass(&sum, s->coneAxis);
		}
		else if (j->type == WW_JOINT_HINGE)
		{
			s->lockY = wwQuatRotate(fa, ww_V3(0, 1, 0));
			s->lockZ = wwQuatRotate(fa, ww_V3(0, 0, 1));
			s->lockYMass = ww_AxisMass(&sum, s->lockY);
			s->lockZMass = ww_AxisMass(&sum, s->lockZ);
			s->twistAxis = s->axisA;
			s->twistMass = ww_AxisMass(&sum, s->twistAxis);
		}
		else
			s->driveError = wwQuatToRotationVector(wwQuatMul(fb, wwQuatConj(fa))); // weld error, world
		if (j->enableDrive && j->type != WW_JOINT_WELD)
		{
			if (j->type == WW_JOINT_HINGE)
				s->driveError = ww_V3(ww_WrapAngle(s->twist - ww_TwistAngle(j->target)), 0.0, 0.0);
			else
				s->driveError = wwQuatRotate(fa, wwQuatToRotationVector(wwQuatMul(rel, wwQuatConj(j->target))));
		}
	}
}

// Before the relax pass: the limits' angles and the drives' errors where the joints now are (a speculative
// limit measured before the move would let the joint close the old gap a second time).
// Axes and masses stay the substep's.
void ww_RefreshJointAngles(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		const wwPhysJoint* j = w->joints + i;
		if (j->type == WW_JOINT_WELD || (!j->enableLimits && !j->enableDrive))
			continue;
		wwJointSolve* s = w->solve + i;
		const wwPhysBody* a = w->bodies + j->a;
		const wwPhysBody* b = w->bodies + j->b;
		wwQuat fa = wwQuatMul(a->q, j->frameA), fb = wwQuatMul(b->q, j->frameB);
		wwQuat rel = wwQuatMul(wwQuatConj(fa), fb);
		s->twist = ww_TwistAngle(rel);
		if (j->enableDrive)
		{
			if (j->type == WW_JOINT_HINGE)
				s->driveError = ww_V3(ww_WrapAngle(s->twist - ww_TwistAngle(j->target)), 0.0, 0.0);
			else
				s->driveError = wwQuatRotate(fa, wwQuatToRotationVector(wwQuatMul(wwQuatNormalize(rel), wwQuatConj(j->target))));
		}
		s->axisA = wwQuatRotate(fa, ww_V3(1, 0, 0));
		s->axisB = wwQuatRotate(fb, ww_V3(1, 0, 0));
		if (j->type == WW_JOINT_BALL)
		{
			wwVec3 c = ww_Cross3(s->axisA, s->axisB), mid = ww_Add3(s->axisA, s->axisB);
			s->swing = wwAtan2(ww_Length3(c), ww_Dot3(s->axisA, s->axisB));
			s->coneAxis = ww_Normalize3(c);
			s->twistAxis = ww_Length3(mid) > 1e-6 ? ww_Normalize3(mid) : s->axisB;
		}
		else
			s->twistAxis = s->axisA;
	}
}

void ww_WarmStartJoints(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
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

// An angular impulse on B (and its negative on A).
static void ww_ApplyAngular(wwPhysBody* a, wwPhysBody* b, wwVec3 impulse)
{
	a->w = ww_Sub3(a->w, ww_Mat3MulV(&a->invIw, impulse));
	b->w = ww_Add3(b->w, ww_Mat3MulV(&b->invIw, impulse));
}

// A one-sided limit row: keeps C >= 0 where C grows with dot(wB - wA, axis).
static void ww_SolveLimit(
	const wwPhysWorld* w, wwPhysBody* a, wwPhysBody* b, wwVec3 axis, double mass, double C, double* accumulated, bool useBias)
{
	wwSoft row = ww_OneSidedRow(&w->jointSoft, C, w->invH, useBias, INFINITY);
	double bias = row.biasRate, massScale = row.massScale, impulseScale = row.impulseScale;
	double cdot = ww_Dot3(ww_Sub3(b->w, a->w), axis);
	double impulse = -mass * massScale * (cdot + bias) - impulseScale * *accumulated;
	double next = *accumulated + impulse;
	if (next < 0.0)
		next = 0.0;
	impulse = next - *accumulated;
	*accumulated = next;
	ww_ApplyAngular(a, b, ww_Scale3(impulse, axis));
}

// An equality row along axis: C = 0.
static void ww_SolveLock(
	const wwPhysWorld* w, wwPhysBody* a, wwPhysBody* b, wwVec3 axis, double mass, double C, double* accumulated, bool useBias)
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

// The drive's spring: with driveInertia I the stiffness k = I w^2 and damping
// c = 2 zeta I w are absolute, and the row is the soft constraint of Catto's "Soft
// Constraints" (GDC 2011): impulse = -(K + gamma)^-1 (Cdot + beta C + gamma accumulated)
// with gamma = 1 / (h (c + h k)), beta = k / (c + h k), K the two bodies' inverse
// inertia. It stays stable however heavy the chain the drive carries is, which the
// local-mass form (Box2D's b2Softness, used when driveInertia is 0) is not when the
// mass it is given exceeds the bodies' own.
static void ww_DriveCoefficients(const wwPhysWorld* w, const wwPhysJoint* j, double* gamma, double* beta)
{
	double omega = 2.0 * WW_PI * j->driveHertz;
	double k = j->driveInertia * omega * omega, c = 2.0 * j->driveDampingRatio * j->driveInertia * omega;
	double denom = c + w->h * k;
	*gamma = denom > 0.0 ? 1.0 / (w->h * denom) : 1e300;
	*beta = denom > 0.0 ? k / denom : 0.0;
}

static void ww_SolveDrive(const wwPhysWorld* w, wwPhysJoint* j, const wwJointSolve* s, wwPhysBody* a, wwPhysBody* b)
{
	double budget = j->maxTorque * w->h;
	if (j->type == WW_JOINT_HINGE)
	{
		double cdot = ww_Dot3(ww_Sub3(b->w, a->w), s->twistAxis), impulse;
		if (j->driveInertia > 0.0)
		{
			double gamma, beta;
			ww_DriveCoefficients(w, j, &gamma, &beta);
			double kinv = s->twistMass > 0.0 ? 1.0 / s->twistMass : 0.0;
			impulse = -(cdot + beta * s->driveError.x + gamma * j->driveImpulse.x) / (kinv + gamma);
		}
		else
		{
			wwSoft soft = ww_MakeSoft(j->driveHertz, j->driveDampingRatio, w->h);
			impulse =
				-soft.massScale * s->twistMass * (cdot + soft.biasRate * s->driveError.x) - soft.impulseScale * j->driveImpulse.x;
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
		double gamma, beta;
		ww_DriveCoefficients(w, j, &gamma, &beta);
		wwMat3 k;
		for (int i = 0; i < 9; ++i)
			k.m[i] = a->invIw.m[i] + b->invIw.m[i] + (i % 4 == 0 ? gamma : 0.0);
		wwMat3 m = ww_Mat3InverseSym(&k);
		wwVec3 rhs = ww_Add3(cdot, ww_Add3(ww_Scale3(beta, s->driveError), ww_Scale3(gamma, j->driveImpulse)));
		impulse = ww_Scale3(-1.0, ww_Mat3MulV(&m, rhs));
	}
	else
	{
		wwSoft soft = ww_MakeSoft(j->driveHertz, j->driveDampingRatio, w->h);
		wwVec3 v = ww_Add3(cdot, ww_Scale3(soft.biasRate, s->driveError));
		impulse =
			ww_Sub3(ww_Scale3(-soft.massScale, ww_Mat3MulV(&s->angularMass, v)), ww_Scale3(soft.impulseScale, j->driveImpulse));
	}
	wwVec3 next = ww_Add3(j->driveImpulse, impulse);
	double len = ww_Length3(next);
	if (len > budget)
		next = ww_Scale3(len > 0.0 ? budget / len : 0.0, next);
	impulse = ww_Sub3(next, j->driveImpulse);
	j->driveImpulse = next;
	ww_ApplyAngular(a, b, impulse);
}

// The arms come from the bodies' current rotations: the relax pass runs after the
// positions moved, and stale arms there leave a gap that grows with the spin.
static void ww_SolvePoint(const wwPhysWorld* w, wwPhysJoint* j, wwPhysBody* a, wwPhysBody* b, bool useBias)
{
	wwJointSolve arms;
	wwJointSolve* s = &arms;
	s->rA = wwQuatRotate(a->q, j->localA);
	s->rB = wwQuatRotate(b->q, j->localB);
	wwVec3 dv = ww_Sub3(ww_PointVelocity(b, s->rB), ww_PointVelocity(a, s->rA));
	wwVec3 bias = { 0.0, 0.0, 0.0 };
	double massScale = 1.0, impulseScale = 0.0;
	if (useBias)
	{
		wwVec3 c = ww_Sub3(ww_Add3(b->p, s->rB), ww_Add3(a->p, s->rA));
		bias = ww_Scale3(w->jointSoft.biasRate, c);
		massScale = w->jointSoft.massScale;
		impulseScale = w->jointSoft.impulseScale;
	}
	wwMat3 k = ww_PointK(a, b, s->rA, s->rB);
	wwMat3 m = ww_Mat3InverseSym(&k);
	wwVec3 impulse = ww_Sub3(ww_Scale3(-massScale, ww_Mat3MulV(&m, ww_Add3(dv, bias))), ww_Scale3(impulseScale, j->pointImpulse));
	if (j->maxForce > 0.0)
	{
		wwVec3 next = ww_Add3(j->pointImpulse, impulse);
		double len = ww_Length3(next), most = j->maxForce * w->h;
		if (len > most)
			next = ww_Scale3(most / len, next);
		impulse = ww_Sub3(next, j->pointImpulse);
	}
	j->pointImpulse = ww_Add3(j->pointImpulse, impulse);
	a->v = ww_MulAdd3(a->v, -a->invMass, impulse);
	a->w = ww_Sub3(a->w, ww_Mat3MulV(&a->invIw, ww_Cross3(s->rA, impulse)));
	b->v = ww_MulAdd3(b->v, b->invMass, impulse);
	b->w = ww_Add3(b->w, ww_Mat3MulV(&b->invIw, ww_Cross3(s->rB, impulse)));
}

void ww_SolveJoints(wwPhysWorld* w, bool useBias)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		const wwJointSolve* s = w->solve + i;
		wwPhysBody* a = w->bodies + j->a;
		wwPhysBody* b = w->bodies + j->b;
		if (j->enableDrive && j->type != WW_JOINT_WELD && j->maxTorque > 0.0)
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
		if (j->enableLimits && j->type != WW_JOINT_WELD)
		{
			ww_SolveLimit(w, a, b, s->twistAxis, s->twistMass, s->twist - j->twistLower, &j->lowerImpulse, useBias);
			// The upper limit's C = upper - twist grows with -dot(wB - wA, axis).
			ww_SolveLimit(
				w, a, b, ww_Scale3(-1.0, s->twistAxis), s->twistMass, j->twistUpper - s->twist, &j->upperImpulse, useBias);
			if (j->type == WW_JOINT_BALL && s->swing > 0.0)
				ww_SolveLimit(
					w, a, b, ww_Scale3(-1.0, s->coneAxis), s->coneMass, j->coneAngle - s->swing, &j->coneImpulse, useBias);
		}
		ww_SolvePoint(w, j, a, b, useBias);
	}
}

// Turn a body by the small rotation vector theta (world).
static void ww_Turn(wwPhysBody* b, wwVec3 theta)
{
	wwQuat t = { theta.x, theta.y, theta.z, 0.0 };
	wwQuat d = wwQuatMul(t, b->q);
	b->q = wwQuatNormalize((wwQuat){ b->q.x + 0.5 * d.x, b->q.y + 0.5 * d.y, b->q.z + 0.5 * d.z, b->q.w + 0.5 * d.w });
}

// After the relax pass: one Gauss-Seidel pass of position projection on the anchor
// points and the limits (Box2D v2's position solver, non-linear Gauss-Seidel), which the
// soft velocity rows leave behind in a whip: velocities are untouched, so it adds no
// energy; a limit is projected only past its range.
void ww_ProjectJoints(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		wwPhysBody* a = w->bodies + j->a;
		wwPhysBody* b = w->bodies + j->b;
		if (j->enableLimits && j->type != WW_JOINT_WELD)
		{
			wwQuat fa = wwQuatMul(a->q, j->frameA), fb = wwQuatMul(b->q, j->frameB);
			wwQuat rel = wwQuatNormalize(wwQuatMul(wwQuatConj(fa), fb));
			wwVec3 ax = wwQuatRotate(fa, ww_V3(1, 0, 0)), bx = wwQuatRotate(fb, ww_V3(1, 0, 0));
			wwMat3 sum;
			for (int k = 0; k < 9; ++k)
				sum.m[k] = a->invIw.m[k] + b->invIw.m[k];
			double twist = ww_TwistAngle(rel), fix = 0.0;
			if (twist < j->twistLower)
				fix = j->twistLower - twist;
			else if (twist > j->twistUpper)
				fix = j->twistUpper - twist;
			wwVec3 mid = ww_Add3(ax, bx);
			wwVec3 axis = ww_Length3(mid) > 1e-6 ? ww_Normalize3(mid) : bx;
			if (j->type == WW_JOINT_HINGE)
				axis = ax;
			wwVec3 turn = ww_Scale3(fix * ww_AxisMass(&sum, axis), axis);
			if (j->type == WW_JOINT_BALL)
			{
				wwVec3 c = ww_Cross3(ax, bx);
				double swing = wwAtan2(ww_Length3(c), ww_Dot3(ax, bx));
				if (swing > j->coneAngle && ww_Length3(c) > 1e-9)
				{
					wwVec3 n = ww_Normalize3(c);
					turn = ww_Add3(turn, ww_Scale3((j->coneAngle - swing) * ww_AxisMass(&sum, n), n));
				}
			}
			if (fix != 0.0 || turn.x != 0.0 || turn.y != 0.0 || turn.z != 0.0)
			{
				ww_Turn(a, ww_Scale3(-1.0, ww_Mat3MulV(&a->invIw, turn)));
				ww_Turn(b, ww_Mat3MulV(&b->invIw, turn));
			}
		}
		wwVec3 rA = wwQuatRotate(a->q, j->localA), rB = wwQuatRotate(b->q, j->localB);
		wwVec3 c = ww_Sub3(ww_Add3(b->p, rB), ww_Add3(a->p, rA));
		if (j->maxForce > 0.0)
			continue; // a grip may stretch
		wwMat3 k = ww_PointK(a, b, rA, rB);
		wwMat3 m = ww_Mat3InverseSym(&k);
		wwVec3 p = ww_Scale3(-1.0, ww_Mat3MulV(&m, c));
		a->p = ww_MulAdd3(a->p, -a->invMass, p);
		b->p = ww_MulAdd3(b->p, b->invMass, p);
		ww_Turn(a, ww_Scale3(-1.0, ww_Mat3MulV(&a->invIw, ww_Cross3(rA, p))));
		ww_Turn(b, ww_Mat3MulV(&b->invIw, ww_Cross3(rB, p)));
	}
}

void ww_FinishJointsSubstep(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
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
	if (j->enableLimits && j->type != WW_JOINT_WELD)
	{
		double twist = ww_TwistAngle(rel);
		double excess = twist < j->twistLower ? j->twistLower - twist : (twist > j->twistUpper ? twist - j->twistUpper : 0.0);
		if (j->type == WW_JOINT_BALL)
		{
			wwVec3 ax = wwQuatRotate(wwQuatMul(a->q, j->frameA), ww_V3(1, 0, 0));
			wwVec3 bx = wwQuatRotate(wwQuatMul(b->q, j->frameB), ww_V3(1, 0, 0));
			double swing = wwAtan2(ww_Length3(ww_Cross3(ax, bx)), ww_Dot3(ax, bx));
			if (swing - j->coneAngle > excess)
				excess = swing - j->coneAngle;
		}
		st.limitExcess = excess;
	}
	return st;
}
