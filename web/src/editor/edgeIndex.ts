// A spatial index of one document's loop edges, built once per document and
// cached (documents are immutable values): a uniform grid of edge bounding
// boxes (the validator's BoxGrid, level/boxGrid.ts), each vertex's incident
// loop edges, and vertices by position. Drags
// compute every preview from the same start document, so ops and the store's
// preview check query this index instead of scanning every edge per frame.

import { sectorLoops, type Box, type LevelDocument, type LoopRef } from "../level";
import { BoxGrid, GridLayout } from "../level/boxGrid";
import { sameLoops, sameVertices } from "../level/compare";

const cache = new WeakMap<LevelDocument, EdgeIndex>();
/** The index built last: an edit of properties only (same vertices, same loops) shares it. */
let latest: EdgeIndex | undefined;

/** The index of `doc`, built on first use (or shared with the last index built, when only properties differ). */
export function edgeIndexOf(doc: LevelDocument): EdgeIndex {
  let index = cache.get(doc);
  if (!index) {
    index = latest && sameVertices(latest.doc, doc) && sameLoops(latest.doc, doc) ? latest : new EdgeIndex(doc);
    cache.set(doc, index);
    latest = index;
  }
  return index;
}

export class EdgeIndex {
  /** Sector loops in compiled order (see sectorLoops). */
  readonly loops: LoopRef[];
  /** Loop edge e runs from vertex from[e] to to[e], position pos[e] of loop loop[e]. */
  readonly from: Int32Array;
  readonly to: Int32Array;
  readonly loop: Int32Array;
  readonly pos: Int32Array;
  readonly count: number;
  /** Loop edges touching vertex v: incidentEdges[incidentStart[v] .. incidentStart[v + 1]). */
  private readonly incidentStart: Int32Array;
  private readonly incidentEdges: Int32Array;
  /** About how many map units a grid cell spans (callers size their own local grids by it). */
  readonly cell: number;
  /** The loop edges' boxes and the polygons' boxes, in one cell layout. */
  private readonly edgeGrid: BoxGrid;
  private readonly polygonGrid: BoxGrid;
  private readonly byPosition = new Map<number, number[]>();
  /** Per loop, its polygon's index among all polygons of the level. */
  readonly polygonOfLoop: Int32Array;
  /** Per polygon, the index (into loops) of its outer loop and how many loops it has. */
  readonly polygonFirstLoop: Int32Array;
  readonly polygonLoopCount: Int32Array;
  /** Per polygon, its outer loop's bounding box at this document's positions (minX, minY, maxX, maxY). */
  readonly polygonBoxes: Float64Array;

  constructor(readonly doc: LevelDocument) {
    const loops = (this.loops = sectorLoops(doc));
    const last = loops[loops.length - 1];
    const count = (this.count = last ? last.firstEdge + last.loop.length : 0);
    const from = (this.from = new Int32Array(count));
    const to = (this.to = new Int32Array(count));
    const loopOf = (this.loop = new Int32Array(count));
    const pos = (this.pos = new Int32Array(count));
    for (let l = 0; l < loops.length; l++) {
      const { loop, firstEdge } = loops[l];
      const n = loop.length;
      for (let k = 0; k < n; k++) {
        from[firstEdge + k] = loop[k];
        to[firstEdge + k] = loop[k + 1 === n ? 0 : k + 1];
        loopOf[firstEdge + k] = l;
        pos[firstEdge + k] = k;
      }
    }

    const polygonOfLoop = (this.polygonOfLoop = new Int32Array(loops.length));
    let polygons = 0;
    for (let l = 0; l < loops.length; l++) {
      if (loops[l].hole < 0) polygons++;
      polygonOfLoop[l] = polygons - 1;
    }
    this.polygonFirstLoop = new Int32Array(polygons);
    this.polygonLoopCount = new Int32Array(polygons);
    this.polygonBoxes = new Float64Array(4 * polygons);
    for (let l = 0; l < loops.length; l++) {
      const p = polygonOfLoop[l];
      if (loops[l].hole < 0) {
        this.polygonFirstLoop[p] = l;
        this.polygonBoxes.set(loopBox(doc, loops[l].loop), 4 * p);
      }
      this.polygonLoopCount[p]++;
    }

    const vertexCount = doc.vertices.length;
    const incidentStart = (this.incidentStart = new Int32Array(vertexCount + 1));
    for (let e = 0; e < count; e++) {
      incidentStart[from[e] + 1]++;
      if (to[e] !== from[e]) incidentStart[to[e] + 1]++;
    }
    for (let v = 0; v < vertexCount; v++) incidentStart[v + 1] += incidentStart[v];
    const fill = incidentStart.slice(0, vertexCount);
    const incidentEdges = (this.incidentEdges = new Int32Array(incidentStart[vertexCount]));
    for (let e = 0; e < count; e++) {
      incidentEdges[fill[from[e]]++] = e;
      if (to[e] !== from[e]) incidentEdges[fill[to[e]]++] = e;
    }

    doc.vertices.forEach((p, v) => {
      const key = positionKey(p.x, p.y);
      const list = this.byPosition.get(key);
      if (list) list.push(v);
      else this.byPosition.set(key, [v]);
    });

    // Grid over the edges' extent, cells about an average edge long (at most ~2 cells per edge);
    // polygon boxes go in a second grid with the same cells.
    const vs = doc.vertices;
    const ax = new Float64Array(count),
      ay = new Float64Array(count),
      bx = new Float64Array(count),
      by = new Float64Array(count);
    for (let e = 0; e < count; e++) {
      const p = vs[from[e]],
        q = vs[to[e]];
      ax[e] = p.x;
      ay[e] = p.y;
      bx[e] = q.x;
      by[e] = q.y;
    }
    const layout = GridLayout.forSegments(ax, ay, bx, by, count, 1, 2048);
    this.cell = layout.cellSize;
    this.edgeGrid = BoxGrid.ofSegments(layout, ax, ay, bx, by, count);
    const polygonCount = this.polygonFirstLoop.length;
    const boxes = this.polygonBoxes;
    const coordinate = (k: number) => Float64Array.from({ length: polygonCount }, (_, p) => boxes[4 * p + k]);
    this.polygonGrid = BoxGrid.ofBoxes(layout, coordinate(0), coordinate(1), coordinate(2), coordinate(3), polygonCount);
  }

  /** Calls `visit` once for each polygon whose box (at this document's positions) meets `box` (closed). */
  queryPolygons(box: Box, visit: (polygon: number) => void): void {
    this.polygonGrid.query(box, visit);
  }

  /** The loop edges touching vertex v, as indices into from/to. */
  incident(v: number): Int32Array {
    return this.incidentEdges.subarray(this.incidentStart[v], this.incidentStart[v + 1]);
  }

  /** The vertices at (x, y) in this document. */
  verticesAt(x: number, y: number): readonly number[] {
    return this.byPosition.get(positionKey(x, y)) ?? [];
  }

  /**
   * Calls `visit` once for each loop edge whose bounding box (at this
   * document's positions) meets `box` (closed).
   */
  query(box: Box, visit: (edge: number) => void): void {
    this.edgeGrid.query(box, visit);
  }
}

/** A loop's bounding box as [minX, minY, maxX, maxY]. */
export function loopBox(doc: LevelDocument, loop: readonly number[]): [number, number, number, number] {
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (const v of loop) {
    const p = doc.vertices[v];
    if (p.x < minX) minX = p.x;
    if (p.x > maxX) maxX = p.x;
    if (p.y < minY) minY = p.y;
    if (p.y > maxY) maxY = p.y;
  }
  return [minX, minY, maxX, maxY];
}

function positionKey(x: number, y: number): number {
  return (x + 2 ** 21) * 2 ** 23 + (y + 2 ** 21);
}

/** Indices of the vertices whose objects differ between two documents with the same vertex count. */
export function movedVertices(before: LevelDocument, after: LevelDocument): number[] {
  const moved: number[] = [];
  const a = before.vertices,
    b = after.vertices;
  for (let v = 0; v < b.length; v++) if (a[v] !== b[v] && (a[v].x !== b[v].x || a[v].y !== b[v].y)) moved.push(v);
  return moved;
}

/**
 * Whether `after` differs from `before` only in vertex positions (same
 * sectors, edge records and counts, by identity): a pure move.
 */
export function onlyVerticesMoved(before: LevelDocument, after: LevelDocument): boolean {
  if (before.vertices.length !== after.vertices.length) return false;
  if (before.sectors !== after.sectors) {
    if (before.sectors.length !== after.sectors.length) return false;
    for (let s = 0; s < after.sectors.length; s++) if (before.sectors[s] !== after.sectors[s]) return false;
  }
  if (before.edges !== after.edges) {
    if (before.edges.length !== after.edges.length) return false;
    for (let e = 0; e < after.edges.length; e++) if (before.edges[e] !== after.edges[e]) return false;
  }
  return true;
}
