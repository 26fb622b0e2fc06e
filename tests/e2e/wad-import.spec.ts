// Importing a WAD in the browser: map picker, import, render, hover; and bad files.

import { expect, test } from "@playwright/test";
import { distanceToEdges, expectedSector, getDocument, openApp, pageOf, sectorBounds, waitReady, worldAt } from "./helpers";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

test("imports freedoom2 MAP01 through the map picker", async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page);
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  const picker = page.locator("#map-picker");
  await expect(picker).toBeVisible({ timeout: 20_000 });
  await expect(picker.locator(".map-item")).toHaveCount(32);
  const map01 = picker.locator('.map-item[data-map="MAP01"]');
  // The title freedoom2.wad's DEHACKED lump gives MAP01, without the repeated "MAP01:".
  await expect(map01.locator(".map-title")).toHaveText("Hydroelectric Plant");
  const listed = Number((await map01.locator(".map-detail").textContent())!.match(/(\d+) sectors/)![1]);
  await map01.click();
  await expect(picker).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 30_000 }).toContain("MAP01");
  await waitReady(page);

  const doc = await getDocument(page);
  const reported = Number(await page.locator("#status-message").getAttribute("data-import-sectors"));
  expect(doc.sectors.length).toBe(reported);
  expect(doc.sectors.length).toBe(listed);
  await expect(page.locator("#status-message")).toContainText(`${reported} sectors`);
  await expect(page.locator('#level-panel [data-field="level-sectors"]')).toHaveText(String(doc.sectors.length));

  // Hover the centres of the bounding boxes of the biggest sectors; where the centre is
  // well away from every edge, the core's answer must match the test's point-in-polygon.
  const one = await pageOf(page, { x: 0, y: 0 });
  const far = await pageOf(page, { x: 1000, y: 0 });
  const unitsPerPixel = 1000 / (far.x - one.x);
  const candidates = doc.sectors
    .map((_, s) => ({ s, box: sectorBounds(doc, s) }))
    .sort((a, b) => (b.box.maxX - b.box.minX) * (b.box.maxY - b.box.minY) - (a.box.maxX - a.box.minX) * (a.box.maxY - a.box.minY));
  let checked = 0;
  let insideChecked = 0;
  for (const { box } of candidates) {
    if (checked >= 6) break;
    const screen = await pageOf(page, { x: (box.minX + box.maxX) / 2, y: (box.minY + box.maxY) / 2 });
    const world = await worldAt(page, screen);
    if (distanceToEdges(doc, world.x, world.y) < 4 * unitsPerPixel) continue;
    const expected = expectedSector(doc, world.x, world.y);
    await page.mouse.move(screen.x + 1, screen.y);
    await page.mouse.move(screen.x, screen.y);
    await expect.poll(() => page.evaluate(() => window.wrightwood.hoveredSector())).toBe(expected);
    if (expected >= 0) {
      await expect(page.locator('#sector-panel [data-field="sector-index"]')).toHaveText(String(expected));
      insideChecked++;
    }
    checked++;
  }
  expect(checked).toBeGreaterThanOrEqual(3);
  expect(insideChecked).toBeGreaterThanOrEqual(1);
});

test("a file that is not a WAD shows an error and keeps the current level", async ({ page }) => {
  await openApp(page);
  const before = await getDocument(page);
  await page.locator("#file-input").setInputFiles({
    name: "garbage.wad",
    mimeType: "application/octet-stream",
    buffer: Buffer.from("this is certainly not a WAD file, just some words".repeat(20)),
  });
  const banner = page.locator("#banner");
  await expect(banner).toBeVisible();
  await expect(banner).toContainText("garbage.wad");
  await expect(banner).toContainText(/magic/i);
  await expect(page.locator("#map-picker")).toHaveCount(0);
  expect(await getDocument(page)).toEqual(before);
  expect(await page.evaluate(() => window.wrightwood.ready())).toBe(true);

  // A truncated WAD: a valid header that promises a directory beyond the end of the file.
  const header = Buffer.alloc(64);
  header.write("PWAD", 0, "ascii");
  header.writeInt32LE(100, 4);
  header.writeInt32LE(12, 8);
  await page.locator("#file-input").setInputFiles({ name: "short.wad", mimeType: "application/octet-stream", buffer: header });
  await expect(banner).toContainText("short.wad");
  await expect(banner).toContainText(/directory/i);
  await expect(banner).toContainText(/truncated/i);
  expect(await getDocument(page)).toEqual(before);

  await banner.locator(".banner-close").click();
  await expect(banner).toBeHidden();
});

test("a level file with errors lists the problems and keeps the current level", async ({ page }) => {
  await openApp(page);
  const before = await getDocument(page);
  const broken = structuredClone(before);
  broken.sectors[1].polygons[0].outer[2] = 999;
  await page.locator("#file-input").setInputFiles({
    name: "broken.json",
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify(broken)),
  });
  const problems = page.locator("#problems");
  await expect(problems).toBeVisible();
  await expect(problems.locator(".problem.error").first()).toBeVisible();
  await expect(problems).toContainText("$.sectors[1].polygons[0].outer[2]");
  expect(await getDocument(page)).toEqual(before);

  await page.locator("#file-input").setInputFiles({ name: "notjson.json", mimeType: "application/json", buffer: Buffer.from("{ nope") });
  await expect(problems.locator(".problem.error").first()).toBeVisible();
  await problems.locator(".problems-close").click();
  await expect(problems).toBeHidden();
  expect(await getDocument(page)).toEqual(before);
});
