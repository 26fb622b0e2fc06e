// Wrightwood core: level scripts (docs/scripting.md). The compiler is TypeScript
// (web/src/script/); it writes bytecode into the compiled level blob's script
// section (docs/compiled-level.md), which the loader validates (script_load.c) and
// the world's script part runs (script_vm.c).
//
// This header is the one table of the bytecode: opcodes and built-ins. The TypeScript
// code generator gets their numbers from it (scripts/gen_abi.c prints them into
// web/src/script/opcodes.generated.ts), so the two never drift.
#pragma once

#include "ww/base.h"
#include "ww/world.h"

/// Section magic "WWSC" and version of the script section: 1, or 2 with an edge table
/// (the header's last word is its edge count; edge handlers name its entries), or 3:
/// version 2 and, at the end, the name of each level global (a script edit while the
/// level plays keeps the globals by name: docs/scripting.md "Editing while it plays").
#define WW_SCRIPT_VERSION 1
#define WW_SCRIPT_VERSION_EDGES 2
#define WW_SCRIPT_VERSION_GLOBALS 3
/// Limits checked by the loader.
#define WW_SCRIPT_MAX_CONSTANTS 65536
#define WW_SCRIPT_MAX_FUNCTIONS 65536
#define WW_SCRIPT_MAX_HANDLERS 65536
#define WW_SCRIPT_MAX_GLOBALS 65536
#define WW_SCRIPT_MAX_EVENTS 65536
#define WW_SCRIPT_MAX_EDGES 65536
/// How far ahead the player reaches when it uses an edge, map units (Doom's USERANGE).
#define WW_SCRIPT_USE_RANGE 64.0
#define WW_SCRIPT_MAX_CODE (1u << 22)
/// A function's code is at most this many instructions (jump targets are 16 bits).
#define WW_SCRIPT_MAX_FUNCTION_CODE 65535
/// Locals (parameters included) of one function; slots are 8 bits.
#define WW_SCRIPT_MAX_LOCALS 255
/// Deepest operand stack of one function frame, computed by the loader.
#define WW_SCRIPT_MAX_STACK 1024
/// Deepest call chain of one thread (a runtime error past it).
#define WW_SCRIPT_MAX_FRAMES 200
/// Arguments of a handler or a raised event.
#define WW_SCRIPT_MAX_ARGS 8
/// Instructions one thread may run in one tick before it is stopped as a runaway.
/// Instructions all threads together may run in one tick; past it the rest wait a tick.
/// (The benchmark builds, WW_SCRIPT_BENCH, have none: a program runs to its end.)
#ifdef WW_SCRIPT_BENCH
#define WW_SCRIPT_THREAD_BUDGET 4000000000u
#define WW_SCRIPT_TICK_BUDGET 4000000000u
#else
#define WW_SCRIPT_THREAD_BUDGET 100000
#define WW_SCRIPT_TICK_BUDGET 2000000
#endif
/// What work inside an instruction costs against both budgets, in instructions: every
/// WW_SCRIPT_WORK_BYTES bytes copied or formatted, a new list's values / 4, and a started
/// thread WW_SCRIPT_THREAD_COST plus its stack's values / 4. So a few instructions cannot
/// make a tick slow (a spawn chain, a long string copied again and again).
#define WW_SCRIPT_WORK_BYTES 16u
#define WW_SCRIPT_THREAD_COST 512u
/// Bytes the script part of one world may hold (threads, stacks, strings, lists).
#define WW_SCRIPT_MEMORY_CAP (16u << 20)
/// Threads alive at once in one world.
#define WW_SCRIPT_MAX_THREADS 65536

/// Instruction word: bits 0-7 opcode, bits 8-31 operand A (24 bits), or for the
/// two-operand forms bits 8-15 A8 and bits 16-31 B16.
#define WW_OP(word) ((word) & 0xffu)
#define WW_OP_A(word) ((word) >> 8)
#define WW_OP_A8(word) (((word) >> 8) & 0xffu)
#define WW_OP_B16(word) ((word) >> 16)

/// Operand kinds (what the loader checks in A):
///  NONE   A is 0
///  CONST  A < constant count (a number)      CSTR  A < constant count (a string)
///  INT    A is a signed 24-bit integer       LOCAL A < the function's locals
///  GLOBAL A < global count                   JUMP  A < the function's code length
///  FUNC   A < function count                 COUNT A <= WW_SCRIPT_MAX_STACK
///  EVENT  A < event count                    SURF  A is 0 (floor) or 1 (ceiling)
///  BUILTIN A8 = argument count (in the built-in's range), B16 < built-in count
///  FORLOOP A8 = local slot (slot + 1 also a local), B16 = jump target
///  CALLV  A = argument count <= WW_SCRIPT_MAX_ARGS
///  RAISE  A8 = argument count <= WW_SCRIPT_MAX_ARGS, B16 = event
/// pops/pushes: operand stack effect; -1 pops: computed from the operand (see loader).
// X(name, operand, pops, pushes, what it does)
#define WW_SCRIPT_OPS(X)                                                                                                         \
	X(NOP, NONE, 0, 0, "nothing")                                                                                                \
	X(PUSH_NONE, NONE, 0, 1, "push none")                                                                                        \
	X(PUSH_TRUE, NONE, 0, 1, "push true")                                                                                        \
	X(PUSH_FALSE, NONE, 0, 1, "push false")                                                                                      \
	X(PUSH_INT, INT, 0, 1, "push the number A")                                                                                  \
	X(PUSH_CONST, CONST, 0, 1, "push constant A (a number)")                                                                     \
	X(PUSH_STRING, CSTR, 0, 1, "push constant A (a string)")                                                                     \
	X(PUSH_SECTOR, COUNT24, 0, 1, "push a reference to sector A (checked against the level)")                                    \
	X(PUSH_UNIT, COUNT24, 0, 1, "push a reference to the unit in world slot A (none when the slot is empty)")                    \
	X(PUSH_PLAYER, NONE, 0, 1, "push the player reference")                                                                      \
	X(PUSH_FUNC, FUNC, 0, 1, "push function A as a value")                                                                       \
	X(POP, NONE, 1, 0, "drop the top value")                                                                                     \
	X(DUP, NONE, 1, 2, "duplicate the top value")                                                                                \
	X(LOAD_LOCAL, LOCAL, 0, 1, "push local A")                                                                                   \
	X(STORE_LOCAL, LOCAL, 1, 0, "pop into local A")                                                                              \
	X(LOAD_GLOBAL, GLOBAL, 0, 1, "push global A")                                                                                \
	X(STORE_GLOBAL, GLOBAL, 1, 0, "pop into global A")                                                                           \
	X(ADD, NONE, 2, 1, "a + b (numbers; a string on either side joins them as text)")                                            \
	X(SUB, NONE, 2, 1, "a - b")                                                                                                  \
	X(MUL, NONE, 2, 1, "a * b")                                                                                                  \
	X(DIV, NONE, 2, 1, "a / b")                                                                                                  \
	X(MOD, NONE, 2, 1, "a % b (floored, like Lua)")                                                                              \
	X(NEG, NONE, 1, 1, "-a")                                                                                                     \
	X(NOT, NONE, 1, 1, "not a (none and false are false, everything else true)")                                                 \
	X(EQ, NONE, 2, 1, "a == b (numbers, booleans and strings by value, references by identity)")                                 \
	X(NE, NONE, 2, 1, "a != b")                                                                                                  \
	X(LT, NONE, 2, 1, "a < b (numbers or strings)")                                                                              \
	X(LE, NONE, 2, 1, "a <= b")                                                                                                  \
	X(GT, NONE, 2, 1, "a > b")                                                                                                   \
	X(GE, NONE, 2, 1, "a >= b")                                                                                                  \
	X(JUMP, JUMP, 0, 0, "go to A")                                                                                               \
	X(JUMP_IF_FALSE, JUMP, 1, 0, "pop; go to A when it is false")                                                                \
	X(JUMP_IF_TRUE, JUMP, 1, 0, "pop; go to A when it is true")                                                                  \
	X(FOR_LOOP, FORLOOP, 0, 0, "local A8 += 1; go to B16 while local A8 < local A8+1")                                           \
	X(FOR_PREP, FORLOOP, 0, 0, "go to B16 unless local A8 < local A8+1 (both numbers)")                                          \
	X(MAKE_LIST, COUNT, -1, 1, "pop A values into a new list (first pushed first)")                                              \
	X(INDEX, NONE, 2, 1, "list[i] (i from 0)")                                                                                   \
	X(STORE_INDEX, NONE, 3, 0, "list[i] = v (stack: list, i, v)")                                                                \
	X(CALL, FUNC, -1, 1, "call function A with its parameter count of arguments; push its result")                               \
	X(CALL_VALUE, CALLV, -1, 1, "call the function value under A arguments; push its result")                                    \
	X(CALL_BUILTIN, BUILTIN, -1, 1, "call built-in B16 with A8 arguments; push its result")                                      \
	X(RETURN, NONE, 1, 0, "return the top value to the caller (ends the thread in its first frame)")                             \
	X(SPAWN, FUNC, -1, 1, "start function A as a new thread with its parameter count of arguments; push none")                   \
	X(RAISE, RAISE, -1, 1, "raise event B16 with A8 arguments: start its handlers, wake its waiters; push none")                 \
	X(WAIT_TICKS, NONE, 1, 0, "pop n; sleep for n ticks (rounded up, at least 1)")                                               \
	X(WAIT_SECONDS, NONE, 1, 0, "pop s; sleep for s seconds of world time (rounded up to ticks, at least 1)")                    \
	X(WAIT_EVENT, EVENT, 0, 0, "sleep until event A is raised")                                                                  \
	X(WAIT_MOVER, SURF, 1, 0, "pop a sector; sleep until its floor (A 0) or ceiling (A 1) stops moving")                         \
	X(WAIT_ARRIVE, NONE, 1, 0, "pop a unit; sleep until it reaches its goal or gives up")                                        \
	X(ITER_LEN, NONE, 1, 1, "replace a list by its length (for x in list)")                                                      \
	X(ADD_INT, INT, 1, 1, "a + A (A a signed 24-bit integer; a string a joins A as text)")                                       \
	X(SUB_INT, INT, 1, 1, "a - A")                                                                                               \
	X(MUL_INT, INT, 1, 1, "a * A")                                                                                               \
	X(MOD_INT, INT, 1, 1, "a % A (floored)")                                                                                     \
	X(LT_INT, INT, 1, 1, "a < A")                                                                                                \
	X(LE_INT, INT, 1, 1, "a <= A")                                                                                               \
	X(GT_INT, INT, 1, 1, "a > A")                                                                                                \
	X(GE_INT, INT, 1, 1, "a >= A")                                                                                               \
	X(ADD_LOCAL, LOCAL, 1, 0, "pop v; local A = local A + v (x += v)")                                                           \
	X(SUB_LOCAL, LOCAL, 1, 0, "pop v; local A = local A - v (x -= v)")

/// Built-ins: X(name, id, min args, max args, doc). Ids are fixed (the bytecode names them).
#define WW_SCRIPT_BUILTINS(X)                                                                                                    \
	X(print, 0, 0, 8, "print(values...): writes them, space-separated, to the log")                                              \
	X(random, 1, 0, 2, "random(): a number in [0, 1); random(n): an integer in [0, n); random(a, b): in [a, b]")                 \
	X(move, 2, 3, 3, "move(unit, x, y): order the unit to go to (x, y)")                                                         \
	X(stop, 3, 1, 1, "stop(unit): the unit decelerates and stays")                                                               \
	X(hold, 4, 1, 1, "hold(unit): the unit stops and cannot be pushed")                                                          \
	X(move_floor, 5, 3, 3, "move_floor(sector or list, height, speed): move floors (map units, units per second)")               \
	X(move_ceiling, 6, 3, 3, "move_ceiling(sector or list, height, speed): move ceilings")                                       \
	X(len, 7, 1, 1, "len(list or string): its length")                                                                           \
	X(push, 8, 2, 2, "push(list, value): appends the value")                                                                     \
	X(join, 9, 1, 2, "join(list, separator = \"\"): the values as one string")                                                   \
	X(floor, 10, 1, 1, "floor(x): the largest integer <= x")                                                                     \
	X(abs, 11, 1, 1, "abs(x)")                                                                                                   \
	X(is_player, 12, 1, 1, "is_player(who): true for the player reference")                                                      \
	X(tick, 13, 0, 0, "tick(): the world's tick number")                                                                         \
	X(str, 14, 1, 1, "str(x): x as text")                                                                                        \
	X(floor_height, 15, 1, 1, "floor_height(sector): the height of its floor now (moved by a mover or the level's)")             \
	X(ceiling_height, 16, 1, 1, "ceiling_height(sector): the height of its ceiling now")                                         \
	X(patrol, 17, 2, 3,                                                                                                          \
		"patrol(unit, [[x, y], ...], mode = \"loop\"): walk the points in turn, for ever (mode \"back\": there and back)")       \
	X(spawn_unit, 18, 2, 3,                                                                                                      \
		"spawn_unit(x, y, like = none): a new unit at (x, y), sized as unit `like`; none when the spot is taken")                \
	X(remove_unit, 19, 1, 1, "remove_unit(unit): takes the unit out of the world; true when it was there")                       \
	X(set_light, 20, 2, 3, "set_light(sector or list, level, seconds = 0): light 0..255, fading over the seconds")               \
	X(light, 21, 1, 1, "light(sector): its light level now (set by a script, else the level's)")                                 \
	X(play, 22, 2, 2, "play(unit, \"move\"): the unit plays a move of the level's library (its character does)")                 \
	X(distance, 23, 2, 2, "distance(a, b): map units between two units or a unit and the player; none when one is gone")

typedef enum wwScriptOp
{
#define WW_X(name, operand, pops, pushes, doc) WW_OP_##name,
	WW_SCRIPT_OPS(WW_X)
#undef WW_X
	WW_OP_COUNT
} wwScriptOp;

typedef enum wwScriptBuiltin
{
#define WW_X(name, id, minArgs, maxArgs, doc) WW_BUILTIN_##name = id,
	WW_SCRIPT_BUILTINS(WW_X)
#undef WW_X
	WW_BUILTIN_COUNT
} wwScriptBuiltin;

/// Handler kinds (the event a handler wakes on) in the section's handler table.
typedef enum wwScriptHandlerKind
{
	WW_HANDLER_START = 0, ///< level start (the first tick); arg 0
	WW_HANDLER_ENTER = 1, ///< something enters sector arg
	WW_HANDLER_LEAVE = 2, ///< something leaves sector arg
	WW_HANDLER_TIMER = 3, ///< every arg ticks (arg >= 1), first at tick arg
	WW_HANDLER_EVENT = 4, ///< custom event arg was raised
	WW_HANDLER_USE = 5, ///< the player uses edge arg (an entry of the edge table)
	WW_HANDLER_CROSS = 6, ///< something crosses edge arg (an entry of the edge table)
	WW_HANDLER_ARRIVE = 7, ///< a unit reaches the goal of its order: unit slot arg - 1, any unit when arg is 0
	WW_HANDLER_FAIL = 8, ///< a unit finds no path to its goal (gives up): as ARRIVE
	WW_HANDLER_HIT = 9, ///< a move's strike lands (ww_ScriptHit); arg 0; (attacker, target)
	WW_HANDLER_KIND_COUNT
} wwScriptHandlerKind;

/// Units a script may have spawned alive at once in one world (spawn_unit returns none past
/// it), and the wwUnitDef.userTag they get (a host tells them from its own units by it).
#define WW_SCRIPT_MAX_SPAWNED 4096
#define WW_SCRIPT_SPAWNED_TAG 0xffffffffu

/// Handler flags (who may trigger an enter/leave handler).
#define WW_HANDLER_WHO_PLAYER 1u
#define WW_HANDLER_WHO_UNIT 2u

/// Value types (in snapshots, docs/scripting.md "Values").
typedef enum wwScriptType
{
	WW_VALUE_NONE = 0,
	WW_VALUE_BOOL = 1,
	WW_VALUE_NUMBER = 2,
	WW_VALUE_STRING = 3,
	WW_VALUE_LIST = 4,
	WW_VALUE_SECTOR = 5,
	WW_VALUE_UNIT = 6,
	WW_VALUE_PLAYER = 7,
	WW_VALUE_FUNCTION = 8,
} wwScriptType;

/// The script log of a world since it was last cleared: records of u32 tick, u32 kind
/// (0 print, 1 runtime error), u32 line (0 unknown), u32 byte length, then the UTF-8
/// text padded with zeros to a multiple of 4. *size gets the byte count (0: empty or no
/// scripts). Valid until the world steps or the log is cleared. At most 256 KiB is kept
/// between clears; *dropped gets the number of records that did not fit.
const uint8_t* wwWorld_GetScriptLog(const wwContext* context, wwWorldId world, uint32_t* size, uint32_t* dropped);
void wwWorld_ClearScriptLog(wwContext* context, wwWorldId world);

/// Counters of a world's scripts (all 0 without scripts).
typedef struct wwScriptStats
{
	uint32_t threads; ///< live threads
	uint32_t waiting; ///< of which waiting (ticks, event, mover, arrival)
	uint32_t bytes; ///< script memory in use (logical bytes, the cap's measure)
	uint32_t handlers, functions, codeWords;
} wwScriptStats;
wwScriptStats wwWorld_GetScriptStats(const wwContext* context, wwWorldId world);

// ---- the debugger (docs/scripting.md "Debugging") ----
// Breakpoints and steps are the host's, not the world's: they feed neither the state
// hash nor snapshots, and a paused world resumed gives the same states as one never
// paused. The rule: a thread reaching a breakpoint pauses before that instruction, in
// the middle of the tick (scripts run last in a tick, so everything else in it is done);
// the world is frozen until the host resumes, which runs the rest of that tick.

/// How a paused world goes on. Steps are by source line, in the paused thread.
typedef enum wwScriptResume
{
	WW_RESUME_CONTINUE = 0, ///< until the next breakpoint
	WW_RESUME_STEP_IN = 1, ///< to the next line the thread starts, in this function or one it calls
	WW_RESUME_STEP_OVER = 2, ///< to the next line the thread starts in this function or its callers
	WW_RESUME_STEP_OUT = 3, ///< until the thread is back in the caller of this function
} wwScriptResume;

/// Why a world is paused.
typedef enum wwScriptPauseReason
{
	WW_PAUSE_NONE = 0,
	WW_PAUSE_BREAKPOINT = 1,
	WW_PAUSE_STEP = 2,
} wwScriptPauseReason;

/// Sets the world's breakpoints (replacing the previous ones): instruction indices into
/// the program of the world's level (the compiler's per-instruction line table says which
/// instructions start a line; docs/compiled-level.md). false (nothing set) when the level
/// has no scripts or an index is out of its code.
bool wwWorld_SetScriptBreakpoints(wwContext* context, wwWorldId world, const uint32_t* instructions, uint32_t count);

/// Pauses the world at the next source line any thread starts (the debugger's Pause),
/// on this tick or a later one; false when the level has no scripts or it is paused.
bool wwWorld_PauseScripts(wwContext* context, wwWorldId world);

/// Where a world is paused (reason WW_PAUSE_NONE: it is not).
typedef struct wwScriptPause
{
	uint32_t reason; ///< wwScriptPauseReason
	uint32_t thread; ///< the paused thread's id
	uint32_t instruction; ///< index of the instruction it runs next
	uint32_t line; ///< its source line
} wwScriptPause;
wwScriptPause wwWorld_GetScriptPause(const wwContext* context, wwWorldId world);

/// Goes on from a pause: the rest of the paused tick, until it ends or pauses again
/// (returns true then). A step whose thread waits goes on when it wakes, on a later tick.
bool wwWorld_ResumeScripts(wwContext* context, wwWorldId world, wwScriptResume how);

/// One live thread (slot order) as the debugger shows it.
typedef struct wwScriptThreadInfo
{
	uint32_t id;
	uint32_t state; ///< 1 ready, 2 waiting for ticks, 3 for an event, 4 for a mover, 5 for a unit to arrive
	uint32_t waitArg; ///< ticks: the tick it wakes at; event: its index; mover: sector << 1 | surface (1 ceiling); unit: handle
	uint32_t handler; ///< the handler that started it, UINT32_MAX when spawned
	uint32_t parent; ///< the id of the thread that spawned it, 0 none
	uint32_t startTick;
	uint32_t frames; ///< call depth
	uint32_t function; ///< the function of its top frame
	uint32_t line; ///< the line its top frame is at (of the next instruction)
} wwScriptThreadInfo;
uint32_t wwWorld_GetScriptThreads(const wwContext* context, wwWorldId world, wwScriptThreadInfo* out, uint32_t capacity);

/// A thread's call stack, top frame first: per frame its function, the instruction
/// (index into the program's code) it runs next, and that instruction's line.
typedef struct wwScriptFrameInfo
{
	uint32_t function, instruction, line, localCount;
} wwScriptFrameInfo;
uint32_t wwWorld_GetScriptFrames(
	const wwContext* context, wwWorldId world, uint32_t thread, wwScriptFrameInfo* out, uint32_t capacity);

/// The values of a frame's locals (frame 0 the top of thread `thread`), or of the level
/// globals (frame UINT32_MAX), as records: u32 type (wwScriptType), u32 byte length, the
/// UTF-8 text as print writes it padded to 4 bytes. Returns the byte size, written to out
/// only when capacity is enough; 0 for a bad thread or frame.
uint32_t wwWorld_GetScriptValues(
	wwContext* context, wwWorldId world, uint32_t thread, uint32_t frame, uint8_t* out, uint32_t capacity);
