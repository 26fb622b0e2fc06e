// The draw tool: click points to outline a sector, closing on the first
// point (or Enter); an open line whose ends are on existing geometry, ended
// with Enter or a click on its last point, splits the sectors it crosses.
// Rectangle and circle shapes are dragged out from a corner or centre.
//
// States: idle → drawing (points) → idle; idle → dragging (shape) → idle.

import { commands } from "../commands";
import type { Point } from "../doc";
import { samePoint } from "../doc";
import { snapPoint } from "../snap";
import type { Tool, ToolContext, ToolKeyEvent, ToolOverlay, ToolPointerEvent } from "./tool";

export type DrawShape = "polygon" | "rectangle" | "circle";

export class DrawTool implements Tool {
  readonly name = "draw";
  shape: DrawShape = "polygon";
  /** Sides of a drawn circle. */
  circleSegments = 16;
  private points: Point[] = [];
  /** Whether each point snapped onto existing geometry (a split line must start and end on it). */
  private onGeometry: boolean[] = [];
  private cursor: Point | undefined;
  private dragFrom: Point | undefined;

  constructor(private readonly context: ToolContext) {}

  get state(): string {
    if (this.dragFrom) return "dragging";
    return this.points.length ? "drawing" : "idle";
  }

  private snap(event: ToolPointerEvent) {
    return snapPoint(this.context.store.doc, event, this.context.snap);
  }

  /** While an outline is being drawn every press adds to it. */
  grabs(): boolean {
    return this.state !== "idle";
  }

  down(event: ToolPointerEvent): void {
    if (event.button === 2) return this.cancel();
    const hit = this.snap(event);
    const p = hit.point;
    this.cursor = p;
    if (this.shape !== "polygon") {
      this.dragFrom = p;
      return;
    }
    if (this.points.length >= 3 && samePoint(p, this.points[0])) return this.finish(true);
    if (this.points.length >= 2 && samePoint(p, this.points[this.points.length - 1])) return this.finish(false);
    this.points.push(p);
    this.onGeometry.push(hit.vertex !== undefined || hit.edge !== undefined);
  }

  move(event: ToolPointerEvent): void {
    this.cursor = this.snap(event).point;
  }

  up(event: ToolPointerEvent): void {
    if (!this.dragFrom) return;
    const from = this.dragFrom;
    const to = this.snap(event).point;
    this.dragFrom = undefined;
    if (samePoint(from, to)) return;
    const result =
      this.shape === "rectangle"
        ? this.context.store.run(commands.drawRectangle(from, to))
        : this.context.store.run(commands.drawCircle(from, Math.round(Math.hypot(to.x - from.x, to.y - from.y)), this.circleSegments));
    if (!result.ok) this.context.notify(result.message);
  }

  key(event: ToolKeyEvent): boolean {
    switch (event.key) {
      case "Enter":
        if (!this.points.length) return false;
        this.finishOpen();
        return true;
      case "Escape":
        if (!this.points.length && !this.dragFrom) return false;
        this.cancel();
        return true;
      case "Backspace":
        if (!this.points.length) return false;
        this.points.pop();
        this.onGeometry.pop();
        return true;
      default:
        return false;
    }
  }

  /** An open line from geometry to geometry is a split; anything else closes into a sector. */
  private isSplitLine(): boolean {
    return this.onGeometry[0] && this.onGeometry[this.onGeometry.length - 1];
  }

  /**
   * Enter: a line from geometry to geometry splits what it crosses; when it
   * splits nothing (say, three walls drawn beside a room), or does not start
   * and end on geometry, three or more points close into a sector.
   */
  private finishOpen(): void {
    const store = this.context.store;
    if (this.isSplitLine() && this.points.length >= 2) {
      const split = store.run(commands.splitSectorByLine(this.points));
      if (split.ok || this.points.length < 3) return this.done(split);
    }
    if (this.points.length < 3) return this.context.notify("A sector needs at least 3 points; a split line must start and end on existing vertices or edges.");
    this.done(store.run(commands.drawSector(this.points)));
  }

  private done(result: { ok: true } | { ok: false; message: string }): void {
    if (!result.ok) {
      this.context.notify(result.message);
      return;
    }
    this.points = [];
    this.onGeometry = [];
  }

  /** A click on the first point closes the outline; a click on the last point ends an open line (as Enter). */
  private finish(closed: boolean): void {
    if (!closed) return this.finishOpen();
    this.done(this.context.store.run(commands.drawSector(this.points)));
  }

  overlay(): ToolOverlay {
    if (this.dragFrom && this.cursor) return { points: [this.dragFrom], cursor: this.cursor };
    return { points: this.points.slice(), cursor: this.cursor };
  }

  cancel(): void {
    this.points = [];
    this.onGeometry = [];
    this.dragFrom = undefined;
  }
}
