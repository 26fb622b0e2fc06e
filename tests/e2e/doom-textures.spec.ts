// Freedoom's textures in 3D, as a Doom mapper expects: freedoom2 MAP01 imported
// through the picker shows the game's textures (every drawn pixel a colour of the
// WAD's palette through its light tables), and in walk mode the door in front of
// the walker shows its own texture. The same level without its Freedoom source
// keeps flat colours, which those checks refuse.

import { readFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { composeTexture, PatchCache, readWadGraphics } from "../../web/src/import/graphics";
import { readWad } from "../../web/src/import/wad";
import { FREEDOOM2, importMap01, inFront, walkFrom } from "./helpers";

const wad = new Uint8Array(readFileSync(FREEDOOM2));
const graphics = readWadGraphics(readWad(wad), wad);
const rgb = (index: number) => (graphics.palette![index * 3] << 16) | (graphics.palette![index * 3 + 1] << 8) | graphics.palette![index * 3 + 2];
/** Every colour the game can draw: each palette index through each of COLORMAP's 32 light levels. */
function litColours(indices: Iterable<number>): Set<number> {
  const out = new Set<number>();
  for (const i of indices) for (let level = 0; level < 32; level++) out.add(rgb(graphics.colormap![level * 256 + i]));
  return out;
}
const everyColour = litColours(Array.from({ length: 256 }, (_, i) => i));

/** The 3D view's pixels (every `step`-th), as 0xRRGGBB. */
async function pixels(page: Page, step: number): Promise<number[]> {
  const flat = await page.evaluate((s) => window.wrightwood.view3dPixels(s), step);
  const out: number[] = [];
  for (let i = 0; i < flat.length; i += 3) out.push((flat[i] << 16) | (flat[i + 1] << 8) | flat[i + 2]);
  return out;
}
const share = (values: number[], colours: Set<number>) => values.filter((c) => colours.has(c)).length / values.length;

test("freedoom2 MAP01 shows its textures in 3D, and in walk mode the door's own texture", async ({ page }) => {
  test.setTimeout(120_000);
  const doc = await importMap01(page);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().textures.state), { timeout: 30_000 }).toBe("ready");
  // The imported WAD is kept in the browser and named by the level; the textures come from that copy.
  expect(doc.resources).toEqual([{ name: "freedoom2.wad", size: wad.length, sha256: expect.stringMatching(/^[0-9a-f]{64}$/) }]);
  expect(await page.evaluate(() => window.wrightwood.view3d().textures)).toMatchObject({ url: `idb:${doc.resources![0].sha256}`, missing: [] });
  // The orbit overview: the level's pixels (not the background) are the game's colours.
  const background = (await pixels(page, 2))[0];
  const level = (await pixels(page, 2)).filter((c) => c !== background);
  expect(level.length).toBeGreaterThan(1000);
  expect(share(level, everyColour)).toBeGreaterThan(0.95);

  // Walk to a door (as tests/e2e/doom-doors.spec.ts finds one) and face it: the middle of the view is its texture.
  const source = doc.scripts[0].source;
  const door = [...source.matchAll(/on use edge (\d+) \{\n {2}spawn door_raise\(sector (\d+)/g)]
    .map((m) => ({ edge: Number(m[1]), sector: Number(m[2]) }))
    .find((d) => Math.abs(inFront(doc, d.edge, 48).yaw) < 1e-9)!;
  const edge = doc.edges[door.edge];
  const face = edge.front?.upper ?? edge.front?.middle;
  expect(face).toBeTruthy();
  const def = graphics.textures.get(face!)!;
  const patches = new PatchCache(readWad(wad), wad, []);
  const texture = composeTexture(def, (i) => patches.get(graphics.patchNames[i]));
  const doorColours = litColours(new Set(texture.pixels));
  await walkFrom(page, inFront(doc, door.edge, 48));
  await page.waitForTimeout(300);
  const middle = async () => {
    const all = await pixels(page, 1);
    const { width, height } = await page.evaluate(() => {
      const c = document.getElementById("view3d-canvas") as HTMLCanvasElement;
      return { width: c.width, height: c.height };
    });
    const block: number[] = [];
    for (let y = Math.floor(height / 2) - 10; y < Math.floor(height / 2) + 10; y++)
      for (let x = Math.floor(width / 2) - 10; x < Math.floor(width / 2) + 10; x++) block.push(all[y * width + x]);
    return block;
  };
  expect(share(await middle(), doorColours)).toBeGreaterThan(0.9);

  // The same level with no Freedoom source and no resources has no textures: flat colours, which are not the game's.
  await page.keyboard.press("Escape");
  await page.evaluate((d) => window.wrightwood.loadDocument({ ...d, source: undefined, resources: undefined, name: "No source" }), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("No source");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().textures.state)).toBe("none");
  const flat = (await pixels(page, 2)).filter((c) => c !== background);
  expect(share(flat, everyColour)).toBeLessThan(0.3);
});
