// Walk mode in the plan: the walker is drawn where it stands, the status line
// names each sector it walks into (by name), and opening the split view
// centres the level in the narrower plan.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, pageOf, planColoursNear, type Pt } from "./helpers";

const walker = (page: Page) => page.evaluate(() => window.wrightwood.walker());

/** Whether the plan canvas shows the walker's colour (#ffd84d) within 3 px of a world point. */
async function walkerDrawnAt(page: Page, p: Pt): Promise<boolean> {
  const { walker } = await planColoursNear(page, p, 3, { walker: { min: [231, 191, 0], max: [255, 234, 119] } });
  return walker > 0;
}

test("the walker is drawn in the plan and the status names each sector it walks into", async ({ page }) => {
  await openApp(page); // Two rooms: "West room" and "East room", a portal at x = 512
  const doc = await getDocument(page);
  expect(doc.sectors.map((s) => s.name)).toEqual(["West room", "East room"]);

  // Pan the level off-centre first (a right drag), as a user exploring it would.
  const middle = await pageOf(page, { x: 512, y: 256 });
  await page.mouse.move(middle.x, middle.y);
  await page.mouse.down({ button: "right" });
  await page.mouse.move(middle.x + 160, middle.y + 60, { steps: 4 });
  await page.mouse.up({ button: "right" });
  const west = await pageOf(page, { x: 256, y: 256 });
  await page.mouse.move(west.x, west.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect(page.locator("#status-message")).toHaveText("Walking in West room (sector 0). Esc stops.");

  // The split view opened: the level is centred in the narrower plan.
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  const xs = doc.vertices.map((v) => v.x),
    ys = doc.vertices.map((v) => v.y);
  await expect
    .poll(async () => {
      const centre = await pageOf(page, { x: (Math.min(...xs) + Math.max(...xs)) / 2, y: (Math.min(...ys) + Math.max(...ys)) / 2 });
      return Math.abs(centre.x - (plan.x + plan.width / 2)) + Math.abs(centre.y - (plan.y + plan.height / 2));
    })
    .toBeLessThan(4);

  const start = (await walker(page))!;
  await expect.poll(() => walkerDrawnAt(page, start)).toBe(true);

  await page.keyboard.down("w");
  await expect.poll(async () => (await walker(page))!.sector, { timeout: 10_000 }).toBe(1);
  await page.keyboard.up("w");
  await expect(page.locator("#status-message")).toHaveText("Walking in East room (sector 1). Esc stops.");
  const now = (await walker(page))!;
  expect(now.x).toBeGreaterThan(512);
  // The marker moved with it: drawn where the walker is, no longer where it started.
  await expect.poll(() => walkerDrawnAt(page, now)).toBe(true);
  expect(await walkerDrawnAt(page, start)).toBe(false);

  await page.keyboard.press("Escape");
  await expect.poll(() => walkerDrawnAt(page, now)).toBe(false);
});
