// Texture editing on freedoom2 MAP01, as a Doom Builder mapper works: point at a
// wall in 3D, Enter opens the texture browser (thumbnails drawn as they come
// into view), pick another texture; Ctrl+drag the wall to move its offsets (one
// undo step: Ctrl+Z puts them back and keeps the new texture); Shift+Left nudges
// them, Ctrl+Shift+C copies them, the right-click menu's auto-align gives the
// wall on the right the offset that continues the texture; the properties
// panel's texture button opens the same browser and Escape gives the button
// the keyboard back; save as WAD and import the download: the side has the new
// texture. The dropped WAD was kept in the browser: after a reload the level's
// textures come from that copy. A level naming a WAD the viewer lacks says
// which one and still opens; dropping that WAD then keeps it and the level's
// textures come from it.

import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { writeWad } from "../../web/src/doom/wadFile";
import { importMap } from "../../web/src/import/index";
import { readWadGraphics } from "../../web/src/import/graphics";
import { readWad } from "../../web/src/import/wad";
import type { LevelDocument } from "../../web/src/level/types";
import { FREEDOOM2, getDocument, importMap01, pointInSector, waitReady } from "./helpers";

interface Wall {
  edge: number;
  /** The loop edge facing the room (the sector on its left): the record's b → a, so the front side. */
  from: number;
  to: number;
  sector: number;
  length: number;
  eye: { x: number; y: number; z: number };
  target: { x: number; y: number; z: number };
  /** The one-sided wall on its right seen from the room (its left end is this wall's right end), with another middle texture. */
  right?: { edge: number; texture: string };
}

/** One-sided walls with a middle texture, at least 128 long, with a point 160 units in front inside their room. */
function candidateWalls(doc: LevelDocument): Wall[] {
  const out: Wall[] = [];
  doc.edges.forEach((edge, i) => {
    if (!edge.front?.middle || edge.back) return;
    const [from, to] = [edge.b, edge.a];
    const sector = doc.sectors.findIndex((s) =>
      s.polygons.some((p) => [p.outer, ...p.holes].some((loop) => loop.some((v, k) => v === from && loop[(k + 1) % loop.length] === to))),
    );
    if (sector < 0) return;
    const a = doc.vertices[from],
      b = doc.vertices[to];
    const length = Math.hypot(b.x - a.x, b.y - a.y);
    const { floor, ceiling } = doc.sectors[sector];
    if (length < 128 || ceiling - floor < 96) return;
    // The room is on the left of from → to.
    const nx = -(b.y - a.y) / length,
      ny = (b.x - a.x) / length;
    const mid = { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
    const eye = { x: mid.x + nx * 160, y: mid.y + ny * 160, z: floor + 48 };
    if (!pointInSector(doc, sector, eye.x, eye.y)) return;
    const r = doc.edges.findIndex((e) => e.a === from && e.front?.middle && !e.back && e.front.middle !== edge.front!.middle);
    const right = r >= 0 ? { edge: r, texture: doc.edges[r].front!.middle! } : undefined;
    out.push({ edge: i, from, to, sector, length, eye, target: { x: mid.x, y: mid.y, z: floor + 48 }, right });
  });
  // Walls with a neighbour of another texture first: auto-align is tried on them.
  return out.sort((x, y) => Number(!x.right) - Number(!y.right));
}

async function canvasCentre(page: Page): Promise<{ x: number; y: number }> {
  const box = (await page.locator("#view3d-canvas").boundingBox())!;
  return { x: Math.round(box.x + box.width / 2), y: Math.round(box.y + box.height / 2) };
}

const frontOf = async (page: Page, edge: number) => (await getDocument(page)).edges[edge].front ?? {};

const graphics = (() => {
  const bytes = new Uint8Array(readFileSync(FREEDOOM2));
  return readWadGraphics(readWad(bytes), bytes);
})();

test("freedoom2 MAP01: a wall's texture from the browser, aligned by dragging in 3D, undone, saved as WAD; the WAD kept", async ({ page }) => {
  test.setTimeout(90_000);
  const doc = await importMap01(page);
  const sha256 = doc.resources?.[0]?.sha256;
  expect(sha256).toMatch(/^[0-9a-f]{64}$/);
  await page.keyboard.press("3");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().textures.state), { timeout: 30_000 }).toBe("ready");

  // Face a wall whose middle the 3D view finds under the middle of the canvas.
  const centre = await canvasCentre(page);
  let wall: Wall | undefined;
  for (const candidate of candidateWalls(doc)) {
    await page.evaluate(([eye, target]) => window.wrightwood.view3dLookAt(eye, target), [candidate.eye, candidate.target] as const);
    const pick = await page.evaluate(([x, y]) => window.wrightwood.view3dPick(x, y), [centre.x, centre.y] as const);
    if (pick?.kind === "wall" && pick.edge?.a === candidate.from && pick.edge?.b === candidate.to) {
      wall = candidate;
      break;
    }
  }
  expect(wall, "a one-sided wall seen from its room").toBeDefined();
  const before = doc.edges[wall!.edge].front!;
  // The right neighbour's texture, so that auto-align has a run to continue.
  const chosen = wall!.right?.texture ?? (before.middle === "STARTAN3" ? "BROWN1" : "STARTAN3");

  // Enter over the wall opens the browser on the wall textures; typing finds the texture; Enter picks it.
  await page.mouse.move(centre.x, centre.y);
  await page.locator("#view3d-canvas").focus();
  await page.keyboard.press("Enter");
  const browser = page.locator("#texture-browser");
  await expect(browser).toBeVisible();
  await expect(browser.locator('.texture-tab[data-kind="wall"]')).toHaveAttribute("aria-selected", "true");
  // The map's own textures come before the rest, with thumbnails drawn as they scroll into view.
  await expect(browser.locator(".texture-group").first()).toHaveText(/In this map|Recently used/);
  await expect(browser.locator(`.texture-item[data-name="${before.middle!.toUpperCase()}"] canvas[data-thumb]`)).toHaveCount(1, { timeout: 15_000 });
  await expect.poll(() => browser.locator(".texture-item").count()).toBeGreaterThan(800);
  await page.keyboard.type(chosen);
  await expect(browser.locator(".texture-item.active")).toHaveAttribute("data-name", chosen);
  await page.keyboard.press("Enter");
  await expect(browser).toBeHidden();
  await expect.poll(async () => (await frontOf(page, wall!.edge)).middle).toBe(chosen);
  await expect(page.locator("#view3d-canvas")).toBeFocused();

  // Ctrl+drag moves the texture with the pointer: to the right and up lowers x and raises y; one undo step for the drag.
  const x0 = before.offsetX ?? 0,
    y0 = before.offsetY ?? 0;
  await page.keyboard.down("Control");
  await page.mouse.move(centre.x, centre.y);
  await page.mouse.down();
  for (let i = 1; i <= 4; i++) await page.mouse.move(centre.x + 10 * i, centre.y - 5 * i);
  await page.mouse.up();
  await page.keyboard.up("Control");
  const dragged = await frontOf(page, wall!.edge);
  expect(dragged.middle).toBe(chosen);
  expect(dragged.offsetX ?? 0).toBeLessThan(x0);
  expect(dragged.offsetY ?? 0).toBeGreaterThan(y0);
  await page.keyboard.press("Control+z");
  await expect.poll(async () => [(await frontOf(page, wall!.edge)).offsetX ?? 0, (await frontOf(page, wall!.edge)).offsetY ?? 0]).toEqual([x0, y0]);
  expect((await frontOf(page, wall!.edge)).middle).toBe(chosen);

  // Shift+Left nudges the texture 8 left (x offset up 8); Ctrl+Shift+C copies the side's texture properties.
  await page.keyboard.press("Shift+ArrowLeft");
  await expect.poll(async () => (await frontOf(page, wall!.edge)).offsetX ?? 0).toBe(x0 + 8);
  await page.keyboard.press("Control+Shift+C");
  expect(await page.evaluate(() => window.wrightwood.textureClipboard())).toEqual({ kind: "side", side: { ...(await frontOf(page, wall!.edge)) } });
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await frontOf(page, wall!.edge)).offsetX ?? 0).toBe(x0);

  // Auto-align from the right-click menu (Shift+A in the orbit camera; here the fly camera's A strafes): the wall on the
  // right continues the texture where this one ends (its length on from x0, modulo the width).
  expect(wall!.right, "the wall has a neighbour of another texture on its right").toBeDefined();
  const width = graphics.textures.get(chosen.toUpperCase())!.width;
  await page.mouse.click(centre.x, centre.y, { button: "right" });
  await page.getByRole("menuitem", { name: /Auto-align/ }).click();
  await expect(page.locator("#status-message")).toContainText(`of ${chosen} to this one`);
  const expected = ((Math.round(x0 + wall!.length) % width) + width) % width || undefined;
  expect((await getDocument(page)).edges[wall!.right!.edge].front?.offsetX).toBe(expected);
  await page.keyboard.press("Control+z");

  // The click that gave the canvas focus selected the edge: its panel's texture button opens the browser; Escape gives the button back.
  await page.mouse.click(centre.x, centre.y);
  const button = page.locator('[data-prop="edge-front-middle-pick"]');
  await expect(button).toContainText(chosen);
  await button.click();
  await expect(browser).toBeVisible();
  await expect(browser.locator(".texture-group").first()).toHaveText("Recently used");
  await expect(browser.locator(".texture-item.active")).toHaveAttribute("data-name", chosen);
  await page.keyboard.press("Escape");
  await expect(browser).toBeHidden();
  await expect(button).toBeFocused();

  // Save as WAD and import the download: the side has the new texture.
  const download = page.waitForEvent("download", { timeout: 60_000 });
  await page.locator("#save-wad").click();
  const wad = new Uint8Array(readFileSync((await (await download).path())!));
  const back = importMap(wad, "MAP01").document;
  const [a, b] = [doc.vertices[doc.edges[wall!.edge].a], doc.vertices[doc.edges[wall!.edge].b]];
  const same = back.edges.find((e) => {
    const [p, q] = [back.vertices[e.a], back.vertices[e.b]];
    return p.x === a.x && p.y === a.y && q.x === b.x && q.y === b.y;
  });
  expect(same?.front?.middle).toBe(chosen);

  // Reloaded, the level's textures come from the WAD kept in this browser, not dropped again.
  await expect.poll(() => page.evaluate(() => window.wrightwood.autosaveIdle())).toBe(true);
  await page.reload();
  await waitReady(page);
  expect(await page.evaluate(() => window.wrightwood.keptResources())).toContain(sha256);
  expect((await getDocument(page)).resources?.[0]?.sha256).toBe(sha256);
  await page.keyboard.press("3");
  await expect
    .poll(() => page.evaluate(() => window.wrightwood.view3d().textures), { timeout: 30_000 })
    .toMatchObject({ state: "ready", url: `idb:${sha256}`, missing: [] });

  // A level naming a WAD this browser lacks opens, and the banner names the file; dropping that WAD keeps it for the level.
  const mine = mineWad();
  const resource = { name: "mine.wad", size: mine.length, sha256: createHash("sha256").update(mine).digest("hex") };
  const restored = await getDocument(page);
  const lacking = {
    ...restored,
    name: "Needs mine.wad",
    resources: [resource],
    sectors: restored.sectors.map((s, i) => (i === 0 ? { ...s, floorMaterial: "MYFLAT" } : s)),
  };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), lacking);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Needs mine.wad");
  await expect(page.locator("#banner")).toContainText("mine.wad");
  await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().textures.state)).toBe("none");
  await page.locator("#file-input").setInputFiles({ name: "mine.wad", mimeType: "application/octet-stream", buffer: Buffer.from(mine) });
  // Kept in the browser (the status line says so, until the textures' own report replaces it).
  await expect.poll(() => page.evaluate(() => window.wrightwood.keptResources())).toContain(resource.sha256);
  await expect(page.locator("#banner")).toBeHidden();
  expect((await getDocument(page)).name).toBe("Needs mine.wad");
  await expect
    .poll(() => page.evaluate(() => window.wrightwood.view3d().textures), { timeout: 30_000 })
    .toMatchObject({ state: "ready", url: `idb:${resource.sha256}` });
  const textured = await page.evaluate(() => window.wrightwood.view3d().textures);
  expect(textured.state === "ready" && textured.tiles > 0 && !textured.missing.includes("MYFLAT")).toBe(true);
});

/** A small PWAD of the user's own: freedoom2's palette and light tables and one flat, MYFLAT. */
function mineWad(): Uint8Array {
  const iwad = new Uint8Array(readFileSync(FREEDOOM2));
  const directory = readWad(iwad);
  const lump = (name: string) => {
    const entry = directory.lumps.find((l) => l.name === name)!;
    return iwad.slice(entry.offset, entry.offset + entry.size);
  };
  const flat = new Uint8Array(64 * 64).map((_, i) => (i * 7) % 256);
  return writeWad([
    { name: "PLAYPAL", data: lump("PLAYPAL") },
    { name: "COLORMAP", data: lump("COLORMAP") },
    { name: "F_START", data: new Uint8Array(0) },
    { name: "MYFLAT", data: flat },
    { name: "F_END", data: new Uint8Array(0) },
  ]);
}
