// Live group edits (the editor preview): wwGroup_SetDef, wwGroup_RemoveUnit,
// wwGroup_AddUnit on a moving group, wwWorld_DestroyGroup, and stale ids.
#include "scenes.h"
#include "unit_fixture.h"

#include <stdio.h>

// Moves of the formation sweep that arrive within 30 s (of 174; see testFormationSweep).
#define WW_SWEEP_ARRIVED_FLOOR 164

// Four units in a line formation, ordered to (goalX, 60), stepped `ticks`.
static wwGroupId lineOfFour(UnitFixture* f, wwUnitId* units, double goalX, int ticks)
{
	wwGroupDef gd = wwDefaultGroupDef();
	gd.shape = WW_FORMATION_LINE;
	gd.spacing = 1.5;
	gd.turnRate = 3.0;
	wwGroupId g = wwWorld_CreateGroup(f->context, f->world, &gd);
	for (int i = 0; i < 4; ++i)
	{
		wwUnitDef d = smallUnit(20 + i * 1.5, 20);
		d.group = g;
		units[i] = wwWorld_CreateUnit(f->context, f->world, &d);
	}
	wwGroup_MoveTo(f->context, g, wwMakeVec2(goalX, 60));
	stepN(f, ticks);
	return g;
}

// A moving line becomes a box in place: anchor, facing, tick kept; the members'
// slots are the box's at once, and the box arrives at the goal.
static int testSetDefReshapesMovingFormation(void)
{
	UnitFixture f = openRoom(120, 120);
	wwUnitId units[4];
	wwGroupId g = lineOfFour(&f, units, 80, 90);
	wwGroupState before;
	ENSURE(wwGroup_GetState(f.context, g, &before));
	ENSURE_EQ_INT(before.mode, WW_GROUP_FORMED);

	wwGroupDef box = wwDefaultGroupDef();
	box.shape = WW_FORMATION_BOX;
	box.spacing = 2.0;
	box.turnRate = 3.0;
	box.facing = 1.0; // ignored: the order in progress keeps its facing
	ENSURE(wwGroup_SetDef(f.context, g, &box));
	wwGroupState after;
	ENSURE(wwGroup_GetState(f.context, g, &after));
	ENSURE_NEAR(after.anchor.x, before.anchor.x, 0.0);
	ENSURE_NEAR(after.anchor.y, before.anchor.y, 0.0);
	ENSURE_NEAR(after.facing, before.facing, 0.0);
	ENSURE_EQ_INT(after.mode, WW_GROUP_FORMED);
	ENSURE_EQ_INT(wwWorld_GetCounters(f.context, f.world).tick, 90);

	// Box of 4: 2 x 2 at spacing 2, offsets (+-1, +-1) in the formation frame.
	double c = wwCos(after.facing), s = wwSin(after.facing);
	for (uint32_t i = 0; i < 4; ++i)
	{
		double ox = (i < 2 ? 1.0 : -1.0), oy = (i % 2 == 0 ? 1.0 : -1.0);
		wwVec2 slot;
		ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
		ENSURE_NEAR(slot.x, after.anchor.x + c * ox - s * oy, 1e-9);
		ENSURE_NEAR(slot.y, after.anchor.y + s * ox + c * oy, 1e-9);
	}

	stepN(&f, 3000);
	ENSURE(wwGroup_GetState(f.context, g, &after));
	ENSURE_EQ_INT(after.mode, WW_GROUP_ARRIVED);
	for (uint32_t i = 0; i < 4; ++i)
	{
		wwVec2 slot;
		ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
		ENSURE(distanceTo(&f, units[i], slot.x, slot.y) < 1.0);
	}

	// An arrived box respaced: the members walk to the wider slots.
	box.spacing = 3.0;
	ENSURE(wwGroup_SetDef(f.context, g, &box));
	stepN(&f, 600);
	for (uint32_t i = 0; i < 4; ++i)
	{
		wwVec2 slot;
		ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
		ENSURE(distanceTo(&f, units[i], slot.x, slot.y) < 1.0);
		ENSURE_NEAR(distanceTo(&f, units[i], 80, 60), 1.5 * sqrt(2.0), 1.0);
	}
	closeFixture(&f);
	return 0;
}

// A bad def is refused and changes nothing; an idle group takes the new facing.
static int testSetDefRefusesAndSetsIdleFacing(void)
{
	UnitFixture f = openRoom(120, 120);
	wwGroupDef gd = wwDefaultGroupDef();
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	wwGroupDef bad = gd;
	bad.spacing = 0.0;
	ENSURE(!wwGroup_SetDef(f.context, g, &bad));
	bad = gd;
	bad.turnRate = NAN;
	ENSURE(!wwGroup_SetDef(f.context, g, &bad));
	bad = gd;
	bad.shape = WW_FORMATION_CUSTOM; // no slots
	ENSURE(!wwGroup_SetDef(f.context, g, &bad));
	ENSURE(!wwGroup_SetDef(f.context, g, NULL));
	wwGroupState state;
	ENSURE(wwGroup_GetState(f.context, g, &state));
	ENSURE_NEAR(state.facing, 0.0, 0.0);

	wwGroupDef turned = gd;
	turned.facing = 1.25;
	ENSURE(wwGroup_SetDef(f.context, g, &turned));
	ENSURE(wwGroup_GetState(f.context, g, &state));
	ENSURE_NEAR(state.facing, 1.25, 0.0);

	// Custom slots: more than before grow the world's offsets; the slot is used.
	wwVec2 slots[2] = { { 0.0, 0.0 }, { -3.0, 0.0 } };
	wwGroupDef custom = gd;
	custom.shape = WW_FORMATION_CUSTOM;
	custom.slots = slots;
	custom.slotCount = 2;
	ENSURE(wwGroup_SetDef(f.context, g, &custom));
	closeFixture(&f);
	return 0;
}

// A member leaving a moving formation stops where it is; the others go on.
static int testRemoveUnitStopsFollower(void)
{
	UnitFixture f = openRoom(120, 120);
	wwUnitId units[4];
	wwGroupId g = lineOfFour(&f, units, 100, 90);
	ENSURE(wwGroup_RemoveUnit(f.context, g, units[3]));
	ENSURE(!wwGroup_RemoveUnit(f.context, g, units[3])); // not a member any more
	wwUnitInfo info;
	ENSURE(wwUnit_GetInfo(f.context, units[3], &info));
	ENSURE_EQ_INT(info.group.index1, 0);
	ENSURE(!info.hasSlot);
	wwGroupState state;
	ENSURE(wwGroup_GetState(f.context, g, &state));
	ENSURE_EQ_INT(state.memberCount, 3);

	wwUnitStateRecord left = unitState(&f, units[3]);
	stepN(&f, 120);
	wwUnitStateRecord stopped = unitState(&f, units[3]);
	ENSURE_EQ_INT(stopped.state, WW_UNIT_IDLE);
	ENSURE_NEAR(stopped.speed, 0.0, 1e-9);
	ENSURE(distanceTo(&f, units[3], left.position.x, left.position.y) < 2.0); // braked, did not follow
	ENSURE_EQ_INT(unitState(&f, units[0]).state, WW_UNIT_MOVING);

	// Joining again keeps its own (no) order until the next group order.
	ENSURE(wwGroup_AddUnit(f.context, g, units[3]));
	ENSURE(wwGroup_GetState(f.context, g, &state));
	ENSURE_EQ_INT(state.memberCount, 4);
	ENSURE_EQ_INT(unitState(&f, units[3]).state, WW_UNIT_IDLE);
	ENSURE(wwGroup_MoveTo(f.context, g, wwMakeVec2(60, 100)));
	ENSURE(wwUnit_GetInfo(f.context, units[3], &info));
	ENSURE_EQ_INT(info.orderKind, 3);
	closeFixture(&f);
	return 0;
}

// Joining another group leaves the first (a follower of the first stops).
static int testAddUnitMovesBetweenGroups(void)
{
	UnitFixture f = openRoom(120, 120);
	wwUnitId units[4];
	wwGroupId g = lineOfFour(&f, units, 100, 60);
	wwGroupDef gd = wwDefaultGroupDef();
	wwGroupId other = wwWorld_CreateGroup(f.context, f.world, &gd);
	ENSURE(wwGroup_AddUnit(f.context, other, units[0]));
	wwGroupState state;
	ENSURE(wwGroup_GetState(f.context, g, &state));
	ENSURE_EQ_INT(state.memberCount, 3);
	ENSURE(wwGroup_GetState(f.context, other, &state));
	ENSURE_EQ_INT(state.memberCount, 1);
	wwUnitInfo info;
	ENSURE(wwUnit_GetInfo(f.context, units[0], &info));
	ENSURE(info.group.index1 == other.index1 && info.group.generation == other.generation);
	ENSURE_EQ_INT(info.orderKind, 0);
	closeFixture(&f);
	return 0;
}

// Destroyed groups: their ids go stale and every call refuses them without a trap.
static int testDestroyGroupAndStaleIds(void)
{
	UnitFixture f = openRoom(120, 120);
	wwUnitId units[4];
	wwGroupId g = lineOfFour(&f, units, 100, 30);
	wwWorld_DestroyGroup(f.context, g);
	wwGroupDef gd = wwDefaultGroupDef();
	wwGroupState state;
	wwVec2 slot;
	ENSURE(!wwGroup_GetState(f.context, g, &state));
	ENSURE(!wwGroup_SetDef(f.context, g, &gd));
	ENSURE(!wwGroup_RemoveUnit(f.context, g, units[0]));
	ENSURE(!wwGroup_AddUnit(f.context, g, units[0]));
	ENSURE(!wwGroup_MoveTo(f.context, g, wwMakeVec2(10, 10)));
	ENSURE(!wwGroup_GetSlot(f.context, g, 0, &slot));
	wwWorld_DestroyGroup(f.context, g); // twice: ignored
	ENSURE_EQ_INT(unitState(&f, units[0]).state, WW_UNIT_IDLE);

	// The slot is reused with a new generation; the old id stays stale.
	wwGroupId again = wwWorld_CreateGroup(f.context, f.world, &gd);
	ENSURE_EQ_INT(again.index1, g.index1);
	ENSURE(again.generation != g.generation);
	ENSURE(!wwGroup_SetDef(f.context, g, &gd));
	ENSURE(wwGroup_SetDef(f.context, again, &gd));
	wwGroupId none = wwNullGroupId;
	ENSURE(!wwGroup_SetDef(f.context, none, &gd));
	ENSURE(!wwGroup_RemoveUnit(f.context, again, wwNullUnitId));
	closeFixture(&f);
	return 0;
}

// A snapshot taken after live group edits restores and replays to the same hash.
static int testSnapshotAfterEdits(void)
{
	UnitFixture f = openRoom(120, 120);
	wwUnitId units[4];
	wwGroupId g = lineOfFour(&f, units, 100, 60);
	wwGroupDef wedge = wwDefaultGroupDef();
	wedge.shape = WW_FORMATION_WEDGE;
	wedge.spacing = 2.0;
	ENSURE(wwGroup_SetDef(f.context, g, &wedge));
	ENSURE(wwGroup_RemoveUnit(f.context, g, units[1]));
	stepN(&f, 10);
	size_t size = wwWorld_GetSnapshotSize(f.context, f.world);
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(f.context, f.world, snap, size) == size);
	stepN(&f, 200);
	uint64_t first = wwWorld_Hash(f.context, f.world);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size), WW_RESTORE_OK);
	stepN(&f, 200);
	ENSURE(wwWorld_Hash(f.context, f.world) == first);
	free(snap);
	closeFixture(&f);
	return 0;
}

// A box arriving with two slots past the room's wall: on arrival those slots move to
// free spots at arm's length inside, no two overlap, and every member arrives at its
// own slot, or within its soft radius (wwGroup_GetSlot gives the settled slot).
static int testArrivalSettlesSlotsOffWalls(void)
{
	UnitFixture f = openRoom(40, 40);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.shape = WW_FORMATION_BOX;
	gd.spacing = 2.0;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	wwUnitId units[4];
	for (int i = 0; i < 4; ++i)
	{
		wwUnitDef d = smallUnit(10 + (i % 2) * 2.0, 30 + (i / 2) * 2.0);
		d.group = g;
		units[i] = wwWorld_CreateUnit(f.context, f.world, &d);
	}
	// Heading south to y = 0.6: the front rank's slots would stand at y = -0.4, outside.
	ENSURE(wwGroup_MoveTo(f.context, g, wwMakeVec2(20, 0.6)));
	int t = 0, arrived = 0;
	while (t < 1800 && arrived < 4)
	{
		stepN(&f, 1);
		t++;
		arrived = 0;
		for (int i = 0; i < 4; ++i)
			arrived += unitState(&f, units[i]).state == WW_UNIT_REACHED_GOAL;
	}
	ENSURE_EQ_INT(arrived, 4);
	ENSURE(t < 1200); // the trip takes about 750 ticks at the formation's speed; the late-arrival rule 300 more
	wwVec2 slots[4];
	for (uint32_t i = 0; i < 4; ++i)
	{
		ENSURE(wwGroup_GetSlot(f.context, g, i, &slots[i]));
		ENSURE(slots[i].y >= 0.5 - 1e-9 && slots[i].x >= 0.5 && slots[i].x <= 39.5); // at arm's length from the walls
		ENSURE(distanceTo(&f, units[i], slots[i].x, slots[i].y) <= 0.75); // within its soft radius (the arrival rules)
		for (uint32_t j = 0; j < i; ++j)
			ENSURE(hypot(slots[i].x - slots[j].x, slots[i].y - slots[j].y) >= 1.0 - 1e-9);
	}
	closeFixture(&f);
	return 0;
}

// The editor's sample "Two rooms" (web/src/level/create.ts): two 256 x 256 rooms joined
// at x = 256, the east one 16 higher with a 64 x 64 pillar (a hole) at 352..416 x 96..160.
static uint8_t* sampleTwoRooms(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	int32_t west[8] = { 0, 0, 256, 0, 256, 256, 0, 256 }, westN[4] = { -1, 1, -1, -1 };
	int32_t east[8] = { 256, 0, 512, 0, 512, 256, 256, 256 }, eastN[4] = { -1, -1, -1, 0 };
	wwScene_BeginSector(&b, 0, 128, 192);
	wwScene_AddLoop(&b, west, 4, westN, NULL);
	wwScene_BeginSector(&b, 16, 128, 160);
	wwScene_AddLoop(&b, east, 4, eastN, NULL);
	wwScene_AddRect(&b, 352, 96, 416, 160, 1);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

// Does every member that reports ReachedGoal stand within its soft radius of its slot (it
// arrived within its arrive distance, half its hard radius, and may be nudged), or is
// it stepping aside for a unit, or is that slot taken by another unit that has stopped so
// near it that the member cannot get there? (What the states promise.)
static bool arrivalsTruthful(UnitFixture* f, wwGroupId g, const wwUnitId* units, int n)
{
	wwGroupState gs;
	if (!wwGroup_GetState(f->context, g, &gs))
		return false;
	for (int i = 0; i < n; ++i)
	{
		wwUnitStateRecord s = unitState(f, units[i]);
		wwVec2 slot;
		// While the group is broken, a member still on the formation's order has no slot of its own.
		bool slotless = gs.mode == WW_GROUP_BROKEN && (s.flags & WW_UNIT_FLAG_IN_FORMATION);
		if (s.state != WW_UNIT_REACHED_GOAL || slotless || !wwGroup_GetSlot(f->context, g, (uint32_t)i, &slot) ||
			distanceTo(f, units[i], slot.x, slot.y) <= 24.0 || (s.flags & (WW_UNIT_FLAG_MOVING_OUT | WW_UNIT_FLAG_RETURNING)))
			continue;
		bool taken = false;
		for (int j = 0; j < n && !taken; ++j)
		{
			wwUnitStateRecord o = unitState(f, units[j]);
			taken = j != i && o.state != WW_UNIT_MOVING && distanceTo(f, units[j], slot.x, slot.y) < 16.0 + 16.0 - 8.0;
		}
		if (!taken)
		{
			fprintf(stderr, "member %d reports ReachedGoal %.1f from its free slot (group mode %d)\n", i,
				distanceTo(f, units[i], slot.x, slot.y), (int)gs.mode);
			return false;
		}
	}
	return true;
}

// `count` default units (radius 16) at `start` as a group of `shape`, spacing `spacing`,
// ordered to `goal`: the ticks until the group has arrived and every member reports
// ReachedGoal (-1: not within `limit` ticks; -2: a member claimed arrival untruthfully).
static int formationMove(
	UnitFixture* f, wwFormationShape shape, double spacing, const double (*start)[2], int count, wwVec2 goal, int limit)
{
	wwGroupDef gd = wwDefaultGroupDef();
	gd.shape = shape;
	gd.spacing = spacing;
	wwGroupId g = wwWorld_CreateGroup(f->context, f->world, &gd);
	wwUnitId units[8];
	for (int i = 0; i < count; ++i)
	{
		wwUnitDef d = wwDefaultUnitDef();
		d.position = wwMakeVec2(start[i][0], start[i][1]);
		d.group = g;
		units[i] = wwWorld_CreateUnit(f->context, f->world, &d);
	}
	int t = 0, arrived = 0, untrue = 0;
	bool truthful = wwGroup_MoveTo(f->context, g, goal);
	while (t < limit && arrived < count && truthful)
	{
		stepN(f, 1);
		t++;
		// States are settled at the start of a tick: a member pushed off its slot in a step says
		// so in the next one.
		untrue = arrivalsTruthful(f, g, units, count) ? 0 : untrue + 1;
		truthful = untrue < 2;
		wwGroupState gs;
		arrived = 0;
		for (int i = 0; i < count && wwGroup_GetState(f->context, g, &gs) && gs.mode == WW_GROUP_ARRIVED; ++i)
			arrived += unitState(f, units[i]).state == WW_UNIT_REACHED_GOAL;
	}
	for (int i = 0; i < count; ++i)
		wwWorld_DestroyUnit(f->context, units[i]);
	wwWorld_DestroyGroup(f->context, g);
	return !truthful ? -2 : arrived == count ? t : -1;
}

// The sweep of docs/units.md: a box, a line and a wedge of five, spacing 40, from the
// west room to every goal of a 40 x 52 lattice over both rooms of the sample (58 goals
// outside the pillar, 174 moves), 30 s each. No member ever reports ReachedGoal off a
// free slot; the moves that arrive are counted (the goal, all 174, is not met yet:
// docs/units.md, known weak spots), and the count may not fall.
static int testFormationSweep(void)
{
	size_t size;
	uint8_t* blob = sampleTwoRooms(&size);
	UnitFixture f = openBlob(blob, size);
	static const double start[5][2] = { { 64, 64 }, { 64, 128 }, { 64, 192 }, { 128, 96 }, { 128, 160 } };
	const wwFormationShape shapes[3] = { WW_FORMATION_BOX, WW_FORMATION_LINE, WW_FORMATION_WEDGE };
	int moves = 0, arrived = 0;
	for (int shape = 0; shape < 3; ++shape)
		for (int j = 0; j < 5; ++j)
			for (int i = 0; i < 12; ++i)
			{
				wwVec2 goal = wwMakeVec2(40 + 40 * i, 24 + 52 * j);
				if (goal.x > 352 && goal.x < 416 && goal.y > 96 && goal.y < 160)
					continue; // inside the pillar
				moves++;
				int ticks = formationMove(&f, shapes[shape], 40.0, start, 5, goal, 30 * 60);
				if (ticks < 0)
					fprintf(stderr, "shape %d to (%.0f, %.0f): %s\n", (int)shapes[shape], goal.x, goal.y,
						ticks == -2 ? "a member claimed arrival off its slot" : "not arrived in 30 s");
				ENSURE(ticks != -2);
				arrived += ticks >= 0;
			}
	fprintf(stderr, "formation sweep: %d of %d moves arrive within 30 s\n", arrived, moves);
	ENSURE_EQ_INT(moves, 174);
	ENSURE(arrived >= WW_SWEEP_ARRIVED_FLOOR);
	closeFixture(&f);
	return 0;
}

// A line of five across the west room of the sample to (240, 180) on a fresh world: members
// arrive while a deadlock escape is under way. The escape steers before the slot does, so
// they walked on off their slots still reporting ReachedGoal (over 24 map units off a free
// slot 12 ticks later) until arriving ended the escape.
static int testArrivalEndsEscape(void)
{
	size_t size;
	uint8_t* blob = sampleTwoRooms(&size);
	UnitFixture f = openBlob(blob, size);
	static const double start[5][2] = { { 64, 64 }, { 64, 128 }, { 64, 192 }, { 128, 96 }, { 128, 160 } };
	int ticks = formationMove(&f, WW_FORMATION_LINE, 40.0, start, 5, wwMakeVec2(240, 180), 30 * 60);
	ENSURE(ticks != -2);
	ENSURE(ticks > 0);
	closeFixture(&f);
	return 0;
}

// Issue 16: a 4-unit wedge routed through a 64-wide door (two bodies wide) between two
// rooms, the door 16 or 64 deep, the goal just past it or across the room. The wedge
// breaks at the door and its members pass one by one; none reports ReachedGoal off its
// spot (in the doorway, say) while the spot is free, and the group arrives. (Before the
// members' re-form spots were placed apart, the 64-deep door with the goal just past it
// was still not cleared after 60 s.)
static int testWedgeThroughDoorArrives(void)
{
	const int32_t depths[2] = { 16, 64 }, goals[2] = { 74, 224 }; // goals: x past the door's far side
	for (int d = 0; d < 2; ++d)
		for (int k = 0; k < 2; ++k)
		{
			int32_t far = 256 + depths[d];
			wwRect rects[3] = { { 0, 0, 256, 256, 0, 128, 0 }, { 256, 96, far, 160, 0, 128, 0 },
				{ far, 0, far + 256, 256, 0, 128, 0 } };
			UnitFixture f = openFixture(rects, 3);
			static const double start[4][2] = { { 64, 96 }, { 64, 160 }, { 120, 128 }, { 40, 128 } };
			int ticks = formationMove(&f, WW_FORMATION_WEDGE, 48.0, start, 4, wwMakeVec2(far + goals[k], 128), 60 * 60);
			ENSURE(ticks != -2);
			ENSURE(ticks > 0);
			closeFixture(&f);
		}
	return 0;
}

int test_group(void)
{
	RUN_TEST(testSetDefReshapesMovingFormation);
	RUN_TEST(testSetDefRefusesAndSetsIdleFacing);
	RUN_TEST(testRemoveUnitStopsFollower);
	RUN_TEST(testAddUnitMovesBetweenGroups);
	RUN_TEST(testDestroyGroupAndStaleIds);
	RUN_TEST(testSnapshotAfterEdits);
	RUN_TEST(testArrivalSettlesSlotsOffWalls);
	RUN_TEST(testFormationSweep);
	RUN_TEST(testArrivalEndsEscape);
	RUN_TEST(testWedgeThroughDoorArrives);
	return 0;
}
