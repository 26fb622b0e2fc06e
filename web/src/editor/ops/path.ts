// Turning clicked points into a path of vertex indices that joins the
// existing geometry: points on vertices reuse them, points on edges split
// them, existing vertices the path runs through are inserted, and crossings
// with existing edges get vertices first (insertCrossings); joinPath refuses
// a path that still crosses an edge away from a vertex.

import { MAX_COORDINATE, cross, edgeKey, pointInPolygon, sectorLabel, segmentContact, type LevelDocument } from "../../level";
import { allLoopEdges, dedupeClosed, place, samePoint, splitEdgeAt, usedVertices, vertexAt, vertexFor, verticesAlong, type Point } from "../doc";
import { Refusal } from "../result";

/** Refuses points that are not integers within the coordinate limit. */
export function checkPoints(points: readonly Point[]): void {
  for (const p of points) {
    if (!Number.isInteger(p.x) || !Number.isInteger(p.y)) throw new Refusal(`The point ${place(p)} is not on whole map units; snap it to the grid first.`);
    if (Math.abs(p.x) > MAX_COORDINATE || Math.abs(p.y) > MAX_COORDINATE)
      throw new Refusal(`The point ${place(p)} is outside the map (coordinates up to ±${MAX_COORDINATE}).`);
  }
}

/** Refuses a path of points that touches or crosses itself. */
export function checkSimple(points: readonly Point[], closed: boolean): void {
  const n = points.length;
  const segments = closed ? n : n - 1;
  for (let i = 0; i < segments; i++) {
    const a = points[i],
      b = points[(i + 1) % n];
    for (let j = i + 1; j < segments; j++) {
      const c = points[j],
        d = points[(j + 1) % n];
      const adjacent = j === i + 1 || (closed && i === 0 && j === n - 1);
      if (adjacent) {
        // Adjacent segments share a point; they are bad only when folding back.
        const [p, q, r] = j === i + 1 ? [a, b, d] : [c, a, b];
        if (cross(p.x, p.y, q.x, q.y, r.x, r.y) === 0 && (p.x - q.x) * (r.x - q.x) + (p.y - q.y) * (r.y - q.y) > 0) {
          throw new Refusal(`The drawing folds back on itself at ${place(q)}; a sector's outline must not retrace a line.`);
        }
        continue;
      }
      if (segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y) !== "none") {
        throw new Refusal(
          `The drawing crosses itself (segment ${place(a)}–${place(b)} meets ${place(c)}–${place(d)}); draw an outline that does not cross itself.`,
        );
      }
    }
  }
}

/**
 * Adds the path's vertices to `work` (reusing and splitting as needed) and
 * returns the full vertex path, with every existing vertex the path runs
 * through inserted. Refuses a path crossing an existing edge between vertices.
 */
export function joinPath(work: LevelDocument, points: readonly Point[], closed: boolean): number[] {
  const indices = points.map((p) => vertexFor(work, p));
  const used = usedVertices(work);
  const path: number[] = [];
  const n = indices.length;
  const segments = closed ? n : n - 1;
  for (let i = 0; i < n; i++) {
    path.push(indices[i]);
    if (i < segments) path.push(...verticesAlong(work, indices[i], indices[(i + 1) % n], used));
  }
  if (new Set(path).size !== path.length) throw new Refusal("The drawing passes through the same vertex twice; draw an outline that does not touch itself.");
  const existing = allLoopEdges(work);
  const pairs = new Set(existing.map((e) => edgeKey(e.from, e.to)));
  const m = path.length;
  for (let i = 0; i < (closed ? m : m - 1); i++) {
    const u = path[i],
      v = path[(i + 1) % m];
    if (pairs.has(edgeKey(u, v))) continue;
    const a = work.vertices[u],
      b = work.vertices[v];
    for (const e of existing) {
      const c = work.vertices[e.from],
        d = work.vertices[e.to];
      if (segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y) === "proper") {
        throw new Refusal(
          `The line ${place(a)}–${place(b)} crosses the edge between vertices ${e.from} ${place(c)} and ${e.to} ${place(d)} of ${sectorLabel(work.sectors, e.sector, false)}; ` +
            `end lines on vertices or edges instead of crossing them.`,
        );
      }
    }
  }
  return path;
}

/**
 * The points with a vertex added to `work` wherever a segment properly
 * crosses an existing loop edge, and that edge split there (in every loop
 * using it), so the drawing can join the geometry it runs across. The exact
 * crossing (a rational point) is used when it falls on whole map units, else
 * it is rounded to the nearest: the crossed edge then bends by under a unit,
 * and the store's validation refuses the result if that breaks anything.
 * `closed` also treats the segment from the last point back to the first.
 */
export function insertCrossings(work: LevelDocument, points: readonly Point[], closed: boolean): Point[] {
  const result: Point[] = [];
  const n = points.length;
  for (let i = 0; i < n; i++) {
    const a = points[i];
    result.push(a);
    if (i + 1 === n && !closed) break;
    const b = points[(i + 1) % n];
    const found: { p: Point; t: number; from: number; to: number }[] = [];
    const seen = new Set<number>();
    for (const e of allLoopEdges(work)) {
      const key = edgeKey(e.from, e.to);
      if (seen.has(key)) continue;
      const c = work.vertices[e.from],
        d = work.vertices[e.to];
      if (segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y) !== "proper") continue;
      seen.add(key);
      found.push({ ...roundedCrossing(a, b, c, d), from: e.from, to: e.to });
    }
    found.sort((p, q) => p.t - q.t);
    for (const f of found) {
      if (samePoint(f.p, a) || samePoint(f.p, b)) continue;
      if (vertexAt(work, f.p.x, f.p.y) < 0) {
        work.vertices.push({ x: f.p.x, y: f.p.y });
        splitEdgeAt(work, f.from, f.to, work.vertices.length - 1);
      }
      if (!samePoint(result[result.length - 1], f.p)) result.push(f.p);
    }
  }
  return result;
}

/** Where segments a–b and c–d cross (known to cross properly), rounded to map units, and how far along a–b (0..1). Exact with BigInt. */
function roundedCrossing(a: Point, b: Point, c: Point, d: Point): { p: Point; t: number } {
  const d1 = BigInt(cross(c.x, c.y, d.x, d.y, a.x, a.y));
  const d2 = BigInt(cross(c.x, c.y, d.x, d.y, b.x, b.y));
  const denominator = d1 - d2;
  const nx = BigInt(a.x) * denominator + d1 * BigInt(b.x - a.x);
  const ny = BigInt(a.y) * denominator + d1 * BigInt(b.y - a.y);
  return { p: { x: roundQuotient(nx, denominator), y: roundQuotient(ny, denominator) }, t: Number(d1) / Number(denominator) };
}

/** n / d rounded to the nearest integer (halves away from zero), exactly. */
function roundQuotient(n: bigint, d: bigint): number {
  if (d < 0n) {
    n = -n;
    d = -d;
  }
  const q = n >= 0n ? (2n * n + d) / (2n * d) : -((-2n * n + d) / (2n * d));
  return Number(q);
}

/** The sector polygon whose interior strictly contains p, or undefined. */
export function polygonContaining(doc: LevelDocument, x: number, y: number): { sector: number; polygon: number } | undefined {
  for (let s = 0; s < doc.sectors.length; s++) {
    const polygons = doc.sectors[s].polygons;
    for (let p = 0; p < polygons.length; p++) {
      if (pointInPolygon(x, y, doc.vertices, polygons[p]) === "inside") return { sector: s, polygon: p };
    }
  }
  return undefined;
}

/** Drops repeated consecutive points (and a closing repeat of the first). */
export function cleanPoints(points: readonly Point[], closed: boolean): Point[] {
  const copy = points.map((p) => ({ x: p.x, y: p.y }));
  if (closed) return dedupeClosed(copy, samePoint);
  return copy.filter((p, i) => i === 0 || !samePoint(p, copy[i - 1]));
}
