// The 3D view beside the plan: it shows the level, clicking a floor selects
// that sector for the properties panel, and edits show in both views.

import { expect, test } from "@playwright/test";
import { getDocument, openApp } from "./helpers";

test("split view: clicking a floor in 3D selects its sector; the properties panel edits it", async ({ page }) => {
  await openApp(page);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
  await expect(page.locator("#view3d-canvas")).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().lastBuildMs)).toBeGreaterThanOrEqual(0);

  // The orbit camera looks down at the middle of the level; left of the middle is the west room's floor.
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.55);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(1);
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
  const picked = (await page.evaluate(() => window.wrightwood.selection())).sectors[0];

  const input = page.locator('[data-prop="sector-ceiling"]');
  await input.fill("200");
  await input.press("Enter");
  expect((await getDocument(page)).sectors[picked].ceiling).toBe(200);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).sectors[picked].ceiling).not.toBe(200);

  // Full screen and back, then hide the 3D view.
  await page.locator("#view3d-full").click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().full)).toBe(true);
  await page.locator("#view3d-full").click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().full)).toBe(false);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(false);
});
