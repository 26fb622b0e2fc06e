// Editor operations acted on as a person does, with the mouse and keyboard:
// a vertex dragged onto another merges (one undo restores), a loop drawn
// around a room makes the room an island with portals all round, a loop
// drawn across a room splits per sector, and the 3D view's fly camera moves.

import { expect, test, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { click, drawPolygon, expectedSector, getDocument, openApp, pageOf, type Pt } from "./helpers";

const room = (x0: number, y0: number, x1: number, y1: number): Pt[] => [
  { x: x0, y: y0 },
  { x: x1, y: y0 },
  { x: x1, y: y1 },
  { x: x0, y: y1 },
];

/** A level of rectangular rooms (counter-clockwise), loaded through the test API. */
async function openRooms(page: Page, rooms: Pt[][]): Promise<LevelDocument> {
  await openApp(page);
  const vertices = rooms.flat();
  let next = 0;
  const sectors = rooms.map((r) => ({
    polygons: [{ outer: r.map(() => next++), holes: [] }],
    floor: 0,
    ceiling: 128,
    light: 192,
    floorMaterial: "#5a5a5a",
    ceilingMaterial: "#303030",
  }));
  const doc = { format: "wrightwood-level", version: 1, name: "Rooms", vertices, edges: [], sectors, things: [], scripts: [], moves: [] };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.sectors.length)).toBe(rooms.length);
  // The load fits the rooms to the view; zoom out so that loops drawn around them are on the canvas too.
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  await page.mouse.move(plan.x + plan.width / 2, plan.y + plan.height / 2);
  for (let k = 0; k < 4; k++) await page.mouse.wheel(0, 300);
  const corner = await pageOf(page, { x: -160, y: 400 }),
    other = await pageOf(page, { x: 680, y: -160 });
  for (const p of [corner, other]) {
    expect(p.x).toBeGreaterThan(plan.x);
    expect(p.x).toBeLessThan(plan.x + plan.width);
    expect(p.y).toBeGreaterThan(plan.y);
    expect(p.y).toBeLessThan(plan.y + plan.height);
  }
  return getDocument(page);
}

/** Vertex pairs one sector runs a→b and another b→a (portals), from the document. */
function sharedPairs(doc: LevelDocument, s: number, t: number): number {
  const directed = (k: number) =>
    doc.sectors[k].polygons.flatMap((p) => [p.outer, ...p.holes]).flatMap((loop) => loop.map((v, i) => [v, loop[(i + 1) % loop.length]]));
  const theirs = new Set(directed(t).map(([a, b]) => `${a}>${b}`));
  return directed(s).filter(([a, b]) => theirs.has(`${b}>${a}`)).length;
}

const indexAt = (doc: LevelDocument, p: Pt) => doc.vertices.findIndex((v) => v.x === p.x && v.y === p.y);

test("a vertex dragged onto another vertex merges with it; one undo restores both", async ({ page }) => {
  const before = await openRooms(page, [room(0, 0, 256, 256), room(384, 0, 640, 256)]);
  await page.keyboard.press("v");
  const from = await pageOf(page, { x: 384, y: 0 });
  const onto = await pageOf(page, { x: 256, y: 0 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  // Released a few pixels off the target vertex: the vertex snap takes it there.
  for (let k = 1; k <= 8; k++) await page.mouse.move(from.x + ((onto.x + 3 - from.x) * k) / 8, from.y + ((onto.y - 2 - from.y) * k) / 8);
  await page.mouse.up();
  const merged = await getDocument(page);
  expect(merged.vertices).toHaveLength(7);
  expect(indexAt(merged, { x: 384, y: 0 })).toBe(-1);
  const shared = indexAt(merged, { x: 256, y: 0 });
  expect(merged.sectors[0].polygons[0].outer).toContain(shared);
  expect(merged.sectors[1].polygons[0].outer).toContain(shared);
  await page.keyboard.press("Control+z");
  expect(await getDocument(page)).toEqual(before);
});

test("a wall dragged onto a neighbour's wall becomes a portal", async ({ page }) => {
  await openRooms(page, [room(0, 0, 256, 256), room(384, 0, 640, 256)]);
  await page.keyboard.press("v");
  // Box-select the east room's west wall (both its vertices), then drag one of them onto the west room's corner.
  const a = await pageOf(page, { x: 360, y: -40 }),
    b = await pageOf(page, { x: 400, y: 300 });
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2);
  await page.mouse.move(b.x, b.y);
  await page.mouse.up();
  expect((await page.evaluate(() => window.wrightwood.selection())).vertices).toHaveLength(2);
  const from = await pageOf(page, { x: 384, y: 0 }),
    onto = await pageOf(page, { x: 256, y: 0 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(from.x + ((onto.x - from.x) * k) / 8, from.y + ((onto.y - from.y) * k) / 8);
  await page.mouse.up();
  const doc = await getDocument(page);
  expect(doc.vertices).toHaveLength(6);
  expect(sharedPairs(doc, 0, 1)).toBe(1);
});

test("a loop drawn around a room makes the room an island; its walls become portals", async ({ page }) => {
  await openRooms(page, [room(0, 0, 256, 256)]);
  await drawPolygon(page, room(-128, -128, 384, 384));
  const doc = await getDocument(page);
  expect(doc.sectors).toHaveLength(2);
  expect(doc.sectors[1].polygons[0].holes).toHaveLength(1);
  expect(sharedPairs(doc, 1, 0)).toBe(4);
  expect(expectedSector(doc, -64, 128)).toBe(1);
  expect(expectedSector(doc, 128, 128)).toBe(0);
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).sectors).toHaveLength(1);
});

test("a loop drawn across a room is split per sector", async ({ page }) => {
  await openRooms(page, [room(0, 0, 256, 256)]);
  await drawPolygon(page, room(128, 128, 384, 384));
  const doc = await getDocument(page);
  expect(doc.sectors).toHaveLength(3);
  const inside = expectedSector(doc, 192, 192),
    outside = expectedSector(doc, 320, 320);
  expect(expectedSector(doc, 64, 64)).toBe(0);
  expect(new Set([0, inside, outside]).size).toBe(3);
  expect(sharedPairs(doc, 0, inside)).toBe(2);
  expect(sharedPairs(doc, inside, outside)).toBe(2);
});

test("Ctrl+R rotates and scales the selection by typed amounts; each is one undo step", async ({ page }) => {
  await openRooms(page, [room(0, 0, 256, 128)]);
  await page.keyboard.press("s");
  await click(page, { x: 128, y: 64 });
  expect((await page.evaluate(() => window.wrightwood.selection())).sectors).toEqual([0]);
  await page.keyboard.press("Control+r");
  await expect(page.locator("#transform-angle")).toBeVisible();
  await page.locator("#transform-angle").fill("90");
  await page.locator("#transform-scale").fill("0.5");
  await page.locator("#transform-apply").click();
  await expect(page.locator("#transform-angle")).toBeHidden();
  const doc = await getDocument(page);
  // 256 × 128 about (128, 64), turned a quarter and halved: 64 wide, 128 tall.
  expect(doc.vertices.map((v) => `${v.x},${v.y}`).sort()).toEqual(["96,0", "96,128", "160,0", "160,128"].sort());
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).vertices.map((v) => `${v.x},${v.y}`).sort()).toEqual(["0,0", "0,128", "256,0", "256,128"]);
});

test("the 3D view's fly mode (F) moves the camera with WASD and still picks surfaces", async ({ page }) => {
  await openApp(page);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().lastBuildMs)).toBeGreaterThanOrEqual(0);
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  const floor = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.55 };
  await page.mouse.click(floor.x, floor.y); // focuses the view (and picks the floor)
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(1);
  await page.keyboard.press("Escape");
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(0);

  const start = (await page.evaluate(() => window.wrightwood.view3d().camera))!;
  await page.keyboard.press("f");
  expect(await page.evaluate(() => window.wrightwood.view3d().cameraMode)).toBe("fly");
  const took = (await page.evaluate(() => window.wrightwood.view3d().camera))!;
  expect(Math.hypot(took.x - start.x, took.y - start.y, took.z - start.z)).toBeLessThan(1);
  // The fly camera starts where the orbit camera was: the same click picks the same floor.
  await page.mouse.click(floor.x, floor.y);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(1);

  const mode = await page.evaluate(() => window.wrightwood.mode());
  await page.keyboard.down("w");
  await page.waitForTimeout(400);
  await page.keyboard.up("w");
  const forward = (await page.evaluate(() => window.wrightwood.view3d().camera))!;
  expect(Math.hypot(forward.x - took.x, forward.y - took.y, forward.z - took.z)).toBeGreaterThan(50);
  await page.keyboard.down("d"); // D strafes; it must not reach the editor (D is its draw mode)
  await page.waitForTimeout(300);
  await page.keyboard.up("d");
  const strafed = (await page.evaluate(() => window.wrightwood.view3d().camera))!;
  expect(Math.hypot(strafed.x - forward.x, strafed.y - forward.y)).toBeGreaterThan(30);
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe(mode);
  await page.keyboard.press("f");
  expect(await page.evaluate(() => window.wrightwood.view3d().cameraMode)).toBe("orbit");
});
