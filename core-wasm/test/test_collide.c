// Bounding spheres, AABBs and the separating-edge test with its cache.
#include "test_macros.h"
#include "ww/collide.h"

static int spheres(void)
{
	wwSphere a = { { 0, 0, 0 }, 1 }, b = { { 2, 0, 0 }, 1 }, c = { { 2.5, 0, 0 }, 1 };
	ENSURE(wwSphere_Overlaps(a, b)); // touching
	ENSURE(!wwSphere_Overlaps(a, c));
	ENSURE(wwSphere_ContainsPoint(a, (wwVec3){ 0.5, 0.5, 0.5 }));
	ENSURE(!wwSphere_ContainsPoint(a, (wwVec3){ 0.6, 0.6, 0.6 }));
	return 0;
}

static int boxes(void)
{
	wwAABB2 a = { { 0, 0 }, { 10, 5 } }, b = { { 10, 5 }, { 12, 7 } }, c = { { 10.5, 0 }, { 12, 7 } };
	ENSURE(wwAABB2_ContainsPoint(a, wwMakeVec2(10, 5)));
	ENSURE(!wwAABB2_ContainsPoint(a, wwMakeVec2(10.01, 5)));
	ENSURE(wwAABB2_Overlaps(a, b));
	ENSURE(!wwAABB2_Overlaps(a, c));
	wwAABB3 p = { { 0, 0, 0 }, { 1, 1, 1 } }, q = { { 0.5, 0.5, 1.5 }, { 2, 2, 2 } }, r = { { 0.5, 0.5, 0.5 }, { 2, 2, 2 } };
	ENSURE(wwAABB3_ContainsPoint(p, (wwVec3){ 1, 0, 0.5 }));
	ENSURE(!wwAABB3_ContainsPoint(p, (wwVec3){ 1, 0, -0.5 }));
	ENSURE(!wwAABB3_Overlaps(p, q));
	ENSURE(wwAABB3_Overlaps(p, r));
	return 0;
}

static int separatingEdges(void)
{
	wwVec2 squarePts[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
	wwVec2 farPts[4] = { { 3, 0.2 }, { 4, 0.2 }, { 4, 0.8 }, { 3, 0.8 } };
	wwVec2 hitPts[3] = { { 0.5, 0.5 }, { 2, 0.5 }, { 2, 2 } };
	wwVec2 octPts[8];
	for (int i = 0; i < 8; ++i)
	{
		double t = 6.283185307179586 * i / 8;
		octPts[i] = wwMakeVec2(2.5 + 2 * cos(t), 2.5 + 2 * sin(t));
	}
	wwPolygon square = { squarePts, 4 }, far = { farPts, 4 }, hit = { hitPts, 3 }, oct = { octPts, 8 };
	ENSURE(!wwPolygonsOverlap(&square, 1, &far, 2, NULL));
	ENSURE(wwPolygonsOverlap(&square, 1, &hit, 3, NULL));
	ENSURE(wwPolygonsOverlap(&hit, 3, &square, 1, NULL));

	// Near the square's corner only an octagon edge (the 6th) separates: the first query scans
	// many edges, the second finds the cached edge at once.
	wwSatCache cache = wwDefaultSatCache();
	ENSURE(!wwPolygonsOverlap(&square, 1, &oct, 4, &cache));
	uint64_t first = cache.edgeTests;
	ENSURE(!wwPolygonsOverlap(&square, 1, &oct, 4, &cache));
	uint64_t second = cache.edgeTests - first;
	ENSURE_EQ_INT(second, 1);
	ENSURE(first > second);
	ENSURE_EQ_INT(cache.hits, 1);
	// Order of the pair does not matter to the cache.
	ENSURE(!wwPolygonsOverlap(&oct, 4, &square, 1, &cache));
	ENSURE_EQ_INT(cache.hits, 2);
	// Once they overlap the cached edge fails and the full test runs.
	ENSURE(wwPolygonsOverlap(&square, 1, &hit, 3, &cache));
	ENSURE(wwPolygonsOverlap(&square, 1, &hit, 3, &cache));
	// Same answers with and without the cache on moving polygons.
	wwSatCache c2 = wwDefaultSatCache();
	uint64_t uncachedTests = 0;
	for (int step = 0; step < 100; ++step)
	{
		wwVec2 moved[4];
		for (int i = 0; i < 4; ++i)
			moved[i] = wwMakeVec2(farPts[i].x - step * 0.05, farPts[i].y);
		wwPolygon m = { moved, 4 };
		wwSatCache fresh = wwDefaultSatCache();
		bool expected = wwPolygonsOverlap(&square, 1, &m, 2, &fresh);
		uncachedTests += fresh.edgeTests;
		ENSURE(wwPolygonsOverlap(&square, 1, &m, 2, &c2) == expected);
	}
	ENSURE(c2.edgeTests < uncachedTests);
	return 0;
}

int test_collide(void)
{
	RUN_TEST(spheres);
	RUN_TEST(boxes);
	RUN_TEST(separatingEdges);
	return 0;
}
