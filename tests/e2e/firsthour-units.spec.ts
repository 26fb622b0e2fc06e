// The units panel tells the truth about defaults: a blank arrive distance is
// half the unit's hard radius (docs/units.md), shown as that distance; and
// units or formations too wide for their routes are warned about before the
// preview runs.

import { readFileSync } from "node:fs";
import { expect, test } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { click, getDocument, openApp, planColoursNear, twoRooms, type ColourRange } from "./helpers";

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

test("a field typed into just after Enter on another keeps its text until it is committed", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", unit: {} }]));
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
  await page.keyboard.press("t");
  await click(page, { x: 64, y: 64 });
  const soft = page.locator('[data-unit-field="softRadius"]');
  await expect(soft).toBeVisible();
  // Commit one field and start typing in the next in the same task, so the panels'
  // render after the edit (a frame later) certainly lands while the second is typed in.
  await page.evaluate(() => {
    const hard = document.querySelector<HTMLInputElement>('[data-unit-field="hardRadius"]')!;
    hard.focus();
    hard.value = "20";
    hard.dispatchEvent(new Event("input", { bubbles: true }));
    hard.dispatchEvent(new Event("change", { bubbles: true }));
    const next = document.querySelector<HTMLInputElement>('[data-unit-field="softRadius"]')!;
    next.focus();
    next.value = "3";
    next.dispatchEvent(new Event("input", { bubbles: true }));
  });
  await expect(page.locator("#status")).toContainText("Edited unit hardRadius");
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 50)))));
  await expect(soft).toHaveValue("3");
  await expect(soft).toBeFocused();
  await page.keyboard.type("6");
  await page.keyboard.press("Enter");
  await expect(page.locator("#status")).toContainText("Edited unit softRadius");
  const unit = await page.evaluate(() => window.wrightwood.document()!.things.find((t) => t.type === "unit")!.unit!);
  expect(unit.hardRadius).toBe(20);
  expect(unit.softRadius).toBe(36);
});

/** The doorway sample as committed: a 128-wide door, a box of six (group 1) and a line of five (group 2) ordered through it. */
function doorwaySample(): LevelDocument {
  return JSON.parse(readFileSync(new URL("../../public/levels/doorway.json", import.meta.url), "utf8"));
}

test("warns, in the issue panel and at the door on the map, when a formation or a unit is too wide for its route", async ({ page }) => {
  const amber = { sign: { min: [225, 145, 0], max: [255, 205, 80] } as ColourRange };
  const signsAtDoor = async () =>
    (await planColoursNear(page, { x: 512, y: 256 }, 14, amber)).sign + (await planColoursNear(page, { x: 544, y: 256 }, 14, amber)).sign;
  const issue = (code: string) => page.locator(`#issues li[data-code="${code}"]`);
  await openApp(page);

  // Without orders there is no route to check: no warning, no sign at the door.
  const still = doorwaySample();
  for (const g of still.groups!) delete g.order;
  await page.evaluate((d) => window.wrightwood.loadDocument(d), still);
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
  await page.waitForTimeout(600); // longer than the check's quiet time: a warning would be there by now
  await expect(page.locator("#issues li.issue")).toHaveCount(0);
  expect(await signsAtDoor()).toBe(0);

  // The sample's orders: the line of five (224 wide) will break at the door; the box of six (128) just fits.
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doorwaySample());
  await expect(issue("formation-too-wide")).toHaveCount(1);
  await expect(issue("formation-too-wide")).toContainText("Group 2's line of 5 is 224 wide");
  await expect(issue("formation-too-wide")).toContainText("doorway (sector 1)");
  await expect.poll(signsAtDoor).toBeGreaterThan(20);

  // A member of the box made 140 wide cannot pass at all: the panel says which unit and where.
  await page.keyboard.press("t");
  await click(page, { x: 224, y: 304 });
  // A hard radius above the soft one is refused, saying which to raise first.
  await page.locator('[data-unit-field="hardRadius"]').fill("70");
  await page.keyboard.press("Enter");
  await expect(page.locator("#status")).toContainText('the default softRadius 24, smaller than its hardRadius 70; set "softRadius" to at least 70');
  // The refused value is not left in the field: it shows the level's (the default, blank).
  await expect(page.locator('[data-unit-field="hardRadius"]')).toHaveValue("");
  await page.locator('[data-unit-field="softRadius"]').fill("80");
  await page.keyboard.press("Enter");
  // The soft radius is in the level (the panel redrawn) before the hard one is typed.
  await expect.poll(async () => (await getDocument(page)).things[1].unit?.softRadius).toBe(80);
  await page.locator('[data-unit-field="hardRadius"]').fill("70");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await getDocument(page)).things[1].unit?.hardRadius).toBe(70);
  await expect(issue("unit-too-wide")).toHaveCount(1);
  await expect(issue("unit-too-wide")).toContainText("Unit (thing 1) is 140 wide (hard radius 70)");
  await expect(issue("unit-too-wide")).toContainText('It will stop with "path failed"');
  // Undo: the unit fits again and its warning goes.
  await page.keyboard.press("Control+z");
  await expect(issue("unit-too-wide")).toHaveCount(0);
  await expect(issue("formation-too-wide")).toHaveCount(1);
});
