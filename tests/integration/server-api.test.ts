// The sharing API, in process, against both storage backends: SQLite in a temp
// DATA_DIR and a real PostgreSQL server started on loopback for this file.
import { createHash, randomBytes } from "node:crypto";
import { gunzipSync } from "node:zlib";
import { request as httpRequest } from "node:http";
import { readFileSync } from "node:fs";
import type { AddressInfo } from "node:net";
import { fileURLToPath } from "node:url";
import type { FastifyInstance } from "fastify";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { createServer } from "../../server/src/server";
import { BACKENDS, TestStorage } from "../../server/src/testing/storage";
import { validateLevel } from "../../web/src/level/index";

const root = fileURLToPath(new URL("../..", import.meta.url));
const TWO_ROOMS = readFileSync(`${root}public/levels/two-rooms.json`, "utf8");
const COURTYARD = readFileSync(`${root}public/levels/courtyard.json`, "utf8");
const JSON_TYPE = { "content-type": "application/json" };

const sha256 = (text: string | Buffer) => createHash("sha256").update(text).digest("hex");
const envelope = (bytes = 64) => ({
  format: "wrightwood-encrypted",
  version: 1,
  iv: randomBytes(12).toString("base64url"),
  ciphertext: randomBytes(bytes).toString("base64url"),
});
const renamed = (name: string) => JSON.stringify({ ...JSON.parse(TWO_ROOMS), name });

const storage = new TestStorage();
afterAll(() => storage.cleanup());

/** A raw HTTP GET: the path is sent exactly as given (fetch would normalise "..", "%2e%2e"). */
function rawGet(port: number, path: string): Promise<{ status: number; body: string; headers: Record<string, unknown> }> {
  return new Promise((resolve, reject) => {
    const req = httpRequest({ host: "127.0.0.1", port, path, method: "GET" }, (res) => {
      let body = "";
      res.setEncoding("utf8");
      res.on("data", (chunk) => (body += chunk));
      res.on("end", () => resolve({ status: res.statusCode ?? 0, body, headers: res.headers }));
    });
    req.on("error", reject);
    req.end();
  });
}

describe.each(BACKENDS)("sharing API on %s", (backend) => {
  let app: FastifyInstance;
  let port: number;

  beforeAll(async () => {
    app = await createServer({ ...(await storage.fresh(backend)), rateLimits: { writes: 100_000, reads: 100_000 } });
    await app.listen({ port: 0, host: "127.0.0.1" });
    port = (app.server.address() as AddressInfo).port;
  });
  afterAll(() => app?.close());

  const post = (url: string, payload: string | object | undefined, headers: Record<string, string> = JSON_TYPE) =>
    app.inject({ method: "POST", url, headers, payload: payload as string });
  const create = async (body: string | object = TWO_ROOMS) => {
    const response = await post("/api/levels", body);
    expect(response.statusCode, response.body).toBe(201);
    return response.json() as { id: string; revision: number; editToken: string; url: string };
  };
  const publish = (id: string, token: string | undefined, body: string | object = TWO_ROOMS) =>
    post(`/api/levels/${id}/revisions`, body, token === undefined ? JSON_TYPE : { ...JSON_TYPE, authorization: `Bearer ${token}` });
  const revisionCount = async (id: string) => (await app.inject(`/api/levels/${id}/revisions`)).json().revisions.length as number;

  it("reports its backend", async () => {
    expect((await app.inject("/api/health")).json()).toEqual({ ok: true, backend });
  });

  it("creates a level and serves back exactly the uploaded bytes", async () => {
    const created = await create();
    expect(created.id).toMatch(/^[A-Za-z0-9_-]{22}$/);
    expect(created.editToken).toMatch(/^[A-Za-z0-9_-]{43}$/);
    expect(created.revision).toBe(1);
    expect(created.url).toBe(`http://localhost:80/l/${created.id}`);
    const response = await app.inject(`/api/levels/${created.id}`);
    expect(response.statusCode).toBe(200);
    expect(response.headers["content-type"]).toMatch(/^application\/json/);
    expect(response.headers["x-revision"]).toBe("1");
    expect(response.body).toBe(TWO_ROOMS);
    expect(response.json()).toEqual(JSON.parse(TWO_ROOMS));
    const etag = response.headers.etag as string;
    expect(etag).toBe(`"${sha256(TWO_ROOMS)}"`);
    const again = await app.inject({ url: `/api/levels/${created.id}`, headers: { "if-none-match": `"other", ${etag}` } });
    expect(again.statusCode).toBe(304);
    expect(again.body).toBe("");
  });

  it("gzips a body in transit for a client that accepts it, and serves the same bytes", async () => {
    const { id } = await create(COURTYARD);
    const response = await app.inject({ url: `/api/levels/${id}/revisions/1`, headers: { "accept-encoding": "gzip, br" } });
    expect(response.headers["content-encoding"]).toBe("gzip");
    expect(response.headers.vary).toMatch(/accept-encoding/i);
    expect(response.headers.etag).toBe(`"${sha256(COURTYARD)}-gzip"`);
    expect(gunzipSync(response.rawPayload).toString("utf8")).toBe(COURTYARD);
    const refused = await app.inject({ url: `/api/levels/${id}`, headers: { "accept-encoding": "gzip;q=0" } });
    expect(refused.headers["content-encoding"]).toBeUndefined();
    expect(refused.body).toBe(COURTYARD);
  });

  it("lists revisions with size, sha256 and time, and no parent for a new level", async () => {
    const { id } = await create();
    const list = (await app.inject(`/api/levels/${id}/revisions`)).json();
    expect(list).toMatchObject({ id, kind: "public", parent: null });
    expect(list.revisions).toHaveLength(1);
    const [first] = list.revisions;
    expect(first).toMatchObject({ revision: 1, size: Buffer.byteLength(TWO_ROOMS), sha256: sha256(TWO_ROOMS) });
    expect(new Date(first.createdAt).toISOString()).toBe(first.createdAt);
  });

  it("publishes revision 2 with the edit token; revision 1 stays as it was", async () => {
    const { id, editToken } = await create();
    const response = await publish(id, editToken, COURTYARD);
    expect(response.statusCode, response.body).toBe(201);
    expect(response.json()).toEqual({ revision: 2, url: `http://localhost:80/l/${id}/2` });
    const latest = await app.inject(`/api/levels/${id}`);
    expect(latest.body).toBe(COURTYARD);
    expect(latest.headers["x-revision"]).toBe("2");
    const first = await app.inject(`/api/levels/${id}/revisions/1`);
    expect(first.body).toBe(TWO_ROOMS);
    expect(first.headers["cache-control"]).toBe("public, max-age=31536000, immutable");
    expect((await app.inject(`/api/levels/${id}/revisions/2`)).body).toBe(COURTYARD);
    expect(await revisionCount(id)).toBe(2);
  });

  it("refuses a publish without a token (401) or with a wrong one (403), and changes nothing", async () => {
    const { id, editToken } = await create();
    const other = await create();
    expect((await publish(id, undefined)).statusCode).toBe(401);
    expect((await post(`/api/levels/${id}/revisions`, TWO_ROOMS, { ...JSON_TYPE, authorization: `Basic ${editToken}` })).statusCode).toBe(401);
    const wrong = await publish(id, randomBytes(32).toString("base64url"));
    expect(wrong.statusCode).toBe(403);
    expect(wrong.json().error.code).toBe("wrong-token");
    expect((await publish(id, "not-a-token")).statusCode).toBe(403);
    expect((await publish(id, "two words")).statusCode).toBe(401);
    expect((await publish(id, editToken.slice(0, -1))).statusCode).toBe(403);
    expect((await publish(id, other.editToken)).statusCode).toBe(403);
    expect(await revisionCount(id)).toBe(1);
    expect((await app.inject(`/api/levels/${id}`)).body).toBe(TWO_ROOMS);
  });

  it("forks into a new link that records its parent and has its own token", async () => {
    const parent = await create();
    expect((await publish(parent.id, parent.editToken, COURTYARD)).statusCode).toBe(201);
    const forked = await post(`/api/levels/${parent.id}/fork`, undefined, {});
    expect(forked.statusCode, forked.body).toBe(201);
    const fork = forked.json();
    expect(fork).toMatchObject({ revision: 1, parent: { id: parent.id, revision: 2 }, url: `http://localhost:80/l/${fork.id}` });
    expect(fork.id).not.toBe(parent.id);
    expect(fork.editToken).not.toBe(parent.editToken);
    expect((await app.inject(`/api/levels/${fork.id}`)).body).toBe(COURTYARD);
    expect((await app.inject(`/api/levels/${fork.id}/revisions`)).json()).toMatchObject({ parent: { id: parent.id, revision: 2 } });

    expect((await publish(fork.id, parent.editToken)).statusCode).toBe(403);
    expect((await publish(parent.id, fork.editToken)).statusCode).toBe(403);
    expect((await publish(fork.id, fork.editToken, TWO_ROOMS)).statusCode).toBe(201);
    expect((await app.inject(`/api/levels/${parent.id}`)).body).toBe(COURTYARD);

    const ofFirst = await post(`/api/levels/${parent.id}/fork`, { revision: 1 });
    expect(ofFirst.statusCode).toBe(201);
    expect((await app.inject(`/api/levels/${ofFirst.json().id}`)).body).toBe(TWO_ROOMS);
    expect((await post(`/api/levels/${parent.id}/fork`, { revision: 9 })).statusCode).toBe(404);
    expect((await post(`/api/levels/${parent.id}/fork`, { revision: 0 })).statusCode).toBe(400);
    expect((await post(`/api/levels/${parent.id}/fork`, "[1]")).statusCode).toBe(400);
  });

  it("stores a private (encrypted) level as given and keeps its kind", async () => {
    const sealed = JSON.stringify(envelope());
    const { id, editToken } = await create(sealed);
    const response = await app.inject(`/api/levels/${id}`);
    expect(response.body).toBe(sealed);
    expect((await app.inject(`/api/levels/${id}/revisions`)).json().kind).toBe("private");

    const plain = await publish(id, editToken, TWO_ROOMS);
    expect(plain.statusCode).toBe(400);
    expect(plain.json().error.code).toBe("wrong-kind");
    const next = JSON.stringify(envelope(200));
    expect((await publish(id, editToken, next)).statusCode).toBe(201);
    expect((await app.inject(`/api/levels/${id}`)).body).toBe(next);

    const fork = await post(`/api/levels/${id}/fork`, undefined, {});
    expect((await app.inject(`/api/levels/${fork.json().id}/revisions`)).json().kind).toBe("private");

    const pub = await create();
    expect((await publish(pub.id, pub.editToken, JSON.stringify(envelope()))).statusCode).toBe(400);
    expect(await revisionCount(pub.id)).toBe(1);
  });

  it("checks the envelope's structure and names the bad key", async () => {
    const cases: [object, string][] = [
      [{ ...envelope(), extra: 1 }, "$.extra"],
      [{ format: "wrightwood-encrypted", version: 1, iv: envelope().iv }, "$.ciphertext"],
      [{ ...envelope(), version: 2 }, "$.version"],
      [{ ...envelope(), iv: randomBytes(16).toString("base64url") }, "$.iv"],
      [{ ...envelope(), iv: randomBytes(12).toString("base64") + "==" }, "$.iv"],
      [{ ...envelope(), ciphertext: randomBytes(15).toString("base64url") }, "$.ciphertext"],
      [{ ...envelope(), ciphertext: "a+b/" + randomBytes(30).toString("base64url") }, "$.ciphertext"],
      [{ ...envelope(), ciphertext: 42 }, "$.ciphertext"],
    ];
    for (const [body, path] of cases) {
      const response = await post("/api/levels", body);
      expect(response.statusCode, JSON.stringify(body)).toBe(400);
      expect(response.json().error.problems[0].path).toBe(path);
    }
  });

  it("answers bad bodies with the right 4xx and stores nothing", async () => {
    const { id, editToken } = await create();
    const auth = { authorization: `Bearer ${editToken}` };
    const malformed = await post(`/api/levels/${id}/revisions`, '{"format": "wrightwood-level",', { ...JSON_TYPE, ...auth });
    expect(malformed.statusCode).toBe(400);
    expect(malformed.json().error.code).toBe("malformed-json");
    expect((await post("/api/levels", "{nope")).statusCode).toBe(400);
    expect((await post("/api/levels", Buffer.from([0x7b, 0xff, 0x7d]) as unknown as string)).statusCode).toBe(400);
    expect((await post("/api/levels", "")).statusCode).toBe(400);
    expect((await post("/api/levels", TWO_ROOMS, { "content-type": "text/plain" })).statusCode).toBe(415);
    expect((await post("/api/levels", TWO_ROOMS, { "content-type": "application/x-www-form-urlencoded" })).statusCode).toBe(415);
    expect((await post(`/api/levels/${id}/revisions`, TWO_ROOMS, { "content-type": "text/plain", ...auth })).statusCode).toBe(415);
    expect((await post("/api/levels", undefined, {})).statusCode).toBe(415);
    const huge = JSON.stringify({ ...JSON.parse(TWO_ROOMS), padding: "x".repeat(8 * 1024 * 1024) });
    const tooLarge = await post(`/api/levels/${id}/revisions`, huge, { ...JSON_TYPE, ...auth });
    expect(tooLarge.statusCode).toBe(413);
    expect(tooLarge.json().error.code).toBe("body-too-large");
    expect(await revisionCount(id)).toBe(1);
  });

  it("answers an invalid document with 400, the JSON path and the validator's sentence", async () => {
    const { id, editToken } = await create();
    const broken = JSON.parse(TWO_ROOMS);
    broken.sectors[0].polygons[0].outer[1] = 9999;
    const expected = validateLevel(broken).problems.filter((p) => p.severity === "error");
    expect(expected.length).toBeGreaterThan(0);
    for (const response of [await post("/api/levels", broken), await publish(id, editToken, broken)]) {
      expect(response.statusCode).toBe(400);
      const { error } = response.json();
      expect(error.code).toBe("invalid-document");
      expect(error.problems[0]).toEqual({ code: expected[0].code, path: expected[0].path, message: expected[0].message });
      expect(error.problems[0].path).toBe("$.sectors[0].polygons[0].outer[1]");
      expect(error.message).toContain(expected[0].message);
    }
    expect((await post("/api/levels", "[]")).statusCode).toBe(400);
    expect((await post("/api/levels", '"a string"')).statusCode).toBe(400);
    expect(await revisionCount(id)).toBe(1);
  });

  it("answers bad ids and revision numbers with 400 and unknown ones with 404", async () => {
    const { id, editToken } = await create();
    const unknown = randomBytes(16).toString("base64url");
    for (const bad of ["short", "a".repeat(23), "%2e%2e%2f%2e%2e", "aaaaaaaaaaaaaaaaaaaaa!"]) {
      expect((await app.inject(`/api/levels/${bad}`)).statusCode, bad).toBe(400);
      expect((await app.inject(`/api/levels/${bad}/revisions`)).statusCode, bad).toBe(400);
    }
    expect((await app.inject(`/api/levels/${unknown}`)).statusCode).toBe(404);
    expect((await app.inject(`/api/levels/${unknown}/revisions`)).statusCode).toBe(404);
    expect((await app.inject(`/api/levels/${unknown}/revisions/1`)).statusCode).toBe(404);
    expect((await publish(unknown, editToken)).statusCode).toBe(404);
    expect((await post(`/api/levels/${unknown}/fork`, undefined, {})).statusCode).toBe(404);
    for (const n of ["0", "-1", "abc", "1.5", "01", "1e3", "99999999999"]) {
      expect((await app.inject(`/api/levels/${id}/revisions/${n}`)).statusCode, n).toBe(400);
    }
    const missing = await app.inject(`/api/levels/${id}/revisions/2`);
    expect(missing.statusCode).toBe(404);
    expect(missing.json().error.code).toBe("revision-not-found");
    expect(missing.headers["content-type"]).toMatch(/^application\/json/);
  });

  it("serves the app, share links and security headers, and never a file outside web/dist", async () => {
    const { id } = await create();
    for (const path of ["/", `/l/${id}`, `/l/${id}/1`]) {
      const page = await rawGet(port, path);
      expect(page.status, path).toBe(200);
      expect(page.headers["content-type"]).toMatch(/^text\/html/);
      const csp = String(page.headers["content-security-policy"]);
      for (const directive of [
        "default-src 'self'",
        "script-src 'self' 'wasm-unsafe-eval'",
        "worker-src 'self' blob:",
        "object-src 'none'",
        "base-uri 'none'",
        "frame-ancestors 'none'",
      ]) {
        expect(csp).toContain(directive);
      }
      expect(page.headers["x-content-type-options"]).toBe("nosniff");
      expect(page.headers["x-frame-options"]).toBeDefined();
      expect(page.headers["referrer-policy"]).toBe("no-referrer");
      // Cross-origin isolated: the page shares memory with the engine's worker (the walk mirror).
      expect(page.headers["cross-origin-opener-policy"]).toBe("same-origin");
      expect(page.headers["cross-origin-embedder-policy"]).toBe("require-corp");
    }
    expect((await rawGet(port, "/l/not-an-id")).status).toBe(400);
    expect((await rawGet(port, `/l/${id}/0`)).status).toBe(400);
    const escapes = [
      "/..%2f..%2fetc/passwd",
      "/%2e%2e/%2e%2e/etc/passwd",
      "/../../../etc/passwd",
      "/assets/../../package.json",
      "/assets/..%2f..%2f..%2fpackage.json",
      "/levels/%2e%2e/%2e%2e/package.json",
      "/..%5c..%5cpackage.json",
      "/%2e%2e%2f%2e%2e%2fserver%2fsrc%2fserver.ts",
      "/levels/%00.json",
      "/%",
    ];
    for (const path of escapes) {
      const response = await rawGet(port, path);
      expect([400, 404], path).toContain(response.status);
      expect(response.headers["content-type"], path).toMatch(/^application\/json/);
      expect(response.body).not.toMatch(/root:|"workspaces"|createServer/);
    }
    const listing = await rawGet(port, "/assets/");
    expect(listing.status).toBe(404);
  });

  it("answers level content as JSON only, never as HTML", async () => {
    const sneaky = renamed("<script>alert(1)</script>");
    const { id } = await create(sneaky);
    const response = await rawGet(port, `/api/levels/${id}`);
    expect(response.headers["content-type"]).toMatch(/^application\/json/);
    expect(response.headers["x-content-type-options"]).toBe("nosniff");
    expect(response.body).toBe(sneaky);
  });

  it("gives 20 concurrent publishes distinct consecutive revision numbers", async () => {
    const { id, editToken } = await create();
    const bodies = Array.from({ length: 20 }, (_, i) => renamed(`concurrent ${i}`));
    const responses = await Promise.all(bodies.map((body) => publish(id, editToken, body)));
    const numbers = responses.map((r) => r.json().revision as number);
    expect([...numbers].sort((a, b) => a - b)).toEqual(Array.from({ length: 20 }, (_, i) => i + 2));
    for (let i = 0; i < bodies.length; i++) {
      expect((await app.inject(`/api/levels/${id}/revisions/${numbers[i]}`)).body).toBe(bodies[i]);
    }
    const list = (await app.inject(`/api/levels/${id}/revisions`)).json().revisions;
    expect(list.map((r: { revision: number }) => r.revision)).toEqual(Array.from({ length: 21 }, (_, i) => i + 1));
  });
});

describe("rate limits and links", () => {
  it("answers 429 beyond the configured writes and reads per minute", async () => {
    const app = await createServer({ ...(await storage.fresh("sqlite")), rateLimits: { writes: 3, reads: 5 } });
    try {
      const statuses: number[] = [];
      for (let i = 0; i < 5; i++) {
        statuses.push((await app.inject({ method: "POST", url: "/api/levels", headers: JSON_TYPE, payload: TWO_ROOMS })).statusCode);
      }
      expect(statuses).toEqual([201, 201, 201, 429, 429]);
      const limited = await app.inject({ method: "POST", url: "/api/levels", headers: JSON_TYPE, payload: TWO_ROOMS });
      expect(limited.json().error.code).toBe("rate-limited");
      expect(limited.headers["retry-after"]).toBeDefined();
      const reads: number[] = [];
      for (let i = 0; i < 7; i++) reads.push((await app.inject("/api/health")).statusCode);
      expect(reads).toEqual([200, 200, 200, 200, 200, 429, 429]);
    } finally {
      await app.close();
    }
  });

  it("builds links from PUBLIC_URL when it is set", async () => {
    const app = await createServer({ ...(await storage.fresh("sqlite")), publicUrl: "https://levels.example/" });
    try {
      const created = (await app.inject({ method: "POST", url: "/api/levels", headers: JSON_TYPE, payload: TWO_ROOMS })).json();
      expect(created.url).toBe(`https://levels.example/l/${created.id}`);
    } finally {
      await app.close();
    }
  });
});

describe("several servers on one PostgreSQL database", () => {
  it("share levels and number concurrent publishes through either server consecutively", async () => {
    const database = await storage.fresh("postgres");
    const limits = { writes: 100_000, reads: 100_000 };
    const [a, b] = await Promise.all([createServer({ ...database, rateLimits: limits }), createServer({ ...database, rateLimits: limits })]);
    try {
      const created = (await a.inject({ method: "POST", url: "/api/levels", headers: JSON_TYPE, payload: TWO_ROOMS })).json();
      expect((await b.inject(`/api/levels/${created.id}`)).body).toBe(TWO_ROOMS);
      const auth = { ...JSON_TYPE, authorization: `Bearer ${created.editToken}` };
      const bodies = Array.from({ length: 20 }, (_, i) => renamed(`instance ${i % 2 ? "b" : "a"} ${i}`));
      const responses = await Promise.all(
        bodies.map((payload, i) => (i % 2 ? b : a).inject({ method: "POST", url: `/api/levels/${created.id}/revisions`, headers: auth, payload })),
      );
      const numbers = responses.map((r) => r.json().revision as number).sort((x, y) => x - y);
      expect(numbers).toEqual(Array.from({ length: 20 }, (_, i) => i + 2));
      const latestA = await a.inject(`/api/levels/${created.id}`);
      const latestB = await b.inject(`/api/levels/${created.id}`);
      expect(latestA.headers["x-revision"]).toBe("21");
      expect(latestB.body).toBe(latestA.body);
    } finally {
      await Promise.all([a.close(), b.close()]);
    }
  });
});
