// A WAD import without noise: the vertices the node builder left (on no
// sector loop) are one warning with its count, not one per vertex, and the
// import notes the status line counts are listed on the page.

import { expect, test } from "@playwright/test";
import { getDocument, openApp, planColoursNear, twoRooms, waitReady } from "./helpers";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

test("freedoom2 MAP01: unused vertices are one counted warning and the import notes are listed", async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page);
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  const picker = page.locator("#map-picker");
  await expect(picker).toBeVisible({ timeout: 20_000 });
  await picker.locator('.map-item[data-map="MAP01"]').click();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 30_000 }).toContain("MAP01");
  await waitReady(page);

  // The test's own count of vertices no loop uses.
  const doc = await getDocument(page);
  const used = new Set(doc.sectors.flatMap((s) => s.polygons.flatMap((p) => [p.outer, ...p.holes].flat())));
  const unused = doc.vertices.length - used.size;
  expect(unused).toBeGreaterThan(10);

  const issues = page.locator('#issues-panel .issue[data-code="unused-vertex"]');
  await expect(issues).toHaveCount(1);
  await expect(issues).toContainText(`${unused} vertices are on no sector loop`);
  await expect(page.locator("#problems .problem-message", { hasText: "is on no sector loop" })).toHaveCount(0);

  // The import notes: counted in the status line, listed on the page.
  const status = (await page.locator("#status-message").textContent())!;
  const notes = Number(/(\d+) import notes?/.exec(status)?.[1] ?? 0);
  expect(notes).toBeGreaterThan(0);
  await expect(page.locator("#import-notes summary")).toHaveText(`${notes} import note${notes === 1 ? "" : "s"}`);
  await page.locator("#import-notes summary").click();
  await expect(page.locator("#import-notes li")).toHaveCount(notes);

  // The one warning's quick fix removes them all, in one undo step.
  await issues.locator(".issue-fix").click();
  await expect.poll(async () => (await getDocument(page)).vertices.length).toBe(used.size);
  await expect(issues).toHaveCount(0);
});

test("things are drawn by kind, with a legend of what the level has", async ({ page }) => {
  await openApp(page);
  const imp = { x: 96, y: 192, angle: 0, type: "doom:3001" };
  const stimpack = { x: 192, y: 64, angle: 0, type: "doom:2011" };
  const barrel = { x: 300, y: 200, angle: 0, type: "doom:2035" };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), twoRooms([imp, stimpack, barrel]));
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.name)).toBe("Two rooms");
  const legend = page.locator("#thing-legend");
  await expect(legend).toBeVisible();
  const count = (kind: string) => legend.locator(`li[data-kind="${kind}"]`).getAttribute("data-count");
  expect([await count("player"), await count("monster"), await count("item"), await count("decoration")]).toEqual(["1", "1", "1", "1"]);
  await expect(legend.locator('li[data-kind="monster"]')).toHaveText("Monsters 1");

  // The imp is drawn red and the stimpack blue, as the legend says.
  const colourNear = (p: { x: number; y: number }) =>
    planColoursNear(page, p, 8, { red: { min: [231, 0, 0], max: [255, 129, 129] }, blue: { min: [0, 171, 231], max: [119, 255, 255] } });
  await expect.poll(async () => (await colourNear(imp)).red).toBeGreaterThan(3);
  expect((await colourNear(imp)).blue).toBe(0);
  expect((await colourNear(stimpack)).blue).toBeGreaterThan(3);

  // A level without things shows no legend.
  const empty = twoRooms();
  empty.things = [];
  await page.evaluate((d) => window.wrightwood.loadDocument(d), empty);
  await expect(legend).toBeHidden();
});
