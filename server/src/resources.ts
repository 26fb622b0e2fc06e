// Built-in resources (docs/doom-graphics.md): Freedoom's two IWADs from Debian's
// `freedoom` package, served at /resources/NAME so a level imported from them
// shows their textures for anyone who opens it, and listed at /resources with
// the size and SHA-256 a level document names them by (a PWAD imported in the
// browser is layered over one). Only these names are served.

import { createHash } from "node:crypto";
import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { join } from "node:path";
import type { FastifyInstance } from "fastify";
import { ApiError } from "./errors";

/** Where Debian's freedoom package installs the IWADs. */
export const DEFAULT_IWAD_DIR = "/usr/share/games/doom";

/** The resources served, by the name a level document gives them. */
export const BUILT_IN_RESOURCES = ["freedoom1.wad", "freedoom2.wad"] as const;

/** A resource as a level document names it (docs/level-format.md "Resources"). */
export interface ResourceEntry {
  name: string;
  size: number;
  sha256: string;
}

/** The SHA-256 of a file, streamed (an IWAD is tens of megabytes). */
export function sha256File(path: string): Promise<string> {
  return new Promise((resolve, reject) => {
    const hash = createHash("sha256");
    createReadStream(path)
      .on("data", (chunk) => hash.update(chunk))
      .on("error", reject)
      .on("end", () => resolve(hash.digest("hex")));
  });
}

/** The built-in IWADs installed in `iwadDir`, hashed once per file version (size and modification time). */
export class BuiltInResources {
  private readonly hashes = new Map<string, { key: string; sha256: Promise<string> }>();

  constructor(readonly iwadDir = DEFAULT_IWAD_DIR) {}

  async list(): Promise<ResourceEntry[]> {
    const out: ResourceEntry[] = [];
    for (const name of BUILT_IN_RESOURCES) {
      const path = join(this.iwadDir, name);
      const info = await stat(path).catch(() => undefined);
      if (!info?.isFile()) continue;
      const key = `${info.size}:${info.mtimeMs}`;
      let cached = this.hashes.get(name);
      if (cached?.key !== key) {
        cached = { key, sha256: sha256File(path) };
        this.hashes.set(name, cached);
      }
      out.push({ name, size: info.size, sha256: await cached.sha256 });
    }
    return out;
  }
}

export function registerResources(app: FastifyInstance, iwadDir = DEFAULT_IWAD_DIR): void {
  const builtIn = new BuiltInResources(iwadDir);
  app.get("/resources", async () => ({ resources: await builtIn.list() }));
  app.get<{ Params: { name: string } }>("/resources/:name", async (request, reply) => {
    const name = request.params.name.toLowerCase();
    if (!(BUILT_IN_RESOURCES as readonly string[]).includes(name)) {
      throw new ApiError(
        404,
        "no-such-resource",
        `No built-in resource is called ${JSON.stringify(request.params.name)}; there are ${BUILT_IN_RESOURCES.join(" and ")}.`,
      );
    }
    const path = join(iwadDir, name);
    const info = await stat(path).catch(() => undefined);
    if (!info?.isFile()) {
      throw new ApiError(404, "resource-missing", `${name} is not installed on this server (Debian's freedoom package puts it in ${iwadDir}).`);
    }
    return reply
      .header("content-type", "application/octet-stream")
      .header("content-length", String(info.size))
      .header("cache-control", "public, max-age=86400")
      .send(createReadStream(path));
  });
}
