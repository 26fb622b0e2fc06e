// The script debugger (docs/scripting.md "Debugging"): breakpoints, the mid-tick pause,
// steps by line, and what the host inspects while paused. Its state hangs off the world
// (w->scriptDebug), not off the VM: a restore (scrub, step back) replaces the VM and the
// breakpoints stay. It is never hashed or snapshotted; a pause changes no world state
// (the paused thread goes back to the head of the ready queue, as when the tick's budget
// runs out), so a run paused and resumed is the same run.
#include "script_core.h"
#include "world_core.h"

static wwScriptVM* ww_DebugVM(const wwWorld* w)
{
	return (wwScriptVM*)w->parts[WW_PART_SCRIPTS];
}

static const wwScriptThread* ww_ThreadById(const wwScriptVM* vm, uint32_t id)
{
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
		if (vm->threads[i].state != WW_THREAD_FREE && vm->threads[i].id == id)
			return vm->threads + i;
	return NULL;
}

void ww_ScriptDebugFree(wwContext* context, void* state)
{
	wwScriptDebug* d = state;
	if (d == NULL)
		return;
	ww_Free(context, d->breaks);
	ww_Free(context, d);
}

// Whether instruction pc of function f starts a source line (the first of a run of
// instructions with one line: where a line's breakpoint sits and a step stops).
static bool ww_LineStart(const wwScriptProgram* p, const wwScriptFunction* f, uint32_t pc)
{
	return pc == 0 || p->lines[f->codeStart + pc - 1] != p->lines[f->codeStart + pc];
}

bool ww_ScriptDebugStop(wwScriptVM* vm, const wwScriptThread* t, uint32_t pc)
{
	wwScriptDebug* d = vm->debug;
	const wwScriptProgram* p = vm->program;
	const wwScriptFunction* f = p->functions + t->frames[t->frameCount - 1].function;
	uint32_t at = f->codeStart + pc;
	uint32_t reason = WW_PAUSE_NONE;
	if (d->breaks != NULL && d->breaks[at])
		reason = WW_PAUSE_BREAKPOINT;
	else if (d->stepMode != WW_RESUME_CONTINUE && (t->id == d->stepThread || d->stepThread == 0))
	{
		bool start = ww_LineStart(p, f, pc);
		if (d->stepMode == WW_RESUME_STEP_IN && start)
			reason = WW_PAUSE_STEP;
		else if (d->stepMode == WW_RESUME_STEP_OVER && start && t->frameCount <= d->stepDepth)
			reason = WW_PAUSE_STEP;
		else if (d->stepMode == WW_RESUME_STEP_OUT && t->frameCount < d->stepDepth)
			reason = WW_PAUSE_STEP;
	}
	if (reason == WW_PAUSE_NONE)
		return false;
	d->reason = reason;
	vm->paused = 1;
	d->pausedThread = t->id;
	d->pausedAt = at;
	d->stepMode = WW_RESUME_CONTINUE;
	return true;
}

// The world's debugger state for the level's program, made when first needed (NULL: out
// of memory).
static wwScriptDebug* ww_DebugFor(wwWorld* w, uint64_t hash, uint32_t size, uint32_t codeCount)
{
	wwScriptDebug* d = w->scriptDebug;
	if (d == NULL)
	{
		d = ww_Alloc(w->context, sizeof(wwScriptDebug));
		if (d == NULL)
			return NULL;
		memset(d, 0, sizeof(*d));
		w->scriptDebug = d;
	}
	if (d->programHash != hash || d->programSize != size || d->codeCount != codeCount)
	{
		// Breakpoints are instruction indices of one program: another program drops them.
		ww_Free(w->context, d->breaks);
		d->breaks = NULL;
		d->breakCount = 0;
		d->programHash = hash;
		d->programSize = size;
		d->codeCount = codeCount;
		d->stepMode = WW_RESUME_CONTINUE;
	}
	return d;
}

// A restored VM is a new one, not paused: a restore ends a pause.
static bool ww_Paused(const wwWorld* w)
{
	const wwScriptVM* vm = ww_DebugVM(w);
	return w->scriptDebug != NULL && vm != NULL && vm->paused;
}

void ww_ScriptDebugAttach(wwWorld* w, wwScriptVM* vm)
{
	wwScriptDebug* d = w->scriptDebug;
	vm->debug = NULL;
	if (d != NULL && d->programHash == vm->program->hash && d->codeCount == vm->program->codeCount &&
		(d->breakCount > 0 || d->stepMode != WW_RESUME_CONTINUE))
		vm->debug = d;
}

bool wwWorld_SetScriptBreakpoints(wwContext* context, wwWorldId world, const uint32_t* instructions, uint32_t count)
{
	wwWorld* w = ww_GetWorld(context, world);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || level->script == NULL)
		return false;
	// For the level's program (validated when the level loaded: its header's code count
	// is good), which the VM runs from the next tick on if it does not already.
	uint32_t codeCount = ww_ReadU32(level->script + 28);
	bool ok = true;
	for (uint32_t i = 0; i < count && ok; ++i)
		ok = instructions[i] < codeCount;
	wwScriptDebug* d = ok ? ww_DebugFor(w, level->scriptHash, level->scriptSize, codeCount) : NULL;
	uint8_t* breaks = d != NULL && count > 0 ? ww_Alloc(context, codeCount) : NULL;
	if (d != NULL && (count == 0 || breaks != NULL))
	{
		if (breaks != NULL)
		{
			memset(breaks, 0, codeCount);
			for (uint32_t i = 0; i < count; ++i)
				breaks[instructions[i]] = 1;
		}
		ww_Free(context, d->breaks);
		d->breaks = breaks;
		d->breakCount = count;
	}
	else
		ok = false;
	wwScriptVM* vm = ww_DebugVM(w);
	if (vm != NULL)
		ww_ScriptDebugAttach(w, vm);
	return ok;
}

bool wwWorld_PauseScripts(wwContext* context, wwWorldId world)
{
	wwWorld* w = ww_GetWorld(context, world);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || level->script == NULL || ww_Paused(w))
		return false;
	wwScriptDebug* d = ww_DebugFor(w, level->scriptHash, level->scriptSize, ww_ReadU32(level->script + 28));
	if (d == NULL)
		return false;
	// A step in with no thread of its own: the next line any thread starts.
	d->stepMode = WW_RESUME_STEP_IN;
	d->stepThread = 0;
	d->stepDepth = 0;
	wwScriptVM* vm = ww_DebugVM(w);
	if (vm != NULL)
		ww_ScriptDebugAttach(w, vm);
	return true;
}

wwScriptPause wwWorld_GetScriptPause(const wwContext* context, wwWorldId world)
{
	wwScriptPause pause = { WW_PAUSE_NONE, 0, 0, 0 };
	const wwWorld* w = ww_GetWorld(context, world);
	if (w == NULL || !ww_Paused(w))
		return pause;
	const wwScriptDebug* d = w->scriptDebug;
	pause.reason = d->reason;
	pause.thread = d->pausedThread;
	pause.instruction = d->pausedAt;
	pause.line = ww_DebugVM(w)->program->lines[d->pausedAt];
	return pause;
}

bool wwWorld_ResumeScripts(wwContext* context, wwWorldId world, wwScriptResume how)
{
	wwWorld* w = ww_GetWorld(context, world);
	if (w == NULL || !ww_Paused(w) || (uint32_t)how > WW_RESUME_STEP_OUT)
		return false;
	wwScriptDebug* d = w->scriptDebug;
	wwScriptVM* vm = ww_DebugVM(w);
	const wwScriptThread* t = ww_ThreadById(vm, d->pausedThread);
	vm->paused = 0;
	d->reason = WW_PAUSE_NONE;
	d->resumeThread = d->pausedThread;
	d->stepMode = t != NULL ? (uint32_t)how : WW_RESUME_CONTINUE;
	d->stepThread = d->pausedThread;
	d->stepDepth = t != NULL ? t->frameCount : 0;
	ww_ScriptDebugAttach(w, vm);
	// The paused thread is first in the ready queue: it runs first, past its instruction.
	ww_ScriptRunReady(vm, w);
	d->resumeThread = 0;
	bool paused = ww_Paused(w);
	if (!paused)
		w->player.use = 0; // the tick is over (as at the end of the script part's step)
	return paused;
}

uint32_t wwWorld_GetScriptThreads(const wwContext* context, wwWorldId world, wwScriptThreadInfo* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwScriptVM* vm = w != NULL ? ww_DebugVM(w) : NULL;
	if (vm == NULL)
		return 0;
	uint32_t n = 0;
	for (uint32_t i = 0; i < vm->threadCapacity; ++i)
	{
		const wwScriptThread* t = vm->threads + i;
		if (t->state == WW_THREAD_FREE || t->frameCount == 0)
			continue;
		if (n < capacity && out != NULL)
		{
			const wwScriptFrame* top = t->frames + t->frameCount - 1;
			const wwScriptFunction* f = vm->program->functions + top->function;
			out[n] = (wwScriptThreadInfo){ t->id, t->state, t->waitArg, t->handler, t->parent, t->startTick, t->frameCount,
				top->function, vm->program->lines[f->codeStart + (top->pc < f->codeCount ? top->pc : f->codeCount - 1)] };
		}
		n++;
	}
	return n;
}

// The instruction a frame runs next: the top frame's pc; a caller's pc is past its call,
// so the call itself (pc - 1) names the line it is on.
static uint32_t ww_FrameInstruction(const wwScriptProgram* p, const wwScriptFrame* fr, bool top)
{
	const wwScriptFunction* f = p->functions + fr->function;
	uint32_t pc = top ? fr->pc : (fr->pc > 0 ? fr->pc - 1 : 0);
	return f->codeStart + (pc < f->codeCount ? pc : f->codeCount - 1);
}

uint32_t wwWorld_GetScriptFrames(
	const wwContext* context, wwWorldId world, uint32_t thread, wwScriptFrameInfo* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwScriptVM* vm = w != NULL ? ww_DebugVM(w) : NULL;
	const wwScriptThread* t = vm != NULL ? ww_ThreadById(vm, thread) : NULL;
	if (t == NULL)
		return 0;
	for (uint32_t k = 0; k < t->frameCount && k < capacity && out != NULL; ++k)
	{
		const wwScriptFrame* fr = t->frames + t->frameCount - 1 - k;
		uint32_t at = ww_FrameInstruction(vm->program, fr, k == 0);
		out[k] = (wwScriptFrameInfo){ fr->function, at, vm->program->lines[at], vm->program->functions[fr->function].localCount };
	}
	return t->frameCount;
}

// Appends one value's record (type, length, padded text) when it fits; returns the new size.
static uint32_t ww_PutValue(wwScriptVM* vm, wwValue v, uint8_t* out, uint32_t capacity, uint32_t size)
{
	uint32_t length = 0;
	char* text = ww_ScriptValueText(vm, v, &length);
	uint32_t padded = (length + 3) & ~3u;
	if (out != NULL && (uint64_t)size + 8 + padded <= capacity)
	{
		uint32_t header[2] = { v.type, length };
		memcpy(out + size, header, 8);
		if (length > 0)
			memcpy(out + size + 8, text, length);
		memset(out + size + 8 + length, 0, padded - length);
	}
	ww_Free(vm->context, text);
	return size + 8 + padded;
}

uint32_t wwWorld_GetScriptValues(
	wwContext* context, wwWorldId world, uint32_t thread, uint32_t frame, uint8_t* out, uint32_t capacity)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwScriptVM* vm = w != NULL ? ww_DebugVM(w) : NULL;
	if (vm == NULL)
		return 0;
	uint32_t size = 0;
	if (frame == UINT32_MAX)
	{
		for (uint32_t i = 0; i < vm->program->globalCount; ++i)
			size = ww_PutValue(vm, vm->globals[i], out, capacity, size);
		return size;
	}
	const wwScriptThread* t = ww_ThreadById(vm, thread);
	if (t == NULL || frame >= t->frameCount)
		return 0;
	const wwScriptFrame* fr = t->frames + t->frameCount - 1 - frame;
	uint32_t locals = vm->program->functions[fr->function].localCount;
	for (uint32_t i = 0; i < locals; ++i)
		size = ww_PutValue(vm, t->stack[fr->base + i], out, capacity, size);
	return size;
}
