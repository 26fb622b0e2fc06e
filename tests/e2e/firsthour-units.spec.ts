// The units panel tells the truth about defaults: a blank arrive distance is
// half the unit's hard radius (docs/units.md), shown as that distance.

import { expect, test } from "@playwright/test";
import { click, openApp, twoRooms } from "./helpers";

test("a blank arrive distance shows its true default, half the hard radius", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", unit: {} }]));
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
  await page.keyboard.press("t");
  await click(page, { x: 64, y: 64 });
  const arrive = page.locator('[data-unit-field="arriveDistance"]');
  await expect(arrive).toHaveAttribute("placeholder", "default 8 (half the hard radius)");
  const hard = page.locator('[data-unit-field="hardRadius"]');
  await hard.fill("20");
  await page.keyboard.press("Enter");
  await expect(arrive).toHaveAttribute("placeholder", "default 10 (half the hard radius)");
  await expect(page.locator('[data-unit-field="maxSpeed"]')).toHaveAttribute("placeholder", "default 160");
});
