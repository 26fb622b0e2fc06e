import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { derivePortals } from "../../level/topology";
import { EdgeFlag, type LevelDocument } from "../../level/types";
import { manyHolesLevel } from "../../../../tests/e2e/hostileLevels";
import { LevelMeshes } from "./levelMeshes";
import {
  buildSectorMesh,
  materialColor,
  middleTextureSpan,
  sectorEdgeOffsets,
  SKY_FLAT,
  wallTextureTop,
  type SectorMesh,
  type SurfaceKind,
} from "./sectorMesh";

/** Room 0 (0..128 square, floor 0, ceiling 128) with a 32x32 pillar hole; room 1 east of it, raised floor 16, lower ceiling 96. */
function rooms(): LevelDocument {
  return {
    format: "wrightwood-level",
    version: 1,
    name: "rooms",
    vertices: [
      { x: 0, y: 0 },
      { x: 128, y: 0 },
      { x: 128, y: 128 },
      { x: 0, y: 128 },
      { x: 256, y: 0 },
      { x: 256, y: 128 },
      { x: 48, y: 48 },
      { x: 48, y: 80 },
      { x: 80, y: 80 },
      { x: 80, y: 48 },
    ],
    edges: [],
    sectors: [
      { polygons: [{ outer: [0, 1, 2, 3], holes: [[6, 7, 8, 9]] }], floor: 0, ceiling: 128, light: 255, floorMaterial: "#808080", ceilingMaterial: "#404040" },
      { polygons: [{ outer: [1, 4, 5, 2], holes: [] }], floor: 16, ceiling: 96, light: 128, floorMaterial: "FLOOR4_8", ceilingMaterial: "CEIL3_5" },
    ],
    things: [],
    scripts: [],
    moves: [],
  };
}

interface Triangle {
  kind: SurfaceKind;
  normal: [number, number, number];
  area: number;
  centroid: [number, number, number];
}

function triangles(mesh: SectorMesh): Triangle[] {
  const out: Triangle[] = [];
  for (const surface of mesh.surfaces) {
    for (let t = surface.firstTriangle; t < surface.firstTriangle + surface.triangleCount; t++) {
      const p = [0, 1, 2].map((k) => {
        const i = mesh.indices[3 * t + k];
        return [mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]];
      });
      const u = p[1].map((v, i) => v - p[0][i]),
        w = p[2].map((v, i) => v - p[0][i]);
      const n: [number, number, number] = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      const len = Math.hypot(...n);
      out.push({
        kind: surface.kind,
        normal: [n[0] / len, n[1] / len, n[2] / len],
        area: len / 2,
        centroid: [0, 1, 2].map((i) => (p[0][i] + p[1][i] + p[2][i]) / 3) as [number, number, number],
      });
    }
  }
  return out;
}

const sum = (values: number[]) => values.reduce((a, b) => a + b, 0);

describe("sector meshes", () => {
  const meshes = new LevelMeshes();
  meshes.update(rooms());
  const [room0, room1] = meshes.all.map(triangles);

  it("triangulates floors and ceilings with the holes cut out, facing up and down", () => {
    const floor = room0.filter((t) => t.kind === "floor");
    const ceiling = room0.filter((t) => t.kind === "ceiling");
    expect(sum(floor.map((t) => t.area))).toBeCloseTo(128 * 128 - 32 * 32, 6);
    expect(sum(ceiling.map((t) => t.area))).toBeCloseTo(128 * 128 - 32 * 32, 6);
    for (const t of floor) expect(t.normal[1]).toBeCloseTo(1, 9);
    for (const t of ceiling) expect(t.normal[1]).toBeCloseTo(-1, 9);
    for (const t of floor) expect(t.centroid[1]).toBe(0);
    for (const t of ceiling) expect(t.centroid[1]).toBe(128);
  });

  it("builds solid walls floor to ceiling, facing into the sector (pillar walls face out of the pillar)", () => {
    const walls = room0.filter((t) => t.kind === "wall");
    // Outer walls: three sides of 128 (the east side is the portal), pillar: four sides of 32; all 128 high.
    expect(sum(walls.map((t) => t.area))).toBeCloseTo((3 * 128 + 4 * 32) * 128, 6);
    for (const t of walls) {
      expect(t.normal[1]).toBeCloseTo(0, 9);
      // A small step along the normal from the wall stays inside room 0's floor space (map y = -z).
      const x = t.centroid[0] + t.normal[0],
        y = -(t.centroid[2] + t.normal[2]);
      const inPillar = x > 48 && x < 80 && y > 48 && y < 80;
      expect(x > 0 && x < 128 && y > 0 && y < 128 && !inPillar, `wall at ${x}, ${y}`).toBe(true);
    }
  });

  it("builds the lower and upper parts of a portal where the neighbour's heights differ, from each side", () => {
    const lower0 = room0.filter((t) => t.kind === "lower");
    const upper0 = room0.filter((t) => t.kind === "upper");
    expect(sum(lower0.map((t) => t.area))).toBeCloseTo(128 * 16, 6); // step up 0 → 16
    expect(sum(upper0.map((t) => t.area))).toBeCloseTo(128 * 32, 6); // ceiling 128 → 96
    for (const t of [...lower0, ...upper0]) expect(t.normal[0]).toBeCloseTo(-1, 9); // the portal at x = 128 faces room 0 (west)
    // From room 1 the neighbour is lower and taller: no lower or upper parts.
    expect(room1.filter((t) => t.kind === "lower" || t.kind === "upper")).toEqual([]);
    expect(room1.filter((t) => t.kind === "wall").length).toBe(6);
  });

  it("lights by the sector's light level and colours texture names stably", () => {
    const bright = meshes.all[0].colors,
      dim = meshes.all[1].colors;
    expect(Math.max(...bright)).toBeGreaterThan(Math.max(...dim));
    expect(materialColor("FLOOR4_8")).toEqual(materialColor("FLOOR4_8"));
    expect(materialColor("FLOOR4_8")).not.toEqual(materialColor("CEIL3_5"));
    expect(materialColor("#ff0000")).toEqual([1, 0, 0]);
  });

  it("rebuilds only the touched sectors and their neighbours", () => {
    const level = new LevelMeshes();
    const doc = rooms();
    level.update(doc);
    const before = level.all[0];
    const edited: LevelDocument = { ...doc, sectors: doc.sectors.map((s, i) => (i === 1 ? { ...s, floor: 200 } : s)) };
    expect(level.update(edited, [1])).toEqual([0, 1]);
    expect(level.all[0]).not.toBe(before); // room 0's lower wall depends on room 1's floor
    const lower = triangles(level.all[0]).filter((t) => t.kind === "lower");
    expect(sum(lower.map((t) => t.area))).toBeCloseTo(128 * 128, 6); // clamped to room 0's ceiling
  });

  it("builds a sector with many holes (the sweep triangulation) with its whole floor facing up and its ceiling down", () => {
    // 400 pillars of 8 × 8 in a 672 × 672 room, more than SWEEP_TRIANGULATION_HOLES.
    const level = new LevelMeshes();
    level.update(manyHolesLevel(400));
    const all = triangles(level.all[0]);
    const floor = all.filter((t) => t.kind === "floor"),
      ceiling = all.filter((t) => t.kind === "ceiling");
    expect(sum(floor.map((t) => t.area))).toBeCloseTo(672 * 672 - 400 * 64, 6);
    expect(sum(ceiling.map((t) => t.area))).toBeCloseTo(672 * 672 - 400 * 64, 6);
    // n loop vertices and h holes: n + 2h - 2 triangles.
    expect(floor.length).toBe(4 + 1600 + 800 - 2);
    expect(floor.every((t) => t.normal[1] > 0.999)).toBe(true);
    expect(ceiling.every((t) => t.normal[1] < -0.999)).toBe(true);
  });

  it("builds every sector of freedoom2 MAP12, floors covering each sector's area", async () => {
    const { importMap } = await import("../../import/index");
    const wad = new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad"));
    const doc = importMap(wad, "MAP12").document;
    const level = new LevelMeshes();
    level.update(doc);
    expect(level.all.length).toBe(1692);
    let mismatched = 0;
    for (const mesh of level.all) {
      const sector = doc.sectors[mesh.sector];
      let expected = 0;
      for (const p of sector.polygons) {
        for (const [l, loop] of [p.outer, ...p.holes].entries()) {
          let a2 = 0;
          for (let i = 0; i < loop.length; i++) {
            const u = doc.vertices[loop[i]],
              v = doc.vertices[loop[(i + 1) % loop.length]];
            a2 += u.x * v.y - v.x * u.y;
          }
          expected += (l === 0 ? 1 : -1) * Math.abs(a2 / 2);
        }
      }
      const got = sum(
        triangles(mesh)
          .filter((t) => t.kind === "floor")
          .map((t) => t.area),
      );
      if (Math.abs(got - expected) > 1e-6 * Math.max(1, expected) + 0.5) mismatched++;
    }
    // Earcut may fail on a handful of degenerate Doom sectors (touching holes); never on most.
    expect(mismatched).toBeLessThan(level.all.length * 0.01);
  });
});

describe("texture alignment (Doom's pegging rules)", () => {
  const front = { floor: 0, ceiling: 128 },
    back = { floor: 24, ceiling: 96 };
  const { UpperUnpegged, LowerUnpegged } = EdgeFlag;

  it("places row 0 of each wall part where the game does", () => {
    // A one-sided wall hangs from the ceiling; lower unpegged stands it on the floor (a 72-high door track: row 0 at 72).
    expect(wallTextureTop("wall", 0, front, undefined, 72)).toBe(128);
    expect(wallTextureTop("wall", LowerUnpegged, front, undefined, 72)).toBe(72);
    // An upper part stands on the neighbour's ceiling (a door's texture moves with it); unpegged, it hangs from ours.
    expect(wallTextureTop("upper", 0, front, back, 72)).toBe(96 + 72);
    expect(wallTextureTop("upper", UpperUnpegged, front, back, 72)).toBe(128);
    // A lower part starts at the neighbour's floor; unpegged, at our ceiling (lining up with the wall above it).
    expect(wallTextureTop("lower", 0, front, back, 72)).toBe(24);
    expect(wallTextureTop("lower", LowerUnpegged, front, back, 72)).toBe(128);
  });

  it("gives each wall's corners the texture rows and columns of those rules, with the side's offsets", () => {
    // Room 0 (floor 0, ceiling 128) steps up into room 1 (floor 16, ceiling 96) across x = 128, from (128, 0) to (128, 128).
    const doc = rooms();
    doc.edges = [
      { a: 1, b: 2, flags: EdgeFlag.TwoSided | LowerUnpegged, special: 0, tag: 0, back: { lower: "STEP1", upper: "BIGDOOR2", offsetX: 8, offsetY: 4 } },
    ];
    const heights = (name: string) => (name === "STEP1" ? 16 : 128);
    const offsets = sectorEdgeOffsets(doc);
    const mesh = buildSectorMesh(doc, 0, derivePortals(doc), offsets, heights);
    const corners = (kind: SurfaceKind) => {
      const range = mesh.surfaces.find((s) => s.kind === kind)!;
      const seen = new Map<string, [number, number]>();
      for (let t = range.firstTriangle; t < range.firstTriangle + range.triangleCount; t++) {
        for (let k = 0; k < 3; k++) {
          const i = mesh.indices[3 * t + k];
          // Key: map y (= -z) and height.
          seen.set(`${-mesh.positions[3 * i + 2]},${mesh.positions[3 * i + 1]}`, [mesh.uvs[2 * i], mesh.uvs[2 * i + 1]]);
        }
      }
      return Object.fromEntries([...seen].sort());
    };
    // Seen from room 0 (west, looking east), the edge runs (128, 0) on the right to (128, 128) on the left:
    // column 0 + offsetX 8 at y = 128, 128 + 8 at y = 0. The lower part (0..16) is lower unpegged: row 0 at
    // room 0's ceiling (128), so the row at height h is 128 - h + offsetY 4.
    expect(corners("lower")).toEqual({ "0,0": [136, 132], "0,16": [136, 116], "128,0": [8, 132], "128,16": [8, 116] });
    expect(mesh.surfaces.find((s) => s.kind === "lower")!.material).toBe("STEP1");
    // The upper part (96..128) stands on room 1's ceiling: row 0 at 96 + 128.
    expect(corners("upper")).toEqual({ "0,128": [136, 100], "0,96": [136, 132], "128,128": [8, 100], "128,96": [8, 132] });
    // Floors repeat on the world grid: u = x, v = -y.
    const floor = mesh.surfaces.find((s) => s.kind === "floor")!;
    const i = mesh.indices[3 * floor.firstTriangle];
    expect([mesh.uvs[2 * i], mesh.uvs[2 * i + 1]]).toEqual([mesh.positions[3 * i], mesh.positions[3 * i + 2]]);
    expect(floor.material).toBe("#808080");
  });

  it("draws sky, not an upper wall, between two sky ceilings (Doom's sky hack)", () => {
    const doc = rooms();
    doc.sectors = doc.sectors.map((s) => ({ ...s, ceilingMaterial: SKY_FLAT }));
    doc.edges = [{ a: 1, b: 2, flags: EdgeFlag.TwoSided, special: 0, tag: 0, back: { upper: "BIGDOOR2" } }];
    const upper = () => buildSectorMesh(doc, 0, derivePortals(doc), sectorEdgeOffsets(doc)).surfaces.find((s) => s.kind === "upper")!;
    expect(upper().material).toBe(SKY_FLAT);
    doc.sectors[1] = { ...doc.sectors[1], ceilingMaterial: "CEIL3_5" };
    expect(upper().material).toBe("BIGDOOR2");
  });

  it("draws a two-sided edge's middle texture once in the opening, only when the texture is known", () => {
    // Room 0 (0..128) opens into room 1 (16..96): the opening is 16..96.
    expect(middleTextureSpan(0, { floor: 0, ceiling: 128 }, { floor: 16, ceiling: 96 }, 64, 0)).toEqual({ bottom: 32, top: 96, rowZero: 96 });
    expect(middleTextureSpan(EdgeFlag.LowerUnpegged, { floor: 0, ceiling: 128 }, { floor: 16, ceiling: 96 }, 64, 0)).toEqual({
      bottom: 16,
      top: 80,
      rowZero: 80,
    });
    // A y offset moves it; the opening clips it.
    expect(middleTextureSpan(0, { floor: 0, ceiling: 128 }, { floor: 16, ceiling: 96 }, 64, 24)).toEqual({ bottom: 56, top: 96, rowZero: 120 });
    const doc = rooms();
    doc.edges = [{ a: 1, b: 2, flags: EdgeFlag.TwoSided, special: 0, tag: 0, back: { middle: "MIDGRATE" } }];
    const build = (heights?: (m: string) => number | undefined) => buildSectorMesh(doc, 0, derivePortals(doc), sectorEdgeOffsets(doc), heights);
    expect(build().surfaces.some((s) => s.kind === "middle")).toBe(false);
    const middle = triangles(build((m) => (m === "MIDGRATE" ? 64 : undefined))).filter((t) => t.kind === "middle");
    expect(sum(middle.map((t) => t.area))).toBeCloseTo(128 * 64, 6);
    for (const t of middle) expect(t.normal[0]).toBeCloseTo(-1, 9); // faces room 0
  });
});
