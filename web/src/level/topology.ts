// Sector loops in compiled order, edge keys, and derived portals.
// Portals are never stored: an edge walked by two sectors in opposite
// directions is a portal between them.

import { loopArea2 } from "./geometry";
import type { LevelDocument, Loop } from "./types";

/** One loop of a sector, as laid out in the compiled level. */
export interface LoopRef {
  sector: number;
  polygon: number;
  /** Index of the hole within its polygon, or -1 for the polygon's outer loop. */
  hole: number;
  loop: Loop;
  /** Index of the loop's first edge among all loop edges of the level. */
  firstEdge: number;
}

/**
 * Every sector loop in compiled order: sector 0 polygon 0 outer, its holes,
 * polygon 1 outer, ..., then sector 1. Loop edge k of a loop runs from
 * loop[k] to loop[k + 1] (wrapping), and has global index firstEdge + k.
 */
export function sectorLoops(doc: LevelDocument): LoopRef[] {
  const loops: LoopRef[] = [];
  let firstEdge = 0;
  doc.sectors.forEach((sector, sectorIndex) => {
    sector.polygons.forEach((polygon, polygonIndex) => {
      loops.push({ sector: sectorIndex, polygon: polygonIndex, hole: -1, loop: polygon.outer, firstEdge });
      firstEdge += polygon.outer.length;
      polygon.holes.forEach((hole, holeIndex) => {
        loops.push({ sector: sectorIndex, polygon: polygonIndex, hole: holeIndex, loop: hole, firstEdge });
        firstEdge += hole.length;
      });
    });
  });
  return loops;
}

/** The JSON path of a loop, e.g. "$.sectors[3].polygons[0].holes[1]". */
export function loopPath(ref: LoopRef): string {
  const polygon = `$.sectors[${ref.sector}].polygons[${ref.polygon}]`;
  return ref.hole < 0 ? `${polygon}.outer` : `${polygon}.holes[${ref.hole}]`;
}

const KEY_SCALE = 2 ** 21;

/** A number naming the unordered vertex pair {a, b}; vertex indices are < 2^20. */
export function edgeKey(a: number, b: number): number {
  return a < b ? a * KEY_SCALE + b : b * KEY_SCALE + a;
}

/** Buckets with more entries than this are sorted, so a lookup is a binary search. */
const SORTED_BUCKET = 8;
const ENTRY_SCALE = 2 ** 23;

/**
 * Entries (vertex pairs) findable by unordered pair without hashing: they are
 * bucketed by their smaller vertex (a counting sort). Most vertices touch a
 * few edges and a lookup scans a handful of entries; a bucket with more
 * (a vertex shared by a fan of many sectors) is sorted by (larger vertex,
 * entry), so a lookup is O(log degree) and nothing is quadratic in a degree.
 */
export class PairIndex {
  private readonly start: Int32Array;
  private readonly larger: Int32Array;
  private readonly entries: Int32Array;

  /** Entry i is the pair {from[i], to[i]}; every vertex index is < vertexCount (< 2^20), entries < 2^23. */
  constructor(vertexCount: number, from: ArrayLike<number>, to: ArrayLike<number>) {
    const count = from.length;
    const start = (this.start = new Int32Array(vertexCount + 1));
    for (let i = 0; i < count; i++) start[Math.min(from[i], to[i]) + 1]++;
    for (let v = 0; v < vertexCount; v++) start[v + 1] += start[v];
    const fill = start.slice(0, vertexCount);
    const larger = (this.larger = new Int32Array(count));
    const entries = (this.entries = new Int32Array(count));
    for (let i = 0; i < count; i++) {
      const a = from[i],
        b = to[i];
      const slot = fill[a < b ? a : b]++;
      larger[slot] = a < b ? b : a;
      entries[slot] = i;
    }
    for (let v = 0; v < vertexCount; v++) {
      const low = start[v],
        high = start[v + 1];
      if (high - low <= SORTED_BUCKET) continue;
      // (larger, entry) packed exactly in a double: < 2^20 * 2^23.
      const keys = new Float64Array(high - low);
      for (let s = low; s < high; s++) keys[s - low] = larger[s] * ENTRY_SCALE + entries[s];
      keys.sort();
      for (let s = low; s < high; s++) {
        const key = keys[s - low];
        larger[s] = Math.floor(key / ENTRY_SCALE);
        entries[s] = key - larger[s] * ENTRY_SCALE;
      }
    }
  }

  /**
   * For every entry, the smallest entry with the same pair (`first`) and the
   * next larger one (`next`, -1 after the last): walking all users of every
   * pair in O(n) instead of a lookup per entry.
   */
  chains(): { first: Int32Array; next: Int32Array } {
    const count = this.entries.length,
      first = new Int32Array(count),
      next = new Int32Array(count).fill(-1);
    const { start, larger, entries } = this;
    for (let v = 0; v + 1 < start.length; v++) {
      const low = start[v],
        high = start[v + 1];
      for (let s = low; s < high; s++) {
        const entry = entries[s];
        first[entry] = entry;
        if (high - low > SORTED_BUCKET) {
          // Sorted by (larger, entry): the same pair's entries are adjacent.
          if (s > low && larger[s - 1] === larger[s]) {
            first[entry] = first[entries[s - 1]];
            next[entries[s - 1]] = entry;
          }
          continue;
        }
        // Small buckets are in entry order: link to the latest earlier entry with this pair.
        for (let t = s - 1; t >= low; t--) {
          if (larger[t] !== larger[s]) continue;
          first[entry] = first[entries[t]];
          next[entries[t]] = entry;
          break;
        }
      }
    }
    return { first, next };
  }

  /** The smallest entry greater than `after` with the pair {a, b}, or -1. */
  find(a: number, b: number, after = -1): number {
    const low = a < b ? a : b,
      high = a < b ? b : a;
    let slot = this.start[low];
    const end = this.start[low + 1];
    if (end - slot > SORTED_BUCKET) {
      // First slot at or past (high, after + 1).
      let top = end;
      while (slot < top) {
        const mid = (slot + top) >> 1;
        const l = this.larger[mid];
        if (l < high || (l === high && this.entries[mid] <= after)) slot = mid + 1;
        else top = mid;
      }
      return slot < end && this.larger[slot] === high ? this.entries[slot] : -1;
    }
    for (; slot < end; slot++) {
      if (this.larger[slot] === high && this.entries[slot] > after) return this.entries[slot];
    }
    return -1;
  }
}

/** Every loop edge of a level as flat arrays, in compiled order (see sectorLoops). */
export interface LoopEdges {
  count: number;
  /** Start vertex of each loop edge. */
  from: Int32Array;
  /** End vertex of each loop edge. */
  to: Int32Array;
  /** Index into sectorLoops() of the edge's loop. */
  loop: Int32Array;
  sector: Int32Array;
}

export function loopEdges(loops: readonly LoopRef[]): LoopEdges {
  const last = loops[loops.length - 1];
  const count = last ? last.firstEdge + last.loop.length : 0;
  const edges: LoopEdges = {
    count,
    from: new Int32Array(count),
    to: new Int32Array(count),
    loop: new Int32Array(count),
    sector: new Int32Array(count),
  };
  for (let l = 0; l < loops.length; l++) {
    const ref = loops[l];
    const loop = ref.loop;
    const n = loop.length;
    for (let k = 0, e = ref.firstEdge; k < n; k++, e++) {
      edges.from[e] = loop[k];
      edges.to[e] = loop[k + 1 === n ? 0 : k + 1];
      edges.loop[e] = l;
      edges.sector[e] = ref.sector;
    }
  }
  return edges;
}

/** An index of loop edges by vertex pair. */
export function loopEdgeIndex(doc: LevelDocument, edges: LoopEdges): PairIndex {
  return new PairIndex(doc.vertices.length, edges.from, edges.to);
}

/** An index of the document's edge records by vertex pair. */
export function edgeRecordIndex(doc: LevelDocument): PairIndex {
  const count = doc.edges.length;
  const from = new Int32Array(count),
    to = new Int32Array(count);
  for (let i = 0; i < count; i++) {
    from[i] = doc.edges[i].a;
    to[i] = doc.edges[i].b;
  }
  return new PairIndex(doc.vertices.length, from, to);
}

/**
 * Per loop, 1 when it is wound against the convention (an outer loop
 * clockwise or a hole counter-clockwise), so its interior is on the right.
 * Checks that compare edge directions use the corrected, "effective" direction,
 * which keeps a wrongly wound loop a warning rather than a cascade of errors.
 */
export function reversedLoops(doc: LevelDocument, loops: readonly LoopRef[]): Uint8Array {
  const reversed = new Uint8Array(loops.length);
  for (let l = 0; l < loops.length; l++) {
    const area = loopArea2(doc.vertices, loops[l].loop);
    reversed[l] = (loops[l].hole < 0 ? area < 0 : area > 0) ? 1 : 0;
  }
  return reversed;
}

/**
 * For every loop edge, in compiled order (see sectorLoops), the sector on the
 * other side, or -1 for a solid wall. An edge is a portal only when exactly
 * two loop edges use its vertex pair, with their interiors on opposite sides
 * (opposite directions, for loops wound by the convention).
 */
export function derivePortals(doc: LevelDocument): Int32Array {
  const loops = sectorLoops(doc);
  const edges = loopEdges(loops);
  const reversed = reversedLoops(doc, loops);
  const index = loopEdgeIndex(doc, edges);
  const neighbor = new Int32Array(edges.count).fill(-1);
  const { from, to } = edges;
  for (let e = 0; e < edges.count; e++) {
    const a = from[e],
      b = to[e];
    if (a === b) continue;
    let other = -1;
    let users = 0;
    for (let m = index.find(a, b); m >= 0; m = index.find(a, b, m)) {
      users++;
      if (m !== e) other = m;
    }
    if (users !== 2) continue;
    const sameDirection = from[other] === a;
    const sameWinding = reversed[edges.loop[e]] === reversed[edges.loop[other]];
    if (sameDirection !== sameWinding) neighbor[e] = edges.sector[other];
  }
  return neighbor;
}
