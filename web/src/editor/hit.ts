// Hit testing in world coordinates: what is under the pointer, and what lies
// in a selection box, per kind. Radii are in map units (the UI converts from pixels).

import { pointInPolygon, type Box, type LevelDocument } from "../level";
import { allLoopEdges, usedVertices, type Point } from "./doc";
import type { EdgePair } from "./selection";
import { nearestOnSegment } from "./snap";

export function pickVertex(doc: LevelDocument, p: Point, radius: number): number {
  const used = usedVertices(doc);
  let best = -1,
    bestDistance = radius;
  doc.vertices.forEach((v, i) => {
    const d = Math.hypot(v.x - p.x, v.y - p.y);
    if (used[i] && (d < bestDistance || (best < 0 && d === bestDistance))) {
      best = i;
      bestDistance = d;
    }
  });
  return best;
}

export function pickEdge(doc: LevelDocument, p: Point, radius: number): EdgePair | undefined {
  let best: EdgePair | undefined,
    bestDistance = radius;
  for (const e of allLoopEdges(doc)) {
    const q = nearestOnSegment(doc.vertices[e.from], doc.vertices[e.to], p);
    const d = Math.hypot(q.x - p.x, q.y - p.y);
    if (d < bestDistance || (!best && d === bestDistance)) {
      best = [e.from, e.to];
      bestDistance = d;
    }
  }
  return best;
}

/** The sector whose floor is under p (sectors do not overlap, so at most one is strictly inside), or -1. */
export function pickSector(doc: LevelDocument, p: Point): number {
  return doc.sectors.findIndex((sector) => sector.polygons.some((polygon) => pointInPolygon(p.x, p.y, doc.vertices, polygon) === "inside"));
}

export function pickThing(doc: LevelDocument, p: Point, radius: number): number {
  let best = -1,
    bestDistance = radius;
  doc.things.forEach((t, i) => {
    const d = Math.hypot(t.x - p.x, t.y - p.y);
    if (d < bestDistance || (best < 0 && d === bestDistance)) {
      best = i;
      bestDistance = d;
    }
  });
  return best;
}

export function boxFrom(p: Point, q: Point): Box {
  return { minX: Math.min(p.x, q.x), minY: Math.min(p.y, q.y), maxX: Math.max(p.x, q.x), maxY: Math.max(p.y, q.y) };
}

const inBox = (box: Box, p: Point) => p.x >= box.minX && p.x <= box.maxX && p.y >= box.minY && p.y <= box.maxY;

export function verticesInBox(doc: LevelDocument, box: Box): number[] {
  const used = usedVertices(doc);
  return doc.vertices.flatMap((v, i) => (used[i] && inBox(box, v) ? [i] : []));
}

/** Edges with both ends in the box, each once. */
export function edgesInBox(doc: LevelDocument, box: Box): EdgePair[] {
  const seen = new Set<string>();
  const result: EdgePair[] = [];
  for (const e of allLoopEdges(doc)) {
    const key = e.from < e.to ? `${e.from}-${e.to}` : `${e.to}-${e.from}`;
    if (seen.has(key) || !inBox(box, doc.vertices[e.from]) || !inBox(box, doc.vertices[e.to])) continue;
    seen.add(key);
    result.push([e.from, e.to]);
  }
  return result;
}

/** Sectors with every vertex in the box. */
export function sectorsInBox(doc: LevelDocument, box: Box): number[] {
  return doc.sectors.flatMap((sector, s) => (sector.polygons.every((p) => p.outer.every((v) => inBox(box, doc.vertices[v]))) ? [s] : []));
}

export function thingsInBox(doc: LevelDocument, box: Box): number[] {
  return doc.things.flatMap((t, i) => (inBox(box, t) ? [i] : []));
}
