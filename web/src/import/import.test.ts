import { describe, expect, it } from "vitest";
import type { LevelDocument, Loop } from "../level/types";
import { importAllMaps, importMap, listMaps, WadError, type ImportWarning } from "./index";
import { buildWad, mapLumps, squareRoom, udmfLumps, type TestLine, type TestMap } from "./testWad";

function area2(doc: LevelDocument, loop: Loop): number {
  let sum = 0;
  for (let i = 0, j = loop.length - 1; i < loop.length; j = i++) {
    const a = doc.vertices[loop[j]],
      b = doc.vertices[loop[i]];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

/** True if the loop walks from a straight to b. */
function usesEdge(loop: Loop, a: number, b: number): boolean {
  return loop.some((v, i) => v === a && loop[(i + 1) % loop.length] === b);
}

function importOne(map: TestMap, format: "doom" | "hexen" = "doom") {
  return importMap(buildWad(mapLumps("MAP01", map, format)), "MAP01");
}

function codes(warnings: ImportWarning[]): string[] {
  return warnings.map((w) => w.code);
}

function thrown(action: () => unknown): WadError {
  try {
    action();
  } catch (error) {
    if (error instanceof WadError) return error;
    throw error;
  }
  throw new Error("expected a WadError");
}

/** Two 128×128 rooms side by side, joined by the two-sided linedef 3 (1 → 2). */
const twoRooms: TestMap = {
  vertices: [
    [0, 0],
    [128, 0],
    [128, 128],
    [0, 128],
    [256, 0],
    [256, 128],
  ],
  sectors: [
    { floor: 0, ceiling: 128, light: 200, tag: 7 },
    { floor: 16, ceiling: 112, special: 9 },
  ],
  lines: [
    { v1: 1, v2: 0, front: { sector: 0, middle: "STARTAN3" } },
    { v1: 0, v2: 3, front: { sector: 0, middle: "STARTAN3" } },
    { v1: 3, v2: 2, front: { sector: 0, middle: "STARTAN3" } },
    { v1: 1, v2: 2, front: { sector: 1, lower: "STEP1" }, back: { sector: 0, upper: "BROWN1", offsetX: 8 }, special: 1, tag: 3 },
    { v1: 4, v2: 1, front: { sector: 1, middle: "STARTAN3" } },
    { v1: 2, v2: 5, front: { sector: 1, middle: "STARTAN3" } },
    { v1: 5, v2: 4, front: { sector: 1, middle: "STARTAN3" } },
  ],
  things: [
    { x: 64, y: 64, angle: 90, type: 1 },
    { x: 200, y: 64, angle: 180, type: 3004, flags: 12 },
    { x: 20, y: 20, type: 2 },
  ],
};

describe("two rooms with a two-sided linedef", () => {
  const { document, warnings } = importOne(twoRooms);

  it("keeps vertices, sectors and things as they are in the WAD", () => {
    expect(warnings).toEqual([]);
    expect(document.vertices).toEqual(twoRooms.vertices.map(([x, y]) => ({ x, y })));
    expect(document.sectors.map((s) => [s.floor, s.ceiling, s.light, s.tag, s.special])).toEqual([
      [0, 128, 200, 7, undefined],
      [16, 112, 160, undefined, 9],
    ]);
    expect(document.sectors[0].floorMaterial).toBe("FLOOR4_8");
    expect(document.sectors[0].ceilingMaterial).toBe("CEIL3_5");
    expect(document.things).toEqual([
      { x: 64, y: 64, angle: 90, type: "player-start", flags: 7 },
      { x: 200, y: 64, angle: 180, type: "doom:3004", flags: 12 },
      { x: 20, y: 20, angle: 0, type: "doom:2", flags: 7 },
    ]);
  });

  it("builds counter-clockwise loops that use the shared edge in opposite directions", () => {
    const [a, b] = document.sectors;
    expect(a.polygons).toHaveLength(1);
    expect(b.polygons).toHaveLength(1);
    expect(a.polygons[0].holes).toEqual([]);
    expect(area2(document, a.polygons[0].outer)).toBeGreaterThan(0);
    expect(area2(document, b.polygons[0].outer)).toBeGreaterThan(0);
    // Linedef 1 → 2: the front sector (1) runs 2 → 1, the back sector (0) runs 1 → 2.
    expect(usesEdge(b.polygons[0].outer, 2, 1)).toBe(true);
    expect(usesEdge(a.polygons[0].outer, 1, 2)).toBe(true);
    expect(a.polygons[0].outer).toHaveLength(4);
  });

  it("turns linedefs into edge records keyed v1 → v2 with front and back sides", () => {
    expect(document.edges).toHaveLength(7);
    expect(document.edges[3]).toEqual({
      a: 1,
      b: 2,
      flags: 4,
      special: 1,
      tag: 3,
      front: { lower: "STEP1" },
      back: { upper: "BROWN1", offsetX: 8 },
    });
    expect(document.edges[0]).toEqual({ a: 1, b: 0, flags: 1, special: 0, tag: 0, front: { middle: "STARTAN3" } });
  });

  it("reports progress from 0 to 1", () => {
    const fractions: number[] = [];
    importMap(buildWad(mapLumps("MAP01", twoRooms)), "map01", (f) => fractions.push(f));
    expect(fractions[0]).toBe(0);
    expect(fractions[fractions.length - 1]).toBe(1);
    expect([...fractions].sort((p, q) => p - q)).toEqual(fractions);
  });
});

describe("holes and pieces", () => {
  it("cuts a pillar and a nested sector out of the room as holes", () => {
    const lines: TestLine[] = [...squareRoom(0, 0)];
    for (let k = 0; k < 4; k++) lines.push({ v1: 4 + k, v2: 4 + ((k + 1) % 4), front: { sector: 0 } });
    for (let k = 0; k < 4; k++) {
      lines.push({ v1: 8 + k, v2: 8 + ((k + 1) % 4), front: { sector: 0 }, back: { sector: 1 } });
    }
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [512, 0],
        [512, 512],
        [0, 512],
        [64, 64],
        [128, 64],
        [128, 128],
        [64, 128],
        [256, 256],
        [384, 256],
        [384, 384],
        [256, 384],
      ],
      sectors: [{}, {}],
      lines,
    });
    expect(warnings).toEqual([]);
    const room = document.sectors[0].polygons;
    expect(room).toHaveLength(1);
    expect(area2(document, room[0].outer)).toBeGreaterThan(0);
    expect(room[0].holes).toHaveLength(2);
    for (const hole of room[0].holes) expect(area2(document, hole)).toBeLessThan(0);
    expect(room[0].holes.map((h) => [...h].sort((p, q) => p - q))).toEqual(
      expect.arrayContaining([
        [4, 5, 6, 7],
        [8, 9, 10, 11],
      ]),
    );
    const nested = document.sectors[1].polygons;
    expect(nested).toHaveLength(1);
    expect(nested[0].holes).toEqual([]);
    expect(area2(document, nested[0].outer)).toBeGreaterThan(0);
  });

  it("gives a hole to the smallest outer loop that contains it (island in a hole)", () => {
    // Sector 0: big room with a ring-shaped sector 1, and an island of sector 0 inside the ring.
    const lines: TestLine[] = [...squareRoom(0, 0)];
    for (let k = 0; k < 4; k++) lines.push({ v1: 4 + k, v2: 4 + ((k + 1) % 4), front: { sector: 0 }, back: { sector: 1 } });
    for (let k = 0; k < 4; k++) lines.push({ v1: 8 + k, v2: 8 + ((k + 1) % 4), front: { sector: 1 }, back: { sector: 0 } });
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [1024, 0],
        [1024, 1024],
        [0, 1024],
        [256, 256],
        [768, 256],
        [768, 768],
        [256, 768],
        [448, 448],
        [576, 448],
        [576, 576],
        [448, 576],
      ],
      sectors: [{}, {}],
      lines,
    });
    expect(warnings).toEqual([]);
    const pieces = document.sectors[0].polygons;
    expect(pieces).toHaveLength(2);
    const big = pieces.find((p) => p.outer.includes(0))!;
    const island = pieces.find((p) => p.outer.includes(8))!;
    expect(big.holes).toHaveLength(1);
    expect([...big.holes[0]].sort()).toEqual([4, 5, 6, 7]);
    expect(island.holes).toEqual([]);
    const ring = document.sectors[1].polygons;
    expect(ring).toHaveLength(1);
    expect([...ring[0].holes[0]].sort((p, q) => p - q)).toEqual([8, 9, 10, 11]);
  });

  it("keeps a disjoint two-piece sector as two polygons", () => {
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
        [512, 0],
        [576, 0],
        [576, 64],
        [512, 64],
      ],
      sectors: [{}],
      lines: [...squareRoom(0, 0), ...squareRoom(4, 0)],
    });
    expect(warnings).toEqual([]);
    expect(document.sectors[0].polygons).toHaveLength(2);
    for (const p of document.sectors[0].polygons) {
      expect(p.outer).toHaveLength(4);
      expect(area2(document, p.outer)).toBeGreaterThan(0);
    }
  });

  it("splits two pieces touching at one vertex into two simple loops", () => {
    // Squares (0,0)-(64,64) and (64,64)-(128,128) share vertex 2.
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
        [128, 64],
        [128, 128],
        [64, 128],
      ],
      sectors: [{}],
      lines: [
        { v1: 1, v2: 0, front: { sector: 0 } },
        { v1: 2, v2: 1, front: { sector: 0 } },
        { v1: 3, v2: 2, front: { sector: 0 } },
        { v1: 0, v2: 3, front: { sector: 0 } },
        { v1: 4, v2: 2, front: { sector: 0 } },
        { v1: 5, v2: 4, front: { sector: 0 } },
        { v1: 6, v2: 5, front: { sector: 0 } },
        { v1: 2, v2: 6, front: { sector: 0 } },
      ],
    });
    expect(warnings).toEqual([]);
    const loops = document.sectors[0].polygons.map((p) => [...p.outer].sort((a, b) => a - b));
    expect(loops).toEqual(
      expect.arrayContaining([
        [0, 1, 2, 3],
        [2, 4, 5, 6],
      ]),
    );
    expect(loops).toHaveLength(2);
  });
});

describe("mapping hacks", () => {
  it("closes an unclosed sector with an implicit edge and names the sector and vertices", () => {
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{}],
      lines: squareRoom(0, 0).slice(0, 3),
    });
    expect(document.sectors[0].polygons).toHaveLength(1);
    expect(document.sectors[0].polygons[0].outer).toHaveLength(4);
    expect(area2(document, document.sectors[0].polygons[0].outer)).toBeGreaterThan(0);
    const unclosed = warnings.filter((w) => w.code === "unclosed-loop");
    expect(unclosed).toHaveLength(1);
    expect(unclosed[0].message).toMatch(/sector 0 .*vertex 3 .*vertex 0/);
    expect(unclosed[0].lump).toBe("LINEDEFS");
    expect(unclosed[0].offset).toBeGreaterThan(0);
  });

  it("leaves a self-referencing linedef out of the loops", () => {
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{}],
      lines: [...squareRoom(0, 0), { v1: 0, v2: 2, front: { sector: 0 }, back: { sector: 0 } }],
    });
    expect(document.sectors[0].polygons).toEqual([{ outer: expect.any(Array), holes: [] }]);
    expect(document.sectors[0].polygons[0].outer).toHaveLength(4);
    expect(document.edges).toHaveLength(5);
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatchObject({ code: "self-referencing-linedef", severity: "info", index: 4, lump: "LINEDEFS" });
  });

  it("rebuilds a self-referencing sector and cuts it out of the sector around it", () => {
    const lines: TestLine[] = [...squareRoom(0, 0)];
    for (let k = 0; k < 4; k++) {
      lines.push({ v1: 4 + ((k + 1) % 4), v2: 4 + k, front: { sector: 1 }, back: { sector: 1 } });
    }
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [512, 0],
        [512, 512],
        [0, 512],
        [128, 128],
        [256, 128],
        [256, 256],
        [128, 256],
      ],
      sectors: [{}, { floor: -24 }],
      lines,
    });
    expect(codes(warnings)).toContain("self-referencing-sector");
    const water = document.sectors[1].polygons;
    expect(water).toHaveLength(1);
    expect(area2(document, water[0].outer)).toBeGreaterThan(0);
    expect(document.sectors[0].polygons[0].holes).toHaveLength(1);
    expect(area2(document, document.sectors[0].polygons[0].holes[0])).toBeLessThan(0);
  });

  it("skips zero-length linedefs and bad vertex indices, naming lump, offset and record", () => {
    const lines: TestLine[] = [...squareRoom(0, 0), { v1: 1, v2: 1, front: { sector: 0 } }, { v1: 0, v2: 99, front: { sector: 0 } }];
    const wad = buildWad(
      mapLumps("MAP01", {
        vertices: [
          [0, 0],
          [64, 0],
          [64, 64],
          [0, 64],
        ],
        sectors: [{}],
        lines,
      }),
    );
    const { document, warnings } = importMap(wad, "MAP01");
    expect(document.edges).toHaveLength(4);
    expect(document.sectors[0].polygons[0].outer).toHaveLength(4);
    const lineLump = listMaps(wad)[0].lumps.get("LINEDEFS")!;
    expect(warnings).toEqual([
      expect.objectContaining({ code: "zero-length-linedef", lump: "LINEDEFS", index: 4, offset: lineLump.offset + 4 * 14 }),
      expect.objectContaining({ code: "bad-vertex-index", lump: "LINEDEFS", index: 5, offset: lineLump.offset + 5 * 14 }),
    ]);
    expect(warnings[1].message).toContain(`LINEDEFS (map MAP01) record 5 at byte offset ${lineLump.offset + 70}`);
  });

  it("merges vertices at the same position so loops close, keeping every vertex", () => {
    const lines = squareRoom(0, 0);
    lines[3] = { ...lines[3], v2: 4 }; // ends on vertex 4, which sits where vertex 3 is
    lines[2] = { ...lines[2], v1: 3 };
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
        [0, 64],
      ],
      sectors: [{}],
      lines,
    });
    expect(document.vertices).toHaveLength(5);
    expect(codes(warnings)).toEqual(["merged-duplicate-vertex"]);
    expect(document.sectors[0].polygons[0].outer).toHaveLength(4);
  });

  it("keeps a sector that no sidedef uses with no polygons, and warns", () => {
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{}, { floor: 8 }],
      lines: squareRoom(0, 0),
    });
    expect(document.sectors).toHaveLength(2);
    expect(document.sectors[1].polygons).toEqual([]);
    expect(warnings).toEqual([expect.objectContaining({ code: "sector-without-sides", lump: "SECTORS", index: 1 })]);
  });

  it("leaves out a side whose sidedef or sector does not exist", () => {
    const lines: TestLine[] = squareRoom(0, 0);
    lines[0] = { ...lines[0], front: undefined, frontIndex: 500 };
    lines[1] = { ...lines[1], front: { sector: 42 } };
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{}],
      lines,
    });
    expect(codes(warnings)).toEqual(expect.arrayContaining(["bad-sidedef-index", "bad-sector-index", "unclosed-loop"]));
    expect(document.edges).toHaveLength(4);
    expect(document.edges[0].front).toBeUndefined();
    expect(document.sectors[0].polygons).toHaveLength(1);
  });

  it("clamps light levels to 0..255", () => {
    const { document, warnings } = importOne({
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{ light: 256 }],
      lines: squareRoom(0, 0),
    });
    expect(document.sectors[0].light).toBe(255);
    expect(codes(warnings)).toEqual(["light-out-of-range"]);
  });
});

describe("listing maps", () => {
  it("finds ExMy, MAPxx, other markers followed by map lumps, and UDMF maps", () => {
    const room: TestMap = {
      vertices: [
        [0, 0],
        [64, 0],
        [64, 64],
        [0, 64],
      ],
      sectors: [{}],
      lines: squareRoom(0, 0),
    };
    const wad = buildWad([
      { name: "PLAYPAL", data: new Uint8Array(16) },
      ...mapLumps("E1M1", room),
      ...mapLumps("MAP07", room, "hexen"),
      ...mapLumps("MYLEVEL", room),
      ...udmfLumps("START", 'namespace = "doom";'),
      { name: "ENDOOM", data: new Uint8Array(8) },
    ]);
    expect(listMaps(wad).map((m) => [m.name, m.format])).toEqual([
      ["E1M1", "doom"],
      ["MAP07", "hexen"],
      ["MYLEVEL", "doom"],
      ["START", "udmf"],
    ]);
    const all = importAllMaps(wad);
    expect(all.map((m) => [m.name, m.result?.document.sectors.length, m.error])).toEqual([
      ["E1M1", 1, undefined],
      ["MAP07", 1, undefined],
      ["MYLEVEL", 1, undefined],
      ["START", 0, undefined],
    ]);
  });

  it("says which maps exist when asked for one that does not", () => {
    const wad = buildWad(mapLumps("MAP01", twoRooms));
    expect(thrown(() => importMap(wad, "MAP02")).message).toContain("MAP01");
  });
});

describe("WadError", () => {
  const good = () => buildWad(mapLumps("MAP01", twoRooms));

  it("rejects a file too small for the header", () => {
    const error = thrown(() => listMaps(new Uint8Array(5)));
    expect(error.lump).toBe("header");
    expect(error.message).toMatch(/5 bytes.*12-byte WAD header/);
  });

  it("rejects bad magic", () => {
    const bytes = good();
    bytes.set([0x5a, 0x49, 0x50, 0x21], 0);
    expect(thrown(() => listMaps(bytes)).message).toMatch(/bad magic "ZIP!" at byte offset 0/);
  });

  it("rejects a directory past the end of the file", () => {
    const bytes = good().subarray(0, 200);
    const error = thrown(() => listMaps(bytes));
    expect(error.lump).toBe("directory");
    expect(error.message).toMatch(/but the file is only 200 bytes/);
  });

  it("rejects a lump past the end of the file, naming the lump, map, entry, offset and size", () => {
    const bytes = good();
    const view = new DataView(bytes.buffer);
    const map = listMaps(bytes)[0];
    const lump = map.lumps.get("LINEDEFS")!;
    const entry = view.getInt32(8, true) + lump.entry * 16;
    view.setInt32(entry + 4, 1_000_000, true);
    const error = thrown(() => importMap(bytes, "MAP01"));
    expect(error.message).toBe(
      `lump LINEDEFS (map MAP01) at directory entry 2 says offset ${lump.offset} size 1000000, ` +
        `but the file is only ${bytes.length} bytes. The file is truncated or damaged.`,
    );
    expect(error.lump).toBe("LINEDEFS");
    expect(error.offset).toBe(lump.offset);
  });

  it("rejects a lump whose size is not a multiple of the record size", () => {
    const lumps = mapLumps("MAP01", twoRooms);
    const sidedefs = lumps.find((l) => l.name === "SIDEDEFS")!;
    sidedefs.data = sidedefs.data.subarray(0, sidedefs.data.length - 3);
    const bytes = buildWad(lumps);
    const offset = listMaps(bytes)[0].lumps.get("SIDEDEFS")!.offset;
    const error = thrown(() => importMap(bytes, "MAP01"));
    expect(error.message).toMatch(new RegExp(`lump SIDEDEFS \\(map MAP01\\) at byte offset ${offset} is \\d+ bytes, not a multiple of the 30-byte`));
    expect(error.offset).toBe(offset);
  });

  it("rejects a map with a missing required lump", () => {
    const lumps = mapLumps("MAP01", twoRooms).filter((l) => l.name !== "SECTORS");
    const error = thrown(() => importMap(buildWad(lumps), "MAP01"));
    expect(error.lump).toBe("SECTORS");
    expect(error.message).toMatch(/lump SECTORS \(map MAP01\) is missing/);
  });

  it("rejects a map in which no linedef is usable", () => {
    const error = thrown(() =>
      importOne({
        vertices: [[0, 0]],
        sectors: [{}],
        lines: [
          { v1: 5, v2: 6, front: { sector: 0 } },
          { v1: 0, v2: 0 },
        ],
      }),
    );
    expect(error.lump).toBe("LINEDEFS");
    expect(error.message).toMatch(/none of its 2 linedefs is usable/);
  });
});

describe("Hexen format", () => {
  it("is detected by its BEHAVIOR lump and imported with specials and arguments", () => {
    const hexenRooms: TestMap = {
      ...twoRooms,
      lines: twoRooms.lines.map((l, i) => (i === 3 ? { ...l, special: 12, args: [5, 16, 0, 0, 2] } : l)),
    };
    const wad = buildWad(mapLumps("MAP01", hexenRooms, "hexen"));
    expect(listMaps(wad)[0].format).toBe("hexen");
    const { document, warnings } = importMap(wad, "MAP01");
    expect(warnings).toEqual([]);
    expect(document.edges[3]).toMatchObject({ a: 1, b: 2, special: 12, tag: 0, args: [5, 16, 0, 0, 2] });
    expect(document.things[0]).toEqual({ x: 64, y: 64, angle: 90, type: "player-start", flags: 7 });
    expect(document.sectors[1].polygons[0].outer).toHaveLength(4);
  });

  it("explains a Hexen-sized LINEDEFS lump in a map without BEHAVIOR", () => {
    const lumps = mapLumps("MAP01", { ...twoRooms, lines: twoRooms.lines.slice(0, 6) }, "hexen").filter((l) => l.name !== "BEHAVIOR");
    // 6 linedefs × 16 bytes = 96 bytes: not a multiple of 14, so the Doom reader refuses it.
    const error = thrown(() => importMap(buildWad(lumps), "MAP01"));
    expect(error.message).toMatch(/lump LINEDEFS .* not a multiple of the 14-byte record size .*Hexen-format map without its BEHAVIOR/);
  });
});
