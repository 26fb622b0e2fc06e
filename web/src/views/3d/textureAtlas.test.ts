// The texture atlas for a Freedoom map: every texture and flat MAP01 uses, packed
// without overlap, each tile the composed texture's own pixels.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { importMap } from "../../import/index";
import { composeTexture, PatchCache, readWadGraphics } from "../../import/graphics";
import { readWad } from "../../import/wad";
import { createRoomLevel } from "../../level/create";
import { ATLAS_WIDTH, buildAtlas } from "./textureAtlas";
import { SKY_FLAT } from "./sectorMesh";
import { materialNames, skyTexture } from "./textureClient";
import { describeAtlasGaps } from "./view3dPane";

const wad = new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad"));

describe("buildAtlas", () => {
  it("packs every texture and flat of freedoom2 MAP01 without overlap, each tile its texture's pixels", () => {
    const doc = importMap(wad, "MAP01").document;
    const names = materialNames(doc);
    const atlas = buildAtlas(wad, [...names, "NOSUCHTX", "#ff0000", "-"]);
    expect(atlas.missing).toEqual(["NOSUCHTX"]);
    expect(atlas.problems).toEqual([]);
    expect(atlas.tiles.size).toBe(names.length);
    expect(atlas.width).toBe(ATLAS_WIDTH);
    const tiles = [...atlas.tiles.values()];
    for (const [i, a] of tiles.entries()) {
      expect(a.x + a.width <= atlas.width && a.y + a.height <= atlas.height).toBe(true);
      for (const b of tiles.slice(i + 1)) {
        const apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y || b.y + b.height <= a.y;
        expect(apart).toBe(true);
      }
    }
    // A wall texture's tile holds its composed palette indices and mask.
    const w = readWad(wad);
    const g = readWadGraphics(w, wad);
    const wall = names.find((n) => g.textures.has(n))!;
    const tile = atlas.tiles.get(wall)!;
    const image = composeTexture(g.textures.get(wall)!, (i) => new PatchCache(w, wad, []).get(g.patchNames[i]));
    for (const row of [0, Math.floor(tile.height / 2), tile.height - 1]) {
      for (let col = 0; col < tile.width; col++) {
        const at = ((tile.y + row) * atlas.width + tile.x + col) * 4;
        expect([atlas.texels[at], atlas.texels[at + 3]]).toEqual([image.pixels[row * tile.width + col], image.opaque[row * tile.width + col] ? 255 : 0]);
      }
    }
    // The light table's row 0 is the palette; each darker row is no brighter than the one before.
    expect([...atlas.lightTable.subarray(0, 3)]).toEqual([...g.palette!.subarray(g.colormap![0] * 3, g.colormap![0] * 3 + 3)]);
    const brightness = (level: number) => atlas.lightTable.subarray(level * 1024, (level + 1) * 1024).reduce((s, v, i) => (i % 4 === 3 ? s : s + v), 0);
    for (let level = 1; level < 32; level++) expect(brightness(level)).toBeLessThanOrEqual(brightness(level - 1));
    expect(brightness(31)).toBeLessThan(brightness(0) * 0.2);
  });
});

describe("the sky", () => {
  it("is the map's sky texture by the game's rule, and is in the atlas when a ceiling is sky", () => {
    const doc = importMap(wad, "MAP01").document;
    const sky = (source: string) => skyTexture({ ...doc, source });
    expect([sky("freedoom2.wad MAP01"), sky("freedoom2.wad MAP11"), sky("freedoom2.wad MAP12"), sky("freedoom2.wad MAP21")]).toEqual([
      "SKY1",
      "SKY1",
      "SKY2",
      "SKY3",
    ]);
    expect([sky("freedoom1.wad E3M4"), sky("made here")]).toEqual(["SKY3", "SKY1"]);
    expect(doc.sectors.some((s) => s.ceilingMaterial === SKY_FLAT)).toBe(true);
    expect(materialNames(doc)).toContain("SKY1");
    const rooms = createRoomLevel();
    rooms.source = "freedoom2.wad MAP15";
    expect(materialNames(rooms)).not.toContain("SKY2");
    rooms.sectors[0].ceilingMaterial = SKY_FLAT;
    expect(materialNames(rooms)).toContain("SKY2");
  });
});

describe("what the user is told about gaps in the resources", () => {
  it("names the missing textures and sprites and the first damaged lump, and nothing when all is there", () => {
    expect(describeAtlasGaps({ missing: [], problems: [] }, "freedoom2.wad")).toBeUndefined();
    const told = describeAtlasGaps({ missing: ["MYRED", "TROOA*", "A", "B", "C", "D", "E", "F"], problems: ["PNAMES at byte 4: too short"] }, "mine.wad");
    expect(told).toBe(
      "7 textures this level names are not in mine.wad (drawn as a magenta checker): MYRED, A, B, C, D, E and 1 more; " +
        "1 thing sprite is missing (those things are left out of the 3D view): TROO; mine.wad has 1 damaged graphics lump: PNAMES at byte 4: too short.",
    );
  });
});
