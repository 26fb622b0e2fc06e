// A WAD's graphics (docs/doom-graphics.md): the palette (PLAYPAL), the light
// tables (COLORMAP), the patch names (PNAMES), the composite wall textures
// (TEXTURE1, TEXTURE2) built from patches in Doom's picture format, and the
// flats between F_START and F_END. Everything is checked as it is read: a bad
// lump gives a GraphicsProblem naming the lump and the byte offset, and what
// can still be read is kept, so a level with a broken texture lump opens with
// those surfaces untextured rather than not at all.

import { readName, type Wad, type WadLump } from "./wad";

/** Palette indices with an opacity mask, row-major (y down), as Doom draws them. */
export interface IndexedImage {
  width: number;
  height: number;
  /** Palette index per pixel. */
  pixels: Uint8Array;
  /** 1 where a pixel is drawn, 0 where the image is transparent. */
  opaque: Uint8Array;
}

/** A picture-format lump (patch or sprite): its image and its offsets (for sprites: the origin). */
export interface Picture extends IndexedImage {
  left: number;
  top: number;
}

/** One patch placed in a composite texture. */
export interface TexturePatch {
  /** Position of the patch's top-left corner in the texture; may be negative or past the edge (clipped). */
  x: number;
  y: number;
  /** Index into PNAMES. */
  patch: number;
}

export interface TextureDef {
  name: string;
  width: number;
  height: number;
  patches: TexturePatch[];
  /** The lump that defined it (TEXTURE1 or TEXTURE2). */
  lump: string;
}

/** Something in the graphics that could not be read; the rest is kept. */
export interface GraphicsProblem {
  lump: string;
  /** Byte offset in the lump, when known. */
  offset?: number;
  message: string;
}

export interface WadGraphics {
  /** The first of PLAYPAL's palettes, 256 RGB triples; undefined without a PLAYPAL. */
  palette?: Uint8Array;
  /** COLORMAP's light tables (32 levels of 256 indices, brightest first, then the extra ones); undefined without one. */
  colormap?: Uint8Array;
  patchNames: string[];
  /** Wall textures by upper-case name; TEXTURE2's replace TEXTURE1's of the same name, as in the game. */
  textures: Map<string, TextureDef>;
  /** 64 × 64 flats by upper-case name (the last of a name wins, so a PWAD replaces an IWAD flat). */
  flats: Map<string, Uint8Array>;
  problems: GraphicsProblem[];
}

export const FLAT_SIZE = 64;
const PALETTE_BYTES = 768;
const COLORMAP_LEVELS = 32;

function problem(problems: GraphicsProblem[], lump: string, message: string, offset?: number): void {
  problems.push(offset === undefined ? { lump, message } : { lump, offset, message });
}

/** The bytes of a directory entry, or undefined (with a problem) when it lies outside the file. */
function lumpBytes(bytes: Uint8Array, lump: WadLump, problems: GraphicsProblem[]): Uint8Array | undefined {
  if (lump.offset < 0 || lump.size < 0 || lump.offset + lump.size > bytes.length) {
    problem(
      problems,
      lump.name,
      `lump ${lump.name} (directory entry ${lump.entry}) says offset ${lump.offset} size ${lump.size}, past the end of the ${bytes.length}-byte file.`,
    );
    return undefined;
  }
  return bytes.subarray(lump.offset, lump.offset + lump.size);
}

/**
 * Decodes a picture-format lump: a header (width, height, left and top
 * offsets, int16), a column offset per column (uint32), and per column its
 * posts (top row, length, a pad byte, the pixels, a pad byte) up to 0xFF.
 * A post whose top is not below the previous one continues from it (the
 * "tall patch" extension, for pictures over 254 rows). Throws a PictureError
 * (the lump and the byte offset) on a malformed lump.
 */
export function decodePicture(data: Uint8Array, name: string): Picture {
  const fail = (message: string, offset: number): never => {
    throw new PictureError(name, offset, message);
  };
  if (data.length < 8) fail(`picture ${name} is ${data.length} bytes, too small for its 8-byte header.`, 0);
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const width = view.getInt16(0, true),
    height = view.getInt16(2, true);
  if (width <= 0 || height <= 0 || width > 4096 || height > 4096) fail(`picture ${name} says ${width} × ${height}; each side must be 1 to 4096.`, 0);
  if (8 + 4 * width > data.length) fail(`picture ${name}'s ${width} column offsets run past its ${data.length} bytes.`, 8);
  const pixels = new Uint8Array(width * height);
  const opaque = new Uint8Array(width * height);
  for (let x = 0; x < width; x++) {
    let at = view.getUint32(8 + 4 * x, true);
    let top = -1;
    for (let posts = 0; ; posts++) {
      if (at >= data.length) fail(`picture ${name}'s column ${x} runs past the end of the lump.`, at);
      const delta = data[at];
      if (delta === 0xff) break;
      if (posts > 512) fail(`picture ${name}'s column ${x} has over 512 posts (its 0xFF end is missing?).`, at);
      top = delta <= top ? top + delta : delta;
      if (at + 3 > data.length) fail(`picture ${name}'s column ${x} has a post header past the end of the lump.`, at);
      const length = data[at + 1];
      if (at + 4 + length > data.length) fail(`picture ${name}'s column ${x} has a post of ${length} pixels past the end of the lump.`, at);
      for (let i = 0; i < length; i++) {
        const y = top + i;
        if (y >= height) break; // rows below the picture are not drawn
        pixels[y * width + x] = data[at + 3 + i];
        opaque[y * width + x] = 1;
      }
      at += 4 + length;
    }
  }
  return { width, height, left: view.getInt16(4, true), top: view.getInt16(6, true), pixels, opaque };
}

/** A picture that cannot be decoded: the lump and the byte offset in it. */
export class PictureError extends Error {
  constructor(
    readonly lump: string,
    readonly offset: number,
    message: string,
  ) {
    super(message);
    this.name = "PictureError";
  }
}

/** PLAYPAL's first palette (the game's normal one): 256 RGB triples. */
export function readPalette(data: Uint8Array): Uint8Array {
  if (data.length < PALETTE_BYTES) throw new PictureError("PLAYPAL", 0, `PLAYPAL is ${data.length} bytes; a palette needs ${PALETTE_BYTES}.`);
  return data.slice(0, PALETTE_BYTES);
}

/** PNAMES: an int32 count, then that many 8-byte patch names. */
export function readPatchNames(data: Uint8Array): string[] {
  if (data.length < 4) throw new PictureError("PNAMES", 0, `PNAMES is ${data.length} bytes, too small for its count.`);
  const count = new DataView(data.buffer, data.byteOffset, data.byteLength).getInt32(0, true);
  if (count < 0 || 4 + count * 8 > data.length)
    throw new PictureError("PNAMES", 0, `PNAMES says ${count} names, but holds room for ${Math.floor((data.length - 4) / 8)}.`);
  const names: string[] = new Array(count);
  for (let i = 0; i < count; i++) names[i] = readName(data, 4 + i * 8);
  return names;
}

/**
 * TEXTURE1 / TEXTURE2: an int32 count and an offset per texture; each is a
 * name, masked flag, width, height (int16), an unused int32, a patch count
 * and the patches (x, y, patch number, two unused int16). A bad texture is a
 * problem and is left out; the others are read.
 */
export function readTextureDefs(data: Uint8Array, lump: string, patchCount: number, problems: GraphicsProblem[]): TextureDef[] {
  if (data.length < 4) {
    problem(problems, lump, `${lump} is ${data.length} bytes, too small for its texture count.`, 0);
    return [];
  }
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const count = view.getInt32(0, true);
  if (count < 0 || 4 + count * 4 > data.length) {
    problem(problems, lump, `${lump} says ${count} textures, but its offset table would run past its ${data.length} bytes.`, 0);
    return [];
  }
  const defs: TextureDef[] = [];
  for (let t = 0; t < count; t++) {
    const at = view.getInt32(4 + t * 4, true);
    if (at < 0 || at + 22 > data.length) {
      problem(problems, lump, `${lump}'s texture ${t} starts at byte ${at}, outside the lump.`, 4 + t * 4);
      continue;
    }
    const name = readName(data, at);
    const width = view.getInt16(at + 12, true),
      height = view.getInt16(at + 14, true),
      n = view.getInt16(at + 20, true);
    if (width <= 0 || height <= 0 || n < 0 || at + 22 + n * 10 > data.length) {
      problem(problems, lump, `${lump}'s texture ${name} (${width} × ${height}, ${n} patches) does not fit the lump or has no size.`, at);
      continue;
    }
    const patches: TexturePatch[] = [];
    for (let k = 0; k < n; k++) {
      const p = at + 22 + k * 10;
      const patch = view.getInt16(p + 4, true);
      if (patch < 0 || patch >= patchCount) {
        problem(problems, lump, `${lump}'s texture ${name} uses patch number ${patch}, but PNAMES has ${patchCount}.`, p + 4);
        continue;
      }
      patches.push({ x: view.getInt16(p, true), y: view.getInt16(p + 2, true), patch });
    }
    defs.push({ name, width, height, patches, lump });
  }
  return defs;
}

/**
 * Draws a texture's patches into one image (later patches over earlier
 * ones), each clipped to the texture: a patch at a negative offset loses the
 * part outside, and columns no patch covers stay transparent.
 */
export function composeTexture(def: TextureDef, patch: (index: number) => Picture | undefined): IndexedImage {
  const { width, height } = def;
  const pixels = new Uint8Array(width * height);
  const opaque = new Uint8Array(width * height);
  for (const placed of def.patches) {
    const p = patch(placed.patch);
    if (!p) continue;
    const x0 = Math.max(0, placed.x),
      x1 = Math.min(width, placed.x + p.width);
    const y0 = Math.max(0, placed.y),
      y1 = Math.min(height, placed.y + p.height);
    for (let y = y0; y < y1; y++) {
      const row = (y - placed.y) * p.width - placed.x;
      for (let x = x0; x < x1; x++) {
        const from = row + x;
        if (!p.opaque[from]) continue;
        pixels[y * width + x] = p.pixels[from];
        opaque[y * width + x] = 1;
      }
    }
  }
  return { width, height, pixels, opaque };
}

/** Names of the lumps between a start and an end marker (F_START/F_END, FF_START/FF_END, …), with nested markers skipped. */
function between(wad: Wad, starts: readonly string[], ends: readonly string[]): WadLump[] {
  const out: WadLump[] = [];
  let depth = 0;
  for (const lump of wad.lumps) {
    if (starts.includes(lump.name)) depth++;
    else if (ends.includes(lump.name)) depth = Math.max(0, depth - 1);
    else if (depth > 0 && !/^F\d_(START|END)$/.test(lump.name)) out.push(lump);
  }
  return out;
}

/** Reads every graphics lump of a WAD it has; a lump that is bad or missing is a problem, the rest is read. */
export function readWadGraphics(wad: Wad, bytes: Uint8Array): WadGraphics {
  const problems: GraphicsProblem[] = [];
  const last = (name: string) => {
    for (let i = wad.lumps.length - 1; i >= 0; i--) if (wad.lumps[i].name === name) return wad.lumps[i];
    return undefined;
  };
  const read = <T>(name: string, parse: (data: Uint8Array) => T): T | undefined => {
    const lump = last(name);
    const data = lump && lumpBytes(bytes, lump, problems);
    if (!data) return undefined;
    try {
      return parse(data);
    } catch (error) {
      if (!(error instanceof PictureError)) throw error;
      problem(problems, error.lump, error.message, error.offset);
      return undefined;
    }
  };
  const palette = read("PLAYPAL", readPalette);
  if (!palette && !last("PLAYPAL")) problem(problems, "PLAYPAL", "the WAD has no PLAYPAL: its textures cannot be coloured (use it with an IWAD).");
  const colormap = read("COLORMAP", (data) => {
    if (data.length < COLORMAP_LEVELS * 256)
      throw new PictureError("COLORMAP", 0, `COLORMAP is ${data.length} bytes; its ${COLORMAP_LEVELS} light levels need ${COLORMAP_LEVELS * 256}.`);
    return data.slice(0, Math.floor(data.length / 256) * 256);
  });
  const patchNames = read("PNAMES", readPatchNames) ?? [];
  const textures = new Map<string, TextureDef>();
  for (const name of ["TEXTURE1", "TEXTURE2"]) {
    const defs = read(name, (data) => readTextureDefs(data, name, patchNames.length, problems));
    for (const def of defs ?? []) textures.set(def.name, def);
  }
  const flats = new Map<string, Uint8Array>();
  for (const lump of between(wad, ["F_START", "FF_START"], ["F_END", "FF_END"])) {
    const data = lumpBytes(bytes, lump, problems);
    if (!data) continue;
    if (data.length < FLAT_SIZE * FLAT_SIZE) {
      if (data.length > 0) problem(problems, lump.name, `flat ${lump.name} is ${data.length} bytes; a flat is ${FLAT_SIZE * FLAT_SIZE} (64 × 64).`);
      continue;
    }
    flats.set(lump.name, data.slice(0, FLAT_SIZE * FLAT_SIZE));
  }
  return { palette, colormap, patchNames, textures, flats, problems };
}

/** The patch lumps of a WAD by name, for composeTexture (the last lump of a name wins; decoded on first use). */
export class PatchCache {
  private readonly decoded = new Map<string, Picture | null>();
  private readonly byName = new Map<string, WadLump>();

  constructor(
    wad: Wad,
    private readonly bytes: Uint8Array,
    private readonly problems: GraphicsProblem[],
  ) {
    for (const lump of wad.lumps) this.byName.set(lump.name, lump);
  }

  get(name: string): Picture | undefined {
    const cached = this.decoded.get(name);
    if (cached !== undefined) return cached ?? undefined;
    const lump = this.byName.get(name);
    let picture: Picture | null = null;
    if (!lump) problem(this.problems, name, `patch ${name} (named in PNAMES) is not in the WAD.`);
    else {
      const data = lumpBytes(this.bytes, lump, this.problems);
      try {
        picture = data ? decodePicture(data, name) : null;
      } catch (error) {
        if (!(error instanceof PictureError)) throw error;
        problem(this.problems, error.lump, error.message, error.offset);
      }
    }
    this.decoded.set(name, picture);
    return picture ?? undefined;
  }
}

/** An indexed image in RGBA through a palette (and, with `light` 0–31 and a colormap, Doom's light table; 0 is brightest). */
export function toRgba(image: IndexedImage, palette: Uint8Array, colormap?: Uint8Array, light = 0): Uint8ClampedArray {
  const out = new Uint8ClampedArray(image.width * image.height * 4);
  const table = colormap ? Math.max(0, Math.min(COLORMAP_LEVELS - 1, Math.round(light))) * 256 : -1;
  for (let i = 0; i < image.pixels.length; i++) {
    if (!image.opaque[i]) continue;
    const index = table >= 0 ? colormap![table + image.pixels[i]] : image.pixels[i];
    out[i * 4] = palette[index * 3];
    out[i * 4 + 1] = palette[index * 3 + 1];
    out[i * 4 + 2] = palette[index * 3 + 2];
    out[i * 4 + 3] = 255;
  }
  return out;
}
