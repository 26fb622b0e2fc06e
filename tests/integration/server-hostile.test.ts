// Hostile requests against the real server (server/dist/server.mjs in a child
// process, on SQLite): a level that is slow to check does not block the
// server, the check deadline and the per-client budget of check time refuse
// in the documented shape, links never echo a hostile Host header, and
// malformed requests get the documented error shape.
import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { request as httpRequest } from "node:http";
import { connect } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { startServerProcess, type ServerProcess } from "../../server/src/testing/server-process";
import { stripsLevel } from "../../server/src/testing/hostile-levels";

const root = fileURLToPath(new URL("../..", import.meta.url));
const TWO_ROOMS = readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8");
/** 8.2 MB, near the 8 MiB cap: parsing it alone takes a worker tens of ms, and today's validator minutes. */
const STRIPS = stripsLevel(32_000);

interface Answer {
  status: number;
  headers: Record<string, string | string[] | undefined>;
  body: string;
}

/** One HTTP request over loopback, sent as given (headers included), optionally from another local address. */
function send(
  port: number,
  options: { method?: string; path?: string; headers?: Record<string, string>; body?: string | Buffer; from?: string },
): Promise<Answer> {
  return new Promise((resolve, reject) => {
    const headers = { ...(options.body !== undefined ? { "content-type": "application/json" } : {}), ...options.headers };
    const request = httpRequest(
      {
        host: "127.0.0.1",
        port,
        method: options.method ?? "GET",
        path: options.path ?? "/",
        headers,
        localAddress: options.from,
        setHost: !("host" in headers),
      },
      (response) => {
        let body = "";
        response.setEncoding("utf8");
        response.on("data", (chunk) => (body += chunk));
        response.on("end", () => resolve({ status: response.statusCode ?? 0, headers: response.headers, body }));
      },
    );
    request.on("error", reject);
    request.end(options.body);
  });
}

/** Raw bytes on a socket, for requests an HTTP client will not send; resolves with the whole answer once the server closes. */
function sendRaw(port: number, text: string): Promise<string> {
  return new Promise((resolve, reject) => {
    const socket = connect(port, "127.0.0.1", () => socket.write(text));
    let answer = "";
    socket.setEncoding("utf8");
    socket.on("data", (chunk) => (answer += chunk));
    socket.on("end", () => resolve(answer));
    socket.on("error", reject);
  });
}

/** The documented error shape: {"error": {"code", "message", "problems"?}} and nothing else. */
function expectErrorShape(body: string, code?: string): { code: string; message: string } {
  const value = JSON.parse(body);
  expect(Object.keys(value)).toEqual(["error"]);
  expect(typeof value.error.code).toBe("string");
  expect(typeof value.error.message).toBe("string");
  expect(Object.keys(value.error).filter((key) => !["code", "message", "problems"].includes(key))).toEqual([]);
  if (code) expect(value.error.code).toBe(code);
  return value.error;
}

const dirs: string[] = [];
const dataDir = () => {
  const dir = mkdtempSync(join(tmpdir(), "ww-hostile-"));
  dirs.push(dir);
  return dir;
};
afterAll(() => {
  for (const dir of dirs) rmSync(dir, { recursive: true, force: true });
});

describe("the server under hostile uploads (default deadline)", () => {
  let server: ServerProcess;
  beforeAll(async () => {
    server = await startServerProcess({ DATA_DIR: dataDir(), RATE_LIMIT_WRITES: "100000", RATE_LIMIT_READS: "100000" });
  });
  afterAll(() => server?.stop());

  it("answers /api/health at once while a level that is slow to check is being checked", async () => {
    let pending = true;
    const upload = send(server.port, { method: "POST", path: "/api/levels", body: STRIPS }).finally(() => (pending = false));
    const whilePending: number[] = [];
    while (pending) {
      const started = performance.now();
      const health = await send(server.port, { path: "/api/health" });
      const elapsed = performance.now() - started;
      expect(health.status).toBe(200);
      if (pending) whilePending.push(elapsed);
      await new Promise((resolve) => setTimeout(resolve, 20));
    }
    const answer = await upload;
    // Stored if the validator is fast enough, refused as too complex if not; never a 500, never a hang.
    expect([201, 422], answer.body).toContain(answer.status);
    if (answer.status === 422) expectErrorShape(answer.body, "too-complex");
    expect(whilePending.length).toBeGreaterThan(0);
    // Not a benchmark (that is npm run bench): a health check that waited for the upload would take seconds.
    expect(Math.max(...whilePending)).toBeLessThan(1000);
  });

  it("builds links from a valid Host header and never echoes a hostile one", async () => {
    const create = (host: string) => send(server.port, { method: "POST", path: "/api/levels", headers: { host }, body: TWO_ROOMS });
    const hostile = await create('evil.example"><script>');
    expect(hostile.status).toBe(201);
    const { id, url } = JSON.parse(hostile.body);
    expect(url).toBe(`http://127.0.0.1:${server.port}/l/${id}`);
    expect(hostile.body).not.toMatch(/evil|<script>/);
    for (const bad of ["evil.example/path", "evil.example:80:80", "a b", "evil.example@other", "[::1", "-bad.example"]) {
      const answer = await create(bad);
      expect(answer.status, bad).toBe(201);
      expect(JSON.parse(answer.body).url, bad).toMatch(new RegExp(`^http://127\\.0\\.0\\.1:${server.port}/l/`));
    }
    // HTTP/1.0 needs no Host: the link then names the address the request arrived on.
    const old = await sendRaw(
      server.port,
      `POST /api/levels HTTP/1.0\r\nContent-Type: application/json\r\nContent-Length: ${Buffer.byteLength(TWO_ROOMS)}\r\n\r\n${TWO_ROOMS}`,
    );
    expect(old).toMatch(/^HTTP\/1\.1 201 /);
    expect(JSON.parse(old.slice(old.indexOf("\r\n\r\n") + 4)).url).toMatch(new RegExp(`^http://127\\.0\\.0\\.1:${server.port}/l/`));
    for (const good of ["levels.example", "levels.example:8443", "127.0.0.1:9", "[::1]:8080"]) {
      const answer = await create(good);
      expect(JSON.parse(answer.body).url, good).toMatch(new RegExp(`^http://${good.replace(/[.[\]]/g, "\\$&")}/l/`));
    }
  });

  it("answers bad paths, oversized headers and malformed requests in the documented error shape", async () => {
    for (const path of ["/%ZZ", "/%C0%AE", "/api/levels/%E0%A4%A"]) {
      const answer = await send(server.port, { path });
      expect(answer.status, path).toBe(400);
      expect(answer.headers["content-type"], path).toMatch(/^application\/json/);
      expectErrorShape(answer.body, "bad-path");
    }
    const big = await send(server.port, { path: "/api/health", headers: { "x-padding": "a".repeat(20_000) } });
    expect(big.status).toBe(431);
    expect(big.headers["content-type"]).toMatch(/^application\/json/);
    expectErrorShape(big.body, "headers-too-large");
    const garbage = await sendRaw(server.port, "GET / HTTP/1.1\r\nHost: x\r\nContent-Length: nope\r\n\r\n");
    expect(garbage).toMatch(/^HTTP\/1\.1 400 /);
    expectErrorShape(garbage.slice(garbage.indexOf("\r\n\r\n") + 4), "bad-request");
    const hostless = await sendRaw(server.port, "GET /api/health HTTP/1.1\r\nConnection: close\r\n\r\n");
    expect(hostless).toMatch(/^HTTP\/1\.1 400 /);
    expectErrorShape(hostless.slice(hostless.indexOf("\r\n\r\n") + 4), "missing-host");
    expect((await send(server.port, { path: "/api/health" })).status).toBe(200);
  });

  it("accepts a UTF-8 BOM, as wrightwood check does, and stores the level without it", async () => {
    const withBom = Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from(TWO_ROOMS)]);
    const file = join(dataDir(), "bom.json");
    writeFileSync(file, withBom);
    const check = spawnSync(process.execPath, [join(root, "server", "bin", "wrightwood.mjs"), "check", file], { encoding: "utf8" });
    expect(check.status, check.stdout + check.stderr).toBe(0);
    const created = await send(server.port, { method: "POST", path: "/api/levels", body: withBom });
    expect(created.status, created.body).toBe(201);
    const stored = await send(server.port, { path: `/api/levels/${JSON.parse(created.body).id}` });
    expect(stored.body).toBe(TWO_ROOMS);
  });

  it("refuses a fork whose revision is not a JSON integer", async () => {
    const { id } = JSON.parse((await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS })).body);
    for (const body of ['{"revision":"1"}', '{"revision":1.5}', '{"revision":null}', '{"revision":[1]}']) {
      const answer = await send(server.port, { method: "POST", path: `/api/levels/${id}/fork`, body });
      expect(answer.status, body).toBe(400);
      const error = expectErrorShape(answer.body, "bad-revision");
      if (body.includes('"1"')) expect(error.message).toMatch(/must be an integer/);
    }
    const padded = await send(server.port, { method: "POST", path: `/api/levels/${id}/fork`, body: JSON.stringify({ revision: 1, pad: "x".repeat(4096) }) });
    expect(padded.status).toBe(400);
    expectErrorShape(padded.body, "bad-fork-request");
    expect((await send(server.port, { method: "POST", path: `/api/levels/${id}/fork`, body: '{"revision":1}' })).status).toBe(201);
  });
});

describe("the check deadline and the per-client budget of check time", () => {
  let server: ServerProcess;
  beforeAll(async () => {
    // A 250 ms deadline: the 8 MB strips level cannot be parsed and checked in it, two rooms can
    // (even on a loaded machine, where a niced check worker gets little of the CPU).
    server = await startServerProcess({
      DATA_DIR: dataDir(),
      RATE_LIMIT_WRITES: "100000",
      RATE_LIMIT_READS: "100000",
      CHECK_DEADLINE_MS: "250",
      CHECK_BUDGET_MS: "600",
    });
  });
  afterAll(() => server?.stop());

  it("refuses a check past its deadline with 422 too-complex and keeps serving", async () => {
    const answer = await send(server.port, { method: "POST", path: "/api/levels", body: STRIPS, from: "127.0.0.2" });
    expect(answer.status, answer.body).toBe(422);
    expect(expectErrorShape(answer.body, "too-complex").message).toMatch(/too complex to check within 250 ms/);
    // The worker that was stopped has been replaced: the next upload is checked and stored.
    const next = await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS, from: "127.0.0.3" });
    expect(next.status, next.body).toBe(201);
  });

  it("answers 429 check-budget once a client has used its check time, and only to that client", async () => {
    const statuses: number[] = [];
    let limited: Answer | undefined;
    for (let i = 0; i < 8 && !limited; i++) {
      const answer = await send(server.port, { method: "POST", path: "/api/levels", body: STRIPS, from: "127.0.0.4" });
      statuses.push(answer.status);
      if (answer.status === 429) limited = answer;
      else expect(answer.status, answer.body).toBe(422);
    }
    // Each refused check uses its 250 ms of the 600 ms budget: the 429 comes by the fourth upload.
    expect(statuses[0]).toBe(422);
    expect(limited, `statuses: ${statuses}`).toBeDefined();
    expect(expectErrorShape(limited!.body, "check-budget").message).toMatch(/checking time/);
    expect(Number(limited!.headers["retry-after"])).toBeGreaterThan(0);
    // The budget is the client's: even a small level from it waits for the window, another client's is stored.
    expect((await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS, from: "127.0.0.4" })).status).toBe(429);
    expect((await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS, from: "127.0.0.5" })).status).toBe(201);
  });
});

describe("the queue of checks", () => {
  let server: ServerProcess;
  beforeAll(async () => {
    server = await startServerProcess({ DATA_DIR: dataDir(), RATE_LIMIT_WRITES: "100000", RATE_LIMIT_READS: "100000", CHECK_DEADLINE_MS: "300" });
  });
  afterAll(() => server?.stop());

  it("serves clients in turn: one client's queued uploads do not make another's wait for all of them", async () => {
    // Today each of these checks runs into the 300 ms deadline; a faster validator shortens them, and the order still holds.
    const strips = stripsLevel(8000); // 2 MB: eight of them fit in one client's 16 MiB of waiting bytes
    const order: string[] = [];
    const many = Array.from({ length: 8 }, (_, i) =>
      send(server.port, { method: "POST", path: "/api/levels", body: strips, from: "127.0.0.6" }).then((answer) => {
        order.push(`many ${i}`);
        return answer;
      }),
    );
    await new Promise((resolve) => setTimeout(resolve, 50));
    const one = await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS, from: "127.0.0.7" });
    order.push("one");
    expect(one.status, one.body).toBe(201);
    for (const answer of await Promise.all(many)) expect([201, 422], answer.body).toContain(answer.status);
    // First come, first served would put "one" last; in turns it waits for the running check and one of the other client's.
    expect(order.indexOf("one"), order.join(", ")).toBeLessThan(5);
  });
});

describe("uploads whose client has gone", () => {
  let server: ServerProcess;
  beforeAll(async () => {
    server = await startServerProcess({
      DATA_DIR: dataDir(),
      RATE_LIMIT_WRITES: "100000",
      RATE_LIMIT_READS: "100000",
      CHECK_DEADLINE_MS: "300",
      CHECK_BUDGET_MS: "700",
    });
  });
  afterAll(() => server?.stop());

  it("drops the waiting checks of a client that disconnected, without charging its budget", async () => {
    const strips = Buffer.from(stripsLevel(8000));
    // Four uploads whose client hangs up once the server has them: the first runs (up to 300 ms), the rest wait.
    const sockets = Array.from({ length: 4 }, () => {
      const socket = connect(server.port, "127.0.0.1");
      socket.on("error", () => {});
      socket.write(`POST /api/levels HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: ${strips.length}\r\n\r\n`);
      socket.write(strips);
      return socket;
    });
    await new Promise((resolve) => setTimeout(resolve, 150));
    for (const socket of sockets) socket.destroy();
    // Had the three waiting ones been checked, this client would have spent 1.2 s of its 0.7 s budget.
    const after = await send(server.port, { method: "POST", path: "/api/levels", body: TWO_ROOMS });
    expect(after.status, after.body).toBe(201);
  });
});
