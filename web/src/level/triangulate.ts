// Triangulation of a polygon with holes in O(n log n), with exact integer
// predicates (geometry.ts: coordinates are integers within ±2^20, so every
// cross product is exact in a double).
//
// Two passes, as in de Berg et al., "Computational Geometry", ch. 3:
// 1. A sweep from top to bottom classifies each vertex (start, end, split,
//    merge, regular) and adds diagonals at split and merge vertices, which
//    cuts the polygon into y-monotone pieces. The edges the sweep line meets
//    are kept in a treap ordered by exact orientation tests, so each vertex
//    costs O(log n). Holes need no special case: a hole's top vertex is a
//    split vertex and its bottom vertex a merge vertex.
// 2. Each piece is triangulated in linear time with the reflex-chain stack.
//
// "Above" is (y, then -x) order: a sweep line turned by an infinitesimal
// angle, so horizontal edges need no special case. Vertices at the same point
// (a hole touching the outer loop, or another hole, at a vertex) are one node
// of the piece graph, whose edges around each node are sorted by angle.
//
// The result is checked in O(n): every triangle counter-clockwise and not
// degenerate, and their areas summing exactly to the polygon's. Input that
// fails (it is not a valid polygon with holes) gets `undefined`, so a caller
// can fall back to a slower, more forgiving method.

/** Twice the signed area of (a, b, c); positive when a → b → c turns counter-clockwise (y up). */
function cross(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

const START = 0,
  END = 1,
  SPLIT = 2,
  MERGE = 3,
  REGULAR = 4;

/**
 * Triangulates the polygon whose loops are `coords` (x, y pairs), the outer
 * loop first and then the holes, hole k starting at vertex `holeStarts[k]`
 * (earcut's input). Loops may run either way round. Returns three vertex
 * indices per triangle, each triangle counter-clockwise (y up), or
 * `undefined` when the loops do not form a valid polygon with holes.
 */
export function triangulatePolygon(coords: ArrayLike<number>, holeStarts: readonly number[] = []): number[] | undefined {
  const n = coords.length >> 1;
  if (n < 3) return undefined;
  const x = new Float64Array(n),
    y = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    x[i] = coords[2 * i];
    y[i] = coords[2 * i + 1];
  }
  // Each loop oriented so the floor is on its left: outer CCW, holes CW.
  const next = new Int32Array(n),
    prev = new Int32Array(n);
  const starts = [0, ...holeStarts, n];
  let expectedArea2 = 0;
  for (let k = 0; k + 1 < starts.length; k++) {
    const a = starts[k],
      b = starts[k + 1];
    if (b - a < 3) return undefined;
    let area2 = 0;
    for (let i = a + 1; i + 1 < b; i++) area2 += cross(x[a], y[a], x[i], y[i], x[i + 1], y[i + 1]);
    if (area2 === 0) return undefined;
    const forward = area2 > 0 === (k === 0);
    for (let i = a; i < b; i++) {
      const after = i + 1 === b ? a : i + 1,
        before = i === a ? b - 1 : i - 1;
      next[i] = forward ? after : before;
      prev[i] = forward ? before : after;
    }
    expectedArea2 += k === 0 ? Math.abs(area2) : -Math.abs(area2);
  }
  if (expectedArea2 <= 0) return undefined;

  // Nodes: one per distinct point.
  const node = new Int32Array(n);
  const nodeOf = new Map<number, number>();
  const nodeVertex: number[] = [];
  for (let i = 0; i < n; i++) {
    const key = (x[i] + 2 ** 21) * 2 ** 23 + (y[i] + 2 ** 21);
    let id = nodeOf.get(key);
    if (id === undefined) {
      id = nodeVertex.length;
      nodeOf.set(key, id);
      nodeVertex.push(i);
    }
    node[i] = id;
  }

  relinkPinches(x, y, next, prev, node, nodeVertex.length);

  const above = (a: number, b: number) => y[a] > y[b] || (y[a] === y[b] && x[a] < x[b]);
  const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => y[b] - y[a] || x[a] - x[b] || a - b);

  const diagonals = sweep(x, y, next, prev, order, above);
  if (!diagonals) return undefined;
  const triangles = triangulatePieces(x, y, next, node, nodeVertex, diagonals, above);
  if (!triangles) return undefined;

  // The check: every triangle CCW and not degenerate, areas summing to the polygon's.
  let sum = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    const a = triangles[t],
      b = triangles[t + 1],
      c = triangles[t + 2];
    const area2 = cross(x[a], y[a], x[b], y[b], x[c], y[c]);
    if (area2 <= 0) return undefined;
    sum += area2;
  }
  return sum === expectedArea2 ? triangles : undefined;
}

/**
 * Where loops meet at one point (a hole touching the outer loop or another
 * hole at a vertex), re-pairs the edges arriving there with the edges leaving
 * so that each occurrence of the point is one wedge of floor: arriving along
 * prev → v, the floor on the left goes on along the leaving edge just
 * clockwise of the way back. Afterwards every vertex has one wedge, and the
 * wedges of coincident vertices do not overlap, so the sweep's
 * classification holds at each of them.
 */
function relinkPinches(x: Float64Array, y: Float64Array, next: Int32Array, prev: Int32Array, node: Int32Array, nodes: number): void {
  const n = x.length;
  const count = new Int32Array(nodes);
  for (let i = 0; i < n; i++) count[node[i]]++;
  const groups = new Map<number, number[]>();
  for (let i = 0; i < n; i++) {
    if (count[node[i]] < 2) continue;
    let group = groups.get(node[i]);
    if (!group) groups.set(node[i], (group = []));
    group.push(i);
  }
  for (const group of groups.values()) {
    const vx = x[group[0]],
      vy = y[group[0]];
    const leaving = group.map((j) => next[j]);
    const chosen: number[] = [];
    for (const i of group) {
      const rx = x[prev[i]] - vx,
        ry = y[prev[i]] - vy;
      // The leaving edge with the largest counter-clockwise angle from the way back (in [0, 2π)).
      let best = -1,
        bestHalf = -1,
        bx = 0,
        by = 0;
      for (const target of leaving) {
        const ox = x[target] - vx,
          oy = y[target] - vy;
        const c = rx * oy - ry * ox;
        const half = c > 0 || (c === 0 && rx * ox + ry * oy > 0) ? 0 : 1;
        if (best < 0 || half > bestHalf || (half === bestHalf && bx * oy - by * ox > 0)) {
          best = target;
          bestHalf = half;
          bx = ox;
          by = oy;
        }
      }
      chosen.push(best);
    }
    group.forEach((i, k) => {
      next[i] = chosen[k];
      prev[chosen[k]] = i;
    });
  }
}

/** The sweep: diagonals (pairs of vertices) that cut the polygon into y-monotone pieces. */
function sweep(
  x: Float64Array,
  y: Float64Array,
  next: Int32Array,
  prev: Int32Array,
  order: number[],
  above: (a: number, b: number) => boolean,
): number[] | undefined {
  const n = x.length;
  const kind = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const p = prev[i],
      q = next[i];
    const convex = cross(x[p], y[p], x[i], y[i], x[q], y[q]) > 0;
    const pAbove = above(p, i),
      qAbove = above(q, i);
    if (!pAbove && !qAbove) kind[i] = convex ? START : SPLIT;
    else if (pAbove && qAbove) kind[i] = convex ? END : MERGE;
    else kind[i] = REGULAR;
  }
  // Edge i runs from vertex i to next[i]; only edges with the floor on their right are in the status.
  const status = new EdgeTreap(x, y, next, n);
  const helper = new Int32Array(n).fill(-1);
  // A direction into v's wedge of floor: it places v among edges through the same point (see leftOf).
  const wedge = (v: number): [number, number] => {
    const ax = x[prev[v]] - x[v],
      ay = y[prev[v]] - y[v],
      bx = x[next[v]] - x[v],
      by = y[next[v]] - y[v];
    const turn = cross(x[prev[v]], y[prev[v]], x[v], y[v], x[next[v]], y[next[v]]);
    if (turn > 0) return [ax + bx, ay + by];
    if (turn < 0) return [-ax - bx, -ay - by];
    return [-by, bx]; // straight on: the left of the leaving edge
  };
  const diagonals: number[] = [];
  const connect = (a: number, b: number) => diagonals.push(a, b);
  const helpMerge = (e: number, v: number) => {
    if (helper[e] >= 0 && kind[helper[e]] === MERGE) connect(v, helper[e]);
  };
  for (const v of order) {
    const p = prev[v];
    switch (kind[v]) {
      case START:
        status.insert(v, v);
        helper[v] = v;
        break;
      case END:
        if (!status.has(p)) return undefined;
        helpMerge(p, v);
        status.remove(p);
        break;
      case SPLIT: {
        const left = status.leftOf(v, wedge(v));
        if (left < 0 || helper[left] < 0) return undefined;
        connect(v, helper[left]);
        helper[left] = v;
        status.insert(v, v);
        helper[v] = v;
        break;
      }
      case MERGE: {
        if (!status.has(p)) return undefined;
        helpMerge(p, v);
        status.remove(p);
        const left = status.leftOf(v, wedge(v));
        if (left < 0) return undefined;
        helpMerge(left, v);
        helper[left] = v;
        break;
      }
      default:
        if (above(p, v)) {
          // On a left boundary (the floor to its right): the edge above ends here, the one below starts.
          if (!status.has(p)) return undefined;
          helpMerge(p, v);
          status.remove(p);
          status.insert(v, v);
          helper[v] = v;
        } else {
          const left = status.leftOf(v, wedge(v));
          if (left < 0) return undefined;
          helpMerge(left, v);
          helper[left] = v;
        }
    }
  }
  return diagonals;
}

/**
 * The edges the sweep line meets, left to right, in a treap with parent links
 * (so an edge is removed by its own node). Edge e runs from vertex e down to
 * next[e]; a point is compared with an edge by the sign of an exact cross
 * product.
 */
class EdgeTreap {
  private readonly left: Int32Array;
  private readonly right: Int32Array;
  private readonly parent: Int32Array;
  private readonly priority: Float64Array;
  private readonly inTree: Uint8Array;
  private root = -1;
  private seed = 0x9e3779b9;

  constructor(
    private readonly x: Float64Array,
    private readonly y: Float64Array,
    private readonly next: Int32Array,
    n: number,
  ) {
    this.left = new Int32Array(n).fill(-1);
    this.right = new Int32Array(n).fill(-1);
    this.parent = new Int32Array(n).fill(-1);
    this.priority = new Float64Array(n);
    this.inTree = new Uint8Array(n);
  }

  has(e: number): boolean {
    return this.inTree[e] === 1;
  }

  /** Positive when vertex v is west of edge e (left of it going up), negative east, zero on its line. */
  private side(e: number, v: number): number {
    const { x, y } = this;
    const b = this.next[e];
    return cross(x[b], y[b], x[e], y[e], x[v], y[v]);
  }

  /**
   * The rightmost edge west of vertex v, or -1. An edge through v's point (one
   * of another wedge there) is placed by a point just inside v's wedge, in
   * direction (dx, dy).
   */
  leftOf(v: number, [dx, dy]: [number, number]): number {
    const { x, y } = this;
    let found = -1;
    for (let e = this.root; e >= 0;) {
      let s = this.side(e, v);
      if (s === 0) {
        const b = this.next[e];
        s = (x[e] - x[b]) * dy - (y[e] - y[b]) * dx;
      }
      if (s < 0) {
        found = e;
        e = this.right[e];
      } else e = this.left[e];
    }
    return found;
  }

  /** Inserts edge e, whose upper end is vertex v. */
  insert(e: number, v: number): void {
    this.seed = (Math.imul(this.seed, 1664525) + 1013904223) >>> 0;
    this.priority[e] = this.seed;
    this.left[e] = this.right[e] = -1;
    this.inTree[e] = 1;
    if (this.root < 0) {
      this.root = e;
      this.parent[e] = -1;
      return;
    }
    const lower = this.next[e];
    let at = this.root;
    for (;;) {
      let s = this.side(at, v);
      if (s === 0) s = this.side(at, lower);
      const goRight = s < 0;
      const child = goRight ? this.right[at] : this.left[at];
      if (child < 0) {
        if (goRight) this.right[at] = e;
        else this.left[at] = e;
        this.parent[e] = at;
        break;
      }
      at = child;
    }
    while (this.parent[e] >= 0 && this.priority[this.parent[e]] < this.priority[e]) this.rotateUp(e);
  }

  remove(e: number): void {
    // Rotate e down until it is a leaf, then unlink it.
    for (;;) {
      const l = this.left[e],
        r = this.right[e];
      if (l < 0 && r < 0) break;
      const child = r < 0 || (l >= 0 && this.priority[l] > this.priority[r]) ? l : r;
      this.rotateUp(child);
    }
    const p = this.parent[e];
    if (p < 0) this.root = -1;
    else if (this.left[p] === e) this.left[p] = -1;
    else this.right[p] = -1;
    this.parent[e] = -1;
    this.inTree[e] = 0;
  }

  /** Rotates node c above its parent. */
  private rotateUp(c: number): void {
    const { left, right, parent } = this;
    const p = parent[c],
      g = parent[p];
    if (left[p] === c) {
      left[p] = right[c];
      if (right[c] >= 0) parent[right[c]] = p;
      right[c] = p;
    } else {
      right[p] = left[c];
      if (left[c] >= 0) parent[left[c]] = p;
      left[c] = p;
    }
    parent[p] = c;
    parent[c] = g;
    if (g < 0) this.root = c;
    else if (left[g] === p) left[g] = c;
    else right[g] = c;
  }
}

/**
 * Cuts the polygon along the diagonals into its pieces (faces of the graph of
 * loop edges and diagonals, on nodes = distinct points) and triangulates each.
 */
function triangulatePieces(
  x: Float64Array,
  y: Float64Array,
  next: Int32Array,
  node: Int32Array,
  nodeVertex: number[],
  diagonals: number[],
  above: (a: number, b: number) => boolean,
): number[] | undefined {
  const n = x.length;
  const nodes = nodeVertex.length;
  // Half-edges in twin pairs (h, h ^ 1): loop edges first (h even runs with the floor on its left).
  const from: number[] = [],
    to: number[] = [];
  const seen = new Set<number>();
  const addEdge = (a: number, b: number): boolean => {
    if (a === b) return false;
    const key = Math.min(a, b) * nodes + Math.max(a, b);
    if (seen.has(key)) return false;
    seen.add(key);
    from.push(a, b);
    to.push(b, a);
    return true;
  };
  for (let i = 0; i < n; i++) if (!addEdge(node[i], node[next[i]])) return undefined;
  const loopHalfEdges = from.length;
  for (let d = 0; d < diagonals.length; d += 2) addEdge(node[diagonals[d]], node[diagonals[d + 1]]);

  // Out-going half-edges of each node, sorted counter-clockwise by direction.
  const halfEdges = from.length;
  const firstOut = new Int32Array(nodes + 1);
  for (let h = 0; h < halfEdges; h++) firstOut[from[h] + 1]++;
  for (let v = 0; v < nodes; v++) firstOut[v + 1] += firstOut[v];
  const out = new Int32Array(halfEdges);
  const fill = firstOut.slice(0, nodes);
  for (let h = 0; h < halfEdges; h++) out[fill[from[h]]++] = h;
  const position = new Int32Array(halfEdges);
  const px = (v: number) => x[nodeVertex[v]],
    py = (v: number) => y[nodeVertex[v]];
  for (let v = 0; v < nodes; v++) {
    const a = firstOut[v],
      b = firstOut[v + 1];
    if (b - a > 2) {
      const ox = px(v),
        oy = py(v);
      const sorted = Array.from(out.subarray(a, b)).sort((h, k) => {
        const hx = px(to[h]) - ox,
          hy = py(to[h]) - oy,
          kx = px(to[k]) - ox,
          ky = py(to[k]) - oy;
        const hHalf = hy > 0 || (hy === 0 && hx > 0) ? 0 : 1,
          kHalf = ky > 0 || (ky === 0 && kx > 0) ? 0 : 1;
        return hHalf - kHalf || kx * hy - ky * hx;
      });
      out.set(sorted, a);
    }
    for (let i = a; i < b; i++) position[out[i]] = i - a;
  }
  // Arriving at v along h, the face on h's left goes on along the out-edge just clockwise of h's twin.
  const nextHalfEdge = (h: number) => {
    const v = to[h];
    const a = firstOut[v],
      degree = firstOut[v + 1] - a;
    return out[a + ((position[h ^ 1] - 1 + degree) % degree)];
  };

  const used = new Uint8Array(halfEdges);
  for (let h = 1; h < loopHalfEdges; h += 2) used[h] = 1; // the loops' outsides
  const triangles: number[] = [];
  const face: number[] = [];
  for (let h0 = 0; h0 < halfEdges; h0++) {
    if (used[h0]) continue;
    face.length = 0;
    let h = h0;
    do {
      if (!(h >= 0 && h < halfEdges) || used[h]) return undefined;
      used[h] = 1;
      face.push(nodeVertex[from[h]]);
      h = nextHalfEdge(h);
    } while (h !== h0);
    if (!triangulateMonotone(x, y, face, above, triangles)) return undefined;
  }
  return triangles;
}

/**
 * Triangulates one y-monotone piece given counter-clockwise (vertex indices),
 * appending counter-clockwise triangles; false if the piece is not monotone.
 */
function triangulateMonotone(x: Float64Array, y: Float64Array, face: number[], above: (a: number, b: number) => boolean, triangles: number[]): boolean {
  const k = face.length;
  if (k < 3) return false;
  let top = 0,
    bottom = 0;
  for (let i = 1; i < k; i++) {
    if (above(face[i], face[top])) top = i;
    if (above(face[bottom], face[i])) bottom = i;
  }
  if (k === 3) {
    triangles.push(face[0], face[1], face[2]);
    return true;
  }
  // Counter-clockwise from the top runs down the left chain to the bottom; the rest is the right chain.
  const sorted: number[] = [];
  const onLeft: boolean[] = [];
  let l = (top + 1) % k,
    r = (top - 1 + k) % k;
  sorted.push(face[top]);
  onLeft.push(true);
  while (l !== bottom || r !== bottom) {
    const takeLeft = r === bottom || (l !== bottom && above(face[l], face[r]));
    if (takeLeft) {
      sorted.push(face[l]);
      onLeft.push(true);
      l = (l + 1) % k;
    } else {
      sorted.push(face[r]);
      onLeft.push(false);
      r = (r - 1 + k) % k;
    }
  }
  sorted.push(face[bottom]);
  onLeft.push(true);
  for (let i = 1; i < sorted.length; i++) if (!above(sorted[i - 1], sorted[i])) return false;

  const turn = (a: number, b: number, c: number) => cross(x[a], y[a], x[b], y[b], x[c], y[c]);
  const emit = (a: number, b: number, c: number) => {
    const t = turn(a, b, c);
    if (t > 0) triangles.push(a, b, c);
    else if (t < 0) triangles.push(a, c, b);
  };
  const stack = [0, 1];
  for (let j = 2; j < sorted.length; j++) {
    const u = sorted[j];
    const last = j === sorted.length - 1;
    const topOfStack = stack[stack.length - 1];
    if (last || onLeft[j] !== onLeft[topOfStack]) {
      while (stack.length > 1) {
        const a = stack.pop()!;
        emit(u, sorted[a], sorted[stack[stack.length - 1]]);
      }
      stack.length = 0;
      stack.push(topOfStack, j);
    } else {
      let popped = stack.pop()!;
      while (stack.length > 0) {
        const w = sorted[stack[stack.length - 1]],
          v = sorted[popped];
        const convex = onLeft[j] ? turn(w, v, u) > 0 : turn(u, v, w) > 0;
        if (!convex) break;
        emit(u, v, w);
        popped = stack.pop()!;
      }
      stack.push(popped, j);
    }
  }
  return true;
}
