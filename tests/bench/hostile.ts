// Hostile geometry in Chromium: a level with one sector of 20,000 holes and one
// with a 100,000-vertex sector, each loaded through the page's test API and
// opened in 3D. Measures the longest main-thread task (Chromium's longtask
// entries) from the load until the 3D view is complete, the time until the
// level is shown, and until the mesh worker has built the sector.
// Anchor, measured in the same run: that sector's mesh built on one thread in
// Node (what the page's thread used to spend in one task when 3D opened). The
// page passes when its longest task is shorter than that, and under 1 s
// whatever the anchor (a frozen page is what the test guards against).
// Run: node --import tsx tests/bench/hostile.ts (after node server/scripts/setup.mjs).

import { chromium, type Page } from "@playwright/test";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { derivePortals } from "../../web/src/level/index";
import type { LevelDocument } from "../../web/src/level/types";
import type { WrightwoodTestApi } from "../../web/src/ui/testApi";
import { buildSectorMesh, sectorEdgeOffsets } from "../../web/src/views/3d/sectorMesh";
import { manyHolesLevel, manyVerticesLevel } from "../e2e/hostileLevels";
import { ARGS, freePort, startServer } from "./editor";
import { allPassed, printTable, type BenchRow } from "./table";

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
    longTasks: [number, number][];
  }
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
  return [
    {
      measure: `${label}: longest main-thread task, load + 3D build`,
      value: ms(building),
      anchor: `< ${ms(Math.min(anchor, 1000))} (mesh on one thread: ${ms(anchor)})`,
      ratio: `${(building / anchor).toFixed(3)}x`,
      pass: building < Math.min(anchor, 1000),
    },
    { measure: `${label}: longest frame drawing the built mesh`, value: ms(drawing), anchor: "", ratio: "", pass: undefined },
    { measure: `${label}: load until shown in the plan view`, value: ms(shown), anchor: "", ratio: "", pass: undefined },
    {
      measure: `${label}: 3D opened until the worker's mesh is shown`,
      value: ms(complete),
      anchor: `mesh on one thread: ${ms(anchor)}`,
      ratio: `${(complete / anchor).toFixed(2)}x`,
      pass: undefined,
    },
  ];
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const rows: BenchRow[] = [];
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
  printTable("Huge sectors in Chromium (the page's thread vs one-thread mesh build)", rows);
  console.log(
    "\nThe frame drawing a built mesh of hundreds of thousands of triangles is drawn by SwiftShader here (software WebGL," +
      " --disable-gpu) and the page waits for it; that is drawing, not building, and is not judged.",
  );
  return allPassed(rows);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().then(
    (ok) => process.exit(ok ? 0 : 1),
    (error) => {
      console.error(error);
      process.exit(2);
    },
  );
}
