// The textures a level uses, packed into one atlas for the 3D view
// (docs/doom-graphics.md): wall textures composed from their patches and
// flats, kept as palette indices, with a light table that maps an index and
// one of COLORMAP's 32 light levels to a colour, as the game's renderer does.
// One atlas, one material: a sector stays one draw call. No DOM.

import { frontSpriteLump, parseSpriteRequest, spriteLumps } from "../../doom/catalog/sprites";
import { composeTexture, decodePicture, FLAT_SIZE, PatchCache, PictureError, readWadGraphics, type IndexedImage } from "../../import/graphics";
import { readWad } from "../../import/wad";

/** Where one texture lies in the atlas, in texels. */
export interface AtlasTile {
  x: number;
  y: number;
  width: number;
  height: number;
  /** Sprites only: the picture's origin (Doom's left and top offsets), texels from its left and top edges. */
  origin?: { left: number; top: number };
}

export interface TextureAtlas {
  width: number;
  height: number;
  /** Per texel: the palette index in red, 255 in alpha where opaque (0 where a texture has a hole). */
  texels: Uint8Array;
  /** LIGHT_LEVELS rows of 256 RGBA colours: row L is the palette through COLORMAP's light table L (0 brightest). */
  lightTable: Uint8Array;
  tiles: Map<string, AtlasTile>;
  /** Names asked for that the WAD has neither as a texture nor as a flat ("-" and colours aside). */
  missing: string[];
  /** The WAD's graphics problems, as sentences naming the lump. */
  problems: string[];
}

/** Atlas width in texels (every WebGL implementation takes 4096). */
export const ATLAS_WIDTH = 2048;
const MAX_ATLAS_HEIGHT = 4096;
/** A texel of gap between tiles. */
const GAP = 1;
/** COLORMAP's light levels. */
export const LIGHT_LEVELS = 32;

/** Whether a material names a texture (not a colour, not Doom's "-" for none). */
export function isTextureName(material: string): boolean {
  return material !== "" && material !== "-" && !material.startsWith("#");
}

/**
 * Reads the WAD's graphics and packs the textures and flats named in `names`
 * (shelves, tallest first), and the thing sprites asked for as "TROOA*"
 * (spriteRequest: the frame's front view, with its origin). Names the WAD
 * lacks are listed in `missing`; an atlas that would be taller than 4096
 * texels leaves the rest out the same way.
 */
export function buildAtlas(wadBytes: Uint8Array, names: Iterable<string>): TextureAtlas {
  const wad = readWad(wadBytes);
  const graphics = readWadGraphics(wad, wadBytes);
  const patches = new PatchCache(wad, wadBytes, graphics.problems);
  const images: { name: string; image: IndexedImage; origin?: AtlasTile["origin"] }[] = [];
  const missing: string[] = [];
  const sprites = spriteLumps(wad.lumps);
  for (const raw of new Set(names)) {
    if (!isTextureName(raw)) continue;
    const name = raw.toUpperCase();
    const def = graphics.textures.get(name);
    const flat = graphics.flats.get(name);
    const sprite = parseSpriteRequest(name);
    if (sprite) {
      const lump = sprites.get(frontSpriteLump(sprite, sprites.keys()) ?? "");
      try {
        const picture =
          lump && lump.offset + lump.size <= wadBytes.length ? decodePicture(wadBytes.subarray(lump.offset, lump.offset + lump.size), lump.name) : undefined;
        if (picture) images.push({ name: raw, image: picture, origin: { left: picture.left, top: picture.top } });
        else missing.push(raw);
      } catch (error) {
        if (!(error instanceof PictureError)) throw error;
        graphics.problems.push({ lump: error.lump, offset: error.offset, message: error.message });
        missing.push(raw);
      }
    } else if (def) images.push({ name: raw, image: composeTexture(def, (i) => patches.get(graphics.patchNames[i])) });
    else if (flat) images.push({ name: raw, image: { width: FLAT_SIZE, height: FLAT_SIZE, pixels: flat, opaque: new Uint8Array(flat.length).fill(1) } });
    else missing.push(raw);
  }
  images.sort((a, b) => b.image.height - a.image.height || b.image.width - a.image.width || (a.name < b.name ? -1 : 1));
  const tiles = new Map<string, AtlasTile>();
  let x = 0,
    y = 0,
    shelf = 0;
  const placed: { tile: AtlasTile; image: IndexedImage }[] = [];
  for (const { name, image, origin } of images) {
    if (x + image.width > ATLAS_WIDTH) {
      x = 0;
      y += shelf + GAP;
      shelf = 0;
    }
    if (image.width > ATLAS_WIDTH || y + image.height > MAX_ATLAS_HEIGHT) {
      missing.push(name);
      continue;
    }
    const tile: AtlasTile = origin ? { x, y, width: image.width, height: image.height, origin } : { x, y, width: image.width, height: image.height };
    tiles.set(name, tile);
    placed.push({ tile, image });
    x += image.width + GAP;
    shelf = Math.max(shelf, image.height);
  }
  const height = Math.max(1, y + shelf);
  const texels = new Uint8Array(ATLAS_WIDTH * height * 4);
  const palette = graphics.palette;
  if (!palette) {
    // Nothing can be coloured: every surface keeps its flat colour.
    missing.push(...tiles.keys());
    tiles.clear();
  }
  for (const { tile, image } of palette ? placed : []) {
    for (let row = 0; row < tile.height; row++) {
      for (let col = 0; col < tile.width; col++) {
        const from = row * tile.width + col,
          to = ((tile.y + row) * ATLAS_WIDTH + tile.x + col) * 4;
        texels[to] = image.pixels[from];
        texels[to + 3] = image.opaque[from] ? 255 : 0;
      }
    }
  }
  return {
    width: ATLAS_WIDTH,
    height,
    texels,
    lightTable: lightTable(palette, graphics.colormap),
    tiles,
    missing,
    problems: graphics.problems.map((p) => (p.offset === undefined ? `${p.lump}: ${p.message}` : `${p.lump} at byte ${p.offset}: ${p.message}`)),
  };
}

/** The palette through each light level's table; without a COLORMAP, the palette darkened evenly towards a quarter. */
function lightTable(palette: Uint8Array | undefined, colormap: Uint8Array | undefined): Uint8Array {
  const table = new Uint8Array(LIGHT_LEVELS * 256 * 4);
  if (!palette) return table;
  for (let level = 0; level < LIGHT_LEVELS; level++) {
    for (let i = 0; i < 256; i++) {
      const index = colormap ? colormap[level * 256 + i] : i;
      const k = colormap ? 1 : 1 - (0.75 * level) / (LIGHT_LEVELS - 1);
      const o = (level * 256 + i) * 4;
      table[o] = palette[index * 3] * k;
      table[o + 1] = palette[index * 3 + 1] * k;
      table[o + 2] = palette[index * 3 + 2] * k;
      table[o + 3] = 255;
    }
  }
  return table;
}
