// Rebuilding polygons from directed edges. Splitting, carving and merging all
// come down to: collect the half-edges that bound the result (interior on the
// left), trace the faces they enclose, and sort the faces into outer loops
// (counter-clockwise) and holes (clockwise, each given to the smallest outer
// loop around it).

import { loopArea2, pointInLoop, type Loop, type Polygon, type Vertex } from "../level";
import { Refusal } from "./result";

/** A directed edge from → to, with the region it bounds on its left. */
export type HalfEdge = readonly [number, number];

/**
 * Traces the closed walks of `halfEdges`: from each half-edge u→v, the next is
 * the one leaving v that comes first turning clockwise from v→u, which keeps
 * the region on the left. Walks that visit a vertex twice are cut there, so a
 * hole touching its outer loop at one vertex stays a separate loop.
 */
export function traceFaces(vertices: readonly Vertex[], halfEdges: readonly HalfEdge[]): Loop[] {
  const outgoing = new Map<number, number[]>();
  halfEdges.forEach(([from], i) => {
    const list = outgoing.get(from);
    if (list) list.push(i);
    else outgoing.set(from, [i]);
  });
  const used = new Uint8Array(halfEdges.length);
  const faces: Loop[] = [];
  for (let start = 0; start < halfEdges.length; start++) {
    if (used[start]) continue;
    const walk: number[] = [];
    let e = start;
    for (let guard = 0; guard <= halfEdges.length; guard++) {
      used[e] = 1;
      walk.push(halfEdges[e][0]);
      const next = nextHalfEdge(vertices, halfEdges, outgoing, e);
      if (next < 0) throw new Refusal(`The edges at vertex ${halfEdges[e][1]} do not close into a loop.`);
      if (next === start) break;
      if (used[next]) throw new Refusal(`The edges at vertex ${halfEdges[next][0]} do not form simple loops.`);
      e = next;
    }
    faces.push(...cutPinches(walk));
  }
  return faces;
}

function nextHalfEdge(vertices: readonly Vertex[], halfEdges: readonly HalfEdge[], outgoing: Map<number, number[]>, e: number): number {
  const [u, v] = halfEdges[e];
  const pv = vertices[v],
    pu = vertices[u];
  const dx = pu.x - pv.x,
    dy = pu.y - pv.y;
  let best = -1,
    bestAngle = Infinity;
  for (const candidate of outgoing.get(v) ?? []) {
    const w = vertices[halfEdges[candidate][1]];
    const wx = w.x - pv.x,
      wy = w.y - pv.y;
    // Clockwise angle from d to w, in (0, 2π]: going straight back comes last.
    let angle = Math.atan2(wx * dy - wy * dx, wx * dx + wy * dy);
    if (angle <= 0) angle += 2 * Math.PI;
    if (angle < bestAngle) {
      bestAngle = angle;
      best = candidate;
    }
  }
  return best;
}

/** Splits a closed walk that passes a vertex more than once into simple loops. */
function cutPinches(walk: number[]): Loop[] {
  const loops: Loop[] = [];
  const stack: number[] = [];
  const position = new Map<number, number>();
  for (const v of walk) {
    const at = position.get(v);
    if (at !== undefined) {
      const piece = stack.splice(at);
      for (const p of piece) position.delete(p);
      loops.push(piece);
    }
    position.set(v, stack.length);
    stack.push(v);
  }
  if (stack.length) loops.push(stack);
  return loops;
}

/**
 * Sorts traced loops into polygons: counter-clockwise loops are outer loops,
 * clockwise loops holes of the smallest outer loop containing them. Refuses
 * degenerate loops (a cut that leads nowhere) and holes that fit no outer loop.
 */
export function assemblePolygons(vertices: readonly Vertex[], loops: readonly Loop[]): Polygon[] {
  const outers: { loop: Loop; area: number; holes: Loop[] }[] = [];
  const holes: Loop[] = [];
  for (const loop of loops) {
    const area = loopArea2(vertices, loop);
    if (loop.length < 3 || area === 0) {
      throw new Refusal(
        `The edges around vertex ${loop[0]} enclose no area (a line that ends inside a sector or doubles back); every line must run from boundary to boundary.`,
      );
    }
    if (area > 0) outers.push({ loop, area, holes: [] });
    else holes.push(loop);
  }
  for (const hole of holes) {
    let best: (typeof outers)[number] | undefined;
    for (const outer of outers) {
      if (best && outer.area >= best.area) continue;
      if (loopInside(vertices, hole, outer.loop)) best = outer;
    }
    if (!best) throw new Refusal(`The loop through vertex ${hole[0]} would be a hole outside every sector.`);
    best.holes.push(hole);
  }
  return outers.map(({ loop, holes }) => ({ outer: loop, holes }));
}

/**
 * Whether `inner` lies inside `outer`: the first vertex or edge midpoint of
 * inner not on outer's boundary decides. A loop lying wholly on outer's
 * boundary is outer reversed (a hole it fills), so not inside.
 */
export function loopInside(vertices: readonly Vertex[], inner: Loop, outer: Loop): boolean {
  const n = inner.length;
  for (let k = 0; k < n; k++) {
    const p = vertices[inner[k]],
      q = vertices[inner[(k + 1) % n]];
    for (const [x, y] of [
      [p.x, p.y],
      [(p.x + q.x) / 2, (p.y + q.y) / 2],
    ]) {
      const place = pointInLoop(x, y, vertices, outer);
      if (place !== "boundary") return place === "inside";
    }
  }
  return false;
}

/** The half-edges of a polygon's loops, as stored (interior on the left). */
export function polygonHalfEdges(polygon: Polygon): HalfEdge[] {
  const result: HalfEdge[] = [];
  for (const loop of [polygon.outer, ...polygon.holes]) {
    for (let k = 0; k < loop.length; k++) result.push([loop[k], loop[(k + 1) % loop.length]]);
  }
  return result;
}

/** Whether two loops are the same cycle of vertices (same direction). */
export function sameCycle(p: Loop, q: Loop): boolean {
  if (p.length !== q.length) return false;
  const start = q.indexOf(p[0]);
  if (start < 0) return false;
  return p.every((v, k) => q[(start + k) % q.length] === v);
}
