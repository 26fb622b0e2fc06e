// Private physics declarations: bodies, joints, contacts, characters and the step.
#pragma once

#include "core.h"
#include "ww/character.h"
#include "ww/physics.h"
#include "ww/world.h" // wwSin, wwCos, wwAtan2: the core's own trigonometry

#include <math.h>

// ---- small 3D math (inline: the solver's inner loops) ----

typedef struct wwMat3
{
	double m[9]; // row major
} wwMat3;

static inline wwVec3 ww_V3(double x, double y, double z)
{
	wwVec3 v = { x, y, z };
	return v;
}
static inline wwVec3 ww_Add3(wwVec3 a, wwVec3 b)
{
	return ww_V3(a.x + b.x, a.y + b.y, a.z + b.z);
}
static inline wwVec3 ww_Sub3(wwVec3 a, wwVec3 b)
{
	return ww_V3(a.x - b.x, a.y - b.y, a.z - b.z);
}
static inline wwVec3 ww_Scale3(double s, wwVec3 v)
{
	return ww_V3(s * v.x, s * v.y, s * v.z);
}
static inline wwVec3 ww_MulAdd3(wwVec3 a, double s, wwVec3 b)
{
	return ww_V3(a.x + s * b.x, a.y + s * b.y, a.z + s * b.z);
}
static inline double ww_Dot3(wwVec3 a, wwVec3 b)
{
	return a.x * b.x + a.y * b.y + a.z * b.z;
}
static inline wwVec3 ww_Cross3(wwVec3 a, wwVec3 b)
{
	return ww_V3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double ww_Length3(wwVec3 v)
{
	return sqrt(ww_Dot3(v, v));
}
static inline wwVec3 ww_Normalize3(wwVec3 v)
{
	double l = ww_Length3(v);
	return l > 1e-300 ? ww_Scale3(1.0 / l, v) : ww_V3(0.0, 0.0, 0.0);
}
static inline wwVec3 ww_Mat3MulV(const wwMat3* a, wwVec3 v)
{
	const double* m = a->m;
	return ww_V3(
		m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z, m[6] * v.x + m[7] * v.y + m[8] * v.z);
}
static inline double ww_ClampD(double x, double lo, double hi)
{
	return x < lo ? lo : (x > hi ? hi : x);
}

// Quaternion helpers inline (the public wwQuat* functions wrap them).
static inline wwQuat ww_QMul(wwQuat a, wwQuat b)
{
	wwQuat q = {
		a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
		a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
		a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
		a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
	};
	return q;
}
static inline wwQuat ww_QConj(wwQuat q)
{
	wwQuat c = { -q.x, -q.y, -q.z, q.w };
	return c;
}
static inline wwVec3 ww_QRotate(wwQuat q, wwVec3 v)
{
	// v + 2 w (u x v) + 2 u x (u x v), u the vector part.
	wwVec3 u = { q.x, q.y, q.z };
	wwVec3 t = ww_Cross3(u, v);
	t = ww_V3(2.0 * t.x, 2.0 * t.y, 2.0 * t.z);
	wwVec3 ut = ww_Cross3(u, t);
	return ww_V3(v.x + q.w * t.x + ut.x, v.y + q.w * t.y + ut.y, v.z + q.w * t.z + ut.z);
}
// A rotation's axes (the columns of its matrix): the same numbers, bit for bit, as
// ww_QRotate of the unit vectors (whose zero products it skips), for about half the work.
static inline wwVec3 ww_QAxisX(wwQuat q)
{
	return ww_V3(1.0 - 2.0 * (q.y * q.y + q.z * q.z), 2.0 * (q.x * q.y + q.w * q.z), 2.0 * (q.x * q.z - q.w * q.y));
}
static inline wwVec3 ww_QAxisY(wwQuat q)
{
	return ww_V3(2.0 * (q.x * q.y - q.w * q.z), 1.0 - 2.0 * (q.x * q.x + q.z * q.z), 2.0 * (q.y * q.z + q.w * q.x));
}
static inline wwVec3 ww_QAxisZ(wwQuat q)
{
	return ww_V3(2.0 * (q.x * q.z + q.w * q.y), 2.0 * (q.y * q.z - q.w * q.x), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
}
static inline wwQuat ww_QNormalize(wwQuat q)
{
	double n = sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
	if (!(n > 1e-300))
		return wwQuatIdentity();
	double s = 1.0 / n;
	wwQuat r = { q.x * s, q.y * s, q.z * s, q.w * s };
	return r;
}

#define wwQuatMul ww_QMul
#define wwQuatConj ww_QConj
#define wwQuatRotate ww_QRotate
#define wwQuatNormalize ww_QNormalize

// Inverse of a symmetric 3x3 matrix (zero matrix when singular).
wwMat3 ww_Mat3InverseSym(const wwMat3* a);
// R diag(d) R^T for the rotation q: a body's inverse inertia in the world frame.
wwMat3 ww_RotateDiag(wwQuat q, wwVec3 d);

// ---- soft constraint coefficients (Box2D v3's b2Softness) ----

typedef struct wwSoft
{
	double biasRate; // 1/s: the position error fed back as velocity
	double massScale; // scales the rigid impulse
	double impulseScale; // leaks the accumulated impulse (the spring's softness)
} wwSoft;

wwSoft ww_MakeSoft(double hertz, double dampingRatio, double h);

// A one-sided row (a contact, a joint limit) at separation C: apart (C > 0) it is
// speculative, a bias that lets it close the gap this substep and no more; touching,
// with useBias, the soft step pushes it out, at most maxPush (INFINITY: no limit);
// without, it is rigid. As Box2D v3's contact and limit solvers.
static inline wwSoft ww_OneSidedRow(const wwSoft* soft, double C, double invH, bool useBias, double maxPush)
{
	if (C > 0.0)
		return (wwSoft){ C * invH, 1.0, 0.0 };
	if (!useBias)
		return (wwSoft){ 0.0, 1.0, 0.0 };
	return (wwSoft){ ww_ClampD(soft->biasRate * C, -maxPush, 0.0), soft->massScale, soft->impulseScale };
}

// ---- bodies ----

#define WW_FLOOR_POINTS 12 // a box and two attached capsules

typedef struct wwPhysBody
{
	wwVec3 p, v, w;
	wwQuat q;
	double invMass;
	wwVec3 inertia, invInertia; // principal, local frame
	wwMat3 invIw; // world-frame inverse inertia, refreshed each substep
	wwShape shape;
	double friction;
	uint32_t group;
	bool floorContact;
	bool gravity;
	double floorHeight;
	// Attached (welded) to another body: its pose follows parent's, its mass is merged
	// into parent's; -1 when free.
	int32_t parent;
	wwVec3 attachP; // position in the parent's frame
	wwQuat attachQ; // rotation relative to the parent
	int32_t character; // owning character index, -1 none
	int32_t part; // wwCharacterPart within it
	uint64_t movedAt; // the projection's move count when it last moved the body
	// Floor contact points (capsule: the two segment ends; box: the 8 corners; and those
	// of attached bodies), with their impulses kept from substep to substep and tick to tick.
	int32_t floorPointCount;
	wwVec3 floorLocal[WW_FLOOR_POINTS]; // local position of each point (sphere centre or corner)
	double floorRadius[WW_FLOOR_POINTS]; // capsule radius, 0 for a box corner
	double floorNormal[WW_FLOOR_POINTS]; // accumulated impulses: normal, friction x, friction y
	double floorTangentX[WW_FLOOR_POINTS];
	double floorTangentY[WW_FLOOR_POINTS];
	bool floorActive[WW_FLOOR_POINTS];
	double floorReach; // m: how far the farthest floor point's sphere reaches from the centre of mass
} wwPhysBody;

// ---- joints ----

typedef struct wwPhysJoint
{
	wwJointType type;
	int32_t a, b;
	wwVec3 localA, localB; // anchor in each body's frame
	wwQuat frameA, frameB; // joint frame in each body's frame
	bool enableLimits;
	double coneAngle, twistLower, twistUpper;
	bool enableDrive;
	double driveHertz, driveDampingRatio, maxTorque, maxForce, driveInertia;
	wwQuat target;
	double targetTwist; // a hinge's target angle, from target once per tick
	// Accumulated impulses (warm started).
	wwVec3 pointImpulse;
	wwVec3 lockImpulse; // weld: 3 axes; hinge: the two axes across the hinge (x unused)
	double coneImpulse, lowerImpulse, upperImpulse;
	wwVec3 driveImpulse;
	// Drive coefficients, fixed at creation (the substep and the drive's spring): the
	// absolute spring's gamma and beta (driveInertia > 0) or the local-mass softness.
	double driveGamma, driveBeta;
	wwSoft driveSoft;
	// Half-angle cosines and sines of the limits, for the projection's cheap test.
	double lowerCos, lowerSin, upperCos, upperSin, coneCos, coneSin;
	// The same for the limits moved in by WW_LIMIT_MARGIN (the half-angle test of a twist
	// within the margin; the cosine of the cone less the margin, 2 when it is always near).
	double nearLowerCos, nearLowerSin, nearUpperCos, nearUpperSin, nearConeCos;
	bool nearTwistAlways; // the range is narrower than two margins
	// Per-tick outputs.
	double effortSum; // sum over substeps of |drive impulse| / budget
	double torqueMax;
	double effort;
	double torqueMaxTick;
} wwPhysJoint;

// Per-substep solver data of a joint (world-frame axes and effective masses).
typedef struct wwJointSolve
{
	wwVec3 rA, rB; // anchor arms, world
	wwVec3 axisA, axisB; // frame x axes, world
	wwVec3 twistAxis, coneAxis, lockY, lockZ;
	double twist, swing;
	wwVec3 driveError; // drive (or weld) error as a rotation vector, world; hinge: angle in x
	wwMat3 angularMass; // inverse of (IA^-1 + IB^-1): weld and local-mass drive only
	wwMat3 pointMass; // inverse of the point rows' 3x3 K at the current arms
	wwMat3 driveMass; // inverse of (IA^-1 + IB^-1 + gamma I): a ball joint's absolute drive
	double twistMass, coneMass, lockYMass, lockZMass, hingeDriveMass;
	bool pastLimit; // the projection's first sweep found a limit past
	uint64_t closedAt; // the projection's move count when it last found the joint closed
	bool twistNear, coneNear; // within WW_LIMIT_MARGIN of a limit this substep: its rows are solved
} wwJointSolve;

// rad: a limit's rows are measured and solved only while its joint is this near the
// limit, or turns by more than WW_LIMIT_FAST within the substep (a speculative row
// farther away does nothing); the projection checks the limits of near joints only.
#define WW_LIMIT_MARGIN 0.25
#define WW_LIMIT_FAST 0.1

// A floor point in contact this tick, with its arm and effective masses for the pose
// the current pass sees (refreshed when the bodies move).
typedef struct wwFloorRow
{
	int32_t body, point;
	wwVec3 r; // centre of mass to the contact point, world
	double normalMass, tangentXMass, tangentYMass;
	// The body's spin per unit impulse along world z, x and y at the point (I^-1 (r x n)).
	wwVec3 spinN, spinX, spinY;
} wwFloorRow;

// A body's bounding sphere for the tick's broad phase, and the fastest of its points.
typedef struct wwBodyBound
{
	wwVec3 centre;
	double radius, speed;
} wwBodyBound;

// A part of the world solved on its own through all the substeps: bodies, joints and
// floor rows that share nothing with another island. A character with no contact to
// another is one (its data stays in cache across the substeps); otherwise the whole
// world is one island, with the body-body contacts.
typedef struct wwIsland
{
	int32_t body0, body1, joint0, joint1, floor0, floor1;
	bool contacts;
} wwIsland;

// ---- body-body contacts (rebuilt every tick) ----

typedef struct wwPhysContact
{
	int32_t a, b; // the moving bodies (an attached shape's parent)
	int32_t shapeA, shapeB; // the bodies whose shapes touch (reported)
	wwVec3 localA, localB; // closest points on the segments, body frames
	double radiusA, radiusB;
	wwVec3 normal, t1, t2; // world, A toward B
	double friction;
	double normalImpulse, tangentImpulse1, tangentImpulse2;
	wwVec3 impulseSum; // on B, over the tick's substeps
	wwVec3 point;
	double approachSpeed, relativeSpeed;
} wwPhysContact;

// ---- characters ----

typedef struct wwPhysCharacter
{
	wwCharacterDef def;
	int32_t firstBody; // bodies firstBody .. firstBody + WW_CHARACTER_BODY_COUNT - 1
	int32_t firstJoint; // joints in wwCharacterJoint order
	int32_t jointCount; // WW_CHARACTER_JOINT_COUNT, + 1 when two-handed
	double totalMass;
	// Bind pose: each body's position in the pelvis frame (facing removed), and the
	// lengths the IK uses.
	wwVec3 bindLocal[WW_CHARACTER_BODY_COUNT];
	wwVec3 shoulderLocal[2], hipLocal[2]; // joint points in the pelvis frame at bind
	double upperArm, foreArm; // shoulder-elbow, elbow-grip lengths, m
	wwVec3 swordGripLocal; // the grip point in the sword body's frame
	wwVec3 swordTipLocal;
	wwVec3 swordPommelLocal;
	wwQuat facing;
	// Targets (pelvis frame) and whether each is set.
	wwVec3 target[WW_TARGET_COUNT];
	bool targetActive[WW_TARGET_COUNT];
	// Balance controller state: the lean it asked for (rad, about world x and y).
	double leanX, leanY;
	// Sleep: asleep (not solved), and the ticks it has been at rest while awake.
	bool asleep;
	int32_t restTicks;
	// Broad phase: a sphere around every body and the fastest point speed, per tick.
	wwVec3 boundCentre;
	double boundRadius, boundSpeed;
} wwPhysCharacter;

// ---- the world ----

struct wwPhysWorld
{
	wwContext* context;
	wwPhysWorldDef def;
	uint64_t tick;
	int32_t bodyCount, jointCount, contactCount, characterCount, characterCapacity;
	int32_t reportCount;
	wwPhysBody* bodies;
	wwPhysJoint* joints;
	wwJointSolve* solve;
	int32_t* jointOrder; // the order the passes that move bodies visit the joints in (ww_ScheduleJoints)
	wwPhysContact* contacts;
	wwBodyContact* reports;
	wwPhysCharacter* characters;
	wwCharacterHit* hits;
	int32_t hitCount;
	wwFloorRow* floorRows; // this tick's floor points in contact, by character (ww_RefreshFloorPoints)
	int32_t floorRowCount;
	int32_t* floorRowStart; // per body, the first floor row of its character or its own (bodyCapacity + 1 entries)
	wwIsland* islands; // this tick's (characterCapacity + 1)
	wwBodyBound* bounds; // per body, this tick's (when a broad phase needed them)
	// Substep constants.
	double h, invH;
	uint64_t
		projectMoves; // counts the projection's moves (a joint whose bodies it has not moved since it was closed stays closed)
	wwSoft jointSoft, contactSoft;
};

// phys_joint.c: each pass over the island's joints.
void ww_PrepareJointsTick(wwPhysWorld* w);
void ww_PrepareJoints(wwPhysWorld* w, const wwIsland* island, bool firstSubstep, bool armsKept);
void ww_RefreshJoints(wwPhysWorld* w, const wwIsland* island);
void ww_WarmStartJoints(wwPhysWorld* w, const wwIsland* island);
void ww_SolveJoints(wwPhysWorld* w, const wwIsland* island, bool useBias, bool drives);
void ww_ProjectJoints(wwPhysWorld* w, const wwIsland* island, bool lastSubstep);
void ww_FinishJointsSubstep(wwPhysWorld* w, const wwIsland* island);
void ww_FinishJointsTick(wwPhysWorld* w);
void ww_SetJointCoefficients(const wwPhysWorld* w, wwPhysJoint* j);
void ww_ScheduleJoints(wwPhysWorld* w, int32_t joint0, int32_t joint1);
wwQuat ww_JointRelative(const wwPhysWorld* w, const wwPhysJoint* j);
// How far a relative rotation (conj(frameA) * frameB) is outside the joint's limits, rad
// (0 inside, or with its limits off): the larger of the twist's and the cone's excess.
double ww_LimitExcess(const wwPhysJoint* j, wwQuat rel);

// phys_world.c: attached bodies take their parent's pose and motion.
void ww_UpdateAttached(wwPhysWorld* w, int32_t body0, int32_t body1);

// phys_contact.c
void ww_FindContacts(wwPhysWorld* w);
void ww_PrepareFloor(wwPhysWorld* w, const wwIsland* island, bool movedOnly);
void ww_WarmStartContacts(wwPhysWorld* w, const wwIsland* island);
void ww_SolveContacts(wwPhysWorld* w, const wwIsland* island, bool useBias);
void ww_FinishContactsSubstep(wwPhysWorld* w);
void ww_ReportContacts(wwPhysWorld* w);
void ww_RefreshFloorPoints(wwPhysWorld* w);

// phys_character.c
void ww_CharactersBeforeStep(wwPhysWorld* w);
void ww_CharactersAfterStep(wwPhysWorld* w);
void ww_WakeCharacter(wwPhysCharacter* c);

// Apply an impulse at world arm r to a body.
static inline void ww_ApplyImpulse(wwPhysBody* body, wwVec3 impulse, wwVec3 r)
{
	body->v = ww_MulAdd3(body->v, body->invMass, impulse);
	body->w = ww_Add3(body->w, ww_Mat3MulV(&body->invIw, ww_Cross3(r, impulse)));
}

// Velocity of a body's point at world arm r.
static inline wwVec3 ww_PointVelocity(const wwPhysBody* body, wwVec3 r)
{
	return ww_Add3(body->v, ww_Cross3(body->w, r));
}

// Effective mass along the unit direction n at arms rA, rB (1 / (J M^-1 J^T)).
static inline double ww_PointMass(const wwPhysBody* a, const wwPhysBody* b, wwVec3 rA, wwVec3 rB, wwVec3 n)
{
	wwVec3 ra = ww_Cross3(rA, n), rb = ww_Cross3(rB, n);
	double k = a->invMass + b->invMass + ww_Dot3(ra, ww_Mat3MulV(&a->invIw, ra)) + ww_Dot3(rb, ww_Mat3MulV(&b->invIw, rb));
	return k > 0.0 ? 1.0 / k : 0.0;
}
