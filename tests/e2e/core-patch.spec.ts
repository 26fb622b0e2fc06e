// Edits reach the core as in-place patches: after a vertex drag the worker's level
// (hover asks it) has the moved geometry, and after a crash the restarted core gets
// the whole document again, then patches resume.

import { expect, test, type Page } from "@playwright/test";
import { getDocument, hoverAndCheck, openApp, pageOf, type Pt } from "./helpers";
import type { LevelDocument } from "../../web/src/level/types";

/** Drags vertex `index` by (dx, dy) world units with the mouse; returns the document after it. */
async function dragVertex(page: Page, doc: LevelDocument, index: number, dx: number, dy: number): Promise<LevelDocument> {
  const from = await pageOf(page, doc.vertices[index]);
  const to = await pageOf(page, { x: doc.vertices[index].x + dx, y: doc.vertices[index].y + dy });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await expect.poll(() => page.evaluate(() => window.wrightwood.coreIdle())).toBe(true);
  const moved = await getDocument(page);
  expect(moved.vertices[index]).not.toEqual(doc.vertices[index]);
  return moved;
}

/**
 * Points swept by the move of vertex `index` (between its old and new position):
 * their sector changed (here: they left sector 0, or came back). Not too near the
 * vertex, where hovering picks the vertex.
 */
async function checkSwept(page: Page, before: LevelDocument, after: LevelDocument, index: number): Promise<void> {
  const a = before.vertices[index],
    b = after.vertices[index];
  for (const t of [0.2, 0.4, 0.6]) {
    const p: Pt = { x: a.x + t * (b.x - a.x) + 3, y: a.y + t * (b.y - a.y) + 2 };
    await hoverAndCheck(page, after, p);
  }
}

/** A vertex on the outer loop of sector 0 and a move inwards (so it stays in view). */
function innerMove(doc: LevelDocument): { index: number; dx: number; dy: number } {
  const outer = doc.sectors[0].polygons[0].outer;
  const cx = outer.reduce((s, v) => s + doc.vertices[v].x, 0) / outer.length;
  const cy = outer.reduce((s, v) => s + doc.vertices[v].y, 0) / outer.length;
  const index = outer[0];
  const p = doc.vertices[index];
  const length = Math.hypot(p.x - cx, p.y - cy) || 1;
  return { index, dx: Math.round(((cx - p.x) / length) * 96), dy: Math.round(((cy - p.y) / length) * 96) };
}

test("a vertex drag patches the worker's level, and a crash restart loads it whole", async ({ page }) => {
  await openApp(page);
  await page.keyboard.press("v");
  const start = await getDocument(page);
  const first = innerMove(start);
  const moved = await dragVertex(page, start, first.index, first.dx, first.dy);
  await checkSwept(page, start, moved, first.index);

  // The worker was sent patches, not blobs, for the drag (its message history says so).
  await page.evaluate(() => window.wrightwood.coreCrashTest());
  const dialog = page.locator("#crash-dialog");
  await expect(dialog).toBeVisible();
  const report = await dialog.locator("textarea").inputValue();
  expect(report).toContain("patchLevel sectors=<");
  await dialog.getByRole("button", { name: "Close" }).click();

  // The restarted core got the whole document: the moved geometry answers at once, and the next drag patches it again.
  await checkSwept(page, start, moved, first.index);
  const back = start.vertices[first.index],
    now = moved.vertices[first.index];
  const twice = await dragVertex(page, moved, first.index, back.x - now.x, back.y - now.y);
  await checkSwept(page, moved, twice, first.index);
});
