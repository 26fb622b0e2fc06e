// Main-thread script time per animation frame, for the benchmark: handlers
// and drawing wrap their work in `scriptClock.time`, and each frame's total
// is kept (the last few hundred frames that had any work).
//
// A frame's work is what ran since the last frame was drawn: the messages and
// input handled before its animation-frame pass, and the pass itself. So the
// clock closes a frame in a task queued at the end of that pass, which runs
// once the browser has drawn it. (Closing in a callback of the next frame's
// pass instead ran after that pass's views had drawn, and summed two frames.)

import { requestFrame } from "./frameLoop";

const KEEP = 600;

class ScriptClock {
  private pending = 0;
  private frames: number[] = [];
  private readonly close = () => {
    if (this.pending === 0) return;
    this.frames.push(this.pending);
    if (this.frames.length > KEEP) this.frames.shift();
    this.pending = 0;
  };
  /** Last in the frame pass that had work (see frameLoop.ts: an owner asked for during a pass runs in it). */
  private readonly endOfPass = () => setTimeout(this.close, 0);

  /** Work timed inside other timed work is counted once, in the outer. */
  private depth = 0;

  time<T>(work: () => T): T {
    if (this.depth > 0) return work();
    const start = performance.now();
    this.depth++;
    try {
      return work();
    } finally {
      this.depth--;
      this.pending += performance.now() - start;
      requestFrame(this, this.endOfPass);
    }
  }

  /** Milliseconds of measured script per frame since the last call (and resets). */
  take(): number[] {
    const frames = this.frames;
    this.frames = [];
    return frames;
  }
}

export const scriptClock = new ScriptClock();
