// The sharing server under load: the real server (server/dist/server.mjs) in
// a child process on SQLite in a temp DATA_DIR, driven over loopback by
// autocannon in this process. Rate limits are raised for the run
// (RATE_LIMIT_READS / RATE_LIMIT_WRITES = 1e9), since one client makes every
// request. The GETs send no Accept-Encoding (autocannon's default), so the
// whole 1,000-sector document (createGridLevel(40, 25, 1), about 260 KB) is
// transferred each time; a browser, sending Accept-Encoding: gzip, gets the
// cached gzip copy instead (about 10x smaller). autocannon is not asked for gzip
// because it decodes every body to a string, which for binary data costs the
// client more than the server spends on the request.
//   1. GET /api/levels/:id of a 1,000-sector level   ≥ 5,000 req/s, p99 < 20 ms, no errors
//   2. POST /api/levels (public/levels/two-rooms.json) ≥ 500 req/s, p99 < 50 ms, no errors
//   3. POST /api/levels/:id/revisions with the token   ≥ 500 req/s, p99 < 50 ms, no errors
//   4. the same GET and publish on PostgreSQL (informational, no anchor)
//   5. on each backend, GET /api/health one after another while a bounded stream
//      of hostile uploads (strips of 0.5, 2 and 8.2 MB, 6,000 stacked triangles;
//      issue 11) is sent from four client addresses, two at a time each, with the
//      server's default check deadline and budget: p99 < 100 ms, no 500 ever
// Run after a build: node --import tsx tests/bench/server.ts [--seconds 10] [--no-postgres] [--hostile-only]
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { request as httpRequest } from "node:http";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { performance } from "node:perf_hooks";
import { fileURLToPath } from "node:url";
import { createGridLevel } from "../../web/src/level/index";
import { startTestPostgres } from "../../server/src/testing/postgres";
import { stackedTrianglesLevel, stripsLevel } from "../../server/src/testing/hostile-levels";
import { startServerProcess, type ServerProcess } from "../../server/src/testing/server-process";
import { printTable, type BenchRow } from "./table";

const root = fileURLToPath(new URL("../..", import.meta.url));

interface AutocannonResult {
  requests: { average: number; total: number };
  latency: { p99: number; p50: number };
  errors: number;
  timeouts: number;
  non2xx: number;
  throughput: { average: number };
}
interface AutocannonOptions {
  url: string;
  connections: number;
  duration: number;
  method?: string;
  headers?: Record<string, string>;
  body?: string;
}
// autocannon ships no types; its programmatic API returns a promise when given no callback.
const autocannon = createRequire(import.meta.url)("autocannon") as (options: AutocannonOptions) => Promise<AutocannonResult>;

type Row = BenchRow;

/**
 * The built server with the request rate limits raised (one client makes every
 * request), and for the throughput measures the budget of check time too
 * (tens of thousands of small uploads from one address spend its 10 s a minute).
 */
function startServer(env: Record<string, string>, defaultChecks = false): Promise<ServerProcess> {
  const checks: Record<string, string> = defaultChecks ? {} : { CHECK_BUDGET_MS: "1000000000" };
  return startServerProcess({ ...env, ...checks, RATE_LIMIT_READS: "1000000000", RATE_LIMIT_WRITES: "1000000000" });
}

/** The hostile-upload measure on a fresh server with the default check deadline and budget. */
async function hostileOn(label: string, env: Record<string, string>, seconds: number): Promise<Row[]> {
  const server = await startServer(env, true);
  try {
    return await hostileRows(label, server, seconds, await idleHealthP99(server.origin));
  } finally {
    await server.stop();
  }
}

async function share(origin: string, body: string): Promise<{ id: string; editToken: string }> {
  const response = await fetch(`${origin}/api/levels`, { method: "POST", headers: { "content-type": "application/json" }, body });
  if (response.status !== 201) throw new Error(`creating the bench level answered ${response.status}: ${await response.text()}`);
  return (await response.json()) as { id: string; editToken: string };
}

/** One POST of `body` from the local address `from`; resolves with the status (0 for a connection error). */
function upload(port: number, body: Buffer, from: string): Promise<number> {
  return new Promise((resolveStatus) => {
    const request = httpRequest(
      {
        host: "127.0.0.1",
        port,
        method: "POST",
        path: "/api/levels",
        localAddress: from,
        headers: { "content-type": "application/json", "content-length": body.length },
      },
      (response) => {
        response.resume();
        response.on("end", () => resolveStatus(response.statusCode ?? 0));
      },
    );
    request.on("error", () => resolveStatus(0));
    request.end(body);
  });
}

function percentile(sorted: number[], p: number): number {
  return sorted[Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1)];
}

/** GET /api/health one after another (10 ms apart) until `done`; the latencies in ms. */
async function probeHealth(origin: string, done: () => boolean): Promise<number[]> {
  const latencies: number[] = [];
  while (!done()) {
    const started = performance.now();
    const response = await fetch(`${origin}/api/health`);
    await response.arrayBuffer();
    latencies.push(response.status === 200 ? performance.now() - started : Infinity);
    await new Promise((wait) => setTimeout(wait, 10));
  }
  return latencies;
}

const HEALTH_P99_MS = 100;

/** Health latency while hostile uploads stream in for `seconds`, and how the uploads were answered. */
async function hostileRows(label: string, server: ServerProcess, seconds: number, idleP99: number): Promise<Row[]> {
  const bodies = [stripsLevel(2000), stripsLevel(8000), stackedTrianglesLevel(6000), stripsLevel(32_000)].map((text) => Buffer.from(text));
  const ends = performance.now() + seconds * 1000;
  const statuses = new Map<number, number>();
  const senders = Array.from({ length: 8 }, async (_, i) => {
    // Four client addresses, two uploads in flight from each, cycling through the sizes.
    for (let k = i; performance.now() < ends; k++) {
      const status = await upload(server.port, bodies[k % bodies.length], `127.0.0.${10 + (i % 4)}`);
      statuses.set(status, (statuses.get(status) ?? 0) + 1);
    }
  });
  let streaming = true;
  const probe = probeHealth(server.origin, () => !streaming);
  await Promise.all(senders);
  streaming = false;
  const latencies = (await probe).sort((a, b) => a - b);
  const p99 = percentile(latencies, 99);
  const failures = (statuses.get(500) ?? 0) + (statuses.get(0) ?? 0);
  const answered = [...statuses].sort(([a], [b]) => a - b).map(([status, n]) => `${n}× ${status === 0 ? "connection error" : status}`);
  return [
    {
      measure: `${label} health while hostile uploads stream in: p99`,
      value: `${p99.toFixed(1)} ms`,
      anchor: `< ${HEALTH_P99_MS} ms`,
      ratio: `${(p99 / HEALTH_P99_MS).toFixed(2)} of limit`,
      pass: p99 < HEALTH_P99_MS,
    },
    {
      measure: `${label} health while hostile uploads stream in: max (p50)`,
      value: `${latencies[latencies.length - 1].toFixed(1)} ms (${percentile(latencies, 50).toFixed(1)} ms), ${latencies.length} requests`,
      anchor: "informational",
      ratio: `idle p99 ${idleP99.toFixed(1)} ms`,
      pass: undefined,
    },
    {
      measure: `${label} hostile uploads answered (${seconds} s)`,
      value: answered.join(", "),
      anchor: "no 500, no connection error",
      ratio: "",
      pass: failures === 0,
    },
  ];
}

/** Health latency p99 with nothing else happening, over `count` requests. */
async function idleHealthP99(origin: string, count = 200): Promise<number> {
  let n = 0;
  const latencies = await probeHealth(origin, () => n++ >= count);
  return percentile(
    latencies.sort((a, b) => a - b),
    99,
  );
}

function rowsFor(label: string, result: AutocannonResult, minRate: number | undefined, maxP99: number | undefined): Row[] {
  const failures = result.errors + result.timeouts + result.non2xx;
  const rate = result.requests.average;
  const p99 = result.latency.p99;
  return [
    {
      measure: `${label}: requests/s`,
      value: rate.toFixed(0),
      anchor: minRate === undefined ? "informational" : `≥ ${minRate}`,
      ratio: minRate === undefined ? "" : `${(rate / minRate).toFixed(2)}x`,
      pass: minRate === undefined ? undefined : rate >= minRate,
    },
    {
      measure: `${label}: p99 latency`,
      value: `${p99} ms`,
      anchor: maxP99 === undefined ? "informational" : `< ${maxP99} ms`,
      ratio: maxP99 === undefined ? "" : `${(p99 / maxP99).toFixed(2)} of limit`,
      pass: maxP99 === undefined ? undefined : p99 < maxP99,
    },
    {
      measure: `${label}: errors + non-2xx`,
      value: `${failures} of ${result.requests.total}`,
      anchor: "0",
      ratio: "",
      pass: failures === 0,
    },
  ];
}

interface Throughput {
  duration: number;
  connections: number;
  big: string;
  small: string;
}

/** GET, create and publish throughput on SQLite (anchored). */
async function sqliteThroughput(env: Record<string, string>, { duration, connections, big, small }: Throughput): Promise<Row[]> {
  const json = { "content-type": "application/json" };
  const sqlite = await startServer(env);
  const rows: Row[] = [];
  try {
    const level = await share(sqlite.origin, big);
    const get = { url: `${sqlite.origin}/api/levels/${level.id}`, connections };
    await autocannon({ ...get, duration: 1 }); // warm-up
    rows.push(...rowsFor("SQLite GET 1,000-sector level", await autocannon({ ...get, duration }), 5000, 20));
    rows.push(
      ...rowsFor(
        "SQLite POST /api/levels (create)",
        await autocannon({ url: `${sqlite.origin}/api/levels`, connections, duration, method: "POST", headers: json, body: small }),
        500,
        50,
      ),
    );
    const target = await share(sqlite.origin, small);
    rows.push(
      ...rowsFor(
        "SQLite POST …/revisions (publish)",
        await autocannon({
          url: `${sqlite.origin}/api/levels/${target.id}/revisions`,
          connections,
          duration,
          method: "POST",
          headers: { ...json, authorization: `Bearer ${target.editToken}` },
          body: small,
        }),
        500,
        50,
      ),
    );
  } finally {
    await sqlite.stop();
  }
  return rows;
}

/** GET and publish throughput on PostgreSQL (informational). */
async function postgresThroughput(env: Record<string, string>, { duration, connections, big, small }: Throughput): Promise<Row[]> {
  const json = { "content-type": "application/json" };
  const server = await startServer(env);
  const rows: Row[] = [];
  try {
    const level = await share(server.origin, big);
    const get = { url: `${server.origin}/api/levels/${level.id}`, connections };
    await autocannon({ ...get, duration: 1 });
    rows.push(...rowsFor("PostgreSQL GET 1,000-sector level", await autocannon({ ...get, duration }), undefined, undefined));
    const target = await share(server.origin, small);
    rows.push(
      ...rowsFor(
        "PostgreSQL POST …/revisions (publish)",
        await autocannon({
          url: `${server.origin}/api/levels/${target.id}/revisions`,
          connections,
          duration,
          method: "POST",
          headers: { ...json, authorization: `Bearer ${target.editToken}` },
          body: small,
        }),
        undefined,
        undefined,
      ),
    );
  } finally {
    await server.stop();
  }
  return rows;
}

export async function main(args: string[] = process.argv.slice(2)): Promise<boolean> {
  const secondsAt = args.indexOf("--seconds");
  const duration = secondsAt >= 0 ? Number(args[secondsAt + 1]) : 10;
  const withPostgres = !args.includes("--no-postgres");
  const connections = 10;
  const big = JSON.stringify(createGridLevel(40, 25, 1));
  const small = readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8");
  const throughput = { duration, connections, big, small };
  const hostileOnly = args.includes("--hostile-only");
  const rows: Row[] = [];
  process.stdout.write(
    `bench level: 1,000 sectors (createGridLevel(40, 25, 1)), ${(big.length / 1024).toFixed(0)} KiB; ${connections} connections, ${duration} s each\n`,
  );

  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  try {
    if (!hostileOnly) rows.push(...(await sqliteThroughput({ DATA_DIR: dataDir }, throughput)));
    rows.push(...(await hostileOn("SQLite", { DATA_DIR: dataDir }, duration)));
  } finally {
    rmSync(dataDir, { recursive: true, force: true });
  }

  if (withPostgres) {
    const postgres = await startTestPostgres();
    try {
      if (!hostileOnly) rows.push(...(await postgresThroughput({ DATABASE_URL: await postgres.createDatabase("wrightwood_bench") }, throughput)));
      rows.push(...(await hostileOn("PostgreSQL", { DATABASE_URL: await postgres.createDatabase("wrightwood_hostile") }, duration)));
    } finally {
      await postgres.stop();
    }
  }

  printTable("Wrightwood server bench (loopback)", rows);
  return rows.every((r) => r.pass !== false);
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.exitCode = (await main()) ? 0 : 1;
}
