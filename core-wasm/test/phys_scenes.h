// Physics scenes shared by test_physics.c and bench/bench_physics.c: the swing move and
// the worlds it plays in.
#pragma once

#include "ww/character.h"

/// A motion-target key: at `time` (s) the sword hand's grip should be at `hand` and the
/// sword tip at `tip` (pelvis frame, m).
typedef struct wwSwingKey
{
	double time;
	wwVec3 hand, tip;
} wwSwingKey;

/// The bench move: guard, wind up high right, slash down to the low left, recover; then
/// again. `speed` scales time (2 = twice as fast). Sets the hand and tip targets for time t.
void wwPhysScene_SetSwing(wwPhysWorld* world, int32_t character, double t, double speed);
/// Length of one swing cycle at speed 1, s.
double wwPhysScene_SwingPeriod(void);

/// A world holding `count` characters on a floor at z = 0 in a grid 3 m apart (far
/// enough not to touch), each facing +x. NULL when memory runs out.
wwPhysWorld* wwPhysScene_Crowd(wwContext* context, int32_t count, const wwCharacterDef* base);
/// The same with `substeps` per tick instead of the default 4.
wwPhysWorld* wwPhysScene_CrowdSubsteps(wwContext* context, int32_t count, const wwCharacterDef* base, int32_t substeps);

/// Two characters 1.5 m apart facing each other: 0 at the origin facing +x, 1 facing -x.
/// `gravity` false: no gravity and the floor far below (they float).
wwPhysWorld* wwPhysScene_Duel(wwContext* context, bool gravity);

/// The hash after simulating the crowd of `count` characters swinging for `ticks` ticks,
/// the scenario the native and wasm builds must agree on.
uint64_t wwPhysScene_DeterminismHash(wwContext* context, int32_t count, int32_t ticks);
