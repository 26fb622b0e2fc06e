// Rebuilding sector boundaries from Doom sidedefs. Each sidedef contributes one
// directed half-edge with its sector on the left; the half-edges of a sector are
// chained into closed loops, classified by winding, and holes are given to the
// outer loop that contains them.

import type { Polygon } from "../level/types";

/** Directed half-edges, struct-of-arrays: half-edge i runs from[i] → to[i], interior on its left. */
export interface HalfEdges {
  from: Int32Array;
  to: Int32Array;
  /** The linedef the half-edge comes from. */
  line: Int32Array;
  sector: Int32Array;
  /** 1 if the half-edge comes from the linedef's front side. */
  front: Uint8Array;
  count: number;
}

/** What the loop builder reports; the caller turns these into located warnings. */
export type LoopEvent =
  | { kind: "duplicate-half-edge"; sector: number; line: number; firstLine: number; from: number; to: number }
  | { kind: "self-referencing-linedef"; sector: number; line: number }
  | { kind: "cancelled-overlapping-linedefs"; sector: number; line: number; otherLine: number }
  | { kind: "self-referencing-sector"; sector: number; line: number; rebuilt: boolean }
  | { kind: "cut-self-referencing-sector"; sector: number; into: number; line: number }
  | { kind: "unclosed-loop"; sector: number; first: number; last: number; firstLine: number; lastLine: number }
  | { kind: "degenerate-loop"; sector: number; vertices: number[]; line: number }
  | { kind: "hole-without-outer"; sector: number; vertices: number[]; line: number };

/** Twice the signed area of a loop (positive = counter-clockwise, y up). */
export function signedArea2(loop: number[], x: Float64Array, y: Float64Array): number {
  let sum = 0;
  const n = loop.length;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    sum += (x[loop[j]] - x[loop[i]]) * (y[loop[j]] + y[loop[i]]);
  }
  return sum;
}

/** Even-odd point-in-polygon test. */
export function pointInLoop(px: number, py: number, loop: number[], x: Float64Array, y: Float64Array): boolean {
  let inside = false;
  const n = loop.length;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const xi = x[loop[i]],
      yi = y[loop[i]],
      xj = x[loop[j]],
      yj = y[loop[j]];
    if (yi > py !== yj > py && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

interface LoopInfo {
  vertices: number[];
  area2: number;
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
  /** A linedef on the loop, for warnings. */
  line: number;
}

/**
 * Builds every sector's polygons. `vertexCount` bounds the vertex indices in `halfEdges`.
 * Never throws on odd geometry; everything it repairs or drops is passed to `report`.
 */
export function buildSectorPolygons(
  halfEdges: HalfEdges,
  sectorCount: number,
  x: Float64Array,
  y: Float64Array,
  report: (event: LoopEvent) => void,
): Polygon[][] {
  const { from, to, line, sector, front, count } = halfEdges;
  let pass = 0;
  const vertexCount = x.length;

  // Group half-edges by sector (counting sort keeps linedef order inside a sector).
  const sectorStart = new Int32Array(sectorCount + 1);
  for (let i = 0; i < count; i++) sectorStart[sector[i] + 1]++;
  for (let s = 0; s < sectorCount; s++) sectorStart[s + 1] += sectorStart[s];
  const fill = sectorStart.slice(0, sectorCount);
  const bySector = new Int32Array(count);
  for (let i = 0; i < count; i++) bySector[fill[sector[i]]++] = i;

  // Per-vertex adjacency, reset per sector by stamping.
  const stamp = new Int32Array(vertexCount).fill(-1);
  const outHead = new Int32Array(vertexCount);
  const inHead = new Int32Array(vertexCount);
  const outNext = new Int32Array(count);
  const inNext = new Int32Array(count);
  const next = new Int32Array(count);
  const hasPrev = new Uint8Array(count);
  const alive = new Uint8Array(count);
  const visited = new Uint8Array(count);

  const polygonsBySector: Polygon[][] = new Array(sectorCount);
  const seen = new Map<number, number>();
  const touched: number[] = [];
  const selfReferencing: number[] = [];
  const positionInStack = new Int32Array(vertexCount).fill(-1);
  const loopStamp = new Int32Array(vertexCount);
  let loopId = 0;
  const items: Array<{ he: number; angle: number; incoming: boolean }> = [];

  for (let s = 0; s < sectorCount; s++) {
    const begin = sectorStart[s];
    const end = sectorStart[s + 1];
    polygonsBySector[s] = [];
    if (begin === end) continue;

    // 1. Drop same-direction duplicates; cancel opposite pairs (internal lines of the sector).
    seen.clear();
    for (let k = begin; k < end; k++) {
      const he = bySector[k];
      const key = from[he] * vertexCount + to[he];
      const same = seen.get(key);
      if (same !== undefined) {
        report({ kind: "duplicate-half-edge", sector: s, line: line[he], firstLine: line[same], from: from[he], to: to[he] });
        alive[he] = 0;
        continue;
      }
      const reverseKey = to[he] * vertexCount + from[he];
      const opposite = seen.get(reverseKey);
      if (opposite !== undefined) {
        alive[he] = 0;
        alive[opposite] = 0;
        seen.delete(reverseKey);
        if (line[opposite] === line[he]) report({ kind: "self-referencing-linedef", sector: s, line: line[he] });
        else report({ kind: "cancelled-overlapping-linedefs", sector: s, line: line[he], otherLine: line[opposite] });
        continue;
      }
      seen.set(key, he);
      alive[he] = 1;
    }

    let loops = traceSector(s, begin, end);
    if (loops.length === 0) {
      // Every line of the sector has the sector on both sides (the "self-referencing sector"
      // trick for deep water and invisible platforms). Use each line once, as seen from its front.
      seen.clear();
      for (let k = begin; k < end; k++) {
        const he = bySector[k];
        const key = from[he] * vertexCount + to[he];
        alive[he] = front[he] && !seen.has(key) ? 1 : 0;
        seen.set(key, he);
      }
      loops = traceSector(s, begin, end);
      if (loops.length > 0 && loops.every((l) => l.area2 < 0)) {
        for (const l of loops) {
          l.vertices.reverse();
          l.area2 = -l.area2;
        }
      }
      report({ kind: "self-referencing-sector", sector: s, line: line[bySector[begin]], rebuilt: loops.length > 0 });
      if (loops.length > 0) selfReferencing.push(s);
    }
    polygonsBySector[s] = assemble(s, loops);
  }
  for (const s of selfReferencing) cutIntoSurroundingSector(s);
  return polygonsBySector;

  /**
   * A self-referencing sector lies inside another sector whose lines do not go around it
   * (in Doom the area belongs to whichever sector the subsectors say). Cut each of its
   * pieces out of the smallest surrounding polygon as a hole, so the sectors do not overlap.
   */
  function cutIntoSurroundingSector(s: number): void {
    for (const piece of polygonsBySector[s]) {
      const [px, py] = pointBesideLoop(piece.outer);
      let bestSector = -1,
        bestPolygon = -1,
        bestArea = Infinity;
      for (let other = 0; other < sectorCount; other++) {
        if (other === s) continue;
        const polygons = polygonsBySector[other];
        for (let p = 0; p < polygons.length; p++) {
          const outer = polygons[p].outer;
          if (!pointInLoop(px, py, outer, x, y)) continue;
          const area = signedArea2(outer, x, y);
          if (area >= bestArea) continue;
          if (polygons[p].holes.some((hole) => pointInLoop(px, py, hole, x, y))) continue;
          bestSector = other;
          bestPolygon = p;
          bestArea = area;
        }
      }
      if (bestSector >= 0) {
        polygonsBySector[bestSector][bestPolygon].holes.push(piece.outer.slice().reverse());
        report({ kind: "cut-self-referencing-sector", sector: s, into: bestSector, line: -1 });
      }
    }
  }

  /** Chains the sector's alive half-edges into loops. */
  function traceSector(s: number, begin: number, end: number): LoopInfo[] {
    // 2. Adjacency lists at each vertex.
    pass++;
    touched.length = 0;
    for (let k = begin; k < end; k++) {
      const he = bySector[k];
      next[he] = -1;
      hasPrev[he] = 0;
      visited[he] = 0;
      if (!alive[he]) continue;
      const a = from[he],
        b = to[he];
      if (stamp[a] !== pass) {
        stamp[a] = pass;
        outHead[a] = -1;
        inHead[a] = -1;
        touched.push(a);
      }
      if (stamp[b] !== pass) {
        stamp[b] = pass;
        outHead[b] = -1;
        inHead[b] = -1;
        touched.push(b);
      }
      outNext[he] = outHead[a];
      outHead[a] = he;
      inNext[he] = inHead[b];
      inHead[b] = he;
    }

    // 3. At each vertex, pair every incoming half-edge with an outgoing one.
    for (const v of touched) {
      const firstIn = inHead[v],
        firstOut = outHead[v];
      if (firstIn < 0 || firstOut < 0) continue;
      if (inNext[firstIn] < 0 && outNext[firstOut] < 0) {
        next[firstIn] = firstOut;
        hasPrev[firstOut] = 1;
        continue;
      }
      matchAtVertex(v, firstIn, firstOut);
    }

    // 4. Trace: open chains first (they start at a half-edge nothing leads into), then cycles.
    const loops: LoopInfo[] = [];
    for (let k = begin; k < end; k++) {
      const he = bySector[k];
      if (alive[he] && !hasPrev[he] && !visited[he]) traceChain(s, he, loops);
    }
    for (let k = begin; k < end; k++) {
      const he = bySector[k];
      if (alive[he] && !visited[he]) traceChain(s, he, loops);
    }
    return loops;
  }

  /**
   * Several half-edges meet at `v`. Walking clockwise around v from an incoming half-edge
   * (seen as the direction back towards its start), the first outgoing half-edge met is the
   * sharpest left turn: it bounds the same wedge of the sector, so loops touch here but never
   * cross. A stack pairs them like brackets on a circle, which also copes with unbalanced
   * or non-alternating vertices.
   */
  function matchAtVertex(v: number, firstIn: number, firstOut: number): void {
    items.length = 0;
    const vx = x[v],
      vy = y[v];
    for (let he = firstIn; he >= 0; he = inNext[he]) {
      items.push({ he, angle: Math.atan2(y[from[he]] - vy, x[from[he]] - vx), incoming: true });
    }
    for (let he = firstOut; he >= 0; he = outNext[he]) {
      items.push({ he, angle: Math.atan2(y[to[he]] - vy, x[to[he]] - vx), incoming: false });
    }
    // Clockwise = decreasing angle; at equal angles the outgoing one comes first, so it is
    // reached only after a full turn (a zero-angle U-turn would make a spike).
    items.sort((p, q) => q.angle - p.angle || (p.incoming === q.incoming ? 0 : p.incoming ? 1 : -1));
    const stack: number[] = [];
    const pushed = new Set<number>();
    const n = items.length;
    for (let k = 0; k < 2 * n; k++) {
      const item = items[k % n];
      if (item.incoming) {
        if (next[item.he] < 0 && !pushed.has(item.he)) {
          stack.push(item.he);
          pushed.add(item.he);
        }
      } else if (!hasPrev[item.he] && stack.length > 0) {
        const incoming = stack.pop()!;
        next[incoming] = item.he;
        hasPrev[item.he] = 1;
      }
    }
  }

  function traceChain(s: number, start: number, loops: LoopInfo[]): void {
    // One pass gathers the vertices, the lines, and whether a vertex comes twice.
    loopId++;
    const first = from[start];
    const vertices: number[] = [first];
    const lines: number[] = [];
    loopStamp[first] = loopId;
    let repeats = false;
    let he = start;
    let last = start;
    while (he >= 0 && !visited[he]) {
      visited[he] = 1;
      const v = to[he];
      lines.push(line[he]);
      last = he;
      he = next[he];
      if (v === first && (he < 0 || visited[he])) break;
      if (loopStamp[v] === loopId) repeats = true;
      loopStamp[v] = loopId;
      vertices.push(v);
    }
    if (to[last] !== first) {
      report({
        kind: "unclosed-loop",
        sector: s,
        first,
        last: to[last],
        firstLine: line[start],
        lastLine: line[last],
      });
    }
    if (repeats) splitAtRepeatedVertices(s, vertices, lines, loops);
    else addLoop(s, vertices, lines[0], loops);
  }

  /** A loop that passes a vertex twice is cut there into simple loops. */
  function splitAtRepeatedVertices(s: number, vertices: number[], lines: number[], loops: LoopInfo[]): void {
    const stackVertices: number[] = [];
    const stackLines: number[] = [];
    for (let i = 0; i < vertices.length; i++) {
      const v = vertices[i];
      const at = positionInStack[v];
      if (at >= 0) {
        const piece = stackVertices.splice(at);
        const pieceLines = stackLines.splice(at);
        for (const p of piece) positionInStack[p] = -1;
        addLoop(s, piece, pieceLines[0] ?? lines[0], loops);
      }
      positionInStack[v] = stackVertices.length;
      stackVertices.push(v);
      stackLines.push(lines[i] ?? lines[lines.length - 1]);
    }
    for (const v of stackVertices) positionInStack[v] = -1;
    addLoop(s, stackVertices, stackLines[0] ?? lines[0], loops);
  }

  function addLoop(s: number, vertices: number[], lineIndex: number, loops: LoopInfo[]): void {
    const area2 = vertices.length >= 3 ? signedArea2(vertices, x, y) : 0;
    if (area2 === 0) {
      report({ kind: "degenerate-loop", sector: s, vertices, line: lineIndex });
      return;
    }
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const v of vertices) {
      if (x[v] < minX) minX = x[v];
      if (x[v] > maxX) maxX = x[v];
      if (y[v] < minY) minY = y[v];
      if (y[v] > maxY) maxY = y[v];
    }
    loops.push({ vertices, area2, minX, minY, maxX, maxY, line: lineIndex });
  }

  /** Gives each hole (clockwise loop) to the smallest outer loop of the sector containing it. */
  function assemble(s: number, loops: LoopInfo[]): Polygon[] {
    const outers = loops.filter((l) => l.area2 > 0);
    const polygons: Polygon[] = outers.map((l) => ({ outer: l.vertices, holes: [] }));
    for (const hole of loops) {
      if (hole.area2 > 0) continue;
      const [px, py] = pointBesideLoop(hole.vertices);
      let best = -1;
      for (let o = 0; o < outers.length; o++) {
        const outer = outers[o];
        if (px < outer.minX || px > outer.maxX || py < outer.minY || py > outer.maxY) continue;
        if (best >= 0 && outer.area2 >= outers[best].area2) continue;
        if (pointInLoop(px, py, outer.vertices, x, y)) best = o;
      }
      if (best >= 0) polygons[best].holes.push(hole.vertices);
      else report({ kind: "hole-without-outer", sector: s, vertices: hole.vertices, line: hole.line });
    }
    return polygons;
  }

  /** A point just left of the loop's longest edge: inside the sector, next to the loop. */
  function pointBesideLoop(loop: number[]): [number, number] {
    let bestLength = -1;
    let ax = 0,
      ay = 0,
      bx = 0,
      by = 0;
    for (let i = 0; i < loop.length; i++) {
      const a = loop[i],
        b = loop[(i + 1) % loop.length];
      const dx = x[b] - x[a],
        dy = y[b] - y[a];
      const length = dx * dx + dy * dy;
      if (length > bestLength) {
        bestLength = length;
        ax = x[a];
        ay = y[a];
        bx = x[b];
        by = y[b];
      }
    }
    const length = Math.sqrt(bestLength);
    const offset = 1 / 64;
    // Left normal of (dx, dy) is (-dy, dx).
    return [(ax + bx) / 2 - ((by - ay) / length) * offset, (ay + by) / 2 + ((bx - ax) / length) * offset];
  }
}
