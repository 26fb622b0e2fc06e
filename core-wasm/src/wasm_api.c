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
// | ww_level_load              | (blobPtr u32, size u32) -> handle u32               | 0 on failure, see ww_last_error_* |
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
// | ww_level_stats             | (handle, outPtr u32[8])                             | gridW, gridH, cellSize, mixedCells, cellEdgeEntries, heapBytes, 0, 0 |
// | ww_memory_peak             | () -> u32                                           | peak bytes of the core's own heap (not ww_alloc buffers) |
// | ww_memory_in_use           | () -> u32                                           | current core bytes |
// | ww_debug_trap              | ()                                                  | __builtin_trap (crash-capture test) |
//
// Imports (module "env"): ww_host_log(ptr u32, len u32), ww_host_abort(ptr u32, len u32).
#include "ww/level.h"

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

WW_EXPORT("ww_level_load") uint32_t ww_level_load(uint32_t blobPtr, uint32_t size)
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
	uint32_t out[8] = { s.gridWidth, s.gridHeight, s.cellSize, s.mixedCells, s.cellEdgeEntries, (uint32_t)s.heapBytes, 0, 0 };
	memcpy((void*)(uintptr_t)outPtr, out, sizeof(out));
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
