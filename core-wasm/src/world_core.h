// Private world declarations: the unit, group, collision and path-request records.
//
// Every record is plain data with fixed-size fields and explicit padding, stored in
// flat arrays indexed by slot: the snapshot is those arrays' bytes, and iteration is
// always in slot order (deterministic). The state hash (wwWorld_Hash, world.c) reads
// the fields one by one: a field added here must be added there and to docs/core.md.
#pragma once

#include "core.h"
#include "navmesh.h"
#include "ww/world.h"

#include <math.h>

#define WW_NO_INDEX 0xffffffffu

typedef enum wwOrderKind
{
	WW_ORDER_NONE = 0,
	WW_ORDER_MOVE = 1, // MoveTo and FollowWaypoints
	WW_ORDER_PATROL = 2,
	WW_ORDER_FORMATION = 3, // following a group slot (no own path while formed)
} wwOrderKind;

// One unit. Hot kinematics first.
// Field order is for the cache: what the neighbour scans read of other units comes
// first (position, heading, speed, size), the prediction list next; every double comes
// before the first integer (restore checks the doubles up to predTick in one sweep).
// 512 bytes: a whole number of cache lines, so the hot first fields of every record
// sit alike in their line (a static assertion in world.c keeps it so).
typedef struct wwUnit
{
	double x, y; // position, map units
	double dirX, dirY; // heading as a unit vector (no trig in the hot path)
	double speed; // map units per second along the heading
	double hard, soft; // hard and soft movement radii, map units
	double maxSpeed;
	double accel, decel, turnRate, turnRadius, arrive;
	double speedScale; // cooperation limit for this tick (1 = free, 0 = paused)
	double height, stepHeight;
	// Rolling list of predicted positions: sample k is at tick predTick + k * WW_PREDICTION_INTERVAL.
	double predMinX, predMinY, predMaxX, predMaxY; // bounds of the samples
	double predX[WW_PREDICTION_COUNT], predY[WW_PREDICTION_COUNT];
	// Prediction frontier: the integrator state at the last sample.
	double fx, fy, fdirX, fdirY, fspeed;
	double outX, outY; // move-out target (cases 1, 3.1, 3.3)
	double homeX, homeY; // where it stood before moving out
	double avoidX, avoidY; // detour point (case 3.2)
	double slotX, slotY; // formation slot target
	double slotSpeed; // formation anchor speed (members match it)
	double offX, offY; // offset in the formation frame (x forward, y left), map units
	double escapeX, escapeY; // deadlock escape point (escapeTicks > 0)
	uint64_t predTick; // tick of the first sample
	uint32_t predHead; // ring index of the first sample
	uint32_t fcorner; // path corner the frontier steers to
	int32_t priority;
	int32_t sector;
	uint32_t group; // group slot or WW_NO_INDEX
	uint32_t groupIndex; // member index in the group
	uint32_t userTag;
	uint32_t orderSerial; // bumped by every new order (invalidates remembered collisions)
	uint32_t blockedBy; // unit slot that refused our last sub-step, or WW_NO_INDEX
	uint32_t blockedTicks; // consecutive ticks with a refused sub-step
	uint32_t flags; // WW_UNIT_FLAG_*
	uint32_t stuckTicks; // consecutive ticks with a target but (almost) no progress
	uint8_t alive;
	uint8_t state; // wwUnitState
	uint8_t order; // wwOrderKind
	uint8_t moveOut; // 1 stepped aside (waits), 2 returning home, 3 case-1 shortest move
	uint8_t avoiding;
	uint8_t predDirty;
	uint8_t pathPartial; // the stored path stops short of the order point
	uint8_t finalPoint; // the current order point is the last (decelerate to stop)
	uint16_t escapeTicks; // ticks left of the deadlock escape
	uint16_t predAdjusts; // consecutive small corrections (too many: rebuild)
	uint16_t veerTicks; // ticks left of keeping right harder (head-on and blocked movers, 12 at most)
	uint16_t generation;
	uint8_t crowd; // neighbours within the gap-steering sight at the last sampling (a density measure)
	uint8_t avoidPick; // gap steering's last choice: 0 straight, else 1 + candidate (kept on the off tick)
	uint8_t patrolMode;
	int8_t patrolStep; // +1 or -1 (ping-pong direction)
	uint8_t wallTicks; // ticks left of following a wall round an obstacle (WW_WALL_FOLLOW_TICKS at most)
	uint8_t wallMemory; // ticks left during which a new wall follow keeps the last side
	int8_t wallSide; // side of the last wall follow: -1 wall on the left, +1 on the right, 0 none yet
	uint8_t player; // 1: the player's proxy, a holding unit hidden from the API (player.c)
} wwUnit;

// The unit's order points and its path to the current one. The counts come first, by
// the first corners (the path follower reads them every tick); every double is after
// sectorMask (restore checks them in one sweep).
typedef struct wwUnitPath
{
	uint32_t cornerCount, cornerIndex;
	uint32_t orderCount, orderIndex;
	uint64_t sectorMask; // bit (sector & 63) of every sector the path crosses (repath on edits)
	wwVec2 corners[WW_MAX_PATH_POINTS]; // x and y side by side: one cache line per corner read
	double orderX[WW_MAX_ORDER_POINTS], orderY[WW_MAX_ORDER_POINTS];
} wwUnitPath;

typedef struct wwCollision
{
	double getToX, getToY; // the mover's get-to point
	double dirX, dirY; // the mover's direction when the collision was handled
	uint64_t expireTick; // resolved: forget after; resolving: give up after
	uint32_t a, b; // unit slots, a < b
	uint32_t orderA, orderB; // order serials when recorded
	int32_t ticksAhead;
	uint8_t state; // wwCollisionState
	uint8_t coop; // wwCooperation
	uint8_t immediate;
	uint8_t actorIsB; // the unit that acts (higher priority / the mover) is b
	uint8_t hardInevitable;
	uint8_t seen; // detected again this tick
	uint8_t pad[6];
} wwCollision;

typedef struct wwGroup
{
	double anchorX, anchorY, facing, targetFacing;
	double goalX, goalY;
	double speed; // anchor speed this tick
	double spacing, turnRate;
	double reformX, reformY, reformFacing;
	double cornerX[WW_MAX_PATH_POINTS], cornerY[WW_MAX_PATH_POINTS];
	double width; // formation extent across the facing, map units
	uint64_t brokenTick;
	uint32_t cornerCount, cornerIndex;
	uint32_t narrowCorner; // corner index just past the first too-narrow portal, or WW_NO_INDEX
	uint32_t memberCount; // members joined (indices are never reused)
	uint32_t firstSlot; // custom slots: offset into the world's slotOffsets
	uint32_t slotCount; // custom slots given at creation
	uint32_t breakCount;
	uint32_t shape;
	uint32_t jamTicks; // formed: consecutive ticks with members far behind their slots; arrived: ticks since arrival
	uint32_t settled; // arrived and the final slots are placed (ww_SettleSlots); 0 while moving
	uint16_t generation;
	uint8_t alive;
	uint8_t mode; // wwGroupMode
	uint8_t pathPending;
	uint8_t pad[3];
} wwGroup;

// The walk-mode player (player.c): one per world, in the snapshot as one record whether
// alive or not (its generation survives a destroy). Every double comes first. The units
// meet it through a proxy: a holding unit of the player's radius in an ordinary unit slot
// (flag wwUnit.player), hidden from the public API and moved to the player after each tick.
typedef struct wwPlayer
{
	double x, y; // position, map units
	double feet, verticalSpeed; // map units, map units per second (up positive)
	double yaw; // radians (the views' facing; the movement does not read it)
	double vx, vy; // input velocity, map units per second (clamped to maxSpeed)
	double maxSpeed;
	double radius, height, stepHeight, gravity; // the wwWalkerDef
	int32_t sector; // -1 outside every sector
	uint32_t unit; // slot of its proxy unit (the units' view of it), WW_NO_INDEX when no player
	uint16_t generation;
	uint8_t alive;
	uint8_t onGround;
	uint8_t blocked; // a unit cut its last move short
	uint8_t use; // wwPlayer_Use since the last step: the scripts' use ray runs on this step, then it clears
	uint8_t pad[2];
} wwPlayer;

typedef struct wwPathRequest
{
	uint32_t unit; // unit slot, or group slot | 0x80000000
	uint32_t serial; // orderSerial at request time (stale requests are dropped)
} wwPathRequest;

typedef struct wwNavPortal
{
	double ax, ay, bx, by; // endpoints; sector s0 lies on the left of a->b
	double mx, my, width;
	int32_t s0, s1;
	uint32_t blocking;
} wwNavPortal;

// One portal as the search leaving a sector meets it (the sector's portals in a row, so
// the search reads them side by side instead of the portals' own records).
typedef struct wwNavLink
{
	double mx, my; // the portal's midpoint
	uint32_t portal;
	int32_t to; // the sector beyond
	uint8_t way; // 1: leaving s0 (into s1), 2: leaving s1
	uint8_t pad[7];
} wwNavLink;

// A portal's A* record, valid while visit == the search's stamp (one record per portal, so a
// neighbour's checks read one cache line, not five arrays).
typedef struct wwNavPortalNode
{
	double g; // cost to the portal's midpoint
	uint32_t visit; // search stamp
	// While refusedStamp == stamp: bit 0 the body may not cross it from s0 into s1, bit 1 from
	// s1 into s0 (asked once per search, not again from every portal of the sector).
	uint32_t refusedStamp;
	uint32_t parent; // previous portal (WW_NO_INDEX: none)
	uint32_t heapPos;
	int32_t into; // sector entered through the portal
	uint8_t closed, refused;
	uint8_t pad[2];
} wwNavPortalNode;

// The portal search's landmark table for one body size (path_landmarks.c).
typedef struct wwPortalLandmarks
{
	double radius, height, step; // the body it is for
	double* d; // per portal, WW_NAV_LANDMARKS distances (INFINITY: not joined); NULL: the slot is free
	uint32_t used; // the graph's landmarkClock when last used
} wwPortalLandmarks;

typedef struct wwNavGraph
{
	uint32_t sectorCount, portalCount;
	wwNavPortal* portals;
	uint32_t* sectorFirst; // portals of sector s: sectorPortals[sectorFirst[s] .. sectorFirst[s + 1])
	uint32_t* sectorPortals;
	wwNavLink* links; // beside sectorPortals: the same portals as seen from that sector
	uint32_t* edgePortal; // per level edge: its portal (the twin's, when the twin made it); WW_NO_INDEX none
	wwNavMesh mesh; // the triangles inside sectors (navmesh.c): paths where a straight leg would hit a wall
	// A* scratch (allocated with the graph: a query allocates nothing)
	wwNavPortalNode* node;
	wwNavOpen* heap; // the open portals: f and the portal (in .tri)
	uint32_t stamp;
	// Landmark tables, one per body size lately searched for (worked out on first use).
	wwPortalLandmarks landmarks[WW_NAV_LANDMARK_BODIES];
	uint32_t landmarkClock;
} wwNavGraph;

// The snapshot covers the arrays below plus `scalars`; the hash, their fields (world.c).
typedef struct wwWorldScalars
{
	uint64_t tick;
	uint64_t repaths;
	uint64_t random; // the random source (splitmix64 state), seeded by wwWorldDef.seed / wwWorld_SetSeed
	uint32_t unitCount; // slots in use (high-water mark)
	uint32_t groupCount; // group slots in use (high-water mark)
	uint32_t collisionCount;
	uint32_t requestHead, requestCount;
	uint32_t slotOffsetCount;
	uint32_t freeUnit; // head of the free list of unit slots (WW_NO_INDEX none)
	uint32_t pad;
} wwWorldScalars;

// One unit in the broad-phase grid: where it was at the start of the tick (packed,
// so neighbour scans read contiguous memory rather than whole unit records).
// A unit as the neighbour scans see it, copied when the grid is built (so a scan reads
// its cell's entries in a row and touches another unit's record only for the few that
// pass these tests).
typedef struct wwCellEntry
{
	double x, y, vx, vy, hard, soft;
	double predMinX, predMinY, predMaxX, predMaxY; // bounds of the predicted positions
	uint32_t unit;
	uint8_t shared; // a mover that shares avoidance (not holding, has an order or moves out)
	uint8_t yields; // 1 stopped and not holding (can be asked to make way), 2 making way now, 3 as 1 on its goal; 0 else
	uint8_t moving; // has an order to carry out or is not at rest (ww_UnitIsMoving or speed > 0)
	uint8_t due; // checks its future collisions this tick (ww_DetectCollisions: every WW_PREDICTION_INTERVAL, staggered)
} wwCellEntry;

// The world's parts (src/world_part.h), in tick order.
typedef enum wwPartId
{
	WW_PART_MOVERS,
	WW_PART_BODIES,
	WW_PART_SCRIPTS,
	WW_PART_LIGHTS,
	WW_PART_COUNT
} wwPartId;

// wwCos and wwSin of the last turn step the integrator asked for (units of one kind turn
// by the same step every tick: the trig runs once). A cache of a pure function, not state;
// NaN angles: empty.
typedef struct wwTurnMemo
{
	double cosAngle, cos;
	double sinAngle, sin;
} wwTurnMemo;

typedef struct wwWorld
{
	wwContext* context;
	wwLevelId level;
	double dt;
	uint32_t pathBudget;
	double rememberTime;
	double gridCellFixed;
	wwWorldScalars s;
	uint32_t unitCapacity;
	wwUnit* units;
	wwUnitPath* paths;
	uint32_t* nextFree; // free-list links per unit slot
	wwGroup* groups;
	uint32_t groupCapacity;
	wwVec2* slotOffsets; // custom formation slot offsets of every group
	uint32_t slotOffsetCapacity;
	wwCollision* collisions;
	uint32_t collisionCapacity;
	uint32_t* collisionIndex; // open addressing: record index + 1
	uint32_t collisionIndexCapacity;
	wwPathRequest* requests; // ring buffer
	uint32_t requestCapacity;
	wwNavGraph nav;
	// Broad phase (rebuilt each tick, not part of the state).
	double gridOriginX, gridOriginY, gridCell, gridInv;
	int32_t gridW, gridH;
	uint32_t* cellStart;
	wwCellEntry* cellUnits; // units by cell, slot order within a cell
	double gridMaxMove; // the farthest any unit moves in one tick (stale-entry margin)
	wwTurnMemo turnMemo; // the integrator's trig cache (not state)
	uint32_t cellCapacity;
	const wwLevel* stuckLevel; // the level during ww_MoveUnits (not state)
	wwPlayer player; // alive = 0: no player (the world steps as before)
	wwDisc* playerDiscs; // scratch: the units near the player this tick (not state)
	uint32_t playerDiscCapacity;
	void* parts[WW_PART_COUNT]; // each part's state (world_part.h); NULL: not in use
	void* scriptDebug; // the script debugger's breakpoints and pause (script_debug.c): not state
	void* moveLibrary; // the moves units may play (phys_part.c): the host's, like the level; not state
	// Last-step counters.
	wwWorldCounters counters;
} wwWorld;

// phys_part.c: units playing moves. Frees w->moveLibrary (NULL is ignored).
void ww_MoveLibraryFree(wwContext* context, void* library);
// The move named so in the world's library, -1 when none.
int32_t ww_FindMove(const wwWorld* w, const char* name, uint32_t length);
// The last tick's hits between characters of units, as unit slot pairs (attacker, victim),
// each pair once per tick; returns the count written (at most capacity).
uint32_t ww_UnitHits(const wwWorld* w, uint32_t* attackers, uint32_t* victims, uint32_t capacity);

// script_debug.c: frees w->scriptDebug (NULL is ignored).
void ww_ScriptDebugFree(wwContext* context, void* debug);

// world.c
wwWorld* ww_GetWorld(const wwContext* context, wwWorldId id);
wwUnit* ww_GetUnit(const wwContext* context, wwUnitId id, wwWorld** world);
wwGroup* ww_GetGroup(const wwContext* context, wwGroupId id, wwWorld** world);
wwUnitId ww_MakeUnitId(const wwWorld* w, uint32_t slot);
// The movement fields of a unit as a definition (position, heading, group and tag defaults).
wwUnitDef ww_UnitDefOf(const wwUnit* u);
uint16_t ww_WorldIndex1(const wwWorld* w);
bool ww_GrowArray(wwContext* context, void** array, uint32_t* capacity, uint32_t needed, size_t size);
void ww_RequestPath(wwWorld* w, uint32_t who);
bool ww_UnitIsHigher(const wwWorld* w, uint32_t a, uint32_t b);
// Has an order it is carrying out (or is making way): not a stopped unit.
static inline bool ww_UnitIsMoving(const wwUnit* u)
{
	if (u->moveOut != 0)
		return true;
	return u->state == WW_UNIT_MOVING || u->state == WW_UNIT_WAITING_FOR_PATH || u->state == WW_UNIT_INCREMENT_WAYPOINT;
}
void ww_SetUnitPathToPoint(wwWorld* w, uint32_t slot);

// unit_move.c
void ww_BuildBroadPhase(wwWorld* w);

void ww_DetectCollisions(wwWorld* w, const wwLevel* level);
void ww_ResolveCollisions(wwWorld* w, const wwLevel* level);
void ww_MoveUnits(wwWorld* w, const wwLevel* level);
void ww_ResetPredictions(wwWorld* w, uint32_t slot);
bool ww_SpotIsFree(const wwWorld* w, const wwLevel* level, uint32_t self, double x, double y, double radius);
void ww_CompactCollisions(wwWorld* w);
wwCollision* ww_FindCollision(wwWorld* w, uint32_t a, uint32_t b);

// path.c
bool ww_BuildNavGraph(wwWorld* w, const wwLevel* level);
void ww_DestroyNavGraph(wwWorld* w);
// path_landmarks.c: the portal search's landmark table for a body size (NULL: out of memory,
// or no portal open to it), kept until the graph is rebuilt; and freeing them all.
const double* ww_PortalLandmarksFor(wwWorld* w, const wwLevel* level, double radius, double height, double step);
void ww_FreePortalLandmarks(wwContext* context, wwNavGraph* g);
// Find a smoothed path for a body of radius/height/step from start to goal. Writes at
// most WW_MAX_PATH_POINTS corners (the last is the goal unless *partial). Returns
// false when no path exists. *expanded receives the A* expansions spent.
bool ww_FindPath(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, double radius, double height, double step,
	double* cornerX, double* cornerY, uint32_t* cornerCount, bool* partial, uint64_t* sectorMask, uint32_t* expanded,
	double minPortalWidth, uint32_t* narrowCorner);
void ww_ServicePaths(wwWorld* w, const wwLevel* level);
// Can a body cross portal p from sector `from` into `to`? (blocking, width >= 2 radius, step, ceilings)
bool ww_Passable(const wwLevel* level, const wwHeights* heights, const wwNavPortal* p, int32_t from, int32_t to, double radius,
	double height, double step);
// Does a unit other than `self` that has stopped stand on (x, y) (within the two hard radii)?
uint32_t ww_NavGates(wwWorld* w, const wwLevel* level, double radius, double height, double step, const double** gates);
bool ww_GoalTaken(const wwWorld* w, uint32_t self, double x, double y);

// player.c
void ww_StepPlayer(wwWorld* w, const wwLevel* level);
void ww_DestroyUnitSlot(wwWorld* w, uint32_t slot);
uint64_t ww_HashPlayer(uint64_t h, const wwPlayer* p, uint64_t (*word)(uint64_t, uint64_t));
bool ww_PlayerValid(const wwPlayer* p, const wwUnit* units, uint32_t unitCount);

// path.c: passability of the portals of one sector (both ways) for a body, as bits, so a
// mover can tell when a surface's move opened or closed a way.
uint64_t ww_SectorPassSignature(const wwWorld* w, const wwLevel* level, int32_t sector, double height, double step);

// world.c: units (and failed groups) whose way may cross a sector in the mask plan again.
void ww_RepathSectors(wwWorld* w, uint64_t changed);

// mover.c: the movers part (WW_PART_MOVERS), and its heights for wwWorld_SetLevel's new level.
extern const struct wwWorldPart ww_moverPart;
void ww_MoversLevelChanged(wwWorld* w, const wwLevel* level);

// The sector heights as this world has them, for every reader of a floor or ceiling
// (ww_FloorOf / ww_CeilingOf): the movers part's state begins with them. NULL (the level's
// heights) in a world where no mover ever ran, so such a world moves exactly as before.
static inline const wwHeights* ww_WorldHeights(const wwWorld* w)
{
	const wwHeights* h = (const wwHeights*)w->parts[WW_PART_MOVERS];
	return h != NULL && h->v != NULL ? h : NULL;
}

// group.c
void ww_UpdateGroups(wwWorld* w, const wwLevel* level);
void ww_GroupPathReady(wwWorld* w, uint32_t group, const wwLevel* level, uint32_t* expanded);

// The world's random source: splitmix64 (integer-only, so identical natively and in
// wasm). Drawn only in slot order during the tick, so the draws are deterministic.
static inline uint64_t ww_SeedRandom(uint32_t seed)
{
	return 0x2545f4914f6cdd1dull ^ ((uint64_t)seed * 0x9e3779b97f4a7c15ull);
}

static inline uint32_t ww_Random(wwWorld* w)
{
	uint64_t z = (w->s.random += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return (uint32_t)((z ^ (z >> 31)) >> 32);
}

// Uniform in [0, 1).
static inline double ww_RandomUnit(wwWorld* w)
{
	return (double)ww_Random(w) * (1.0 / 4294967296.0);
}

// Fast deterministic helpers. ww_Min / ww_Max instead of fmin / fmax: in wasm those are
// libc calls (their NaN rule differs from f64.min), and the hot loops ran 20 % slower.
static inline double ww_Min(double a, double b)
{
	return a < b ? a : b;
}

static inline double ww_Max(double a, double b)
{
	return a > b ? a : b;
}

// The broad phase's entries in the cells a box touches, row by row and cell by cell,
// in the order the grid stores them (so the results do not depend on the walk). The grid
// is filled row-major, so the cells of one row of the box hold one run of entries: the
// walk reads two cell bounds per row, not per cell, and the hot scans loop over each run:
//   wwCellWalk walk = ww_WalkCells(w, x0, y0, x1, y1);
//   while (ww_NextRow(&walk))
//       for (const wwCellEntry* e = walk.first; e < walk.last; ++e) ...
// or, where a loop per row is not worth it, entry by entry:
//   for (const wwCellEntry* e; (e = ww_NextEntry(&walk)) != NULL;) ...
typedef struct wwCellWalk
{
	const uint32_t* cellStart;
	const wwCellEntry* entries;
	const wwCellEntry* first; // the current row's run: [first, last)
	const wwCellEntry* last;
	uint32_t row; // cell index of the box's first column in the current row
	uint32_t stride, span; // grid width; box width in cells
	int32_t j, j1;
} wwCellWalk;

static inline wwCellWalk ww_WalkCells(const wwWorld* w, double x0, double y0, double x1, double y1)
{
	wwCellWalk c;
	int32_t i0 = (int32_t)ww_Max(0.0, floor((x0 - w->gridOriginX) * w->gridInv));
	int32_t j0 = (int32_t)ww_Max(0.0, floor((y0 - w->gridOriginY) * w->gridInv));
	int32_t i1 = (int32_t)ww_Min((double)(w->gridW - 1), floor((x1 - w->gridOriginX) * w->gridInv));
	c.j1 = (int32_t)ww_Min((double)(w->gridH - 1), floor((y1 - w->gridOriginY) * w->gridInv));
	c.cellStart = w->cellStart;
	c.entries = w->cellUnits;
	c.first = c.last = w->cellUnits;
	c.stride = (uint32_t)w->gridW;
	if (i0 > i1 || j0 > c.j1)
	{
		// An empty box (or no grid): the first step leaves the last row.
		c.row = 0;
		c.span = 0;
		c.j = c.j1;
		return c;
	}
	c.span = (uint32_t)(i1 - i0) + 1u;
	c.j = j0 - 1;
	c.row = (uint32_t)i0 + (uint32_t)j0 * c.stride - c.stride; // one row before the first (unsigned: wraps back)
	return c;
}

// Moves to the box's next row (false after the last): its entries are [first, last).
static inline bool ww_NextRow(wwCellWalk* c)
{
	if (++c->j > c->j1)
		return false;
	c->row += c->stride;
	c->first = c->entries + c->cellStart[c->row];
	c->last = c->entries + c->cellStart[c->row + c->span];
	return true;
}

static inline const wwCellEntry* ww_NextEntry(wwCellWalk* c)
{
	while (c->first == c->last)
	{
		if (!ww_NextRow(c))
			return NULL;
	}
	return c->first++;
}

// Fast deterministic helpers.
static inline double ww_Clamp(double v, double lo, double hi)
{
	return v < lo ? lo : (v > hi ? hi : v);
}
