import { describe, expect, it } from "vitest";
import { createGridLevel, createRoomLevel } from "./create";
import { LevelPacker, packLevel, packedSize } from "./pack";
import { EdgeFlag } from "./types";

describe("packLevel", () => {
  it("writes the two-room level field by field (docs/compiled-level.md)", () => {
    const doc = createRoomLevel();
    const blob = packLevel(doc);
    // V = 10, S = 2, L = 3 (room 0 outer; room 1 outer and pillar hole), E = 12.
    const total = 32 + 8 * 10 + 24 * 2 + 8 * 3 + 12 * 12;
    expect(total).toBe(328);
    expect(blob.length).toBe(total);
    expect(packedSize(doc)).toBe(total);
    const view = new DataView(blob.buffer, blob.byteOffset, blob.byteLength);
    const u32 = (offset: number) => view.getUint32(offset, true);
    const i32 = (offset: number) => view.getInt32(offset, true);

    // Header.
    expect(String.fromCharCode(...blob.slice(0, 4))).toBe("WWLV");
    expect(view.getUint16(4, true)).toBe(1);
    expect(view.getUint16(6, true)).toBe(32);
    expect(u32(8)).toBe(328);
    expect([u32(12), u32(16), u32(20), u32(24), u32(28)]).toEqual([10, 2, 3, 12, 0]);

    // Vertices at 32.
    for (let v = 0; v < 10; v++) {
      expect([i32(32 + 8 * v), i32(36 + 8 * v)]).toEqual([doc.vertices[v].x, doc.vertices[v].y]);
    }

    // Sectors at 112: floor, ceiling, light, firstLoop, loopCount, flags.
    expect([i32(112), i32(116), u32(120), u32(124), u32(128), u32(132)]).toEqual([0, 128, 192, 0, 1, 0]);
    expect([i32(136), i32(140), u32(144), u32(148), u32(152), u32(156)]).toEqual([16, 128, 160, 1, 2, 0]);

    // Loops at 160: firstEdge, edgeCount.
    expect([u32(160), u32(164), u32(168), u32(172), u32(176), u32(180)]).toEqual([0, 4, 4, 4, 8, 4]);

    // Edges at 184: vertex, neighbor, flags.
    const edges = Array.from({ length: 12 }, (_, e) => [u32(184 + 12 * e), i32(188 + 12 * e), u32(192 + 12 * e)]);
    const two = EdgeFlag.TwoSided;
    expect(edges).toEqual([
      [0, -1, 0], [1, 1, two], [2, -1, 0], [3, -1, 0], // room 0: 1→2 is the portal
      [1, -1, 0], [4, -1, 0], [5, -1, 0], [2, 0, two], // room 1: 2→1 is the portal
      [6, -1, 0], [7, -1, 0], [8, -1, 0], [9, -1, 0], // pillar
    ]);
    expect(184 + 12 * 12).toBe(328);
  });

  it("packs an empty level to a bare header", () => {
    const blob = packLevel({ ...createRoomLevel(), vertices: [], sectors: [], edges: [] });
    expect(blob.length).toBe(32);
    expect(new DataView(blob.buffer).getUint32(8, true)).toBe(32);
  });

  it("sizes a large level consistently", () => {
    const doc = createGridLevel(20, 20, 3, true);
    const blob = packLevel(doc);
    expect(blob.length).toBe(packedSize(doc));
    const view = new DataView(blob.buffer);
    const edgeCount = view.getUint32(24, true);
    const sectorCount = view.getUint32(16, true);
    expect(sectorCount).toBe(401);
    // Every neighbor is -1 or a sector index.
    const edgesAt = blob.length - 12 * edgeCount;
    let portals = 0;
    for (let e = 0; e < edgeCount; e++) {
      const neighbor = view.getInt32(edgesAt + 12 * e + 4, true);
      expect(neighbor >= -1 && neighbor < sectorCount).toBe(true);
      if (neighbor >= 0) portals++;
    }
    // Each room side of 3 segments; every segment is a portal (interior walls to rooms, border to the surround).
    expect(portals).toBe(edgeCount - 4);
  });
});

describe("LevelPacker", () => {
  it("patches moved vertices and sector heights into the cached blob, byte for byte as a fresh pack", () => {
    let doc = createGridLevel(6, 5, 2, true);
    const packer = new LevelPacker();
    expect(packer.pack(doc)).toEqual(packLevel(doc));
    let seed = 12345;
    const next = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    for (let step = 0; step < 200; step++) {
      const kind = next();
      if (kind < 0.6) {
        // Move a few vertices (far enough, sometimes, to turn loops inside out: winding changes portals).
        const vertices = doc.vertices.slice();
        for (let i = 0; i < 1 + Math.floor(next() * 3); i++) {
          const v = Math.floor(next() * vertices.length);
          vertices[v] = { x: vertices[v].x + Math.round((next() - 0.5) * 400), y: vertices[v].y + Math.round((next() - 0.5) * 400) };
        }
        doc = { ...doc, vertices };
      } else if (kind < 0.9) {
        const sectors = doc.sectors.slice();
        const s = Math.floor(next() * sectors.length);
        sectors[s] = { ...sectors[s], floor: Math.round(next() * 64), ceiling: 128 + Math.round(next() * 64), light: Math.floor(next() * 256) };
        doc = { ...doc, sectors };
      } else {
        // A topology change: one loop loses a vertex (packed in full).
        const sectors = doc.sectors.slice();
        const s = Math.floor(next() * sectors.length);
        const polygon = sectors[s].polygons[0];
        if (polygon.outer.length > 3) sectors[s] = { ...sectors[s], polygons: [{ ...polygon, outer: polygon.outer.slice(1) }] };
        doc = { ...doc, sectors };
      }
      expect(packer.pack(doc), `step ${step}`).toEqual(packLevel(doc));
    }
  });
});
