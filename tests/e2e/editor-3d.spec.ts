// The 3D view beside the plan: it shows the level, clicking a floor selects
// that sector for the properties panel, and edits show in both views; units
// stand on their floors, and move with the units preview while it runs.

import { expect, test } from "@playwright/test";
import { getDocument, openApp, twoRooms } from "./helpers";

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

test("units in 3D: the level's units stand on their floors; while the preview plays they move with it", async ({ page }) => {
  const goal = { x: 460, y: 200 };
  const doc = twoRooms([
    { x: 64, y: 64, angle: 0, type: "unit", order: { kind: "move", to: goal } },
    { x: 300, y: 200, angle: 90, type: "unit", unit: { hardRadius: 20, height: 72 } },
  ]);
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
  const units3d = () => page.evaluate(() => window.wrightwood.view3d().units);

  // Not previewing: the unit things where they start, on the floor of their room, sized and turned as set.
  await expect.poll(async () => (await units3d()).length).toBe(2);
  const [west, east] = await units3d();
  expect(west).toMatchObject({ x: 64, y: 64, floor: 0, height: 56 });
  expect(west.radius).toBeCloseTo(16, 4);
  expect(east).toMatchObject({ x: 300, y: 200, floor: 16, height: 72 });
  expect(east.radius).toBeCloseTo(20, 4);
  expect(east.heading).toBeCloseTo(Math.PI / 2, 4);

  // Previewing: they follow the simulation, and the walker ends on the east room's raised floor.
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await units3d())[0].x, { timeout: 20_000 }).toBeGreaterThan(200);
  await expect
    .poll(
      async () => {
        const p = await page.evaluate(() => window.wrightwood.preview());
        return p?.units[0].state;
      },
      { timeout: 30_000 },
    )
    .toBe("ReachedGoal");
  await expect.poll(async () => Math.hypot((await units3d())[0].x - goal.x, (await units3d())[0].y - goal.y)).toBeLessThanOrEqual(8 + 1e-3);
  expect((await units3d())[0].floor).toBe(16);

  // Leaving the preview puts them back where the level starts them.
  await page.locator("#preview-stop").click();
  await expect.poll(async () => (await units3d())[0]).toMatchObject({ x: 64, y: 64, floor: 0 });
  // One draw call per sector and one for all the units near enough to look solid, however many.
  const draws = () => page.evaluate(() => ({ calls: window.wrightwood.view3d().drawCalls, ...window.wrightwood.view3d().unitDraws }));
  await expect.poll(draws).toEqual({ calls: 3, solid: 2, points: 0 });
  // A crowd of small units far from the eye: one more draw, of points, for all of those.
  const crowd = structuredClone(doc);
  for (let i = 0; i < 1200; i++)
    crowd.things.push({ x: 12 + (i % 40) * 6, y: 12 + Math.floor(i / 40) * 7, angle: 0, type: "unit", unit: { hardRadius: 2.5, softRadius: 3 } } as never);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), crowd);
  await expect.poll(async () => (await units3d()).length).toBe(1202);
  await expect.poll(draws).toMatchObject({ calls: 4 });
  const { solid, points } = await draws();
  expect(solid + points).toBeLessThanOrEqual(1202); // those out of view are not drawn
  expect(points).toBeGreaterThan(1000);
});
