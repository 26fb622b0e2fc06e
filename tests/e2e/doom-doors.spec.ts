// Imported Doom doors and lifts in walk mode: on freedoom2 MAP01, the walker stands in
// front of a door, presses use (Space) and the door's ceiling rises, then closes again
// after Doom's wait; walking over a lift's line lowers the lift, which comes back up.
// The importer's "doom-specials" script does it through the core's sector movers.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, pageOf, waitReady } from "./helpers";
import type { LevelDocument } from "../../web/src/level/types";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

const walker = (page: Page) => page.evaluate(() => window.wrightwood.walker());
const surface = (page: Page, sector: number, which: "floor" | "ceiling") =>
  page.evaluate(([s, w]) => window.wrightwood.walkSurfaces().find((m) => m.sector === s && m.surface === w)?.height ?? null, [sector, which] as const);

async function importMap01(page: Page): Promise<LevelDocument> {
  await openApp(page);
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  const picker = page.locator("#map-picker");
  await expect(picker).toBeVisible({ timeout: 20_000 });
  await picker.locator('.map-item[data-map="MAP01"]').click();
  await expect(picker).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 30_000 }).toContain("MAP01");
  await waitReady(page);
  return getDocument(page);
}

/** The point `distance` units in front of an edge (its front side), and the yaw facing the edge. */
function inFront(doc: LevelDocument, edge: number, distance: number) {
  const a = doc.vertices[doc.edges[edge].a],
    b = doc.vertices[doc.edges[edge].b];
  const length = Math.hypot(b.x - a.x, b.y - a.y);
  const nx = (b.y - a.y) / length,
    ny = -(b.x - a.x) / length;
  return { x: (a.x + b.x) / 2 + nx * distance, y: (a.y + b.y) / 2 + ny * distance, yaw: Math.atan2(-ny, -nx) };
}

/** Drops the walker at a world point (P at the mouse); it faces +x. */
async function walkFrom(page: Page, at: { x: number; y: number }): Promise<void> {
  const screen = await pageOf(page, at);
  await page.mouse.move(screen.x, screen.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect.poll(async () => (await walker(page))?.sector ?? -1).toBeGreaterThanOrEqual(0);
}

test("freedoom2 MAP01: use opens a door that closes after its wait; a lift lowers and rises", async ({ page }) => {
  test.setTimeout(120_000);
  const doc = await importMap01(page);
  expect(doc.scripts.map((s) => s.name)).toEqual(["doom-specials"]);
  const source = doc.scripts[0].source;

  // A manual door whose front faces -x: standing before it, the walker (facing +x) looks at it.
  const doors = [...source.matchAll(/on use edge (\d+) \{\n {2}spawn door_raise\(sector (\d+), (-?\d+), \w+\)/g)]
    .map((m) => ({ edge: Number(m[1]), sector: Number(m[2]), top: Number(m[3]) }))
    .filter((d) => Math.abs(inFront(doc, d.edge, 32).yaw) < 1e-9);
  expect(doors.length).toBeGreaterThan(0);
  const door = doors[0];
  const bottom = doc.sectors[door.sector].floor;
  expect(doc.sectors[door.sector].ceiling).toBe(bottom);

  await walkFrom(page, inFront(doc, door.edge, 32));
  await page.waitForTimeout(300);
  expect(await surface(page, door.sector, "ceiling")).toBeNull(); // nothing moved yet
  await page.keyboard.press(" ");
  // It opens to its top (lowest neighbouring ceiling - 4) ...
  await expect.poll(() => surface(page, door.sector, "ceiling"), { timeout: 5_000 }).toBe(door.top);
  const openedAt = Date.now();
  // ... stays open Doom's 150 tics (about 4.3 s), then closes.
  await expect.poll(() => surface(page, door.sector, "ceiling"), { timeout: 15_000, intervals: [100] }).toBeLessThan(door.top);
  expect(Date.now() - openedAt).toBeGreaterThan(3_500);
  await expect.poll(() => surface(page, door.sector, "ceiling"), { timeout: 5_000 }).toBe(bottom);
  await page.keyboard.press("Escape");

  // A walk-over lift line whose front faces -y: the walker (facing +x) strafes right over it.
  const lifts = [...source.matchAll(/on player cross edge (\d+) \{\n {2}spawn lift\(sector (\d+), (-?\d+), \w+\)/g)]
    .map((m) => ({ edge: Number(m[1]), sector: Number(m[2]), low: Number(m[3]) }))
    .filter(
      (l) =>
        Math.abs(inFront(doc, l.edge, 24).yaw + Math.PI / 2) < 1e-9 &&
        Math.hypot(
          doc.vertices[doc.edges[l.edge].a].x - doc.vertices[doc.edges[l.edge].b].x,
          doc.vertices[doc.edges[l.edge].a].y - doc.vertices[doc.edges[l.edge].b].y,
        ) >= 64,
    );
  expect(lifts.length).toBeGreaterThan(0);
  const lift = lifts[0];
  const high = doc.sectors[lift.sector].floor;
  await walkFrom(page, inFront(doc, lift.edge, 24));
  await page.keyboard.down("d");
  await expect.poll(() => surface(page, lift.sector, "floor"), { timeout: 5_000 }).not.toBeNull();
  await page.keyboard.up("d");
  await expect.poll(() => surface(page, lift.sector, "floor"), { timeout: 5_000 }).toBe(lift.low);
  // Down for Doom's 3 s, then back up to where it was.
  await expect.poll(() => surface(page, lift.sector, "floor"), { timeout: 10_000 }).toBe(high);
  await page.keyboard.press("Escape");
});
