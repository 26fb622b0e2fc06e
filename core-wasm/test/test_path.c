// Pathfinding: portals too narrow, steps too high and ceilings too low are not
// crossed; string pulling; the per-tick budget; repath after a geometry edit.
#include "unit_fixture.h"

#include <string.h>

// Room A (0..20), a door sector (20..24 x 8..8+width), room B (24..44); floors/ceiling of the door given.
static UnitFixture doorFixture(int32_t width, int32_t floor, int32_t ceiling)
{
	wwRect r[3] = { { 0, 0, 20, 20, 0, 128, 0 }, { 20, 8, 24, 8 + width, floor, ceiling, 0 }, { 24, 0, 44, 20, 0, 128, 0 } };
	return openFixture(r, 3);
}

static int tryCross(int32_t width, int32_t floor, int32_t ceiling, bool expectPath)
{
	UnitFixture f = doorFixture(width, floor, ceiling);
	wwUnitDef d = smallUnit(5, 10);
	d.height = 56.0;
	d.stepHeight = 24.0;
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(40, 10));
	stepN(&f, 1);
	ENSURE_EQ_INT(unitState(&f, u).state, expectPath ? WW_UNIT_MOVING : WW_UNIT_PATH_FAILED);
	if (expectPath)
	{
		stepN(&f, 900);
		ENSURE(distanceTo(&f, u, 40, 10) < 0.5);
		ENSURE_EQ_INT(unitState(&f, u).sector, 2);
	}
	closeFixture(&f);
	return 0;
}

static int testPortalRules(void)
{
	ENSURE(tryCross(4, 0, 128, true) == 0);
	ENSURE(tryCross(1, 0, 128, true) == 0); // exactly the diameter
	ENSURE(tryCross(4, 20, 128, true) == 0); // a climbable step (24)
	ENSURE(tryCross(4, 30, 128, false) == 0); // too high a step
	ENSURE(tryCross(4, 0, 50, false) == 0); // ceiling lower than the unit (56)
	// Narrower than the diameter: a unit of radius 0.5 cannot pass a 1-wide door if it is 0.6.
	UnitFixture f = doorFixture(1, 0, 128);
	wwUnitDef d = smallUnit(5, 10);
	d.hardRadius = 0.6;
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(40, 10));
	stepN(&f, 1);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_PATH_FAILED);
	closeFixture(&f);
	return 0;
}

// Through the pillar grid a path across open cells is pulled straight: few corners,
// and the unit's route is close to the straight line.
static int testFunnel(void)
{
	uint32_t n;
	wwRect* rects = wwRectsPillars(&n);
	UnitFixture f = openFixture(rects, n);
	free(rects);
	wwUnitDef d = smallUnit(5, 6);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(115, 6)); // along y = 6, between pillar rows
	stepN(&f, 1);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_MOVING);
	double maxOff = 0.0;
	for (int t = 0; t < 3000 && unitState(&f, u).state != WW_UNIT_REACHED_GOAL; ++t)
	{
		stepN(&f, 1);
		double off = fabs(unitState(&f, u).position.y - 6.0);
		maxOff = off > maxOff ? off : maxOff;
	}
	ENSURE(distanceTo(&f, u, 115, 6) < 0.5);
	ENSURE(maxOff < 0.1); // string pulled through ~30 portals: a straight line
	// Around a pillar: from the left of pillar (12,12) to its right.
	wwUnitId v = wwWorld_CreateUnit(f.context, f.world, &d);
	wwWorld_DestroyUnit(f.context, u);
	wwUnit_MoveTo(f.context, v, wwMakeVec2(5, 12));
	stepN(&f, 600);
	wwUnit_MoveTo(f.context, v, wwMakeVec2(19, 12));
	stepN(&f, 600);
	ENSURE(distanceTo(&f, v, 19, 12) < 0.5);
	closeFixture(&f);
	return 0;
}

// 1,000 orders on one tick: the budget spreads the searches over ticks.
static int testBudget(void)
{
	uint32_t n;
	wwRect* rects = wwRectsPillars(&n);
	wwContextDef cdef = wwDefaultContextDef();
	UnitFixture f;
	f.context = wwCreateContext(&cdef);
	f.level = fixtureLevel(f.context, rects, n, &f.blob);
	free(rects);
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = f.level;
	wd.pathBudget = 2000;
	f.world = wwCreateWorld(f.context, &wd);
	for (int i = 0; i < 1000; ++i)
	{
		wwUnitDef d = smallUnit(3.0 + (i % 20) * 1.2, 3.0 + (i / 20) * 1.2 * 0.0 + (i / 20) % 3 * 1.1);
		d.position = wwMakeVec2(3.0 + (i % 25) * 1.3, 3.0 + (i / 25) * 1.3 > 110 ? 110 : 3.0 + (i / 25) * 1.3);
		wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
		wwUnit_MoveTo(f.context, u, wwMakeVec2(117, 117));
	}
	stepN(&f, 1);
	wwWorldCounters c = wwWorld_GetCounters(f.context, f.world);
	ENSURE(c.pathsSolved > 0 && c.pathsSolved < 1000);
	ENSURE(c.nodesExpanded <= 2000 + 1000); // one search may overrun the rest of the budget
	ENSURE(c.pathsQueued > 0);
	int ticks = 1;
	while (wwWorld_GetCounters(f.context, f.world).pathsQueued > 0 && ticks < 1000)
	{
		stepN(&f, 1);
		ticks++;
	}
	ENSURE(wwWorld_GetCounters(f.context, f.world).pathsQueued == 0);
	ENSURE(ticks > 2);
	closeFixture(&f);
	return 0;
}

// wwWorld_SetLevel with the door shut: units whose path crossed it repath (and fail, or
// take the other door).
static int testRepathAfterEdit(void)
{
	wwRect open[4] = { { 0, 0, 20, 40, 0, 128, 0 }, { 20, 8, 24, 12, 0, 128, 0 }, { 24, 0, 44, 40, 0, 128, 0 },
		{ 20, 30, 24, 34, 0, 128, 0 } };
	UnitFixture f = openFixture(open, 4);
	wwUnitDef d = smallUnit(5, 10);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(40, 10));
	stepN(&f, 60);
	ENSURE(unitState(&f, u).position.x < 20.0);
	// The edit: the lower door shuts.
	wwRect shut[4];
	memcpy(shut, open, sizeof(shut));
	shut[1].closed = 1;
	uint8_t* blob2;
	wwLevelId edited = fixtureLevel(f.context, shut, 4, &blob2);
	uint64_t before = wwWorld_GetCounters(f.context, f.world).repaths;
	ENSURE(wwWorld_SetLevel(f.context, f.world, edited));
	ENSURE(wwWorld_GetCounters(f.context, f.world).repaths == before + 1);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_WAITING_FOR_PATH);
	bool upper = false;
	for (int t = 0; t < 2400 && unitState(&f, u).state != WW_UNIT_REACHED_GOAL; ++t)
	{
		stepN(&f, 1);
		upper = upper ||
			(unitState(&f, u).position.y > 28.0 && unitState(&f, u).position.x > 19.0 && unitState(&f, u).position.x < 25.0);
	}
	ENSURE(upper); // went round through the other door
	ENSURE(distanceTo(&f, u, 40, 10) < 0.5);
	// Shut both: no path at all.
	shut[3].closed = 1;
	uint8_t* blob3;
	wwLevelId sealed = fixtureLevel(f.context, shut, 4, &blob3);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(5, 10));
	ENSURE(wwWorld_SetLevel(f.context, f.world, sealed));
	stepN(&f, 2);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_PATH_FAILED);
	free(blob2);
	free(blob3);
	closeFixture(&f);
	return 0;
}

int test_path(void)
{
	RUN_TEST(testPortalRules);
	RUN_TEST(testFunnel);
	RUN_TEST(testBudget);
	RUN_TEST(testRepathAfterEdit);
	return 0;
}
