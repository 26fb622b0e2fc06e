// Asks the core which sector is under the pointer, at most one request in
// flight: while one is pending only the latest position is kept, and it is
// sent when the answer returns. Answers for an older level are dropped.

import type { Point } from "../views/plan/camera";

export class HoverQuery {
  /** Last answer from the core: the sector index, or -1. */
  sector = -1;
  /** Called when an answer changes `sector`. */
  onChange: (sector: number) => void = () => {};

  private latest: Point | null = null;
  private inFlight = false;
  private generation = 0;
  private failures = 0;

  constructor(private readonly ask: (point: Point) => Promise<number>) {}

  /** The pointer moved to `point` (world coordinates), or left the view (null). */
  update(point: Point | null): void {
    this.latest = point;
    if (!point) {
      this.set(-1);
      return;
    }
    this.pump();
  }

  /** A new level was loaded: forget the answer and ask again for the current position. */
  reset(): void {
    this.refresh();
    this.set(-1);
  }

  /**
   * The level was edited: ask again for the current position, keeping the
   * answer until the new one comes (answers about the level before are
   * dropped). Clearing it would redraw the highlight and the sector's panel
   * twice for every edit.
   */
  refresh(): void {
    this.generation++;
    this.inFlight = false;
    this.pump();
  }

  private pump(): void {
    if (this.inFlight || !this.latest) return;
    const point = this.latest;
    const generation = this.generation;
    this.inFlight = true;
    this.ask(point).then(
      (sector) => this.settle(generation, point, sector),
      () => this.settle(generation, point, undefined),
    );
  }

  private settle(generation: number, point: Point, sector: number | undefined): void {
    if (generation !== this.generation) return;
    this.inFlight = false;
    if (sector !== undefined) {
      this.failures = 0;
      if (this.latest) this.set(sector);
      if (this.latest && this.latest !== point) this.pump();
    } else if (this.latest && ++this.failures < 20) {
      // A failed request (e.g. while the core restarts) is retried with the latest position.
      setTimeout(() => this.pump(), 50);
    }
  }

  private set(sector: number): void {
    if (sector === this.sector) return;
    this.sector = sector;
    this.onChange(sector);
  }
}
