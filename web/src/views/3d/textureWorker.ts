// The texture worker: fetches a resource WAD once, then builds the atlas of the
// materials a level names (textureAtlas.ts), off the page's thread.

import { buildAtlas } from "./textureAtlas";
import type { TextureRequest, TextureResponse } from "./textureClient";

const wads = new Map<string, Promise<Uint8Array>>();

async function fetchWad(url: string): Promise<Uint8Array> {
  const response = await fetch(url);
  if (!response.ok) {
    const body = await response.text().catch(() => "");
    let reason = `${response.status} ${response.statusText}`;
    try {
      reason = (JSON.parse(body) as { error: { message: string } }).error.message;
    } catch {
      // not the server's JSON error: keep the status
    }
    throw new Error(`the textures could not be loaded from ${url}: ${reason}`);
  }
  return new Uint8Array(await response.arrayBuffer());
}

self.onmessage = async (event: MessageEvent<TextureRequest>) => {
  const { id, url, names } = event.data;
  const post = (message: TextureResponse, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(message, transfer);
  try {
    let wad = wads.get(url);
    if (!wad) {
      wad = fetchWad(url);
      wads.set(url, wad);
    }
    const { tiles, ...atlas } = buildAtlas(await wad, names);
    post({ id, atlas: { ...atlas, tiles: [...tiles] } }, [atlas.texels.buffer, atlas.lightTable.buffer]);
  } catch (error) {
    wads.delete(url); // the next level asks again
    post({ id, error: error instanceof Error ? error.message : String(error) });
  }
};
