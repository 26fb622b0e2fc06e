// Thing sprites from a WAD, for the thing browser's thumbnails: which lump
// shows a thing type from the front, and those lumps decoded to RGBA through
// the WAD's palette. Read once per WAD; a lump that is missing or bad leaves
// its thing without a picture (the browser falls back to its kind's colour).

import { decodePicture, PictureError, readPalette } from "../../import/graphics";
import { readWad, type WadLump } from "../../import/wad";
import type { ThingType } from "./things";

export interface SpriteImage {
  width: number;
  height: number;
  /** Row-major RGBA, transparent where the sprite is not drawn. */
  rgba: Uint8ClampedArray;
}

/**
 * The lump that shows `thing` from the front among `lumps` (upper-case
 * names): its frame with rotation 0 (drawn the same from every side) or 1
 * (the front view), e.g. "POSSA1", "BON1A0"; or a lump that starts with it
 * and also serves another frame mirrored ("BSPIA1D1").
 */
export function frontSpriteLump(thing: Pick<ThingType, "sprite" | "frame">, lumps: Iterable<string>): string | undefined {
  if (!thing.sprite) return undefined;
  const fronts = [`${thing.sprite}${thing.frame}0`, `${thing.sprite}${thing.frame}1`];
  let shared: string | undefined;
  for (const name of lumps) {
    if (fronts.includes(name)) return name;
    if (name.length === 8 && fronts.includes(name.slice(0, 6)) && (!shared || name < shared)) shared = name;
  }
  return shared;
}

/**
 * How the 3D view's texture atlas asks for a thing's front sprite among its
 * material names: the sprite and frame and a "*" ("TROOA*"), which no texture
 * or flat name can be; undefined for things the game never draws.
 */
export function spriteRequest(thing: ThingType): string | undefined {
  return thing.sprite ? `${thing.sprite}${thing.frame}*` : undefined;
}

/** The thing type shape frontSpriteLump needs, from a spriteRequest name; undefined for other names. */
export function parseSpriteRequest(name: string): Pick<ThingType, "sprite" | "frame"> | undefined {
  const match = /^([A-Z0-9]{4})([A-Z])\*$/.exec(name);
  return match ? { sprite: match[1], frame: match[2] } : undefined;
}

/** The sprite lumps between S_START and S_END (or SS_START/SS_END), the last of a name winning. */
export function spriteLumps(lumps: readonly WadLump[]): Map<string, WadLump> {
  const out = new Map<string, WadLump>();
  let inside = false;
  for (const lump of lumps) {
    if (lump.name === "S_START" || lump.name === "SS_START") inside = true;
    else if (lump.name === "S_END" || lump.name === "SS_END") inside = false;
    else if (inside) out.set(lump.name, lump);
  }
  return out;
}

/**
 * The front sprite of each of `things` that the WAD at `bytes` has, by thing
 * number. Throws a WadError when the file is not a WAD; a WAD with no
 * PLAYPAL gives an empty map.
 */
export function readThingSprites(bytes: Uint8Array, things: readonly ThingType[]): Map<number, SpriteImage> {
  const wad = readWad(bytes);
  const out = new Map<number, SpriteImage>();
  const playpal = [...wad.lumps].reverse().find((l) => l.name === "PLAYPAL");
  if (!playpal || playpal.offset + playpal.size > bytes.length || playpal.size < 768) return out;
  const palette = readPalette(bytes.subarray(playpal.offset, playpal.offset + playpal.size));
  const lumps = spriteLumps(wad.lumps);
  const names = [...lumps.keys()];
  const decoded = new Map<string, SpriteImage | null>();
  for (const thing of things) {
    const name = frontSpriteLump(thing, names);
    if (!name) continue;
    if (!decoded.has(name)) decoded.set(name, decode(bytes, lumps.get(name)!, palette));
    const image = decoded.get(name);
    if (image) out.set(thing.number, image);
  }
  return out;
}

function decode(bytes: Uint8Array, lump: WadLump, palette: Uint8Array): SpriteImage | null {
  if (lump.offset < 0 || lump.offset + lump.size > bytes.length) return null;
  try {
    const picture = decodePicture(bytes.subarray(lump.offset, lump.offset + lump.size), lump.name);
    const rgba = new Uint8ClampedArray(picture.width * picture.height * 4);
    for (let i = 0; i < picture.pixels.length; i++) {
      if (!picture.opaque[i]) continue;
      const index = picture.pixels[i] * 3;
      rgba.set([palette[index], palette[index + 1], palette[index + 2], 255], i * 4);
    }
    return { width: picture.width, height: picture.height, rgba };
  } catch (error) {
    if (error instanceof PictureError) return null;
    throw error;
  }
}
