// Arm's length: nearest point on a segment, nearest wall, sliding circles.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"

#include <stdlib.h>
#include <string.h>

static int nearestPoint(void)
{
	wwVec2 a = { 0, 0 }, b = { 10, 0 };
	wwVec2 n = wwNearestPointOnSegment(a, b, wwMakeVec2(4, 5));
	ENSURE_NEAR(n.x, 4, 1e-12);
	ENSURE_NEAR(n.y, 0, 1e-12);
	n = wwNearestPointOnSegment(a, b, wwMakeVec2(-3, 2));
	ENSURE(n.x == 0 && n.y == 0);
	n = wwNearestPointOnSegment(a, b, wwMakeVec2(13, -2));
	ENSURE(n.x == 10 && n.y == 0);
	n = wwNearestPointOnSegment(a, a, wwMakeVec2(3, 3)); // zero length
	ENSURE(n.x == 0 && n.y == 0);
	n = wwNearestPointOnSegment(wwMakeVec2(0, 0), wwMakeVec2(10, 10), wwMakeVec2(10, 0));
	ENSURE_NEAR(n.x, 5, 1e-12);
	ENSURE_NEAR(n.y, 5, 1e-12);
	return 0;
}

typedef struct Level
{
	wwContext* context;
	wwLevelId id;
	uint8_t* blob;
	wwSceneSegment* segs;
	uint32_t segCount;
} Level;

static bool openLevel(Level* l, uint8_t* blob, size_t size)
{
	wwContextDef cdef = wwDefaultContextDef();
	l->context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	l->id = wwCreateLevel(l->context, &def, NULL);
	l->blob = blob;
	l->segs = wwScene_ReadSegments(blob, &l->segCount);
	return l->id.index1 != 0;
}

static void closeLevel(Level* l)
{
	wwDestroyContext(l->context);
	free(l->blob);
	free(l->segs);
}

// Brute-force nearest wall distance over the sector's (or all) wall edges.
static double bruteWall(const Level* l, wwVec2 p, int32_t sector)
{
	double best = INFINITY;
	for (uint32_t i = 0; i < l->segCount; ++i)
	{
		const wwSceneSegment* e = l->segs + i;
		bool wall = e->neighbor < 0 || (e->flags & WW_EDGE_FLAG_BLOCKING);
		if (!wall || (sector >= 0 && e->sector != sector))
			continue;
		wwVec2 n = wwNearestPointOnSegment(wwMakeVec2(e->ax, e->ay), wwMakeVec2(e->bx, e->by), p);
		double d = sqrt((n.x - p.x) * (n.x - p.x) + (n.y - p.y) * (n.y - p.y));
		best = d < best ? d : best;
	}
	return best;
}

static int nearestWall(void)
{
	Level l;
	size_t size;
	uint8_t* blob;
	blob = wwSceneTwoRooms(&size);
	ENSURE(openLevel(&l, blob, size));
	wwWallHit hit;
	// The portal at x = 100 is not a wall: from (90, 50) the nearest wall is 50 away.
	ENSURE(wwLevel_NearestWall(l.context, l.id, wwMakeVec2(90, 50), -1, &hit));
	ENSURE_NEAR(hit.distance, 50, 1e-12);
	ENSURE_EQ_INT(hit.sector, 0);
	ENSURE(wwLevel_NearestWall(l.context, l.id, wwMakeVec2(90, 30), 0, &hit));
	ENSURE_NEAR(hit.distance, 30, 1e-12);
	ENSURE_NEAR(hit.point.x, 90, 1e-12);
	ENSURE_NEAR(hit.point.y, 0, 1e-12);
	ENSURE(!wwLevel_NearestWall(l.context, l.id, wwMakeVec2(90, 30), 5, &hit)); // bad sector
	ENSURE(!wwLevel_NearestWall(l.context, l.id, wwMakeVec2(90, 30), -3, &hit));
	ENSURE(wwLevel_NearestWall(l.context, l.id, wwMakeVec2(190, 50), WW_ALL_SECTORS, &hit));
	ENSURE_NEAR(hit.distance, 10, 1e-12);
	ENSURE_EQ_INT(hit.sector, 1);
	// Outside the map: every wall counts.
	ENSURE(wwLevel_NearestWall(l.context, l.id, wwMakeVec2(-50, 50), -1, &hit));
	ENSURE_NEAR(hit.distance, 50, 1e-12);
	closeLevel(&l);

	// Synthetic level with blocking portals: ring search equals brute force.
	blob = wwSceneSynthetic(10, 8, &size);
	ENSURE(openLevel(&l, blob, size));
	wwLevelStats st = wwLevel_GetStats(l.context, l.id);
	wwRandom rng = { 3 };
	for (int i = 0; i < 3000; ++i)
	{
		wwVec2 p = { wwRandom_Range(&rng, st.boundsMinX - 300, st.boundsMaxX + 300),
			wwRandom_Range(&rng, st.boundsMinY - 300, st.boundsMaxY + 300) };
		int32_t sector = wwLevel_SectorAt(l.context, l.id, p);
		bool found = wwLevel_NearestWall(l.context, l.id, p, -1, &hit);
		double want = bruteWall(&l, p, sector);
		ENSURE(found == (want < INFINITY));
		if (found)
		{
			ENSURE_NEAR(hit.distance, want, 1e-9);
			ENSURE(sector < 0 || hit.sector == sector);
		}
	}
	closeLevel(&l);
	return 0;
}

static int slideAlongWall(void)
{
	Level l;
	size_t size;
	uint8_t* blob;
	blob = wwSceneTwoRooms(&size);
	ENSURE(openLevel(&l, blob, size));
	wwSlideResult r;
	const double radius = 10;
	// Straight into the bottom wall: stops at y = radius.
	ENSURE(wwLevel_Slide(l.context, l.id, wwMakeVec2(50, 50), wwMakeVec2(0, -100), radius, &r));
	ENSURE_NEAR(r.position.y, radius, 1e-9);
	ENSURE_NEAR(r.position.x, 50, 1e-9);
	ENSURE(r.contacts > 0);
	// Diagonal into the wall: keeps the parallel part of the motion.
	ENSURE(wwLevel_Slide(l.context, l.id, wwMakeVec2(30, 50), wwMakeVec2(40, -100), radius, &r));
	ENSURE_NEAR(r.position.y, radius, 1e-9);
	ENSURE(r.position.x > 69.0 && r.position.x <= 70.0 + 1e-9);
	// Through the portal into the other room.
	ENSURE(wwLevel_Slide(l.context, l.id, wwMakeVec2(50, 50), wwMakeVec2(100, 0), radius, &r));
	ENSURE_NEAR(r.position.x, 150, 1e-9);
	ENSURE_EQ_INT(r.sector, 1);
	// Cannot leave the map, however far we push.
	ENSURE(wwLevel_Slide(l.context, l.id, wwMakeVec2(50, 50), wwMakeVec2(-1000, 37), radius, &r));
	ENSURE(r.position.x >= radius - 1e-9);
	ENSURE_EQ_INT(r.sector, 0);
	wwWallHit hit;
	ENSURE(wwLevel_NearestWall(l.context, l.id, r.position, -1, &hit));
	ENSURE(hit.distance >= radius - 1e-9);
	closeLevel(&l);

	// Random walks in the synthetic level: never closer than radius, never outside.
	blob = wwSceneSynthetic(6, 6, &size);
	ENSURE(openLevel(&l, blob, size));
	wwRandom rng = { 11 };
	uint64_t hash = 1469598103934665603ull;
	for (int walk = 0; walk < 40; ++walk)
	{
		wwVec2 p = { 135 + 190 * (walk % 6), 95 + 190 * ((walk / 6) % 6) }; // beside the pillar
		for (int step = 0; step < 60; ++step)
		{
			wwVec2 d = { wwRandom_Range(&rng, -60, 60), wwRandom_Range(&rng, -60, 60) };
			ENSURE(wwLevel_Slide(l.context, l.id, p, d, 12, &r));
			ENSURE(r.sector >= 0);
			ENSURE(wwLevel_NearestWall(l.context, l.id, r.position, WW_ALL_SECTORS, &hit));
			ENSURE(hit.distance >= 12 - 1e-6);
			p = r.position;
			uint64_t bits[2];
			memcpy(bits, &p, sizeof(bits));
			hash = (hash ^ bits[0]) * 1099511628211ull;
			hash = (hash ^ bits[1]) * 1099511628211ull;
		}
	}
	// Pinned: any change in slide arithmetic (or a compiler contracting a*b+c into an
	// FMA) changes this hash. gcc and clang agree on it.
	printf("slide hash %016llx\n", (unsigned long long)hash);
	ENSURE(hash == 0x14904dbe21c345daull);
	closeLevel(&l);
	return 0;
}

int test_geometry(void)
{
	RUN_TEST(nearestPoint);
	RUN_TEST(nearestWall);
	RUN_TEST(slideAlongWall);
	return 0;
}
