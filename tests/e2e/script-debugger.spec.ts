// The script debugger as a level designer uses it (docs/scripting.md
// "Debugging"): type a script with a typo, read the diagnostic and apply its
// fix, click the gutter for a breakpoint, play: the world pauses on that line
// (the tick stops, the line is highlighted, the variables show), F10 steps a
// line, F5 continues to the next hit, Step back goes one tick back, Continue
// runs on to the breakpoint again; clearing it lets the world play on.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, openApp, twoRooms } from "./helpers";

const SOURCE = 'on start {\n  var n = 0\n  while n < 100000 {\n    n += 1\n    prnt("pass", n)\n    wait 1 tick\n  }\n}\n';
const FIXED = SOURCE.replace("prnt", "print");

const tick = (page: Page) => page.evaluate(() => window.wrightwood.preview()?.tick ?? -1);
const debugState = (page: Page) => page.evaluate(() => window.wrightwood.scriptPanel().debug);

/** Clicks the breakpoint gutter beside editor line `line` (1-based). */
async function clickGutter(page: Page, line: number): Promise<void> {
  const gutter = await page.locator("#script-editor .cm-breakpoint-gutter").boundingBox();
  const row = await page
    .locator("#script-editor .cm-line")
    .nth(line - 1)
    .boundingBox();
  if (!gutter || !row) throw new Error("the editor is not laid out");
  await page.mouse.click(gutter.x + gutter.width / 2, row.y + row.height / 2);
}

test("breakpoint, pause mid-tick, step, continue, step back one tick, continue", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms());
  await page.locator("#scripts-button").click();
  await page.locator("#script-add").click();
  await expect(page.locator("#script-editor .cm-content")).toBeFocused();
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText(SOURCE);

  // The typo's diagnostic, and its fix applied from the problem list.
  await expect(page.locator("#script-problems")).toContainText("error[S0201] main:5:5 unknown name `prnt`");
  await page.locator("#script-problems .script-fix").click();
  await expect(page.locator("#script-status")).toHaveText("No problems.");
  await expect.poll(async () => (await getDocument(page)).scripts[0]?.source).toBe(FIXED);

  // A breakpoint on the print (line 5): a red dot in the gutter.
  await clickGutter(page, 5);
  await expect(page.locator("#script-editor .cm-breakpoint.plain")).toHaveCount(1);
  await expect.poll(async () => (await debugState(page)).breakpoints).toEqual([{ file: "main", line: 5 }]);

  // Play: the world pauses at tick 1 on line 5, and stays there.
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  const where = page.locator("#script-debug-where");
  await expect(where).toHaveText("Paused at main:5 (breakpoint), tick 1.");
  await expect(page.locator("#script-editor .cm-debug-line")).toHaveText('    print("pass", n)');
  await expect(page.locator("#script-variables")).toContainText("n1");
  await expect(page.locator("#script-threads")).toContainText("thread 1 paused here; on start");
  await expect(page.locator("#script-stack")).toContainText("on start — main:5");
  const frozen = await tick(page);
  await page.waitForTimeout(400);
  expect(await tick(page)).toBe(frozen);
  await expect(page.locator("#script-console .script-log")).toHaveCount(0);

  // F10: the next line, the print done.
  await page.keyboard.press("F10");
  await expect(where).toHaveText("Paused at main:6 (step), tick 1.");
  await expect(page.locator("#script-console .script-log.print")).toHaveText(["1pass 1"]);
  // F5: on to the next pass, tick 2.
  await page.keyboard.press("F5");
  await expect(where).toHaveText("Paused at main:5 (breakpoint), tick 2.");
  await expect(page.locator("#script-variables")).toContainText("n2");

  // Step back one tick: the world is at the end of tick 1, its thread waiting.
  await page.locator("#debug-step-back").click();
  await expect(where).toHaveText("Paused at tick 1 (stepped back, between ticks).");
  await expect.poll(() => tick(page)).toBe(1);
  await expect(page.locator("#script-threads")).toContainText("thread 1 waiting 1 more tick");
  await expect(page.locator("#script-editor .cm-debug-line")).toHaveCount(0);

  // Continue: the world runs tick 2 again and pauses at the breakpoint, as the first time.
  await page.locator("#debug-continue").click();
  await expect(where).toHaveText("Paused at main:5 (breakpoint), tick 2.");
  await expect(page.locator("#script-variables")).toContainText("n2");

  // Without the breakpoint Continue plays on.
  await clickGutter(page, 5);
  await expect(page.locator("#script-editor .cm-breakpoint:not(.spacer)")).toHaveCount(0);
  await expect.poll(async () => (await debugState(page)).breakpoints).toEqual([]);
  await page.keyboard.press("F5");
  await expect(where).toHaveText("Click the gutter beside a line to set a breakpoint.");
  await expect.poll(() => tick(page)).toBeGreaterThan(10);
});

test("a log point added after the fact (right-click the gutter) prints for the ticks already played", async ({ page }) => {
  await openApp(page);
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms());
  await page.locator("#scripts-button").click();
  await page.locator("#script-add").click();
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText(FIXED);
  await expect(page.locator("#script-status")).toHaveText("No problems.");
  await expect.poll(async () => (await getDocument(page)).scripts[0]?.source).toBe(FIXED);
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  await expect.poll(() => tick(page)).toBeGreaterThan(6);
  await page.locator("#preview-play").click();
  // Paused: a frame already on its way may still land, so the tick is read once it holds.
  let played = -1;
  await expect
    .poll(
      async () => {
        const now = await tick(page);
        const held = now === played;
        played = now;
        return held;
      },
      { intervals: [250] },
    )
    .toBe(true);

  // Right-click beside line 5: the form; a log message makes it a log point (a green diamond).
  const gutter = await page.locator("#script-editor .cm-breakpoint-gutter").boundingBox();
  const row = await page.locator("#script-editor .cm-line").nth(4).boundingBox();
  await page.mouse.click(gutter!.x + gutter!.width / 2, row!.y + row!.height / 2, { button: "right" });
  await expect(page.locator("#script-breakpoint-edit")).toBeVisible();
  await page.locator("#breakpoint-log").fill("n is {n}, twice {n * 2}");
  await page.locator("#breakpoint-save").click();
  await expect(page.locator("#script-editor .cm-breakpoint.log")).toHaveCount(1);

  // One line per pass already played (one pass a tick from tick 1), and the world did not move.
  const lines = page.locator("#script-console .script-log.log .script-log-text");
  await expect(lines).toHaveCount(played);
  await expect(lines.first()).toHaveText("n is 1, twice 2");
  await expect(lines.last()).toHaveText(`n is ${played}, twice ${2 * played}`);
  expect(await tick(page)).toBe(played);
  await expect(page.locator("#script-debug-where")).toHaveText("1 breakpoint; the world runs.");
});
