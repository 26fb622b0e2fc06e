// WAD graphics: pictures (posts, tall patches, bad lumps), texture composition
// (a patch at a negative offset, a texture wider than its patches), and all of
// freedoom2.wad's textures and flats read from Debian's freedoom package.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  composeTexture,
  decodePicture,
  PatchCache,
  PictureError,
  readTextureDefs,
  readWadGraphics,
  toRgba,
  type GraphicsProblem,
  type Picture,
} from "./graphics";
import { buildWad } from "./testWad";
import { readWad } from "./wad";

/** A picture lump: columns of posts [top, pixel indices]. */
function pictureLump(width: number, height: number, columns: [number, number[]][][], left = 0, top = 0): Uint8Array {
  const body: number[] = [];
  const offsets: number[] = [];
  for (const posts of columns) {
    offsets.push(8 + 4 * width + body.length);
    for (const [delta, pixels] of posts) body.push(delta, pixels.length, 0, ...pixels, 0);
    body.push(0xff);
  }
  const out = new Uint8Array(8 + 4 * width + body.length);
  const view = new DataView(out.buffer);
  view.setInt16(0, width, true);
  view.setInt16(2, height, true);
  view.setInt16(4, left, true);
  view.setInt16(6, top, true);
  offsets.forEach((o, i) => view.setUint32(8 + 4 * i, o, true));
  out.set(body, 8 + 4 * width);
  return out;
}

/** Rows of a picture as strings: the palette index, or "." where transparent. */
function rows(image: { width: number; height: number; pixels: Uint8Array; opaque: Uint8Array }): string[] {
  const out: string[] = [];
  for (let y = 0; y < image.height; y++) {
    let row = "";
    for (let x = 0; x < image.width; x++) row += image.opaque[y * image.width + x] ? String(image.pixels[y * image.width + x]) : ".";
    out.push(row);
  }
  return out;
}

describe("decodePicture", () => {
  it("draws each column's posts, leaves the gaps transparent, and keeps the offsets", () => {
    const p = decodePicture(
      pictureLump(
        3,
        4,
        [
          [
            [0, [1]],
            [2, [2, 3]],
          ],
          [],
          [[1, [4, 5, 6, 7]]], // runs past the bottom: the rows below are not drawn
        ],
        -5,
        9,
      ),
      "TEST",
    );
    expect(rows(p)).toEqual(["1..", "..4", "2.5", "3.6"]);
    expect([p.left, p.top]).toEqual([-5, 9]);
  });

  it("continues a post whose top is not below the previous one (tall patches)", () => {
    const p = decodePicture(
      pictureLump(1, 6, [
        [
          [2, [1]],
          [2, [2]], // 2 <= 2: starts at 2 + 2 = 4
        ],
      ]),
      "TALL",
    );
    expect(rows(p)).toEqual([".", ".", "1", ".", "2", "."]);
  });

  it("refuses a malformed lump with its name and the byte offset", () => {
    const good = pictureLump(2, 2, [[[0, [1, 1]]], [[0, [2, 2]]]]);
    expect(() => decodePicture(good.subarray(0, 12), "CUT")).toThrow(PictureError);
    expect(() => decodePicture(good.subarray(0, 12), "CUT")).toThrow(/picture CUT's 2 column offsets run past its 12 bytes/);
    const noEnd = good.slice(0, good.length - 1); // the last column loses its 0xFF
    try {
      decodePicture(noEnd, "NOEND");
      expect.unreachable();
    } catch (error) {
      expect(error).toMatchObject({ lump: "NOEND", offset: noEnd.length, message: "picture NOEND's column 1 runs past the end of the lump." });
    }
    expect(() => decodePicture(pictureLump(0, 2, []), "FLAT")).toThrow(/says 0 × 2/);
  });
});

describe("composeTexture", () => {
  const square: Picture = { ...decodePicture(pictureLump(2, 2, [[[0, [1, 2]]], [[0, [3, 4]]]]), "SQ") };

  it("clips a patch at a negative offset and leaves columns no patch covers transparent", () => {
    const texture = composeTexture(
      {
        name: "T",
        width: 4,
        height: 3,
        lump: "TEXTURE1",
        patches: [
          { x: -1, y: -1, patch: 0 },
          { x: 2, y: 1, patch: 0 },
        ],
      },
      () => square,
    );
    // Patch columns: [1,2] then [3,4]; the first placed at (-1,-1) shows only its bottom-right pixel.
    expect(rows(texture)).toEqual(["4...", "..13", "..24"]);
  });

  it("reads TEXTURE1's definitions and reports a patch number PNAMES does not have", () => {
    const lump = new Uint8Array(4 + 4 + 22 + 2 * 10);
    const view = new DataView(lump.buffer);
    view.setInt32(0, 1, true);
    view.setInt32(4, 8, true);
    lump.set([...new TextEncoder().encode("WALL")], 8);
    view.setInt16(8 + 12, 64, true);
    view.setInt16(8 + 14, 128, true);
    view.setInt16(8 + 20, 2, true);
    view.setInt16(30, -8, true); // patch 0: x -8, y 0, patch 0
    view.setInt16(40 + 4, 7, true); // patch 1: patch number 7
    const problems: GraphicsProblem[] = [];
    expect(readTextureDefs(lump, "TEXTURE1", 1, problems)).toEqual([
      { name: "WALL", width: 64, height: 128, lump: "TEXTURE1", patches: [{ x: -8, y: 0, patch: 0 }] },
    ]);
    expect(problems).toEqual([{ lump: "TEXTURE1", offset: 44, message: "TEXTURE1's texture WALL uses patch number 7, but PNAMES has 1." }]);
  });
});

describe("readWadGraphics", () => {
  it("reads every texture and flat of freedoom2.wad, composing each texture from patches it has", () => {
    const bytes = new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad"));
    const wad = readWad(bytes);
    const g = readWadGraphics(wad, bytes);
    expect(g.problems).toEqual([]);
    expect(g.palette!.length).toBe(768);
    expect([...g.palette!.slice(0, 3)]).toEqual([0, 0, 0]); // index 0 is black, as in Doom's palette
    expect(g.colormap!.length).toBeGreaterThanOrEqual(32 * 256);
    expect(g.textures.size).toBeGreaterThan(500);
    expect(g.flats.size).toBeGreaterThan(100);
    expect(g.textures.get("STARTAN3")).toMatchObject({ width: 128, height: 128 });
    const cache = new PatchCache(wad, bytes, g.problems);
    const coverage = new Map<string, number>();
    for (const def of g.textures.values()) {
      const image = composeTexture(def, (i) => cache.get(g.patchNames[i]));
      coverage.set(def.name, image.opaque.reduce((s, o) => s + o, 0) / image.opaque.length);
    }
    expect(g.problems).toEqual([]); // every patch PNAMES names decodes
    // Walls are solid; webs, glass, fences and grates (masked middle textures) are the few with holes.
    expect(coverage.get("STARTAN3")).toBe(1);
    expect(coverage.get("WEBR")).toBeLessThan(0.2);
    expect([...coverage.values()].filter((c) => c === 1).length / coverage.size).toBeGreaterThan(0.85);
    // Darker light tables give darker pixels.
    const flat = { width: 64, height: 64, pixels: g.flats.get("FLOOR0_1")!, opaque: new Uint8Array(4096).fill(1) };
    const sum = (rgba: Uint8ClampedArray) => rgba.reduce((s, v, i) => (i % 4 === 3 ? s : s + v), 0);
    expect(sum(toRgba(flat, g.palette!, g.colormap, 24))).toBeLessThan(sum(toRgba(flat, g.palette!, g.colormap, 0)) * 0.5);
  });

  it("keeps what it can read of a damaged WAD and names what it could not", () => {
    const bytes = buildWad([
      { name: "PNAMES", data: new Uint8Array([5, 0, 0, 0]) },
      { name: "F_START", data: new Uint8Array(0) },
      { name: "GOOD", data: new Uint8Array(4096).fill(7) },
      { name: "SHORT", data: new Uint8Array(100) },
      { name: "F_END", data: new Uint8Array(0) },
    ]);
    const g = readWadGraphics(readWad(bytes), bytes);
    expect([...g.flats.keys()]).toEqual(["GOOD"]);
    expect(g.patchNames).toEqual([]);
    expect(g.problems.map((p) => p.lump)).toEqual(["PLAYPAL", "PNAMES", "SHORT"]);
    expect(g.problems[1].message).toBe("PNAMES says 5 names, but holds room for 0.");
    expect(g.problems[2].message).toContain("flat SHORT is 100 bytes");
  });
});
