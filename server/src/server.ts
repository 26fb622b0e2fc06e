// The Wrightwood server: serves the built web app and the sample levels.
// Minimal for now; the sharing issue adds the level API and storage.
import Fastify from "fastify";
import fastifyStatic from "@fastify/static";
import { existsSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

function findRoot(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  while (!existsSync(join(dir, "web")) || !existsSync(join(dir, "public"))) {
    const parent = resolve(dir, "..");
    if (parent === dir) throw new Error("cannot find the Wrightwood checkout (web/ and public/) above the server");
    dir = parent;
  }
  return dir;
}

export async function createServer(options: { webRoot?: string; logger?: boolean } = {}) {
  const root = findRoot();
  const webRoot = options.webRoot ?? join(root, "web", "dist");
  if (!existsSync(join(webRoot, "index.html"))) {
    throw new Error(`the web app is not built (${webRoot}/index.html is missing); run "npm run build"`);
  }
  const app = Fastify({ logger: options.logger ?? false, bodyLimit: 8 * 1024 * 1024 });
  await app.register(fastifyStatic, { root: webRoot, index: ["index.html"], wildcard: true });
  app.get("/api/health", async () => ({ ok: true }));
  return app;
}

const isMain = process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  const port = Number(process.env.PORT ?? 8080);
  const host = process.env.HOST ?? "localhost";
  const app = await createServer({ logger: process.env.CI ? false : true });
  await app.listen({ port, host });
  process.stdout.write(`Wrightwood is running at http://localhost:${port}/\n`);
}
