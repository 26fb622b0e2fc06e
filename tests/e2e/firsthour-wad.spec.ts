// A WAD import without noise: the vertices the node builder left (on no
// sector loop) are one warning with its count, not one per vertex, and the
// import notes the status line counts are listed on the page.

import { expect, test } from "@playwright/test";
import { getDocument, openApp, waitReady } from "./helpers";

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
