// Moves a new move starts from, and the sample duel's library: made of keys the
// way the timeline makes them (the tests and the sample level use these too).

import type { Move, MovePointKey } from "../level/types";

/** The guard: sword hand at the belly, the tip up and forward (pelvis frame, m). */
export const GUARD_GRIP: [number, number, number] = [0.35, -0.25, 0.25];
export const GUARD_TIP: [number, number, number] = [1.1, -0.15, 0.85];

const key = (t: number, at: [number, number, number], ease?: MovePointKey["ease"]): MovePointKey => (ease ? { t, at, ease } : { t, at });

/** A new move: the guard (grip and tip) held for its duration. */
export function guardMove(name: string, duration = 1.5): Move {
  return { name, tags: [], duration, character: {}, tracks: { rightHand: [key(0, GUARD_GRIP)], leftHand: [], swordTip: [key(0, GUARD_TIP)], strength: [] } };
}

/**
 * Left to right: from guard the tip out to the left, then through the front of the
 * arc (a key in the middle: two keys alone would cut the chord, close to the body)
 * to the right, back to guard.
 */
export function slashMove(name = "slash_lr"): Move {
  return {
    name,
    tags: ["attack"],
    duration: 1.5,
    character: {},
    tracks: {
      rightHand: [key(0, GUARD_GRIP), key(0.4, [0.4, 0.05, 0.35]), key(0.65, [0.5, -0.15, 0.3], "linear"), key(0.9, [0.4, -0.35, 0.35]), key(1.3, GUARD_GRIP)],
      leftHand: [],
      swordTip: [key(0, GUARD_TIP), key(0.4, [0.95, 0.75, 0.85]), key(0.65, [1.4, -0.15, 0.7], "linear"), key(0.9, [0.95, -1.05, 0.85]), key(1.3, GUARD_TIP)],
      strength: [],
    },
  };
}

/** A thrust: the grip drawn back by the hip, then driven straight out. */
export function thrustMove(name = "thrust"): Move {
  return {
    name,
    tags: ["attack"],
    duration: 1.4,
    character: {},
    tracks: {
      rightHand: [key(0, GUARD_GRIP), key(0.35, [0.05, -0.3, 0.05]), key(0.7, [0.6, -0.15, 0.4], "out"), key(1.2, GUARD_GRIP)],
      leftHand: [],
      swordTip: [key(0, GUARD_TIP), key(0.35, [1.0, -0.25, 0.2]), key(0.7, [1.6, -0.1, 0.5], "out"), key(1.2, GUARD_TIP)],
      strength: [
        { t: 0.35, value: 1 },
        { t: 0.6, value: 1.5 },
        { t: 0.9, value: 1 },
      ],
    },
  };
}

/** A high block: the blade held across above the head. */
export function blockMove(name = "block_high"): Move {
  return {
    name,
    tags: ["defence"],
    duration: 1.2,
    character: {},
    tracks: {
      rightHand: [key(0, GUARD_GRIP), key(0.3, [0.3, -0.3, 0.75], "out"), key(0.9, [0.3, -0.3, 0.75], "hold"), key(1.1, GUARD_GRIP)],
      leftHand: [],
      swordTip: [key(0, GUARD_TIP), key(0.3, [0.45, 0.6, 0.85], "out"), key(0.9, [0.45, 0.6, 0.85], "hold"), key(1.1, GUARD_TIP)],
      strength: [],
    },
  };
}
