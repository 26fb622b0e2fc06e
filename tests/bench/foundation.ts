// The foundation's performance figures (npm run bench runs it), measured in one run,
// printed as a table with ratios against the anchors named by the issue.
//   1. freedoom2 MAP12, WAD bytes → imported → packed → loaded core (target < 150 ms)
//   2. sector at point on MAP12, random points in the map's bounds:
//      wasm in Node (target ≥ 20 M queries/s), the same C built natively
//      (wasm/native time ≤ 1.3), and the npm package point-in-polygon testing
//      every sector (wasm must be ≥ 20x faster)
//   3. the core's peak memory for MAP12 (target < 16 MiB)
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import pointInPolygon from "point-in-polygon";
import { importMap } from "../../web/src/import/index";
import { packLevel, type LevelDocument } from "../../web/src/level/index";
import { loadCoreNode } from "../../web/src/core/node";
import { LocateMethod } from "../../web/src/core/core";
import { allPassed, printTable, type BenchRow } from "./table";

const WAD = "/usr/share/games/doom/freedoom2.wad";
const MAP = "MAP12";
const root = fileURLToPath(new URL("../..", import.meta.url));
const QUERIES = 2_000_000;
const BRUTE_QUERIES = 4_000;

const rows: BenchRow[] = [];

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

/** Deterministic random numbers (xorshift32), so every run measures the same points. */
function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 4294967296;
  };
}

function bounds(doc: LevelDocument) {
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (const v of doc.vertices) {
    minX = Math.min(minX, v.x);
    maxX = Math.max(maxX, v.x);
    minY = Math.min(minY, v.y);
    maxY = Math.max(maxY, v.y);
  }
  return { minX, minY, maxX, maxY };
}

function randomPoints(doc: LevelDocument, count: number): Float64Array {
  const b = bounds(doc);
  const next = rng(12345);
  const xy = new Float64Array(count * 2);
  for (let i = 0; i < count; i++) {
    xy[2 * i] = b.minX + next() * (b.maxX - b.minX);
    xy[2 * i + 1] = b.minY + next() * (b.maxY - b.minY);
  }
  return xy;
}

/** The point-in-polygon package over every sector, with the core's rule: even-odd over a sector's loops, smallest area wins. */
function bruteForceLocator(doc: LevelDocument) {
  const sectors = doc.sectors.map((sector) => {
    const rings: number[][][] = [];
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) rings.push(loop.map((i) => [doc.vertices[i].x, doc.vertices[i].y]));
    }
    let area = 0;
    for (const ring of rings) {
      for (let i = 0; i < ring.length; i++) {
        const a = ring[i],
          b = ring[(i + 1) % ring.length];
        area += a[0] * b[1] - b[0] * a[1];
      }
    }
    return { rings, area: Math.abs(area) };
  });
  return (x: number, y: number): number => {
    let best = -1;
    let bestArea = Infinity;
    const p = [x, y];
    for (let s = 0; s < sectors.length; s++) {
      let inside = false;
      for (const ring of sectors[s].rings) if (pointInPolygon(p, ring)) inside = !inside;
      if (inside && sectors[s].area < bestArea) {
        best = s;
        bestArea = sectors[s].area;
      }
    }
    return best;
  };
}

function time(fn: () => void, repeat: number): number {
  const samples: number[] = [];
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    fn();
    samples.push(performance.now() - t0);
  }
  return Math.min(...samples);
}

async function main(): Promise<void> {
  if (!existsSync(WAD)) throw new Error(`${WAD} is missing: install the Debian package freedoom`);
  const wad = new Uint8Array(readFileSync(WAD));

  // 1. Import to a loaded core.
  const core = await loadCoreNode();
  const importTimes: number[] = [];
  let doc!: LevelDocument;
  for (let i = 0; i < 12; i++) {
    const t0 = performance.now();
    doc = importMap(wad, MAP).document;
    const level = core.loadLevel(packLevel(doc));
    importTimes.push(performance.now() - t0);
    level.destroy();
  }
  const importMs = median(importTimes);
  rows.push({
    measure: `import ${MAP}, first run in a fresh process (code not yet optimised by V8)`,
    value: `${importTimes[0].toFixed(1)} ms`,
    anchor: "target 150 ms",
    ratio: `${(importTimes[0] / 150).toFixed(2)}x of target`,
    pass: undefined,
  });
  rows.push({
    measure: `import ${MAP} (${doc.sectors.length} sectors, ${doc.edges.length} edges): WAD bytes → loaded core, median of 12`,
    value: `${importMs.toFixed(1)} ms`,
    anchor: "target 150 ms",
    ratio: `${(importMs / 150).toFixed(2)}x of target`,
    pass: importMs < 150,
  });

  // 3. Peak memory, on a fresh core instance holding only MAP12.
  const freshCore = await loadCoreNode();
  const blob = packLevel(doc);
  const level = freshCore.loadLevel(blob);
  const peak = freshCore.memoryPeak();
  const linear = freshCore.linearMemoryBytes();
  const MiB = 1024 * 1024;
  rows.push({
    measure: `core peak heap for ${MAP} (linear memory ${(linear / MiB).toFixed(1)} MiB)`,
    value: `${(peak / MiB).toFixed(2)} MiB`,
    anchor: "target 16 MiB",
    ratio: `${(peak / (16 * MiB)).toFixed(2)}x of target`,
    pass: peak < 16 * MiB && linear <= 16 * MiB,
  });

  // 2. Sector at point.
  const xy = randomPoints(doc, QUERIES);
  // Points live in wasm memory (PointBatch), as the worker keeps them: the query, not a copy, is timed.
  const batch = freshCore.createPointBatch(QUERIES);
  batch.points().set(xy);
  batch.locate(level); // warm up
  const wasmMs = time(() => batch.locate(level), 9);
  const wasmQps = QUERIES / (wasmMs / 1000);
  const out = batch.results().slice();
  batch.free();
  let checksum = 0;
  for (let i = 0; i < QUERIES; i++) checksum += out[i];
  rows.push({
    measure: `sector at point, wasm in Node (${(QUERIES / 1e6).toFixed(0)} M random points in the map's bounds, batch)`,
    value: `${(wasmQps / 1e6).toFixed(1)} M/s`,
    anchor: "target 20 M/s",
    ratio: `${(wasmQps / 20e6).toFixed(2)}x of target`,
    pass: wasmQps >= 20e6,
  });
  const single = 200_000;
  const singleMs = time(() => {
    for (let i = 0; i < single; i++) level.sectorAt(xy[2 * i], xy[2 * i + 1]);
  }, 5);
  rows.push({
    measure: "sector at point, wasm, one JS call per point",
    value: `${(single / (singleMs / 1000) / 1e6).toFixed(1)} M/s`,
    anchor: "target 20 M/s",
    ratio: `${(single / (singleMs / 1000) / 20e6).toFixed(2)}x of target`,
    pass: undefined,
  });

  // Native build of the same C, same blob and points.
  const dir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  try {
    const blobFile = join(dir, "map12.wwlv");
    const pointsFile = join(dir, "points.f64");
    writeFileSync(blobFile, blob);
    writeFileSync(pointsFile, new Uint8Array(xy.buffer));
    execFileSync("make", ["-s", "-C", join(root, "core-wasm"), "bench"], { stdio: "inherit" });
    const output = execFileSync(join(root, "core-wasm", "build", "bench_locate"), [blobFile, pointsFile, "9"], { encoding: "utf8" });
    const native = output
      .split("\n")
      .filter((line) => line.startsWith("{"))
      .map((line) => JSON.parse(line))
      .find((r) => typeof r.qps === "number");
    if (!native) throw new Error(`bench_locate printed no result:\n${output}`);
    const ratio = native.qps / wasmQps;
    rows.push({
      measure: "sector at point, same C native (clang-19 -O3)",
      value: `${(native.qps / 1e6).toFixed(1)} M/s`,
      anchor: "wasm/native time ≤ 1.3",
      ratio: `wasm/native ${ratio.toFixed(2)}`,
      pass: ratio <= 1.3 && native.checksum === checksum,
    });
    if (native.checksum !== checksum) process.stderr.write(`native checksum ${native.checksum} != wasm ${checksum}\n`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }

  // Brute force with the npm package point-in-polygon, on a subset.
  const brute = bruteForceLocator(doc);
  const subset = xy.subarray(0, BRUTE_QUERIES * 2);
  let agree = 0;
  const bruteMs = time(() => {
    agree = 0;
    for (let i = 0; i < BRUTE_QUERIES; i++) if (brute(subset[2 * i], subset[2 * i + 1]) === out[i]) agree++;
  }, 3);
  const bruteQps = BRUTE_QUERIES / (bruteMs / 1000);
  rows.push({
    measure: `point-in-polygon (npm) over every sector (${BRUTE_QUERIES} points; agrees on ${agree})`,
    value: `${(bruteQps / 1e6).toFixed(3)} M/s`,
    anchor: "wasm ≥ 20x faster",
    ratio: `wasm ${(wasmQps / bruteQps).toFixed(0)}x faster`,
    pass: wasmQps / bruteQps >= 20,
  });

  // The article's two whole-sector tests, brute force over every sector in wasm.
  for (const [name, method] of [
    ["crossing test (divide-free)", LocateMethod.BruteCrossing],
    ["quadrant count", LocateMethod.BruteQuadrant],
  ] as const) {
    const n = BRUTE_QUERIES;
    const ms = time(() => {
      for (let i = 0; i < n; i++) level.sectorAtMethod(xy[2 * i], xy[2 * i + 1], method);
    }, 3);
    rows.push({
      measure: `whole-sector ${name}, every sector, wasm`,
      value: `${(n / (ms / 1000) / 1e6).toFixed(3)} M/s`,
      anchor: "indexed default",
      ratio: `indexed ${(wasmQps / (n / (ms / 1000))).toFixed(0)}x faster`,
      pass: undefined,
    });
  }
  level.destroy();

  printTable(`Wrightwood foundation bench (core ${core.buildId()})`, rows);
  process.exitCode = allPassed(rows) ? 0 : 1;
}

await main();
