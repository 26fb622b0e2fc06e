// The built-in resources: Freedoom's IWADs from Debian's freedoom package, served
// byte for byte; any other name, or an IWAD not installed, is a clear 404.
import { createHash } from "node:crypto";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { FastifyInstance } from "fastify";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { createServer } from "../../server/src/server";
import { TestStorage } from "../../server/src/testing/storage";

const storage = new TestStorage();
const empty = mkdtempSync(join(tmpdir(), "ww-iwads-"));
afterAll(() => {
  storage.cleanup();
  rmSync(empty, { recursive: true, force: true });
});

const sha256 = (bytes: Buffer) => createHash("sha256").update(bytes).digest("hex");

describe("/resources", () => {
  let app: FastifyInstance, bare: FastifyInstance;
  beforeAll(async () => {
    app = await createServer(await storage.fresh("sqlite"));
    bare = await createServer({ ...(await storage.fresh("sqlite")), iwadDir: empty });
  });
  afterAll(async () => {
    await app?.close();
    await bare?.close();
  });

  it("serves freedoom2.wad exactly as Debian installed it", async () => {
    const response = await app.inject("/resources/freedoom2.wad");
    expect(response.statusCode).toBe(200);
    expect(response.headers["content-type"]).toBe("application/octet-stream");
    expect(sha256(response.rawPayload)).toBe(sha256(readFileSync("/usr/share/games/doom/freedoom2.wad")));
  });

  it("lists the installed IWADs with the size and SHA-256 a level names them by", async () => {
    const list = (await app.inject("/resources")).json() as { resources: { name: string; size: number; sha256: string }[] };
    const file = readFileSync("/usr/share/games/doom/freedoom2.wad");
    expect(list.resources.find((r) => r.name === "freedoom2.wad")).toEqual({ name: "freedoom2.wad", size: file.length, sha256: sha256(file) });
    expect(list.resources.map((r) => r.name).sort()).toEqual(["freedoom1.wad", "freedoom2.wad"]);
    expect((await bare.inject("/resources")).json()).toEqual({ resources: [] });
  });

  it("answers 404 with the reason for any other name, and for an IWAD that is not installed", async () => {
    const other = await app.inject("/resources/doom2.wad");
    expect(other.statusCode).toBe(404);
    expect(other.json()).toMatchObject({ error: { code: "no-such-resource", message: expect.stringContaining("freedoom1.wad and freedoom2.wad") } });
    const missing = await bare.inject("/resources/freedoom1.wad");
    expect(missing.statusCode).toBe(404);
    expect(missing.json()).toMatchObject({ error: { code: "resource-missing" } });
    expect((await app.inject("/resources/..%2fetc%2fpasswd")).statusCode).toBe(400);
  });
});
