// Walk mode: drop a player at the mouse and walk from one room into the other.
// Movement comes from the core in the worker; an edit made while walking
// (the next room's floor raised out of step height, then lowered) applies at once.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, pageOf } from "./helpers";

const walker = (page: Page) => page.evaluate(() => window.wrightwood.walker());

async function setFloor(page: Page, floor: number): Promise<void> {
  const input = page.locator('[data-prop="sector-floor"]');
  await input.fill(String(floor));
  await input.press("Enter");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

test("walk from the west room into the east room; edits apply while walking", async ({ page }) => {
  await openApp(page); // the first sample: two rooms joined by a portal at x = 512
  const doc = await getDocument(page);
  expect(doc.sectors.length).toBe(2);

  // Select the east room and raise its floor beyond step height (24).
  const east = await pageOf(page, { x: 768, y: 256 });
  await page.mouse.click(east.x, east.y);
  expect((await page.evaluate(() => window.wrightwood.selection())).sectors).toEqual([1]);
  await setFloor(page, 100);
  expect((await getDocument(page)).sectors[1].floor).toBe(100);

  // Drop the walker in the west room, facing east.
  const west = await pageOf(page, { x: 256, y: 256 });
  await page.mouse.move(west.x, west.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect.poll(async () => (await walker(page))?.sector).toBe(0);
  const start = (await walker(page))!;
  expect(start.feet).toBe(0);

  // The step is too high: walking east stops at the portal.
  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.x, { timeout: 10_000 }).toBeGreaterThan(450);
  await page.waitForTimeout(700);
  await page.keyboard.up("w");
  let now = (await walker(page))!;
  expect(now.sector).toBe(0);
  expect(now.x).toBeLessThan(512);

  // Lower it while walking: the next step goes through.
  await setFloor(page, 24);
  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.sector, { timeout: 10_000 }).toBe(1);
  await page.keyboard.up("w");
  now = (await walker(page))!;
  expect(now.x).toBeGreaterThan(512);
  await expect.poll(async () => (await walker(page))!.feet).toBe(24);

  await page.keyboard.press("Escape");
  expect(await walker(page)).toBeNull();
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
});
