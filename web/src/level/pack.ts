// Packs a level document into the compiled level blob the C core loads.
// The layout is specified byte by byte in docs/compiled-level.md; this is its
// only writer. Pack only documents that validated without errors.

import type { LevelDocument } from "./types";
import { compileLevelScripts, SCRIPT_LIMITS } from "../script/index";
import { sameRecords } from "./compare";
import { loopArea2 } from "./geometry";
import { derivePortals, edgeRecordIndex, reversedLoops, sectorLoops, type LoopRef } from "./topology";

export const PACKED_MAGIC = "WWLV";
export const PACKED_VERSION = 1;
/** The version of a blob with a script section (docs/compiled-level.md "Scripts"). */
export const PACKED_VERSION_SCRIPTS = 2;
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

/**
 * The script section of a document: its scripts compiled against its sectors,
 * tags and units (web/src/script/), or null when it has none or they have
 * errors (the level then runs without scripts; `wrightwood check` and the
 * editor show the errors).
 */
export function packedScripts(doc: LevelDocument): Uint8Array | null {
  if (!Array.isArray(doc.scripts) || doc.scripts.length === 0) return null;
  return compileLevelScripts(doc).bytes;
}

/** The compiled level blob (little-endian, see docs/compiled-level.md). */
export function packLevel(doc: LevelDocument): Uint8Array {
  const counts = packedCounts(doc);
  const scripts = packedScripts(doc);
  const geometrySize = sizeOf(counts);
  const size = geometrySize + (scripts?.length ?? 0);
  const bytes = new Uint8Array(size);
  const view = new DataView(bytes.buffer);

  for (let i = 0; i < 4; i++) bytes[i] = PACKED_MAGIC.charCodeAt(i);
  view.setUint16(4, scripts ? PACKED_VERSION_SCRIPTS : PACKED_VERSION, true);
  view.setUint16(6, PACKED_HEADER_SIZE, true);
  view.setUint32(8, size, true);
  view.setUint32(12, counts.vertices, true);
  view.setUint32(16, counts.sectors, true);
  view.setUint32(20, counts.loops, true);
  view.setUint32(24, counts.edges, true);
  view.setUint32(28, scripts?.length ?? 0, true);
  if (scripts) bytes.set(scripts, geometrySize);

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

/**
 * The fields that changed between two packs of one level, as the records of the
 * core's in-place patch (wwLevel_Patch, docs/compiled-level.md "Patches").
 * Typed arrays, so they transfer to the worker without a copy.
 */
export interface LevelPatch {
  /** Per changed sector: index, floor, ceiling, light. */
  sectors: Int32Array;
  /** Per compiled edge whose flags changed: edge index (blob order), flags. */
  edges: Uint32Array;
  /** Per moved vertex: index, x, y. */
  vertices: Int32Array;
}

/**
 * One pack: how it differs from the previous pack when only fixed-offset
 * fields changed, else (first pack, a change of topology or winding) the
 * whole blob. A patch comes without a copy of the blob: a drag would copy the
 * whole level on every preview for nothing (LevelPacker.current gives it).
 */
export type PackedLevel = { patch: LevelPatch; blob: null } | { patch: null; blob: Uint8Array };

/** The typed arrays a patch holds (for transferring it). */
export function patchBuffers(patch: LevelPatch): ArrayBuffer[] {
  return [patch.sectors.buffer as ArrayBuffer, patch.edges.buffer as ArrayBuffer, patch.vertices.buffer as ArrayBuffer];
}

/**
 * Packs successive versions of one level, re-packing only what changed when
 * that is a fixed-offset field: moved vertices (8 bytes each), sector heights
 * and light (12 bytes each) and edge flags (4 bytes per compiled edge) when the
 * sectors' loops, the edge records' ends and every loop's winding are unchanged
 * (winding decides portals). Anything else is packed in full. Each call returns
 * the patch from the previous call or, packed in full, a fresh copy of the blob,
 * safe to transfer.
 */
export class LevelPacker {
  private last: PackedState | undefined;

  /** A packer whose previous pack is `bytes`, the blob of `doc` (e.g. the one just loaded), so the next edit can patch. */
  static startingFrom(doc: LevelDocument, bytes: Uint8Array): LevelPacker {
    const packer = new LevelPacker();
    packer.last = packedState(doc, bytes);
    return packer;
  }

  pack(doc: LevelDocument): PackedLevel {
    const last = this.last;
    const patch = last ? patchPacked(last, doc) : null;
    if (patch) {
      last!.doc = doc;
      return { patch, blob: null };
    }
    this.last = packedState(doc);
    return { patch: null, blob: this.last.bytes.slice() };
  }

  /** A copy of the blob of the last pack (empty before the first). */
  current(): Uint8Array {
    return this.last ? this.last.bytes.slice() : new Uint8Array(0);
  }
}

interface PackedState {
  doc: LevelDocument;
  bytes: Uint8Array;
  loops: LoopRef[];
  /** Per loop, whether it is wound against the convention (see reversedLoops). */
  reversed: Uint8Array;
  /** The loops using vertex v: loopsOfVertex[loopStart[v] .. loopStart[v + 1]). */
  loopStart: Int32Array;
  loopsOfVertex: Int32Array;
  /** The compiled edges using edge record r: edgesOfRecord[recordStart[r] .. recordStart[r + 1]); built on first use. */
  recordStart?: Int32Array;
  edgesOfRecord?: Int32Array;
}

/** Which compiled edges take their flags from each edge record (as packLevel assigns them). */
function indexRecordEdges(state: PackedState): void {
  const doc = state.doc;
  const records = edgeRecordIndex(doc);
  const recordOf: number[] = [];
  for (const ref of state.loops) {
    const n = ref.loop.length;
    for (let k = 0; k < n; k++) recordOf.push(records.find(ref.loop[k], ref.loop[k + 1 === n ? 0 : k + 1]));
  }
  const recordStart = new Int32Array(doc.edges.length + 1);
  for (const r of recordOf) if (r >= 0) recordStart[r + 1]++;
  for (let r = 0; r < doc.edges.length; r++) recordStart[r + 1] += recordStart[r];
  const fill = recordStart.slice(0, doc.edges.length);
  const edgesOfRecord = new Int32Array(recordStart[doc.edges.length]);
  recordOf.forEach((r, e) => {
    if (r >= 0) edgesOfRecord[fill[r]++] = e;
  });
  state.recordStart = recordStart;
  state.edgesOfRecord = edgesOfRecord;
}

function packedState(doc: LevelDocument, bytes = packLevel(doc)): PackedState {
  const loops = sectorLoops(doc);
  const vertexCount = doc.vertices.length;
  const loopStart = new Int32Array(vertexCount + 1);
  for (const ref of loops) for (const v of ref.loop) loopStart[v + 1]++;
  for (let v = 0; v < vertexCount; v++) loopStart[v + 1] += loopStart[v];
  const fill = loopStart.slice(0, vertexCount);
  const loopsOfVertex = new Int32Array(loopStart[vertexCount]);
  loops.forEach((ref, l) => {
    for (const v of ref.loop) loopsOfVertex[fill[v]++] = l;
  });
  return { doc, bytes, loops, reversed: reversedLoops(doc, loops), loopStart, loopsOfVertex };
}

/**
 * Updates `state.bytes` (the blob of `state.doc`) in place to the blob of `doc`
 * and returns what changed; null when that needs a full pack.
 */
function patchPacked(state: PackedState, doc: LevelDocument): LevelPatch | null {
  const before = state.doc;
  if (before.vertices.length !== doc.vertices.length || before.sectors.length !== doc.sectors.length) return null;
  // Scripts compile against sector names, tags and the unit things: any change there repacks them.
  // Edits copy the arrays they might touch (workingCopy), so the records are compared, not the arrays.
  if (!sameRecords(before.scripts, doc.scripts)) return null;
  if (doc.scripts.length > 0) {
    if (!sameRecords(before.things, doc.things)) return null;
    for (let s = 0; s < doc.sectors.length; s++)
      if (before.sectors[s].name !== doc.sectors[s].name || before.sectors[s].tag !== doc.sectors[s].tag) return null;
  }
  const flagged: number[] = [];
  if (before.edges !== doc.edges) {
    if (before.edges.length !== doc.edges.length) return null;
    for (let r = 0; r < doc.edges.length; r++) {
      const a = before.edges[r],
        b = doc.edges[r];
      if (a === b) continue;
      // Which compiled edges use a record depends on its ends; its flags are the only other packed field.
      if (a.a !== b.a || a.b !== b.b) return null;
      if (a.flags !== b.flags) flagged.push(r);
    }
  }
  const changed: number[] = [];
  for (let s = 0; s < doc.sectors.length; s++) {
    if (before.sectors[s] === doc.sectors[s]) continue;
    if (before.sectors[s].polygons !== doc.sectors[s].polygons) return null;
    const a = before.sectors[s],
      b = doc.sectors[s];
    if (a.floor !== b.floor || a.ceiling !== b.ceiling || a.light !== b.light) changed.push(s);
  }
  const moved: number[] = [];
  for (let v = 0; v < doc.vertices.length; v++) if (doc.vertices[v] !== before.vertices[v]) moved.push(v);
  // Scripts with edge handlers carry the ends no loop uses (docs/scripting.md "Edge events"): such a vertex moved recompiles them.
  const view = new DataView(state.bytes.buffer, state.bytes.byteOffset, state.bytes.byteLength);
  const scriptSize = view.getUint32(28, true);
  const scriptAt = state.bytes.byteLength - scriptSize;
  if (scriptSize > 0 && view.getUint32(scriptAt + 4, true) !== SCRIPT_LIMITS.version && moved.some((v) => state.loopStart[v + 1] === state.loopStart[v]))
    return null;
  // A loop turned inside out changes portals: pack in full.
  const windings = new Map<number, number>();
  for (const v of moved) {
    for (let m = state.loopStart[v]; m < state.loopStart[v + 1]; m++) {
      const l = state.loopsOfVertex[m];
      if (windings.has(l)) continue;
      const ref = state.loops[l];
      const area = loopArea2(doc.vertices, ref.loop);
      const reversed = (ref.hole < 0 ? area < 0 : area > 0) ? 1 : 0;
      if (reversed !== state.reversed[l]) return null;
      windings.set(l, reversed);
    }
  }
  const vertices = new Int32Array(3 * moved.length);
  moved.forEach((v, k) => {
    const p = doc.vertices[v];
    const offset = PACKED_HEADER_SIZE + PACKED_VERTEX_SIZE * v;
    view.setInt32(offset, p.x, true);
    view.setInt32(offset + 4, p.y, true);
    vertices.set([v, p.x, p.y], 3 * k);
  });
  const sectorsAt = PACKED_HEADER_SIZE + PACKED_VERTEX_SIZE * doc.vertices.length;
  const sectors = new Int32Array(4 * changed.length);
  changed.forEach((s, k) => {
    const sector = doc.sectors[s];
    const offset = sectorsAt + PACKED_SECTOR_SIZE * s;
    view.setInt32(offset, sector.floor, true);
    view.setInt32(offset + 4, sector.ceiling, true);
    view.setUint32(offset + 8, sector.light, true);
    sectors.set([s, sector.floor, sector.ceiling, sector.light], 4 * k);
  });
  if (flagged.length > 0 && !state.recordStart) indexRecordEdges(state);
  const edgeRecords: number[] = [];
  const edgeCount = view.getUint32(24, true);
  const edgesAt = scriptAt - PACKED_EDGE_SIZE * edgeCount;
  for (const r of flagged) {
    for (let m = state.recordStart![r]; m < state.recordStart![r + 1]; m++) {
      const e = state.edgesOfRecord![m];
      view.setUint32(edgesAt + PACKED_EDGE_SIZE * e + 8, doc.edges[r].flags, true);
      edgeRecords.push(e, doc.edges[r].flags);
    }
  }
  return { sectors, edges: Uint32Array.from(edgeRecords), vertices };
}
