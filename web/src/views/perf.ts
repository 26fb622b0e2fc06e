// Main-thread script time per animation frame, for the benchmark: handlers
// and drawing wrap their work in `scriptClock.time`, and each frame's total
// is kept (the last few hundred frames that had any work).

const KEEP = 600;

class ScriptClock {
  private pending = 0;
  private scheduled = false;
  private frames: number[] = [];

  time<T>(work: () => T): T {
    const start = performance.now();
    try {
      return work();
    } finally {
      this.pending += performance.now() - start;
      this.schedule();
    }
  }

  /** Milliseconds of measured script per frame since the last call (and resets). */
  take(): number[] {
    const frames = this.frames;
    this.frames = [];
    return frames;
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    requestAnimationFrame(() => {
      // Runs before this frame's other callbacks finish; the rest lands in the next frame.
      setTimeout(() => {
        this.scheduled = false;
        this.frames.push(this.pending);
        if (this.frames.length > KEEP) this.frames.shift();
        this.pending = 0;
      }, 0);
    });
  }
}

export const scriptClock = new ScriptClock();
