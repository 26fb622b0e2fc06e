// Scripts acting on the world in the running preview, as a designer sees it: a unit the
// script spawns walks in the plan and the 3D view, a unit it removes disappears, and the
// room whose light it sets is drawn darker in 3D.

import { expect, test } from "@playwright/test";
import { openApp, twoRooms } from "./helpers";

const SCRIPT = [
  "on start {",
  "  var guard = spawn_unit(64, 200, unit 0)",
  "  move(guard, 200, 200)",
  "}",
  "on unit arrives (who) {",
  "  if who == unit 0 {",
  "    remove_unit(who)",
  "  }",
  "}",
  "on every 30 ticks {",
  "  set_light(sector 1, 24)",
  "}",
].join("\n");

const mean = (pixels: number[]) => pixels.reduce((a, b) => a + b, 0) / Math.max(1, pixels.length);

test("a script's spawned unit walks, a removed one disappears, a light it sets darkens the room in 3D", async ({ page }) => {
  await openApp(page);
  const doc = {
    ...twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", order: { kind: "move", to: { x: 200, y: 64 } } }]),
    scripts: [{ name: "world", source: SCRIPT }],
  };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
  // The east room seen from the west room's door, before anything ran.
  await page.evaluate(() => window.wrightwood.view3dLookAt({ x: 200, y: 128, z: 64 }, { x: 450, y: 128, z: 40 }));
  await page.waitForTimeout(300);
  const before = mean(await page.evaluate(() => window.wrightwood.view3dPixels(8)));
  expect(before).toBeGreaterThan(0);

  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  const preview = () => page.evaluate(() => window.wrightwood.preview());
  // The spawned unit is in the frames after the document's one, with no thing.
  await expect.poll(async () => (await preview())?.units.length, { timeout: 10_000 }).toBe(2);
  const spawned = (await preview())!.units[1];
  expect(spawned.thing).toBe(-1);
  // It walks to its goal; the document's unit arrives and the script removes it.
  await expect.poll(async () => (await preview())!.units[1].x, { timeout: 15_000 }).toBeGreaterThan(180);
  await expect.poll(async () => (await preview())!.units[0].state, { timeout: 15_000 }).toBe("gone");
  // The 3D view draws one unit: the spawned one, where the preview has it.
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().units.length)).toBe(1);
  const pose = (await page.evaluate(() => window.wrightwood.view3d().units))[0];
  expect(Math.abs(pose.x - (await preview())!.units[1].x)).toBeLessThan(24);

  // The east room is drawn at the script's light, and the picture is darker.
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().lights[1])).toBe(24);
  await page.locator("#preview-play").click(); // pause: a still picture
  await page.evaluate(() => window.wrightwood.view3dLookAt({ x: 200, y: 128, z: 64 }, { x: 450, y: 128, z: 40 }));
  await page.waitForTimeout(300);
  const after = mean(await page.evaluate(() => window.wrightwood.view3dPixels(8)));
  expect(after).toBeLessThan(before * 0.8);
  // The document is untouched: its light and its one unit.
  const saved = await page.evaluate(() => window.wrightwood.document());
  expect(saved!.sectors[1].light).toBe(160);
  expect(saved!.things.filter((t) => t.type === "unit").length).toBe(1);
});

test("units a script makes play moves are drawn as swordsmen in 3D, where their units stand", async ({ page }) => {
  await openApp(page);
  const duel = await page.evaluate(() => fetch("/levels/duel.json").then((r) => r.json()));
  const doc = {
    ...duel,
    things: [
      ...duel.things.filter((t: { type: string }) => t.type !== "unit"),
      { type: "unit", x: 200, y: 192, angle: 0 },
      { type: "unit", x: 242, y: 192, angle: 180 },
    ],
    scripts: [{ name: "duel", source: 'on start {\n  play(unit 1, "block_high")\n  play(unit 0, "slash_lr")\n}\n' }],
  };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
  await page.evaluate(() => window.wrightwood.view3dLookAt({ x: 221, y: 60, z: 60 }, { x: 221, y: 192, z: 30 }));
  const skin = async () =>
    (await page.evaluate(() => window.wrightwood.view3dPixels(4))).reduce(
      (n, _, i, p) => (i % 3 === 0 && Math.abs(p[i] - 0xc9) < 12 && Math.abs(p[i + 1] - 0xb7) < 12 && Math.abs(p[i + 2] - 0x9c) < 12 ? n + 1 : n),
      0,
    );
  expect(await skin()).toBe(0); // no figure before the preview runs
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().characters), { timeout: 10_000 }).toBe(2);
  await page.evaluate(() => window.wrightwood.view3dLookAt({ x: 221, y: 60, z: 60 }, { x: 221, y: 192, z: 30 }));
  await expect.poll(skin, { timeout: 5_000 }).toBeGreaterThan(20);
  // The swordsmen stand in for their units' cylinders.
  expect(await page.evaluate(() => window.wrightwood.view3d().units.length)).toBe(0);
});
