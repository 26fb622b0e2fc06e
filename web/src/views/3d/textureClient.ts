// The page's side of the texture worker (textureWorker.ts), and which
// resource a level's textures come from.

import type { LevelDocument } from "../../level/types";
import { isTextureName, type AtlasTile, type TextureAtlas } from "./textureAtlas";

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

/** Every texture and flat name the level uses, sorted. */
export function materialNames(doc: LevelDocument): string[] {
  const names = new Set<string>();
  for (const s of doc.sectors) names.add(s.floorMaterial).add(s.ceilingMaterial);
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
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly waiting = new Map<number, { resolve: (atlas: TextureAtlas) => void; reject: (error: Error) => void }>();

  load(url: string, names: string[]): Promise<TextureAtlas> {
    const worker = this.ensureWorker();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      worker.postMessage({ id, url, names } satisfies TextureRequest);
    });
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const { reject } of this.waiting.values()) reject(new Error("the 3D view was closed"));
    this.waiting.clear();
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL("./textureWorker.ts", import.meta.url), { type: "module" });
    worker.onmessage = (event: MessageEvent<TextureResponse>) => {
      const response = event.data;
      const waiting = this.waiting.get(response.id);
      this.waiting.delete(response.id);
      if (!waiting) return;
      if ("atlas" in response) waiting.resolve({ ...response.atlas, tiles: new Map(response.atlas.tiles) });
      else waiting.reject(new Error(response.error));
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const pending = [...this.waiting.values()];
      this.waiting.clear();
      this.worker?.terminate();
      this.worker = null;
      for (const { reject } of pending) reject(new Error(`the texture worker failed: ${event.message || "unknown error"}`));
    };
    this.worker = worker;
    return worker;
  }
}
