// Built-in resources (docs/doom-graphics.md): Freedoom's two IWADs from Debian's
// `freedoom` package, served at /resources/NAME so a level imported from them
// shows their textures for anyone who opens it. Only these names are served.

import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { join } from "node:path";
import type { FastifyInstance } from "fastify";
import { ApiError } from "./errors";

/** Where Debian's freedoom package installs the IWADs. */
export const DEFAULT_IWAD_DIR = "/usr/share/games/doom";

/** The resources served, by the name a level document gives them. */
export const BUILT_IN_RESOURCES = ["freedoom1.wad", "freedoom2.wad"] as const;

export function registerResources(app: FastifyInstance, iwadDir = DEFAULT_IWAD_DIR): void {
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
