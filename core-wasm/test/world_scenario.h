// The determinism scenario, built identically by test_world.c / bench_units (native)
// and scripts/check-world-determinism.mjs (wasm): the two-rooms-and-door level, 32
// units crossing to the other room and a 16-unit box formation ordered through the door.
#pragma once

#include "ww/world.h"

#define WW_DETERMINISM_TICKS 1200
// The state hash after WW_DETERMINISM_TICKS, field by field (wwWorld_Hash): a record layout
// change keeps it; only a change in what the simulation does moves it.
#define WW_DETERMINISM_HASH 0x346afba7c0591df6ull

// Adds the units to a world (level: wwRectsTwoRoomsDoor(4)); `variant` 0 = full scenario.
void wwWorld_SetupDeterminism(wwContext* context, wwWorldId world, int variant);
// Builds the level and the world (random source seeded with `seed`), runs `ticks`, returns the hash.
uint64_t wwWorld_RunDeterminism(int ticks, uint32_t seed);
// The seed bench_units --determinism also runs (scripts/check-world-determinism.mjs compares it in wasm).
#define WW_DETERMINISM_SEED 7u
