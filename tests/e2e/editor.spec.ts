// The sector editor, acted on as a person does: mouse and keyboard on the plan
// view (placed with worldToScreen), then the document is checked.

import { expect, test, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import { click, drawPolygon, getDocument, openApp, pageOf, type Pt } from "./helpers";

test.use({ permissions: ["clipboard-read", "clipboard-write"] });

/** An empty level, loaded through the test API so drawing starts from nothing. */
const EMPTY = { format: "wrightwood-level", version: 1, name: "Empty", vertices: [], edges: [], sectors: [], things: [], scripts: [], moves: [] };

async function openEmpty(page: Page): Promise<void> {
  await openApp(page);
  await page.evaluate((doc) => window.wrightwood.loadDocument(doc), EMPTY);
  // Frame world (-64..640, -64..640) or so: zoom so that clicks land on whole grid points.
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()!.sectors.length)).toBe(0);
}

/** Loop edges as directed "a>b" strings, per sector. */
function directedEdges(doc: LevelDocument, s: number): Set<string> {
  const out = new Set<string>();
  for (const polygon of doc.sectors[s].polygons) {
    for (const loop of [polygon.outer, ...polygon.holes]) loop.forEach((v, k) => out.add(`${v}>${loop[(k + 1) % loop.length]}`));
  }
  return out;
}

/** Vertex pairs that one sector runs a→b and another b→a: the portals, computed from the document. */
function sharedPairs(doc: LevelDocument, s: number, t: number): string[] {
  const theirs = directedEdges(doc, t);
  return [...directedEdges(doc, s)].filter((e) => {
    const [a, b] = e.split(">");
    return theirs.has(`${b}>${a}`);
  });
}

const ROOM_A: Pt[] = [
  { x: 0, y: 0 },
  { x: 256, y: 0 },
  { x: 256, y: 256 },
  { x: 0, y: 256 },
];
const ROOM_B: Pt[] = [
  { x: 256, y: 0 },
  { x: 512, y: 0 },
  { x: 512, y: 256 },
  { x: 256, y: 256 },
];

/** The empty level is fitted as the box -512..512; the rooms lie inside it, large enough to click on. */
async function frame(page: Page): Promise<void> {
  const a = await pageOf(page, { x: 0, y: 0 });
  const b = await pageOf(page, { x: 512, y: 256 });
  expect(b.x - a.x).toBeGreaterThan(100);
}

test("draw two rooms sharing a wall: the shared wall becomes a portal", async ({ page }) => {
  await openEmpty(page);
  await frame(page);
  await drawPolygon(page, ROOM_A);
  let doc = await getDocument(page);
  expect(doc.sectors.length).toBe(1);
  await drawPolygon(page, ROOM_B);
  doc = await getDocument(page);
  expect(doc.sectors.length).toBe(2);
  const shared = sharedPairs(doc, 0, 1);
  expect(shared.length).toBe(1);
  const [a, b] = shared[0].split(">").map(Number);
  const xs = [doc.vertices[a], doc.vertices[b]].map((v) => `${v.x},${v.y}`).sort();
  expect(xs).toEqual(["256,0", "256,256"]);
  // The issue panel reports no problems.
  await expect(page.locator("#issues")).toHaveAttribute("data-errors", "0");
});

test("a line drawn across a sector splits it", async ({ page }) => {
  await openEmpty(page);
  await drawPolygon(page, [
    { x: 0, y: 0 },
    { x: 512, y: 0 },
    { x: 512, y: 256 },
    { x: 0, y: 256 },
  ]);
  expect((await getDocument(page)).sectors.length).toBe(1);
  // From the bottom edge to the top edge; a click on the last point again ends the line.
  await click(page, { x: 256, y: 0 });
  await click(page, { x: 256, y: 256 });
  await click(page, { x: 256, y: 256 });
  const doc = await getDocument(page);
  expect(doc.sectors.length).toBe(2);
  expect(sharedPairs(doc, 0, 1).length).toBe(1);
});

test("drag a vertex with grid snapping, undo and redo", async ({ page }) => {
  await openEmpty(page);
  await drawPolygon(page, ROOM_A);
  await page.keyboard.press("v");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("vertices");
  const before = await getDocument(page);
  const index = before.vertices.findIndex((v) => v.x === 256 && v.y === 256);
  expect(index).toBeGreaterThanOrEqual(0);
  const from = await pageOf(page, { x: 256, y: 256 });
  // Drag to about (300, 310): the grid (32) snaps it to (288, 320).
  const to = await pageOf(page, { x: 300, y: 310 });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 8 });
  await page.mouse.up();
  const moved = await getDocument(page);
  expect(moved.vertices[index]).toEqual({ x: 288, y: 320 });
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).vertices[index]).toEqual({ x: 256, y: 256 });
  await page.keyboard.press("Control+Shift+z");
  expect((await getDocument(page)).vertices[index]).toEqual({ x: 288, y: 320 });
  await page.keyboard.press("Control+z");
  await page.keyboard.press("Control+y");
  expect((await getDocument(page)).vertices[index]).toEqual({ x: 288, y: 320 });
  // The whole drag was one history step: one undo puts the vertex back.
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).vertices[index]).toEqual({ x: 256, y: 256 });
});

test("copy a sector and paste it at the mouse", async ({ page }) => {
  await openEmpty(page);
  await drawPolygon(page, ROOM_A);
  await page.keyboard.press("s");
  await click(page, { x: 128, y: 128 });
  expect((await page.evaluate(() => window.wrightwood.selection())).sectors).toEqual([0]);
  await page.keyboard.press("Control+c");
  const target = await pageOf(page, { x: 320, y: -320 });
  await page.mouse.move(target.x, target.y);
  await page.keyboard.press("Control+v");
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(2);
  const doc = await getDocument(page);
  const xs = doc.sectors[1].polygons[0].outer.map((v) => doc.vertices[v]);
  expect(Math.min(...xs.map((p) => p.x))).toBe(320);
  expect(Math.min(...xs.map((p) => p.y))).toBe(-320);
  await expect(page.locator("#issues")).toHaveAttribute("data-errors", "0");
});

test("reloading the page restores the work and its undo history", async ({ page }) => {
  await openEmpty(page);
  await drawPolygon(page, ROOM_A);
  await drawPolygon(page, ROOM_B);
  const before = await getDocument(page);
  await expect.poll(() => page.evaluate(() => window.wrightwood.autosaveIdle())).toBe(true);
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.wrightwood?.ready() ?? false), { timeout: 30_000 }).toBe(true);
  expect(await getDocument(page)).toEqual(before);
  await expect(page.locator("#banner")).toContainText("Restored your last session");
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).sectors.length).toBe(1);
});

test("copy in one tab, paste in another", async ({ page, context }) => {
  await openEmpty(page);
  await drawPolygon(page, ROOM_A);
  await page.keyboard.press("s");
  await click(page, { x: 128, y: 128 });
  await page.keyboard.press("Control+c");

  const other = await context.newPage();
  await openApp(other);
  await other.evaluate((doc) => window.wrightwood.loadDocument(doc), EMPTY);
  const target = await pageOf(other, { x: -256, y: -256 });
  await other.mouse.move(target.x, target.y);
  await other.keyboard.press("Control+v");
  await expect.poll(async () => (await getDocument(other)).sectors.length).toBe(1);
  const doc = await getDocument(other);
  expect(Math.min(...doc.vertices.map((v) => v.x))).toBe(-256);
  await other.close();
});

test("the issue panel lists problems, zooms to them and applies a quick fix", async ({ page }) => {
  await openApp(page);
  const doc = await getDocument(page);
  // A stray vertex nobody uses: a warning with a place and an obvious fix.
  doc.vertices.push({ x: 2000, y: 2000 });
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  const issue = page.locator('#issues .issue[data-code="unused-vertex"]');
  await expect(issue).toHaveCount(1);
  await issue.locator(".issue-message").click();
  const box = (await page.locator("#plan-canvas").boundingBox())!;
  const at = await pageOf(page, { x: 2000, y: 2000 });
  expect(Math.abs(at.x - (box.x + box.width / 2))).toBeLessThan(2);
  expect(Math.abs(at.y - (box.y + box.height / 2))).toBeLessThan(2);
  await issue.locator(".issue-fix").click();
  await expect(issue).toHaveCount(0);
  expect((await getDocument(page)).vertices.length).toBe(doc.vertices.length - 1);
  // The fix is one undoable command.
  await page.keyboard.press("Control+z");
  expect((await getDocument(page)).vertices.length).toBe(doc.vertices.length);
});

test("a read-only shared level takes no edits", async ({ page, context }) => {
  await openApp(page);
  const link = await page.evaluate(() => window.wrightwood.shareLink("fragment"));
  const viewer = await context.newPage();
  await viewer.goto(link);
  await expect.poll(() => viewer.evaluate(() => window.wrightwood?.ready() ?? false), { timeout: 30_000 }).toBe(true);
  expect(await viewer.evaluate(() => window.wrightwood.mode())).toBe("read-only");
  const before = await getDocument(viewer);
  await viewer.keyboard.press("s");
  await click(viewer, { x: 256, y: 256 });
  await viewer.keyboard.press("Delete");
  await viewer.keyboard.press("d");
  for (const p of [
    { x: 1200, y: 0 },
    { x: 1400, y: 0 },
    { x: 1400, y: 200 },
    { x: 1200, y: 0 },
  ])
    await click(viewer, p);
  expect(await getDocument(viewer)).toEqual(before);
  expect(await viewer.evaluate(() => window.wrightwood.mode())).toBe("read-only");
  await viewer.close();
});
