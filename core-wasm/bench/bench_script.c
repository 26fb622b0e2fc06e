// Script VM benchmark runner (native): loads a compiled level blob with scripts (written
// by tests/bench/scripts.ts), steps a world and prints one JSON line:
//   {"tickMs": [CPU ms of each tick], "hash": "<hex>", "last": "<the last line the scripts printed>"}
// Built with WW_SCRIPT_BENCH (no instruction budgets: a benchmark program runs to its end
// in one tick), like build/core_bench.wasm, the wasm it is compared with.
// Usage: bench_script LEVEL.wwlv TICKS
#define _POSIX_C_SOURCE 199309L
#include "ww/level.h"
#include "ww/script.h"
#include "ww/world.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

// CPU time, as Lua's os.clock measures its side: on a shared machine, time this
// process was not running does not count against it.
static double ww_Now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
	return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

int main(int argc, char** argv)
{
	if (argc != 3)
	{
		fprintf(stderr, "usage: bench_script LEVEL.wwlv TICKS\n");
		return 2;
	}
	FILE* f = fopen(argv[1], "rb");
	if (f == NULL)
		return 1;
	fseek(f, 0, SEEK_END);
	long size = ftell(f);
	fseek(f, 0, SEEK_SET);
	uint8_t* blob = malloc((size_t)size);
	if (fread(blob, 1, (size_t)size, f) != (size_t)size)
		return 1;
	fclose(f);
	int ticks = atoi(argv[2]);
	wwContextDef cd = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cd);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = (size_t)size;
	wwLoadResult r;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(c, &def, &r);
	if (r.code != WW_LOAD_OK)
	{
		fprintf(stderr, "load failed: %s\n", r.message);
		return 1;
	}
	wwWorldId w = wwCreateWorld(c, &wd);
	char last[256] = "";
	printf("{\"tickMs\":[");
	for (int t = 0; t < ticks; ++t)
	{
		double t0 = ww_Now();
		wwWorld_Step(c, w);
		double ms = ww_Now() - t0;
		printf("%s%.6f", t ? "," : "", ms);
		uint32_t logSize, dropped;
		const uint8_t* log = wwWorld_GetScriptLog(c, w, &logSize, &dropped);
		for (uint32_t at = 0; at + 16 <= logSize;)
		{
			uint32_t h[4];
			memcpy(h, log + at, 16);
			size_t n = h[3] < sizeof(last) - 1 ? h[3] : sizeof(last) - 1;
			memcpy(last, log + at + 16, n);
			last[n] = 0;
			at += 16 + ((h[3] + 3) & ~3u);
		}
		wwWorld_ClearScriptLog(c, w);
	}
	printf("],\"hash\":\"%016llx\",\"last\":\"%s\"}\n", (unsigned long long)wwWorld_Hash(c, w), last);
	wwDestroyContext(c);
	free(blob);
	return 0;
}
