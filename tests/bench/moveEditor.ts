// The move editor in Chromium, as a designer works in it (issue 13: "the view
// shows the new outcome within one frame", "responsive with hundreds of keys"):
//  - the duel sample's slash: a key's target typed into its field, 20 times; from
//    each edit to the simulation that answers it shown;
//  - a 10-second move of 324 keys (three tracks, a key every 0.1 s, and a
//    strength key every 0.5 s): a key dragged along its row (Alt: by ticks) for
//    60 pointer moves, then the ruler scrubbed for 60, then the move played at 1×;
//    the page's script per frame in each, and each drag edit to its outcome shown.
// The dummy opponent stands in front, as when the editor opens.
// Anchors: one frame (1000/60 ms) for the script per frame and for an edit's
// outcome shown.
// Run: node --import tsx tests/bench/moveEditor.ts (after node server/scripts/setup.mjs).

import { chromium, type Page } from "@playwright/test";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import type { LevelDocument, Move, MovePointKey } from "../../web/src/level/types";
import { slashMove } from "../../web/src/moves/presets";
import { ARGS, freePort, percentile, startServer } from "./editor";
import { until } from "./engine";
import { allPassed, printTable, type BenchRow, runIfMain } from "./table";

const FRAME_MS = 1000 / 60;
const root = fileURLToPath(new URL("../..", import.meta.url));

/** A track's keys sampled along the slash's path (linear between its keys), repeated every 1.5 s. */
function along(keys: MovePointKey[], every: number, duration: number, shift: [number, number, number] = [0, 0, 0]): MovePointKey[] {
  const period = 1.5;
  const at = (t: number): [number, number, number] => {
    const s = t % period;
    let i = 0;
    while (i + 1 < keys.length && keys[i + 1].t <= s) i++;
    const a = keys[i],
      b = keys[Math.min(i + 1, keys.length - 1)];
    const f = b.t > a.t ? Math.min(1, (s - a.t) / (b.t - a.t)) : 0;
    return [0, 1, 2].map((k) => Math.round((a.at[k] + (b.at[k] - a.at[k]) * f + shift[k]) * 1000) / 1000) as [number, number, number];
  };
  const out: MovePointKey[] = [];
  for (let n = 0; n * every <= duration + 1e-9; n++) {
    const t = Math.round(n * every * 1000) / 1000;
    out.push({ t, at: at(t) });
  }
  return out;
}

/** The 10-second move: the slash's grip and tip paths, the free hand swaying beside them, keys every 0.1 s. */
export function longMove(): Move {
  const slash = slashMove();
  const duration = 10;
  return {
    name: "long",
    tags: [],
    duration,
    character: {},
    tracks: {
      rightHand: along(slash.tracks.rightHand, 0.1, duration),
      leftHand: along(slash.tracks.rightHand, 0.1, duration, [-0.1, 0.45, -0.05]),
      swordTip: along(slash.tracks.swordTip, 0.1, duration),
      strength: Array.from({ length: 21 }, (_, n) => ({ t: n * 0.5, value: n % 2 ? 1.2 : 1 })),
    },
  };
}

const hash = (page: Page) => page.evaluate("window.wrightwood.movePanel().simulation?.hash ?? ''") as Promise<string>;

/** Opens the Moves panel on `name` and waits for its first simulation. */
async function openMove(page: Page, name: string): Promise<void> {
  if (!(await page.locator("#move-pane").isVisible())) await page.locator("#moves-button").click();
  await page.locator("#move-select").selectOption(name);
  await until(page, `window.wrightwood.movePanel().move === ${JSON.stringify(name)} && window.wrightwood.movePanel().settled`);
  await until(page, "!window.wrightwood.movePanel().playing");
}

/** The key's point on the page, clicked to select it. */
async function selectKey(page: Page, track: string, key: number): Promise<{ x: number; y: number }> {
  const p = (await page.evaluate(`window.wrightwood.moveLocate().keyPoint(${JSON.stringify(track)}, ${key})`)) as { x: number; y: number };
  await page.mouse.click(p.x, p.y);
  await until(page, `window.wrightwood.movePanel().selectedKeys.length === 1`);
  return p;
}

const resimMs = async (page: Page) => (await page.evaluate("window.wrightwood.movePanel().resimMs")) as number[];

/** The slash: 20 edits of a key's height by its field, each until its outcome is shown. */
async function fieldEdits(page: Page): Promise<number[]> {
  await openMove(page, "slash_lr");
  await selectKey(page, "swordTip", 2);
  const before = (await resimMs(page)).length;
  for (let i = 0; i < 20; i++) {
    const was = await hash(page);
    await page.locator("#move-key-z").fill(String(0.6 + (i % 5) * 0.04));
    await page.locator("#move-key-z").press("Enter");
    await until(page, `(window.wrightwood.movePanel().simulation?.hash ?? '') !== ${JSON.stringify(was)}`);
  }
  return (await resimMs(page)).slice(before);
}

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const rows: BenchRow[] = [];
  const frameRow = (measure: string, value: number, label = "one frame"): BenchRow => ({
    measure,
    value: `${value.toFixed(1)} ms`,
    anchor: `<= ${FRAME_MS.toFixed(1)} ms (${label})`,
    ratio: `${(value / FRAME_MS).toFixed(2)}x`,
    pass: value <= FRAME_MS,
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(`http://localhost:${port}/`);
    await until(page, "window.wrightwood?.ready() ?? false");
    const duel = JSON.parse(readFileSync(join(root, "public", "levels", "duel.json"), "utf8")) as LevelDocument;
    const long = longMove();
    const keys = Object.values(long.tracks).reduce((n, track) => n + track.length, 0);
    await page.evaluate(`window.wrightwood.loadDocument(${JSON.stringify({ ...duel, moves: [...duel.moves, long] })})`);
    await until(page, "window.wrightwood.ready()");

    const slash = await fieldEdits(page);
    rows.push(frameRow(`duel's slash (1.5 s): a key's field edited → its outcome shown (p95 of ${slash.length})`, percentile(slash, 95)));

    await openMove(page, "long");
    // A key in the middle of the grip's row, dragged along it by ticks: 3 px a move, out and back.
    const at = await selectKey(page, "rightHand", 50);
    const settled = await hash(page);
    const edits = (await resimMs(page)).length;
    await page.evaluate("window.wrightwood.frameTimes()");
    await page.keyboard.down("Alt");
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    for (let i = 1; i <= 60; i++) {
      const step = i % 12 < 6 ? i % 6 : 6 - (i % 6);
      await page.mouse.move(at.x + 3 + 3 * step, at.y);
      await page.evaluate("new Promise((r) => requestAnimationFrame(r))");
    }
    await page.mouse.up();
    await page.keyboard.up("Alt");
    const dragFrames = (await page.evaluate("window.wrightwood.frameTimes()")) as number[];
    await until(page, `(window.wrightwood.movePanel().simulation?.hash ?? '') !== ${JSON.stringify(settled)}`);
    await page.waitForTimeout(500);
    const dragged = (await resimMs(page)).slice(edits);
    rows.push(frameRow(`${keys}-key, 10 s move: a key dragged on the timeline, script per frame (p95 of ${dragFrames.length})`, percentile(dragFrames, 95)));
    rows.push(frameRow(`the same drag: an edit → the outcome that answers it shown (p95 of ${dragged.length})`, percentile(dragged, 95)));

    // The ruler scrubbed across the move.
    const ruler = (await page.evaluate(`window.wrightwood.moveLocate().rowPoint("rightHand", 0)`)) as { x: number; y: number };
    const end = (await page.evaluate(`window.wrightwood.moveLocate().rowPoint("rightHand", 10)`)) as { x: number; y: number };
    const y = ruler.y - 22; // the ruler, above the first row (views/move/timeline.ts: RULER 20, ROW 24)
    await page.evaluate("window.wrightwood.frameTimes()");
    await page.mouse.move(ruler.x, y);
    await page.mouse.down();
    for (let i = 1; i <= 60; i++) {
      await page.mouse.move(ruler.x + ((end.x - ruler.x) * i) / 60, y);
      await page.evaluate("new Promise((r) => requestAnimationFrame(r))");
    }
    await page.mouse.up();
    const scrubFrames = (await page.evaluate("window.wrightwood.frameTimes()")) as number[];
    const time = (await page.evaluate("window.wrightwood.movePanel().time")) as number;
    if (time < 9) throw new Error(`the scrub did not reach the end of the move (t = ${time})`);
    rows.push(frameRow(`the same move: the ruler scrubbed, script per frame (p95 of ${scrubFrames.length})`, percentile(scrubFrames, 95)));

    // Played at 1× from the start for 3 s.
    await page.mouse.click(ruler.x, y);
    await page.evaluate("window.wrightwood.frameTimes()");
    await page.locator("#move-play").click();
    await page.waitForTimeout(3000);
    const playFrames = (await page.evaluate("window.wrightwood.frameTimes()")) as number[];
    await page.locator("#move-play").click();
    rows.push(frameRow(`the same move playing at 1×, script per frame (p95 of ${playFrames.length})`, percentile(playFrames, 95)));
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }
  printTable("the move editor (Chromium, SwiftShader)", rows);
  return allPassed(rows);
}

runIfMain(import.meta.url, main);
