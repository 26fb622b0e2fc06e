// Things in the 3D view as Doom draws them: in walk mode an imp standing in
// front of the walker fills the middle of the view with its sprite's colours
// (the IWAD's TROOA1 through COLORMAP's light levels); the same room without
// the imp does not show them there.

import { readFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { decodePicture, readWadGraphics } from "../../web/src/import/graphics";
import { readWad } from "../../web/src/import/wad";
import { createRoomLevel } from "../../web/src/level/create";
import type { LevelDocument } from "../../web/src/level/types";
import { FREEDOOM2, openApp, walkFrom } from "./helpers";

const wad = new Uint8Array(readFileSync(FREEDOOM2));
const graphics = readWadGraphics(readWad(wad), wad);
const lump = readWad(wad).lumps.find((l) => l.name === "TROOA1")!;
const imp = decodePicture(wad.subarray(lump.offset, lump.offset + lump.size), "TROOA1");
const impColours = new Set<number>();
for (let i = 0; i < imp.pixels.length; i++) {
  if (!imp.opaque[i]) continue;
  for (let level = 0; level < 32; level++) {
    const index = graphics.colormap![level * 256 + imp.pixels[i]];
    impColours.add((graphics.palette![index * 3] << 16) | (graphics.palette![index * 3 + 1] << 8) | graphics.palette![index * 3 + 2]);
  }
}

/** The share of the 3D view's middle 20 × 20 pixels that are the imp's colours. */
async function impShare(page: Page): Promise<number> {
  const flat = await page.evaluate(() => window.wrightwood.view3dPixels(1));
  const { width, height } = await page.evaluate(() => {
    const c = document.getElementById("view3d-canvas") as HTMLCanvasElement;
    return { width: c.width, height: c.height };
  });
  let hits = 0;
  for (let y = Math.floor(height / 2) - 10; y < Math.floor(height / 2) + 10; y++)
    for (let x = Math.floor(width / 2) - 10; x < Math.floor(width / 2) + 10; x++) {
      const o = 3 * (y * width + x);
      if (impColours.has((flat[o] << 16) | (flat[o + 1] << 8) | flat[o + 2])) hits++;
    }
  return hits / 400;
}

async function walkBefore(page: Page, doc: LevelDocument): Promise<number> {
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe(doc.name);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().textures.state), { timeout: 30_000 }).toBe("ready");
  await walkFrom(page, { x: 24, y: 128 });
  await page.waitForTimeout(300);
  const share = await impShare(page);
  await page.keyboard.press("Escape");
  await page.keyboard.press("3");
  return share;
}

test("an imp in front of the walker is drawn as its sprite", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  // A Freedoom level (its source names the IWAD, so the textures and sprites load) with an imp 120 units ahead.
  const room = { ...createRoomLevel(), source: "freedoom2.wad MAP01" };
  const withImp = { ...room, name: "Imp", things: [...room.things, { x: 144, y: 128, angle: 180, type: "doom:3001" }] };
  expect(await walkBefore(page, withImp)).toBeGreaterThan(0.6);
  expect(await walkBefore(page, { ...room, name: "No imp" })).toBeLessThan(0.2);
});
