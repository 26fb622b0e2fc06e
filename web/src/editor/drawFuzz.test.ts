// Random rectangles drawn over each other on a grid: every drawing either
// refuses with a message or gives a valid level whose floor is the old floor
// plus the rectangle, old sectors keeping the floor outside it and the floor
// inside it belonging to new sectors (checked at every grid cell centre). Void
// inside the rectangle that the drawn edges cannot reach (a pocket walled in
// by sectors) stays void, as in Doom Builder; the test finds those pockets by
// its own flood fill over the cells.
import { describe, expect, it } from "vitest";
import { pointInPolygon, type LevelDocument } from "../level";
import { EditorStore } from "./store";
import { commands } from "./commands";
import { blockingProblems, emptyDoc, rect } from "./testing";

function lcg(seed: number): () => number {
  let state = seed >>> 0;
  return () => (state = (Math.imul(state, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

const STEP = 32,
  CELLS = 12;

function sectorsAt(doc: LevelDocument, x: number, y: number): number[] {
  return doc.sectors.flatMap((sector, s) => (sector.polygons.some((polygon) => pointInPolygon(x, y, doc.vertices, polygon) === "inside") ? [s] : []));
}

describe("drawing random rectangles over each other", () => {
  for (let seed = 1; seed <= 12; seed++) {
    it(`keeps the floor consistent (seed ${seed})`, () => {
      const random = lcg(seed);
      const store = new EditorStore(emptyDoc());
      let applied = 0;
      for (let round = 0; round < 8; round++) {
        const x0 = Math.floor(random() * (CELLS - 1)),
          y0 = Math.floor(random() * (CELLS - 1));
        const x1 = x0 + 1 + Math.floor(random() * (CELLS - x0 - 1)),
          y1 = y0 + 1 + Math.floor(random() * (CELLS - y0 - 1));
        const before = store.doc;
        const result = store.run(commands.drawSector(rect(x0 * STEP, y0 * STEP, x1 * STEP, y1 * STEP)));
        if (!result.ok) {
          expect(result.message).toMatch(/no new floor|already has exactly this outline/);
          continue;
        }
        applied++;
        const doc = store.doc;
        expect(blockingProblems(doc)).toEqual([]);
        const reached = reachableVoid(before, x0, y0, x1, y1);
        for (let i = 0; i < CELLS; i++) {
          for (let j = 0; j < CELLS; j++) {
            const x = i * STEP + STEP / 2,
              y = j * STEP + STEP / 2;
            const old = sectorsAt(before, x, y),
              now = sectorsAt(doc, x, y);
            const inRect = i >= x0 && i < x1 && j >= y0 && j < y1;
            expect(now.length).toBeLessThanOrEqual(1);
            expect(now.length === 1).toBe(old.length === 1 || (inRect && reached.has(i * CELLS + j)));
            if (!inRect && old.length) expect(now).toEqual(old);
            if (inRect && old.length && !polygonInside(before, old[0], x, y, x0, y0, x1, y1)) expect(now[0]).not.toBe(old[0]);
          }
        }
        store.undo();
        expect(store.doc).toEqual(before);
        store.redo();
      }
      expect(applied).toBeGreaterThan(0);
    });
  }
});

/** The void cells inside the rectangle connected (across cell sides, through void) to its boundary. */
function reachableVoid(doc: LevelDocument, x0: number, y0: number, x1: number, y1: number): Set<number> {
  const isVoid = (i: number, j: number) => sectorsAt(doc, i * STEP + STEP / 2, j * STEP + STEP / 2).length === 0;
  const reached = new Set<number>();
  const queue: [number, number][] = [];
  for (let i = x0; i < x1; i++) for (let j = y0; j < y1; j++) if ((i === x0 || i === x1 - 1 || j === y0 || j === y1 - 1) && isVoid(i, j)) queue.push([i, j]);
  while (queue.length) {
    const [i, j] = queue.pop()!;
    if (reached.has(i * CELLS + j)) continue;
    reached.add(i * CELLS + j);
    for (const [a, b] of [
      [i + 1, j],
      [i - 1, j],
      [i, j + 1],
      [i, j - 1],
    ])
      if (a >= x0 && a < x1 && b >= y0 && b < y1 && isVoid(a, b)) queue.push([a, b]);
  }
  return reached;
}

/** Whether the polygon of sector s holding (x, y) lies wholly inside the rectangle (then it stays as it is: an island, or a piece the drawing runs around). */
function polygonInside(doc: LevelDocument, s: number, x: number, y: number, x0: number, y0: number, x1: number, y1: number): boolean {
  const polygon = doc.sectors[s].polygons.find((p) => pointInPolygon(x, y, doc.vertices, p) === "inside")!;
  return polygon.outer.every((v) => {
    const p = doc.vertices[v];
    return p.x >= x0 * STEP && p.x <= x1 * STEP && p.y >= y0 * STEP && p.y <= y1 * STEP;
  });
}
