// Blob validation: every error code, truncation at every length, random corruption,
// unaligned input, handles and memory accounting.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"

#include <stdlib.h>
#include <string.h>

// Two rooms layout: V = 8, S = 2, L = 2, E = 8.
#define TR_VERTS 32
#define TR_SECTORS (32 + 8 * 8)
#define TR_LOOPS (TR_SECTORS + 24 * 2)
#define TR_EDGES (TR_LOOPS + 8 * 2)

static void put32(uint8_t* p, uint32_t v)
{
	p[0] = (uint8_t)v, p[1] = (uint8_t)(v >> 8), p[2] = (uint8_t)(v >> 16), p[3] = (uint8_t)(v >> 24);
}

// Load a copy of the two-rooms blob patched at `offset` with `value`; return the code.
static wwLoadError loadPatched(uint32_t offset, uint32_t value, wwLoadResult* r)
{
	size_t size;
	uint8_t* blob = wwSceneTwoRooms(&size);
	put32(blob + offset, value);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLevelId id = wwCreateLevel(context, &def, r);
	wwDestroyLevel(context, id);
	wwDestroyContext(context);
	free(blob);
	return r->code;
}

static int errorCodes(void)
{
	wwLoadResult r;
	ENSURE_EQ_INT(loadPatched(0, 0x564c5758, &r), WW_LOAD_BAD_MAGIC); // "XWLV"
	ENSURE_EQ_INT(loadPatched(4, 0x00200003, &r), WW_LOAD_BAD_VERSION); // version 3 (1 and 2 are read)
	ENSURE_EQ_INT(r.byteOffset, 4);
	ENSURE_EQ_INT(loadPatched(4, 0x00210001, &r), WW_LOAD_BAD_VERSION);
	ENSURE_EQ_INT(r.byteOffset, 6);
	ENSURE_EQ_INT(loadPatched(8, 255, &r), WW_LOAD_SIZE_MISMATCH); // totalSize < length
	ENSURE_EQ_INT(loadPatched(8, 257, &r), WW_LOAD_TRUNCATED); // totalSize > length
	ENSURE(strcmp(r.message, "blob truncated: totalSize 257 exceeds blob length (256) at byte 8") == 0);
	ENSURE_EQ_INT(loadPatched(12, 9, &r), WW_LOAD_SIZE_MISMATCH); // counts disagree with size
	ENSURE_EQ_INT(loadPatched(12, (1u << 20) + 1, &r), WW_LOAD_COUNT_OVER_LIMIT);
	ENSURE_EQ_INT(r.byteOffset, 12);
	ENSURE_EQ_INT(loadPatched(24, (1u << 23) + 1, &r), WW_LOAD_COUNT_OVER_LIMIT);
	ENSURE_EQ_INT(r.byteOffset, 24);
	ENSURE_EQ_INT(loadPatched(28, 1, &r), WW_LOAD_RESERVED_NOT_ZERO);
	ENSURE_EQ_INT(loadPatched(TR_VERTS + 12, (1u << 20) + 1, &r), WW_LOAD_VALUE_OUT_OF_RANGE);
	ENSURE_EQ_INT(r.byteOffset, TR_VERTS + 12);
	ENSURE_EQ_INT(loadPatched(TR_VERTS, (uint32_t)-(1 << 20), &r), WW_LOAD_OK); // limit itself is fine
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 4, (uint32_t)-(1 << 21), &r), WW_LOAD_VALUE_OUT_OF_RANGE);
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 8, 256, &r), WW_LOAD_VALUE_OUT_OF_RANGE);
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 24 + 12, 0, &r), WW_LOAD_BAD_SECTOR_LOOPS);
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 16, 0, &r), WW_LOAD_BAD_SECTOR_LOOPS);
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 24 + 16, 2, &r), WW_LOAD_BAD_SECTOR_LOOPS);
	ENSURE_EQ_INT(loadPatched(TR_SECTORS + 20, 4, &r), WW_LOAD_RESERVED_NOT_ZERO);
	ENSURE_EQ_INT(loadPatched(TR_LOOPS + 8, 3, &r), WW_LOAD_BAD_LOOP_EDGES);
	ENSURE_EQ_INT(loadPatched(TR_LOOPS + 4, 2, &r), WW_LOAD_BAD_LOOP_EDGES);
	ENSURE_EQ_INT(r.byteOffset, TR_LOOPS + 4);
	ENSURE_EQ_INT(loadPatched(TR_LOOPS + 12, 5, &r), WW_LOAD_BAD_LOOP_EDGES);
	ENSURE_EQ_INT(loadPatched(TR_EDGES + 12 * 3, 9001, &r), WW_LOAD_BAD_VERTEX_INDEX);
	ENSURE(strcmp(r.message, "vertex index 9001 out of range (V = 8) at byte 196") == 0);
	ENSURE_EQ_INT(loadPatched(TR_EDGES + 4, 2, &r), WW_LOAD_BAD_NEIGHBOR);
	ENSURE_EQ_INT(loadPatched(TR_EDGES + 4, (uint32_t)-2, &r), WW_LOAD_BAD_NEIGHBOR);
	ENSURE_EQ_INT(loadPatched(TR_EDGES + 12, 0, &r), WW_LOAD_ZERO_LENGTH_EDGE); // edge 0: v0 -> v0
	ENSURE_EQ_INT(r.byteOffset, TR_EDGES);
	ENSURE(strcmp(r.message, "zero-length edge 0 (both ends vertex 0) at byte 160") == 0);
	ENSURE_EQ_INT(loadPatched(TR_EDGES + 8, 0xffffffffu, &r), WW_LOAD_OK); // edge flags are free

	// Too small, null blob.
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	uint8_t tiny[8] = { 'W', 'W', 'L', 'V' };
	def.blob = tiny;
	def.size = sizeof(tiny);
	ENSURE(wwCreateLevel(context, &def, &r).index1 == 0);
	ENSURE_EQ_INT(r.code, WW_LOAD_TRUNCATED);
	def.blob = NULL;
	def.size = 100;
	ENSURE(wwCreateLevel(context, &def, &r).index1 == 0);
	ENSURE_EQ_INT(r.code, WW_LOAD_TRUNCATED);
	wwDestroyContext(context);

	// Out of memory: a tight context limit, then a full level pool.
	size_t size;
	uint8_t* blob = wwSceneSynthetic(4, 4, &size);
	cdef.memoryLimit = 4096;
	context = wwCreateContext(&cdef);
	def.blob = blob;
	def.size = size;
	ENSURE(wwCreateLevel(context, &def, &r).index1 == 0);
	ENSURE_EQ_INT(r.code, WW_LOAD_OUT_OF_MEMORY);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1); // nothing leaked
	wwDestroyContext(context);
	cdef.memoryLimit = 0;
	context = wwCreateContext(&cdef);
	for (int i = 0; i < WW_MAX_LEVELS; ++i)
		ENSURE(wwCreateLevel(context, &def, &r).index1 != 0);
	ENSURE(wwCreateLevel(context, &def, &r).index1 == 0);
	ENSURE_EQ_INT(r.code, WW_LOAD_OUT_OF_MEMORY);
	wwDestroyContext(context);
	free(blob);
	return 0;
}

static int truncationEverywhere(void)
{
	size_t size;
	uint8_t* blob = wwSceneHoleIsland(&size);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	for (size_t n = 0; n < size; ++n)
	{
		// Exact-size heap copies so ASan sees any read past the end.
		uint8_t* copy = malloc(n ? n : 1);
		memcpy(copy, blob, n);
		wwLevelDef def = wwDefaultLevelDef();
		def.blob = copy;
		def.size = n;
		wwLoadResult r;
		wwLevelId id = wwCreateLevel(context, &def, &r);
		ENSURE(id.index1 == 0);
		ENSURE(r.code == WW_LOAD_TRUNCATED || r.code == WW_LOAD_SIZE_MISMATCH);
		free(copy);
	}
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
	wwDestroyContext(context);
	free(blob);
	return 0;
}

static int randomCorruption(void)
{
	size_t size;
	uint8_t* blob = wwSceneSynthetic(3, 3, &size);
	wwContextDef cdef = wwDefaultContextDef();
	cdef.memoryLimit = 64u << 20;
	wwContext* context = wwCreateContext(&cdef);
	wwRandom rng = { 12345 };
	uint8_t* copy = malloc(size);
	int loaded = 0;
	for (int iter = 0; iter < 3000; ++iter)
	{
		memcpy(copy, blob, size);
		int flips = 1 + (int)(wwRandom_Next(&rng) % 4);
		for (int f = 0; f < flips; ++f)
		{
			// Bias towards the header and edge records where the interesting checks are.
			size_t at = wwRandom_Next(&rng) % size;
			copy[at] = (uint8_t)wwRandom_Next(&rng);
		}
		wwLevelDef def = wwDefaultLevelDef();
		def.blob = copy;
		def.size = size;
		wwLoadResult r;
		wwLevelId id = wwCreateLevel(context, &def, &r);
		ENSURE((id.index1 != 0) == (r.code == WW_LOAD_OK));
		ENSURE(r.message[WW_MAX_ERROR_MESSAGE - 1] == 0 || strlen(r.message) < WW_MAX_ERROR_MESSAGE);
		if (id.index1 != 0)
		{
			loaded++;
			wwLevelStats st = wwLevel_GetStats(context, id);
			for (int q = 0; q < 50; ++q)
			{
				wwVec2 p = { wwRandom_Range(&rng, st.boundsMinX - 10, st.boundsMaxX + 10),
					wwRandom_Range(&rng, st.boundsMinY - 10, st.boundsMaxY + 10) };
				int32_t a = wwLevel_SectorAt(context, id, p);
				ENSURE(a >= -1 && a < (int32_t)st.sectorCount);
				wwWallHit hit;
				wwLevel_NearestWall(context, id, p, -1, &hit);
				wwSlideResult sr;
				wwLevel_Slide(context, id, p, wwMakeVec2(30, -20), 8, &sr);
			}
			wwDestroyLevel(context, id);
		}
	}
	ENSURE(loaded > 0); // coordinate and flag bytes survive corruption often
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
	free(copy);
	free(blob);
	wwDestroyContext(context);
	return 0;
}

static int handlesAndAlignment(void)
{
	size_t size;
	uint8_t* blob = wwSceneTwoRooms(&size);
	uint8_t* shifted = malloc(size + 3);
	memcpy(shifted + 3, blob, size); // odd address: reads must not assume alignment
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = shifted + 3;
	def.size = size;
	wwLoadResult r;
	wwLevelId id = wwCreateLevel(context, &def, &r);
	ENSURE(id.index1 != 0 && r.code == WW_LOAD_OK);
	ENSURE_EQ_INT(wwLevel_GetSectorCount(context, id), 2);
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(150, 50)), 1);
	wwSectorInfo info;
	ENSURE(wwLevel_GetSector(context, id, 1, &info));
	ENSURE(info.floor == 16 && info.ceiling == 128 && info.light == 200 && info.loopCount == 1 && info.edgeCount == 4);
	ENSURE_EQ_INT(info.doubleArea, 20000);
	ENSURE(!wwLevel_GetSector(context, id, 2, &info));
	wwLevelId packed = wwLoadLevelId(wwStoreLevelId(id));
	ENSURE(packed.index1 == id.index1 && packed.generation == id.generation);

	wwDestroyLevel(context, id);
	ENSURE(!wwLevel_IsValid(context, id));
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(150, 50)), -1);
	ENSURE_EQ_INT(wwLevel_GetSectorCount(context, id), 0);
	wwDestroyLevel(context, id); // double destroy is ignored
	wwLevelId again = wwCreateLevel(context, &def, &r);
	ENSURE(again.index1 == id.index1 && again.generation != id.generation); // same slot, new generation
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(150, 50)), -1); // old id still stale
	ENSURE_EQ_INT(wwLevel_SectorAt(context, again, wwMakeVec2(150, 50)), 1);
	ENSURE_EQ_INT(wwLevel_SectorAt(context, wwNullLevelId, wwMakeVec2(150, 50)), -1);
	wwLevelId bogus = { 999, 1 };
	ENSURE_EQ_INT(wwLevel_SectorAt(context, bogus, wwMakeVec2(150, 50)), -1);
	wwWallHit hit;
	ENSURE(!wwLevel_NearestWall(context, bogus, wwMakeVec2(1, 1), -1, &hit));
	wwLevelStats st = wwLevel_GetStats(context, again);
	ENSURE(st.heapBytes > 0 && st.gridWidth > 0);
	wwMemoryStats ms = wwContext_GetMemoryStats(context);
	ENSURE(ms.bytesPeak >= ms.bytesInUse && ms.bytesInUse >= st.heapBytes);
	wwDestroyLevel(context, again);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
	wwDestroyContext(context);
	free(shifted);
	free(blob);
	ENSURE(strncmp(wwGetBuildId(), "ww-core 0.1.0 ", 14) == 0);
	return 0;
}

typedef struct HookCounts
{
	int allocs, frees, logs;
	char lastLog[200];
} HookCounts;

static void* countingAlloc(size_t size, void* user)
{
	((HookCounts*)user)->allocs++;
	return malloc(size);
}

static void countingFree(void* p, void* user)
{
	((HookCounts*)user)->frees++;
	free(p);
}

static void countingLog(const char* message, size_t length, void* user)
{
	HookCounts* c = user;
	c->logs++;
	size_t n = length < sizeof(c->lastLog) - 1 ? length : sizeof(c->lastLog) - 1;
	memcpy(c->lastLog, message, n);
	c->lastLog[n] = 0;
}

// Every allocation goes through the host hooks, and a load logs one summary line.
static int hostHooks(void)
{
	HookCounts counts = { 0, 0, 0, { 0 } };
	wwContextDef cdef = wwDefaultContextDef();
	cdef.hooks.alloc = countingAlloc;
	cdef.hooks.free = countingFree;
	cdef.hooks.log = countingLog;
	cdef.hooks.userContext = &counts;
	wwContext* context = wwCreateContext(&cdef);
	size_t size;
	uint8_t* blob = wwSceneConcaveC(&size);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLevelId id = wwCreateLevel(context, &def, NULL);
	ENSURE(id.index1 != 0);
	ENSURE_EQ_INT(counts.logs, 1);
	ENSURE(strncmp(counts.lastLog, "level loaded: 2 sectors, 20 edges", 33) == 0);
	wwDestroyContext(context); // also destroys the level
	ENSURE(counts.allocs > 2 && counts.allocs == counts.frees);
	free(blob);
	return 0;
}

// Writes scene blobs as fuzz seeds when WW_FUZZ_SEED_DIR is set.
static int writeSeeds(void)
{
	const char* dir = getenv("WW_FUZZ_SEED_DIR");
	if (dir == NULL)
		return 0;
	uint8_t* (*scenes[])(
		size_t*) = { wwSceneTwoRooms, wwSceneConcaveC, wwSceneHoleIsland, wwSceneMultiPolygon, wwSceneOverlap, wwSceneVertexFan };
	for (int i = 0; i < (int)(sizeof(scenes) / sizeof(scenes[0])); ++i)
	{
		size_t size;
		uint8_t* blob = scenes[i](&size);
		char path[512];
		snprintf(path, sizeof(path), "%s/scene%d.wwlv", dir, i);
		FILE* f = fopen(path, "wb");
		ENSURE(f != NULL);
		fwrite(blob, 1, size, f);
		fclose(f);
		free(blob);
	}
	size_t size;
	uint8_t* blob = wwSceneSynthetic(3, 2, &size);
	char path[512];
	snprintf(path, sizeof(path), "%s/synthetic.wwlv", dir);
	FILE* f = fopen(path, "wb");
	ENSURE(f != NULL);
	fwrite(blob, 1, size, f);
	fclose(f);
	free(blob);
	return 0;
}

// A sector with no loops (a Doom sector whose lines enclose no area) loads and
// keeps its index; it contains no point, and its neighbours are unaffected.
static int emptySector(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 100, 100, 0);
	wwScene_BeginSector(&b, 0, 0, 0); // empty, in the middle
	wwScene_BeginSector(&b, 8, 128, 160);
	wwScene_AddRect(&b, 200, 0, 300, 100, 0);
	wwScene_BeginSector(&b, 0, 0, 0); // empty, last: firstLoop == loopCount total
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLoadResult r;
	wwLevelId id = wwCreateLevel(context, &def, &r);
	ENSURE_EQ_INT(r.code, WW_LOAD_OK);
	ENSURE_EQ_INT(wwLevel_GetSectorCount(context, id), 4);
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(50, 50)), 0);
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(250, 50)), 2);
	ENSURE_EQ_INT(wwLevel_SectorAt(context, id, wwMakeVec2(150, 50)), -1);
	ENSURE_EQ_INT(wwLevel_SectorAtMethod(context, id, wwMakeVec2(250, 50), WW_LOCATE_BRUTE_QUADRANT), 2);
	wwDestroyLevel(context, id);
	wwDestroyContext(context);
	free(blob);
	wwScene_Free(&b);
	return 0;
}

int test_level(void)
{
	RUN_TEST(emptySector);
	RUN_TEST(errorCodes);
	RUN_TEST(truncationEverywhere);
	RUN_TEST(randomCorruption);
	RUN_TEST(handlesAndAlignment);
	RUN_TEST(hostHooks);
	RUN_TEST(writeSeeds);
	return 0;
}
