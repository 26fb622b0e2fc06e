// Script loader and VM (src/script_*.c): hand-assembled bytecode in the two-rooms
// level. Crafted sections get WW_LOAD_BAD_SCRIPT with a message, never a crash (the
// sanitizer build runs these too); threads wait, wake, fail alone and snapshot.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"
#include "ww/script.h"
#include "ww/world.h"

#include <stdlib.h>
#include <string.h>

#define OP(op, a) ((uint32_t)WW_OP_##op | (uint32_t)(a) << 8)
#define OP2(op, a8, b16) ((uint32_t)WW_OP_##op | (uint32_t)(a8) << 8 | (uint32_t)(b16) << 16)

typedef struct Fn
{
	const uint32_t* code;
	uint32_t count;
	uint16_t params, locals;
} Fn;

typedef struct Handler
{
	uint32_t kind;
	int32_t arg;
	uint32_t function, flags;
} Handler;

static void put32(uint8_t* p, uint32_t* at, uint32_t v)
{
	memcpy(p + *at, &v, 4);
	*at += 4;
}

// Constants: 0 "t" (names), 1 "hello", 2 the number 2.5, 3 "go" (event 0). With edges
// (6 i32 each: vertex a, vertex b, ax, ay, bx, by) the section is version 2 with that edge table.
static uint8_t* buildSectionWithEdges(const Fn* fns, uint32_t fnCount, const Handler* hs, uint32_t hCount, uint32_t globals,
	const int32_t* edges, uint32_t edgeCount, uint32_t* size)
{
	uint32_t code = 0;
	for (uint32_t i = 0; i < fnCount; ++i)
		code += fns[i].count;
	uint8_t* p = calloc(1, 4096 + 8 * code);
	uint32_t at = 0;
	memcpy(p, "WWSC", 4);
	at = 4;
	put32(p, &at, edgeCount > 0 ? WW_SCRIPT_VERSION_EDGES : WW_SCRIPT_VERSION);
	put32(p, &at, 4); // constants
	put32(p, &at, 1); // events
	put32(p, &at, fnCount);
	put32(p, &at, hCount);
	put32(p, &at, globals);
	put32(p, &at, code);
	put32(p, &at, 0xffffffffu); // no init
	put32(p, &at, edgeCount);
	const char* strings[] = { "t", "hello" };
	for (int i = 0; i < 2; ++i)
	{
		uint32_t n = (uint32_t)strlen(strings[i]);
		put32(p, &at, 1);
		put32(p, &at, n);
		memcpy(p + at, strings[i], n);
		at += (n + 3) & ~3u;
	}
	double num = 2.5;
	put32(p, &at, 0);
	memcpy(p + at, &num, 8);
	at += 8;
	put32(p, &at, 1);
	put32(p, &at, 2);
	memcpy(p + at, "go", 2);
	at += 4;
	put32(p, &at, 3); // event 0 is named by constant 3
	uint32_t start = 0;
	for (uint32_t i = 0; i < fnCount; ++i)
	{
		put32(p, &at, start);
		put32(p, &at, fns[i].count);
		uint32_t pl = (uint32_t)fns[i].params | (uint32_t)fns[i].locals << 16;
		put32(p, &at, pl);
		put32(p, &at, 0);
		put32(p, &at, 0);
		put32(p, &at, 0);
		start += fns[i].count;
	}
	for (uint32_t i = 0; i < hCount; ++i)
	{
		put32(p, &at, hs[i].kind);
		put32(p, &at, (uint32_t)hs[i].arg);
		put32(p, &at, hs[i].function);
		put32(p, &at, hs[i].flags);
		put32(p, &at, 0);
	}
	for (uint32_t i = 0; i < 6 * edgeCount; ++i)
		put32(p, &at, (uint32_t)edges[i]);
	for (uint32_t i = 0; i < fnCount; ++i)
		for (uint32_t k = 0; k < fns[i].count; ++k)
			put32(p, &at, fns[i].code[k]);
	for (uint32_t i = 0; i < fnCount; ++i)
		for (uint32_t k = 0; k < fns[i].count; ++k)
			put32(p, &at, k + 1); // line = pc + 1
	*size = at;
	return p;
}

static uint8_t* buildSection(
	const Fn* fns, uint32_t fnCount, const Handler* hs, uint32_t hCount, uint32_t globals, uint32_t* size)
{
	return buildSectionWithEdges(fns, fnCount, hs, hCount, globals, NULL, 0, size);
}

// The two rooms (vertices 0-7; the portal joins 1 (100, 0) and 2 (100, 100)) and a shelf
// sector above the left room's top wall: vertices 8 (20, 120), 9 (80, 120), 10, 11.
static uint8_t* roomsAndShelf(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	int32_t left[8] = { 0, 0, 100, 0, 100, 100, 0, 100 };
	int32_t leftN[4] = { -1, 1, -1, -1 };
	int32_t right[8] = { 100, 0, 200, 0, 200, 100, 100, 100 };
	int32_t rightN[4] = { -1, -1, -1, 0 };
	int32_t shelf[8] = { 20, 120, 80, 120, 80, 160, 20, 160 };
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, left, 4, leftN, NULL);
	wwScene_BeginSector(&b, 16, 128, 200);
	wwScene_AddLoop(&b, right, 4, rightN, NULL);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, shelf, 4, NULL, NULL);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

// A level with a script section (version 2): the two rooms, or with the shelf.
static uint8_t* scriptedLevelOn(const uint8_t* section, uint32_t sectionSize, size_t* size, bool shelf)
{
	size_t base;
	uint8_t* rooms = shelf ? roomsAndShelf(&base) : wwSceneTwoRooms(&base);
	uint8_t* blob = malloc(base + sectionSize);
	memcpy(blob, rooms, base);
	memcpy(blob + base, section, sectionSize);
	free(rooms);
	uint16_t version = 2;
	memcpy(blob + 4, &version, 2);
	uint32_t total = (uint32_t)(base + sectionSize);
	memcpy(blob + 8, &total, 4);
	memcpy(blob + 28, &sectionSize, 4);
	*size = total;
	return blob;
}

static uint8_t* scriptedLevel(const uint8_t* section, uint32_t sectionSize, size_t* size)
{
	return scriptedLevelOn(section, sectionSize, size, false);
}

static wwLoadError loadBytes(const uint8_t* section, uint32_t sectionSize, wwLoadResult* r)
{
	size_t size;
	uint8_t* blob = scriptedLevel(section, sectionSize, &size);
	wwContextDef cd = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cd);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLevelId level = wwCreateLevel(c, &def, r);
	wwDestroyContext(c);
	free(blob);
	(void)level;
	return r->code;
}

static wwLoadError loadSection(const Fn* fns, uint32_t fnCount, const Handler* hs, uint32_t hCount, wwLoadResult* r)
{
	uint32_t sectionSize;
	uint8_t* section = buildSection(fns, fnCount, hs, hCount, 1, &sectionSize);
	wwLoadError e = loadBytes(section, sectionSize, r);
	free(section);
	return e;
}

static const uint32_t RETURN_NONE[] = { OP(PUSH_NONE, 0), OP(RETURN, 0) };

// Each crafted function must be refused with the script error code.
static int craftedBytecode(void)
{
	static const uint32_t badOp[] = { 250, OP(PUSH_NONE, 0), OP(RETURN, 0) };
	static const uint32_t jumpOut[] = { OP(JUMP, 9), OP(PUSH_NONE, 0), OP(RETURN, 0) };
	static const uint32_t underflow[] = { OP(POP, 0), OP(PUSH_NONE, 0), OP(RETURN, 0) };
	static const uint32_t joinMismatch[] = { OP(PUSH_TRUE, 0), OP(JUMP_IF_FALSE, 3), OP(PUSH_NONE, 0), OP(PUSH_NONE, 0),
		OP(RETURN, 0) };
	static const uint32_t fallsOff[] = { OP(PUSH_NONE, 0) };
	static const uint32_t badConst[] = { OP(PUSH_CONST, 1), OP(RETURN, 0) }; // constant 1 is a string
	static const uint32_t badLocal[] = { OP(LOAD_LOCAL, 3), OP(RETURN, 0) };
	static const uint32_t badGlobal[] = { OP(LOAD_GLOBAL, 1), OP(RETURN, 0) };
	static const uint32_t badBuiltin[] = { OP2(CALL_BUILTIN, 0, 99), OP(RETURN, 0) };
	static const uint32_t badArgs[] = { OP2(CALL_BUILTIN, 0, WW_BUILTIN_len), OP(RETURN, 0) };
	static const uint32_t badSector[] = { OP(PUSH_SECTOR, 2), OP(RETURN, 0) };
	static const uint32_t badCall[] = { OP(CALL, 7), OP(RETURN, 0) };
	static const uint32_t badEvent[] = { OP(WAIT_EVENT, 1), OP(PUSH_NONE, 0), OP(RETURN, 0) };
	static const uint32_t deep[] = { OP(PUSH_NONE, 0), OP(JUMP, 0) }; // grows forever: over the stack limit
	const Fn cases[] = {
		{ badOp, 3, 0, 0 },
		{ jumpOut, 3, 0, 0 },
		{ underflow, 3, 0, 0 },
		{ joinMismatch, 5, 0, 0 },
		{ fallsOff, 1, 0, 0 },
		{ badConst, 2, 0, 0 },
		{ badLocal, 2, 0, 2 },
		{ badGlobal, 2, 0, 0 },
		{ badBuiltin, 2, 0, 0 },
		{ badArgs, 2, 0, 0 },
		{ badSector, 2, 0, 0 },
		{ badCall, 2, 0, 0 },
		{ badEvent, 3, 0, 0 },
		{ deep, 2, 0, 0 },
	};
	for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i)
	{
		wwLoadResult r;
		ENSURE_EQ_INT(loadSection(cases + i, 1, NULL, 0, &r), WW_LOAD_BAD_SCRIPT);
		ENSURE(strncmp(r.message, "script: ", 8) == 0);
		ENSURE(strstr(r.message, " at byte ") != NULL);
	}
	wwLoadResult r;
	ENSURE_EQ_INT(loadSection((const Fn[]){ { RETURN_NONE, 2, 0, 0 } }, 1, NULL, 0, &r), WW_LOAD_OK);
	// A handler on a sector that does not exist, a start handler with a parameter.
	Handler onSector = { WW_HANDLER_ENTER, 5, 0, 3 };
	ENSURE_EQ_INT(loadSection((const Fn[]){ { RETURN_NONE, 2, 0, 0 } }, 1, &onSector, 1, &r), WW_LOAD_BAD_SCRIPT);
	Handler start = { WW_HANDLER_START, 0, 0, 0 };
	ENSURE_EQ_INT(loadSection((const Fn[]){ { RETURN_NONE, 2, 1, 1 } }, 1, &start, 1, &r), WW_LOAD_BAD_SCRIPT);
	ENSURE(strstr(r.message, "handler function takes too many parameters") != NULL);
	// Two functions sharing instructions: the second is moved back onto the first's
	// code (found by libFuzzer: one depth per instruction cannot serve both).
	static const uint32_t unreachableTail[] = { OP(PUSH_NONE, 0), OP(RETURN, 0), OP(PUSH_NONE, 0), OP(RETURN, 0) };
	uint32_t sectionSize;
	uint8_t* section =
		buildSection((const Fn[]){ { unreachableTail, 4, 0, 0 }, { RETURN_NONE, 2, 0, 0 } }, 2, NULL, 0, 1, &sectionSize);
	ENSURE_EQ_INT(loadBytes(section, sectionSize, &r), WW_LOAD_OK);
	uint32_t second = sectionSize - 2 * 4 * 6 - 24, overlap = 2;
	memcpy(section + second, &overlap, 4);
	ENSURE_EQ_INT(loadBytes(section, sectionSize, &r), WW_LOAD_BAD_SCRIPT);
	ENSURE(strstr(r.message, "function code does not start where the previous one ends") != NULL);
	free(section);
	return 0;
}

typedef struct Run
{
	wwContext* c;
	wwLevelId level;
	wwWorldId world;
} Run;

// Each section a test runs is also a seed of fuzz/fuzz_script.c when WW_FUZZ_SCRIPT_SEED_DIR is set.
static void writeSeed(const uint8_t* section, uint32_t size)
{
	static int n;
	const char* dir = getenv("WW_FUZZ_SCRIPT_SEED_DIR");
	if (dir == NULL)
		return;
	char path[512];
	snprintf(path, sizeof(path), "%s/section%d.wwsc", dir, n++);
	FILE* f = fopen(path, "wb");
	if (f == NULL)
		return;
	fwrite(section, 1, size, f);
	fclose(f);
}

static int startRunWithEdges(
	Run* run, const Fn* fns, uint32_t fnCount, const Handler* hs, uint32_t hCount, const int32_t* edges, uint32_t edgeCount)
{
	uint32_t sectionSize;
	uint8_t* section = buildSectionWithEdges(fns, fnCount, hs, hCount, 1, edges, edgeCount, &sectionSize);
	writeSeed(section, sectionSize);
	size_t size;
	uint8_t* blob = scriptedLevelOn(section, sectionSize, &size, edgeCount > 0);
	wwContextDef cd = wwDefaultContextDef();
	run->c = wwCreateContext(&cd);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLoadResult r;
	run->level = wwCreateLevel(run->c, &def, &r);
	free(blob);
	free(section);
	ENSURE_EQ_INT(r.code, WW_LOAD_OK);
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = run->level;
	run->world = wwCreateWorld(run->c, &wd);
	ENSURE(wwWorld_IsValid(run->c, run->world));
	return 0;
}

static int startRun(Run* run, const Fn* fns, uint32_t fnCount, const Handler* hs, uint32_t hCount)
{
	return startRunWithEdges(run, fns, fnCount, hs, hCount, NULL, 0);
}

// The log's records as "tick:kind:text" lines.
static void logText(Run* run, char* out, size_t capacity)
{
	uint32_t size, dropped;
	const uint8_t* log = wwWorld_GetScriptLog(run->c, run->world, &size, &dropped);
	size_t n = 0;
	out[0] = 0;
	for (uint32_t at = 0; at + 16 <= size;)
	{
		uint32_t h[4];
		memcpy(h, log + at, 16);
		n += (size_t)snprintf(out + n, capacity - n, "%u:%u:%.*s\n", h[0], h[1], (int)h[3], (const char*)log + at + 16);
		at += 16 + ((h[3] + 3) & ~3u);
	}
	wwWorld_ClearScriptLog(run->c, run->world);
}

// on start: wait 5 ticks, print "hello"; every 4 ticks: print 2.5.
static const uint32_t WAITER[] = { OP(PUSH_INT, 5), OP(WAIT_TICKS, 0), OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print),
	OP(POP, 0), OP(PUSH_NONE, 0), OP(RETURN, 0) };
static const uint32_t TIMER[] = { OP(PUSH_CONST, 2), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(PUSH_NONE, 0),
	OP(RETURN, 0) };
static const uint32_t SPIN[] = { OP(JUMP, 0) };

static int waitsAndTimers(void)
{
	Run run;
	const Fn fns[] = { { WAITER, 7, 0, 0 }, { TIMER, 5, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 }, { WW_HANDLER_TIMER, 4, 1, 0 } };
	ENSURE(startRun(&run, fns, 2, hs, 2) == 0);
	for (int i = 0; i < 9; ++i)
		wwWorld_Step(run.c, run.world);
	char text[1024];
	logText(&run, text, sizeof(text));
	ENSURE(strcmp(text, "5:0:2.5\n6:0:hello\n9:0:2.5\n") == 0);
	wwScriptStats st = wwWorld_GetScriptStats(run.c, run.world);
	ENSURE_EQ_INT(st.threads, 0);
	wwDestroyContext(run.c);
	return 0;
}

// A runaway start handler is stopped with its message; the timer handler goes on.
static int runawayIsStopped(void)
{
	Run run;
	const Fn fns[] = { { SPIN, 1, 0, 0 }, { TIMER, 5, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 }, { WW_HANDLER_TIMER, 1, 1, 0 } };
	ENSURE(startRun(&run, fns, 2, hs, 2) == 0);
	for (int i = 0; i < 3; ++i)
		wwWorld_Step(run.c, run.world);
	char text[2048];
	logText(&run, text, sizeof(text));
	ENSURE(strstr(text, "1:1:runtime error: thread 1 (t, started at tick 1) t:1: ran 100000 instructions in one tick") == text);
	ENSURE(strstr(text, "help: add a wait inside this loop") != NULL);
	ENSURE(strstr(text, "2:0:2.5\n3:0:2.5\n") != NULL);
	wwDestroyContext(run.c);
	return 0;
}

// Waiting for an event: raised 3 ticks later by another thread.
static const uint32_t WAIT_GO[] = { OP(WAIT_EVENT, 0), OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0),
	OP(PUSH_NONE, 0), OP(RETURN, 0) };
static const uint32_t RAISE_GO[] = { OP(PUSH_INT, 3), OP(WAIT_TICKS, 0), OP2(RAISE, 0, 0), OP(POP, 0), OP(PUSH_NONE, 0),
	OP(RETURN, 0) };

static int snapshotMidWait(void)
{
	const Fn fns[] = { { WAIT_GO, 6, 0, 0 }, { RAISE_GO, 6, 0, 0 }, { TIMER, 5, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 }, { WW_HANDLER_START, 0, 1, 0 }, { WW_HANDLER_TIMER, 2, 2, 0 } };
	Run a, b;
	ENSURE(startRun(&a, fns, 3, hs, 3) == 0);
	ENSURE(startRun(&b, fns, 3, hs, 3) == 0);
	wwWorld_Step(a.c, a.world);
	wwWorld_Step(a.c, a.world);
	size_t size = wwWorld_GetSnapshotSize(a.c, a.world);
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(a.c, a.world, snap, size) == size);
	ENSURE_EQ_INT(wwWorld_Restore(b.c, b.world, snap, size), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(a.c, a.world) == wwWorld_Hash(b.c, b.world));
	char ta[1024], tb[1024];
	logText(&a, ta, sizeof(ta));
	for (int i = 0; i < 6; ++i)
	{
		wwWorld_Step(a.c, a.world);
		wwWorld_Step(b.c, b.world);
	}
	ENSURE(wwWorld_Hash(a.c, a.world) == wwWorld_Hash(b.c, b.world));
	logText(&a, ta, sizeof(ta));
	logText(&b, tb, sizeof(tb));
	ENSURE(strcmp(ta, tb) == 0);
	ENSURE(strstr(ta, "4:0:hello\n") != NULL);
	// A damaged snapshot is refused and changes nothing.
	uint64_t before = wwWorld_Hash(b.c, b.world);
	for (size_t i = size - 64; i < size; ++i)
		snap[i] ^= 0x5a;
	ENSURE(wwWorld_Restore(b.c, b.world, snap, size) != WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(b.c, b.world) == before);
	free(snap);
	wwDestroyContext(a.c);
	wwDestroyContext(b.c);
	return 0;
}

// Snapshots world `from` and restores it into `to`; 0 when both went through and the
// two worlds hash the same.
static int copyWorld(Run* from, Run* to)
{
	size_t size = wwWorld_GetSnapshotSize(from->c, from->world);
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(from->c, from->world, snap, size) == size);
	ENSURE_EQ_INT(wwWorld_Restore(to->c, to->world, snap, size), WW_RESTORE_OK);
	free(snap);
	ENSURE(wwWorld_Hash(from->c, from->world) == wwWorld_Hash(to->c, to->world));
	return 0;
}

// Restores world a into b, then steps both `ticks` times: 0 when they hash the same after
// every tick. Destroys both.
static int restoredRunsAlike(Run* a, Run* b, int ticks)
{
	ENSURE(copyWorld(a, b) == 0);
	for (int i = 0; i < ticks; ++i)
	{
		wwWorld_Step(a->c, a->world);
		wwWorld_Step(b->c, b->world);
		ENSURE(wwWorld_Hash(a->c, a->world) == wwWorld_Hash(b->c, b->world));
	}
	wwDestroyContext(a->c);
	wwDestroyContext(b->c);
	return 0;
}

// Timers that outgrow the heap after a restore: the heap's capacity is counted in the
// VM's memory (and so in the hash), so the snapshot must carry it (found by libFuzzer).
static int snapshotThenTimersGrow(void)
{
	static const uint32_t SPAWNER[] = { OP(PUSH_CONST, 2), OP(SPAWN, 1), OP(RETURN, 0) };
	const Fn fns[] = { { WAIT_GO, 6, 0, 0 }, { RAISE_GO, 6, 0, 0 }, { SPAWNER, 3, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 }, { WW_HANDLER_TIMER, 2, 2, 0 } };
	Run a, b;
	ENSURE(startRun(&a, fns, 3, hs, 2) == 0);
	ENSURE(startRun(&b, fns, 3, hs, 2) == 0);
	for (int i = 0; i < 4; ++i)
		wwWorld_Step(a.c, a.world);
	return restoredRunsAlike(&a, &b, 8);
}

// A thread that spawns itself and prints: each start costs WW_SCRIPT_THREAD_COST of the
// tick's budget, so a tick runs a few thousand of them, not millions, and the chain goes
// on next tick where it stopped.
static int spawnChainIsBounded(void)
{
	static const uint32_t CHAIN[] = { OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(SPAWN, 0),
		OP(POP, 0), OP(PUSH_NONE, 0), OP(RETURN, 0) };
	const Fn fns[] = { { CHAIN, 7, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 } };
	Run run;
	ENSURE(startRun(&run, fns, 1, hs, 1) == 0);
	const uint32_t most = WW_SCRIPT_TICK_BUDGET / WW_SCRIPT_THREAD_COST;
	for (uint32_t tick = 1; tick <= 3; ++tick)
	{
		wwWorld_Step(run.c, run.world);
		uint32_t size, dropped;
		const uint8_t* log = wwWorld_GetScriptLog(run.c, run.world, &size, &dropped);
		ENSURE_EQ_INT(dropped, 0);
		uint32_t prints = 0;
		for (uint32_t at = 0; at + 16 <= size;)
		{
			uint32_t header[4];
			memcpy(header, log + at, 16);
			ENSURE_EQ_INT(header[0], tick);
			prints++;
			at += 16 + ((header[3] + 3) & ~3u);
		}
		// Bounded by the budget, and not stopped: at least half of what it allows.
		ENSURE(prints <= most && prints >= most / 2);
		wwWorld_ClearScriptLog(run.c, run.world);
	}
	wwDestroyContext(run.c);
	return 0;
}

// Threads that spawn themselves and recurse until each fails with a long message: the
// log fills and drops records, but what a record costs is the same, so a world whose log
// the host emptied (or a restored one, whose log is empty) runs on as the other does
// (found by libFuzzer).
static int fullLogCostsTheSame(void)
{
	static const uint32_t CHAIN[] = { OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(SPAWN, 0),
		OP(POP, 0), OP(CALL, 0), OP(RETURN, 0) };
	const Fn fns[] = { { CHAIN, 7, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 } };
	Run a, b;
	ENSURE(startRun(&a, fns, 1, hs, 1) == 0);
	ENSURE(startRun(&b, fns, 1, hs, 1) == 0);
	uint32_t size, dropped = 0;
	for (int i = 0; i < 64 && dropped == 0; ++i)
	{
		wwWorld_Step(a.c, a.world);
		wwWorld_GetScriptLog(a.c, a.world, &size, &dropped);
	}
	ENSURE(dropped > 0);
	return restoredRunsAlike(&a, &b, 4);
}

// A world on a level without scripts hashes as it did before scripts existed.
static int noScriptsNoHash(void)
{
	wwContextDef cd = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cd);
	size_t size;
	uint8_t* blob = wwSceneTwoRooms(&size);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLoadResult r;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(c, &def, &r);
	wwWorldId w = wwCreateWorld(c, &wd);
	uint64_t h0 = wwWorld_Hash(c, w);
	wwWorld_Step(c, w);
	ENSURE(wwWorld_GetScriptStats(c, w).handlers == 0);
	ENSURE(wwWorld_Hash(c, w) != h0);
	free(blob);
	wwDestroyContext(c);
	return 0;
}

// ---- edge events ----

// Prints "hello" (a use or cross handler; its one parameter is who).
static const uint32_t HELLO[] = { OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(PUSH_NONE, 0),
	OP(RETURN, 0) };
// Prints 2.5.
static const uint32_t TWO_AND_A_HALF[] = { OP(PUSH_CONST, 2), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0),
	OP(PUSH_NONE, 0), OP(RETURN, 0) };

// Edge tables and edge handlers are checked like the rest of the section.
static int craftedEdges(void)
{
	const Fn fn = { HELLO, 5, 1, 1 };
	const int32_t inside[6] = { 1, 2, 100, 0, 100, 100 };
	const int32_t far[6] = { 1, 2, 60, 20, 60, (1 << 20) + 1 };
	const int32_t noVertex[6] = { 1, 99, 100, 0, 100, 100 };
	struct
	{
		Handler h;
		const int32_t* edge;
		const char* message;
	} cases[] = {
		{ { WW_HANDLER_USE, 0, 0, 1 }, far, "edge coordinate out of range" },
		{ { WW_HANDLER_USE, 0, 0, 1 }, noVertex, "edge vertex out of range" },
		{ { WW_HANDLER_USE, 1, 0, 1 }, inside, "bad handler argument" },
		{ { WW_HANDLER_USE, 0, 0, 3 }, inside, "bad handler flags" }, // only the player uses
		{ { WW_HANDLER_CROSS, 0, 0, 0 }, inside, "bad handler flags" },
	};
	for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i)
	{
		uint32_t size;
		uint8_t* section = buildSectionWithEdges(&fn, 1, &cases[i].h, 1, 1, cases[i].edge, 1, &size);
		wwLoadResult r;
		ENSURE_EQ_INT(loadBytes(section, size, &r), WW_LOAD_BAD_SCRIPT);
		ENSURE(strstr(r.message, cases[i].message) != NULL);
		free(section);
	}
	// A version 1 section with a non-zero edge count is refused; the same as version 2 loads.
	uint32_t size;
	const Handler use = { WW_HANDLER_USE, 0, 0, 1 };
	uint8_t* section = buildSectionWithEdges(&fn, 1, &use, 1, 1, inside, 1, &size);
	wwLoadResult r;
	ENSURE_EQ_INT(loadBytes(section, size, &r), WW_LOAD_OK);
	uint32_t v1 = WW_SCRIPT_VERSION;
	memcpy(section + 4, &v1, 4);
	ENSURE_EQ_INT(loadBytes(section, size, &r), WW_LOAD_BAD_SCRIPT);
	ENSURE(strstr(r.message, "reserved header field not 0") != NULL);
	free(section);
	return 0;
}

static wwPlayerId placePlayer(Run* run, double x, double y, double yaw)
{
	wwPlayerDef def = wwDefaultPlayerDef();
	def.position = wwMakeVec2(x, y);
	def.yaw = yaw;
	return wwWorld_CreatePlayer(run->c, run->world, &def);
}

// A player placed at (x, y) facing yaw presses use for one step; the log that step wrote.
static bool useOnceFrom(Run* run, double x, double y, double yaw, char* text, size_t size)
{
	wwPlayerId player = placePlayer(run, x, y, yaw);
	bool pressed = wwPlayer_Use(run->c, player);
	wwWorld_Step(run->c, run->world);
	logText(run, text, size);
	wwWorld_DestroyPlayer(run->c, player);
	return pressed;
}

// Use: the edge the player faces within 64 units, not through a wall, once per press.
static int useEdges(void)
{
	// Edge 0 is the portal between the rooms (x = 100); edge 1 the shelf's bottom, beyond
	// the left room's top wall (y = 100). Using edge 0 prints "hello", edge 1 prints 2.5.
	const int32_t edges[12] = { 1, 2, 100, 0, 100, 100, 8, 9, 20, 120, 80, 120 };
	const Fn fns[] = { { HELLO, 5, 1, 1 }, { TWO_AND_A_HALF, 5, 1, 1 } };
	const Handler hs[] = { { WW_HANDLER_USE, 0, 0, 1 }, { WW_HANDLER_USE, 1, 1, 1 } };
	Run run;
	ENSURE(startRunWithEdges(&run, fns, 2, hs, 2, edges, 2) == 0);
	wwPlayerId player = placePlayer(&run, 60, 50, 0.0); // 40 units from edge 0, facing it
	ENSURE(wwPlayer_IsValid(run.c, player));
	wwWorld_Step(run.c, run.world); // the first tick: the VM starts
	ENSURE(wwPlayer_Use(run.c, player));
	wwWorld_Step(run.c, run.world);
	wwWorld_Step(run.c, run.world); // a press lasts one step
	char text[1024];
	logText(&run, text, sizeof(text));
	ENSURE(strcmp(text, "2:0:hello\n") == 0);
	// Facing away (yaw pi): nothing within reach.
	ENSURE(wwPlayer_SetInput(run.c, player, (wwPlayerInput){ { 0, 0 }, 3.14159265358979 }));
	ENSURE(wwPlayer_Use(run.c, player));
	wwWorld_Step(run.c, run.world);
	logText(&run, text, sizeof(text));
	ENSURE(strcmp(text, "") == 0);
	// Facing up from y = 50: edge 1 is 70 away, out of reach; from y = 70 it is 50 away
	// but the room's top wall is in between.
	wwWorld_DestroyPlayer(run.c, player);
	ENSURE(useOnceFrom(&run, 40, 70, 1.5707963267949, text, sizeof(text)));
	ENSURE(strcmp(text, "") == 0);
	// From the right room: 70 units away is out of reach, 60 is not.
	ENSURE(useOnceFrom(&run, 170, 50, 3.14159265358979, text, sizeof(text)));
	ENSURE(strcmp(text, "") == 0);
	ENSURE(useOnceFrom(&run, 160, 50, 3.14159265358979, text, sizeof(text)));
	ENSURE(strcmp(text, "7:0:hello\n") == 0);
	wwDestroyContext(run.c);
	return 0;
}

// Cross: the player walking over an edge starts its player handlers once, not its unit ones;
// a snapshot taken before the crossing replays it.
static int crossEdges(void)
{
	const int32_t edges[6] = { 1, 2, 100, 0, 100, 100 }; // the portal
	const Fn fns[] = { { HELLO, 5, 1, 1 }, { TWO_AND_A_HALF, 5, 1, 1 } };
	const Handler hs[] = { { WW_HANDLER_CROSS, 0, 0, WW_HANDLER_WHO_PLAYER }, { WW_HANDLER_CROSS, 0, 1, WW_HANDLER_WHO_UNIT } };
	Run a, b;
	ENSURE(startRunWithEdges(&a, fns, 2, hs, 2, edges, 1) == 0);
	ENSURE(startRunWithEdges(&b, fns, 2, hs, 2, edges, 1) == 0);
	wwPlayerId player = placePlayer(&a, 40, 50, 0.0);
	ENSURE(wwPlayer_SetInput(a.c, player, (wwPlayerInput){ { 120, 0 }, 0.0 })); // 2 units a tick
	wwWorld_Step(a.c, a.world);
	wwWorld_Step(a.c, a.world);
	ENSURE(copyWorld(&a, &b) == 0);
	for (int i = 0; i < 40; ++i)
	{
		wwWorld_Step(a.c, a.world);
		wwWorld_Step(b.c, b.world);
	}
	ENSURE(wwWorld_Hash(a.c, a.world) == wwWorld_Hash(b.c, b.world));
	char ta[1024], tb[1024];
	logText(&a, ta, sizeof(ta));
	logText(&b, tb, sizeof(tb));
	// From x = 40 at 2 units a tick (the first tick only records it): x = 100 on tick 31.
	ENSURE(strcmp(ta, "31:0:hello\n") == 0);
	ENSURE(strcmp(ta, tb) == 0);
	wwDestroyContext(a.c);
	wwDestroyContext(b.c);
	return 0;
}

// The debugger (script_debug.c): a breakpoint pauses the thread before its instruction,
// mid-tick; steps go by line (each instruction is its own line in these sections);
// inspection reads frames, locals and threads; a paused and resumed run hashes as one
// never paused, and a restore ends a pause.
// F0 (on start): x = 7; helper(); wait 1 tick; print(x). F1 (helper): print("hello").
static const uint32_t DEBUGGEE[] = { OP(PUSH_INT, 7), OP(STORE_LOCAL, 0), OP(CALL, 1), OP(POP, 0), OP(PUSH_INT, 1),
	OP(WAIT_TICKS, 0), OP(LOAD_LOCAL, 0), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(PUSH_NONE, 0), OP(RETURN, 0) };
static const uint32_t HELPER[] = { OP(PUSH_STRING, 1), OP2(CALL_BUILTIN, 1, WW_BUILTIN_print), OP(POP, 0), OP(PUSH_NONE, 0),
	OP(RETURN, 0) };

static int startDebuggee(Run* run)
{
	const Fn fns[] = { { DEBUGGEE, 11, 0, 1 }, { HELPER, 5, 0, 0 } };
	const Handler hs[] = { { WW_HANDLER_START, 0, 0, 0 } };
	return startRun(run, fns, 2, hs, 1);
}

static int debuggerPausesAndSteps(void)
{
	Run ref, run;
	ENSURE(startDebuggee(&ref) == 0);
	ENSURE(startDebuggee(&run) == 0);
	uint64_t hashes[6];
	for (int i = 0; i < 6; ++i)
	{
		wwWorld_Step(ref.c, ref.world);
		hashes[i] = wwWorld_Hash(ref.c, ref.world);
	}
	// Out of the code: refused. Then a breakpoint on the call (instruction 2, line 3),
	// set before the first tick (the VM does not exist yet).
	ENSURE(!wwWorld_SetScriptBreakpoints(run.c, run.world, (const uint32_t[]){ 99 }, 1));
	ENSURE(wwWorld_SetScriptBreakpoints(run.c, run.world, (const uint32_t[]){ 2, 6 }, 2));
	wwWorld_Step(run.c, run.world);
	wwScriptPause p = wwWorld_GetScriptPause(run.c, run.world);
	ENSURE_EQ_INT(p.reason, WW_PAUSE_BREAKPOINT);
	ENSURE_EQ_INT(p.instruction, 2);
	ENSURE_EQ_INT(p.line, 3);
	// Paused: x is 7 and nothing was printed yet.
	uint8_t values[64];
	uint32_t size = wwWorld_GetScriptValues(run.c, run.world, p.thread, 0, values, sizeof(values));
	ENSURE_EQ_INT(size, 12);
	uint32_t header[2];
	memcpy(header, values, 8);
	ENSURE_EQ_INT(header[0], WW_VALUE_NUMBER);
	ENSURE(header[1] == 1 && values[8] == '7');
	char log[256];
	logText(&run, log, sizeof(log));
	ENSURE(strcmp(log, "") == 0);
	// Step in: the helper's first line, two frames deep, the caller on line 3.
	ENSURE(wwWorld_ResumeScripts(run.c, run.world, WW_RESUME_STEP_IN));
	p = wwWorld_GetScriptPause(run.c, run.world);
	ENSURE(p.reason == WW_PAUSE_STEP && p.instruction == 11 && p.line == 1);
	wwScriptFrameInfo frames[4];
	ENSURE_EQ_INT(wwWorld_GetScriptFrames(run.c, run.world, p.thread, frames, 4), 2);
	ENSURE(frames[0].function == 1 && frames[1].function == 0 && frames[1].line == 3);
	wwScriptThreadInfo threads[2];
	ENSURE_EQ_INT(wwWorld_GetScriptThreads(run.c, run.world, threads, 2), 1);
	ENSURE(threads[0].id == p.thread && threads[0].state == 1 && threads[0].frames == 2 && threads[0].handler == 0);
	// Step over: the helper's next line; step out: back in the caller after the call.
	ENSURE(wwWorld_ResumeScripts(run.c, run.world, WW_RESUME_STEP_OVER));
	ENSURE_EQ_INT(wwWorld_GetScriptPause(run.c, run.world).instruction, 12);
	ENSURE(wwWorld_ResumeScripts(run.c, run.world, WW_RESUME_STEP_OUT));
	p = wwWorld_GetScriptPause(run.c, run.world);
	ENSURE(p.instruction == 3 && p.reason == WW_PAUSE_STEP);
	logText(&run, log, sizeof(log));
	ENSURE(strcmp(log, "1:0:hello\n") == 0);
	// Continue: the tick ends (the thread waits); its hash is the unpaused run's.
	ENSURE(!wwWorld_ResumeScripts(run.c, run.world, WW_RESUME_CONTINUE));
	ENSURE_EQ_INT(wwWorld_GetScriptPause(run.c, run.world).reason, WW_PAUSE_NONE);
	ENSURE(wwWorld_Hash(run.c, run.world) == hashes[0]);
	ENSURE(wwWorld_GetScriptThreads(run.c, run.world, threads, 2) == 1 && threads[0].state == 2 && threads[0].waitArg == 2);
	// Tick 2: the breakpoint after the wait; a snapshot there restores unpaused, and the
	// world goes on as if never paused.
	size_t snapSize = wwWorld_GetSnapshotSize(run.c, run.world);
	uint8_t* before = malloc(snapSize);
	ENSURE(wwWorld_Snapshot(run.c, run.world, before, snapSize) == snapSize);
	wwWorld_Step(run.c, run.world);
	ENSURE_EQ_INT(wwWorld_GetScriptPause(run.c, run.world).instruction, 6);
	ENSURE_EQ_INT(wwWorld_Restore(run.c, run.world, before, snapSize), WW_RESTORE_OK);
	ENSURE_EQ_INT(wwWorld_GetScriptPause(run.c, run.world).reason, WW_PAUSE_NONE);
	ENSURE(wwWorld_Hash(run.c, run.world) == hashes[0]);
	wwWorld_Step(run.c, run.world);
	ENSURE_EQ_INT(wwWorld_GetScriptPause(run.c, run.world).instruction, 6);
	// Stepping the world while paused finishes the paused tick first.
	wwWorld_Step(run.c, run.world);
	ENSURE(wwWorld_Hash(run.c, run.world) == hashes[2]);
	logText(&run, log, sizeof(log));
	ENSURE(strcmp(log, "2:0:7\n") == 0);
	ENSURE(wwWorld_SetScriptBreakpoints(run.c, run.world, NULL, 0));
	for (int i = 3; i < 6; ++i)
	{
		wwWorld_Step(run.c, run.world);
		ENSURE(wwWorld_Hash(run.c, run.world) == hashes[i]);
	}
	free(before);
	wwDestroyContext(run.c);
	// Pause: the next line any thread starts (here the start handler's first, tick 1).
	ENSURE(startDebuggee(&run) == 0);
	ENSURE(wwWorld_PauseScripts(run.c, run.world));
	wwWorld_Step(run.c, run.world);
	p = wwWorld_GetScriptPause(run.c, run.world);
	ENSURE(p.reason == WW_PAUSE_STEP && p.instruction == 0);
	ENSURE(!wwWorld_PauseScripts(run.c, run.world));
	ENSURE(!wwWorld_ResumeScripts(run.c, run.world, WW_RESUME_CONTINUE));
	ENSURE(wwWorld_Hash(run.c, run.world) == hashes[0]);
	wwDestroyContext(ref.c);
	wwDestroyContext(run.c);
	return 0;
}

int test_script(void)
{
	RUN_TEST(craftedBytecode);
	RUN_TEST(waitsAndTimers);
	RUN_TEST(runawayIsStopped);
	RUN_TEST(snapshotMidWait);
	RUN_TEST(snapshotThenTimersGrow);
	RUN_TEST(spawnChainIsBounded);
	RUN_TEST(fullLogCostsTheSame);
	RUN_TEST(craftedEdges);
	RUN_TEST(useEdges);
	RUN_TEST(crossEdges);
	RUN_TEST(noScriptsNoHash);
	RUN_TEST(debuggerPausesAndSteps);
	return 0;
}
