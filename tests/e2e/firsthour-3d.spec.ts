// The 3D view the way the plan shows the level: its default camera looks
// from the south (north up, west on the left), so the platform on the left
// of the plan is on the left in 3D; the plan's selection is highlighted in
// 3D; in full-screen 3D the properties panel stays beside it.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp } from "./helpers";

/** A hall with two raised platforms, the west one (sector 1) and the east one (sector 2). */
function platforms() {
  const rect = (x0: number, y0: number, x1: number, y1: number) => [
    { x: x0, y: y0 },
    { x: x1, y: y0 },
    { x: x1, y: y1 },
    { x: x0, y: y1 },
  ];
  const vertices = [...rect(0, 0, 768, 768), ...rect(64, 64, 320, 704), ...rect(448, 64, 704, 704)];
  const sector = (outer: number[], holes: number[][], floor: number, floorMaterial: string) => ({
    polygons: [{ outer, holes }],
    floor,
    ceiling: 256,
    light: 192,
    floorMaterial,
    ceilingMaterial: "#303030",
  });
  return {
    format: "wrightwood-level",
    version: 1,
    name: "Platforms",
    vertices,
    edges: [],
    sectors: [
      sector(
        [0, 1, 2, 3],
        [
          [4, 7, 6, 5],
          [8, 11, 10, 9],
        ],
        0,
        "#5a5a5a",
      ),
      sector([4, 5, 6, 7], [], 48, "#a05050"),
      sector([8, 9, 10, 11], [], 48, "#5050a0"),
    ],
    things: [],
    scripts: [],
    moves: [],
  };
}

async function openPlatforms(page: Page): Promise<void> {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), platforms());
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Platforms");
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().drawCalls)).toBeGreaterThan(0);
}

test("the default 3D camera looks from the south: the left platform of the plan is on the left in 3D", async ({ page }) => {
  await openPlatforms(page);
  const camera = (await page.evaluate(() => window.wrightwood.view3d().camera))!;
  expect(camera.y).toBeLessThan(384);
  expect(Math.abs(camera.x - 384)).toBeLessThan(1);

  // The platform left of the plan's centre is sector 1, by the document.
  const doc = await getDocument(page);
  expect(Math.max(...doc.sectors[1].polygons[0].outer.map((v) => doc.vertices[v].x))).toBeLessThan(384);

  // A click on the left part of the 3D view picks it.
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.27, box.y + box.height * 0.5);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
  await expect(page.locator("#status-message")).toHaveText("Selected sector 1 in the 3D view.");
  await page.mouse.click(box.x + box.width * 0.73, box.y + box.height * 0.5);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([2]);
});

test("the plan's selection is highlighted in 3D, and full-screen 3D keeps the properties panel", async ({ page }) => {
  await openPlatforms(page);
  await click(page, { x: 192, y: 384 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().highlighted)).toEqual([1]);
  await click(page, { x: 576, y: 384 }, { shift: true });
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().highlighted)).toEqual([1, 2]);
  await page.keyboard.press("v");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().highlighted)).toEqual([]);
  await page.keyboard.press("s");

  await page.locator("#view3d-full").click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().full)).toBe(true);
  // Click a platform in full-screen 3D: its properties are there to edit, not under the 3D view.
  // The wider full-screen view shows the west platform's middle at about 36% of its width.
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.36, box.y + box.height * 0.5);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
  const floor = page.locator('[data-prop="sector-floor"]');
  await expect(floor).toBeVisible();
  const field = (await floor.boundingBox())!;
  const topmost = await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.closest("#side-panel") !== null, [field.x + 5, field.y + 5] as const);
  expect(topmost).toBe(true);
  await floor.fill("64");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await getDocument(page)).sectors[1].floor).toBe(64);
});
