// Walk mode: drop a player at the mouse and walk from one room into the other.
// The player is a body stepped on the engine's tick; an edit made while walking
// (the next room's floor raised out of step height, then lowered) applies at once.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, pageOf, twoRooms } from "./helpers";

const walker = (page: Page) => page.evaluate(() => window.wrightwood.walker());

async function setFloor(page: Page, floor: number): Promise<void> {
  const input = page.locator('[data-prop="sector-floor"]');
  await input.fill(String(floor));
  await input.press("Enter");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

test("walk from the west room into the east room; edits apply while walking", async ({ page }) => {
  await openApp(page); // the first sample: two rooms joined by a portal at x = 512
  // Cross-origin isolated (the server's headers): walk mode reads the engine's walk mirror each frame.
  expect(await page.evaluate(() => window.crossOriginIsolated)).toBe(true);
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

// The player is a body in the preview's world: units and the player meet on the same tick.

const HARD_RADII = 16 + 16; // a default unit's hard radius + the player's radius

async function openUnits(page: Page, things: unknown[]): Promise<void> {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms(things));
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
  await page.locator("#preview-start").click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.preview()?.units.length)).toBe(things.length);
}

async function dropWalker(page: Page, at: { x: number; y: number }): Promise<void> {
  // Not rounded to whole pixels (pageOf): the walker lands where it is asked to, to a fraction of a unit.
  const point = await page.evaluate(([x, y]) => window.wrightwood.worldToScreen(x, y), [at.x, at.y] as const);
  await page.mouse.move(point.x, point.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect.poll(async () => (await walker(page))?.sector).toBe(0);
}

/** The unit and the walker as the page has them now (both from the engine's last batch of ticks). */
const both = (page: Page) =>
  page.evaluate(() => {
    const preview = window.wrightwood.preview();
    return { unit: preview?.units[0] ?? null, walker: window.wrightwood.walker(), playing: preview?.playing ?? false };
  });

test("a unit ordered through the doorway where the player stands goes round it; the player is not pushed", async ({ page }) => {
  const goal = { x: 460, y: 200 };
  await openUnits(page, [{ x: 64, y: 128, angle: 0, type: "unit", unit: { maxSpeed: 120 }, order: { kind: "move", to: goal } }]);
  // The player stands in the doorway (the portal x = 256), on the unit's straight path to the goal
  // (64, 128) → (460, 200), which passes (250, 162).
  await dropWalker(page, { x: 250, y: 162 });
  const standing = (await walker(page))!;
  await expect.poll(async () => (await both(page)).playing).toBe(true); // walking runs the world

  let closest = Infinity;
  let state = "";
  const deadline = Date.now() + 25_000;
  while (Date.now() < deadline) {
    const { unit, walker: w } = await both(page);
    closest = Math.min(closest, Math.hypot(unit!.x - w!.x, unit!.y - w!.y));
    state = unit!.state;
    if (state === "ReachedGoal") break;
    await page.waitForTimeout(30);
  }
  expect(state).toBe("ReachedGoal");
  const end = (await both(page))!;
  expect(Math.hypot(end.unit!.x - goal.x, end.unit!.y - goal.y)).toBeLessThanOrEqual(8);
  // It never went through the player, and the player stayed where it stood.
  expect(closest).toBeGreaterThanOrEqual(HARD_RADII - 1);
  expect(Math.hypot(end.walker!.x - standing.x, end.walker!.y - standing.y)).toBeLessThan(1);
});

test("the player walking into a holding unit is stopped by it, and the unit holds its ground", async ({ page }) => {
  const holder = { x: 200, y: 128 };
  await openUnits(page, [{ ...holder, angle: 0, type: "unit", order: { kind: "hold" } }]);
  await dropWalker(page, { x: 80, y: 128 }); // facing east, the unit straight ahead
  // Bodies meet as circles: a walker even a fraction of a unit off the unit's line slides
  // round it, so the drop must be on the line (the mouse at a fraction of a pixel).
  expect(Math.abs((await walker(page))!.y - holder.y)).toBeLessThan(0.01);
  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.x, { timeout: 10_000 }).toBeGreaterThan(140);
  await page.waitForTimeout(1000); // walking on into the unit for a second
  const pushing = await both(page);
  await page.keyboard.up("w");
  expect(pushing.walker!.x).toBeLessThanOrEqual(holder.x - HARD_RADII + 1);
  expect(Math.hypot(pushing.walker!.x - holder.x, pushing.walker!.y - holder.y)).toBeGreaterThanOrEqual(HARD_RADII - 1);
  expect(Math.hypot(pushing.unit!.x - holder.x, pushing.unit!.y - holder.y)).toBeLessThan(1);
  expect(pushing.unit!.state).toBe("Holding");
});
