// The page opens the first sample; hovering shows the sector the core finds
// under the mouse, and the side panel shows its properties.

import { expect, test } from "@playwright/test";
import { getDocument, hoverAndCheck, interiorPoint, openApp, sectorBounds, waitReady } from "./helpers";

test("opens the first sample and hovering shows the sector under the mouse", async ({ page }) => {
  const errors: string[] = [];
  page.on("pageerror", (error) => errors.push(error.message));
  await openApp(page);
  const doc = await getDocument(page);
  expect(doc.name).toBe("Two rooms");
  await expect(page.locator("#sample-select")).toHaveValue("two-rooms.json");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");

  const inRoom0 = interiorPoint(doc, 0);
  const inRoom1 = interiorPoint(doc, 1);
  expect(await hoverAndCheck(page, doc, inRoom0)).toBe(0);
  expect(await hoverAndCheck(page, doc, inRoom1)).toBe(1);
  // Outside: right of room 0 and above room 1, inside the level's bounding box.
  const box0 = sectorBounds(doc, 0);
  const box1 = sectorBounds(doc, 1);
  const outside = { x: (box1.minX + box1.maxX) / 2, y: (box1.maxY + box0.maxY) / 2 };
  expect(await hoverAndCheck(page, doc, outside)).toBe(-1);
  // Back in a room after being outside.
  expect(await hoverAndCheck(page, doc, inRoom1)).toBe(1);
  await expect(page.locator('#sector-panel [data-field="sector-name"]')).toHaveText(doc.sectors[1].name!);
  await expect(page.locator('#level-panel [data-field="level-sectors"]')).toHaveText(String(doc.sectors.length));
  expect(errors).toEqual([]);
});

test("choosing the other sample loads it and hover works", async ({ page }) => {
  await openApp(page);
  await page.locator("#sample-select").selectOption({ label: "Courtyard" });
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Courtyard");
  await waitReady(page);
  const doc = await getDocument(page);
  expect(doc.sectors.length).toBeGreaterThanOrEqual(3);
  for (let s = 0; s < doc.sectors.length; s++) {
    expect(await hoverAndCheck(page, doc, interiorPoint(doc, s))).toBe(s);
  }
  // The pillar hole belongs to no sector.
  const pillar = doc.sectors[0].polygons[0].holes[0].map((i) => doc.vertices[i]);
  const centre = {
    x: pillar.reduce((sum, p) => sum + p.x, 0) / pillar.length,
    y: pillar.reduce((sum, p) => sum + p.y, 0) / pillar.length,
  };
  expect(await hoverAndCheck(page, doc, centre)).toBe(-1);
});

test("?level= opens the named sample", async ({ page }) => {
  await openApp(page, "?level=courtyard");
  expect((await getDocument(page)).name).toBe("Courtyard");
});
