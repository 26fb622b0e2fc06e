// Merging vertices, as Doom Builder does when a dragged vertex is dropped on
// another: every loop that used the merged-away vertex uses the survivor.
// Edges that shrink to zero length disappear, edges that now join the same
// two vertices become one (two sectors' walls laid together become a
// portal), a polygon that pinches at the merged vertex is re-traced into
// simple loops, and a loop left with no area is removed (its polygon, and a
// sector left with no polygon, with it). The store refuses a result that
// still breaks the geometry (an edge walked twice the same way, a crossing).

import { edgeKey, loopArea2, type Edge, type LevelDocument, type Loop, type Polygon } from "../../level";
import { compact, place, polygonLoops, vertexAt, workingCopy } from "../doc";
import { edgeIndexOf } from "../edgeIndex";
import { loopInside, polygonHalfEdges, traceFaces, type HalfEdge } from "../faces";
import { attempt, Refusal, success, type OpResult } from "../result";
import { moveVertices } from "./move";

/**
 * Merges each vertex `from` into `into` (a map from → into; chains are
 * followed). The survivors keep their positions; merged vertices should sit
 * at their survivor's place (a move first puts them there). Selects the
 * survivors.
 */
export function mergeVertices(doc: LevelDocument, merges: ReadonlyMap<number, number>): OpResult {
  return attempt(() => {
    for (const [from, into] of merges) {
      if (!doc.vertices[from] || !doc.vertices[into]) throw new Refusal(`There is no vertex ${doc.vertices[from] ? into : from}.`);
    }
    const survivor = (v: number) => {
      for (let guard = 0; merges.has(v) && guard <= merges.size; guard++) v = merges.get(v)!;
      return v;
    };
    if (![...merges].some(([from]) => survivor(from) !== from)) return success(doc);
    const work = workingCopy(doc);
    const touches = (polygon: Polygon) => polygonLoops(polygon).some((loop) => loop.some((v) => merges.has(v)));
    work.sectors = work.sectors
      .map((sector) =>
        sector.polygons.some(touches)
          ? { ...sector, polygons: sector.polygons.flatMap((polygon) => (touches(polygon) ? retrace(work, polygon, survivor) : [polygon])) }
          : sector,
      )
      .filter((sector) => sector.polygons.length > 0);
    work.edges = mergeEdgeRecords(work.edges, survivor);
    const survivors = [...new Set([...merges.keys()].map(survivor))].map((v) => doc.vertices[v]);
    const result = compact(work);
    return success(result, { vertices: survivors.map((p) => vertexAt(result, p.x, p.y)).filter((v) => v >= 0), sectors: [] });
  });
}

/**
 * A polygon's loops after merging, re-traced: zero-length edges dropped, a
 * back-and-forth pair within the polygon (a fold of zero width) cancelled,
 * pinched loops cut into simple ones, loops without area dropped.
 */
function retrace(work: LevelDocument, polygon: Polygon, survivor: (v: number) => number): Polygon[] {
  const mapped: HalfEdge[] = [];
  for (const [a, b] of polygonHalfEdges(polygon)) {
    const u = survivor(a),
      v = survivor(b);
    if (u !== v) mapped.push([u, v]);
  }
  const directed = new Map<string, number>();
  for (const [u, v] of mapped) directed.set(`${u}>${v}`, (directed.get(`${u}>${v}`) ?? 0) + 1);
  const kept = mapped.filter(([u, v]) => !directed.has(`${v}>${u}`));
  for (const [u, v] of kept) {
    if ((directed.get(`${u}>${v}`) ?? 0) > 1) {
      throw new Refusal(
        `The merge would make one sector run twice along the edge ${place(work.vertices[u])}–${place(work.vertices[v])}; move the vertex somewhere else.`,
      );
    }
  }
  if (!kept.length) return [];
  let traced: Loop[];
  try {
    traced = traceFaces(work.vertices, kept);
  } catch (error) {
    if (!(error instanceof Refusal)) throw error;
    const at = work.vertices[kept[0][0]];
    throw new Refusal(`The merge would tangle the edges of the sector around ${place(at)} (they would cross or overlap); move the vertex somewhere else.`);
  }
  const loops = traced.filter((loop) => loop.length >= 3 && loopArea2(work.vertices, loop) !== 0);
  return assemble(work, loops);
}

/** Counter-clockwise loops are outer loops; each clockwise loop goes to the smallest outer loop around it (refused when none is: the merge turned a loop inside out). */
function assemble(work: LevelDocument, loops: Loop[]): Polygon[] {
  const outers = loops
    .filter((loop) => loopArea2(work.vertices, loop) > 0)
    .map((loop) => ({ loop, area: loopArea2(work.vertices, loop), holes: [] as Loop[] }));
  for (const hole of loops.filter((loop) => loopArea2(work.vertices, loop) < 0)) {
    let best: (typeof outers)[number] | undefined;
    for (const outer of outers) if ((!best || outer.area < best.area) && loopInside(work.vertices, hole, outer.loop)) best = outer;
    if (!best) throw new Refusal(`The merge would turn the loop through ${place(work.vertices[hole[0]])} inside out; move the vertex somewhere else.`);
    best.holes.push(hole);
  }
  return outers.map(({ loop, holes }) => ({ outer: loop, holes }));
}

/**
 * Pairs each of `candidates` (vertices moved from `start` to make `doc`)
 * with a vertex at its new place that did not move.
 * Vertices on no loop are not merge targets.
 */
export function coincidentVertices(start: LevelDocument, doc: LevelDocument, candidates: Iterable<number>): Map<number, number> {
  const moving = new Set(candidates);
  // Vertices that did not move are where the start document has them, so its (cached) index finds them.
  const index = edgeIndexOf(start);
  const merges = new Map<number, number>();
  for (const v of moving) {
    const p = doc.vertices[v];
    if (!p) continue;
    const target = index.verticesAt(p.x, p.y).find((u) => u !== v && !moving.has(u) && index.incident(u).length > 0);
    if (target !== undefined) merges.set(v, target);
  }
  return merges;
}

/**
 * Moves vertices by (dx, dy), then merges every moved vertex that lands
 * exactly on another vertex into it (a drag dropped on a vertex).
 */
export function moveAndMerge(doc: LevelDocument, vertices: Iterable<number>, dx: number, dy: number): OpResult {
  const list = [...new Set(vertices)];
  const moved = moveVertices(doc, list, dx, dy);
  if (!moved.ok) return moved;
  const merges = coincidentVertices(doc, moved.doc, list);
  if (!merges.size) return moved;
  return mergeVertices(moved.doc, merges);
}

/**
 * Edge records with their ends merged: records that shrink to nothing go;
 * two records for one pair become one, the first's properties winning and
 * the second filling the sides the first lacks (a wall laid against another
 * becomes a portal with both walls' textures).
 */
function mergeEdgeRecords(edges: readonly Edge[], survivor: (v: number) => number): Edge[] {
  const byPair = new Map<number, number>();
  const result: Edge[] = [];
  for (const edge of edges) {
    const a = survivor(edge.a),
      b = survivor(edge.b);
    if (a === b) continue;
    const moved = a === edge.a && b === edge.b ? edge : { ...edge, a, b };
    const key = edgeKey(a, b);
    const at = byPair.get(key);
    if (at === undefined) {
      byPair.set(key, result.length);
      result.push(moved);
      continue;
    }
    const first = result[at];
    const same = first.a === a;
    const front = first.front ?? (same ? moved.front : moved.back);
    const back = first.back ?? (same ? moved.back : moved.front);
    result[at] = { ...first, ...(front ? { front } : {}), ...(back ? { back } : {}) };
  }
  return result;
}
