// The Scripts panel in Chromium, driven like a user: a level with a 2,000-line
// script, the panel open, keystrokes typed at the end of the script (a typo and
// its correction, so the diagnostics change). Measures the time from each
// keystroke to its diagnostics shown in the editor (the page's clock: the
// keystroke's change, the check in the script worker, the answer, the lint
// marks dispatched) and each check's own time in the worker (the compiler's
// lexer, parser and resolver: ui/scriptCheck.ts; code generation, which
// reports nothing, is left to the level's pack).
// Also the full compile the level's pack runs on the page when the scripts
// change (the check plus code generation and the bytes), timed in the page.
// Anchors (issue 12): diagnostics < 50 ms after a keystroke on a 2,000-line
// script in the browser; the check and the full compile are held to 20 ms.
// Run: node --import tsx tests/bench/scriptEditor.ts (after node server/scripts/setup.mjs).

import { chromium } from "@playwright/test";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createGridLevel } from "../../web/src/level/create";
import { ARGS, freePort, percentile, startServer } from "./editor";
import { allPassed, printTable, type BenchRow, runIfMain } from "./table";

/** A script of about `count` lines (whole blocks): functions with loops and branches, handlers that wait and raise. */
function bigScript(count: number): string {
  const lines: string[] = [];
  for (let i = 0; lines.length < count; i++) {
    lines.push(`fn step${i}(a, b) {`, `  var total = a + b * ${i}`, `  for k in 0..b {`, `    total += k % 3`, `  }`, `  return total`, `}`, ``);
    lines.push(`on event "e${i % 20}" (x) {`, `  wait 1 tick`, `  print(step${i}(x, 2))`, `}`, ``, `on start {`, `  raise("e${i % 20}", ${i})`, `}`, ``);
  }
  return lines.join("\n") + "\n";
}

/** Full compiles timed on the page. */
const COMPILES = 15;

/** Keystrokes typed after the script: a call with a typo, then corrected (each one compiled). */
const TYPED = ["o", "n", " ", "s", "t", "a", "r", "t", " ", "{", "Enter", "p", "r", "n", "t", "(", "1", "Backspace", "Backspace", "Backspace", "i", "n", "t"];

export async function main(): Promise<boolean> {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), "ww-bench-"));
  const server = await startServer(port, dataDir);
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  const source = bigScript(2000);
  const lineCount = source.split("\n").length - 1;
  let diagnostics: number[] = [];
  let compile: number[] = [];
  const fullCompiles: number[] = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.goto(`http://localhost:${port}/`);
    await page.waitForFunction(() => window.wrightwood?.ready() ?? false, undefined, { timeout: 60_000 });
    const level = { ...createGridLevel(4, 4, 1), scripts: [{ name: "big", source }] };
    await page.evaluate((doc) => window.wrightwood.loadDocument(doc), level as unknown as object);
    await page.waitForFunction(() => window.wrightwood.ready(), undefined, { timeout: 60_000 });
    // The full compile the level's pack runs on the page (code generation and bytes too), after a warm-up.
    for (let i = 0; i < 3 + COMPILES; i++) {
      const ms = (await page.evaluate("window.wrightwood.timeScriptCompile()")) as number;
      if (i >= 3) fullCompiles.push(ms);
    }
    await page.locator("#scripts-button").click();
    const content = page.locator("#script-editor .cm-content");
    await content.waitFor();
    await page.waitForFunction(() => document.querySelector("#script-status")?.textContent === "No problems.", undefined, { timeout: 60_000 });
    await content.click();
    await page.keyboard.press("ControlOrMeta+End");
    await page.evaluate(() => window.wrightwood.scriptTimings());
    for (let round = 0; round < 3; round++) {
      for (const key of TYPED) {
        await page.keyboard.press(key);
        // One keystroke at a time: its diagnostics come well within this pause.
        await page.waitForTimeout(150);
        const timings = await page.evaluate(() => window.wrightwood.scriptTimings());
        diagnostics.push(...timings.diagnostics);
        compile.push(...timings.compile);
      }
      // Take the typed handler out again for the next round.
      for (let i = 0; i < TYPED.length + 4; i++) await page.keyboard.press("Backspace");
      await page.waitForTimeout(200);
      await page.evaluate(() => window.wrightwood.scriptTimings());
    }
  } finally {
    await browser.close();
    server.kill();
    rmSync(dataDir, { recursive: true, force: true });
  }
  diagnostics = diagnostics.filter(Number.isFinite);
  compile = compile.filter(Number.isFinite);
  const rows: BenchRow[] = [
    {
      measure: `keystroke → diagnostics shown, ${lineCount}-line script (p50 of ${diagnostics.length})`,
      value: `${percentile(diagnostics, 50).toFixed(1)} ms`,
      anchor: "< 50 ms",
      ratio: `${(percentile(diagnostics, 50) / 50).toFixed(2)}x`,
      pass: percentile(diagnostics, 50) < 50,
    },
    {
      measure: `keystroke → diagnostics shown, ${lineCount}-line script (p95)`,
      value: `${percentile(diagnostics, 95).toFixed(1)} ms`,
      anchor: "< 50 ms",
      ratio: `${(percentile(diagnostics, 95) / 50).toFixed(2)}x`,
      pass: percentile(diagnostics, 95) < 50,
    },
    {
      measure: `check (lex, parse, resolve) in the script worker, ${lineCount} lines (p50 of ${compile.length})`,
      value: `${percentile(compile, 50).toFixed(1)} ms`,
      anchor: "< 20 ms",
      ratio: `${(percentile(compile, 50) / 20).toFixed(2)}x`,
      pass: percentile(compile, 50) < 20,
    },
    {
      measure: `full compile (with code and bytes) on the page, ${lineCount} lines (p50 of ${fullCompiles.length})`,
      value: `${percentile(fullCompiles, 50).toFixed(1)} ms`,
      anchor: "< 20 ms",
      ratio: `${(percentile(fullCompiles, 50) / 20).toFixed(2)}x`,
      pass: percentile(fullCompiles, 50) < 20,
    },
  ];
  printTable("Scripts panel in Chromium: diagnostics as you type (a shared machine, so noisy)", rows);
  return allPassed(rows);
}

runIfMain(import.meta.url, main);
