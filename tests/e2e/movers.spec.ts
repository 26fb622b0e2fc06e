// Sector movers in walk mode: the engine's debug command moveSurface shuts the east room
// (its ceiling down to its floor, like a closed door) and the walker is stopped at the
// portal; once it opens again the walker goes through. The player is a body in the
// engine's world, so the world's moved heights are what it collides with.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, pageOf } from "./helpers";

const walker = (page: Page) => page.evaluate(() => window.wrightwood.walker());

test("a door shut by the engine stops the walker; opened, it lets the walker through", async ({ page }) => {
  await openApp(page); // the first sample: two rooms joined by a portal at x = 512
  const doc = await getDocument(page);
  expect(doc.sectors.length).toBe(2);
  const east = doc.sectors[1];

  // Walk mode in the west room, facing east.
  const west = await pageOf(page, { x: 256, y: 256 });
  await page.mouse.move(west.x, west.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect.poll(async () => (await walker(page))?.sector).toBe(0);

  // Shut: the east ceiling comes down to the floor in a few ticks.
  await page.evaluate((floor) => window.wrightwood.moveSurface({ sector: 1, surface: "ceiling", height: floor, speed: 4096 }), east.floor);
  await page.waitForTimeout(300);
  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.x, { timeout: 10_000 }).toBeGreaterThan(450);
  await page.waitForTimeout(700);
  await page.keyboard.up("w");
  const blocked = (await walker(page))!;
  expect(blocked.sector).toBe(0);
  expect(blocked.x).toBeLessThan(512);

  // Open again (half a second at 512 map units per second): the next steps go through.
  await page.evaluate((ceiling) => window.wrightwood.moveSurface({ sector: 1, surface: "ceiling", height: ceiling, speed: 512 }), east.ceiling);
  await page.waitForTimeout(600);
  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.sector, { timeout: 10_000 }).toBe(1);
  await page.keyboard.up("w");
  expect((await walker(page))!.x).toBeGreaterThan(512);

  // A bad command is refused with a message saying what is wrong.
  const refused = await page.evaluate(() =>
    window.wrightwood.moveSurface({ sector: 99, surface: "floor", height: 0, speed: 10 }).then(
      () => "",
      (error: Error) => error.message,
    ),
  );
  expect(refused).toContain("sector 99");
  await page.keyboard.press("Escape");
});
