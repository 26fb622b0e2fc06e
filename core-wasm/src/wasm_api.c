// WebAssembly glue: the only file with global state (one context per module
// instance) and the exported C ABI that JavaScript calls. The exports, their
// signatures and what they do are the table in src/wasm_abi.def: each is declared
// from it below, so a definition here that differs from its line does not compile.
//
// Pointers are u32 offsets into linear memory (WW_PTR); handles are u32
// (generation << 16 | slot + 1; 0 = null).
//
// Imports (module "env"): ww_host_log(ptr u32, len u32), ww_host_abort(ptr u32, len u32).
#include "ww/level.h"
#include "ww/light.h"
#include "ww/nodes.h"
#include "ww/move.h"
#include "ww/mover.h"
#include "ww/script.h"
#include "ww/world.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wasm_abi.h"

#define WW_ABI(name, kind, result, params, doc) WW_ABI_EXPORT(name) result name params;
#include "wasm_abi.def"
#undef WW_ABI

static wwContext* g_context;
static wwLoadResult g_lastError;

#ifdef __wasm__
__attribute__((import_module("env"), import_name("ww_host_log"))) void ww_host_log(uint32_t ptr, uint32_t len);
__attribute__((import_module("env"), import_name("ww_host_abort"))) void ww_host_abort(uint32_t ptr, uint32_t len);

static void ww_GlueLog(const char* message, size_t length, void* userContext)
{
	(void)userContext;
	ww_host_log((uint32_t)(uintptr_t)message, (uint32_t)length);
}

static void ww_GlueAbort(const char* message, size_t length, void* userContext)
{
	(void)userContext;
	ww_host_abort((uint32_t)(uintptr_t)message, (uint32_t)length);
	__builtin_trap();
}
#endif

// Natively (the scenario runner) the context keeps its default hooks (stderr, abort).
static wwContext* ww_GetContext(void)
{
	if (g_context == NULL)
	{
		wwContextDef def = wwDefaultContextDef();
#ifdef __wasm__
		def.hooks.log = ww_GlueLog;
		def.hooks.abort = ww_GlueAbort;
#endif
		g_context = wwCreateContext(&def);
	}
	return g_context;
}

#ifdef __wasm__ // host memory: a native replay has no linear memory to hand out
// Host buffers (blobs, query arrays) come straight from malloc: ww_memory_peak and
// ww_memory_in_use report the core's own heap (levels, indexes, load scratch), so a
// large benchmark batch does not hide what a level costs.
uint32_t ww_alloc(uint32_t size)
{
	return (uint32_t)(uintptr_t)malloc(size == 0 ? 1 : size);
}

void ww_free(uint32_t ptr)
{
	free(WW_PTR(ptr));
}

uint32_t ww_build_id(void)
{
	return (uint32_t)(uintptr_t)wwGetBuildId();
}

uint32_t ww_last_error_message(void)
{
	return (uint32_t)(uintptr_t)g_lastError.message;
}
#endif

// cellsPerEdge trades the grid's query speed for build time: the editor loads
// every edit with a coarser grid so an edit reaches the core sooner.
uint32_t ww_level_load(uint32_t blobPtr, uint32_t size, double cellsPerEdge)
{
	wwContext* context = ww_GetContext();
	if (context == NULL)
	{
		g_lastError.code = WW_LOAD_OUT_OF_MEMORY;
		strcpy(g_lastError.message, "out of memory creating the core context");
		return 0;
	}
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = WW_PTR(blobPtr);
	def.size = size;
	if (cellsPerEdge > 0.0 && cellsPerEdge <= 64.0)
		def.cellsPerEdge = cellsPerEdge;
	wwLevelId id = wwCreateLevel(context, &def, &g_lastError);
	return wwStoreLevelId(id);
}

int32_t ww_last_error_code(void)
{
	return (int32_t)g_lastError.code;
}

void ww_level_destroy(uint32_t handle)
{
	if (g_context != NULL)
		wwDestroyLevel(g_context, wwLoadLevelId(handle));
}

uint32_t ww_level_sector_count(uint32_t handle)
{
	return (uint32_t)wwLevel_GetSectorCount(g_context, wwLoadLevelId(handle));
}

int32_t ww_level_sector_at(uint32_t handle, double x, double y)
{
	return wwLevel_SectorAt(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y));
}

uint32_t ww_level_sector_at_batch(uint32_t handle, uint32_t xyPtr, uint32_t count, uint32_t outPtr)
{
	if (xyPtr == 0 || outPtr == 0)
		return 0;
	return wwLevel_SectorAtBatch(g_context, wwLoadLevelId(handle), (const double*)WW_PTR(xyPtr), count, (int32_t*)WW_PTR(outPtr));
}

int32_t ww_level_sector_at_method(uint32_t handle, double x, double y, int32_t method)
{
	return wwLevel_SectorAtMethod(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), (wwLocateMethod)method);
}

int32_t ww_level_nearest_wall(uint32_t handle, double x, double y, int32_t sector, uint32_t outPtr)
{
	wwWallHit hit;
	if (outPtr == 0 || !wwLevel_NearestWall(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), sector, &hit))
		return 0;
	double out[4] = { hit.distance, hit.point.x, hit.point.y, (double)hit.edgeIndex };
	memcpy(WW_PTR(outPtr), out, sizeof(out)); // outPtr need not be 8-aligned
	return 1;
}

int32_t ww_level_slide(uint32_t handle, double x, double y, double dx, double dy, double radius, uint32_t outPtr)
{
	wwSlideResult r;
	if (outPtr == 0 || !wwLevel_Slide(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), wwMakeVec2(dx, dy), radius, &r))
		return 0;
	double out[3] = { r.position.x, r.position.y, (double)r.sector };
	memcpy(WW_PTR(outPtr), out, sizeof(out));
	return 1;
}

int32_t ww_level_walk(uint32_t handle, uint32_t statePtr, uint32_t defPtr, double dx, double dy, double dt)
{
	if (statePtr == 0 || defPtr == 0)
		return 0;
	double io[6], d[4];
	memcpy(io, WW_PTR(statePtr), sizeof(io));
	memcpy(d, WW_PTR(defPtr), sizeof(d));
	wwWalkerDef def = { d[0], d[1], d[2], d[3] };
	wwWalkerState state = { { io[0], io[1] }, io[2], io[3], (int32_t)io[4], io[5] != 0.0, 0 };
	if (!wwLevel_Walk(g_context, wwLoadLevelId(handle), &def, &state, wwMakeVec2(dx, dy), dt))
		return 0;
	double out[6] = { state.position.x, state.position.y, state.feet, state.verticalSpeed, (double)state.sector,
		state.onGround ? 1.0 : 0.0 };
	memcpy(WW_PTR(statePtr), out, sizeof(out));
	return 1;
}

void ww_level_stats(uint32_t handle, uint32_t outPtr)
{
	if (outPtr == 0)
		return;
	wwLevelStats s = wwLevel_GetStats(g_context, wwLoadLevelId(handle));
	uint32_t out[8] = { s.gridWidth, s.gridHeight, s.cellSize, s.mixedCells, s.cellEdgeEntries, (uint32_t)s.heapBytes,
		s.patchRows, s.patchFullRebuilds };
	memcpy(WW_PTR(outPtr), out, sizeof(out));
}

// ---- in-place level patches (docs/compiled-level.md, "Patches") ----

// The records are flat 4-byte fields, exactly the wwSectorPatch / wwEdgePatch /
// wwVertexMove layouts, so typed arrays from JavaScript are read in place.
int32_t ww_level_patch(uint32_t handle, uint32_t sectorsPtr, uint32_t sectorCount, uint32_t edgesPtr, uint32_t edgeCount,
	uint32_t verticesPtr, uint32_t vertexCount)
{
	_Static_assert(sizeof(wwSectorPatch) == 16 && sizeof(wwEdgePatch) == 8 && sizeof(wwVertexMove) == 12, "patch records");
	wwLevelPatch patch = {
		(const wwSectorPatch*)WW_PTR(sectorsPtr),
		sectorCount,
		(const wwEdgePatch*)WW_PTR(edgesPtr),
		edgeCount,
		(const wwVertexMove*)WW_PTR(verticesPtr),
		vertexCount,
	};
	return (int32_t)wwLevel_Patch(ww_GetContext(), wwLoadLevelId(handle), &patch, &g_lastError);
}

uint32_t ww_level_hash_lo(uint32_t handle)
{
	return (uint32_t)wwLevel_Hash(g_context, wwLoadLevelId(handle));
}

uint32_t ww_level_hash_hi(uint32_t handle)
{
	return (uint32_t)(wwLevel_Hash(g_context, wwLoadLevelId(handle)) >> 32);
}

uint32_t ww_memory_peak(void)
{
	return g_context ? (uint32_t)wwContext_GetMemoryStats(g_context).bytesPeak : 0;
}

uint32_t ww_memory_in_use(void)
{
	return g_context ? (uint32_t)wwContext_GetMemoryStats(g_context).bytesInUse : 0;
}

void ww_debug_trap(void)
{
	__builtin_trap();
}

// ---- unit movement (include/ww/world.h) ----

static wwWorldId ww_WorldOf(uint32_t handle)
{
	wwWorldId id = { (uint16_t)(handle & 0xffff), (uint16_t)(handle >> 16) };
	return id;
}

static wwUnitId ww_UnitOf(uint32_t world, uint32_t handle)
{
	wwUnitId id = { (uint16_t)(handle & 0xffff), (uint16_t)(world & 0xffff), (uint16_t)(handle >> 16) };
	return id;
}

static wwGroupId ww_GroupOf(uint32_t world, uint32_t handle)
{
	wwGroupId id = { (uint16_t)(handle & 0xffff), (uint16_t)(world & 0xffff), (uint16_t)(handle >> 16) };
	return id;
}

uint32_t ww_world_create(uint32_t level, double dt, uint32_t pathBudget)
{
	wwContext* context = ww_GetContext();
	if (context == NULL)
		return 0;
	wwWorldDef def = wwDefaultWorldDef();
	def.level = wwLoadLevelId(level);
	if (dt > 0.0)
		def.timeStep = dt;
	if (pathBudget > 0)
		def.pathBudget = pathBudget;
	wwWorldId id = wwCreateWorld(context, &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

void ww_world_destroy(uint32_t world)
{
	if (g_context != NULL)
		wwDestroyWorld(g_context, ww_WorldOf(world));
}

int32_t ww_world_set_level(uint32_t world, uint32_t level)
{
	return wwWorld_SetLevel(g_context, ww_WorldOf(world), wwLoadLevelId(level));
}

void ww_unit_def_default(uint32_t defPtr)
{
	wwUnitDef def = wwDefaultUnitDef();
	if (defPtr != 0)
		memcpy(WW_PTR(defPtr), &def, sizeof(def)); // defPtr need not be 8-aligned
}

// A unit def from linear memory; its group handle (index1, generation) belongs to `world`.
static bool ww_ReadUnitDef(uint32_t world, uint32_t defPtr, wwUnitDef* def)
{
	if (defPtr == 0)
		return false;
	memcpy(def, WW_PTR(defPtr), sizeof(*def));
	def->group.world1 = def->group.index1 != 0 ? (uint16_t)(world & 0xffff) : 0;
	return true;
}

uint32_t ww_world_create_unit(uint32_t world, uint32_t defPtr)
{
	wwUnitDef def;
	if (g_context == NULL || !ww_ReadUnitDef(world, defPtr, &def))
		return 0;
	wwUnitId id = wwWorld_CreateUnit(g_context, ww_WorldOf(world), &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

void ww_world_destroy_unit(uint32_t world, uint32_t unit)
{
	wwWorld_DestroyUnit(g_context, ww_UnitOf(world, unit));
}

int32_t ww_unit_move_to(uint32_t world, uint32_t unit, double x, double y)
{
	return wwUnit_MoveTo(g_context, ww_UnitOf(world, unit), wwMakeVec2(x, y));
}

// Copies n points (n <= WW_MAX_ORDER_POINTS) out of linear memory; false for bad input.
static bool ww_ReadPoints(uint32_t ptr, uint32_t n, wwVec2* out)
{
	if (ptr == 0 || n == 0 || n > WW_MAX_ORDER_POINTS)
		return false;
	memcpy(out, WW_PTR(ptr), sizeof(wwVec2) * n);
	return true;
}

int32_t ww_unit_follow_waypoints(uint32_t world, uint32_t unit, uint32_t xyPtr, uint32_t n)
{
	wwVec2 p[WW_MAX_ORDER_POINTS];
	return ww_ReadPoints(xyPtr, n, p) && wwUnit_FollowWaypoints(g_context, ww_UnitOf(world, unit), p, n);
}

int32_t ww_unit_patrol(uint32_t world, uint32_t unit, uint32_t xyPtr, uint32_t n, int32_t mode)
{
	wwVec2 p[WW_MAX_ORDER_POINTS];
	return ww_ReadPoints(xyPtr, n, p) && wwUnit_Patrol(g_context, ww_UnitOf(world, unit), p, n, (wwPatrolMode)mode);
}

int32_t ww_unit_stop(uint32_t world, uint32_t unit)
{
	return wwUnit_Stop(g_context, ww_UnitOf(world, unit));
}

int32_t ww_unit_hold(uint32_t world, uint32_t unit)
{
	return wwUnit_Hold(g_context, ww_UnitOf(world, unit));
}

void ww_group_def_default(uint32_t defPtr)
{
	wwGroupDef def = wwDefaultGroupDef();
	if (defPtr != 0)
		memcpy(WW_PTR(defPtr), &def, sizeof(def));
}

// A group def from linear memory, without custom slots (slotCount must be 0).
static bool ww_ReadGroupDef(uint32_t defPtr, wwGroupDef* def)
{
	if (defPtr == 0)
		return false;
	memcpy(def, WW_PTR(defPtr), sizeof(*def));
	if (def->slotCount != 0 || (uint32_t)def->shape > WW_FORMATION_WEDGE)
		return false;
	def->slots = NULL;
	return true;
}

uint32_t ww_world_create_group(uint32_t world, uint32_t defPtr)
{
	wwGroupDef def;
	if (g_context == NULL || !ww_ReadGroupDef(defPtr, &def))
		return 0;
	wwGroupId id = wwWorld_CreateGroup(g_context, ww_WorldOf(world), &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

int32_t ww_group_add_unit(uint32_t world, uint32_t group, uint32_t unit)
{
	return wwGroup_AddUnit(g_context, ww_GroupOf(world, group), ww_UnitOf(world, unit));
}

int32_t ww_group_move_to(uint32_t world, uint32_t group, double x, double y)
{
	return wwGroup_MoveTo(g_context, ww_GroupOf(world, group), wwMakeVec2(x, y));
}

int32_t ww_group_remove_unit(uint32_t world, uint32_t group, uint32_t unit)
{
	return wwGroup_RemoveUnit(g_context, ww_GroupOf(world, group), ww_UnitOf(world, unit));
}

int32_t ww_group_set_def(uint32_t world, uint32_t group, uint32_t defPtr)
{
	wwGroupDef def;
	if (!ww_ReadGroupDef(defPtr, &def))
		return 0;
	return wwGroup_SetDef(g_context, ww_GroupOf(world, group), &def);
}

int32_t ww_world_destroy_group(uint32_t world, uint32_t group)
{
	wwGroupId id = ww_GroupOf(world, group);
	wwGroupState state;
	if (!wwGroup_GetState(g_context, id, &state))
		return 0;
	wwWorld_DestroyGroup(g_context, id);
	return 1;
}

void ww_world_step(uint32_t world, uint32_t ticks)
{
	for (uint32_t i = 0; i < ticks; ++i)
		wwWorld_Step(g_context, ww_WorldOf(world));
}

uint32_t ww_world_unit_count(uint32_t world)
{
	return wwWorld_GetUnitCount(g_context, ww_WorldOf(world));
}

uint32_t ww_world_get_states(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	if (outPtr == 0)
		return 0;
	uint32_t written = 0, total = wwWorld_GetUnitCount(g_context, ww_WorldOf(world));
	if (capacity > total)
		capacity = total;
	// The core writes records; JavaScript reads 8 f64 per unit.
	wwUnitStateRecord* all = malloc(sizeof(wwUnitStateRecord) * (capacity ? capacity : 1));
	if (all == NULL)
		return 0;
	uint32_t n = wwWorld_GetUnitStates(g_context, ww_WorldOf(world), all, capacity);
	for (uint32_t i = 0; i < n; ++i, ++written)
	{
		const wwUnitStateRecord* s = all + i;
		double out[WW_STATE_STRIDE];
		out[WW_STATE_X] = s->position.x;
		out[WW_STATE_Y] = s->position.y;
		out[WW_STATE_HEADING] = s->heading;
		out[WW_STATE_SPEED] = s->speed;
		out[WW_STATE_STATE] = (double)s->state;
		out[WW_STATE_SECTOR] = (double)s->sector;
		out[WW_STATE_FLAGS] = (double)s->flags;
		out[WW_STATE_HANDLE] = (double)(((uint32_t)s->id.generation << 16) | s->id.index1);
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	free(all);
	return written;
}

uint32_t ww_world_get_collisions(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	if (outPtr == 0 || capacity == 0)
		return 0;
	wwCollisionRecord* all = malloc(sizeof(wwCollisionRecord) * capacity);
	if (all == NULL)
		return 0;
	uint32_t n = wwWorld_GetCollisions(g_context, ww_WorldOf(world), all, capacity);
	for (uint32_t i = 0; i < n; ++i)
	{
		const wwCollisionRecord* c = all + i;
		int32_t out[WW_COLLISION_STRIDE];
		out[WW_COLLISION_A] = (int32_t)(((uint32_t)c->a.generation << 16) | c->a.index1);
		out[WW_COLLISION_B] = (int32_t)(((uint32_t)c->b.generation << 16) | c->b.index1);
		out[WW_COLLISION_STATE] = (int32_t)c->state;
		out[WW_COLLISION_COOPERATION] = (int32_t)c->cooperation;
		out[WW_COLLISION_IMMEDIATE] = c->immediate ? 1 : 0;
		out[WW_COLLISION_TICKS_AHEAD] = c->ticksAhead;
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	free(all);
	return n;
}

void ww_world_counters(uint32_t world, uint32_t outPtr)
{
	if (outPtr == 0)
		return;
	wwWorldCounters c = wwWorld_GetCounters(g_context, ww_WorldOf(world));
	double out[WW_COUNTER_STRIDE];
	out[WW_COUNTER_TICK] = (double)c.tick;
	out[WW_COUNTER_UNITS] = c.unitCount;
	out[WW_COUNTER_PATHS_SOLVED] = c.pathsSolved;
	out[WW_COUNTER_PATHS_QUEUED] = c.pathsQueued;
	out[WW_COUNTER_COLLISIONS] = c.collisionCount;
	out[WW_COUNTER_BLOCKED_MOVES] = c.blockedMoves;
	out[WW_COUNTER_REPATHS] = (double)c.repaths;
	out[WW_COUNTER_WORST_OVERLAP] = c.worstOverlap;
	memcpy(WW_PTR(outPtr), out, sizeof(out));
}

uint32_t ww_world_hash_lo(uint32_t world)
{
	return (uint32_t)wwWorld_Hash(g_context, ww_WorldOf(world));
}

uint32_t ww_world_hash_hi(uint32_t world)
{
	return (uint32_t)(wwWorld_Hash(g_context, ww_WorldOf(world)) >> 32);
}

uint32_t ww_world_snapshot_size(uint32_t world)
{
	return (uint32_t)wwWorld_GetSnapshotSize(g_context, ww_WorldOf(world));
}

uint32_t ww_world_snapshot(uint32_t world, uint32_t ptr, uint32_t capacity)
{
	if (ptr == 0)
		return 0;
	return (uint32_t)wwWorld_Snapshot(g_context, ww_WorldOf(world), WW_PTR(ptr), capacity);
}

int32_t ww_world_restore(uint32_t world, uint32_t ptr, uint32_t size)
{
	if (ptr == 0)
		return WW_RESTORE_TRUNCATED;
	return (int32_t)wwWorld_Restore(g_context, ww_WorldOf(world), WW_PTR(ptr), size);
}

// ---- preview: live unit edits and debug reads (the editor's simulation worker) ----

int32_t ww_unit_set_def(uint32_t world, uint32_t unit, uint32_t defPtr)
{
	wwUnitDef def;
	if (g_context == NULL || !ww_ReadUnitDef(world, defPtr, &def))
		return 0;
	return wwUnit_SetDef(g_context, ww_UnitOf(world, unit), &def);
}

// Writes up to capacity points as f64 pairs; outPtr need not be 8-aligned.
static uint32_t ww_WritePoints(uint32_t outPtr, const wwVec2* points, uint32_t n)
{
	for (uint32_t i = 0; i < n; ++i)
	{
		double xy[2] = { points[i].x, points[i].y };
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(xy) * i, xy, sizeof(xy));
	}
	return n;
}

uint32_t ww_unit_get_path(uint32_t world, uint32_t unit, uint32_t outPtr, uint32_t capacity)
{
	wwVec2 p[WW_MAX_PATH_POINTS];
	if (outPtr == 0)
		return 0;
	uint32_t n =
		wwUnit_GetPath(g_context, ww_UnitOf(world, unit), p, capacity < WW_MAX_PATH_POINTS ? capacity : WW_MAX_PATH_POINTS);
	return ww_WritePoints(outPtr, p, n);
}

uint32_t ww_unit_get_predictions(uint32_t world, uint32_t unit, uint32_t outPtr, uint32_t capacity)
{
	wwVec2 p[WW_PREDICTION_COUNT];
	if (outPtr == 0)
		return 0;
	uint32_t n = wwUnit_GetPredictions(
		g_context, ww_UnitOf(world, unit), p, capacity < WW_PREDICTION_COUNT ? capacity : WW_PREDICTION_COUNT);
	return ww_WritePoints(outPtr, p, n);
}

int32_t ww_unit_get_info(uint32_t world, uint32_t unit, uint32_t outPtr)
{
	wwUnitInfo info;
	if (outPtr == 0 || !wwUnit_GetInfo(g_context, ww_UnitOf(world, unit), &info))
		return 0;
	double nan = __builtin_nan("");
	double out[WW_INFO_STRIDE];
	out[WW_INFO_ORDER_KIND] = info.orderKind;
	out[WW_INFO_ORDER_INDEX] = info.orderIndex;
	out[WW_INFO_ORDER_COUNT] = info.orderCount;
	out[WW_INFO_CORNERS_LEFT] = info.cornersLeft;
	out[WW_INFO_GROUP] = (double)(((uint32_t)info.group.generation << 16) | info.group.index1);
	out[WW_INFO_GROUP_INDEX] = info.groupIndex;
	out[WW_INFO_SLOT_X] = info.hasSlot ? info.slot.x : nan;
	out[WW_INFO_SLOT_Y] = info.hasSlot ? info.slot.y : nan;
	memcpy(WW_PTR(outPtr), out, sizeof(out));
	return 1;
}

// ---- the world's random source (seed) ----

int32_t ww_world_set_seed(uint32_t world, uint32_t seed)
{
	return wwWorld_SetSeed(g_context, ww_WorldOf(world), seed);
}

// ---- the walk-mode player ----

static wwPlayerId ww_PlayerOf(uint32_t world, uint32_t handle)
{
	wwPlayerId id = { (uint16_t)(handle & 0xffff), (uint16_t)(world & 0xffff), (uint16_t)(handle >> 16) };
	return id;
}

void ww_player_def_default(uint32_t defPtr)
{
	wwPlayerDef def = wwDefaultPlayerDef();
	if (defPtr != 0)
		memcpy(WW_PTR(defPtr), &def, sizeof(def)); // defPtr need not be 8-aligned
}

uint32_t ww_world_create_player(uint32_t world, uint32_t defPtr)
{
	wwPlayerDef def;
	if (g_context == NULL || defPtr == 0)
		return 0;
	memcpy(&def, WW_PTR(defPtr), sizeof(def));
	wwPlayerId id = wwWorld_CreatePlayer(g_context, ww_WorldOf(world), &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

void ww_world_destroy_player(uint32_t world, uint32_t player)
{
	wwWorld_DestroyPlayer(g_context, ww_PlayerOf(world, player));
}

int32_t ww_player_set_input(uint32_t world, uint32_t player, double vx, double vy, double yaw)
{
	wwPlayerInput input = { { vx, vy }, yaw };
	return wwPlayer_SetInput(g_context, ww_PlayerOf(world, player), input);
}

int32_t ww_player_get_state(uint32_t world, uint32_t player, uint32_t outPtr)
{
	wwPlayerState s;
	if (outPtr == 0 || !wwPlayer_GetState(g_context, ww_PlayerOf(world, player), &s))
		return 0;
	double out[WW_PLAYER_STRIDE];
	out[WW_PLAYER_X] = s.position.x;
	out[WW_PLAYER_Y] = s.position.y;
	out[WW_PLAYER_FEET] = s.feet;
	out[WW_PLAYER_VERTICAL_SPEED] = s.verticalSpeed;
	out[WW_PLAYER_YAW] = s.yaw;
	out[WW_PLAYER_SECTOR] = (double)s.sector;
	out[WW_PLAYER_ON_GROUND] = s.onGround ? 1.0 : 0.0;
	out[WW_PLAYER_BLOCKED] = s.blocked ? 1.0 : 0.0;
	memcpy(WW_PTR(outPtr), out, sizeof(out));
	return 1;
}

// ---- Doom node builder ----
#ifdef __wasm__ // the answer is a host buffer, which a native replay has no memory for
static uint32_t ww_ReadU32Bytes(const uint8_t* p)
{
	uint32_t value;
	memcpy(&value, p, 4);
	return value;
}

static uint8_t* ww_PutU32(uint8_t* p, uint32_t value)
{
	memcpy(p, &value, 4); // wasm is little-endian
	return p + 4;
}

static uint32_t ww_NodesAnswer(uint32_t code, const char* message, const wwNodeBuild* build)
{
	uint32_t size = 8;
	if (build != NULL)
	{
		size += 9 * 4;
		for (int lump = 0; lump < 5; lump++)
			size += wwNodeBuild_LumpSize(build, lump);
	}
	else
		size += (uint32_t)strlen(message) + 1;
	uint8_t* answer = malloc(size);
	if (answer == NULL)
		return 0;
	uint8_t* p = ww_PutU32(ww_PutU32(answer, code), size);
	if (build == NULL)
	{
		memcpy(p, message, strlen(message) + 1);
		return (uint32_t)(uintptr_t)answer;
	}
	uint32_t fields[9] = {
		build->vertexCount,
		build->inputVertexCount,
		build->segCount,
		build->subsectorCount,
		build->nodeCount,
		build->blockmapWords,
		build->rejectBytes,
		build->splits,
		build->work > 0xffffffffu ? 0xffffffffu : (uint32_t)build->work,
	};
	for (int i = 0; i < 9; i++)
		p = ww_PutU32(p, fields[i]);
	for (int lump = 0; lump < 5; lump++)
	{
		wwNodeBuild_WriteLump(build, lump, p);
		p += wwNodeBuild_LumpSize(build, lump);
	}
	return (uint32_t)(uintptr_t)answer;
}

uint32_t ww_nodes_build(uint32_t inputPtr, uint32_t size)
{
	const uint8_t* input = WW_PTR(inputPtr);
	if (input == NULL || size < 20)
		return ww_NodesAnswer(WW_NODES_BAD_INPUT, "node builder input: shorter than its 20-byte header", NULL);
	uint32_t vertexCount = ww_ReadU32Bytes(input), lineCount = ww_ReadU32Bytes(input + 4);
	if (vertexCount > WW_NODES_MAX_INDEX || lineCount > WW_NODES_MAX_INDEX ||
		(uint64_t)size != 20 + (uint64_t)vertexCount * 8 + (uint64_t)lineCount * 16)
		return ww_NodesAnswer(WW_NODES_BAD_INPUT, "node builder input: its size does not match its vertex and line counts", NULL);
	wwContext* context = ww_GetContext();
	wwNodeVertex* vertices = malloc((size_t)vertexCount * sizeof *vertices + 1);
	wwNodeLine* lines = malloc((size_t)lineCount * sizeof *lines + 1);
	if (context == NULL || vertices == NULL || lines == NULL)
	{
		free(vertices);
		free(lines);
		return 0;
	}
	memcpy(vertices, input + 20, (size_t)vertexCount * 8);
	memcpy(lines, input + 20 + (size_t)vertexCount * 8, (size_t)lineCount * 16);
	wwNodesDef def = wwDefaultNodesDef();
	def.vertices = vertices;
	def.vertexCount = vertexCount;
	def.lines = lines;
	def.lineCount = lineCount;
	def.sectorCount = ww_ReadU32Bytes(input + 8);
	uint32_t candidates = ww_ReadU32Bytes(input + 12), splitCost = ww_ReadU32Bytes(input + 16);
	if (candidates != 0)
		def.candidates = candidates;
	if (splitCost != 0)
		def.splitCost = splitCost;
	wwNodesResult result;
	wwNodeBuild* build = wwBuildNodes(context, &def, &result);
	free(vertices);
	free(lines);
	uint32_t answer = ww_NodesAnswer(build != NULL ? 0 : (uint32_t)result.code, result.message, build);
	wwDestroyNodeBuild(context, build);
	return answer;
}
#endif
// ---- sector movers (include/ww/mover.h) ----

int32_t ww_world_move_surface(uint32_t world, uint32_t sector, uint32_t surface, double target, double speed, int32_t mode)
{
	return wwWorld_MoveSurface(g_context, ww_WorldOf(world), sector, surface, target, speed, (wwMoverMode)mode);
}

int32_t ww_world_stop_surface(uint32_t world, uint32_t sector, uint32_t surface)
{
	return wwWorld_StopSurface(g_context, ww_WorldOf(world), sector, surface);
}

double ww_world_surface_height(uint32_t world, uint32_t sector, uint32_t surface)
{
	return wwWorld_SurfaceHeight(g_context, ww_WorldOf(world), sector, surface);
}

int32_t ww_world_surface_moving(uint32_t world, uint32_t sector, uint32_t surface)
{
	return wwWorld_SurfaceMoving(g_context, ww_WorldOf(world), sector, surface);
}

uint32_t ww_world_mover_events(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	wwWorldId id = ww_WorldOf(world);
	uint32_t total = wwWorld_GetMoverEventCount(g_context, id);
	uint32_t n = total < capacity ? total : capacity;
	wwMoverEvent* events = outPtr != 0 && n > 0 ? malloc(sizeof(wwMoverEvent) * n) : NULL;
	if (events == NULL)
		return 0;
	n = wwWorld_GetMoverEvents(g_context, id, events, n);
	for (uint32_t i = 0; i < n; ++i)
	{
		const wwMoverEvent* e = events + i;
		double out[WW_MOVER_FIELD_STRIDE];
		out[WW_MOVER_FIELD_SECTOR] = (double)e->sector;
		out[WW_MOVER_FIELD_SURFACE] = (double)e->surface;
		out[WW_MOVER_FIELD_KIND] = (double)e->kind;
		out[WW_MOVER_FIELD_HEIGHT] = e->height;
		out[WW_MOVER_FIELD_UNIT] = e->unit.index1 ? (double)((uint32_t)e->unit.generation << 16 | e->unit.index1) : 0.0;
		out[WW_MOVER_FIELD_PLAYER] = e->player ? 1.0 : 0.0;
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	free(events);
	return n;
}

uint32_t ww_world_moved_surfaces(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	if (capacity > 0x20000u)
		capacity = 0x20000u; // two surfaces of WW_MAX_SECTORS-sized levels; a bigger ask is a host bug
	wwMovedSurface* moved = outPtr != 0 && capacity > 0 ? malloc(sizeof(wwMovedSurface) * capacity) : NULL;
	if (moved == NULL)
		return 0;
	uint32_t n = wwWorld_GetMovedSurfaces(g_context, ww_WorldOf(world), moved, capacity);
	for (uint32_t i = 0; i < n; ++i)
	{
		double out[WW_MOVED_STRIDE];
		out[WW_MOVED_SECTOR] = (double)moved[i].sector;
		out[WW_MOVED_SURFACE] = (double)moved[i].surface;
		out[WW_MOVED_HEIGHT] = moved[i].height;
		out[WW_MOVED_MOVING] = moved[i].moving ? 1.0 : 0.0;
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	free(moved);
	return n;
}

// ---- units playing moves ----

// A move's words copied out of the caller's buffer (aligned for the reader); NULL for a bad size or no memory.
static double* ww_MoveWords(uint32_t wordsPtr, uint32_t size, uint32_t namePtr)
{
	if (size % sizeof(double) != 0 || wordsPtr == 0 || namePtr == 0 || size > (1u << 24))
		return NULL;
	double* words = malloc(size > 0 ? size : 1);
	if (words != NULL)
		memcpy(words, WW_PTR(wordsPtr), size);
	return words;
}

int32_t ww_world_add_move(uint32_t world, uint32_t wordsPtr, uint32_t size, uint32_t namePtr, uint32_t nameSize)
{
	double* words = ww_MoveWords(wordsPtr, size, namePtr);
	if (words == NULL)
		return -1;
	int32_t index = wwWorld_AddMove(g_context, ww_WorldOf(world), words, size / sizeof(double), WW_PTR(namePtr), nameSize);
	free(words);
	return index;
}

int32_t ww_world_set_move(uint32_t world, int32_t index, uint32_t wordsPtr, uint32_t size, uint32_t namePtr, uint32_t nameSize)
{
	double* words = ww_MoveWords(wordsPtr, size, namePtr);
	if (words == NULL)
		return -1;
	int32_t result =
		wwWorld_SetMove(g_context, ww_WorldOf(world), index, words, size / sizeof(double), WW_PTR(namePtr), nameSize);
	free(words);
	return result;
}

int32_t ww_world_truncate_moves(uint32_t world, int32_t count)
{
	return wwWorld_TruncateMoves(g_context, ww_WorldOf(world), count) ? 1 : 0;
}

int32_t ww_unit_play_move(uint32_t world, uint32_t unit, int32_t move)
{
	return wwUnit_PlayMove(g_context, ww_UnitOf(world, unit), move) ? 1 : 0;
}

uint32_t ww_world_unit_characters(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	wwWorldId id = ww_WorldOf(world);
	wwPhysWorld* phys = wwWorld_GetPhysics(g_context, id);
	wwUnitCharacter units[WW_WORLD_MOVES];
	uint32_t n = phys != NULL && outPtr != 0
		? wwWorld_GetUnitCharacters(g_context, id, units, capacity < WW_WORLD_MOVES ? capacity : WW_WORLD_MOVES)
		: 0;
	for (uint32_t i = 0; i < n; ++i)
	{
		double out[WW_UCHAR_STRIDE];
		out[WW_UCHAR_UNIT] = (double)((uint32_t)units[i].unit.generation << 16 | units[i].unit.index1);
		out[WW_UCHAR_MOVE] = (double)units[i].move;
		for (int32_t k = 0; k < WW_CHARACTER_BODY_COUNT; ++k)
		{
			int32_t body = wwCharacter_GetBody(phys, units[i].character, (wwCharacterPart)k);
			wwBodyState b = wwPhysWorld_GetBody(phys, body);
			double* o = out + WW_UCHAR_BODIES + 7 * k;
			o[0] = b.position.x * WW_MAP_UNITS_PER_METRE;
			o[1] = b.position.y * WW_MAP_UNITS_PER_METRE;
			o[2] = b.position.z * WW_MAP_UNITS_PER_METRE;
			o[3] = b.rotation.x;
			o[4] = b.rotation.y;
			o[5] = b.rotation.z;
			o[6] = b.rotation.w;
			wwShape shape = wwPhysWorld_GetBodyShape(phys, body);
			double sh[9] = { shape.type, shape.radius, shape.halfLength, shape.offset.x, shape.offset.y, shape.offset.z,
				shape.halfExtents.x, shape.halfExtents.y, shape.halfExtents.z };
			memcpy(out + WW_UCHAR_SHAPES + 9 * k, sh, sizeof(sh));
		}
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	return n;
}

// ---- sector light changes ----

int32_t ww_world_set_sector_light(uint32_t world, uint32_t sector, double light, uint32_t fadeTicks)
{
	return wwWorld_SetSectorLight(g_context, ww_WorldOf(world), sector, light, fadeTicks) ? 1 : 0;
}

double ww_world_sector_light(uint32_t world, uint32_t sector)
{
	return wwWorld_SectorLight(g_context, ww_WorldOf(world), sector);
}

uint32_t ww_world_lit_sectors(uint32_t world, uint32_t outPtr, uint32_t capacity)
{
	if (capacity > 0x10000u)
		capacity = 0x10000u; // a sector each; a bigger ask is a host bug
	wwLitSector* lit = outPtr != 0 && capacity > 0 ? malloc(sizeof(wwLitSector) * capacity) : NULL;
	if (lit == NULL)
		return 0;
	uint32_t n = wwWorld_GetLitSectors(g_context, ww_WorldOf(world), lit, capacity);
	for (uint32_t i = 0; i < n; ++i)
	{
		double out[WW_LIT_STRIDE];
		out[WW_LIT_SECTOR] = (double)lit[i].sector;
		out[WW_LIT_LIGHT] = lit[i].light;
		out[WW_LIT_FADING] = lit[i].fading ? 1.0 : 0.0;
		memcpy((uint8_t*)WW_PTR(outPtr) + sizeof(out) * i, out, sizeof(out));
	}
	free(lit);
	return n;
}

// ---- level scripts ----

uint32_t ww_world_script_log(uint32_t world, uint32_t bytesPtr, uint32_t capacity)
{
	uint32_t size = 0;
	const uint8_t* log = wwWorld_GetScriptLog(g_context, ww_WorldOf(world), &size, NULL);
	if (bytesPtr != 0 && size > 0 && capacity >= size)
		memcpy(WW_PTR(bytesPtr), log, size);
	return size;
}

void ww_world_script_log_clear(uint32_t world)
{
	wwWorld_ClearScriptLog(g_context, ww_WorldOf(world));
}

void ww_world_script_stats(uint32_t world, uint32_t statsPtr)
{
	if (statsPtr == 0)
		return;
	wwScriptStats s = wwWorld_GetScriptStats(g_context, ww_WorldOf(world));
	uint32_t out[6] = { s.threads, s.waiting, s.bytes, s.handlers, s.functions, s.codeWords };
	memcpy(WW_PTR(statsPtr), out, sizeof(out));
}

// ---- the navigation mesh ----

void ww_world_nav_info(uint32_t world, uint32_t infoPtr)
{
	if (infoPtr == 0)
		return;
	wwNavMeshInfo s = wwWorld_GetNavMeshInfo(g_context, ww_WorldOf(world));
	uint32_t out[4] = { s.triangleCount, s.unmeshedSectors, s.unlinkedPortals, s.rebuiltSectors };
	memcpy(WW_PTR(infoPtr), out, sizeof(out));
}

double ww_world_nav_sector_area(uint32_t world, uint32_t sector)
{
	return sector > 0x7fffffffu ? -1.0 : (double)wwWorld_GetNavSectorDoubleArea(g_context, ww_WorldOf(world), (int32_t)sector);
}

uint32_t ww_world_find_path(uint32_t world, double x0, double y0, double x1, double y1, double radius, double height, double step,
	uint32_t cornersPtr, uint32_t capacity)
{
	wwVec2 p[WW_MAX_PATH_POINTS];
	if (cornersPtr == 0)
		return 0;
	uint32_t n = wwWorld_FindPath(g_context, ww_WorldOf(world), wwMakeVec2(x0, y0), wwMakeVec2(x1, y1), radius, height, step, p,
		capacity < WW_MAX_PATH_POINTS ? capacity : WW_MAX_PATH_POINTS);
	return ww_WritePoints(cornersPtr, p, n);
}

// ---- edge events ----

int32_t ww_player_use(uint32_t world, uint32_t player)
{
	return wwPlayer_Use(g_context, ww_PlayerOf(world, player));
}

// ---- route widths ----

int32_t ww_world_route_narrowest(
	uint32_t world, double x0, double y0, double x1, double y1, double height, double step, uint32_t infoPtr)
{
	wwRouteNarrowest r;
	if (infoPtr == 0 ||
		!wwWorld_GetRouteNarrowest(g_context, ww_WorldOf(world), wwMakeVec2(x0, y0), wwMakeVec2(x1, y1), height, step, &r))
		return 0;
	double out[5] = { r.width, (double)r.sectorA, (double)r.sectorB, r.at.x, r.at.y };
	memcpy(WW_PTR(infoPtr), out, sizeof(out));
	return 1;
}

double ww_group_width(uint32_t world, uint32_t group)
{
	wwGroupState s;
	return wwGroup_GetState(g_context, ww_GroupOf(world, group), &s) ? s.width : __builtin_nan("");
}

// ---- the script debugger ----

int32_t ww_world_script_breakpoints(uint32_t world, uint32_t instructionsPtr, uint32_t size)
{
	uint32_t count = size / 4;
	uint32_t* copy = count > 0 ? malloc(sizeof(uint32_t) * count) : NULL;
	if (count > 0 && (copy == NULL || instructionsPtr == 0))
	{
		free(copy);
		return 0;
	}
	if (count > 0)
		memcpy(copy, WW_PTR(instructionsPtr), sizeof(uint32_t) * count);
	bool ok = wwWorld_SetScriptBreakpoints(g_context, ww_WorldOf(world), copy, count);
	free(copy);
	return ok ? 1 : 0;
}

void ww_world_script_pause(uint32_t world, uint32_t pausePtr)
{
	if (pausePtr == 0)
		return;
	wwScriptPause p = wwWorld_GetScriptPause(g_context, ww_WorldOf(world));
	uint32_t out[4] = { p.reason, p.thread, p.instruction, p.line };
	memcpy(WW_PTR(pausePtr), out, sizeof(out));
}

int32_t ww_world_script_resume(uint32_t world, int32_t how)
{
	if (how < 0 || how > WW_RESUME_STEP_OUT)
		return 0;
	return wwWorld_ResumeScripts(g_context, ww_WorldOf(world), (wwScriptResume)how) ? 1 : 0;
}

uint32_t ww_world_script_threads(uint32_t world, uint32_t recordsPtr, uint32_t capacity)
{
	uint32_t n = wwWorld_GetScriptThreads(g_context, ww_WorldOf(world), NULL, 0);
	if (recordsPtr == 0 || capacity == 0 || n == 0)
		return n;
	uint32_t k = n < capacity ? n : capacity;
	wwScriptThreadInfo* info = malloc(sizeof(wwScriptThreadInfo) * k);
	if (info == NULL)
		return 0;
	wwWorld_GetScriptThreads(g_context, ww_WorldOf(world), info, k);
	for (uint32_t i = 0; i < k; ++i)
	{
		const wwScriptThreadInfo* t = info + i;
		uint32_t r[9] = { t->id, t->state, t->waitArg, t->handler, t->parent, t->startTick, t->frames, t->function, t->line };
		memcpy(WW_PTR(recordsPtr + 36 * i), r, sizeof(r));
	}
	free(info);
	return n;
}

uint32_t ww_world_script_frames(uint32_t world, uint32_t thread, uint32_t recordsPtr, uint32_t capacity)
{
	uint32_t n = wwWorld_GetScriptFrames(g_context, ww_WorldOf(world), thread, NULL, 0);
	if (recordsPtr == 0 || capacity == 0 || n == 0)
		return n;
	uint32_t k = n < capacity ? n : capacity;
	wwScriptFrameInfo* info = malloc(sizeof(wwScriptFrameInfo) * k);
	if (info == NULL)
		return 0;
	wwWorld_GetScriptFrames(g_context, ww_WorldOf(world), thread, info, k);
	for (uint32_t i = 0; i < k; ++i)
	{
		uint32_t r[4] = { info[i].function, info[i].instruction, info[i].line, info[i].localCount };
		memcpy(WW_PTR(recordsPtr + 16 * i), r, sizeof(r));
	}
	free(info);
	return n;
}

uint32_t ww_world_script_values(uint32_t world, uint32_t thread, uint32_t frame, uint32_t bytesPtr, uint32_t capacity)
{
	return wwWorld_GetScriptValues(
		g_context, ww_WorldOf(world), thread, frame, bytesPtr != 0 ? WW_PTR(bytesPtr) : NULL, capacity);
}

int32_t ww_world_script_pause_next(uint32_t world)
{
	return wwWorld_PauseScripts(g_context, ww_WorldOf(world)) ? 1 : 0;
}

// ---- moves ----

// Reads a move from the host's f64 words (copied: the host's bytes need not be aligned).
static wwMoveError ww_ReadMove(wwMove** move, uint32_t wordsPtr, uint32_t size, size_t* badWord)
{
	*move = NULL;
	*badWord = 0;
	size_t count = size / sizeof(double);
	double* words = count > 0 ? malloc(sizeof(double) * count) : NULL;
	wwMove* m = malloc(sizeof(wwMove));
	if (m == NULL || (count > 0 && (words == NULL || wordsPtr == 0)))
	{
		free(words);
		free(m);
		return WW_MOVE_TRUNCATED;
	}
	if (count > 0)
		memcpy(words, WW_PTR(wordsPtr), sizeof(double) * count);
	wwMoveError e = size % sizeof(double) != 0 ? WW_MOVE_TRUNCATED : wwMove_Read(m, words, count, badWord);
	free(words);
	if (e != WW_MOVE_OK)
		free(m);
	else
		*move = m;
	return e;
}

// The words of the move starting at word `at` of `count`: its header says how many keys it
// has (a bad count leaves the rest of the words to it, for wwMove_Read to name).
static size_t ww_MoveLength(const double* words, size_t at, size_t count)
{
	if (count - at < WW_MOVE_HEADER_WORDS)
		return count - at;
	double keys = words[at + WW_MOVE_WORD_KEY_COUNT];
	if (!(keys >= 0.0 && keys <= WW_MOVE_MAX_KEYS) || keys != floor(keys))
		return count - at;
	size_t length = WW_MOVE_HEADER_WORDS + (size_t)keys * WW_MOVE_KEY_WORDS;
	return length < count - at ? length : count - at;
}

int32_t ww_move_simulate(uint32_t wordsPtr, uint32_t size, uint32_t lead, uint32_t ticks, double opponentDistance,
	uint32_t framesPtr, uint32_t hitsPtr, uint32_t hitCapacity, uint32_t resultPtr)
{
	// The lead moves, then the move, back to back.
	size_t count = size / sizeof(double), at = 0, badWord = 0;
	const double* all = wordsPtr != 0 ? WW_PTR(wordsPtr) : NULL;
	wwMove* moves = lead <= WW_MOVE_MAX_LEAD ? malloc(sizeof(wwMove) * (lead + 1)) : NULL;
	wwMoveError e = moves == NULL || size % sizeof(double) != 0 || (count > 0 && all == NULL) ? WW_MOVE_TRUNCATED : WW_MOVE_OK;
	for (uint32_t i = 0; e == WW_MOVE_OK && i <= lead; ++i)
	{
		size_t length = i < lead ? ww_MoveLength(all, at, count) : count - at;
		double* words = malloc(sizeof(double) * (length > 0 ? length : 1));
		if (words == NULL)
			e = WW_MOVE_TRUNCATED;
		else
		{
			if (length > 0)
				memcpy(words, all + at, sizeof(double) * length);
			e = wwMove_Read(moves + i, words, length, &badWord);
			badWord += at;
			free(words);
		}
		at += length;
	}
	wwMove* move = e == WW_MOVE_OK ? moves + lead : NULL;
	wwMoveSimResult r = { 0, 0, 0 };
	wwMoveHit* hits = NULL;
	if (e == WW_MOVE_OK && ticks <= (uint32_t)(WW_MOVE_MAX_DURATION * 60.0) * 2)
	{
		hits = hitsPtr != 0 && hitCapacity > 0 ? malloc(sizeof(wwMoveHit) * hitCapacity) : NULL;
		wwMoveSimDef def = wwDefaultMoveSimDef();
		def.ticks = (int32_t)ticks;
		def.opponentDistance = opponentDistance;
		def.frames = framesPtr != 0 ? WW_PTR(framesPtr) : NULL;
		def.hits = hits;
		def.hitCapacity = hits ? (int32_t)hitCapacity : 0;
		def.lead = lead > 0 ? moves : NULL;
		def.leadCount = (int32_t)lead;
		r = wwMove_Simulate(ww_GetContext(), move, &def);
		int32_t written = r.hitCount < def.hitCapacity ? r.hitCount : def.hitCapacity;
		for (int32_t i = 0; i < written; ++i)
		{
			const wwMoveHit* h = hits + i;
			double out[WW_MOVE_HIT_STRIDE] = { h->tick, h->attacker, h->victim, h->part, h->point.x, h->point.y, h->point.z,
				h->relativeSpeed, h->impulse };
			memcpy((uint8_t*)WW_PTR(hitsPtr) + sizeof(out) * (size_t)i, out, sizeof(out));
		}
	}
	else if (e == WW_MOVE_OK)
		e = WW_MOVE_BAD_VALUE; // more ticks than twice the longest move
	if (resultPtr != 0)
	{
		double out[5] = { r.ticks, r.hitCount, (double)(uint32_t)r.hash, (double)(uint32_t)(r.hash >> 32), (double)badWord };
		memcpy(WW_PTR(resultPtr), out, sizeof(out));
	}
	free(hits);
	free(moves);
	return (int32_t)e;
}

int32_t ww_move_shapes(uint32_t wordsPtr, uint32_t size, uint32_t shapesPtr)
{
	wwMove* move;
	size_t badWord;
	wwMoveError e = ww_ReadMove(&move, wordsPtr, size, &badWord);
	if (e != WW_MOVE_OK)
		return (int32_t)e;
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.bodyCapacity = WW_CHARACTER_BODY_COUNT;
	def.jointCapacity = WW_CHARACTER_JOINT_COUNT + 1;
	wwPhysWorld* world = wwCreatePhysWorld(ww_GetContext(), &def);
	if (world != NULL && wwCreateCharacter(world, &move->character) == 0 && shapesPtr != 0)
	{
		for (int32_t part = 0; part < WW_CHARACTER_BODY_COUNT; ++part)
		{
			wwShape s = wwPhysWorld_GetBodyShape(world, wwCharacter_GetBody(world, 0, (wwCharacterPart)part));
			double out[WW_BODY_SHAPE_STRIDE] = { s.type, s.radius, s.halfLength, s.offset.x, s.offset.y, s.offset.z,
				s.halfExtents.x, s.halfExtents.y, s.halfExtents.z };
			memcpy((uint8_t*)WW_PTR(shapesPtr) + sizeof(out) * (size_t)part, out, sizeof(out));
		}
	}
	else
		e = WW_MOVE_BAD_VALUE;
	if (world != NULL)
		wwDestroyPhysWorld(world);
	free(move);
	return (int32_t)e;
}
