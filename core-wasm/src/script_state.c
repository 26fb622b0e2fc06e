// The scripts as a world part (world_part.h, WW_PART_SCRIPTS): the VM is created on
// the first tick of a world whose level has a script section, stepped after the units,
// fed to the state hash and saved in snapshots field by field. A world whose level has
// no scripts has no VM: it hashes and snapshots as before scripts existed.
#include "script_core.h"
#include "world_part.h"

static wwScriptVM* ww_VM(const wwWorld* w)
{
	return (wwScriptVM*)w->parts[WW_PART_SCRIPTS];
}

// ---- tick ----

static void ww_ScriptsAfterUnits(wwWorld* w, const wwLevel* level)
{
	wwScriptVM* vm = ww_VM(w);
	// A level with other scripts (an edit of the scripts while it plays): the new program
	// takes over the running one's world (ww_ScriptSwap, docs/scripting.md "Editing while
	// it plays"); with no scripts left, or none run yet, the VM starts over. Geometry edits
	// keep the script section, so the VM goes on.
	if (vm != NULL && (level->script == NULL || level->scriptHash != vm->program->hash || level->scriptSize != vm->program->size))
	{
		if (vm->paused)
		{
			// The paused tick ends on the code it started with, as below.
			vm->paused = 0;
			vm->debug = NULL;
			ww_ScriptRunReady(vm, w);
		}
		wwScriptVM* next = level->script != NULL && vm->started
			? ww_ScriptSwap(vm, w, level->script, level->scriptSize, level->sectorCount, level->vertexCount)
			: NULL;
		if (next == NULL)
			ww_ScriptDestroy(vm);
		vm = next;
		w->parts[WW_PART_SCRIPTS] = vm;
	}
	if (vm == NULL && level->script != NULL)
	{
		vm = ww_ScriptCreate(w->context, level->script, level->scriptSize, level->sectorCount, level->vertexCount);
		w->parts[WW_PART_SCRIPTS] = vm;
	}
	if (vm != NULL && vm->paused)
	{
		// Stepped while the debugger had it paused: the paused tick ends first, without
		// breakpoints, so the run stays the run never paused.
		vm->paused = 0;
		vm->debug = NULL;
		ww_ScriptRunReady(vm, w);
	}
	if (vm != NULL)
	{
		ww_ScriptDebugAttach(w, vm);
		ww_ScriptStep(vm, w);
	}
	if (vm == NULL || !vm->paused)
		w->player.use = 0; // a use lasts one step, seen or not
}

static void ww_ScriptsFree(wwContext* context, void* state)
{
	(void)context;
	ww_ScriptDestroy((wwScriptVM*)state);
}

// ---- hash ----

static uint64_t ww_HashValue(uint64_t h, wwValue v)
{
	h = ww_H(h, v.type);
	h = ww_H(h, v.ref);
	return ww_HF(h, v.number);
}

// Everything the VM's future depends on, in a fixed order: the counters, the queues,
// the timers, the globals, every thread slot (state, frames, stack), every object slot.
uint64_t ww_ScriptHash(const wwScriptVM* vm, uint64_t h)
{
	h = ww_H(h, vm->program->hash);
	const uint64_t scalars[] = { vm->started, vm->tick, vm->nextThreadId, vm->timerSeq, vm->threadCapacity, vm->threadFree,
		vm->threadCount, vm->ready.head, vm->ready.tail, vm->objectCapacity, vm->objectFree, vm->bytes, vm->gcThreshold,
		vm->timerCount, vm->arriveWaits.head, vm->arriveWaits.tail, vm->playerSeen.generation,
		(uint64_t)(int64_t)vm->playerSeen.sector };
	for (size_t i = 0; i < sizeof(scalars) / sizeof(scalars[0]); ++i)
		h = ww_H(h, scalars[i]);
	for (uint32_t i = 0; i < vm->program->eventCount; ++i)
		h = ww_H(ww_H(h, vm->eventWaits[i].head), vm->eventWaits[i].tail);
	for (uint32_t i = 0; i < vm->timerCount; ++i)
		h = ww_H(ww_H(ww_H(h, vm->timers[i].tick), vm->timers[i].seq), vm->timers[i].who);
	for (uint32_t i = 0; i < vm->program->globalCount; ++i)
		h = ww_HashValue(h, vm->globals[i]);
	for (uint32_t i = 0; i < vm->seenCapacity; ++i)
		h = ww_HI(ww_H(h, vm->seen[i].generation), vm->seen[i].sector);
	// Where the units and the player were seen: state only when a cross handler reads it.
	if (vm->hasCrossHandlers)
	{
		h = ww_HF(ww_HF(h, vm->playerSeen.x), vm->playerSeen.y);
		for (uint32_t i = 0; i < vm->seenCapacity; ++i)
			h = ww_HF(ww_HF(h, vm->seen[i].x), vm->seen[i].y);
	}
	// What the units' orders had come to: state only when an arrive or fail handler reads it.
	for (uint32_t i = 0; vm->hasGoalHandlers && i < vm->seenCapacity; ++i)
		h = ww_H(h, vm->seen[i].goal);
	// The pairs touching in the last tick: state only when a hit handler reads it.
	if (vm->hasHitHandlers)
	{
		h = ww_H(h, vm->hitPairCount);
		for (uint32_t i = 0; i < 2 * vm->hitPairCount; ++i)
			h = ww_H(h, vm->hitPairs[i]);
	}
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
	{
		const wwScriptThread* t = vm->threads + i;
		const uint64_t f[] = { t->state, t->id, t->handler, t->parent, t->startTick, t->waitArg, t->next, t->budgetTick,
			t->budgetUsed, t->frameCount, t->stackCount };
		for (size_t k = 0; k < sizeof(f) / sizeof(f[0]); ++k)
			h = ww_H(h, f[k]);
		for (uint32_t k = 0; k < t->frameCount; ++k)
			h = ww_H(ww_H(ww_H(h, t->frames[k].function), t->frames[k].pc), t->frames[k].base);
		for (uint32_t k = 0; k < t->stackCount; ++k)
			h = ww_HashValue(h, t->stack[k]);
	}
	for (uint32_t i = 0; i < vm->objectCapacity; ++i)
	{
		const wwScriptObject* o = vm->objects + i;
		h = ww_H(ww_H(ww_H(h, o->type), o->length), o->nextFree);
		if (o->type == WW_VALUE_STRING)
			for (uint32_t k = 0; k < o->length; ++k)
				h = ww_H(h, (uint8_t)o->chars[k]);
		else if (o->type == WW_VALUE_LIST)
			for (uint32_t k = 0; k < o->length; ++k)
				h = ww_HashValue(h, o->items[k]);
	}
	return h;
}

static uint64_t ww_ScriptsHash(const wwWorld* w, uint64_t h)
{
	const wwScriptVM* vm = ww_VM(w);
	return vm == NULL ? h : ww_ScriptHash(vm, h);
}

// ---- snapshot: little-endian u32 and f64 words ----

typedef struct wwWriter
{
	uint8_t* p; // NULL: only count
	size_t size;
} wwWriter;

static void ww_W32(wwWriter* o, uint32_t v)
{
	if (o->p != NULL)
	{
		uint8_t* q = o->p + o->size;
		q[0] = (uint8_t)v;
		q[1] = (uint8_t)(v >> 8);
		q[2] = (uint8_t)(v >> 16);
		q[3] = (uint8_t)(v >> 24);
	}
	o->size += 4;
}

static void ww_W64(wwWriter* o, uint64_t v)
{
	ww_W32(o, (uint32_t)v);
	ww_W32(o, (uint32_t)(v >> 32));
}

static void ww_WF(wwWriter* o, double v)
{
	uint64_t bits;
	memcpy(&bits, &v, 8);
	ww_W64(o, bits);
}

static void ww_WValue(wwWriter* o, wwValue v)
{
	uint64_t bits;
	memcpy(&bits, &v.number, 8);
	ww_W32(o, v.type);
	ww_W32(o, v.ref);
	ww_W64(o, bits);
}

static void ww_WriteVM(const wwScriptVM* vm, wwWriter* o)
{
	ww_W64(o, vm->program->hash);
	const uint32_t scalars[] = { vm->started, vm->tick, vm->nextThreadId, vm->timerSeq, vm->threadCapacity, vm->threadFree,
		vm->threadCount, vm->ready.head, vm->ready.tail, vm->objectCapacity, vm->objectFree, vm->timerCount, vm->timerCapacity,
		vm->arriveWaits.head, vm->arriveWaits.tail, vm->moverWaits.head, vm->moverWaits.tail, vm->seenCapacity,
		vm->playerSeen.generation, (uint32_t)vm->playerSeen.sector };
	for (size_t i = 0; i < sizeof(scalars) / sizeof(scalars[0]); ++i)
		ww_W32(o, scalars[i]);
	ww_W64(o, vm->bytes);
	ww_W64(o, vm->gcThreshold);
	for (uint32_t i = 0; i < vm->program->eventCount; ++i)
	{
		ww_W32(o, vm->eventWaits[i].head);
		ww_W32(o, vm->eventWaits[i].tail);
	}
	for (uint32_t i = 0; i < vm->timerCount; ++i)
	{
		ww_W32(o, vm->timers[i].tick);
		ww_W32(o, vm->timers[i].seq);
		ww_W32(o, vm->timers[i].who);
	}
	for (uint32_t i = 0; i < vm->program->globalCount; ++i)
		ww_WValue(o, vm->globals[i]);
	for (uint32_t i = 0; i < vm->seenCapacity; ++i)
	{
		ww_W32(o, vm->seen[i].generation);
		ww_W32(o, (uint32_t)vm->seen[i].sector);
	}
	if (vm->hasCrossHandlers)
	{
		ww_WF(o, vm->playerSeen.x);
		ww_WF(o, vm->playerSeen.y);
		for (uint32_t i = 0; i < vm->seenCapacity; ++i)
		{
			ww_WF(o, vm->seen[i].x);
			ww_WF(o, vm->seen[i].y);
		}
	}
	for (uint32_t i = 0; vm->hasGoalHandlers && i < vm->seenCapacity; ++i)
		ww_W32(o, vm->seen[i].goal);
	if (vm->hasHitHandlers)
	{
		ww_W32(o, vm->hitPairCount);
		for (uint32_t i = 0; i < 2 * vm->hitPairCount; ++i)
			ww_W32(o, vm->hitPairs[i]);
	}
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
	{
		const wwScriptThread* t = vm->threads + i;
		const uint32_t f[] = { t->state, t->id, t->handler, t->parent, t->startTick, t->waitArg, t->next, t->budgetTick,
			t->budgetUsed, t->frameCount, t->frameCapacity, t->stackCount, t->stackCapacity };
		for (size_t k = 0; k < sizeof(f) / sizeof(f[0]); ++k)
			ww_W32(o, f[k]);
		for (uint32_t k = 0; k < t->frameCount; ++k)
		{
			ww_W32(o, t->frames[k].function);
			ww_W32(o, t->frames[k].pc);
			ww_W32(o, t->frames[k].base);
		}
		for (uint32_t k = 0; k < t->stackCount; ++k)
			ww_WValue(o, t->stack[k]);
	}
	for (uint32_t i = 0; i < vm->objectCapacity; ++i)
	{
		const wwScriptObject* ob = vm->objects + i;
		ww_W32(o, ob->type);
		ww_W32(o, ob->length);
		ww_W32(o, ob->capacity);
		ww_W32(o, ob->nextFree);
		if (ob->type == WW_VALUE_STRING)
		{
			for (uint32_t k = 0; k < ob->length; k += 4)
			{
				uint32_t word = 0;
				for (uint32_t b = 0; b < 4 && k + b < ob->length; ++b)
					word |= (uint32_t)(uint8_t)ob->chars[k + b] << (8 * b);
				ww_W32(o, word);
			}
		}
		else if (ob->type == WW_VALUE_LIST)
		{
			for (uint32_t k = 0; k < ob->length; ++k)
				ww_WValue(o, ob->items[k]);
		}
	}
}

size_t ww_ScriptSnapshotSize(const wwScriptVM* vm)
{
	wwWriter o = { NULL, 0 };
	ww_WriteVM(vm, &o);
	return o.size;
}

void ww_ScriptSnapshotWrite(const wwScriptVM* vm, uint8_t* out)
{
	wwWriter o = { out, 0 };
	ww_WriteVM(vm, &o);
}

static size_t ww_ScriptsSnapshotSize(const wwWorld* w)
{
	const wwScriptVM* vm = ww_VM(w);
	return vm == NULL ? 0 : ww_ScriptSnapshotSize(vm);
}

static void ww_ScriptsSnapshotWrite(const wwWorld* w, uint8_t* out)
{
	ww_ScriptSnapshotWrite(ww_VM(w), out);
}

// ---- restore: every field checked, so a crafted snapshot cannot make the VM read out
// of bounds (frames against the loader's stack depths, lists walked with a bound) ----

typedef struct wwReader
{
	const uint8_t* p;
	size_t size, at;
	bool bad;
} wwReader;

static uint32_t ww_R32(wwReader* r)
{
	if (r->bad || r->size - r->at < 4)
	{
		r->bad = true;
		return 0;
	}
	uint32_t v = ww_ReadU32(r->p + r->at);
	r->at += 4;
	return v;
}

static uint64_t ww_R64(wwReader* r)
{
	uint64_t lo = ww_R32(r);
	return lo | (uint64_t)ww_R32(r) << 32;
}

static double ww_RF(wwReader* r)
{
	uint64_t bits = ww_R64(r);
	double v;
	memcpy(&v, &bits, 8);
	return v;
}

// A seen position: finite and inside the level's coordinate range (with room to spare).
static bool ww_PositionOk(double v)
{
	return v >= -4194304.0 && v <= 4194304.0;
}

static bool ww_ValueValid(const wwScriptVM* vm, wwValue v)
{
	const wwScriptProgram* p = vm->program;
	switch (v.type)
	{
		case WW_VALUE_NONE:
		case WW_VALUE_BOOL:
		case WW_VALUE_NUMBER:
		case WW_VALUE_PLAYER:
		case WW_VALUE_UNIT:
			return true;
		case WW_VALUE_STRING:
			if (v.ref & WW_CONST_STRING)
			{
				uint32_t k = v.ref & ~WW_CONST_STRING;
				return k < p->constantCount && p->constants[k].isString;
			}
			return v.ref >= 1 && v.ref <= vm->objectCapacity;
		case WW_VALUE_LIST:
			return v.ref >= 1 && v.ref <= vm->objectCapacity;
		case WW_VALUE_SECTOR:
			return v.ref < vm->sectorCount;
		case WW_VALUE_FUNCTION:
			return v.ref < p->functionCount;
	}
	return false;
}

static wwValue ww_RValue(wwReader* r)
{
	wwValue v;
	v.type = ww_R32(r);
	v.ref = ww_R32(r);
	uint64_t bits = ww_R64(r);
	memcpy(&v.number, &bits, 8);
	return v;
}

static bool ww_Alloc2(wwScriptVM* vm, void** p, uint32_t count, size_t size)
{
	*p = ww_Alloc(vm->context, (size_t)(count ? count : 1) * size);
	if (*p != NULL)
		memset(*p, 0, (size_t)(count ? count : 1) * size);
	return *p != NULL;
}

// Frames against the loader's depths: each caller stopped right after a call, with its
// operands below the callee's locals; the top frame's operands as deep as the loader
// computed for its pc; the stack big enough for every frame's deepest point.
bool ww_ScriptFramesValid(const wwScriptVM* vm, const wwScriptThread* t)
{
	const wwScriptProgram* p = vm->program;
	if (t->frameCount == 0 || t->frameCount > WW_SCRIPT_MAX_FRAMES || t->frameCount > t->frameCapacity ||
		t->stackCount > t->stackCapacity)
		return false;
	uint32_t expectBase = 0;
	for (uint32_t k = 0; k < t->frameCount; ++k)
	{
		const wwScriptFrame* f = t->frames + k;
		if (f->function >= p->functionCount || f->base != expectBase)
			return false;
		const wwScriptFunction* fn = p->functions + f->function;
		if (f->pc >= fn->codeCount)
			return false;
		int32_t depth = p->depths[fn->codeStart + f->pc];
		if (depth < 0 || (uint64_t)f->base + fn->localCount + fn->maxStack + 1 > t->stackCapacity)
			return false;
		if (k + 1 < t->frameCount)
		{
			uint32_t prev = f->pc > 0 ? WW_OP(p->code[fn->codeStart + f->pc - 1]) : WW_OP_COUNT;
			if ((prev != WW_OP_CALL && prev != WW_OP_CALL_VALUE) || depth < 1)
				return false;
			expectBase = f->base + fn->localCount + (uint32_t)depth - 1;
		}
		else if (t->stackCount != f->base + fn->localCount + (uint32_t)depth)
			return false;
	}
	return true;
}

// A wait list: links in range, no cycle, every thread on it in the given state.
static bool ww_ListValid(const wwScriptVM* vm, wwWaitList list, uint32_t state)
{
	uint32_t steps = 0, at = list.head, last = 0;
	while (at)
	{
		if (at > vm->threadCapacity || ++steps > vm->threadCapacity || vm->threads[at - 1].state != state)
			return false;
		last = at;
		at = vm->threads[at - 1].next;
	}
	return last == list.tail;
}

static wwScriptVM* ww_ReadVM(const wwWorld* w, const uint8_t* bytes, size_t size)
{
	const wwLevel* level = ww_GetLevel(w->context, w->level);
	if (level == NULL || level->script == NULL)
		return NULL;
	wwReader r = { bytes, size, 0, false };
	if (ww_R64(&r) != level->scriptHash)
		return NULL;
	wwScriptVM* vm = ww_ScriptCreate(w->context, level->script, level->scriptSize, level->sectorCount, level->vertexCount);
	if (vm == NULL)
		return NULL;
	const wwScriptProgram* p = vm->program;
	vm->started = ww_R32(&r);
	vm->tick = ww_R32(&r);
	vm->nextThreadId = ww_R32(&r);
	vm->timerSeq = ww_R32(&r);
	vm->threadCapacity = ww_R32(&r);
	vm->threadFree = ww_R32(&r);
	vm->threadCount = ww_R32(&r);
	vm->ready.head = ww_R32(&r);
	vm->ready.tail = ww_R32(&r);
	vm->objectCapacity = ww_R32(&r);
	vm->objectFree = ww_R32(&r);
	vm->timerCount = ww_R32(&r);
	vm->timerCapacity = ww_R32(&r);
	vm->arriveWaits.head = ww_R32(&r);
	vm->arriveWaits.tail = ww_R32(&r);
	vm->moverWaits.head = ww_R32(&r);
	vm->moverWaits.tail = ww_R32(&r);
	vm->seenCapacity = ww_R32(&r);
	vm->playerSeen.generation = ww_R32(&r);
	vm->playerSeen.sector = (int32_t)ww_R32(&r);
	vm->bytes = ww_R64(&r);
	vm->gcThreshold = ww_R64(&r);
	bool ok = !r.bad && vm->threadCapacity <= WW_SCRIPT_MAX_THREADS && vm->threadCount <= vm->threadCapacity &&
		vm->objectCapacity <= WW_SCRIPT_MEMORY_CAP / 32 && vm->timerCount <= vm->timerCapacity &&
		vm->timerCapacity <= WW_SCRIPT_MEMORY_CAP / 12 && vm->seenCapacity <= 65536 + 8 && vm->bytes <= WW_SCRIPT_MEMORY_CAP &&
		vm->threadFree <= vm->threadCapacity && vm->objectFree <= vm->objectCapacity && (size - r.at) / 8 >= p->eventCount;
	ok = ok && ww_Alloc2(vm, (void**)&vm->threads, vm->threadCapacity, sizeof(wwScriptThread)) &&
		ww_Alloc2(vm, (void**)&vm->objects, vm->objectCapacity, sizeof(wwScriptObject)) &&
		ww_Alloc2(vm, (void**)&vm->timers, vm->timerCapacity, sizeof(wwTimer)) &&
		ww_Alloc2(vm, (void**)&vm->seen, vm->seenCapacity, sizeof(wwSeen));
	for (uint32_t i = 0; ok && i < p->eventCount; ++i)
	{
		vm->eventWaits[i].head = ww_R32(&r);
		vm->eventWaits[i].tail = ww_R32(&r);
	}
	for (uint32_t i = 0; ok && i < vm->timerCount; ++i)
	{
		vm->timers[i].tick = ww_R32(&r);
		vm->timers[i].seq = ww_R32(&r);
		vm->timers[i].who = ww_R32(&r);
		uint32_t who = vm->timers[i].who;
		if (who & WW_TIMER_HANDLER ? (who & ~WW_TIMER_HANDLER) >= p->handlerCount : who >= vm->threadCapacity)
			ok = false;
	}
	for (uint32_t i = 0; ok && i < p->globalCount; ++i)
		vm->globals[i] = ww_RValue(&r);
	for (uint32_t i = 0; ok && i < vm->seenCapacity; ++i)
	{
		vm->seen[i].generation = ww_R32(&r);
		vm->seen[i].sector = (int32_t)ww_R32(&r);
	}
	if (ok && vm->hasCrossHandlers)
	{
		vm->playerSeen.x = ww_RF(&r);
		vm->playerSeen.y = ww_RF(&r);
		ok = ww_PositionOk(vm->playerSeen.x) && ww_PositionOk(vm->playerSeen.y);
		for (uint32_t i = 0; ok && i < vm->seenCapacity; ++i)
		{
			vm->seen[i].x = ww_RF(&r);
			vm->seen[i].y = ww_RF(&r);
			ok = ww_PositionOk(vm->seen[i].x) && ww_PositionOk(vm->seen[i].y);
		}
	}
	for (uint32_t i = 0; ok && vm->hasGoalHandlers && i < vm->seenCapacity; ++i)
	{
		vm->seen[i].goal = ww_R32(&r);
		ok = vm->seen[i].goal <= WW_SEEN_FAILED;
	}
	if (ok && vm->hasHitHandlers)
	{
		vm->hitPairCount = ww_R32(&r);
		ok = vm->hitPairCount <= WW_SCRIPT_HIT_PAIRS;
		for (uint32_t i = 0; ok && i < 2 * vm->hitPairCount; ++i)
			vm->hitPairs[i] = ww_R32(&r);
	}
	for (uint32_t i = 0; ok && !r.bad && i < vm->threadCapacity; ++i)
	{
		wwScriptThread* t = vm->threads + i;
		t->state = ww_R32(&r);
		t->id = ww_R32(&r);
		t->handler = ww_R32(&r);
		t->parent = ww_R32(&r);
		t->startTick = ww_R32(&r);
		t->waitArg = ww_R32(&r);
		t->next = ww_R32(&r);
		t->budgetTick = ww_R32(&r);
		t->budgetUsed = ww_R32(&r);
		t->frameCount = ww_R32(&r);
		t->frameCapacity = ww_R32(&r);
		t->stackCount = ww_R32(&r);
		t->stackCapacity = ww_R32(&r);
		if (r.bad || t->state > WW_THREAD_WAIT_ARRIVE || t->next > vm->threadCapacity ||
			(t->handler != 0xffffffffu && t->handler >= p->handlerCount) || t->budgetUsed > WW_SCRIPT_THREAD_BUDGET)
		{
			ok = false;
			break;
		}
		if (t->state == WW_THREAD_FREE)
		{
			if (t->frameCount || t->stackCount || t->frameCapacity || t->stackCapacity)
				ok = false;
			continue;
		}
		if (t->state == WW_THREAD_WAIT_EVENT && t->waitArg >= p->eventCount)
			ok = false;
		// Capacities bounded by what the remaining bytes could hold, so a crafted size
		// cannot make a huge allocation.
		if (!ok || t->frameCapacity > WW_SCRIPT_MAX_FRAMES * 2 || t->stackCapacity > WW_SCRIPT_MEMORY_CAP / 16 ||
			t->frameCount > t->frameCapacity || t->stackCount > t->stackCapacity || (size - r.at) / 12 < t->frameCount ||
			(size - r.at) / 16 < (uint64_t)t->frameCount * 0 + t->stackCount)
		{
			ok = false;
			break;
		}
		ok = ww_Alloc2(vm, (void**)&t->frames, t->frameCapacity, sizeof(wwScriptFrame)) &&
			ww_Alloc2(vm, (void**)&t->stack, t->stackCapacity, sizeof(wwValue));
		for (uint32_t k = 0; ok && k < t->frameCount; ++k)
		{
			t->frames[k].function = ww_R32(&r);
			t->frames[k].pc = ww_R32(&r);
			t->frames[k].base = ww_R32(&r);
		}
		for (uint32_t k = 0; ok && k < t->stackCount; ++k)
			t->stack[k] = ww_RValue(&r);
		ok = ok && !r.bad && ww_ScriptFramesValid(vm, t);
	}
	for (uint32_t i = 0; ok && !r.bad && i < vm->objectCapacity; ++i)
	{
		wwScriptObject* o = vm->objects + i;
		o->type = ww_R32(&r);
		o->length = ww_R32(&r);
		o->capacity = ww_R32(&r);
		o->nextFree = ww_R32(&r);
		if (r.bad || o->nextFree > vm->objectCapacity || o->length > o->capacity || o->capacity > WW_SCRIPT_MEMORY_CAP)
		{
			ok = false;
			break;
		}
		if (o->type == WW_VALUE_STRING)
		{
			if (o->capacity != o->length + 1 || (size - r.at) < ((uint64_t)o->length + 3) / 4 * 4 ||
				!ww_Alloc2(vm, (void**)&o->chars, o->capacity, 1))
			{
				ok = false;
				break;
			}
			for (uint32_t k = 0; k < o->length; k += 4)
			{
				uint32_t word = ww_R32(&r);
				for (uint32_t b = 0; b < 4 && k + b < o->length; ++b)
					o->chars[k + b] = (char)(word >> (8 * b));
			}
		}
		else if (o->type == WW_VALUE_LIST)
		{
			if (o->capacity == 0 || (size - r.at) / 16 < o->length ||
				!ww_Alloc2(vm, (void**)&o->items, o->capacity, sizeof(wwValue)))
			{
				ok = false;
				break;
			}
			for (uint32_t k = 0; k < o->length; ++k)
				o->items[k] = ww_RValue(&r);
		}
		else if (o->type != 0 || o->length || o->capacity)
			ok = false;
	}
	ok = ok && !r.bad && r.at == size;
	// Every value names something that exists, with the right kind of object.
	for (uint32_t i = 0; ok && i < p->globalCount; ++i)
		ok = ww_ValueValid(vm, vm->globals[i]);
	for (uint32_t i = 0; ok && i < vm->threadCapacity; ++i)
		for (uint32_t k = 0; ok && k < vm->threads[i].stackCount; ++k)
			ok = ww_ValueValid(vm, vm->threads[i].stack[k]);
	for (uint32_t i = 0; ok && i < vm->objectCapacity; ++i)
		if (vm->objects[i].type == WW_VALUE_LIST)
			for (uint32_t k = 0; ok && k < vm->objects[i].length; ++k)
				ok = ww_ValueValid(vm, vm->objects[i].items[k]);
	for (uint32_t pass = 0; ok && pass < 2; ++pass)
	{
		// Strings and lists must point at objects of their own type.
		for (uint32_t i = 0; ok && i < vm->threadCapacity; ++i)
			for (uint32_t k = 0; ok && k < vm->threads[i].stackCount; ++k)
			{
				wwValue v = vm->threads[i].stack[k];
				if ((v.type == WW_VALUE_LIST || (v.type == WW_VALUE_STRING && !(v.ref & WW_CONST_STRING))) &&
					vm->objects[v.ref - 1].type != v.type)
					ok = false;
			}
	}
	for (uint32_t i = 0; ok && i < p->globalCount; ++i)
	{
		wwValue v = vm->globals[i];
		if ((v.type == WW_VALUE_LIST || (v.type == WW_VALUE_STRING && !(v.ref & WW_CONST_STRING))) &&
			vm->objects[v.ref - 1].type != v.type)
			ok = false;
	}
	for (uint32_t i = 0; ok && i < vm->objectCapacity; ++i)
		if (vm->objects[i].type == WW_VALUE_LIST)
			for (uint32_t k = 0; ok && k < vm->objects[i].length; ++k)
			{
				wwValue v = vm->objects[i].items[k];
				if ((v.type == WW_VALUE_LIST || (v.type == WW_VALUE_STRING && !(v.ref & WW_CONST_STRING))) &&
					vm->objects[v.ref - 1].type != v.type)
					ok = false;
			}
	ok = ok && ww_ListValid(vm, vm->ready, WW_THREAD_READY) && ww_ListValid(vm, vm->arriveWaits, WW_THREAD_WAIT_ARRIVE) &&
		ww_ListValid(vm, vm->moverWaits, WW_THREAD_WAIT_MOVER);
	for (uint32_t i = 0; ok && i < p->eventCount; ++i)
		ok = ww_ListValid(vm, vm->eventWaits[i], WW_THREAD_WAIT_EVENT);
	if (!ok)
	{
		ww_ScriptDestroy(vm);
		return NULL;
	}
	return vm;
}

static void* ww_ScriptsSnapshotLoad(
	const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error)
{
	(void)restored;
	*error = WW_RESTORE_OK;
	if (size == 0)
		return NULL;
	wwScriptVM* vm = ww_ReadVM(w, bytes, size);
	if (vm == NULL)
		*error = WW_RESTORE_BAD_VALUE;
	return vm;
}

const wwWorldPart ww_scriptsPart = {
	.tag = WW_TAG('S', 'C', 'R', 'P'),
	.snapshotSize = ww_ScriptsSnapshotSize,
	.snapshotWrite = ww_ScriptsSnapshotWrite,
	.snapshotLoad = ww_ScriptsSnapshotLoad,
	.hash = ww_ScriptsHash,
	.beforeUnits = NULL,
	.afterUnits = ww_ScriptsAfterUnits,
	.free = ww_ScriptsFree,
};

// ---- the public API (include/ww/script.h) ----

const uint8_t* wwWorld_GetScriptLog(const wwContext* context, wwWorldId world, uint32_t* size, uint32_t* dropped)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwScriptVM* vm = w != NULL ? ww_VM(w) : NULL;
	*size = vm != NULL ? vm->logSize : 0;
	if (dropped != NULL)
		*dropped = vm != NULL ? vm->logDropped : 0;
	return vm != NULL ? vm->log : NULL;
}

void wwWorld_ClearScriptLog(wwContext* context, wwWorldId world)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwScriptVM* vm = w != NULL ? ww_VM(w) : NULL;
	if (vm != NULL)
	{
		vm->logSize = 0;
		vm->logDropped = 0;
	}
}

wwScriptStats wwWorld_GetScriptStats(const wwContext* context, wwWorldId world)
{
	wwScriptStats st;
	memset(&st, 0, sizeof(st));
	const wwWorld* w = ww_GetWorld(context, world);
	const wwScriptVM* vm = w != NULL ? ww_VM(w) : NULL;
	if (vm == NULL)
		return st;
	st.threads = vm->threadCount;
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
		if (vm->threads[i].state >= WW_THREAD_WAIT_TICKS)
			st.waiting++;
	st.bytes = (uint32_t)vm->bytes;
	st.handlers = vm->program->handlerCount;
	st.functions = vm->program->functionCount;
	st.codeWords = vm->program->codeCount;
	return st;
}
