// What the engine worker publishes to the views: one frame per batch of ticks.
// The layout of every array a view reads lives here (views import this module,
// never sim/ or core/): the arrays are transferred, never copied per unit.
//
// states, previous  Float64Array, STATE_STRIDE numbers per unit in document
//                   order (unit i = the i-th thing of type "unit"); the fields
//                   are StateField (x, y, heading, speed, state, sector, flags,
//                   handle). `previous` is the frame before (equal to `states`
//                   when nothing stepped); views draw between the two.
// things            Int32Array, for unit i the index of its thing in the document.
// overlays          debug overlays (paths, predictions, slots, collisions with
//                   COLLISION_OVERLAY_STRIDE numbers per record), when asked for.
// surfaces          Float64Array, MOVED_SURFACE_STRIDE numbers per surface a
//                   sector mover has moved (first moved first; fields
//                   MovedSurfaceField: sector, surface 0 floor / 1 ceiling,
//                   height in map units, moving 0/1). Empty until a mover runs;
//                   the other surfaces are the document's. Views draw those
//                   sectors at these heights (a handful of numbers per frame).
// walk frames       while walking, after each batch of ticks: the player's
//                   state and the one before (a handful of numbers, cloned),
//                   and the moved surfaces of the world it walks in.
// snapshot          now and then (at most once a second while ticks run) the
//                   world's snapshot bytes at `tick`: after a crash the page
//                   restores the preview from the last one it received.

import type { PlayerState } from "../core/world";
import type { OverlayData, UnitInspection } from "../sim/preview";

export { COLLISION_OVERLAY_STRIDE, type OverlayData, type UnitInspection, type LiveEditReport } from "../sim/preview";
export { STATE_STRIDE, StateField, UnitState, MOVED_SURFACE_STRIDE, MovedSurfaceField } from "../sim/simulation";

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
}
