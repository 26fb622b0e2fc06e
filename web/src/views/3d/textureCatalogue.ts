// What the texture browser shows of a resource WAD: the names of its wall
// textures (with their sizes) and flats, and small thumbnails of them in the
// game's colours at full light, drawn on demand (a browser asks only for the
// ones scrolled into view). Read in the texture worker from the same decoded
// graphics the 3D view's atlas is built from. No DOM.

import { composeTexture, FLAT_SIZE, PatchCache, readWadGraphics, toRgba, type IndexedImage, type WadGraphics } from "../../import/graphics";
import { readWad } from "../../import/wad";

export interface TextureCatalogue {
  /** Wall textures: name and size in texels, sorted by name. */
  textures: { name: string; width: number; height: number }[];
  /** Flat names, sorted (every flat is 64 × 64). */
  flats: string[];
}

export interface Thumbnail {
  name: string;
  width: number;
  height: number;
  /** width × height RGBA; transparent where the texture has no patch. */
  rgba: Uint8ClampedArray;
}

/** A WAD's graphics read once, for the catalogue and its thumbnails. */
export class CatalogueReader {
  private readonly graphics: WadGraphics;
  private readonly patches: PatchCache;

  constructor(wadBytes: Uint8Array) {
    const wad = readWad(wadBytes);
    this.graphics = readWadGraphics(wad, wadBytes);
    this.patches = new PatchCache(wad, wadBytes, this.graphics.problems);
  }

  catalogue(): TextureCatalogue {
    const textures = [...this.graphics.textures.values()].map(({ name, width, height }) => ({ name, width, height }));
    textures.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
    return { textures, flats: [...this.graphics.flats.keys()].sort() };
  }

  /**
   * The thumbnails of `names` (wall textures when `kind` is "wall", else
   * flats), each scaled down to fit `box` × `box` texels (nearest texel,
   * never scaled up); names the WAD lacks are left out.
   */
  thumbnails(kind: "wall" | "flat", names: readonly string[], box: number): Thumbnail[] {
    const palette = this.graphics.palette;
    if (!palette) return [];
    const out: Thumbnail[] = [];
    for (const name of names) {
      const image = this.image(kind, name.toUpperCase());
      if (!image) continue;
      out.push({ name, ...scaleDown(image.width, image.height, toRgba(image, palette), box) });
    }
    return out;
  }

  private image(kind: "wall" | "flat", name: string): IndexedImage | undefined {
    if (kind === "flat") {
      const flat = this.graphics.flats.get(name);
      return flat && { width: FLAT_SIZE, height: FLAT_SIZE, pixels: flat, opaque: new Uint8Array(flat.length).fill(1) };
    }
    const def = this.graphics.textures.get(name);
    return def && composeTexture(def, (i) => this.patches.get(this.graphics.patchNames[i]));
  }
}

/** RGBA scaled by one factor so that both sides fit `box` (nearest texel). */
export function scaleDown(width: number, height: number, rgba: Uint8ClampedArray, box: number): { width: number; height: number; rgba: Uint8ClampedArray } {
  const scale = Math.min(1, box / Math.max(width, height));
  if (scale === 1) return { width, height, rgba };
  const w = Math.max(1, Math.round(width * scale)),
    h = Math.max(1, Math.round(height * scale));
  const out = new Uint8ClampedArray(w * h * 4);
  for (let y = 0; y < h; y++) {
    const sy = Math.min(height - 1, Math.floor((y + 0.5) / scale));
    for (let x = 0; x < w; x++) {
      const sx = Math.min(width - 1, Math.floor((x + 0.5) / scale));
      out.set(rgba.subarray((sy * width + sx) * 4, (sy * width + sx) * 4 + 4), (y * w + x) * 4);
    }
  }
  return { width: w, height: h, rgba: out };
}
