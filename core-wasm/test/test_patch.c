// Level patches (wwLevel_Patch): a level patched in place must be the level a fresh
// load of the patched blob gives, to the byte (wwLevel_Hash) and in every answer;
// a bad patch must be refused with the loader's error and change nothing.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"
#include "ww/world.h"

#include <stdlib.h>
#include <string.h>

static uint32_t rd32(const uint8_t* p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static void wr32(uint8_t* p, uint32_t v)
{
	p[0] = (uint8_t)v, p[1] = (uint8_t)(v >> 8), p[2] = (uint8_t)(v >> 16), p[3] = (uint8_t)(v >> 24);
}

typedef struct Blob
{
	uint8_t* bytes;
	size_t size;
	uint32_t V, S, L, E;
	uint32_t sectorsAt, edgesAt;
} Blob;

static Blob blobOf(uint8_t* bytes, size_t size)
{
	Blob b = { bytes, size, rd32(bytes + 12), rd32(bytes + 16), rd32(bytes + 20), rd32(bytes + 24), 0, 0 };
	b.sectorsAt = 32 + 8 * b.V;
	b.edgesAt = b.sectorsAt + 24 * b.S + 8 * b.L;
	return b;
}

static int32_t vertexX(const Blob* b, uint32_t v)
{
	return (int32_t)rd32(b->bytes + 32 + 8 * v);
}

static int32_t vertexY(const Blob* b, uint32_t v)
{
	return (int32_t)rd32(b->bytes + 36 + 8 * v);
}

// The scene builder gives every loop its own vertices; Doom maps share them between
// the sectors meeting there. Point every edge at the first vertex with its position,
// so moving that vertex moves all the sectors around it. Returns the used vertices.
static uint32_t shareVertices(Blob* b, uint32_t* used)
{
	uint32_t* canonical = malloc(sizeof(uint32_t) * b->V);
	uint8_t* isUsed = calloc(b->V, 1);
	for (uint32_t v = 0; v < b->V; ++v)
	{
		canonical[v] = v;
		for (uint32_t u = 0; u < v; ++u)
		{
			if (canonical[u] == u && vertexX(b, u) == vertexX(b, v) && vertexY(b, u) == vertexY(b, v))
			{
				canonical[v] = u;
				break;
			}
		}
	}
	for (uint32_t e = 0; e < b->E; ++e)
	{
		uint8_t* p = b->bytes + b->edgesAt + 12 * e;
		wr32(p, canonical[rd32(p)]);
		isUsed[canonical[rd32(p)]] = 1;
	}
	uint32_t n = 0;
	for (uint32_t v = 0; v < b->V; ++v)
	{
		if (isUsed[v])
			used[n++] = v;
	}
	free(canonical);
	free(isUsed);
	return n;
}

static wwLevelId load(wwContext* context, const Blob* b, double cellsPerEdge, wwLoadResult* r)
{
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = b->bytes;
	def.size = b->size;
	def.cellsPerEdge = cellsPerEdge;
	return wwCreateLevel(context, &def, r);
}

// Every query of the patched level answers as the fresh one, and both hold the same bytes.
static int sameAnswers(wwContext* context, wwLevelId patched, wwLevelId fresh, wwRandom* rng, int points)
{
	ENSURE(wwLevel_Hash(context, patched) == wwLevel_Hash(context, fresh));
	wwLevelStats a = wwLevel_GetStats(context, patched), b = wwLevel_GetStats(context, fresh);
	ENSURE(a.gridWidth == b.gridWidth && a.gridHeight == b.gridHeight && a.cellSize == b.cellSize);
	ENSURE(a.mixedCells == b.mixedCells && a.cellEdgeEntries == b.cellEdgeEntries && a.candidateEntries == b.candidateEntries);
	// A patched grid may keep spare room for the next patch, never more than half again.
	ENSURE(a.heapBytes >= b.heapBytes && a.heapBytes <= b.heapBytes + b.heapBytes / 2 + 4096);
	ENSURE(a.boundsMinX == b.boundsMinX && a.boundsMinY == b.boundsMinY && a.boundsMaxX == b.boundsMaxX &&
		a.boundsMaxY == b.boundsMaxY);
	for (uint32_t s = 0; s < a.sectorCount; ++s)
	{
		wwSectorInfo x, y;
		ENSURE(wwLevel_GetSector(context, patched, (int32_t)s, &x) && wwLevel_GetSector(context, fresh, (int32_t)s, &y));
		ENSURE(x.floor == y.floor && x.ceiling == y.ceiling && x.light == y.light && x.loopCount == y.loopCount &&
			x.edgeCount == y.edgeCount && x.doubleArea == y.doubleArea);
	}
	wwWalkerDef walker = wwDefaultWalkerDef();
	for (int q = 0; q < points; ++q)
	{
		wwVec2 p = { wwRandom_Range(rng, a.boundsMinX - 20, a.boundsMaxX + 20),
			wwRandom_Range(rng, a.boundsMinY - 20, a.boundsMaxY + 20) };
		if (q % 4 == 0)
			p = wwMakeVec2((double)(int32_t)p.x, (double)(int32_t)p.y); // integer points meet vertices and edges
		int32_t sector = wwLevel_SectorAt(context, fresh, p);
		ENSURE_EQ_INT(wwLevel_SectorAt(context, patched, p), sector);
		if (q % 5 == 0)
		{
			ENSURE_EQ_INT(wwLevel_SectorAtMethod(context, patched, p, WW_LOCATE_BRUTE_CROSSING),
				wwLevel_SectorAtMethod(context, fresh, p, WW_LOCATE_BRUTE_CROSSING));
			wwWallHit h1, h2;
			int32_t which = q % 10 == 0 ? WW_ALL_SECTORS : WW_SECTOR_AT_POINT;
			bool f1 = wwLevel_NearestWall(context, patched, p, which, &h1);
			bool f2 = wwLevel_NearestWall(context, fresh, p, which, &h2);
			ENSURE(f1 == f2);
			if (f1)
				ENSURE(h1.distance == h2.distance && h1.edgeIndex == h2.edgeIndex && h1.point.x == h2.point.x &&
					h1.point.y == h2.point.y);
		}
		if (q % 20 == 0)
		{
			wwVec2 delta = { wwRandom_Range(rng, -150, 150), wwRandom_Range(rng, -150, 150) };
			wwSlideResult s1, s2;
			ENSURE(wwLevel_Slide(context, patched, p, delta, 12, &s1) == wwLevel_Slide(context, fresh, p, delta, 12, &s2));
			ENSURE(s1.position.x == s2.position.x && s1.position.y == s2.position.y && s1.sector == s2.sector &&
				s1.contacts == s2.contacts);
			wwWalkerState w1 = { p, 0, 0, sector, true, 0 }, w2 = w1;
			if (sector >= 0)
			{
				wwSectorInfo info;
				wwLevel_GetSector(context, fresh, sector, &info);
				w1.feet = w2.feet = info.floor;
			}
			for (int step = 0; step < 8; ++step)
			{
				ENSURE(wwLevel_Walk(context, patched, &walker, &w1, delta, 1.0 / 35.0) ==
					wwLevel_Walk(context, fresh, &walker, &w2, delta, 1.0 / 35.0));
				ENSURE(w1.position.x == w2.position.x && w1.position.y == w2.position.y && w1.feet == w2.feet &&
					w1.verticalSpeed == w2.verticalSpeed && w1.sector == w2.sector && w1.onGround == w2.onGround &&
					w1.contacts == w2.contacts);
			}
		}
	}
	return 0;
}

// Random small moves of shared vertices, sometimes large ones (overlaps, rank swaps)
// and sometimes one past the bounds, each checked against a fresh load.
static int randomMovesMatchFreshLoads(double cellsPerEdge, int iterations, uint64_t seed)
{
	size_t size;
	uint8_t* bytes = wwSceneSynthetic(12, 12, &size);
	Blob blob = blobOf(bytes, size);
	uint32_t* used = malloc(sizeof(uint32_t) * blob.V);
	uint32_t usedCount = shareVertices(&blob, used);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLoadResult r;
	wwLevelId level = load(context, &blob, cellsPerEdge, &r);
	ENSURE(level.index1 != 0);
	wwRandom rng = { seed };
	int incremental = 0, full = 0, refused = 0;
	for (int it = 0; it < iterations; ++it)
	{
		wwVertexMove moves[6];
		uint32_t n = 1 + wwRandom_Next(&rng) % 4;
		uint32_t first = used[wwRandom_Next(&rng) % usedCount];
		for (uint32_t k = 0; k < n; ++k)
		{
			// A selection being dragged: vertices near the first one.
			uint32_t v = first;
			for (int tries = 0; k > 0 && tries < 50; ++tries)
			{
				v = used[wwRandom_Next(&rng) % usedCount];
				if (abs(vertexX(&blob, v) - vertexX(&blob, first)) + abs(vertexY(&blob, v) - vertexY(&blob, first)) < 300)
					break;
			}
			int32_t reach = wwRandom_Next(&rng) % 8 == 0 ? 160 : 6;
			moves[k].vertex = v;
			moves[k].x = vertexX(&blob, v) + (int32_t)(wwRandom_Next(&rng) % (2 * reach + 1)) - reach;
			moves[k].y = vertexY(&blob, v) + (int32_t)(wwRandom_Next(&rng) % (2 * reach + 1)) - reach;
		}
		if (it % 25 == 7)
		{
			// Past the left edge of the bounds: the grid's origin moves.
			wwLevelStats st = wwLevel_GetStats(context, level);
			moves[n].vertex = used[wwRandom_Next(&rng) % usedCount];
			moves[n].x = st.boundsMinX - 1 - (int32_t)(wwRandom_Next(&rng) % 40);
			moves[n].y = vertexY(&blob, moves[n].vertex);
			n++;
		}
		if (it % 9 == 4)
			moves[n++] = moves[0]; // a repeated record: the later one wins (here the same)
		for (uint32_t k = 0; k < n; ++k)
		{
			wr32(blob.bytes + 32 + 8 * moves[k].vertex, (uint32_t)moves[k].x);
			wr32(blob.bytes + 36 + 8 * moves[k].vertex, (uint32_t)moves[k].y);
		}
		wwLevelPatch patch = { NULL, 0, NULL, 0, moves, n };
		uint64_t before = wwLevel_Hash(context, level);
		wwLoadError error = wwLevel_Patch(context, level, &patch, &r);
		wwLoadResult freshResult;
		wwLevelId fresh = load(context, &blob, cellsPerEdge, &freshResult);
		ENSURE_EQ_INT(error, freshResult.code);
		if (error != WW_LOAD_OK)
		{
			// Geometry the loader rejects too: the level must be untouched. Undo the moves.
			ENSURE(wwLevel_Hash(context, level) == before);
			ENSURE(strcmp(r.message, freshResult.message) == 0);
			refused++;
			break;
		}
		wwLevelStats st = wwLevel_GetStats(context, level);
		if (getenv("WW_PATCH_DEBUG"))
			printf("  patch %d: %u moves, rows %u of %u, full %u\n", it, n, st.patchRows, st.gridHeight, st.patchFullRebuilds);
		if (st.patchRows == st.gridHeight)
			full++;
		else
			incremental++;
		if (sameAnswers(context, level, fresh, &rng, 300) != 0)
		{
			printf("  after patch %d (%u moves, %u rows rebuilt of %u)\n", it, n, st.patchRows, st.gridHeight);
			return 1;
		}
		wwDestroyLevel(context, fresh);
	}
	printf("  cellsPerEdge %g: %d incremental patches, %d full rebuilds, %d refused\n", cellsPerEdge, incremental, full, refused);
	ENSURE(incremental > iterations / 2); // the row path is what is under test
	ENSURE(full > 0);
	wwDestroyLevel(context, level);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
	wwDestroyContext(context);
	free(used);
	free(bytes);
	return 0;
}

static int randomPatches(void)
{
	if (randomMovesMatchFreshLoads(3.0, 160, 0x9e3779b97f4a7c15ull) != 0)
		return 1;
	if (randomMovesMatchFreshLoads(12.0, 80, 12345) != 0)
		return 1;
	return 0;
}

// A grid whose cells are twice the first size tried (long edges): a patch must still
// pick the size a fresh load picks.
static int doubledCellSize(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 4000, 4000, 0);
	for (int32_t i = 0; i < 40; ++i)
	{
		// Long thin sectors spanning the room: many cells per edge.
		wwScene_BeginSector(&b, 8, 120, 100);
		wwScene_AddRect(&b, 10 + 90 * i, 20, 60 + 90 * i, 3980, 0);
	}
	size_t size;
	uint8_t* bytes = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	Blob blob = blobOf(bytes, size);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLoadResult r;
	wwLevelId level = load(context, &blob, 12.0, &r);
	ENSURE(level.index1 != 0);
	wwRandom rng = { 77 };
	for (int it = 0; it < 60; ++it)
	{
		// Squash or stretch a thin sector: the entry count moves around the budget.
		uint32_t v = 4 + 4 * (wwRandom_Next(&rng) % 40) + 2;
		int32_t y = 100 + (int32_t)(wwRandom_Next(&rng) % 3880);
		wwVertexMove moves[2] = { { v, vertexX(&blob, v), y }, { v + 1, vertexX(&blob, v + 1), y } };
		for (int k = 0; k < 2; ++k)
			wr32(blob.bytes + 36 + 8 * moves[k].vertex, (uint32_t)moves[k].y);
		wwLevelPatch patch = { NULL, 0, NULL, 0, moves, 2 };
		ENSURE_EQ_INT(wwLevel_Patch(context, level, &patch, &r), WW_LOAD_OK);
		wwLevelId fresh = load(context, &blob, 12.0, &r);
		ENSURE(fresh.index1 != 0);
		if (sameAnswers(context, level, fresh, &rng, 100) != 0)
			return 1;
		wwDestroyLevel(context, fresh);
	}
	wwDestroyLevel(context, level);
	wwDestroyContext(context);
	free(bytes);
	return 0;
}

// Sector and edge fields: applied in place, the same as a fresh load of the new blob.
static int propertyPatches(void)
{
	size_t size;
	uint8_t* bytes = wwSceneSynthetic(8, 8, &size);
	Blob blob = blobOf(bytes, size);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLoadResult r;
	wwLevelId level = load(context, &blob, 3.0, &r);
	ENSURE(level.index1 != 0);
	wwRandom rng = { 5 };
	for (int it = 0; it < 40; ++it)
	{
		wwSectorPatch sectors[3];
		wwEdgePatch edges[3];
		for (int k = 0; k < 3; ++k)
		{
			sectors[k].sector = wwRandom_Next(&rng) % blob.S;
			sectors[k].floor = (int32_t)(wwRandom_Next(&rng) % 200) - 100;
			sectors[k].ceiling = sectors[k].floor + (int32_t)(wwRandom_Next(&rng) % 200);
			sectors[k].light = wwRandom_Next(&rng) % 256;
			uint8_t* p = blob.bytes + blob.sectorsAt + 24 * sectors[k].sector;
			wr32(p, (uint32_t)sectors[k].floor);
			wr32(p + 4, (uint32_t)sectors[k].ceiling);
			wr32(p + 8, sectors[k].light);
			edges[k].edge = wwRandom_Next(&rng) % blob.E;
			edges[k].flags = wwRandom_Next(&rng) % 8; // the blocking bit turns portals into walls
			wr32(blob.bytes + blob.edgesAt + 12 * edges[k].edge + 8, edges[k].flags);
		}
		wwLevelPatch patch = { sectors, 3, edges, 3, NULL, 0 };
		ENSURE_EQ_INT(wwLevel_Patch(context, level, &patch, &r), WW_LOAD_OK);
		ENSURE_EQ_INT(wwLevel_GetStats(context, level).patchRows, 0);
		wwLevelId fresh = load(context, &blob, 3.0, &r);
		if (sameAnswers(context, level, fresh, &rng, 200) != 0)
			return 1;
		wwDestroyLevel(context, fresh);
	}
	wwDestroyLevel(context, level);
	wwDestroyContext(context);
	free(bytes);
	return 0;
}

// A bad record: the loader's code and message for the same value in a blob, and no change.
static int badPatchesChangeNothing(void)
{
	size_t size;
	uint8_t* bytes = wwSceneTwoRooms(&size);
	Blob blob = blobOf(bytes, size);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLoadResult r, loader;
	wwLevelId level = load(context, &blob, 0.0, &r);
	uint64_t hash = wwLevel_Hash(context, level);

	// Each bad value, patched (after a good record) and written into a copy of the blob.
	struct
	{
		uint32_t at; // blob offset of the field
		uint32_t value;
		int kind; // 0 vertex x, 1 vertex y, 2 floor, 3 ceiling, 4 light
	} cases[] = {
		{ 32 + 8 * 3, (uint32_t)((1 << 20) + 1), 0 },
		{ 36 + 8 * 5, (uint32_t)(-(1 << 20) - 1), 1 },
		{ blob.sectorsAt + 24, 2000000u, 2 },
		{ blob.sectorsAt + 4, (uint32_t)-2000000, 3 },
		{ blob.sectorsAt + 24 + 8, 256u, 4 },
	};
	for (size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); ++c)
	{
		uint8_t* copy = malloc(size);
		memcpy(copy, bytes, size);
		wr32(copy + cases[c].at, cases[c].value);
		Blob bad = blobOf(copy, size);
		ENSURE(load(context, &bad, 0.0, &loader).index1 == 0);
		wwVertexMove moves[2] = { { 0, 1, 1 }, { 0, 0, 0 } };
		wwSectorPatch sectors[2] = { { 1, 0, 100, 10 }, { 0, 0, 0, 0 } };
		wwLevelPatch patch = { NULL, 0, NULL, 0, NULL, 0 };
		if (cases[c].kind <= 1)
		{
			uint32_t v = (cases[c].at - 32) / 8;
			moves[1].vertex = v;
			moves[1].x = vertexX(&bad, v);
			moves[1].y = vertexY(&bad, v);
			patch.vertices = moves;
			patch.vertexCount = 2;
		}
		else
		{
			uint32_t s = (cases[c].at - blob.sectorsAt) / 24;
			const uint8_t* p = copy + blob.sectorsAt + 24 * s;
			sectors[1].sector = s;
			sectors[1].floor = (int32_t)rd32(p);
			sectors[1].ceiling = (int32_t)rd32(p + 4);
			sectors[1].light = rd32(p + 8);
			patch.sectors = sectors;
			patch.sectorCount = 2;
		}
		ENSURE_EQ_INT(wwLevel_Patch(context, level, &patch, &r), loader.code);
		ENSURE_EQ_INT(r.byteOffset, loader.byteOffset);
		if (strcmp(r.message, loader.message) != 0)
		{
			printf("  patch says \"%s\", loader says \"%s\"\n", r.message, loader.message);
			return 1;
		}
		ENSURE(wwLevel_Hash(context, level) == hash);
		free(copy);
	}

	wwVertexMove badVertex = { blob.V, 0, 0 };
	wwLevelPatch patch = { NULL, 0, NULL, 0, &badVertex, 1 };
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &patch, &r), WW_LOAD_BAD_PATCH_INDEX);
	char expected[120];
	snprintf(expected, sizeof(expected), "patch vertex index %u out of range (V = %u) in vertex record 0", blob.V, blob.V);
	ENSURE(strcmp(r.message, expected) == 0 && r.byteOffset == 0);
	wwSectorPatch goodSector = { 0, 8, 64, 100 }, badSector[2] = { { 1, 0, 64, 0 }, { 2, 0, 64, 0 } };
	wwLevelPatch sectors = { badSector, 2, NULL, 0, NULL, 0 };
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &sectors, &r), WW_LOAD_BAD_PATCH_INDEX);
	ENSURE(strstr(r.message, "in sector record 1") != NULL && r.byteOffset == 1);
	wwEdgePatch badEdge = { blob.E, 1 };
	wwLevelPatch edges = { &goodSector, 1, &badEdge, 1, NULL, 0 };
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &edges, &r), WW_LOAD_BAD_PATCH_INDEX);
	ENSURE(strstr(r.message, "patch edge index") != NULL);
	wwLevelPatch nullArray = { NULL, 3, NULL, 0, NULL, 0 };
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &nullArray, &r), WW_LOAD_TRUNCATED);
	ENSURE_EQ_INT(wwLevel_Patch(context, level, NULL, &r), WW_LOAD_TRUNCATED);
	ENSURE(wwLevel_Hash(context, level) == hash); // the good records before the bad ones did not land either

	wwLevelPatch good = { &goodSector, 1, NULL, 0, NULL, 0 };
	ENSURE_EQ_INT(wwLevel_Patch(context, wwNullLevelId, &good, &r), WW_LOAD_INVALID_LEVEL);
	wwDestroyLevel(context, level);
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &good, NULL), WW_LOAD_INVALID_LEVEL); // stale handle, no result
	wwDestroyContext(context);
	free(bytes);
	return 0;
}

typedef struct FailingAlloc
{
	int remaining; // allocations left before they fail (-1: never fail)
} FailingAlloc;

static void* failingAlloc(size_t size, void* user)
{
	FailingAlloc* f = user;
	if (f->remaining == 0)
		return NULL;
	if (f->remaining > 0)
		f->remaining--;
	return malloc(size);
}

static void plainFree(void* p, void* user)
{
	(void)user;
	free(p);
}

// Every allocation of a patch failing in turn: refused with code 13 and no change,
// until enough succeed and the result equals a fresh load. Both the row path and the
// full rebuild (a move past the bounds).
static int outOfMemoryChangesNothing(void)
{
	for (int variant = 0; variant < 2; ++variant)
	{
		size_t size;
		uint8_t* bytes = wwSceneSynthetic(6, 6, &size);
		Blob blob = blobOf(bytes, size);
		uint32_t* used = malloc(sizeof(uint32_t) * blob.V);
		shareVertices(&blob, used);
		FailingAlloc fail = { -1 };
		wwContextDef cdef = wwDefaultContextDef();
		cdef.hooks.alloc = failingAlloc;
		cdef.hooks.free = plainFree;
		cdef.hooks.userContext = &fail;
		wwContext* context = wwCreateContext(&cdef);
		wwLoadResult r;
		wwLevelId level = load(context, &blob, 3.0, &r);
		ENSURE(level.index1 != 0);
		uint32_t v = used[blob.V > 40 ? 17 : 0];
		wwVertexMove move = { v, vertexX(&blob, v) + 3, vertexY(&blob, v) - 2 };
		if (variant == 1)
			move.x = wwLevel_GetStats(context, level).boundsMinX - 50;
		uint64_t before = wwLevel_Hash(context, level);
		wwLevelPatch patch = { NULL, 0, NULL, 0, &move, 1 };
		int failures = 0;
		for (int allowed = 0;; ++allowed)
		{
			fail.remaining = allowed;
			wwLoadError error = wwLevel_Patch(context, level, &patch, &r);
			fail.remaining = -1;
			if (error == WW_LOAD_OK)
				break;
			ENSURE_EQ_INT(error, WW_LOAD_OUT_OF_MEMORY);
			ENSURE(wwLevel_Hash(context, level) == before);
			failures++;
		}
		ENSURE(failures >= 5);
		wr32(blob.bytes + 32 + 8 * v, (uint32_t)move.x);
		wr32(blob.bytes + 36 + 8 * v, (uint32_t)move.y);
		wwLevelId fresh = load(context, &blob, 3.0, &r);
		ENSURE(wwLevel_Hash(context, level) == wwLevel_Hash(context, fresh));
		wwLevelStats st = wwLevel_GetStats(context, level);
		ENSURE(variant == 0 ? st.patchRows < st.gridHeight : st.patchFullRebuilds == 1);
		wwDestroyLevel(context, fresh);
		wwDestroyLevel(context, level);
		ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
		wwDestroyContext(context);
		free(used);
		free(bytes);
	}
	return 0;
}

// A world on a level patched in place: it keeps stepping (its portal graph is stale
// but valid), and wwWorld_SetLevel with the same handle rebuilds it and repaths.
static int worldOnPatchedLevel(void)
{
	size_t size;
	uint8_t* bytes = wwSceneSynthetic(6, 6, &size);
	Blob blob = blobOf(bytes, size);
	uint32_t* used = malloc(sizeof(uint32_t) * blob.V);
	uint32_t usedCount = shareVertices(&blob, used);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cdef);
	wwLoadResult r;
	wwLevelId level = load(context, &blob, 3.0, &r);
	wwLevelStats st = wwLevel_GetStats(context, level);
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = level;
	wwWorldId world = wwCreateWorld(context, &wd);
	ENSURE(world.index1 != 0);
	// From near one corner to the other: many sectors on the way.
	wwVec2 start = { 0, 0 }, goal = { 0, 0 };
	wwRandom rng = { 3 };
	for (int tries = 0;
		tries < 1000 && (wwLevel_SectorAt(context, level, start) < 0 || wwLevel_SectorAt(context, level, goal) < 0); ++tries)
	{
		start = wwMakeVec2(st.boundsMinX + wwRandom_Range(&rng, 40, 300), st.boundsMinY + wwRandom_Range(&rng, 40, 300));
		goal = wwMakeVec2(st.boundsMaxX - wwRandom_Range(&rng, 40, 300), st.boundsMaxY - wwRandom_Range(&rng, 40, 300));
	}
	wwUnitDef ud = wwDefaultUnitDef();
	ud.position = start;
	ud.stepHeight = 10000.0; // any floor step: only solid and blocking edges stop it
	ud.height = 1.0;
	wwUnitId unit = wwWorld_CreateUnit(context, world, &ud);
	ENSURE(wwUnit_MoveTo(context, unit, goal));
	for (int i = 0; i < 20; ++i)
		wwWorld_Step(context, world);
	wwUnitStateRecord state;
	ENSURE(wwUnit_GetState(context, unit, &state));
	if (state.state != WW_UNIT_MOVING)
		printf("  unit state %d at %g %g, goal %g %g\n", state.state, start.x, start.y, goal.x, goal.y);
	ENSURE(state.state == WW_UNIT_MOVING);

	wwVertexMove moves[8];
	for (int k = 0; k < 8; ++k)
	{
		uint32_t v = used[wwRandom_Next(&rng) % usedCount];
		moves[k] = (wwVertexMove){ v, vertexX(&blob, v) + 4, vertexY(&blob, v) - 3 };
	}
	wwLevelPatch patch = { NULL, 0, NULL, 0, moves, 8 };
	ENSURE_EQ_INT(wwLevel_Patch(context, level, &patch, &r), WW_LOAD_OK);
	for (int i = 0; i < 5; ++i)
		wwWorld_Step(context, world); // before SetLevel: stale, still safe
	uint64_t repaths = wwWorld_GetCounters(context, world).repaths;
	ENSURE(wwWorld_SetLevel(context, world, level));
	ENSURE(wwWorld_GetCounters(context, world).repaths > repaths);
	for (int i = 0; i < 600; ++i)
		wwWorld_Step(context, world);
	ENSURE(wwUnit_GetState(context, unit, &state));
	ENSURE(state.state == WW_UNIT_MOVING || state.state == WW_UNIT_REACHED_GOAL);
	wwDestroyWorld(context, world);
	wwDestroyLevel(context, level);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1);
	wwDestroyContext(context);
	free(used);
	free(bytes);
	return 0;
}

int test_patch(void)
{
	RUN_TEST(propertyPatches);
	RUN_TEST(badPatchesChangeNothing);
	RUN_TEST(randomPatches);
	RUN_TEST(doubledCellSize);
	RUN_TEST(outOfMemoryChangesNothing);
	RUN_TEST(worldOnPatchedLevel);
	return 0;
}
