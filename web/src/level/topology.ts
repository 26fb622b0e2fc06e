// Sector loops in compiled order, edge keys, and derived portals.
// Portals are never stored: an edge walked by two sectors in opposite
// directions is a portal between them.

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

/**
 * For every loop edge, in compiled order (see sectorLoops), the sector on the
 * other side, or -1 for a solid wall. An edge is a portal only when exactly
 * two loop edges use its vertex pair, in opposite directions.
 */
export function derivePortals(doc: LevelDocument): Int32Array {
  const loops = sectorLoops(doc);
  const last = loops[loops.length - 1];
  const edgeCount = last ? last.firstEdge + last.loop.length : 0;
  const neighbor = new Int32Array(edgeCount).fill(-1);
  // First user of each vertex pair; the partner array links the second user.
  const firstUse = new Map<number, number>();
  const partner = new Int32Array(edgeCount).fill(-1);
  const sectorOf = new Int32Array(edgeCount);
  const forward = new Uint8Array(edgeCount);
  for (const ref of loops) {
    const loop = ref.loop;
    const n = loop.length;
    for (let k = 0; k < n; k++) {
      const index = ref.firstEdge + k;
      const a = loop[k];
      const b = loop[k + 1 === n ? 0 : k + 1];
      sectorOf[index] = ref.sector;
      forward[index] = a < b ? 1 : 0;
      const key = edgeKey(a, b);
      const first = firstUse.get(key);
      if (first === undefined) {
        firstUse.set(key, index);
      } else if (first >= 0 && partner[first] < 0) {
        partner[first] = index;
        if (forward[first] !== forward[index]) {
          neighbor[first] = ref.sector;
          neighbor[index] = sectorOf[first];
        }
      } else if (first >= 0) {
        // A third user: the edge is invalid and no portal at all.
        neighbor[first] = -1;
        neighbor[partner[first]] = -1;
        firstUse.set(key, -1);
      }
    }
  }
  return neighbor;
}
