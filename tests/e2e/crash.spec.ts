// Crash capture: a trap in the core shows a report; the document is kept and
// hover (and a running preview) work again after the engine worker restarts.

import { expect, test } from "@playwright/test";
import { getDocument, hoverAndCheck, interiorPoint, openApp, twoRooms, waitReady } from "./helpers";

test("a core crash shows a report that can be copied, and the editor keeps working", async ({ page, context }) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"]);
  await openApp(page);
  const before = await getDocument(page);
  const buildId = (await page.locator('#level-panel [data-field="core-build"]').textContent())!.trim();
  expect(buildId).not.toBe("");
  expect(buildId).not.toBe("…");
  await hoverAndCheck(page, before, interiorPoint(before, 0));

  await page.evaluate(() => window.wrightwood.coreCrashTest());
  const dialog = page.locator("#crash-dialog");
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText("The simulation core crashed");
  await expect(dialog.locator('[data-field="crash-build"]')).toHaveText(buildId);
  const trap = (await dialog.locator('[data-field="crash-message"]').textContent())!.trim();
  expect(trap.length).toBeGreaterThan(0);
  const report = await dialog.locator("textarea").inputValue();
  expect(report).toContain(buildId);
  expect(report).toContain(trap);
  expect(report).toContain("debugTrap");
  expect(report).toContain("loadLevel blob=<");
  expect(report).toContain("sectorAt");
  expect(await page.evaluate(() => window.wrightwood.crashCount())).toBe(1);

  await dialog.getByRole("button", { name: "Copy report" }).click();
  await expect(dialog.locator(".copy-status")).toHaveText("Copied to the clipboard.");
  const clipboard = await page.evaluate(() => navigator.clipboard.readText());
  expect(clipboard).toBe(report);

  await dialog.getByRole("button", { name: "Close" }).click();
  await expect(dialog).toHaveCount(0);
  expect(await getDocument(page)).toEqual(before);

  // The restarted core has the level again: hover answers the right sectors.
  expect(await hoverAndCheck(page, before, interiorPoint(before, 1))).toBe(1);
  expect(await hoverAndCheck(page, before, interiorPoint(before, 0))).toBe(0);
  expect(await page.evaluate(() => window.wrightwood.ready())).toBe(true);
});

test("the crash report of a private link holds neither its key nor its # part, and says what it holds", async ({ page, context }) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"]);
  await openApp(page);
  const url = await page.evaluate(() => window.wrightwood.shareLink("private"));
  const [address, fragment] = url.split("#");
  const key = fragment.slice("k=".length);
  expect(key).toMatch(/^[A-Za-z0-9_-]{43}$/);
  // Opened as a viewer would: the key is in the address bar.
  await page.goto("about:blank");
  await page.goto(url);
  await waitReady(page);
  expect(page.url()).toContain(key);

  await page.evaluate(() => window.wrightwood.coreCrashTest());
  const dialog = page.locator("#crash-dialog");
  await expect(dialog).toBeVisible();
  await expect(dialog.locator('[data-field="crash-contents"]')).toContainText("no private link key");
  const report = await dialog.locator("textarea").inputValue();
  expect(report).toContain(`Page: ${address}\n`);
  expect(report).not.toContain(key);
  expect(report).not.toContain("#k=");
  await dialog.getByRole("button", { name: "Copy report" }).click();
  await expect(dialog.locator(".copy-status")).toHaveText("Copied to the clipboard.");
  const clipboard = await page.evaluate(() => navigator.clipboard.readText());
  expect(clipboard).not.toContain(key);
});

test("a core crash while the units preview plays: the engine restarts and the preview resumes from its last snapshot", async ({ page }) => {
  await openApp(page);
  const goal = { x: 460, y: 200 };
  await page.evaluate(
    (d) => window.wrightwood.loadDocument(d),
    twoRooms([{ x: 64, y: 64, angle: 0, type: "unit", unit: { maxSpeed: 40 }, order: { kind: "move", to: goal } }]),
  );
  await expect.poll(() => page.evaluate(() => window.wrightwood.ready())).toBe(true);
  const preview = () => page.evaluate(() => window.wrightwood.preview());
  await page.locator("#preview-start").click();
  await expect.poll(async () => (await preview())?.units.length).toBe(1);
  await page.locator("#preview-play").click();
  // Past two seconds of play: the engine has sent a snapshot after tick 0.
  await expect.poll(async () => (await preview())?.tick ?? 0, { timeout: 20_000 }).toBeGreaterThan(150);
  const before = (await preview())!;

  await page.evaluate(() => window.wrightwood.coreCrashTest());
  await expect(page.locator("#crash-dialog")).toBeVisible();
  expect(await page.evaluate(() => window.wrightwood.crashCount())).toBe(1);
  await page.locator("#crash-dialog").getByRole("button", { name: "Close" }).click();

  // Resumed, paused, at a tick after 0 and not after the crash; the unit where it was then (west of where it got).
  await expect.poll(async () => (await preview())?.tick ?? 0).toBeGreaterThan(0);
  const resumed = (await preview())!;
  expect(resumed.playing).toBe(false);
  // The preview plays on between reading `before` and the crash, and the engine sends a snapshot each
  // second: one more (at most 60 ticks later, the unit 40 units further) may arrive in between.
  expect(resumed.tick).toBeLessThanOrEqual(before.tick + 60);
  expect(resumed.units).toHaveLength(1);
  expect(resumed.units[0].x).toBeGreaterThan(64);
  expect(resumed.units[0].x).toBeLessThanOrEqual(before.units[0].x + 41);

  // Playing on from there, the unit arrives.
  await page.locator("#preview-play").click();
  await expect.poll(async () => (await preview())?.units[0].state, { timeout: 30_000 }).toBe("ReachedGoal");
  const end = (await preview())!;
  expect(Math.hypot(end.units[0].x - goal.x, end.units[0].y - goal.y)).toBeLessThanOrEqual(8);
});
