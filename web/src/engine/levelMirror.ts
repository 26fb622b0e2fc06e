// The level answer mirror: the engine's answer to the page's newest level
// update (patch or load) in memory the page and the worker share (a
// SharedArrayBuffer, when the page is cross-origin isolated). The worker
// writes it before it posts the answer; the page reads it as soon as it is
// written (Atomics.waitAsync) and in its animation frames. Chromium runs the worker's message only after the frame an input
// asked for, so a property edit that the worker applied within a
// millisecond or two would otherwise be answered a frame late, and the next
// edit of a drag, which waits for the answer, sent a frame late too.
//
// One update is in flight at a time (levelSync.ts), so the worker never
// writes while the page could be reading an answer it wants: the ticket,
// stored last, says which update the values answer.

import type { LevelStats } from "../core/core";
import type { LevelUpdated } from "./protocol";

/** Where the worker writes its answer to one update: the mirror and the update's ticket (1, 2, …). */
export interface LevelAnswer {
  mirror: SharedArrayBuffer;
  ticket: number;
}

const STATS: readonly (keyof LevelStats)[] = [
  "gridWidth",
  "gridHeight",
  "cellSize",
  "mixedCells",
  "cellEdgeEntries",
  "heapBytes",
  "patchRows",
  "patchFullRebuilds",
];
const LEVEL: readonly Exclude<keyof LevelUpdated, "stats">[] = ["sectorCount", "memoryPeak", "linearMemory", "workerMs", "doneAt"];

/** A ticket (Int32, padded to 8 bytes), then the answer's numbers. */
export const LEVEL_MIRROR_BYTES = 8 * (1 + STATS.length + LEVEL.length);

/** The worker's side: `result` answers the update of `answer.ticket`. */
export function writeLevelMirror(answer: LevelAnswer, result: LevelUpdated): void {
  if (answer.mirror.byteLength !== LEVEL_MIRROR_BYTES) return;
  const values = new Float64Array(answer.mirror, 8);
  STATS.forEach((key, i) => (values[i] = result.stats[key]));
  LEVEL.forEach((key, i) => (values[STATS.length + i] = result[key]));
  const word = new Int32Array(answer.mirror, 0, 1);
  Atomics.store(word, 0, answer.ticket);
  Atomics.notify(word, 0);
}

/** Atomics.waitAsync (ES2024), typed here: the project's TypeScript library is older. */
type WaitAsync = (
  array: Int32Array,
  index: number,
  value: number,
) => { async: false; value: "not-equal" | "timed-out" } | { async: true; value: Promise<"ok" | "timed-out"> };

/**
 * The page's side: calls `wake` as soon as the worker has written the answer
 * to update `ticket` (Atomics.waitAsync: a task of its own, which need not wait
 * for the next animation frame). Nothing where the browser has no waitAsync
 * (the page's frames still look).
 */
export function wakeOnLevelMirror(mirror: SharedArrayBuffer, ticket: number, wake: () => void): void {
  const waitAsync = (Atomics as unknown as { waitAsync?: WaitAsync }).waitAsync;
  if (typeof waitAsync !== "function") return;
  const word = new Int32Array(mirror, 0, 1);
  const seen = Atomics.load(word, 0);
  if (seen === ticket) queueMicrotask(wake);
  else {
    const waiting = waitAsync.call(Atomics, word, 0, seen);
    if (waiting.async) void waiting.value.then(wake);
    else queueMicrotask(wake);
  }
}

/** The page's side: the answer to update `ticket` once the worker has written it, else null. */
export function readLevelMirror(mirror: SharedArrayBuffer, ticket: number): LevelUpdated | null {
  if (Atomics.load(new Int32Array(mirror, 0, 1), 0) !== ticket) return null;
  const values = new Float64Array(mirror, 8);
  const stats = {} as LevelStats;
  STATS.forEach((key, i) => (stats[key] = values[i]));
  const result = { stats } as LevelUpdated;
  LEVEL.forEach((key, i) => (result[key] = values[STATS.length + i]));
  return result;
}
