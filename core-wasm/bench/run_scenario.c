// Native scenario runner: replays a scenario file (the core calls a Simulation made
// in wasm, written by server/src/scenario.ts: `wrightwood sim LEVEL --scenario FILE`)
// against the same C API and prints the state hash, so a document's hash can be
// compared natively and in wasm (tests/integration/sim-native.test.ts).
//
// Usage: run_scenario FILE [--ticks N]     N extra ticks after the recorded calls
// Prints "hash <16 hex digits>"; exit 1 (with the line and the reason) when the file
// is malformed or a call gives another result than it gave in wasm.
//
// Each call is decoded as src/wasm_api.c decodes it (handles are u32: generation << 16 |
// slot + 1); the handles recorded in wasm are mapped to the ones created here.
#define _POSIX_C_SOURCE 200809L
#include "ww/world.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WW_MAX_TOKENS (8 + 2 * WW_MAX_ORDER_POINTS)

typedef struct HandleMap
{
	uint32_t* from;
	uint32_t* to;
	uint32_t count, capacity;
} HandleMap;

typedef struct Runner
{
	wwContext* context;
	HandleMap levels, worlds, units, groups;
	uint8_t* blobs[64];
	uint32_t blobCount;
	uint32_t lastWorld; // native handle of the last world created
	int line;
} Runner;

static void ww_Fail(const Runner* r, const char* what)
{
	fprintf(stderr, "run_scenario: line %d: %s\n", r->line, what);
	exit(1);
}

static void ww_MapAdd(HandleMap* m, uint32_t from, uint32_t to)
{
	if (m->count == m->capacity)
	{
		m->capacity = m->capacity ? 2 * m->capacity : 64;
		m->from = realloc(m->from, sizeof(uint32_t) * m->capacity);
		m->to = realloc(m->to, sizeof(uint32_t) * m->capacity);
		if (m->from == NULL || m->to == NULL)
			exit(1);
	}
	m->from[m->count] = from;
	m->to[m->count] = to;
	m->count++;
}

// The native handle for a recorded one; 0 stays 0, an unknown handle maps to a value
// no live object has (the call then fails as the stale handle did in wasm).
static uint32_t ww_Map(const HandleMap* m, uint32_t from)
{
	if (from == 0)
		return 0;
	for (uint32_t i = m->count; i > 0; --i)
	{
		if (m->from[i - 1] == from)
			return m->to[i - 1];
	}
	return 0xffffffffu;
}

static wwWorldId ww_WorldOf(uint32_t h)
{
	wwWorldId id = { (uint16_t)(h & 0xffff), (uint16_t)(h >> 16) };
	return id;
}

static wwUnitId ww_UnitOf(uint32_t world, uint32_t h)
{
	wwUnitId id = { (uint16_t)(h & 0xffff), (uint16_t)(world & 0xffff), (uint16_t)(h >> 16) };
	return id;
}

static wwGroupId ww_GroupOf(uint32_t world, uint32_t h)
{
	wwGroupId id = { (uint16_t)(h & 0xffff), (uint16_t)(world & 0xffff), (uint16_t)(h >> 16) };
	return id;
}

static uint32_t ww_PackUnit(wwUnitId id)
{
	return ((uint32_t)id.generation << 16) | id.index1;
}

// A token: a number, or "[a,b,...]" (values into `array`, count into *count).
static double ww_Number(const Runner* r, const char* text)
{
	char* end;
	errno = 0;
	double v = strtod(text, &end);
	if (end == text || *end != '\0' || errno == ERANGE)
		ww_Fail(r, "expected a number");
	return v;
}

static uint32_t ww_Array(const Runner* r, char* text, double* array, uint32_t capacity)
{
	size_t n = strlen(text);
	if (n < 2 || text[0] != '[' || text[n - 1] != ']')
		ww_Fail(r, "expected an array [a,b,..]");
	text[n - 1] = '\0';
	uint32_t count = 0;
	char* save = NULL;
	for (char* item = strtok_r(text + 1, ",", &save); item != NULL; item = strtok_r(NULL, ",", &save))
	{
		if (count == capacity)
			ww_Fail(r, "array too long");
		array[count++] = ww_Number(r, item);
	}
	return count;
}

static uint32_t ww_U32(const Runner* r, const char* text)
{
	double v = ww_Number(r, text);
	if (!(v >= 0.0 && v <= 4294967295.0) || v != (double)(uint32_t)v)
		ww_Fail(r, "expected a u32");
	return (uint32_t)v;
}

static void ww_LoadLevel(Runner* r, char** tok, int n)
{
	if (n != 4 || r->blobCount == 64)
		ww_Fail(r, "level HANDLE CELLS_PER_EDGE HEX");
	uint32_t recorded = ww_U32(r, tok[1]);
	double cells = ww_Number(r, tok[2]);
	size_t hex = strlen(tok[3]);
	if (hex % 2 != 0)
		ww_Fail(r, "odd hex length");
	uint8_t* blob = malloc(hex / 2 + 1);
	for (size_t i = 0; i < hex / 2; ++i)
	{
		unsigned v;
		if (sscanf(tok[3] + 2 * i, "%2x", &v) != 1)
			ww_Fail(r, "bad hex");
		blob[i] = (uint8_t)v;
	}
	r->blobs[r->blobCount++] = blob;
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = hex / 2;
	if (cells > 0.0 && cells <= 64.0)
		def.cellsPerEdge = cells; // as ww_level_load
	wwLoadResult result;
	wwLevelId id = wwCreateLevel(r->context, &def, &result);
	if (id.index1 == 0)
		ww_Fail(r, result.message);
	ww_MapAdd(&r->levels, recorded, wwStoreLevelId(id));
}

// One recorded call, decoded as src/wasm_api.c does; returns the native result.
static double ww_Call(Runner* r, const char* name, char** a, int n)
{
	wwContext* c = r->context;
	if (strcmp(name, "ww_world_create") == 0 && n == 3)
	{
		wwWorldDef def = wwDefaultWorldDef();
		def.level = wwLoadLevelId(ww_Map(&r->levels, ww_U32(r, a[0])));
		double dt = ww_Number(r, a[1]);
		uint32_t budget = ww_U32(r, a[2]);
		if (dt > 0.0)
			def.timeStep = dt;
		if (budget > 0)
			def.pathBudget = budget;
		wwWorldId id = wwCreateWorld(c, &def);
		return (double)(((uint32_t)id.generation << 16) | id.index1);
	}
	uint32_t world = n > 0 ? ww_Map(&r->worlds, ww_U32(r, a[0])) : 0;
	if (strcmp(name, "ww_world_set_seed") == 0 && n == 2)
		return wwWorld_SetSeed(c, ww_WorldOf(world), ww_U32(r, a[1]));
	if (strcmp(name, "ww_world_destroy") == 0 && n == 1)
	{
		wwDestroyWorld(c, ww_WorldOf(world));
		return 0;
	}
	if (strcmp(name, "ww_world_step") == 0 && n == 2)
	{
		for (uint32_t i = ww_U32(r, a[1]); i > 0; --i)
			wwWorld_Step(c, ww_WorldOf(world));
		return 0;
	}
	if (strcmp(name, "ww_world_create_group") == 0 && n == 5)
	{
		double shape = ww_Number(r, a[1]);
		if (shape < 0 || shape > WW_FORMATION_WEDGE || shape != (int)shape)
			return 0;
		wwGroupDef def = wwDefaultGroupDef();
		def.shape = (wwFormationShape)(int)shape;
		def.spacing = ww_Number(r, a[2]);
		def.turnRate = ww_Number(r, a[3]);
		def.facing = ww_Number(r, a[4]);
		wwGroupId id = wwWorld_CreateGroup(c, ww_WorldOf(world), &def);
		return (double)(((uint32_t)id.generation << 16) | id.index1);
	}
	if (strcmp(name, "ww_world_create_unit") == 0 && n == 2)
	{
		double d[16];
		if (ww_Array(r, a[1], d, 16) != 16)
			ww_Fail(r, "a unit def has 16 numbers");
		wwUnitDef def = wwDefaultUnitDef();
		def.position = wwMakeVec2(d[0], d[1]);
		def.heading = d[2];
		def.hardRadius = d[3];
		def.softRadius = d[4];
		def.height = d[5];
		def.stepHeight = d[6];
		def.maxSpeed = d[7];
		def.acceleration = d[8];
		def.deceleration = d[9];
		def.turnRate = d[10];
		def.turnRadius = d[11];
		def.arriveDistance = d[12];
		if (!(d[13] >= -2147483648.0 && d[13] <= 2147483647.0) || !(d[14] >= 0.0 && d[14] <= 4294967295.0) ||
			!(d[15] >= 0.0 && d[15] <= 4294967295.0))
			return 0;
		def.priority = (int32_t)d[13];
		def.group = ww_GroupOf(world, ww_Map(&r->groups, (uint32_t)d[14]));
		def.userTag = (uint32_t)d[15];
		return ww_PackUnit(wwWorld_CreateUnit(c, ww_WorldOf(world), &def));
	}
	uint32_t second = n > 1 && a[1][0] != '[' ? ww_U32(r, a[1]) : 0;
	if (strcmp(name, "ww_group_move_to") == 0 && n == 4)
		return wwGroup_MoveTo(c, ww_GroupOf(world, ww_Map(&r->groups, second)), wwMakeVec2(ww_Number(r, a[2]), ww_Number(r, a[3])));
	if (strcmp(name, "ww_group_add_unit") == 0 && n == 3)
		return wwGroup_AddUnit(c, ww_GroupOf(world, ww_Map(&r->groups, second)), ww_UnitOf(world, ww_Map(&r->units, ww_U32(r, a[2]))));
	wwUnitId unit = ww_UnitOf(world, ww_Map(&r->units, second));
	if (strcmp(name, "ww_unit_move_to") == 0 && n == 4)
		return wwUnit_MoveTo(c, unit, wwMakeVec2(ww_Number(r, a[2]), ww_Number(r, a[3])));
	if (strcmp(name, "ww_unit_stop") == 0 && n == 2)
		return wwUnit_Stop(c, unit);
	if (strcmp(name, "ww_unit_hold") == 0 && n == 2)
		return wwUnit_Hold(c, unit);
	bool waypoints = strcmp(name, "ww_unit_follow_waypoints") == 0 && n == 4;
	bool patrol = strcmp(name, "ww_unit_patrol") == 0 && n == 5;
	if (waypoints || patrol)
	{
		double xy[2 * WW_MAX_ORDER_POINTS];
		uint32_t count = ww_U32(r, a[3]);
		if (count == 0 || count > WW_MAX_ORDER_POINTS || ww_Array(r, a[2], xy, 2 * WW_MAX_ORDER_POINTS) != 2 * count)
			return 0; // as ww_ReadPoints
		wwVec2 p[WW_MAX_ORDER_POINTS];
		for (uint32_t i = 0; i < count; ++i)
			p[i] = wwMakeVec2(xy[2 * i], xy[2 * i + 1]);
		if (waypoints)
			return wwUnit_FollowWaypoints(c, unit, p, count);
		return wwUnit_Patrol(c, unit, p, count, (wwPatrolMode)(int)ww_Number(r, a[4]));
	}
	ww_Fail(r, "unknown call (or wrong argument count)");
	return 0;
}

static void ww_Record(Runner* r, char** tok, int n)
{
	if (n < 3)
		ww_Fail(r, "call NAME RESULT ARGS..");
	const char* name = tok[1];
	uint32_t recorded = (uint32_t)ww_Number(r, tok[2]);
	double result = ww_Call(r, name, tok + 3, n - 3);
	uint32_t got = (uint32_t)result;
	// Handles: both 0 (refused) or both live; other results must match exactly.
	bool creates = strcmp(name, "ww_world_create") == 0 || strcmp(name, "ww_world_create_group") == 0 ||
				   strcmp(name, "ww_world_create_unit") == 0;
	if (creates ? (recorded == 0) != (got == 0) : (double)recorded != result)
	{
		char why[160];
		snprintf(why, sizeof(why), "%s returned %u natively, %u in wasm", name, got, recorded);
		ww_Fail(r, why);
	}
	if (strcmp(name, "ww_world_create") == 0 && got != 0)
	{
		ww_MapAdd(&r->worlds, recorded, got);
		r->lastWorld = got;
	}
	else if (strcmp(name, "ww_world_create_group") == 0 && got != 0)
		ww_MapAdd(&r->groups, recorded, got);
	else if (strcmp(name, "ww_world_create_unit") == 0 && got != 0)
		ww_MapAdd(&r->units, recorded, got);
}

int main(int argc, char** argv)
{
	if (argc != 2 && !(argc == 4 && strcmp(argv[2], "--ticks") == 0))
	{
		fprintf(stderr, "usage: run_scenario FILE [--ticks N]\n");
		return 2;
	}
	FILE* f = fopen(argv[1], "rb");
	if (f == NULL)
	{
		fprintf(stderr, "run_scenario: cannot open %s\n", argv[1]);
		return 1;
	}
	fseek(f, 0, SEEK_END);
	long size = ftell(f);
	fseek(f, 0, SEEK_SET);
	char* text = malloc((size_t)size + 1);
	if (text == NULL || fread(text, 1, (size_t)size, f) != (size_t)size)
		return 1;
	fclose(f);
	text[size] = '\0';
	Runner r;
	memset(&r, 0, sizeof(r));
	wwContextDef cd = wwDefaultContextDef();
	r.context = wwCreateContext(&cd);
	char* save = NULL;
	for (char* line = strtok_r(text, "\n", &save); line != NULL; line = strtok_r(NULL, "\n", &save))
	{
		r.line += 1;
		char* tok[WW_MAX_TOKENS];
		int n = 0;
		char* inner = NULL;
		for (char* t = strtok_r(line, " ", &inner); t != NULL; t = strtok_r(NULL, " ", &inner))
		{
			if (n == WW_MAX_TOKENS)
				ww_Fail(&r, "too many fields");
			tok[n++] = t;
		}
		if (n == 0)
			continue;
		if (r.line == 1)
		{
			if (n != 2 || strcmp(tok[0], "wrightwood-scenario") != 0 || strcmp(tok[1], "1") != 0)
				ww_Fail(&r, "not a scenario (expected \"wrightwood-scenario 1\")");
		}
		else if (strcmp(tok[0], "level") == 0)
			ww_LoadLevel(&r, tok, n);
		else if (strcmp(tok[0], "call") == 0)
			ww_Record(&r, tok, n);
		else
			ww_Fail(&r, "expected \"level\" or \"call\"");
	}
	if (r.lastWorld == 0)
		ww_Fail(&r, "no world was created");
	wwWorldId world = ww_WorldOf(r.lastWorld);
	if (!wwWorld_IsValid(r.context, world))
		ww_Fail(&r, "the scenario destroys its world (write it before destroying the simulation)");
	uint32_t extra = argc == 4 ? (uint32_t)strtoul(argv[3], NULL, 10) : 0;
	for (uint32_t i = 0; i < extra; ++i)
		wwWorld_Step(r.context, world);
	printf("hash %016llx\n", (unsigned long long)wwWorld_Hash(r.context, world));
	wwDestroyContext(r.context);
	for (uint32_t i = 0; i < r.blobCount; ++i)
		free(r.blobs[i]);
	free(text);
	return 0;
}
