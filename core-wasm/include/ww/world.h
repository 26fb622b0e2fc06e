// Wrightwood core: unit movement (docs/units.md).
//
// A world moves units over a loaded level at a fixed tick: state-based movement
// (WaitingForPath, IncrementWaypoint, ReachedGoal), pathfinding over sectors and
// portals, hard-radius collision with a grid broad phase and sub-stepped moves,
// predicted positions, the four cooperation cases of Pottinger's "Coordinated Unit
// Movement" (Game Developer, 1999), groups and formations, and walk mode's player (a
// first-person body the units avoid and cannot overlap). Everything is deterministic:
// the same calls give the same wwWorld_Hash natively and in wasm.
//
// Results are read after each step as flat arrays (wwWorld_GetUnitStates,
// wwWorld_GetCollisions); there are no callbacks. Ids are small values with a
// generation: a stale id (destroyed unit) is ignored by every call.
#pragma once

#include "ww/base.h"
#include "ww/level.h"
#include "ww/math.h"

/// Worlds per context.
#define WW_MAX_WORLDS 16
/// Units per world (ids pack into 16 bits for JavaScript).
#define WW_MAX_UNITS 65535
/// Groups per world.
#define WW_MAX_GROUPS 1024
/// Points of one order (waypoints of FollowWaypoints / Patrol).
#define WW_MAX_ORDER_POINTS 16
/// Corners of a stored path; a longer path is followed in pieces (repath at the end).
#define WW_MAX_PATH_POINTS 24
/// Custom formation slots.
#define WW_MAX_FORMATION_SLOTS 256
/// Predicted positions kept per unit (the rolling list).
#define WW_PREDICTION_COUNT 8
/// Ticks between two predicted positions.
#define WW_PREDICTION_INTERVAL 3

typedef struct wwWorldId
{
	uint16_t index1; ///< slot + 1 (0 = null)
	uint16_t generation;
} wwWorldId;

typedef struct wwUnitId
{
	uint16_t index1; ///< unit slot + 1 (0 = null)
	uint16_t world1; ///< world slot + 1
	uint16_t generation;
} wwUnitId;

typedef struct wwGroupId
{
	uint16_t index1; ///< group slot + 1 (0 = null)
	uint16_t world1;
	uint16_t generation;
} wwGroupId;

/// The world's player (walk mode). One player per world: index1 is 1 while it exists.
typedef struct wwPlayerId
{
	uint16_t index1; ///< 1 (0 = null)
	uint16_t world1; ///< world slot + 1
	uint16_t generation; ///< bumped by every wwWorld_CreatePlayer of the world
} wwPlayerId;

static const wwWorldId wwNullWorldId = { 0, 0 };
static const wwUnitId wwNullUnitId = { 0, 0, 0 };
static const wwGroupId wwNullGroupId = { 0, 0, 0 };
static const wwPlayerId wwNullPlayerId = { 0, 0, 0 };

/// Movement state of a unit (the article's Listing 1 plus idle, hold and failure).
typedef enum wwUnitState
{
	WW_UNIT_IDLE = 0, ///< no order (or stopped)
	WW_UNIT_WAITING_FOR_PATH = 1, ///< a path request is queued
	WW_UNIT_MOVING = 2, ///< following its path (or its formation slot)
	WW_UNIT_INCREMENT_WAYPOINT = 3, ///< passing a waypoint (seen only for one tick)
	WW_UNIT_REACHED_GOAL = 4, ///< arrived at the last point of its order
	WW_UNIT_HOLDING = 5, ///< hold order: never moves, never yields
	WW_UNIT_PATH_FAILED = 6, ///< no path for its size from here to the goal
} wwUnitState;

/// Flags of wwUnitStateRecord.flags: what cooperation is doing to the unit now.
#define WW_UNIT_FLAG_MOVING_OUT 1u ///< moving to a get-out-of-the-way point (cases 1, 3.1, 3.3)
#define WW_UNIT_FLAG_PAUSED 2u ///< paused by a higher-priority unit (case 4.2)
#define WW_UNIT_FLAG_SLOWED 4u ///< slowed by a higher-priority unit (case 4.3)
#define WW_UNIT_FLAG_AVOIDING 8u ///< steering around a unit (case 3.2)
#define WW_UNIT_FLAG_WAITING 16u ///< waiting for a unit to get out of the way (case 3.1)
#define WW_UNIT_FLAG_IN_FORMATION 32u ///< following a formation slot
#define WW_UNIT_FLAG_RETURNING 64u ///< returning to where it was before moving out
#define WW_UNIT_FLAG_ESCAPING 128u ///< stuck in a jam: heading for an escape point beside its way

typedef enum wwPatrolMode
{
	WW_PATROL_LOOP = 0, ///< 0, 1, .., n-1, 0, 1, ..
	WW_PATROL_PING_PONG = 1, ///< 0, 1, .., n-1, n-2, .., 0, 1, ..
} wwPatrolMode;

typedef enum wwCollisionState
{
	WW_COLLISION_UNRESOLVED = 0,
	WW_COLLISION_RESOLVING = 1,
	WW_COLLISION_RESOLVED = 2, ///< remembered until its timeout, so units do not flip-flop
} wwCollisionState;

/// How a collision was (or is being) resolved: the article's cases.
typedef enum wwCooperation
{
	WW_COOP_NONE = 0,
	WW_COOP_BOTH_STOPPED = 10, ///< case 1: the lower-priority unit makes the shortest move out
	WW_COOP_ASK_MOVE = 31, ///< case 3.1: the stopped unit moves to let us pass our get-to point
	WW_COOP_AVOID = 32, ///< case 3.2: we steer around it
	WW_COOP_PUSH = 33, ///< case 3.3: we push it along our path
	WW_COOP_REPATH = 34, ///< case 3.4: stop and repath
	WW_COOP_PAUSE = 42, ///< case 4.2: the lower-priority mover pauses (then case 3)
	WW_COOP_SLOW = 43, ///< case 4.3: the lower-priority mover slows down
} wwCooperation;

/// Definition of a world.
typedef struct wwWorldDef
{
	wwLevelId level; ///< the level units move on (required)
	double timeStep; ///< seconds per tick (default 1/60)
	uint32_t pathBudget; ///< A* node expansions per tick, shared by all requests in order (default 4096)
	uint32_t unitCapacity; ///< initial unit storage; grows as needed (default 256)
	double rememberTime; ///< seconds a resolved collision is remembered (default 1.5)
	double gridCellSize; ///< broad-phase cell side in map units; 0 = from the largest soft radius (default 0)
	uint32_t seed; ///< seeds the world's random source (deadlock escapes); same seed, same run (default 0)
} wwWorldDef;

/// Definition of a unit. All lengths in map units, times in seconds.
typedef struct wwUnitDef
{
	wwVec2 position; ///< map units
	double heading; ///< radians, 0 = +x, counter-clockwise (default 0)
	double hardRadius; ///< never overlapped by another unit's hard radius, kept from walls, map units (default 16)
	double softRadius; ///< preferred spacing, used for future collisions, map units (default 24)
	double height; ///< needs this ceiling clearance, map units (default 56)
	double stepHeight; ///< highest floor step it climbs, map units (default 24)
	double maxSpeed; ///< map units per second (default 160)
	double acceleration; ///< map units per second squared (default 640)
	double deceleration; ///< map units per second squared (default 960)
	double turnRate; ///< radians per second (default 2 pi)
	double turnRadius; ///< tightest turn circle at speed, map units; 0 = turnRate only (default 0)
	double arriveDistance; ///< a waypoint counts as reached within this, map units (default hardRadius / 2)
	int32_t priority; ///< higher wins cooperation; ties go to the older unit (default 0)
	wwGroupId group; ///< group or formation to join (default null)
	uint32_t userTag; ///< free for the host (default 0)
} wwUnitDef;

typedef enum wwFormationShape
{
	WW_FORMATION_NONE = 0, ///< a loose group: members keep their offsets from the group centre at the order
	WW_FORMATION_LINE = 1, ///< one rank across the facing
	WW_FORMATION_BOX = 2, ///< ranks of ceil(sqrt(n)) columns
	WW_FORMATION_WEDGE = 3, ///< a V with the first member at the tip
	WW_FORMATION_CUSTOM = 4, ///< slot offsets given in the def
} wwFormationShape;

/// Definition of a group or formation.
typedef struct wwGroupDef
{
	wwFormationShape shape; ///< default WW_FORMATION_BOX
	double spacing; ///< distance between neighbouring slots, map units (default 48)
	double turnRate; ///< how fast the formation wheels, radians per second (default pi / 2)
	double facing; ///< initial facing, radians (default 0)
	uint32_t slotCount; ///< custom slots, <= WW_MAX_FORMATION_SLOTS (default 0)
	/// Custom slot offsets (x forward, y left of the facing), map units. Last, so the other
	/// fields sit at the same offsets in wasm32 and on 64-bit hosts (the scenario replay).
	const wwVec2* slots;
} wwGroupDef;

/// Definition of the walk-mode player: a first-person body stepped on the world's tick by
/// the movement and collision code of wwLevel_Walk. Lengths in map units, times in seconds.
typedef struct wwPlayerDef
{
	wwVec2 position; ///< map units
	double feet; ///< height of the feet, map units; below the floor of its sector = standing on it (default -1e9)
	double yaw; ///< view direction, radians, 0 = +x, counter-clockwise (default 0)
	double maxSpeed; ///< input velocities are clamped to this, map units per second (default 320)
	wwWalkerDef walker; ///< radius, height, step height, gravity (default wwDefaultWalkerDef())
} wwPlayerDef;

/// The player's intended move, held until the next wwPlayer_SetInput: the input stream.
typedef struct wwPlayerInput
{
	wwVec2 velocity; ///< horizontal move, map units per second (clamped to maxSpeed)
	double yaw; ///< view direction, radians (not state the movement reads; kept for the views)
} wwPlayerInput;

/// The player after a step.
typedef struct wwPlayerState
{
	wwVec2 position; ///< map units
	double feet; ///< height of the feet, map units
	double verticalSpeed; ///< map units per second, up positive
	double yaw; ///< radians, as last set
	int32_t sector; ///< sector under the player, -1 outside every sector
	bool onGround; ///< feet on the sector floor
	bool blocked; ///< its last move was cut short by a unit
	wwPlayerId id;
} wwPlayerState;

/// One unit's state after a step.
typedef struct wwUnitStateRecord
{
	wwVec2 position; ///< map units
	double heading; ///< radians in (-pi, pi]
	double speed; ///< map units per second
	wwUnitState state;
	int32_t sector; ///< sector under the unit, -1 none
	uint32_t flags; ///< WW_UNIT_FLAG_*
	wwUnitId id;
} wwUnitStateRecord;

/// One collision record after a step (pairs in first-seen order).
typedef struct wwCollisionRecord
{
	wwUnitId a, b; ///< a is the older unit
	wwCollisionState state;
	wwCooperation cooperation;
	bool immediate; ///< in contact now (else a future collision from predictions)
	int32_t ticksAhead; ///< ticks until the predicted collision (0 immediate)
} wwCollisionRecord;

/// Counters of the last step (and totals), for tests and benchmarks.
typedef struct wwWorldCounters
{
	uint64_t tick; ///< ticks stepped so far
	uint32_t unitCount;
	uint32_t pathsSolved; ///< path requests completed in the last step
	uint32_t pathsQueued; ///< requests still waiting after the last step
	uint32_t nodesExpanded; ///< A* expansions in the last step
	uint32_t collisionCount; ///< live collision records
	uint32_t blockedMoves; ///< sub-steps refused to keep hard radii apart, last step
	uint64_t repaths; ///< total repaths (cooperation case 3.4 and geometry edits)
	double worstOverlap; ///< largest hard-radius overlap seen in the last step, map units
} wwWorldCounters;

typedef enum wwRestoreError
{
	WW_RESTORE_OK = 0,
	WW_RESTORE_TRUNCATED = 1, ///< fewer bytes than the header or the sections say
	WW_RESTORE_BAD_MAGIC = 2, ///< not "WWSN"
	WW_RESTORE_BAD_VERSION = 3,
	WW_RESTORE_BAD_VALUE = 4, ///< a count, index, enum or number out of range
	WW_RESTORE_OUT_OF_MEMORY = 5,
	WW_RESTORE_BAD_WORLD = 6, ///< invalid world id
} wwRestoreError;

wwWorldDef wwDefaultWorldDef(void);
wwUnitDef wwDefaultUnitDef(void);
wwGroupDef wwDefaultGroupDef(void);

/// Create a world on a level; null on failure (bad def, invalid level, pool full, memory).
wwWorldId wwCreateWorld(wwContext* context, const wwWorldDef* def);
void wwDestroyWorld(wwContext* context, wwWorldId world);
bool wwWorld_IsValid(const wwContext* context, wwWorldId world);

/// Swap the level (after a geometry edit). Paths through sectors whose data changed
/// are dropped and those units repath; false for invalid ids.
bool wwWorld_SetLevel(wwContext* context, wwWorldId world, wwLevelId level);

/// Advance one fixed tick of wwWorldDef.timeStep seconds.
void wwWorld_Step(wwContext* context, wwWorldId world);

/// Reseed the world's random source (as wwWorldDef.seed); false for an invalid id.
bool wwWorld_SetSeed(wwContext* context, wwWorldId world, uint32_t seed);

/// Create a unit; null if the def is invalid (non-finite, radii <= 0) or the world is full.
wwUnitId wwWorld_CreateUnit(wwContext* context, wwWorldId world, const wwUnitDef* def);
void wwWorld_DestroyUnit(wwContext* context, wwUnitId unit);
bool wwUnit_IsValid(const wwContext* context, wwUnitId unit);

/// Orders replace the current order. False for stale ids, bad points or counts.
bool wwUnit_MoveTo(wwContext* context, wwUnitId unit, wwVec2 goal);
bool wwUnit_FollowWaypoints(wwContext* context, wwUnitId unit, const wwVec2* points, uint32_t count);
bool wwUnit_Patrol(wwContext* context, wwUnitId unit, const wwVec2* points, uint32_t count, wwPatrolMode mode);
/// Stop: decelerate and stay; may still be asked to move out of the way.
bool wwUnit_Stop(wwContext* context, wwUnitId unit);
/// Hold: stop and never move (not even when asked to).
bool wwUnit_Hold(wwContext* context, wwUnitId unit);
bool wwUnit_GetState(const wwContext* context, wwUnitId unit, wwUnitStateRecord* out);
/// The unit's predicted positions (count <= WW_PREDICTION_COUNT written), oldest first.
uint32_t wwUnit_GetPredictions(const wwContext* context, wwUnitId unit, wwVec2* out, uint32_t capacity);

/// Change a live unit's body and movement parameters in place (an edit while the
/// simulation runs). Kept: position, heading, speed, state, order, path progress,
/// group and slot; def->position, heading, group and userTag are ignored. A moving
/// unit whose hard radius, height or step height changed repaths (its old path may
/// no longer fit). False for a stale id or an invalid def (same rules as CreateUnit).
bool wwUnit_SetDef(wwContext* context, wwUnitId unit, const wwUnitDef* def);

/// The corners of the unit's stored path not yet reached, the one it steers to
/// first; returns the number written (<= WW_MAX_PATH_POINTS). 0 when it has no
/// path or follows a formation slot.
uint32_t wwUnit_GetPath(const wwContext* context, wwUnitId unit, wwVec2* out, uint32_t capacity);

/// What a unit is doing, for inspection and debug overlays.
typedef struct wwUnitInfo
{
	uint32_t orderKind; ///< 0 none (idle, stopped or holding), 1 move / waypoints, 2 patrol, 3 formation slot
	uint32_t orderIndex; ///< order point it heads for (0-based)
	uint32_t orderCount; ///< points of the order
	uint32_t cornersLeft; ///< path corners not yet reached
	wwGroupId group; ///< null when not in a group
	uint32_t groupIndex; ///< member index in the group (join order)
	bool hasSlot; ///< slot holds the member's formation slot now
	wwVec2 slot; ///< map units
} wwUnitInfo;
bool wwUnit_GetInfo(const wwContext* context, wwUnitId unit, wwUnitInfo* out);

/// Groups and formations. A unit belongs to at most one group.
wwGroupId wwWorld_CreateGroup(wwContext* context, wwWorldId world, const wwGroupDef* def);
/// Destroy a group; its members leave it (those it was moving in formation stop).
/// Stale ids are ignored.
void wwWorld_DestroyGroup(wwContext* context, wwGroupId group);
/// Join a group (leaving any other); the unit keeps its own order until the next
/// wwGroup_MoveTo. False for stale ids or a unit of another world.
bool wwGroup_AddUnit(wwContext* context, wwGroupId group, wwUnitId unit);
/// Leave the group (a live edit: everything else about the unit is kept). A member the
/// group was moving (following its slot, or going to a re-form slot of a broken
/// formation) stops where it is, as wwUnit_Stop. The other members keep their slots
/// until the next wwGroup_MoveTo. False for stale ids or a unit not in this group.
bool wwGroup_RemoveUnit(wwContext* context, wwGroupId group, wwUnitId unit);
/// Change a group's shape, spacing, turn rate and custom slots in place (a live edit;
/// the same rules as wwWorld_CreateGroup). Kept: anchor, path, mode, members. A group
/// with no order yet also takes def->facing; a group order in progress keeps its
/// facing and its members take their new slots at once (arrived members walk to them);
/// a loose group that stays loose keeps its offsets. False for a stale id or a bad def.
bool wwGroup_SetDef(wwContext* context, wwGroupId group, const wwGroupDef* def);
/// Order the whole group: formations move formed, break at gaps narrower than their
/// width and re-form beyond; loose groups keep their members together.
bool wwGroup_MoveTo(wwContext* context, wwGroupId group, wwVec2 goal);
typedef enum wwGroupMode
{
	WW_GROUP_IDLE = 0,
	WW_GROUP_WAITING_FOR_PATH = 1,
	WW_GROUP_FORMED = 2, ///< moving in formation
	WW_GROUP_BROKEN = 3, ///< broken to pass a narrow gap, members going to re-form slots
	WW_GROUP_ARRIVED = 4,
	WW_GROUP_FAILED = 5,
} wwGroupMode;
typedef struct wwGroupState
{
	wwVec2 anchor; ///< formation centre, map units
	double facing; ///< radians
	wwGroupMode mode;
	uint32_t memberCount;
	uint32_t breakCount; ///< times the formation broke for a gap
	double width; ///< across the facing: the slots' extent plus the largest hard radius each side (0 before an order)
} wwGroupState;
bool wwGroup_GetState(const wwContext* context, wwGroupId group, wwGroupState* out);
/// Where member `index` (join order) should stand now: its formation slot; while the formation is
/// broken, its slot round the re-form point; once arrived, the slot placed on arrival.
bool wwGroup_GetSlot(const wwContext* context, wwGroupId group, uint32_t index, wwVec2* out);

/// The walk-mode player. A world has at most one: creating it again replaces it (a new
/// generation; the old id goes stale). On each wwWorld_Step, after the units have moved,
/// the player moves by its input velocity times the tick with wwLevel_Walk's code (walls at
/// arm's length, sliding, steps, low ceilings, gravity, portals), its move clipped and slid
/// against every unit's hard radius. The units see it in their broad phase as a holding unit
/// of the player's radius: they avoid it, wait for it and never overlap it. A world without
/// a player steps exactly as before (and keeps its hash).
wwPlayerDef wwDefaultPlayerDef(void);
/// Null if the def is invalid (non-finite, radius <= 0, height <= 0) or the world id is stale.
wwPlayerId wwWorld_CreatePlayer(wwContext* context, wwWorldId world, const wwPlayerDef* def);
void wwWorld_DestroyPlayer(wwContext* context, wwPlayerId player);
bool wwPlayer_IsValid(const wwContext* context, wwPlayerId player);
/// The move for the next ticks (held until changed). False for a stale id or non-finite input.
bool wwPlayer_SetInput(wwContext* context, wwPlayerId player, wwPlayerInput input);
bool wwPlayer_GetState(const wwContext* context, wwPlayerId player, wwPlayerState* out);
/// The player presses use (a Doom switch or door): on the next step the level's scripts
/// look along its yaw for an edge with `on use` handlers within WW_SCRIPT_USE_RANGE map
/// units (ww/script.h, docs/scripting.md "Edge events"). Held for that one step only.
bool wwPlayer_Use(wwContext* context, wwPlayerId player);

/// Unit states in creation (slot) order; returns the number written (<= capacity).
uint32_t wwWorld_GetUnitStates(const wwContext* context, wwWorldId world, wwUnitStateRecord* out, uint32_t capacity);
/// Collision records; returns the number written.
uint32_t wwWorld_GetCollisions(const wwContext* context, wwWorldId world, wwCollisionRecord* out, uint32_t capacity);
uint32_t wwWorld_GetUnitCount(const wwContext* context, wwWorldId world);
wwWorldCounters wwWorld_GetCounters(const wwContext* context, wwWorldId world);

/// The world's navigation mesh: its sectors cut into triangles, joined across portals
/// (docs/units.md, "Pathfinding"). Derived from the level (wwWorld_SetLevel builds it,
/// cutting again only the sectors whose outline changed): in neither snapshot nor hash.
typedef struct wwNavMeshInfo
{
	uint32_t triangleCount;
	uint32_t unmeshedSectors; ///< sectors without triangles (over WW_NAV_MAX_SECTOR_EDGES edges, or loops that cross)
	uint32_t unlinkedPortals; ///< portal sides with no twin side in the neighbour (such a mesh never says "no path")
	uint32_t rebuiltSectors; ///< sectors cut by the last build (the others kept their triangles)
} wwNavMeshInfo;
wwNavMeshInfo wwWorld_GetNavMeshInfo(const wwContext* context, wwWorldId world);
/// Twice the summed area of a sector's triangles, square map units (exact); -1 for a bad sector.
int64_t wwWorld_GetNavSectorDoubleArea(const wwContext* context, wwWorldId world, int32_t sector);
/// A path as a unit of that radius, height and step height would get it (the same search),
/// without a unit: writes at most `capacity` corners, the goal last (unless the path is
/// longer than WW_MAX_PATH_POINTS corners: then its first piece). Returns the count, 0 when
/// there is no path. Reads the world only (its A* scratch aside).
uint32_t wwWorld_FindPath(wwContext* context, wwWorldId world, wwVec2 start, wwVec2 goal, double radius, double height,
	double stepHeight, wwVec2* out, uint32_t capacity);

/// The narrowest portal on the widest route between two points, for a body of that height
/// and step height (any width): the route every wider body is refused on. A unit of hard
/// radius r passes when 2r <= width; a formation breaks where width < its wwGroupState.width.
typedef struct wwRouteNarrowest
{
	double width; ///< map units; INFINITY when the route crosses no portal
	int32_t sectorA, sectorB; ///< the sectors that portal joins, -1 when none
	wwVec2 at; ///< the portal's midpoint (the goal when none)
} wwRouteNarrowest;
/// False when no route joins the points at any width (or outside the level, or a bad id).
/// Reads the world's heights (a closed door closes its portal). Derived, not state.
bool wwWorld_GetRouteNarrowest(const wwContext* context, wwWorldId world, wwVec2 start, wwVec2 goal, double height,
	double stepHeight, wwRouteNarrowest* out);

/// 64-bit FNV-1a over the simulation state, field by field in slot order, so a record layout
/// change keeps it (the fields: docs/core.md); 0 for an invalid id.
uint64_t wwWorld_Hash(const wwContext* context, wwWorldId world);

/// Snapshot size in bytes (0 for an invalid id).
size_t wwWorld_GetSnapshotSize(const wwContext* context, wwWorldId world);
/// Write the snapshot; returns bytes written, 0 when capacity is too small.
size_t wwWorld_Snapshot(const wwContext* context, wwWorldId world, void* bytes, size_t capacity);
/// Replace the world's state (not its level) with a snapshot; every byte is checked
/// first and the world is left unchanged on error.
wwRestoreError wwWorld_Restore(wwContext* context, wwWorldId world, const void* bytes, size_t size);

/// Own trigonometry (no libm): deterministic on every target, used by the simulation.
double wwSin(double x);
double wwCos(double x);
double wwAtan2(double y, double x);
