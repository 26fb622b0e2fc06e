// The walk-mode player in the world: stepped on the tick with wwLevel_Walk's code, met by
// the units (they go round it or wait, never overlap it), stopped by holding units, in
// the snapshot and the state hash.
#include "unit_fixture.h"

#include <string.h>

#define TICK (1.0 / 60.0)

// Room 0..256 x 0..256 (floor 0) and, east of it, 256..384 (floor 16: a step), one portal.
static const wwRect g_stepRooms[] = {
	{ 0, 0, 256, 256, 0, 128, 0 },
	{ 256, 0, 384, 256, 16, 128, 0 },
};

// West room 0..256, a doorway 256..288 x 112..160 (48 wide: one body of radius 16, not two),
// east room 288..544; all 0..256 in y where open.
static const wwRect g_doorRooms[] = {
	{ 0, 0, 256, 256, 0, 128, 0 },
	{ 256, 112, 288, 160, 0, 128, 0 },
	{ 288, 0, 544, 256, 0, 128, 0 },
};

static wwPlayerDef playerAt(double x, double y)
{
	wwPlayerDef def = wwDefaultPlayerDef();
	def.position = wwMakeVec2(x, y);
	return def;
}

static double playerToUnit(const wwPlayerState* p, const wwUnitStateRecord* u)
{
	double dx = p->position.x - u->position.x, dy = p->position.y - u->position.y;
	return sqrt(dx * dx + dy * dy);
}

static int walksAsLevelWalkDoes(void)
{
	UnitFixture f = openFixture(g_stepRooms, 2);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &(wwPlayerDef){ 0 });
	ENSURE(player.index1 == 0); // a zero def (radius 0) is refused
	wwPlayerDef def = playerAt(200, 128);
	def.walker.radius = 0.0;
	ENSURE(wwWorld_CreatePlayer(f.context, f.world, &def).index1 == 0);
	def = playerAt(200, 128);
	player = wwWorld_CreatePlayer(f.context, f.world, &def);
	ENSURE(wwPlayer_IsValid(f.context, player));
	ENSURE_EQ_INT(wwWorld_GetUnitCount(f.context, f.world), 0); // the units' view of it is no unit
	// The same walk by wwLevel_Walk with the tick as dt: east over the portal, up the step,
	// then north-east into the far wall (sliding), as walk mode did frame by frame.
	wwWalkerDef walker = wwDefaultWalkerDef();
	wwWalkerState s = { { 200, 128 }, 0.0, 0.0, -1, false, 0 };
	wwVec2 velocity[2] = { { 240, 0 }, { 200, 150 } };
	for (int leg = 0; leg < 2; ++leg)
	{
		ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ velocity[leg], 0.5 }));
		for (int i = 0; i < 40; ++i)
		{
			wwWorld_Step(f.context, f.world);
			ENSURE(wwLevel_Walk(f.context, f.level, &walker, &s, wwScale2(TICK, velocity[leg]), TICK));
			wwPlayerState p;
			ENSURE(wwPlayer_GetState(f.context, player, &p));
			ENSURE(p.position.x == s.position.x && p.position.y == s.position.y); // bit for bit
			ENSURE(p.feet == s.feet && p.verticalSpeed == s.verticalSpeed && p.sector == s.sector);
		}
	}
	wwPlayerState p;
	ENSURE(wwPlayer_GetState(f.context, player, &p));
	ENSURE_EQ_INT(p.sector, 1);
	ENSURE_NEAR(p.feet, 16, 1e-12); // stepped up
	ENSURE(p.onGround && !p.blocked);
	ENSURE_NEAR(p.position.x, 384 - 16, 1e-6); // at arm's length from the east wall
	ENSURE_NEAR(p.yaw, 0.5, 0);
	// Input is clamped to maxSpeed and refused when not finite; a stale id is refused.
	ENSURE(!wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { NAN, 0 }, 0 }));
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { -10000, 0 }, 0 }));
	double x0 = p.position.x;
	wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_GetState(f.context, player, &p));
	ENSURE_NEAR(x0 - p.position.x, def.maxSpeed * TICK, 1e-9);
	wwWorld_DestroyPlayer(f.context, player);
	ENSURE(!wwPlayer_IsValid(f.context, player));
	ENSURE(!wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 0 }, 0 }));
	wwPlayerId again = wwWorld_CreatePlayer(f.context, f.world, &def);
	ENSURE(wwPlayer_IsValid(f.context, again) && again.generation != player.generation);
	closeFixture(&f);
	return 0;
}

// A unit ordered through the doorway where the player stands never overlaps the player's
// radius, and arrives once the player steps aside.
static int unitWaitsForThePlayerInADoorway(void)
{
	UnitFixture f = openFixture(g_doorRooms, 3);
	wwPlayerDef def = playerAt(272, 136);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &def);
	wwUnitDef ud = wwDefaultUnitDef();
	ud.position = wwMakeVec2(128, 136);
	wwUnitId unit = wwWorld_CreateUnit(f.context, f.world, &ud);
	ENSURE(wwUnit_MoveTo(f.context, unit, wwMakeVec2(448, 136)));
	double reach = def.walker.radius + ud.hardRadius;
	double closest = 1e9;
	for (int tick = 0; tick < 1200; ++tick)
	{
		if (tick == 300) // step aside: east out of the doorway, then north
			ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 200, 0 }, 0 }));
		if (tick == 330)
			ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 200 }, 0 }));
		if (tick == 370)
			ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 0 }, 0 }));
		wwWorld_Step(f.context, f.world);
		wwPlayerState p;
		wwUnitStateRecord u;
		ENSURE(wwPlayer_GetState(f.context, player, &p) && wwUnit_GetState(f.context, unit, &u));
		double d = playerToUnit(&p, &u);
		closest = d < closest ? d : closest;
		ENSURE(d >= reach - 1e-6);
		if (tick == 299)
			ENSURE(u.position.x < 256); // held back while the player stands in the door
	}
	wwUnitStateRecord u;
	ENSURE(wwUnit_GetState(f.context, unit, &u));
	ENSURE_EQ_INT(u.state, WW_UNIT_REACHED_GOAL);
	ENSURE_NEAR(u.position.x, 448, 8);
	ENSURE(closest < reach + 24); // it did come up to the player (the test is not vacuous)
	closeFixture(&f);
	return 0;
}

// In the open a unit goes round a standing player.
static int unitGoesRoundThePlayer(void)
{
	UnitFixture f = openRoom(512, 256);
	wwPlayerDef def = playerAt(256, 128);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &def);
	wwUnitDef ud = wwDefaultUnitDef();
	ud.position = wwMakeVec2(64, 128);
	wwUnitId unit = wwWorld_CreateUnit(f.context, f.world, &ud);
	ENSURE(wwUnit_MoveTo(f.context, unit, wwMakeVec2(448, 128)));
	double reach = def.walker.radius + ud.hardRadius;
	for (int tick = 0; tick < 600; ++tick)
	{
		wwWorld_Step(f.context, f.world);
		wwPlayerState p;
		wwUnitStateRecord u;
		ENSURE(wwPlayer_GetState(f.context, player, &p) && wwUnit_GetState(f.context, unit, &u));
		ENSURE(playerToUnit(&p, &u) >= reach - 1e-6);
	}
	wwPlayerState p;
	wwUnitStateRecord u;
	ENSURE(wwPlayer_GetState(f.context, player, &p) && wwUnit_GetState(f.context, unit, &u));
	ENSURE_EQ_INT(u.state, WW_UNIT_REACHED_GOAL);
	ENSURE_NEAR(p.position.x, 256, 0); // the player was not pushed
	ENSURE_NEAR(p.position.y, 128, 0);
	closeFixture(&f);
	return 0;
}

// The player walking into a holding unit is stopped at the sum of the radii, and slides
// round it when walking past at an angle.
static int playerIsStoppedByAHoldingUnit(void)
{
	UnitFixture f = openRoom(512, 256);
	wwUnitDef ud = wwDefaultUnitDef();
	ud.position = wwMakeVec2(256, 128);
	wwUnitId unit = wwWorld_CreateUnit(f.context, f.world, &ud);
	ENSURE(wwUnit_Hold(f.context, unit));
	wwPlayerDef def = playerAt(100, 128);
	wwPlayerId player = wwWorld_CreatePlayer(f.context, f.world, &def);
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 320, 0 }, 0 }));
	double reach = def.walker.radius + ud.hardRadius;
	wwPlayerState p;
	wwUnitStateRecord u;
	for (int tick = 0; tick < 60; ++tick)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE(wwPlayer_GetState(f.context, player, &p) && wwUnit_GetState(f.context, unit, &u));
		ENSURE(playerToUnit(&p, &u) >= reach - 1e-9);
	}
	ENSURE(p.blocked);
	ENSURE_NEAR(p.position.x, 256 - reach, 1e-6); // stopped head-on
	ENSURE_NEAR(u.position.x, 256, 0); // the holding unit did not move
	// Walking past a little off-centre: slides round it and goes on east.
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 0, 320 }, 0 }));
	wwWorld_Step(f.context, f.world);
	ENSURE(wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 320, 0 }, 0 }));
	for (int tick = 0; tick < 60; ++tick)
	{
		wwWorld_Step(f.context, f.world);
		ENSURE(wwPlayer_GetState(f.context, player, &p) && wwUnit_GetState(f.context, unit, &u));
		ENSURE(playerToUnit(&p, &u) >= reach - 1e-9);
	}
	ENSURE(p.position.x > 256 + reach);
	closeFixture(&f);
	return 0;
}

// A scripted walk among moving units: the input stream.
static void walkScript(UnitFixture* f, wwPlayerId player, int from, int to)
{
	for (int tick = from; tick < to; ++tick)
	{
		if (tick % 20 == 0)
		{
			double a = 0.37 * tick;
			wwPlayerInput in = { { 250 * wwCos(a), 250 * wwSin(a) }, a };
			wwPlayer_SetInput(f->context, player, in);
		}
		wwWorld_Step(f->context, f->world);
	}
}

static UnitFixture crowdWithPlayer(wwPlayerId* player)
{
	UnitFixture f = openFixture(g_doorRooms, 3);
	for (int i = 0; i < 6; ++i)
	{
		wwUnitDef ud = wwDefaultUnitDef();
		ud.position = wwMakeVec2(40 + 30 * i, 40 + 30 * (i % 3));
		wwUnitId u = wwWorld_CreateUnit(f.context, f.world, &ud);
		wwUnit_MoveTo(f.context, u, wwMakeVec2(400 + 10 * i, 60 + 20 * i));
	}
	wwPlayerDef def = playerAt(330, 136);
	*player = wwWorld_CreatePlayer(f.context, f.world, &def);
	return f;
}

static int snapshotMidWalkGivesTheSameHash(void)
{
	wwPlayerId player;
	UnitFixture f = crowdWithPlayer(&player);
	UnitFixture g = crowdWithPlayer(&player); // the same calls: the same hash
	ENSURE(wwWorld_Hash(f.context, f.world) == wwWorld_Hash(g.context, g.world));
	walkScript(&f, player, 0, 90);
	size_t size = wwWorld_GetSnapshotSize(f.context, f.world);
	uint8_t* snap = malloc(size);
	ENSURE(wwWorld_Snapshot(f.context, f.world, snap, size) == size);
	uint64_t atSnapshot = wwWorld_Hash(f.context, f.world);
	walkScript(&f, player, 90, 300);
	uint64_t straight = wwWorld_Hash(f.context, f.world);
	// Into another world (g, still at tick 0): the player comes with the snapshot.
	ENSURE_EQ_INT(wwWorld_Restore(g.context, g.world, snap, size), WW_RESTORE_OK);
	ENSURE(wwWorld_Hash(g.context, g.world) == atSnapshot);
	walkScript(&g, player, 90, 300);
	ENSURE(wwWorld_Hash(g.context, g.world) == straight);
	// And back into f itself.
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size), WW_RESTORE_OK);
	walkScript(&f, player, 90, 300);
	ENSURE(wwWorld_Hash(f.context, f.world) == straight);
	// The hash sees the player: a different input, a different hash.
	ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, snap, size), WW_RESTORE_OK);
	wwPlayer_SetInput(f.context, player, (wwPlayerInput){ { 1, 0 }, 0 });
	ENSURE(wwWorld_Hash(f.context, f.world) != atSnapshot);
	free(snap);
	closeFixture(&f);
	closeFixture(&g);
	return 0;
}

int test_player(void)
{
	RUN_TEST(walksAsLevelWalkDoes);
	RUN_TEST(playerIsStoppedByAHoldingUnit);
	RUN_TEST(unitGoesRoundThePlayer);
	RUN_TEST(unitWaitsForThePlayerInADoorway);
	RUN_TEST(snapshotMidWalkGivesTheSameHash);
	return 0;
}
