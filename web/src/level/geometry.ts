// Exact geometric helpers shared by the validator, the editor and the importer.
// Coordinates are integers with |c| <= 2^20, so a difference fits in 21 bits and
// a product of two differences in 42 bits: every cross product below is exact
// in a double. Midpoints (half-integers) stay exact too.

import type { LevelDocument, Loop, Polygon, Vertex } from "./types";

/** Axis-aligned bounding box, inclusive, in map units. */
export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/**
 * Twice the signed area of triangle (a, b, c): positive when a→b→c turns
 * counter-clockwise (y up), negative clockwise, zero when collinear.
 */
export function cross(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/**
 * Twice the signed area of a loop (shoelace formula, taken relative to the
 * first vertex to keep the terms small): positive for counter-clockwise loops.
 */
export function loopArea2(vertices: readonly Vertex[], loop: Loop): number {
  const n = loop.length;
  if (n < 3) return 0;
  const ox = vertices[loop[0]].x;
  const oy = vertices[loop[0]].y;
  let sum = 0;
  for (let i = 1; i + 1 < n; i++) {
    const p = vertices[loop[i]];
    const q = vertices[loop[i + 1]];
    sum += (p.x - ox) * (q.y - oy) - (p.y - oy) * (q.x - ox);
  }
  return sum;
}

/** 1 for a counter-clockwise loop, -1 for clockwise, 0 for a degenerate one. */
export function loopOrientation(vertices: readonly Vertex[], loop: Loop): 1 | -1 | 0 {
  const area = loopArea2(vertices, loop);
  return area > 0 ? 1 : area < 0 ? -1 : 0;
}

/**
 * How two closed segments meet: "proper" when they cross at a single point
 * interior to both, "touch" when they share any other point (an endpoint on
 * the other segment, or a collinear overlap), "none" when disjoint.
 */
export type SegmentContact = "none" | "touch" | "proper";

export function segmentContact(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): SegmentContact {
  const d1 = Math.sign(cross(cx, cy, dx, dy, ax, ay));
  const d2 = Math.sign(cross(cx, cy, dx, dy, bx, by));
  const d3 = Math.sign(cross(ax, ay, bx, by, cx, cy));
  const d4 = Math.sign(cross(ax, ay, bx, by, dx, dy));
  if (d1 * d2 < 0 && d3 * d4 < 0) return "proper";
  if (d1 === 0 && onSegmentIfCollinear(cx, cy, dx, dy, ax, ay)) return "touch";
  if (d2 === 0 && onSegmentIfCollinear(cx, cy, dx, dy, bx, by)) return "touch";
  if (d3 === 0 && onSegmentIfCollinear(ax, ay, bx, by, cx, cy)) return "touch";
  if (d4 === 0 && onSegmentIfCollinear(ax, ay, bx, by, dx, dy)) return "touch";
  return "none";
}

/** Whether p, known to be collinear with a and b, lies on the closed segment a–b. */
function onSegmentIfCollinear(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  return px >= Math.min(ax, bx) && px <= Math.max(ax, bx) && py >= Math.min(ay, by) && py <= Math.max(ay, by);
}

/** Whether point p lies on the closed segment a–b. */
export function pointOnSegment(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  return cross(ax, ay, bx, by, px, py) === 0 && onSegmentIfCollinear(ax, ay, bx, by, px, py);
}

/** Where a point lies relative to a loop or polygon. */
export type PointPlace = "inside" | "outside" | "boundary";

/**
 * Even-odd crossing count of the ray from p towards +x over one loop's edges.
 * Returns -1 when p is on the boundary, else the parity (0 or 1).
 */
function loopParity(px: number, py: number, vertices: readonly Vertex[], loop: Loop): number {
  const n = loop.length;
  let parity = 0;
  for (let i = 0; i < n; i++) {
    const a = vertices[loop[i]];
    const b = vertices[loop[i + 1 === n ? 0 : i + 1]];
    const side = cross(a.x, a.y, b.x, b.y, px, py);
    if (side === 0 && onSegmentIfCollinear(a.x, a.y, b.x, b.y, px, py)) return -1;
    // Half-open rule: an upward edge counts when p is on its left, a downward
    // edge when p is on its right; each vertex is counted exactly once.
    if (a.y <= py && b.y > py && side > 0) parity ^= 1;
    else if (b.y <= py && a.y > py && side < 0) parity ^= 1;
  }
  return parity;
}

/** Where p lies relative to one loop (even-odd rule; the loop's winding does not matter). */
export function pointInLoop(px: number, py: number, vertices: readonly Vertex[], loop: Loop): PointPlace {
  const parity = loopParity(px, py, vertices, loop);
  return parity < 0 ? "boundary" : parity === 1 ? "inside" : "outside";
}

/** Where p lies relative to a polygon (outer minus holes, even-odd over all its loops). */
export function pointInPolygon(px: number, py: number, vertices: readonly Vertex[], polygon: Polygon): PointPlace {
  let parity = loopParity(px, py, vertices, polygon.outer);
  if (parity < 0) return "boundary";
  for (const hole of polygon.holes) {
    const holeParity = loopParity(px, py, vertices, hole);
    if (holeParity < 0) return "boundary";
    parity ^= holeParity;
  }
  return parity === 1 ? "inside" : "outside";
}

/** Bounding box of a loop's vertices (an empty loop gives an inverted box). */
export function loopBounds(vertices: readonly Vertex[], loop: Loop): Box {
  const box: Box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const index of loop) extendBox(box, vertices[index].x, vertices[index].y);
  return box;
}

/** Bounding box of all vertices (an empty list gives an inverted box). */
export function vertexBounds(vertices: readonly Vertex[]): Box {
  const box: Box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const v of vertices) extendBox(box, v.x, v.y);
  return box;
}

export function extendBox(box: Box, x: number, y: number): void {
  if (x < box.minX) box.minX = x;
  if (x > box.maxX) box.maxX = x;
  if (y < box.minY) box.minY = y;
  if (y > box.maxY) box.maxY = y;
}

/** Whether two closed boxes share at least one point. */
export function boxesTouch(a: Box, b: Box): boolean {
  return a.minX <= b.maxX && b.minX <= a.maxX && a.minY <= b.maxY && b.minY <= a.maxY;
}

/** Whether the interiors of two boxes overlap (sharing only a side does not count). */
export function boxesOverlap(a: Box, b: Box): boolean {
  return a.minX < b.maxX && b.minX < a.maxX && a.minY < b.maxY && b.minY < a.maxY;
}

/**
 * Where to stand `distance` units in front of an edge record (its front
 * side, on the right of a → b), and the yaw (radians from +x) that faces it:
 * where a player would press use on a Doom line.
 */
export function inFrontOfEdge(doc: LevelDocument, edge: number, distance: number): { x: number; y: number; yaw: number } {
  const a = doc.vertices[doc.edges[edge].a],
    b = doc.vertices[doc.edges[edge].b];
  const length = Math.hypot(b.x - a.x, b.y - a.y);
  const nx = (b.y - a.y) / length,
    ny = -(b.x - a.x) / length;
  return { x: (a.x + b.x) / 2 + nx * distance, y: (a.y + b.y) / 2 + ny * distance, yaw: Math.atan2(-ny, -nx) };
}
