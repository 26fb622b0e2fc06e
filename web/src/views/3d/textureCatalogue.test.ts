// The texture browser's catalogue of freedoom2.wad: every wall texture with its
// size and every flat, and thumbnails in the game's colours scaled to fit.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { readWadGraphics } from "../../import/graphics";
import { readWad } from "../../import/wad";
import { CatalogueReader, scaleDown } from "./textureCatalogue";

const wad = new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad"));

describe("CatalogueReader", () => {
  const reader = new CatalogueReader(wad);
  const graphics = readWadGraphics(readWad(wad), wad);

  it("lists every wall texture with its size and every flat, by name", () => {
    const { textures, flats } = reader.catalogue();
    expect(textures.length).toBe(graphics.textures.size);
    expect(flats.length).toBe(graphics.flats.size);
    expect(textures.length).toBeGreaterThan(800);
    expect(textures.find((t) => t.name === "STARTAN3")).toEqual({ name: "STARTAN3", width: 128, height: 128 });
    expect(flats).toContain("FLOOR4_8");
    expect(textures.map((t) => t.name)).toEqual([...textures.map((t) => t.name)].sort());
  });

  it("draws thumbnails that fit the box, in palette colours, and leaves out unknown names", () => {
    const [wide, flat] = [...reader.thumbnails("wall", ["BIGDOOR1", "NOSUCH"], 64), ...reader.thumbnails("flat", ["FLOOR4_8"], 64)];
    expect(wide.name).toBe("BIGDOOR1");
    const def = graphics.textures.get("BIGDOOR1")!;
    expect(Math.max(wide.width, wide.height)).toBe(64);
    expect(wide.width / wide.height).toBeCloseTo(def.width / def.height, 1);
    expect(flat).toMatchObject({ name: "FLOOR4_8", width: 64, height: 64 });
    const palette = new Set<number>();
    for (let i = 0; i < 256; i++) palette.add((graphics.palette![3 * i] << 16) | (graphics.palette![3 * i + 1] << 8) | graphics.palette![3 * i + 2]);
    for (let i = 0; i < flat.rgba.length; i += 4) expect(palette.has((flat.rgba[i] << 16) | (flat.rgba[i + 1] << 8) | flat.rgba[i + 2])).toBe(true);
  });
});

describe("scaleDown", () => {
  it("keeps small pictures, and samples the nearest texel when shrinking", () => {
    const rgba = new Uint8ClampedArray(4 * 4 * 4).map((_, i) => (i % 4 === 0 ? Math.floor(i / 4) : 255));
    expect(scaleDown(4, 4, rgba, 8).width).toBe(4);
    const half = scaleDown(4, 4, rgba, 2);
    expect([half.width, half.height]).toEqual([2, 2]);
    // Texel (1, 1) of the half-size picture is texel (3, 3) of the original (index 15).
    expect(half.rgba[(1 * 2 + 1) * 4]).toBe(15);
  });
});
