// Context, host hooks, memory accounting and build id.
#include "core.h"

#include <stdlib.h>

#ifndef WW_BUILD_STAMP
#define WW_BUILD_STAMP "dev"
#endif
#if defined(__wasm__)
#define WW_TARGET "wasm32"
#else
#define WW_TARGET "native"
#endif

#define WW_STR2(x) #x
#define WW_STR(x) WW_STR2(x)

const char* wwGetBuildId(void)
{
	return "ww-core " WW_STR(WW_VERSION_MAJOR) "." WW_STR(WW_VERSION_MINOR) "." WW_STR(WW_VERSION_PATCH) " " WW_BUILD_STAMP
																										 " " WW_TARGET;
}

static void* ww_DefaultAlloc(size_t size, void* userContext)
{
	(void)userContext;
	return malloc(size);
}

static void ww_DefaultFree(void* memory, void* userContext)
{
	(void)userContext;
	free(memory);
}

static void ww_DefaultLog(const char* message, size_t length, void* userContext)
{
	(void)message;
	(void)length;
	(void)userContext;
}

static void ww_DefaultAbort(const char* message, size_t length, void* userContext)
{
	(void)message;
	(void)length;
	(void)userContext;
	__builtin_trap();
}

wwContextDef wwDefaultContextDef(void)
{
	wwContextDef def;
	memset(&def, 0, sizeof(def));
	return def;
}

// Header in front of every block: keeps the payload 16-byte aligned and the size
// known at free time, so accounting does not depend on the host allocator.
#define WW_ALLOC_HEADER 16

static void* ww_RawAlloc(const wwHooks* hooks, size_t size)
{
	return hooks->alloc(size, hooks->userContext);
}

void* ww_Alloc(wwContext* context, size_t size)
{
	if (size > SIZE_MAX - WW_ALLOC_HEADER)
	{
		return NULL;
	}
	if (context->memoryLimit != 0 && size > context->memoryLimit - context->bytesInUse)
	{
		return NULL;
	}
	uint8_t* block = ww_RawAlloc(&context->hooks, size + WW_ALLOC_HEADER);
	if (block == NULL)
	{
		return NULL;
	}
	memcpy(block, &size, sizeof(size));
	context->bytesInUse += size;
	context->allocationCount += 1;
	if (context->bytesInUse > context->bytesPeak)
	{
		context->bytesPeak = context->bytesInUse;
	}
	return block + WW_ALLOC_HEADER;
}

void ww_Free(wwContext* context, void* memory)
{
	if (memory == NULL)
	{
		return;
	}
	uint8_t* block = (uint8_t*)memory - WW_ALLOC_HEADER;
	size_t size;
	memcpy(&size, block, sizeof(size));
	context->bytesInUse -= size;
	context->allocationCount -= 1;
	context->hooks.free(block, context->hooks.userContext);
}

void ww_Log(const wwContext* context, const char* message)
{
	context->hooks.log(message, strlen(message), context->hooks.userContext);
}

void ww_Abort(const wwContext* context, const char* message)
{
	context->hooks.abort(message, strlen(message), context->hooks.userContext);
	__builtin_trap(); // the hook must not return; make sure of it
}

wwContext* wwCreateContext(const wwContextDef* def)
{
	wwHooks hooks = def->hooks;
	hooks.alloc = hooks.alloc ? hooks.alloc : ww_DefaultAlloc;
	hooks.free = hooks.free ? hooks.free : ww_DefaultFree;
	hooks.log = hooks.log ? hooks.log : ww_DefaultLog;
	hooks.abort = hooks.abort ? hooks.abort : ww_DefaultAbort;

	uint8_t* block = ww_RawAlloc(&hooks, sizeof(wwContext) + WW_ALLOC_HEADER);
	if (block == NULL)
	{
		return NULL;
	}
	wwContext* context = (wwContext*)(block + WW_ALLOC_HEADER);
	memset(context, 0, sizeof(*context));
	context->hooks = hooks;
	context->memoryLimit = def->memoryLimit;
	// The context counts itself so the reported peak is the core's whole footprint.
	size_t size = sizeof(wwContext);
	memcpy(block, &size, sizeof(size));
	context->bytesInUse = size;
	context->bytesPeak = size;
	context->allocationCount = 1;
	for (int i = 0; i < WW_MAX_LEVELS; ++i)
	{
		context->slots[i].generation = 1;
	}
	for (int i = 0; i < 16; ++i)
	{
		context->worldGenerations[i] = 1;
	}
	return context;
}

void wwDestroyContext(wwContext* context)
{
	if (context == NULL)
	{
		return;
	}
	ww_DestroyAllWorlds(context);
	for (int i = 0; i < WW_MAX_LEVELS; ++i)
	{
		if (context->slots[i].level != NULL)
		{
			wwLevelId id = { (uint16_t)(i + 1), context->slots[i].generation };
			wwDestroyLevel(context, id);
		}
	}
	wwHooks hooks = context->hooks;
	hooks.free((uint8_t*)context - WW_ALLOC_HEADER, hooks.userContext);
}

wwMemoryStats wwContext_GetMemoryStats(const wwContext* context)
{
	wwMemoryStats stats = { context->bytesInUse, context->bytesPeak, context->allocationCount };
	return stats;
}

void wwContext_ResetMemoryPeak(wwContext* context)
{
	context->bytesPeak = context->bytesInUse;
}

void ww_StrAppend(wwStr* s, const char* text)
{
	while (*text != 0 && s->length + 1 < s->capacity)
	{
		s->buffer[s->length++] = *text++;
	}
	s->buffer[s->length] = 0;
}

void ww_StrAppendInt(wwStr* s, int64_t value)
{
	char digits[24];
	int n = 0;
	uint64_t magnitude = value < 0 ? (uint64_t)0 - (uint64_t)value : (uint64_t)value;
	do
	{
		digits[n++] = (char)('0' + magnitude % 10);
		magnitude /= 10;
	} while (magnitude != 0);
	if (value < 0)
	{
		digits[n++] = '-';
	}
	char text[24];
	for (int i = 0; i < n; ++i)
	{
		text[i] = digits[n - 1 - i];
	}
	text[n] = 0;
	ww_StrAppend(s, text);
}
