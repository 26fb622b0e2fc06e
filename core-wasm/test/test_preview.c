// The editor preview's calls: live unit edits (wwUnit_SetDef) and the debug reads
// (wwUnit_GetPath, wwUnit_GetPredictions, wwUnit_GetInfo).
#include "unit_fixture.h"

// SetDef keeps where the unit is and what it does; only the parameters change.
static int testSetDefKeepsState(void)
{
	UnitFixture f = openRoom(120, 20);
	wwUnitDef d = smallUnit(10, 10);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(110, 10)));
	stepN(&f, 60);
	wwUnitStateRecord before = unitState(&f, u);
	ENSURE_EQ_INT(before.state, WW_UNIT_MOVING);
	ENSURE_NEAR(before.speed, 3.0, 1e-9);

	wwUnitDef faster = d;
	faster.maxSpeed = 6.0;
	faster.position = wwMakeVec2(-500, -500); // ignored
	ENSURE(wwUnit_SetDef(f.context, u, &faster));
	wwUnitStateRecord same = unitState(&f, u);
	ENSURE_NEAR(same.position.x, before.position.x, 0.0);
	ENSURE_NEAR(same.position.y, before.position.y, 0.0);
	ENSURE_EQ_INT(same.state, WW_UNIT_MOVING);
	ENSURE_EQ_INT(wwWorld_GetCounters(f.context, f.world).tick, 60);

	stepN(&f, 60);
	wwUnitStateRecord after = unitState(&f, u);
	ENSURE(after.speed > 5.9); // accelerated to the new top speed, no restart
	ENSURE(after.position.x - before.position.x > 4.5);

	// Slower than the current speed: the speed is clamped at once.
	wwUnitDef slow = d;
	slow.maxSpeed = 1.0;
	ENSURE(wwUnit_SetDef(f.context, u, &slow));
	ENSURE_NEAR(unitState(&f, u).speed, 1.0, 1e-12);
	closeFixture(&f);
	return 0;
}

// A bigger body repaths (its path may not fit any more); a bad def is refused and changes nothing.
static int testSetDefRepathsAndRefuses(void)
{
	UnitFixture f = openRoom(120, 20);
	wwUnitDef d = smallUnit(10, 10);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(110, 10)));
	stepN(&f, 10);
	uint64_t repaths = wwWorld_GetCounters(f.context, f.world).repaths;
	wwUnitDef big = d;
	big.hardRadius = 1.0;
	big.softRadius = 1.5;
	ENSURE(wwUnit_SetDef(f.context, u, &big));
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_WAITING_FOR_PATH);
	ENSURE_EQ_INT(wwWorld_GetCounters(f.context, f.world).repaths, repaths + 1);

	wwUnitDef bad = big;
	bad.softRadius = 0.5; // smaller than the hard radius
	ENSURE(!wwUnit_SetDef(f.context, u, &bad));
	bad = big;
	bad.maxSpeed = NAN;
	ENSURE(!wwUnit_SetDef(f.context, u, &bad));
	ENSURE(!wwUnit_SetDef(f.context, u, NULL));
	uint64_t hash = wwWorld_Hash(f.context, f.world);
	ENSURE(!wwUnit_SetDef(f.context, u, &bad));
	ENSURE(wwWorld_Hash(f.context, f.world) == hash);

	stepN(&f, 2400); // 100 map units at 3 per second
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_REACHED_GOAL);
	ENSURE(distanceTo(&f, u, 110, 10) <= 0.5 + 1e-9); // the new arrive distance: hard / 2

	wwWorld_DestroyUnit(f.context, u);
	ENSURE(!wwUnit_SetDef(f.context, u, &big)); // stale id
	closeFixture(&f);
	return 0;
}

// The path read back ends at the goal and shrinks as corners are passed; info names
// the order; predictions lie ahead of a moving unit.
static int testDebugReads(void)
{
	wwRect rooms[] = { { 0, 0, 40, 40, 0, 128, 0 }, { 40, 15, 60, 25, 0, 128, 0 }, { 60, 0, 100, 40, 0, 128, 0 } };
	UnitFixture f = openFixture(rooms, 3);
	wwUnitDef d = smallUnit(10, 35);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwVec2 path[WW_MAX_PATH_POINTS];
	ENSURE_EQ_INT(wwUnit_GetPath(f.context, u, path, WW_MAX_PATH_POINTS), 0);
	wwUnitInfo info;
	ENSURE(wwUnit_GetInfo(f.context, u, &info));
	ENSURE_EQ_INT(info.orderKind, 0);
	ENSURE(!info.hasSlot && info.group.index1 == 0);

	wwVec2 points[2] = { { 90, 35 }, { 90, 5 } };
	ENSURE(wwUnit_FollowWaypoints(f.context, u, points, 2));
	stepN(&f, 2);
	uint32_t n = wwUnit_GetPath(f.context, u, path, WW_MAX_PATH_POINTS);
	ENSURE(n >= 2); // round the corridor's corners to the first waypoint
	ENSURE_NEAR(path[n - 1].x, 90, 1e-9);
	ENSURE_NEAR(path[n - 1].y, 35, 1e-9);
	ENSURE_EQ_INT(wwUnit_GetPath(f.context, u, path, 1), 1); // capacity respected
	ENSURE(wwUnit_GetInfo(f.context, u, &info));
	ENSURE_EQ_INT(info.orderKind, 1);
	ENSURE_EQ_INT(info.orderIndex, 0);
	ENSURE_EQ_INT(info.orderCount, 2);
	ENSURE_EQ_INT(info.cornersLeft, n);

	stepN(&f, 60);
	wwVec2 predicted[WW_PREDICTION_COUNT];
	ENSURE_EQ_INT(wwUnit_GetPredictions(f.context, u, predicted, WW_PREDICTION_COUNT), WW_PREDICTION_COUNT);
	wwUnitStateRecord s = unitState(&f, u);
	ENSURE(predicted[WW_PREDICTION_COUNT - 1].x > s.position.x); // heading east, the last sample is ahead
	uint32_t fewer = wwUnit_GetPath(f.context, u, path, WW_MAX_PATH_POINTS);
	ENSURE(fewer <= n);
	closeFixture(&f);
	return 0;
}

// A formation member's info names its group and its slot, which matches wwGroup_GetSlot.
static int testInfoNamesSlot(void)
{
	UnitFixture f = openRoom(120, 120);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.spacing = 1.5;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	wwUnitId units[4];
	for (int i = 0; i < 4; ++i)
	{
		wwUnitDef d = smallUnit(20 + i * 1.5, 20);
		d.group = g;
		units[i] = wwWorld_CreateUnit(f.context, f.world, &d);
	}
	ENSURE(wwGroup_MoveTo(f.context, g, wwMakeVec2(80, 60)));
	stepN(&f, 30);
	for (uint32_t i = 0; i < 4; ++i)
	{
		wwUnitInfo info;
		ENSURE(wwUnit_GetInfo(f.context, units[i], &info));
		ENSURE(info.group.index1 == g.index1 && info.group.generation == g.generation);
		ENSURE_EQ_INT(info.groupIndex, i);
		ENSURE(info.hasSlot);
		wwVec2 slot;
		ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
		ENSURE_NEAR(info.slot.x, slot.x, 0.0);
		ENSURE_NEAR(info.slot.y, slot.y, 0.0);
		wwVec2 path[WW_MAX_PATH_POINTS];
		ENSURE_EQ_INT(info.orderKind, 3); // steering to its slot: no own path to show
		ENSURE_EQ_INT(info.cornersLeft, 0);
		ENSURE_EQ_INT(wwUnit_GetPath(f.context, units[i], path, WW_MAX_PATH_POINTS), 0);
	}
	closeFixture(&f);
	return 0;
}

int test_preview(void)
{
	RUN_TEST(testSetDefKeepsState);
	RUN_TEST(testSetDefRepathsAndRefuses);
	RUN_TEST(testDebugReads);
	RUN_TEST(testInfoNamesSlot);
	return 0;
}
