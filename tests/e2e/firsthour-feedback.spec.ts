// True feedback: the status line says what the last action did or why it did
// nothing (never a stale "Opened …"), names sectors by their names, puts a
// refused crossing where it is, and a read-only level says how to edit it.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp, pageOf, twoRooms, waitReady } from "./helpers";

const status = (page: Page) => page.locator("#status-message");

async function openNamedRooms(page: Page): Promise<void> {
  await openApp(page);
  const doc = twoRooms();
  doc.sectors[0] = { ...doc.sectors[0], name: "Hall" } as (typeof doc.sectors)[0];
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect(status(page)).toHaveText("Opened Two rooms: 2 sectors.");
}

test("selecting, deleting and undoing say what they did; no-op keys say why", async ({ page }) => {
  await openNamedRooms(page);
  await click(page, { x: 128, y: 200 });
  await expect(status(page)).toHaveText("Selected Hall (sector 0).");
  await click(page, { x: 300, y: 200 });
  await expect(status(page)).toHaveText("Selected sector 1.");

  await page.keyboard.press("Delete");
  await expect(status(page)).toHaveText("Deleted 1 sector. Ctrl+Z undoes it.");
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(1);
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText('Undid "Delete 1 sector". Ctrl+Shift+Z redoes it.');
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(2);
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText("Nothing to undo.");

  // A click in the void (the east room's pillar) selects nothing; then Delete and H say why they do nothing.
  await click(page, { x: 384, y: 128 });
  await expect(status(page)).toHaveText("Nothing selected.");
  await page.keyboard.press("Delete");
  await expect(status(page)).toHaveText("Nothing to delete: no sectors are selected (S mode, then click or Ctrl+A).");
  await page.keyboard.press("h");
  await expect(status(page)).toContainText("Nothing is selected for flipping (H)");
  await page.keyboard.press("]");
  await expect(status(page)).toHaveText(/^Grid \d+\.$/);
  await page.keyboard.press("v");
  await expect(status(page)).toContainText("Vertices mode");

  // An edit in the properties panel is reported too.
  await page.keyboard.press("s");
  await click(page, { x: 128, y: 200 });
  await page.locator('[data-prop="sector-light"]').fill("200");
  await page.keyboard.press("Enter");
  await expect(status(page)).toHaveText("Edited 1 sector. Ctrl+Z undoes it.");
});

test("a refused crossing is reported where the walls cross", async ({ page }) => {
  await openApp(page);
  const rect = (x0: number, y0: number, x1: number, y1: number) => [
    { x: x0, y: y0 },
    { x: x1, y: y0 },
    { x: x1, y: y1 },
    { x: x0, y: y1 },
  ];
  const vertices = [...rect(0, 0, 1000, 100), ...rect(500, 200, 640, 300)];
  const sector = (outer: number[]) => ({ polygons: [{ outer, holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "F", ceilingMaterial: "C" });
  const doc = {
    format: "wrightwood-level",
    version: 1,
    name: "Long room",
    vertices,
    edges: [],
    sectors: [sector([0, 1, 2, 3]), sector([4, 5, 6, 7])],
    things: [],
    scripts: [],
    moves: [],
  };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Long room");
  await page.keyboard.press("v");
  // Drag the upper room's corner (500, 200) down into the long room: its walls would cross the long room's top, y = 100, near x = 560 and 600.
  const from = await pageOf(page, { x: 500, y: 200 });
  const to = await pageOf(page, { x: 576, y: 32 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await expect(status(page)).toContainText("cross");
  const text = (await status(page).textContent())!;
  const near = /(?:near|at about) \((-?\d+), (-?\d+)\)/.exec(text);
  expect(near, text).not.toBeNull();
  expect(Number(near![2]), text).toBe(100);
  expect(Number(near![1]), text).toBeGreaterThanOrEqual(540);
  expect(Number(near![1]), text).toBeLessThanOrEqual(610);
  // Nothing moved.
  expect((await getDocument(page)).vertices[4]).toEqual({ x: 500, y: 200 });
});

test("a read-only level says how to edit it, and its editing buttons look disabled", async ({ page }) => {
  await openApp(page);
  const url = await page.evaluate(() => window.wrightwood.shareLink("fragment"));
  // Only the fragment changes: the page stays and opens the link on hashchange, so wait for it.
  await page.goto(url);
  await waitReady(page);
  await expect.poll(() => page.evaluate(() => window.wrightwood.readOnly())).toBe(true);
  await page.locator("#plan-canvas").click({ position: { x: 20, y: 20 } });
  await page.keyboard.press("d");
  await expect(status(page)).toHaveText("This shared level is read-only: Fork or Edit to change this level.");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("read-only");
  const drawButton = page.locator('#mode-buttons button[data-mode="draw"]');
  await expect(drawButton).toHaveAttribute("aria-disabled", "true");
  expect(Number(await drawButton.evaluate((b) => getComputedStyle(b).opacity))).toBeLessThan(0.6);
  await page.keyboard.press("Control+z");
  await expect(status(page)).toHaveText("This shared level is read-only: Fork or Edit to change this level.");
  // Edit leaves read-only: the buttons come back.
  await page.locator("#share-edit").click();
  await expect(drawButton).toHaveAttribute("aria-disabled", "false");
  await page.keyboard.press("d");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("draw");
});
