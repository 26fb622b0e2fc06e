// The script VM (docs/scripting.md "The VM"): threads on VM-owned stacks, woken by
// events through wait lists and a timer heap, run with a per-thread and a per-tick
// instruction budget. The bytecode was validated at load (script_load.c): operands
// are in range and stack depths known, so only value types are checked here.
#include "script_core.h"
#include "world_core.h"
#include "ww/character.h"
#include "ww/light.h"
#include "ww/mover.h"

#define WW_NONE_VALUE ((wwValue){ WW_VALUE_NONE, 0, 0.0 })
#define WW_NO_SLOT 0xffffffffu
#define WW_VALUE_BYTES 16u
#define WW_FRAME_BYTES 12u
#define WW_THREAD_BYTES 64u
#define WW_OBJECT_BYTES 32u
#define WW_GC_MIN (1u << 20)
#define WW_LOG_CAP (256u << 10)

// ---- memory: logical bytes, the same natively and in wasm ----

void* ww_ScriptAlloc(wwScriptVM* vm, size_t logicalBytes, size_t size)
{
	if (vm->bytes + logicalBytes > WW_SCRIPT_MEMORY_CAP)
		return NULL;
	void* p = ww_Alloc(vm->context, size == 0 ? 1 : size);
	if (p != NULL)
		vm->bytes += logicalBytes;
	return p;
}

void ww_ScriptRelease(wwScriptVM* vm, void* p, size_t logicalBytes)
{
	if (p == NULL)
		return;
	ww_Free(vm->context, p);
	vm->bytes -= logicalBytes;
}

// Grows an array of `size`-byte items to at least `needed` (doubling); false over the cap.
bool ww_ScriptGrow(wwScriptVM* vm, void** array, uint32_t* capacity, uint32_t needed, size_t size)
{
	if (needed <= *capacity)
		return true;
	uint32_t n = *capacity < 8 ? 8 : *capacity;
	while (n < needed)
		n = n > 0x7fffffffu ? needed : n * 2;
	uint64_t extra = (uint64_t)(n - *capacity) * size;
	if (vm->bytes + extra > WW_SCRIPT_MEMORY_CAP)
		return false;
	void* p = ww_Alloc(vm->context, (size_t)n * size);
	if (p == NULL)
		return false;
	if (*array != NULL)
	{
		memcpy(p, *array, (size_t)*capacity * size);
		ww_Free(vm->context, *array);
	}
	memset((uint8_t*)p + (size_t)*capacity * size, 0, (size_t)(n - *capacity) * size);
	*array = p;
	vm->bytes += extra;
	*capacity = n;
	return true;
}

// ---- text ----

typedef struct wwText
{
	char* chars;
	uint32_t length, capacity;
	bool failed;
} wwText;

static void ww_TextPut(wwScriptVM* vm, wwText* t, const char* s, uint32_t n)
{
	if (t->failed)
		return;
	if ((uint64_t)t->length + n + 1 > WW_SCRIPT_MEMORY_CAP)
	{
		t->failed = true;
		return;
	}
	if (!ww_GrowArray(vm->context, (void**)&t->chars, &t->capacity, t->length + n + 1, 1))
	{
		t->failed = true;
		return;
	}
	memcpy(t->chars + t->length, s, n);
	t->length += n;
	t->chars[t->length] = 0;
	vm->work += n / WW_SCRIPT_WORK_BYTES;
}

static void ww_TextCStr(wwScriptVM* vm, wwText* t, const char* s)
{
	ww_TextPut(vm, t, s, (uint32_t)strlen(s));
}

static void ww_TextUInt(wwScriptVM* vm, wwText* t, uint64_t v)
{
	char digits[24];
	int n = 0;
	do
	{
		digits[n++] = (char)('0' + v % 10);
		v /= 10;
	} while (v != 0);
	char out[24];
	for (int i = 0; i < n; ++i)
		out[i] = digits[n - 1 - i];
	ww_TextPut(vm, t, out, (uint32_t)n);
}

// Numbers as text, the same on every platform: integers exactly (below 2^53), others
// with up to 6 decimals, trailing zeros trimmed; huge values in powers of ten.
static void ww_TextNumber(wwScriptVM* vm, wwText* t, double v)
{
	if (v != v)
	{
		ww_TextCStr(vm, t, "nan");
		return;
	}
	if (v < 0)
	{
		ww_TextPut(vm, t, "-", 1);
		v = -v;
	}
	if (v > 9007199254740992.0)
	{
		if (v == v * 2.0)
		{
			ww_TextCStr(vm, t, "inf");
			return;
		}
		int exponent = 0;
		while (v >= 10.0)
		{
			v /= 10.0;
			exponent++;
		}
		ww_TextNumber(vm, t, v);
		ww_TextCStr(vm, t, "e");
		ww_TextUInt(vm, t, (uint64_t)exponent);
		return;
	}
	double whole = (double)(uint64_t)v;
	uint64_t frac = (uint64_t)((v - whole) * 1e6 + 0.5);
	uint64_t integer = (uint64_t)whole;
	if (frac >= 1000000u)
	{
		integer += 1;
		frac -= 1000000u;
	}
	ww_TextUInt(vm, t, integer);
	if (frac == 0)
		return;
	char digits[8];
	int n = 6;
	for (int i = 5; i >= 0; --i)
	{
		digits[i] = (char)('0' + frac % 10);
		frac /= 10;
	}
	while (n > 0 && digits[n - 1] == '0')
		n--;
	ww_TextPut(vm, t, ".", 1);
	ww_TextPut(vm, t, digits, (uint32_t)n);
}

// ---- values ----

static const wwScriptObject* ww_Object(const wwScriptVM* vm, uint32_t ref)
{
	return vm->objects + (ref - 1);
}

// The bytes of a string value.
static const char* ww_StringChars(const wwScriptVM* vm, wwValue v, uint32_t* length)
{
	if (v.ref & WW_CONST_STRING)
	{
		const wwScriptConstant* c = vm->program->constants + (v.ref & ~WW_CONST_STRING);
		*length = c->length;
		return c->chars;
	}
	const wwScriptObject* o = ww_Object(vm, v.ref);
	*length = o->length;
	return o->chars;
}

static bool ww_Truthy(wwValue v)
{
	if (v.type == WW_VALUE_NONE)
		return false;
	if (v.type == WW_VALUE_BOOL)
		return v.number != 0.0;
	return true;
}

static void ww_TextValue(wwScriptVM* vm, wwText* t, wwValue v, int depth)
{
	switch (v.type)
	{
		case WW_VALUE_NONE:
			ww_TextCStr(vm, t, "none");
			break;
		case WW_VALUE_BOOL:
			ww_TextCStr(vm, t, v.number != 0.0 ? "true" : "false");
			break;
		case WW_VALUE_NUMBER:
			ww_TextNumber(vm, t, v.number);
			break;
		case WW_VALUE_STRING:
		{
			uint32_t n;
			const char* s = ww_StringChars(vm, v, &n);
			ww_TextPut(vm, t, s, n);
			break;
		}
		case WW_VALUE_LIST:
		{
			const wwScriptObject* o = ww_Object(vm, v.ref);
			ww_TextPut(vm, t, "[", 1);
			for (uint32_t i = 0; i < o->length; ++i)
			{
				if (i > 0)
					ww_TextPut(vm, t, ", ", 2);
				if (depth >= 3)
				{
					ww_TextPut(vm, t, "...", 3);
					break;
				}
				ww_TextValue(vm, t, ww_Object(vm, v.ref)->items[i], depth + 1);
			}
			ww_TextPut(vm, t, "]", 1);
			break;
		}
		case WW_VALUE_SECTOR:
			ww_TextCStr(vm, t, "sector ");
			ww_TextUInt(vm, t, v.ref);
			break;
		case WW_VALUE_UNIT:
			ww_TextCStr(vm, t, "unit ");
			ww_TextUInt(vm, t, (v.ref & 0xffffu) - 1);
			break;
		case WW_VALUE_PLAYER:
			ww_TextCStr(vm, t, "player");
			break;
		case WW_VALUE_FUNCTION:
		{
			const wwScriptConstant* c = vm->program->constants + vm->program->functions[v.ref].name;
			ww_TextCStr(vm, t, "fn ");
			ww_TextPut(vm, t, c->chars, c->length);
			break;
		}
	}
}

static const char* ww_TypeName(uint32_t type)
{
	static const char* names[] = { "none", "a boolean", "a number", "a string", "a list", "a sector", "a unit", "the player",
		"a function" };
	return type < sizeof(names) / sizeof(names[0]) ? names[type] : "a value";
}

// ---- objects and the collector ----

// Marking uses an explicit worklist (lists nest as deep as memory allows; recursion
// could overflow the wasm stack). The worklist is scratch, not script memory.
typedef struct wwMarker
{
	uint32_t* refs;
	uint32_t count, capacity;
	bool failed;
} wwMarker;

static void ww_MarkPush(wwScriptVM* vm, wwMarker* m, wwValue v)
{
	if (!((v.type == WW_VALUE_STRING && !(v.ref & WW_CONST_STRING)) || v.type == WW_VALUE_LIST))
		return;
	wwScriptObject* o = vm->objects + (v.ref - 1);
	if (o->mark)
		return;
	o->mark = 1;
	if (o->type != WW_VALUE_LIST)
		return;
	if (m->count == m->capacity)
	{
		uint32_t cap = m->capacity < 64 ? 64 : m->capacity * 2;
		uint32_t* p = ww_Alloc(vm->context, sizeof(uint32_t) * cap);
		if (p == NULL)
		{
			m->failed = true;
			return;
		}
		if (m->refs != NULL)
		{
			memcpy(p, m->refs, sizeof(uint32_t) * m->count);
			ww_Free(vm->context, m->refs);
		}
		m->refs = p;
		m->capacity = cap;
	}
	m->refs[m->count++] = v.ref;
}

static void ww_MarkAll(wwScriptVM* vm, wwMarker* m)
{
	while (m->count > 0 && !m->failed)
	{
		const wwScriptObject* o = vm->objects + (m->refs[--m->count] - 1);
		for (uint32_t i = 0; i < o->length; ++i)
			ww_MarkPush(vm, m, o->items[i]);
	}
}

static void ww_FreeObject(wwScriptVM* vm, uint32_t slot)
{
	wwScriptObject* o = vm->objects + slot;
	if (o->type == WW_VALUE_STRING)
		ww_ScriptRelease(vm, o->chars, (size_t)o->capacity);
	else if (o->type == WW_VALUE_LIST)
		ww_ScriptRelease(vm, o->items, (size_t)o->capacity * WW_VALUE_BYTES);
	memset(o, 0, sizeof(*o));
	o->nextFree = vm->objectFree;
	vm->objectFree = slot + 1;
}

// Mark from the globals and every thread's stack, then free the rest (highest slot
// first, so the free list hands out low slots first: the same order on every run).
// Out of scratch memory for marking: nothing is freed this time.
static void ww_Collect(wwScriptVM* vm)
{
	wwMarker m = { 0 };
	for (uint32_t i = 0; i < vm->program->globalCount; ++i)
		ww_MarkPush(vm, &m, vm->globals[i]);
	ww_MarkAll(vm, &m);
	for (uint32_t i = 0; i < vm->threadCapacity && !m.failed; ++i)
	{
		const wwScriptThread* t = vm->threads + i;
		if (t->state == WW_THREAD_FREE)
			continue;
		for (uint32_t k = 0; k < t->stackCount; ++k)
			ww_MarkPush(vm, &m, t->stack[k]);
		ww_MarkAll(vm, &m);
	}
	ww_Free(vm->context, m.refs);
	for (uint32_t i = vm->objectCapacity; i-- > 0;)
	{
		wwScriptObject* o = vm->objects + i;
		if (o->type == 0)
			continue;
		if (o->mark || m.failed)
			o->mark = 0;
		else
			ww_FreeObject(vm, i);
	}
	vm->gcThreshold = vm->bytes * 2 > WW_GC_MIN ? vm->bytes * 2 : WW_GC_MIN;
}

// A new object slot (0 when over the cap).
static uint32_t ww_NewObject(wwScriptVM* vm, uint32_t type)
{
	if (vm->objectFree == 0)
	{
		// Object records hold pointers (their size differs natively and in wasm): they count
		// as WW_OBJECT_BYTES each, so memory figures and collections agree on both.
		uint32_t old = vm->objectCapacity;
		uint64_t before = vm->bytes;
		if (vm->bytes + (uint64_t)(old < 8 ? 8 : old) * WW_OBJECT_BYTES > WW_SCRIPT_MEMORY_CAP ||
			!ww_ScriptGrow(vm, (void**)&vm->objects, &vm->objectCapacity, old + 1, sizeof(wwScriptObject)))
			return 0;
		vm->bytes = before + (uint64_t)(vm->objectCapacity - old) * WW_OBJECT_BYTES;
		for (uint32_t i = vm->objectCapacity; i-- > old;)
		{
			vm->objects[i].nextFree = vm->objectFree;
			vm->objectFree = i + 1;
		}
	}
	uint32_t ref = vm->objectFree;
	wwScriptObject* o = vm->objects + (ref - 1);
	vm->objectFree = o->nextFree;
	memset(o, 0, sizeof(*o));
	o->type = type;
	return ref;
}

static bool ww_NewString(wwScriptVM* vm, const char* chars, uint32_t length, wwValue* out)
{
	uint32_t ref = ww_NewObject(vm, WW_VALUE_STRING);
	if (ref == 0)
		return false;
	char* p = ww_ScriptAlloc(vm, (size_t)length + 1, (size_t)length + 1);
	if (p == NULL)
	{
		ww_FreeObject(vm, ref - 1);
		return false;
	}
	memcpy(p, chars, length);
	p[length] = 0;
	vm->work += length / WW_SCRIPT_WORK_BYTES;
	wwScriptObject* o = vm->objects + (ref - 1);
	o->chars = p;
	o->length = length;
	o->capacity = length + 1;
	*out = (wwValue){ WW_VALUE_STRING, ref, 0.0 };
	return true;
}

static bool ww_NewList(wwScriptVM* vm, const wwValue* items, uint32_t count, wwValue* out)
{
	uint32_t ref = ww_NewObject(vm, WW_VALUE_LIST);
	if (ref == 0)
		return false;
	uint32_t capacity = count < 4 ? 4 : count;
	wwValue* p = ww_ScriptAlloc(vm, (size_t)capacity * WW_VALUE_BYTES, sizeof(wwValue) * capacity);
	if (p == NULL)
	{
		ww_FreeObject(vm, ref - 1);
		return false;
	}
	if (count)
		memcpy(p, items, sizeof(wwValue) * count);
	vm->work += count / 4;
	wwScriptObject* o = vm->objects + (ref - 1);
	o->items = p;
	o->length = count;
	o->capacity = capacity;
	*out = (wwValue){ WW_VALUE_LIST, ref, 0.0 };
	return true;
}

// ---- the log ----

static void ww_LogRecord(wwScriptVM* vm, uint32_t kind, uint32_t line, const char* text, uint32_t length)
{
	uint32_t padded = (length + 3) & ~3u;
	// Charged whether or not the record fits: how full the log is (the host empties it when
	// it likes; a snapshot leaves it out) must not change what a thread can do in a tick.
	vm->work += length / WW_SCRIPT_WORK_BYTES;
	if (vm->logSize + 16 + padded > WW_LOG_CAP)
	{
		vm->logDropped++;
		return;
	}
	if (!ww_GrowArray(vm->context, (void**)&vm->log, &vm->logCapacity, vm->logSize + 16 + padded, 1))
	{
		vm->logDropped++;
		return;
	}
	uint32_t header[4] = { vm->tick, kind, line, length };
	memcpy(vm->log + vm->logSize, header, 16);
	memcpy(vm->log + vm->logSize + 16, text, length);
	memset(vm->log + vm->logSize + 16 + length, 0, padded - length);
	vm->logSize += 16 + padded;
}

// ---- threads ----

static void ww_ListPush(wwScriptVM* vm, wwWaitList* list, uint32_t slot)
{
	vm->threads[slot].next = 0;
	if (list->tail)
		vm->threads[list->tail - 1].next = slot + 1;
	else
		list->head = slot + 1;
	list->tail = slot + 1;
}

static uint32_t ww_ListPop(wwScriptVM* vm, wwWaitList* list)
{
	uint32_t slot = list->head - 1;
	list->head = vm->threads[slot].next;
	if (list->head == 0)
		list->tail = 0;
	vm->threads[slot].next = 0;
	return slot;
}

static void ww_MakeReady(wwScriptVM* vm, uint32_t slot)
{
	vm->threads[slot].state = WW_THREAD_READY;
	ww_ListPush(vm, &vm->ready, slot);
}

static void ww_FreeThread(wwScriptVM* vm, uint32_t slot)
{
	wwScriptThread* t = vm->threads + slot;
	ww_ScriptRelease(vm, t->frames, (size_t)t->frameCapacity * WW_FRAME_BYTES);
	ww_ScriptRelease(vm, t->stack, (size_t)t->stackCapacity * WW_VALUE_BYTES);
	uint32_t free = vm->threadFree;
	memset(t, 0, sizeof(*t));
	t->next = free;
	vm->threadFree = slot + 1;
	vm->threadCount--;
	vm->bytes -= WW_THREAD_BYTES;
}

static bool ww_PushFrame(wwScriptVM* vm, wwScriptThread* t, uint32_t function, uint32_t base)
{
	const wwScriptFunction* f = vm->program->functions + function;
	uint32_t frameCap = t->frameCapacity, stackCap = t->stackCapacity;
	void* frames = t->frames;
	void* stack = t->stack;
	// ww_ScriptGrow counts sizeof bytes; the logical size of a frame and a value are fixed
	// (12 and 16 bytes), equal to sizeof natively and in wasm, so the counts agree.
	if (!ww_ScriptGrow(vm, &frames, &frameCap, t->frameCount + 1, sizeof(wwScriptFrame)))
		return false;
	t->frames = frames;
	t->frameCapacity = frameCap;
	if (!ww_ScriptGrow(vm, &stack, &stackCap, base + f->localCount + f->maxStack + 1, sizeof(wwValue)))
		return false;
	t->stack = stack;
	t->stackCapacity = stackCap;
	for (uint32_t i = base + f->paramCount; i < base + f->localCount; ++i)
		t->stack[i] = WW_NONE_VALUE;
	t->stackCount = base + f->localCount;
	t->frames[t->frameCount++] = (wwScriptFrame){ function, 0, base };
	return true;
}

// A new ready thread running `function` with `argc` arguments (missing ones none);
// UINT32_MAX when the VM is out of threads or memory.
static uint32_t ww_StartThread(
	wwScriptVM* vm, uint32_t function, const wwValue* args, uint32_t argc, uint32_t handler, uint32_t parent)
{
	if (vm->threadCount >= WW_SCRIPT_MAX_THREADS || vm->bytes + WW_THREAD_BYTES > WW_SCRIPT_MEMORY_CAP)
		return WW_NO_SLOT;
	if (vm->threadFree == 0)
	{
		uint32_t old = vm->threadCapacity;
		uint32_t cap = old;
		void* threads = vm->threads;
		// Thread records themselves are counted per live thread (WW_THREAD_BYTES), not here.
		uint64_t before = vm->bytes;
		if (!ww_ScriptGrow(vm, &threads, &cap, old + 1, sizeof(wwScriptThread)))
			return WW_NO_SLOT;
		vm->bytes = before;
		vm->threads = threads;
		vm->threadCapacity = cap;
		for (uint32_t i = cap; i-- > old;)
		{
			vm->threads[i].next = vm->threadFree;
			vm->threadFree = i + 1;
		}
	}
	uint32_t slot = vm->threadFree - 1;
	wwScriptThread* t = vm->threads + slot;
	vm->threadFree = t->next;
	memset(t, 0, sizeof(*t));
	vm->threadCount++;
	vm->bytes += WW_THREAD_BYTES;
	t->id = ++vm->nextThreadId;
	t->handler = handler;
	t->parent = parent;
	t->startTick = vm->tick;
	t->state = WW_THREAD_READY;
	const wwScriptFunction* f = vm->program->functions + function;
	uint32_t cap = 0;
	void* stack = NULL;
	if (!ww_ScriptGrow(vm, &stack, &cap, f->localCount + f->maxStack + 1, sizeof(wwValue)))
	{
		ww_FreeThread(vm, slot);
		return WW_NO_SLOT;
	}
	t->stack = stack;
	t->stackCapacity = cap;
	vm->work += WW_SCRIPT_THREAD_COST + cap / 4;
	for (uint32_t i = 0; i < f->paramCount; ++i)
		t->stack[i] = i < argc ? args[i] : WW_NONE_VALUE;
	if (!ww_PushFrame(vm, t, function, 0))
	{
		ww_FreeThread(vm, slot);
		return WW_NO_SLOT;
	}
	ww_ListPush(vm, &vm->ready, slot);
	return slot;
}

// Sifts `timer` up into the heap vm->timers[0..at] (at: its free end), by (tick, seq).
static void ww_TimerSiftUp(wwScriptVM* vm, uint32_t at, wwTimer timer)
{
	while (at > 0)
	{
		const wwTimer* p = vm->timers + (at - 1) / 2;
		if (p->tick < timer.tick || (p->tick == timer.tick && p->seq < timer.seq))
			break;
		vm->timers[at] = *p;
		at = (at - 1) / 2;
	}
	vm->timers[at] = timer;
}

static void ww_TimerPush(wwScriptVM* vm, uint32_t tick, uint32_t who)
{
	if (!ww_ScriptGrow(vm, (void**)&vm->timers, &vm->timerCapacity, vm->timerCount + 1, sizeof(wwTimer)))
		return; // over the cap: the timer is lost (the thread was stopped by its caller's check)
	ww_TimerSiftUp(vm, vm->timerCount++, (wwTimer){ tick, vm->timerSeq++, who });
}

static wwTimer ww_TimerPop(wwScriptVM* vm)
{
	wwTimer top = vm->timers[0];
	wwTimer last = vm->timers[--vm->timerCount];
	uint32_t i = 0, n = vm->timerCount;
	for (;;)
	{
		uint32_t child = 2 * i + 1;
		if (child >= n)
			break;
		if (child + 1 < n &&
			(vm->timers[child + 1].tick < vm->timers[child].tick ||
				(vm->timers[child + 1].tick == vm->timers[child].tick && vm->timers[child + 1].seq < vm->timers[child].seq)))
			child++;
		const wwTimer* c = vm->timers + child;
		if (last.tick < c->tick || (last.tick == c->tick && last.seq < c->seq))
			break;
		vm->timers[i] = *c;
		i = child;
	}
	if (n > 0)
		vm->timers[i] = last;
	return top;
}

// ---- runtime errors ----

static void ww_TextProgramConst(wwScriptVM* vm, wwText* t, const wwScriptProgram* p, uint32_t constant)
{
	const wwScriptConstant* c = p->constants + constant;
	ww_TextPut(vm, t, c->chars, c->length);
}

static void ww_TextConst(wwScriptVM* vm, wwText* t, uint32_t constant)
{
	ww_TextProgramConst(vm, t, vm->program, constant);
}

// "thread 3 (on start, started at tick 1) doors:5: ": names the thread, what started it,
// the script and line of the instruction it stopped at, in program `p` (the thread's
// code); returns that line (0 unknown).
static uint32_t ww_TextThread(wwScriptVM* vm, wwText* text, const wwScriptProgram* p, const wwScriptThread* t)
{
	ww_TextCStr(vm, text, "thread ");
	ww_TextUInt(vm, text, t->id);
	ww_TextCStr(vm, text, " (");
	if (t->handler != WW_NO_SLOT)
		ww_TextProgramConst(vm, text, p, p->handlers[t->handler].description);
	else if (t->frameCount > 0)
	{
		ww_TextCStr(vm, text, "spawn ");
		ww_TextProgramConst(vm, text, p, p->functions[t->frames[0].function].name);
	}
	ww_TextCStr(vm, text, ", started at tick ");
	ww_TextUInt(vm, text, t->startTick);
	ww_TextCStr(vm, text, ") ");
	if (t->frameCount == 0)
		return 0;
	const wwScriptFrame* fr = t->frames + t->frameCount - 1;
	const wwScriptFunction* f = p->functions + fr->function;
	uint32_t pc = fr->pc > 0 ? fr->pc - 1 : 0;
	uint32_t line = p->lines[f->codeStart + pc];
	ww_TextProgramConst(vm, text, p, f->file);
	ww_TextCStr(vm, text, ":");
	ww_TextUInt(vm, text, line);
	ww_TextCStr(vm, text, ": ");
	return line;
}

// "runtime error: thread 3 (on start, started at tick 1) doors:5: message", with a help line.
static void ww_ThreadError(wwScriptVM* vm, uint32_t slot, const char* message, const char* detail, const char* help)
{
	wwScriptThread* t = vm->threads + slot;
	wwText text = { 0 };
	ww_TextCStr(vm, &text, "runtime error: ");
	uint32_t line = ww_TextThread(vm, &text, vm->program, t);
	ww_TextCStr(vm, &text, message);
	if (detail != NULL)
		ww_TextCStr(vm, &text, detail);
	if (help != NULL)
	{
		ww_TextCStr(vm, &text, "\n  help: ");
		ww_TextCStr(vm, &text, help);
	}
	if (!text.failed && text.chars != NULL)
		ww_LogRecord(vm, 1, line, text.chars, text.length);
	ww_Free(vm->context, text.chars);
}

// ---- events ----

static void ww_StartHandler(wwScriptVM* vm, uint32_t handler, const wwValue* args, uint32_t argc, uint32_t parent)
{
	const wwScriptHandler* h = vm->program->handlers + handler;
	if (ww_StartThread(vm, h->function, args, argc, handler, parent) == WW_NO_SLOT)
	{
		wwText text = { 0 };
		ww_TextCStr(vm, &text, "runtime error: could not start ");
		ww_TextConst(vm, &text, h->description);
		ww_TextCStr(vm, &text, ": out of script threads or memory");
		if (!text.failed && text.chars != NULL)
			ww_LogRecord(vm, 1, 0, text.chars, text.length);
		ww_Free(vm->context, text.chars);
	}
}

// Starts the event's handlers, then wakes every thread waiting for it (in the order
// they began waiting).
static void ww_Raise(wwScriptVM* vm, uint32_t event, const wwValue* args, uint32_t argc, uint32_t parent)
{
	for (uint32_t k = vm->eventHandlerStart[event]; k < vm->eventHandlerStart[event + 1]; ++k)
		ww_StartHandler(vm, vm->eventHandlers[k], args, argc, parent);
	wwWaitList* list = vm->eventWaits + event;
	while (list->head)
		ww_MakeReady(vm, ww_ListPop(vm, list));
}

static void ww_PlaceEvent(wwScriptVM* vm, uint32_t kind, int32_t sector, wwValue who)
{
	if (sector < 0 || (uint32_t)sector >= vm->sectorCount)
		return;
	uint32_t whoFlag = who.type == WW_VALUE_PLAYER ? WW_HANDLER_WHO_PLAYER : WW_HANDLER_WHO_UNIT;
	for (uint32_t k = vm->sectorHandlerStart[sector]; k < vm->sectorHandlerStart[sector + 1]; ++k)
	{
		uint32_t handler = vm->sectorHandlers[k];
		const wwScriptHandler* h = vm->program->handlers + handler;
		if (h->kind == kind && (h->flags & whoFlag))
			ww_StartHandler(vm, handler, &who, 1, 0);
	}
}

uint32_t ww_SeenGoal(uint32_t unitState)
{
	return unitState == WW_UNIT_REACHED_GOAL ? WW_SEEN_REACHED : unitState == WW_UNIT_PATH_FAILED ? WW_SEEN_FAILED : WW_SEEN_BUSY;
}

// Unit `slot` reached its goal (WW_HANDLER_ARRIVE) or gave up (WW_HANDLER_FAIL): the
// handlers for any unit and for this one, merged in program order.
static void ww_GoalEvent(wwScriptVM* vm, uint32_t kind, uint32_t slot, wwValue who)
{
	uint32_t a = 0, b = slot < vm->goalSlotCount ? vm->goalHandlerStart[slot] : 0;
	uint32_t bEnd = slot < vm->goalSlotCount ? vm->goalHandlerStart[slot + 1] : 0;
	while (a < vm->unitHandlerCount || b < bEnd)
	{
		bool fromAny = b >= bEnd || (a < vm->unitHandlerCount && vm->unitHandlers[a] < vm->goalHandlers[b]);
		uint32_t handler = fromAny ? vm->unitHandlers[a++] : vm->goalHandlers[b++];
		if (vm->program->handlers[handler].kind == kind)
			ww_StartHandler(vm, handler, &who, 1, 0);
	}
}

void ww_ScriptHit(wwScriptVM* vm, wwValue attacker, wwValue target)
{
	wwValue args[2] = { attacker, target };
	for (uint32_t k = 0; k < vm->unitHandlerCount; ++k)
	{
		uint32_t handler = vm->unitHandlers[k];
		if (vm->program->handlers[handler].kind == WW_HANDLER_HIT)
			ww_StartHandler(vm, handler, args, 2, 0);
	}
}

// Starts the handlers of one kind (use or cross) on edge-table entry `edge` that `who` may trigger.
static void ww_EdgeEvent(wwScriptVM* vm, uint32_t kind, uint32_t edge, wwValue who)
{
	uint32_t whoFlag = who.type == WW_VALUE_PLAYER ? WW_HANDLER_WHO_PLAYER : WW_HANDLER_WHO_UNIT;
	for (uint32_t k = vm->edgeHandlerStart[edge]; k < vm->edgeHandlerStart[edge + 1]; ++k)
	{
		uint32_t handler = vm->edgeHandlers[k];
		const wwScriptHandler* h = vm->program->handlers + handler;
		if (h->kind == kind && (h->flags & whoFlag))
			ww_StartHandler(vm, handler, &who, 1, 0);
	}
}

// Twice the signed area of (a, b, p): > 0 when p is left of a->b.
static double ww_Orient(double ax, double ay, double bx, double by, double px, double py)
{
	return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Whether a move from p to q crosses edge e: p and q on different sides of its line (a
// point on the line counts as left, so a body that stops on the line crosses once), and
// the move's line separates the edge's ends (or touches one).
static bool ww_Crosses(const wwScriptEdge* e, double px, double py, double qx, double qy)
{
	double ax = e->ax, ay = e->ay, bx = e->bx, by = e->by;
	bool sp = ww_Orient(ax, ay, bx, by, px, py) >= 0.0, sq = ww_Orient(ax, ay, bx, by, qx, qy) >= 0.0;
	if (sp == sq)
		return false;
	double oa = ww_Orient(px, py, qx, qy, ax, ay), ob = ww_Orient(px, py, qx, qy, bx, by);
	return (oa <= 0.0 && ob >= 0.0) || (oa >= 0.0 && ob <= 0.0);
}

// The edge table's segments where the level has their vertices now (a vertex patch moves
// them); a vertex no edge of the level uses keeps its compiled place. Not state: derived.
static void ww_RefreshEdges(wwScriptVM* vm, const wwLevel* level)
{
	const wwScriptProgram* p = vm->program;
	for (uint32_t i = 0; i < p->edgeCount; ++i)
	{
		const wwScriptEdge* e = p->edges + i;
		wwScriptEdge* now = vm->edgeNow + i;
		*now = *e;
		const uint32_t vertices[2] = { e->a, e->b };
		int32_t* xy[2][2] = { { &now->ax, &now->ay }, { &now->bx, &now->by } };
		for (int k = 0; k < 2; ++k)
		{
			uint32_t v = vertices[k];
			if (level == NULL || v >= level->vertexCount || level->vertexEndStart[v] == level->vertexEndStart[v + 1])
				continue;
			uint32_t end = level->vertexEnds[level->vertexEndStart[v]];
			const wwEdge* at = level->edges + (end >> 1);
			*xy[k][0] = end & 1 ? at->bx : at->ax;
			*xy[k][1] = end & 1 ? at->by : at->ay;
		}
	}
}

// The cross handlers a move from (px, py) to (qx, qy) triggers, in edge-table order.
static void ww_ObserveCrossing(wwScriptVM* vm, wwValue who, double px, double py, double qx, double qy)
{
	if (px == qx && py == qy)
		return;
	double minX = px < qx ? px : qx, maxX = px < qx ? qx : px, minY = py < qy ? py : qy, maxY = py < qy ? qy : py;
	const wwScriptProgram* p = vm->program;
	for (uint32_t i = 0; i < p->edgeCount; ++i)
	{
		if (!(vm->edgeKinds[i] & 2u))
			continue;
		const wwScriptEdge* e = vm->edgeNow + i;
		if ((e->ax < minX && e->bx < minX) || (e->ax > maxX && e->bx > maxX) || (e->ay < minY && e->by < minY) ||
			(e->ay > maxY && e->by > maxY))
			continue;
		if (ww_Crosses(e, px, py, qx, qy))
			ww_EdgeEvent(vm, WW_HANDLER_CROSS, i, who);
	}
}

static wwValue ww_UnitValue(const wwWorld* w, uint32_t slot)
{
	const wwUnit* u = w->units + slot;
	return (wwValue){ WW_VALUE_UNIT, (uint32_t)u->generation << 16 | (slot + 1), 0.0 };
}

// The unit a value names, or NULL when it is gone.
static wwUnit* ww_UnitOf(const wwWorld* w, wwValue v, uint32_t* slotOut)
{
	if (v.type != WW_VALUE_UNIT)
		return NULL;
	uint32_t slot = (v.ref & 0xffffu) - 1;
	if (slot >= w->s.unitCount)
		return NULL;
	wwUnit* u = w->units + slot;
	if (!u->alive || u->player || u->generation != (v.ref >> 16))
		return NULL;
	*slotOut = slot;
	return u;
}

// The hits units' characters landed in this tick (the bodies part stepped before the
// scripts): a pair (attacker, victim) that did not touch in the last tick starts the hit
// handlers, in the order the physics found the pairs. A blade resting on a body is one hit.
static void ww_ObserveHits(wwScriptVM* vm, wwWorld* w)
{
	uint32_t attackers[WW_SCRIPT_HIT_PAIRS], victims[WW_SCRIPT_HIT_PAIRS];
	uint32_t n = ww_UnitHits(w, attackers, victims, WW_SCRIPT_HIT_PAIRS);
	for (uint32_t k = 0; k < n; ++k)
	{
		bool touching = false;
		for (uint32_t j = 0; j < vm->hitPairCount && !touching; ++j)
			touching = vm->hitPairs[2 * j] == attackers[k] && vm->hitPairs[2 * j + 1] == victims[k];
		if (!touching)
			ww_ScriptHit(vm, ww_UnitValue(w, attackers[k]), ww_UnitValue(w, victims[k]));
	}
	for (uint32_t k = 0; k < n; ++k)
	{
		vm->hitPairs[2 * k] = attackers[k];
		vm->hitPairs[2 * k + 1] = victims[k];
	}
	vm->hitPairCount = n;
}

// Enter and leave: every live unit (slot order), then the player, against where the VM
// last saw it. A unit or player seen for the first time is only recorded.
static void ww_ObservePlaces(wwScriptVM* vm, wwWorld* w)
{
	if (!ww_ScriptGrow(vm, (void**)&vm->seen, &vm->seenCapacity, w->s.unitCount + 1, sizeof(wwSeen)))
		return;
	for (uint32_t slot = 0; slot < w->s.unitCount; ++slot)
	{
		const wwUnit* u = w->units + slot;
		wwSeen* seen = vm->seen + slot;
		if (!u->alive || u->player)
		{
			seen->generation = 0;
			continue;
		}
		if (seen->generation != (uint32_t)u->generation + 1)
		{
			seen->generation = (uint32_t)u->generation + 1;
			seen->sector = u->sector;
			seen->x = vm->hasCrossHandlers ? u->x : 0.0;
			seen->y = vm->hasCrossHandlers ? u->y : 0.0;
			seen->goal = vm->hasGoalHandlers ? ww_SeenGoal(u->state) : WW_SEEN_BUSY;
			continue;
		}
		if (vm->hasGoalHandlers)
		{
			uint32_t goal = ww_SeenGoal(u->state);
			if (goal != seen->goal)
			{
				seen->goal = goal;
				if (goal != WW_SEEN_BUSY)
					ww_GoalEvent(vm, goal == WW_SEEN_REACHED ? WW_HANDLER_ARRIVE : WW_HANDLER_FAIL, slot, ww_UnitValue(w, slot));
				seen = vm->seen + slot;
			}
		}
		if (vm->hasCrossHandlers)
		{
			ww_ObserveCrossing(vm, ww_UnitValue(w, slot), seen->x, seen->y, u->x, u->y);
			seen = vm->seen + slot;
			seen->x = u->x;
			seen->y = u->y;
		}
		if (seen->sector == u->sector)
			continue;
		int32_t from = seen->sector;
		seen->sector = u->sector;
		if (vm->hasPlaceHandlers)
		{
			wwValue who = ww_UnitValue(w, slot);
			ww_PlaceEvent(vm, WW_HANDLER_LEAVE, from, who);
			ww_PlaceEvent(vm, WW_HANDLER_ENTER, u->sector, who);
		}
	}
	if (!w->player.alive)
	{
		vm->playerSeen.generation = 0;
		return;
	}
	if (vm->playerSeen.generation != (uint32_t)w->player.generation + 1)
	{
		vm->playerSeen.generation = (uint32_t)w->player.generation + 1;
		vm->playerSeen.sector = w->player.sector;
		vm->playerSeen.x = vm->hasCrossHandlers ? w->player.x : 0.0;
		vm->playerSeen.y = vm->hasCrossHandlers ? w->player.y : 0.0;
		return;
	}
	if (vm->hasCrossHandlers)
	{
		ww_ObserveCrossing(
			vm, (wwValue){ WW_VALUE_PLAYER, 0, 0.0 }, vm->playerSeen.x, vm->playerSeen.y, w->player.x, w->player.y);
		vm->playerSeen.x = w->player.x;
		vm->playerSeen.y = w->player.y;
	}
	if (vm->playerSeen.sector != w->player.sector)
	{
		int32_t from = vm->playerSeen.sector;
		vm->playerSeen.sector = w->player.sector;
		wwValue who = { WW_VALUE_PLAYER, 0, 0.0 };
		ww_PlaceEvent(vm, WW_HANDLER_LEAVE, from, who);
		ww_PlaceEvent(vm, WW_HANDLER_ENTER, w->player.sector, who);
	}
}

// Where along p->q (0..1) the segment a-b meets it; -1 when they do not meet.
static double ww_SegmentHit(double px, double py, double qx, double qy, double ax, double ay, double bx, double by)
{
	double rx = qx - px, ry = qy - py, sx = bx - ax, sy = by - ay;
	double denominator = rx * sy - ry * sx;
	if (denominator == 0.0)
		return -1.0; // parallel: a use ray along an edge uses nothing
	double t = ((ax - px) * sy - (ay - py) * sx) / denominator;
	double u = ((ax - px) * ry - (ay - py) * rx) / denominator;
	return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0 ? t : -1.0;
}

// The player's use (docs/scripting.md "Edge events"): a ray from its centre along its yaw,
// WW_SCRIPT_USE_RANGE long, finds the nearest edge with use handlers; a wall of the level
// nearer than that edge stops it (no using a switch through a wall). Edges are the
// program's table, walls the level's own.
static void ww_UseEdges(wwScriptVM* vm, wwWorld* w)
{
	const wwScriptProgram* p = vm->program;
	const wwPlayer* pl = &w->player;
	double px = pl->x, py = pl->y;
	double qx = px + WW_SCRIPT_USE_RANGE * wwCos(pl->yaw), qy = py + WW_SCRIPT_USE_RANGE * wwSin(pl->yaw);
	uint32_t best = WW_NO_SLOT;
	double bestT = 2.0;
	for (uint32_t i = 0; i < p->edgeCount; ++i)
	{
		if (!(vm->edgeKinds[i] & 1u))
			continue;
		const wwScriptEdge* e = vm->edgeNow + i;
		double t = ww_SegmentHit(px, py, qx, qy, e->ax, e->ay, e->bx, e->by);
		if (t >= 0.0 && t < bestT)
		{
			bestT = t;
			best = i;
		}
	}
	if (best == WW_NO_SLOT)
		return;
	const wwLevel* level = ww_GetLevel(w->context, w->level);
	const wwScriptEdge* used = vm->edgeNow + best;
	for (uint32_t k = 0; level != NULL && k < level->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + k;
		if (!e->isWall)
			continue;
		// The used edge may itself be a wall (a switch): its own segment does not stop the ray.
		bool same = (e->ax == used->ax && e->ay == used->ay && e->bx == used->bx && e->by == used->by) ||
			(e->ax == used->bx && e->ay == used->by && e->bx == used->ax && e->by == used->ay);
		if (same)
			continue;
		double t = ww_SegmentHit(px, py, qx, qy, e->ax, e->ay, e->bx, e->by);
		if (t >= 0.0 && t < bestT - 1e-9)
			return;
	}
	ww_EdgeEvent(vm, WW_HANDLER_USE, best, (wwValue){ WW_VALUE_PLAYER, 0, 0.0 });
}

// ---- built-ins ----

typedef enum wwCallResult
{
	WW_CALL_OK,
	WW_CALL_ERROR,
} wwCallResult;

typedef struct wwCallError
{
	const char* message;
	const char* detail;
	const char* help;
} wwCallError;

static wwCallResult ww_Fail1(wwCallError* e, const char* message, const char* detail)
{
	e->message = message;
	e->detail = detail;
	return WW_CALL_ERROR;
}

static wwWorldId ww_IdOfWorld(const wwWorld* w)
{
	uint16_t slot1 = ww_WorldIndex1(w);
	wwWorldId id = { slot1, w->context->worldGenerations[slot1 - 1] };
	return id;
}

// move_floor / move_ceiling on a sector or a list of sectors (e.g. `tag 2`).
static wwCallResult ww_MoveSurfaces(wwScriptVM* vm, wwWorld* w, uint32_t surface, wwValue* args, wwValue* result, wwCallError* e)
{
	if (args[1].type != WW_VALUE_NUMBER || args[2].type != WW_VALUE_NUMBER)
		return ww_Fail1(e, "the height and the speed must be numbers, not ",
			ww_TypeName(args[1].type != WW_VALUE_NUMBER ? args[1].type : args[2].type));
	wwWorldId id = ww_IdOfWorld(w);
	uint32_t moved = 0;
	if (args[0].type == WW_VALUE_SECTOR)
		moved +=
			wwWorld_MoveSurface(vm->context, id, args[0].ref, surface, args[1].number, args[2].number, WW_MOVER_REVERSE) ? 1 : 0;
	else if (args[0].type == WW_VALUE_LIST)
	{
		const wwScriptObject* o = ww_Object(vm, args[0].ref);
		for (uint32_t i = 0; i < o->length; ++i)
			if (o->items[i].type == WW_VALUE_SECTOR)
				moved += wwWorld_MoveSurface(
							 vm->context, id, o->items[i].ref, surface, args[1].number, args[2].number, WW_MOVER_REVERSE)
					? 1
					: 0;
	}
	else if (args[0].type != WW_VALUE_NONE)
		return ww_Fail1(e, "movers need a sector or a list of sectors, not ", ww_TypeName(args[0].type));
	*result = (wwValue){ WW_VALUE_NUMBER, 0, (double)moved };
	return WW_CALL_OK;
}

// patrol(unit, points, mode): points a list of [x, y] lists.
static wwCallResult ww_PatrolUnit(wwScriptVM* vm, wwWorld* w, wwValue* args, uint32_t argc, wwValue* result, wwCallError* e)
{
	if (args[0].type != WW_VALUE_UNIT && args[0].type != WW_VALUE_NONE)
		return ww_Fail1(e, "patrol needs a unit, not ", ww_TypeName(args[0].type));
	if (args[1].type != WW_VALUE_LIST)
		return ww_Fail1(e, "patrol's points must be a list of [x, y] points, not ", ww_TypeName(args[1].type));
	wwPatrolMode mode = WW_PATROL_LOOP;
	if (argc > 2)
	{
		uint32_t n = 0;
		const char* text = args[2].type == WW_VALUE_STRING ? ww_StringChars(vm, args[2], &n) : NULL;
		if (text != NULL && n == 4 && memcmp(text, "back", 4) == 0)
			mode = WW_PATROL_PING_PONG;
		else if (text == NULL || n != 4 || memcmp(text, "loop", 4) != 0)
			return ww_Fail1(e, "patrol's mode is \"loop\" or \"back\"", NULL);
	}
	const wwScriptObject* o = ww_Object(vm, args[1].ref);
	if (o->length == 0 || o->length > WW_MAX_ORDER_POINTS)
		return ww_Fail1(e, "a patrol has from 1 to 16 points", NULL);
	wwVec2 points[WW_MAX_ORDER_POINTS];
	for (uint32_t i = 0; i < o->length; ++i)
	{
		const wwValue* p = o->items + i;
		const wwScriptObject* xy = p->type == WW_VALUE_LIST ? ww_Object(vm, p->ref) : NULL;
		if (xy == NULL || xy->length != 2 || xy->items[0].type != WW_VALUE_NUMBER || xy->items[1].type != WW_VALUE_NUMBER)
			return ww_Fail1(e, "each patrol point is a list of two numbers, [x, y]", NULL);
		points[i] = (wwVec2){ xy->items[0].number, xy->items[1].number };
	}
	uint32_t slot;
	if (ww_UnitOf(w, args[0], &slot) == NULL)
		return WW_CALL_OK; // the unit is gone: nothing to order
	bool ok = wwUnit_Patrol(vm->context, ww_MakeUnitId(w, slot), points, o->length, mode);
	*result = (wwValue){ WW_VALUE_BOOL, 0, ok ? 1.0 : 0.0 };
	return WW_CALL_OK;
}

// spawn_unit(x, y, like): none when the spot is outside the level or a body is in the way
// there, or the scripts already have WW_SCRIPT_MAX_SPAWNED units alive.
static wwCallResult ww_SpawnUnit(wwScriptVM* vm, wwWorld* w, wwValue* args, uint32_t argc, wwValue* result, wwCallError* e)
{
	if (args[0].type != WW_VALUE_NUMBER || args[1].type != WW_VALUE_NUMBER)
		return ww_Fail1(e, "spawn_unit(x, y) needs numbers for x and y", NULL);
	wwUnitDef def = wwDefaultUnitDef();
	if (argc > 2 && args[2].type != WW_VALUE_NONE)
	{
		uint32_t likeSlot;
		const wwUnit* like = ww_UnitOf(w, args[2], &likeSlot);
		if (args[2].type != WW_VALUE_UNIT)
			return ww_Fail1(e, "spawn_unit's third argument is a unit to copy, not ", ww_TypeName(args[2].type));
		if (like != NULL)
			def = ww_UnitDefOf(like);
	}
	def.position = (wwVec2){ args[0].number, args[1].number };
	def.userTag = WW_SCRIPT_SPAWNED_TAG;
	const wwLevel* level = ww_GetLevel(w->context, w->level);
	if (level == NULL || !isfinite(def.position.x) || !isfinite(def.position.y) || fabs(def.position.x) > 1e7 ||
		fabs(def.position.y) > 1e7 || ww_LocateIndexed(level, def.position.x, def.position.y) < 0)
		return WW_CALL_OK;
	uint32_t spawned = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		double dx = u->x - def.position.x, dy = u->y - def.position.y, r = u->hard + def.hardRadius;
		if (dx * dx + dy * dy < r * r)
			return WW_CALL_OK; // a unit or the player stands there
		spawned += u->userTag == WW_SCRIPT_SPAWNED_TAG && !u->player;
	}
	vm->work += w->s.unitCount / 16u; // the scan above
	if (spawned >= WW_SCRIPT_MAX_SPAWNED)
		return WW_CALL_OK;
	wwUnitId id = wwWorld_CreateUnit(vm->context, ww_IdOfWorld(w), &def);
	if (id.index1 != 0)
		*result = ww_UnitValue(w, id.index1 - 1u);
	return WW_CALL_OK;
}

// set_light(place, level, seconds): returns how many sectors it set.
static wwCallResult ww_SetLights(wwScriptVM* vm, wwWorld* w, wwValue* args, uint32_t argc, wwValue* result, wwCallError* e)
{
	if (args[1].type != WW_VALUE_NUMBER || !(args[1].number >= 0.0 && args[1].number <= WW_MAX_LIGHT))
		return ww_Fail1(e, "a light level is a number from 0 to 255", NULL);
	double seconds = 0.0;
	if (argc > 2)
	{
		if (args[2].type != WW_VALUE_NUMBER || !(args[2].number >= 0.0 && args[2].number <= 3600.0))
			return ww_Fail1(e, "a fade lasts from 0 to 3600 seconds", NULL);
		seconds = args[2].number;
	}
	// Rounded up to whole ticks, as waits are.
	uint32_t ticks = (uint32_t)ceil(seconds / w->dt - 1e-9);
	ticks = ticks > WW_MAX_LIGHT_FADE_TICKS ? WW_MAX_LIGHT_FADE_TICKS : ticks;
	wwWorldId id = ww_IdOfWorld(w);
	uint32_t lit = 0;
	if (args[0].type == WW_VALUE_SECTOR)
		lit += wwWorld_SetSectorLight(vm->context, id, args[0].ref, args[1].number, ticks) ? 1 : 0;
	else if (args[0].type == WW_VALUE_LIST)
	{
		const wwScriptObject* o = ww_Object(vm, args[0].ref);
		for (uint32_t i = 0; i < o->length; ++i)
			if (o->items[i].type == WW_VALUE_SECTOR)
				lit += wwWorld_SetSectorLight(vm->context, id, o->items[i].ref, args[1].number, ticks) ? 1 : 0;
		vm->work += o->length / 4u;
	}
	else if (args[0].type != WW_VALUE_NONE)
		return ww_Fail1(e, "set_light needs a sector or a list of sectors, not ", ww_TypeName(args[0].type));
	*result = (wwValue){ WW_VALUE_NUMBER, 0, (double)lit };
	return WW_CALL_OK;
}

static wwCallResult ww_Builtin(
	wwScriptVM* vm, wwWorld* w, uint32_t id, wwValue* args, uint32_t argc, wwValue* result, wwCallError* e)
{
	*result = WW_NONE_VALUE;
	switch (id)
	{
		case WW_BUILTIN_print:
		case WW_BUILTIN_join:
		case WW_BUILTIN_str:
		{
			wwText text = { 0 };
			if (id == WW_BUILTIN_print)
			{
				for (uint32_t i = 0; i < argc; ++i)
				{
					if (i > 0)
						ww_TextPut(vm, &text, " ", 1);
					ww_TextValue(vm, &text, args[i], 0);
				}
			}
			else if (id == WW_BUILTIN_str)
				ww_TextValue(vm, &text, args[0], 0);
			else
			{
				if (args[0].type != WW_VALUE_LIST)
					return ww_Fail1(e, "join expects a list, not ", ww_TypeName(args[0].type));
				if (argc > 1 && args[1].type != WW_VALUE_STRING)
					return ww_Fail1(e, "join's separator must be a string, not ", ww_TypeName(args[1].type));
				const wwScriptObject* o = ww_Object(vm, args[0].ref);
				for (uint32_t i = 0; i < o->length; ++i)
				{
					if (i > 0 && argc > 1)
					{
						uint32_t n;
						const char* s = ww_StringChars(vm, args[1], &n);
						ww_TextPut(vm, &text, s, n);
					}
					ww_TextValue(vm, &text, ww_Object(vm, args[0].ref)->items[i], 0);
				}
			}
			bool ok = !text.failed;
			if (ok && id == WW_BUILTIN_print)
				ww_LogRecord(vm, 0, 0, text.chars ? text.chars : "", text.length);
			else if (ok)
				ok = ww_NewString(vm, text.chars ? text.chars : "", text.length, result);
			ww_Free(vm->context, text.chars);
			return ok ? WW_CALL_OK : ww_Fail1(e, "out of script memory", NULL);
		}
		case WW_BUILTIN_random:
		{
			double u = ww_RandomUnit(w);
			if (argc == 0)
				*result = (wwValue){ WW_VALUE_NUMBER, 0, u };
			else
			{
				for (uint32_t i = 0; i < argc; ++i)
					if (args[i].type != WW_VALUE_NUMBER)
						return ww_Fail1(e, "random expects numbers, not ", ww_TypeName(args[i].type));
				double lo = argc == 2 ? args[0].number : 0.0;
				double span = argc == 2 ? args[1].number - args[0].number + 1.0 : args[0].number;
				if (!(span >= 1.0) || span > 4294967296.0)
					return ww_Fail1(e, "random's range is empty or too large", NULL);
				*result = (wwValue){ WW_VALUE_NUMBER, 0, lo + (double)(uint64_t)(u * (double)(uint64_t)span) };
			}
			return WW_CALL_OK;
		}
		case WW_BUILTIN_move:
		case WW_BUILTIN_stop:
		case WW_BUILTIN_hold:
		{
			uint32_t slot;
			wwUnit* u = ww_UnitOf(w, args[0], &slot);
			if (args[0].type != WW_VALUE_UNIT)
				return ww_Fail1(e, "unit orders need a unit, not ", ww_TypeName(args[0].type));
			if (u == NULL)
				return WW_CALL_OK; // the unit is gone: nothing to order
			wwUnitId id2 = ww_MakeUnitId(w, slot);
			if (id == WW_BUILTIN_move)
			{
				if (args[1].type != WW_VALUE_NUMBER || args[2].type != WW_VALUE_NUMBER)
					return ww_Fail1(e, "move(unit, x, y) needs numbers for x and y", NULL);
				wwVec2 goal = { args[1].number, args[2].number };
				*result = (wwValue){ WW_VALUE_BOOL, 0, wwUnit_MoveTo(vm->context, id2, goal) ? 1.0 : 0.0 };
			}
			else if (id == WW_BUILTIN_stop)
				*result = (wwValue){ WW_VALUE_BOOL, 0, wwUnit_Stop(vm->context, id2) ? 1.0 : 0.0 };
			else
				*result = (wwValue){ WW_VALUE_BOOL, 0, wwUnit_Hold(vm->context, id2) ? 1.0 : 0.0 };
			return WW_CALL_OK;
		}
		case WW_BUILTIN_move_floor:
		case WW_BUILTIN_move_ceiling:
			return ww_MoveSurfaces(vm, w, id == WW_BUILTIN_move_floor ? 0 : 1, args, result, e);
		case WW_BUILTIN_len:
			if (args[0].type == WW_VALUE_LIST)
				*result = (wwValue){ WW_VALUE_NUMBER, 0, (double)ww_Object(vm, args[0].ref)->length };
			else if (args[0].type == WW_VALUE_STRING)
			{
				uint32_t n;
				ww_StringChars(vm, args[0], &n);
				*result = (wwValue){ WW_VALUE_NUMBER, 0, (double)n };
			}
			else
				return ww_Fail1(e, "len expects a list or a string, not ", ww_TypeName(args[0].type));
			return WW_CALL_OK;
		case WW_BUILTIN_push:
		{
			if (args[0].type != WW_VALUE_LIST)
				return ww_Fail1(e, "push expects a list, not ", ww_TypeName(args[0].type));
			wwScriptObject* o = vm->objects + (args[0].ref - 1);
			if (o->length == o->capacity)
			{
				uint32_t cap = o->capacity;
				void* items = o->items;
				if (!ww_ScriptGrow(vm, &items, &cap, o->length + 1, sizeof(wwValue)))
					return ww_Fail1(e, "out of script memory", NULL);
				o = vm->objects + (args[0].ref - 1);
				o->items = items;
				o->capacity = cap;
			}
			o->items[o->length++] = args[1];
			return WW_CALL_OK;
		}
		case WW_BUILTIN_floor:
		case WW_BUILTIN_abs:
		{
			if (args[0].type != WW_VALUE_NUMBER)
				return ww_Fail1(e, id == WW_BUILTIN_floor ? "floor expects a number, not " : "abs expects a number, not ",
					ww_TypeName(args[0].type));
			double x = args[0].number;
			double r = x;
			if (id == WW_BUILTIN_abs)
				r = x < 0 ? -x : x;
			else if (x > -4503599627370496.0 && x < 4503599627370496.0)
			{
				r = (double)(int64_t)x;
				if (r > x)
					r -= 1.0;
			}
			*result = (wwValue){ WW_VALUE_NUMBER, 0, r };
			return WW_CALL_OK;
		}
		case WW_BUILTIN_is_player:
			*result = (wwValue){ WW_VALUE_BOOL, 0, args[0].type == WW_VALUE_PLAYER ? 1.0 : 0.0 };
			return WW_CALL_OK;
		case WW_BUILTIN_tick:
			*result = (wwValue){ WW_VALUE_NUMBER, 0, (double)vm->tick };
			return WW_CALL_OK;
		case WW_BUILTIN_patrol:
			return ww_PatrolUnit(vm, w, args, argc, result, e);
		case WW_BUILTIN_spawn_unit:
			return ww_SpawnUnit(vm, w, args, argc, result, e);
		case WW_BUILTIN_remove_unit:
		{
			uint32_t slot;
			if (args[0].type != WW_VALUE_UNIT && args[0].type != WW_VALUE_NONE)
				return ww_Fail1(e, "remove_unit needs a unit, not ", ww_TypeName(args[0].type));
			bool there = ww_UnitOf(w, args[0], &slot) != NULL;
			if (there)
				wwWorld_DestroyUnit(vm->context, ww_MakeUnitId(w, slot));
			*result = (wwValue){ WW_VALUE_BOOL, 0, there ? 1.0 : 0.0 };
			return WW_CALL_OK;
		}
		case WW_BUILTIN_play:
		{
			uint32_t slot, n = 0;
			if (args[0].type != WW_VALUE_UNIT && args[0].type != WW_VALUE_NONE)
				return ww_Fail1(e, "play needs a unit, not ", ww_TypeName(args[0].type));
			if (args[1].type != WW_VALUE_STRING)
				return ww_Fail1(e, "play needs the move's name, not ", ww_TypeName(args[1].type));
			const char* name = ww_StringChars(vm, args[1], &n);
			int32_t move = ww_FindMove(w, name, n);
			if (move < 0)
				return ww_Fail1(e, "the level's move library has no move of that name", NULL);
			if (ww_UnitOf(w, args[0], &slot) != NULL)
				*result = (wwValue){ WW_VALUE_BOOL, 0, wwUnit_PlayMove(vm->context, ww_MakeUnitId(w, slot), move) ? 1.0 : 0.0 };
			return WW_CALL_OK;
		}
		case WW_BUILTIN_distance:
		{
			double at[2][2];
			for (uint32_t k = 0; k < 2; ++k)
			{
				uint32_t slot;
				const wwUnit* u = ww_UnitOf(w, args[k], &slot);
				if (args[k].type == WW_VALUE_PLAYER && w->player.alive)
				{
					at[k][0] = w->player.x;
					at[k][1] = w->player.y;
				}
				else if (u != NULL)
				{
					at[k][0] = u->x;
					at[k][1] = u->y;
				}
				else if (args[k].type == WW_VALUE_UNIT || args[k].type == WW_VALUE_PLAYER || args[k].type == WW_VALUE_NONE)
					return WW_CALL_OK; // gone (or no player now): none
				else
					return ww_Fail1(e, "distance needs units or the player, not ", ww_TypeName(args[k].type));
			}
			double dx = at[0][0] - at[1][0], dy = at[0][1] - at[1][1];
			*result = (wwValue){ WW_VALUE_NUMBER, 0, sqrt(dx * dx + dy * dy) };
			return WW_CALL_OK;
		}
		case WW_BUILTIN_set_light:
			return ww_SetLights(vm, w, args, argc, result, e);
		case WW_BUILTIN_light:
			if (args[0].type != WW_VALUE_SECTOR)
				return ww_Fail1(e, "light needs a sector, not ", ww_TypeName(args[0].type));
			*result = (wwValue){ WW_VALUE_NUMBER, 0, wwWorld_SectorLight(vm->context, ww_IdOfWorld(w), args[0].ref) };
			return WW_CALL_OK;
		case WW_BUILTIN_floor_height:
		case WW_BUILTIN_ceiling_height:
			if (args[0].type != WW_VALUE_SECTOR)
				return ww_Fail1(e, "floor_height and ceiling_height need a sector, not ", ww_TypeName(args[0].type));
			*result = (wwValue){ WW_VALUE_NUMBER, 0,
				wwWorld_SurfaceHeight(vm->context, ww_IdOfWorld(w), args[0].ref, id == WW_BUILTIN_floor_height ? 0 : 1) };
			return WW_CALL_OK;
	}
	return ww_Fail1(e, "unknown built-in", NULL);
}

// ---- the interpreter ----

// Copies a value as its two 8-byte halves. A whole-struct copy becomes one 16-byte move,
// which the CPU cannot forward from the 8-byte store of a number the instruction before
// made (x86 stalls ~12 cycles on each): the interpreter copies values this way only.
static inline void ww_Copy(wwValue* to, const wwValue* from)
{
	uint64_t head;
	memcpy(&head, from, sizeof head);
	memcpy(to, &head, sizeof head);
	to->number = from->number;
}

static bool ww_Equal(const wwScriptVM* vm, wwValue a, wwValue b)
{
	if (a.type != b.type)
		return false;
	switch (a.type)
	{
		case WW_VALUE_NONE:
		case WW_VALUE_PLAYER:
			return true;
		case WW_VALUE_BOOL:
		case WW_VALUE_NUMBER:
			return a.number == b.number;
		case WW_VALUE_STRING:
		{
			uint32_t na, nb;
			const char* sa = ww_StringChars(vm, a, &na);
			const char* sb = ww_StringChars(vm, b, &nb);
			return na == nb && memcmp(sa, sb, na) == 0;
		}
		default:
			return a.ref == b.ref;
	}
}

// -1, 0, 1; *ok false when the two cannot be ordered.
static int ww_Compare(const wwScriptVM* vm, wwValue a, wwValue b, bool* ok)
{
	*ok = true;
	if (a.type == WW_VALUE_NUMBER && b.type == WW_VALUE_NUMBER)
		return a.number < b.number ? -1 : a.number > b.number ? 1 : 0;
	if (a.type == WW_VALUE_STRING && b.type == WW_VALUE_STRING)
	{
		uint32_t na, nb;
		const char* sa = ww_StringChars(vm, a, &na);
		const char* sb = ww_StringChars(vm, b, &nb);
		int c = memcmp(sa, sb, na < nb ? na : nb);
		return c != 0 ? (c < 0 ? -1 : 1) : na < nb ? -1 : na > nb ? 1 : 0;
	}
	*ok = false;
	return 0;
}

// The signed 24-bit operand A of an instruction word, as a number.
static inline double ww_Int24(uint32_t word)
{
	return (double)((int32_t)(word & 0xffffff00u) >> 8);
}

static double ww_FlooredMod(double a, double b)
{
	if (b == 0.0)
		return a - a; // NaN for finite a (0/0), as Lua's float modulo
	double q = a / b;
	double f = q;
	if (q > -4503599627370496.0 && q < 4503599627370496.0)
	{
		f = (double)(int64_t)q;
		if (f > q)
			f -= 1.0;
	}
	return a - f * b;
}

// x % k for MOD_INT's number literal k: by a power of two, a whole x in int32's range
// (but 0, whose sign ww_FlooredMod keeps) is its low bits, what ww_FlooredMod gives
// there (its division is exact), without a division on the way to what uses it
// (`list[i % 4]`, `tick() % 2`).
static inline double ww_ModInt(double x, double k)
{
	int32_t bits = (int32_t)k; // k is a 24-bit integer
	if (bits > 0 && (bits & (bits - 1)) == 0 && x > -2147483648.0 && x < 2147483648.0 && x != 0.0)
	{
		int32_t whole = (int32_t)x;
		if ((double)whole == x)
			return (double)(whole & (bits - 1));
	}
	return ww_FlooredMod(x, k);
}

typedef enum wwRunResult
{
	WW_RUN_WAITING,
	WW_RUN_DONE,
	WW_RUN_ERROR,
	WW_RUN_BUDGET,
	WW_RUN_PAUSED, // the debugger stopped it before an instruction (script_debug.c)
} wwRunResult;

// The running frame as the interpreter holds it: its code (the program's `fast`), the
// next instruction, its locals and the operand stack's top, and the instructions the
// budget still allows.
typedef struct wwRegs
{
	wwScriptFrame* frame;
	const uint32_t* code;
	const uint32_t* ip;
	wwValue* locals;
	wwValue* sp;
	uint32_t left;
} wwRegs;

// ww_RunFast's answer when the budget it was given is spent (no instruction word is).
#define WW_FAST_SPENT 0xffffffffu

// ww_Equal without a call: false when both are strings (their bytes are compared there).
static inline bool ww_EqualFast(const wwValue* ab, bool* same)
{
	if (ab[0].type != ab[1].type)
		*same = false;
	else if (ab[0].type == WW_VALUE_STRING)
		return false;
	else if (ab[0].type == WW_VALUE_NONE || ab[0].type == WW_VALUE_PLAYER)
		*same = true;
	else if (ab[0].type == WW_VALUE_BOOL || ab[0].type == WW_VALUE_NUMBER)
		*same = ab[0].number == ab[1].number;
	else
		*same = ab[0].ref == ab[1].ref;
	return true;
}

// Whether index is a number naming an item of the list.
static inline bool ww_InRange(const wwScriptVM* vm, const wwValue* list, const wwValue* index)
{
	double i = index->number;
	return index->type == WW_VALUE_NUMBER && i >= 0.0 && i < (double)ww_Object(vm, list->ref)->length && i == (double)(uint32_t)i;
}

// The function a CALL or CALL_VALUE word calls and its argument count. For CALL_VALUE,
// returns the value under the arguments (its `ref` is the function when it is one).
static inline const wwValue* ww_CallOperands(
	const wwScriptProgram* prog, uint32_t word, const wwValue* sp, uint32_t* function, uint32_t* argc)
{
	if (WW_OP(word) == WW_OP_CALL)
	{
		*function = WW_OP_A(word);
		*argc = prog->functions[*function].paramCount;
		return NULL;
	}
	*argc = WW_OP_A(word);
	const wwValue* callee = sp - *argc - 1;
	*function = callee->ref;
	return callee;
}

// The interpreter's fast half: runs instructions while they need no call (numbers,
// locals, globals, jumps, loops, list reads, calls with room, returns, superinstructions)
// and stops at the first that does, or at a value of a type its fast path does not take,
// without changing anything for it: it returns that word (counted against the budget, ip
// past it) and ww_RunThread runs it. Having no calls in it leaves the registers to ip,
// sp, locals and the budget (so it stays out of ww_RunThread). Returns WW_FAST_SPENT
// when r->left reaches 0.
__attribute__((noinline)) static uint32_t ww_RunFast(wwScriptVM* vm, wwScriptThread* t, wwRegs* r)
{
	const wwScriptProgram* prog = vm->program;
	wwScriptFrame* frame = r->frame;
	const uint32_t* code = r->code;
	const uint32_t* ip = r->ip;
	wwValue* locals = r->locals;
	wwValue* sp = r->sp;
	uint32_t left = r->left;
	uint32_t word;
	wwValue result; // RETURN's, and LOCAL_RETURN's

// A superinstruction whose fast path does not apply runs its first instruction (a jump
// into that instruction's case: back to the switch would make a second loop in wasm).
#define WW_PLAIN(first)                                                                                                          \
	do                                                                                                                           \
	{                                                                                                                            \
		word = (word & 0xffffff00u) | WW_OP_##first;                                                                             \
		goto plain_##first;                                                                                                      \
	} while (0)
// Numbers in, a number out; else to ww_RunThread.
#define WW_ARITH(expr)                                                                                                           \
	do                                                                                                                           \
	{                                                                                                                            \
		wwValue* a = sp - 2;                                                                                                     \
		if (a[0].type != WW_VALUE_NUMBER || a[1].type != WW_VALUE_NUMBER)                                                        \
			goto slow;                                                                                                           \
		double x = a[0].number, y = a[1].number;                                                                                 \
		a->number = (expr);                                                                                                      \
		sp--;                                                                                                                    \
		goto next;                                                                                                               \
	} while (0)
#define WW_COMPARE(first, cmp)                                                                                                   \
	do                                                                                                                           \
	{                                                                                                                            \
		plain_##first :;                                                                                                         \
		wwValue* a = sp - 2;                                                                                                     \
		if (a[0].type != WW_VALUE_NUMBER || a[1].type != WW_VALUE_NUMBER)                                                        \
			goto slow;                                                                                                           \
		bool yes = a[0].number cmp a[1].number;                                                                                  \
		*a = (wwValue){ WW_VALUE_BOOL, 0, yes ? 1.0 : 0.0 };                                                                     \
		sp--;                                                                                                                    \
		goto next;                                                                                                               \
	} while (0)
// An instruction with a number in A (ADD_INT and the like) on the top value.
#define WW_ARITH_INT(expr)                                                                                                       \
	do                                                                                                                           \
	{                                                                                                                            \
		wwValue* a = sp - 1;                                                                                                     \
		if (a->type != WW_VALUE_NUMBER)                                                                                          \
			goto slow;                                                                                                           \
		double x = a->number, k = ww_Int24(word);                                                                                \
		a->number = (expr);                                                                                                      \
		goto next;                                                                                                               \
	} while (0)
#define WW_COMPARE_INT(first, cmp)                                                                                               \
	do                                                                                                                           \
	{                                                                                                                            \
		plain_##first :;                                                                                                         \
		wwValue* a = sp - 1;                                                                                                     \
		if (a->type != WW_VALUE_NUMBER)                                                                                          \
			goto slow;                                                                                                           \
		bool yes = a->number cmp ww_Int24(word);                                                                                 \
		*a = (wwValue){ WW_VALUE_BOOL, 0, yes ? 1.0 : 0.0 };                                                                     \
		goto next;                                                                                                               \
	} while (0)
// LOAD_LOCAL a; LT_INT k; JUMP_IF_FALSE t (and the other orders).
#define WW_LOCAL_COMPARE_INT_JUMP(cmp)                                                                                           \
	do                                                                                                                           \
	{                                                                                                                            \
		const wwValue* v = locals + WW_OP_A(word);                                                                               \
		if (left < 2 || v->type != WW_VALUE_NUMBER)                                                                              \
			WW_PLAIN(LOAD_LOCAL);                                                                                                \
		left -= 2;                                                                                                               \
		ip = v->number cmp ww_Int24(ip[0]) ? ip + 2 : code + WW_OP_A(ip[1]);                                                     \
		goto next;                                                                                                               \
	} while (0)
// LOAD_LOCAL a; LOAD_LOCAL b; ADD (SUB, MUL, DIV).
#define WW_LOCAL2_ARITH(expr)                                                                                                    \
	do                                                                                                                           \
	{                                                                                                                            \
		const wwValue* a = locals + WW_OP_A(word);                                                                               \
		const wwValue* b = locals + WW_OP_A(ip[0]);                                                                              \
		if (left < 2 || a->type != WW_VALUE_NUMBER || b->type != WW_VALUE_NUMBER)                                                \
			WW_PLAIN(LOAD_LOCAL);                                                                                                \
		left -= 2;                                                                                                               \
		ip += 2;                                                                                                                 \
		double x = a->number, y = b->number;                                                                                     \
		*sp++ = (wwValue){ WW_VALUE_NUMBER, 0, (expr) };                                                                         \
		goto next;                                                                                                               \
	} while (0)
// LOAD_LOCAL a; ADD_INT k (SUB, MUL, MOD).
#define WW_LOCAL_ARITH_INT(expr)                                                                                                 \
	do                                                                                                                           \
	{                                                                                                                            \
		const wwValue* a = locals + WW_OP_A(word);                                                                               \
		if (left < 1 || a->type != WW_VALUE_NUMBER)                                                                              \
			WW_PLAIN(LOAD_LOCAL);                                                                                                \
		left--;                                                                                                                  \
		double x = a->number, k = ww_Int24(*ip++);                                                                               \
		*sp++ = (wwValue){ WW_VALUE_NUMBER, 0, (expr) };                                                                         \
		goto next;                                                                                                               \
	} while (0)
// LT_INT k; JUMP_IF_FALSE t (and the other orders).
#define WW_COMPARE_INT_JUMP(first, cmp)                                                                                          \
	do                                                                                                                           \
	{                                                                                                                            \
		const wwValue* a = sp - 1;                                                                                               \
		if (left < 1 || a->type != WW_VALUE_NUMBER)                                                                              \
			WW_PLAIN(first);                                                                                                     \
		left--;                                                                                                                  \
		sp--;                                                                                                                    \
		ip = a->number cmp ww_Int24(word) ? ip + 1 : code + WW_OP_A(*ip);                                                        \
		goto next;                                                                                                               \
	} while (0)
// LT; JUMP_IF_FALSE t (and the other orders).
#define WW_COMPARE_JUMP(first, cmp)                                                                                              \
	do                                                                                                                           \
	{                                                                                                                            \
		const wwValue* a = sp - 2;                                                                                               \
		if (left < 1 || a[0].type != WW_VALUE_NUMBER || a[1].type != WW_VALUE_NUMBER)                                            \
			WW_PLAIN(first);                                                                                                     \
		left--;                                                                                                                  \
		sp -= 2;                                                                                                                 \
		ip = a[0].number cmp a[1].number ? ip + 1 : code + WW_OP_A(*ip);                                                         \
		goto next;                                                                                                               \
	} while (0)
// The FOR_LOOP after a store into a local (STORE_LOOP, ADD_LOCAL_LOOP), the store done: a
// loop variable the store made something else than a number leaves it to run plainly.
#define WW_THEN_FOR_LOOP()                                                                                                       \
	do                                                                                                                           \
	{                                                                                                                            \
		wwValue* i = locals + WW_OP_A8(*ip);                                                                                     \
		if (i->type != WW_VALUE_NUMBER)                                                                                          \
			goto next;                                                                                                           \
		left--;                                                                                                                  \
		i->number += 1.0;                                                                                                        \
		ip = i->number < i[1].number ? code + WW_OP_B16(*ip) : ip + 1;                                                           \
		goto next;                                                                                                               \
	} while (0)
// EQ; JUMP_IF_FALSE t (NE): any values but two strings.
#define WW_EQUAL_JUMP(first, equal)                                                                                              \
	do                                                                                                                           \
	{                                                                                                                            \
		bool same;                                                                                                               \
		if (left < 1 || !ww_EqualFast(sp - 2, &same))                                                                            \
			WW_PLAIN(first);                                                                                                     \
		left--;                                                                                                                  \
		sp -= 2;                                                                                                                 \
		ip = same == (equal) ? ip + 1 : code + WW_OP_A(*ip);                                                                     \
		goto next;                                                                                                               \
	} while (0)

	for (;;)
	{
		if (left == 0)
		{
			word = WW_FAST_SPENT;
			goto slow;
		}
		left--;
		word = *ip++;
		switch (WW_OP(word))
		{
			case WW_OP_NOP:
				break;
			case WW_OP_PUSH_NONE:
				*sp++ = WW_NONE_VALUE;
				break;
			case WW_OP_PUSH_TRUE:
				*sp++ = (wwValue){ WW_VALUE_BOOL, 0, 1.0 };
				break;
			case WW_OP_PUSH_FALSE:
				*sp++ = (wwValue){ WW_VALUE_BOOL, 0, 0.0 };
				break;
			case WW_OP_PUSH_INT:
			plain_PUSH_INT:
				*sp++ = (wwValue){ WW_VALUE_NUMBER, 0, ww_Int24(word) };
				break;
			case WW_OP_PUSH_CONST:
				*sp++ = (wwValue){ WW_VALUE_NUMBER, 0, prog->constants[WW_OP_A(word)].number };
				break;
			case WW_OP_PUSH_STRING:
				*sp++ = (wwValue){ WW_VALUE_STRING, WW_OP_A(word) | WW_CONST_STRING, 0.0 };
				break;
			case WW_OP_PUSH_SECTOR:
				*sp++ = (wwValue){ WW_VALUE_SECTOR, WW_OP_A(word), 0.0 };
				break;
			case WW_OP_PUSH_PLAYER:
				*sp++ = (wwValue){ WW_VALUE_PLAYER, 0, 0.0 };
				break;
			case WW_OP_PUSH_FUNC:
				*sp++ = (wwValue){ WW_VALUE_FUNCTION, WW_OP_A(word), 0.0 };
				break;
			case WW_OP_POP:
				sp--;
				break;
			case WW_OP_DUP:
				ww_Copy(sp, sp - 1);
				sp++;
				break;
			case WW_OP_LOAD_LOCAL:
			plain_LOAD_LOCAL:
				ww_Copy(sp++, locals + WW_OP_A(word));
				break;
			case WW_OP_STORE_LOCAL:
			plain_STORE_LOCAL:
				ww_Copy(locals + WW_OP_A(word), --sp);
				break;
			case WW_OP_LOAD_GLOBAL:
				ww_Copy(sp++, vm->globals + WW_OP_A(word));
				break;
			case WW_OP_STORE_GLOBAL:
				ww_Copy(vm->globals + WW_OP_A(word), --sp);
				break;
			case WW_OP_ADD:
				WW_ARITH(x + y);
			case WW_OP_SUB:
				WW_ARITH(x - y);
			case WW_OP_MUL:
				WW_ARITH(x * y);
			case WW_OP_DIV:
				WW_ARITH(x / y);
			case WW_OP_MOD:
				WW_ARITH(ww_FlooredMod(x, y));
			case WW_OP_NEG:
				if (sp[-1].type != WW_VALUE_NUMBER)
					goto slow;
				sp[-1].number = -sp[-1].number;
				break;
			case WW_OP_NOT:
				sp[-1] = (wwValue){ WW_VALUE_BOOL, 0, ww_Truthy(sp[-1]) ? 0.0 : 1.0 };
				break;
			case WW_OP_EQ:
			case WW_OP_NE:
			plain_EQ:
			plain_NE:
			{
				bool same;
				if (!ww_EqualFast(sp - 2, &same))
					goto slow;
				sp--;
				sp[-1] = (wwValue){ WW_VALUE_BOOL, 0, same == (WW_OP(word) == WW_OP_EQ) ? 1.0 : 0.0 };
				break;
			}
			case WW_OP_LT:
				WW_COMPARE(LT, <);
			case WW_OP_LE:
				WW_COMPARE(LE, <=);
			case WW_OP_GT:
				WW_COMPARE(GT, >);
			case WW_OP_GE:
				WW_COMPARE(GE, >=);
			case WW_OP_ADD_INT:
				WW_ARITH_INT(x + k);
			case WW_OP_SUB_INT:
				WW_ARITH_INT(x - k);
			case WW_OP_MUL_INT:
				WW_ARITH_INT(x * k);
			case WW_OP_MOD_INT:
				WW_ARITH_INT(ww_ModInt(x, k));
			case WW_OP_LT_INT:
				WW_COMPARE_INT(LT_INT, <);
			case WW_OP_LE_INT:
				WW_COMPARE_INT(LE_INT, <=);
			case WW_OP_GT_INT:
				WW_COMPARE_INT(GT_INT, >);
			case WW_OP_GE_INT:
				WW_COMPARE_INT(GE_INT, >=);
			case WW_OP_ADD_LOCAL:
			case WW_OP_SUB_LOCAL:
			plain_ADD_LOCAL:
			{
				wwValue* target = locals + WW_OP_A(word);
				const wwValue* v = sp - 1;
				if (target->type != WW_VALUE_NUMBER || v->type != WW_VALUE_NUMBER)
					goto slow;
				target->number = WW_OP(word) == WW_OP_ADD_LOCAL ? target->number + v->number : target->number - v->number;
				sp--;
				break;
			}
			case WW_OP_JUMP:
				ip = code + WW_OP_A(word);
				break;
			case WW_OP_JUMP_IF_FALSE:
				if (!ww_Truthy(*--sp))
					ip = code + WW_OP_A(word);
				break;
			case WW_OP_JUMP_IF_TRUE:
				if (ww_Truthy(*--sp))
					ip = code + WW_OP_A(word);
				break;
			case WW_OP_FOR_PREP:
			{
				const wwValue* i = locals + WW_OP_A8(word);
				if (i[0].type != WW_VALUE_NUMBER || i[1].type != WW_VALUE_NUMBER)
					goto slow;
				if (!(i[0].number < i[1].number))
					ip = code + WW_OP_B16(word);
				break;
			}
			case WW_OP_FOR_LOOP:
			{
				wwValue* i = locals + WW_OP_A8(word);
				if (i[0].type != WW_VALUE_NUMBER)
					goto slow;
				i[0].number += 1.0;
				if (i[0].number < i[1].number)
					ip = code + WW_OP_B16(word);
				break;
			}
			case WW_OP_INDEX:
			{
				const wwValue* list = sp - 2;
				if (list->type != WW_VALUE_LIST || !ww_InRange(vm, list, sp - 1))
					goto slow;
				ww_Copy(sp - 2, ww_Object(vm, list->ref)->items + (uint32_t)sp[-1].number);
				sp--;
				break;
			}
			case WW_OP_ITER_LEN:
				if (sp[-1].type != WW_VALUE_LIST)
					goto slow;
				sp[-1] = (wwValue){ WW_VALUE_NUMBER, 0, (double)ww_Object(vm, sp[-1].ref)->length };
				break;
			case WW_OP_STORE_INDEX:
			{
				const wwValue* list = sp - 3;
				if (list->type != WW_VALUE_LIST || !ww_InRange(vm, list, sp - 2))
					goto slow;
				ww_Copy(vm->objects[list->ref - 1].items + (uint32_t)sp[-2].number, sp - 1);
				sp -= 3;
				break;
			}
			case WW_OP_CALL:
			case WW_OP_CALL_VALUE:
			{
				// With room for the frame and its stack; a function value of the right arity.
				uint32_t function, argc;
				const wwValue* callee = ww_CallOperands(prog, word, sp, &function, &argc);
				if (callee && (callee->type != WW_VALUE_FUNCTION || prog->functions[function].paramCount != argc))
					goto slow;
				const wwScriptFunction* fn = prog->functions + function;
				uint32_t base = (uint32_t)(sp - t->stack) - argc - (WW_OP(word) == WW_OP_CALL_VALUE);
				if (t->frameCount >= WW_SCRIPT_MAX_FRAMES || t->frameCount >= t->frameCapacity ||
					base + fn->localCount + fn->maxStack + 1 > t->stackCapacity)
					goto slow;
				if (WW_OP(word) == WW_OP_CALL_VALUE)
				{
					for (wwValue* v = sp - argc; v < sp; ++v)
						ww_Copy(v - 1, v);
					sp--;
				}
				frame->pc = (uint32_t)(ip - code);
				locals = t->stack + base;
				for (uint32_t i = fn->paramCount; i < fn->localCount; ++i)
					locals[i] = WW_NONE_VALUE;
				frame = t->frames + t->frameCount++;
				*frame = (wwScriptFrame){ function, 0, base };
				code = prog->fast + fn->codeStart;
				ip = code;
				sp = locals + fn->localCount;
				break;
			}
			case WW_OP_RETURN:
			{
				if (t->frameCount == 1)
					goto slow; // the thread ends
				ww_Copy(&result, sp - 1);
			give_result:
				t->frameCount--;
				sp = locals;
				frame = t->frames + t->frameCount - 1;
				code = prog->fast + prog->functions[frame->function].codeStart;
				ip = code + frame->pc;
				locals = t->stack + frame->base;
				ww_Copy(sp++, &result);
				break;
			}
			// ---- superinstructions (script_core.h) ----
			case WW_FOP_LOCAL_LT_INT_JUMP:
				WW_LOCAL_COMPARE_INT_JUMP(<);
			case WW_FOP_LOCAL_LE_INT_JUMP:
				WW_LOCAL_COMPARE_INT_JUMP(<=);
			case WW_FOP_LOCAL_GT_INT_JUMP:
				WW_LOCAL_COMPARE_INT_JUMP(>);
			case WW_FOP_LOCAL_GE_INT_JUMP:
				WW_LOCAL_COMPARE_INT_JUMP(>=);
			case WW_FOP_LOCAL2_ADD:
				WW_LOCAL2_ARITH(x + y);
			case WW_FOP_LOCAL2_SUB:
				WW_LOCAL2_ARITH(x - y);
			case WW_FOP_LOCAL2_MUL:
				WW_LOCAL2_ARITH(x * y);
			case WW_FOP_LOCAL2_DIV:
				WW_LOCAL2_ARITH(x / y);
			case WW_FOP_LOCAL2_INDEX:
			{
				const wwValue* list = locals + WW_OP_A(word);
				const wwValue* index = locals + WW_OP_A(ip[0]);
				if (left < 2 || list->type != WW_VALUE_LIST || !ww_InRange(vm, list, index))
					WW_PLAIN(LOAD_LOCAL);
				left -= 2;
				ip += 2;
				ww_Copy(sp++, ww_Object(vm, list->ref)->items + (uint32_t)index->number);
				break;
			}
			case WW_FOP_LOCAL_ADD_INT:
				WW_LOCAL_ARITH_INT(x + k);
			case WW_FOP_LOCAL_SUB_INT:
				WW_LOCAL_ARITH_INT(x - k);
			case WW_FOP_LOCAL_MUL_INT:
				WW_LOCAL_ARITH_INT(x * k);
			case WW_FOP_LOCAL_MOD_INT:
				WW_LOCAL_ARITH_INT(ww_ModInt(x, k));
			case WW_FOP_LOCAL_JUMP:
				if (left < 1)
					WW_PLAIN(LOAD_LOCAL);
				left--;
				ip = ww_Truthy(locals[WW_OP_A(word)]) ? ip + 1 : code + WW_OP_A(*ip);
				break;
			case WW_FOP_LOCAL_RETURN:
			{
				if (left < 1 || t->frameCount == 1)
					WW_PLAIN(LOAD_LOCAL);
				left--;
				ww_Copy(&result, locals + WW_OP_A(word));
				goto give_result;
			}
			case WW_FOP_LOCAL_STORE:
			{
				if (left < 1)
					WW_PLAIN(LOAD_LOCAL);
				left--;
				wwValue v;
				ww_Copy(&v, locals + WW_OP_A(word));
				ww_Copy(locals + WW_OP_A(*ip++), &v);
				break;
			}
			case WW_FOP_LOCAL_ADD_LOCAL:
			{
				const wwValue* v = locals + WW_OP_A(word);
				wwValue* target = locals + WW_OP_A(*ip);
				if (left < 1 || v->type != WW_VALUE_NUMBER || target->type != WW_VALUE_NUMBER)
					WW_PLAIN(LOAD_LOCAL);
				left--;
				ip++;
				target->number += v->number;
				break;
			}
			case WW_FOP_LOCAL2:
				if (left < 1)
					WW_PLAIN(LOAD_LOCAL);
				left--;
				ww_Copy(sp, locals + WW_OP_A(word));
				ww_Copy(sp + 1, locals + WW_OP_A(*ip++));
				sp += 2;
				break;
			case WW_FOP_INT_STORE:
				if (left < 1)
					WW_PLAIN(PUSH_INT);
				left--;
				locals[WW_OP_A(*ip++)] = (wwValue){ WW_VALUE_NUMBER, 0, ww_Int24(word) };
				break;
			case WW_FOP_INT_ADD_LOCAL:
			case WW_FOP_INT_SUB_LOCAL:
			{
				wwValue* target = locals + WW_OP_A(*ip);
				if (left < 1 || target->type != WW_VALUE_NUMBER)
					WW_PLAIN(PUSH_INT);
				left--;
				ip++;
				double k = ww_Int24(word);
				target->number = WW_OP(word) == WW_FOP_INT_ADD_LOCAL ? target->number + k : target->number - k;
				break;
			}
			case WW_FOP_INT_DIV:
			{
				wwValue* a = sp - 1;
				if (left < 1 || a->type != WW_VALUE_NUMBER)
					WW_PLAIN(PUSH_INT);
				left--;
				ip++;
				a->number = a->number / ww_Int24(word);
				break;
			}
			case WW_FOP_LT_INT_JUMP:
				WW_COMPARE_INT_JUMP(LT_INT, <);
			case WW_FOP_LE_INT_JUMP:
				WW_COMPARE_INT_JUMP(LE_INT, <=);
			case WW_FOP_GT_INT_JUMP:
				WW_COMPARE_INT_JUMP(GT_INT, >);
			case WW_FOP_GE_INT_JUMP:
				WW_COMPARE_INT_JUMP(GE_INT, >=);
			case WW_FOP_LT_JUMP:
				WW_COMPARE_JUMP(LT, <);
			case WW_FOP_LE_JUMP:
				WW_COMPARE_JUMP(LE, <=);
			case WW_FOP_GT_JUMP:
				WW_COMPARE_JUMP(GT, >);
			case WW_FOP_GE_JUMP:
				WW_COMPARE_JUMP(GE, >=);
			case WW_FOP_EQ_JUMP:
				WW_EQUAL_JUMP(EQ, true);
			case WW_FOP_NE_JUMP:
				WW_EQUAL_JUMP(NE, false);
			case WW_FOP_STORE_LOOP:
				if (left < 1)
					WW_PLAIN(STORE_LOCAL);
				ww_Copy(locals + WW_OP_A(word), --sp);
				WW_THEN_FOR_LOOP();
			case WW_FOP_ADD_LOCAL_LOOP:
			{
				wwValue* target = locals + WW_OP_A(word);
				if (left < 1 || target->type != WW_VALUE_NUMBER || sp[-1].type != WW_VALUE_NUMBER)
					WW_PLAIN(ADD_LOCAL);
				target->number += (--sp)->number;
				WW_THEN_FOR_LOOP();
			}
			case WW_OP_PUSH_UNIT:
			case WW_OP_MAKE_LIST:
			case WW_OP_CALL_BUILTIN:
			case WW_OP_SPAWN:
			case WW_OP_RAISE:
			case WW_OP_WAIT_TICKS:
			case WW_OP_WAIT_SECONDS:
			case WW_OP_WAIT_EVENT:
			case WW_OP_WAIT_MOVER:
			case WW_OP_WAIT_ARRIVE:
				goto slow;
			default:
				// The code holds the loader's opcodes (validated) and these superinstructions
				// only: no range check before the jump table.
				__builtin_unreachable();
		}
	next:;
	}
slow:
	r->frame = frame;
	r->code = code;
	r->ip = ip;
	r->locals = locals;
	r->sp = sp;
	r->left = left;
	return word;
#undef WW_PLAIN
#undef WW_ARITH
#undef WW_COMPARE
#undef WW_ARITH_INT
#undef WW_COMPARE_INT
#undef WW_LOCAL_COMPARE_INT_JUMP
#undef WW_LOCAL2_ARITH
#undef WW_LOCAL_ARITH_INT
#undef WW_COMPARE_INT_JUMP
#undef WW_COMPARE_JUMP
#undef WW_EQUAL_JUMP
#undef WW_THEN_FOR_LOOP
}

// Runs one thread until it waits, ends, fails or uses up a budget: ww_RunFast runs what
// it can, this the instructions it hands back (built-ins, strings, waits, errors...).
static void ww_RunThread(wwScriptVM* vm, wwWorld* w, uint32_t slot)
{
	const wwScriptProgram* prog = vm->program;
	wwScriptThread* t = vm->threads + slot;
	if (t->budgetTick != vm->tick)
	{
		t->budgetTick = vm->tick;
		t->budgetUsed = 0;
	}
	uint32_t budget = WW_SCRIPT_THREAD_BUDGET - t->budgetUsed;
	bool tickLimited = false;
	if (budget > vm->tickBudgetLeft)
	{
		budget = vm->tickBudgetLeft;
		tickLimited = true;
	}
	const char* errorMessage = NULL;
	const char* errorDetail = NULL;
	const char* errorHelp = NULL;
	wwRunResult outcome = WW_RUN_DONE;
	wwRegs r;
	r.left = budget;

#define WW_SYNC()                                                                                                                \
	do                                                                                                                           \
	{                                                                                                                            \
		r.frame->pc = (uint32_t)(r.ip - r.code);                                                                                 \
		t->stackCount = (uint32_t)(r.sp - t->stack);                                                                             \
	} while (0)
#define WW_RELOAD()                                                                                                              \
	do                                                                                                                           \
	{                                                                                                                            \
		r.frame = t->frames + t->frameCount - 1;                                                                                 \
		r.code = prog->fast + prog->functions[r.frame->function].codeStart;                                                      \
		r.ip = r.code + r.frame->pc;                                                                                             \
		r.locals = t->stack + r.frame->base;                                                                                     \
		r.sp = t->stack + t->stackCount;                                                                                         \
	} while (0)
#define WW_FAIL(message, detail)                                                                                                 \
	do                                                                                                                           \
	{                                                                                                                            \
		errorMessage = (message);                                                                                                \
		errorDetail = (detail);                                                                                                  \
		outcome = WW_RUN_ERROR;                                                                                                  \
		goto stop;                                                                                                               \
	} while (0)
#define WW_GC_POINT()                                                                                                            \
	do                                                                                                                           \
	{                                                                                                                            \
		if (vm->bytes > vm->gcThreshold)                                                                                         \
		{                                                                                                                        \
			WW_SYNC();                                                                                                           \
			ww_Collect(vm);                                                                                                      \
		}                                                                                                                        \
	} while (0)
// Work the last operation did beyond its one instruction (vm->work) comes off the budget.
#define WW_CHARGE()                                                                                                              \
	do                                                                                                                           \
	{                                                                                                                            \
		if (vm->work)                                                                                                            \
		{                                                                                                                        \
			uint64_t owed = vm->work;                                                                                            \
			vm->work = 0;                                                                                                        \
			if (owed > r.left)                                                                                                   \
			{                                                                                                                    \
				owed -= r.left;                                                                                                  \
				r.left = 0;                                                                                                      \
				held = owed >= held ? 0 : held - (uint32_t)owed;                                                                 \
			}                                                                                                                    \
			else                                                                                                                 \
				r.left -= (uint32_t)owed;                                                                                        \
		}                                                                                                                        \
	} while (0)
// Two values joined as text into a new string, which replaces `into` (string + value).
#define WW_JOIN(a, b, into)                                                                                                      \
	do                                                                                                                           \
	{                                                                                                                            \
		WW_GC_POINT();                                                                                                           \
		wwText text = { 0 };                                                                                                     \
		ww_TextValue(vm, &text, (a), 0);                                                                                         \
		ww_TextValue(vm, &text, (b), 0);                                                                                         \
		wwValue joined;                                                                                                          \
		bool ok = !text.failed && ww_NewString(vm, text.chars ? text.chars : "", text.length, &joined);                          \
		ww_Free(vm->context, text.chars);                                                                                        \
		WW_CHARGE();                                                                                                             \
		if (!ok)                                                                                                                 \
			WW_FAIL("out of script memory", NULL);                                                                               \
		*(into) = joined;                                                                                                        \
	} while (0)

	WW_RELOAD();
	// While the debugger has breakpoints or a step, instructions run one at a time: r.left
	// holds at most 1 and `held` the rest of the budget, so the budget check every
	// instruction makes anyway is where the debugger looks (no cost without it). The
	// thread it paused goes on past the instruction it paused at.
	wwScriptDebug* debug = vm->debug;
	uint32_t held = 0;
	bool skipOnce = false;
	if (debug != NULL)
	{
		skipOnce = debug->resumeThread == t->id;
		if (skipOnce)
			debug->resumeThread = 0;
		held = r.left;
		r.left = 0;
	}

	for (;;)
	{
		uint32_t word = ww_RunFast(vm, t, &r);
		if (word == WW_FAST_SPENT)
		{
			if (held == 0)
			{
				outcome = WW_RUN_BUDGET;
				goto stop;
			}
			// Debugging: one more instruction, unless the debugger stops the thread before it.
			held--;
			r.left = 1;
			if (skipOnce)
				skipOnce = false;
			else
			{
				WW_SYNC();
				if (ww_ScriptDebugStop(vm, t, r.frame->pc))
				{
					r.left = 0;
					held++;
					// Work still owed goes to this thread, as the next instruction would charge it.
					WW_CHARGE();
					outcome = WW_RUN_PAUSED;
					goto stop;
				}
			}
			continue;
		}
		// An instruction ww_RunFast left: one that calls out, or a value its fast path does
		// not take (strings, errors).
		wwValue* sp = r.sp;
		switch (WW_OP(word))
		{
			case WW_OP_PUSH_UNIT:
			{
				uint32_t s = WW_OP_A(word);
				bool live = s < w->s.unitCount && w->units[s].alive && !w->units[s].player;
				*r.sp++ = live ? ww_UnitValue(w, s) : WW_NONE_VALUE;
				break;
			}
			case WW_OP_ADD:
				if (sp[-2].type != WW_VALUE_STRING && sp[-1].type != WW_VALUE_STRING)
					WW_FAIL("cannot add these values: ", ww_TypeName(sp[-2].type == WW_VALUE_NUMBER ? sp[-1].type : sp[-2].type));
				WW_JOIN(sp[-2], sp[-1], sp - 2);
				r.sp--;
				break;
			case WW_OP_ADD_INT:
			{
				if (sp[-1].type != WW_VALUE_STRING)
					WW_FAIL("arithmetic needs numbers, not ", ww_TypeName(sp[-1].type));
				// A string + a number literal joins them as text.
				*r.sp++ = (wwValue){ WW_VALUE_NUMBER, 0, ww_Int24(word) };
				WW_JOIN(sp[-1], sp[0], sp - 1);
				r.sp--;
				break;
			}
			case WW_OP_ADD_LOCAL:
			{
				wwValue* target = r.locals + WW_OP_A(word);
				if (target->type != WW_VALUE_STRING && sp[-1].type != WW_VALUE_STRING)
					WW_FAIL("arithmetic needs numbers, not ",
						ww_TypeName(target->type != WW_VALUE_NUMBER ? target->type : sp[-1].type));
				WW_JOIN(*target, sp[-1], target);
				r.sp--;
				break;
			}
			case WW_OP_SUB_LOCAL:
			{
				const wwValue* target = r.locals + WW_OP_A(word);
				WW_FAIL(
					"arithmetic needs numbers, not ", ww_TypeName(target->type != WW_VALUE_NUMBER ? target->type : sp[-1].type));
			}
			case WW_OP_SUB:
			case WW_OP_MUL:
			case WW_OP_DIV:
			case WW_OP_MOD:
				WW_FAIL(
					"arithmetic needs numbers, not ", ww_TypeName(sp[-2].type != WW_VALUE_NUMBER ? sp[-2].type : sp[-1].type));
			case WW_OP_SUB_INT:
			case WW_OP_MUL_INT:
			case WW_OP_MOD_INT:
				WW_FAIL("arithmetic needs numbers, not ", ww_TypeName(sp[-1].type));
			case WW_OP_LT_INT:
			case WW_OP_LE_INT:
			case WW_OP_GT_INT:
			case WW_OP_GE_INT:
				WW_FAIL("cannot compare ", ww_TypeName(sp[-1].type));
			case WW_OP_NEG:
				WW_FAIL("cannot negate ", ww_TypeName(sp[-1].type));
			case WW_OP_EQ:
			case WW_OP_NE:
			{
				bool eq = ww_Equal(vm, sp[-2], sp[-1]) == (WW_OP(word) == WW_OP_EQ);
				sp[-2] = (wwValue){ WW_VALUE_BOOL, 0, eq ? 1.0 : 0.0 };
				r.sp--;
				break;
			}
			case WW_OP_LT:
			case WW_OP_LE:
			case WW_OP_GT:
			case WW_OP_GE:
			{
				bool ok;
				int c = ww_Compare(vm, sp[-2], sp[-1], &ok);
				if (!ok)
					WW_FAIL("cannot compare ", ww_TypeName(sp[-2].type == sp[-1].type ? sp[-2].type : sp[-1].type));
				uint32_t op = WW_OP(word);
				bool yes = op == WW_OP_LT ? c < 0 : op == WW_OP_LE ? c <= 0 : op == WW_OP_GT ? c > 0 : c >= 0;
				sp[-2] = (wwValue){ WW_VALUE_BOOL, 0, yes ? 1.0 : 0.0 };
				r.sp--;
				break;
			}
			case WW_OP_FOR_PREP:
			{
				const wwValue* i = r.locals + WW_OP_A8(word);
				WW_FAIL(
					"a for loop's range needs numbers, not ", ww_TypeName(i[0].type != WW_VALUE_NUMBER ? i[0].type : i[1].type));
			}
			case WW_OP_FOR_LOOP:
				WW_FAIL("the loop variable was set to ", ww_TypeName(r.locals[WW_OP_A8(word)].type));
			case WW_OP_MAKE_LIST:
			{
				uint32_t n = WW_OP_A(word);
				WW_GC_POINT();
				wwValue list;
				if (!ww_NewList(vm, sp - n, n, &list))
					WW_FAIL("out of script memory", NULL);
				WW_CHARGE();
				r.sp -= n;
				*r.sp++ = list;
				break;
			}
			case WW_OP_INDEX:
			case WW_OP_STORE_INDEX:
			{
				const wwValue* target = WW_OP(word) == WW_OP_INDEX ? sp - 2 : sp - 3;
				if (target->type != WW_VALUE_LIST)
					WW_FAIL("cannot index ", ww_TypeName(target->type));
				WW_FAIL("list index out of range", NULL);
			}
			case WW_OP_ITER_LEN:
				WW_FAIL("for ... in needs a list, not ", ww_TypeName(sp[-1].type));
			case WW_OP_CALL:
			case WW_OP_CALL_VALUE:
			{
				// An error, or a frame or stack to grow first.
				uint32_t function, argc;
				const wwValue* callee = ww_CallOperands(prog, word, sp, &function, &argc);
				if (callee)
				{
					if (callee->type != WW_VALUE_FUNCTION)
						WW_FAIL("cannot call ", ww_TypeName(callee->type));
					if (prog->functions[function].paramCount != argc)
						WW_FAIL("wrong number of arguments for a function value", NULL);
					for (wwValue* v = sp - argc; v < sp; ++v)
						ww_Copy(v - 1, v);
					r.sp--;
				}
				if (t->frameCount >= WW_SCRIPT_MAX_FRAMES)
					WW_FAIL("too many nested calls (stack overflow)", NULL);
				WW_SYNC();
				if (!ww_PushFrame(vm, t, function, t->stackCount - argc))
					WW_FAIL("out of script memory", NULL);
				WW_RELOAD();
				break;
			}
			case WW_OP_RETURN:
				t->frameCount--; // the thread's first frame: it ends
				outcome = WW_RUN_DONE;
				goto stop;
			case WW_OP_CALL_BUILTIN:
			{
				uint32_t argc = WW_OP_A8(word);
				WW_GC_POINT();
				WW_SYNC();
				wwValue result;
				wwCallError err = { 0 };
				if (ww_Builtin(vm, w, WW_OP_B16(word), sp - argc, argc, &result, &err) != WW_CALL_OK)
				{
					errorHelp = err.help;
					WW_FAIL(err.message, err.detail);
				}
				WW_CHARGE();
				r.sp -= argc;
				*r.sp++ = result;
				break;
			}
			case WW_OP_SPAWN:
			{
				uint32_t function = WW_OP_A(word);
				uint32_t argc = prog->functions[function].paramCount;
				WW_SYNC();
				wwValue args[WW_SCRIPT_MAX_LOCALS];
				memcpy(args, sp - argc, sizeof(wwValue) * argc);
				if (ww_StartThread(vm, function, args, argc, WW_NO_SLOT, t->id) == WW_NO_SLOT)
					WW_FAIL("cannot spawn: out of script threads or memory", NULL);
				WW_CHARGE();
				t = vm->threads + slot; // the thread array may have moved
				WW_RELOAD();
				r.sp -= argc;
				*r.sp++ = WW_NONE_VALUE;
				break;
			}
			case WW_OP_RAISE:
			{
				uint32_t argc = WW_OP_A8(word);
				WW_SYNC();
				wwValue args[WW_SCRIPT_MAX_ARGS];
				memcpy(args, sp - argc, sizeof(wwValue) * argc);
				ww_Raise(vm, WW_OP_B16(word), args, argc, t->id);
				WW_CHARGE();
				t = vm->threads + slot;
				WW_RELOAD();
				r.sp -= argc;
				*r.sp++ = WW_NONE_VALUE;
				break;
			}
			case WW_OP_WAIT_TICKS:
			case WW_OP_WAIT_SECONDS:
			{
				wwValue amount = *--r.sp;
				if (amount.type != WW_VALUE_NUMBER)
					WW_FAIL("wait needs a number, not ", ww_TypeName(amount.type));
				double ticks = WW_OP(word) == WW_OP_WAIT_TICKS ? amount.number : amount.number / w->dt - 1e-9;
				uint32_t n = 1;
				if (ticks > 1.0)
					n = ticks >= 4294967295.0 - vm->tick ? 4294967295u - vm->tick
														 : (uint32_t)ticks + ((double)(uint32_t)ticks < ticks ? 1 : 0);
				WW_SYNC();
				t->state = WW_THREAD_WAIT_TICKS;
				t->waitArg = vm->tick + n;
				ww_TimerPush(vm, vm->tick + n, slot);
				outcome = WW_RUN_WAITING;
				goto stop;
			}
			case WW_OP_WAIT_EVENT:
				WW_SYNC();
				t->state = WW_THREAD_WAIT_EVENT;
				t->waitArg = WW_OP_A(word);
				ww_ListPush(vm, vm->eventWaits + WW_OP_A(word), slot);
				outcome = WW_RUN_WAITING;
				goto stop;
			case WW_OP_WAIT_MOVER:
			{
				wwValue sector = *--r.sp;
				if (sector.type != WW_VALUE_SECTOR && sector.type != WW_VALUE_NONE)
					WW_FAIL("wait until ... stops needs a sector, not ", ww_TypeName(sector.type));
				uint32_t surface = WW_OP_A(word);
				if (sector.type == WW_VALUE_NONE || !wwWorld_SurfaceMoving(vm->context, ww_IdOfWorld(w), sector.ref, surface))
					break; // a surface that does not move has stopped
				WW_SYNC();
				t->state = WW_THREAD_WAIT_MOVER;
				t->waitArg = sector.ref << 1 | surface;
				ww_ListPush(vm, &vm->moverWaits, slot);
				outcome = WW_RUN_WAITING;
				goto stop;
			}
			case WW_OP_WAIT_ARRIVE:
			{
				wwValue unit = *--r.sp;
				uint32_t s;
				wwUnit* u = ww_UnitOf(w, unit, &s);
				if (unit.type != WW_VALUE_UNIT && unit.type != WW_VALUE_NONE)
					WW_FAIL("wait until ... arrives needs a unit, not ", ww_TypeName(unit.type));
				if (u == NULL || !ww_UnitIsMoving(u))
					break;
				WW_SYNC();
				t->state = WW_THREAD_WAIT_ARRIVE;
				t->waitArg = unit.ref;
				ww_ListPush(vm, &vm->arriveWaits, slot);
				outcome = WW_RUN_WAITING;
				goto stop;
			}
			default:
				WW_FAIL("internal error: an instruction the VM does not run", NULL); // ww_RunFast ran every other
		}
	}

stop:
	r.left += held;
	if (outcome != WW_RUN_WAITING && outcome != WW_RUN_DONE)
		WW_SYNC();
	vm->tickBudgetLeft -= budget - r.left;
	t->budgetUsed += budget - r.left;
	if (outcome == WW_RUN_PAUSED || (outcome == WW_RUN_BUDGET && tickLimited && t->budgetUsed < WW_SCRIPT_THREAD_BUDGET))
	{
		// Paused by the debugger, or the tick's budget ran out (not the thread's): it goes
		// on first, on resume or next tick.
		t->state = WW_THREAD_READY;
		t->next = vm->ready.head;
		vm->ready.head = slot + 1;
		if (vm->ready.tail == 0)
			vm->ready.tail = slot + 1;
		return;
	}
	if (outcome == WW_RUN_BUDGET)
	{
		ww_ThreadError(vm, slot, "ran 100000 instructions in one tick without waiting (the thread budget)", NULL,
			"add a wait inside this loop (`wait 1 tick`)");
		ww_FreeThread(vm, slot);
	}
	else if (outcome == WW_RUN_ERROR)
	{
		ww_ThreadError(vm, slot, errorMessage, errorDetail, errorHelp);
		ww_FreeThread(vm, slot);
	}
	else if (outcome == WW_RUN_DONE)
		ww_FreeThread(vm, slot);
#undef WW_SYNC
#undef WW_RELOAD
#undef WW_FAIL
#undef WW_GC_POINT
#undef WW_CHARGE
#undef WW_JOIN
}

// ---- the VM ----

typedef enum wwHandlerIndex
{
	WW_INDEX_SECTOR, // enter and leave, by sector
	WW_INDEX_EVENT, // custom events, by event
	WW_INDEX_EDGE, // use and cross, by edge-table entry
	WW_INDEX_GOAL, // arrive and fail for one unit, by unit slot (arg - 1)
} wwHandlerIndex;

static bool ww_InIndex(const wwScriptHandler* h, wwHandlerIndex which)
{
	switch (which)
	{
		case WW_INDEX_SECTOR:
			return h->kind == WW_HANDLER_ENTER || h->kind == WW_HANDLER_LEAVE;
		case WW_INDEX_EVENT:
			return h->kind == WW_HANDLER_EVENT;
		case WW_INDEX_EDGE:
			return h->kind == WW_HANDLER_USE || h->kind == WW_HANDLER_CROSS;
		case WW_INDEX_GOAL:
			return (h->kind == WW_HANDLER_ARRIVE || h->kind == WW_HANDLER_FAIL) && h->arg > 0;
	}
	return false;
}

static uint32_t ww_Bucket(const wwScriptHandler* h, wwHandlerIndex which)
{
	return which == WW_INDEX_GOAL ? (uint32_t)h->arg - 1u : (uint32_t)h->arg;
}

static bool ww_BuildIndex(wwScriptVM* vm, uint32_t buckets, wwHandlerIndex which, uint32_t** startOut, uint32_t** itemsOut)
{
	const wwScriptProgram* p = vm->program;
	uint32_t* start = ww_Alloc(vm->context, sizeof(uint32_t) * (buckets + 1));
	uint32_t* items = ww_Alloc(vm->context, sizeof(uint32_t) * (p->handlerCount + 1));
	if (start == NULL || items == NULL)
	{
		ww_Free(vm->context, start);
		ww_Free(vm->context, items);
		return false;
	}
	memset(start, 0, sizeof(uint32_t) * (buckets + 1));
	for (uint32_t i = 0; i < p->handlerCount; ++i)
	{
		const wwScriptHandler* h = p->handlers + i;
		if (ww_InIndex(h, which))
			start[ww_Bucket(h, which) + 1]++;
	}
	for (uint32_t b = 0; b < buckets; ++b)
		start[b + 1] += start[b];
	uint32_t* fill = ww_Alloc(vm->context, sizeof(uint32_t) * (buckets + 1));
	if (fill == NULL)
	{
		ww_Free(vm->context, start);
		ww_Free(vm->context, items);
		return false;
	}
	memcpy(fill, start, sizeof(uint32_t) * (buckets + 1));
	for (uint32_t i = 0; i < p->handlerCount; ++i)
	{
		const wwScriptHandler* h = p->handlers + i;
		if (ww_InIndex(h, which))
			items[fill[ww_Bucket(h, which)]++] = i;
	}
	ww_Free(vm->context, fill);
	*startOut = start;
	*itemsOut = items;
	return true;
}

wwScriptVM* ww_ScriptCreate(wwContext* context, const uint8_t* section, uint32_t size, uint32_t sectorCount, uint32_t vertexCount)
{
	wwScriptProgram* program = ww_ScriptLoad(context, section, size, sectorCount, vertexCount);
	if (program == NULL)
		return NULL;
	wwScriptVM* vm = ww_Alloc(context, sizeof(wwScriptVM));
	if (vm == NULL)
	{
		ww_ScriptFree(context, program);
		return NULL;
	}
	memset(vm, 0, sizeof(*vm));
	vm->context = context;
	vm->program = program;
	vm->sectorCount = sectorCount;
	vm->gcThreshold = WW_GC_MIN;
	vm->eventWaits = ww_Alloc(context, sizeof(wwWaitList) * (program->eventCount + 1));
	vm->globals = ww_Alloc(context, sizeof(wwValue) * (program->globalCount + 1));
	vm->edgeKinds = ww_Alloc(context, program->edgeCount + 1);
	vm->edgeNow = ww_Alloc(context, sizeof(wwScriptEdge) * (program->edgeCount + 1));
	bool ok = vm->eventWaits != NULL && vm->globals != NULL && vm->edgeKinds != NULL && vm->edgeNow != NULL &&
		ww_BuildIndex(vm, sectorCount, WW_INDEX_SECTOR, &vm->sectorHandlerStart, &vm->sectorHandlers) &&
		ww_BuildIndex(vm, program->eventCount, WW_INDEX_EVENT, &vm->eventHandlerStart, &vm->eventHandlers) &&
		ww_BuildIndex(vm, program->edgeCount, WW_INDEX_EDGE, &vm->edgeHandlerStart, &vm->edgeHandlers);
	if (!ok)
	{
		ww_ScriptDestroy(vm);
		return NULL;
	}
	memset(vm->eventWaits, 0, sizeof(wwWaitList) * (program->eventCount + 1));
	for (uint32_t i = 0; i <= program->globalCount; ++i)
		vm->globals[i] = WW_NONE_VALUE;
	vm->hasPlaceHandlers = vm->sectorHandlerStart[sectorCount] > 0;
	memset(vm->edgeKinds, 0, program->edgeCount + 1);
	for (uint32_t i = 0; i < program->handlerCount; ++i)
	{
		const wwScriptHandler* h = program->handlers + i;
		if (h->kind == WW_HANDLER_USE || h->kind == WW_HANDLER_CROSS)
			vm->edgeKinds[h->arg] |= h->kind == WW_HANDLER_USE ? 1u : 2u;
		vm->hasCrossHandlers |= h->kind == WW_HANDLER_CROSS;
		bool goal = h->kind == WW_HANDLER_ARRIVE || h->kind == WW_HANDLER_FAIL;
		vm->unitHandlerCount += (goal && h->arg == 0) || h->kind == WW_HANDLER_HIT;
		vm->hasGoalHandlers |= goal;
		vm->hasHitHandlers |= h->kind == WW_HANDLER_HIT;
		if (goal && (uint32_t)h->arg > vm->goalSlotCount)
			vm->goalSlotCount = (uint32_t)h->arg; // arg: slot + 1
	}
	vm->unitHandlers = ww_Alloc(context, sizeof(uint32_t) * (vm->unitHandlerCount + 1));
	if (vm->unitHandlers == NULL ||
		!ww_BuildIndex(vm, vm->goalSlotCount, WW_INDEX_GOAL, &vm->goalHandlerStart, &vm->goalHandlers))
	{
		ww_ScriptDestroy(vm);
		return NULL;
	}
	for (uint32_t i = 0, n = 0; i < program->handlerCount; ++i)
	{
		const wwScriptHandler* h = program->handlers + i;
		if (((h->kind == WW_HANDLER_ARRIVE || h->kind == WW_HANDLER_FAIL) && h->arg == 0) || h->kind == WW_HANDLER_HIT)
			vm->unitHandlers[n++] = i;
	}
	return vm;
}

void ww_ScriptDestroy(wwScriptVM* vm)
{
	if (vm == NULL)
		return;
	wwContext* context = vm->context;
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
	{
		ww_Free(context, vm->threads[i].frames);
		ww_Free(context, vm->threads[i].stack);
	}
	for (uint32_t i = 0; i < vm->objectCapacity; ++i)
	{
		ww_Free(context, vm->objects[i].chars);
		ww_Free(context, vm->objects[i].items);
	}
	ww_Free(context, vm->threads);
	ww_Free(context, vm->objects);
	ww_Free(context, vm->timers);
	ww_Free(context, vm->seen);
	ww_Free(context, vm->eventWaits);
	ww_Free(context, vm->globals);
	ww_Free(context, vm->sectorHandlerStart);
	ww_Free(context, vm->sectorHandlers);
	ww_Free(context, vm->eventHandlerStart);
	ww_Free(context, vm->eventHandlers);
	ww_Free(context, vm->edgeHandlerStart);
	ww_Free(context, vm->edgeHandlers);
	ww_Free(context, vm->edgeKinds);
	ww_Free(context, vm->edgeNow);
	ww_Free(context, vm->unitHandlers);
	ww_Free(context, vm->goalHandlerStart);
	ww_Free(context, vm->goalHandlers);
	ww_Free(context, vm->log);
	ww_ScriptFree(context, vm->program);
	ww_Free(context, vm);
}

// The level globals' initial values: a thread that may not wait, run at once (the
// ready queue is empty).
static void ww_RunInit(wwScriptVM* vm, wwWorld* w)
{
	const wwScriptProgram* p = vm->program;
	if (p->init < 0)
		return;
	uint32_t slot = ww_StartThread(vm, (uint32_t)p->init, NULL, 0, WW_NO_SLOT, 0);
	if (slot != WW_NO_SLOT)
	{
		ww_ListPop(vm, &vm->ready);
		// The compiler refuses waits here (S0302); one through a function value just
		// finishes later, like any thread.
		ww_RunThread(vm, w, slot);
	}
}

// The first tick: the globals' initial values, then the start handlers, then the timer
// handlers' first periods.
static void ww_Start(wwScriptVM* vm, wwWorld* w)
{
	const wwScriptProgram* p = vm->program;
	vm->started = 1;
	ww_RunInit(vm, w);
	for (uint32_t i = 0; i < p->handlerCount; ++i)
	{
		const wwScriptHandler* h = p->handlers + i;
		if (h->kind == WW_HANDLER_START)
			ww_StartHandler(vm, i, NULL, 0, 0);
		else if (h->kind == WW_HANDLER_TIMER)
			ww_TimerPush(vm, vm->tick + (uint32_t)h->arg, WW_TIMER_HANDLER | i);
	}
}

// A wait in a list checked each tick: whether it is over.
typedef bool wwWaitOver(const wwScriptVM* vm, wwWorld* w, const wwScriptThread* t);

// A unit's arrival: it stopped moving or is gone.
static bool ww_ArrivalOver(const wwScriptVM* vm, wwWorld* w, const wwScriptThread* t)
{
	(void)vm;
	uint32_t unitSlot;
	wwUnit* u = ww_UnitOf(w, (wwValue){ WW_VALUE_UNIT, t->waitArg, 0.0 }, &unitSlot);
	return u == NULL || !ww_UnitIsMoving(u);
}

// A floor or ceiling: it stopped.
static bool ww_MoverOver(const wwScriptVM* vm, wwWorld* w, const wwScriptThread* t)
{
	return !wwWorld_SurfaceMoving(vm->context, ww_IdOfWorld(w), t->waitArg >> 1, t->waitArg & 1);
}

// Wakes the threads of `list` whose wait is over, in list order; the others stay, in
// order (checked per tick for these threads only).
static void ww_WakeOver(wwScriptVM* vm, wwWorld* w, wwWaitList* list, wwWaitOver* over)
{
	uint32_t prev = 0, at = list->head;
	while (at)
	{
		uint32_t slot = at - 1;
		uint32_t next = vm->threads[slot].next;
		if (over(vm, w, vm->threads + slot))
		{
			if (prev)
				vm->threads[prev - 1].next = next;
			else
				list->head = next;
			if (list->tail == at)
				list->tail = prev;
			ww_MakeReady(vm, slot);
		}
		else
			prev = at;
		at = next;
	}
}

// Work done outside a thread's instructions (handlers started by timers and places, a
// thread's error message) comes off the tick's budget.
static void ww_ChargeTick(wwScriptVM* vm)
{
	vm->tickBudgetLeft = vm->work >= vm->tickBudgetLeft ? 0 : vm->tickBudgetLeft - (uint32_t)vm->work;
	vm->work = 0;
}

void ww_ScriptStep(wwScriptVM* vm, wwWorld* w)
{
	vm->tick = (uint32_t)w->s.tick;
	vm->tickBudgetLeft = WW_SCRIPT_TICK_BUDGET;
	if (!vm->started)
		ww_Start(vm, w);
	if (vm->program->edgeCount > 0)
		ww_RefreshEdges(vm, ww_GetLevel(w->context, w->level));
	ww_ObservePlaces(vm, w);
	if (w->player.alive && w->player.use && vm->program->edgeCount > 0)
		ww_UseEdges(vm, w);
	if (vm->hasHitHandlers)
		ww_ObserveHits(vm, w);
	while (vm->timerCount > 0 && vm->timers[0].tick <= vm->tick)
	{
		wwTimer timer = ww_TimerPop(vm);
		if (timer.who & WW_TIMER_HANDLER)
		{
			uint32_t handler = timer.who & ~WW_TIMER_HANDLER;
			ww_StartHandler(vm, handler, NULL, 0, 0);
			ww_TimerPush(vm, vm->tick + (uint32_t)vm->program->handlers[handler].arg, timer.who);
		}
		else if (vm->threads[timer.who].state == WW_THREAD_WAIT_TICKS && vm->threads[timer.who].waitArg == timer.tick)
			ww_MakeReady(vm, timer.who);
	}
	if (vm->arriveWaits.head)
		ww_WakeOver(vm, w, &vm->arriveWaits, ww_ArrivalOver);
	if (vm->moverWaits.head)
		ww_WakeOver(vm, w, &vm->moverWaits, ww_MoverOver);
	ww_ChargeTick(vm);
	ww_ScriptRunReady(vm, w);
}

void ww_ScriptRunReady(wwScriptVM* vm, wwWorld* w)
{
	while (vm->ready.head && vm->tickBudgetLeft > 0)
	{
		if (vm->paused)
			return;
		uint32_t slot = ww_ListPop(vm, &vm->ready);
		ww_RunThread(vm, w, slot);
		ww_ChargeTick(vm);
	}
}

char* ww_ScriptValueText(wwScriptVM* vm, wwValue v, uint32_t* length)
{
	uint64_t work = vm->work;
	wwText text = { 0 };
	ww_TextValue(vm, &text, v, 0);
	vm->work = work;
	if (text.failed || text.chars == NULL)
	{
		ww_Free(vm->context, text.chars);
		*length = 0;
		return NULL;
	}
	*length = text.length;
	return text.chars;
}

// ---- hot swap: a script edit while the level plays (docs/scripting.md) ----
//
// The new program takes over the world's scripts at once. The globals keep their values
// by name; a thread moves to the new code when every function on its call stack still
// exists (same script, same name, same place among functions of that name), takes the
// same parameters and locals, and waits and calls in the same order as before (each call
// to the same function, each event wait for the same event, the operand stack as deep
// after each): it resumes after the same wait. Any other thread is stopped with a message.
// Values that name the old program (string constants, functions) are carried over: a
// string constant becomes a string of the VM's own, a function the same function in the
// new program (none when it is gone).

// Names to match across versions: functions by (script, name), or string constants keys[i].
typedef struct wwNames
{
	const wwScriptProgram* p;
	const uint32_t* keys; // NULL: functions
} wwNames;

static int ww_CompareText(const wwScriptProgram* p, uint32_t a, const wwScriptProgram* q, uint32_t b)
{
	const wwScriptConstant *x = p->constants + a, *y = q->constants + b;
	uint32_t n = x->length < y->length ? x->length : y->length;
	int c = n ? memcmp(x->chars, y->chars, n) : 0;
	return c != 0 ? c : (x->length > y->length) - (x->length < y->length);
}

static int ww_CompareNames(const wwNames* x, uint32_t i, const wwNames* y, uint32_t j)
{
	if (x->keys != NULL)
		return ww_CompareText(x->p, x->keys[i], y->p, y->keys[j]);
	const wwScriptFunction *f = x->p->functions + i, *g = y->p->functions + j;
	int c = ww_CompareText(x->p, f->file, y->p, g->file);
	return c != 0 ? c : ww_CompareText(x->p, f->name, y->p, g->name);
}

// Stable (merge sort): equal names keep their program order.
static void ww_SortNames(const wwNames* names, uint32_t* a, uint32_t* scratch, uint32_t n)
{
	if (n < 2)
		return;
	uint32_t half = n / 2;
	ww_SortNames(names, a, scratch, half);
	ww_SortNames(names, a + half, scratch, n - half);
	uint32_t i = 0, j = half, k = 0;
	while (i < half && j < n)
		scratch[k++] = ww_CompareNames(names, a[j], names, a[i]) < 0 ? a[j++] : a[i++];
	while (i < half)
		scratch[k++] = a[i++];
	while (j < n)
		scratch[k++] = a[j++];
	memcpy(a, scratch, sizeof(uint32_t) * n);
}

// map[i] = the new item of old item i, or WW_NO_SLOT: equal names pair up in program
// order (a script's second `on start` with its second). O((n + m) log(n + m)).
static bool ww_MatchNames(wwContext* context, const wwNames* old, uint32_t n, const wwNames* now, uint32_t m, uint32_t* map)
{
	uint32_t* a = ww_Alloc(context, sizeof(uint32_t) * ((size_t)n + m + (n > m ? n : m) + 1));
	if (a == NULL)
		return false;
	uint32_t *b = a + n, *scratch = b + m;
	for (uint32_t i = 0; i < n; ++i)
	{
		a[i] = i;
		map[i] = WW_NO_SLOT;
	}
	for (uint32_t j = 0; j < m; ++j)
		b[j] = j;
	ww_SortNames(old, a, scratch, n);
	ww_SortNames(now, b, scratch, m);
	uint32_t i = 0, j = 0;
	while (i < n && j < m)
	{
		int c = ww_CompareNames(old, a[i], now, b[j]);
		if (c != 0)
		{
			i += c < 0;
			j += c > 0;
			continue;
		}
		uint32_t i0 = i, j0 = j;
		while (i < n && ww_CompareNames(old, a[i], old, a[i0]) == 0)
			i++;
		while (j < m && ww_CompareNames(now, b[j], now, b[j0]) == 0)
			j++;
		for (uint32_t k = 0; i0 + k < i && j0 + k < j; ++k)
			map[a[i0 + k]] = b[j0 + k];
	}
	ww_Free(context, a);
	return true;
}

typedef struct wwSwap
{
	const wwScriptProgram* old;
	const wwScriptProgram* now;
	uint32_t* functions; // old function -> new, or WW_NO_SLOT
	uint32_t* events; // old event -> new
	uint32_t* handlers; // old handler -> new
	uint8_t* same; // per old function: 0 not checked yet, 1 its frames can move, 2 they cannot
	// Where frames resume, in time linear in the code (a hostile level's thousands of deep
	// threads must not make an edit quadratic): per old instruction, the suspending
	// instructions before it in its function; per new function, the index in `after` of
	// its first suspending instruction, and `after` the instruction after each of them.
	uint32_t* suspendsBefore;
	uint32_t* firstSuspend;
	uint32_t* after;
	bool failed; // out of script memory while carrying strings over
} wwSwap;

// Where a thread can be suspended: a wait, or a call (into a function that waits).
static bool ww_Suspends(uint32_t op)
{
	return op == WW_OP_CALL || op == WW_OP_CALL_VALUE || op == WW_OP_WAIT_TICKS || op == WW_OP_WAIT_SECONDS ||
		op == WW_OP_WAIT_EVENT || op == WW_OP_WAIT_MOVER || op == WW_OP_WAIT_ARRIVE;
}

// The next suspending instruction of f at or after pc (f->codeCount: none).
static uint32_t ww_NextSuspend(const wwScriptProgram* p, const wwScriptFunction* f, uint32_t pc)
{
	while (pc < f->codeCount && !ww_Suspends(WW_OP(p->code[f->codeStart + pc])))
		pc++;
	return pc;
}

// Whether frames of old function f can go on in new function g (the rule above).
static bool ww_SameWaits(wwSwap* s, uint32_t f, uint32_t g)
{
	if (s->same[f] != 0)
		return s->same[f] == 1;
	const wwScriptFunction *a = s->old->functions + f, *b = s->now->functions + g;
	bool same = a->paramCount == b->paramCount && a->localCount == b->localCount;
	for (uint32_t i = 0, j = 0; same; ++i, ++j)
	{
		i = ww_NextSuspend(s->old, a, i);
		j = ww_NextSuspend(s->now, b, j);
		if (i == a->codeCount || j == b->codeCount)
		{
			same = i == a->codeCount && j == b->codeCount;
			break;
		}
		uint32_t x = s->old->code[a->codeStart + i], y = s->now->code[b->codeStart + j];
		uint32_t op = WW_OP(x);
		same = op == WW_OP(y) && i + 1 < a->codeCount && j + 1 < b->codeCount &&
			s->old->depths[a->codeStart + i + 1] == s->now->depths[b->codeStart + j + 1] &&
			(op == WW_OP_CALL                ? s->functions[WW_OP_A(x)] == WW_OP_A(y)
					: op == WW_OP_WAIT_EVENT ? s->events[WW_OP_A(x)] == WW_OP_A(y)
											 : WW_OP_A(x) == WW_OP_A(y));
	}
	s->same[f] = same ? 1 : 2;
	return same;
}

// A value of the old program's, as the new one sees it.
static wwValue ww_CarryValue(wwScriptVM* vm, wwSwap* s, wwValue v)
{
	if (v.type == WW_VALUE_STRING && (v.ref & WW_CONST_STRING))
	{
		const wwScriptConstant* c = s->old->constants + (v.ref & ~WW_CONST_STRING);
		wwValue copy;
		if (ww_NewString(vm, c->chars, c->length, &copy))
			return copy;
		s->failed = true;
		return WW_NONE_VALUE;
	}
	if (v.type == WW_VALUE_FUNCTION)
	{
		uint32_t g = s->functions[v.ref];
		return g == WW_NO_SLOT ? WW_NONE_VALUE : (wwValue){ WW_VALUE_FUNCTION, g, 0.0 };
	}
	return v;
}

// Moves a thread to the new code; else says why it cannot (the thread unchanged).
static const char* ww_MoveThread(wwScriptVM* vm, wwSwap* s, uint32_t slot)
{
	wwScriptThread* t = vm->threads + slot;
	uint32_t pcs[WW_SCRIPT_MAX_FRAMES];
	uint32_t stackNeeded = t->stackCount;
	if (t->frameCount > WW_SCRIPT_MAX_FRAMES)
		return "its call stack is too deep";
	for (uint32_t k = 0; k < t->frameCount; ++k)
	{
		const wwScriptFrame* fr = t->frames + k;
		uint32_t g = s->functions[fr->function];
		if (g == WW_NO_SLOT)
			return "a function it is in was removed or renamed";
		if (!ww_SameWaits(s, fr->function, g))
			return "the code changed where it waits (a wait, a call or a local was added, removed or moved)";
		const wwScriptFunction* f = s->old->functions + fr->function;
		const wwScriptFunction* to = s->now->functions + g;
		if (fr->pc == 0 && t->frameCount == 1)
			pcs[k] = 0; // started, not run yet
		else if (fr->pc > 0 && ww_Suspends(WW_OP(s->old->code[f->codeStart + fr->pc - 1])))
			pcs[k] = s->after[s->firstSuspend[g] + s->suspendsBefore[f->codeStart + fr->pc - 1]]; // after the same one
		else
			return "it was part-way through running (out of this tick's budget)";
		uint32_t top = fr->base + to->localCount + to->maxStack + 1;
		stackNeeded = top > stackNeeded ? top : stackNeeded;
	}
	if (t->state == WW_THREAD_WAIT_EVENT && s->events[t->waitArg] == WW_NO_SLOT)
		return "the event it waits for is gone";
	void* stack = t->stack;
	if (!ww_ScriptGrow(vm, &stack, &t->stackCapacity, stackNeeded, sizeof(wwValue)))
		return "out of script memory";
	t->stack = stack;
	for (uint32_t k = 0; k < t->frameCount; ++k)
	{
		t->frames[k].function = s->functions[t->frames[k].function];
		t->frames[k].pc = pcs[k];
	}
	for (uint32_t i = 0; i < t->stackCount; ++i)
		t->stack[i] = ww_CarryValue(vm, s, t->stack[i]);
	if (t->handler != WW_NO_SLOT)
		t->handler = s->handlers[t->handler];
	if (t->state == WW_THREAD_WAIT_EVENT)
		t->waitArg = s->events[t->waitArg];
	return NULL;
}

// "script edit: thread 3 (on start, started at tick 1) doors:5: stopped: <why>", a runtime
// error, named in program p (the one its frames are in); then the thread is freed.
static void ww_SwapStop(wwScriptVM* vm, const wwScriptProgram* p, uint32_t slot, const char* why)
{
	wwText text = { 0 };
	ww_TextCStr(vm, &text, "script edit: ");
	uint32_t line = ww_TextThread(vm, &text, p, vm->threads + slot);
	ww_TextCStr(vm, &text, "stopped: ");
	ww_TextCStr(vm, &text, why);
	ww_TextCStr(
		vm, &text, "\n  help: new events run the new code; a waiting thread moves to it only while its waits stay as they were");
	if (!text.failed && text.chars != NULL)
		ww_LogRecord(vm, 1, line, text.chars, text.length);
	ww_Free(vm->context, text.chars);
	ww_FreeThread(vm, slot);
}

// The swap's maps and per-slot scratch (one allocation each, freed together).
typedef struct wwSwapScratch
{
	uint32_t* order; // every listed thread's slot, list by list, in list order
	uint32_t* listOf; // per slot: 0 ready, 1 mover, 2 arrival, 3 + e waiting for old event e
	uint8_t* kept; // per slot: the thread moved
	uint8_t* keptHandler; // per new handler: an old one maps to it
	uint32_t* globals; // old global -> new
} wwSwapScratch;

static void ww_SwapFree(wwContext* context, wwSwap* s, wwSwapScratch* x)
{
	ww_Free(context, s->suspendsBefore);
	ww_Free(context, s->firstSuspend);
	ww_Free(context, s->after);
	ww_Free(context, s->functions);
	ww_Free(context, s->events);
	ww_Free(context, s->handlers);
	ww_Free(context, s->same);
	ww_Free(context, x->order);
	ww_Free(context, x->listOf);
	ww_Free(context, x->kept);
	ww_Free(context, x->keptHandler);
	ww_Free(context, x->globals);
}

static bool ww_SwapMaps(wwContext* context, const wwScriptVM* old, wwSwap* s, wwSwapScratch* x)
{
	const wwScriptProgram *op = s->old, *np = s->now;
	uint32_t slots = old->threadCapacity + 1;
	s->functions = ww_Alloc(context, sizeof(uint32_t) * (op->functionCount + 1));
	s->events = ww_Alloc(context, sizeof(uint32_t) * (op->eventCount + 1));
	s->handlers = ww_Alloc(context, sizeof(uint32_t) * (op->handlerCount + 1));
	s->same = ww_Alloc(context, op->functionCount + 1);
	x->order = ww_Alloc(context, sizeof(uint32_t) * slots);
	x->listOf = ww_Alloc(context, sizeof(uint32_t) * slots);
	x->kept = ww_Alloc(context, slots);
	x->keptHandler = ww_Alloc(context, np->handlerCount + 1);
	x->globals = ww_Alloc(context, sizeof(uint32_t) * (op->globalCount + 1));
	uint32_t* handlerOf = ww_Alloc(context, sizeof(uint32_t) * (np->functionCount + 1));
	s->suspendsBefore = ww_Alloc(context, sizeof(uint32_t) * (op->codeCount + 1));
	s->firstSuspend = ww_Alloc(context, sizeof(uint32_t) * (np->functionCount + 1));
	s->after = ww_Alloc(context, sizeof(uint32_t) * (np->codeCount + 1));
	wwNames oldFns = { op, NULL }, newFns = { np, NULL };
	wwNames oldEvents = { op, op->events }, newEvents = { np, np->events };
	bool ok = s->functions && s->events && s->handlers && s->same && x->order && x->listOf && x->kept && x->keptHandler &&
		x->globals && handlerOf && s->suspendsBefore && s->firstSuspend && s->after &&
		ww_MatchNames(context, &oldFns, op->functionCount, &newFns, np->functionCount, s->functions) &&
		ww_MatchNames(context, &oldEvents, op->eventCount, &newEvents, np->eventCount, s->events);
	for (uint32_t i = 0; ok && i <= op->globalCount; ++i)
		x->globals[i] = WW_NO_SLOT;
	if (ok && op->globalNames != NULL && np->globalNames != NULL)
	{
		wwNames oldGlobals = { op, op->globalNames }, newGlobals = { np, np->globalNames };
		ok = ww_MatchNames(context, &oldGlobals, op->globalCount, &newGlobals, np->globalCount, x->globals);
	}
	if (ok)
	{
		for (uint32_t f = 0; f < op->functionCount; ++f)
		{
			const wwScriptFunction* fn = op->functions + f;
			for (uint32_t pc = 0, n = 0; pc < fn->codeCount; ++pc)
			{
				s->suspendsBefore[fn->codeStart + pc] = n;
				n += ww_Suspends(WW_OP(op->code[fn->codeStart + pc]));
			}
		}
		for (uint32_t g = 0, n = 0; g < np->functionCount; ++g)
		{
			const wwScriptFunction* fn = np->functions + g;
			s->firstSuspend[g] = n;
			for (uint32_t pc = 0; pc < fn->codeCount; ++pc)
			{
				if (ww_Suspends(WW_OP(np->code[fn->codeStart + pc])))
					s->after[n++] = pc + 1;
			}
		}
		memset(s->same, 0, op->functionCount + 1);
		memset(x->kept, 0, slots);
		memset(x->keptHandler, 0, np->handlerCount + 1);
		// A handler's function is its own: the handler follows it.
		for (uint32_t g = 0; g < np->functionCount; ++g)
			handlerOf[g] = WW_NO_SLOT;
		for (uint32_t h = 0; h < np->handlerCount; ++h)
			handlerOf[np->handlers[h].function] = h;
		for (uint32_t h = 0; h < op->handlerCount; ++h)
		{
			uint32_t g = s->functions[op->handlers[h].function];
			s->handlers[h] = g == WW_NO_SLOT ? WW_NO_SLOT : handlerOf[g];
			if (s->handlers[h] != WW_NO_SLOT)
				x->keptHandler[s->handlers[h]] = 1;
		}
	}
	ww_Free(context, handlerOf);
	return ok;
}

wwScriptVM* ww_ScriptSwap(
	wwScriptVM* old, wwWorld* w, const uint8_t* section, uint32_t size, uint32_t sectorCount, uint32_t vertexCount)
{
	wwContext* context = old->context;
	wwScriptVM* vm = ww_ScriptCreate(context, section, size, sectorCount, vertexCount);
	if (vm == NULL)
		return NULL;
	const wwScriptProgram *op = old->program, *np = vm->program;
	wwSwap s = { op, np, NULL, NULL, NULL, NULL, NULL, NULL, NULL, false };
	wwSwapScratch x = { 0 };
	if (!ww_SwapMaps(context, old, &s, &x))
	{
		ww_SwapFree(context, &s, &x);
		ww_ScriptDestroy(vm);
		return NULL;
	}
	// The lists' order, read before any list is rebuilt (the links live in the threads).
	uint32_t listed = 0;
	for (uint32_t list = 0; list < 3 + op->eventCount; ++list)
	{
		wwWaitList l = list == 0 ? old->ready
			: list == 1          ? old->moverWaits
			: list == 2          ? old->arriveWaits
								 : old->eventWaits[list - 3];
		for (uint32_t at = l.head; at && listed < old->threadCapacity; at = old->threads[at - 1].next)
		{
			x.listOf[at - 1] = list;
			x.order[listed++] = at - 1;
		}
	}

	// What is the world's, not the program's, moves over.
	vm->started = old->started;
	vm->tick = (uint32_t)w->s.tick; // the tick the new code starts in (its messages carry it)
	vm->nextThreadId = old->nextThreadId;
	vm->timerSeq = old->timerSeq;
	vm->threads = old->threads;
	vm->threadCapacity = old->threadCapacity;
	vm->threadFree = old->threadFree;
	vm->threadCount = old->threadCount;
	vm->objects = old->objects;
	vm->objectCapacity = old->objectCapacity;
	vm->objectFree = old->objectFree;
	vm->timers = old->timers;
	vm->timerCount = old->timerCount;
	vm->timerCapacity = old->timerCapacity;
	vm->seen = old->seen;
	vm->seenCapacity = old->seenCapacity;
	vm->playerSeen = old->playerSeen;
	vm->log = old->log;
	vm->logSize = old->logSize;
	vm->logCapacity = old->logCapacity;
	vm->logDropped = old->logDropped;
	vm->bytes = old->bytes;
	old->threads = NULL;
	old->threadCapacity = 0;
	old->objects = NULL;
	old->objectCapacity = 0;
	old->timers = NULL;
	old->seen = NULL;
	old->log = NULL;
	// No collection while values are carried over: the old globals are nobody's roots yet.
	vm->gcThreshold = UINT64_MAX;

	for (uint32_t slot = 0; slot < vm->threadCapacity; ++slot)
	{
		if (vm->threads[slot].state == WW_THREAD_FREE)
			continue;
		const char* why = ww_MoveThread(vm, &s, slot);
		if (why != NULL)
			ww_SwapStop(vm, op, slot, why);
		else if (!ww_ScriptFramesValid(vm, vm->threads + slot))
			ww_SwapStop(vm, np, slot, "its frames do not fit the new code"); // a safeguard: the rule keeps them fitting
		else
			x.kept[slot] = 1;
	}
	for (uint32_t i = 0; i < vm->objectCapacity; ++i)
	{
		// By index: carrying a string over may grow the object array.
		for (uint32_t k = 0; vm->objects[i].type == WW_VALUE_LIST && k < vm->objects[i].length; ++k)
		{
			wwValue v = ww_CarryValue(vm, &s, vm->objects[i].items[k]);
			vm->objects[i].items[k] = v;
		}
	}
	// The globals: the new program's initial values, then the old values of the names it kept.
	if (vm->started)
	{
		vm->tickBudgetLeft = WW_SCRIPT_TICK_BUDGET;
		ww_RunInit(vm, w);
		vm->work = 0;
	}
	for (uint32_t i = 0; i < op->globalCount; ++i)
	{
		if (x.globals[i] != WW_NO_SLOT)
			vm->globals[x.globals[i]] = ww_CarryValue(vm, &s, old->globals[i]);
	}
	if (s.failed)
	{
		static const char full[] = "script edit: out of script memory carrying strings over; some values became none";
		ww_LogRecord(vm, 1, 0, full, sizeof(full) - 1);
	}
	// The wait lists again, in their old order, with the threads that moved.
	for (uint32_t k = 0; k < listed; ++k)
	{
		uint32_t slot = x.order[k], list = x.listOf[slot];
		if (!x.kept[slot])
			continue;
		wwWaitList* to = list == 0 ? &vm->ready
			: list == 1            ? &vm->moverWaits
			: list == 2            ? &vm->arriveWaits
								   : vm->eventWaits + s.events[list - 3];
		ww_ListPush(vm, to, slot);
	}
	// Timers, in place: the moved threads' sleeps and the kept handlers' next periods, with
	// their sequence numbers (ties wake as before); a new timer handler's first period starts now.
	uint32_t timers = vm->timerCount;
	vm->timerCount = 0;
	for (uint32_t i = 0; i < timers; ++i)
	{
		wwTimer timer = vm->timers[i];
		if (timer.who & WW_TIMER_HANDLER)
		{
			uint32_t h = s.handlers[timer.who & ~WW_TIMER_HANDLER];
			if (h == WW_NO_SLOT || np->handlers[h].kind != WW_HANDLER_TIMER)
				continue;
			timer.who = WW_TIMER_HANDLER | h;
		}
		else if (!x.kept[timer.who])
			continue;
		ww_TimerSiftUp(vm, vm->timerCount++, timer);
	}
	for (uint32_t h = 0; vm->started && h < np->handlerCount; ++h)
	{
		if (np->handlers[h].kind == WW_HANDLER_TIMER && !x.keptHandler[h])
			ww_TimerPush(vm, vm->tick + (uint32_t)np->handlers[h].arg, WW_TIMER_HANDLER | h);
	}
	// Where the units were seen, for crossings: kept when both programs have cross handlers,
	// else as a new VM holds it (positions only with cross handlers).
	if (vm->hasCrossHandlers != old->hasCrossHandlers)
	{
		for (uint32_t i = 0; i < vm->seenCapacity; ++i)
		{
			bool live = vm->hasCrossHandlers && i < w->s.unitCount && vm->seen[i].generation != 0;
			vm->seen[i].x = live ? w->units[i].x : 0.0;
			vm->seen[i].y = live ? w->units[i].y : 0.0;
		}
		bool player = vm->hasCrossHandlers && vm->playerSeen.generation != 0;
		vm->playerSeen.x = player ? w->player.x : 0.0;
		vm->playerSeen.y = player ? w->player.y : 0.0;
	}
	// What the units' orders had come to: kept when both programs watch them; a program that
	// begins to watch takes them as they are now (no arrival fires for an old one).
	if (vm->hasGoalHandlers != old->hasGoalHandlers)
	{
		for (uint32_t i = 0; i < vm->seenCapacity; ++i)
		{
			bool live = vm->hasGoalHandlers && i < w->s.unitCount && vm->seen[i].generation != 0;
			vm->seen[i].goal = live ? ww_SeenGoal(w->units[i].state) : WW_SEEN_BUSY;
		}
	}
	if (vm->hasHitHandlers && old->hasHitHandlers)
	{
		memcpy(vm->hitPairs, old->hitPairs, sizeof(vm->hitPairs));
		vm->hitPairCount = old->hitPairCount;
	}
	vm->gcThreshold = old->gcThreshold;
	ww_SwapFree(context, &s, &x);
	ww_ScriptDestroy(old);
	return vm;
}
