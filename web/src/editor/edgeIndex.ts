// A spatial index of one document's loop edges, built once per document and
// cached (documents are immutable values): a uniform grid of edge bounding
// boxes, each vertex's incident loop edges, and vertices by position. Drags
// compute every preview from the same start document, so ops and the store's
// preview check query this index instead of scanning every edge per frame.

import { sectorLoops, type Box, type LevelDocument, type LoopRef } from "../level";

const cache = new WeakMap<LevelDocument, EdgeIndex>();

/** The index of `doc`, built on first use. */
export function edgeIndexOf(doc: LevelDocument): EdgeIndex {
  let index = cache.get(doc);
  if (!index) cache.set(doc, (index = new EdgeIndex(doc)));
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
  /** Grid cell size in map units, and the grid's origin and size in cells. */
  readonly cell: number;
  private readonly minX: number;
  private readonly minY: number;
  private readonly columns: number;
  private readonly rows: number;
  private readonly cellStart: Int32Array;
  private readonly cellItems: Int32Array;
  private readonly byPosition = new Map<number, number[]>();
  /** Per loop, its polygon's index among all polygons of the level. */
  readonly polygonOfLoop: Int32Array;
  /** Per polygon, the index (into loops) of its outer loop and how many loops it has. */
  readonly polygonFirstLoop: Int32Array;
  readonly polygonLoopCount: Int32Array;
  /** Per polygon, its outer loop's bounding box at this document's positions (minX, minY, maxX, maxY). */
  readonly polygonBoxes: Float64Array;
  private readonly polygonCellStart: Int32Array;
  private readonly polygonCellItems: Int32Array;
  private readonly polygonSeen: Uint32Array;
  private polygonStamp = 0;
  /** Query stamps, so an edge in several cells is visited once per query. */
  private readonly seen: Uint32Array;
  private stamp = 0;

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
    this.seen = new Uint32Array(count);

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

    // Grid over the edges' extent, cells about an average edge long (at most ~2 cells per edge).
    const vs = doc.vertices;
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity, length = 0;
    for (let e = 0; e < count; e++) {
      const p = vs[from[e]], q = vs[to[e]];
      if (p.x < minX) minX = p.x;
      if (p.x > maxX) maxX = p.x;
      if (p.y < minY) minY = p.y;
      if (p.y > maxY) maxY = p.y;
      length += Math.abs(q.x - p.x) + Math.abs(q.y - p.y);
    }
    if (count === 0) (minX = minY = 0), (maxX = maxY = 1);
    const width = maxX - minX + 1, height = maxY - minY + 1;
    this.cell = Math.max(1, Math.max(length / Math.max(1, count), Math.sqrt((width * height) / Math.max(1, count))));
    this.minX = minX;
    this.minY = minY;
    this.columns = Math.min(2048, Math.ceil(width / this.cell));
    this.rows = Math.min(2048, Math.ceil(height / this.cell));
    const cells = this.columns * this.rows;
    const cellStart = (this.cellStart = new Int32Array(cells + 1));
    const range = new Int32Array(4);
    for (let e = 0; e < count; e++) {
      this.edgeCells(e, range);
      for (let y = range[1]; y <= range[3]; y++) for (let x = range[0]; x <= range[2]; x++) cellStart[y * this.columns + x + 1]++;
    }
    for (let c = 0; c < cells; c++) cellStart[c + 1] += cellStart[c];
    const cellFill = cellStart.slice(0, cells);
    const cellItems = (this.cellItems = new Int32Array(cellStart[cells]));
    for (let e = 0; e < count; e++) {
      this.edgeCells(e, range);
      for (let y = range[1]; y <= range[3]; y++) for (let x = range[0]; x <= range[2]; x++) cellItems[cellFill[y * this.columns + x]++] = e;
    }

    // The same grid over polygon boxes.
    const polygonCount = this.polygonFirstLoop.length;
    const boxes = this.polygonBoxes;
    const polygonCellStart = (this.polygonCellStart = new Int32Array(cells + 1));
    const boxCells = (p: number) => {
      range[0] = this.column(boxes[4 * p]);
      range[1] = this.row(boxes[4 * p + 1]);
      range[2] = this.column(boxes[4 * p + 2]);
      range[3] = this.row(boxes[4 * p + 3]);
      return boxes[4 * p] <= boxes[4 * p + 2];
    };
    for (let p = 0; p < polygonCount; p++) {
      if (!boxCells(p)) continue;
      for (let y = range[1]; y <= range[3]; y++) for (let x = range[0]; x <= range[2]; x++) polygonCellStart[y * this.columns + x + 1]++;
    }
    for (let c = 0; c < cells; c++) polygonCellStart[c + 1] += polygonCellStart[c];
    const polygonFill = polygonCellStart.slice(0, cells);
    const polygonCellItems = (this.polygonCellItems = new Int32Array(polygonCellStart[cells]));
    for (let p = 0; p < polygonCount; p++) {
      if (!boxCells(p)) continue;
      for (let y = range[1]; y <= range[3]; y++) for (let x = range[0]; x <= range[2]; x++) polygonCellItems[polygonFill[y * this.columns + x]++] = p;
    }
    this.polygonSeen = new Uint32Array(polygonCount);
  }

  /** Calls `visit` once for each polygon whose box (at this document's positions) meets `box` (closed). */
  queryPolygons(box: Box, visit: (polygon: number) => void): void {
    if (++this.polygonStamp === 0xffffffff) (this.polygonSeen.fill(0), (this.polygonStamp = 1));
    const stamp = this.polygonStamp;
    const boxes = this.polygonBoxes;
    const x0 = this.column(box.minX), x1 = this.column(box.maxX), y0 = this.row(box.minY), y1 = this.row(box.maxY);
    for (let y = y0; y <= y1; y++) {
      for (let x = x0; x <= x1; x++) {
        const c = y * this.columns + x;
        for (let m = this.polygonCellStart[c], end = this.polygonCellStart[c + 1]; m < end; m++) {
          const p = this.polygonCellItems[m];
          if (this.polygonSeen[p] === stamp) continue;
          this.polygonSeen[p] = stamp;
          if (boxes[4 * p + 2] < box.minX || boxes[4 * p] > box.maxX || boxes[4 * p + 3] < box.minY || boxes[4 * p + 1] > box.maxY) continue;
          visit(p);
        }
      }
    }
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
    if (++this.stamp === 0xffffffff) (this.seen.fill(0), (this.stamp = 1));
    const stamp = this.stamp;
    const x0 = this.column(box.minX), x1 = this.column(box.maxX), y0 = this.row(box.minY), y1 = this.row(box.maxY);
    const vs = this.doc.vertices;
    for (let y = y0; y <= y1; y++) {
      for (let x = x0; x <= x1; x++) {
        const c = y * this.columns + x;
        for (let m = this.cellStart[c], end = this.cellStart[c + 1]; m < end; m++) {
          const e = this.cellItems[m];
          if (this.seen[e] === stamp) continue;
          this.seen[e] = stamp;
          const p = vs[this.from[e]], q = vs[this.to[e]];
          if (Math.max(p.x, q.x) < box.minX || Math.min(p.x, q.x) > box.maxX) continue;
          if (Math.max(p.y, q.y) < box.minY || Math.min(p.y, q.y) > box.maxY) continue;
          visit(e);
        }
      }
    }
  }

  private column(x: number): number {
    return Math.min(this.columns - 1, Math.max(0, Math.floor((x - this.minX) / this.cell)));
  }

  private row(y: number): number {
    return Math.min(this.rows - 1, Math.max(0, Math.floor((y - this.minY) / this.cell)));
  }

  private edgeCells(e: number, out: Int32Array): void {
    const p = this.doc.vertices[this.from[e]], q = this.doc.vertices[this.to[e]];
    out[0] = this.column(Math.min(p.x, q.x));
    out[1] = this.row(Math.min(p.y, q.y));
    out[2] = this.column(Math.max(p.x, q.x));
    out[3] = this.row(Math.max(p.y, q.y));
  }
}

/** A loop's bounding box as [minX, minY, maxX, maxY]. */
export function loopBox(doc: LevelDocument, loop: readonly number[]): [number, number, number, number] {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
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
  const a = before.vertices, b = after.vertices;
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
