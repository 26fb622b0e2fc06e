// Drawing as a Doom Builder mapper expects: choosing a shape does not change
// the mode; a rectangle shows its outline and size while dragged; a polygon
// shows the length and angle of the side being drawn; a new sector drawn
// against a room takes that room's heights, light and materials.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, moveTo, openApp, pageOf, planColoursNear, twoRooms, type Pt } from "./helpers";

/** Whether the plan canvas shows the draw colour (#7cf0a8) within 3 px of a world point. */
async function drawColourNear(page: Page, p: Pt): Promise<boolean> {
  const { draw } = await planColoursNear(page, p, 3, { draw: { min: [0, 201, 131], max: [169, 255, 199] } });
  return draw > 0;
}

test("a rectangle drawn against a room shows its outline while dragged and takes the room's heights, light and materials", async ({ page }) => {
  await openApp(page);
  const doc = twoRooms();
  Object.assign(doc.sectors[1], { floor: 16, ceiling: 112, light: 200, floorMaterial: "NUKAGE1", ceilingMaterial: "F_SKY1" });
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
  // Zoom out so the room above the east room is on the canvas.
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  await page.mouse.move(plan.x + plan.width / 2, plan.y + plan.height / 2);
  await page.mouse.wheel(0, 300);

  await page.locator("#draw-shape").selectOption("rectangle");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
  await expect(page.locator("#status-message")).toContainText("press D");
  await page.keyboard.press("d");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("draw");

  // From the east room's north wall up and right: (384, 256) to (480, 352).
  const from = await pageOf(page, { x: 384, y: 256 });
  const to = await pageOf(page, { x: 480, y: 352 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 5 });
  const overlay = await page.evaluate(() => window.wrightwood.toolOverlay());
  expect(overlay.outline).toEqual([
    { x: 384, y: 256 },
    { x: 480, y: 256 },
    { x: 480, y: 352 },
    { x: 384, y: 352 },
  ]);
  expect(overlay.labels?.map((l) => l.text)).toEqual(["96 × 96"]);
  // The outline is on the canvas: the middle of its east and north sides, far from the drag's diagonal.
  await expect.poll(() => drawColourNear(page, { x: 480, y: 304 })).toBe(true);
  await expect.poll(() => drawColourNear(page, { x: 432, y: 352 })).toBe(true);
  await page.mouse.up();

  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(3);
  const drawn = (await getDocument(page)).sectors[2];
  expect([drawn.floor, drawn.ceiling, drawn.light, drawn.floorMaterial, drawn.ceilingMaterial]).toEqual([16, 112, 200, "NUKAGE1", "F_SKY1"]);

  // A polygon's side shows its length and angle while drawn.
  await page.locator("#draw-shape").selectOption("polygon");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("draw");
  const start = await pageOf(page, { x: 0, y: 320 });
  await page.mouse.click(start.x, start.y);
  await moveTo(page, { x: 128, y: 320 });
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.toolOverlay())).labels?.map((l) => l.text)).toEqual(["128 · 0°"]);
  await moveTo(page, { x: 0, y: 288 });
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.toolOverlay())).labels?.map((l) => l.text)).toEqual(["32 · 270°"]);
  await page.keyboard.press("Escape");
});

test("a sector drawn in the open takes the defaults", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms());
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  await page.mouse.move(plan.x + plan.width / 2, plan.y + plan.height / 2);
  await page.mouse.wheel(0, 300);
  await page.locator("#draw-shape").selectOption("rectangle");
  await page.keyboard.press("d");
  const from = await pageOf(page, { x: 64, y: 320 });
  const to = await pageOf(page, { x: 192, y: 416 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(3);
  const drawn = (await getDocument(page)).sectors[2];
  expect([drawn.floor, drawn.ceiling, drawn.light]).toEqual([0, 128, 192]);
});
