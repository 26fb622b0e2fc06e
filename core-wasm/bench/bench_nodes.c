// Times the node builder natively on a map given as the ww_nodes_build input bytes
// (tests/bench/doom.ts writes them): prints one JSON line.
//   build/bench_nodes INPUT.bin [repeats]
#define _POSIX_C_SOURCE 199309L
#include "ww/nodes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static uint32_t ReadU32(const uint8_t* p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static double Now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(int argc, char** argv)
{
	if (argc < 2)
	{
		fprintf(stderr, "usage: bench_nodes INPUT.bin [repeats]\n");
		return 2;
	}
	FILE* f = fopen(argv[1], "rb");
	if (f == NULL)
	{
		fprintf(stderr, "%s: cannot open\n", argv[1]);
		return 1;
	}
	fseek(f, 0, SEEK_END);
	long size = ftell(f);
	fseek(f, 0, SEEK_SET);
	uint8_t* bytes = malloc((size_t)size);
	if (bytes == NULL || size < 20 || fread(bytes, 1, (size_t)size, f) != (size_t)size)
	{
		fprintf(stderr, "%s: cannot read\n", argv[1]);
		return 1;
	}
	fclose(f);
	uint32_t vertexCount = ReadU32(bytes), lineCount = ReadU32(bytes + 4);
	if ((uint64_t)size != 20 + (uint64_t)vertexCount * 8 + (uint64_t)lineCount * 16)
	{
		fprintf(stderr, "%s: size does not match its counts\n", argv[1]);
		return 1;
	}
	wwNodeVertex* vertices = malloc(vertexCount * sizeof *vertices + 1);
	wwNodeLine* lines = malloc(lineCount * sizeof *lines + 1);
	memcpy(vertices, bytes + 20, vertexCount * 8);
	memcpy(lines, bytes + 20 + vertexCount * 8, lineCount * 16);
	wwNodesDef def = wwDefaultNodesDef();
	def.vertices = vertices;
	def.vertexCount = vertexCount;
	def.lines = lines;
	def.lineCount = lineCount;
	def.sectorCount = ReadU32(bytes + 8);
	int repeats = argc > 2 ? atoi(argv[2]) : 5;
	wwContextDef contextDef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&contextDef);
	double best = 1e30;
	wwNodeBuild* build = NULL;
	for (int i = 0; i < repeats; i++)
	{
		wwDestroyNodeBuild(context, build);
		wwNodesResult result;
		double t0 = Now();
		build = wwBuildNodes(context, &def, &result);
		double t = Now() - t0;
		if (build == NULL)
		{
			fprintf(stderr, "%s\n", result.message);
			return 1;
		}
		best = t < best ? t : best;
	}
	printf("{\"ms\": %.3f, \"nodes\": %u, \"subsectors\": %u, \"segs\": %u, \"work\": %llu}\n", best * 1000.0, build->nodeCount,
		build->subsectorCount, build->segCount, (unsigned long long)build->work);
	wwDestroyNodeBuild(context, build);
	wwDestroyContext(context);
	free(vertices);
	free(lines);
	free(bytes);
	return 0;
}
