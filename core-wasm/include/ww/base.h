// Wrightwood core: base services (host hooks, context, memory accounting, build id).
//
// The core keeps no global state. Everything lives in a wwContext that the host
// creates with its own allocator, log and abort hooks (compare lua_newstate).
#pragma once

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>

#define WW_VERSION_MAJOR 0
#define WW_VERSION_MINOR 1
#define WW_VERSION_PATCH 0

/// Allocate `size` bytes aligned to at least 8 bytes; return NULL on failure.
typedef void* wwAllocFcn(size_t size, void* userContext);
/// Free a block returned by the alloc hook (never called with NULL).
typedef void wwFreeFcn(void* memory, void* userContext);
/// Receive one log line (UTF-8, not NUL-terminated, `length` bytes).
typedef void wwLogFcn(const char* message, size_t length, void* userContext);
/// Called on an internal invariant failure; must not return.
typedef void wwAbortFcn(const char* message, size_t length, void* userContext);

/// Host hooks. Any NULL hook falls back to the default (malloc/free, no log, trap).
typedef struct wwHooks
{
	wwAllocFcn* alloc;
	wwFreeFcn* free;
	wwLogFcn* log;
	wwAbortFcn* abort;
	void* userContext; ///< passed back to every hook
} wwHooks;

/// Definition of a core context.
typedef struct wwContextDef
{
	wwHooks hooks;
	/// Hard limit on bytes the core may hold at once (0 = unlimited). Allocations past
	/// it fail cleanly (level loading then reports WW_LOAD_OUT_OF_MEMORY).
	size_t memoryLimit;
} wwContextDef;

/// Memory accounting of a context, in bytes of payload requested by the core.
typedef struct wwMemoryStats
{
	size_t bytesInUse;
	size_t bytesPeak;
	uint32_t allocationCount; ///< live allocations
} wwMemoryStats;

typedef struct wwContext wwContext;

/// Defaults: NULL hooks (malloc/free, silent log, trap on abort), no memory limit.
wwContextDef wwDefaultContextDef(void);

/// Create a context; returns NULL if the first allocation fails.
wwContext* wwCreateContext(const wwContextDef* def);

/// Destroy a context and every level it still holds.
void wwDestroyContext(wwContext* context);

/// Current and peak byte counts (the peak includes the context itself).
wwMemoryStats wwContext_GetMemoryStats(const wwContext* context);

/// Reset the peak counter to the current usage (for per-phase measurements).
void wwContext_ResetMemoryPeak(wwContext* context);

/// A NUL-terminated build id, e.g. "ww-core 0.1.0 3f2a9c1b07de native".
const char* wwGetBuildId(void);
