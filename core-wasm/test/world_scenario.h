// The determinism scenario, built identically by test_world.c / bench_units (native)
// and scripts/check-world-determinism.mjs (wasm): the two-rooms-and-door level, 32
// units crossing to the other room and a 16-unit box formation ordered through the door.
#pragma once

#include "ww/world.h"

#define WW_DETERMINISM_TICKS 1200
// The state hash after WW_DETERMINISM_TICKS, field by field (wwWorld_Hash): a record layout
// change keeps it; only a change in what the simulation does moves it.
#define WW_DETERMINISM_HASH 0x212e38483aa27047ull

// Adds the units to a world (level: wwRectsTwoRoomsDoor(4)); `variant` 0 = full scenario.
void wwWorld_SetupDeterminism(wwContext* context, wwWorldId world, int variant);
// Builds the level and the world (random source seeded with `seed`), runs `ticks`, returns the hash.
uint64_t wwWorld_RunDeterminism(int ticks, uint32_t seed);
// The seed bench_units --determinism also runs (scripts/check-world-determinism.mjs compares it in wasm).
#define WW_DETERMINISM_SEED 7u

// The movers variant (seed 0): the same world, and the schedule below applied before the
// step of the tick it names, so a snapshot mid-move and the wasm build can be compared.
// Tick 0: the door's ceiling (sector 1, ceiling 128) shuts to 1 at 120 map units a second
// (the units' paths fail) and the west room's floor (sector 0) rises to 6 at 2 a second
// (WAIT); WW_MOVER_REOPEN_TICK: the door goes back up to 128 at 16 a second (they plan again
// and cross); WW_MOVER_CLOSE_TICK: it shuts again at 60 a second (REVERSE: it turns back on the
// first unit under it, 2 high).
#define WW_MOVER_REOPEN_TICK 500
#define WW_MOVER_CLOSE_TICK 800
void wwWorld_MoverSchedule(wwContext* context, wwWorldId world, int tick);
uint64_t wwWorld_RunMoverDeterminism(int ticks);
// Its hash after WW_DETERMINISM_TICKS.
#define WW_MOVER_DETERMINISM_HASH 0xd9cca5b8851af5a8ull
