// Hostile geometry, in Node and in Chromium.
// Triangulation, in Node: the sweep (web/src/level/triangulate.ts) against
// earcut, its anchor, in the same run, on the 20,000-hole sector and on all of
// freedoom2 MAP12's polygons.
// In Chromium: a level with one sector of 20,000 holes and one with a
// 100,000-vertex sector, each loaded through the page's test API and opened in
// 3D. Measures the longest main-thread task (Chromium's longtask entries) from
// the load until the 3D view is complete (under 1 s passes: a frozen page is
// what this guards against; the anchor shown is that sector's mesh built on one
// thread in Node, what the page's thread used to spend in one task when 3D
// opened), the time until the level is shown and until the mesh worker has
// built the sector; then, with the mesh shown, the longest frame while orbiting
// the 3D view, the script (JavaScript) time in those frames, from a CPU
// profile, and how long a key press takes to be handled.
// Run: node --import tsx tests/bench/hostile.ts (after node server/scripts/setup.mjs).

import { chromium, type Page } from "@playwright/test";
import earcut from "earcut";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { importMap } from "../../web/src/import/index";
import { derivePortals } from "../../web/src/level/index";
import { triangulatePolygon } from "../../web/src/level/triangulate";
import type { LevelDocument } from "../../web/src/level/types";
import type { WrightwoodTestApi } from "../../web/src/ui/testApi";
import { buildSectorMesh, sectorEdgeOffsets } from "../../web/src/views/3d/sectorMesh";
import { manyHolesLevel, manyVerticesLevel } from "../e2e/hostileLevels";
import { ARGS, freePort, startServer } from "./editor";
import { allPassed, printTable, type BenchRow, runIfMain } from "./table";

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
    longTasks: [number, number][];
  }
}

/** Each polygon of a level as x, y pairs (outer loop, then holes) with its holes' starts. */
function flatPolygons(doc: LevelDocument): { coords: Float64Array; holeStarts: number[] }[] {
  const out: { coords: Float64Array; holeStarts: number[] }[] = [];
  for (const sector of doc.sectors) {
    for (const polygon of sector.polygons) {
      const coords: number[] = [],
        holeStarts: number[] = [];
      for (const loop of [polygon.outer, ...polygon.holes]) {
        if (coords.length) holeStarts.push(coords.length / 2);
        for (const v of loop) coords.push(doc.vertices[v].x, doc.vertices[v].y);
      }
      out.push({ coords: Float64Array.from(coords), holeStarts });
    }
  }
  return out;
}

/** Milliseconds to triangulate every polygon of `doc` with `triangulate`, best of `runs`. */
function timeTriangulation(doc: LevelDocument, triangulate: (coords: Float64Array, holeStarts: number[]) => unknown, runs: number): number {
  const polygons = flatPolygons(doc);
  let best = Infinity;
  for (let run = 0; run < runs; run++) {
    const t0 = performance.now();
    for (const { coords, holeStarts } of polygons) triangulate(coords, holeStarts);
    best = Math.min(best, performance.now() - t0);
  }
  return best;
}

function triangulationRows(): BenchRow[] {
  const ours = (coords: Float64Array, holeStarts: number[]) => {
    if (!triangulatePolygon(coords, holeStarts)) throw new Error("the sweep refused a valid polygon");
  };
  const theirs = (coords: Float64Array, holeStarts: number[]) => earcut(coords as unknown as number[], holeStarts, 2);
  const map12 = importMap(new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad")), "MAP12").document;
  const holes = manyHolesLevel(20_000);
  const rows: BenchRow[] = [];
  for (const [label, doc, runs] of [
    ["sector with 20,000 holes", holes, 1],
    ["freedoom2 MAP12, all 2,008 polygons", map12, 5],
  ] as const) {
    const sweep = timeTriangulation(doc, ours, runs),
      anchor = timeTriangulation(doc, theirs, runs);
    rows.push({
      measure: `triangulation, ${label} (Node)`,
      value: `${sweep.toFixed(1)} ms`,
      anchor: `earcut ${anchor.toFixed(1)} ms`,
      ratio: `${(sweep / anchor).toFixed(3)}x`,
      // The sweep is for many holes; on small polygons earcut is kept (sectorMesh's SWEEP_TRIANGULATION_HOLES).
      pass: doc === holes ? sweep < anchor : undefined,
    });
  }
  return rows;
}

/** Milliseconds to build sector 0's mesh on this thread (the old main-thread cost). */
function buildOnOneThread(doc: LevelDocument): number {
  const neighbors = derivePortals(doc);
  const t0 = performance.now();
  buildSectorMesh(doc, 0, neighbors, sectorEdgeOffsets(doc));
  return performance.now() - t0;
}

async function measure(page: Page, label: string, doc: LevelDocument): Promise<BenchRow[]> {
  const anchor = buildOnOneThread(doc);
  await page.reload();
  await page.waitForFunction(() => window.wrightwood?.ready() ?? false, undefined, { timeout: 60_000 });
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) window.longTasks.push([entry.startTime, entry.duration]);
    }).observe({ type: "longtask" });
  });
  const t0 = Date.now();
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc as unknown as object);
  await page.waitForFunction(() => window.wrightwood.ready(), undefined, { timeout: 120_000, polling: 50 });
  const shown = Date.now() - t0;
  const t1 = Date.now();
  await page.keyboard.press("3");
  await page.waitForFunction(() => window.wrightwood.view3d().visible && window.wrightwood.view3d().pending === 0, undefined, {
    timeout: 300_000,
    polling: 100,
  });
  const complete = Date.now() - t1;
  await page.evaluate(() => new Promise((r) => setTimeout(r, 2000)));
  // Tasks before the worker's mesh arrived: loading, checking, the outline. After: drawing the full mesh.
  const [tasks, arrived] = await page.evaluate(() => [window.longTasks, window.wrightwood.view3d().meshArrivedAt] as const);
  const building = Math.max(0, ...tasks.filter(([start]) => start < arrived).map(([, d]) => d));
  const drawing = Math.max(0, ...tasks.filter(([start]) => start >= arrived).map(([, d]) => d));
  const ms = (n: number) => `${n.toFixed(0)} ms`;
  const orbit = await orbitFrames(page);
  const key = await keyPress(page);
  return [
    {
      measure: `${label}: longest main-thread task, load + 3D build`,
      value: ms(building),
      anchor: `< 1000 ms (mesh on one thread: ${ms(anchor)})`,
      ratio: `${(building / anchor).toFixed(3)}x`,
      pass: building < 1000,
    },
    { measure: `${label}: longest task once the mesh is shown`, value: ms(drawing), anchor: "", ratio: "", pass: undefined },
    { measure: `${label}: load until shown in the plan view`, value: ms(shown), anchor: "", ratio: "", pass: undefined },
    {
      measure: `${label}: 3D opened until the worker's mesh is shown`,
      value: ms(complete),
      anchor: `mesh on one thread: ${ms(anchor)}`,
      ratio: `${(complete / anchor).toFixed(2)}x`,
      pass: undefined,
    },
    {
      measure: `${label}: orbiting, longest frame (${orbit.frames} frames)`,
      value: ms(orbit.longest),
      anchor: "",
      ratio: "",
      pass: undefined,
    },
    {
      measure: `${label}: orbiting, script time per frame`,
      value: ms(orbit.scriptPerFrame),
      anchor: "< 50 ms",
      ratio: `${(orbit.scriptPerFrame / 50).toFixed(3)}x`,
      pass: orbit.scriptPerFrame < 50,
    },
    { measure: `${label}: key press handled, mesh shown`, value: ms(key), anchor: "< 1000 ms", ratio: `${(key / 1000).toFixed(3)}x`, pass: key < 1000 },
  ];
}

/**
 * Drags the 3D view round (ten steps, each waiting for its frame) under a CPU
 * profile: the longest frame task, and the JavaScript time per frame (samples
 * outside "(program)", "(idle)" and "(garbage collector)": the rest of a frame
 * is the browser drawing, here SwiftShader's software WebGL).
 */
async function orbitFrames(page: Page): Promise<{ frames: number; longest: number; scriptPerFrame: number }> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Profiler.enable");
  await page.evaluate(() => (window.longTasks = []));
  await cdp.send("Profiler.start");
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  const steps = 10;
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(cx + i * 12, cy);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
  }
  await page.mouse.up();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
  const { profile } = await cdp.send("Profiler.stop");
  await cdp.detach();
  const native = new Set(["(program)", "(idle)", "(garbage collector)", "(root)"]);
  const names = new Map(profile.nodes.map((node) => [node.id, node.callFrame.functionName]));
  let script = 0;
  profile.samples?.forEach((id, i) => {
    if (!native.has(names.get(id) ?? "")) script += profile.timeDeltas?.[i] ?? 0;
  });
  const tasks = await page.evaluate(() => window.longTasks);
  return { frames: steps, longest: Math.max(0, ...tasks.map(([, d]) => d)), scriptPerFrame: script / 1000 / steps };
}

/** Milliseconds from a key press (the edit mode's key) until the page shows the new mode. */
async function keyPress(page: Page): Promise<number> {
  const before = await page.evaluate(() => window.wrightwood.mode());
  const [key, after] = before === "edges" ? ["v", "vertices"] : ["l", "edges"];
  const t0 = Date.now();
  await page.keyboard.press(key);
  await page.waitForFunction((mode) => window.wrightwood.mode() === mode, after, { polling: 10 });
  return Date.now() - t0;
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const rows: BenchRow[] = triangulationRows();
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(`http://localhost:${port}/`);
    rows.push(...(await measure(page, "100,000-vertex sector", manyVerticesLevel(100_000))));
    rows.push(...(await measure(page, "sector with 20,000 holes", manyHolesLevel(20_000))));
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }
  printTable("Huge sectors: triangulation (sweep vs earcut) and the page's thread in Chromium", rows);
  console.log(
    "\nA frame of a mesh of 400,000 triangles is drawn by SwiftShader here (software WebGL, --disable-gpu) and the page's" +
      " thread waits for it: the frame's length is drawing, not script, and is reported, not judged.",
  );
  return allPassed(rows);
}

runIfMain(import.meta.url, main);
