// The move editor's re-simulation through the core (include/ww/move.h): a move's
// words in, every tick's pose, targets, tip speed and joint effort out, and the
// hits. A fresh physics world per call, so the result depends on the move alone.

import { CharacterJoint, CharacterPart, MoveError, MoveFrameField, MoveLimits, ShapeType, Strides } from "./abi.generated";
import { CoreAbortError, type Core } from "./core";

export { CharacterJoint, CharacterPart, MoveFrameField, ShapeType };
/** f32 per tick of MoveSimulation.frames. */
export const MOVE_FRAME_STRIDE = Strides.moveFrame;

export interface MoveHit {
  /** The tick stepped; frame tick + 1 shows its result. */
  tick: number;
  /** 0 the move's character, 1 the opponent. */
  attacker: number;
  victim: number;
  /** CharacterPart touched (Sword: a block). */
  part: number;
  point: [number, number, number];
  /** m/s */
  relativeSpeed: number;
  /** N s */
  impulse: number;
}

export interface MoveSimulation {
  /** Ticks stepped; frames holds ticks + 1 records of MOVE_FRAME_STRIDE (frame 0 the start). */
  ticks: number;
  frames: Float32Array;
  hits: MoveHit[];
  /** wwPhysWorld_Hash after the last tick, 16 hex digits. */
  hash: string;
}

export interface BodyShape {
  type: number;
  radius: number;
  halfLength: number;
  offset: [number, number, number];
  halfExtents: [number, number, number];
}

/** The core refused a move's words: `word` is the index of the first bad one. */
export class MoveWordsError extends Error {
  constructor(
    readonly code: number,
    readonly word: number,
  ) {
    const what =
      code === MoveError.Truncated
        ? "too few or too many words"
        : code === MoveError.BadFormat
          ? "not a move of this format"
          : code === MoveError.BadOrder
            ? "a key out of order"
            : "a value out of range";
    super(`The core refused the move: ${what} at word ${word}.`);
    this.name = "MoveWordsError";
  }
}

const HIT_CAPACITY = 256;

/** Copies `words` into wasm memory; returns the pointer (free it). */
function copyWords(core: Core, words: Float64Array): number {
  const e = core.raw();
  const ptr = e.ww_alloc(Math.max(8, words.byteLength));
  if (ptr === 0) throw new CoreAbortError(`the core could not allocate ${words.byteLength} bytes for a move`);
  new Float64Array(e.memory.buffer, ptr, words.length).set(words);
  return ptr;
}

/** Most moves an `after` chain plays before the move (the core's bound in ww_move_simulate). */
export const MAX_MOVE_LEAD = MoveLimits.maxLead;

/**
 * Simulates a packed move (level/packMove.ts) for `ticks` ticks; an opponent stands
 * `opponentDistance` m in front (0: none). `lead`: packed moves played first, oldest
 * first, unrecorded (the move's `after` chain): the move starts from where they end.
 */
export function simulateMove(core: Core, words: Float64Array, ticks: number, opponentDistance = 0, lead: readonly Float64Array[] = []): MoveSimulation {
  const e = core.raw();
  const frameBytes = (ticks + 1) * MOVE_FRAME_STRIDE * 4;
  const all = new Float64Array(lead.reduce((n, w) => n + w.length, words.length));
  let at = 0;
  for (const w of [...lead, words]) {
    all.set(w, at);
    at += w.length;
  }
  const wordsPtr = copyWords(core, all);
  const framesPtr = e.ww_alloc(frameBytes);
  const hitsPtr = e.ww_alloc(HIT_CAPACITY * Strides.moveHit * 8);
  const resultPtr = e.ww_alloc(5 * 8);
  try {
    if (framesPtr === 0 || hitsPtr === 0 || resultPtr === 0)
      throw new CoreAbortError(`the core could not allocate ${frameBytes} bytes for ${ticks} ticks of a move`);
    const code = e.ww_move_simulate(wordsPtr, all.byteLength, lead.length, ticks, opponentDistance, framesPtr, hitsPtr, HIT_CAPACITY, resultPtr);
    const result = new Float64Array(e.memory.buffer, resultPtr, 5);
    if (code !== MoveError.Ok) throw new MoveWordsError(code, result[4]);
    const stepped = result[0];
    const frames = new Float32Array(e.memory.buffer, framesPtr, (stepped + 1) * MOVE_FRAME_STRIDE).slice();
    const raw = new Float64Array(e.memory.buffer, hitsPtr, Math.min(result[1], HIT_CAPACITY) * Strides.moveHit);
    const hits: MoveHit[] = [];
    for (let i = 0; i < raw.length; i += Strides.moveHit) {
      hits.push({
        tick: raw[i],
        attacker: raw[i + 1],
        victim: raw[i + 2],
        part: raw[i + 3],
        point: [raw[i + 4], raw[i + 5], raw[i + 6]],
        relativeSpeed: raw[i + 7],
        impulse: raw[i + 8],
      });
    }
    const hash = (result[3] >>> 0).toString(16).padStart(8, "0") + (result[2] >>> 0).toString(16).padStart(8, "0");
    return { ticks: stepped, frames, hits, hash };
  } finally {
    for (const ptr of [wordsPtr, framesPtr, hitsPtr, resultPtr]) e.ww_free(ptr);
  }
}

/** The body shapes of the move's character, in CharacterPart order. */
export function moveShapes(core: Core, words: Float64Array): BodyShape[] {
  const e = core.raw();
  const wordsPtr = copyWords(core, words);
  const count = CharacterPart.Count;
  const shapesPtr = e.ww_alloc(count * Strides.bodyShape * 8);
  try {
    if (shapesPtr === 0) throw new CoreAbortError("the core could not allocate the body shapes");
    const code = e.ww_move_shapes(wordsPtr, words.byteLength, shapesPtr);
    if (code !== MoveError.Ok) throw new MoveWordsError(code, 0);
    const raw = new Float64Array(e.memory.buffer, shapesPtr, count * Strides.bodyShape).slice();
    return Array.from({ length: count }, (_, i) => {
      const r = raw.subarray(i * Strides.bodyShape);
      return { type: r[0], radius: r[1], halfLength: r[2], offset: [r[3], r[4], r[5]], halfExtents: [r[6], r[7], r[8]] };
    });
  } finally {
    e.ww_free(wordsPtr);
    e.ww_free(shapesPtr);
  }
}
