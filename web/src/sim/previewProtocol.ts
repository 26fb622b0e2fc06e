// Messages between the page and the preview worker (previewWorker.ts):
// requests {id, type, ...} answered by {id, result} or {id, error}; the worker
// also pushes {type: "frame"} after the ticks it stepped (typed arrays
// transferred, never copied per unit).

import type { LevelDocument, UnitOrder } from "../level/types";
import type { LiveEditReport, OverlayData, UnitInspection } from "./preview";

/** Speeds the preview offers (multiples of real time). */
export const PREVIEW_SPEEDS = [0.25, 0.5, 1, 2, 4] as const;
/** Simulation ticks per second (the core's fixed step). */
export const TICK_RATE = 60;

export interface PreviewRequestMap {
  /** Starts (or starts again) a preview of this document at tick 0, paused. */
  start: { request: { document: LevelDocument }; result: { units: number; buildId: string } };
  /** The edited document: applied to the running simulation. */
  document: { request: { document: LevelDocument }; result: LiveEditReport };
  control: { request: { playing?: boolean; speed?: number }; result: null };
  step: { request: { ticks: number }; result: null };
  reset: { request: Record<string, never>; result: null };
  scrub: { request: { tick: number }; result: { tick: number } };
  /** A preview-only order (never stored in the document). */
  order: { request: { units: number[]; order: UnitOrder; append: boolean }; result: { errors: string[] } };
  /** What each frame carries besides positions: overlay data, the inspected unit (-1 none). */
  options: { request: { overlays: boolean; inspect: number }; result: null };
  stop: { request: Record<string, never>; result: null };
}

export type PreviewRequestType = keyof PreviewRequestMap;

export type PreviewRequest = {
  [K in PreviewRequestType]: { id: number; type: K } & PreviewRequestMap[K]["request"];
}[PreviewRequestType];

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
  /** Unit states in document order (STATE_STRIDE numbers each), and those of the previous frame (equal when nothing stepped). */
  states: Float64Array;
  previous: Float64Array;
  /** For unit i, the index of its thing in the document. */
  things: Int32Array;
  overlays: OverlayData | null;
  inspection: UnitInspection | null;
  /** Milliseconds the worker spent stepping for this frame. */
  stepMs: number;
}

export type PreviewMessage =
  { id: number; result: unknown } | { id: number; error: { message: string } } | { type: "frame"; frame: PreviewFrame } | { type: "failed"; message: string };
