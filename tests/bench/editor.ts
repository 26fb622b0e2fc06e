// Editor benchmark in Chromium, driven like a user (mouse and keyboard):
//   freedoom2 MAP12 imported through the page, and a generated 20,000-sector grid.
// Measures main-thread script time per frame while panning/zooming and while
// dragging a vertex (handlers and drawing timed with performance.now by the
// page's script clock); for drag previews and property edits, the time from the
// edit until the core in the worker has applied it (p95, epoch clocks of page
// and worker), the worker's own share, and the round trip until the page has
// handled the answer; for property edits, the time from the key press until
// the page has painted the edit with the engine's answer in hand; the 3D
// view's full build and a one-sector rebuild.
// Anchors (MAP12): < 8 ms script per frame, < 16 ms edit → applied in the
// worker (p95), < 16 ms property edit → painted (p95), < 300 ms 3D build
// (textured, issue 15), < 10 ms one-sector rebuild (issue 15).
// Run: node --import tsx tests/bench/editor.ts (after node server/scripts/setup.mjs);
// BENCH_RAW=1 also prints the raw frame times and latencies.

import { runIfMain } from "./table";
import { chromium, type Page } from "@playwright/test";
import { spawn, type ChildProcess } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { createGridLevel } from "../../web/src/level/create";
import type { WrightwoodTestApi } from "../../web/src/ui/testApi";

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
  }
}

const WAD = "/usr/share/games/doom/freedoom2.wad";
const root = fileURLToPath(new URL("../..", import.meta.url));
export const ARGS = [
  "--no-sandbox",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-gpu",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
];

interface Row {
  measure: string;
  value: number;
  unit: string;
  anchor: number;
  /**
   * Whether the row is held to its anchor. The anchors are for MAP12;
   * the 20,000-sector grid is reported against the same figures for scale, and
   * the page's round trips and the worker's own share are context for the
   * "applied in the worker" rows, which are the anchored measure ("an edit
   * reaches the core in the worker").
   */
  judged: boolean;
  /** A count of good outcomes: reaching the anchor passes. */
  higherIsBetter?: boolean;
}

function passes(r: Row): boolean {
  return r.higherIsBetter ? r.value >= r.anchor : r.value < r.anchor;
}

export function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = createServer();
    server.listen(0, () => {
      const address = server.address();
      server.close(() => (typeof address === "object" && address ? resolve(address.port) : reject(new Error("no port"))));
    });
  });
}

export async function startServer(port: number, dataDir: string): Promise<ChildProcess> {
  const child = spawn(process.execPath, [join(root, "server/dist/server.mjs")], {
    env: { ...process.env, PORT: String(port), CI: "true", DATA_DIR: dataDir },
    stdio: "ignore",
  });
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`http://localhost:${port}/api/health`)).ok) return child;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  child.kill();
  throw new Error("the server did not start (run node server/scripts/setup.mjs first)");
}

export function percentile(values: number[], p: number): number {
  if (!values.length) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
}

/** Calls `fn` with the page's window.wrightwood (the function's source is evaluated in the page). */
const api = <T>(page: Page, fn: (w: WrightwoodTestApi) => T) => page.evaluate(`(${fn.toString()})(window.wrightwood)`) as Promise<Awaited<T>>;

async function waitFor(page: Page, predicate: () => boolean, timeout = 60_000): Promise<void> {
  await page.waitForFunction(predicate, undefined, { timeout, polling: 50 });
}

async function settle(page: Page): Promise<void> {
  await waitFor(page, () => window.wrightwood.coreIdle());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 30)))));
}

async function screenOf(page: Page, x: number, y: number) {
  return page.evaluate(([x, y]) => window.wrightwood.worldToScreen(x, y), [x, y] as const);
}

/**
 * Arms `window.editVisible`: a promise of the milliseconds from the next Enter
 * key press in `selector` (the event's own time stamp) to the end of the first
 * painted frame after which the plan view has drawn the edited document and
 * the page has the engine's answer (checked in a task queued from each
 * animation frame, which runs after that frame's rendering). One frame is the
 * resolution. `window.editDrawn` is the same up to the first painted frame
 * that shows the edit, answer or not (Chromium runs the worker's answer, a
 * message task, only after the frame the key press asked for: the page reads
 * it from shared memory in that frame instead, levelMirror.ts).
 */
async function watchEditVisible(page: Page, selector: string): Promise<void> {
  // A string, not a function: the bench runs under tsx, whose helpers a serialised function would reference.
  await page.evaluate(`(() => {
    const w = window.wrightwood;
    const field = document.querySelector(${JSON.stringify(selector)});
    const before = w.documentRevision();
    let drawn;
    window.editDrawn = new Promise((resolve) => (drawn = resolve));
    window.editFrames = 0;
    window.editVisible = new Promise((resolve, reject) => {
      let pressed = -1;
      setTimeout(() => reject(new Error("the edit was not drawn within 10 s")), 10000);
      // On the window, in the capture phase: before any handler of the page sees the key.
      window.addEventListener("keydown", (event) => { if (pressed < 0 && event.key === "Enter" && event.target === field) pressed = event.timeStamp; }, { capture: true });
      const afterPaint = () => requestAnimationFrame(() => {
        if (pressed >= 0) window.editFrames++;
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          const shown = pressed >= 0 && w.documentRevision() !== before && w.planDrawn();
          if (shown) drawn(performance.now() - pressed);
          if (shown && w.coreIdle()) resolve(performance.now() - pressed);
          else afterPaint();
        };
        channel.port2.postMessage(null);
      });
      afterPaint();
    });
  })()`);
}

/** Property edits timed per level: with 40 the p95 is not simply the slowest one (with 20 it was). */
const EDITS = 40;

/** Measures one level: pan/zoom, a vertex drag, edits → core, 3D build and rebuild. */
async function measureLevel(page: Page, label: string, judged: boolean): Promise<Row[]> {
  const all: Row[] = [];
  const rows = { push: (row: Omit<Row, "judged"> & { judged?: boolean }) => all.push({ ...row, judged: judged && row.judged !== false }) };
  const canvas = (await page.locator("#plan-canvas").boundingBox())!;
  const cx = canvas.x + canvas.width / 2,
    cy = canvas.y + canvas.height / 2;
  await settle(page);
  await api(page, (w) => (w.frameTimes(), w.coreLatencies(), w.coreLoadTimes(), w.coreReachTimes()));

  // Pan (right drag) and zoom (wheel).
  await page.mouse.move(cx, cy);
  await page.mouse.down({ button: "right" });
  for (let i = 0; i < 60; i++) await page.mouse.move(cx + Math.sin(i / 6) * 200, cy + Math.cos(i / 6) * 120);
  await page.mouse.up({ button: "right" });
  for (let i = 0; i < 20; i++) {
    await page.mouse.wheel(0, i < 10 ? -120 : 120);
    await page.waitForTimeout(16);
  }
  await settle(page);
  const pan = await api(page, (w) => w.frameTimes());
  rows.push({ measure: `${label}: script per frame, pan/zoom (p95 of ${pan.length} frames)`, value: percentile(pan, 95), unit: "ms", anchor: 8 });

  // A vertex drag in vertex mode: the vertex of sector 0's first loop nearest the view centre.
  await page.keyboard.press("f");
  const target = await page.evaluate(
    ([cx, cy]) => {
      const doc = window.wrightwood.document()!;
      const centre = window.wrightwood.screenToWorld(cx, cy);
      let best = 0,
        bestD = Infinity;
      for (const sector of doc.sectors) {
        for (const v of sector.polygons[0].outer) {
          const p = doc.vertices[v];
          const d = Math.hypot(p.x - centre.x, p.y - centre.y);
          if (d < bestD) {
            best = v;
            bestD = d;
          }
        }
      }
      return doc.vertices[best];
    },
    [cx, cy] as const,
  );
  let at = await screenOf(page, target.x, target.y);
  await page.mouse.move(at.x, at.y);
  for (let i = 0; i < 12; i++) await page.mouse.wheel(0, -200);
  await settle(page);
  at = await screenOf(page, target.x, target.y);
  await page.keyboard.press("v");
  await api(page, (w) => (w.frameTimes(), w.coreLatencies(), w.coreLoadTimes(), w.coreReachTimes()));
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  for (let i = 1; i <= 40; i++) {
    await page.mouse.move(at.x + (i % 20) * 2, at.y + (i % 20) * 1.5);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  await settle(page);
  const drag = await api(page, (w) => w.frameTimes());
  const dragLatency = await api(page, (w) => w.coreLatencies());
  const dragLoads = await api(page, (w) => w.coreLoadTimes());
  const dragReach = await api(page, (w) => w.coreReachTimes());
  if (process.env.BENCH_RAW)
    console.log(
      label,
      "drag frames",
      drag.map(Math.round).join(" "),
      "latencies",
      dragLatency.map(Math.round).join(" "),
      "loads",
      dragLoads.map(Math.round).join(" "),
    );
  rows.push({ measure: `${label}: script per frame, vertex drag (p95 of ${drag.length} frames)`, value: percentile(drag, 95), unit: "ms", anchor: 8 });

  // Discrete edits: the floor of a selected sector through the properties panel.
  await page.keyboard.press("s");
  await page.mouse.click(at.x + 10, at.y + 10);
  // The click's own work (the panels, the mode's level layer when the page is idle) is done before the edits are timed.
  await settle(page);
  rows.push({
    measure: `${label}: drag preview applied in the worker (p95 of ${dragReach.length}, worker's clock)`,
    value: percentile(dragReach, 95),
    unit: "ms",
    anchor: 16,
  });
  rows.push({ measure: `${label}:   of which the worker's update (p95)`, value: percentile(dragLoads, 95), unit: "ms", anchor: 16, judged: false });
  rows.push({
    measure: `${label}:   round trip until the page handles the answer (p95)`,
    value: percentile(dragLatency, 95),
    unit: "ms",
    anchor: 16,
    judged: false,
  });
  await api(page, (w) => (w.coreLatencies(), w.coreLoadTimes(), w.coreReachTimes()));
  const latencies: number[] = [];
  const loads: number[] = [];
  const reached: number[] = [];
  const visible: number[] = [];
  const drawnTimes: number[] = [];
  /** Per edit, the frames begun after Enter up to the one painted with the answer (1: the first). */
  const frames: number[] = [];
  const input = page.locator('[data-prop="sector-floor"]');
  if (await input.count()) {
    for (let i = 0; i < EDITS; i++) {
      // Always a new value, so every Enter is an edit.
      await input.fill((await input.inputValue()) === "8" ? "0" : "8");
      await watchEditVisible(page, '[data-prop="sector-floor"]');
      await input.press("Enter");
      visible.push((await page.evaluate("window.editVisible")) as number);
      drawnTimes.push((await page.evaluate("window.editDrawn")) as number);
      frames.push((await page.evaluate("window.editFrames")) as number);
      await settle(page);
      latencies.push(...(await api(page, (w) => w.coreLatencies())));
      loads.push(...(await api(page, (w) => w.coreLoadTimes())));
      reached.push(...(await api(page, (w) => w.coreReachTimes())));
    }
  }
  if (process.env.BENCH_RAW)
    console.log(
      label,
      "edit latencies",
      latencies.map(Math.round).join(" "),
      "loads",
      loads.map(Math.round).join(" "),
      "visible",
      visible.map(Math.round).join(" "),
      "drawn",
      drawnTimes.map(Math.round).join(" "),
    );
  rows.push({
    measure: `${label}: property edit applied in the worker (p95 of ${reached.length}, worker's clock)`,
    value: percentile(reached, 95),
    unit: "ms",
    anchor: 16,
  });
  rows.push({ measure: `${label}:   of which the worker's update (p95)`, value: percentile(loads, 95), unit: "ms", anchor: 16, judged: false });
  rows.push({
    measure: `${label}:   round trip until the page handles the answer (p95)`,
    value: percentile(latencies, 95),
    unit: "ms",
    anchor: 16,
    judged: false,
  });
  rows.push({
    measure: `${label}: property edit visible: Enter → painted with the engine's answer (p95 of ${visible.length})`,
    value: percentile(visible, 95),
    unit: "ms",
    anchor: 16,
  });
  rows.push({
    measure: `${label}:   Enter → first painted frame showing the edit, answer or not (p95)`,
    value: percentile(drawnTimes, 95),
    unit: "ms",
    anchor: 16,
    judged: false,
  });
  // Frames come on the display's clock (60 Hz), so the time above includes the wait for the
  // next one after the key (0 to 16.7 ms): this counts whether the edit made that frame.
  rows.push({
    measure: `${label}:   edits painted with the answer in the first frame after Enter (of ${frames.length})`,
    value: frames.filter((f) => f === 1).length,
    unit: "edits",
    anchor: frames.length,
    judged: false,
    higherIsBetter: true,
  });
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

  // 3D: the first full build when the split view opens, then a one-sector edit.
  await page.keyboard.press("3");
  await waitFor(page, () => window.wrightwood.view3d().lastBuildMs >= 0);
  const build = await api(page, (w) => w.view3d().lastBuildMs);
  rows.push({ measure: `${label}: 3D view full build`, value: build, unit: "ms", anchor: 300 });
  // A Freedoom map then gets its textures: the worker's atlas, then the page putting it on every sector.
  if (await api(page, (w) => w.view3d().textures.state !== "none")) {
    await waitFor(page, () => window.wrightwood.view3d().textures.state === "ready", 60_000);
    const textures = await api(page, (w) => w.view3d().textures);
    if (textures.state === "ready") {
      rows.push({
        measure: `${label}:   textures: atlas of ${textures.tiles} from the worker (fetch, decode, pack)`,
        value: textures.loadMs,
        unit: "ms",
        anchor: 300,
        judged: false,
      });
      rows.push({ measure: `${label}:   textures: applied to every sector (page thread)`, value: textures.applyMs, unit: "ms", anchor: 300, judged: false });
      rows.push({
        measure: `${label}: textured 3D view: full build start → textures applied (build, atlas in the worker meanwhile, apply)`,
        value: textures.sinceBuildMs,
        unit: "ms",
        anchor: 300,
      });
    }
  }
  const rebuilds: number[] = [];
  if (await input.count()) {
    for (let i = 0; i < 5; i++) {
      await input.fill(String(i % 2 ? 16 : 0));
      await input.press("Enter");
      await settle(page);
      rebuilds.push(await api(page, (w) => w.view3d().lastBuildMs));
    }
  }
  rows.push({
    measure: `${label}: 3D one-sector rebuild (median of ${rebuilds.length})`,
    value: percentile(rebuilds, 50),
    unit: "ms",
    anchor: 10,
  });
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("3");
  return all;
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const rows: Row[] = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(`http://localhost:${port}/`);
    await waitFor(page, () => window.wrightwood?.ready() ?? false);

    // freedoom2 MAP12 through the page's WAD import.
    await page.locator("#file-input").setInputFiles(WAD);
    await page.locator('#map-picker .map-item[data-map="MAP12"]').click({ timeout: 30_000 });
    await waitFor(page, () => (window.wrightwood.document()?.source ?? "").includes("MAP12") && window.wrightwood.ready());
    const sectors = await api(page, (w) => w.document()!.sectors.length);
    rows.push(...(await measureLevel(page, `MAP12 (${sectors} sectors)`, true)));

    // A generated 20,000-sector grid.
    const grid = createGridLevel(142, 141, 1);
    await page.evaluate((doc) => window.wrightwood.loadDocument(doc), grid as unknown as object);
    await waitFor(page, () => window.wrightwood.ready());
    rows.push(...(await measureLevel(page, `grid (${grid.sectors.length} sectors)`, false)));
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }

  const table = rows.map((r) => ({
    measure: r.measure,
    value: `${r.value.toFixed(r.higherIsBetter ? 0 : 2)} ${r.unit}`,
    anchor: `${r.higherIsBetter ? ">=" : "<"} ${r.anchor} ${r.unit}`,
    ratio: `${(r.value / r.anchor).toFixed(2)}x`,
    ok: passes(r) ? "yes" : r.judged ? "NO" : r.higherIsBetter ? "under (not anchored)" : "over (not anchored)",
  }));
  const widths = ["measure", "value", "anchor", "ratio", "ok"].map((k) => Math.max(k.length, ...table.map((t) => t[k as keyof typeof t].length)));
  const line = (cells: string[]) => cells.map((c, i) => c.padEnd(widths[i])).join(" | ");
  console.log(line(["measure", "value", "anchor", "ratio", "ok"]));
  console.log(widths.map((w) => "-".repeat(w)).join("-|-"));
  for (const t of table) console.log(line([t.measure, t.value, t.anchor, t.ratio, t.ok]));
  console.log(
    'Rows marked "not anchored" are context: the grid has no anchor in the issue (its figures are stated), and the round trips include the page\'s own work after sending.',
  );
  return rows.every((r) => !r.judged || passes(r));
}

runIfMain(import.meta.url, main);
