// A move of the library as the core reads it (include/ww/move.h): f64 words, a
// header then six words per key, tracks in the core's order. The word layout is
// checked against the core's by web/src/core/abi.test.ts.

import { MOVE_CHARACTER_FIELDS, MOVE_EASES, type Move, type MoveEase } from "./types";
import { MOVE_TRACKS } from "./validate-moves";

export const MOVE_FORMAT = 1;
export const MOVE_HEADER_WORDS = 9;
export const MOVE_KEY_WORDS = 6;
/** The ease of a key without one. */
export const DEFAULT_EASE: MoveEase = "inOut";

/** The character's fields with the defaults filled in. */
export function moveCharacter(move: Move): { height: number; mass: number; strength: number; swordMass: number; swordLength: number; twoHanded: boolean } {
  const c = move.character;
  const d = MOVE_CHARACTER_FIELDS;
  return {
    height: c.height ?? d.height.default,
    mass: c.mass ?? d.mass.default,
    strength: c.strength ?? d.strength.default,
    swordMass: c.swordMass ?? d.swordMass.default,
    swordLength: c.swordLength ?? d.swordLength.default,
    twoHanded: c.twoHanded ?? false,
  };
}

/** The words of a validated move. */
export function packMove(move: Move): Float64Array {
  const keyCount = MOVE_TRACKS.reduce((n, t) => n + move.tracks[t.key].length, 0);
  const words = new Float64Array(MOVE_HEADER_WORDS + MOVE_KEY_WORDS * keyCount);
  const c = moveCharacter(move);
  words.set([MOVE_FORMAT, move.duration, c.height, c.mass, c.strength, c.swordMass, c.swordLength, c.twoHanded ? 1 : 0, keyCount]);
  let at = MOVE_HEADER_WORDS;
  MOVE_TRACKS.forEach(({ key }, track) => {
    for (const k of move.tracks[key]) {
      const value = "at" in k ? k.at : [k.value, 0, 0];
      words.set([track, k.t, value[0], value[1], value[2], MOVE_EASES.indexOf(k.ease ?? DEFAULT_EASE)], at);
      at += MOVE_KEY_WORDS;
    }
  });
  return words;
}
