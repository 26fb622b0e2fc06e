// What the engine worker publishes to the views: one frame per batch of ticks.
// The layout of every array a view reads lives here (views import this module,
// never sim/ or core/): the arrays are transferred, never copied per unit.
//
// states, previous  Float64Array, STATE_STRIDE numbers per unit in document
//                   order (unit i = the i-th thing of type "unit"); the fields
//                   are StateField (x, y, heading, speed, state, sector, flags,
//                   handle). `previous` is the frame before (equal to `states`
//                   when nothing stepped); views draw between the two.
// things            Int32Array, for unit i the index of its thing in the document;
//                   -1 for the units scripts spawned, which come after the
//                   document's. A document unit a script removed has state
//                   UNIT_GONE and NaN coordinates: views skip it.
// overlays          debug overlays (paths, predictions, slots, collisions with
//                   COLLISION_OVERLAY_STRIDE numbers per record), when asked for.
// surfaces          Float64Array, MOVED_SURFACE_STRIDE numbers per surface a
//                   sector mover has moved (first moved first; fields
//                   MovedSurfaceField: sector, surface 0 floor / 1 ceiling,
//                   height in map units, moving 0/1). Empty until a mover runs;
//                   the other surfaces are the document's. Views draw those
//                   sectors at these heights (a handful of numbers per frame).
// characters        Float64Array, UNIT_CHARACTER_STRIDE numbers per unit with a
//                   character (a unit that played a move; UnitCharacterField:
//                   unit handle, playing move, each body's pose in map units,
//                   each body's shape in metres). Empty without them.
// lights            Float64Array, LIT_SECTOR_STRIDE numbers per sector whose light
//                   the world changed (scripts' set_light; fields LitSectorField:
//                   sector, light 0..255, fading 0/1), first set first. Empty
//                   until a light is set; views draw those sectors at that light.
// walk frames       while walking, after each batch of ticks: the player's
//                   state and the one before (a handful of numbers, cloned),
//                   and the moved surfaces of the world it walks in.
// snapshot          now and then (at most once a second while ticks run) the
//                   world's snapshot bytes at `tick`: after a crash the page
//                   restores the preview from the last one it received.

import type { PlayerState } from "../core/world";
import type { OverlayData, UnitInspection } from "../sim/preview";

export { COLLISION_OVERLAY_STRIDE, type OverlayData, type UnitInspection, type LiveEditReport } from "../sim/preview";
export {
  STATE_STRIDE,
  StateField,
  UnitState,
  UNIT_GONE,
  MOVED_SURFACE_STRIDE,
  MovedSurfaceField,
  LIT_SECTOR_STRIDE,
  LitSectorField,
  UNIT_CHARACTER_STRIDE,
  UNIT_CHARACTER_BODY_WORDS,
  UNIT_CHARACTER_SHAPE_WORDS,
  UnitCharacterField,
  MAP_UNITS_PER_METRE,
} from "../sim/simulation";

/** Simulation ticks per second (the core's fixed step). */
export const TICK_RATE = 60;
/** Speeds the preview offers (multiples of real time). */
export const PREVIEW_SPEEDS = [0.25, 0.5, 1, 2, 4] as const;

/** One published frame: the state after `tick`, and the previous frame's for interpolation. */
export interface PreviewFrame {
  tick: number;
  /** The recorded history spans oldest..latest (the timeline). */
  oldest: number;
  latest: number;
  playing: boolean;
  speed: number;
  /** Ticks stepped since the previous frame (0 for a pause, scrub or edit). */
  stepped: number;
  states: Float64Array;
  previous: Float64Array;
  things: Int32Array;
  overlays: OverlayData | null;
  inspection: UnitInspection | null;
  /** Milliseconds the engine spent stepping for this frame. */
  stepMs: number;
  /** The world's snapshot at `tick`, now and then (see above); null in most frames. */
  snapshot: Uint8Array | null;
  /** The moved sector surfaces now (see above). */
  surfaces: Float64Array;
  /** The sectors whose light the world changed (see above). */
  lights: Float64Array;
  /** The characters of units playing moves (see above). */
  characters: Float64Array;
}

/** The walk-mode player after a batch of ticks, and before it (the page draws the eye between the two). */
export interface WalkFrame {
  state: PlayerState;
  previous: PlayerState;
  /** Ticks stepped since the previous walk frame (0: nothing moved). */
  stepped: number;
  /** Ticks per second of wall time times this (the preview's speed; 1 without it). */
  speed: number;
  /** The moved sector surfaces of the player's world now (as PreviewFrame.surfaces). */
  surfaces: Float64Array;
  /** The changed sector lights of the player's world now (as PreviewFrame.lights). */
  lights: Float64Array;
  /** Counts the walk frames of one walk (1 first); the walk mirror carries the same number. */
  seq: number;
  /** When the engine stepped it: epoch milliseconds (performance.timeOrigin + now), which the page's clock can compare. */
  at: number;
}

/**
 * The walk mirror: the newest walk frame's player (no surfaces) in memory the
 * page and the engine's worker share (a SharedArrayBuffer, when the page is
 * cross-origin isolated). The page reads it in its animation frame, so a
 * key's move shows in the next frame even when the browser runs the worker's
 * message only after that frame (Chromium does, after input). Written with a
 * sequence lock: odd while the engine writes.
 */
export const WALK_MIRROR_BYTES = 8 * 21;
const PLAYER_FIELDS = 8;

function writePlayer(out: Float64Array, at: number, p: PlayerState): void {
  out[at] = p.x;
  out[at + 1] = p.y;
  out[at + 2] = p.feet;
  out[at + 3] = p.verticalSpeed;
  out[at + 4] = p.yaw;
  out[at + 5] = p.sector;
  out[at + 6] = p.onGround ? 1 : 0;
  out[at + 7] = p.blocked ? 1 : 0;
}

function readPlayer(from: Float64Array, at: number): PlayerState {
  return {
    x: from[at],
    y: from[at + 1],
    feet: from[at + 2],
    verticalSpeed: from[at + 3],
    yaw: from[at + 4],
    sector: from[at + 5],
    onGround: from[at + 6] === 1,
    blocked: from[at + 7] === 1,
  };
}

/** The engine's side: writes a walk frame (its player states, count and speed). */
export function writeWalkMirror(buffer: SharedArrayBuffer, frame: Omit<WalkFrame, "surfaces" | "lights">): void {
  const lock = new Int32Array(buffer, 0, 2);
  const values = new Float64Array(buffer, 8);
  Atomics.store(lock, 0, 2 * frame.seq - 1);
  values[0] = frame.stepped;
  values[1] = frame.speed;
  values[2] = frame.at;
  writePlayer(values, 3, frame.state);
  writePlayer(values, 3 + PLAYER_FIELDS, frame.previous);
  Atomics.store(lock, 0, 2 * frame.seq);
}

/** The page's side: the newest walk frame if it is newer than `seq` (and not being written), else null. */
export function readWalkMirror(buffer: SharedArrayBuffer, seq: number): Omit<WalkFrame, "surfaces" | "lights"> | null {
  const lock = new Int32Array(buffer, 0, 2);
  const before = Atomics.load(lock, 0);
  if (before % 2 === 1 || before / 2 <= seq) return null;
  const values = new Float64Array(buffer, 8);
  const frame = {
    seq: before / 2,
    stepped: values[0],
    speed: values[1],
    at: values[2],
    state: readPlayer(values, 3),
    previous: readPlayer(values, 3 + PLAYER_FIELDS),
  };
  return Atomics.load(lock, 0) === before ? frame : null;
}
