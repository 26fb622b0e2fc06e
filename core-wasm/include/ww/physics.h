// Wrightwood core: 3D rigid-body physics for articulated characters (docs/physics.md).
//
// Units are SI: metres, kilograms, seconds, radians; z is up. A physics world steps at
// a fixed tick (1/60 s) split into substeps (4), each a soft step in the manner of
// Box2D v3: integrate velocities, warm start, solve the soft constraints, integrate
// positions, relax (solve again without the position bias). Bodies are capsules or
// boxes; joints are ball (swing cone + twist range), hinge (range) and weld, each with
// an optional drive toward a target relative rotation whose torque is clamped to a
// budget every substep; contacts are against a floor plane (its height given per
// body, by the caller) and capsule-capsule between bodies of different groups.
//
// Bodies and joints are created in order and live as long as the world; their ids
// are indices (0, 1, ...) in creation order, which is also the order every loop,
// the hash and the snapshot use.
#pragma once

#include "ww/base.h"
#include "ww/math.h"

/// A rotation as a unit quaternion (x, y, z vector part, w scalar part).
typedef struct wwQuat
{
	double x, y, z, w;
} wwQuat;

static inline wwQuat wwQuatIdentity(void)
{
	wwQuat q = { 0.0, 0.0, 0.0, 1.0 };
	return q;
}

/// A body's shape, centred at `offset` in the body's frame (whose origin is the centre of
/// mass). A capsule's segment runs along local z from offset - halfLength to offset +
/// halfLength; a box's sides are parallel to the local axes.
typedef enum wwShapeType
{
	WW_SHAPE_CAPSULE = 0,
	WW_SHAPE_BOX = 1,
} wwShapeType;

typedef struct wwShape
{
	wwShapeType type;
	double radius; ///< capsule radius, m
	double halfLength; ///< capsule half segment length, m
	wwVec3 offset; ///< shape centre in the body frame, m
	wwVec3 halfExtents; ///< box half sizes on local x, y, z, m
} wwShape;

/// Definition of a body. Mass 0 makes a static body (it never moves).
typedef struct wwBodyDef
{
	wwVec3 position; ///< centre of mass, m
	wwQuat rotation; ///< orientation (normalised on creation)
	wwVec3 linearVelocity; ///< m/s
	wwVec3 angularVelocity; ///< world frame, rad/s
	double mass; ///< kg; 0 = static
	/// Principal moments of inertia about local x, y, z (kg m^2); all 0 = computed
	/// from the shape as a solid of uniform density (capsule about its segment centre,
	/// moved to the body origin by the parallel-axis rule).
	wwVec3 inertia;
	wwShape shape;
	double friction; ///< Coulomb coefficient against the floor and other bodies
	/// Contact group: bodies of the same non-zero group never collide with each other
	/// (a character's own limbs); group 0 collides with everything.
	uint32_t group;
	bool floorContact; ///< collides with the floor plane z = floorHeight
	double floorHeight; ///< m
	bool gravity; ///< gravity acts on this body
} wwBodyDef;

wwBodyDef wwDefaultBodyDef(void);

/// Joint kinds.
typedef enum wwJointType
{
	/// Point-to-point with a swing cone about the frame's x axis and a twist range about it.
	WW_JOINT_BALL = 0,
	/// Point-to-point, the frames' x axes kept aligned; the range limits the angle about x.
	WW_JOINT_HINGE = 1,
	/// Point-to-point with the relative rotation locked.
	WW_JOINT_WELD = 2,
} wwJointType;

/// Definition of a joint between bodies A and B. The joint frame is given once in world
/// space, at creation, for each side: its origin `anchor` (the same point on both bodies)
/// and its orientations `frameA` / `frameB` (usually equal; different ones start the
/// joint away from the centre of its cone). The relative rotation the limits and the
/// drive see is conj(worldFrameA) * worldFrameB, identity when the two frames agree.
typedef struct wwJointDef
{
	wwJointType type;
	int32_t bodyA, bodyB; ///< body ids
	wwVec3 anchor; ///< world point, m
	wwQuat frameA, frameB; ///< world orientations of the joint frame on A and on B
	bool enableLimits;
	double coneAngle; ///< ball: the largest swing of B's x axis from A's, rad (0..pi)
	double twistLower, twistUpper; ///< ball twist / hinge angle range, rad (-pi..pi)
	bool enableDrive;
	double driveHertz; ///< drive stiffness as a frequency, Hz
	double driveDampingRatio; ///< 1 = critical
	double maxTorque; ///< drive torque budget, N m (0 = no drive torque)
	/// The inertia the drive's frequency refers to, kg m^2: the stiffness is
	/// driveInertia * (2 pi driveHertz)^2. 0 = the two bodies' own (right for a lone
	/// pair; a limb carrying a chain wants the chain's, or it sags under the load).
	double driveInertia;
	/// Largest force the point constraint may apply, N (0 = unlimited, a rigid joint);
	/// a finite value is a grip that can be torn loose.
	double maxForce;
} wwJointDef;

wwJointDef wwDefaultJointDef(void);

/// Definition of a physics world.
typedef struct wwPhysWorldDef
{
	wwVec3 gravity; ///< m/s^2, (0, 0, -9.81)
	double timeStep; ///< s, 1/60: one tick
	int32_t substeps; ///< per tick, 4
	/// Rigid-constraint softness (joints and limits): Box2D v3 uses twice the contact
	/// frequency; a stiffer value needs more substeps to stay stable.
	double jointHertz; ///< Hz, 60
	double jointDampingRatio; ///< 5
	double contactHertz; ///< Hz, 60 (Box2D caps it at a quarter of the substep rate)
	double contactDampingRatio; ///< 10
	double contactPushSpeed; ///< largest speed that pushes overlapping shapes apart, m/s (3)
	double linearDamping; ///< 1/s, 0
	double angularDamping; ///< 1/s, 0
	int32_t bodyCapacity; ///< bodies the world can hold
	int32_t jointCapacity; ///< joints the world can hold
	int32_t contactCapacity; ///< body-body contacts per tick (more are dropped)
	int32_t hitCapacity; ///< hit records per tick (more are dropped)
	/// A character at rest (every body under 1 cm/s and 0.1 rad/s for half a second,
	/// touching no other character) sleeps: it is not solved, its velocities are zero,
	/// until a body touches it or its targets, strength, floor or pose are changed (true).
	bool sleep;
} wwPhysWorldDef;

wwPhysWorldDef wwDefaultPhysWorldDef(void);

typedef struct wwPhysWorld wwPhysWorld;

/// Create a physics world; NULL on a bad definition or when memory runs out.
wwPhysWorld* wwCreatePhysWorld(wwContext* context, const wwPhysWorldDef* def);
void wwDestroyPhysWorld(wwPhysWorld* world);

/// Add a body; returns its id, or -1 when the world is full or the definition is bad
/// (negative mass or inertia, non-finite numbers).
int32_t wwPhysWorld_CreateBody(wwPhysWorld* world, const wwBodyDef* def);
/// Add a joint; returns its id, or -1 when full or bad (unknown bodies, A == B). A joint
/// on an attached body acts on the body it is attached to.
int32_t wwPhysWorld_CreateJoint(wwPhysWorld* world, const wwJointDef* def);

/// Fix `child` rigidly to `parent` where they are now: the two become one rigid body
/// (the parent's mass, centre of mass and inertia take in the child's) that keeps the
/// child's shape, contacts and id, so contacts still name the child. An exact weld:
/// a weld joint between a light body and a heavy one (a hand and its sword) is what an
/// iterative solver resolves worst. Call before creating joints on either body. Returns
/// false when either body is static or already attached, or they are the same.
bool wwPhysWorld_AttachBody(wwPhysWorld* world, int32_t child, int32_t parent);

/// One tick: every substep, then the contact and hit records of the tick.
void wwPhysWorld_Step(wwPhysWorld* world);

int32_t wwPhysWorld_GetBodyCount(const wwPhysWorld* world);
int32_t wwPhysWorld_GetJointCount(const wwPhysWorld* world);
uint64_t wwPhysWorld_GetTick(const wwPhysWorld* world);

/// A body's state (world frame).
typedef struct wwBodyState
{
	wwVec3 position; ///< centre of mass, m
	wwQuat rotation;
	wwVec3 linearVelocity; ///< m/s
	wwVec3 angularVelocity; ///< rad/s
} wwBodyState;

wwBodyState wwPhysWorld_GetBody(const wwPhysWorld* world, int32_t body);
/// Overwrite a body's state (tests and editors; the rotation is normalised).
void wwPhysWorld_SetBody(wwPhysWorld* world, int32_t body, const wwBodyState* state);
double wwPhysWorld_GetBodyMass(const wwPhysWorld* world, int32_t body);
/// Kinetic energy of a body, J (translation and rotation).
double wwPhysWorld_GetBodyKineticEnergy(const wwPhysWorld* world, int32_t body);
void wwPhysWorld_SetFloorHeight(wwPhysWorld* world, int32_t body, double height);

/// Set a joint's drive target: the relative rotation conj(worldFrameA) * worldFrameB
/// it pulls toward (a hinge uses only the angle about x).
void wwPhysWorld_SetJointTarget(wwPhysWorld* world, int32_t joint, wwQuat target);
void wwPhysWorld_SetJointMaxTorque(wwPhysWorld* world, int32_t joint, double maxTorque);

/// What a joint did during the last tick.
typedef struct wwJointStats
{
	/// Mean over the substeps of the drive torque used / the budget (0..1; 1 = the drive
	/// was saturated all tick). 0 without a drive.
	double driveEffort;
	/// Largest drive torque of a substep, N m (impulse / substep).
	double driveTorqueMax;
	/// Distance between the anchor points on A and on B at the end of the tick, m.
	double anchorGap;
	/// How far the relative rotation is outside its limits at the end of the tick, rad
	/// (0 inside).
	double limitExcess;
	/// The relative rotation conj(worldFrameA) * worldFrameB at the end of the tick.
	wwQuat relative;
} wwJointStats;

wwJointStats wwPhysWorld_GetJointStats(const wwPhysWorld* world, int32_t joint);

/// A contact between two bodies of different groups during the last tick whose summed
/// impulse was not zero (floor contacts are not reported).
typedef struct wwBodyContact
{
	int32_t bodyA, bodyB; ///< ids, bodyA < bodyB
	wwVec3 point; ///< world, m: midway between the surfaces at the first substep
	wwVec3 normal; ///< from A toward B
	double approachSpeed; ///< relative normal speed at the start of the tick, m/s (> 0 closing)
	double relativeSpeed; ///< |relative velocity| of the contact points at the start of the tick, m/s
	/// Impulse applied to B over the whole tick (N s): the exact sum of every substep's
	/// normal and friction impulses; A received its negative.
	wwVec3 impulse;
} wwBodyContact;

/// The contacts of the last tick (in the order the pairs were found) and their number.
const wwBodyContact* wwPhysWorld_GetContacts(const wwPhysWorld* world, int32_t* count);

/// 64-bit FNV-1a over the simulation state, field by field (docs/physics.md).
uint64_t wwPhysWorld_Hash(const wwPhysWorld* world);

/// Snapshot of the state (not the structure: bodies, joints and their definitions are
/// the world's own). Size in bytes; write returns bytes written (0 when too small).
size_t wwPhysWorld_GetSnapshotSize(const wwPhysWorld* world);
size_t wwPhysWorld_Snapshot(const wwPhysWorld* world, void* bytes, size_t capacity);

typedef enum wwPhysRestoreError
{
	WW_PHYS_RESTORE_OK = 0,
	WW_PHYS_RESTORE_TRUNCATED, ///< fewer bytes than the header or its counts need
	WW_PHYS_RESTORE_BAD_MAGIC, ///< not a physics snapshot, or another version
	WW_PHYS_RESTORE_SHAPE_MISMATCH, ///< body, joint or character counts differ from the world's
	WW_PHYS_RESTORE_BAD_VALUE, ///< a non-finite number or an out-of-range field
} wwPhysRestoreError;

/// Replace the state with a snapshot; every byte is checked first and the world is
/// left unchanged on error. `errorOffset` (may be NULL) receives the byte offset of the
/// first bad field.
wwPhysRestoreError wwPhysWorld_Restore(wwPhysWorld* world, const void* bytes, size_t size, size_t* errorOffset);

// ---- quaternion helpers (shared with the character code and the tests) ----

wwQuat wwQuatMul(wwQuat a, wwQuat b);
wwQuat wwQuatConj(wwQuat q);
wwQuat wwQuatNormalize(wwQuat q);
/// Rotate v by q.
wwVec3 wwQuatRotate(wwQuat q, wwVec3 v);
/// Rotation by `angle` (rad) about the unit `axis` (own trigonometry: no libm).
wwQuat wwQuatFromAxisAngle(wwVec3 axis, double angle);
/// The rotation vector (axis * angle, |angle| <= pi) of q.
wwVec3 wwQuatToRotationVector(wwQuat q);
/// Rotation whose local x, y, z axes are the given orthonormal world vectors.
wwQuat wwQuatFromBasis(wwVec3 x, wwVec3 y, wwVec3 z);

/// A body's shape as created, in the body's frame (origin at its centre of mass); a zero
/// capsule for an unknown body. Views draw bodies with it.
wwShape wwPhysWorld_GetBodyShape(const wwPhysWorld* world, int32_t body);
