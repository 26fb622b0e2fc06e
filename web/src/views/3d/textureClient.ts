// The page's side of the texture worker (textureWorker.ts), and which
// resource a level's textures come from.

import type { LevelDocument } from "../../level/types";
import { isTextureName, type AtlasTile, type TextureAtlas } from "./textureAtlas";
import { WorkerCalls } from "./workerCalls";
import { SKY_FLAT } from "./sectorMesh";
import { thingTypeOf } from "../../doom/catalog";
import { spriteRequest } from "../../doom/catalog/sprites";

export interface TextureRequest {
  id: number;
  url: string;
  names: string[];
}

export type TextureResponse = { id: number; atlas: Omit<TextureAtlas, "tiles"> & { tiles: [string, AtlasTile][] } } | { id: number; error: string };

/**
 * The built-in resource a level's textures are in, from where it came from:
 * a map imported from Freedoom's IWADs ("freedoom2.wad MAP01"). Undefined
 * for levels of other WADs and levels made in Wrightwood.
 */
export function textureResource(doc: LevelDocument): string | undefined {
  const match = /^(freedoom[12]\.wad)\b/i.exec(doc.source ?? "");
  return match ? `/resources/${match[1].toLowerCase()}` : undefined;
}

/**
 * The sky texture of a Doom map, by the game's rule: Doom II's MAP01–11
 * SKY1, MAP12–20 SKY2, MAP21 on SKY3; Doom's EnMm SKYn. From the source's
 * map name; SKY1 when it has none.
 */
export function skyTexture(doc: LevelDocument): string {
  const map = /\b(?:MAP(\d\d)|E(\d)M\d)\b/i.exec(doc.source ?? "");
  if (map?.[1]) return Number(map[1]) < 12 ? "SKY1" : Number(map[1]) < 21 ? "SKY2" : "SKY3";
  if (map?.[2]) return `SKY${Math.min(4, Math.max(1, Number(map[2])))}`;
  return "SKY1";
}

/**
 * Every texture and flat name the level uses, sorted (with its sky texture
 * when a ceiling is sky), and the sprite of each Doom thing it has ("TROOA*",
 * spriteRequest) for the things drawn as billboards.
 */
export function materialNames(doc: LevelDocument): string[] {
  const names = new Set<string>();
  for (const thing of doc.things) {
    const known = thingTypeOf(thing.type);
    const sprite = known && spriteRequest(known);
    if (sprite) names.add(sprite);
  }
  for (const s of doc.sectors) names.add(s.floorMaterial).add(s.ceilingMaterial);
  if (names.has(SKY_FLAT)) names.add(skyTexture(doc));
  for (const e of doc.edges) {
    for (const side of [e.front, e.back]) {
      if (!side) continue;
      if (side.upper) names.add(side.upper);
      if (side.middle) names.add(side.middle);
      if (side.lower) names.add(side.lower);
    }
  }
  return [...names].filter(isTextureName).sort();
}

export class TextureClient {
  private readonly calls = new WorkerCalls<TextureRequest, TextureResponse, TextureAtlas>(
    () => new Worker(new URL("./textureWorker.ts", import.meta.url), { type: "module" }),
    "the texture worker",
    (response) => ({ ...response.atlas, tiles: new Map(response.atlas.tiles) }),
  );

  /** The atlas of `names` from the resource WAD at `url` (fetched once by the worker). */
  load(url: string, names: string[]): Promise<TextureAtlas> {
    return this.calls.call({ url, names });
  }

  dispose(): void {
    this.calls.dispose("the 3D view was closed");
  }
}
