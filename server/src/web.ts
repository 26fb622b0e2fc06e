// The built web app: static files from web/dist (no directory listing), and
// the share links /l/:id and /l/:id/:n, which serve index.html; the app reads
// the level id (and, for private links, the key in the fragment) from location.
import fastifyStatic from "@fastify/static";
import type { FastifyInstance, FastifyReply, FastifyRequest } from "fastify";
import { ApiError } from "./errors";
import { checkLevelId, checkRevisionNumber } from "./api";

/**
 * Rejects request paths that would leave the web root once decoded: "..",
 * encoded slashes or backslashes, NUL. @fastify/static (send) refuses them
 * too; this answers 400 before any file-system code sees the path.
 */
export function checkRequestPath(request: FastifyRequest): void {
  const path = request.url.split("?", 1)[0];
  let decoded: string;
  try {
    decoded = decodeURIComponent(path);
  } catch {
    throw new ApiError(400, "bad-path", "The request path is not valid percent-encoding.");
  }
  if (/%2f|%5c/i.test(path) || decoded.includes("\\") || decoded.includes("\0") || decoded.split("/").some((part) => part === "..")) {
    throw new ApiError(400, "bad-path", "The request path may not contain '..' segments, encoded slashes, backslashes or NUL.");
  }
}

export async function registerWebApp(app: FastifyInstance, webRoot: string): Promise<void> {
  await app.register(fastifyStatic, { root: webRoot, index: ["index.html"], wildcard: true, list: false, dotfiles: "ignore" });
  const page = (reply: FastifyReply) => reply.header("cache-control", "no-cache").sendFile("index.html");
  app.get<{ Params: { id: string } }>("/l/:id", async (request, reply) => {
    checkLevelId(request.params.id);
    return page(reply);
  });
  app.get<{ Params: { id: string; n: string } }>("/l/:id/:n", async (request, reply) => {
    checkLevelId(request.params.id);
    checkRevisionNumber(request.params.n);
    return page(reply);
  });
}
