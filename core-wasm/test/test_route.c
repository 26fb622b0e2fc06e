// wwWorld_GetRouteNarrowest: the narrowest portal on the widest route, the editor's
// width warning; and the formation width in wwGroupState.
#include "unit_fixture.h"

#include <math.h>

// West room, east room, joined by a corridor 10 wide (y 20..30) and one 40 wide
// (y 150..190); `wideClosed` shuts the wide one's portals.
static UnitFixture twoWays(int32_t wideClosed)
{
	wwRect rects[] = {
		{ 0, 0, 100, 200, 0, 128, 0 },
		{ 200, 0, 300, 200, 0, 128, 0 },
		{ 100, 20, 200, 30, 0, 128, 0 },
		{ 100, 150, 200, 190, 0, 128, wideClosed },
	};
	return openFixture(rects, 4);
}

static int testWidestRouteNamesItsNarrowestPortal(void)
{
	UnitFixture f = twoWays(0);
	wwRouteNarrowest r;
	ENSURE(wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(50, 100), wwMakeVec2(250, 100), 2.0, 1.0, &r));
	ENSURE_NEAR(r.width, 40.0, 1e-9); // the wide corridor, not the nearer narrow one
	ENSURE_NEAR(r.at.y, 170.0, 1e-9);
	ENSURE(r.at.x == 100.0 || r.at.x == 200.0);
	ENSURE((r.sectorA == 0 && r.sectorB == 3) || (r.sectorA == 3 && r.sectorB == 0) || (r.sectorA == 1 && r.sectorB == 3) ||
		(r.sectorA == 3 && r.sectorB == 1));
	closeFixture(&f);

	// With the wide corridor shut, the only way is 10 wide: its portal is named.
	f = twoWays(1);
	ENSURE(wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(50, 100), wwMakeVec2(250, 100), 2.0, 1.0, &r));
	ENSURE_NEAR(r.width, 10.0, 1e-9);
	ENSURE_NEAR(r.at.y, 25.0, 1e-9);
	closeFixture(&f);
	return 0;
}

static int testNoRouteSameSectorAndBadInput(void)
{
	wwRect rects[] = {
		{ 0, 0, 100, 100, 0, 128, 0 }, { 100, 0, 200, 100, 0, 128, 0 },
		{ 200, 0, 300, 100, 0, 20, 0 }, // 20 high: a body of 30 does not fit
	};
	UnitFixture f = openFixture(rects, 3);
	wwRouteNarrowest r;
	ENSURE(wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(90, 90), 30.0, 1.0, &r));
	ENSURE(isinf(r.width) && r.sectorA == -1 && r.sectorB == -1); // one sector: no portal crossed
	ENSURE(wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(150, 50), 30.0, 1.0, &r));
	ENSURE_NEAR(r.width, 100.0, 1e-9);
	ENSURE(r.sectorA + r.sectorB == 1 && r.at.x == 100.0);
	ENSURE(!wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(250, 50), 30.0, 1.0, &r));
	ENSURE(wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(250, 50), 10.0, 1.0, &r));
	ENSURE(!wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(500, 50), 10.0, 1.0, &r));
	ENSURE(!wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(150, 50), NAN, 1.0, &r));
	ENSURE(!wwWorld_GetRouteNarrowest(f.context, f.world, wwMakeVec2(10, 10), wwMakeVec2(150, 50), 10.0, 1.0, NULL));
	closeFixture(&f);
	return 0;
}

// A line of four at spacing 1.5, hard radius 0.5: 3 gaps of 1.5 plus a radius each side.
static int testGroupStateHasItsWidth(void)
{
	UnitFixture f = openRoom(120, 120);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.shape = WW_FORMATION_LINE;
	gd.spacing = 1.5;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	for (int i = 0; i < 4; ++i)
	{
		wwUnitDef d = smallUnit(20 + i * 1.5, 20);
		d.group = g;
		ENSURE(wwWorld_CreateUnit(f.context, f.world, &d).index1 != 0);
	}
	wwGroupState s;
	ENSURE(wwGroup_GetState(f.context, g, &s));
	ENSURE_NEAR(s.width, 0.0, 0.0);
	ENSURE(wwGroup_MoveTo(f.context, g, wwMakeVec2(80, 60)));
	ENSURE(wwGroup_GetState(f.context, g, &s));
	ENSURE_NEAR(s.width, 3 * 1.5 + 2 * 0.5, 1e-9);
	closeFixture(&f);
	return 0;
}

int test_route(void)
{
	RUN_TEST(testWidestRouteNamesItsNarrowestPortal);
	RUN_TEST(testNoRouteSameSectorAndBadInput);
	RUN_TEST(testGroupStateHasItsWidth);
	return 0;
}
