// Sector at point: known answers, agreement of the indexed query with both
// brute-force whole-sector tests, rays and reference segments through vertices.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"

#include <stdlib.h>
#include <string.h>

typedef struct SceneLevel
{
	wwContext* context;
	wwLevelId id;
	uint8_t* blob;
	size_t size;
	wwSceneSegment* segs;
	uint32_t segCount;
} SceneLevel;

static bool openScene(SceneLevel* s, uint8_t* blob, size_t size, double cellsPerEdge)
{
	wwContextDef cdef = wwDefaultContextDef();
	s->context = wwCreateContext(&cdef);
	s->blob = blob;
	s->size = size;
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	def.cellsPerEdge = cellsPerEdge;
	wwLoadResult r;
	s->id = wwCreateLevel(s->context, &def, &r);
	if (r.code != WW_LOAD_OK)
		printf("load failed: %s\n", r.message);
	s->segs = wwScene_ReadSegments(blob, &s->segCount);
	return s->id.index1 != 0;
}

static void closeScene(SceneLevel* s)
{
	wwDestroyLevel(s->context, s->id);
	wwDestroyContext(s->context);
	free(s->blob);
	free(s->segs);
}

// Exact for the dyadic points the tests use.
static bool onAnyEdge(const SceneLevel* s, double x, double y)
{
	for (uint32_t i = 0; i < s->segCount; ++i)
	{
		const wwSceneSegment* e = s->segs + i;
		double o = ((double)e->bx - e->ax) * (y - e->ay) - ((double)e->by - e->ay) * (x - e->ax);
		if (o == 0.0 && x >= (e->ax < e->bx ? e->ax : e->bx) && x <= (e->ax < e->bx ? e->bx : e->ax) &&
			y >= (e->ay < e->by ? e->ay : e->by) && y <= (e->ay < e->by ? e->by : e->ay))
			return true;
	}
	return false;
}

// All three methods agree at p (skipped when p is exactly on an edge).
static int agreeAt(const SceneLevel* s, wwVec2 p, int* checked)
{
	if (onAnyEdge(s, p.x, p.y))
		return 0;
	int32_t a = wwLevel_SectorAtMethod(s->context, s->id, p, WW_LOCATE_INDEXED);
	int32_t b = wwLevel_SectorAtMethod(s->context, s->id, p, WW_LOCATE_BRUTE_CROSSING);
	int32_t c = wwLevel_SectorAtMethod(s->context, s->id, p, WW_LOCATE_BRUTE_QUADRANT);
	if (a != b || b != c)
	{
		printf("disagree at (%.17g, %.17g): indexed %d crossing %d quadrant %d\n", p.x, p.y, a, b, c);
		return 1;
	}
	*checked += 1;
	return 0;
}

// Random doubles, integers and half-integers, rays along vertex rows and columns,
// and points whose segment to the cell reference passes exactly through a vertex.
// Points checked whose segment to the reference passes exactly through a vertex
// (summed over scenes: scenes whose vertices all lie on the bounds contribute none).
static int g_throughVertex;

static int agreeEverywhere(SceneLevel* s, int randomCount)
{
	wwLevelStats st = wwLevel_GetStats(s->context, s->id);
	wwRandom rng = { 99 + (uint64_t)s->segCount };
	int checked = 0;
	double x0 = st.boundsMinX - 20, x1 = st.boundsMaxX + 20, y0 = st.boundsMinY - 20, y1 = st.boundsMaxY + 20;
	for (int i = 0; i < randomCount; ++i)
	{
		wwVec2 p = { wwRandom_Range(&rng, x0, x1), wwRandom_Range(&rng, y0, y1) };
		ENSURE(agreeAt(s, p, &checked) == 0);
		wwVec2 q = { floor(p.x * 2) / 2, floor(p.y * 2) / 2 };
		ENSURE(agreeAt(s, q, &checked) == 0);
	}
	for (uint32_t i = 0; i < s->segCount; ++i)
	{
		const wwSceneSegment* e = s->segs + i;
		// Same y / same x as a vertex: the half-open rule of both brute tests.
		for (int k = 0; k < 4; ++k)
		{
			wwVec2 h = { wwRandom_Range(&rng, x0, x1), e->ay };
			wwVec2 v = { e->ax, wwRandom_Range(&rng, y0, y1) };
			ENSURE(agreeAt(s, h, &checked) == 0);
			ENSURE(agreeAt(s, v, &checked) == 0);
		}
		// p = v + (v - r) t with t a power of two: p, v, r exactly collinear, so the
		// segment p -> r passes exactly through vertex v.
		wwVec2 vtx = { e->ax, e->ay }, r;
		if (wwLevel_GetCellReference(s->context, s->id, vtx, &r))
		{
			for (double t = 1.0 / 512; t <= 1.0; t *= 2)
			{
				wwVec2 p = { vtx.x + (vtx.x - r.x) * t, vtx.y + (vtx.y - r.y) * t };
				wwVec2 r2;
				if (!wwLevel_GetCellReference(s->context, s->id, p, &r2) || r2.x != r.x || r2.y != r.y)
					continue; // left the cell
				ENSURE(agreeAt(s, p, &checked) == 0);
				g_throughVertex++;
			}
		}
	}
	ENSURE(checked > randomCount);
	return 0;
}

static int checkScene(uint8_t* (*make)(size_t*), int randomCount)
{
	const double densities[4] = { 3.0, 0.02, 1.0, 40.0 };
	for (int d = 0; d < 4; ++d)
	{
		SceneLevel s;
		size_t size;
		uint8_t* blob = make(&size);
		ENSURE(openScene(&s, blob, size, densities[d]));
		ENSURE(agreeEverywhere(&s, randomCount) == 0);
		closeScene(&s);
	}
	return 0;
}

static int expect(uint8_t* (*make)(size_t*), const double* pts, int n)
{
	SceneLevel s;
	size_t size;
	uint8_t* blob = make(&size);
	ENSURE(openScene(&s, blob, size, 3.0));
	for (int i = 0; i < n; ++i)
	{
		wwVec2 p = { pts[3 * i], pts[3 * i + 1] };
		for (int m = 0; m < 3; ++m)
		{
			int32_t got = wwLevel_SectorAtMethod(s.context, s.id, p, (wwLocateMethod)m);
			if (got != (int32_t)pts[3 * i + 2])
				printf("at (%g, %g) method %d: got %d want %d\n", p.x, p.y, m, got, (int)pts[3 * i + 2]);
			ENSURE_EQ_INT(got, (int32_t)pts[3 * i + 2]);
		}
	}
	closeScene(&s);
	return 0;
}

static int knownAnswers(void)
{
	const double rooms[] = { 50, 50, 0, 150, 50, 1, 250, 50, -1, 50, 150, -1, 99.5, 0.5, 0, 100.5, 99.5, 1 };
	ENSURE(expect(wwSceneTwoRooms, rooms, 6) == 0);
	const double c[] = { 50, 150, 0, 200, 150, 1, 350, 150, 1, 200, 50, 0, 250, 250, 0, -200, 0, -1, 399, 399, 1 };
	ENSURE(expect(wwSceneConcaveC, c, 7) == 0);
	const double hole[] = { 50, 50, 0, 150, 150, 1, 200, 200, -1, 350, 200, 0, 250, 290, 1, 500, 500, -1 };
	ENSURE(expect(wwSceneHoleIsland, hole, 6) == 0);
	const double multi[] = { 25, 25, 0, 230, 35, 0, 120, 20, 1, 170, 20, -1, 75, 10, -1 };
	ENSURE(expect(wwSceneMultiPolygon, multi, 5) == 0);
	const double overlap[] = { 50, 50, 0, 200, 200, 1, 450, 450, 2, 300.5, 300.5 - 10, 1, 325, 325, 3, 500, 100, 0, 390, 260, 1 };
	ENSURE(expect(wwSceneOverlap, overlap, 7) == 0);
	const double fan[] = { 10, 10, 0, 30, 50, -1, 50, 50, 0, 10, 120, 0, 200, 200, 1, 330, 10, -1 };
	ENSURE(expect(wwSceneVertexFan, fan, 6) == 0);
	return 0;
}

static int handScenesAgree(void)
{
	ENSURE(checkScene(wwSceneTwoRooms, 1500) == 0);
	ENSURE(checkScene(wwSceneConcaveC, 1500) == 0);
	ENSURE(checkScene(wwSceneHoleIsland, 1500) == 0);
	ENSURE(checkScene(wwSceneMultiPolygon, 1500) == 0);
	ENSURE(checkScene(wwSceneOverlap, 1500) == 0);
	ENSURE(checkScene(wwSceneVertexFan, 1500) == 0);
	printf("points through vertices: %d\n", g_throughVertex);
	ENSURE(g_throughVertex > 100);
	return 0;
}

static uint8_t* synthetic8(size_t* size)
{
	return wwSceneSynthetic(8, 6, size);
}

static int syntheticAgrees(void)
{
	ENSURE(checkScene(synthetic8, 800) == 0);
	SceneLevel s;
	size_t size;
	uint8_t* blob = wwSceneSynthetic(41, 41, &size);
	ENSURE(openScene(&s, blob, size, 3.0));
	wwLevelStats st = wwLevel_GetStats(s.context, s.id);
	ENSURE_EQ_INT(st.sectorCount, 1681);
	ENSURE(st.edgeCount > 15000 && st.edgeCount < 19000);
	wwRandom rng = { 7 };
	int checked = 0;
	double xy[2 * 256];
	int32_t out[256];
	for (int i = 0; i < 256; ++i)
	{
		wwVec2 p = { wwRandom_Range(&rng, st.boundsMinX, st.boundsMaxX), wwRandom_Range(&rng, st.boundsMinY, st.boundsMaxY) };
		ENSURE(agreeAt(&s, p, &checked) == 0);
		xy[2 * i] = p.x, xy[2 * i + 1] = p.y;
	}
	ENSURE_EQ_INT(wwLevel_SectorAtBatch(s.context, s.id, xy, 256, out), 256);
	for (int i = 0; i < 256; ++i)
		ENSURE_EQ_INT(out[i], wwLevel_SectorAt(s.context, s.id, wwMakeVec2(xy[2 * i], xy[2 * i + 1])));
	// Outside and non-finite points.
	ENSURE_EQ_INT(wwLevel_SectorAt(s.context, s.id, wwMakeVec2(-1e9, 0)), -1);
	ENSURE_EQ_INT(wwLevel_SectorAt(s.context, s.id, wwMakeVec2(NAN, 10)), -1);
	ENSURE_EQ_INT(wwLevel_SectorAt(s.context, s.id, wwMakeVec2(INFINITY, 10)), -1);
	ENSURE_EQ_INT(wwLevel_SectorAtMethod(s.context, s.id, wwMakeVec2(10, 10), (wwLocateMethod)7), -1);
	closeScene(&s);
	return 0;
}

static int areasAndRanks(void)
{
	SceneLevel s;
	size_t size;
	uint8_t* blob = wwSceneHoleIsland(&size);
	ENSURE(openScene(&s, blob, size, 3.0));
	ENSURE_EQ_INT(wwLevel_GetSectorDoubleArea(s.context, s.id, 0), 2 * (400 * 400 - 200 * 200));
	ENSURE_EQ_INT(wwLevel_GetSectorDoubleArea(s.context, s.id, 1), 2 * (200 * 200 - 40 * 40));
	ENSURE_EQ_INT(wwLevel_GetSectorDoubleArea(s.context, s.id, 2), -1);
	closeScene(&s);
	return 0;
}

// A pentagram loop winds twice around its center: even-odd says the center is
// outside, the tips inside; the quadrant test (sum of windings odd) agrees with the
// crossing parity there.
static int selfOverlappingLoop(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	int32_t star[10] = { 0, 100, 59, -81, -95, 31, 95, 31, -59, -81 };
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, star, 5, NULL, NULL);
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	SceneLevel s;
	ENSURE(openScene(&s, blob, size, 3.0));
	for (int m = 0; m < 3; ++m)
	{
		ENSURE_EQ_INT(wwLevel_SectorAtMethod(s.context, s.id, wwMakeVec2(0.5, 0.5), (wwLocateMethod)m), -1);
		ENSURE_EQ_INT(wwLevel_SectorAtMethod(s.context, s.id, wwMakeVec2(0.5, 80.5), (wwLocateMethod)m), 0);
	}
	ENSURE(agreeEverywhere(&s, 2000) == 0);
	closeScene(&s);
	return 0;
}

int test_locate(void)
{
	RUN_TEST(selfOverlappingLoop);
	RUN_TEST(knownAnswers);
	RUN_TEST(areasAndRanks);
	RUN_TEST(handScenesAgree);
	RUN_TEST(syntheticAgrees);
	return 0;
}
