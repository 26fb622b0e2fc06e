// The texture browser in Chromium on freedoom2's 903 wall textures (issue 15:
// it must stay fast with a thousand textures). freedoom2 MAP01 is imported
// through the file input as a user does, an edge is selected in the plan and
// its front middle texture button opens the browser. Measured on the page's
// clock: the first open (the catalogue read in the texture worker, then the
// first screen of thumbnails), later opens (the list built on the main
// thread, and its thumbnails, kept), a keystroke's filtering (the list built
// again), and a jump through the list to its thumbnails drawn (the batch
// asked for as items scroll into view).
// Anchors, the budgets a user feels: a keystroke within one 60 Hz frame
// (16.7 ms), an open within 100 ms (a response that feels instant), the first
// screen of thumbnails within 1 s the first time and a scrolled-to screen
// within 250 ms.
// Run: node --import tsx tests/bench/textures.ts (after node server/scripts/setup.mjs).

import { chromium, type Page } from "@playwright/test";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { LevelDocument } from "../../web/src/level/types";
import { ARGS, freePort, percentile, startServer } from "./editor";
import { allPassed, printTable, type BenchRow, runIfMain } from "./table";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";
const OPENS = 10;
const QUERIES = ["star", "brown", "door", "sup", "comp"];
const JUMPS = 6;

/** In the page: resolves with the milliseconds from `start` until `done()` holds (checked every frame). */
const UNTIL = `(start, done) => new Promise((resolve) => {
  const step = () => (done() ? resolve(performance.now() - start) : requestAnimationFrame(step));
  step();
})`;

/** In the page: whether every item of the browser's grid that is in view has its thumbnail. */
const VISIBLE_DRAWN = `() => {
  const list = document.querySelector("#texture-browser .texture-grid");
  if (!list) return false;
  const box = list.getBoundingClientRect();
  const items = [...list.querySelectorAll(".texture-item")].filter((item) => {
    const r = item.getBoundingClientRect();
    return r.bottom > box.top && r.top < box.bottom;
  });
  return items.length > 0 && items.every((item) => item.querySelector("canvas[data-thumb]"));
}`;

async function openBrowser(page: Page): Promise<{ open: number; listed: number; drawn: number }> {
  return (await page.evaluate(`(async () => {
    const until = ${UNTIL};
    const start = performance.now();
    document.querySelector('[data-prop="edge-front-middle-pick"]').click();
    const open = performance.now() - start;
    let drawn = 0;
    const visibleDrawn = ${VISIBLE_DRAWN};
    const listed = await until(start, () => {
      if (!drawn && visibleDrawn()) drawn = performance.now() - start;
      return drawn > 0 && document.querySelectorAll("#texture-browser .texture-item").length > 800;
    });
    return { open, listed, drawn };
  })()`)) as { open: number; listed: number; drawn: number };
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  let first: { open: number; listed: number; drawn: number };
  const opens: number[] = [];
  const reopenDrawn: number[] = [];
  const keystrokes: number[] = [];
  const jumps: number[] = [];
  let items: number;
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(`http://localhost:${port}/`);
    await page.waitForFunction(() => window.wrightwood?.ready() ?? false, undefined, { timeout: 60_000 });
    await page.locator("#file-input").setInputFiles(FREEDOOM2);
    await page.locator('#map-picker .map-item[data-map="MAP01"]').click();
    await page.waitForFunction(() => (window.wrightwood.document()?.source ?? "").includes("MAP01") && window.wrightwood.ready(), undefined, {
      timeout: 60_000,
    });
    // Select a long one-sided wall with a middle texture by clicking its middle in edges mode.
    const doc = (await page.evaluate(() => window.wrightwood.document())) as LevelDocument;
    const length = (i: number) =>
      Math.hypot(doc.vertices[doc.edges[i].a].x - doc.vertices[doc.edges[i].b].x, doc.vertices[doc.edges[i].a].y - doc.vertices[doc.edges[i].b].y);
    const edge = doc.edges
      .map((_, i) => i)
      .filter((i) => doc.edges[i].front?.middle && !doc.edges[i].back)
      .sort((a, b) => length(b) - length(a))[0];
    const [a, b] = [doc.vertices[doc.edges[edge].a], doc.vertices[doc.edges[edge].b]];
    await page.keyboard.press("l");
    const at = await page.evaluate(([x, y]) => window.wrightwood.worldToScreen(x, y), [(a.x + b.x) / 2, (a.y + b.y) / 2] as const);
    await page.mouse.click(Math.round(at.x), Math.round(at.y));
    await page.locator('[data-prop="edge-front-middle-pick"]').waitFor({ timeout: 10_000 });

    first = await openBrowser(page);
    items = await page.locator("#texture-browser .texture-item").count();
    await page.keyboard.press("Escape");
    for (let i = 0; i < OPENS; i++) {
      const times = await openBrowser(page);
      opens.push(times.open);
      reopenDrawn.push(times.drawn);
      await page.keyboard.press("Escape");
    }
    await openBrowser(page);
    for (const query of QUERIES) {
      for (let n = 1; n <= query.length; n++) {
        const ms = (await page.evaluate(
          (text) => {
            const search = document.querySelector<HTMLInputElement>("#texture-browser .picker-search")!;
            const start = performance.now();
            search.value = text;
            search.dispatchEvent(new Event("input"));
            return performance.now() - start;
          },
          query.slice(0, n),
        )) as number;
        keystrokes.push(ms);
      }
    }
    await page.evaluate(() => {
      const search = document.querySelector<HTMLInputElement>("#texture-browser .picker-search")!;
      search.value = "";
      search.dispatchEvent(new Event("input"));
    });
    for (let i = 1; i <= JUMPS; i++) {
      jumps.push(
        (await page.evaluate(`(async () => {
          const until = ${UNTIL};
          const list = document.querySelector("#texture-browser .texture-grid");
          const start = performance.now();
          list.scrollTop = ${i / (JUMPS + 1)} * (list.scrollHeight - list.clientHeight);
          return until(start, ${VISIBLE_DRAWN});
        })()`)) as number,
      );
    }
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }
  const row = (measure: string, value: number, budget: number): BenchRow => ({
    measure,
    value: `${value.toFixed(1)} ms`,
    anchor: `< ${budget} ms`,
    ratio: `${(value / budget).toFixed(2)}x`,
    pass: value < budget,
  });
  const rows: BenchRow[] = [
    row(`first open: all ${items!} wall textures listed (catalogue read in the worker)`, first!.listed, 1000),
    row("first open: the first screen of thumbnails drawn", first!.drawn, 1000),
    row(`open again: the dialog and its first screen built on the main thread (p95 of ${opens.length})`, percentile(opens, 95), 100),
    row(`open again: the first screen of thumbnails (kept) drawn (p95)`, percentile(reopenDrawn, 95), 100),
    row(`keystroke: filtered, the first screen built again, the rest over later frames (p95 of ${keystrokes.length})`, percentile(keystrokes, 95), 16.7),
    row(`jump through the list: the screen's thumbnails drawn (p95 of ${jumps.length})`, percentile(jumps, 95), 250),
  ];
  printTable("Texture browser in Chromium, freedoom2 (a shared machine, so noisy)", rows);
  return allPassed(rows);
}

runIfMain(import.meta.url, main);
