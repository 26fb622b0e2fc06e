// Unit movement rules: acceleration and arrival, turn limits, waypoints, patrols,
// stop and hold, the four cooperation cases, remembered resolutions, hard radii.
#include "unit_fixture.h"
#include "scenes.h"

#include <string.h>

static int testArrive(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef d = smallUnit(5, 30);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(45, 30)));
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_WAITING_FOR_PATH);
	stepN(&f, 1);
	// One tick of acceleration from rest: a * dt.
	ENSURE_NEAR(unitState(&f, u).speed, 10.0 / 60.0, 1e-12);
	double top = 0.0, last = unitState(&f, u).speed;
	bool braked = false;
	for (int t = 0; t < 900 && unitState(&f, u).state != WW_UNIT_REACHED_GOAL; ++t)
	{
		stepN(&f, 1);
		double v = unitState(&f, u).speed;
		ENSURE(v <= 3.0 + 1e-12);
		ENSURE(v - last <= 10.0 / 60.0 + 1e-12 && last - v <= 12.0 / 60.0 + 1e-9);
		top = v > top ? v : top;
		braked = braked || (v < last - 1e-9 && distanceTo(&f, u, 45, 30) < 1.0);
		last = v;
	}
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_REACHED_GOAL);
	ENSURE_NEAR(top, 3.0, 1e-9);
	ENSURE(braked);
	stepN(&f, 30);
	ENSURE(distanceTo(&f, u, 45, 30) < 0.5);
	ENSURE_NEAR(unitState(&f, u).speed, 0.0, 1e-12);
	closeFixture(&f);
	return 0;
}

static int testTurnLimit(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef d = smallUnit(30, 30);
	d.turnRate = 3.0;
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(10, 30.001)); // straight behind it
	stepN(&f, 2);
	double previous = unitState(&f, u).heading;
	for (int t = 0; t < 30; ++t)
	{
		stepN(&f, 1);
		double h = unitState(&f, u).heading;
		double turned = fabs(h - previous);
		if (turned > 3.14159265358979)
			turned = 2 * 3.14159265358979 - turned;
		ENSURE(turned <= 3.0 / 60.0 + 1e-9);
		previous = h;
	}
	ENSURE(fabs(unitState(&f, u).heading) > 1.0); // still turning
	// A turn radius: the rate at speed v is v / radius.
	wwUnitDef e = smallUnit(10, 10);
	e.turnRadius = 2.0;
	wwUnitId r = wwWorld_CreateUnit(f.context, f.world, &e);
	wwUnit_MoveTo(f.context, r, wwMakeVec2(50, 10));
	stepN(&f, 120);
	wwUnit_MoveTo(f.context, r, wwMakeVec2(unitState(&f, r).position.x, 50));
	stepN(&f, 2);
	wwUnitStateRecord s0 = unitState(&f, r);
	stepN(&f, 1);
	wwUnitStateRecord s = unitState(&f, r);
	ENSURE(s0.speed > 1.0);
	ENSURE(fabs(s.heading - s0.heading) <= s0.speed / 2.0 / 60.0 + 1e-9);
	closeFixture(&f);
	return 0;
}

// Runs until the unit has passed near each point; returns the visit order in `order`.
static int visitOrder(UnitFixture* f, wwUnitId u, const wwVec2* pts, int n, int* order, int want, int ticks)
{
	int count = 0, lastVisited = -1;
	for (int t = 0; t < ticks && count < want; ++t)
	{
		stepN(f, 1);
		for (int k = 0; k < n; ++k)
		{
			if (k != lastVisited && distanceTo(f, u, pts[k].x, pts[k].y) < 0.6)
			{
				order[count++] = k;
				lastVisited = k;
			}
		}
	}
	return count;
}

static int testWaypointsAndPatrol(void)
{
	UnitFixture f = openRoom(60, 60);
	wwVec2 pts[3] = { { 10, 10 }, { 40, 10 }, { 40, 40 } };
	wwUnitDef d = smallUnit(5, 5);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE(wwUnit_FollowWaypoints(f.context, u, pts, 3));
	int order[8];
	ENSURE_EQ_INT(visitOrder(&f, u, pts, 3, order, 3, 3000), 3);
	ENSURE(order[0] == 0 && order[1] == 1 && order[2] == 2);
	stepN(&f, 120);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_REACHED_GOAL);

	wwUnitId loop = wwWorld_CreateUnit(f.context, f.world, &d);
	wwWorld_DestroyUnit(f.context, u);
	ENSURE(!wwUnit_IsValid(f.context, u));
	ENSURE(wwUnit_Patrol(f.context, loop, pts, 3, WW_PATROL_LOOP));
	ENSURE_EQ_INT(visitOrder(&f, loop, pts, 3, order, 5, 6000), 5);
	int wantLoop[5] = { 0, 1, 2, 0, 1 };
	for (int i = 0; i < 5; ++i)
		ENSURE_EQ_INT(order[i], wantLoop[i]);
	ENSURE(wwUnit_Patrol(f.context, loop, pts, 3, WW_PATROL_PING_PONG));
	int got = visitOrder(&f, loop, pts, 3, order, 6, 8000);
	ENSURE_EQ_INT(got, 6);
	// Ping-pong from wherever it was: each visit is a neighbour of the previous, turning at the ends.
	for (int i = 1; i < 6; ++i)
		ENSURE_EQ_INT(abs(order[i] - order[i - 1]), 1);
	bool turned = false;
	for (int i = 2; i < 6; ++i)
		turned = turned || order[i] == order[i - 2];
	ENSURE(turned);
	closeFixture(&f);
	return 0;
}

static int testStopHold(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef d = smallUnit(5, 30);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(55, 30));
	stepN(&f, 60);
	ENSURE(unitState(&f, u).speed > 2.0);
	ENSURE(wwUnit_Stop(f.context, u));
	stepN(&f, 30);
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_IDLE);
	ENSURE_NEAR(unitState(&f, u).speed, 0.0, 1e-12);
	// Hold: a higher-priority mover cannot make it move; it avoids it instead.
	wwVec2 here = unitState(&f, u).position;
	ENSURE(wwUnit_Hold(f.context, u));
	wwUnitDef m = smallUnit(here.x - 6, here.y);
	m.priority = 5;
	wwUnitId mover = wwWorld_CreateUnit(f.context, f.world, &m);
	wwUnit_MoveTo(f.context, mover, wwMakeVec2(here.x + 10, here.y));
	for (int t = 0; t < 600; ++t)
	{
		stepN(&f, 1);
		ENSURE(distanceTo(&f, u, here.x, here.y) == 0.0);
	}
	ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_HOLDING);
	ENSURE(distanceTo(&f, mover, here.x + 10, here.y) < 0.5);
	closeFixture(&f);
	return 0;
}

// Case 1: both stopped and overlapping; the lower-priority unit makes the shortest move out.
static int testCaseBothStopped(void)
{
	UnitFixture f = openRoom(40, 40);
	wwUnitDef a = smallUnit(20, 20);
	a.priority = 2;
	wwUnitDef b = smallUnit(20.6, 20);
	wwUnitId hi = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId lo = wwWorld_CreateUnit(f.context, f.world, &b);
	bool sawCase = false;
	for (int t = 0; t < 120; ++t)
	{
		stepN(&f, 1);
		sawCase = sawCase || hasCooperation(&f, WW_COOP_BOTH_STOPPED);
	}
	ENSURE(sawCase);
	ENSURE(distanceTo(&f, hi, 20, 20) == 0.0); // the higher-priority unit stays
	wwUnitStateRecord s = unitState(&f, lo);
	double d = distanceTo(&f, hi, s.position.x, s.position.y);
	ENSURE(d >= 1.0 - 1e-9 && d < 1.3); // out, by about the overlap
	ENSURE(fabs(s.position.y - 20.0) < 1e-9 && s.position.x > 20.6); // straight away from it
	closeFixture(&f);
	return 0;
}

// Case 3.1: a moving higher-priority unit asks a stopped one to get out of the way; it returns after.
static int testCaseAskToMove(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef a = smallUnit(10, 30);
	a.priority = 3;
	wwUnitDef b = smallUnit(30, 30.1);
	wwUnitId hi = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId lo = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, hi, wwMakeVec2(50, 30));
	bool asked = false, movedOut = false;
	double maxAside = 0.0;
	for (int t = 0; t < 900; ++t)
	{
		stepN(&f, 1);
		asked = asked || hasCooperation(&f, WW_COOP_ASK_MOVE);
		movedOut = movedOut || (unitState(&f, lo).flags & WW_UNIT_FLAG_MOVING_OUT) != 0;
		double aside = distanceTo(&f, lo, 30, 30.1);
		maxAside = aside > maxAside ? aside : maxAside;
	}
	ENSURE(asked && movedOut);
	ENSURE(maxAside > 1.0); // it got out of the line
	ENSURE(distanceTo(&f, hi, 50, 30) < 0.5); // the mover got through
	ENSURE(distanceTo(&f, lo, 30, 30.1) < 0.3); // and the other went back
	closeFixture(&f);
	return 0;
}

// A unit standing on its goal in a corridor two units wide cannot step aside for a
// higher-priority unit coming through: it is pushed ahead (case 3.3), and when the push
// ends it stands off its goal, still counted as arrived. With its goal free it walks back
// onto it (before, it stayed where the push left it, out in the room beyond, reporting
// ReachedGoal off a free goal: the 1,000-unit crowds lost dozens of goals so).
static int testArrivedWalksBackToFreedGoal(void)
{
	wwRect rects[2] = { { 0, 0, 30, 2, 0, 128, 0 }, { 30, -10, 50, 12, 0, 128, 0 } };
	UnitFixture f = openFixture(rects, 2);
	wwUnitDef a = smallUnit(2, 1);
	a.priority = 3;
	wwUnitDef b = smallUnit(12, 1);
	wwUnitId hi = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId lo = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, lo, wwMakeVec2(15, 1));
	stepN(&f, 300);
	ENSURE(unitState(&f, lo).state == WW_UNIT_REACHED_GOAL && distanceTo(&f, lo, 15, 1) < 0.3);
	wwUnit_MoveTo(f.context, hi, wwMakeVec2(45, 8));
	bool pushed = false;
	double off = 0.0;
	for (int t = 0; t < 1800; ++t)
	{
		stepN(&f, 1);
		pushed = pushed || hasCooperation(&f, WW_COOP_PUSH);
		off = fmax(off, distanceTo(&f, lo, 15, 1));
	}
	ENSURE(pushed && off > 2.0); // pushed well off its goal
	ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
	ENSURE(distanceTo(&f, hi, 45, 8) < 0.5);
	ENSURE(unitState(&f, lo).state == WW_UNIT_REACHED_GOAL);
	ENSURE(distanceTo(&f, lo, 15, 1) < 0.3); // back on its goal
	closeFixture(&f);
	return 0;
}

// Case 3.2: the mover has the lower priority, so it avoids the stopped unit.
static int testCaseAvoid(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef a = smallUnit(10, 30);
	wwUnitDef b = smallUnit(30, 30.05);
	b.priority = 3;
	wwUnitId m = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId s = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, m, wwMakeVec2(50, 30));
	bool avoided = false;
	for (int t = 0; t < 900; ++t)
	{
		stepN(&f, 1);
		avoided = avoided || hasCooperation(&f, WW_COOP_AVOID) || (unitState(&f, m).flags & WW_UNIT_FLAG_AVOIDING);
		ENSURE(distanceTo(&f, s, 30, 30.05) == 0.0);
	}
	ENSURE(avoided);
	ENSURE(distanceTo(&f, m, 50, 30) < 0.5);
	closeFixture(&f);
	return 0;
}

// Cases 3.3 (push) and 3.4 (repath) in a corridor too narrow to step aside or pass.
static int testCasePushAndRepath(void)
{
	wwRect corridor = { 0, 0, 40, 2, 0, 128, 0 };
	UnitFixture f = openFixture(&corridor, 1);
	wwUnitDef a = smallUnit(3, 1);
	a.priority = 3;
	wwUnitDef b = smallUnit(10, 1);
	wwUnitId hi = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId lo = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, hi, wwMakeVec2(30, 1));
	bool pushed = false;
	for (int t = 0; t < 600; ++t)
	{
		stepN(&f, 1);
		pushed = pushed || hasCooperation(&f, WW_COOP_PUSH);
	}
	ENSURE(pushed);
	ENSURE(unitState(&f, lo).position.x > 20.0); // pushed along the mover's path
	ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
	// Repath: a lower-priority mover meets a holding unit it can neither ask, pass nor push.
	wwUnit_Hold(f.context, hi);
	wwUnitDef c = smallUnit(3, 1);
	c.priority = -1;
	wwUnitId low = wwWorld_CreateUnit(f.context, f.world, &c);
	wwUnit_MoveTo(f.context, low, wwMakeVec2(39, 1));
	bool repathed = false;
	for (int t = 0; t < 900 && !repathed; ++t)
	{
		stepN(&f, 1);
		repathed = hasCooperation(&f, WW_COOP_REPATH);
	}
	ENSURE(repathed);
	ENSURE(wwWorld_GetCounters(f.context, f.world).repaths > 0);
	closeFixture(&f);
	return 0;
}

// Case 4: both moving; the lower-priority unit slows down or pauses.
static int testCaseBothMoving(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef a = smallUnit(10, 30);
	a.priority = 3;
	wwUnitDef b = smallUnit(30, 10);
	wwUnitId hi = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId lo = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, hi, wwMakeVec2(50, 30));
	wwUnit_MoveTo(f.context, lo, wwMakeVec2(30, 50)); // crossing at (30, 30) at the same time
	bool yielded = false, hiYielded = false;
	for (int t = 0; t < 900; ++t)
	{
		stepN(&f, 1);
		uint32_t fl = unitState(&f, lo).flags;
		yielded = yielded || (fl & (WW_UNIT_FLAG_SLOWED | WW_UNIT_FLAG_PAUSED)) != 0;
		hiYielded = hiYielded || (unitState(&f, hi).flags & (WW_UNIT_FLAG_SLOWED | WW_UNIT_FLAG_PAUSED)) != 0;
	}
	ENSURE(yielded && !hiYielded);
	ENSURE(distanceTo(&f, hi, 50, 30) < 0.5);
	ENSURE(distanceTo(&f, lo, 30, 50) < 0.5);
	closeFixture(&f);
	return 0;
}

// Planning: a resolved collision is remembered (not re-opened) until its timeout.
static int testRemembered(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef a = smallUnit(10, 30);
	wwUnitDef b = smallUnit(30, 30.05);
	b.priority = 3;
	wwUnitId m = wwWorld_CreateUnit(f.context, f.world, &a);
	wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, m, wwMakeVec2(50, 30));
	int resolvedTicks = 0, reopened = 0;
	bool wasResolved = false;
	for (int t = 0; t < 600; ++t)
	{
		stepN(&f, 1);
		wwCollisionRecord r[4];
		uint32_t n = wwWorld_GetCollisions(f.context, f.world, r, 4);
		bool resolved = n > 0 && r[0].state == WW_COLLISION_RESOLVED;
		if (wasResolved && n > 0 && r[0].state != WW_COLLISION_RESOLVED)
			reopened++;
		resolvedTicks += resolved;
		wasResolved = resolved || (wasResolved && n > 0);
	}
	ENSURE(resolvedTicks >= 60); // remembered for a while (1.5 s by default)
	ENSURE_EQ_INT(reopened, 0);
	closeFixture(&f);
	return 0;
}

// Hard radii are never overlapped: a circle swap of 100 units, checked every tick.
static int testCircleSwapNoOverlap(void)
{
	wwScenario sc;
	wwScenario_Make(&sc, WW_SCENARIO_CIRCLE, 100);
	UnitFixture f = openFixture(sc.rects, sc.rectCount);
	wwUnitId ids[100];
	for (uint32_t i = 0; i < 100; ++i)
	{
		wwUnitDef d = smallUnit(sc.start[2 * i], sc.start[2 * i + 1]);
		ids[i] = wwWorld_CreateUnit(f.context, f.world, &d);
		wwUnit_MoveTo(f.context, ids[i], wwMakeVec2(sc.goal[2 * i], sc.goal[2 * i + 1]));
	}
	wwUnitStateRecord s[100];
	for (int t = 0; t < 600; ++t)
	{
		stepN(&f, 1);
		ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
		if (t % 50 == 0)
		{
			ENSURE_EQ_INT(wwWorld_GetUnitStates(f.context, f.world, s, 100), 100);
			for (int i = 0; i < 100; ++i)
				for (int j = i + 1; j < 100; ++j)
				{
					double dx = s[i].position.x - s[j].position.x, dy = s[i].position.y - s[j].position.y;
					ENSURE(dx * dx + dy * dy >= 1.0 - 1e-9);
				}
		}
	}
	wwScenario_Free(&sc);
	closeFixture(&f);
	return 0;
}

// Dense crowds flow: a 200-unit circle swap (every unit heads through the centre) clears
// by gap steering, keeping right and deadlock escapes; strict arrival (within one map
// unit of the own goal), never a hard overlap. (Before gap steering: none arrived.)
static int testCrowdFlows(void)
{
	wwScenario sc;
	wwScenario_Make(&sc, WW_SCENARIO_CIRCLE, 200);
	UnitFixture f = openFixture(sc.rects, sc.rectCount);
	wwUnitId ids[200];
	for (uint32_t i = 0; i < 200; ++i)
	{
		wwUnitDef d = smallUnit(sc.start[2 * i], sc.start[2 * i + 1]);
		ids[i] = wwWorld_CreateUnit(f.context, f.world, &d);
		wwUnit_MoveTo(f.context, ids[i], wwMakeVec2(sc.goal[2 * i], sc.goal[2 * i + 1]));
	}
	for (int t = 0; t < 1500; ++t)
	{
		stepN(&f, 1);
		ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
	}
	int reached = 0;
	for (uint32_t i = 0; i < 200; ++i)
		reached += distanceTo(&f, ids[i], sc.goal[2 * i], sc.goal[2 * i + 1]) <= 1.0;
	ENSURE(reached >= 180);
	wwScenario_Free(&sc);
	closeFixture(&f);
	return 0;
}

// 250 units cross the room of 41 pillars (the units bench's pillars-250, its units and its
// 40 s): at least 240 reach their goals strictly, never a hard overlap, and units re-plan
// after escapes. (Without the re-plan a deadlock escape could leave a unit beside a pillar
// its next corner lies behind: 236 reached.)
static int testPillarCrowdReplans(void)
{
	wwScenario sc;
	wwScenario_Make(&sc, WW_SCENARIO_PILLARS, 250);
	UnitFixture f = openFixture(sc.rects, sc.rectCount);
	wwUnitId ids[250];
	for (uint32_t i = 0; i < 250; ++i)
	{
		wwUnitDef d = wwDefaultUnitDef();
		d.position = wwMakeVec2(sc.start[2 * i], sc.start[2 * i + 1]);
		d.heading = sc.heading;
		d.hardRadius = sc.hardRadius;
		d.softRadius = sc.softRadius;
		d.height = sc.height;
		d.maxSpeed = sc.maxSpeed;
		d.acceleration = sc.acceleration;
		d.deceleration = sc.deceleration;
		d.turnRate = sc.turnRate;
		ids[i] = wwWorld_CreateUnit(f.context, f.world, &d);
		wwUnit_MoveTo(f.context, ids[i], wwMakeVec2(sc.goal[2 * i], sc.goal[2 * i + 1]));
	}
	stepN(&f, (int)sc.ticks);
	ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
	ENSURE(wwWorld_GetCounters(f.context, f.world).repaths > 0);
	int reached = 0;
	for (uint32_t i = 0; i < 250; ++i)
		reached += distanceTo(&f, ids[i], sc.goal[2 * i], sc.goal[2 * i + 1]) <= 1.0;
	fprintf(stderr, "pillar crowd: %d of 250 reached\n", reached);
	ENSURE(reached >= 240);
	wwScenario_Free(&sc);
	closeFixture(&f);
	return 0;
}

// Head-on, both keep right: the +x mover passes on the -y side, the -x mover on the +y side.
static int testHeadOnKeepsRight(void)
{
	UnitFixture f = openRoom(60, 60);
	wwUnitDef a = smallUnit(10, 30), b = smallUnit(50, 30);
	wwUnitId east = wwWorld_CreateUnit(f.context, f.world, &a);
	wwUnitId west = wwWorld_CreateUnit(f.context, f.world, &b);
	wwUnit_MoveTo(f.context, east, wwMakeVec2(50, 30));
	wwUnit_MoveTo(f.context, west, wwMakeVec2(10, 30));
	bool passed = false;
	for (int t = 0; t < 900; ++t)
	{
		stepN(&f, 1);
		wwUnitStateRecord e = unitState(&f, east), w = unitState(&f, west);
		if (!passed && fabs(e.position.x - w.position.x) < 0.3)
		{
			passed = true;
			ENSURE(e.position.y < 30.0 && w.position.y > 30.0);
		}
	}
	ENSURE(passed);
	ENSURE(distanceTo(&f, east, 50, 30) < 0.5 && distanceTo(&f, west, 10, 30) < 0.5);
	closeFixture(&f);
	return 0;
}

// A fast unit cannot hop over a thin one or through a wall (sub-stepped moves).
static int testContinuous(void)
{
	wwRect rooms[2] = { { 0, 0, 20, 20, 0, 128, 0 }, { 20, 0, 40, 20, 0, 128, 1 } }; // a shut door at x = 20
	UnitFixture f = openFixture(rooms, 2);
	wwUnitDef fast = smallUnit(5, 10);
	fast.maxSpeed = 600.0; // 10 map units per tick
	fast.acceleration = 1e6;
	wwUnitDef thin = smallUnit(12, 10);
	thin.hardRadius = 0.1;
	thin.softRadius = 0.1;
	wwWorld_CreateUnit(f.context, f.world, &thin);
	wwUnit_Hold(f.context, (wwUnitId){ 1, f.world.index1, 1 });
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &fast);
	wwUnit_MoveTo(f.context, u, wwMakeVec2(15, 10)); // same sector: a straight path through the thin unit
	stepN(&f, 2);
	ENSURE(unitState(&f, u).position.x <= 12.0 - 0.6 + 1e-9);
	closeFixture(&f);
	return 0;
}

// A pillar (a hole in the room's one sector) between a unit and its goal: the path is
// one straight leg (no portal to turn at), and the unit rounds the pillar by following
// its walls, from either side and along either axis, and arrives.
static int testRoundsPillarHole(void)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 60, 40, 0);
	wwScene_AddRect(&b, 28, 18, 32, 22, 1); // 4 x 4 pillar, clockwise: a hole
	size_t size;
	uint8_t* blob = wwScene_Finish(&b, &size);
	wwScene_Free(&b);
	static const double trips[4][4] = { { 20, 20, 40, 20 }, { 40, 20, 20, 20 }, { 30, 10, 30, 30 }, { 22, 19, 39, 21.5 } };
	for (int k = 0; k < 4; ++k)
	{
		uint8_t* copy = malloc(size);
		memcpy(copy, blob, size);
		UnitFixture f = openBlob(copy, size);
		ENSURE(f.level.index1 != 0);
		wwUnitDef d = smallUnit(trips[k][0], trips[k][1]);
		wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
		ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(trips[k][2], trips[k][3])));
		int t = 0;
		while (t < 1200 && unitState(&f, u).state != WW_UNIT_REACHED_GOAL)
		{
			stepN(&f, 1);
			t++;
		}
		ENSURE_EQ_INT(unitState(&f, u).state, WW_UNIT_REACHED_GOAL);
		ENSURE(distanceTo(&f, u, trips[k][2], trips[k][3]) < 0.5);
		ENSURE(t < 600); // 20 map units at 3 per second is about 400 ticks; rounding the pillar adds a little
		closeFixture(&f);
	}
	free(blob);
	return 0;
}

int test_units(void)
{
	RUN_TEST(testArrive);
	RUN_TEST(testTurnLimit);
	RUN_TEST(testWaypointsAndPatrol);
	RUN_TEST(testStopHold);
	RUN_TEST(testCaseBothStopped);
	RUN_TEST(testCaseAskToMove);
	RUN_TEST(testArrivedWalksBackToFreedGoal);
	RUN_TEST(testCaseAvoid);
	RUN_TEST(testCasePushAndRepath);
	RUN_TEST(testCaseBothMoving);
	RUN_TEST(testRemembered);
	RUN_TEST(testCircleSwapNoOverlap);
	RUN_TEST(testContinuous);
	RUN_TEST(testCrowdFlows);
	RUN_TEST(testPillarCrowdReplans);
	RUN_TEST(testHeadOnKeepsRight);
	RUN_TEST(testRoundsPillarHole);
	return 0;
}
