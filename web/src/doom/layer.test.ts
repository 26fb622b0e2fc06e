// Resource WADs layered as Doom loads them: a PWAD's flats, patches and
// texture lumps over its IWAD's, the IWAD's where the PWAD has none; the
// resource rule names every resource the viewer has, base first.
import { describe, expect, it } from "vitest";
import { readWadGraphics } from "../import/graphics";
import { readWad, WadError } from "../import/wad";
import { createRoomLevel } from "../level/create";
import { layerWads } from "./layer";
import { sourceUrls, textureSource } from "./resources";
import { writeWad, type Lump } from "./wadFile";

const flat = (value: number) => new Uint8Array(64 * 64).fill(value);
const marker = (name: string): Lump => ({ name, data: new Uint8Array(0) });
const palette = (value: number) => new Uint8Array(768).fill(value);

const iwad = writeWad(
  [{ name: "PLAYPAL", data: palette(1) }, marker("F_START"), { name: "FLOOR1", data: flat(10) }, { name: "FLOOR2", data: flat(20) }, marker("F_END")],
  "IWAD",
);

describe("layerWads", () => {
  it("puts a PWAD's flats over its IWAD's and keeps the IWAD's palette and other flats", () => {
    const pwad = writeWad([marker("FF_START"), { name: "FLOOR2", data: flat(99) }, { name: "NEWFLAT", data: flat(5) }, marker("FF_END")]);
    const bytes = layerWads([iwad, pwad]);
    const graphics = readWadGraphics(readWad(bytes), bytes);
    expect(graphics.problems).toEqual([]);
    expect(graphics.palette?.[0]).toBe(1);
    expect([...graphics.flats.keys()].sort()).toEqual(["FLOOR1", "FLOOR2", "NEWFLAT"]);
    expect(graphics.flats.get("FLOOR1")![0]).toBe(10);
    expect(graphics.flats.get("FLOOR2")![0]).toBe(99);
  });

  it("takes the PWAD's palette when it has one, and gives one file back as it is", () => {
    const pwad = writeWad([{ name: "PLAYPAL", data: palette(7) }]);
    const bytes = layerWads([iwad, pwad]);
    expect(readWadGraphics(readWad(bytes), bytes).palette?.[0]).toBe(7);
    expect(layerWads([iwad])).toBe(iwad);
  });

  it("names the file that is not a WAD", () => {
    expect(() => layerWads([iwad, new Uint8Array(20)], ["freedoom2.wad", "broken.wad"])).toThrow(WadError);
    expect(() => layerWads([iwad, new Uint8Array(20)], ["freedoom2.wad", "broken.wad"])).toThrow(/^broken\.wad: header: bad magic/);
  });
});

describe("a level's resources layered", () => {
  const sha = (c: string) => c.repeat(64);
  it("lists every resource the viewer has, base first, and names them all", () => {
    const base = { name: "freedoom2.wad", size: 1, sha256: sha("a") };
    const mine = { name: "mine.wad", size: 2, sha256: sha("b") };
    const source = textureSource({ ...createRoomLevel(), resources: [base, mine] }, new Set([sha("b")]));
    expect(sourceUrls(source.url!)).toEqual(["/resources/freedoom2.wad", `idb:${sha("b")}`]);
    expect(source.name).toBe("freedoom2.wad + mine.wad");
    expect(source.missing).toEqual([]);
    // Without the kept PWAD the IWAD alone gives the textures, and the PWAD is named as missing.
    const partial = textureSource({ ...createRoomLevel(), resources: [base, mine] }, new Set());
    expect(partial.url).toBe("/resources/freedoom2.wad");
    expect(partial.missing).toEqual([mine]);
  });
});
