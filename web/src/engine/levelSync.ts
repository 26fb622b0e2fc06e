// Keeps the engine's level equal to the page's document, with one job: each
// edit goes to the engine as an in-place patch (LevelPacker's records of
// wwLevel_Patch) when only fixed-offset fields changed, else as the whole
// packed blob; one update in flight at a time, only the newest edit waits.
// Hover, walking and the units preview all run on that one level.

import { LevelPacker, patchBuffers } from "../level";
import type { LevelDocument } from "../level/types";
import type { EngineRequests, LevelUpdated } from "./protocol";

/**
 * Grid density of the page's level in the core, from the first load on (so
 * edits patch the level the page opened): a quarter of the core's default
 * builds about twice as fast (MAP12 native: 4.7 ms instead of 9 ms) and still
 * answers tens of millions of point queries a second.
 */
export const EDIT_CELLS_PER_EDGE = 3;

/** Timings kept for the benchmark (the test API reads and clears them). */
const KEPT_TIMES = 1000;

export class LevelSync {
  /** The newest edited document not sent yet, and when the oldest edit it holds was made. */
  private pending: { doc: LevelDocument; at: number } | null = null;
  private busy = false;
  /**
   * Packs edits and says what changed since the last pack, which the engine's level
   * then holds: a fresh packer (after a load, a crash or a refused update) makes the
   * next update a whole blob.
   */
  private packer = new LevelPacker();
  /** Milliseconds from an edit to the page having the engine's answer. */
  readonly latencies: number[] = [];
  /** Milliseconds the engine spent updating its level for each edit (patch or load). */
  readonly loadTimes: number[] = [];
  /** Milliseconds from an edit to the engine having applied it, by the engine's clock. */
  readonly reachTimes: number[] = [];
  /** Each update the engine applied. */
  onUpdated: (result: LevelUpdated) => void = () => {};
  /** The engine refused a whole edited level (a refused patch is retried as a whole blob first). */
  onRefused: (message: string) => void = () => {};

  constructor(private readonly engine: EngineRequests) {}

  /** Nothing waits to be sent and nothing is in flight. */
  get idle(): boolean {
    return !this.busy && !this.pending;
  }

  /**
   * Loads an opened level (its validated blob, transferred). `current` says,
   * once the engine answered, whether the page still wants this level (another
   * load may have started meanwhile): then edits patch it from now on.
   */
  async load(document: LevelDocument, blob: ArrayBuffer, current: () => boolean): Promise<LevelUpdated> {
    // Edits sent while this loads must not patch the level that replaces theirs.
    this.packer = new LevelPacker();
    // The blob goes to the worker; a copy starts the packer, so the first edit patches it.
    const loaded = new Uint8Array(blob.slice(0));
    const result = await this.engine.request("loadLevel", { blob, cellsPerEdge: EDIT_CELLS_PER_EDGE }, [blob]);
    if (current()) {
      this.pending = null;
      this.packer = LevelPacker.startingFrom(document, loaded);
    }
    return result;
  }

  /** An edited document: sent when the update in flight is answered. */
  send(doc: LevelDocument): void {
    this.pending = { doc, at: this.pending?.at ?? performance.now() };
    this.pump();
  }

  /** The engine restarted empty: the next update (`doc`, when there is a level) is the whole blob. */
  restarted(doc: LevelDocument | null): void {
    this.packer = new LevelPacker();
    if (doc) this.send(doc);
  }

  private pump(): void {
    if (this.busy || !this.pending) return;
    const { doc, at } = this.pending;
    this.pending = null;
    this.busy = true;
    const packed = this.packer.pack(doc);
    const patch = packed.patch;
    const update = patch
      ? this.engine.request("patchLevel", patch, patchBuffers(patch))
      : this.engine.request("loadLevel", { blob: packed.blob.buffer as ArrayBuffer, cellsPerEdge: EDIT_CELLS_PER_EDGE }, [packed.blob.buffer as ArrayBuffer]);
    update
      .then(
        (result) => {
          keep(this.latencies, performance.now() - at);
          keep(this.loadTimes, result.workerMs);
          keep(this.reachTimes, result.doneAt - (performance.timeOrigin + at));
          this.onUpdated(result);
        },
        (error: Error) => {
          // The engine's level is no longer the last pack: start over from the whole document.
          this.packer = new LevelPacker();
          if (patch) this.pending ??= { doc, at };
          else this.onRefused(error.message);
        },
      )
      .finally(() => {
        this.busy = false;
        this.pump();
      });
  }
}

function keep(times: number[], value: number): void {
  times.push(value);
  if (times.length > KEPT_TIMES) times.shift();
}
