// Unit movement benchmark (native). Prints one JSON line per scenario:
//   {"scenario", "units", "ticks", "usPerUnitTick", "tickMs", "reached", "worstOverlap", "doorClearSeconds"}
// Usage: bench_units [--quick]           run every scenario
//        bench_units --write DIR         write each scenario (level blob + JSON) for tests/bench/units.ts
//        bench_units --determinism DIR   write the determinism level and print the native hash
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
	{ "circle", WW_SCENARIO_CIRCLE, 250, 0 },   { "circle", WW_SCENARIO_CIRCLE, 1000, 0 },
	{ "circle", WW_SCENARIO_CIRCLE, 4000, 0 },  { "crowd", WW_SCENARIO_CROWD, 25, 0 },
	{ "crowd", WW_SCENARIO_CROWD, 250, 0 },     { "crowd", WW_SCENARIO_CROWD, 1000, 0 },
	{ "pillars", WW_SCENARIO_PILLARS, 25, 0 },  { "pillars", WW_SCENARIO_PILLARS, 250, 0 },
	{ "pillars", WW_SCENARIO_PILLARS, 1000, 0 }, { "storm", WW_SCENARIO_STORM, 1024, 0 },
	{ "stress", WW_SCENARIO_CIRCLE, 10000, 120 },
};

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
	fprintf(f, "{\"scenario\":\"%s\",\"units\":%u,\"ticks\":%u,\"hardRadius\":%.17g,\"softRadius\":%.17g,\"maxSpeed\":%.17g,"
			   "\"acceleration\":%.17g,\"deceleration\":%.17g,\"height\":%.17g,\"spacing\":%.17g,\"rects\":[",
			bc->name, s->unitCount, bc->ticks ? bc->ticks : s->ticks, s->hardRadius, s->softRadius, s->maxSpeed,
			s->acceleration, s->deceleration, s->height, s->spacing);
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

// Runs one scenario; the same order of calls as tests/bench/units.ts makes through wasm.
static void ww_RunScenario(const BenchCase* bc, const wwScenario* s)
{
	size_t size;
	uint8_t* blob = wwSceneFromRects(s->rects, s->rectCount, &size);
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
		d.hardRadius = s->hardRadius;
		d.softRadius = s->softRadius;
		d.height = s->height;
		d.maxSpeed = s->maxSpeed;
		d.acceleration = s->acceleration;
		d.deceleration = s->deceleration;
		d.turnRate = 12.0;
		if (s->group[i] >= 0)
			d.group = groups[s->group[i]];
		ids[i] = wwWorld_CreateUnit(c, w, &d);
	}
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		if (s->group[i] < 0)
			wwUnit_MoveTo(c, ids[i], wwMakeVec2(s->goal[2 * i], s->goal[2 * i + 1]));
	}
	for (uint32_t g = 0; g < s->groupCount; ++g)
		wwGroup_MoveTo(c, groups[g], wwMakeVec2(s->groupGoal[2 * g], s->groupGoal[2 * g + 1]));
	uint32_t ticks = bc->ticks ? bc->ticks : s->ticks;
	wwUnitStateRecord* st = malloc(sizeof(wwUnitStateRecord) * s->unitCount);
	double worst = 0.0, elapsed = 0.0, doorClear = -1.0;
	for (uint32_t t = 0; t < ticks; ++t)
	{
		double t0 = ww_Now();
		wwWorld_Step(c, w);
		elapsed += ww_Now() - t0;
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
	uint32_t reached = 0;
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		double dx = st[i].position.x - s->goal[2 * i], dy = st[i].position.y - s->goal[2 * i + 1];
		reached += dx * dx + dy * dy <= 1.0; // the same test as the dtCrowd runs in units.ts
	}
	printf("{\"scenario\":\"%s\",\"units\":%u,\"ticks\":%u,\"usPerUnitTick\":%.4f,\"tickMs\":%.4f,\"reached\":%.4f,"
		   "\"worstOverlap\":%.6f,\"doorClearSeconds\":%.3f,\"hash\":\"%016llx\"}\n",
		   bc->name, s->unitCount, ticks, elapsed * 1e6 / ticks / s->unitCount, elapsed * 1e3 / ticks,
		   (double)reached / s->unitCount, worst, doorClear, (unsigned long long)wwWorld_Hash(c, w));
	fflush(stdout);
	free(st);
	free(ids);
	wwDestroyContext(c);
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
		printf("{\"ticks\":%d,\"hash\":\"%016llx\"}\n", WW_DETERMINISM_TICKS,
			   (unsigned long long)wwWorld_RunDeterminism(WW_DETERMINISM_TICKS));
		return 0;
	}
	bool write = argc == 3 && strcmp(argv[1], "--write") == 0;
	bool quick = argc == 2 && strcmp(argv[1], "--quick") == 0;
	for (size_t i = 0; i < sizeof(g_cases) / sizeof(g_cases[0]); ++i)
	{
		const BenchCase* bc = g_cases + i;
		if (quick && bc->units > 1024)
			continue;
		wwScenario s;
		wwScenario_Make(&s, bc->kind, bc->units);
		if (write)
			ww_WriteScenario(argv[2], bc, &s);
		else
			ww_RunScenario(bc, &s);
		wwScenario_Free(&s);
	}
	return 0;
}
