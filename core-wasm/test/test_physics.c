// Physics tests measured against physics (analytic periods, conservation laws, torque
// budgets), not against the solver's own earlier output.
#include "phys_scenes.h"
#include "scenes.h"
#include "test_macros.h"

#include "ww/character.h"
#include "ww/physics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static wwContext* ww_TestContext(void)
{
	wwContextDef def = wwDefaultContextDef();
	return wwCreateContext(&def);
}

static wwPhysWorld* ww_World(wwContext* context, bool gravity)
{
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	if (!gravity)
		def.gravity = (wwVec3){ 0, 0, 0 };
	return wwCreatePhysWorld(context, &def);
}

static int32_t ww_StaticAnchor(wwPhysWorld* w)
{
	wwBodyDef def = wwDefaultBodyDef();
	def.mass = 0.0;
	def.floorContact = false;
	return wwPhysWorld_CreateBody(w, &def);
}

// A compound pendulum (a capsule hanging from a ball joint 1 m above its centre) swings
// with T = 2 pi sqrt(I_pivot / (m g d)) at small amplitude, I_pivot = I_cm + m d^2.
static int test_pendulum_period(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_World(context, true);
	int32_t anchor = ww_StaticAnchor(w);
	const double d = 1.0, amplitude = 0.05, g = 9.81;
	wwBodyDef bob = wwDefaultBodyDef();
	bob.mass = 2.0;
	bob.floorContact = false;
	bob.shape.radius = 0.05;
	bob.shape.halfLength = 0.05;
	bob.position = (wwVec3){ d * sin(amplitude), 0.0, -d * cos(amplitude) };
	int32_t body = wwPhysWorld_CreateBody(w, &bob);
	wwJointDef j = wwDefaultJointDef();
	j.bodyA = anchor;
	j.bodyB = body;
	j.anchor = (wwVec3){ 0, 0, 0 };
	ENSURE(wwPhysWorld_CreateJoint(w, &j) >= 0);
	// The body's own inertia about the swing axis (y): computed by the core from the shape.
	wwBodyState s0 = wwPhysWorld_GetBody(w, body);
	s0.angularVelocity = (wwVec3){ 0, 1.0, 0 };
	wwPhysWorld_SetBody(w, body, &s0);
	double iy = 2.0 * wwPhysWorld_GetBodyKineticEnergy(w, body); // 1/2 I w^2 with w = 1
	s0.angularVelocity = (wwVec3){ 0, 0, 0 };
	wwPhysWorld_SetBody(w, body, &s0);
	double analytic = 2.0 * PI * sqrt((iy + bob.mass * d * d) / (bob.mass * g * d)) * (1.0 + amplitude * amplitude / 16.0);
	// Time the downward crossings of x = 0 (moving toward -x), interpolated within a tick.
	double prevX = wwPhysWorld_GetBody(w, body).position.x, first = -1.0, last = -1.0;
	int crossings = 0;
	for (int t = 1; t <= 60 * 30; ++t)
	{
		wwPhysWorld_Step(w);
		double x = wwPhysWorld_GetBody(w, body).position.x;
		if (prevX > 0.0 && x <= 0.0)
		{
			double at = (t - 1 + prevX / (prevX - x)) / 60.0;
			if (first < 0.0)
				first = at;
			last = at;
			crossings++;
		}
		prevX = x;
	}
	ENSURE(crossings >= 10);
	double period = (last - first) / (crossings - 1);
	printf("  pendulum: period %.5f s, analytic %.5f s (%.3f%%)\n", period, analytic, 100.0 * (period / analytic - 1.0));
	ENSURE(fabs(period / analytic - 1.0) < 0.01);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// No gravity, no damping: kinetic energy must not grow (by more than 1% over 10 s),
// for a body moving and spinning about its stable axis and one tumbling about its
// unstable middle axis (the tennis-racket flip), where an explicit gyroscopic term gains.
static int test_free_body_energy(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_World(context, false);
	wwBodyDef def = wwDefaultBodyDef();
	def.floorContact = false;
	def.shape.type = WW_SHAPE_BOX;
	def.shape.halfExtents = (wwVec3){ 0.05, 0.2, 0.4 };
	def.mass = 3.0;
	def.linearVelocity = (wwVec3){ 1.0, -2.0, 0.5 };
	def.angularVelocity = (wwVec3){ 0.0, 0.0, 6.0 };
	int32_t stable = wwPhysWorld_CreateBody(w, &def);
	def.position.x = 5.0;
	def.angularVelocity = (wwVec3){ 0.05, 6.0, 0.05 };
	int32_t tumbling = wwPhysWorld_CreateBody(w, &def);
	double e0[2] = { wwPhysWorld_GetBodyKineticEnergy(w, stable), wwPhysWorld_GetBodyKineticEnergy(w, tumbling) };
	double most[2] = { 0, 0 };
	for (int t = 0; t < 600; ++t)
	{
		wwPhysWorld_Step(w);
		for (int b = 0; b < 2; ++b)
		{
			double e = wwPhysWorld_GetBodyKineticEnergy(w, b == 0 ? stable : tumbling) / e0[b];
			most[b] = e > most[b] ? e : most[b];
		}
	}
	double end[2] = { wwPhysWorld_GetBodyKineticEnergy(w, stable) / e0[0],
		wwPhysWorld_GetBodyKineticEnergy(w, tumbling) / e0[1] };
	printf("  free body: energy after 10 s x%.5f (largest x%.5f); tumbling x%.5f (largest x%.5f)\n", end[0], most[0], end[1],
		most[1]);
	ENSURE(most[0] <= 1.01 && most[1] <= 1.01);
	// And it is not bought by damping: the energy stays within 5%.
	ENSURE(end[0] > 0.95 && end[1] > 0.95);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// A torque-free symmetric top (a capsule, the symmetric case of the gyroscopic step,
// ww_SolveGyroscopic) spun about an axis 0.6 rad off its own: its angular momentum keeps
// its direction and its axis keeps its angle to it while precessing about it, and it
// gains no energy. The implicit step damps the precession (L shrinks, about 10% in
// 10 s here), so only the direction is held tightly. Without the gyroscopic term w
// stays fixed instead and L turns by 70 degrees.
static wwVec3 ww_TopMomentum(const wwPhysWorld* w, int32_t body, double ix, double iz)
{
	wwBodyState s = wwPhysWorld_GetBody(w, body);
	wwVec3 axis = wwQuatRotate(s.rotation, (wwVec3){ 0, 0, 1 });
	double along = s.angularVelocity.x * axis.x + s.angularVelocity.y * axis.y + s.angularVelocity.z * axis.z;
	// I w = Ix w + (Iz - Ix) (a . w) a for a body symmetric about a.
	return (wwVec3){ ix * s.angularVelocity.x + (iz - ix) * along * axis.x, ix * s.angularVelocity.y + (iz - ix) * along * axis.y,
		ix * s.angularVelocity.z + (iz - ix) * along * axis.z };
}

static double ww_Angle(wwVec3 a, wwVec3 b)
{
	double c =
		(a.x * b.x + a.y * b.y + a.z * b.z) / sqrt((a.x * a.x + a.y * a.y + a.z * a.z) * (b.x * b.x + b.y * b.y + b.z * b.z));
	return acos(c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c));
}

static int test_symmetric_top(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_World(context, false);
	wwBodyDef def = wwDefaultBodyDef();
	def.floorContact = false;
	def.shape.radius = 0.1;
	def.shape.halfLength = 0.15;
	def.mass = 2.0;
	int32_t top = wwPhysWorld_CreateBody(w, &def);
	// The moments from the kinetic energy of unit spins about x and z.
	wwBodyState s = wwPhysWorld_GetBody(w, top);
	s.angularVelocity = (wwVec3){ 1, 0, 0 };
	wwPhysWorld_SetBody(w, top, &s);
	double ix = 2.0 * wwPhysWorld_GetBodyKineticEnergy(w, top);
	s.angularVelocity = (wwVec3){ 0, 0, 1 };
	wwPhysWorld_SetBody(w, top, &s);
	double iz = 2.0 * wwPhysWorld_GetBodyKineticEnergy(w, top);
	s.angularVelocity = (wwVec3){ 4.0 * sin(0.6), 0, 4.0 * cos(0.6) };
	wwPhysWorld_SetBody(w, top, &s);
	wwVec3 l0 = ww_TopMomentum(w, top, ix, iz);
	double len0 = sqrt(l0.x * l0.x + l0.y * l0.y + l0.z * l0.z);
	double e0 = wwPhysWorld_GetBodyKineticEnergy(w, top), most = 1.0, turnL = 0.0, cone0 = -1.0, coneDrift = 0.0, lenDrift = 0.0;
	wwVec3 axis0 = wwQuatRotate(wwPhysWorld_GetBody(w, top).rotation, (wwVec3){ 0, 0, 1 });
	double precessed = 0.0;
	for (int t = 0; t < 600; ++t)
	{
		wwPhysWorld_Step(w);
		wwVec3 l = ww_TopMomentum(w, top, ix, iz);
		wwVec3 axis = wwQuatRotate(wwPhysWorld_GetBody(w, top).rotation, (wwVec3){ 0, 0, 1 });
		double e = wwPhysWorld_GetBodyKineticEnergy(w, top) / e0, len = sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
		double cone = ww_Angle(axis, l);
		cone0 = cone0 < 0.0 ? cone : cone0;
		most = e > most ? e : most;
		turnL = fmax(turnL, ww_Angle(l, l0));
		coneDrift = fmax(coneDrift, fabs(cone - cone0));
		lenDrift = fmax(lenDrift, fabs(len / len0 - 1.0));
		precessed = fmax(precessed, ww_Angle(axis, axis0));
	}
	double end = wwPhysWorld_GetBodyKineticEnergy(w, top) / e0;
	printf("  symmetric top: L turned at most %.4f deg, |L| within %.4f%%, axis to L within %.4f deg of its start, "
		   "axis precessed up to %.2f rad; energy largest x%.5f, end x%.5f\n",
		turnL * 180.0 / PI, 100.0 * lenDrift, coneDrift * 180.0 / PI, precessed, most, end);
	ENSURE(turnL < 1.5 * PI / 180.0 && coneDrift < 3.0 * PI / 180.0);
	ENSURE(precessed > 0.5); // it did precess
	ENSURE(most <= 1.01 && end > 0.8);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// A limit is measured and solved only near it (WW_LIMIT_MARGIN) or when the joint turns
// fast; a joint far from its cone but spun through all of it within one substep must
// still stop at the cone. One substep a tick, so nothing later in the tick repairs a
// limit the substep missed: a bar pivoting about its centre on a ball joint (cone 1
// rad), spun from 0.1 rad off the cone's centre at 90 rad/s (1.5 rad in the substep),
// ends the tick at the cone, and spun at 3 rad/s (0.05 rad, far from it) turns freely.
static int test_limit_far_and_fast(void)
{
	for (int fast = 0; fast < 2; ++fast)
	{
		wwContext* context = ww_TestContext();
		wwPhysWorldDef wd = wwDefaultPhysWorldDef();
		wd.gravity = (wwVec3){ 0, 0, 0 };
		wd.substeps = 1;
		wd.angularDamping = 0.0;
		wd.linearDamping = 0.0;
		wwPhysWorld* w = wwCreatePhysWorld(context, &wd);
		int32_t anchor = ww_StaticAnchor(w);
		wwBodyDef def = wwDefaultBodyDef();
		def.floorContact = false;
		def.shape.radius = 0.03;
		def.shape.halfLength = 0.3;
		def.mass = 1.0;
		// Along x turned 0.1 rad about z (at the cone's very centre a cone has no axis).
		wwQuat start = wwQuatFromAxisAngle((wwVec3){ 0, 0, 1 }, 0.1);
		def.rotation = wwQuatMul(start, wwQuatFromAxisAngle((wwVec3){ 0, 1, 0 }, 0.5 * PI));
		def.position = (wwVec3){ 0, 0, 0 }; // centred on the joint: no point row to fight the limit's
		int32_t bar = wwPhysWorld_CreateBody(w, &def);
		wwJointDef j = wwDefaultJointDef();
		j.type = WW_JOINT_BALL;
		j.bodyA = anchor;
		j.bodyB = bar;
		j.anchor = (wwVec3){ 0, 0, 0 };
		j.frameA = wwQuatIdentity(); // the cone about x
		j.frameB = start; // the bar's direction: the joint starts 0.1 rad into its cone
		j.enableLimits = true;
		j.coneAngle = 1.0;
		j.twistLower = -PI;
		j.twistUpper = PI;
		int32_t joint = wwPhysWorld_CreateJoint(w, &j);
		ENSURE(joint >= 0);
		// Spin about z through its centre.
		double spin = fast ? 90.0 : 3.0;
		wwBodyState st = wwPhysWorld_GetBody(w, bar);
		st.angularVelocity = (wwVec3){ 0, 0, spin };
		wwPhysWorld_SetBody(w, bar, &st);
		wwPhysWorld_Step(w);
		wwJointStats js = wwPhysWorld_GetJointStats(w, joint);
		wwVec3 x = wwQuatRotate(wwPhysWorld_GetBody(w, bar).rotation, (wwVec3){ 0, 0, 1 }); // the bar's axis
		double swing = acos(x.x < 1.0 ? x.x : 1.0);
		printf("  ball joint spun at %.0f rad/s from 0.1 rad: swing %.4f rad after one substep (cone 1), "
			   "overshoot %.3f deg\n",
			spin, swing, js.limitExcess * 180.0 / PI);
		if (fast)
			ENSURE(js.limitExcess < 0.5 * PI / 180.0 && swing > 0.9);
		else
			ENSURE(fabs(swing - 0.1 - spin / 60.0) < 1e-3); // far from the cone: untouched
		wwDestroyPhysWorld(w);
		wwDestroyContext(context);
	}
	return 0;
}

// A light body (1 kg) on a heavy one (10 kg) on a fixed anchor, hinged. Falling freely
// from horizontal (a whipping double pendulum), and whipped from limit to limit by drives
// far stronger than any arm (400 N m and 60 N m, the light end past 18 m/s), the anchor
// gaps stay under 1 mm and the stops are overshot by under 0.5 degrees at every tick.
static int ww_HingeChain(int driven);

static int test_joint_drift_and_limits(void)
{
	for (int driven = 0; driven < 2; ++driven)
	{
		int result = ww_HingeChain(driven);
		if (result != 0)
			return result;
	}
	return 0;
}
static int ww_HingeChain(int driven)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_World(context, true);
	int32_t anchor = ww_StaticAnchor(w);
	wwBodyDef def = wwDefaultBodyDef();
	def.floorContact = false;
	def.shape.radius = 0.05;
	def.shape.halfLength = 0.2;
	def.mass = 10.0;
	def.rotation = wwQuatFromAxisAngle((wwVec3){ 0, 1, 0 }, 0.5 * PI); // capsule along x
	def.position = (wwVec3){ 0.25, 0, 0 };
	int32_t heavy = wwPhysWorld_CreateBody(w, &def);
	def.mass = 1.0;
	def.position = (wwVec3){ 0.75, 0, 0 };
	int32_t light = wwPhysWorld_CreateBody(w, &def);
	wwJointDef j = wwDefaultJointDef();
	j.type = WW_JOINT_HINGE;
	j.frameA = j.frameB = wwQuatFromAxisAngle((wwVec3){ 0, 0, 1 }, 0.5 * PI); // hinge axis (frame x) along y
	j.enableLimits = true;
	j.twistLower = -1.0;
	j.twistUpper = 1.0;
	j.enableDrive = driven;
	j.driveHertz = 4.0;
	j.driveDampingRatio = 0.2;
	j.bodyA = anchor;
	j.bodyB = heavy;
	j.anchor = (wwVec3){ 0, 0, 0 };
	j.maxTorque = driven ? 400.0 : 0.0;
	int32_t j0 = wwPhysWorld_CreateJoint(w, &j);
	j.bodyA = heavy;
	j.bodyB = light;
	j.anchor = (wwVec3){ 0.5, 0, 0 };
	j.maxTorque = driven ? 60.0 : 0.0;
	int32_t j1 = wwPhysWorld_CreateJoint(w, &j);
	ENSURE(j0 >= 0 && j1 >= 0);
	double gap = 0.0, excess = 0.0, speed = 0.0;
	for (int t = 0; t < 600; ++t)
	{
		// Targets past the limits, flipped every half second: the drives slam each joint
		// into a stop at full speed.
		double angle = (t / 30) % 2 ? 1.6 : -1.6;
		wwQuat target = wwQuatFromAxisAngle((wwVec3){ 1, 0, 0 }, angle);
		wwPhysWorld_SetJointTarget(w, j0, target);
		wwPhysWorld_SetJointTarget(w, j1, target);
		wwPhysWorld_Step(w);
		for (int32_t k = 0; k < 2; ++k)
		{
			wwJointStats s = wwPhysWorld_GetJointStats(w, k == 0 ? j0 : j1);
			gap = s.anchorGap > gap ? s.anchorGap : gap;
			excess = s.limitExcess > excess ? s.limitExcess : excess;
		}
		wwBodyState b = wwPhysWorld_GetBody(w, light);
		double v = sqrt(b.linearVelocity.x * b.linearVelocity.x + b.linearVelocity.z * b.linearVelocity.z);
		speed = v > speed ? v : speed;
	}
	printf("  hinge chain 10:1 %s: top speed %.1f m/s, largest anchor gap %.3f mm, limit overshoot %.3f deg\n",
		driven ? "whipped" : "falling", speed, gap * 1000.0, excess * 180.0 / PI);
	ENSURE(speed > (driven ? 10.0 : 3.0)); // it really is a fast swing
	ENSURE(gap < 0.001);
	ENSURE(excess < 0.5 * PI / 180.0);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// A disc turned by a drive toward a target half a turn away, the joint at its centre of
// mass (so only the drive torques it): each tick's change of angular momentum is at
// most the budget times the tick (1% slack), and at first exactly that (saturated).
static int test_drive_budget(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_World(context, false);
	int32_t anchor = ww_StaticAnchor(w);
	wwBodyDef def = wwDefaultBodyDef();
	def.floorContact = false;
	def.shape.type = WW_SHAPE_BOX;
	def.shape.halfExtents = (wwVec3){ 0.3, 0.3, 0.05 };
	def.mass = 4.0;
	int32_t disc = wwPhysWorld_CreateBody(w, &def);
	wwJointDef j = wwDefaultJointDef();
	j.bodyA = anchor;
	j.bodyB = disc;
	j.enableDrive = true;
	j.driveHertz = 10.0;
	j.maxTorque = 2.0;
	int32_t joint = wwPhysWorld_CreateJoint(w, &j);
	ENSURE(joint >= 0);
	wwPhysWorld_SetJointTarget(w, joint, wwQuatFromAxisAngle((wwVec3){ 0, 0, 1 }, 0.95 * PI));
	double iz = def.mass / 3.0 * (0.3 * 0.3 + 0.3 * 0.3);
	double prev = 0.0, worst = 0.0;
	int saturated = 0;
	for (int t = 0; t < 120; ++t)
	{
		wwPhysWorld_Step(w);
		double wz = wwPhysWorld_GetBody(w, disc).angularVelocity.z;
		double torque = iz * (wz - prev) * 60.0;
		prev = wz;
		double ratio = fabs(torque) / j.maxTorque;
		worst = ratio > worst ? ratio : worst;
		if (t < 20 && fabs(ratio - 1.0) < 0.01 && wwPhysWorld_GetJointStats(w, joint).driveEffort > 0.99)
			saturated++;
	}
	printf("  drive budget: largest torque %.4f x budget, saturated in %d of the first 20 ticks\n", worst, saturated);
	ENSURE(worst <= 1.01);
	ENSURE(saturated >= 15);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

static double ww_Dist(wwVec3 a, wwVec3 b)
{
	return sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

static wwVec3 ww_PelvisToWorld(const wwPhysWorld* w, wwVec3 local)
{
	wwBodyState p = wwCharacter_GetPelvis(w, 0);
	wwVec3 r = wwQuatRotate(p.rotation, local);
	return (wwVec3){ p.position.x + r.x, p.position.y + r.y, p.position.z + r.z };
}

// The standing swordsman reaches a grip target inside his reach (within 5 cm) and holds
// it; one 3 m away is not met (the hand stops at arm's length) and nothing blows up.
static int test_character_reach(void)
{
	wwContext* context = ww_TestContext();
	for (int far = 0; far < 2; ++far)
	{
		wwPhysWorld* w = wwPhysScene_Crowd(context, 1, NULL);
		ENSURE(w);
		wwVec3 target = far ? (wwVec3){ 3.0, -0.5, 0.4 } : (wwVec3){ 0.35, -0.3, 0.25 };
		double dist = 0.0, fastest = 0.0;
		for (int t = 0; t < 120; ++t)
		{
			wwCharacter_SetTarget(w, 0, WW_TARGET_RIGHT_HAND, target, true);
			wwPhysWorld_Step(w);
			dist = ww_Dist(wwCharacter_GetSwordGrip(w, 0), ww_PelvisToWorld(w, target));
			for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
			{
				wwBodyState s = wwPhysWorld_GetBody(w, b);
				double v = sqrt(s.linearVelocity.x * s.linearVelocity.x + s.linearVelocity.y * s.linearVelocity.y +
					s.linearVelocity.z * s.linearVelocity.z);
				fastest = v > fastest ? v : fastest;
			}
		}
		printf("  reach %s: grip %.3f m from the target after 2 s, fastest body %.2f m/s\n", far ? "3 m" : "in reach", dist,
			fastest);
		if (far)
			ENSURE(dist > 2.0);
		else
			ENSURE(dist < 0.05);
		ENSURE(fastest < 10.0);
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return 0;
}

// One default character on a floor at z = 0 in a world with sleep off: what it does
// left to itself, not what sleeping hides.
static wwPhysWorld* ww_AwakeFigure(wwContext* context, const wwCharacterDef* def)
{
	wwPhysWorldDef wd = wwDefaultPhysWorldDef();
	wd.sleep = false;
	wwPhysWorld* w = wwCreatePhysWorld(context, &wd);
	wwCharacterDef cd = def ? *def : wwDefaultCharacterDef();
	if (w && wwCreateCharacter(w, &cd) != 0)
	{
		wwDestroyPhysWorld(w);
		return NULL;
	}
	return w;
}

// Laid flat on its back just above the floor, limp (no balance, drives holding the rest
// pose), the figure settles: every body slower than 1 cm/s within 2 s.
static int test_character_comes_to_rest(void)
{
	wwContext* context = ww_TestContext();
	wwCharacterDef def = wwDefaultCharacterDef();
	def.balance = false;
	wwPhysWorld* w = ww_AwakeFigure(context, &def);
	ENSURE(w);
	// Turn every body by -90 degrees about y about a point at pelvis height: lying on the back.
	wwQuat turn = wwQuatFromAxisAngle((wwVec3){ 0, 1, 0 }, -0.5 * PI);
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
	{
		wwBodyState s = wwPhysWorld_GetBody(w, b);
		wwVec3 r = wwQuatRotate(turn, (wwVec3){ s.position.x, s.position.y, s.position.z - 1.0 });
		s.position = (wwVec3){ r.x, r.y, r.z + 0.25 };
		s.rotation = wwQuatMul(turn, s.rotation);
		wwPhysWorld_SetBody(w, b, &s);
	}
	double fastest = 0.0;
	for (int t = 0; t < 120; ++t)
		wwPhysWorld_Step(w);
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
	{
		wwBodyState s = wwPhysWorld_GetBody(w, b);
		double v = sqrt(s.linearVelocity.x * s.linearVelocity.x + s.linearVelocity.y * s.linearVelocity.y +
			s.linearVelocity.z * s.linearVelocity.z);
		fastest = v > fastest ? v : fastest;
	}
	double pelvisZ = wwCharacter_GetPelvis(w, 0).position.z;
	printf("  lying figure: fastest body %.4f m/s after 2 s, pelvis at %.3f m\n", fastest, pelvisZ);
	ENSURE(fastest < 0.01);
	ENSURE(pelvisZ > 0.0 && pelvisZ < 0.3); // on the floor, not through it
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// The fastest linear speed of any body, m/s.
static double ww_FastestBody(const wwPhysWorld* w)
{
	double fastest = 0.0;
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
	{
		wwBodyState s = wwPhysWorld_GetBody(w, b);
		double v = sqrt(s.linearVelocity.x * s.linearVelocity.x + s.linearVelocity.y * s.linearVelocity.y +
			s.linearVelocity.z * s.linearVelocity.z);
		fastest = v > fastest ? v : fastest;
	}
	return fastest;
}

// Standing with no targets (balance on, sleep off), the figure comes to rest: every body slower
// than 1 cm/s from 2 s on through 10 s, its feet staying where they were at 2 s (within
// 2 cm: it creeps at about 2 mm/s, where the feet used to walk at 2-3 cm/s) and its
// pelvis facing as created (within 0.02 rad of yaw).
static int test_character_stands_still(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = ww_AwakeFigure(context, NULL);
	ENSURE(w);
	int32_t feet[2] = { wwCharacter_GetBody(w, 0, WW_CHAR_FOOT_R), wwCharacter_GetBody(w, 0, WW_CHAR_FOOT_L) };
	wwVec3 start[2];
	double settled = 0.0, worst = 0.0;
	for (int t = 0; t < 600; ++t)
	{
		wwPhysWorld_Step(w);
		double v = ww_FastestBody(w);
		if (t == 119)
			for (int k = 0; k < 2; ++k)
				start[k] = wwPhysWorld_GetBody(w, feet[k]).position;
		if (t >= 120)
			worst = v > worst ? v : worst;
		if (v >= 0.01)
			settled = (t + 1) / 60.0;
	}
	double slid = 0.0;
	for (int k = 0; k < 2; ++k)
	{
		double d = ww_Dist(wwPhysWorld_GetBody(w, feet[k]).position, start[k]);
		slid = d > slid ? d : slid;
	}
	wwQuat q = wwCharacter_GetPelvis(w, 0).rotation;
	double yaw = atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
	printf(
		"  standing, no targets: under 1 cm/s from %.2f s, fastest body %.4f m/s in 2-10 s, feet moved %.4f m since, yaw %.4f\n",
		settled, worst, slid, yaw);
	ENSURE(settled <= 2.0);
	ENSURE(worst < 0.01);
	ENSURE(slid < 0.02);
	ENSURE(fabs(yaw) < 0.02);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// A standing figure at rest falls asleep (within 3 s) and stays put with its velocities
// zero while the ticks go on; a new target wakes it and it moves again. With sleep off
// (wwPhysWorldDef.sleep) it stays awake.
static int test_character_sleeps(void)
{
	wwContext* context = ww_TestContext();
	for (int on = 0; on < 2; ++on)
	{
		wwPhysWorldDef def = wwDefaultPhysWorldDef();
		def.sleep = on == 1;
		wwPhysWorld* w = wwCreatePhysWorld(context, &def);
		wwCharacterDef cd = wwDefaultCharacterDef();
		ENSURE(wwCreateCharacter(w, &cd) == 0);
		double asleepAt = -1.0;
		for (int t = 0; t < 180 && asleepAt < 0.0; ++t)
		{
			wwPhysWorld_Step(w);
			if (wwCharacter_IsAsleep(w, 0))
				asleepAt = (t + 1) / 60.0;
		}
		if (!on)
		{
			ENSURE(asleepAt < 0.0);
			wwDestroyPhysWorld(w);
			continue;
		}
		ENSURE(asleepAt > 0.0);
		wwVec3 head = wwPhysWorld_GetBody(w, wwCharacter_GetBody(w, 0, WW_CHAR_HEAD)).position;
		for (int t = 0; t < 120; ++t)
			wwPhysWorld_Step(w);
		ENSURE(wwCharacter_IsAsleep(w, 0));
		ENSURE(ww_FastestBody(w) == 0.0);
		ENSURE(ww_Dist(wwPhysWorld_GetBody(w, wwCharacter_GetBody(w, 0, WW_CHAR_HEAD)).position, head) == 0.0);
		wwCharacter_SetTarget(w, 0, WW_TARGET_RIGHT_HAND, (wwVec3){ 0.35, -0.3, 0.25 }, true);
		ENSURE(!wwCharacter_IsAsleep(w, 0));
		for (int t = 0; t < 10; ++t)
			wwPhysWorld_Step(w);
		double moving = ww_FastestBody(w);
		printf(
			"  standing figure asleep at %.2f s; a target wakes it (fastest body %.2f m/s after 10 ticks)\n", asleepAt, moving);
		ENSURE(moving > 0.1);
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return 0;
}

// Two figures 1.5 m apart stand for 3 s (with sleep on both fall asleep), then one slashes
// at the other. The outcome with sleep on and off is alike, not the same to the bit: a
// sleeping figure's velocities are zeroed and its last half second of sub-cm/s settling
// is skipped. The struck figure's summed hit impulse agrees within 10% and its pelvis
// ends within 5 cm of the never-slept one's.
static int test_sleeping_dummy_struck(void)
{
	wwContext* context = ww_TestContext();
	double impulse[2] = { 0, 0 };
	wwVec3 pelvis[2];
	bool slept = false, woken = true; // every tick that strikes it leaves it awake
	for (int on = 0; on < 2; ++on)
	{
		wwPhysWorldDef def = wwDefaultPhysWorldDef();
		def.sleep = on == 1;
		def.bodyCapacity = 2 * WW_CHARACTER_BODY_COUNT;
		def.jointCapacity = 2 * (WW_CHARACTER_JOINT_COUNT + 1);
		wwPhysWorld* w = wwCreatePhysWorld(context, &def);
		wwCharacterDef cd = wwDefaultCharacterDef();
		ENSURE(wwCreateCharacter(w, &cd) == 0);
		cd.position.x = 1.5;
		cd.facing = PI;
		ENSURE(wwCreateCharacter(w, &cd) == 1);
		for (int t = 0; t < 180; ++t)
			wwPhysWorld_Step(w);
		if (on)
			slept = wwCharacter_IsAsleep(w, 1);
		for (int t = 0; t < 180; ++t)
		{
			wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
			wwPhysWorld_Step(w);
			int32_t count;
			const wwCharacterHit* hit = wwPhysWorld_GetHits(w, &count);
			for (int32_t i = 0; i < count; ++i)
				if (hit[i].victim == 1)
					woken = woken && !wwCharacter_IsAsleep(w, 1);
			for (int32_t i = 0; i < count; ++i)
				if (hit[i].victim == 1)
					impulse[on] += sqrt(hit[i].impulse.x * hit[i].impulse.x + hit[i].impulse.y * hit[i].impulse.y +
						hit[i].impulse.z * hit[i].impulse.z);
		}
		pelvis[on] = wwCharacter_GetPelvis(w, 1).position;
		wwDestroyPhysWorld(w);
	}
	double apart = ww_Dist(pelvis[0], pelvis[1]);
	printf("  struck figure: hit impulse %.3f N s never slept, %.3f N s slept (asleep when struck: %s); pelvis %.4f m apart\n",
		impulse[0], impulse[1], slept ? "yes" : "no", apart);
	ENSURE(slept);
	ENSURE(woken);
	ENSURE(impulse[0] > 0.1);
	ENSURE(fabs(impulse[1] - impulse[0]) < 0.1 * impulse[0]);
	ENSURE(apart < 0.05);
	wwDestroyContext(context);
	return 0;
}

// Standing in guard the figure stays up for 5 s; a weak one holding a 25 kg sword in the
// same guard topples (its pelvis falls below 0.6 m).
static int test_character_balance(void)
{
	wwContext* context = ww_TestContext();
	for (int heavy = 0; heavy < 2; ++heavy)
	{
		wwCharacterDef def = wwDefaultCharacterDef();
		if (heavy)
		{
			def.swordMass = 25.0;
			def.strength = 0.3;
		}
		wwPhysWorld* w = wwPhysScene_Crowd(context, 1, &def);
		ENSURE(w);
		double lowest = 10.0;
		for (int t = 0; t < 300; ++t)
		{
			wwPhysScene_SetSwing(w, 0, 0.0, 1.0); // the guard
			wwPhysWorld_Step(w);
			double z = wwCharacter_GetPelvis(w, 0).position.z;
			lowest = z < lowest ? z : lowest;
		}
		printf("  %s: lowest pelvis %.3f m in 5 s\n", heavy ? "weak figure, 25 kg sword" : "standing", lowest);
		if (heavy)
			ENSURE(lowest < 0.6);
		else
			ENSURE(lowest > 0.9);
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return 0;
}

// The bench slash (guard, wind up, slash down across, recover: the tip past 20 m/s)
// played for 10 s at full and at half speed: a default figure stays on its feet, its
// pelvis never below 0.7 of its standing height.
static int test_character_swing_stays_up(void)
{
	wwContext* context = ww_TestContext();
	const double speeds[2] = { 1.0, 0.5 };
	for (int k = 0; k < 2; ++k)
	{
		wwPhysWorld* w = wwPhysScene_Crowd(context, 1, NULL);
		ENSURE(w);
		double standing = wwCharacter_GetPelvis(w, 0).position.z, lowest = standing;
		for (int t = 0; t < 600; ++t)
		{
			wwPhysScene_SetSwing(w, 0, t / 60.0, speeds[k]);
			wwPhysWorld_Step(w);
			double z = wwCharacter_GetPelvis(w, 0).position.z;
			lowest = z < lowest ? z : lowest;
		}
		printf("  slash at %.1fx for 10 s: lowest pelvis %.3f m of %.3f standing (%.2f)\n", speeds[k], lowest, standing,
			lowest / standing);
		ENSURE(lowest > 0.7 * standing);
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return 0;
}

static wwVec3 ww_CharacterMomentum(const wwPhysWorld* w, int32_t character)
{
	wwVec3 p = { 0, 0, 0 };
	for (int part = 0; part < WW_CHARACTER_BODY_COUNT; ++part)
	{
		int32_t b = wwCharacter_GetBody(w, character, (wwCharacterPart)part);
		wwBodyState s = wwPhysWorld_GetBody(w, b);
		double m = wwPhysWorld_GetBodyMass(w, b);
		p.x += m * s.linearVelocity.x;
		p.y += m * s.linearVelocity.y;
		p.z += m * s.linearVelocity.z;
	}
	return p;
}

static bool ww_Owns(const wwPhysWorld* w, int32_t character, int32_t body)
{
	return body >= wwCharacter_GetBody(w, character, WW_CHAR_PELVIS) && body <= wwCharacter_GetBody(w, character, WW_CHAR_SWORD);
}

// Two floating figures (no gravity, no floor): one swings at the other. Joints and
// drives are internal, so the victim's momentum changes only by the contact impulses
// the core reports: each tick their sum on its bodies equals its change of momentum,
// and the sword's hits are among them.
static int test_hit_impulse(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = wwPhysScene_Duel(context, false);
	ENSURE(w);
	int hits = 0;
	double worst = 0.0, total = 0.0;
	wwVec3 before = ww_CharacterMomentum(w, 1);
	for (int t = 0; t < 180; ++t)
	{
		wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
		wwPhysWorld_Step(w);
		wwVec3 after = ww_CharacterMomentum(w, 1);
		int32_t count;
		const wwBodyContact* contact = wwPhysWorld_GetContacts(w, &count);
		wwVec3 sum = { 0, 0, 0 };
		for (int32_t i = 0; i < count; ++i)
		{
			double sign = ww_Owns(w, 1, contact[i].bodyB) ? 1.0 : (ww_Owns(w, 1, contact[i].bodyA) ? -1.0 : 0.0);
			sum.x += sign * contact[i].impulse.x;
			sum.y += sign * contact[i].impulse.y;
			sum.z += sign * contact[i].impulse.z;
		}
		const wwCharacterHit* hit = wwPhysWorld_GetHits(w, &count);
		for (int32_t i = 0; i < count; ++i)
			if (hit[i].attacker == 0 && hit[i].victim == 1)
			{
				hits++;
				total += sqrt(hit[i].impulse.x * hit[i].impulse.x + hit[i].impulse.y * hit[i].impulse.y +
					hit[i].impulse.z * hit[i].impulse.z);
			}
		wwVec3 dp = { after.x - before.x, after.y - before.y, after.z - before.z };
		double err = ww_Dist(dp, sum);
		worst = err > worst ? err : worst;
		before = after;
	}
	printf("  hits: %d by the swinging sword, %.3f N s in all; largest |dp - reported impulses| %.3g N s\n", hits, total, worst);
	ENSURE(hits > 0);
	ENSURE(total > 0.1);
	ENSURE(worst < 1e-9 * (1.0 + total));
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// Snapshot mid-move, run on, restore, run on again: the same hash; bad snapshots are
// refused with the offset of the first bad field and leave the world unchanged.
static int test_snapshot_replay(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorld* w = wwPhysScene_Duel(context, true);
	ENSURE(w);
	for (int t = 0; t < 50; ++t)
	{
		wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
		wwPhysWorld_Step(w);
	}
	size_t size = wwPhysWorld_GetSnapshotSize(w);
	uint8_t* snap = malloc(size);
	ENSURE(snap && wwPhysWorld_Snapshot(w, snap, size) == size);
	ENSURE(wwPhysWorld_Snapshot(w, snap, size - 1) == 0);
	uint64_t atSnap = wwPhysWorld_Hash(w);
	for (int t = 50; t < 100; ++t)
	{
		wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
		wwPhysWorld_Step(w);
	}
	uint64_t first = wwPhysWorld_Hash(w);
	size_t at = 0;
	ENSURE_EQ_INT(wwPhysWorld_Restore(w, snap, size, &at), WW_PHYS_RESTORE_OK);
	ENSURE(wwPhysWorld_Hash(w) == atSnap);
	for (int t = 50; t < 100; ++t)
	{
		wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
		wwPhysWorld_Step(w);
	}
	ENSURE(wwPhysWorld_Hash(w) == first);
	// Bad input.
	ENSURE_EQ_INT(wwPhysWorld_Restore(w, snap, size - 8, &at), WW_PHYS_RESTORE_TRUNCATED);
	uint8_t* bad = malloc(size);
	memcpy(bad, snap, size);
	bad[0] ^= 1;
	ENSURE_EQ_INT(wwPhysWorld_Restore(w, bad, size, &at), WW_PHYS_RESTORE_BAD_MAGIC);
	memcpy(bad, snap, size);
	double nan = NAN;
	memcpy(bad + 40 + 8 * 100, &nan, 8);
	ENSURE_EQ_INT(wwPhysWorld_Restore(w, bad, size, &at), WW_PHYS_RESTORE_BAD_VALUE);
	ENSURE_EQ_INT(at, 40 + 8 * 100);
	memcpy(bad, snap, size);
	bad[8] ^= 1; // body count
	ENSURE_EQ_INT(wwPhysWorld_Restore(w, bad, size, &at), WW_PHYS_RESTORE_SHAPE_MISMATCH);
	ENSURE(wwPhysWorld_Hash(w) == first);
	free(bad);
	free(snap);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// Bad definitions are refused, not trapped on.
static int test_bad_definitions(void)
{
	wwContext* context = ww_TestContext();
	wwPhysWorldDef wd = wwDefaultPhysWorldDef();
	wd.substeps = 0;
	ENSURE(wwCreatePhysWorld(context, &wd) == NULL);
	wwPhysWorld* w = ww_World(context, true);
	wwBodyDef bd = wwDefaultBodyDef();
	bd.mass = -1.0;
	ENSURE(wwPhysWorld_CreateBody(w, &bd) == -1);
	bd = wwDefaultBodyDef();
	bd.position.x = NAN;
	ENSURE(wwPhysWorld_CreateBody(w, &bd) == -1);
	bd = wwDefaultBodyDef();
	int32_t a = wwPhysWorld_CreateBody(w, &bd);
	ENSURE(a == 0);
	wwJointDef jd = wwDefaultJointDef();
	jd.bodyA = 0;
	jd.bodyB = 0;
	ENSURE(wwPhysWorld_CreateJoint(w, &jd) == -1);
	jd.bodyB = 7;
	ENSURE(wwPhysWorld_CreateJoint(w, &jd) == -1);
	wwCharacterDef cd = wwDefaultCharacterDef();
	cd.height = 0.0;
	ENSURE(wwCreateCharacter(w, &cd) == -1);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return 0;
}

// A world's characters step with its tick and ride in its snapshot: a world snapshot
// taken mid-move, restored, replays to the same world hash; a world that never had a
// character hashes as one without the part (no section, no words).
static int test_world_part(void)
{
	wwContext* context = ww_TestContext();
	size_t size;
	uint8_t* blob = wwSceneTwoRooms(&size);
	wwLevelDef ld = wwDefaultLevelDef();
	ld.blob = blob;
	ld.size = size;
	wwLoadResult r;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(context, &ld, &r);
	wwWorldId plain = wwCreateWorld(context, &wd), world = wwCreateWorld(context, &wd);
	ENSURE(wwWorld_GetPhysics(context, world) == NULL);
	for (int t = 0; t < 5; ++t)
	{
		wwWorld_Step(context, plain);
		wwWorld_Step(context, world);
	}
	ENSURE(wwWorld_Hash(context, plain) == wwWorld_Hash(context, world));
	ENSURE(wwWorld_GetSnapshotSize(context, plain) == wwWorld_GetSnapshotSize(context, world));
	wwCharacterDef cd = wwDefaultCharacterDef();
	ENSURE(wwWorld_CreateCharacter(context, world, &cd) == 0);
	cd.position.x = 1.5;
	cd.facing = PI;
	ENSURE(wwWorld_CreateCharacter(context, world, &cd) == 1);
	wwPhysWorld* phys = wwWorld_GetPhysics(context, world);
	ENSURE(phys && wwPhysWorld_GetCharacterCount(phys) == 2);
	ENSURE(wwWorld_Hash(context, plain) != wwWorld_Hash(context, world));
	uint8_t* snap = NULL;
	size_t snapSize = 0;
	uint64_t first = 0;
	for (int t = 0; t < 60; ++t)
	{
		if (t == 30)
		{
			snapSize = wwWorld_GetSnapshotSize(context, world);
			snap = malloc(snapSize);
			ENSURE(snap && wwWorld_Snapshot(context, world, snap, snapSize) == snapSize);
		}
		wwPhysScene_SetSwing(wwWorld_GetPhysics(context, world), 0, t / 60.0, 1.0);
		wwWorld_Step(context, world);
	}
	first = wwWorld_Hash(context, world);
	ENSURE(wwPhysWorld_GetTick(wwWorld_GetPhysics(context, world)) == 60);
	ENSURE_EQ_INT(wwWorld_Restore(context, world, snap, snapSize), WW_RESTORE_OK);
	ENSURE(wwPhysWorld_GetTick(wwWorld_GetPhysics(context, world)) == 30);
	for (int t = 30; t < 60; ++t)
	{
		wwPhysScene_SetSwing(wwWorld_GetPhysics(context, world), 0, t / 60.0, 1.0);
		wwWorld_Step(context, world);
	}
	ENSURE(wwWorld_Hash(context, world) == first);
	free(snap);
	free(blob);
	wwDestroyContext(context);
	return 0;
}

int test_physics(void)
{
	RUN_TEST(test_pendulum_period);
	RUN_TEST(test_free_body_energy);
	RUN_TEST(test_symmetric_top);
	RUN_TEST(test_limit_far_and_fast);
	RUN_TEST(test_joint_drift_and_limits);
	RUN_TEST(test_drive_budget);
	RUN_TEST(test_character_reach);
	RUN_TEST(test_character_comes_to_rest);
	RUN_TEST(test_character_stands_still);
	RUN_TEST(test_character_sleeps);
	RUN_TEST(test_sleeping_dummy_struck);
	RUN_TEST(test_character_balance);
	RUN_TEST(test_character_swing_stays_up);
	RUN_TEST(test_hit_impulse);
	RUN_TEST(test_snapshot_replay);
	RUN_TEST(test_bad_definitions);
	RUN_TEST(test_world_part);
	return 0;
}
