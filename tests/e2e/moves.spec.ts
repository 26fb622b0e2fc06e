// The move editor as a designer uses it: a new move, two keys added on the
// timeline, one target dragged with the gizmo, the swing played, the sword tip
// seen passing its targets, undo, and the move saved with the level.
import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp, planColoursNear, twoRooms } from "./helpers";

async function panel(page: Page) {
  return page.evaluate(() => window.wrightwood.movePanel());
}

/** The closest the simulated tip comes to a key's target within 0.2 s of the key, m. */
async function tipMiss(page: Page, key: number): Promise<number> {
  return page.evaluate((k) => {
    const doc = window.wrightwood.document()!;
    const move = doc.moves[0];
    const locate = window.wrightwood.moveLocate();
    const target = locate.targetOf("swordTip", k)!;
    const t = move.tracks.swordTip[k].t;
    let best = Infinity;
    for (let time = Math.max(0, t - 0.2); time <= t + 0.2; time += 1 / 60) {
      const tip = locate.tipAt(time)!;
      best = Math.min(best, Math.hypot(tip[0] - target[0], tip[1] - target[1], tip[2] - target[2]));
    }
    return best;
  }, key);
}

async function simulated(page: Page, since: string | undefined): Promise<string> {
  await expect.poll(async () => (await panel(page)).simulation?.hash ?? "", { timeout: 15_000 }).not.toBe(since ?? "");
  return (await panel(page)).simulation!.hash;
}

/**
 * In the open level, as a designer: a new move, keys at 0.4 s and 0.9 s added on the
 * timeline rows of the tip and the grip, set out to the left and across to the right, and
 * the last tip target dragged up with the gizmo. Returns the simulation's hash and the
 * dragged key's target before and after the drag.
 */
async function buildSwing(page: Page): Promise<{ hash: string; before: number[]; after: number[] }> {
  await page.locator("#moves-button").click();
  await expect(page.locator("#move-pane")).toBeVisible();
  await page.locator("#move-new").click();
  let hash = await simulated(page, undefined);
  await page.locator("#move-opponent").uncheck(); // the swing alone: a dummy in reach would stop the blade
  hash = await simulated(page, hash);
  expect((await getDocument(page)).moves.map((m) => m.name)).toEqual(["move"]);

  // Keys at 0.4 s and 0.9 s on the sword tip and grip rows, each added by a double-click.
  for (const track of ["swordTip", "rightHand"] as const) {
    for (const t of [0.4, 0.9]) {
      const at = await page.evaluate(([row, time]) => window.wrightwood.moveLocate().rowPoint(row, time), [track, t] as const);
      await page.mouse.dblclick(at.x, at.y);
      hash = await simulated(page, hash);
    }
  }
  let doc = await getDocument(page);
  expect(doc.moves[0].tracks.swordTip.map((k) => k.t)).toEqual([0, 0.4, 0.9]);
  expect(doc.moves[0].tracks.rightHand.map((k) => k.t)).toEqual([0, 0.4, 0.9]);

  // Out to the left, then across to the right, by the key fields.
  const setKey = async (track: "swordTip" | "rightHand", key: number, at: number[]) => {
    const p = await page.evaluate(([row, k]) => window.wrightwood.moveLocate().keyPoint(row, k)!, [track, key] as const);
    await page.mouse.click(p.x, p.y);
    await expect.poll(async () => (await panel(page)).selectedKeys).toEqual([{ move: 0, track, key }]);
    for (const [i, axis] of ["x", "y", "z"].entries()) {
      await page.locator(`#move-key-${axis}`).fill(String(at[i]));
      await page.locator(`#move-key-${axis}`).press("Enter");
    }
    hash = await simulated(page, hash);
  };
  await setKey("rightHand", 1, [0.4, 0.05, 0.35]);
  await setKey("rightHand", 2, [0.4, -0.35, 0.35]);
  await setKey("swordTip", 1, [0.95, 0.75, 0.85]);
  await setKey("swordTip", 2, [0.95, -1.05, 0.85]);

  // The gizmo on the second key: dragging its centre moves the target in the view plane.
  const before = (await getDocument(page)).moves[0].tracks.swordTip[2].at;
  const gizmo = await page.evaluate(() => window.wrightwood.moveLocate().gizmo());
  expect(gizmo).not.toBeNull();
  await page.mouse.move(gizmo!.x, gizmo!.y);
  await page.mouse.down();
  for (let i = 1; i <= 4; i++) await page.mouse.move(gizmo!.x, gizmo!.y - 4 * i);
  await page.mouse.up();
  hash = await simulated(page, hash);
  doc = await getDocument(page);
  const after = doc.moves[0].tracks.swordTip[2].at;
  expect(after[2]).toBeGreaterThan(before[2] + 0.01); // dragged up the screen: the target rose
  expect(doc.moves[0].tracks.swordTip[2].t).toBe(0.9);
  return { hash, before, after };
}

test("a swing made on the timeline and with the gizmo plays, passes its targets, undoes and saves", async ({ page }) => {
  await openApp(page);
  const { before, after } = await buildSwing(page);

  // The simulated tip passes near both targets (a sword's finite strength: near, not on).
  expect(await tipMiss(page, 1)).toBeLessThan(0.25);
  expect(await tipMiss(page, 2)).toBeLessThan(0.25);
  const state = await panel(page);
  expect(state.simulation!.fastestTip).toBeGreaterThan(2);

  // The intent ghost: where the drives ask the tip to be, hung from the simulated pelvis: near each target, as the body
  // is (the bind pose would miss by about a metre).
  expect(state.ghost).toBe(true);
  const intentMiss = (key: number) =>
    page.evaluate((k) => {
      const locate = window.wrightwood.moveLocate();
      const target = locate.targetOf("swordTip", k)!;
      const tip = locate.intentTipAt(window.wrightwood.document()!.moves[0].tracks.swordTip[k].t)!;
      return Math.hypot(tip[0] - target[0], tip[1] - target[1], tip[2] - target[2]);
    }, key);
  for (const key of [1, 2]) expect(await intentMiss(key)).toBeLessThan(0.25);
  await page.locator("#move-ghost").uncheck();
  expect((await panel(page)).ghost).toBe(false);
  await page.locator("#move-ghost").check();
  expect((await panel(page)).ghost).toBe(true);

  // Undo takes back the gizmo drag as one step.
  await page.locator("#plan-canvas").focus();
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).moves[0].tracks.swordTip[2].at).toEqual(before);
  await page.keyboard.press("Control+Shift+z");
  await expect.poll(async () => (await getDocument(page)).moves[0].tracks.swordTip[2].at).toEqual(after);

  // Play runs the playhead over the move.
  await page.locator("#move-play").click();
  await expect.poll(async () => (await panel(page)).time, { timeout: 5_000 }).toBeGreaterThan(0.3);
  await page.locator("#move-play").click();

  // Shift+drag on the ruler marks a range; Loop then plays only it.
  const from = await page.evaluate(() => window.wrightwood.moveLocate().rowPoint("rightHand", 0.5));
  const to = await page.evaluate(() => window.wrightwood.moveLocate().rowPoint("rightHand", 1.0));
  const rulerY = from.y - 30; // the ruler above the first row
  await page.keyboard.down("Shift");
  await page.mouse.move(from.x, rulerY);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, rulerY);
  await page.mouse.move(to.x, rulerY);
  await page.mouse.up();
  await page.keyboard.up("Shift");
  expect((await panel(page)).loopRange).toEqual([0.5, 1]);
  await page.locator("#move-play").click();
  const seen: number[] = [];
  for (let i = 0; i < 12; i++) {
    await page.waitForTimeout(120);
    seen.push((await panel(page)).time);
  }
  await page.locator("#move-play").click();
  expect(Math.min(...seen)).toBeGreaterThanOrEqual(0.5 - 1e-9);
  expect(Math.max(...seen)).toBeLessThanOrEqual(1.0 + 1e-9);

  // Saved with the level: the downloaded file holds the move and validates.
  const download = page.waitForEvent("download");
  await page.locator("#save-file").click();
  const file = await (await download).path();
  const saved = JSON.parse(await (await import("node:fs/promises")).readFile(file!, "utf8"));
  expect(saved.moves[0].tracks.swordTip.length).toBe(3);
  expect(saved.moves[0].tracks.rightHand.length).toBe(3);
  expect(saved.moves[0].tracks.swordTip[2].at).toEqual(after);
});

test("the duel's slash hits the dummy opponent, and a missed key says why", async ({ page }) => {
  await openApp(page);
  await page.locator("#sample-select").selectOption({ label: "Duel (moves)" });
  await expect.poll(async () => (await getDocument(page)).moves.length).toBe(3);
  await page.locator("#moves-button").click();
  await simulated(page, undefined);
  const state = await panel(page);
  expect(state.move).toBe("slash_lr");
  expect(state.simulation!.hits).toBeGreaterThan(0);
  await expect(page.locator("#move-info")).toContainText("on the opponent");

  // Exported as binary glTF, it reads back in three.js's loader with a sample per tick.
  const download = page.waitForEvent("download");
  await page.locator("#move-export").click();
  const gltfPath = await (await download).path();
  const glb = await (await import("node:fs/promises")).readFile(gltfPath!);
  expect(glb.subarray(0, 4).toString("latin1")).toBe("glTF");
  const read = await page.evaluate((base64) => window.wrightwood.readGltf(base64), glb.toString("base64"));
  expect(read.animations.map((a) => a.name)).toEqual(["slash_lr"]);
  expect(read.animations[0].samples.length).toBe(2 * 17); // a translation and a rotation per body
  expect(new Set(read.animations[0].samples)).toEqual(new Set([state.simulation!.ticks + 1]));
  const bodies = read.nodes.filter((n) => /^slash_lr_[A-Za-z]+$/.test(n) && n !== "slash_lr_root");
  expect(new Set(bodies).size).toBe(17);
  const extras = read.extras as { wrightwood: { frames: number; hits: unknown[] } };
  expect(extras.wrightwood.frames).toBe(state.simulation!.ticks + 1);
  expect(extras.wrightwood.hits.length).toBe(state.simulation!.hits);

  // A key pushed out of reach is flagged with a sentence.
  const p = await page.evaluate(() => window.wrightwood.moveLocate().keyPoint("rightHand", 1)!);
  await page.mouse.click(p.x, p.y);
  await page.locator("#move-key-x").fill("1.6");
  await page.locator("#move-key-x").press("Enter");
  await expect(page.locator("#move-flags li").first()).toContainText("Right hand key at 0.40 s: missed by", { timeout: 15_000 });

  // A time past the move's end is refused, and its field shows the key's own time again.
  await page.locator("#move-key-t").fill("9");
  await page.locator("#move-key-t").press("Enter");
  await expect(page.locator("#move-key-t")).toHaveValue("0.4");
  expect((await getDocument(page)).moves[0].tracks.rightHand[1].t).toBe(0.4);
});

/**
 * The preview's characters over `ms` of wall time, once a frame: for each sample the tick
 * and, per unit with a character, its sword tip relative to its pelvis (map units).
 */
async function swordSamples(page: Page, ms: number) {
  return page.evaluate(async (span) => {
    const samples: { tick: number; unit: number; move: number; tip: number[] }[] = [];
    const end = performance.now() + span;
    while (performance.now() < end) {
      const p = window.wrightwood.preview();
      for (const c of p?.characters ?? []) samples.push({ tick: p!.tick, unit: c.unit, move: c.move, tip: c.tip.map((v, i) => v - c.pelvis[i]) });
      await new Promise((r) => requestAnimationFrame(r));
    }
    return samples;
  }, ms);
}

test("the swing made in the editor plays on a unit in a level, from an order and from a script", async ({ page }) => {
  // The move is made in the level it will play in (two rooms), then saved.
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms());
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.name)).toBe("Two rooms");
  const { after } = await buildSwing(page);
  expect(await tipMiss(page, 1)).toBeLessThan(0.25);
  expect(await tipMiss(page, 2)).toBeLessThan(0.25);
  const download = page.waitForEvent("download");
  await page.locator("#save-file").click();
  const saved = JSON.parse(await (await import("node:fs/promises")).readFile((await (await download).path())!, "utf8"));
  expect(saved.moves.map((m: { name: string }) => m.name)).toEqual(["move"]);

  // The saved file, with two swordsmen and a script for the second, opened as a file.
  const level = {
    ...saved,
    things: [...saved.things, { type: "unit", x: 64, y: 64, angle: 0 }, { type: "unit", x: 64, y: 192, angle: 0 }],
    scripts: [{ name: "swing", source: 'on start {\n  play(unit 1, "move")\n}\n' }],
  };
  await page.locator("#file-input").setInputFiles({ name: "swing.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(level)) });
  await expect.poll(async () => (await getDocument(page)).things.filter((t) => t.type === "unit").length).toBe(2);
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready() && window.wrightwood.planDrawn())).toBe(true);
  const unitThing = (await getDocument(page)).things.findIndex((t) => t.type === "unit");

  // The first unit's order, from the Units panel's Play move picker: stored in the level.
  await page.keyboard.press("t");
  // The page never scrolls sideways (a top bar wider than the window scrolls itself), so plan clicks land.
  expect(await page.evaluate(() => window.scrollX)).toBe(0);
  await click(page, { x: 64, y: 64 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([unitThing]);
  await page.locator("#order-play").selectOption("move");
  await expect.poll(async () => (await getDocument(page)).things[unitThing].order).toEqual({ kind: "play", move: "move" });

  // Played in the preview: both swordsmen swing, the tip out to the left near the first
  // target, then across to the right near the second (targets in the pelvis frame, the
  // units facing +x: the map's axes), the order's and the script's alike.
  // The plan view draws a swordsman's body from above (tan) once it has a character.
  const TAN = { min: [0xb9, 0xa7, 0x8c], max: [0xd9, 0xc7, 0xac] } as { min: [number, number, number]; max: [number, number, number] };
  const tanNear = async (p: { x: number; y: number }) => (await planColoursNear(page, p, 40, { tan: TAN })).tan;
  expect(await tanNear({ x: 64, y: 192 })).toBe(0);
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.preview()))?.units.length).toBe(2);
  await page.locator("#preview-play").click();
  const samples = await swordSamples(page, 2500);
  const M = 32; // map units per metre
  const targets = [
    { t: 0.4, at: [0.95, 0.75, 0.85] },
    { t: 0.9, at: after },
  ];
  for (const unit of [0, 1]) {
    const mine = samples.filter((s) => s.unit === unit);
    expect(mine.length).toBeGreaterThan(30);
    expect(mine.some((s) => s.move === 0)).toBe(true);
    for (const target of targets) {
      const near = mine.filter((s) => Math.abs(s.tick / 60 - target.t) <= 0.25);
      expect(near.length).toBeGreaterThan(0);
      // The pelvis stands about where the move view's does: compare in the horizontal plane
      // and the height above the pelvis, with the editor's tolerance and a little more.
      const miss = Math.min(...near.map((s) => Math.hypot(s.tip[0] - target.at[0] * M, s.tip[1] - target.at[1] * M, s.tip[2] - target.at[2] * M)));
      expect(miss, `unit ${unit}'s tip near the key at ${target.t} s`).toBeLessThan(0.35 * M);
    }
    // Left, then right: the sweep spans more than a metre across.
    const lateral = mine.map((s) => s.tip[1]);
    expect(Math.max(...lateral) - Math.min(...lateral)).toBeGreaterThan(M);
  }

  await page.locator("#preview-play").click(); // pause
  await expect.poll(() => tanNear({ x: 64, y: 192 })).toBeGreaterThan(5);

  // A preview order: the second unit, selected where it stands, plays the move again now.
  const before = (await page.evaluate(() => window.wrightwood.preview()))!;
  expect(before.characters.find((c) => c.unit === 1)!.move).toBe(-1); // the 1.5 s swing ended
  await click(page, { x: 64, y: 192 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().things)).toEqual([unitThing + 1]);
  await page.locator("#preview-play-move").selectOption("move");
  await page.locator("#preview-step").click();
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.preview()))!.characters.find((c) => c.unit === 1)!.move).toBe(0);
  expect((await page.evaluate(() => window.wrightwood.preview()))!.inspected?.order).toContain('play move "move"');
  // The level is unchanged: only the first unit's stored order.
  expect((await getDocument(page)).things[unitThing + 1].order).toBeUndefined();

  // An edit in the Moves panel (still open) while the preview runs reaches its world's library.
  await page.locator("#move-duration").fill("2");
  await page.locator("#move-duration").press("Enter");
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.preview()))!.lastEdit?.moves).toBe(1);
  expect((await page.evaluate(() => window.wrightwood.preview()))!.lastEdit!.errors).toEqual([]);
});

test("a move set to start after another re-simulates from that move's end pose; undo takes it back", async ({ page }) => {
  await openApp(page);
  await page.locator("#sample-select").selectOption({ label: "Duel (moves)" });
  await expect.poll(async () => (await getDocument(page)).moves.length).toBe(3);
  await page.locator("#moves-button").click();
  const slash = await simulated(page, undefined);
  // Where the slash leaves the tip (without the dummy: the chain plays alone).
  await page.locator("#move-opponent").uncheck();
  const slashAlone = await simulated(page, slash);
  const slashEnd = await page.evaluate(() => window.wrightwood.moveLocate().tipAt(1.5)!);
  await page.locator("#move-select").selectOption("thrust");
  const alone = await simulated(page, slashAlone);
  const startTip = async () => page.evaluate(() => window.wrightwood.moveLocate().tipAt(0)!);
  const fromGuard = await startTip();
  await page.locator("#move-after").selectOption("slash_lr");
  await expect.poll(async () => (await getDocument(page)).moves.find((m) => m.name === "thrust")!.after).toBe("slash_lr");
  const chained = await simulated(page, alone);
  expect(chained).not.toBe(alone);
  // It starts where the slash ends, not in the thrust's own settled first pose.
  const fromSlash = await startTip();
  expect(fromSlash).toEqual(slashEnd);
  expect(Math.hypot(fromSlash[0] - fromGuard[0], fromSlash[1] - fromGuard[1], fromSlash[2] - fromGuard[2])).toBeGreaterThan(0.01);
  await page.locator("#plan-canvas").focus();
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).moves.find((m) => m.name === "thrust")!.after).toBeUndefined();
  expect(await simulated(page, chained)).toBe(alone);
});
