// Sector-at-point benchmark.
//   bench_locate BLOB_FILE POINTS_FILE [repeat]     POINTS_FILE: raw little-endian f64 x,y pairs
//   bench_locate --synthetic [count] [repeat] [--write BLOB_OUT POINTS_OUT]
// Prints JSON lines: the indexed batch timing (best of repeat, checksum = sum of
// results so JS can compare wasm and native), brute-force crossing vs quadrant on
// a subset (justifies the default whole-sector method), and index statistics.
#define _POSIX_C_SOURCE 199309L
#include "scenes.h"
#include "ww/level.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint8_t* readFile(const char* path, size_t* size)
{
	FILE* f = fopen(path, "rb");
	if (f == NULL)
		return NULL;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	uint8_t* data = malloc(n > 0 ? (size_t)n : 1);
	if (data == NULL || fread(data, 1, (size_t)n, f) != (size_t)n)
	{
		fclose(f);
		free(data);
		return NULL;
	}
	fclose(f);
	*size = (size_t)n;
	return data;
}

static int writeFile(const char* path, const void* data, size_t size)
{
	FILE* f = fopen(path, "wb");
	if (f == NULL)
		return 0;
	size_t n = fwrite(data, 1, size, f);
	fclose(f);
	return n == size;
}

int main(int argc, char** argv)
{
	if (argc < 2)
	{
		fprintf(stderr,
			"usage: bench_locate BLOB_FILE POINTS_FILE [repeat]\n"
			"       bench_locate --synthetic [count] [repeat] [--write BLOB_OUT POINTS_OUT]\n");
		return 2;
	}
	uint8_t* blob;
	size_t blobSize;
	double* xy;
	size_t count;
	int repeat = 5;
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	bool synthetic = strcmp(argv[1], "--synthetic") == 0;
	if (synthetic)
	{
		count = argc > 2 ? (size_t)atol(argv[2]) : 4000000;
		repeat = argc > 3 ? atoi(argv[3]) : 5;
		blob = wwSceneSynthetic(41, 41, &blobSize);
		xy = NULL; // filled after loading, from the level bounds
	}
	else
	{
		if (argc < 3)
			return 2;
		blob = readFile(argv[1], &blobSize);
		size_t pointBytes = 0;
		xy = (double*)readFile(argv[2], &pointBytes);
		if (blob == NULL || xy == NULL)
		{
			fprintf(stderr, "cannot read input files\n");
			return 2;
		}
		count = pointBytes / 16;
		repeat = argc > 3 ? atoi(argv[3]) : 5;
	}
	repeat = repeat < 1 ? 1 : repeat;

	wwLevelDef def = wwDefaultLevelDef();
	if (getenv("WW_CELLS_PER_EDGE") != NULL)
		def.cellsPerEdge = atof(getenv("WW_CELLS_PER_EDGE")); // for tuning runs
	def.blob = blob;
	def.size = blobSize;
	wwLoadResult result;
	double t0 = now();
	wwLevelId id = wwCreateLevel(context, &def, &result);
	double loadSeconds = now() - t0;
	if (id.index1 == 0)
	{
		fprintf(stderr, "load failed (%d): %s\n", result.code, result.message);
		return 1;
	}
	wwLevelStats st = wwLevel_GetStats(context, id);
	if (synthetic)
	{
		xy = malloc(16 * count);
		wwRandom rng = { 2024 };
		for (size_t i = 0; i < count; ++i)
		{
			xy[2 * i] = wwRandom_Range(&rng, st.boundsMinX, st.boundsMaxX);
			xy[2 * i + 1] = wwRandom_Range(&rng, st.boundsMinY, st.boundsMaxY);
		}
		for (int a = 4; a + 2 < argc; ++a)
		{
			if (strcmp(argv[a], "--write") == 0)
			{
				if (!writeFile(argv[a + 1], blob, blobSize) || !writeFile(argv[a + 2], xy, 16 * count))
					return 1;
			}
		}
	}

	int32_t* out = malloc(sizeof(int32_t) * (count ? count : 1));
	double best = 1e30;
	long long checksum = 0;
	for (int r = 0; r < repeat; ++r)
	{
		double start = now();
		wwLevel_SectorAtBatch(context, id, xy, (uint32_t)count, out);
		double seconds = now() - start;
		best = seconds < best ? seconds : best;
	}
	for (size_t i = 0; i < count; ++i)
		checksum += out[i];
	printf("{\"queries\":%zu,\"seconds\":%.6f,\"qps\":%.0f,\"checksum\":%lld}\n", count, best, count / best, checksum);

	// Brute force on a subset: both whole-sector methods over every sector.
	size_t subset = count < 4000 ? count : 4000;
	int agree = 1;
	double times[2] = { 1e30, 1e30 };
	for (int m = 0; m < 2; ++m)
	{
		wwLocateMethod method = m == 0 ? WW_LOCATE_BRUTE_CROSSING : WW_LOCATE_BRUTE_QUADRANT;
		for (int r = 0; r < 3; ++r)
		{
			double start = now();
			long long sum = 0;
			for (size_t i = 0; i < subset; ++i)
			{
				int32_t s = wwLevel_SectorAtMethod(context, id, wwMakeVec2(xy[2 * i], xy[2 * i + 1]), method);
				sum += s;
				agree &= s == out[i];
			}
			double seconds = now() - start;
			times[m] = seconds < times[m] ? seconds : times[m];
			if (sum == 42)
				fprintf(stderr, " "); // keep the loop observable
		}
	}
	printf("{\"bruteSubset\":%zu,\"crossingQps\":%.0f,\"quadrantQps\":%.0f,\"crossingOverQuadrant\":%.3f,"
		   "\"indexedOverCrossing\":%.0f,\"agreeWithIndexed\":%s}\n",
		subset, subset / times[0], subset / times[1], times[1] / times[0], (count / best) / (subset / times[0]),
		agree ? "true" : "false");
	wwMemoryStats ms = wwContext_GetMemoryStats(context);
	printf("{\"sectors\":%u,\"edges\":%u,\"gridWidth\":%u,\"gridHeight\":%u,\"cellSize\":%u,\"mixedCells\":%u,"
		   "\"cellEdgeEntries\":%u,\"candidates\":%u,\"levelBytes\":%zu,\"peakBytes\":%zu,\"loadSeconds\":%.4f}\n",
		st.sectorCount, st.edgeCount, st.gridWidth, st.gridHeight, st.cellSize, st.mixedCells, st.cellEdgeEntries,
		st.candidateEntries, st.heapBytes, ms.bytesPeak, loadSeconds);
	wwDestroyLevel(context, id);
	wwDestroyContext(context);
	free(out);
	free(xy);
	free(blob);
	return agree ? 0 : 1;
}
