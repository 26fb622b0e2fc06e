import { describe, expect, it } from "vitest";
import { createGridLevel, createRoomLevel } from "./create";
import { LevelPacker, packLevel, packedSize, type LevelPatch } from "./pack";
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
      [0, -1, 0],
      [1, 1, two],
      [2, -1, 0],
      [3, -1, 0], // room 0: 1→2 is the portal
      [1, -1, 0],
      [4, -1, 0],
      [5, -1, 0],
      [2, 0, two], // room 1: 2→1 is the portal
      [6, -1, 0],
      [7, -1, 0],
      [8, -1, 0],
      [9, -1, 0], // pillar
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

/** The previous blob with a patch's records written in (what the core's wwLevel_Patch does to its copy). */
function applyPatch(previous: Uint8Array, patch: LevelPatch): Uint8Array {
  const bytes = previous.slice();
  const view = new DataView(bytes.buffer);
  const vertexCount = view.getUint32(12, true);
  const edgeCount = view.getUint32(24, true);
  const sectorsAt = 32 + 8 * vertexCount;
  const edgesAt = bytes.length - 12 * edgeCount;
  for (let k = 0; k < patch.vertices.length; k += 3) {
    view.setInt32(32 + 8 * patch.vertices[k], patch.vertices[k + 1], true);
    view.setInt32(36 + 8 * patch.vertices[k], patch.vertices[k + 2], true);
  }
  for (let k = 0; k < patch.sectors.length; k += 4) {
    const at = sectorsAt + 24 * patch.sectors[k];
    view.setInt32(at, patch.sectors[k + 1], true);
    view.setInt32(at + 4, patch.sectors[k + 2], true);
    view.setUint32(at + 8, patch.sectors[k + 3], true);
  }
  for (let k = 0; k < patch.edges.length; k += 2) view.setUint32(edgesAt + 12 * patch.edges[k] + 8, patch.edges[k + 1], true);
  return bytes;
}

describe("LevelPacker", () => {
  it("patches moved vertices, sector heights and edge flags into the cached blob, byte for byte as a fresh pack, and says what changed", () => {
    let doc = createGridLevel(6, 5, 2, true);
    const packer = new LevelPacker();
    const first = packer.pack(doc);
    expect(first.blob).toEqual(packLevel(doc));
    expect(first.patch).toBeNull();
    let previous = packer.current();
    const patched = { vertices: 0, sectors: 0, edges: 0, full: 0 };
    let seed = 12345;
    const next = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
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
      } else if (kind < 0.75) {
        const sectors = doc.sectors.slice();
        const s = Math.floor(next() * sectors.length);
        sectors[s] = { ...sectors[s], floor: Math.round(next() * 64), ceiling: 128 + Math.round(next() * 64), light: Math.floor(next() * 256) };
        doc = { ...doc, sectors };
      } else if (kind < 0.9) {
        // Edge records: new flags (packed), or only a texture (nothing packed changes).
        const edges = doc.edges.slice();
        const r = Math.floor(next() * edges.length);
        edges[r] = next() < 0.7 ? { ...edges[r], flags: edges[r].flags ^ (1 << Math.floor(next() * 3)) } : { ...edges[r], front: { middle: "STARTAN3" } };
        doc = { ...doc, edges };
      } else {
        // A topology change: one loop loses a vertex (packed in full).
        const sectors = doc.sectors.slice();
        const s = Math.floor(next() * sectors.length);
        const polygon = sectors[s].polygons[0];
        if (polygon.outer.length > 3) sectors[s] = { ...sectors[s], polygons: [{ ...polygon, outer: polygon.outer.slice(1) }] };
        doc = { ...doc, sectors };
      }
      const packed = packer.pack(doc);
      const fresh = packLevel(doc);
      expect(packer.current(), `step ${step}`).toEqual(fresh);
      // A patch comes alone; a full pack brings the blob.
      expect(packed.blob === null, `step ${step}`).toBe(packed.patch !== null);
      if (packed.patch) {
        // The patch alone turns the previous blob into this one.
        expect(applyPatch(previous, packed.patch), `patch of step ${step}`).toEqual(fresh);
        patched.vertices += packed.patch.vertices.length / 3;
        patched.sectors += packed.patch.sectors.length / 4;
        patched.edges += packed.patch.edges.length / 2;
      } else {
        patched.full++;
      }
      previous = packer.current();
    }
    // Every kind of change took the patch path at least sometimes, and topology changes did not.
    expect(patched.vertices).toBeGreaterThan(20);
    expect(patched.sectors).toBeGreaterThan(10);
    expect(patched.edges).toBeGreaterThan(5);
    expect(patched.full).toBeGreaterThan(5);
  }, 30_000);

  it("on a scripted level, patches edge flags and moved loop vertices in place, as fresh packs", () => {
    const grid = createGridLevel(3, 2, 1, true);
    const withEdges = { ...grid, scripts: [{ name: "doors", source: "on use edge 0 {\n  print(1)\n}\n" }] };
    const withoutEdges = { ...grid, scripts: [{ name: "doors", source: "on start {\n  print(1)\n}\n" }] };
    for (const doc of [withEdges, withoutEdges]) {
      const packer = new LevelPacker();
      packer.pack(doc);
      // Edge flags sit before the script section: the cached blob stays a fresh pack's.
      const flagged = { ...doc, edges: doc.edges.map((e, i) => (i === 1 ? { ...e, flags: e.flags ^ EdgeFlag.Blocking } : e)) };
      expect(packer.pack(flagged).patch).not.toBeNull();
      expect(packer.current()).toEqual(packLevel(flagged));
      const moved = { ...flagged, vertices: flagged.vertices.map((v, i) => (i === flagged.edges[0].a ? { x: v.x + 4, y: v.y } : v)) };
      const packed = packer.pack(moved);
      // The edge table names the edge's vertices; the core reads a loop vertex from the level, so a drag is a patch.
      expect(packed.patch).not.toBeNull();
      expect(packer.current()).toEqual(packLevel(moved));
    }
  });

  it("on a scripted level, an edit that copies the arrays it might touch is still a patch; a new unit repacks the scripts", () => {
    const grid = createGridLevel(3, 2, 1, true);
    const doc = { ...grid, scripts: [{ name: "main", source: "on start {\n  print(1)\n}\n" }] };
    const packer = new LevelPacker();
    packer.pack(doc);
    // As the editor's operations do (workingCopy): every array copied, one sector replaced.
    const sectors = doc.sectors.slice();
    sectors[1] = { ...sectors[1], floor: sectors[1].floor + 8 };
    const raised = { ...doc, sectors, things: doc.things.slice(), edges: doc.edges.slice(), scripts: doc.scripts.slice() };
    const packed = packer.pack(raised);
    expect(packed.patch).not.toBeNull();
    expect(Array.from(packed.patch!.sectors)).toEqual([1, sectors[1].floor, sectors[1].ceiling, sectors[1].light]);
    expect(packer.current()).toEqual(packLevel(raised));
    // Scripts name units by their number: one more unit thing compiles them again.
    const unit = { type: "unit", x: 16, y: 16, angle: 0 };
    const withUnit = { ...raised, things: [...raised.things, unit] };
    expect(packer.pack(withUnit).patch).toBeNull();
    expect(packer.current()).toEqual(packLevel(withUnit));
  });

  it("starts from a blob already loaded, so the first edit after opening a level is a patch", () => {
    const doc = createGridLevel(4, 3, 1);
    const loaded = packLevel(doc);
    const packer = LevelPacker.startingFrom(doc, loaded.slice());
    const moved = { ...doc, vertices: doc.vertices.map((v, i) => (i === 5 ? { x: v.x + 8, y: v.y - 8 } : v)) };
    const packed = packer.pack(moved);
    expect(packed.patch).not.toBeNull();
    expect(Array.from(packed.patch!.vertices)).toEqual([5, moved.vertices[5].x, moved.vertices[5].y]);
    expect(applyPatch(loaded, packed.patch!)).toEqual(packLevel(moved));
  });
});
