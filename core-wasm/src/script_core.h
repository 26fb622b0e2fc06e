// Private declarations of the script loader (script_load.c) and VM (script_vm.c,
// script_state.c). The bytecode's table is the public include/ww/script.h.
#pragma once

#include "core.h"
#include "ww/script.h"

// ---- the loaded program (script_load.c) ----

typedef struct wwScriptConstant
{
	uint32_t isString;
	uint32_t length; // strings: bytes
	double number;
	const char* chars; // strings: into the program's copy of the section (not NUL-terminated)
} wwScriptConstant;

typedef struct wwScriptFunction
{
	uint32_t codeStart, codeCount;
	uint32_t paramCount, localCount;
	uint32_t maxStack; // computed by the loader
	uint32_t name, file; // string constants
} wwScriptFunction;

typedef struct wwScriptHandler
{
	uint32_t kind; // wwScriptHandlerKind
	int32_t arg;
	uint32_t function;
	uint32_t flags;
	uint32_t description; // string constant
} wwScriptHandler;

// An edge the handlers name (a document edge record, a Doom linedef): its two vertices,
// read where the level has them now (a vertex patch moves them), and the compiled place
// of an end no loop of the level uses (a Doom trigger line across a room; 0 otherwise).
typedef struct wwScriptEdge
{
	uint32_t a, b; // level vertices
	int32_t ax, ay, bx, by; // map units, as compiled
} wwScriptEdge;

typedef struct wwScriptProgram
{
	uint8_t* bytes; // a copy of the section
	uint32_t size;
	uint64_t hash; // FNV-1a of the bytes (a snapshot names the program it ran)
	uint32_t constantCount, eventCount, functionCount, handlerCount, globalCount, codeCount, edgeCount;
	int32_t init;
	wwScriptConstant* constants;
	uint32_t* events; // string constant of each event's name
	wwScriptFunction* functions;
	wwScriptHandler* handlers;
	wwScriptEdge* edges; // the edge table (version 2 sections)
	uint32_t* code;
	uint32_t* fast; // the code the VM runs: `code` with superinstructions (script_fuse.c)
	uint32_t* lines;
	uint32_t* globalNames; // string constant of each level global's name (version 3), else NULL
	int32_t* depths; // operand stack depth before each instruction (-1: unreachable), from the loader
	size_t heapBytes;
} wwScriptProgram;

// Checks a script section (docs/compiled-level.md "Scripts"); sectorCount bounds
// sector references, base is the section's offset in the blob (for messages).
wwLoadError ww_ScriptValidate(wwContext* context, const uint8_t* bytes, uint32_t size, uint32_t sectorCount, uint32_t vertexCount,
	uint32_t base, wwLoadResult* result);
// Builds the program from a validated section (NULL when out of memory).
wwScriptProgram* ww_ScriptLoad(
	wwContext* context, const uint8_t* bytes, uint32_t size, uint32_t sectorCount, uint32_t vertexCount);
void ww_ScriptFree(wwContext* context, wwScriptProgram* program);

// ---- superinstructions (script_fuse.c) ----

// After validation the loader copies the code into `fast` and, where one of these
// sequences of instructions starts, writes the superinstruction's number into that
// instruction's opcode byte (its operand bits, and every other word, stay as they were).
// The VM runs such a word as the whole sequence: one dispatch instead of two or three,
// its operands read from the words that follow. A jump into the middle still finds the
// plain instructions there. A superinstruction whose fast path does not apply (a value
// of another type, less budget left than its length, the debugger stepping) runs its
// first instruction as usual instead, so results, errors, budgets and pauses are the
// plain instructions' exactly. Not part of the bytecode format: never in a level blob.
// X(name, length, first, second, third)
#define WW_SCRIPT_FUSED_OPS(X)                                                                                                   \
	X(LOCAL_LT_INT_JUMP, 3, LOAD_LOCAL, LT_INT, JUMP_IF_FALSE)                                                                   \
	X(LOCAL_LE_INT_JUMP, 3, LOAD_LOCAL, LE_INT, JUMP_IF_FALSE)                                                                   \
	X(LOCAL_GT_INT_JUMP, 3, LOAD_LOCAL, GT_INT, JUMP_IF_FALSE)                                                                   \
	X(LOCAL_GE_INT_JUMP, 3, LOAD_LOCAL, GE_INT, JUMP_IF_FALSE)                                                                   \
	X(LOCAL2_ADD, 3, LOAD_LOCAL, LOAD_LOCAL, ADD)                                                                                \
	X(LOCAL2_SUB, 3, LOAD_LOCAL, LOAD_LOCAL, SUB)                                                                                \
	X(LOCAL2_MUL, 3, LOAD_LOCAL, LOAD_LOCAL, MUL)                                                                                \
	X(LOCAL2_DIV, 3, LOAD_LOCAL, LOAD_LOCAL, DIV)                                                                                \
	X(LOCAL2_INDEX, 3, LOAD_LOCAL, LOAD_LOCAL, INDEX)                                                                            \
	X(LOCAL_ADD_INT, 2, LOAD_LOCAL, ADD_INT, NOP)                                                                                \
	X(LOCAL_SUB_INT, 2, LOAD_LOCAL, SUB_INT, NOP)                                                                                \
	X(LOCAL_MUL_INT, 2, LOAD_LOCAL, MUL_INT, NOP)                                                                                \
	X(LOCAL_MOD_INT, 2, LOAD_LOCAL, MOD_INT, NOP)                                                                                \
	X(LOCAL_JUMP, 2, LOAD_LOCAL, JUMP_IF_FALSE, NOP)                                                                             \
	X(LOCAL_RETURN, 2, LOAD_LOCAL, RETURN, NOP)                                                                                  \
	X(LOCAL_STORE, 2, LOAD_LOCAL, STORE_LOCAL, NOP)                                                                              \
	X(LOCAL_ADD_LOCAL, 2, LOAD_LOCAL, ADD_LOCAL, NOP)                                                                            \
	X(LOCAL2, 2, LOAD_LOCAL, LOAD_LOCAL, NOP)                                                                                    \
	X(INT_STORE, 2, PUSH_INT, STORE_LOCAL, NOP)                                                                                  \
	X(INT_ADD_LOCAL, 2, PUSH_INT, ADD_LOCAL, NOP)                                                                                \
	X(INT_SUB_LOCAL, 2, PUSH_INT, SUB_LOCAL, NOP)                                                                                \
	X(INT_DIV, 2, PUSH_INT, DIV, NOP)                                                                                            \
	X(LT_INT_JUMP, 2, LT_INT, JUMP_IF_FALSE, NOP)                                                                                \
	X(LE_INT_JUMP, 2, LE_INT, JUMP_IF_FALSE, NOP)                                                                                \
	X(GT_INT_JUMP, 2, GT_INT, JUMP_IF_FALSE, NOP)                                                                                \
	X(GE_INT_JUMP, 2, GE_INT, JUMP_IF_FALSE, NOP)                                                                                \
	X(LT_JUMP, 2, LT, JUMP_IF_FALSE, NOP)                                                                                        \
	X(LE_JUMP, 2, LE, JUMP_IF_FALSE, NOP)                                                                                        \
	X(GT_JUMP, 2, GT, JUMP_IF_FALSE, NOP)                                                                                        \
	X(GE_JUMP, 2, GE, JUMP_IF_FALSE, NOP)                                                                                        \
	X(EQ_JUMP, 2, EQ, JUMP_IF_FALSE, NOP)                                                                                        \
	X(NE_JUMP, 2, NE, JUMP_IF_FALSE, NOP)                                                                                        \
	X(STORE_LOOP, 2, STORE_LOCAL, FOR_LOOP, NOP)                                                                                 \
	X(ADD_LOCAL_LOOP, 2, ADD_LOCAL, FOR_LOOP, NOP)

// Numbered after the bytecode's opcodes (the opcode byte has room: 256).
typedef enum wwScriptFusedOp
{
	WW_FOP_BEFORE_FIRST = WW_OP_COUNT - 1,
#define WW_X(name, length, first, second, third) WW_FOP_##name,
	WW_SCRIPT_FUSED_OPS(WW_X)
#undef WW_X
	WW_FOP_END
} wwScriptFusedOp;

// Fills p->fast from p->code (false: out of memory).
bool ww_ScriptFuse(wwContext* context, wwScriptProgram* p);

// ---- the VM (script_vm.c) ----

typedef struct wwValue
{
	uint32_t type; // wwScriptType
	uint32_t ref; // string: object slot + 1, or constant | WW_CONST_STRING; list/unit/sector/function: id
	double number; // number and bool
} wwValue;

#define WW_CONST_STRING 0x80000000u

typedef enum wwThreadState
{
	WW_THREAD_FREE = 0,
	WW_THREAD_READY = 1,
	WW_THREAD_WAIT_TICKS = 2,
	WW_THREAD_WAIT_EVENT = 3,
	WW_THREAD_WAIT_MOVER = 4,
	WW_THREAD_WAIT_ARRIVE = 5,
} wwThreadState;

typedef struct wwScriptFrame
{
	uint32_t function;
	uint32_t pc;
	uint32_t base; // stack index of local 0
} wwScriptFrame;

typedef struct wwScriptThread
{
	uint32_t state; // wwThreadState
	uint32_t id; // serial number, from 1
	uint32_t handler; // the handler that started it, or UINT32_MAX (spawned)
	uint32_t parent; // the id of the thread that spawned it, 0 none
	uint32_t startTick;
	uint32_t waitArg; // event, sector << 1 | surface, unit handle
	uint32_t next; // link in the ready queue or a wait list (slot + 1, 0 end)
	uint32_t budgetTick, budgetUsed;
	uint32_t frameCount, frameCapacity;
	uint32_t stackCount, stackCapacity;
	wwScriptFrame* frames;
	wwValue* stack;
} wwScriptThread;

typedef struct wwScriptObject
{
	uint32_t type; // 0 free, WW_VALUE_STRING, WW_VALUE_LIST
	uint32_t length, capacity;
	uint32_t mark; // 1 reached in the current collection
	char* chars; // strings
	wwValue* items; // lists
	uint32_t nextFree; // free objects: slot + 1 of the next free one
} wwScriptObject;

typedef struct wwTimer
{
	uint32_t tick;
	uint32_t seq; // ties: first scheduled first
	uint32_t who; // thread slot, or WW_TIMER_HANDLER | handler
} wwTimer;

#define WW_TIMER_HANDLER 0x80000000u

typedef struct wwWaitList
{
	uint32_t head, tail; // thread slot + 1, 0 empty
} wwWaitList;

typedef struct wwSeen
{
	uint32_t generation; // of the unit seen in this slot (0 never seen)
	int32_t sector;
	double x, y; // where it was seen (state only in a program with cross handlers)
	uint32_t goal; // WW_SEEN_* of its order (state only in a program with arrive or fail handlers)
} wwSeen;

// Pairs of units whose characters touch, remembered from one tick to the next.
#define WW_SCRIPT_HIT_PAIRS 64

// What a unit's order had come to when last seen: an arrive or fail handler wakes when it
// becomes REACHED or FAILED.
#define WW_SEEN_BUSY 0u
#define WW_SEEN_REACHED 1u
#define WW_SEEN_FAILED 2u

struct wwWorld;

typedef struct wwScriptVM
{
	wwContext* context;
	wwScriptProgram* program;
	uint32_t started;
	uint32_t tick;
	uint32_t nextThreadId;
	uint32_t timerSeq;
	// Threads and the ready queue.
	wwScriptThread* threads;
	uint32_t threadCapacity, threadFree, threadCount;
	wwWaitList ready;
	wwWaitList* eventWaits; // per event
	wwWaitList moverWaits, arriveWaits;
	wwTimer* timers; // a binary min-heap on (tick, seq)
	uint32_t timerCount, timerCapacity;
	wwValue* globals;
	wwScriptObject* objects;
	uint32_t objectCapacity, objectFree;
	// The units and the player as last seen (for enter and leave).
	wwSeen* seen;
	uint32_t seenCapacity;
	wwSeen playerSeen;
	// Handlers by sector (enter and leave) and by event: CSR arrays of handler indices.
	uint32_t* sectorHandlerStart;
	uint32_t* sectorHandlers;
	uint32_t* eventHandlerStart;
	uint32_t* eventHandlers;
	uint32_t sectorCount;
	uint32_t hasPlaceHandlers;
	// Handlers by edge-table entry (use and cross), CSR; which entries have each kind.
	uint32_t* edgeHandlerStart;
	uint32_t* edgeHandlers;
	uint8_t* edgeKinds; // per edge: bit 0 use, bit 1 cross
	wwScriptEdge* edgeNow; // the edges where the level has their vertices this tick (scratch)
	uint32_t hasCrossHandlers;
	// Hit handlers and the arrive and fail handlers for any unit (handler indices in program
	// order); the arrive and fail handlers of one unit by its slot (CSR, slots below
	// goalSlotCount), so an arrival costs its own handlers only.
	uint32_t* unitHandlers;
	uint32_t unitHandlerCount;
	uint32_t* goalHandlerStart;
	uint32_t* goalHandlers;
	uint32_t goalSlotCount;
	uint32_t hasGoalHandlers; // some are arrive or fail handlers: units' goals are watched
	uint32_t hasHitHandlers;
	// The (attacker, victim) unit slots whose characters touched in the last tick: a hit
	// handler wakes when a pair begins to touch (state only in a program with hit handlers).
	uint32_t hitPairs[2 * WW_SCRIPT_HIT_PAIRS];
	uint32_t hitPairCount;
	// Memory: logical bytes (the same natively and in wasm), the cap, the collector's trigger.
	uint64_t bytes;
	uint64_t gcThreshold;
	// The log since the host last cleared it: records of u32 tick, kind, line, length, then
	// the UTF-8 text padded to 4 bytes.
	uint8_t* log;
	uint32_t logSize, logCapacity, logDropped;
	uint32_t tickBudgetLeft;
	// Work done inside one instruction or event (bytes copied, threads started), in
	// instructions, charged to the running thread and the tick (ww_ChargeWork); always 0
	// between ticks, so neither snapshotted nor hashed.
	uint64_t work;
	// The debugger's state while this VM runs a tick (script_debug.c): the world's, when it
	// names this program; NULL otherwise. Not state: never hashed or snapshotted.
	struct wwScriptDebug* debug;
	uint32_t paused; // the debugger paused a thread mid-tick (not state: a restored VM is not)
} wwScriptVM;

wwScriptVM* ww_ScriptCreate(
	wwContext* context, const uint8_t* section, uint32_t size, uint32_t sectorCount, uint32_t vertexCount);
void ww_ScriptDestroy(wwScriptVM* vm);
// One tick, after the units and the player moved.
void ww_ScriptStep(wwScriptVM* vm, struct wwWorld* world);
uint64_t ww_ScriptHash(const wwScriptVM* vm, uint64_t h);

// Allocation through the VM's cap (false: over the cap or out of memory).
void* ww_ScriptAlloc(wwScriptVM* vm, size_t logicalBytes, size_t size);
void ww_ScriptRelease(wwScriptVM* vm, void* p, size_t logicalBytes);
bool ww_ScriptGrow(wwScriptVM* vm, void** array, uint32_t* capacity, uint32_t needed, size_t size);

// A move's strike landed (the move editor's characters, when units play moves): starts the
// `on hit` handlers with (attacker, target), each a unit value or the player.
void ww_ScriptHit(wwScriptVM* vm, wwValue attacker, wwValue target);
// What a unit's state says of its order (WW_SEEN_*).
uint32_t ww_SeenGoal(uint32_t unitState);

// Runs the ready threads until none is left, the tick's budget is spent or the debugger
// pauses one (the rest of a tick; ww_ScriptStep ends with it).
void ww_ScriptRunReady(wwScriptVM* vm, struct wwWorld* world);
// A value as the log would print it (malloc'd by the context, *length bytes, NUL after);
// NULL out of memory. Costs no budget: the debugger calls it between instructions.
char* ww_ScriptValueText(wwScriptVM* vm, wwValue v, uint32_t* length);

// ---- the debugger (script_debug.c): breakpoints and steps, outside the world's state ----

typedef struct wwScriptDebug
{
	uint64_t programHash; // the program the breakpoints are for (instruction indices)
	uint32_t programSize;
	uint32_t codeCount;
	uint8_t* breaks; // per instruction: 1 a breakpoint (set on the first instruction of a line)
	uint32_t breakCount;
	uint32_t stepMode; // wwScriptResume of the last resume (0 continue: no step)
	uint32_t stepThread, stepDepth; // the stepping thread's id and frame count when it began
	uint32_t pausedThread; // thread id
	uint32_t pausedAt; // instruction index
	uint32_t reason; // wwScriptPauseReason
	uint32_t resumeThread; // the paused thread: its next instruction is not checked again
} wwScriptDebug;

// Whether thread t, about to run instruction pc of its top frame, must pause; sets the
// pause's reason. Called only while vm->debug is set.
bool ww_ScriptDebugStop(wwScriptVM* vm, const wwScriptThread* t, uint32_t pc);
// Before each tick: the VM sees the world's debugger state only when it names this
// program and has breakpoints or a step.
void ww_ScriptDebugAttach(struct wwWorld* w, wwScriptVM* vm);

// script_state.c: snapshot and restore of a VM.
// Whether a thread's frames and stack fit the VM's program (the loader's stack depths).
bool ww_ScriptFramesValid(const wwScriptVM* vm, const wwScriptThread* t);
// A script edit while the level plays: a VM for the new section that carries `old`'s
// world over (docs/scripting.md "Editing while it plays"); `old` is destroyed. NULL
// when the new section does not load or memory runs out (`old` is then left as it was).
wwScriptVM* ww_ScriptSwap(
	wwScriptVM* old, struct wwWorld* world, const uint8_t* section, uint32_t size, uint32_t sectorCount, uint32_t vertexCount);
size_t ww_ScriptSnapshotSize(const wwScriptVM* vm);
void ww_ScriptSnapshotWrite(const wwScriptVM* vm, uint8_t* out);
// Checks a snapshot section against the program; true and the VM replaced on success.
bool ww_ScriptSnapshotRead(wwScriptVM* vm, const uint8_t* bytes, size_t size);
