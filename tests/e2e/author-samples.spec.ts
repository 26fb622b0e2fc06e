// The unit sample levels (public/levels/doorway.json and patrols.json) are
// made here, in the editor, as a designer makes them: sectors drawn with the
// draw tool in the plan view; the level's name, heights, light and sector
// names typed in the properties panel; units placed with Insert in things
// mode, grouped with a formation, given routes, patrols and orders in the
// units panel. The document is read only through the test API.
//
// `npm test` runs this spec to prove that the committed files are what the
// editor makes (the authored document must equal the file). To change a
// sample, change the steps here and write the files again with
//   npm run samples      (WRITE_SAMPLES=1; needs the built app, as every e2e test)
//
// Scale: units keep the core's default size (hard radius 16, soft 24 map
// units). The "4-unit doorway" is 4 unit diameters wide, 128 map units: the
// proportions of the core's own door test (a 4-map-unit door for units of
// radius 0.5, core-wasm/test/test_world.c) scaled by 32. A door two diameters
// wide (64) jams when the groups meet head-on in it (a known weak spot of the
// core, docs/units.md "Benchmarks").

import { readFileSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { expect, test, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { click, drawPolygon, getDocument, moveTo, openApp, pageOf, type Pt } from "./helpers";

const WRITE = process.env.WRITE_SAMPLES === "1";
const levels = fileURLToPath(new URL("../../public/levels/", import.meta.url));

// A large window, so that whole levels fit the plan view with several pixels per grid step.
test.use({ viewport: { width: 1600, height: 1000 } });

/** Writes the authored level (WRITE_SAMPLES=1) or checks that the committed file is exactly it. */
function writeOrCompare(file: string, doc: LevelDocument): void {
  if (WRITE) {
    writeFileSync(levels + file, JSON.stringify(doc, null, 1) + "\n");
    return;
  }
  const committed = JSON.parse(readFileSync(levels + file, "utf8"));
  expect(doc, `public/levels/${file} is not what the editor makes; run npm run samples to write it again`).toEqual(committed);
}

/**
 * Starts from an empty level (loaded through the test API, as the editor has
 * no "new level" command yet) and names it in the properties panel.
 */
async function openEmpty(page: Page, name: string): Promise<void> {
  await openApp(page);
  const empty = { format: "wrightwood-level", version: 1, name: "Untitled", vertices: [], edges: [], sectors: [], things: [], scripts: [], moves: [] };
  await page.evaluate((doc) => window.wrightwood.loadDocument(doc), empty);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.name)).toBe("Untitled");
  await type(page, '[data-prop="level-name"]', name);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.name)).toBe(name);
  await leaveField(page);
}

/** Pans (middle-button drag) and zooms (wheel) the plan view until the world box min..max fills most of it. */
async function showArea(page: Page, min: Pt, max: Pt): Promise<void> {
  const plan = (await page.locator("#plan-canvas").boundingBox())!;
  const middle = { x: plan.x + plan.width / 2, y: plan.y + plan.height / 2 };
  const centre = await pageOf(page, { x: (min.x + max.x) / 2, y: (min.y + max.y) / 2 });
  const delta = { x: middle.x - centre.x, y: middle.y - centre.y };
  await page.mouse.move(middle.x - delta.x / 2, middle.y - delta.y / 2);
  await page.mouse.down({ button: "middle" });
  await page.mouse.move(middle.x + delta.x / 2, middle.y + delta.y / 2, { steps: 4 });
  await page.mouse.up({ button: "middle" });
  const margin = 40;
  const fits = async () => {
    const a = await pageOf(page, { x: min.x, y: max.y }),
      b = await pageOf(page, { x: max.x, y: min.y });
    return a.x >= plan.x + margin && a.y >= plan.y + margin && b.x <= plan.x + plan.width - margin && b.y <= plan.y + plan.height - margin;
  };
  await page.mouse.move(middle.x, middle.y);
  for (let k = 0; k < 40 && !(await fits()); k++) await page.mouse.wheel(0, 60);
  for (let k = 0; k < 40 && (await fits()); k++) await page.mouse.wheel(0, -30);
  for (let k = 0; k < 40 && !(await fits()); k++) await page.mouse.wheel(0, 30);
  expect(await fits()).toBe(true);
}

/** Moves keyboard focus out of a panel field (a click on the status bar), so plan-view keys reach the editor again. */
async function leaveField(page: Page): Promise<void> {
  await page.locator("#status-message").click();
}

async function setGrid(page: Page, grid: number): Promise<void> {
  const status = page.locator("#status-editor");
  for (let k = 0; k < 12 && Number(await status.getAttribute("data-grid")) !== grid; k++) {
    await page.keyboard.press(Number(await status.getAttribute("data-grid")) > grid ? "[" : "]");
  }
  await expect(status).toHaveAttribute("data-grid", String(grid));
}

/** Types a value into a properties-panel or units-panel field and commits it (Enter). */
async function type(page: Page, selector: string, value: string): Promise<void> {
  const field = page.locator(selector);
  await field.fill(value);
  await field.press("Enter");
}

/** Selects the sector under `at` (sectors mode) and types its properties into the properties panel. */
async function editSector(page: Page, at: Pt, properties: Record<string, string>): Promise<void> {
  await page.keyboard.press("s");
  await click(page, at);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors.length)).toBe(1);
  for (const [key, value] of Object.entries(properties)) await type(page, `[data-prop="sector-${key}"]`, value);
  await leaveField(page);
}

/** Places a thing of the units panel's chosen type at each point (Insert at the pointer, things mode); returns their indices. */
async function place(page: Page, kind: "unit" | "player-start", points: Pt[]): Promise<number[]> {
  await page.keyboard.press("t");
  await page.locator("#place-type").selectOption(kind);
  const placed: number[] = [];
  for (const p of points) {
    await moveTo(page, p);
    await page.keyboard.press("Insert");
    const doc = await getDocument(page);
    expect(doc.things.at(-1)).toMatchObject({ ...p, type: kind });
    placed.push(doc.things.length - 1);
  }
  return placed;
}

/** Selects exactly `things` by a box dragged from `from` to `to` on empty ground (things mode). */
async function boxSelect(page: Page, from: Pt, to: Pt, things: number[]): Promise<void> {
  const a = await pageOf(page, from),
    b = await pageOf(page, to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual(things);
}

/** Selects one thing by clicking it (things mode). */
async function pick(page: Page, at: Pt, thing: number): Promise<void> {
  await click(page, at);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([thing]);
}

/** Groups the selected units with a formation typed into the units panel. */
async function group(page: Page, shape: string, spacing: number, facing?: number): Promise<void> {
  await page.locator("#group-shape").selectOption(shape);
  await type(page, "#group-spacing", String(spacing));
  await type(page, "#group-facing", facing === undefined ? "" : String(facing));
  await page.locator('[data-group="make"]').click();
}

/** Draws an order for the selected units with one of the units panel's route buttons: click the points, Enter. */
async function route(page: Page, kind: "route" | "loop" | "pingpong", points: Pt[]): Promise<void> {
  await page.locator(`[data-order="${kind}"]`).click();
  for (const p of points) await click(page, p);
  await page.keyboard.press("Enter");
}

/** Types unit fields (units panel) and thing fields (properties panel) for the selected things. */
async function fields(page: Page, unit: Record<string, number>, angle?: number): Promise<void> {
  for (const [key, value] of Object.entries(unit)) await type(page, `[data-unit-field="${key}"]`, String(value));
  if (angle !== undefined) await type(page, '[data-prop="thing-angle"]', String(angle));
  await leaveField(page);
}

const rect = (x0: number, y0: number, x1: number, y1: number): Pt[] => [
  { x: x0, y: y0 },
  { x: x1, y: y0 },
  { x: x1, y: y1 },
  { x: x0, y: y1 },
];

/**
 * Doorway: two 512×512 rooms joined by a doorway 128 map units wide and 32
 * deep (its own sector, with a lower ceiling). Group 1 (6 units, box
 * formation, priority 1) crosses east while group 2 (5 units, line formation
 * facing west, starting further from the door) crosses west; they meet at
 * the door.
 */
test("the doorway sample is made in the editor", async ({ page }) => {
  await openEmpty(page, "Doorway");
  await showArea(page, { x: 0, y: 0 }, { x: 1056, y: 512 });
  await setGrid(page, 32);
  await drawPolygon(page, rect(0, 0, 512, 512));
  await drawPolygon(page, rect(512, 192, 544, 320));
  await drawPolygon(page, rect(544, 0, 1056, 512));
  let doc = await getDocument(page);
  expect(doc.sectors).toHaveLength(3);
  await editSector(page, { x: 256, y: 256 }, { name: "west room" });
  await editSector(page, { x: 528, y: 256 }, { name: "doorway", ceiling: "96", light: "160" });
  await editSector(page, { x: 800, y: 256 }, { name: "east room" });

  await setGrid(page, 16);
  await place(page, "player-start", [{ x: 64, y: 64 }]);
  const west = await place(page, "unit", [
    { x: 224, y: 304 },
    { x: 224, y: 256 },
    { x: 224, y: 208 },
    { x: 176, y: 304 },
    { x: 176, y: 256 },
    { x: 176, y: 208 },
  ]);
  await boxSelect(page, { x: 144, y: 176 }, { x: 256, y: 336 }, west);
  await fields(page, { priority: 1 });
  await group(page, "box", 48);
  await route(page, "route", [{ x: 864, y: 256 }]);

  const east = await place(
    page,
    "unit",
    [160, 208, 256, 304, 352].map((y) => ({ x: 1008, y })),
  );
  await boxSelect(page, { x: 976, y: 128 }, { x: 1040, y: 384 }, east);
  await fields(page, {}, 180);
  await group(page, "line", 48, 180);
  await route(page, "route", [{ x: 192, y: 256 }]);

  doc = await getDocument(page);
  expect(doc.groups).toEqual([
    { id: 1, formation: { shape: "box", spacing: 48 }, order: { kind: "move", to: { x: 864, y: 256 } } },
    { id: 2, formation: { shape: "line", spacing: 48, facing: 180 }, order: { kind: "move", to: { x: 192, y: 256 } } },
  ]);
  expect(west.map((t) => doc.things[t].unit)).toEqual(west.map(() => ({ priority: 1, group: 1 })));
  expect(east.map((t) => [doc.things[t].angle, doc.things[t].unit])).toEqual(east.map(() => [180, { group: 2 }]));
  await expect(page.locator("#issues")).toHaveAttribute("data-errors", "0");
  writeOrCompare("doorway.json", doc);
});

/**
 * Patrols: a 1280×1024 courtyard with four 64×64 pillars (holes: each drawn
 * inside the courtyard, which carves it out, then its sector deleted). A
 * wedge of five crosses to the east side; one unit patrols a loop round the
 * south-east pillar, one patrols back and forth along the south wall, one
 * follows waypoints along the north, one holds its ground in the way of
 * nobody, and a slower, bigger unit stands (stop order).
 */
test("the patrols sample is made in the editor", async ({ page }) => {
  await openEmpty(page, "Patrols");
  await showArea(page, { x: 0, y: 0 }, { x: 1280, y: 1024 });
  await setGrid(page, 32);
  await drawPolygon(page, rect(0, 0, 1280, 1024));
  await editSector(page, { x: 640, y: 512 }, { name: "courtyard", ceiling: "160", light: "208" });
  const pillars: Pt[] = [
    { x: 320, y: 288 },
    { x: 320, y: 672 },
    { x: 896, y: 288 },
    { x: 896, y: 672 },
  ];
  for (const p of pillars) {
    await drawPolygon(page, rect(p.x, p.y, p.x + 64, p.y + 64));
    await page.keyboard.press("s");
    await click(page, { x: p.x + 32, y: p.y + 32 });
    await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
    await page.keyboard.press("Delete");
    await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(1);
  }
  let doc = await getDocument(page);
  expect(doc.sectors[0].polygons).toHaveLength(1);
  expect(doc.sectors[0].polygons[0].holes).toHaveLength(4);

  await setGrid(page, 16);
  await place(page, "player-start", [{ x: 64, y: 960 }]);
  const squad = await place(page, "unit", [
    { x: 208, y: 512 },
    { x: 160, y: 560 },
    { x: 160, y: 464 },
    { x: 112, y: 608 },
    { x: 112, y: 416 },
  ]);
  await boxSelect(page, { x: 80, y: 384 }, { x: 240, y: 640 }, squad);
  await group(page, "wedge", 48);
  await route(page, "route", [{ x: 1120, y: 512 }]);

  const [loop, pingpong, waypoints, hold, stop] = await place(page, "unit", [
    { x: 832, y: 224 },
    { x: 160, y: 128 },
    { x: 160, y: 896 },
    { x: 640, y: 976 },
    { x: 1184, y: 960 },
  ]);
  await pick(page, { x: 832, y: 224 }, loop);
  await fields(page, { maxSpeed: 96 });
  await route(page, "loop", [
    { x: 1024, y: 224 },
    { x: 1024, y: 416 },
    { x: 832, y: 416 },
    { x: 832, y: 224 },
  ]);

  await pick(page, { x: 160, y: 128 }, pingpong);
  await fields(page, { priority: 2 });
  await route(page, "pingpong", [
    { x: 160, y: 128 },
    { x: 640, y: 128 },
    { x: 1120, y: 128 },
  ]);

  await pick(page, { x: 160, y: 896 }, waypoints);
  await route(page, "route", [
    { x: 640, y: 848 },
    { x: 1120, y: 896 },
  ]);

  await pick(page, { x: 640, y: 976 }, hold);
  await fields(page, { priority: 5 }, 270);
  await page.locator('[data-order="hold"]').click();

  await pick(page, { x: 1184, y: 960 }, stop);
  await fields(page, { softRadius: 32, hardRadius: 24, maxSpeed: 80, turnRadius: 32 }, 180);
  await page.locator('[data-order="stop"]').click();

  doc = await getDocument(page);
  expect(doc.groups).toEqual([{ id: 1, formation: { shape: "wedge", spacing: 48 }, order: { kind: "move", to: { x: 1120, y: 512 } } }]);
  expect(doc.things[loop]).toMatchObject({ unit: { maxSpeed: 96 }, order: { kind: "patrol", mode: "loop" } });
  expect(doc.things[pingpong]).toMatchObject({ unit: { priority: 2 }, order: { kind: "patrol", mode: "pingpong" } });
  expect(doc.things[waypoints].order).toEqual({
    kind: "waypoints",
    points: [
      { x: 640, y: 848 },
      { x: 1120, y: 896 },
    ],
  });
  expect(doc.things[hold]).toMatchObject({ angle: 270, unit: { priority: 5 }, order: { kind: "hold" } });
  expect(doc.things[stop]).toMatchObject({ angle: 180, unit: { hardRadius: 24, softRadius: 32, maxSpeed: 80, turnRadius: 32 }, order: { kind: "stop" } });
  await expect(page.locator("#issues")).toHaveAttribute("data-errors", "0");
  writeOrCompare("patrols.json", doc);
});
