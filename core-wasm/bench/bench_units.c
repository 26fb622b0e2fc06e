// Unit movement benchmark (native). Prints one JSON line per scenario:
//   {"scenario", "units", "ticks", "runs", "usPerUnitTick", "tickMs", "reached" (strict: within 1 map unit of
//    the own goal), "arrived" (ReachedGoal: the core's crowded-goal rule), "worstOverlap", "doorClearSeconds",
//    "doorThrough" (storm: share of the door groups past the door at the end), "legs" (patrol: patrol points
//    reached in turn, within 1 map unit, per unit; -1 for the others), "hash"}
// Usage: bench_units [--quick]           run every scenario (--quick: up to 1,024 units)
//        bench_units --write DIR         write each scenario (level blob + JSON) for tests/bench/units.ts
//        bench_units --determinism DIR   write the determinism level and print the native hashes (seed 0 and 7)
//        bench_units --only NAME-UNITS   one case of the table, e.g. --only stress-10000 (for profiling)
//        bench_units --trace KIND UNITS  one scenario with a state tally every second on stderr (WWMAP=1: a map)
//        bench_units --hash [NAME-UNITS] one untimed run of each case (or of one) and its final world hash: a
//                                        quick bit-for-bit check of a speed change, and one run to profile
#define _POSIX_C_SOURCE 199309L
#include "unit_scenes.h"
#include "world_scenario.h"
#include "ww/world.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double ww_Now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

typedef struct BenchCase
{
	const char* name;
	wwScenarioKind kind;
	uint32_t units;
	uint32_t ticks; // 0: the scenario's own
} BenchCase;

static const BenchCase g_cases[] = {
	{ "circle", WW_SCENARIO_CIRCLE, 250, 0 },
	{ "circle", WW_SCENARIO_CIRCLE, 1000, 0 },
	{ "circle", WW_SCENARIO_CIRCLE, 4000, 0 },
	{ "crowd", WW_SCENARIO_CROWD, 25, 0 },
	{ "crowd", WW_SCENARIO_CROWD, 250, 0 },
	{ "crowd", WW_SCENARIO_CROWD, 1000, 0 },
	{ "pillars", WW_SCENARIO_PILLARS, 25, 0 },
	{ "pillars", WW_SCENARIO_PILLARS, 250, 0 },
	{ "pillars", WW_SCENARIO_PILLARS, 1000, 0 },
	{ "storm", WW_SCENARIO_STORM, 1024, 0 },
	{ "stress", WW_SCENARIO_CIRCLE, 10000, 120 },
	{ "patrol", WW_SCENARIO_PATROL, 10000, 0 },
};

static int g_trace; // --trace: a state tally every second on stderr

static void ww_Trace(wwContext* c, wwWorldId w, const wwScenario* s, wwUnitStateRecord* st, uint32_t tick)
{
	wwWorld_GetUnitStates(c, w, st, s->unitCount);
	uint32_t states[8] = { 0 }, flags[8] = { 0 }, reached = 0, still = 0, behind = 0;
	double speed = 0.0;
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		states[st[i].state & 7] += 1;
		for (int b = 0; b < 8; ++b)
			flags[b] += (st[i].flags >> b) & 1u;
		double dx = st[i].position.x - s->goal[2 * i], dy = st[i].position.y - s->goal[2 * i + 1];
		reached += dx * dx + dy * dy <= 1.0;
		still += st[i].speed < 0.05 && st[i].state != WW_UNIT_REACHED_GOAL;
		speed += st[i].speed;
		behind += s->group[i] >= 0 && s->doorGroup[s->group[i]] && st[i].position.x <= 124.0;
	}
	if (g_trace > 1 && tick % 300 == 0)
	{
		// A map: '#' stuck unit, 'o' moving, '.' arrived (the densest wins per cell).
		double x0 = s->rects[0].x0, y0 = s->rects[0].y0, x1 = s->rects[0].x1, y1 = s->rects[0].y1;
		for (uint32_t r = 1; r < s->rectCount; ++r)
		{
			x0 = fmin(x0, s->rects[r].x0);
			y0 = fmin(y0, s->rects[r].y0);
			x1 = fmax(x1, s->rects[r].x1);
			y1 = fmax(y1, s->rects[r].y1);
		}
		enum
		{
			W = 100,
			H = 50
		};
		static char map[H][W + 1];
		for (int y = 0; y < H; ++y)
		{
			memset(map[y], ' ', W);
			map[y][W] = 0;
		}
		for (uint32_t i = 0; i < s->unitCount; ++i)
		{
			int cx = (int)((st[i].position.x - x0) / (x1 - x0) * W), cy = (int)((st[i].position.y - y0) / (y1 - y0) * H);
			if (cx < 0 || cx >= W || cy < 0 || cy >= H)
				continue;
			char ch = st[i].state == WW_UNIT_REACHED_GOAL ? '.' : (st[i].speed < 0.05 ? '#' : 'o');
			if (map[H - 1 - cy][cx] != '#')
				map[H - 1 - cy][cx] = ch;
		}
		for (int y = 0; y < H; ++y)
			fprintf(stderr, "|%s|\n", map[y]);
	}
	wwWorldCounters k = wwWorld_GetCounters(c, w);
	fprintf(stderr,
		"t %5u reached %4u still %4u v %.2f | idle %u wait %u move %u goal %u failed %u | out %u pause %u slow %u avoid %u "
		"waiting %u form %u ret %u esc %u | coll %u blocked %u | door behind %u\n",
		tick, reached, still, speed / s->unitCount, states[0], states[1], states[2], states[4], states[6], flags[0], flags[1],
		flags[2], flags[3], flags[4], flags[5], flags[6], flags[7], k.collisionCount, k.blockedMoves, behind);
}

static void ww_WriteFile(const char* path, const void* data, size_t size)
{
	FILE* f = fopen(path, "wb");
	if (f == NULL || fwrite(data, 1, size, f) != size)
	{
		fprintf(stderr, "cannot write %s\n", path);
		exit(1);
	}
	fclose(f);
}

static void ww_WriteScenario(const char* dir, const BenchCase* bc, const wwScenario* s)
{
	char path[512];
	size_t size;
	uint8_t* blob = wwSceneFromRects(s->rects, s->rectCount, &size);
	snprintf(path, sizeof(path), "%s/%s-%u.wwlv", dir, bc->name, bc->units);
	ww_WriteFile(path, blob, size);
	free(blob);
	snprintf(path, sizeof(path), "%s/%s-%u.json", dir, bc->name, bc->units);
	FILE* f = fopen(path, "w");
	if (f == NULL)
		exit(1);
	fprintf(f,
		"{\"scenario\":\"%s\",\"units\":%u,\"ticks\":%u,\"hardRadius\":%.17g,\"softRadius\":%.17g,\"maxSpeed\":%.17g,"
		"\"acceleration\":%.17g,\"deceleration\":%.17g,\"height\":%.17g,\"turnRate\":%.17g,\"heading\":%.17g,"
		"\"spacing\":%.17g,\"patrol\":%d,\"rects\":[",
		bc->name, s->unitCount, bc->ticks ? bc->ticks : s->ticks, s->hardRadius, s->softRadius, s->maxSpeed, s->acceleration,
		s->deceleration, s->height, s->turnRate, s->heading, s->spacing, s->patrol);
	for (uint32_t i = 0; i < s->rectCount; ++i)
		fprintf(f, "%s[%d,%d,%d,%d]", i ? "," : "", s->rects[i].x0, s->rects[i].y0, s->rects[i].x1, s->rects[i].y1);
	fprintf(f, "],\"start\":[");
	for (uint32_t i = 0; i < 2 * s->unitCount; ++i)
		fprintf(f, "%s%.17g", i ? "," : "", s->start[i]);
	fprintf(f, "],\"goal\":[");
	for (uint32_t i = 0; i < 2 * s->unitCount; ++i)
		fprintf(f, "%s%.17g", i ? "," : "", s->goal[i]);
	fprintf(f, "],\"group\":[");
	for (uint32_t i = 0; i < s->unitCount; ++i)
		fprintf(f, "%s%d", i ? "," : "", s->group[i]);
	fprintf(f, "],\"groupGoal\":[");
	for (uint32_t i = 0; i < 2 * s->groupCount; ++i)
		fprintf(f, "%s%.17g", i ? "," : "", s->groupGoal[i]);
	fprintf(f, "],\"doorGroup\":[");
	for (uint32_t i = 0; i < s->groupCount; ++i)
		fprintf(f, "%s%d", i ? "," : "", s->doorGroup[i]);
	fprintf(f, "]}\n");
	fclose(f);
}

// Builds the scenario's world: the same order of calls as tests/bench/units.ts makes
// through wasm. Returns the context (the caller destroys it).
static wwContext* ww_BuildScenario(const wwScenario* s, const uint8_t* blob, size_t size, wwWorldId* world)
{
	wwContextDef cd = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cd);
	wwLevelDef ld = wwDefaultLevelDef();
	ld.blob = blob;
	ld.size = size;
	wwLoadResult lr;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(c, &ld, &lr);
	wd.unitCapacity = s->unitCount;
	wwWorldId w = wwCreateWorld(c, &wd);
	wwGroupId groups[64];
	for (uint32_t g = 0; g < s->groupCount; ++g)
	{
		wwGroupDef gd = wwDefaultGroupDef();
		gd.spacing = s->spacing;
		gd.turnRate = 1.0;
		groups[g] = wwWorld_CreateGroup(c, w, &gd);
	}
	wwUnitId* ids = malloc(sizeof(wwUnitId) * s->unitCount);
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		wwUnitDef d = wwDefaultUnitDef();
		d.position = wwMakeVec2(s->start[2 * i], s->start[2 * i + 1]);
		d.heading = s->heading;
		d.hardRadius = s->hardRadius;
		d.softRadius = s->softRadius;
		d.height = s->height;
		d.maxSpeed = s->maxSpeed;
		d.acceleration = s->acceleration;
		d.deceleration = s->deceleration;
		d.turnRate = s->turnRate;
		if (s->group[i] >= 0)
			d.group = groups[s->group[i]];
		ids[i] = wwWorld_CreateUnit(c, w, &d);
	}
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		wwVec2 goal = wwMakeVec2(s->goal[2 * i], s->goal[2 * i + 1]);
		if (s->patrol)
		{
			wwVec2 points[2] = { wwMakeVec2(s->start[2 * i], s->start[2 * i + 1]), goal };
			wwUnit_Patrol(c, ids[i], points, 2, WW_PATROL_PING_PONG);
		}
		else if (s->group[i] < 0)
			wwUnit_MoveTo(c, ids[i], goal);
	}
	for (uint32_t g = 0; g < s->groupCount; ++g)
		wwGroup_MoveTo(c, groups[g], wwMakeVec2(s->groupGoal[2 * g], s->groupGoal[2 * g + 1]));
	free(ids);
	*world = w;
	return c;
}

// Timing: whole runs with one clock read around all the ticks (no per-tick timer
// overhead), repeated until WW_TIMED_SECONDS have been spent and at least
// WW_MIN_RUNS are done (one run over WW_LONG_RUN_SECONDS is enough), at most
// WW_TIMED_RUNS, the fastest run reported; tests/bench/units.ts does the same in wasm.
#define WW_TIMED_SECONDS 1.0
#define WW_TIMED_RUNS 40
#define WW_MIN_RUNS 3
#define WW_LONG_RUN_SECONDS 3.0

static double ww_TimedRuns(const wwScenario* s, const uint8_t* blob, size_t size, uint32_t ticks, uint32_t* runs)
{
	double best = INFINITY, spent = 0.0;
	*runs = 0;
	while (*runs == 0 ||
		(*runs < WW_TIMED_RUNS && (spent < WW_TIMED_SECONDS || (*runs < WW_MIN_RUNS && best < WW_LONG_RUN_SECONDS))))
	{
		wwWorldId w;
		wwContext* c = ww_BuildScenario(s, blob, size, &w);
		double t0 = ww_Now();
		for (uint32_t t = 0; t < ticks; ++t)
			wwWorld_Step(c, w);
		double t1 = ww_Now() - t0;
		wwDestroyContext(c);
		best = t1 < best ? t1 : best;
		spent += t1;
		*runs += 1;
	}
	return best;
}

// --hash: one run, no quality pass and no timing, then the world hash.
static void ww_HashScenario(const BenchCase* bc, const wwScenario* s)
{
	size_t size;
	uint8_t* blob = wwSceneFromRects(s->rects, s->rectCount, &size);
	wwWorldId w;
	wwContext* c = ww_BuildScenario(s, blob, size, &w);
	uint32_t ticks = bc->ticks ? bc->ticks : s->ticks;
	double t0 = ww_Now();
	for (uint32_t t = 0; t < ticks; ++t)
		wwWorld_Step(c, w);
	double seconds = ww_Now() - t0;
	printf("{\"scenario\":\"%s-%u\",\"hash\":\"%016llx\",\"seconds\":%.3f}\n", bc->name, s->unitCount,
		(unsigned long long)wwWorld_Hash(c, w), seconds);
	fflush(stdout);
	wwDestroyContext(c);
	free(blob);
}

// Quality pass (every tick: worst overlap, door, reached) then the timed runs.
static void ww_RunScenario(const BenchCase* bc, const wwScenario* s)
{
	size_t size;
	uint8_t* blob = wwSceneFromRects(s->rects, s->rectCount, &size);
	wwWorldId w;
	wwContext* c = ww_BuildScenario(s, blob, size, &w);
	uint32_t ticks = bc->ticks ? bc->ticks : s->ticks;
	wwUnitStateRecord* st = malloc(sizeof(wwUnitStateRecord) * s->unitCount);
	double worst = 0.0, doorClear = -1.0;
	// Patrol: legs[i] counts the patrol points unit i reached in turn (within its arrive
	// distance, hardRadius / 2, plus 1 map unit of the next one: goal first, as it starts on
	// its start point).
	double legReach = 0.5 * s->hardRadius + 1.0;
	uint32_t* legs = s->patrol ? calloc(s->unitCount, sizeof(uint32_t)) : NULL;
	for (uint32_t t = 0; t < ticks; ++t)
	{
		wwWorld_Step(c, w);
		if (legs != NULL)
		{
			wwWorld_GetUnitStates(c, w, st, s->unitCount);
			for (uint32_t i = 0; i < s->unitCount; ++i)
			{
				const double* next = (legs[i] & 1u) ? s->start : s->goal;
				double dx = st[i].position.x - next[2 * i], dy = st[i].position.y - next[2 * i + 1];
				legs[i] += dx * dx + dy * dy <= legReach * legReach;
			}
		}
		if (g_trace && t % 60 == 59)
			ww_Trace(c, w, s, st, t + 1);
		wwWorldCounters k = wwWorld_GetCounters(c, w);
		worst = k.worstOverlap > worst ? k.worstOverlap : worst;
		if (s->kind == WW_SCENARIO_STORM && doorClear < 0.0 && t % 10 == 9)
		{
			wwWorld_GetUnitStates(c, w, st, s->unitCount);
			bool clear = true;
			for (uint32_t i = 0; i < s->unitCount && clear; ++i)
				clear = !(s->group[i] >= 0 && s->doorGroup[s->group[i]] && st[i].position.x <= 124.0);
			if (clear)
				doorClear = (t + 1) / 60.0;
		}
	}
	wwWorld_GetUnitStates(c, w, st, s->unitCount);
	uint32_t reached = 0, arrived = 0, doorUnits = 0, doorThrough = 0;
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		double dx = st[i].position.x - s->goal[2 * i], dy = st[i].position.y - s->goal[2 * i + 1];
		reached += dx * dx + dy * dy <= 1.0; // strict: the same test as the dtCrowd runs in units.ts
		arrived += st[i].state == WW_UNIT_REACHED_GOAL; // the core's rule (crowded goals count near the goal)
		bool door = s->group[i] >= 0 && s->doorGroup[s->group[i]];
		doorUnits += door;
		doorThrough += door && st[i].position.x > 124.0;
	}
	double legsPerUnit = -1.0;
	if (legs != NULL)
	{
		uint64_t total = 0;
		for (uint32_t i = 0; i < s->unitCount; ++i)
			total += legs[i];
		legsPerUnit = (double)total / s->unitCount;
		free(legs);
	}
	uint64_t hash = wwWorld_Hash(c, w);
	wwDestroyContext(c);
	uint32_t runs;
	double elapsed = ww_TimedRuns(s, blob, size, ticks, &runs);
	printf("{\"scenario\":\"%s\",\"units\":%u,\"ticks\":%u,\"runs\":%u,\"usPerUnitTick\":%.4f,\"tickMs\":%.4f,\"reached\":%.4f,"
		   "\"arrived\":%.4f,\"worstOverlap\":%.6f,\"doorClearSeconds\":%.3f,\"doorThrough\":%.4f,\"legs\":%.4f,"
		   "\"hash\":\"%016llx\"}\n",
		bc->name, s->unitCount, ticks, runs, elapsed * 1e6 / ticks / s->unitCount, elapsed * 1e3 / ticks,
		(double)reached / s->unitCount, (double)arrived / s->unitCount, worst, doorClear,
		doorUnits ? (double)doorThrough / doorUnits : -1.0, legsPerUnit, (unsigned long long)hash);
	fflush(stdout);
	free(st);
	free(blob);
}

int main(int argc, char** argv)
{
	if (argc == 3 && strcmp(argv[1], "--determinism") == 0)
	{
		uint32_t n;
		wwRect* rects = wwRectsTwoRoomsDoor(4, &n);
		size_t size;
		uint8_t* blob = wwSceneFromRects(rects, n, &size);
		char path[512];
		snprintf(path, sizeof(path), "%s/world_determinism.wwlv", argv[2]);
		ww_WriteFile(path, blob, size);
		free(blob);
		free(rects);
		printf("{\"ticks\":%d,\"hash\":\"%016llx\",\"seed\":%u,\"seedHash\":\"%016llx\",\"moverHash\":\"%016llx\"}\n",
			WW_DETERMINISM_TICKS, (unsigned long long)wwWorld_RunDeterminism(WW_DETERMINISM_TICKS, 0), WW_DETERMINISM_SEED,
			(unsigned long long)wwWorld_RunDeterminism(WW_DETERMINISM_TICKS, WW_DETERMINISM_SEED),
			(unsigned long long)wwWorld_RunMoverDeterminism(WW_DETERMINISM_TICKS));
		return 0;
	}
	if (argc == 4 && strcmp(argv[1], "--trace") == 0)
	{
		// --trace KIND UNITS: one scenario with a tally every second (kind: circle crowd pillars storm patrol)
		static const char* kinds[] = { "circle", "crowd", "pillars", "storm", "patrol" };
		for (int k = 0; k < 5; ++k)
		{
			if (strcmp(argv[2], kinds[k]) == 0)
			{
				g_trace = getenv("WWMAP") ? 2 : 1;
				BenchCase bc = { kinds[k], (wwScenarioKind)k, (uint32_t)atoi(argv[3]), 0 };
				wwScenario s;
				wwScenario_Make(&s, bc.kind, bc.units);
				ww_RunScenario(&bc, &s);
				wwScenario_Free(&s);
				return 0;
			}
		}
		return 2;
	}
	bool write = argc == 3 && strcmp(argv[1], "--write") == 0;
	bool quick = argc == 2 && strcmp(argv[1], "--quick") == 0;
	bool hash = argc >= 2 && strcmp(argv[1], "--hash") == 0;
	const char* only = argc == 3 && (strcmp(argv[1], "--only") == 0 || hash) ? argv[2] : NULL;
	for (size_t i = 0; i < sizeof(g_cases) / sizeof(g_cases[0]); ++i)
	{
		const BenchCase* bc = g_cases + i;
		if (quick && bc->units > 1024)
			continue;
		char key[64];
		snprintf(key, sizeof(key), "%s-%u", bc->name, bc->units);
		if (only != NULL && strcmp(only, key) != 0)
			continue;
		wwScenario s;
		wwScenario_Make(&s, bc->kind, bc->units);
		if (write)
			ww_WriteScenario(argv[2], bc, &s);
		else if (hash)
			ww_HashScenario(bc, &s);
		else
			ww_RunScenario(bc, &s);
		wwScenario_Free(&s);
	}
	return 0;
}
