// Units in the editor, as a designer uses them: place units with the mouse,
// draw a route stored in the level, start the live preview, order a unit by
// right-click (preview only), play, and see them arrive; then edit a unit's
// speed, and a room's floor, while it plays and see them apply without a restart.

import { expect, test, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { click, getDocument, moveTo, openApp, pageOf, planColoursNear, twoRooms, type ColourRange, type Pt } from "./helpers";

async function openLevel(page: Page, doc: unknown): Promise<void> {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.name)).toBe("Two rooms");
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
}

const units = (doc: LevelDocument) => doc.things.map((t, index) => ({ ...t, index })).filter((t) => t.type === "unit");
const preview = (page: Page) => page.evaluate(() => window.wrightwood.preview());

/** Arrive distance of a default unit: hardRadius 16 / 2. */
const ARRIVE = 8;

test("places units with the mouse, orders them (a stored route and a right-click in preview), plays, and they arrive", async ({ page }) => {
  await openLevel(page, twoRooms());
  await page.keyboard.press("t");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("things");

  // Place: a double-click on empty ground, then Insert at the pointer.
  const first = { x: 64, y: 64 },
    second = { x: 64, y: 192 };
  const at = await pageOf(page, first);
  await page.mouse.dblclick(at.x, at.y);
  await moveTo(page, second);
  await page.keyboard.press("Insert");
  let doc = await getDocument(page);
  expect(units(doc).map((u) => ({ x: u.x, y: u.y }))).toEqual([first, second]);
  const [a, b] = units(doc);

  // Undo removes the last placement as one step; redo brings it back.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => units(await getDocument(page)).length).toBe(1);
  await page.keyboard.press("Control+y");
  await expect.poll(async () => units(await getDocument(page)).length).toBe(2);

  // Select the first unit and draw its route, stored in the level.
  await click(page, first);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([a.index]);
  await page.locator('[data-order="route"]').click();
  const routeGoal = { x: 448, y: 192 }; // on the default 64-unit grid
  await click(page, { x: 192, y: 64 });
  await click(page, routeGoal);
  await page.keyboard.press("Enter");
  doc = await getDocument(page);
  expect(doc.things[a.index].order).toEqual({ kind: "waypoints", points: [{ x: 192, y: 64 }, routeGoal] });

  // Preview: select the second unit where it stands and right-click a goal (simulation only).
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(2);
  // An RTS box around the second unit selects it (where it is in the preview).
  const boxFrom = await pageOf(page, { x: 24, y: 152 }),
    boxTo = await pageOf(page, { x: 104, y: 232 });
  await page.mouse.move(boxFrom.x, boxFrom.y);
  await page.mouse.down();
  await page.mouse.move(boxTo.x, boxTo.y, { steps: 4 });
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([b.index]);
  const clickGoal = { x: 464, y: 40 };
  await click(page, clickGoal, { button: "right" });
  await expect.poll(async () => (await preview(page))?.inspected?.order).toMatch(/move to \(464, 40\) \(preview\)/);

  await page.locator('[data-overlay="paths"]').click();
  await page.locator("#preview-play").click();
  // While the first unit walks its route the paths overlay has corners for it.
  await expect.poll(async () => (await preview(page))?.units.find((u) => u.thing === a.index)?.pathCorners ?? 0).toBeGreaterThan(0);
  await expect.poll(async () => (await preview(page))?.units.map((u) => u.state), { timeout: 30_000 }).toEqual(["ReachedGoal", "ReachedGoal"]);
  const end = (await preview(page))!;
  const byThing = new Map(end.units.map((u) => [u.thing, u]));
  const ua = byThing.get(a.index)!,
    ub = byThing.get(b.index)!;
  expect(Math.hypot(ua.x - routeGoal.x, ua.y - routeGoal.y)).toBeLessThanOrEqual(ARRIVE);
  expect(Math.hypot(ub.x - clickGoal.x, ub.y - clickGoal.y)).toBeLessThanOrEqual(ARRIVE);
  expect(end.tick).toBeGreaterThan(60);

  // Clicking a unit where it now stands selects and inspects it.
  await click(page, { x: Math.round(ua.x), y: Math.round(ua.y) });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([a.index]);
  await expect.poll(async () => (await preview(page))?.inspected?.state).toBe("ReachedGoal");
  await expect(page.locator('#preview-inspect [data-inspect="state"]')).toHaveText("ReachedGoal");

  // The preview order never reached the document: the second unit still has none, and nothing moved.
  doc = await getDocument(page);
  expect(doc.things[b.index].order).toBeUndefined();
  expect(units(doc).map((u) => ({ x: u.x, y: u.y }))).toEqual([first, second]);

  // Reset goes back to the level's start (tick 0, units where the level puts them).
  await page.locator("#preview-reset").click();
  await expect.poll(async () => (await preview(page))?.tick).toBe(0);
  const reset = (await preview(page))!;
  expect(reset.units.map((u) => ({ x: u.x, y: u.y }))).toEqual([first, second]);
});

test("editing a unit's speed while the preview plays applies at once, without resetting the tick; scrubbing goes back", async ({ page }) => {
  const start = { x: 32, y: 40 };
  await openLevel(page, twoRooms([{ ...start, angle: 0, type: "unit", unit: { maxSpeed: 40 }, order: { kind: "move", to: { x: 490, y: 40 } } }]));
  await page.keyboard.press("t");
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(1);
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview(page))?.tick ?? 0).toBeGreaterThan(90);
  expect((await preview(page))!.units[0].speed).toBeCloseTo(40, 3);

  // Select the unit by its start marker (the editor's thing) and type a new speed.
  await click(page, start);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([1]);
  const before = (await preview(page))!.tick;
  const field = page.locator('[data-unit-field="maxSpeed"]');
  await field.fill("120");
  await field.press("Enter");
  expect((await getDocument(page)).things[1].unit).toEqual({ maxSpeed: 120 });

  const ticks: number[] = [];
  await expect
    .poll(async () => {
      const p = (await preview(page))!;
      ticks.push(p.tick);
      return p.units[0].speed;
    })
    .toBeCloseTo(120, 3);
  const report = (await preview(page))!.lastEdit!;
  expect(report).toMatchObject({ updated: 1, added: 0, removed: 0, restarted: false, errors: [] });
  expect(Math.min(...ticks)).toBeGreaterThanOrEqual(before); // the tick never went back: no restart
  expect((await preview(page))!.units[0].x).toBeGreaterThan(start.x + 40);

  // Pause and scrub back along the timeline; the history starts at the edit.
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview(page))?.playing).toBe(false);
  const paused = (await preview(page))!;
  expect(paused.oldest).toBeGreaterThanOrEqual(before);
  const target = paused.oldest + 10;
  await page.locator("#preview-timeline").fill(String(target));
  await expect.poll(async () => (await preview(page))?.tick).toBe(target);
  expect((await preview(page))!.units[0].x).toBeLessThan(paused.units[0].x);

  // Single step, then play at 4×: ticks come about four times as fast as real time.
  await page.locator("#preview-step").click();
  await expect.poll(async () => (await preview(page))?.tick).toBe(target + 1);
  await page.locator("#preview-speed").selectOption("4");
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview(page))?.speed).toBe(4);
  const fast0 = (await preview(page))!.tick;
  const wall0 = Date.now();
  await page.waitForTimeout(1500);
  const fast1 = (await preview(page))!.tick;
  expect(fast1 - fast0).toBeGreaterThan(((Date.now() - wall0) / 1000) * 60 * 1.5); // well above 1× even on a loaded machine
});

test("a geometry edit while the preview plays applies at once: a raised floor stops the unit, lowering it lets it arrive", async ({ page }) => {
  const goal = { x: 460, y: 200 };
  await openLevel(page, twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", unit: { maxSpeed: 60 }, order: { kind: "move", to: goal } }]));
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(1);
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview(page))?.tick ?? 0).toBeGreaterThan(20);

  // Raise the east room's floor out of step height (24) while the unit is still in the west room.
  await page.keyboard.press("s");
  await click(page, { x: 460, y: 40 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([1]);
  const before = (await preview(page))!.tick;
  const floor = page.locator('[data-prop="sector-floor"]');
  await floor.fill("100");
  await floor.press("Enter");
  // The edit reaches the engine's level (a patch), which the running preview runs on.
  await expect.poll(() => page.evaluate(() => window.wrightwood.coreIdle())).toBe(true);
  await expect.poll(async () => (await preview(page))?.units[0].state, { timeout: 20_000 }).toBe("PathFailed");
  const stuck = (await preview(page))!;
  expect(stuck.tick).toBeGreaterThan(before); // no restart
  expect(stuck.units[0].x).toBeLessThan(256); // it never entered the raised room

  // Lower it again: the unit repaths and arrives.
  await floor.fill("16");
  await floor.press("Enter");
  await expect.poll(async () => (await preview(page))?.units[0].state, { timeout: 30_000 }).toBe("ReachedGoal");
  const end = (await preview(page))!;
  expect(Math.hypot(end.units[0].x - goal.x, end.units[0].y - goal.y)).toBeLessThanOrEqual(ARRIVE);
  expect(end.tick).toBeGreaterThan(stuck.tick);
});

test("groups selected units into a box formation, gives the group a one-point route, and the formation arrives together", async ({ page }) => {
  const starts = [
    { x: 48, y: 96 },
    { x: 96, y: 96 },
    { x: 48, y: 160 },
    { x: 96, y: 160 },
  ];
  await openLevel(page, twoRooms(starts.map((p) => ({ ...p, angle: 0, type: "unit" }))));
  await page.keyboard.press("t");
  // Box-select the four units in the editor.
  const boxFrom = await pageOf(page, { x: 16, y: 72 }),
    boxTo = await pageOf(page, { x: 116, y: 184 }); // not the player start at (128, 128)
  await page.mouse.move(boxFrom.x, boxFrom.y);
  await page.mouse.down();
  await page.mouse.move(boxTo.x, boxTo.y, { steps: 4 });
  await page.mouse.up();
  let doc = await getDocument(page);
  const members = units(doc).map((u) => u.index);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual(members);

  await page.locator("#group-shape").selectOption("box");
  await page.locator("#group-spacing").fill("40");
  await page.locator("#group-spacing").press("Tab");
  await page.locator('[data-group="make"]').click();
  doc = await getDocument(page);
  expect(doc.groups).toEqual([{ id: 1, formation: { shape: "box", spacing: 40 } }]);
  expect(members.map((t) => doc.things[t].unit?.group)).toEqual([1, 1, 1, 1]);

  // A one-point route for the whole group is the group's move order. (Away from the pillar: a formation
  // whose slots fall against a wall takes much longer to settle, see docs/units.md.)
  const goal = { x: 320, y: 64 };
  const flag = { flag: { min: [230, 60, 180], max: [255, 130, 240] } as ColourRange };
  expect((await planColoursNear(page, goal, 4, flag)).flag).toBe(0);
  await page.locator('[data-order="route"]').click();
  await click(page, goal);
  await page.keyboard.press("Enter");
  doc = await getDocument(page);
  expect(doc.groups![0].order).toEqual({ kind: "move", to: goal });
  expect(members.map((t) => doc.things[t].order)).toEqual([undefined, undefined, undefined, undefined]);
  // The group's goal is drawn on the plan (its flag, #ff5fd2), which showed nothing there before the route.
  await expect.poll(async () => (await planColoursNear(page, goal, 4, flag)).flag).toBeGreaterThan(3);

  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(4);
  await page.locator('[data-overlay="slots"]').click();
  await page.locator("#preview-play").click();
  await expect
    .poll(async () => (await preview(page))?.units.map((u) => u.state), { timeout: 40_000 })
    .toEqual(["ReachedGoal", "ReachedGoal", "ReachedGoal", "ReachedGoal"]);
  const end = (await preview(page))!;
  // In formation: every unit near the goal, and no two on the same slot.
  for (const u of end.units) expect(Math.hypot(u.x - goal.x, u.y - goal.y)).toBeLessThan(80);
  for (let i = 0; i < end.units.length; i++) {
    for (let j = i + 1; j < end.units.length; j++) {
      expect(Math.hypot(end.units[i].x - end.units[j].x, end.units[i].y - end.units[j].y)).toBeGreaterThan(24);
    }
  }

  // Undo takes the group order back out of the level, then the group itself.
  await page.keyboard.press("Escape");
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).groups).toBeUndefined();
});

test("groups units while the preview plays: the tick goes on, and the group's route moves them as a formation that arrives", async ({ page }) => {
  const starts = [
    { x: 48, y: 96 },
    { x: 96, y: 96 },
    { x: 48, y: 160 },
    { x: 96, y: 160 },
  ];
  await openLevel(page, twoRooms(starts.map((p) => ({ ...p, angle: 0, type: "unit" }))));
  await page.keyboard.press("t");
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(4);
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview(page))?.tick ?? 0).toBeGreaterThan(60);
  const before = (await preview(page))!.tick;

  // Box-select the four units where they stand in the preview, then group them in a box.
  const boxFrom = await pageOf(page, { x: 16, y: 72 }),
    boxTo = await pageOf(page, { x: 116, y: 184 });
  await page.mouse.move(boxFrom.x, boxFrom.y);
  await page.mouse.down();
  await page.mouse.move(boxTo.x, boxTo.y, { steps: 4 });
  await page.mouse.up();
  const members = units(await getDocument(page)).map((u) => u.index);
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual(members);
  await page.locator("#group-shape").selectOption("box");
  await page.locator("#group-spacing").fill("40");
  await page.locator("#group-spacing").press("Tab");
  await page.locator('[data-group="make"]').click();
  expect((await getDocument(page)).groups).toEqual([{ id: 1, formation: { shape: "box", spacing: 40 } }]);
  await expect.poll(async () => (await preview(page))?.lastEdit).toMatchObject({ groups: 1, regrouped: 4, added: 0, removed: 0, restarted: false, errors: [] });
  expect((await preview(page))!.tick).toBeGreaterThanOrEqual(before);

  // The group's one-point route, drawn while it plays, moves the four formed: they arrive together.
  const goal = { x: 320, y: 64 };
  await page.locator('[data-order="route"]').click();
  await click(page, goal);
  await page.keyboard.press("Enter");
  expect((await getDocument(page)).groups![0].order).toEqual({ kind: "move", to: goal });
  const ticks: number[] = [];
  await expect
    .poll(
      async () => {
        const p = (await preview(page))!;
        ticks.push(p.tick);
        return p.units.map((u) => u.state);
      },
      { timeout: 40_000 },
    )
    .toEqual(["ReachedGoal", "ReachedGoal", "ReachedGoal", "ReachedGoal"]);
  expect(Math.min(...ticks)).toBeGreaterThanOrEqual(before); // never back to tick 0: no restart
  expect((await preview(page))!.lastEdit).toMatchObject({ groups: 1, restarted: false, errors: [] });
  const end = (await preview(page))!;
  for (const u of end.units) expect(Math.hypot(u.x - goal.x, u.y - goal.y)).toBeLessThan(80);
  for (let i = 0; i < end.units.length; i++) {
    for (let j = i + 1; j < end.units.length; j++) {
      expect(Math.hypot(end.units[i].x - end.units[j].x, end.units[i].y - end.units[j].y)).toBeGreaterThan(24);
    }
  }
});

test("during the preview a box selects units in any mode and a click keeps the mode's own meaning; without the preview the modes' box tools are unchanged", async ({
  page,
}) => {
  const starts = [
    { x: 48, y: 96 },
    { x: 96, y: 96 },
  ];
  await openLevel(page, twoRooms(starts.map((p) => ({ ...p, angle: 0, type: "unit" }))));
  const members = units(await getDocument(page)).map((u) => u.index);
  // The box holds the west room's corner vertex 0 at (0, 0) and both units.
  const drag = async (from: Pt, to: Pt) => {
    const a = await pageOf(page, from),
      b = await pageOf(page, to);
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move(b.x, b.y, { steps: 4 });
    await page.mouse.up();
  };
  const selection = () => page.evaluate(() => window.wrightwood.selection());
  const mode = () => page.evaluate(() => window.wrightwood.mode());
  const corner = { x: -16, y: -16 },
    across = { x: 116, y: 120 };

  // No preview: vertices mode's box selects the vertex (units are things, not in it).
  await page.keyboard.press("v");
  await drag(corner, across);
  await expect.poll(async () => (await selection()).vertices).toEqual([0]);
  expect((await selection()).things).toEqual([]);

  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(2);
  for (const key of ["v", "s", "l", "d"]) {
    await page.keyboard.press(key);
    await expect.poll(mode).not.toBe("things");
    await drag(corner, across);
    await expect.poll(async () => (await selection()).things, { message: `box in mode ${key}` }).toEqual(members);
    expect(await mode()).toBe("things");
    expect((await selection()).vertices).toEqual([]);
  }
  // A click (no drag) in sectors mode still selects the sector under it.
  await page.keyboard.press("s");
  await click(page, { x: 300, y: 40 });
  await expect.poll(async () => (await selection()).sectors).toEqual([1]);
  expect(await mode()).toBe("sectors");
  // The selected units take a right-click order as in things mode.
  await drag(corner, across);
  await expect.poll(async () => (await selection()).things).toEqual(members);
  const to = await pageOf(page, { x: 200, y: 200 });
  await page.mouse.click(to.x, to.y, { button: "right" });
  await page.locator("#preview-play").click();
  await expect.poll(async () => Math.max(...(await preview(page))!.units.map((u) => Math.hypot(u.x - 200, u.y - 200))), { timeout: 20_000 }).toBeLessThan(64); // both went (the second stops beside the first: the crowded-goal rule)

  // After the preview the modes' own box works again.
  await page.locator("#preview-stop").click();
  await page.keyboard.press("v");
  await drag(corner, across);
  await expect.poll(async () => (await selection()).vertices).toEqual([0]);
  expect(await mode()).toBe("vertices");
});

test("a crowd seen from afar is drawn where the engine has its units, and the document's units come back when the preview stops", async ({ page }) => {
  // 900 units 128 apart in one room: fitted in the plan, each is a square of a few pixels.
  const columns = 30,
    spacing = 128,
    size = columns * spacing + 512;
  const doc = twoRooms() as LevelDocument;
  doc.name = "Crowd";
  doc.vertices = [
    { x: 0, y: 0 },
    { x: size, y: 0 },
    { x: size, y: size },
    { x: 0, y: size },
  ];
  doc.sectors = [{ ...doc.sectors[0], name: "Hall", polygons: [{ outer: [0, 1, 2, 3], holes: [] }] }];
  doc.edges = [];
  doc.things = Array.from({ length: columns * columns }, (_, i) => ({
    x: 256 + (i % columns) * spacing,
    y: 256 + Math.floor(i / columns) * spacing,
    angle: 0,
    type: "unit",
  }));
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
  const [a, b] = [await pageOf(page, { x: 0, y: 0 }), await pageOf(page, { x: 1000, y: 0 })];
  expect(((b.x - a.x) / 1000) * 16).toBeLessThan(4); // a default unit's hard radius, 16, in CSS pixels: the crowd's size

  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview(page))?.units.length).toBe(columns * columns);
  const live: ColourRange = { min: [100, 160, 190], max: [170, 235, 255] }; // #8fd3ff at 0.85 over the floor
  const placed: ColourRange = { min: [200, 130, 40], max: [255, 190, 110] }; // a document unit, #f0a64a
  const { units: shown } = (await preview(page))!;
  for (const unit of [shown[0], shown[columns - 1], shown[450], shown[shown.length - 1]]) {
    await expect.poll(async () => (await planColoursNear(page, unit, 1, { live })).live).toBeGreaterThan(0);
    expect((await planColoursNear(page, unit, 1, { placed })).placed).toBe(0);
    // Half way between two units there is floor.
    expect((await planColoursNear(page, { x: unit.x + spacing / 2, y: unit.y + spacing / 2 }, 2, { live })).live).toBe(0);
  }

  await page.locator("#preview-stop").click();
  await expect.poll(() => preview(page)).toBeNull();
  await expect.poll(async () => (await planColoursNear(page, shown[450], 2, { placed })).placed).toBeGreaterThan(0);
  expect((await planColoursNear(page, shown[450], 1, { live })).live).toBe(0);
});
