// Packs a level document into the compiled level blob the C core loads.
// The layout is specified byte by byte in docs/compiled-level.md; this is its
// only writer. Pack only documents that validated without errors.

import type { LevelDocument } from "./types";
import { derivePortals, edgeRecordIndex } from "./topology";

export const PACKED_MAGIC = "WWLV";
export const PACKED_VERSION = 1;
export const PACKED_HEADER_SIZE = 32;
export const PACKED_VERTEX_SIZE = 8;
export const PACKED_SECTOR_SIZE = 24;
export const PACKED_LOOP_SIZE = 8;
export const PACKED_EDGE_SIZE = 12;

/** Element counts of the compiled form. */
export interface PackedCounts {
  vertices: number;
  sectors: number;
  loops: number;
  edges: number;
}

export function packedCounts(doc: LevelDocument): PackedCounts {
  let loops = 0;
  let edges = 0;
  for (const sector of doc.sectors) {
    for (const polygon of sector.polygons) {
      loops += 1 + polygon.holes.length;
      edges += polygon.outer.length;
      for (const hole of polygon.holes) edges += hole.length;
    }
  }
  return { vertices: doc.vertices.length, sectors: doc.sectors.length, loops, edges };
}

/** Size in bytes of the packed blob. */
export function packedSize(doc: LevelDocument): number {
  return sizeOf(packedCounts(doc));
}

function sizeOf(counts: PackedCounts): number {
  return (
    PACKED_HEADER_SIZE +
    PACKED_VERTEX_SIZE * counts.vertices +
    PACKED_SECTOR_SIZE * counts.sectors +
    PACKED_LOOP_SIZE * counts.loops +
    PACKED_EDGE_SIZE * counts.edges
  );
}

/** The compiled level blob (little-endian, see docs/compiled-level.md). */
export function packLevel(doc: LevelDocument): Uint8Array {
  const counts = packedCounts(doc);
  const size = sizeOf(counts);
  const bytes = new Uint8Array(size);
  const view = new DataView(bytes.buffer);

  for (let i = 0; i < 4; i++) bytes[i] = PACKED_MAGIC.charCodeAt(i);
  view.setUint16(4, PACKED_VERSION, true);
  view.setUint16(6, PACKED_HEADER_SIZE, true);
  view.setUint32(8, size, true);
  view.setUint32(12, counts.vertices, true);
  view.setUint32(16, counts.sectors, true);
  view.setUint32(20, counts.loops, true);
  view.setUint32(24, counts.edges, true);
  view.setUint32(28, 0, true);

  let offset = PACKED_HEADER_SIZE;
  for (const vertex of doc.vertices) {
    view.setInt32(offset, vertex.x, true);
    view.setInt32(offset + 4, vertex.y, true);
    offset += PACKED_VERTEX_SIZE;
  }

  let loopIndex = 0;
  for (const sector of doc.sectors) {
    let loopCount = 0;
    for (const polygon of sector.polygons) loopCount += 1 + polygon.holes.length;
    view.setInt32(offset, sector.floor, true);
    view.setInt32(offset + 4, sector.ceiling, true);
    view.setUint32(offset + 8, sector.light, true);
    view.setUint32(offset + 12, loopIndex, true);
    view.setUint32(offset + 16, loopCount, true);
    view.setUint32(offset + 20, 0, true);
    loopIndex += loopCount;
    offset += PACKED_SECTOR_SIZE;
  }

  let loopOffset = offset;
  let edgeOffset = offset + PACKED_LOOP_SIZE * counts.loops;
  let edgeIndex = 0;
  const neighbors = derivePortals(doc);
  const records = edgeRecordIndex(doc);

  const writeLoop = (loop: readonly number[]) => {
    view.setUint32(loopOffset, edgeIndex, true);
    view.setUint32(loopOffset + 4, loop.length, true);
    loopOffset += PACKED_LOOP_SIZE;
    const n = loop.length;
    for (let k = 0; k < n; k++) {
      const a = loop[k];
      const b = loop[k + 1 === n ? 0 : k + 1];
      view.setUint32(edgeOffset, a, true);
      view.setInt32(edgeOffset + 4, neighbors[edgeIndex], true);
      const record = records.find(a, b);
      view.setUint32(edgeOffset + 8, record < 0 ? 0 : doc.edges[record].flags, true);
      edgeOffset += PACKED_EDGE_SIZE;
      edgeIndex++;
    }
  };
  for (const sector of doc.sectors) {
    for (const polygon of sector.polygons) {
      writeLoop(polygon.outer);
      for (const hole of polygon.holes) writeLoop(hole);
    }
  }
  return bytes;
}
