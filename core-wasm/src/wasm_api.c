// WebAssembly glue: the only file with global state (one context per module
// instance) and the exported C ABI that JavaScript calls.
//
// Pointers are u32 offsets into linear memory; level handles are u32 (packed
// wwLevelId: generation << 16 | slot + 1; 0 = null). Exports:
//
// | export                     | signature                                           | notes |
// |----------------------------|-----------------------------------------------------|-------|
// | ww_alloc                   | (size u32) -> ptr u32                               | 0 on failure |
// | ww_free                    | (ptr u32)                                           | ptr from ww_alloc, 0 ignored |
// | ww_build_id                | () -> ptr u32                                       | NUL-terminated "ww-core 0.1.0 <hash> wasm32" |
// | ww_level_load              | (blobPtr u32, size u32, cellsPerEdge f64) -> handle u32 | 0 on failure, see ww_last_error_*; cellsPerEdge <= 0 or NaN: default |
// | ww_last_error_code         | () -> i32                                           | wwLoadError of the last load (0 ok) |
// | ww_last_error_message      | () -> ptr u32                                       | NUL-terminated UTF-8 |
// | ww_level_destroy           | (handle u32)                                        | stale/0 ignored |
// | ww_level_sector_count      | (handle u32) -> u32                                 | 0 for bad handle |
// | ww_level_sector_at         | (handle u32, x f64, y f64) -> i32                   | -1 none / bad handle |
// | ww_level_sector_at_batch   | (handle, xyPtr f64[2n], count u32, outPtr i32[n]) -> u32 | count written |
// | ww_level_sector_at_method  | (handle, x f64, y f64, method i32) -> i32           | 0 indexed, 1 crossing, 2 quadrant |
// | ww_level_nearest_wall      | (handle, x, y, sector i32, outPtr f64[4]) -> i32    | sector -1: at point, -2: all; out: distance, nx, ny, edgeIndex; 1 found |
// | ww_level_slide             | (handle, x, y, dx, dy, radius, outPtr f64[3]) -> i32| out: x, y, sector; 1 ok |
// | ww_level_walk              | (handle, statePtr f64[6], defPtr f64[4], dx, dy, dt) -> i32 | state in/out: x, y, feet, verticalSpeed, sector, onGround; def: radius, height, stepHeight, gravity; 1 ok |
// | ww_level_stats             | (handle, outPtr u32[8])                             | gridW, gridH, cellSize, mixedCells, cellEdgeEntries, heapBytes, patchRows, patchFullRebuilds |
// | ww_level_patch             | (handle, sectorsPtr i32[4n], n u32, edgesPtr u32[2m], m u32, verticesPtr i32[3k], k u32) -> i32 | in place (wwLevel_Patch): sector, floor, ceiling, light / edge, flags / vertex, x, y; wwLoadError (0 ok, level unchanged otherwise), see ww_last_error_* |
// | ww_level_hash_lo / _hi     | (handle) -> u32                                     | wwLevel_Hash in two halves (patched level == fresh load) |
// | ww_memory_peak             | () -> u32                                           | peak bytes of the core's own heap (not ww_alloc buffers) |
// | ww_memory_in_use           | () -> u32                                           | current core bytes |
// | ww_debug_trap              | ()                                                  | __builtin_trap (crash-capture test) |
// | ww_world_create            | (level u32, dt f64, pathBudget u32) -> world u32    | 0 on failure; dt <= 0: 1/60 s; budget 0: 4096 |
// | ww_world_destroy           | (world u32)                                         | stale/0 ignored |
// | ww_world_set_level         | (world, level) -> i32                               | geometry edit: 1 ok; affected units repath |
// | ww_world_create_unit       | (world, defPtr f64[16]) -> unit u32                 | def: x, y, heading, hardRadius, softRadius, height, stepHeight, maxSpeed, acceleration, deceleration, turnRate, turnRadius, arriveDistance, priority, group (u32 handle, 0 none), userTag; 0 on failure |
// | ww_world_destroy_unit      | (world, unit)                                       | |
// | ww_unit_move_to            | (world, unit, x f64, y f64) -> i32                  | 1 ok |
// | ww_unit_follow_waypoints   | (world, unit, xyPtr f64[2n], n u32) -> i32          | n <= 16 |
// | ww_unit_patrol             | (world, unit, xyPtr f64[2n], n u32, mode i32) -> i32| mode 0 loop, 1 ping-pong |
// | ww_unit_stop / ww_unit_hold| (world, unit) -> i32                                | |
// | ww_world_create_group      | (world, shape i32, spacing f64, turnRate f64, facing f64) -> group u32 | shape 0 none, 1 line, 2 box, 3 wedge |
// | ww_group_add_unit          | (world, group, unit) -> i32                         | |
// | ww_group_move_to           | (world, group, x f64, y f64) -> i32                 | |
// | ww_group_remove_unit       | (world, group, unit) -> i32                         | live edit (wwGroup_RemoveUnit): 1 ok, 0 stale or not a member |
// | ww_group_set_def           | (world, group, shape i32, spacing f64, turnRate f64, facing f64) -> i32 | live edit (wwGroup_SetDef), shapes as create_group; 1 ok |
// | ww_world_destroy_group     | (world, group) -> i32                               | members leave (followers stop); 1 ok, 0 stale/0 |
// | ww_world_step              | (world, ticks u32)                                  | ticks fixed steps |
// | ww_world_unit_count        | (world) -> u32                                      | live units |
// | ww_world_get_states        | (world, outPtr f64[8 cap], cap u32) -> u32          | per unit: x, y, heading, speed, state, sector, flags, unit handle; creation order |
// | ww_world_get_collisions    | (world, outPtr i32[6 cap], cap u32) -> u32          | per record: unit a, unit b, state, cooperation, immediate, ticksAhead |
// | ww_world_counters          | (world, outPtr f64[8])                              | tick, units, pathsSolved, pathsQueued, collisions, blockedMoves, repaths, worstOverlap |
// | ww_world_hash_lo / _hi     | (world) -> u32                                      | the 64-bit state hash in two halves |
// | ww_world_snapshot_size     | (world) -> u32                                      | bytes |
// | ww_world_snapshot          | (world, ptr u32, capacity u32) -> u32               | bytes written, 0 if too small |
// | ww_world_restore           | (world, ptr u32, size u32) -> i32                   | wwRestoreError: 0 ok, 1 truncated, 2 magic, 3 version, 4 bad value, 5 memory, 6 bad world |
// | ww_unit_set_def            | (world, unit, defPtr f64[16]) -> i32                | live edit, def as create_unit (x, y, heading, group, userTag ignored); 1 ok |
// | ww_unit_get_path           | (world, unit, outPtr f64[2 cap], cap u32) -> u32    | path corners not yet reached (x, y), next first |
// | ww_unit_get_predictions    | (world, unit, outPtr f64[2 cap], cap u32) -> u32    | predicted positions (x, y), oldest first, <= 8 |
// | ww_unit_get_info           | (world, unit, outPtr f64[8]) -> i32                 | orderKind (0 none, 1 move, 2 patrol, 3 formation), orderIndex, orderCount, cornersLeft, group handle (0 none), groupIndex, slotX, slotY (NaN no slot); 1 ok |
// | ww_world_set_seed          | (world, seed u32) -> i32                            | reseed the world's random source (deadlock escapes); 1 ok |
//
// World, unit and group handles are u32: generation << 16 | slot + 1 (units and groups
// belong to the world handle passed with them).
//
// Imports (module "env"): ww_host_log(ptr u32, len u32), ww_host_abort(ptr u32, len u32).
#include "ww/level.h"
#include "ww/world.h"

#include <stdlib.h>
#include <string.h>

#define WW_EXPORT(name) __attribute__((export_name(name)))

__attribute__((import_module("env"), import_name("ww_host_log"))) void ww_host_log(uint32_t ptr, uint32_t len);
__attribute__((import_module("env"), import_name("ww_host_abort"))) void ww_host_abort(uint32_t ptr, uint32_t len);

static wwContext* g_context;
static wwLoadResult g_lastError;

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

static wwContext* ww_GetContext(void)
{
	if (g_context == NULL)
	{
		wwContextDef def = wwDefaultContextDef();
		def.hooks.log = ww_GlueLog;
		def.hooks.abort = ww_GlueAbort;
		g_context = wwCreateContext(&def);
	}
	return g_context;
}

// Host buffers (blobs, query arrays) come straight from malloc: ww_memory_peak and
// ww_memory_in_use report the core's own heap (levels, indexes, load scratch), so a
// large benchmark batch does not hide what a level costs.
WW_EXPORT("ww_alloc") uint32_t ww_alloc(uint32_t size)
{
	return (uint32_t)(uintptr_t)malloc(size == 0 ? 1 : size);
}

WW_EXPORT("ww_free") void ww_free(uint32_t ptr)
{
	free((void*)(uintptr_t)ptr);
}

WW_EXPORT("ww_build_id") uint32_t ww_build_id(void)
{
	return (uint32_t)(uintptr_t)wwGetBuildId();
}

// cellsPerEdge trades the grid's query speed for build time: the editor loads
// every edit with a coarser grid so an edit reaches the core sooner.
WW_EXPORT("ww_level_load") uint32_t ww_level_load(uint32_t blobPtr, uint32_t size, double cellsPerEdge)
{
	wwContext* context = ww_GetContext();
	if (context == NULL)
	{
		g_lastError.code = WW_LOAD_OUT_OF_MEMORY;
		strcpy(g_lastError.message, "out of memory creating the core context");
		return 0;
	}
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = (const void*)(uintptr_t)blobPtr;
	def.size = size;
	if (cellsPerEdge > 0.0 && cellsPerEdge <= 64.0)
		def.cellsPerEdge = cellsPerEdge;
	wwLevelId id = wwCreateLevel(context, &def, &g_lastError);
	return wwStoreLevelId(id);
}

WW_EXPORT("ww_last_error_code") int32_t ww_last_error_code(void)
{
	return (int32_t)g_lastError.code;
}

WW_EXPORT("ww_last_error_message") uint32_t ww_last_error_message(void)
{
	return (uint32_t)(uintptr_t)g_lastError.message;
}

WW_EXPORT("ww_level_destroy") void ww_level_destroy(uint32_t handle)
{
	if (g_context != NULL)
		wwDestroyLevel(g_context, wwLoadLevelId(handle));
}

WW_EXPORT("ww_level_sector_count") uint32_t ww_level_sector_count(uint32_t handle)
{
	return (uint32_t)wwLevel_GetSectorCount(g_context, wwLoadLevelId(handle));
}

WW_EXPORT("ww_level_sector_at") int32_t ww_level_sector_at(uint32_t handle, double x, double y)
{
	return wwLevel_SectorAt(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y));
}

WW_EXPORT("ww_level_sector_at_batch")
uint32_t ww_level_sector_at_batch(uint32_t handle, uint32_t xyPtr, uint32_t count, uint32_t outPtr)
{
	if (xyPtr == 0 || outPtr == 0)
		return 0;
	return wwLevel_SectorAtBatch(g_context, wwLoadLevelId(handle), (const double*)(uintptr_t)xyPtr, count,
								 (int32_t*)(uintptr_t)outPtr);
}

WW_EXPORT("ww_level_sector_at_method")
int32_t ww_level_sector_at_method(uint32_t handle, double x, double y, int32_t method)
{
	return wwLevel_SectorAtMethod(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), (wwLocateMethod)method);
}

WW_EXPORT("ww_level_nearest_wall")
int32_t ww_level_nearest_wall(uint32_t handle, double x, double y, int32_t sector, uint32_t outPtr)
{
	wwWallHit hit;
	if (outPtr == 0 || !wwLevel_NearestWall(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), sector, &hit))
		return 0;
	double out[4] = { hit.distance, hit.point.x, hit.point.y, (double)hit.edgeIndex };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out)); // outPtr need not be 8-aligned
	return 1;
}

WW_EXPORT("ww_level_slide")
int32_t ww_level_slide(uint32_t handle, double x, double y, double dx, double dy, double radius, uint32_t outPtr)
{
	wwSlideResult r;
	if (outPtr == 0 ||
		!wwLevel_Slide(g_context, wwLoadLevelId(handle), wwMakeVec2(x, y), wwMakeVec2(dx, dy), radius, &r))
		return 0;
	double out[3] = { r.position.x, r.position.y, (double)r.sector };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out));
	return 1;
}

WW_EXPORT("ww_level_walk")
int32_t ww_level_walk(uint32_t handle, uint32_t statePtr, uint32_t defPtr, double dx, double dy, double dt)
{
	if (statePtr == 0 || defPtr == 0)
		return 0;
	double io[6], d[4];
	memcpy(io, (const void*)(uintptr_t)statePtr, sizeof(io));
	memcpy(d, (const void*)(uintptr_t)defPtr, sizeof(d));
	wwWalkerDef def = { d[0], d[1], d[2], d[3] };
	wwWalkerState state = { { io[0], io[1] }, io[2], io[3], (int32_t)io[4], io[5] != 0.0, 0 };
	if (!wwLevel_Walk(g_context, wwLoadLevelId(handle), &def, &state, wwMakeVec2(dx, dy), dt))
		return 0;
	double out[6] = { state.position.x, state.position.y, state.feet, state.verticalSpeed, (double)state.sector,
					  state.onGround ? 1.0 : 0.0 };
	memcpy((void*)(uintptr_t)statePtr, out, sizeof(out));
	return 1;
}

WW_EXPORT("ww_level_stats") void ww_level_stats(uint32_t handle, uint32_t outPtr)
{
	if (outPtr == 0)
		return;
	wwLevelStats s = wwLevel_GetStats(g_context, wwLoadLevelId(handle));
	uint32_t out[8] = { s.gridWidth, s.gridHeight, s.cellSize, s.mixedCells, s.cellEdgeEntries, (uint32_t)s.heapBytes,
						s.patchRows, s.patchFullRebuilds };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out));
}

// ---- in-place level patches (docs/compiled-level.md, "Patches") ----

// The records are flat 4-byte fields, exactly the wwSectorPatch / wwEdgePatch /
// wwVertexMove layouts, so typed arrays from JavaScript are read in place.
WW_EXPORT("ww_level_patch")
int32_t ww_level_patch(uint32_t handle, uint32_t sectorsPtr, uint32_t sectorCount, uint32_t edgesPtr, uint32_t edgeCount,
					   uint32_t verticesPtr, uint32_t vertexCount)
{
	_Static_assert(sizeof(wwSectorPatch) == 16 && sizeof(wwEdgePatch) == 8 && sizeof(wwVertexMove) == 12, "patch records");
	wwLevelPatch patch = {
		(const wwSectorPatch*)(uintptr_t)sectorsPtr, sectorCount, (const wwEdgePatch*)(uintptr_t)edgesPtr, edgeCount,
		(const wwVertexMove*)(uintptr_t)verticesPtr, vertexCount,
	};
	return (int32_t)wwLevel_Patch(ww_GetContext(), wwLoadLevelId(handle), &patch, &g_lastError);
}

WW_EXPORT("ww_level_hash_lo") uint32_t ww_level_hash_lo(uint32_t handle)
{
	return (uint32_t)wwLevel_Hash(g_context, wwLoadLevelId(handle));
}

WW_EXPORT("ww_level_hash_hi") uint32_t ww_level_hash_hi(uint32_t handle)
{
	return (uint32_t)(wwLevel_Hash(g_context, wwLoadLevelId(handle)) >> 32);
}

WW_EXPORT("ww_memory_peak") uint32_t ww_memory_peak(void)
{
	return g_context ? (uint32_t)wwContext_GetMemoryStats(g_context).bytesPeak : 0;
}

WW_EXPORT("ww_memory_in_use") uint32_t ww_memory_in_use(void)
{
	return g_context ? (uint32_t)wwContext_GetMemoryStats(g_context).bytesInUse : 0;
}

WW_EXPORT("ww_debug_trap") void ww_debug_trap(void)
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

WW_EXPORT("ww_world_create") uint32_t ww_world_create(uint32_t level, double dt, uint32_t pathBudget)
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

WW_EXPORT("ww_world_destroy") void ww_world_destroy(uint32_t world)
{
	if (g_context != NULL)
		wwDestroyWorld(g_context, ww_WorldOf(world));
}

WW_EXPORT("ww_world_set_level") int32_t ww_world_set_level(uint32_t world, uint32_t level)
{
	return wwWorld_SetLevel(g_context, ww_WorldOf(world), wwLoadLevelId(level));
}

// Reads the 16 f64 of a unit def (table above) out of linear memory; false for
// priority, group or userTag out of their integer ranges.
static bool ww_ReadUnitDef(uint32_t world, uint32_t defPtr, wwUnitDef* def)
{
	double d[16];
	memcpy(d, (const void*)(uintptr_t)defPtr, sizeof(d));
	*def = wwDefaultUnitDef();
	def->position = wwMakeVec2(d[0], d[1]);
	def->heading = d[2];
	def->hardRadius = d[3];
	def->softRadius = d[4];
	def->height = d[5];
	def->stepHeight = d[6];
	def->maxSpeed = d[7];
	def->acceleration = d[8];
	def->deceleration = d[9];
	def->turnRate = d[10];
	def->turnRadius = d[11];
	def->arriveDistance = d[12];
	if (!(d[13] >= -2147483648.0 && d[13] <= 2147483647.0) || !(d[14] >= 0.0 && d[14] <= 4294967295.0) ||
		!(d[15] >= 0.0 && d[15] <= 4294967295.0))
		return false;
	def->priority = (int32_t)d[13];
	def->group = ww_GroupOf(world, (uint32_t)d[14]);
	def->userTag = (uint32_t)d[15];
	return true;
}

WW_EXPORT("ww_world_create_unit") uint32_t ww_world_create_unit(uint32_t world, uint32_t defPtr)
{
	wwUnitDef def;
	if (defPtr == 0 || g_context == NULL || !ww_ReadUnitDef(world, defPtr, &def))
		return 0;
	wwUnitId id = wwWorld_CreateUnit(g_context, ww_WorldOf(world), &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

WW_EXPORT("ww_world_destroy_unit") void ww_world_destroy_unit(uint32_t world, uint32_t unit)
{
	wwWorld_DestroyUnit(g_context, ww_UnitOf(world, unit));
}

WW_EXPORT("ww_unit_move_to") int32_t ww_unit_move_to(uint32_t world, uint32_t unit, double x, double y)
{
	return wwUnit_MoveTo(g_context, ww_UnitOf(world, unit), wwMakeVec2(x, y));
}

// Copies n points (n <= WW_MAX_ORDER_POINTS) out of linear memory; false for bad input.
static bool ww_ReadPoints(uint32_t ptr, uint32_t n, wwVec2* out)
{
	if (ptr == 0 || n == 0 || n > WW_MAX_ORDER_POINTS)
		return false;
	memcpy(out, (const void*)(uintptr_t)ptr, sizeof(wwVec2) * n);
	return true;
}

WW_EXPORT("ww_unit_follow_waypoints") int32_t ww_unit_follow_waypoints(uint32_t world, uint32_t unit, uint32_t xyPtr, uint32_t n)
{
	wwVec2 p[WW_MAX_ORDER_POINTS];
	return ww_ReadPoints(xyPtr, n, p) && wwUnit_FollowWaypoints(g_context, ww_UnitOf(world, unit), p, n);
}

WW_EXPORT("ww_unit_patrol") int32_t ww_unit_patrol(uint32_t world, uint32_t unit, uint32_t xyPtr, uint32_t n, int32_t mode)
{
	wwVec2 p[WW_MAX_ORDER_POINTS];
	return ww_ReadPoints(xyPtr, n, p) && wwUnit_Patrol(g_context, ww_UnitOf(world, unit), p, n, (wwPatrolMode)mode);
}

WW_EXPORT("ww_unit_stop") int32_t ww_unit_stop(uint32_t world, uint32_t unit)
{
	return wwUnit_Stop(g_context, ww_UnitOf(world, unit));
}

WW_EXPORT("ww_unit_hold") int32_t ww_unit_hold(uint32_t world, uint32_t unit)
{
	return wwUnit_Hold(g_context, ww_UnitOf(world, unit));
}

// A group definition from the exports' numbers (shape: 0 none .. 3 wedge; no custom slots here).
static bool ww_GroupDefOf(int32_t shape, double spacing, double turnRate, double facing, wwGroupDef* def)
{
	*def = wwDefaultGroupDef();
	if (shape < 0 || shape > WW_FORMATION_WEDGE)
		return false;
	def->shape = (wwFormationShape)shape;
	def->spacing = spacing;
	def->turnRate = turnRate;
	def->facing = facing;
	return true;
}

WW_EXPORT("ww_world_create_group")
uint32_t ww_world_create_group(uint32_t world, int32_t shape, double spacing, double turnRate, double facing)
{
	wwGroupDef def;
	if (!ww_GroupDefOf(shape, spacing, turnRate, facing, &def))
		return 0;
	wwGroupId id = wwWorld_CreateGroup(g_context, ww_WorldOf(world), &def);
	return ((uint32_t)id.generation << 16) | id.index1;
}

WW_EXPORT("ww_group_add_unit") int32_t ww_group_add_unit(uint32_t world, uint32_t group, uint32_t unit)
{
	return wwGroup_AddUnit(g_context, ww_GroupOf(world, group), ww_UnitOf(world, unit));
}

WW_EXPORT("ww_group_move_to") int32_t ww_group_move_to(uint32_t world, uint32_t group, double x, double y)
{
	return wwGroup_MoveTo(g_context, ww_GroupOf(world, group), wwMakeVec2(x, y));
}

WW_EXPORT("ww_group_remove_unit") int32_t ww_group_remove_unit(uint32_t world, uint32_t group, uint32_t unit)
{
	return wwGroup_RemoveUnit(g_context, ww_GroupOf(world, group), ww_UnitOf(world, unit));
}

WW_EXPORT("ww_group_set_def")
int32_t ww_group_set_def(uint32_t world, uint32_t group, int32_t shape, double spacing, double turnRate, double facing)
{
	wwGroupDef def;
	if (!ww_GroupDefOf(shape, spacing, turnRate, facing, &def))
		return 0;
	return wwGroup_SetDef(g_context, ww_GroupOf(world, group), &def);
}

WW_EXPORT("ww_world_destroy_group") int32_t ww_world_destroy_group(uint32_t world, uint32_t group)
{
	wwGroupId id = ww_GroupOf(world, group);
	wwGroupState state;
	if (!wwGroup_GetState(g_context, id, &state))
		return 0;
	wwWorld_DestroyGroup(g_context, id);
	return 1;
}

WW_EXPORT("ww_world_step") void ww_world_step(uint32_t world, uint32_t ticks)
{
	for (uint32_t i = 0; i < ticks; ++i)
		wwWorld_Step(g_context, ww_WorldOf(world));
}

WW_EXPORT("ww_world_unit_count") uint32_t ww_world_unit_count(uint32_t world)
{
	return wwWorld_GetUnitCount(g_context, ww_WorldOf(world));
}

WW_EXPORT("ww_world_get_states") uint32_t ww_world_get_states(uint32_t world, uint32_t outPtr, uint32_t capacity)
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
		double out[8] = { s->position.x, s->position.y, s->heading, s->speed, (double)s->state, (double)s->sector,
						  (double)s->flags, (double)(((uint32_t)s->id.generation << 16) | s->id.index1) };
		memcpy((uint8_t*)(uintptr_t)outPtr + sizeof(out) * i, out, sizeof(out));
	}
	free(all);
	return written;
}

WW_EXPORT("ww_world_get_collisions") uint32_t ww_world_get_collisions(uint32_t world, uint32_t outPtr, uint32_t capacity)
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
		int32_t out[6] = { (int32_t)(((uint32_t)c->a.generation << 16) | c->a.index1),
						   (int32_t)(((uint32_t)c->b.generation << 16) | c->b.index1),
						   (int32_t)c->state, (int32_t)c->cooperation, c->immediate ? 1 : 0, c->ticksAhead };
		memcpy((uint8_t*)(uintptr_t)outPtr + sizeof(out) * i, out, sizeof(out));
	}
	free(all);
	return n;
}

WW_EXPORT("ww_world_counters") void ww_world_counters(uint32_t world, uint32_t outPtr)
{
	if (outPtr == 0)
		return;
	wwWorldCounters c = wwWorld_GetCounters(g_context, ww_WorldOf(world));
	double out[8] = { (double)c.tick, c.unitCount, c.pathsSolved, c.pathsQueued, c.collisionCount, c.blockedMoves,
					  (double)c.repaths, c.worstOverlap };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out));
}

WW_EXPORT("ww_world_hash_lo") uint32_t ww_world_hash_lo(uint32_t world)
{
	return (uint32_t)wwWorld_Hash(g_context, ww_WorldOf(world));
}

WW_EXPORT("ww_world_hash_hi") uint32_t ww_world_hash_hi(uint32_t world)
{
	return (uint32_t)(wwWorld_Hash(g_context, ww_WorldOf(world)) >> 32);
}

WW_EXPORT("ww_world_snapshot_size") uint32_t ww_world_snapshot_size(uint32_t world)
{
	return (uint32_t)wwWorld_GetSnapshotSize(g_context, ww_WorldOf(world));
}

WW_EXPORT("ww_world_snapshot") uint32_t ww_world_snapshot(uint32_t world, uint32_t ptr, uint32_t capacity)
{
	if (ptr == 0)
		return 0;
	return (uint32_t)wwWorld_Snapshot(g_context, ww_WorldOf(world), (void*)(uintptr_t)ptr, capacity);
}

WW_EXPORT("ww_world_restore") int32_t ww_world_restore(uint32_t world, uint32_t ptr, uint32_t size)
{
	if (ptr == 0)
		return WW_RESTORE_TRUNCATED;
	return (int32_t)wwWorld_Restore(g_context, ww_WorldOf(world), (const void*)(uintptr_t)ptr, size);
}

// ---- preview: live unit edits and debug reads (the editor's simulation worker) ----

WW_EXPORT("ww_unit_set_def") int32_t ww_unit_set_def(uint32_t world, uint32_t unit, uint32_t defPtr)
{
	wwUnitDef def;
	if (defPtr == 0 || g_context == NULL || !ww_ReadUnitDef(world, defPtr, &def))
		return 0;
	return wwUnit_SetDef(g_context, ww_UnitOf(world, unit), &def);
}

// Writes up to capacity points as f64 pairs; outPtr need not be 8-aligned.
static uint32_t ww_WritePoints(uint32_t outPtr, const wwVec2* points, uint32_t n)
{
	for (uint32_t i = 0; i < n; ++i)
	{
		double xy[2] = { points[i].x, points[i].y };
		memcpy((uint8_t*)(uintptr_t)outPtr + sizeof(xy) * i, xy, sizeof(xy));
	}
	return n;
}

WW_EXPORT("ww_unit_get_path") uint32_t ww_unit_get_path(uint32_t world, uint32_t unit, uint32_t outPtr, uint32_t capacity)
{
	wwVec2 p[WW_MAX_PATH_POINTS];
	if (outPtr == 0)
		return 0;
	uint32_t n = wwUnit_GetPath(g_context, ww_UnitOf(world, unit), p, capacity < WW_MAX_PATH_POINTS ? capacity : WW_MAX_PATH_POINTS);
	return ww_WritePoints(outPtr, p, n);
}

WW_EXPORT("ww_unit_get_predictions")
uint32_t ww_unit_get_predictions(uint32_t world, uint32_t unit, uint32_t outPtr, uint32_t capacity)
{
	wwVec2 p[WW_PREDICTION_COUNT];
	if (outPtr == 0)
		return 0;
	uint32_t n = wwUnit_GetPredictions(g_context, ww_UnitOf(world, unit), p, capacity < WW_PREDICTION_COUNT ? capacity : WW_PREDICTION_COUNT);
	return ww_WritePoints(outPtr, p, n);
}

WW_EXPORT("ww_unit_get_info") int32_t ww_unit_get_info(uint32_t world, uint32_t unit, uint32_t outPtr)
{
	wwUnitInfo info;
	if (outPtr == 0 || !wwUnit_GetInfo(g_context, ww_UnitOf(world, unit), &info))
		return 0;
	double nan = __builtin_nan("");
	double out[8] = { info.orderKind, info.orderIndex, info.orderCount, info.cornersLeft,
					  (double)(((uint32_t)info.group.generation << 16) | info.group.index1), info.groupIndex,
					  info.hasSlot ? info.slot.x : nan, info.hasSlot ? info.slot.y : nan };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out));
	return 1;
}

// ---- the world's random source (seed) ----

WW_EXPORT("ww_world_set_seed") int32_t ww_world_set_seed(uint32_t world, uint32_t seed)
{
	return wwWorld_SetSeed(g_context, ww_WorldOf(world), seed);
}
