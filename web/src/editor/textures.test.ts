// Texture editing operations: which side faces a sector, copy and paste of
// texture properties (one undo step each), offset moves, and auto-align, whose
// offsets are checked against the 3D view's own texture coordinates: after it,
// the texture column at every corner of the run is the same on both walls
// (modulo the texture's width), so the texture continues round the room.
import { describe, expect, it } from "vitest";
import { createEmptyLevel, derivePortals, EdgeFlag, type LevelDocument } from "../level";
import { buildSectorMesh, sectorEdgeOffsets } from "../views/3d/sectorMesh";
import { EditorStore } from "./store";
import { commands } from "./commands";
import { autoAlign, copySide, moveOffsets, pasteOnSectors, pasteOnSides, sideAt, sideFacing, sidesOfEdges } from "./ops/textures";
import { expectOk } from "./testing";

const WIDTH = 64;

/**
 * One room, counter-clockwise, with walls of lengths that are no multiple of
 * 64 (one diagonal, 50 × √2 units long); every wall's side carries STARTAN3
 * except the wall 5 → 0 (BROWN1), and the wall 0 → 1 has offset 10.
 */
function room(): LevelDocument {
  const doc = createEmptyLevel("room");
  doc.vertices = [
    { x: 0, y: 0 },
    { x: 100, y: 0 },
    { x: 150, y: 50 },
    { x: 150, y: 120 },
    { x: 37, y: 120 },
    { x: 0, y: 80 },
  ];
  doc.sectors = [
    { polygons: [{ outer: [0, 1, 2, 3, 4, 5], holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "FLOOR4_8", ceilingMaterial: "CEIL3_5" },
  ];
  // Records run against the loop (b → a), so the side facing the room is the front, as the importer has them.
  doc.edges = [0, 1, 2, 3, 4, 5].map((a) => {
    const b = (a + 1) % 6;
    return { a: b, b: a, flags: 0, special: 0, tag: 0, front: { middle: a === 5 ? "BROWN1" : "STARTAN3", ...(a === 0 ? { offsetX: 10 } : {}) } };
  });
  return doc;
}

/** The texture column (u) the 3D view draws at each end of the loop wall from → to: [at from, at to]. */
function wallColumns(doc: LevelDocument, from: number, to: number): [number, number] {
  const mesh = buildSectorMesh(doc, 0, derivePortals(doc), sectorEdgeOffsets(doc));
  const surface = mesh.surfaces.find((s) => s.edge?.a === from && s.edge?.b === to)!;
  const at = (v: number) => {
    for (let t = surface.firstTriangle; t < surface.firstTriangle + surface.triangleCount; t++) {
      for (let k = 0; k < 3; k++) {
        const i = mesh.indices[3 * t + k];
        if (Math.abs(mesh.positions[3 * i] - doc.vertices[v].x) < 1e-3 && Math.abs(-mesh.positions[3 * i + 2] - doc.vertices[v].y) < 1e-3)
          return mesh.uvs[2 * i];
      }
    }
    throw new Error(`no vertex at ${v}`);
  };
  return [at(from), at(to)];
}

const wrap = (u: number) => ((Math.round(u) % WIDTH) + WIDTH) % WIDTH;

describe("sideFacing", () => {
  it("is the front of a record running against the loop, the back of one running with it, and a new front otherwise", () => {
    const doc = room();
    expect(sideFacing(doc, 0, 1)).toEqual({ pair: [1, 0], side: "front" });
    const flipped = { ...doc, edges: [{ a: 0, b: 1, flags: 0, special: 0, tag: 0 }] };
    expect(sideFacing(flipped, 0, 1)).toEqual({ pair: [0, 1], side: "back" });
    expect(sideFacing({ ...doc, edges: [] }, 0, 1)).toEqual({ pair: [1, 0], side: "front" });
  });
});

describe("copy and paste of texture properties", () => {
  it("pastes a side's textures and offsets onto the selected sides as one undo step", () => {
    const store = new EditorStore(room());
    const clip = copySide({ upper: "BIGDOOR1", lower: "STEP1", offsetX: 5, offsetY: -3 });
    const sides = sidesOfEdges(store.doc, [
      [2, 3],
      [3, 4],
    ]);
    expect(sides).toEqual([
      { pair: [3, 2], side: "front" },
      { pair: [4, 3], side: "front" },
    ]);
    expect(store.run(commands.pasteTexturesOnSides(sides, clip)).ok).toBe(true);
    for (const side of sides) expect(sideAt(store.doc, side)).toEqual({ upper: "BIGDOOR1", lower: "STEP1", offsetX: 5, offsetY: -3 });
    store.undo();
    expect(sideAt(store.doc, sides[0])).toEqual({ middle: "STARTAN3" });
    expect(sideAt(store.doc, sides[1])).toEqual({ middle: "STARTAN3" });
  });

  it("pastes flats on sectors, one surface when a floor or ceiling was picked, and refuses the wrong kind", () => {
    const doc = room();
    const both = expectOk(pasteOnSectors(doc, [0], { kind: "flats", floorMaterial: "NUKAGE1", ceilingMaterial: "F_SKY1" }));
    expect([both.sectors[0].floorMaterial, both.sectors[0].ceilingMaterial]).toEqual(["NUKAGE1", "F_SKY1"]);
    const ceiling = expectOk(pasteOnSectors(doc, [0], { kind: "flats", floorMaterial: "NUKAGE1" }, "ceiling"));
    expect([ceiling.sectors[0].floorMaterial, ceiling.sectors[0].ceilingMaterial]).toEqual(["FLOOR4_8", "NUKAGE1"]);
    expect(pasteOnSides(doc, [sideFacing(doc, 0, 1)], { kind: "flats", floorMaterial: "NUKAGE1" }).ok).toBe(false);
    expect(pasteOnSectors(doc, [0], copySide({ middle: "STARTAN3" })).ok).toBe(false);
  });
});

describe("moveOffsets", () => {
  it("moves from the given document's offsets, so a drag previewed from its start is one step; zero offsets leave the side", () => {
    const store = new EditorStore(room());
    const side = sideFacing(store.doc, 0, 1);
    store.begin("Align");
    for (const dx of [3, 9, 17.4]) store.preview(moveOffsets(store.transactionStart!, side, dx, -4));
    expect(store.commit().ok).toBe(true);
    expect(sideAt(store.doc, side)).toEqual({ middle: "STARTAN3", offsetX: 27, offsetY: -4 });
    expect(store.undo()).toBe(true);
    expect(sideAt(store.doc, side)).toEqual({ middle: "STARTAN3", offsetX: 10 });
    expect(sideAt(expectOk(moveOffsets(store.doc, side, -10, 0)), side)).toEqual({ middle: "STARTAN3" });
  });
});

describe("autoAlign", () => {
  it("gives each wall of the run the running length modulo the width, and the 3D view's texture then continues at every corner", () => {
    const doc = room();
    const result = autoAlign(doc, 1, 2, "STARTAN3", WIDTH);
    const after = expectOk(result);
    // From the wall 1 → 2 (offset 0) right along the loop's reverse (0 → 1 starts where 1 → 2 ends) and left (2 → 3 …),
    // through every STARTAN3 wall; BROWN1's wall 5 → 0 stops both walks.
    expect(result.aligned).toBe(4);
    const length = (a: number, b: number) => Math.hypot(doc.vertices[b].x - doc.vertices[a].x, doc.vertices[b].y - doc.vertices[a].y);
    const offset = (a: number, b: number) => sideAt(after, sideFacing(after, a, b))?.offsetX ?? 0;
    // Seen from inside, a wall's left end is its loop edge's `to`: the next wall to the right is the previous loop edge.
    expect(offset(1, 2)).toBe(0);
    expect(offset(0, 1)).toBe(wrap(length(1, 2)));
    expect(offset(2, 3)).toBe(wrap(-length(2, 3)));
    expect(offset(3, 4)).toBe(wrap(-length(2, 3) - length(3, 4)));
    expect(offset(4, 5)).toBe(wrap(-length(2, 3) - length(3, 4) - length(4, 5)));
    expect(offset(5, 0)).toBe(0); // another texture: untouched
    // What the renderer draws: where two aligned walls meet, the same texture column (within the rounding of one texel).
    for (const [left, right] of [
      [
        [0, 1],
        [1, 2],
      ],
      [
        [1, 2],
        [2, 3],
      ],
      [
        [2, 3],
        [3, 4],
      ],
      [
        [3, 4],
        [4, 5],
      ],
    ] as const) {
      // The wall on the right (left[]) ends, at its `from`, where the one on its left (right[]) starts, at its `to`... read along the loop.
      const here = wallColumns(after, left[0], left[1])[1];
      const there = wallColumns(after, right[0], right[1])[0];
      const gap = (((here - there) % WIDTH) + WIDTH) % WIDTH;
      expect(Math.min(gap, WIDTH - gap)).toBeLessThanOrEqual(1);
    }
  });

  it("refuses without the texture's width or a neighbour carrying it, and is one undo step", () => {
    const doc = room();
    expect(autoAlign(doc, 1, 2, "STARTAN3", 0).ok).toBe(false);
    expect(autoAlign(doc, 5, 0, "BROWN1", 64)).toMatchObject({ ok: false, message: "No wall next to this one carries BROWN1; nothing to align." });
    const store = new EditorStore(doc);
    expect(store.run(commands.autoAlign(1, 2, "STARTAN3", WIDTH)).ok).toBe(true);
    store.undo();
    expect(store.doc.edges).toEqual(doc.edges);
  });
});

/**
 * Two rooms side by side: the west one has STARTAN3 on
 * its three walls (the north one lower unpegged, the west one at offset y 5;
 * floor 0, ceiling 144, so pegged and unpegged walls differ)
 * and on the upper and lower of its portal to the east room (floor 24,
 * ceiling 104): four pegging cases with different heights of row 0.
 */
function pegged(): LevelDocument {
  const doc = createEmptyLevel("pegged");
  doc.vertices = [
    { x: 0, y: 0 },
    { x: 256, y: 0 },
    { x: 256, y: 256 },
    { x: 0, y: 256 },
    { x: 512, y: 0 },
    { x: 512, y: 256 },
  ];
  const sector = (outer: number[], floor: number, ceiling: number) => ({
    polygons: [{ outer, holes: [] }],
    floor,
    ceiling,
    light: 160,
    floorMaterial: "F",
    ceilingMaterial: "C",
  });
  doc.sectors = [sector([0, 1, 2, 3], 0, 144), sector([1, 4, 5, 2], 24, 104)];
  const wall = (a: number, b: number, flags: number, front: object) => ({ a, b, flags, special: 0, tag: 0, front });
  doc.edges = [
    wall(1, 0, 0, { middle: "STARTAN3" }),
    { a: 2, b: 1, flags: EdgeFlag.TwoSided, special: 0, tag: 0, front: { upper: "STARTAN3", lower: "STARTAN3" } },
    wall(3, 2, EdgeFlag.LowerUnpegged, { middle: "STARTAN3" }),
    wall(0, 3, 0, { middle: "STARTAN3", offsetY: 5 }),
  ];
  return doc;
}

/** The height of texture row 0 the 3D view draws on a wall part seen from sector 0 (v + z at any of its vertices). */
function drawnRowZero(doc: LevelDocument, from: number, to: number, kind: "wall" | "upper" | "lower"): number {
  const mesh = buildSectorMesh(doc, 0, derivePortals(doc), sectorEdgeOffsets(doc), () => 128);
  const surface = mesh.surfaces.find((s) => s.edge?.a === from && s.edge?.b === to && s.kind === kind)!;
  const i = mesh.indices[3 * surface.firstTriangle];
  return mesh.uvs[2 * i + 1] + mesh.positions[3 * i + 1];
}

describe("autoAlign in y", () => {
  it("puts texture row 0 at the same height on every wall of the run, by each wall's pegging, as the 3D view draws it", () => {
    const doc = pegged();
    const parts = [
      [0, 1, "wall"],
      [1, 2, "upper"],
      [2, 3, "wall"],
    ] as const;
    const mod = (v: number) => ((v % 128) + 128) % 128;
    const start = drawnRowZero(doc, 3, 0, "wall");
    // Before: the four cases put row 0 at different heights.
    expect(parts.some(([a, b, kind]) => mod(drawnRowZero(doc, a, b, kind)) !== mod(start))).toBe(true);
    const after = expectOk(autoAlign(doc, 3, 0, "STARTAN3", WIDTH, 128, "middle"));
    expect(drawnRowZero(after, 3, 0, "wall")).toBe(start); // the wall started from keeps its offsets
    for (const [a, b, kind] of parts) expect(mod(drawnRowZero(after, a, b, kind))).toBe(mod(start));
    // Each is an offset within the texture's height.
    for (const e of after.edges) for (const side of [e.front, e.back]) if (side?.offsetY !== undefined) expect(side.offsetY).toBeGreaterThanOrEqual(0);
    // Without the texture's height, y offsets stay as they were.
    expect(expectOk(autoAlign(doc, 3, 0, "STARTAN3", WIDTH)).edges.map((e) => e.front?.offsetY)).toEqual([undefined, undefined, undefined, 5]);
  });
});

describe("sidesOfEdges", () => {
  it("gives both sides of a portal without a record one record to share, so a paste reaches both", () => {
    const doc = createEmptyLevel("two rooms");
    doc.vertices = [
      { x: 0, y: 0 },
      { x: 64, y: 0 },
      { x: 64, y: 64 },
      { x: 0, y: 64 },
      { x: 128, y: 0 },
      { x: 128, y: 64 },
    ];
    const sector = (outer: number[]) => ({ polygons: [{ outer, holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "F", ceilingMaterial: "C" });
    doc.sectors = [sector([0, 1, 2, 3]), sector([1, 4, 5, 2])];
    const sides = sidesOfEdges(doc, [[1, 2]]);
    expect(sides.map((s) => s.side)).toEqual(["front", "back"]);
    expect(new Set(sides.map((s) => s.pair.join("-"))).size).toBe(1);
    const pasted = expectOk(pasteOnSides(doc, sides, copySide({ middle: "MIDGRATE" })));
    expect(pasted.edges).toHaveLength(1);
    expect([pasted.edges[0].front, pasted.edges[0].back]).toEqual([{ middle: "MIDGRATE" }, { middle: "MIDGRATE" }]);
  });
});
