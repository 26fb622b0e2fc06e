// Doom Builder's keys, each with a visible effect or a message: J joins and
// Shift+J merges sectors, I / Insert and a double-click insert a vertex on
// an edge, F4 opens the map analysis, Ctrl+F finds and replaces, ? lists the keys.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, moveTo, openApp, pageOf, twoRooms } from "./helpers";

const status = (page: Page) => page.locator("#status-message");

async function openTwoRooms(page: Page): Promise<void> {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms());
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
}

async function selectBothRooms(page: Page): Promise<void> {
  await click(page, { x: 128, y: 200 });
  await click(page, { x: 300, y: 200 }, { shift: true });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([0, 1]);
}

test("J joins the selected sectors (walls kept), Shift+J merges them; with one selected each says why", async ({ page }) => {
  await openTwoRooms(page);
  await click(page, { x: 128, y: 200 });
  await page.keyboard.press("j");
  await expect(status(page)).toContainText("J joins two or more sectors");
  await selectBothRooms(page);
  await page.keyboard.press("j");
  await expect(status(page)).toHaveText("Joined sectors. Ctrl+Z undoes it.");
  const joined = await getDocument(page);
  expect(joined.sectors.length).toBe(1);
  expect(joined.sectors[0].polygons.length).toBe(2);

  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(2);
  await selectBothRooms(page);
  await page.keyboard.press("Shift+J");
  await expect(status(page)).toHaveText("Merged sectors. Ctrl+Z undoes it.");
  const merged = await getDocument(page);
  expect(merged.sectors.length).toBe(1);
  // The wall between them is gone: one outer loop (with the pillar's hole).
  expect(merged.sectors[0].polygons.length).toBe(1);
  expect(merged.sectors[0].polygons[0].holes.length).toBe(1);
});

test("I and Insert in vertices mode and a double-click on an edge insert a vertex there", async ({ page }) => {
  await openTwoRooms(page);
  await page.keyboard.press("v");
  const count = (await getDocument(page)).vertices.length;
  // Over the south wall of the west room (y = 0), at x ≈ 64.
  await moveTo(page, { x: 64, y: 0 });
  await page.keyboard.press("i");
  await expect(status(page)).toContainText("Inserted vertex");
  let doc = await getDocument(page);
  expect(doc.vertices.length).toBe(count + 1);
  const inserted = doc.vertices[count];
  expect(inserted.y).toBe(0);
  expect(Math.abs(inserted.x - 64)).toBeLessThanOrEqual(16);
  expect(await page.evaluate(() => window.wrightwood.selection().vertices)).toEqual([count]);

  await moveTo(page, { x: 0, y: 192 });
  await page.keyboard.press("Insert");
  await expect.poll(async () => (await getDocument(page)).vertices.length).toBe(count + 2);
  doc = await getDocument(page);
  expect(doc.vertices[count + 1].x).toBe(0);

  const at = await pageOf(page, { x: 192, y: 256 });
  await page.mouse.dblclick(at.x, at.y);
  await expect.poll(async () => (await getDocument(page)).vertices.length).toBe(count + 3);
  expect((await getDocument(page)).vertices[count + 2].y).toBe(256);

  // Away from every edge it says why.
  await moveTo(page, { x: 128, y: 128 });
  await page.keyboard.press("i");
  await expect(status(page)).toContainText("There is no edge under the mouse");
});

test("F4 shows the map analysis; clicking a problem shows it on the map", async ({ page }) => {
  await openApp(page);
  const doc = twoRooms();
  // A vertex on no loop: a warning the analysis lists.
  doc.vertices.push({ x: 700, y: 700 });
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await page.locator("#plan-canvas").click({ position: { x: 10, y: 10 } });
  await page.keyboard.press("F4");
  const dialog = page.locator("#analysis-dialog [role=dialog]");
  await expect(dialog).toBeVisible();
  await expect(dialog.locator("h2").first()).toContainText("Map analysis: 0 errors, 1 warning");
  await expect(dialog.locator(".issue")).toHaveCount(1);
  await dialog.locator(".issue.locatable").click();
  await expect(page.locator("#analysis-dialog")).toHaveCount(0);
  // The plan shows the place.
  const p = await pageOf(page, { x: 700, y: 700 });
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  expect(Math.abs(p.x - (plan.x + plan.width / 2))).toBeLessThan(plan.width / 4);
  await page.keyboard.press("v");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("vertices");
});

test("Ctrl+F finds a material and selects where it is used; Replace all changes it in one undo step", async ({ page }) => {
  await openTwoRooms(page);
  await page.locator("#plan-canvas").click({ position: { x: 10, y: 10 } });
  await page.keyboard.press("Control+f");
  const dialog = page.locator("#find-dialog");
  await expect(dialog).toBeVisible();
  await page.locator("#find-field").selectOption("material");
  await page.locator("#find-value").fill("flat1");
  await page.keyboard.press("Enter");
  await expect(page.locator("#find-result")).toHaveText("Found 2 uses: 2 sectors and 0 edges, now selected.");
  expect(await page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([0, 1]);
  await page.locator("#replace-value").fill("FLOOR4_8");
  await page.locator("#replace-all").click();
  await expect(page.locator("#find-result")).toContainText('Replaced 2 uses of "flat1" with "FLOOR4_8"');
  const doc = await getDocument(page);
  expect(doc.sectors.map((s) => s.floorMaterial)).toEqual(["FLOOR4_8", "FLOOR4_8"]);
  expect(doc.sectors.map((s) => s.ceilingMaterial)).toEqual(["CEIL1", "CEIL1"]);
  await page.locator("#find-field").selectOption("tag");
  await page.locator("#find-value").fill("x");
  await page.keyboard.press("Enter");
  await expect(page.locator("#find-result")).toContainText("must be a whole number");
  await page.keyboard.press("Escape");
  await expect(dialog).toHaveCount(0);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).sectors[0].floorMaterial).toBe("FLAT1");
});

test("? lists the keys", async ({ page }) => {
  await openTwoRooms(page);
  await page.locator("#plan-canvas").click({ position: { x: 10, y: 10 } });
  await page.keyboard.press("?");
  const dialog = page.locator("#keys-dialog");
  await expect(dialog).toBeVisible();
  for (const key of ["J / Shift+J", "F4", "Ctrl+A", "Ctrl+F, F3", "I, Insert, double-click an edge"]) {
    await expect(dialog.locator("kbd", { hasText: key }).first()).toBeVisible();
  }
  await page.keyboard.press("Escape");
  await expect(dialog).toHaveCount(0);
});
