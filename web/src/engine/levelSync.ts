// Keeps the engine's level equal to the page's document, with one job: each
// edit goes to the engine as an in-place patch (LevelPacker's records of
// wwLevel_Patch) when only fixed-offset fields changed, else as the whole
// packed blob; one update in flight at a time, only the newest edit waits.
// Hover, walking and the units preview all run on that one level. When the
// page can share memory with the worker, the answer is read from the level
// mirror as soon as the worker writes it, or in the page's next animation frame
// (levelMirror.ts), rather than waiting for the worker's message, which
// Chromium runs a frame later.

import { LevelPacker, patchBuffers } from "../level";
import type { LevelDocument } from "../level/types";
import type { EngineRequests, LevelUpdated } from "./protocol";
import { readLevelMirror, wakeOnLevelMirror } from "./levelMirror";

/** Memory shared with the worker for its answers (a LEVEL_MIRROR_BYTES buffer), and the page's animation frames that read it. */
export interface SharedAnswers {
  mirror: SharedArrayBuffer;
  nextFrame: (callback: () => void) => void;
}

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
  /** The update in flight: its ticket and when the oldest edit it holds was made. */
  private flight: { ticket: number; at: number } | null = null;
  private tickets = 0;
  /** Whether an animation frame will look in the mirror. */
  private watching = false;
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

  /** With `shared`, answers are read from its mirror in the next animation frame too (a page that is not cross-origin isolated has none). */
  constructor(
    private readonly engine: EngineRequests,
    private readonly shared?: SharedAnswers,
  ) {}

  /** Nothing waits to be sent and nothing is in flight. */
  get idle(): boolean {
    return !this.flight && !this.pending;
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
    if (this.flight || !this.pending) return;
    const { doc, at } = this.pending;
    this.pending = null;
    const ticket = ++this.tickets;
    this.flight = { ticket, at };
    const answer = this.shared && { mirror: this.shared.mirror, ticket };
    const packed = this.packer.pack(doc);
    const patch = packed.patch;
    const update = patch
      ? this.engine.request("patchLevel", { ...patch, answer }, patchBuffers(patch))
      : this.engine.request("loadLevel", { blob: packed.blob.buffer as ArrayBuffer, cellsPerEdge: EDIT_CELLS_PER_EDGE, answer }, [
          packed.blob.buffer as ArrayBuffer,
        ]);
    update.then(
      (result) => this.answered(ticket, result),
      (error: Error) => {
        if (this.flight?.ticket !== ticket) return; // answered from the mirror before the worker failed
        this.flight = null;
        // The engine's level is no longer the last pack: start over from the whole document.
        this.packer = new LevelPacker();
        if (patch) this.pending ??= { doc, at };
        else this.onRefused(error.message);
        this.pump();
      },
    );
    this.watch();
  }

  /** The engine's answer to update `ticket`, from the mirror or its message, whichever comes first. */
  private answered(ticket: number, result: LevelUpdated): void {
    const flight = this.flight;
    if (flight?.ticket !== ticket) return;
    this.flight = null;
    keep(this.latencies, performance.now() - flight.at);
    keep(this.loadTimes, result.workerMs);
    keep(this.reachTimes, result.doneAt - (performance.timeOrigin + flight.at));
    this.onUpdated(result);
    this.pump();
  }

  /** Looks in the mirror when the worker writes it, and in each animation frame while an update is in flight. */
  private watch(): void {
    const shared = this.shared;
    if (!shared) return;
    wakeOnLevelMirror(shared.mirror, this.flight!.ticket, () => this.lookInMirror(shared));
    if (this.watching) return;
    this.watching = true;
    const look = () => {
      this.lookInMirror(shared);
      this.watching = this.flight !== null;
      if (this.watching) shared.nextFrame(look);
    };
    shared.nextFrame(look);
  }

  /** Answers the update in flight if the mirror holds its answer. */
  private lookInMirror(shared: SharedAnswers): void {
    const flight = this.flight;
    const result = flight && readLevelMirror(shared.mirror, flight.ticket);
    if (result) this.answered(flight.ticket, result);
  }
}

function keep(times: number[], value: number): void {
  times.push(value);
  if (times.length > KEPT_TIMES) times.shift();
}
