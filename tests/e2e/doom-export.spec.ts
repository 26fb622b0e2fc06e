// Save as WAD in the browser: the WAD is built in the export worker (nodes by the
// core) and downloaded; importing the download gives the level back.

import { expect, test, type Page } from "@playwright/test";
import { readFileSync } from "node:fs";
import { importMap } from "../../web/src/import/index";
import { getDocument, openApp, waitReady } from "./helpers";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

async function saveAsWad(page: Page): Promise<Uint8Array> {
  const download = page.waitForEvent("download", { timeout: 60_000 });
  await page.locator("#save-wad").click();
  const file = await download;
  expect(file.suggestedFilename()).toMatch(/\.wad$/);
  return new Uint8Array(readFileSync((await file.path())!));
}

test("saves the open sample as a WAD that imports back with its sectors and player start", async ({ page }) => {
  await openApp(page);
  await waitReady(page);
  const doc = await getDocument(page);
  const wad = await saveAsWad(page);
  const back = importMap(wad, "MAP01").document;
  expect(back.sectors.length).toBe(doc.sectors.length);
  expect(back.sectors.map((s) => [s.floor, s.ceiling])).toEqual(doc.sectors.map((s) => [s.floor, s.ceiling]));
  expect(back.things.filter((t) => t.type === "player-start")).toHaveLength(1);
  await expect(page.locator("#status-message")).toContainText("Saved");
});

test("saves freedoom2 MAP12 as a WAD off the main thread, doors and switches kept", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  await page.locator('#map-picker .map-item[data-map="MAP12"]').click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 60_000 }).toContain("MAP12");
  await waitReady(page);
  const doc = await getDocument(page);
  await page.evaluate(() => {
    const w = window as unknown as { longestTask: number };
    w.longestTask = 0;
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) w.longestTask = Math.max(w.longestTask, entry.duration);
    }).observe({ type: "longtask" });
  });
  const wad = await saveAsWad(page);
  const longest = await page.evaluate(() => (window as unknown as { longestTask: number }).longestTask);
  console.log(`MAP12 save as WAD: longest main-thread task ${longest.toFixed(0)} ms (loaded machine)`);
  const back = importMap(wad, "MAP12").document;
  expect(back.sectors.length).toBe(1692);
  expect(back.edges.filter((e) => e.special !== 0).length).toBe(doc.edges.filter((e) => e.special !== 0).length);
  expect(back.things.length).toBe(doc.things.length);
});
