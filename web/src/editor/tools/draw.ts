// The draw tool: click points to outline a sector, closing on the first
// point (or Enter); an open line whose ends are on existing geometry, ended
// with Enter or a click on its last point, splits the sectors it crosses.
// Rectangle and circle shapes are dragged out from a corner or centre.
//
// States: idle → drawing (points) → idle; idle → dragging (shape) → idle.

import { pointInPolygon, pointOnSegment, type LevelDocument } from "../../level";
import { commands } from "../commands";
import type { Point } from "../doc";
import { polygonLoops, samePoint } from "../doc";
import { circlePoints, rectanglePoints, type SectorProperties } from "../ops/draw";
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
    const store = this.context.store;
    const outline = this.shapeOutline(from, to);
    const properties = inheritedProperties(store.doc, outline);
    const result =
      this.shape === "rectangle"
        ? store.run(commands.drawRectangle(from, to, properties))
        : store.run(commands.drawCircle(from, Math.round(Math.hypot(to.x - from.x, to.y - from.y)), this.circleSegments, properties));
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
    this.done(store.run(commands.drawSector(this.points, inheritedProperties(store.doc, this.points))));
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
    const store = this.context.store;
    this.done(store.run(commands.drawSector(this.points, inheritedProperties(store.doc, this.points))));
  }

  /** The outline a rectangle or circle dragged from `from` to `to` makes. */
  private shapeOutline(from: Point, to: Point): Point[] {
    if (this.shape === "rectangle") return rectanglePoints(from, to);
    return circlePoints(from, Math.round(Math.hypot(to.x - from.x, to.y - from.y)), this.circleSegments);
  }

  overlay(): ToolOverlay {
    const cursor = this.cursor;
    if (this.dragFrom && cursor) {
      const from = this.dragFrom;
      const outline = samePoint(from, cursor) ? undefined : this.shapeOutline(from, cursor);
      const text =
        this.shape === "rectangle"
          ? `${Math.abs(cursor.x - from.x)} × ${Math.abs(cursor.y - from.y)}`
          : `radius ${Math.round(Math.hypot(cursor.x - from.x, cursor.y - from.y))}`;
      return { points: [from], cursor, outline, labels: [{ at: cursor, text }] };
    }
    const points = this.points.slice();
    const labels: { at: Point; text: string }[] = [];
    const last = points[points.length - 1];
    if (last && cursor && !samePoint(last, cursor)) labels.push({ at: midpoint(last, cursor), text: measure(last, cursor) });
    return { points, cursor, labels };
  }

  cancel(): void {
    this.points = [];
    this.onGeometry = [];
    this.dragFrom = undefined;
  }
}

function midpoint(a: Point, b: Point): Point {
  return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
}

/** A segment's length and direction as Doom Builder shows them: "128 · 90°" (degrees counter-clockwise from east). */
export function measure(a: Point, b: Point): string {
  const length = Math.hypot(b.x - a.x, b.y - a.y);
  const degrees = (Math.round((Math.atan2(b.y - a.y, b.x - a.x) * 180) / Math.PI) + 360) % 360;
  return `${Number.isInteger(length) ? length : length.toFixed(1)} · ${degrees}°`;
}

/**
 * The heights, light and materials a new sector takes, as Doom Builder
 * does: from the sector it is drawn against (one whose wall a point of the
 * outline lies on), else the sector it is drawn inside. Undefined (the
 * defaults) when it touches none. The part of a drawing inside a sector
 * takes that sector's properties anyway (drawSector carves it).
 */
export function inheritedProperties(doc: LevelDocument, outline: readonly Point[]): SectorProperties | undefined {
  const source = sectorAgainst(doc, outline) ?? sectorAround(doc, outline);
  if (source === undefined) return undefined;
  const { polygons: _polygons, name: _name, tag: _tag, ...properties } = doc.sectors[source];
  return properties;
}

function sectorAgainst(doc: LevelDocument, outline: readonly Point[]): number | undefined {
  const v = doc.vertices;
  for (const p of outline) {
    for (let s = 0; s < doc.sectors.length; s++) {
      for (const polygon of doc.sectors[s].polygons) {
        for (const loop of polygonLoops(polygon)) {
          for (let k = 0; k < loop.length; k++) {
            const a = v[loop[k]],
              b = v[loop[(k + 1) % loop.length]];
            if (pointOnSegment(a.x, a.y, b.x, b.y, p.x, p.y)) return s;
          }
        }
      }
    }
  }
  return undefined;
}

function sectorAround(doc: LevelDocument, outline: readonly Point[]): number | undefined {
  for (const p of outline) {
    const s = doc.sectors.findIndex((sector) => sector.polygons.some((polygon) => pointInPolygon(p.x, p.y, doc.vertices, polygon) === "inside"));
    if (s >= 0) return s;
  }
  return undefined;
}
