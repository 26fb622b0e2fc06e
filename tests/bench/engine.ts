// The engine seen from the page, in Chromium:
//  - frame delivery: 10,000 units patrolling in one large room, the preview
//    playing at 1×; the page's main-thread script per animation frame (engine
//    frames received, the plan view and its units layer drawn; then with the
//    3D view open too), the frames the page drew and the ticks the engine
//    stepped per second;
//  - walk mode: from a key press (the event's time stamp) to the end of the
//    first painted frame whose 3D eye has moved, on the two-room sample; and
//    the script per frame walking through freedoom2 MAP01 with its textures.
// Anchors (issue 10): < 4 ms script per frame (p95) with 10,000 units playing;
// key press → moving on screen within one tick plus one frame (1000/60 +
// 1000/60 ms; the frame rate of headless Chromium is 60 Hz); issue 15: < 8 ms
// script per frame (p95) walking through a textured Doom map.
// Run: node --import tsx tests/bench/engine.ts (after node server/scripts/setup.mjs);
// BENCH_RAW=1 also prints the raw figures.

import { chromium, type Page } from "@playwright/test";
import { existsSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createEmptyLevel } from "../../web/src/level/create";
import type { LevelDocument } from "../../web/src/level/types";
import { ARGS, freePort, percentile, startServer } from "./editor";
import { allPassed, printTable, type BenchRow, runIfMain } from "./table";

interface TableRow {
  measure: string;
  value: number;
  unit: string;
  anchor: number;
  anchorLabel: string;
  /** A quality figure: at least the anchor passes. */
  higherIsBetter?: boolean;
  /** false: context, reported against its anchor but not judged. */
  judged?: boolean;
}

function toBenchRow(r: TableRow): BenchRow {
  const pass = r.higherIsBetter ? r.value >= r.anchor * 0.98 : r.value <= r.anchor;
  return {
    measure: r.measure,
    value: `${r.value.toFixed(1)} ${r.unit}`,
    anchor: `${r.higherIsBetter ? ">=" : "<="} ${r.anchor.toFixed(1)} ${r.unit} (${r.anchorLabel})`,
    ratio: `${(r.value / r.anchor).toFixed(2)}x`,
    pass: r.judged === false ? undefined : pass,
  };
}

const UNITS = 10_000;
const TICK_MS = 1000 / 60;
const FRAME_MS = 1000 / 60;

/** One square room with `count` units on a grid, each patrolling 48 units north and back. */
export function crowdLevel(count: number): LevelDocument {
  const level = createEmptyLevel(`${count} units`);
  const columns = Math.ceil(Math.sqrt(count));
  const spacing = 64;
  const size = columns * spacing + 512;
  level.vertices = [
    { x: 0, y: 0 },
    { x: size, y: 0 },
    { x: size, y: size },
    { x: 0, y: size },
  ];
  level.sectors = [
    { polygons: [{ outer: [0, 1, 2, 3], holes: [] }], floor: 0, ceiling: 128, light: 192, floorMaterial: "#5a5a5a", ceilingMaterial: "#303030" },
  ];
  for (let i = 0; i < count; i++) {
    const x = 256 + (i % columns) * spacing,
      y = 256 + Math.floor(i / columns) * spacing;
    level.things.push({
      x,
      y,
      angle: 90,
      type: "unit",
      order: {
        kind: "patrol",
        mode: "pingpong",
        points: [
          { x, y },
          { x, y: y + 48 },
        ],
      },
    });
  }
  return level;
}

/** Polls `expression` in the page (a string: the page's CSP forbids the eval that waitForFunction uses for one). */
export async function until(page: Page, expression: string, timeout = 60_000): Promise<void> {
  const end = Date.now() + timeout;
  while (!(await page.evaluate(expression))) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${expression}`);
    await page.waitForTimeout(50);
  }
}

/** Plays the crowd for `seconds` and returns the frames' script times and the ticks stepped. */
async function playFor(page: Page, seconds: number): Promise<{ frames: number[]; ticksPerSecond: number; framesPerSecond: number }> {
  await page.evaluate("window.wrightwood.frameTimes()");
  // Counts the animation frames the page gets (its frame rate), beside the script time of each.
  await page.evaluate(
    "window.benchFrames = 0; window.benchCounting = true; (function count() { if (!window.benchCounting) return; window.benchFrames++; requestAnimationFrame(count); })()",
  );
  const t0 = (await page.evaluate("[performance.now(), window.wrightwood.preview().tick, window.benchFrames]")) as number[];
  await page.waitForTimeout(seconds * 1000);
  const t1 = (await page.evaluate("[performance.now(), window.wrightwood.preview().tick, window.benchFrames]")) as number[];
  await page.evaluate("window.benchCounting = false");
  const frames = (await page.evaluate("window.wrightwood.frameTimes()")) as number[];
  const span = (t1[0] - t0[0]) / 1000;
  return { frames, ticksPerSecond: (t1[1] - t0[1]) / span, framesPerSecond: (t1[2] - t0[2]) / span };
}

async function frameDelivery(page: Page): Promise<TableRow[]> {
  await page.evaluate(`window.wrightwood.loadDocument(${JSON.stringify(crowdLevel(UNITS))})`);
  await until(page, "window.wrightwood.ready()");
  await page.locator("#preview-start").click();
  await until(page, `window.wrightwood.preview()?.units.length === ${UNITS}`);
  await page.locator("#preview-play").click();
  await until(page, "(window.wrightwood.preview()?.tick ?? 0) > 60");
  const plan = await playFor(page, 4);
  await page.keyboard.press("3"); // the split view: the 3D view draws the units too
  await until(page, "window.wrightwood.view3d().visible && window.wrightwood.view3d().lastBuildMs >= 0");
  await page.waitForTimeout(500);
  const split = await playFor(page, 4);
  await page.keyboard.press("3");
  await page.locator("#preview-play").click();
  if (process.env.BENCH_RAW)
    console.log("plan frames", plan.frames.map((f) => f.toFixed(1)).join(" "), "\nsplit frames", split.frames.map((f) => f.toFixed(1)).join(" "));
  const rows: TableRow[] = [];
  for (const [label, run] of [
    ["plan view", plan],
    ["plan and 3D views", split],
  ] as const) {
    rows.push({
      measure: `${UNITS.toLocaleString("en")} units playing, ${label}: script per frame (p95 of ${run.frames.length})`,
      value: percentile(run.frames, 95),
      unit: "ms",
      anchor: 4,
      anchorLabel: "issue: < 4 ms",
    });
    rows.push({
      measure: `${UNITS.toLocaleString("en")} units playing, ${label}: frames the page drew per second (context)`,
      value: run.framesPerSecond,
      unit: "fps",
      anchor: 60,
      anchorLabel: "the display's 60 Hz",
      higherIsBetter: true,
      judged: false,
    });
    rows.push({
      measure: `${UNITS.toLocaleString("en")} units playing, ${label}: ticks stepped per second (quality: 60 = keeps up at 1x)`,
      value: run.ticksPerSecond,
      unit: "ticks/s",
      anchor: 60,
      anchorLabel: "60 ticks/s",
      higherIsBetter: true,
    });
  }
  return rows;
}

/**
 * Arms `window.walkMoved`: the milliseconds from the next keydown of `key` to
 * the end of the first painted frame after which the 3D eye is more than
 * 0.01 map units from where it was at the key press. One frame is the resolution.
 */
async function armWalkWatch(page: Page, key: string): Promise<void> {
  await page.evaluate(`(() => {
    const w = window.wrightwood;
    window.walkMoved = new Promise((resolve) => {
      let pressed = -1, from = null;
      window.addEventListener("keydown", (event) => {
        if (event.key !== ${JSON.stringify(key)} || pressed >= 0) return;
        pressed = event.timeStamp;
        from = w.view3d().camera;
      }, { capture: true });
      const afterPaint = () => requestAnimationFrame(() => {
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          const at = w.view3d().camera;
          if (pressed >= 0 && at && from && Math.hypot(at.x - from.x, at.y - from.y) > 0.01) resolve(performance.now() - pressed);
          else afterPaint();
        };
        channel.port2.postMessage(null);
      });
      afterPaint();
    });
  })()`);
}

async function walkLatency(page: Page, base: string): Promise<TableRow[]> {
  await page.goto(base);
  await until(page, "window.wrightwood?.ready() ?? false");
  if (!((await page.evaluate("window.wrightwood.document()?.name")) as string).startsWith("Two rooms")) throw new Error("the walk needs the two-room sample");
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  const west = (await page.evaluate("window.wrightwood.worldToScreen(256, 256)")) as { x: number; y: number };
  await page.mouse.move(west.x, west.y);
  if (west.x < plan.x || west.x > plan.x + plan.width) throw new Error("the west room is not on screen");
  await page.keyboard.press("p");
  await until(page, 'window.wrightwood.mode() === "walk" && window.wrightwood.view3d().camera !== null');
  await page.waitForTimeout(500);
  const latencies: number[] = [];
  await page.evaluate(
    "window.benchFrames = 0; window.benchCounting = true; (function count() { if (!window.benchCounting) return; window.benchFrames++; requestAnimationFrame(count); })()",
  );
  const started = (await page.evaluate("[performance.now(), window.benchFrames]")) as number[];
  for (let i = 0; i < 24; i++) {
    const key = i % 2 ? "s" : "w"; // forth and back: the walker stays in the west room
    await armWalkWatch(page, key);
    await page.keyboard.down(key);
    latencies.push((await page.evaluate("window.walkMoved")) as number);
    await page.waitForTimeout(150);
    await page.keyboard.up(key);
    await page.waitForTimeout(250);
  }
  const ended = (await page.evaluate("[performance.now(), window.benchFrames]")) as number[];
  await page.evaluate("window.benchCounting = false");
  await page.keyboard.press("Escape");
  if (process.env.BENCH_RAW) console.log("walk key → moved", latencies.map((f) => f.toFixed(1)).join(" "));
  // The page's own frame while walking (the 3D view is drawn on the CPU here, by SwiftShader): "one frame" is that.
  const frameMs = (ended[0] - started[0]) / Math.max(1, ended[1] - started[1]);
  const anchor = TICK_MS + FRAME_MS;
  return [
    {
      measure: "walk mode: the page's frame while walking (mean; context)",
      value: frameMs,
      unit: "ms",
      anchor: FRAME_MS,
      anchorLabel: "60 Hz",
      judged: false,
    },
    {
      measure: `walk mode: key press → the eye moving on screen (p95 of ${latencies.length}), against one tick + the frame measured`,
      value: percentile(latencies, 95),
      unit: "ms",
      anchor: TICK_MS + frameMs,
      anchorLabel: "one tick + one measured frame",
    },
    {
      measure: `walk mode: key press → the eye moving on screen (p95 of ${latencies.length})`,
      value: percentile(latencies, 95),
      unit: "ms",
      anchor,
      anchorLabel: "one tick + one frame",
    },
    {
      measure: `walk mode: key press → the eye moving on screen (worst of ${latencies.length})`,
      value: Math.max(...latencies),
      unit: "ms",
      anchor,
      anchorLabel: "one tick + one frame",
    },
  ];
}

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

/**
 * Walk mode on freedoom2 MAP01 with its textures (issue 15: the walk-mode
 * frame's main-thread script under 8 ms p95): imported through the file input,
 * the walker dropped on the player start, then walking forward, turning and
 * walking back for 6 s.
 */
async function texturedWalk(page: Page, base: string): Promise<TableRow[]> {
  if (!existsSync(FREEDOOM2)) return [];
  await page.goto(base);
  await until(page, "window.wrightwood?.ready() ?? false");
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  await page.locator('#map-picker .map-item[data-map="MAP01"]').click({ timeout: 30_000 });
  await until(page, '(window.wrightwood.document()?.source ?? "").endsWith("MAP01") && window.wrightwood.ready()');
  const start = (await page.evaluate('window.wrightwood.document().things.find((t) => t.type === "player-start")')) as { x: number; y: number };
  const at = (await page.evaluate(`window.wrightwood.worldToScreen(${start.x}, ${start.y})`)) as { x: number; y: number };
  await page.mouse.move(at.x, at.y);
  await page.keyboard.press("p");
  await until(page, 'window.wrightwood.mode() === "walk" && window.wrightwood.view3d().textures.state === "ready"');
  await page.waitForTimeout(500);
  await page.evaluate("window.wrightwood.frameTimes()");
  for (const [key, ms] of [
    ["w", 2000],
    ["ArrowLeft", 1500],
    ["s", 2500],
  ] as const) {
    await page.keyboard.down(key);
    await page.waitForTimeout(ms);
    await page.keyboard.up(key);
  }
  const frames = (await page.evaluate("window.wrightwood.frameTimes()")) as number[];
  await page.keyboard.press("Escape");
  if (process.env.BENCH_RAW) console.log("textured walk frames", frames.map((f) => f.toFixed(1)).join(" "));
  return [
    {
      measure: `walk mode on textured freedoom2 MAP01: script per frame (p95 of ${frames.length})`,
      value: percentile(frames, 95),
      unit: "ms",
      anchor: 8,
      anchorLabel: "issue 15",
    },
  ];
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const rows: TableRow[] = [];
  try {
    const base = `http://localhost:${port}/`;
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(base);
    await until(page, "window.wrightwood?.ready() ?? false");
    rows.push(...(await frameDelivery(page)));
    // A fresh context: its own IndexedDB, so the page opens the two-room sample, not the crowd autosaved above.
    const walker = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    rows.push(...(await walkLatency(walker, base)));
    rows.push(...(await texturedWalk(await browser.newPage({ viewport: { width: 1400, height: 900 } }), base)));
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }
  const table = rows.map(toBenchRow);
  printTable("engine, seen from the page (Chromium, SwiftShader)", table);
  return allPassed(table);
}

runIfMain(import.meta.url, main);
