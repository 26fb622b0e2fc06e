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
// Run after a build: node --import tsx tests/bench/server.ts [--seconds 10] [--no-postgres]
import { spawn, type ChildProcess } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { createGridLevel } from "../../web/src/level/index";
import { startTestPostgres } from "../../server/src/testing/postgres";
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

interface Server {
  child: ChildProcess;
  origin: string;
}

function startServer(env: Record<string, string>): Promise<Server> {
  const child = spawn(process.execPath, [join(root, "server", "dist", "server.mjs")], {
    cwd: root,
    env: { ...process.env, ...env, PORT: "0", HOST: "127.0.0.1", CI: "true", RATE_LIMIT_READS: "1000000000", RATE_LIMIT_WRITES: "1000000000" },
    stdio: ["ignore", "pipe", "inherit"],
  });
  return new Promise((resolveServer, reject) => {
    let output = "";
    child.stdout!.on("data", (chunk: Buffer) => {
      output += chunk.toString();
      const match = /running at (http:\/\/[^/\s]+)\//.exec(output);
      if (match) resolveServer({ child, origin: match[1] });
    });
    child.once("exit", (code) => reject(new Error(`the server exited with ${code}: ${output}`)));
  });
}

async function stopServer(server: Server): Promise<void> {
  const exited = new Promise((done) => server.child.once("exit", done));
  server.child.kill("SIGTERM");
  await exited;
}

async function share(origin: string, body: string): Promise<{ id: string; editToken: string }> {
  const response = await fetch(`${origin}/api/levels`, { method: "POST", headers: { "content-type": "application/json" }, body });
  if (response.status !== 201) throw new Error(`creating the bench level answered ${response.status}: ${await response.text()}`);
  return (await response.json()) as { id: string; editToken: string };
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

export async function main(args: string[] = process.argv.slice(2)): Promise<boolean> {
  const secondsAt = args.indexOf("--seconds");
  const duration = secondsAt >= 0 ? Number(args[secondsAt + 1]) : 10;
  const withPostgres = !args.includes("--no-postgres");
  const connections = 10;
  const big = JSON.stringify(createGridLevel(40, 25, 1));
  const small = readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8");
  const json = { "content-type": "application/json" };
  const rows: Row[] = [];
  process.stdout.write(`bench level: 1,000 sectors (createGridLevel(40, 25, 1)), ${(big.length / 1024).toFixed(0)} KiB; ${connections} connections, ${duration} s each\n`);

  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const sqlite = await startServer({ DATA_DIR: dataDir });
  try {
    const level = await share(sqlite.origin, big);
    const get = { url: `${sqlite.origin}/api/levels/${level.id}`, connections };
    await autocannon({ ...get, duration: 1 }); // warm-up
    rows.push(...rowsFor("SQLite GET 1,000-sector level", await autocannon({ ...get, duration }), 5000, 20));
    rows.push(
      ...rowsFor("SQLite POST /api/levels (create)", await autocannon({ url: `${sqlite.origin}/api/levels`, connections, duration, method: "POST", headers: json, body: small }), 500, 50),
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
    await stopServer(sqlite);
    rmSync(dataDir, { recursive: true, force: true });
  }

  if (withPostgres) {
    const postgres = await startTestPostgres();
    try {
      const server = await startServer({ DATABASE_URL: await postgres.createDatabase("wrightwood_bench") });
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
        await stopServer(server);
      }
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
