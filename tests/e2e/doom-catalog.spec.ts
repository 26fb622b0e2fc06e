// Doom's content layer in the properties panel, as a Doom Builder mapper uses
// it on freedoom2 MAP01: a thing's type from the thing browser (sprites from
// the IWAD, search by typing, arrows, Enter; Escape changes nothing), one
// undo step; a thing flag; an edge special picked by search and shown by
// name, and a typed number the catalogue lacks shown as unknown; a sector
// effect from its picker.

import { readFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { THING_TYPES } from "../../web/src/doom/catalog";
import { readThingSprites } from "../../web/src/doom/catalog/sprites";
import { edgeKey, type LevelDocument } from "../../web/src/level";
import { click, expectedSector, FREEDOOM2, getDocument, importMap01, interiorPoint } from "./helpers";

const mapDistance = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);
const focused = (page: Page) => page.evaluate(() => document.activeElement?.id ?? "");

/** The thing farthest from every other thing (so a click there selects it alone). */
function loneThing(doc: LevelDocument): number {
  let best = 0,
    bestGap = -1;
  doc.things.forEach((t, i) => {
    const gap = Math.min(...doc.things.filter((_, j) => j !== i).map((o) => mapDistance(t, o)));
    if (gap > bestGap) [best, bestGap] = [i, gap];
  });
  return best;
}

test("freedoom2 MAP01: thing browser, thing flags, edge special and sector effect pickers", async ({ page }) => {
  test.setTimeout(120_000);
  const doc = await importMap01(page);
  const picker = page.locator("#catalog-picker");
  const search = picker.locator(".picker-search");

  // A thing, alone enough to click.
  const index = loneThing(doc);
  const before = doc.things[index];
  expect(before.type).not.toBe("doom:3001");
  await page.keyboard.press("t");
  await click(page, before);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([index]);
  const typeButton = page.locator('[data-prop="thing-type-pick"]');
  await expect(typeButton).toBeVisible();

  // Escape closes the browser and changes nothing; the button has the keyboard again.
  await typeButton.click();
  await expect(picker).toBeVisible();
  await expect(search).toBeFocused();
  await page.keyboard.press("Escape");
  await expect(picker).toBeHidden();
  await expect(typeButton).toBeFocused();
  expect((await getDocument(page)).things[index].type).toBe(before.type);

  // Enter on the focused button opens it again; the sprites come from the level's IWAD.
  await page.keyboard.press("Enter");
  await expect(picker).toBeVisible();
  const impSprite = readThingSprites(
    new Uint8Array(readFileSync(FREEDOOM2)),
    THING_TYPES.filter((t) => t.number === 3001),
  ).get(3001)!;
  const impThumb = picker.locator('.picker-item[data-number="3001"] img.thing-sprite');
  await expect(impThumb).toBeVisible({ timeout: 30_000 });
  expect(await impThumb.evaluate((img: HTMLImageElement) => [img.naturalWidth, img.naturalHeight])).toEqual([impSprite.width, impSprite.height]);
  await expect(picker.locator(".picker-note")).toBeHidden();

  // Type to filter: the imp comes first; Down moves to the next match, Up back; Enter picks.
  await page.keyboard.type("imp");
  const active = picker.locator(".picker-item.active");
  await expect(active).toHaveAttribute("data-number", "3001");
  await page.keyboard.press("ArrowDown");
  await expect(active).not.toHaveAttribute("data-number", "3001");
  await page.keyboard.press("ArrowUp");
  await expect(active).toHaveAttribute("data-number", "3001");
  await page.keyboard.press("Enter");
  await expect(picker).toBeHidden();
  await expect.poll(async () => (await getDocument(page)).things[index].type).toBe("doom:3001");
  await expect(typeButton).toContainText("Imp (3001)");
  await expect(page.locator('[data-prop="thing-type"]')).toHaveValue("doom:3001");
  expect(await focused(page)).toBe("plan-canvas");
  // One undo step puts the old type back.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).things[index].type).toBe(before.type);

  // Thing flags: Ambush on (the skills stay as they were), then Easy off.
  const flags = before.flags ?? 7;
  const ambush = page.locator('[data-prop="thing-flag-8"]');
  await expect(ambush).not.toBeChecked();
  await ambush.click();
  await expect.poll(async () => (await getDocument(page)).things[index].flags).toBe(flags | 8);
  await expect(ambush).toBeChecked();
  await page.locator('[data-prop="thing-flag-1"]').click();
  await expect.poll(async () => (await getDocument(page)).things[index].flags).toBe((flags | 8) & ~1);

  // An edge with no special: the map's longest, picked at its middle.
  const current = await getDocument(page);
  const plain = current.edges
    .filter((e) => e.special === 0)
    .map((e) => ({ e, length: mapDistance(current.vertices[e.a], current.vertices[e.b]) }))
    .sort((x, y) => y.length - x.length)[0].e;
  const a = current.vertices[plain.a],
    b = current.vertices[plain.b];
  await page.keyboard.press("l");
  await click(page, { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().edges.length)).toBe(1);
  const [pair] = await page.evaluate(() => window.wrightwood.selection().edges);
  const specialOf = async () => (await getDocument(page)).edges.find((e) => edgeKey(e.a, e.b) === edgeKey(pair[0], pair[1]))?.special ?? 0;
  const specialButton = page.locator('[data-prop="edge-special-pick"]');
  await expect(specialButton).toContainText("none");
  await specialButton.click();
  await expect(search).toBeFocused();
  // Words match the name and the trigger: a switch exit.
  await page.keyboard.type("s1 exit");
  await expect(active).toHaveAttribute("data-number", "11");
  await expect(active).toContainText("switch, once");
  await page.keyboard.press("Enter");
  await expect.poll(specialOf).toBe(11);
  await expect(specialButton).toContainText("S1 Exit level");
  // The number stays editable; one the catalogue does not have is allowed and said to be unknown.
  const number = page.locator('[data-prop="edge-special"]');
  await number.fill("1234");
  await number.press("Enter");
  await expect.poll(specialOf).toBe(1234);
  await expect(specialButton).toContainText("unknown special 1234");
  // And from the picker: a typed number it lacks (and no number starts with) is offered alone, as it is.
  await specialButton.click();
  await page.keyboard.type("4321");
  await expect(active).toHaveAttribute("data-number", "4321");
  await expect(active).toContainText("unknown special 4321");
  await page.keyboard.press("Enter");
  await expect.poll(specialOf).toBe(4321);

  // A sector's effect: one with no effect, clicked well inside, becomes a secret.
  const sector = current.sectors.findIndex((s, i) => !s.special && expectedSector(current, interiorPoint(current, i).x, interiorPoint(current, i).y) === i);
  await page.keyboard.press("s");
  await click(page, interiorPoint(current, sector));
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([sector]);
  await page.locator('[data-prop="sector-special-pick"]').click();
  await page.keyboard.type("secret");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await getDocument(page)).sectors[sector].special).toBe(9);
  await expect(page.locator('[data-prop="sector-special-pick"]')).toContainText("Secret");
});
