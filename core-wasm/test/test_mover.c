// Sector movers: a door opens at its speed and stops exactly at its height, units wait at
// a closed door and pass once it opens, a closing door reverses on a unit while a crusher
// stops it, a lift carries the player, and the movers are in the snapshot and the hash.
#include "unit_fixture.h"
#include "world_scenario.h"
#include "ww/mover.h"

#include <stdlib.h>
#include <string.h>

// West room 0..256, a doorway sector 256..288 x 112..160 (sector 1) whose ceiling is at
// `doorCeiling` (0: shut), east room 288..544; floors 0, ceilings 128.
static UnitFixture doorFixture(int32_t doorCeiling)
{
	const wwRect rooms[] = {
		{ 0, 0, 256, 256, 0, 128, 0 },
		{ 256, 112, 288, 160, 0, doorCeiling, 0 },
		{ 288, 0, 544, 256, 0, 128, 0 },
	};
	return openFixture(rooms, 3);
}

static uint32_t eventsOf(const UnitFixture* f, wwMoverEvent* out, uint32_t capacity)
{
	return wwWorld_GetMoverEvents(f->context, f->world, out, capacity);
}

static int doorOpensAtItsSpeed(void)
{
	UnitFixture f = doorFixture(0);
	// Bad arguments are refused and change nothing.
	ENSURE(!wwWorld_MoveSurface(f.context, f.world, 3, WW_SURFACE_CEILING, 128, 120, WW_MOVER_REVERSE));
	ENSURE(!wwWorld_MoveSurface(f.context, f.world, 1, 2, 128, 120, WW_MOVER_REVERSE));
	ENSURE(!wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 128, 0, WW_MOVER_REVERSE));
	ENSURE(!wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, NAN, 120, WW_MOVER_REVERSE));
	ENSURE(!wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 128, 120, (wwMoverMode)7));
	ENSURE(isnan(wwWorld_SurfaceHeight(f.context, f.world, 3, WW_SURFACE_FLOOR)));
	uint64_t untouched = wwWorld_Hash(f.context, f.world);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 0.0);
	// 150 map units per second on a 60 Hz tick: 2.5 a tick, 128 reached on tick 52 (not overshot).
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 128, 150, WW_MOVER_REVERSE));
	ENSURE(wwWorld_SurfaceMoving(f.context, f.world, 1, WW_SURFACE_CEILING));
	ENSURE(wwWorld_Hash(f.context, f.world) != untouched); // a started mover is state
	wwMoverEvent events[8];
	for (int t = 1; t <= 51; ++t)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE_NEAR(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING), 2.5 * t, 1e-9);
		ENSURE_EQ_INT(eventsOf(&f, events, 8), 0);
	}
	wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 128.0);
	ENSURE(!wwWorld_SurfaceMoving(f.context, f.world, 1, WW_SURFACE_CEILING));
	ENSURE_EQ_INT(eventsOf(&f, events, 8), 1);
	ENSURE_EQ_INT(events[0].kind, WW_MOVER_EVENT_REACHED);
	ENSURE_EQ_INT(events[0].sector, 1);
	ENSURE_EQ_INT(events[0].surface, WW_SURFACE_CEILING);
	ENSURE(events[0].height == 128.0);
	wwWorld_Step(f.context, f.world);
	ENSURE_EQ_INT(eventsOf(&f, events, 8), 0); // the list is one tick's
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 128.0); // stays open
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_FLOOR) == 0.0);
	wwMovedSurface moved[4];
	ENSURE_EQ_INT(wwWorld_GetMovedSurfaces(f.context, f.world, moved, 4), 1);
	ENSURE(moved[0].sector == 1 && moved[0].surface == WW_SURFACE_CEILING && moved[0].height == 128.0 && !moved[0].moving);
	// Stopped half way down: it stays there and says so.
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 0, 60, WW_MOVER_REVERSE));
	for (int t = 0; t < 10; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_StopSurface(f.context, f.world, 1, WW_SURFACE_CEILING));
	ENSURE(!wwWorld_StopSurface(f.context, f.world, 1, WW_SURFACE_CEILING)); // not moving any more
	ENSURE_EQ_INT(eventsOf(&f, events, 8), 1);
	ENSURE_EQ_INT(events[0].kind, WW_MOVER_EVENT_STOPPED);
	wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 118.0); // 10 ticks at 1 a tick
	closeFixture(&f);
	return 0;
}

static double unitX(const UnitFixture* f, wwUnitId u)
{
	wwUnitStateRecord s;
	return wwUnit_GetState(f->context, u, &s) ? s.position.x : NAN;
}

static int unitWaitsAtClosedDoor(void)
{
	UnitFixture f = doorFixture(0);
	wwUnitDef def = wwDefaultUnitDef();
	def.position = wwMakeVec2(200, 136);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &def);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(480, 136)));
	for (int t = 0; t < 240; ++t)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE(unitX(&f, u) < 256.0 - def.hardRadius + 1e-6); // the shut door is a wall
	}
	// The door opens to 96 at 120 a second (48 ticks): the unit plans again and goes through.
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 96, 120, WW_MOVER_REVERSE));
	int arrived = -1;
	for (int t = 0; t < 600 && arrived < 0; ++t)
	{
		wwWorld_Step(f.context, f.world);
		wwUnitStateRecord s;
		ENSURE(wwUnit_GetState(f.context, u, &s));
		if (s.state == WW_UNIT_REACHED_GOAL)
			arrived = t;
	}
	ENSURE(arrived > 0);
	ENSURE(unitX(&f, u) > 400.0);
	closeFixture(&f);
	return 0;
}

// A unit holding in the doorway under an open door (ceiling 128).
static UnitFixture doorOverUnit(wwUnitId* unit)
{
	UnitFixture f = doorFixture(128);
	wwUnitDef def = wwDefaultUnitDef(); // height 56
	def.position = wwMakeVec2(272, 136);
	*unit = wwWorld_CreateUnit(f.context, f.world, &def);
	wwUnit_Hold(f.context, *unit);
	return f;
}

static int closingDoorReversesOnUnit(void)
{
	wwUnitId u;
	UnitFixture f = doorOverUnit(&u);
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 0, 120, WW_MOVER_REVERSE));
	bool reversed = false, reached = false;
	double lowest = 128.0;
	for (int t = 0; t < 200 && !reached; ++t)
	{
		wwWorld_Step(f.context, f.world);
		double h = wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING);
		lowest = h < lowest ? h : lowest;
		wwMoverEvent e[4];
		uint32_t n = eventsOf(&f, e, 4);
		for (uint32_t k = 0; k < n; ++k)
		{
			if (e[k].kind == WW_MOVER_EVENT_REVERSED)
			{
				ENSURE(!reversed && e[k].unit.index1 == u.index1 && !e[k].player);
				reversed = true;
			}
			if (e[k].kind == WW_MOVER_EVENT_REACHED)
			{
				ENSURE(reversed);
				reached = true;
				ENSURE(e[k].height == 128.0); // back where it began
			}
		}
	}
	ENSURE(reversed && reached);
	ENSURE(lowest >= 56.0); // never closed on the unit's 56
	ENSURE(lowest < 60.0); // it turned back at the unit, not sooner
	// WAIT mode holds just over the unit, then closes once it has gone.
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 0, 120, WW_MOVER_WAIT));
	for (int t = 0; t < 120; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_SurfaceMoving(f.context, f.world, 1, WW_SURFACE_CEILING));
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 56.0);
	wwWorld_DestroyUnit(f.context, u);
	for (int t = 0; t < 60; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 0.0);
	closeFixture(&f);
	return 0;
}

static int crusherStopsUnit(void)
{
	UnitFixture f = doorFixture(128);
	wwUnitDef def = wwDefaultUnitDef();
	def.position = wwMakeVec2(200, 136);
	def.maxSpeed = 40.0;
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &def);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(480, 136)));
	wwUnitStateRecord s;
	for (int t = 0; t < 600; ++t)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE(wwUnit_GetState(f.context, u, &s));
		if (s.sector == 1 && s.position.x > 268.0)
			break;
	}
	ENSURE_EQ_INT(s.sector, 1);
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 8, 240, WW_MOVER_CRUSH));
	uint32_t crushed = 0;
	for (int t = 0; t < 60; ++t)
	{
		wwWorld_Step(f.context, f.world);
		wwMoverEvent e[4];
		uint32_t n = eventsOf(&f, e, 4);
		for (uint32_t k = 0; k < n; ++k)
		{
			ENSURE(e[k].kind != WW_MOVER_EVENT_REVERSED);
			if (e[k].kind == WW_MOVER_EVENT_CRUSHED)
			{
				ENSURE(e[k].unit.index1 == u.index1);
				crushed += 1;
			}
		}
	}
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) == 8.0); // it kept going
	ENSURE(crushed > 0);
	ENSURE(wwUnit_GetState(f.context, u, &s));
	ENSURE(s.state == WW_UNIT_IDLE || s.state == WW_UNIT_REACHED_GOAL); // its order ended
	ENSURE_EQ_INT(s.sector, 1); // and it stayed under the crusher
	ENSURE(s.speed == 0.0);
	closeFixture(&f);
	return 0;
}

// A lift: sector 1 (128..256 x 0..256) between two rooms, its floor 0 like the west room's.
static int liftCarriesPlayer(void)
{
	const wwRect rooms[] = {
		{ 0, 0, 128, 256, 0, 256, 0 },
		{ 128, 0, 256, 256, 0, 256, 0 },
		{ 256, 0, 384, 256, 96, 256, 0 },
	};
	UnitFixture f = openFixture(rooms, 3);
	wwPlayerDef pd = wwDefaultPlayerDef();
	pd.position = wwMakeVec2(192, 128);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &pd);
	ENSURE(wwPlayer_IsValid(f.context, player));
	wwPlayerState ps;
	// Walking east: the ledge (96 up) is a wall, the player stops at it.
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 200, 0 }, 0 }));
	for (int t = 0; t < 60; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_GetState(f.context, player, &ps));
	ENSURE(ps.position.x < 256.0 && ps.sector == 1 && ps.feet == 0.0);
	// The lift rises to the ledge at 64 a second: the feet ride on it, tick by tick.
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 0 }, 0 }));
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_FLOOR, 96, 64, WW_MOVER_REVERSE));
	for (int t = 0; t < 100; ++t)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE(wwPlayer_GetState(f.context, player, &ps));
		ENSURE(ps.onGround);
		ENSURE(ps.feet == wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_FLOOR));
	}
	ENSURE(ps.feet == 96.0);
	// Level with the ledge: walking east now steps off onto it.
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 200, 0 }, 0 }));
	for (int t = 0; t < 60; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_GetState(f.context, player, &ps));
	ENSURE(ps.sector == 2 && ps.position.x > 280.0 && ps.feet == 96.0);
	// Back on the lift, it lowers under the player: they fall with it and land on it.
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { -200, 0 }, 0 }));
	for (int t = 0; t < 45; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 0 }, 0 }));
	ENSURE(wwPlayer_GetState(f.context, player, &ps));
	ENSURE(ps.sector == 1);
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_FLOOR, 0, 128, WW_MOVER_REVERSE));
	for (int t = 0; t < 120; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_GetState(f.context, player, &ps));
	ENSURE(ps.feet == 0.0 && ps.onGround);
	closeFixture(&f);
	return 0;
}

// A door closing on the player reverses and names the player.
static int doorReversesOnPlayer(void)
{
	UnitFixture f = doorFixture(128);
	wwPlayerDef pd = wwDefaultPlayerDef();
	pd.position = wwMakeVec2(272, 136);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &pd);
	ENSURE(wwPlayer_IsValid(f.context, player));
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 0, 120, WW_MOVER_REVERSE));
	bool reversed = false;
	for (int t = 0; t < 60 && !reversed; ++t)
	{
		wwWorld_Step(f.context, f.world);
		wwMoverEvent e[4];
		uint32_t n = eventsOf(&f, e, 4);
		for (uint32_t k = 0; k < n; ++k)
			reversed = reversed || (e[k].kind == WW_MOVER_EVENT_REVERSED && e[k].player && e[k].unit.index1 == 0);
	}
	ENSURE(reversed);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 1, WW_SURFACE_CEILING) >= 56.0);
	closeFixture(&f);
	return 0;
}

// A world with movers that never ran hashes as before; a level change keeps moved heights.
static int moversOnlyHashWhenUsed(void)
{
	UnitFixture a = doorFixture(0), b = doorFixture(0);
	for (int t = 0; t < 10; ++t)
	{
		wwWorld_Step(a.context, a.world);
		wwWorld_Step(b.context, b.world);
	}
	ENSURE(!wwWorld_MoveSurface(b.context, b.world, 9, WW_SURFACE_CEILING, 10, 10, WW_MOVER_REVERSE));
	ENSURE(wwWorld_Hash(a.context, a.world) == wwWorld_Hash(b.context, b.world));
	ENSURE(wwWorld_MoveSurface(b.context, b.world, 1, WW_SURFACE_CEILING, 64, 600, WW_MOVER_REVERSE));
	for (int t = 0; t < 10; ++t)
		wwWorld_Step(b.context, b.world);
	ENSURE(wwWorld_SetLevel(b.context, b.world, b.level));
	ENSURE(wwWorld_SurfaceHeight(b.context, b.world, 1, WW_SURFACE_CEILING) == 64.0);
	closeFixture(&a);
	closeFixture(&b);
	return 0;
}

static uint64_t fnv(const uint8_t* p, size_t n)
{
	uint64_t h = 0xcbf29ce484222325ull;
	for (size_t i = 0; i < n; ++i)
		h = (h ^ p[i]) * 0x100000001b3ull;
	return h;
}

// A door closing on a unit and a lift under the player, snapshot mid-move: the restored world
// goes on exactly as the uninterrupted one; a snapshot from before any mover takes them away.
static int snapshotMidMove(void)
{
	UnitFixture f = doorFixture(128);
	wwUnitDef def = wwDefaultUnitDef();
	def.position = wwMakeVec2(200, 136);
	wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &def);
	ENSURE(wwUnit_MoveTo(f.context, u, wwMakeVec2(480, 136)));
	wwPlayerDef pd = wwDefaultPlayerDef();
	pd.position = wwMakeVec2(400, 60);
	ENSURE(wwPlayer_IsValid(f.context, wwWorld_CreatePlayer(f.context, f.world, &pd)));
	for (int t = 0; t < 20; ++t)
		wwWorld_Step(f.context, f.world);
	uint64_t beforeMovers = wwWorld_Hash(f.context, f.world);
	size_t plainSize = wwWorld_GetSnapshotSize(f.context, f.world);
	uint8_t* plain = malloc(plainSize);
	ENSURE(wwWorld_Snapshot(f.context, f.world, plain, plainSize) == plainSize);
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 1, WW_SURFACE_CEILING, 0, 60, WW_MOVER_REVERSE));
	ENSURE(wwWorld_MoveSurface(f.context, f.world, 2, WW_SURFACE_FLOOR, 40, 30, WW_MOVER_WAIT));
	for (int t = 0; t < 45; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_SurfaceMoving(f.context, f.world, 1, WW_SURFACE_CEILING));
	ENSURE(wwWorld_SurfaceMoving(f.context, f.world, 2, WW_SURFACE_FLOOR));
	size_t size = wwWorld_GetSnapshotSize(f.context, f.world);
	ENSURE(size > plainSize); // the movers' section
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(f.context, f.world, snap, size) == size);
	uint64_t atSnapshot = wwWorld_Hash(f.context, f.world);
	for (int t = 0; t < 150; ++t)
		wwWorld_Step(f.context, f.world);
	uint64_t uninterrupted = wwWorld_Hash(f.context, f.world);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 2, WW_SURFACE_FLOOR) == 40.0);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(f.context, f.world) == atSnapshot);
	for (int t = 0; t < 150; ++t)
		wwWorld_Step(f.context, f.world);
	ENSURE(wwWorld_Hash(f.context, f.world) == uninterrupted);
	// A section naming a sector the level does not have is refused; the world is unchanged.
	size_t at = 0;
	while (at + 4 <= size && memcmp(snap + at, "MOVR", 4) != 0)
		at += 8; // sections start 8-aligned
	ENSURE(at + 4 <= size);
	uint8_t* bad = malloc(size);
	memcpy(bad, snap, size);
	uint32_t sector = 99;
	memcpy(bad + at + 8 + 8 + 32, &sector, 4); // tag, size; count, 0; four doubles; the sector
	uint64_t h = fnv(bad, size - 8);
	memcpy(bad + size - 8, &h, 8);
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, bad, size), WW_RESTORE_BAD_VALUE);
	ENSURE(wwWorld_Hash(f.context, f.world) == uninterrupted);
	// Back to before the first mover: the level's heights and the hash of then.
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, plain, plainSize), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(f.context, f.world) == beforeMovers);
	ENSURE(wwWorld_SurfaceHeight(f.context, f.world, 2, WW_SURFACE_FLOOR) == 0.0);
	wwMovedSurface moved[2];
	ENSURE_EQ_INT(wwWorld_GetMovedSurfaces(f.context, f.world, moved, 2), 0);
	free(bad);
	free(snap);
	free(plain);
	closeFixture(&f);
	return 0;
}

// The determinism scenario with movers (world_scenario.h), pinned natively; make
// check-determinism compares it with wasm.
static int moverDeterminism(void)
{
	uint64_t h = wwWorld_RunMoverDeterminism(WW_DETERMINISM_TICKS);
	printf("  mover determinism hash %016llx\n", (unsigned long long)h);
	ENSURE(h != WW_DETERMINISM_HASH);
	ENSURE(h == WW_MOVER_DETERMINISM_HASH);
	return 0;
}

int test_mover(void)
{
	RUN_TEST(doorOpensAtItsSpeed);
	RUN_TEST(unitWaitsAtClosedDoor);
	RUN_TEST(closingDoorReversesOnUnit);
	RUN_TEST(crusherStopsUnit);
	RUN_TEST(liftCarriesPlayer);
	RUN_TEST(doorReversesOnPlayer);
	RUN_TEST(moversOnlyHashWhenUsed);
	RUN_TEST(snapshotMidMove);
	RUN_TEST(moverDeterminism);
	return 0;
}
