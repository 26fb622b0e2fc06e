// The determinism scenario (world_scenario.h). scripts/check-world-determinism.mjs
// repeats these exact calls through the wasm exports.
#include "world_scenario.h"
#include "unit_scenes.h"
#include "ww/mover.h"

#include <stdlib.h>

void wwWorld_SetupDeterminism(wwContext* context, wwWorldId world, int variant)
{
	(void)variant;
	wwGroupDef gd = wwDefaultGroupDef();
	gd.spacing = 1.5;
	wwGroupId g = wwWorld_CreateGroup(context, world, &gd);
	for (int i = 0; i < 48; ++i)
	{
		wwUnitDef d = wwDefaultUnitDef();
		d.position = wwMakeVec2(10 + (i % 8) * 2, 40 + (i / 8) * 2);
		d.hardRadius = 0.5;
		d.softRadius = 0.75;
		d.height = 2.0;
		d.maxSpeed = 3.0;
		d.acceleration = 10.0;
		d.deceleration = 12.0;
		d.turnRate = 12.0;
		d.priority = i % 3;
		if (i >= 32)
			d.group = g;
		wwUnitId u = wwWorld_CreateUnit(context, world, &d);
		if (i == 0)
		{
			wwVec2 patrol[3] = { { 30, 30 }, { 60, 30 }, { 60, 90 } };
			wwUnit_Patrol(context, u, patrol, 3, WW_PATROL_PING_PONG);
		}
		else if (i < 32)
			wwUnit_MoveTo(context, u, wwMakeVec2(200 - (i % 8) * 2, 80 - (i / 8) * 2));
	}
	wwGroup_MoveTo(context, g, wwMakeVec2(180, 30));
}

void wwWorld_MoverSchedule(wwContext* context, wwWorldId world, int tick)
{
	if (tick == 0)
	{
		wwWorld_MoveSurface(context, world, 1, WW_SURFACE_CEILING, 1, 120, WW_MOVER_REVERSE);
		wwWorld_MoveSurface(context, world, 0, WW_SURFACE_FLOOR, 6, 2, WW_MOVER_WAIT);
	}
	else if (tick == WW_MOVER_REOPEN_TICK)
		wwWorld_MoveSurface(context, world, 1, WW_SURFACE_CEILING, 128, 16, WW_MOVER_REVERSE);
	else if (tick == WW_MOVER_CLOSE_TICK)
		wwWorld_MoveSurface(context, world, 1, WW_SURFACE_CEILING, 1, 60, WW_MOVER_REVERSE);
}

static uint64_t ww_Run(int ticks, uint32_t seed, bool movers)
{
	uint32_t n;
	wwRect* rects = wwRectsTwoRoomsDoor(4, &n);
	size_t size;
	uint8_t* blob = wwSceneFromRects(rects, n, &size);
	free(rects);
	wwContextDef cdef = wwDefaultContextDef();
	wwContext* c = wwCreateContext(&cdef);
	wwLevelDef ld = wwDefaultLevelDef();
	ld.blob = blob;
	ld.size = size;
	wwLoadResult r;
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = wwCreateLevel(c, &ld, &r);
	wd.seed = seed;
	wwWorldId w = wwCreateWorld(c, &wd);
	wwWorld_SetupDeterminism(c, w, 0);
	for (int t = 0; t < ticks; ++t)
	{
		if (movers)
			wwWorld_MoverSchedule(c, w, t);
		wwWorld_Step(c, w);
	}
	uint64_t h = wwWorld_Hash(c, w);
	wwDestroyContext(c);
	free(blob);
	return h;
}

uint64_t wwWorld_RunDeterminism(int ticks, uint32_t seed)
{
	return ww_Run(ticks, seed, false);
}

uint64_t wwWorld_RunMoverDeterminism(int ticks)
{
	return ww_Run(ticks, 0, true);
}
