// The navigation mesh: its triangles cover every sector exactly (integer areas), it is
// cut again only where a patch changed the outline, and units path through concave
// sectors, round rows of pillars and along a spiral corridor to their goals; where no
// way exists, none is found.
#include "scenes.h"
#include "unit_fixture.h"

#include <string.h>

// Every sector's triangles cover its area exactly: the sum of their doubled areas equals
// the sector's doubled area (outer loops minus holes, exact integers). Returns the sectors checked.
static int32_t checkCovers(UnitFixture* f)
{
	int32_t sectors = wwLevel_GetSectorCount(f->context, f->level);
	for (int32_t s = 0; s < sectors; ++s)
	{
		int64_t mesh = wwWorld_GetNavSectorDoubleArea(f->context, f->world, s);
		int64_t level = wwLevel_GetSectorDoubleArea(f->context, f->level, s);
		if (mesh != level)
		{
			fprintf(stderr, "sector %d: triangles %lld, sector %lld\n", s, (long long)mesh, (long long)level);
			return -1;
		}
	}
	return sectors;
}

static int testCoversScenes(void)
{
	uint8_t* (*scenes[])(size_t*) = { wwSceneTwoRooms, wwSceneHoleIsland, wwSceneMultiPolygon, wwSceneOverlap, wwSceneVertexFan };
	for (size_t k = 0; k < sizeof(scenes) / sizeof(scenes[0]); ++k)
	{
		size_t size;
		uint8_t* blob = scenes[k](&size);
		UnitFixture f = openBlob(blob, size);
		ENSURE(checkCovers(&f) > 0);
		wwNavMeshInfo info = wwWorld_GetNavMeshInfo(f.context, f.world);
		ENSURE_EQ_INT(info.unmeshedSectors, 0);
		ENSURE_EQ_INT(info.unlinkedPortals, 0);
		closeFixture(&f);
	}
	// The synthetic level: 144 concave rooms with zig-zag portals, every 5th with a pillar hole.
	size_t size;
	uint8_t* blob = wwSceneSynthetic(12, 12, &size);
	UnitFixture f = openBlob(blob, size);
	ENSURE_EQ_INT(checkCovers(&f), 144);
	wwNavMeshInfo info = wwWorld_GetNavMeshInfo(f.context, f.world);
	ENSURE_EQ_INT(info.unmeshedSectors, 0);
	ENSURE_EQ_INT(info.unlinkedPortals, 0);
	ENSURE(info.triangleCount > 144);
	closeFixture(&f);
	// The concave C's surrounding room holds the C as a hole by nesting, though both loops
	// wind alike (its level area counts both): the mesh takes the even-odd area, 500^2 - C.
	blob = wwSceneConcaveC(&size);
	f = openBlob(blob, size);
	int64_t c = 2 * (300 * 300 - 200 * 100);
	ENSURE(wwWorld_GetNavSectorDoubleArea(f.context, f.world, 0) == c);
	ENSURE(wwWorld_GetNavSectorDoubleArea(f.context, f.world, 1) == 2 * 500 * 500 - c);
	closeFixture(&f);
	// The units' rectangle levels (pillars as their own sectors, doors).
	uint32_t n;
	wwRect* rects = wwRectsPillars(&n);
	f = openFixture(rects, n);
	free(rects);
	ENSURE(checkCovers(&f) > 0);
	ENSURE_EQ_INT(wwWorld_GetNavMeshInfo(f.context, f.world).unlinkedPortals, 0);
	closeFixture(&f);
	return 0;
}

// A U-shaped room, one sector: arms x 0..128 and 256..384 up to y 384, joined below y 128.
static UnitFixture uRoom(void)
{
	static const int32_t u[16] = { 0, 0, 384, 0, 384, 384, 256, 384, 256, 128, 128, 128, 128, 384, 0, 384 };
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, u, 8, NULL, NULL);
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	return openBlob(blob, size);
}

// Runs until every (default-sized) unit reached its goal or `bound` ticks passed; returns the ticks taken.
static int runUntilArrived(UnitFixture* f, const wwUnitId* units, const double (*goals)[2], int count, int bound)
{
	int t = 0;
	for (; t < bound; ++t)
	{
		bool all = true;
		for (int i = 0; i < count && all; ++i)
			all = unitState(f, units[i]).state == WW_UNIT_REACHED_GOAL &&
				distanceTo(f, units[i], goals[i][0], goals[i][1]) < 8.5; // the arrive distance: half the hard radius
		if (all)
			return t;
		stepN(f, 1);
	}
	return t;
}

// Two default-sized units (radius 16, 160 map units per second) cross the U from the top
// of one arm to the top of the other, meeting at its bottom: about 750 map units each,
// 5 s unhindered. Before the mesh both stalled at the inner wall.
static int testUShapedRoom(void)
{
	UnitFixture f = uRoom();
	ENSURE(checkCovers(&f) == 1);
	static const double goals[2][2] = { { 320, 352 }, { 64, 340 } };
	wwUnitDef d = wwDefaultUnitDef();
	d.position = wwMakeVec2(64, 352);
	wwUnitId a = wwWorld_CreateUnit(f.context, f.world, &d);
	d.position = wwMakeVec2(320, 340);
	wwUnitId b = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, a, wwMakeVec2(goals[0][0], goals[0][1])));
	ENSURE(wwUnit_MoveTo(f.context, b, wwMakeVec2(goals[1][0], goals[1][1])));
	// The way goes round the inner wall: every corner below its end (y 128) or in an arm,
	// none inside the wall (x 128..256 above y 128).
	wwVec2 corners[WW_MAX_PATH_POINTS];
	uint32_t n =
		wwWorld_FindPath(f.context, f.world, wwMakeVec2(64, 352), wwMakeVec2(320, 352), 16, 56, 24, corners, WW_MAX_PATH_POINTS);
	ENSURE(n >= 3);
	for (uint32_t k = 0; k < n; ++k)
		ENSURE(!(corners[k].x > 128 && corners[k].x < 256 && corners[k].y > 128));
	ENSURE(corners[n - 1].x == 320 && corners[n - 1].y == 352);
	const wwUnitId units[2] = { a, b };
	ENSURE(runUntilArrived(&f, units, goals, 2, 60 * 20) < 60 * 20);
	closeFixture(&f);
	return 0;
}

// A default unit's path across the row's room leaves the row's span (y 64..336) to pass it.
static bool pathRoundsTheRow(UnitFixture* f)
{
	wwVec2 corners[WW_MAX_PATH_POINTS];
	uint32_t n = wwWorld_FindPath(
		f->context, f->world, wwMakeVec2(100, 200), wwMakeVec2(380, 200), 16, 56, 24, corners, WW_MAX_PATH_POINTS);
	bool round = false;
	for (uint32_t k = 0; k < n; ++k)
		round = round || corners[k].y < 64 || corners[k].y > 336;
	return n >= 2 && round;
}

// Three default units crossing the row's room both ways and along it, each arriving within 20 s.
static bool threeCrossTheRow(UnitFixture* f)
{
	static const double goals[3][2] = { { 380, 200 }, { 100, 190 }, { 380, 120 } };
	static const double starts[3][2] = { { 100, 200 }, { 380, 190 }, { 60, 300 } };
	wwUnitId units[3];
	for (int i = 0; i < 3; ++i)
	{
		wwUnitDef d = wwDefaultUnitDef();
		d.position = wwMakeVec2(starts[i][0], starts[i][1]);
		units[i] = wwWorld_CreateUnit(f->context, f->world, &d);
		if (!wwUnit_MoveTo(f->context, units[i], wwMakeVec2(goals[i][0], goals[i][1])))
			return false;
	}
	return runUntilArrived(f, units, goals, 3, 60 * 20) < 60 * 20;
}

// A room with a row of pillars (holes in the one sector) across it, 8 map units apart
// (narrower than a unit): units go round the row's ends to the spot right behind it.
static int testBehindPillarRow(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 480, 400, 0);
	for (int i = 0; i < 7; ++i)
		wwScene_AddRect(&b, 224, 64 + 40 * i, 256, 96 + 40 * i, 1);
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	UnitFixture f = openBlob(blob, size);
	ENSURE(checkCovers(&f) == 1);
	// No way through a gap: the path goes round the row.
	ENSURE(pathRoundsTheRow(&f));
	wwVec2 corners[WW_MAX_PATH_POINTS];
	uint32_t n;
	// A small unit (radius 3) fits through the 8-wide gaps: straight on.
	n = wwWorld_FindPath(f.context, f.world, wwMakeVec2(100, 180), wwMakeVec2(380, 180), 3, 56, 24, corners, WW_MAX_PATH_POINTS);
	ENSURE(n >= 1 && n <= 3);
	ENSURE(threeCrossTheRow(&f));
	closeFixture(&f);
	return 0;
}

// The same row, drawn as raised floors (sectors 64 above the room, higher than a unit
// steps): the gaps between them are no way through for a unit, though no wall is there;
// it goes round the row's ends. A body that steps 80 crosses the blocks straight on.
// (Clearance once counted only walls: paths led through the gaps, and units stalled in
// them, as in freedoom2 MAP12's halls.)
static int testBetweenRaisedFloors(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 480, 400, 0);
	for (int32_t i = 0; i < 7; ++i)
	{
		int32_t y0 = 64 + 40 * i, y1 = 96 + 40 * i;
		const int32_t hole[8] = { 224, y0, 224, y1, 256, y1, 256, y0 };
		const int32_t around[4] = { 1 + i, 1 + i, 1 + i, 1 + i };
		wwScene_AddLoop(&b, hole, 4, around, NULL);
	}
	for (int32_t i = 0; i < 7; ++i)
	{
		int32_t y0 = 64 + 40 * i, y1 = 96 + 40 * i;
		const int32_t block[8] = { 224, y0, 256, y0, 256, y1, 224, y1 };
		const int32_t room[4] = { 0, 0, 0, 0 };
		wwScene_BeginSector(&b, 64, 128, 160);
		wwScene_AddLoop(&b, block, 4, room, NULL);
	}
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	UnitFixture f = openBlob(blob, size);
	ENSURE(pathRoundsTheRow(&f));
	wwVec2 corners[WW_MAX_PATH_POINTS];
	uint32_t n;
	n = wwWorld_FindPath(f.context, f.world, wwMakeVec2(100, 180), wwMakeVec2(380, 180), 16, 56, 80, corners, WW_MAX_PATH_POINTS);
	ENSURE(n >= 1);
	for (uint32_t k = 0; k < n; ++k)
		ENSURE(corners[k].y > 64 && corners[k].y < 336);
	ENSURE(threeCrossTheRow(&f));
	closeFixture(&f);
	return 0;
}

// A square spiral corridor 64 wide (one sector), walls 64 thick, about 3,400 map units
// from its mouth to its heart (21 s at 160 per second).
static int testSpiralCorridor(void)
{
	static const int32_t line[10][2] = { { 0, 0 }, { 640, 0 }, { 640, 640 }, { 128, 640 }, { 128, 128 }, { 512, 128 },
		{ 512, 512 }, { 256, 512 }, { 256, 256 }, { 384, 256 } };
	// The outline: the centre line offset 32 to the right going in, then 32 to the left coming back.
	int32_t xy[40];
	for (int side = 0; side < 2; ++side)
		for (int i = 0; i < 10; ++i)
		{
			int k = side == 0 ? i : 9 - i;
			int32_t nx = 0, ny = 0; // sum of the left normals of the segments at this point
			if (k > 0)
			{
				int32_t dx = line[k][0] - line[k - 1][0], dy = line[k][1] - line[k - 1][1];
				nx += dx == 0 ? (dy > 0 ? -1 : 1) : 0;
				ny += dy == 0 ? (dx > 0 ? 1 : -1) : 0;
			}
			if (k < 9)
			{
				int32_t dx = line[k + 1][0] - line[k][0], dy = line[k + 1][1] - line[k][1];
				nx += dx == 0 ? (dy > 0 ? -1 : 1) : 0;
				ny += dy == 0 ? (dx > 0 ? 1 : -1) : 0;
			}
			int32_t sign = side == 0 ? -1 : 1;
			xy[2 * (side * 10 + i)] = line[k][0] + sign * 32 * nx;
			xy[2 * (side * 10 + i) + 1] = line[k][1] + sign * 32 * ny;
		}
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, xy, 20, NULL, NULL);
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	UnitFixture f = openBlob(blob, size);
	ENSURE(f.level.index1 != 0);
	ENSURE(checkCovers(&f) == 1);
	static const double goals[1][2] = { { 360, 256 } };
	wwUnitDef d = wwDefaultUnitDef();
	d.position = wwMakeVec2(24, 0);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(goals[0][0], goals[0][1])));
	ENSURE(runUntilArrived(&f, &u, goals, 1, 60 * 60) < 60 * 60);
	closeFixture(&f);
	return 0;
}

// No path where there is none: a sector of two separate squares, and a room walled off.
static int testNoPath(void)
{
	size_t size;
	uint8_t* blob = wwSceneMultiPolygon(&size);
	UnitFixture f = openBlob(blob, size);
	wwVec2 corners[WW_MAX_PATH_POINTS];
	// Within one square: found; from one square of the sector to its other: none.
	ENSURE(wwWorld_FindPath(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(40, 40), 1, 56, 24, corners, WW_MAX_PATH_POINTS) ==
		1);
	ENSURE(wwWorld_FindPath(
			   f.context, f.world, wwMakeVec2(25, 25), wwMakeVec2(230, 35), 1, 56, 24, corners, WW_MAX_PATH_POINTS) == 0);
	wwUnitDef d = smallUnit(25, 25);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(230, 35)));
	stepN(&f, 2);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_PATH_FAILED);
	closeFixture(&f);
	// A U room whose arms a unit too wide for the bottom cannot pass: the wall of pillars
	// with no end to go round (the row spans the room).
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 480, 400, 0);
	for (int i = 0; i < 10; ++i)
		wwScene_AddRect(&b, 224, 8 + 40 * i, 256, 40 + 40 * i, 1);
	blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	f = openBlob(blob, size);
	ENSURE(checkCovers(&f) == 1);
	ENSURE(wwWorld_FindPath(
			   f.context, f.world, wwMakeVec2(100, 200), wwMakeVec2(380, 200), 16, 56, 24, corners, WW_MAX_PATH_POINTS) == 0);
	ENSURE(wwWorld_FindPath(
			   f.context, f.world, wwMakeVec2(100, 200), wwMakeVec2(380, 200), 3, 56, 24, corners, WW_MAX_PATH_POINTS) > 0);
	closeFixture(&f);
	return 0;
}

// A patch that moves one vertex cuts only the sectors at that vertex again; the mesh
// still covers every sector exactly, as a fresh load's does.
static int testPatchRecutsTouchedSectors(void)
{
	size_t size;
	uint8_t* blob = wwSceneSynthetic(6, 6, &size);
	UnitFixture f = openBlob(blob, size);
	ENSURE_EQ_INT(wwWorld_GetNavMeshInfo(f.context, f.world).rebuiltSectors, 36);
	// Vertex 100 (blob order), nudged by (3, 2): the sectors whose area changes are the ones it is on.
	const uint8_t* p = blob;
	int64_t before[36];
	for (int32_t s = 0; s < 36; ++s)
		before[s] = wwLevel_GetSectorDoubleArea(f.context, f.level, s);
	int32_t x, y;
	memcpy(&x, p + 32 + 8 * 100, 4);
	memcpy(&y, p + 32 + 8 * 100 + 4, 4);
	wwVertexMove move = { 100, x + 3, y + 2 };
	wwLevelPatch patch = { NULL, 0, NULL, 0, &move, 1 };
	wwLoadResult r;
	ENSURE_EQ_INT(wwLevel_Patch(f.context, f.level, &patch, &r), WW_LOAD_OK);
	ENSURE(wwWorld_SetLevel(f.context, f.world, f.level));
	uint32_t changed = 0;
	for (int32_t s = 0; s < 36; ++s)
		changed += wwLevel_GetSectorDoubleArea(f.context, f.level, s) != before[s];
	wwNavMeshInfo mesh = wwWorld_GetNavMeshInfo(f.context, f.world);
	ENSURE(changed >= 1);
	ENSURE(mesh.rebuiltSectors >= changed && mesh.rebuiltSectors <= 4);
	ENSURE_EQ_INT(checkCovers(&f), 36);
	ENSURE_EQ_INT(mesh.unmeshedSectors, 0);
	ENSURE_EQ_INT(mesh.unlinkedPortals, 0);
	closeFixture(&f);
	return 0;
}

// Paths between points on a lattice over the level, from two worlds on the same level:
// the same corners (exactly) for every pair. Returns the pairs joined, -1 on a difference.
static int32_t samePaths(UnitFixture* f, wwWorldId other)
{
	wwLevelStats st = wwLevel_GetStats(f->context, f->level);
	wwVec2 points[64];
	uint32_t n = 0;
	for (int32_t j = 0; j < 8; ++j)
		for (int32_t i = 0; i < 8; ++i)
		{
			wwVec2 p = wwMakeVec2(st.boundsMinX + (i + 0.5) * (st.boundsMaxX - st.boundsMinX) / 8.0,
				st.boundsMinY + (j + 0.5) * (st.boundsMaxY - st.boundsMinY) / 8.0);
			if (wwLevel_SectorAt(f->context, f->level, p) >= 0)
				points[n++] = p;
		}
	int32_t joined = 0;
	for (uint32_t a = 0; a < n; ++a)
		for (uint32_t b = 0; b < n; b += 3)
		{
			wwVec2 x[WW_MAX_PATH_POINTS], y[WW_MAX_PATH_POINTS];
			uint32_t nx = wwWorld_FindPath(f->context, f->world, points[a], points[b], 12, 56, 24, x, WW_MAX_PATH_POINTS);
			uint32_t ny = wwWorld_FindPath(f->context, other, points[a], points[b], 12, 56, 24, y, WW_MAX_PATH_POINTS);
			if (nx != ny || memcmp(x, y, sizeof(wwVec2) * nx) != 0)
			{
				fprintf(stderr, "path %u -> %u: %u corners patched, %u fresh\n", a, b, nx, ny);
				return -1;
			}
			joined += nx > 0;
		}
	return joined;
}

// The corners of many paths on the synthetic level (144 concave rooms, zig-zag portals,
// pillar holes), hashed: the searches' heaps and caches are tuned for speed, and every
// such change must keep every path bit for bit (unit runs and their pinned hashes follow
// the paths). The pin was taken before those changes; a change that moves it on purpose
// says why and takes a new one.
#define WW_PATHS_PIN 0xf90fb61a4d94a84eull

static uint64_t pathsHash(UnitFixture* f, uint32_t* joined)
{
	wwLevelStats st = wwLevel_GetStats(f->context, f->level);
	wwVec2 points[256];
	uint32_t n = 0;
	for (int32_t j = 0; j < 16; ++j)
		for (int32_t i = 0; i < 16; ++i)
		{
			wwVec2 p = wwMakeVec2(st.boundsMinX + (i + 0.37) * (st.boundsMaxX - st.boundsMinX) / 16.0,
				st.boundsMinY + (j + 0.61) * (st.boundsMaxY - st.boundsMinY) / 16.0);
			if (wwLevel_SectorAt(f->context, f->level, p) >= 0)
				points[n++] = p;
		}
	uint64_t h = 0xcbf29ce484222325ull;
	*joined = 0;
	static const double radii[2] = { 12.0, 4.0 };
	for (uint32_t a = 0; a < n; ++a)
		for (uint32_t b = (a * 7) % 5; b < n; b += 5)
		{
			wwVec2 x[WW_MAX_PATH_POINTS];
			uint32_t k =
				wwWorld_FindPath(f->context, f->world, points[a], points[b], radii[(a + b) & 1], 56, 24, x, WW_MAX_PATH_POINTS);
			*joined += k > 0;
			const uint8_t* bytes = (const uint8_t*)x;
			h = (h ^ k) * 0x100000001b3ull;
			for (size_t q = 0; q < sizeof(wwVec2) * k; ++q)
				h = (h ^ bytes[q]) * 0x100000001b3ull;
		}
	return h;
}

static int testPathsPinned(void)
{
	size_t size;
	uint8_t* blob = wwSceneSynthetic(12, 12, &size);
	UnitFixture f = openBlob(blob, size);
	uint32_t joined;
	uint64_t h = pathsHash(&f, &joined);
	if (h != WW_PATHS_PIN)
		fprintf(stderr, "paths hash %016llx, pinned %016llx (%u paths)\n", (unsigned long long)h,
			(unsigned long long)WW_PATHS_PIN, joined);
	ENSURE(joined > 1000);
	ENSURE(h == WW_PATHS_PIN);
	closeFixture(&f);
	return 0;
}

// A mesh patched in place (one vertex moved, then a portal made blocking, then opened
// again) answers exactly as one built fresh on the patched level: the same triangles
// count, the same joins, the same path for every pair of points.
static int testPatchMatchesFreshBuild(void)
{
	size_t size;
	uint8_t* blob = wwSceneSynthetic(6, 6, &size);
	UnitFixture f = openBlob(blob, size);
	int32_t x, y;
	memcpy(&x, blob + 32 + 8 * 100, 4);
	memcpy(&y, blob + 32 + 8 * 100 + 4, 4);
	wwVertexMove move = { 100, x + 5, y - 4 };
	wwLevelPatch vertexPatch = { NULL, 0, NULL, 0, &move, 1 };
	wwLoadResult r;
	// Every edge of room 7 (inside the lattice: its sides are portals) blocking, then open.
	uint32_t first = 0;
	wwSectorInfo room;
	for (int32_t sector = 0; sector < 7; ++sector)
	{
		ENSURE(wwLevel_GetSector(f.context, f.level, sector, &room));
		first += room.edgeCount;
	}
	ENSURE(wwLevel_GetSector(f.context, f.level, 7, &room));
	wwEdgePatch block[64], open[64];
	ENSURE(room.edgeCount <= 64);
	for (uint32_t k = 0; k < room.edgeCount; ++k)
	{
		block[k] = (wwEdgePatch){ first + k, WW_EDGE_FLAG_BLOCKING };
		open[k] = (wwEdgePatch){ first + k, 0 };
	}
	wwLevelPatch blockPatch = { NULL, 0, block, room.edgeCount, NULL, 0 }, openPatch = { NULL, 0, open, room.edgeCount, NULL, 0 };
	const wwLevelPatch* patches[] = { &vertexPatch, &blockPatch, &openPatch };
	for (int k = 0; k < 3; ++k)
	{
		ENSURE_EQ_INT(wwLevel_Patch(f.context, f.level, patches[k], &r), WW_LOAD_OK);
		ENSURE(wwWorld_SetLevel(f.context, f.world, f.level));
		wwNavMeshInfo patched = wwWorld_GetNavMeshInfo(f.context, f.world);
		ENSURE(patched.rebuiltSectors <= 4);
		wwWorldDef wd = wwDefaultWorldDef();
		wd.level = f.level;
		wwWorldId fresh = wwCreateWorld(f.context, &wd);
		wwNavMeshInfo built = wwWorld_GetNavMeshInfo(f.context, fresh);
		ENSURE_EQ_INT(patched.triangleCount, built.triangleCount);
		ENSURE_EQ_INT(patched.unlinkedPortals, built.unlinkedPortals);
		ENSURE(samePaths(&f, fresh) > 10);
		wwDestroyWorld(f.context, fresh);
	}
	ENSURE_EQ_INT(checkCovers(&f), 36);
	closeFixture(&f);
	return 0;
}

int test_navmesh(void)
{
	RUN_TEST(testCoversScenes);
	RUN_TEST(testUShapedRoom);
	RUN_TEST(testBetweenRaisedFloors);
	RUN_TEST(testBehindPillarRow);
	RUN_TEST(testSpiralCorridor);
	RUN_TEST(testNoPath);
	RUN_TEST(testPatchRecutsTouchedSectors);
	RUN_TEST(testPatchMatchesFreshBuild);
	RUN_TEST(testPathsPinned);
	return 0;
}
