// Worlds: formations (slots, wheeling, break and re-form at a door), snapshot and
// restore, rejection of bad snapshot bytes, stale ids, and the pinned state hash.
#include "unit_fixture.h"
#include "world_scenario.h"
#include "scenes.h"

#include <string.h>

static int testFormationKeepsSlots(void)
{
	UnitFixture f = openRoom(120, 120);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.spacing = 1.5;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	ENSURE(g.index1 != 0);
	for (int i = 0; i < 9; ++i)
	{
		wwUnitDef d = smallUnit(20 + (i / 3) * -1.5, 20 + (1 - i % 3) * 1.5);
		d.group = g;
		wwWorld_CreateUnit(f.context, f.world, &d);
	}
	ENSURE(wwGroup_MoveTo(f.context, g, wwMakeVec2(80, 20)));
	double worstSlot = 0.0;
	for (int t = 0; t < 2000; ++t)
	{
		stepN(&f, 1);
		wwGroupState gs;
		wwGroup_GetState(f.context, g, &gs);
		if (t > 120 && gs.mode == WW_GROUP_FORMED)
		{
			ENSURE(fabs(gs.facing) < 1e-6); // facing the way it goes
			for (uint32_t i = 0; i < 9; ++i)
			{
				wwVec2 slot;
				ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
				wwUnitId id = { (uint16_t)(i + 1), f.world.index1, 1 };
				double d = distanceTo(&f, id, slot.x, slot.y);
				worstSlot = d > worstSlot ? d : worstSlot;
			}
		}
	}
	ENSURE(worstSlot < 0.6);
	wwGroupState gs;
	wwGroup_GetState(f.context, g, &gs);
	ENSURE_EQ_INT(gs.mode, WW_GROUP_ARRIVED);
	ENSURE_EQ_INT(gs.memberCount, 9);
	ENSURE(fabs(gs.anchor.x - 80) < 1e-9 && fabs(gs.anchor.y - 20) < 1e-9);
	closeFixture(&f);
	return 0;
}

// A formation ordered around a corner wheels: its facing turns gradually, members follow.
static int testFormationWheels(void)
{
	UnitFixture f = openRoom(120, 120);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.shape = WW_FORMATION_LINE;
	gd.spacing = 1.5;
	gd.turnRate = 1.0;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	for (int i = 0; i < 5; ++i)
	{
		wwUnitDef d = smallUnit(60, 60 + (2 - i) * 1.5);
		d.group = g;
		wwWorld_CreateUnit(f.context, f.world, &d);
	}
	wwGroup_MoveTo(f.context, g, wwMakeVec2(60, 100)); // facing 0 -> pi/2
	double previous = 0.0;
	bool between = false;
	for (int t = 0; t < 1200; ++t)
	{
		stepN(&f, 1);
		wwGroupState gs;
		wwGroup_GetState(f.context, g, &gs);
		ENSURE(gs.facing - previous <= 1.0 / 60.0 + 1e-9);
		between = between || (gs.facing > 0.5 && gs.facing < 1.0);
		previous = gs.facing;
	}
	ENSURE(between);
	ENSURE_NEAR(previous, 1.5707963267948966, 1e-6);
	// After the wheel the line is across the new facing: members spread along x.
	wwUnitStateRecord s[5];
	wwWorld_GetUnitStates(f.context, f.world, s, 5);
	ENSURE(fabs(s[0].position.x - s[4].position.x) > 5.0);
	ENSURE(fabs(s[0].position.y - s[4].position.y) < 0.6);
	closeFixture(&f);
	return 0;
}

// A 4 x 4 box (5.5 wide with radii) cannot pass a 4-unit door formed: it breaks, the
// members pass one by one, and it re-forms on the far side.
static int testFormationBreaksAtDoor(void)
{
	uint32_t n;
	wwRect* rects = wwRectsTwoRoomsDoor(4, &n);
	UnitFixture f = openFixture(rects, n);
	free(rects);
	wwGroupDef gd = wwDefaultGroupDef();
	gd.spacing = 1.5;
	wwGroupId g = wwWorld_CreateGroup(f.context, f.world, &gd);
	for (int i = 0; i < 16; ++i)
	{
		wwUnitDef d = smallUnit(90 + (i / 4) * -1.5, 60 + (1.5 - i % 4) * 1.5);
		d.group = g;
		wwWorld_CreateUnit(f.context, f.world, &d);
	}
	wwGroup_MoveTo(f.context, g, wwMakeVec2(160, 60));
	bool broke = false, reformed = false;
	for (int t = 0; t < 3600; ++t)
	{
		stepN(&f, 1);
		wwGroupState gs;
		wwGroup_GetState(f.context, g, &gs);
		broke = broke || gs.mode == WW_GROUP_BROKEN;
		reformed = reformed || (broke && gs.mode == WW_GROUP_FORMED);
		if (gs.mode == WW_GROUP_BROKEN)
		{
			// While broken, a member's slot is its place round the re-form point, past the door.
			for (uint32_t i = 0; i < 16; ++i)
			{
				wwVec2 slot;
				ENSURE(wwGroup_GetSlot(f.context, g, i, &slot));
				ENSURE(slot.x > 124.0);
			}
		}
		ENSURE(wwWorld_GetCounters(f.context, f.world).worstOverlap == 0.0);
	}
	ENSURE(broke && reformed);
	wwGroupState gs;
	wwGroup_GetState(f.context, g, &gs);
	ENSURE_EQ_INT(gs.breakCount, 1);
	ENSURE_EQ_INT(gs.mode, WW_GROUP_ARRIVED);
	wwUnitStateRecord s[16];
	wwWorld_GetUnitStates(f.context, f.world, s, 16);
	for (int i = 0; i < 16; ++i)
	{
		wwVec2 slot;
		wwGroup_GetSlot(f.context, g, (uint32_t)i, &slot);
		ENSURE(s[i].position.x > 124.0);
		ENSURE(fabs(s[i].position.x - slot.x) < 1.0 && fabs(s[i].position.y - slot.y) < 1.0);
	}
	closeFixture(&f);
	return 0;
}

static int testSnapshotRoundTrip(void)
{
	uint32_t n;
	wwRect* rects = wwRectsTwoRoomsDoor(4, &n);
	UnitFixture f = openFixture(rects, n);
	free(rects);
	wwWorld_SetupDeterminism(f.context, f.world, 0);
	stepN(&f, 90);
	size_t size = wwWorld_GetSnapshotSize(f.context, f.world);
	ENSURE(size > 0);
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(f.context, f.world, snap, size - 1) == 0);
	ENSURE(wwWorld_Snapshot(f.context, f.world, snap, size) == size);
	uint64_t atSnap = wwWorld_Hash(f.context, f.world);
	stepN(&f, 120);
	uint64_t later = wwWorld_Hash(f.context, f.world);
	ENSURE(later != atSnap);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(f.context, f.world) == atSnap);
	stepN(&f, 120);
	ENSURE(wwWorld_Hash(f.context, f.world) == later); // continues identically
	// Into a second world on the same level.
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = f.level;
	wwWorldId other = wwCreateWorld(f.context, &wd);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, other, snap, size), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(f.context, other) == atSnap);
	for (int i = 0; i < 120; ++i)
		wwWorld_Step(f.context, other);
	ENSURE(wwWorld_Hash(f.context, other) == later);
	// Bad bytes: every error is reported and the world is left as it was.
	uint64_t keep = wwWorld_Hash(f.context, f.world);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, 10), WW_RESTORE_TRUNCATED);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size - 1), WW_RESTORE_TRUNCATED);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, NULL, 0), WW_RESTORE_TRUNCATED);
	uint8_t* bad = malloc(size);
	memcpy(bad, snap, size);
	bad[0] = 'X';
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, bad, size), WW_RESTORE_BAD_MAGIC);
	memcpy(bad, snap, size);
	bad[4] = 9;
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, bad, size), WW_RESTORE_BAD_VERSION);
	wwRandom rng = { 77 };
	for (int k = 0; k < 2000; ++k)
	{
		memcpy(bad, snap, size);
		size_t at = 32 + wwRandom_Next(&rng) % (uint32_t)(size - 32);
		bad[at] ^= (uint8_t)(1u << (wwRandom_Next(&rng) % 8));
		wwRestoreError e = wwWorld_Restore(f.context, f.world, bad, size);
		ENSURE(e != WW_RESTORE_OK);
	}
	// A part's section this build does not know (a tag no part has), with a valid trailing
	// hash, is refused too: a snapshot from a build with other parts is not half-restored.
	size_t longer = size + 16;
	uint8_t* extra = malloc(longer);
	memcpy(extra, snap, size - 8);
	memcpy(extra + size - 8, "ZZZZ\x08\0\0\0\1\2\3\4\5\6\7\x08", 16);
	uint64_t h = 0xcbf29ce484222325ull; // the snapshot's checksum over all but its last 8 bytes (a multiple of 8)
	for (size_t i = 0; i < longer - 8; i += 8)
	{
		uint64_t word;
		memcpy(&word, extra + i, 8); // little-endian hosts only, as the test runs
		h = (h ^ word) * 0x100000001b3ull;
	}
	memcpy(extra + longer - 8, &h, 8);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, extra, longer), WW_RESTORE_BAD_VALUE);
	free(extra);
	ENSURE(wwWorld_Hash(f.context, f.world) == keep);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, (wwWorldId){ 9, 9 }, snap, size), WW_RESTORE_BAD_WORLD);
	free(bad);
	free(snap);
	closeFixture(&f);
	return 0;
}

static int testStaleIds(void)
{
	UnitFixture f = openRoom(20, 20);
	wwUnitDef d = smallUnit(5, 5);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &d);
	wwWorld_DestroyUnit(f.context, u);
	wwUnitId v = wwWorld_CreateUnit(f.context, f.world, &d); // reuses the slot
	ENSURE(v.index1 == u.index1 && v.generation != u.generation);
	ENSURE(!wwUnit_MoveTo(f.context, u, wwMakeVec2(1, 1)));
	ENSURE(wwUnit_MoveTo(f.context, v, wwMakeVec2(10, 10)));
	d.hardRadius = -1.0;
	ENSURE(wwWorld_CreateUnit(f.context, f.world, &d).index1 == 0);
	d = smallUnit(NAN, 5);
	ENSURE(wwWorld_CreateUnit(f.context, f.world, &d).index1 == 0);
	wwVec2 bad = { INFINITY, 0 };
	ENSURE(!wwUnit_MoveTo(f.context, v, bad));
	ENSURE(!wwUnit_FollowWaypoints(f.context, v, &bad, 0));
	wwWorldId w = f.world;
	wwDestroyWorld(f.context, w);
	ENSURE(!wwWorld_IsValid(f.context, w));
	ENSURE(!wwUnit_IsValid(f.context, v));
	ENSURE(wwWorld_Hash(f.context, w) == 0);
	wwWorld_Step(f.context, w); // ignored
	// Own trig against known values.
	ENSURE_NEAR(wwSin(0.5), 0.479425538604203, 1e-13);
	ENSURE_NEAR(wwCos(2.0), -0.4161468365471424, 1e-13);
	ENSURE_NEAR(wwAtan2(-1.0, -1.0), -2.356194490192345, 1e-12);
	ENSURE_NEAR(wwAtan2(0.3, 1.0), 0.2914567944778671, 1e-12);
	closeFixture(&f);
	return 0;
}

// The pinned hash: scripts/check-world-determinism.mjs runs the same scenario in wasm.
static int testDeterminism(void)
{
	uint64_t a = wwWorld_RunDeterminism(WW_DETERMINISM_TICKS, 0);
	uint64_t b = wwWorld_RunDeterminism(WW_DETERMINISM_TICKS, 0);
	printf("determinism hash %016llx\n", (unsigned long long)a);
	ENSURE(a == b);
	ENSURE(a == WW_DETERMINISM_HASH);
	return 0;
}

// Runs the 250-unit circle swap (a jam: deadlock escapes draw from the random source)
// with a seed; returns the hash after `ticks`.
static uint64_t seededCircle(uint32_t seed, int ticks, bool reseedLater, double* xs)
{
	wwScenario sc;
	wwScenario_Make(&sc, WW_SCENARIO_CIRCLE, 250);
	size_t size;
	uint8_t* blob = wwSceneFromRects(sc.rects, sc.rectCount, &size);
	wwContextDef cd = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cd);
	wwLevelDef ld = wwDefaultLevelDef();
	ld.blob = blob;
	ld.size = size;
	wwLoadResult r;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(c, &ld, &r);
	wd.seed = reseedLater ? 0 : seed;
	wwWorldId w = wwCreateWorld(c, &wd);
	if (reseedLater)
		wwWorld_SetSeed(c, w, seed); // before the first tick: the same as the def's seed
	for (uint32_t i = 0; i < sc.unitCount; ++i)
	{
		wwUnitDef d = smallUnit(sc.start[2 * i], sc.start[2 * i + 1]);
		wwUnitId u = wwWorld_CreateUnit(c, w, &d);
		wwUnit_MoveTo(c, u, wwMakeVec2(sc.goal[2 * i], sc.goal[2 * i + 1]));
	}
	for (int t = 0; t < ticks; ++t)
		wwWorld_Step(c, w);
	uint64_t h = wwWorld_Hash(c, w);
	wwUnitStateRecord st[250];
	uint32_t n = wwWorld_GetUnitStates(c, w, st, 250);
	for (uint32_t i = 0; i < n; ++i)
		xs[i] = st[i].position.x;
	wwDestroyContext(c);
	free(blob);
	wwScenario_Free(&sc);
	return h;
}

// The seed drives the random source: the same seed always gives the same run, another
// seed (in a jam, where escapes draw from it) a different one; the state (and so the
// hash and snapshots) includes the source.
static int testSeed(void)
{
	static double x1[250], x1b[250], x2[250];
	uint64_t a = seededCircle(1, 600, false, x1);
	ENSURE(a == seededCircle(1, 600, false, x1b));
	ENSURE(memcmp(x1, x1b, sizeof(x1)) == 0);
	ENSURE(a == seededCircle(1, 600, true, x1b)); // wwWorld_SetSeed == wwWorldDef.seed
	ENSURE(a != seededCircle(2, 600, false, x2));
	// Not only the source's state: the units moved differently (escapes drew other values).
	int moved = 0;
	for (int i = 0; i < 250; ++i)
		moved += x1[i] != x2[i];
	ENSURE(moved > 0);
	ENSURE(!wwWorld_SetSeed(NULL, (wwWorldId){ 1, 1 }, 3));
	return 0;
}

int test_world(void)
{
	RUN_TEST(testSeed);
	RUN_TEST(testFormationKeepsSlots);
	RUN_TEST(testFormationWheels);
	RUN_TEST(testFormationBreaksAtDoor);
	RUN_TEST(testSnapshotRoundTrip);
	RUN_TEST(testStaleIds);
	RUN_TEST(testDeterminism);
	return 0;
}
