import { describe, expect, it } from "vitest";
import { importMap, listMaps, parseUdmf, WadError } from "./index";
import { buildWad, udmfLumps } from "./testWad";

const room = `// A 128×128 room in UDMF.
namespace = "doom";
/* four vertices,
   one of them off the grid */
vertex { x = 0.0; y = 0.0; }
vertex { x = 128.4; y = 0; }
vertex { x = 128; y = 128; }
vertex { x = 0; y = 128.0; }

sidedef { sector = 0; texturemiddle = "startan3"; offsetx = 16; }
sidedef { sector = 0; texturemiddle = "STARTAN3"; }
sidedef { sector = 0; texturemiddle = "STARTAN3"; }
sidedef { sector = 0; texturemiddle = "STARTAN3"; }

linedef { v1 = 1; v2 = 0; sidefront = 0; blocking = true; special = 11; arg0 = 4; }
linedef { v1 = 2; v2 = 1; sidefront = 1; blocking = true; }
linedef { v1 = 3; v2 = 2; sidefront = 2; blocking = true; secret = true; }
linedef { v1 = 0; v2 = 3; sidefront = 3; blocking = true; comment = "west \\"wall\\""; }

sector {
  heightfloor = 8; heightceiling = 136;
  texturefloor = "FLOOR4_8"; textureceiling = "CEIL3_5";
  lightlevel = 192; id = 5; special = 0x9;
}

thing { x = 64.0; y = 64; angle = 270; type = 1; skill1 = true; skill2 = true; skill3 = true; skill4 = true; skill5 = true; single = true; dm = true; coop = true; }
thing { x = 32; y = 32; type = 3004; skill4 = true; ambush = true; single = true; }
`;

describe("UDMF parser", () => {
  it("reads globals, blocks, comments, strings with escapes and numbers", () => {
    const doc = parseUdmf(room);
    expect(doc.globals.get("namespace")).toBe("doom");
    expect(doc.blocks.map((b) => b.type)).toEqual([
      ...Array(4).fill("vertex"),
      ...Array(4).fill("sidedef"),
      ...Array(4).fill("linedef"),
      "sector",
      "thing",
      "thing",
    ]);
    expect(doc.blocks[1].fields.get("x")).toBe(128.4);
    expect(doc.blocks[1].line).toBe(6);
    expect(doc.blocks[11].fields.get("comment")).toBe('west "wall"');
    expect(doc.blocks[12].fields.get("special")).toBe(9);
    expect(doc.blocks[12].line).toBe(20);
  });

  it("reports syntax errors with the line number", () => {
    const text = 'namespace = "doom";\nvertex {\n  x = 0;\n  y = 0\n}\n';
    let error: unknown;
    try {
      parseUdmf(text, "TEXTMAP (map MAP01)");
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(WadError);
    expect((error as WadError).message).toMatch(/^TEXTMAP \(map MAP01\) line 5 \(byte offset \d+\): expected ';' after the value, found "}/);
  });

  it("reports an unterminated comment and a bad value", () => {
    expect(() => parseUdmf("vertex { x = 1; }\n/* never closed")).toThrow(/line 2 .*end \*\/ of the comment/);
    expect(() => parseUdmf("vertex { x = maybe; }")).toThrow(/line 1 .*expected a value/);
    expect(() => parseUdmf('thing { type = "1; }')).toThrow(/closing quote/);
  });
});

describe("UDMF maps", () => {
  const wad = buildWad(udmfLumps("MAP01", room));

  it("is listed as a UDMF map", () => {
    expect(listMaps(wad).map((m) => [m.name, m.format])).toEqual([["MAP01", "udmf"]]);
  });

  it("imports geometry, rounding non-integral coordinates with one warning", () => {
    const { document, warnings } = importMap(wad, "MAP01");
    expect(document.vertices).toEqual([
      { x: 0, y: 0 },
      { x: 128, y: 0 },
      { x: 128, y: 128 },
      { x: 0, y: 128 },
    ]);
    expect(warnings.map((w) => w.code)).toEqual(["non-integer-coordinate"]);
    expect(warnings[0]).toMatchObject({ lump: "TEXTMAP", line: 6 });
    expect(warnings[0].message).toMatch(/1 value\(s\) were not whole numbers/);
    expect(document.sectors).toEqual([
      {
        polygons: [{ outer: expect.any(Array), holes: [] }],
        floor: 8,
        ceiling: 136,
        light: 192,
        floorMaterial: "FLOOR4_8",
        ceilingMaterial: "CEIL3_5",
        tag: 5,
        special: 9,
      },
    ]);
    expect(document.sectors[0].polygons[0].outer).toHaveLength(4);
  });

  it("maps linedef and thing booleans to Doom flag bits, with the Doom-namespace tag in arg0", () => {
    const { document } = importMap(wad, "MAP01");
    expect(document.edges[0]).toEqual({ a: 1, b: 0, flags: 1, special: 11, tag: 4, front: { middle: "STARTAN3", offsetX: 16 } });
    expect(document.edges[2].flags).toBe(1 | 32);
    expect(document.things).toEqual([
      { x: 64, y: 64, angle: 270, type: "player-start", flags: 7 },
      { x: 32, y: 32, angle: 0, type: "doom:3004", flags: 4 | 8 | 32 | 64 },
    ]);
  });

  it("keeps special arguments in the Hexen-style namespaces", () => {
    const text = room.replace('namespace = "doom";', 'namespace = "zdoom";');
    const { document } = importMap(buildWad(udmfLumps("MAP01", text)), "MAP01");
    expect(document.edges[0]).toMatchObject({ special: 11, tag: 0, args: [4, 0, 0, 0, 0] });
  });

  it("turns a syntax error into a WadError naming the lump, line and file offset", () => {
    const broken = buildWad(udmfLumps("MAP01", 'namespace = "doom";\nvertex { x = 0 y = 1; }\n'));
    const textmap = listMaps(broken)[0].lumps.get("TEXTMAP")!;
    let error: WadError | undefined;
    try {
      importMap(broken, "MAP01");
    } catch (e) {
      error = e as WadError;
    }
    expect(error).toBeInstanceOf(WadError);
    expect(error!.lump).toBe("TEXTMAP");
    expect(error!.message).toMatch(/TEXTMAP \(map MAP01\) line 2/);
    expect(error!.offset).toBe(textmap.offset + 'namespace = "doom";\nvertex { x = 0 '.length);
  });
});
