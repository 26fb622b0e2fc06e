// The page's side of the texture worker (textureWorker.ts): the 3D view's
// atlas and the texture browser's catalogue and thumbnails. Which resource a
// level's textures come from is doom/resources.ts's rule.

import type { LevelDocument } from "../../level/types";
import { isTextureName, type AtlasTile, type TextureAtlas } from "./textureAtlas";
import { WorkerCalls } from "./workerCalls";
import { SKY_FLAT } from "./sectorMesh";
import { thingTypeOf } from "../../doom/catalog";
import { spriteRequest } from "../../doom/catalog/sprites";
import type { TextureCatalogue, Thumbnail } from "./textureCatalogue";

/** Requests to the texture worker; `url` names the resource WADs, base first (doom/resources.ts TextureSource). */
export type TextureRequest = { id: number; url: string } & (
  { type: "atlas"; names: string[] } | { type: "catalogue" } | { type: "thumbnails"; kind: "wall" | "flat"; names: string[]; box: number }
);

type WireAtlas = Omit<TextureAtlas, "tiles"> & { tiles: [string, AtlasTile][] };

export type TextureResponse =
  | { id: number; type: "atlas"; atlas: WireAtlas }
  | { id: number; type: "catalogue"; catalogue: TextureCatalogue }
  | { id: number; type: "thumbnails"; thumbnails: Thumbnail[] }
  | { id: number; error: string };

type TextureAnswer = Exclude<TextureResponse, { error: string }>;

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
  private readonly calls = new WorkerCalls<TextureRequest, TextureResponse, TextureAnswer>(
    () => new Worker(new URL("./textureWorker.ts", import.meta.url), { type: "module" }),
    "the texture worker",
    (response) => response,
  );

  /** The atlas of `names` from the resource WAD at `url` (read once by the worker). */
  async load(url: string, names: string[]): Promise<TextureAtlas> {
    const answer = await this.calls.call({ type: "atlas", url, names });
    if (answer.type !== "atlas") throw new Error(`the texture worker answered "${answer.type}" to "atlas"`);
    return { ...answer.atlas, tiles: new Map(answer.atlas.tiles) };
  }

  /** The names and sizes of the resource's wall textures and flats. */
  async catalogue(url: string): Promise<TextureCatalogue> {
    const answer = await this.calls.call({ type: "catalogue", url });
    if (answer.type !== "catalogue") throw new Error(`the texture worker answered "${answer.type}" to "catalogue"`);
    return answer.catalogue;
  }

  /** Thumbnails (at most `box` texels a side) of some of the resource's wall textures or flats. */
  async thumbnails(url: string, kind: "wall" | "flat", names: string[], box: number): Promise<Thumbnail[]> {
    const answer = await this.calls.call({ type: "thumbnails", url, kind, names, box });
    if (answer.type !== "thumbnails") throw new Error(`the texture worker answered "${answer.type}" to "thumbnails"`);
    return answer.thumbnails;
  }

  dispose(): void {
    this.calls.dispose("the 3D view was closed");
  }
}
