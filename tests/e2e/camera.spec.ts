// Pan and zoom with the mouse: the world point under the cursor stays under it
// when zooming, and follows the pointer when dragging.

import { expect, test, type Page } from "@playwright/test";
import { openApp, pageOf, worldAt, type Pt } from "./helpers";

async function screenOf(page: Page, p: Pt): Promise<Pt> {
  return page.evaluate(([x, y]) => window.wrightwood.worldToScreen(x, y), [p.x, p.y] as const);
}

async function expectUnder(page: Page, world: Pt, screen: Pt): Promise<void> {
  await expect
    .poll(async () => {
      const s = await screenOf(page, world);
      return Math.hypot(s.x - screen.x, s.y - screen.y);
    })
    .toBeLessThan(0.01);
}

test("wheel zoom keeps the point under the cursor; drags pan; F fits", async ({ page }) => {
  await openApp(page);
  const box = (await page.locator("#plan-canvas").boundingBox())!;
  const cursor = { x: Math.round(box.x + box.width * 0.3), y: Math.round(box.y + box.height * 0.6) };
  const anchor = await worldAt(page, cursor);
  const origin = { x: 0, y: 0 };
  const reference = { x: 100, y: 0 };
  const spanBefore = (await screenOf(page, reference)).x - (await screenOf(page, origin)).x;
  const fitted = await screenOf(page, origin);

  await page.mouse.move(cursor.x, cursor.y);
  await page.mouse.wheel(0, -300);
  await expectUnder(page, anchor, cursor);
  const spanZoomedIn = (await screenOf(page, reference)).x - (await screenOf(page, origin)).x;
  expect(spanZoomedIn).toBeGreaterThan(spanBefore * 1.2);

  await page.mouse.wheel(0, 600);
  await expectUnder(page, anchor, cursor);
  const spanZoomedOut = (await screenOf(page, reference)).x - (await screenOf(page, origin)).x;
  expect(spanZoomedOut).toBeLessThan(spanBefore);
  // y axis points up on screen: a larger world y is higher on the page.
  expect((await screenOf(page, { x: 0, y: 100 })).y).toBeLessThan((await screenOf(page, origin)).y);

  // Right-button drag pans: the anchor follows the pointer.
  await page.mouse.down({ button: "right" });
  await page.mouse.move(cursor.x + 120, cursor.y - 40, { steps: 6 });
  await page.mouse.up({ button: "right" });
  await expectUnder(page, anchor, { x: cursor.x + 120, y: cursor.y - 40 });

  // Middle-button drag pans back.
  await page.mouse.move(cursor.x + 120, cursor.y - 40);
  await page.mouse.down({ button: "middle" });
  await page.mouse.move(cursor.x, cursor.y, { steps: 6 });
  await page.mouse.up({ button: "middle" });
  await expectUnder(page, anchor, cursor);

  // Space + left drag pans, even over a sector.
  const doc = (await page.evaluate(() => window.wrightwood.document()))!;
  const v = doc.vertices[doc.sectors[0].polygons[0].outer[0]];
  const start = await pageOf(page, { x: v.x + 40, y: v.y + 40 });
  const startWorld = await worldAt(page, start);
  await page.mouse.move(start.x, start.y);
  await page.keyboard.down("Space");
  await page.mouse.down();
  await page.mouse.move(start.x - 50, start.y + 30, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up("Space");
  await expectUnder(page, startWorld, { x: start.x - 50, y: start.y + 30 });

  // A drag from empty space pans too (with the right button: a left drag there box-selects).
  const empty = { x: Math.round(box.x + 6), y: Math.round(box.y + 6) };
  const emptyWorld = await worldAt(page, empty);
  await page.mouse.move(empty.x, empty.y);
  await expect.poll(() => page.evaluate(() => window.wrightwood.hoveredSector())).toBe(-1);
  await page.mouse.down({ button: "right" });
  await page.mouse.move(empty.x + 70, empty.y + 50, { steps: 5 });
  await page.mouse.up({ button: "right" });
  await expectUnder(page, emptyWorld, { x: empty.x + 70, y: empty.y + 50 });

  // F fits the level again: back to the view after loading.
  await page.keyboard.press("f");
  await expectUnder(page, origin, fitted);
  // The Fit button does the same after a zoom.
  await page.mouse.move(cursor.x, cursor.y);
  await page.mouse.wheel(0, -300);
  await page.locator("#fit-button").click();
  await expectUnder(page, origin, fitted);
});
