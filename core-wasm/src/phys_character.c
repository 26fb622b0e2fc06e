// The swordsman: 16 bodies and a sword, built in the bind pose; targets to an intended
// pose by two-bone IK; the balance controller.
//
// Every joint's drive pulls toward a relative rotation computed here before each tick.
// Proportions follow common anthropometric tables (segment lengths as fractions of the
// height, masses as fractions of the body mass); torque budgets are those of an adult
// of 75 kg and 1.8 m, scaled by strength * mass/75 * height/1.8.
#include "phys_core.h"

#define WW_PI 3.14159265358979323846

wwCharacterDef wwDefaultCharacterDef(void)
{
	wwCharacterDef def;
	memset(&def, 0, sizeof(def));
	def.height = 1.8;
	def.mass = 75.0;
	def.strength = 1.0;
	def.swordMass = 1.4;
	def.swordLength = 1.0;
	def.driveHertz = 6.0;
	def.driveDampingRatio = 1.0;
	def.friction = 0.9;
	def.balance = true;
	return def;
}

// ---- the body plan (metres for a 1.8 m figure, the character frame: x forward, y left) ----

typedef struct wwPartPlan
{
	wwShapeType shape;
	double a, b, c; // capsule: radius, full length (ends included), -; box: half sizes
	wwVec3 centre;
	double massFraction;
} wwPartPlan;

// Right side at y < 0. Limb capsules hang along z.
static const wwPartPlan ww_plan[WW_CHARACTER_BODY_COUNT - 1] = {
	[WW_CHAR_PELVIS] = { WW_SHAPE_BOX, 0.10, 0.15, 0.08, { 0.0, 0.0, 1.00 }, 0.142 },
	[WW_CHAR_SPINE] = { WW_SHAPE_CAPSULE, 0.09, 0.26, 0, { 0.0, 0.0, 1.17 }, 0.139 },
	[WW_CHAR_CHEST] = { WW_SHAPE_BOX, 0.11, 0.17, 0.12, { 0.0, 0.0, 1.38 }, 0.216 },
	[WW_CHAR_HEAD] = { WW_SHAPE_CAPSULE, 0.10, 0.26, 0, { 0.0, 0.0, 1.64 }, 0.081 },
	[WW_CHAR_UPPER_ARM_R] = { WW_SHAPE_CAPSULE, 0.045, 0.335, 0, { 0.0, -0.20, 1.3025 }, 0.028 },
	[WW_CHAR_FOREARM_R] = { WW_SHAPE_CAPSULE, 0.04, 0.263, 0, { 0.0, -0.20, 1.0035 }, 0.016 },
	[WW_CHAR_HAND_R] = { WW_SHAPE_BOX, 0.04, 0.025, 0.08, { 0.0, -0.20, 0.792 }, 0.006 },
	[WW_CHAR_UPPER_ARM_L] = { WW_SHAPE_CAPSULE, 0.045, 0.335, 0, { 0.0, 0.20, 1.3025 }, 0.028 },
	[WW_CHAR_FOREARM_L] = { WW_SHAPE_CAPSULE, 0.04, 0.263, 0, { 0.0, 0.20, 1.0035 }, 0.016 },
	[WW_CHAR_HAND_L] = { WW_SHAPE_BOX, 0.04, 0.025, 0.08, { 0.0, 0.20, 0.792 }, 0.006 },
	[WW_CHAR_THIGH_R] = { WW_SHAPE_CAPSULE, 0.07, 0.44, 0, { 0.0, -0.09, 0.734 }, 0.100 },
	[WW_CHAR_SHIN_R] = { WW_SHAPE_CAPSULE, 0.05, 0.443, 0, { 0.0, -0.09, 0.2915 }, 0.0465 },
	[WW_CHAR_FOOT_R] = { WW_SHAPE_BOX, 0.13, 0.05, 0.035, { 0.05, -0.09, 0.035 }, 0.0145 },
	[WW_CHAR_THIGH_L] = { WW_SHAPE_CAPSULE, 0.07, 0.44, 0, { 0.0, 0.09, 0.734 }, 0.100 },
	[WW_CHAR_SHIN_L] = { WW_SHAPE_CAPSULE, 0.05, 0.443, 0, { 0.0, 0.09, 0.2915 }, 0.0465 },
	[WW_CHAR_FOOT_L] = { WW_SHAPE_BOX, 0.13, 0.05, 0.035, { 0.05, 0.09, 0.035 }, 0.0145 },
};

typedef struct wwJointPlan
{
	wwJointType type;
	wwCharacterPart a, b;
	wwVec3 anchor;
	wwVec3 boneDir; // frame B's x axis: the bone (ball) or the hinge axis
	wwVec3 coneDir; // frame A's x axis: the cone's centre (ball; zero = boneDir)
	double cone, twistLower, twistUpper;
	double torque; // N m for 75 kg, 1.8 m, strength 1
} wwJointPlan;

#define WW_UP { 0, 0, 1 }
#define WW_DOWN { 0, 0, -1 }

static const wwJointPlan ww_joints[WW_CHARACTER_JOINT_COUNT] = {
	[WW_CHARJ_SPINE] = { WW_JOINT_BALL, WW_CHAR_PELVIS, WW_CHAR_SPINE, { 0, 0, 1.08 }, WW_UP, { 0 }, 0.45, -0.4, 0.4, 300 },
	[WW_CHARJ_CHEST] = { WW_JOINT_BALL, WW_CHAR_SPINE, WW_CHAR_CHEST, { 0, 0, 1.26 }, WW_UP, { 0 }, 0.35, -0.35, 0.35, 300 },
	[WW_CHARJ_NECK] = { WW_JOINT_BALL, WW_CHAR_CHEST, WW_CHAR_HEAD, { 0, 0, 1.50 }, WW_UP, { 0 }, 0.6, -1.0, 1.0, 50 },
	[WW_CHARJ_SHOULDER_R] = { WW_JOINT_BALL, WW_CHAR_CHEST, WW_CHAR_UPPER_ARM_R, { 0, -0.20, 1.47 }, WW_DOWN, { 0.5, -0.85, 0 },
		1.85, -1.3, 1.3, 140 },
	[WW_CHARJ_ELBOW_R] = { WW_JOINT_HINGE, WW_CHAR_UPPER_ARM_R, WW_CHAR_FOREARM_R, { 0, -0.20, 1.135 }, { 0, -1, 0 }, { 0 }, 0,
		0.0, 2.6, 90 },
	[WW_CHARJ_WRIST_R] = { WW_JOINT_BALL, WW_CHAR_FOREARM_R, WW_CHAR_HAND_R, { 0, -0.20, 0.872 }, WW_DOWN, { 0 }, 1.6, -1.3, 1.3,
		40 },
	[WW_CHARJ_SHOULDER_L] = { WW_JOINT_BALL, WW_CHAR_CHEST, WW_CHAR_UPPER_ARM_L, { 0, 0.20, 1.47 }, WW_DOWN, { 0.5, 0.85, 0 },
		1.85, -1.3, 1.3, 140 },
	[WW_CHARJ_ELBOW_L] = { WW_JOINT_HINGE, WW_CHAR_UPPER_ARM_L, WW_CHAR_FOREARM_L, { 0, 0.20, 1.135 }, { 0, -1, 0 }, { 0 }, 0,
		0.0, 2.6, 90 },
	[WW_CHARJ_WRIST_L] = { WW_JOINT_BALL, WW_CHAR_FOREARM_L, WW_CHAR_HAND_L, { 0, 0.20, 0.872 }, WW_DOWN, { 0 }, 1.6, -1.3, 1.3,
		40 },
	[WW_CHARJ_HIP_R] = { WW_JOINT_BALL, WW_CHAR_PELVIS, WW_CHAR_THIGH_R, { 0, -0.09, 0.954 }, WW_DOWN, { 0.6, -0.1, -0.8 }, 1.4,
		-0.6, 0.6, 300 },
	[WW_CHARJ_KNEE_R] = { WW_JOINT_HINGE, WW_CHAR_THIGH_R, WW_CHAR_SHIN_R, { 0, -0.09, 0.513 }, { 0, 1, 0 }, { 0 }, 0, 0.0, 2.5,
		300 },
	// The ankles: 60 N m, about what a 26 cm foot under half the body's weight holds before
	// it tips onto heel or toe; stronger ankles only rock the feet, which then walk away.
	[WW_CHARJ_ANKLE_R] = { WW_JOINT_BALL, WW_CHAR_SHIN_R, WW_CHAR_FOOT_R, { 0, -0.09, 0.07 }, WW_DOWN, { 0 }, 0.6, -0.3, 0.3,
		60 },
	[WW_CHARJ_HIP_L] = { WW_JOINT_BALL, WW_CHAR_PELVIS, WW_CHAR_THIGH_L, { 0, 0.09, 0.954 }, WW_DOWN, { 0.6, 0.1, -0.8 }, 1.4,
		-0.6, 0.6, 300 },
	[WW_CHARJ_KNEE_L] = { WW_JOINT_HINGE, WW_CHAR_THIGH_L, WW_CHAR_SHIN_L, { 0, 0.09, 0.513 }, { 0, 1, 0 }, { 0 }, 0, 0.0, 2.5,
		300 },
	[WW_CHARJ_ANKLE_L] = { WW_JOINT_BALL, WW_CHAR_SHIN_L, WW_CHAR_FOOT_L, { 0, 0.09, 0.07 }, WW_DOWN, { 0 }, 0.6, -0.3, 0.3, 60 },
};

#define WW_GRIP_FORCE 600.0 // N: the off hand's hold on the pommel (strength 1)

// The sword along its local z: pommel at -0.3 L from the centre of mass, the grip at
// -0.2 L, the tip at +0.7 L (the balance point a hand's width past the guard).
static wwVec3 ww_SwordPoint(double length, double fromPommel)
{
	return ww_V3(0.0, 0.0, (fromPommel - 0.3) * length);
}

// The rotation taking unit vector `from` to unit vector `to` by the shortest arc.
static wwQuat ww_QuatBetween(wwVec3 from, wwVec3 to)
{
	wwVec3 c = ww_Cross3(from, to);
	double d = ww_Dot3(from, to);
	if (d < -0.999999)
	{
		wwVec3 axis = ww_Normalize3(ww_Cross3(from, fabs(from.x) < 0.9 ? ww_V3(1, 0, 0) : ww_V3(0, 1, 0)));
		return (wwQuat){ axis.x, axis.y, axis.z, 0.0 };
	}
	return wwQuatNormalize((wwQuat){ c.x, c.y, c.z, 1.0 + d });
}

// A frame whose x axis is `x` (any twist: the y axis is the cleanest perpendicular).
static wwQuat ww_FrameAlong(wwVec3 x)
{
	x = ww_Normalize3(x);
	wwVec3 ref = fabs(x.z) < 0.9 ? ww_V3(0, 0, 1) : ww_V3(1, 0, 0);
	wwVec3 z = ww_Normalize3(ww_Cross3(x, ref));
	wwVec3 y = ww_Cross3(z, x);
	return wwQuatFromBasis(x, y, z);
}

static bool ww_ValidCharacterDef(const wwCharacterDef* d)
{
	double numbers[] = { d->position.x, d->position.y, d->position.z, d->facing, d->height, d->mass, d->strength, d->swordMass,
		d->swordLength, d->floorHeight, d->driveHertz, d->driveDampingRatio, d->friction };
	for (size_t i = 0; i < sizeof(numbers) / sizeof(numbers[0]); ++i)
		if (!isfinite(numbers[i]))
			return false;
	return d->height >= 0.3 && d->height <= 10.0 && d->mass > 0.0 && d->strength > 0.0 && d->swordMass > 0.0 &&
		d->swordLength > 0.1 && d->driveHertz > 0.0 && d->driveDampingRatio >= 0.0 && d->friction >= 0.0;
}

// The inertia a joint's drive moves, about its anchor, averaged over directions: for
// the legs (feet planted) the whole body above the joint, for the rest the reduced
// inertia of the two sides (I_A I_B / (I_A + I_B), what a free pair feels).
static double ww_DriveInertia(const wwPhysWorld* w, const wwPhysCharacter* c, int32_t joint, wwVec3 anchor)
{
	int32_t parent[WW_CHARACTER_BODY_COUNT];
	parent[WW_CHAR_PELVIS] = -1;
	for (int32_t i = 0; i < WW_CHARACTER_JOINT_COUNT; ++i)
		parent[ww_joints[i].b] = ww_joints[i].a;
	parent[WW_CHAR_SWORD] = WW_CHAR_HAND_R;
	double sides[2] = { 0.0, 0.0 }; // A side, B side
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		int32_t x = i;
		while (x >= 0 && x != (int32_t)ww_joints[joint].b)
			x = parent[x];
		const wwPhysBody* b = w->bodies + c->firstBody + i;
		if (b->invMass == 0.0)
			continue; // attached: in its parent's mass
		wwVec3 d = ww_Sub3(b->p, anchor);
		double m = 1.0 / b->invMass;
		sides[x >= 0 ? 1 : 0] += (b->inertia.x + b->inertia.y + b->inertia.z) / 3.0 + 2.0 / 3.0 * m * ww_Dot3(d, d);
	}
	if (joint >= WW_CHARJ_HIP_R && joint <= WW_CHARJ_ANKLE_L)
		return sides[0];
	return sides[0] * sides[1] / (sides[0] + sides[1]);
}

// The stance: each leg turned outward about its hip by this much (rad), the feet about
// shoulder-width apart. Side by side under the hips (0.18 m) the swing's sideways and
// turning pushes walked the feet off in a few swings; this wider base holds them.
#define WW_STANCE_SPREAD 0.08

// A leg's rotation from the bind pose into the stance, in the character frame (right
// leg: outward is -y).
static wwQuat ww_StanceTilt(int side)
{
	return wwQuatFromAxisAngle(ww_V3(1, 0, 0), side == 0 ? -WW_STANCE_SPREAD : WW_STANCE_SPREAD);
}

// Turns each leg from the bind pose into the stance about its hip (the feet stay flat),
// then lowers the whole figure until the feet stand on the floor again.
static void ww_TakeStance(wwPhysWorld* w, const wwPhysCharacter* c, wwVec3 origin, double k)
{
	double drop = 0.0;
	for (int side = 0; side < 2; ++side)
	{
		int hip = side == 0 ? WW_CHARJ_HIP_R : WW_CHARJ_HIP_L;
		wwVec3 hipAt = ww_Add3(origin, wwQuatRotate(c->facing, ww_Scale3(k, ww_joints[hip].anchor)));
		wwVec3 ankleAt = ww_Add3(origin, wwQuatRotate(c->facing, ww_Scale3(k, ww_joints[hip + 2].anchor)));
		wwQuat turn = wwQuatMul(wwQuatMul(c->facing, ww_StanceTilt(side)), wwQuatConj(c->facing));
		wwVec3 ankleNow = ww_Add3(hipAt, wwQuatRotate(turn, ww_Sub3(ankleAt, hipAt)));
		for (int part = 0; part < 3; ++part)
		{
			int32_t id = c->firstBody + ww_joints[hip + part].b;
			wwBodyState st = wwPhysWorld_GetBody(w, id);
			if (part < 2)
			{
				st.position = ww_Add3(hipAt, wwQuatRotate(turn, ww_Sub3(st.position, hipAt)));
				st.rotation = wwQuatMul(turn, st.rotation);
			}
			else
				st.position = ww_Add3(st.position, ww_Sub3(ankleNow, ankleAt));
			wwPhysWorld_SetBody(w, id, &st);
		}
		double lift = ankleNow.z - ankleAt.z;
		drop = lift > drop ? lift : drop;
	}
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		wwBodyState st = wwPhysWorld_GetBody(w, c->firstBody + i);
		st.position.z -= drop;
		wwPhysWorld_SetBody(w, c->firstBody + i, &st);
	}
}

// The feet turn as if this many times their inertia. A foot is about a fiftieth of the
// body it carries: the ankle's drive and the floor's rows, solved against it one after
// the other, pass the body's weight and the drive's torque on through its small inertia
// so slowly that a standing figure sagged back on its ankles and rocked on its heels,
// never coming to rest. Scaled, the foot still tips when the ankle's torque exceeds
// what its length holds.
#define WW_FOOT_INERTIA 20.0

// The hips' targets: this share holds the pelvis upright at its facing whatever the
// thighs do (a PD on the pelvis), the rest holds each thigh in its stance relative to the
// pelvis (leaned with the shins). Holding the pelvis alone leaves the legs free to turn
// and spread under it: a standing figure's feet walked apart and round at a few cm/s
// until a hip reached its limit.
#define WW_HIP_HOLD 0.5

static double ww_TorqueScale(const wwCharacterDef* d)
{
	return d->strength * (d->mass / 75.0) * (d->height / 1.8);
}

int32_t wwCreateCharacter(wwPhysWorld* w, const wwCharacterDef* def)
{
	if (!w || !def || !ww_ValidCharacterDef(def) || w->characterCount >= w->characterCapacity)
		return -1;
	int32_t joints = WW_CHARACTER_JOINT_COUNT + (def->twoHanded ? 1 : 0);
	if (w->bodyCount + WW_CHARACTER_BODY_COUNT > w->def.bodyCapacity || w->jointCount + joints > w->def.jointCapacity)
		return -1;
	int32_t index = w->characterCount;
	wwPhysCharacter* c = w->characters + index;
	memset(c, 0, sizeof(*c));
	c->def = *def;
	if (c->def.group == 0)
		c->def.group = 0x80000000u | (uint32_t)index;
	c->firstBody = w->bodyCount;
	c->firstJoint = w->jointCount;
	c->jointCount = joints;
	c->facing = wwQuatFromAxisAngle(ww_V3(0, 0, 1), def->facing);
	double k = def->height / 1.8;
	// Character frame to world.
	wwVec3 origin = ww_V3(def->position.x, def->position.y, def->floorHeight);
#define WW_TO_WORLD(v) ww_Add3(origin, wwQuatRotate(c->facing, ww_Scale3(k, (v))))
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		wwBodyDef bd = wwDefaultBodyDef();
		bd.friction = def->friction;
		bd.group = c->def.group;
		bd.floorHeight = def->floorHeight;
		bd.rotation = c->facing;
		wwVec3 centre;
		if (i == WW_CHAR_SWORD)
		{
			double L = def->swordLength;
			bd.mass = def->swordMass;
			bd.shape.type = WW_SHAPE_CAPSULE;
			bd.shape.radius = 0.02;
			bd.shape.halfLength = 0.5 * L - 0.02;
			bd.shape.offset = ww_V3(0.0, 0.0, 0.2 * L);
			// Local z points forward: the blade held out in front.
			bd.rotation = wwQuatMul(c->facing, wwQuatFromAxisAngle(ww_V3(0, 1, 0), 0.5 * WW_PI));
			wwVec3 grip = ww_plan[WW_CHAR_HAND_R].centre;
			centre = ww_Add3(WW_TO_WORLD(grip), wwQuatRotate(bd.rotation, ww_Scale3(-1.0, ww_SwordPoint(L, 0.1))));
			c->swordGripLocal = ww_SwordPoint(L, 0.1);
			c->swordTipLocal = ww_SwordPoint(L, 1.0);
			c->swordPommelLocal = ww_SwordPoint(L, 0.02);
		}
		else
		{
			const wwPartPlan* p = ww_plan + i;
			bd.mass = p->massFraction * def->mass;
			bd.shape.type = p->shape;
			if (p->shape == WW_SHAPE_CAPSULE)
			{
				bd.shape.radius = p->a * k;
				bd.shape.halfLength = 0.5 * p->b * k - bd.shape.radius;
			}
			else
				bd.shape.halfExtents = ww_V3(p->a * k, p->b * k, p->c * k);
			centre = WW_TO_WORLD(p->centre);
		}
		bd.position = centre;
		int32_t id = wwPhysWorld_CreateBody(w, &bd);
		WW_ASSERT(w->context, id == c->firstBody + i);
		w->bodies[id].character = index;
		if (i == WW_CHAR_FOOT_R || i == WW_CHAR_FOOT_L)
		{
			wwPhysBody* fb = w->bodies + id; // see WW_FOOT_INERTIA
			fb->inertia = ww_Scale3(WW_FOOT_INERTIA, fb->inertia);
			fb->invInertia = ww_Scale3(1.0 / WW_FOOT_INERTIA, fb->invInertia);
			fb->invIw = ww_RotateDiag(fb->q, fb->invInertia);
		}
		w->bodies[id].part = i;
		c->totalMass += bd.mass;
	}
	// The sword hand holds the grip rigidly: hand and sword are one rigid body.
	bool attached = wwPhysWorld_AttachBody(w, c->firstBody + WW_CHAR_SWORD, c->firstBody + WW_CHAR_HAND_R);
	WW_ASSERT(w->context, attached);
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
		c->bindLocal[i] = wwQuatRotate(wwQuatConj(c->facing), ww_Sub3(w->bodies[c->firstBody + i].p, w->bodies[c->firstBody].p));
	double torque = ww_TorqueScale(def);
	for (int32_t i = 0; i < WW_CHARACTER_JOINT_COUNT; ++i)
	{
		const wwJointPlan* p = ww_joints + i;
		wwJointDef jd = wwDefaultJointDef();
		jd.type = p->type;
		jd.bodyA = c->firstBody + p->a;
		jd.bodyB = c->firstBody + p->b;
		jd.anchor = WW_TO_WORLD(p->anchor);
		wwQuat frameB = ww_FrameAlong(p->boneDir);
		wwQuat frameA = frameB;
		if (p->coneDir.x != 0.0 || p->coneDir.y != 0.0 || p->coneDir.z != 0.0)
			frameA = wwQuatMul(ww_QuatBetween(ww_Normalize3(p->boneDir), ww_Normalize3(p->coneDir)), frameB);
		jd.frameA = wwQuatMul(c->facing, frameA);
		jd.frameB = wwQuatMul(c->facing, frameB);
		jd.enableLimits = true;
		jd.coneAngle = p->cone;
		jd.twistLower = p->twistLower;
		jd.twistUpper = p->twistUpper;
		jd.enableDrive = true;
		jd.driveHertz = def->driveHertz;
		jd.driveDampingRatio = def->driveDampingRatio;
		jd.maxTorque = p->torque * torque;
		jd.driveInertia = ww_DriveInertia(w, c, i, jd.anchor);
		int32_t id = wwPhysWorld_CreateJoint(w, &jd);
		WW_ASSERT(w->context, id == c->firstJoint + i);
	}
	ww_TakeStance(w, c, origin, k);
	if (def->twoHanded)
	{
		// The off hand grips the pommel with a finite force; the IK brings it there.
		wwJointDef jd = wwDefaultJointDef();
		jd.type = WW_JOINT_BALL;
		jd.bodyA = c->firstBody + WW_CHAR_HAND_L;
		jd.bodyB = c->firstBody + WW_CHAR_SWORD;
		jd.anchor = w->bodies[jd.bodyA].p;
		jd.maxForce = WW_GRIP_FORCE * torque;
		int32_t id = wwPhysWorld_CreateJoint(w, &jd);
		WW_ASSERT(w->context, id == c->firstJoint + WW_CHARJ_GRIP_L);
		const wwPhysBody* sword = w->bodies + c->firstBody + WW_CHAR_SWORD;
		w->joints[id].localA =
			wwQuatRotate(wwQuatConj(w->bodies[jd.bodyA].q), ww_Sub3(w->bodies[jd.bodyA].p, w->bodies[jd.bodyA].p));
		w->joints[id].localB = ww_Add3(sword->attachP, wwQuatRotate(sword->attachQ, c->swordPommelLocal));
	}
	// IK lengths and joint points in the pelvis frame.
	const wwVec3 pelvis = ww_plan[WW_CHAR_PELVIS].centre;
	for (int side = 0; side < 2; ++side)
	{
		const wwJointPlan* sh = ww_joints + (side == 0 ? WW_CHARJ_SHOULDER_R : WW_CHARJ_SHOULDER_L);
		const wwJointPlan* hip = ww_joints + (side == 0 ? WW_CHARJ_HIP_R : WW_CHARJ_HIP_L);
		c->shoulderLocal[side] = ww_Scale3(k, ww_Sub3(sh->anchor, pelvis));
		c->hipLocal[side] = ww_Scale3(k, ww_Sub3(hip->anchor, pelvis));
	}
	c->upperArm = k * (ww_joints[WW_CHARJ_SHOULDER_R].anchor.z - ww_joints[WW_CHARJ_ELBOW_R].anchor.z);
	c->foreArm = k * (ww_joints[WW_CHARJ_ELBOW_R].anchor.z - ww_joints[WW_CHARJ_WRIST_R].anchor.z);
#undef WW_TO_WORLD
	ww_ScheduleJoints(w, c->firstJoint, c->firstJoint + joints);
	w->characterCount++;
	return index;
}

static const wwPhysCharacter* ww_Character(const wwPhysWorld* w, int32_t character)
{
	return w && character >= 0 && character < w->characterCount ? w->characters + character : NULL;
}

int32_t wwPhysWorld_GetCharacterCount(const wwPhysWorld* w)
{
	return w ? w->characterCount : 0;
}

int32_t wwCharacter_GetBody(const wwPhysWorld* w, int32_t character, wwCharacterPart part)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return c && part >= 0 && part < WW_CHARACTER_BODY_COUNT ? c->firstBody + (int32_t)part : -1;
}

int32_t wwCharacter_GetJoint(const wwPhysWorld* w, int32_t character, wwCharacterJoint joint)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return c && joint >= 0 && (int32_t)joint < c->jointCount ? c->firstJoint + (int32_t)joint : -1;
}

void ww_WakeCharacter(wwPhysCharacter* c)
{
	c->asleep = false;
	c->restTicks = 0;
}

bool wwCharacter_IsAsleep(const wwPhysWorld* w, int32_t character)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return c && c->asleep;
}

void wwCharacter_SetTarget(wwPhysWorld* w, int32_t character, wwCharacterTarget target, wwVec3 point, bool active)
{
	wwPhysCharacter* c = (wwPhysCharacter*)ww_Character(w, character);
	if (!c || target < 0 || target >= WW_TARGET_COUNT || !isfinite(point.x) || !isfinite(point.y) || !isfinite(point.z))
		return;
	wwVec3 was = c->target[target];
	if (active != c->targetActive[target] || (active && (was.x != point.x || was.y != point.y || was.z != point.z)))
		ww_WakeCharacter(c);
	c->target[target] = point;
	c->targetActive[target] = active;
}

void wwCharacter_SetFloorHeight(wwPhysWorld* w, int32_t character, double height)
{
	wwPhysCharacter* c = (wwPhysCharacter*)ww_Character(w, character);
	if (!c || !isfinite(height))
		return;
	if (height != c->def.floorHeight)
		ww_WakeCharacter(c);
	c->def.floorHeight = height;
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
		w->bodies[c->firstBody + i].floorHeight = height;
}

void wwCharacter_Carry(wwPhysWorld* w, int32_t character, double dx, double dy, double turn)
{
	wwPhysCharacter* c = (wwPhysCharacter*)ww_Character(w, character);
	if (!c || !isfinite(dx) || !isfinite(dy) || !isfinite(turn))
		return;
	if (dx != 0.0 || dy != 0.0 || turn != 0.0)
		ww_WakeCharacter(c);
	wwQuat q = wwQuatFromAxisAngle(ww_V3(0, 0, 1), turn);
	wwVec3 pivot = w->bodies[c->firstBody + WW_CHAR_PELVIS].p;
	pivot.z = 0.0;
	wwVec3 shift = ww_V3(dx, dy, 0.0);
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		wwPhysBody* b = w->bodies + c->firstBody + i;
		if (b->parent >= 0)
			continue; // follows its parent (ww_UpdateAttached below)
		b->p = ww_Add3(ww_Add3(pivot, wwQuatRotate(q, ww_Sub3(b->p, pivot))), shift);
		b->q = wwQuatNormalize(wwQuatMul(q, b->q));
		b->v = wwQuatRotate(q, b->v);
		b->w = wwQuatRotate(q, b->w);
		b->invIw = ww_RotateDiag(b->q, b->invInertia);
	}
	c->facing = wwQuatNormalize(wwQuatMul(q, c->facing));
	c->def.facing += turn;
	c->def.position = ww_Add3(c->def.position, shift);
	ww_UpdateAttached(w, c->firstBody, c->firstBody + WW_CHARACTER_BODY_COUNT);
}

void wwCharacter_SetStrength(wwPhysWorld* w, int32_t character, double strength)
{
	wwPhysCharacter* c = (wwPhysCharacter*)ww_Character(w, character);
	if (c && strength > 0.0 && isfinite(strength) && strength != c->def.strength)
	{
		ww_WakeCharacter(c);
		c->def.strength = strength;
	}
}

static wwVec3 ww_BodyPoint(const wwPhysWorld* w, int32_t body, wwVec3 local)
{
	const wwPhysBody* b = w->bodies + body;
	return ww_Add3(b->p, wwQuatRotate(b->q, local));
}

wwVec3 wwCharacter_GetSwordTip(const wwPhysWorld* w, int32_t character)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return c ? ww_BodyPoint(w, c->firstBody + WW_CHAR_SWORD, c->swordTipLocal) : ww_V3(0, 0, 0);
}

wwVec3 wwCharacter_GetSwordGrip(const wwPhysWorld* w, int32_t character)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return c ? ww_BodyPoint(w, c->firstBody + WW_CHAR_SWORD, c->swordGripLocal) : ww_V3(0, 0, 0);
}

static void ww_CenterOfMass(const wwPhysWorld* w, const wwPhysCharacter* c, wwVec3* p, wwVec3* v)
{
	wwVec3 sp = { 0, 0, 0 }, sv = { 0, 0, 0 };
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		const wwPhysBody* b = w->bodies + c->firstBody + i;
		if (b->invMass == 0.0)
			continue;
		double m = 1.0 / b->invMass;
		sp = ww_MulAdd3(sp, m, b->p);
		sv = ww_MulAdd3(sv, m, b->v);
	}
	*p = ww_Scale3(1.0 / c->totalMass, sp);
	*v = ww_Scale3(1.0 / c->totalMass, sv);
}

wwVec3 wwCharacter_GetCenterOfMass(const wwPhysWorld* w, int32_t character)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	wwVec3 p = { 0, 0, 0 }, v;
	if (c)
		ww_CenterOfMass(w, c, &p, &v);
	return p;
}

wwBodyState wwCharacter_GetPelvis(const wwPhysWorld* w, int32_t character)
{
	const wwPhysCharacter* c = ww_Character(w, character);
	return wwPhysWorld_GetBody(w, c ? c->firstBody : -1);
}

double wwCharacter_GetJointEffort(const wwPhysWorld* w, int32_t character, wwCharacterJoint joint)
{
	int32_t id = wwCharacter_GetJoint(w, character, joint);
	return id >= 0 ? w->joints[id].effort : 0.0;
}

double wwCharacter_GetJointTargetExcess(const wwPhysWorld* w, int32_t character, wwCharacterJoint joint)
{
	int32_t id = wwCharacter_GetJoint(w, character, joint);
	return id >= 0 ? ww_LimitExcess(w->joints + id, w->joints[id].target) : 0.0;
}

// ---- targets to an intended pose ----

// Two-bone IK in the pelvis frame: from shoulder s toward target t with bone lengths l1,
// l2, the elbow bent toward `pole`. Gives the bone directions and the hinge axis (the
// elbow's flexion axis: flexing turns the forearm about it from the upper arm).
static void ww_TwoBone(wwVec3 s, wwVec3 t, double l1, double l2, wwVec3 pole, wwVec3* upper, wwVec3* fore, wwVec3* hinge)
{
	wwVec3 d = ww_Sub3(t, s);
	double dist = ww_Length3(d);
	wwVec3 u = dist > 1e-9 ? ww_Scale3(1.0 / dist, d) : ww_V3(0, 0, -1);
	dist = ww_ClampD(dist, fabs(l1 - l2) + 1e-4, (l1 + l2) * (1.0 - 1e-6));
	wwVec3 v = ww_Sub3(pole, ww_Scale3(ww_Dot3(pole, u), u));
	if (ww_Length3(v) < 1e-6)
		v = ww_Cross3(u, fabs(u.y) < 0.9 ? ww_V3(0, 1, 0) : ww_V3(1, 0, 0));
	v = ww_Normalize3(v);
	double cosA = ww_ClampD((l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist), -1.0, 1.0);
	double sinA = sqrt(1.0 - cosA * cosA);
	wwVec3 elbow = ww_Add3(s, ww_Scale3(l1, ww_Add3(ww_Scale3(cosA, u), ww_Scale3(sinA, v))));
	wwVec3 wrist = ww_MulAdd3(s, dist, u);
	*upper = ww_Normalize3(ww_Sub3(elbow, s));
	*fore = ww_Normalize3(ww_Sub3(wrist, elbow));
	*hinge = ww_Normalize3(ww_Cross3(v, u));
}

// A limb body's orientation (pelvis frame) with its bone (local -z) along `bone` and its
// local -y along the hinge axis, as in the bind pose.
static wwQuat ww_LimbOrientation(wwVec3 bone, wwVec3 hinge)
{
	wwVec3 z = ww_Scale3(-1.0, bone);
	wwVec3 y = ww_Scale3(-1.0, ww_Normalize3(ww_Sub3(hinge, ww_Scale3(ww_Dot3(hinge, bone), bone))));
	return wwQuatFromBasis(ww_Cross3(y, z), y, z);
}

// The drive target of a joint given the intended orientations of its bodies (any frame).
static wwQuat ww_TargetFor(const wwPhysJoint* j, wwQuat qa, wwQuat qb)
{
	return wwQuatNormalize(wwQuatMul(wwQuatConj(wwQuatMul(qa, j->frameA)), wwQuatMul(qb, j->frameB)));
}

static void ww_PoseArm(wwPhysWorld* w, wwPhysCharacter* c, int side, bool hasGrip, wwVec3 grip, bool hasDir, wwVec3 dir)
{
	wwPhysJoint* jsh = w->joints + c->firstJoint + (side == 0 ? WW_CHARJ_SHOULDER_R : WW_CHARJ_SHOULDER_L);
	wwPhysJoint* jel = w->joints + c->firstJoint + (side == 0 ? WW_CHARJ_ELBOW_R : WW_CHARJ_ELBOW_L);
	wwPhysJoint* jwr = w->joints + c->firstJoint + (side == 0 ? WW_CHARJ_WRIST_R : WW_CHARJ_WRIST_L);
	wwQuat id = wwQuatIdentity();
	if (!hasGrip)
	{
		jsh->target = ww_TargetFor(jsh, id, id);
		jel->target = ww_TargetFor(jel, id, id);
		jwr->target = ww_TargetFor(jwr, id, id);
		return;
	}
	double k = c->def.height / 1.8;
	double handReach = 0.08 * k; // wrist to grip
	wwVec3 s = c->shoulderLocal[side];
	wwVec3 pole = ww_V3(-0.6, side == 0 ? -0.4 : 0.4, -0.7);
	wwVec3 upper, fore, hinge;
	// First pass to the grip (the hand in line with the forearm) for the hinge axis, then
	// to the wrist behind the grip once the hand's orientation is known.
	ww_TwoBone(s, grip, c->upperArm, c->foreArm + handReach, pole, &upper, &fore, &hinge);
	wwQuat hand = ww_LimbOrientation(fore, hinge);
	if (hasDir)
	{
		wwVec3 x = dir;
		wwVec3 y = ww_Scale3(-1.0, ww_Sub3(hinge, ww_Scale3(ww_Dot3(hinge, x), x)));
		if (ww_Length3(y) < 1e-6)
			y = ww_Cross3(ww_V3(0, 0, 1), x);
		y = ww_Normalize3(y);
		hand = wwQuatFromBasis(x, y, ww_Cross3(x, y));
	}
	wwVec3 wrist = ww_Sub3(grip, wwQuatRotate(hand, ww_V3(0, 0, -handReach)));
	ww_TwoBone(s, wrist, c->upperArm, c->foreArm, pole, &upper, &fore, &hinge);
	wwQuat qu = ww_LimbOrientation(upper, hinge), qf = ww_LimbOrientation(fore, hinge);
	if (!hasDir)
		hand = qf;
	jsh->target = ww_TargetFor(jsh, id, qu);
	jel->target = ww_TargetFor(jel, qu, qf);
	jwr->target = ww_TargetFor(jwr, qf, hand);
}

// The balance controller: the capture point (centre of mass plus velocity times
// sqrt(height / g)) is brought back over the middle of the feet by tilting the shins
// (the ankle drives, an ankle strategy), and the hips hold the pelvis upright at its
// facing (a PD on the pelvis through the hip drives). Both within the joints' budgets,
// so a push or a heavy sword beyond them topples the character.
static void ww_Balance(wwPhysWorld* w, wwPhysCharacter* c)
{
	wwPhysJoint* joints = w->joints + c->firstJoint;
	const wwPhysBody* bodies = w->bodies + c->firstBody;
	wwQuat id = wwQuatIdentity();
	if (!c->def.balance)
	{
		for (int i = WW_CHARJ_HIP_R; i <= WW_CHARJ_ANKLE_L; ++i)
			joints[i].target = ww_TargetFor(joints + i, id, id);
		c->leanX = c->leanY = 0.0;
		return;
	}
	wwVec3 com, vel;
	ww_CenterOfMass(w, c, &com, &vel);
	wwVec3 feet = ww_Scale3(0.5, ww_Add3(bodies[WW_CHAR_FOOT_R].p, bodies[WW_CHAR_FOOT_L].p));
	double height = com.z - c->def.floorHeight;
	if (height < 0.1)
		height = 0.1;
	double g = -w->def.gravity.z > 0.1 ? -w->def.gravity.z : 9.81;
	double t = sqrt(height / g);
	double ex = com.x + vel.x * t - feet.x, ey = com.y + vel.y * t - feet.y;
	// Lean the shins (relative to the feet) against the error: a rotation about
	// cross(z, e) by -gain |e| / height. With the error zero the ankles hold the legs
	// square on the feet, so the figure stands like a statue while its centre of mass is
	// over the feet and the ankles are strong enough.
	const double gain = 2.0, most = 0.3;
	double rx = gain * ey / height, ry = -gain * ex / height;
	double len = sqrt(rx * rx + ry * ry);
	if (len > most)
	{
		rx *= most / len;
		ry *= most / len;
		len = most;
	}
	c->leanX = rx;
	c->leanY = ry;
	wwQuat lean = len > 1e-12 ? wwQuatFromAxisAngle(ww_V3(rx / len, ry / len, 0), len) : id;
	for (int side = 0; side < 2; ++side)
	{
		int hip = side == 0 ? WW_CHARJ_HIP_R : WW_CHARJ_HIP_L;
		int knee = hip + 1, ankle = hip + 2;
		const wwPhysBody* thigh = bodies + (side == 0 ? WW_CHAR_THIGH_R : WW_CHAR_THIGH_L);
		const wwPhysBody* foot = bodies + (side == 0 ? WW_CHAR_FOOT_R : WW_CHAR_FOOT_L);
		// Between the pelvis held at its facing and the thigh in its stance (WW_HIP_HOLD).
		wwQuat held = ww_TargetFor(joints + hip, c->facing, thigh->q);
		wwQuat stance = ww_TargetFor(joints + hip, c->facing, wwQuatMul(lean, wwQuatMul(c->facing, ww_StanceTilt(side))));
		double sign = held.x * stance.x + held.y * stance.y + held.z * stance.z + held.w * stance.w < 0.0 ? -1.0 : 1.0;
		double ka = WW_HIP_HOLD, kb = sign * (1.0 - WW_HIP_HOLD);
		joints[hip].target = wwQuatNormalize((wwQuat){
			ka * held.x + kb * stance.x, ka * held.y + kb * stance.y, ka * held.z + kb * stance.z, ka * held.w + kb * stance.w });
		joints[knee].target = ww_TargetFor(joints + knee, id, id);
		const wwPhysBody* shin = bodies + (side == 0 ? WW_CHAR_SHIN_R : WW_CHAR_SHIN_L);
		// The rest relation, turned by the lean (a world rotation seen from the shin).
		wwQuat restShin = wwQuatMul(foot->q, ww_StanceTilt(side));
		joints[ankle].target = ww_TargetFor(joints + ankle, wwQuatMul(lean, restShin), foot->q);
		(void)shin;
	}
}

void ww_CharactersBeforeStep(wwPhysWorld* w)
{
	for (int32_t ci = 0; ci < w->characterCount; ++ci)
	{
		wwPhysCharacter* c = w->characters + ci;
		if (c->asleep)
			continue; // its pose, targets and bound stay as they were when it fell asleep
		wwPhysJoint* joints = w->joints + c->firstJoint;
		double torque = ww_TorqueScale(&c->def);
		for (int32_t i = 0; i < WW_CHARACTER_JOINT_COUNT; ++i)
			joints[i].maxTorque = ww_joints[i].torque * torque;
		if (c->def.twoHanded)
			joints[WW_CHARJ_GRIP_L].maxForce = WW_GRIP_FORCE * torque;
		wwQuat id = wwQuatIdentity();
		for (int i = WW_CHARJ_SPINE; i <= WW_CHARJ_NECK; ++i)
			joints[i].target = ww_TargetFor(joints + i, id, id);
		// The sword arm.
		bool hand = c->targetActive[WW_TARGET_RIGHT_HAND], tip = c->targetActive[WW_TARGET_SWORD_TIP];
		wwVec3 grip = c->target[WW_TARGET_RIGHT_HAND], dir = { 1, 0, 0 };
		if (tip)
		{
			wwVec3 from = hand ? grip : c->shoulderLocal[0];
			wwVec3 d = ww_Sub3(c->target[WW_TARGET_SWORD_TIP], from);
			double len = ww_Length3(d);
			dir = len > 1e-9 ? ww_Scale3(1.0 / len, d) : ww_V3(1, 0, 0);
			if (!hand)
			{
				// The grip on the line to the tip, a blade short of it, but between 40% and
				// 95% of the arm's reach from the shoulder (a tip nearer than that is not met).
				double blade = 0.9 * c->def.swordLength, arm = c->upperArm + c->foreArm;
				grip = ww_MulAdd3(from, ww_ClampD(len - blade, 0.4 * arm, 0.95 * arm), dir);
			}
		}
		ww_PoseArm(w, c, 0, hand || tip, grip, tip, dir);
		// The off hand: on the pommel when two-handed, else its own target.
		const wwPhysBody* pelvis = w->bodies + c->firstBody;
		if (c->def.twoHanded)
		{
			wwVec3 pommel = ww_BodyPoint(w, c->firstBody + WW_CHAR_SWORD, c->swordPommelLocal);
			wwVec3 local = wwQuatRotate(wwQuatConj(pelvis->q), ww_Sub3(pommel, pelvis->p));
			ww_PoseArm(w, c, 1, true, local, false, dir);
		}
		else
			ww_PoseArm(w, c, 1, c->targetActive[WW_TARGET_LEFT_HAND], c->target[WW_TARGET_LEFT_HAND], false, dir);
		ww_Balance(w, c);
		// Broad-phase bound.
		wwVec3 centre = pelvis->p;
		double radius = 0.0, speed = 0.0;
		for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
		{
			const wwPhysBody* b = w->bodies + c->firstBody + i;
			double extent = ww_Length3(b->shape.offset) +
				(b->shape.type == WW_SHAPE_CAPSULE ? b->shape.halfLength + b->shape.radius : ww_Length3(b->shape.halfExtents));
			double r = ww_Length3(ww_Sub3(b->p, centre)) + extent;
			double v = ww_Length3(b->v) + ww_Length3(b->w) * extent;
			radius = r > radius ? r : radius;
			speed = v > speed ? v : speed;
		}
		c->boundCentre = centre;
		c->boundRadius = radius;
		c->boundSpeed = speed;
	}
}

// Sleep: a character whose every body stays under these speeds for WW_SLEEP_TICKS
// ticks, touching no other body, falls asleep (Box2D's island sleep, per character).
#define WW_SLEEP_SPEED 0.01 // m/s
#define WW_SLEEP_SPIN 0.1 // rad/s
#define WW_SLEEP_TICKS 30

void ww_CharactersAfterStep(wwPhysWorld* w)
{
	for (int32_t ci = 0; ci < w->characterCount; ++ci)
	{
		wwPhysCharacter* c = w->characters + ci;
		if (c->asleep || !w->def.sleep)
			continue;
		bool rest = true;
		for (int32_t i = 0; rest && i < WW_CHARACTER_BODY_COUNT; ++i)
		{
			const wwPhysBody* b = w->bodies + c->firstBody + i;
			rest = ww_Dot3(b->v, b->v) < WW_SLEEP_SPEED * WW_SLEEP_SPEED && ww_Dot3(b->w, b->w) < WW_SLEEP_SPIN * WW_SLEEP_SPIN;
		}
		for (int32_t i = 0; rest && i < w->contactCount; ++i)
			rest = w->bodies[w->contacts[i].a].character != ci && w->bodies[w->contacts[i].b].character != ci;
		c->restTicks = rest ? c->restTicks + 1 : 0;
		if (c->restTicks < WW_SLEEP_TICKS)
			continue;
		c->asleep = true;
		c->boundSpeed = 0.0;
		for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
		{
			wwPhysBody* b = w->bodies + c->firstBody + i;
			b->v = b->w = ww_V3(0, 0, 0);
		}
	}
}
