// Turning clicked points into a path of vertex indices that joins the
// existing geometry: points on vertices reuse them, points on edges split
// them, existing vertices the path runs through are inserted, and a path that
// crosses an existing edge away from a vertex is refused.

import { MAX_COORDINATE, cross, edgeKey, pointInPolygon, segmentContact, type LevelDocument } from "../../level";
import { allLoopEdges, dedupeClosed, place, samePoint, usedVertices, vertexFor, verticesAlong, type Point } from "../doc";
import { Refusal } from "../result";

/** Refuses points that are not integers within the coordinate limit. */
export function checkPoints(points: readonly Point[]): void {
  for (const p of points) {
    if (!Number.isInteger(p.x) || !Number.isInteger(p.y)) throw new Refusal(`The point ${place(p)} is not on whole map units; snap it to the grid first.`);
    if (Math.abs(p.x) > MAX_COORDINATE || Math.abs(p.y) > MAX_COORDINATE) throw new Refusal(`The point ${place(p)} is outside the map (coordinates up to ±${MAX_COORDINATE}).`);
  }
}

/** Refuses a path of points that touches or crosses itself. */
export function checkSimple(points: readonly Point[], closed: boolean): void {
  const n = points.length;
  const segments = closed ? n : n - 1;
  for (let i = 0; i < segments; i++) {
    const a = points[i], b = points[(i + 1) % n];
    for (let j = i + 1; j < segments; j++) {
      const c = points[j], d = points[(j + 1) % n];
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
        throw new Refusal(`The drawing crosses itself (segment ${place(a)}–${place(b)} meets ${place(c)}–${place(d)}); draw an outline that does not cross itself.`);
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
    const u = path[i], v = path[(i + 1) % m];
    if (pairs.has(edgeKey(u, v))) continue;
    const a = work.vertices[u], b = work.vertices[v];
    for (const e of existing) {
      const c = work.vertices[e.from], d = work.vertices[e.to];
      if (segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y) === "proper") {
        throw new Refusal(
          `The line ${place(a)}–${place(b)} crosses the edge between vertices ${e.from} ${place(c)} and ${e.to} ${place(d)} of sector ${e.sector}; ` +
            `end lines on vertices or edges instead of crossing them.`,
        );
      }
    }
  }
  return path;
}

/**
 * The points with every point where a segment properly crosses an existing
 * loop edge inserted, when that point is on whole map units (a split line
 * may run across walls and portals); a crossing between map units is refused.
 */
export function withCrossings(doc: LevelDocument, points: readonly Point[]): Point[] {
  const existing = allLoopEdges(doc);
  const result: Point[] = [];
  for (let i = 0; i < points.length; i++) {
    const a = points[i];
    result.push(a);
    if (i + 1 === points.length) break;
    const b = points[i + 1];
    const found: { p: Point; t: number }[] = [];
    for (const e of existing) {
      const c = doc.vertices[e.from], d = doc.vertices[e.to];
      if (segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y) !== "proper") continue;
      const p = integerCrossing(a, b, c, d);
      if (!p) {
        throw new Refusal(
          `The line ${place(a)}–${place(b)} crosses the edge ${place(c)}–${place(d)} between whole map units; ` +
            `move the line so it crosses at a grid point, or end it on the edge.`,
        );
      }
      if (!found.some((f) => samePoint(f.p, p))) found.push({ p, t: Math.abs(p.x - a.x) + Math.abs(p.y - a.y) });
    }
    found.sort((p, q) => p.t - q.t);
    for (const f of found) result.push(f.p);
  }
  return result;
}

/** Where segments a–b and c–d cross (known to cross properly), if on whole map units; exact with BigInt. */
function integerCrossing(a: Point, b: Point, c: Point, d: Point): Point | undefined {
  const d1 = BigInt(cross(c.x, c.y, d.x, d.y, a.x, a.y));
  const d2 = BigInt(cross(c.x, c.y, d.x, d.y, b.x, b.y));
  const denominator = d1 - d2;
  const nx = BigInt(a.x) * denominator + d1 * BigInt(b.x - a.x);
  const ny = BigInt(a.y) * denominator + d1 * BigInt(b.y - a.y);
  if (nx % denominator !== 0n || ny % denominator !== 0n) return undefined;
  return { x: Number(nx / denominator), y: Number(ny / denominator) };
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
