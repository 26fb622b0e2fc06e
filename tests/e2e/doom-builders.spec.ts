// The builders as a user meets them: draw a door sector between two rooms,
// Make door from its properties, walk up to it and press use: it rises, as an
// imported Freedoom door does; then build stairs from a room's right-click
// menu and check their heights, and undo them in one step. Walking, Shift+A
// auto-aligns from the wall ahead.

import { expect, test, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { readFileSync } from "node:fs";
import { readWadGraphics } from "../../web/src/import/graphics";
import { readWad } from "../../web/src/import/wad";
import { click, drawPolygon, FREEDOOM2, getDocument, inFront, openApp, walkFrom } from "./helpers";

const surface = (page: Page, sector: number, which: "floor" | "ceiling") =>
  page.evaluate(([s, w]) => window.wrightwood.walkSurfaces().find((m) => m.sector === s && m.surface === w)?.height ?? null, [sector, which] as const);

/** Two rooms, floor 0 and ceiling 128, with a 16-unit gap between them for the door (x 256..272). */
function roomsApart() {
  const room = (x0: number) => ({
    polygons: [{ outer: [0, 1, 2, 3].map((i) => i + (x0 ? 4 : 0)), holes: [] }],
    floor: 0,
    ceiling: 128,
    light: 192,
    floorMaterial: "FLAT1",
    ceilingMaterial: "CEIL1",
  });
  return {
    format: "wrightwood-level",
    version: 1,
    name: "Rooms apart",
    vertices: [
      { x: 0, y: 0 },
      { x: 256, y: 0 },
      { x: 256, y: 256 },
      { x: 0, y: 256 },
      { x: 272, y: 0 },
      { x: 528, y: 0 },
      { x: 528, y: 256 },
      { x: 272, y: 256 },
    ],
    edges: [],
    sectors: [room(0), room(272)],
    things: [],
    scripts: [],
    moves: [],
  };
}

/** The floor area of a sector (its outer loops; these have no holes). */
function area(doc: LevelDocument, s: number): number {
  return doc.sectors[s].polygons.reduce((sum, p) => {
    let twice = 0;
    p.outer.forEach((v, k) => {
      const a = doc.vertices[v],
        b = doc.vertices[p.outer[(k + 1) % p.outer.length]];
      twice += a.x * b.y - b.x * a.y;
    });
    return sum + twice / 2;
  }, 0);
}

test("make door opens in walk mode; the stair builder cuts steps, one undo step", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), roomsApart());
  await expect.poll(async () => (await getDocument(page)).name).toBe("Rooms apart");

  // Draw the door between the rooms: its sides on the rooms' walls become portals.
  await drawPolygon(page, [
    { x: 256, y: 96 },
    { x: 272, y: 96 },
    { x: 272, y: 160 },
    { x: 256, y: 160 },
  ]);
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(3);
  await page.keyboard.press("s");
  await click(page, { x: 264, y: 128 });
  expect((await page.evaluate(() => window.wrightwood.selection())).sectors).toEqual([2]);

  await page.locator('[data-prop="sector-make-door"]').click();
  await expect.poll(async () => (await getDocument(page)).sectors[2].ceiling).toBe(0);
  await expect(page.locator("#status")).toContainText("Made a door of sector 2");
  const doc = await getDocument(page);
  const doorEdges = doc.edges.map((e, i) => ({ e, i })).filter(({ e }) => e.special === 1);
  expect(doorEdges).toHaveLength(2);
  for (const { e } of doorEdges) expect(e.front?.upper).toMatch(/DOOR/);
  expect(doc.scripts.map((s) => s.name)).toEqual(["doom-specials"]);

  // Walk up to its west face (the walker faces +x, the door's front faces -x) and press use.
  const west = doorEdges.find(({ e }) => doc.vertices[e.a].x === 256)!;
  const stand = inFront(doc, west.i, 32);
  expect(Math.abs(stand.yaw)).toBeLessThan(1e-9);
  await walkFrom(page, stand);
  await page.waitForTimeout(300);
  expect(await surface(page, 2, "ceiling")).toBeNull(); // nothing moved yet
  await page.keyboard.press(" ");
  // It opens to the lowest neighbouring ceiling - 4, as Doom's door does.
  await expect.poll(() => surface(page, 2, "ceiling"), { timeout: 5_000 }).toBe(124);
  await page.keyboard.press("Escape");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).not.toBe("walk");

  // Stairs in the west room from its west wall: right-click near that wall, Build stairs…
  await click(page, { x: 24, y: 128 }, { button: "right" });
  const menu = page.locator(".context-menu");
  await expect(menu).toBeVisible();
  await menu.getByRole("menuitem", { name: "Build stairs…" }).click();
  const dialog = page.locator("#stairs-dialog");
  await expect(dialog).toBeVisible();
  await expect(dialog.locator("#stairs-edge option:checked")).toContainText("west wall, 256 long");
  await dialog.locator("#stairs-steps").fill("4");
  await dialog.locator("#stairs-height").fill("8");
  await dialog.locator("#stairs-apply").click();
  await expect(dialog).toBeHidden();
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(6);
  const stairs = await getDocument(page);
  // The west room (256 × 256) in four strips 64 wide, floors 8 to 32 going east from the wall.
  const strips = stairs.sectors
    .map((s, i) => ({ i, floor: s.floor, xs: s.polygons[0].outer.map((v) => stairs.vertices[v].x) }))
    .filter((s) => Math.max(...s.xs) <= 256)
    .map((s) => ({ floor: s.floor, from: Math.min(...s.xs), to: Math.max(...s.xs), area: area(stairs, s.i) }))
    .sort((p, q) => p.from - q.from);
  expect(strips).toEqual([
    { floor: 8, from: 0, to: 64, area: 64 * 256 },
    { floor: 16, from: 64, to: 128, area: 64 * 256 },
    { floor: 24, from: 128, to: 192, area: 64 * 256 },
    { floor: 32, from: 192, to: 256, area: 64 * 256 },
  ]);
  await expect(page.locator("#status")).toContainText("Built 4 steps of 8 up");

  // One undo step gives the room back whole, the door kept.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(3);
  expect(await getDocument(page)).toEqual(doc);
});

test("walking, Shift+A auto-aligns the walls from the one ahead, in x and y", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  // One room textured from the built-in freedoom2.wad (a level from it names it in its source).
  const wall = (a: number, b: number, offsetX?: number, offsetY?: number) => ({
    a,
    b,
    flags: 0,
    special: 0,
    tag: 0,
    front: { middle: "STARTAN3", offsetX, offsetY },
  });
  await page.evaluate((d) => window.wrightwood.loadDocument(d), {
    format: "wrightwood-level",
    version: 1,
    name: "Textured room",
    source: "freedoom2.wad (a test room)",
    vertices: [
      { x: 0, y: 0 },
      { x: 256, y: 0 },
      { x: 256, y: 256 },
      { x: 0, y: 256 },
    ],
    // Records run against the loop, so each front faces the room; the south wall starts misaligned.
    edges: [wall(1, 0, 7, 3), wall(2, 1), wall(3, 2), wall(0, 3)],
    sectors: [{ polygons: [{ outer: [0, 1, 2, 3], holes: [] }], floor: 0, ceiling: 128, light: 192, floorMaterial: "FLOOR4_8", ceilingMaterial: "CEIL3_5" }],
    things: [],
    scripts: [],
    moves: [],
  });
  await expect.poll(async () => (await getDocument(page)).name).toBe("Textured room");
  const wad = new Uint8Array(readFileSync(FREEDOOM2));
  const width = readWadGraphics(readWad(wad), wad).textures.get("STARTAN3")!.width;

  // The walker faces +x: the east wall (1 → 2) is ahead; the south wall is on its right.
  await walkFrom(page, { x: 128, y: 128 });
  const status = page.locator("#status-message");
  // The 3D view's textures arrive after the level: until then Shift+A says the WAD is not loaded.
  await expect(async () => {
    await page.keyboard.press("Shift+A");
    await expect(status).toContainText("Aligned", { timeout: 1_000 });
  }).toPass({ timeout: 30_000 });
  await expect(status).toContainText("of STARTAN3 to this one");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("walk"); // Shift+A did not strafe or stop the walk
  const doc = await getDocument(page);
  // The south wall continues the east one: its x offset is the east wall's length on, modulo the width; same heights, same pegging: y 0.
  expect(doc.edges[0].front).toEqual({ middle: "STARTAN3", ...(256 % width ? { offsetX: 256 % width } : {}) });
  expect(doc.edges[1].front).toEqual({ middle: "STARTAN3" }); // the wall started from keeps its offsets
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).edges[0].front).toEqual({ middle: "STARTAN3", offsetX: 7, offsetY: 3 });
});

test("stairs from a selected edge, with the dialog's defaults", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), roomsApart());
  await expect.poll(async () => (await getDocument(page)).name).toBe("Rooms apart");
  await page.keyboard.press("l");
  await click(page, { x: 400, y: 0 }); // the east room's south wall
  expect((await page.evaluate(() => window.wrightwood.selection())).edges).toHaveLength(1);
  await page.locator('[data-prop="edge-stairs-1"]').click();
  const dialog = page.locator("#stairs-dialog");
  await expect(dialog.locator("#stairs-edge option:checked")).toContainText("south wall, 256 long");
  await dialog.locator("#stairs-apply").click();
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(5);
  const doc = await getDocument(page);
  // Doom's 16-unit steps, four of them, northward from the wall: strips 64 deep.
  const strips = doc.sectors
    .map((s) => ({ floor: s.floor, ys: s.polygons[0].outer.map((v) => doc.vertices[v].y), xs: s.polygons[0].outer.map((v) => doc.vertices[v].x) }))
    .filter((s) => Math.min(...s.xs) >= 272)
    .map((s) => ({ floor: s.floor, from: Math.min(...s.ys), to: Math.max(...s.ys) }))
    .sort((p, q) => p.from - q.from);
  expect(strips).toEqual([
    { floor: 16, from: 0, to: 64 },
    { floor: 32, from: 64, to: 128 },
    { floor: 48, from: 128, to: 192 },
    { floor: 64, from: 192, to: 256 },
  ]);
});
