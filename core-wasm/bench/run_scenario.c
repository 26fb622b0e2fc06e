// Native scenario runner: replays a scenario file (the core calls a Simulation made
// in wasm, written by server/src/scenario.ts: `wrightwood sim LEVEL --scenario FILE`)
// and prints the state hash, so a document's hash can be compared natively and in
// wasm (tests/integration/sim-native.test.ts).
//
// Usage: run_scenario FILE [--ticks N]     N extra ticks after the recorded calls
// Prints "hash <16 hex digits>"; exit 1 (with the line and the reason) when the file
// is malformed or a call gives another result than it gave in wasm.
//
// A call is replayed by its id in the ABI table (src/wasm_abi.def) through the very
// glue wasm runs (src/wasm_api.c, built here with its pointers as offsets into
// wwAbiMemory): nothing is decoded twice. Input pointers were recorded as the bytes
// they pointed at; they are copied into wwAbiMemory and passed as offsets. Handles
// are compared as numbers, so a scenario is recorded from a fresh core.
#define _POSIX_C_SOURCE 200809L
#include "ww/world.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wasm_abi.h"

#define WW_ABI(name, kind, result, params, doc) result name params;
#include "wasm_abi.def"
#undef WW_ABI

#include "abi_replay.h"

_Static_assert(sizeof(wwUnitDef) == WW_ABI_UNITDEF_SIZE, "wwUnitDef has the wasm layout natively");
_Static_assert(sizeof(wwPlayerDef) == WW_ABI_PLAYERDEF_SIZE, "wwPlayerDef has the wasm layout natively");
_Static_assert(offsetof(wwGroupDef, slots) >= WW_ABI_GROUPDEF_SIZE - 4, "wwGroupDef's fields before slots have the wasm layout");

#define WW_MAX_ARGS 12
#define WW_PAD 64 // zero bytes after each copied argument (the glue reads whole structs)

uint8_t* wwAbiMemory;
static size_t g_memorySize;

typedef struct Runner
{
	int line;
	uint32_t lastWorld; // the last world created
} Runner;

_Noreturn static void ww_Fail(const Runner* r, const char* what)
{
	fprintf(stderr, "run_scenario: line %d: %s\n", r->line, what);
	exit(1);
}

static double ww_Number(const Runner* r, const char* text)
{
	char* end;
	errno = 0;
	double v = strtod(text, &end);
	if (end == text || *end != '\0' || errno == ERANGE)
		ww_Fail(r, "expected a number");
	return v;
}

// The size in bytes a pointer parameter of `type` must point at, given the next argument.
static size_t ww_PointeeSize(const Runner* r, const char* type, double next)
{
	if (strcmp(type, "BYTES") == 0)
		return (size_t)next;
	if (strcmp(type, "POINTS") == 0)
		return 16 * (size_t)next;
	if (strcmp(type, "UNITDEF") == 0)
		return WW_ABI_UNITDEF_SIZE;
	if (strcmp(type, "GROUPDEF") == 0)
		return WW_ABI_GROUPDEF_SIZE;
	if (strcmp(type, "PLAYERDEF") == 0)
		return WW_ABI_PLAYERDEF_SIZE;
	ww_Fail(r, "bytes given for a parameter that is not an input pointer");
	return 0;
}

// Calls export `id` of the table with the arguments a[]; its result as a double (0 for void).
static double ww_Dispatch(const Runner* r, int id, const double* a)
{
	switch (id)
	{
		WW_REPLAY_CASES
		default:
			ww_Fail(r, "not a STATE call (only calls that change state are recorded)");
	}
}

// "call ID NAME RESULT ARG..": ARG is a number or "#hex" (the bytes an input pointer held).
static void ww_Replay(Runner* r, char** tok, int n)
{
	if (n < 4)
		ww_Fail(r, "expected call ID NAME RESULT ARGS..");
	double idValue = ww_Number(r, tok[1]);
	if (!(idValue >= 0 && idValue < WW_ABI_EXPORT_COUNT) || idValue != (int)idValue ||
		strcmp(wwReplayNames[(int)idValue], tok[2]) != 0)
		ww_Fail(r, "the call's table id and name do not match src/wasm_abi.def (recorded by another build?)");
	int id = (int)idValue;
	double recorded = ww_Number(r, tok[3]);
	char** args = tok + 4;
	int count = n - 4;
	// The parameter types, to check each argument.
	char types[128];
	strncpy(types, wwReplayParams[id], sizeof(types) - 1);
	types[sizeof(types) - 1] = '\0';
	char* type[WW_MAX_ARGS];
	int arity = 0;
	char* save = NULL;
	for (char* t = strtok_r(types, " ", &save); t != NULL && arity < WW_MAX_ARGS; t = strtok_r(NULL, " ", &save))
		type[arity++] = t;
	if (count != arity)
		ww_Fail(r, "wrong number of arguments for this call");
	// Numbers first (a pointer's size may depend on the count after it), then the bytes.
	double a[WW_MAX_ARGS];
	size_t need = 8;
	for (int i = 0; i < count; ++i)
	{
		a[i] = args[i][0] == '#' ? 0.0 : ww_Number(r, args[i]);
		if (args[i][0] == '#')
			need += (strlen(args[i]) - 1) / 2 + WW_PAD + 8;
	}
	if (need > g_memorySize)
	{
		wwAbiMemory = realloc(wwAbiMemory, need);
		if (wwAbiMemory == NULL)
			ww_Fail(r, "out of memory");
		g_memorySize = need;
	}
	size_t at = 8; // offset 0 stays the null pointer
	for (int i = 0; i < count; ++i)
	{
		if (args[i][0] != '#')
			continue;
		size_t hex = strlen(args[i]) - 1;
		size_t want = ww_PointeeSize(r, type[i], i + 1 < count ? a[i + 1] : 0);
		if (hex % 2 != 0 || hex / 2 != want)
		{
			char why[160];
			snprintf(why, sizeof(why), "argument %d (%s) holds %zu bytes, %zu expected", i + 1, type[i], hex / 2, want);
			ww_Fail(r, why);
		}
		for (size_t k = 0; k < want; ++k)
		{
			unsigned v;
			if (sscanf(args[i] + 1 + 2 * k, "%2x", &v) != 1)
				ww_Fail(r, "bad hex");
			wwAbiMemory[at + k] = (uint8_t)v;
		}
		memset(wwAbiMemory + at + want, 0, WW_PAD);
		a[i] = (double)at;
		at += (want + WW_PAD + 7) & ~(size_t)7;
	}
	double result = ww_Dispatch(r, id, a);
	if (result != recorded)
	{
		char why[200];
		snprintf(why, sizeof(why), "%s returned %.17g natively, %.17g in wasm (record scenarios from a fresh core)", tok[2],
			result, recorded);
		ww_Fail(r, why);
	}
	if (strcmp(tok[2], "ww_world_create") == 0 && result != 0)
		r->lastWorld = (uint32_t)result;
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
	Runner r = { 0, 0 };
	char* save = NULL;
	for (char* line = strtok_r(text, "\n", &save); line != NULL; line = strtok_r(NULL, "\n", &save))
	{
		r.line += 1;
		char* tok[WW_MAX_ARGS + 5];
		int n = 0;
		char* inner = NULL;
		for (char* t = strtok_r(line, " ", &inner); t != NULL; t = strtok_r(NULL, " ", &inner))
		{
			if (n == WW_MAX_ARGS + 5)
				ww_Fail(&r, "too many fields");
			tok[n++] = t;
		}
		if (n == 0)
			continue;
		if (r.line == 1)
		{
			if (n != 2 || strcmp(tok[0], "wrightwood-scenario") != 0 || strcmp(tok[1], "2") != 0)
				ww_Fail(&r, "not a scenario (expected \"wrightwood-scenario 2\")");
		}
		else if (strcmp(tok[0], "call") == 0)
			ww_Replay(&r, tok, n);
		else
			ww_Fail(&r, "expected \"call\"");
	}
	if (r.lastWorld == 0)
		ww_Fail(&r, "no world was created");
	uint32_t extra = argc == 4 ? (uint32_t)strtoul(argv[3], NULL, 10) : 0;
	ww_world_step(r.lastWorld, extra);
	uint64_t hash = ((uint64_t)ww_world_hash_hi(r.lastWorld) << 32) | ww_world_hash_lo(r.lastWorld);
	if (hash == 0)
		ww_Fail(&r, "the scenario destroys its world (write it before destroying the simulation)");
	printf("hash %016llx\n", (unsigned long long)hash);
	free(wwAbiMemory);
	free(text);
	return 0;
}
