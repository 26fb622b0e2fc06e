// Keyboard focus as a Doom Builder mapper expects it: after typing in any
// panel field and pressing Enter (or Escape), after dragging a slider and
// after clicking a button, the map has the keyboard again, so the next mode
// key works; Ctrl+A selects the map's elements, not the page's text.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp, twoRooms } from "./helpers";

const UNIT_VALUES: Record<string, string> = {
  maxSpeed: "90",
  hardRadius: "14",
  softRadius: "22",
  turnRadius: "0",
  arriveDistance: "6",
  priority: "2",
};

async function openTwoRooms(page: Page): Promise<void> {
  await openApp(page);
  const doc = twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", unit: {} }]);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
}

const mode = (page: Page) => page.evaluate(() => window.wrightwood.mode());
const focusedTag = (page: Page) => page.evaluate(() => `${document.activeElement?.tagName}#${document.activeElement?.id}`);

/** A new value for a field: numbers one up (or the unit value), text with an X appended. */
function nextValue(kind: string, field: string, current: string): string {
  if (field in UNIT_VALUES) return UNIT_VALUES[field];
  if (kind === "number") return String((Number(current) || 0) + 1);
  return field === "thing-type" ? current : `${current}X`;
}

/**
 * Types into every text and number field of the side panel, one at a time,
 * presses Enter, and checks that the keyboard is on the map (a mode key
 * switches the mode) and that the value was committed to the document.
 */
async function typeInEveryField(page: Page, modeKey: string, backKey: string, backMode: string): Promise<number> {
  const fields = page.locator('#side-panel input[type="text"]:enabled, #side-panel input[type="number"]:enabled');
  const count = await fields.count();
  for (let i = 0; i < count; i++) {
    const field = fields.nth(i);
    const name = (await field.getAttribute("data-prop")) ?? (await field.getAttribute("data-unit-field")) ?? (await field.getAttribute("id"))!;
    const before = JSON.stringify(await getDocument(page));
    const value = nextValue((await field.getAttribute("type")) ?? "text", name, await field.inputValue());
    await field.click();
    await field.fill(value);
    await page.keyboard.press("Enter");
    await expect(field, `${name} keeps its value`).toHaveValue(value);
    expect(await focusedTag(page), `${name}: focus after Enter`).toBe("CANVAS#plan-canvas");
    // The thing keeps its type; a formation's spacing and facing are remembered for the next Group.
    if (name !== "thing-type" && !name.startsWith("group-")) {
      expect(JSON.stringify(await getDocument(page)), `${name} was committed`).not.toBe(before);
    }
    await page.keyboard.press(modeKey);
    await expect.poll(() => mode(page), `${name}: a mode key after Enter`).not.toBe(backMode);
    await page.keyboard.press(backKey);
    await expect.poll(() => mode(page)).toBe(backMode);
  }
  return count;
}

test("Enter in every panel field commits it and gives the keyboard back to the map", async ({ page }) => {
  await openTwoRooms(page);
  // Nothing selected: the level's name.
  expect(await typeInEveryField(page, "v", "s", "sectors")).toBe(1);
  expect((await getDocument(page)).name).toBe("Two roomsX");

  await click(page, { x: 300, y: 200 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
  expect(await typeInEveryField(page, "v", "s", "sectors")).toBeGreaterThanOrEqual(7);
  const sector = (await getDocument(page)).sectors[1];
  expect([sector.name, sector.floor, sector.ceiling, sector.light, sector.tag]).toEqual(["X", 17, 129, 161, 1]);

  await page.keyboard.press("l");
  await click(page, { x: 0, y: 128 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().edges.length)).toBe(1);
  // Special and tag, then each side's upper, middle and lower textures and its two offsets.
  expect(await typeInEveryField(page, "v", "l", "edges")).toBe(12);
  const edge = (await getDocument(page)).edges.find((e) => e.front?.middle === "X")!;
  for (const side of [edge.front, edge.back]) expect(side).toEqual({ upper: "X", middle: "X", lower: "X", offsetX: 1, offsetY: 1 });

  await page.keyboard.press("t");
  await click(page, { x: 64, y: 64 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([1]);
  // Thing type and angle, the unit's parameters, the group's spacing and facing.
  expect(await typeInEveryField(page, "v", "t", "things")).toBeGreaterThanOrEqual(8);
  const unit = (await getDocument(page)).things[1].unit!;
  expect(unit.maxSpeed).toBe(90);
  expect(unit.arriveDistance).toBe(6);
});

test("Escape in a field puts the value back and gives the keyboard to the map", async ({ page }) => {
  await openTwoRooms(page);
  await click(page, { x: 128, y: 200 });
  const floor = page.locator('[data-prop="sector-floor"]');
  await floor.click();
  await floor.fill("40");
  await page.keyboard.press("Escape");
  await expect(floor).toHaveValue("0");
  expect(await focusedTag(page)).toBe("CANVAS#plan-canvas");
  expect((await getDocument(page)).sectors[0].floor).toBe(0);
  await page.keyboard.press("l");
  await expect.poll(() => mode(page)).toBe("edges");
});

test("after a timeline drag and a button click the preview keys and mode keys still work", async ({ page }) => {
  await openTwoRooms(page);
  await page.locator("#preview-start").click();
  await expect(page.locator("#preview-play")).toBeVisible();
  await page.keyboard.press("k");
  await expect.poll(() => page.evaluate(() => window.wrightwood.preview()?.tick ?? -1)).toBeGreaterThan(30);
  const timeline = page.locator("#preview-timeline");
  const box = (await timeline.boundingBox())!;
  await page.mouse.move(box.x + box.width - 4, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await expect.poll(() => focusedTag(page)).toBe("CANVAS#plan-canvas");
  const playing = await page.evaluate(() => window.wrightwood.preview()!.playing);
  await page.keyboard.press("k");
  await expect.poll(() => page.evaluate(() => window.wrightwood.preview()!.playing)).toBe(!playing);

  // A click on an overlay toggle leaves the keyboard on the map too.
  await page.locator('[data-overlay="radii"]').click();
  await page.keyboard.press("v");
  await expect.poll(() => mode(page)).toBe("vertices");
});

test("Ctrl+A selects every element of the current mode, not the page's text", async ({ page }) => {
  await openTwoRooms(page);
  const doc = await getDocument(page);
  await page.locator("#plan-canvas").click({ position: { x: 5, y: 5 } });
  await page.keyboard.press("Control+a");
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([0, 1]);
  expect(await page.evaluate(() => window.getSelection()?.toString() ?? "")).toBe("");
  await expect(page.locator("#status-message")).toHaveText("Selected all 2 sectors.");
  await page.keyboard.press("t");
  await page.keyboard.press("Control+a");
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual(doc.things.map((_, i) => i));
  await page.keyboard.press("v");
  await page.keyboard.press("Control+a");
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().vertices.length)).toBe(doc.vertices.length);
});
