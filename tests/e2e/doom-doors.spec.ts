// Imported Doom doors and lifts in walk mode: on freedoom2 MAP01, the walker stands in
// front of a door, presses use (Space) and the door's ceiling rises, then closes again
// after Doom's wait; walking over a lift's line lowers the lift, which comes back up.
// The importer's "doom-specials" script does it through the core's sector movers.

import { expect, test, type Page } from "@playwright/test";
import { importMap01, inFront, walkFrom } from "./helpers";

const surface = (page: Page, sector: number, which: "floor" | "ceiling") =>
  page.evaluate(([s, w]) => window.wrightwood.walkSurfaces().find((m) => m.sector === s && m.surface === w)?.height ?? null, [sector, which] as const);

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
