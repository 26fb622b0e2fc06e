// Wrightwood core: the swordsman, an articulated humanoid in a physics world
// (docs/physics.md). Motion targets (where a hand or the sword tip should be, in the
// pelvis frame) become an intended pose by two-bone IK; each joint's drive pulls
// toward it with a finite torque budget, so fast or unreachable targets are not met.
// A balance controller keeps the centre of mass over the feet through the ankles and
// keeps the pelvis upright through the hips, within their budgets.
//
// Units: metres, kilograms, seconds, radians. The character stands with its feet on
// z = floorHeight, facing its `facing` direction (0 = +x), its left toward +y.
#pragma once

#include "ww/physics.h"
#include "ww/world.h"

/// Bodies of a character, in creation order (body id = first body + part). The sword is
/// attached to the right hand (wwPhysWorld_AttachBody): one rigid body with the hand's
/// joints and the sword's shape.
typedef enum wwCharacterPart
{
	WW_CHAR_PELVIS = 0,
	WW_CHAR_SPINE,
	WW_CHAR_CHEST,
	WW_CHAR_HEAD,
	WW_CHAR_UPPER_ARM_R,
	WW_CHAR_FOREARM_R,
	WW_CHAR_HAND_R,
	WW_CHAR_UPPER_ARM_L,
	WW_CHAR_FOREARM_L,
	WW_CHAR_HAND_L,
	WW_CHAR_THIGH_R,
	WW_CHAR_SHIN_R,
	WW_CHAR_FOOT_R,
	WW_CHAR_THIGH_L,
	WW_CHAR_SHIN_L,
	WW_CHAR_FOOT_L,
	WW_CHAR_SWORD,
	WW_CHARACTER_BODY_COUNT
} wwCharacterPart;

/// Joints of a character, in creation order (each joint's B is the part it names).
typedef enum wwCharacterJoint
{
	WW_CHARJ_SPINE = 0, ///< pelvis-spine, ball
	WW_CHARJ_CHEST, ///< spine-chest, ball
	WW_CHARJ_NECK, ///< chest-head, ball
	WW_CHARJ_SHOULDER_R, ///< chest-upper arm, ball
	WW_CHARJ_ELBOW_R, ///< hinge
	WW_CHARJ_WRIST_R, ///< ball
	WW_CHARJ_SHOULDER_L,
	WW_CHARJ_ELBOW_L,
	WW_CHARJ_WRIST_L,
	WW_CHARJ_HIP_R, ///< pelvis-thigh, ball
	WW_CHARJ_KNEE_R, ///< hinge
	WW_CHARJ_ANKLE_R, ///< ball
	WW_CHARJ_HIP_L,
	WW_CHARJ_KNEE_L,
	WW_CHARJ_ANKLE_L,
	WW_CHARACTER_JOINT_COUNT,
	/// The off hand on the pommel (two-handed only): a ball joint whose force is the grip's.
	WW_CHARJ_GRIP_L = WW_CHARACTER_JOINT_COUNT,
} wwCharacterJoint;

/// Motion targets.
typedef enum wwCharacterTarget
{
	WW_TARGET_RIGHT_HAND = 0, ///< the sword hand's grip point
	WW_TARGET_LEFT_HAND, ///< ignored when two-handed (the off hand follows the pommel)
	/// The sword tip. With the right-hand target it aims the blade from the grip; alone,
	/// the grip goes on the line from the shoulder to the tip, a sword length short of it.
	WW_TARGET_SWORD_TIP,
	WW_TARGET_COUNT
} wwCharacterTarget;

typedef struct wwCharacterDef
{
	wwVec3 position; ///< the point between the feet on the floor, m
	double facing; ///< rad about z (0 = facing +x)
	double height; ///< standing height, m (1.8); every length scales with it
	double mass; ///< body mass without the sword, kg (75)
	/// Multiplier of every joint's torque budget (1 = an ordinary adult; the budgets also
	/// scale with mass * height so a large unit is as able as a small one).
	double strength;
	double swordMass; ///< kg (1.4)
	double swordLength; ///< pommel to tip, m (1.0)
	bool twoHanded; ///< the left hand also holds the sword, at the pommel
	double floorHeight; ///< m
	double driveHertz; ///< joint drive stiffness, Hz (6)
	double driveDampingRatio; ///< (1)
	double friction; ///< feet and body against the floor (0.9)
	bool balance; ///< run the balance controller (true); false leaves the legs to their pose
	uint32_t group; ///< contact group of its bodies (0 = one of its own, given on creation)
} wwCharacterDef;

wwCharacterDef wwDefaultCharacterDef(void);

/// Add a character (its bodies and joints) to a physics world, standing in the bind pose:
/// upright, arms hanging, the sword held forward. Returns its index, or -1 when the
/// world cannot hold it or the definition is bad (non-positive height, mass, strength).
int32_t wwCreateCharacter(wwPhysWorld* world, const wwCharacterDef* def);

int32_t wwPhysWorld_GetCharacterCount(const wwPhysWorld* world);
/// The body id of a part (-1 for an unknown character).
int32_t wwCharacter_GetBody(const wwPhysWorld* world, int32_t character, wwCharacterPart part);
/// The joint id of a character joint (-1 when it has none, e.g. GRIP_L one-handed).
int32_t wwCharacter_GetJoint(const wwPhysWorld* world, int32_t character, wwCharacterJoint joint);

/// Set a target, a point in the pelvis frame (x forward, y left, z up, m from the pelvis
/// body's centre), or clear it (`active` false: the limb returns to its rest pose).
void wwCharacter_SetTarget(wwPhysWorld* world, int32_t character, wwCharacterTarget target, wwVec3 point, bool active);
/// Moves the whole character by (dx, dy) m and turns it by `turn` rad about the vertical
/// through its pelvis, rigidly (velocities turned with it, its facing too): a unit carrying
/// its character.
void wwCharacter_Carry(wwPhysWorld* world, int32_t character, double dx, double dy, double turn);
/// The floor under the character (the level's sector floor at its feet), m.
void wwCharacter_SetFloorHeight(wwPhysWorld* world, int32_t character, double height);
/// Change strength (every drive's budget follows).
void wwCharacter_SetStrength(wwPhysWorld* world, int32_t character, double strength);
/// Whether the character sleeps (at rest, not solved; see wwPhysWorldDef.sleep).
bool wwCharacter_IsAsleep(const wwPhysWorld* world, int32_t character);

/// World positions of points the move editor shows.
wwVec3 wwCharacter_GetSwordTip(const wwPhysWorld* world, int32_t character);
wwVec3 wwCharacter_GetSwordGrip(const wwPhysWorld* world, int32_t character);
wwVec3 wwCharacter_GetCenterOfMass(const wwPhysWorld* world, int32_t character);
/// The pelvis frame targets are given in.
wwBodyState wwCharacter_GetPelvis(const wwPhysWorld* world, int32_t character);
/// Torque used / available of a joint's drive over the last tick (0..1).
double wwCharacter_GetJointEffort(const wwPhysWorld* world, int32_t character, wwCharacterJoint joint);
/// How far the joint's drive target (the pose the IK intends this tick) lies outside the
/// joint's limits, rad (0 inside). A target past a limit cannot be met at any strength:
/// the drive presses the joint into its stop.
double wwCharacter_GetJointTargetExcess(const wwPhysWorld* world, int32_t character, wwCharacterJoint joint);

/// A hit: a character's sword touched another character's body (or sword: a block).
typedef struct wwCharacterHit
{
	int32_t attacker; ///< the sword's character
	int32_t victim; ///< the touched character
	wwCharacterPart part; ///< the touched part (WW_CHAR_SWORD: blocked)
	wwVec3 point; ///< world, m
	double relativeSpeed; ///< |relative velocity| of the touching points at the start of the tick, m/s
	/// Impulse on the victim's part over the tick (N s), summed exactly over substeps; the
	/// sword received its negative.
	wwVec3 impulse;
} wwCharacterHit;

/// The hits of the last tick, in the order the contacts were found.
const wwCharacterHit* wwPhysWorld_GetHits(const wwPhysWorld* world, int32_t* count);

/// Add a character to a world (of units and a level): the world's bodies part keeps its
/// characters in one physics world that steps after the units every tick and enters
/// the world's snapshot and hash (only once it has a character). Returns the
/// character's index, or -1 for a bad world or definition, or past 64 characters.
int32_t wwWorld_CreateCharacter(wwContext* context, wwWorldId world, const wwCharacterDef* def);
/// The physics world of a world's characters, for targets and outputs (NULL: none yet).
wwPhysWorld* wwWorld_GetPhysics(wwContext* context, wwWorldId world);

// ---- units playing moves (docs/moves.md, "Moves in levels") ----
// A unit that plays a move gets a character (the move's), standing where the unit stands:
// each tick before the physics step the character is carried by the unit's move and turn
// (every body moved and turned together about the pelvis, velocities with them) and stands
// on the unit's sector floor; the move's targets drive it from the tick it starts.

/// Map units of a level per metre of a character (Doom's 56-unit player is 1.75 m).
#define WW_MAP_UNITS_PER_METRE 32.0
/// Moves a world's library holds; characters units may have (the world's characters).
#define WW_WORLD_MOVES 64
/// Longest move name, bytes.
#define WW_MOVE_NAME_MAX 64

/// Adds a move (its words, as wwMove_Read reads them) to the world's library under a name
/// (UTF-8, 1..WW_MOVE_NAME_MAX bytes); returns its index, or -1 for bad words, a bad or
/// taken name, a full library or out of memory. The library is the host's, like the level:
/// neither snapshot nor hash (a restore keeps it); a unit's playing of a move is state.
int32_t wwWorld_AddMove(
	wwContext* context, wwWorldId world, const double* words, size_t count, const char* name, size_t nameLength);
/// Replaces library move `index` (below the library's count) with these words and name (its
/// own or one no other move has): the editor's live edit of a move. A unit playing it drives
/// toward the new keys from the next tick. Returns `index`, or -1 refused (library unchanged).
int32_t wwWorld_SetMove(
	wwContext* context, wwWorldId world, int32_t index, const double* words, size_t count, const char* name, size_t nameLength);
/// Keeps the library's first `count` moves and drops the rest (a move deleted or the library
/// reordered); a unit playing a dropped move stops playing it, its last targets staying. False
/// for a bad world or a count above the library's.
bool wwWorld_TruncateMoves(wwContext* context, wwWorldId world, int32_t count);
/// Plays library move `move` on the unit from the next tick (replacing one it plays); the
/// first play gives the unit the move's character. False for a stale unit or move, or when
/// the world has WW_WORLD_MOVES characters.
bool wwUnit_PlayMove(wwContext* context, wwUnitId unit, int32_t move);

/// A unit's character, for the views.
typedef struct wwUnitCharacter
{
	wwUnitId unit;
	int32_t character; ///< index in wwWorld_GetPhysics's world
	int32_t move; ///< the move it plays, -1 none
} wwUnitCharacter;
/// The characters that belong to live units, in character order; returns the number written.
uint32_t wwWorld_GetUnitCharacters(const wwContext* context, wwWorldId world, wwUnitCharacter* out, uint32_t capacity);
