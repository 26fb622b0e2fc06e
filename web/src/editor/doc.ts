// Helpers that ops share: a working copy of a document (new arrays, unchanged
// elements shared), finding and adding vertices, splitting edges in every loop
// that uses them, loop-edge lookup, and compaction (dropping orphaned vertices
// and edge records, reindexing).

import { edgeKey, pointOnSegment, type Edge, type LevelDocument, type Loop, type Polygon, type Sector, type Vertex } from "../level";
import { Refusal } from "./result";

export interface Point {
  x: number;
  y: number;
}

/** A copy with fresh top-level arrays; elements are shared until replaced. */
export function workingCopy(doc: LevelDocument): LevelDocument {
  return { ...doc, vertices: doc.vertices.slice(), edges: doc.edges.slice(), sectors: doc.sectors.slice(), things: doc.things.slice() };
}

/** All loops of a polygon, outer first. */
export function polygonLoops(polygon: Polygon): Loop[] {
  return [polygon.outer, ...polygon.holes];
}

/** Calls `visit` for every loop of every sector. */
export function forEachLoop(doc: LevelDocument, visit: (loop: Loop, sector: number, polygon: number, hole: number) => void): void {
  doc.sectors.forEach((sector, s) =>
    sector.polygons.forEach((polygon, p) => {
      visit(polygon.outer, s, p, -1);
      polygon.holes.forEach((hole, h) => visit(hole, s, p, h));
    }),
  );
}

/** A sector with every loop passed through `map` (a new object only if some loop changed). */
export function mapSectorLoops(sector: Sector, map: (loop: Loop) => Loop): Sector {
  let changed = false;
  const polygons = sector.polygons.map((polygon) => {
    const outer = map(polygon.outer);
    const holes = polygon.holes.map((hole) => {
      const next = map(hole);
      if (next !== hole) changed = true;
      return next;
    });
    if (outer !== polygon.outer) changed = true;
    return outer === polygon.outer && holes.every((h, i) => h === polygon.holes[i]) ? polygon : { outer, holes };
  });
  return changed ? { ...sector, polygons } : sector;
}

/** The index of a vertex at (x, y), or -1. */
export function vertexAt(doc: LevelDocument, x: number, y: number): number {
  return doc.vertices.findIndex((v) => v.x === x && v.y === y);
}

/** Which vertices lie on some sector loop. */
export function usedVertices(doc: LevelDocument): Uint8Array {
  const used = new Uint8Array(doc.vertices.length);
  forEachLoop(doc, (loop) => loop.forEach((v) => (used[v] = 1)));
  return used;
}

/** One directed loop edge. */
export interface LoopEdgeRef {
  from: number;
  to: number;
  sector: number;
  polygon: number;
  hole: number;
}

/** Every directed loop edge of the document. */
export function allLoopEdges(doc: LevelDocument): LoopEdgeRef[] {
  const result: LoopEdgeRef[] = [];
  forEachLoop(doc, (loop, sector, polygon, hole) => {
    for (let k = 0; k < loop.length; k++) result.push({ from: loop[k], to: loop[(k + 1) % loop.length], sector, polygon, hole });
  });
  return result;
}

/** Loop edges grouped by unordered vertex pair. */
export function loopEdgesByPair(doc: LevelDocument): Map<number, LoopEdgeRef[]> {
  const map = new Map<number, LoopEdgeRef[]>();
  for (const ref of allLoopEdges(doc)) {
    const key = edgeKey(ref.from, ref.to);
    const list = map.get(key);
    if (list) list.push(ref);
    else map.set(key, [ref]);
  }
  return map;
}

/**
 * Inserts vertex `v` between `a` and `b` in every loop where they are
 * adjacent, and splits the edge record a–b (if any) into a–v and v–b with the
 * same properties and direction. Mutates the working copy `work`.
 */
export function splitEdgeAt(work: LevelDocument, a: number, b: number, v: number): void {
  work.sectors = work.sectors.map((sector) =>
    mapSectorLoops(sector, (loop) => {
      const n = loop.length;
      for (let k = 0; k < n; k++) {
        const p = loop[k],
          q = loop[(k + 1) % n];
        if ((p === a && q === b) || (p === b && q === a)) {
          const next = loop.slice();
          next.splice(k + 1, 0, v);
          return next;
        }
      }
      return loop;
    }),
  );
  const recordIndex = work.edges.findIndex((e) => (e.a === a && e.b === b) || (e.a === b && e.b === a));
  if (recordIndex >= 0) {
    const record = work.edges[recordIndex];
    const first: Edge = { ...record, b: v };
    const second: Edge = { ...record, a: v };
    work.edges.splice(recordIndex, 1, first, second);
  }
}

/**
 * The index of a vertex at `p`, reusing one that is there, else adding one
 * and splitting any loop edge whose interior `p` lies on. Mutates `work`.
 */
export function vertexFor(work: LevelDocument, p: Point): number {
  const existing = vertexAt(work, p.x, p.y);
  if (existing >= 0) return existing;
  const v = work.vertices.length;
  work.vertices.push({ x: p.x, y: p.y });
  const seen = new Set<number>();
  for (const ref of allLoopEdges(work)) {
    const key = edgeKey(ref.from, ref.to);
    if (seen.has(key)) continue;
    const a = work.vertices[ref.from],
      b = work.vertices[ref.to];
    if (pointOnSegment(a.x, a.y, b.x, b.y, p.x, p.y)) {
      seen.add(key);
      splitEdgeAt(work, ref.from, ref.to, v);
    }
  }
  return v;
}

/**
 * The path u→v with every loop vertex lying strictly inside the segment
 * inserted in order (so a new edge running along existing edges reuses their
 * vertices). Returns the intermediate vertices only.
 */
export function verticesAlong(work: LevelDocument, u: number, v: number, used = usedVertices(work)): number[] {
  const a = work.vertices[u],
    b = work.vertices[v];
  const found: { index: number; t: number }[] = [];
  work.vertices.forEach((p, index) => {
    if (!used[index] || index === u || index === v) return;
    if ((p.x === a.x && p.y === a.y) || (p.x === b.x && p.y === b.y)) return;
    if (!pointOnSegment(a.x, a.y, b.x, b.y, p.x, p.y)) return;
    found.push({ index, t: Math.abs(p.x - a.x) + Math.abs(p.y - a.y) });
  });
  return found.sort((p, q) => p.t - q.t).map((f) => f.index);
}

/** Removes consecutive repeats (and a repeat of the first point at the end). */
export function dedupeClosed<T>(items: T[], same: (p: T, q: T) => boolean): T[] {
  const out: T[] = [];
  for (const item of items) if (!out.length || !same(out[out.length - 1], item)) out.push(item);
  while (out.length > 1 && same(out[0], out[out.length - 1])) out.pop();
  return out;
}

export function samePoint(p: Point, q: Point): boolean {
  return p.x === q.x && p.y === q.y;
}

/**
 * Drops vertices no loop uses and edge records no loop edge matches (or that
 * repeat a pair), renumbering vertex indices everywhere. Returns `work`.
 */
export function compact(work: LevelDocument): LevelDocument {
  const used = usedVertices(work);
  const remap = new Int32Array(work.vertices.length).fill(-1);
  const vertices: Vertex[] = [];
  work.vertices.forEach((v, i) => {
    if (used[i]) {
      remap[i] = vertices.length;
      vertices.push(v);
    }
  });
  const pairs = new Set<number>();
  forEachLoop(work, (loop) => loop.forEach((v, k) => pairs.add(edgeKey(v, loop[(k + 1) % loop.length]))));
  const seen = new Set<number>();
  const edges: Edge[] = [];
  for (const edge of work.edges) {
    const key = edgeKey(edge.a, edge.b);
    if (!pairs.has(key) || seen.has(key)) continue;
    seen.add(key);
    edges.push(remap[edge.a] === edge.a && remap[edge.b] === edge.b ? edge : { ...edge, a: remap[edge.a], b: remap[edge.b] });
  }
  const identity = vertices.length === work.vertices.length;
  work.vertices = identity ? work.vertices : vertices;
  work.edges = edges;
  if (!identity) work.sectors = work.sectors.map((sector) => mapSectorLoops(sector, (loop) => loop.map((v) => remap[v])));
  return work;
}

/** The vertex indices used by the given sectors. */
export function sectorVertices(doc: LevelDocument, sectors: Iterable<number>): Set<number> {
  const result = new Set<number>();
  for (const s of sectors) {
    const sector = doc.sectors[s];
    if (!sector) throw new Refusal(`There is no sector ${s}.`);
    for (const polygon of sector.polygons) for (const loop of polygonLoops(polygon)) loop.forEach((v) => result.add(v));
  }
  return result;
}

/** A short description of a point for messages: "(12, -40)". */
export function place(p: Point): string {
  return `(${p.x}, ${p.y})`;
}

/** Default properties of a sector the editor creates from scratch. */
export const DEFAULT_SECTOR: Omit<Sector, "polygons"> = {
  floor: 0,
  ceiling: 128,
  light: 192,
  floorMaterial: "#5a5a5a",
  ceilingMaterial: "#303030",
};

/** The properties of `sector` without its geometry, to give a piece split off it. */
export function sectorProperties(sector: Sector): Omit<Sector, "polygons"> {
  const { polygons: _polygons, ...rest } = sector;
  return rest;
}
