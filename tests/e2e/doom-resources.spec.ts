// A PWAD as mappers make them: one map, one new flat, no palette and no wall
// textures of its own. Dropped on the page it is layered over the Freedoom IWAD
// its map is for, so its walls show the IWAD's textures and its floor its own
// flat; the panel's texture buttons show their pictures; and the Kept WADs
// dialog removes it from the browser, after which the level still opens with
// the IWAD's textures, the floor whose flat is gone is a magenta checker, and
// the banner and status line name what is missing.

import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";
import { expect, test } from "@playwright/test";
import { writeWad } from "../../web/src/doom/wadFile";
import { mapLumps } from "../../web/src/import/testWad";
import { click, FREEDOOM2, getDocument, openApp, waitReady } from "./helpers";

const RED = 176; // a red in Doom's palette: the PWAD's own flat is one colour

/** MAP05 of a PWAD: one 256-square room with STARTAN3 walls (the IWAD's) on the PWAD's own flat, MYRED. */
function pwad(): Uint8Array {
  const wall = { sector: 0, middle: "STARTAN3" };
  const map = mapLumps("MAP05", {
    vertices: [
      [0, 0],
      [0, 256],
      [256, 256],
      [256, 0],
    ],
    lines: [0, 1, 2, 3].map((v) => ({ v1: v, v2: (v + 1) % 4, front: wall })),
    sectors: [{ floor: 0, ceiling: 128, floorFlat: "MYRED", ceilingFlat: "CEIL3_5" }],
    things: [{ x: 128, y: 128, angle: 90, type: 1 }],
  });
  return writeWad([
    ...map,
    { name: "FF_START", data: new Uint8Array(0) },
    { name: "MYRED", data: new Uint8Array(64 * 64).fill(RED) },
    { name: "FF_END", data: new Uint8Array(0) },
  ]);
}

test("a PWAD is layered over its IWAD, its buttons show pictures, and the kept copy can be removed", async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  const bytes = pwad();
  const sha = (b: Uint8Array) => createHash("sha256").update(b).digest("hex");
  const iwad = new Uint8Array(readFileSync(FREEDOOM2));
  await page.locator("#file-input").setInputFiles({ name: "mine.wad", mimeType: "application/octet-stream", buffer: Buffer.from(bytes) });
  const picker = page.locator("#map-picker");
  await expect(picker).toBeVisible({ timeout: 20_000 });
  await picker.locator('.map-item[data-map="MAP05"]').click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 30_000 }).toBe("mine.wad MAP05");
  await waitReady(page);
  const doc = await getDocument(page);
  // The level names the IWAD under the PWAD, base first, each by what identifies the file.
  expect(doc.resources).toEqual([
    { name: "freedoom2.wad", size: iwad.length, sha256: sha(iwad) },
    { name: "mine.wad", size: bytes.length, sha256: sha(bytes) },
  ]);

  // The wall's properties: the texture button carries the texture's picture.
  await page.keyboard.press("l");
  await click(page, { x: 128, y: 256 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().edges.length)).toBe(1);
  const button = page.locator('[data-prop="edge-front-middle-pick"]');
  await expect(button).toContainText("STARTAN3");
  await expect(button.locator('[data-thumb="STARTAN3"]')).toBeVisible({ timeout: 20_000 });
  await page.keyboard.press("s");
  await click(page, { x: 128, y: 128 });
  await expect(page.locator('[data-prop="sector-floorMaterial-pick"] [data-thumb="MYRED"]')).toBeVisible({ timeout: 20_000 });
  await expect(page.locator('[data-prop="sector-ceilingMaterial-pick"] [data-thumb="CEIL3_5"]')).toBeVisible();

  // A click beside the room clears the selection (a selected floor is drawn tinted).
  await click(page, { x: 262, y: 128 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(0);

  // In 3D, every material is found: the walls and ceiling in the IWAD, the floor in the PWAD.
  await page.keyboard.press("3");
  await expect
    .poll(() => page.evaluate(() => window.wrightwood.view3d().textures), { timeout: 30_000 })
    .toMatchObject({ state: "ready", url: `/resources/freedoom2.wad|idb:${sha(bytes)}`, missing: [] });
  const textured = await page.evaluate(() => window.wrightwood.view3d().textures);
  expect(textured.state === "ready" && textured.tiles).toBeGreaterThanOrEqual(3);

  // Kept WADs: the PWAD is listed as used by this level; Remove forgets it.
  await page.locator("#kept-wads").click();
  const dialog = page.locator("#kept-wads-dialog");
  const entry = dialog.locator(`.kept-wad[data-sha256="${sha(bytes)}"]`);
  await expect(entry).toContainText("mine.wad");
  await expect(entry).toContainText("used by this level");
  await entry.locator(".kept-wad-remove").click();
  await expect(entry).toHaveCount(0);
  await page.keyboard.press("Escape");
  await expect(dialog).toHaveCount(0);
  expect(await page.evaluate(() => window.wrightwood.keptResources())).not.toContain(sha(bytes));
  // The level keeps the IWAD's textures, its floor flat is missing, and the banner says which file to drop.
  await expect(page.locator("#banner")).toContainText("mine.wad");
  await expect
    .poll(() => page.evaluate(() => window.wrightwood.view3d().textures), { timeout: 30_000 })
    .toMatchObject({ state: "ready", url: "/resources/freedoom2.wad", missing: ["MYRED"] });
  // The floor whose flat is gone is marked, and the status line names the flat.
  await expect(page.locator("#status-message")).toContainText("MYRED");
  await expect(page.locator("#status-message")).toContainText("magenta checker");
  const magenta = async () => {
    const rgb = await page.evaluate(() => window.wrightwood.view3dPixels(2));
    let n = 0;
    for (let i = 0; i < rgb.length; i += 3) if (rgb[i] === 255 && rgb[i + 1] === 0 && rgb[i + 2] === 255) n++;
    return n;
  };
  await expect.poll(magenta).toBeGreaterThan(200);

  // Reloaded, the copy is still gone.
  await page.reload();
  await waitReady(page);
  expect(await page.evaluate(() => window.wrightwood.keptResources())).not.toContain(sha(bytes));
});
