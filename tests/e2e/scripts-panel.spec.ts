// The Scripts panel as a level designer uses it: write a script with a typo,
// read the diagnostic (text and gutter mark), fix it with one click, run the
// level and read its print in the console; undo a pause of typing in one step;
// complete a sector name; and keep the map's shortcuts out of the editor while
// Escape gives the keyboard back to the map; edit a script while the level plays.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp, twoRooms } from "./helpers";

/** Two rooms, the east one named "east". */
async function openNamedRooms(page: Page): Promise<void> {
  await openApp(page);
  const doc = twoRooms();
  (doc.sectors[1] as { name?: string }).name = "east";
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
}

/** Opens the panel, adds a script and waits for its editor to have the keyboard. */
async function addScript(page: Page): Promise<void> {
  await page.locator("#scripts-button").click();
  await expect(page.locator("#script-pane")).toBeVisible();
  await expect(page.locator("#script-pane")).toContainText("This level has no scripts");
  await page.locator("#script-add").click();
  await expect(page.locator("#script-editor .cm-content")).toBeFocused();
  await expect.poll(async () => (await getDocument(page)).scripts.map((s) => s.name)).toEqual(["main"]);
}

const panel = (page: Page) => page.evaluate(() => window.wrightwood.scriptPanel());
const source = async (page: Page) => (await getDocument(page)).scripts[0]?.source;

test("a typo in a built-in: the diagnostic, its one-click fix, and the running level's print", async ({ page }) => {
  await openNamedRooms(page);
  await addScript(page);
  const content = page.locator("#script-editor .cm-content");
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText('on start {\n  prnt("hello from", tick())\n}\n');

  // The diagnostic: a gutter mark on line 2, the status line, the list, and the full text on hover.
  const marker = page.locator("#script-editor .cm-lint-marker-error");
  await expect(marker).toHaveCount(1);
  await expect(page.locator("#script-editor .cm-gutter-lint .cm-lint-marker-error")).toBeVisible();
  await expect(page.locator("#script-status")).toHaveText(/^1 error/);
  await expect(page.locator("#script-problems")).toContainText("error[S0201] main:2:3 unknown name `prnt`");
  await page.locator("#script-editor .cm-lintRange-error").hover();
  const tooltip = page.locator(".cm-tooltip-lint");
  await expect(tooltip).toContainText("error[S0201]: unknown name `prnt`");
  await expect(tooltip).toContainText("--> main:2:3");
  await expect(tooltip).toContainText("^^^^ not found in this scope");
  await expect(tooltip).toContainText("did you mean `print` (built-in)?");

  // One click applies the suggestion; the error goes, and the text reaches the document.
  await tooltip.locator(".cm-diagnosticAction").click();
  await expect(content).toContainText('print("hello from", tick())');
  await expect(page.locator("#script-status")).toHaveText("No problems.");
  await expect(marker).toHaveCount(0);
  await expect.poll(() => source(page)).toBe('on start {\n  print("hello from", tick())\n}\n');

  // The running world runs the fixed script: its print shows in the console.
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  const line = page.locator("#script-console .script-log.print").first();
  await expect(line).toContainText(/hello from \d+/);
  expect((await panel(page)).log[0]).toMatchObject({ kind: "print", text: expect.stringMatching(/^hello from \d+$/) });

  // A runtime error in the edited script reaches the console too, and a click on it shows its line.
  await content.click();
  await page.keyboard.press("ControlOrMeta+End");
  await page.keyboard.insertText("on every 10 ticks {\n  var n = 1\n  print(n + [1])\n}\n");
  await expect.poll(() => source(page)).toContain("print(n + [1])");
  const error = page.locator("#script-console .script-log.error").first();
  await expect(error).toContainText("main:6: cannot add");
  await page.locator("#preview-stop").click();
  await error.click();
  await expect(page.locator("#script-editor .cm-activeLine")).toHaveText("  print(n + [1])");
});

test("a script edited while the level plays takes over at once: the loop goes on in the new code, a changed one stops and says so", async ({ page }) => {
  await openNamedRooms(page);
  await addScript(page);
  const loop = (word: string, waits: string) => `var count = 0\n\non start {\n  while true {\n    count += 1\n    print("${word}", count)\n${waits}  }\n}\n`;
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText(loop("old", "    wait 20 ticks\n"));
  await expect.poll(() => source(page)).toContain('print("old", count)');
  await page.locator("#preview-start").click();
  await page.locator("#preview-play").click();
  const prints = async () => (await panel(page)).log.filter((l) => l.kind === "print").map((l) => l.text);
  await expect.poll(prints).toContain("old 2");

  // The same waits, another message: the thread moves to the new code and its count goes on.
  const tick = (await page.evaluate(() => window.wrightwood.preview()!.tick)) as number;
  await page.locator("#script-editor .cm-content").click();
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText(loop("new", "    wait 20 ticks\n"));
  await expect.poll(async () => (await prints()).find((t) => t.startsWith("new"))).toMatch(/^new \d+$/);
  const firstNew = (await prints()).find((t) => t.startsWith("new"))!;
  expect(Number(firstNew.split(" ")[1])).toBeGreaterThan(2); // not a restart: count kept its value
  expect((await prints()).filter((t) => t === "old 1")).toHaveLength(1); // on start did not run again
  expect((await page.evaluate(() => window.wrightwood.preview()!.tick)) as number).toBeGreaterThan(tick);

  // Another wait in the loop: the thread cannot move; the console says which and why.
  await page.locator("#script-editor .cm-content").click();
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText(loop("twice", "    wait 10 ticks\n    wait 10 ticks\n"));
  const stopped = page.locator("#script-console .script-log.error").filter({ hasText: "script edit: thread" });
  await expect(stopped).toContainText(/thread \d+ \(on start, started at tick 1\) main:\d+: stopped: the code changed where it waits/);
  expect(await prints()).not.toContainEqual(expect.stringMatching(/^twice/));
});

test("Ctrl+Z in the editor undoes a pause of typing through the app's history; Ctrl+Shift+Z redoes it", async ({ page }) => {
  await openNamedRooms(page);
  await addScript(page);
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText("on start {\n}\n");
  await expect.poll(() => source(page)).toBe("on start {\n}\n");
  // Several keystrokes, one pause: one undo step.
  await page.keyboard.press("ArrowUp");
  await page.keyboard.press("ArrowUp");
  await page.keyboard.press("End");
  await page.keyboard.type('\nraise("alarm")', { delay: 20 });
  await expect.poll(() => source(page)).toContain('raise("alarm")');
  await page.keyboard.press("ControlOrMeta+z");
  await expect.poll(() => source(page)).toBe("on start {\n}\n");
  expect((await panel(page)).text).toBe("on start {\n}\n");
  await expect(page.locator("#script-editor .cm-content")).toBeFocused();
  await page.keyboard.press("ControlOrMeta+Shift+KeyZ");
  await expect.poll(() => source(page)).toContain('raise("alarm")');
  await expect.poll(async () => (await panel(page)).text).toContain('raise("alarm")');
});

test("completion of sector names and hover docs of built-ins", async ({ page }) => {
  await openNamedRooms(page);
  await addScript(page);
  await page.keyboard.press("ControlOrMeta+a");
  await page.keyboard.insertText("on enter sector ");
  await page.keyboard.type('"ea');
  const options = page.locator(".cm-tooltip-autocomplete li");
  await options.filter({ hasText: "east" }).click();
  // Past the closing quote the editor put in.
  await page.keyboard.press("End");
  await page.keyboard.insertText(' {\n  move_floor(sector "east", 64, 32)\n}\n');
  await expect(page.locator("#script-editor .cm-content")).toContainText('on enter sector "east" {');
  await expect(page.locator("#script-status")).toHaveText("No problems.");
  await page.locator("#script-editor .cm-content").getByText("move_floor").hover();
  await expect(page.locator(".cm-script-doc")).toContainText("move_floor(sector or list, height, speed)");
  // A sector name's doc gives its facts and shows the sector on the map.
  await page.locator("#script-editor .cm-line").nth(1).getByText('"east"').hover();
  await expect(page.locator(".cm-script-doc")).toContainText("sector 1: floor 16, ceiling 128, light 160");
  await expect.poll(async () => (await panel(page)).shownSector).toBe(1);
});

test("letters typed in the editor stay there; Escape gives the keyboard back to the map", async ({ page }) => {
  await openNamedRooms(page);
  await page.keyboard.press("s");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
  await addScript(page);
  await page.keyboard.press("ControlOrMeta+End");
  await page.keyboard.type("// draw vertices things");
  // None of d, v, t, s reached the map.
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
  await expect(page.locator("#script-editor .cm-content")).toContainText("// draw vertices things");
  await page.keyboard.press("Escape");
  await expect(page.locator("#plan-canvas")).toBeFocused();
  // Leaving the editor committed the typing at once.
  expect(await source(page)).toContain("// draw vertices things");
  await page.keyboard.press("v");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("vertices");
  await page.keyboard.press("d");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("draw");
});

test("right-click a sector, Add handler: the skeleton is written into the script and the editor has the keyboard", async ({ page }) => {
  await openNamedRooms(page);
  // The west room has no name: the handler names it.
  await click(page, { x: 64, y: 200 }, { button: "right" });
  const menu = page.getByRole("menu");
  await expect(menu).toContainText("Add a handler on sector 0 (names it sector0)");
  await menu.getByRole("menuitem", { name: "on enter sector …" }).click();
  await expect(page.locator("#script-pane")).toBeVisible();
  await expect(page.locator("#script-editor .cm-content")).toBeFocused();
  await expect.poll(async () => (await getDocument(page)).scripts).toEqual([{ name: "main", source: 'on enter sector "sector0" (who) {\n  \n}\n' }]);
  expect((await getDocument(page)).sectors[0].name).toBe("sector0");
  // The plan view marks the sector as one a handler wakes on.
  expect((await panel(page)).markedSectors).toEqual([0]);
  // The caret is in the body.
  await page.keyboard.type('print("welcome")');
  await expect.poll(() => source(page)).toBe('on enter sector "sector0" (who) {\n  print("welcome")\n}\n');
  await expect(page.locator("#script-status")).toHaveText("No problems.");

  // A named sector keeps its name; the handler goes after the first.
  await page.keyboard.press("Escape");
  await click(page, { x: 300, y: 40 }, { button: "right" });
  await page.getByRole("menu").getByRole("menuitem", { name: "on leave sector …" }).click();
  await expect.poll(() => source(page)).toContain('}\n\non leave sector "east" (who) {\n  \n}\n');
  expect((await panel(page)).markedSectors).toEqual([0, 1]);
});
