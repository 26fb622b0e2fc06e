// The texture worker: reads a level's resource WADs once (fetched from the
// server, or kept in this browser's IndexedDB, layered base first:
// resourceStore.ts), then builds the atlas
// of the materials a level names (textureAtlas.ts), and answers the texture
// browser (textureCatalogue.ts), off the page's thread.

import { readTextureSource } from "../../doom/resourceStore";
import { buildAtlas } from "./textureAtlas";
import { CatalogueReader } from "./textureCatalogue";
import type { TextureRequest, TextureResponse } from "./textureClient";

const wads = new Map<string, Promise<Uint8Array>>();
const readers = new Map<string, CatalogueReader>();

function wadAt(url: string): Promise<Uint8Array> {
  let wad = wads.get(url);
  if (!wad) {
    wad = readTextureSource(url);
    wads.set(url, wad);
  }
  return wad;
}

async function readerAt(url: string): Promise<CatalogueReader> {
  let reader = readers.get(url);
  if (!reader) {
    reader = new CatalogueReader(await wadAt(url));
    readers.set(url, reader);
  }
  return reader;
}

self.onmessage = async (event: MessageEvent<TextureRequest>) => {
  const request = event.data;
  const { id, url } = request;
  const post = (message: TextureResponse, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(message, transfer);
  try {
    if (request.type === "catalogue") {
      post({ id, type: "catalogue", catalogue: (await readerAt(url)).catalogue() });
    } else if (request.type === "thumbnails") {
      const thumbnails = (await readerAt(url)).thumbnails(request.kind, request.names, request.box);
      post(
        { id, type: "thumbnails", thumbnails },
        thumbnails.map((t) => t.rgba.buffer),
      );
    } else {
      const { tiles, ...atlas } = buildAtlas(await wadAt(url), request.names);
      post({ id, type: "atlas", atlas: { ...atlas, tiles: [...tiles] } }, [atlas.texels.buffer, atlas.lightTable.buffer]);
    }
  } catch (error) {
    wads.delete(url); // the next request asks again
    readers.delete(url);
    post({ id, error: error instanceof Error ? error.message : String(error) });
  }
};
