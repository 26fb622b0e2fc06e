// Snapping: to the grid (sizes 1..1024, powers of two, stepped with [ and ]),
// and to geometry (the nearest vertex within a radius, else the nearest point
// on an edge, rounded to map units).

import type { LevelDocument } from "../level";
import { allLoopEdges, type Point } from "./doc";

export const GRID_SIZES = [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024] as const;
export type GridSize = (typeof GRID_SIZES)[number];

/** The point rounded to the nearest grid intersection (always whole map units). */
export function snapToGrid(p: Point, grid: number): Point {
  const g = Math.max(1, Math.round(grid));
  return { x: Math.round(p.x / g) * g + 0, y: Math.round(p.y / g) * g + 0 };
}

/** The next grid size up (`]`) or down (`[`), clamped to 1..1024. */
export function stepGrid(grid: number, direction: 1 | -1): GridSize {
  const index = GRID_SIZES.findIndex((g) => g >= grid);
  const at = index < 0 ? GRID_SIZES.length - 1 : index;
  const next = GRID_SIZES[GRID_SIZES[at] === grid ? at + direction : direction > 0 ? at : at - 1];
  return next ?? (direction > 0 ? 1024 : 1);
}

export interface GeometrySnap {
  point: Point;
  /** The vertex snapped to, if any. */
  vertex?: number;
  /** The edge snapped onto (its two vertices), if a point on an edge was chosen. */
  edge?: [number, number];
}

/** The closest point of segment a–b to p (not rounded). */
export function nearestOnSegment(a: Point, b: Point, p: Point): Point {
  const dx = b.x - a.x,
    dy = b.y - a.y;
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 : Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2));
  return { x: a.x + t * dx, y: a.y + t * dy };
}

function distance(p: Point, q: Point): number {
  return Math.hypot(p.x - q.x, p.y - q.y);
}

/**
 * Snaps to the nearest loop vertex within `radius`, else to the nearest point
 * (rounded) on a loop edge within `radius`; undefined when nothing is near.
 * A rounded point on a slanted edge may lie just off it; drawing then treats
 * it as a free point, so prefer vertices or axis-aligned edges for joins.
 */
export function snapToGeometry(doc: LevelDocument, p: Point, radius: number): GeometrySnap | undefined {
  let best: GeometrySnap | undefined;
  let bestDistance = radius;
  const edges = allLoopEdges(doc);
  for (const e of edges) {
    const v = doc.vertices[e.from];
    const d = distance(v, p);
    if (d < bestDistance || (!best && d <= bestDistance)) {
      bestDistance = d;
      best = { point: { x: v.x, y: v.y }, vertex: e.from };
    }
  }
  if (best) return best;
  bestDistance = radius;
  for (const e of edges) {
    const a = doc.vertices[e.from],
      b = doc.vertices[e.to];
    const q = nearestOnSegment(a, b, p);
    const d = distance(q, p);
    if (d <= bestDistance) {
      bestDistance = d;
      best = { point: { x: Math.round(q.x), y: Math.round(q.y) }, edge: [e.from, e.to] };
    }
  }
  return best;
}

/** Snapping settings the tools share. */
export interface SnapSettings {
  grid: number;
  /** Snap to the grid at all. */
  snapToGrid: boolean;
  /** Prefer nearby vertices and edges over the grid. */
  snapToGeometry: boolean;
  /** Radius for geometry snapping and picking, in map units (the UI converts from pixels). */
  radius: number;
}

export function defaultSnapSettings(): SnapSettings {
  return { grid: 32, snapToGrid: true, snapToGeometry: true, radius: 8 };
}

/** A pointer position snapped by the settings: geometry first, then grid, else rounded. */
export function snapPoint(doc: LevelDocument, p: Point, settings: SnapSettings): GeometrySnap {
  if (settings.snapToGeometry) {
    const hit = snapToGeometry(doc, p, settings.radius);
    if (hit) return hit;
  }
  return { point: settings.snapToGrid ? snapToGrid(p, settings.grid) : { x: Math.round(p.x), y: Math.round(p.y) } };
}
