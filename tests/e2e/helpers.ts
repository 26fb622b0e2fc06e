// Shared helpers for the end-to-end tests: the page's test API, and an
// independent even-odd point-in-polygon over the document (so expected
// answers come from the document, not from the code under test).

import { expect, type Page } from "@playwright/test";
import type { LevelDocument } from "../../web/src/level/types";
import type { WrightwoodTestApi } from "../../web/src/ui/testApi";
import { inFrontOfEdge } from "../../web/src/level/geometry";

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
  }
}

export interface Pt {
  x: number;
  y: number;
}

/** Every loop of sector `s` as arrays of points. */
function sectorLoops(doc: LevelDocument, s: number): Pt[][] {
  const v = doc.vertices;
  return doc.sectors[s].polygons.flatMap((p) => [p.outer, ...p.holes]).map((loop) => loop.map((i) => v[i]));
}

/** Even-odd rule over all loops of the sector. */
export function pointInSector(doc: LevelDocument, s: number, x: number, y: number): boolean {
  let inside = false;
  for (const loop of sectorLoops(doc, s)) {
    for (let i = 0, j = loop.length - 1; i < loop.length; j = i++) {
      const a = loop[i];
      const b = loop[j];
      if (a.y > y !== b.y > y && x < ((b.x - a.x) * (y - a.y)) / (b.y - a.y) + a.x) inside = !inside;
    }
  }
  return inside;
}

/** The sector containing (x, y) by the test's own point-in-polygon, or -1. */
export function expectedSector(doc: LevelDocument, x: number, y: number): number {
  for (let s = 0; s < doc.sectors.length; s++) if (pointInSector(doc, s, x, y)) return s;
  return -1;
}

function segmentDistance(p: Pt, a: Pt, b: Pt): number {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2));
  return Math.hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/** Distance from (x, y) to the nearest loop edge of any sector. */
export function distanceToEdges(doc: LevelDocument, x: number, y: number): number {
  let best = Infinity;
  for (let s = 0; s < doc.sectors.length; s++) {
    for (const loop of sectorLoops(doc, s)) {
      for (let i = 0; i < loop.length; i++) best = Math.min(best, segmentDistance({ x, y }, loop[i], loop[(i + 1) % loop.length]));
    }
  }
  return best;
}

export function sectorBounds(doc: LevelDocument, s: number) {
  const points = sectorLoops(doc, s).flat();
  const xs = points.map((p) => p.x);
  const ys = points.map((p) => p.y);
  return { minX: Math.min(...xs), minY: Math.min(...ys), maxX: Math.max(...xs), maxY: Math.max(...ys) };
}

/** A point inside sector `s` as far as a coarse grid search finds from any edge. */
export function interiorPoint(doc: LevelDocument, s: number): Pt {
  const box = sectorBounds(doc, s);
  let best: Pt | null = null;
  let bestDistance = -1;
  const n = 24;
  for (let i = 1; i < n; i++) {
    for (let j = 1; j < n; j++) {
      const x = box.minX + ((box.maxX - box.minX) * i) / n;
      const y = box.minY + ((box.maxY - box.minY) * j) / n;
      if (!pointInSector(doc, s, x, y)) continue;
      const d = distanceToEdges(doc, x, y);
      if (d > bestDistance) {
        bestDistance = d;
        best = { x, y };
      }
    }
  }
  if (!best) throw new Error(`no interior point found for sector ${s}`);
  return best;
}

export async function openApp(page: Page, query = ""): Promise<void> {
  await page.goto(`/${query}`);
  await waitReady(page);
}

export async function waitReady(page: Page): Promise<void> {
  await expect.poll(() => page.evaluate(() => window.wrightwood?.ready() ?? false), { timeout: 30_000 }).toBe(true);
}

export function getDocument(page: Page): Promise<LevelDocument> {
  return page.evaluate(() => window.wrightwood.document()!);
}

/** Page coordinates of a world point, rounded to whole pixels (what a real mouse reports). */
export async function pageOf(page: Page, p: Pt): Promise<Pt> {
  const screen = await page.evaluate(([x, y]) => window.wrightwood.worldToScreen(x, y), [p.x, p.y] as const);
  return { x: Math.round(screen.x), y: Math.round(screen.y) };
}

/** An RGB box: a pixel counts when every channel lies in [min, max]. */
export type ColourRange = { min: [number, number, number]; max: [number, number, number] };

/**
 * How many plan-canvas pixels within `radius` CSS pixels of world point `p`
 * fall in each named colour range (what the user sees drawn there).
 */
export async function planColoursNear<K extends string>(page: Page, p: Pt, radius: number, ranges: Record<K, ColourRange>): Promise<Record<K, number>> {
  const at = await pageOf(page, p);
  return page.evaluate(
    ([x, y, r0, named]: readonly [number, number, number, Record<string, ColourRange>]) => {
      const canvas = document.getElementById("plan-canvas") as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = canvas.width / rect.width;
      const r = Math.ceil(r0 * scale);
      // What the user sees: the level canvas with the units layer over it.
      const seen = document.createElement("canvas");
      seen.width = seen.height = 2 * r + 1;
      const sx = Math.round((x - rect.left) * scale) - r,
        sy = Math.round((y - rect.top) * scale) - r;
      const ctx = seen.getContext("2d")!;
      for (const layer of [canvas, canvas.parentElement!.querySelector<HTMLCanvasElement>(".plan-overlay")!])
        ctx.drawImage(layer, sx, sy, 2 * r + 1, 2 * r + 1, 0, 0, 2 * r + 1, 2 * r + 1);
      const data = ctx.getImageData(0, 0, 2 * r + 1, 2 * r + 1).data;
      const counts: Record<string, number> = {};
      for (const [name, { min, max }] of Object.entries(named)) {
        let n = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (data[i] >= min[0] && data[i] <= max[0] && data[i + 1] >= min[1] && data[i + 1] <= max[1] && data[i + 2] >= min[2] && data[i + 2] <= max[2]) n++;
        }
        counts[name] = n;
      }
      return counts as Record<K, number>;
    },
    [at.x, at.y, radius, ranges as Record<string, ColourRange>] as const,
  );
}

export async function worldAt(page: Page, p: Pt): Promise<Pt> {
  return page.evaluate(([x, y]) => window.wrightwood.screenToWorld(x, y), [p.x, p.y] as const);
}

/**
 * Moves the mouse over world point `p` and waits until the side panel shows the
 * sector the test expects there (computed from the document). Returns it.
 */
export async function hoverAndCheck(page: Page, doc: LevelDocument, p: Pt): Promise<number> {
  const screen = await pageOf(page, p);
  // Move from a neighbouring pixel first so a move to the same spot still fires an event.
  await page.mouse.move(screen.x + 1, screen.y);
  await page.mouse.move(screen.x, screen.y);
  const world = await worldAt(page, screen);
  const expected = expectedSector(doc, world.x, world.y);
  await expect.poll(() => page.evaluate(() => window.wrightwood.hoveredSector())).toBe(expected);
  const index = page.locator('#sector-panel [data-field="sector-index"]');
  if (expected >= 0) {
    await expect(index).toHaveText(String(expected));
    await expect(page.locator('#sector-panel [data-field="sector-floor"]')).toHaveText(String(doc.sectors[expected].floor));
  } else {
    await expect(page.locator("#sector-panel .empty")).toBeVisible();
  }
  return expected;
}

/** Moves the mouse to a world point (a one-pixel wiggle first, so the page sees a move even when the mouse is there already). */
export async function moveTo(page: Page, p: Pt): Promise<void> {
  const at = await pageOf(page, p);
  await page.mouse.move(at.x + 1, at.y);
  await page.mouse.move(at.x, at.y);
}

/** Clicks at a world point like a person: move there, press, release (Shift held when asked). */
export async function click(page: Page, p: Pt, options: { button?: "left" | "right"; shift?: boolean } = {}): Promise<void> {
  await moveTo(page, p);
  if (options.shift) await page.keyboard.down("Shift");
  await page.mouse.down({ button: options.button ?? "left" });
  await page.mouse.up({ button: options.button ?? "left" });
  if (options.shift) await page.keyboard.up("Shift");
}

/** Draws a sector in draw mode (D) by clicking its corners, closing on the first. */
export async function drawPolygon(page: Page, points: Pt[]): Promise<void> {
  await page.keyboard.press("d");
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("draw");
  for (const p of points) await click(page, p);
  await click(page, points[0]);
}

/** Two rooms (west 0..256, east 256..512 with a pillar at 352..416 × 96..160), a player start and `things`. */
export function twoRooms(things: unknown[] = []) {
  const room = (outer: number[], holes: number[][], floor: number) => ({
    polygons: [{ outer, holes }],
    floor,
    ceiling: 128,
    light: 160,
    floorMaterial: "FLAT1",
    ceilingMaterial: "CEIL1",
  });
  return {
    format: "wrightwood-level",
    version: 1,
    name: "Two rooms",
    vertices: [
      { x: 0, y: 0 },
      { x: 256, y: 0 },
      { x: 256, y: 256 },
      { x: 0, y: 256 },
      { x: 512, y: 0 },
      { x: 512, y: 256 },
      { x: 352, y: 96 },
      { x: 352, y: 160 },
      { x: 416, y: 160 },
      { x: 416, y: 96 },
    ],
    edges: [{ a: 1, b: 2, flags: 4, special: 0, tag: 0 }],
    sectors: [room([0, 1, 2, 3], [], 0), room([1, 4, 5, 2], [[6, 7, 8, 9]], 16)],
    things: [{ x: 128, y: 128, angle: 0, type: "player-start" }, ...things],
    scripts: [],
    moves: [],
  };
}

export const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

/** Imports freedoom2.wad MAP01 through the file input and the map picker, as a user does. */
export async function importMap01(page: Page): Promise<LevelDocument> {
  await openApp(page);
  await page.locator("#file-input").setInputFiles(FREEDOOM2);
  const picker = page.locator("#map-picker");
  await expect(picker).toBeVisible({ timeout: 20_000 });
  await picker.locator('.map-item[data-map="MAP01"]').click();
  await expect(picker).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.wrightwood.document()?.source ?? ""), { timeout: 30_000 }).toContain("MAP01");
  await waitReady(page);
  return getDocument(page);
}

/** The point `distance` units in front of an edge (its front side), and the yaw facing the edge. */
export const inFront = inFrontOfEdge;

/** Drops the walker at a world point (P at the mouse); it faces +x. */
export async function walkFrom(page: Page, at: { x: number; y: number }): Promise<void> {
  const screen = await pageOf(page, at);
  await page.mouse.move(screen.x, screen.y);
  await page.keyboard.press("p");
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode())).toBe("walk");
  await expect.poll(async () => (await page.evaluate(() => window.wrightwood.walker()))?.sector ?? -1).toBeGreaterThanOrEqual(0);
}
