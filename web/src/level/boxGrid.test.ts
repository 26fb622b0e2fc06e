import { describe, expect, it } from "vitest";
import { BoxGrid, GridLayout } from "./boxGrid";

/** A small deterministic generator (tests must not depend on Math.random). */
function lcg(seed: number): () => number {
  let state = seed >>> 0;
  return () => (state = (Math.imul(state, 1664525) + 1013904223) >>> 0) / 2 ** 32;
}

function segments(count: number, seed: number) {
  const random = lcg(seed);
  const ax = new Int32Array(count),
    ay = new Int32Array(count),
    bx = new Int32Array(count),
    by = new Int32Array(count);
  for (let i = 0; i < count; i++) {
    ax[i] = Math.floor(random() * 2000) - 1000;
    ay[i] = Math.floor(random() * 2000) - 1000;
    bx[i] = ax[i] + Math.floor(random() * 200) - 100;
    by[i] = ay[i] + Math.floor(random() * 200) - 100;
  }
  return { ax, ay, bx, by };
}

describe("BoxGrid", () => {
  it("a query visits each box meeting the query box once, and no other; boxes outside the grid clamp to its edge cells", () => {
    const s = segments(300, 11);
    const grid = BoxGrid.ofSegments(GridLayout.forSegments(s.ax, s.ay, s.bx, s.by, 300, 1, 2048), s.ax, s.ay, s.bx, s.by, 300);
    for (const box of [
      { minX: -50, minY: -50, maxX: 120, maxY: 30 },
      { minX: -5000, minY: -5000, maxX: -990, maxY: 5000 },
      { minX: 10, minY: 10, maxX: 10, maxY: 10 },
    ]) {
      const seen: number[] = [];
      grid.query(box, (i) => seen.push(i));
      expect(new Set(seen).size).toBe(seen.length);
      for (let i = 0; i < 300; i++) {
        const meets =
          Math.max(s.ax[i], s.bx[i]) >= box.minX &&
          Math.min(s.ax[i], s.bx[i]) <= box.maxX &&
          Math.max(s.ay[i], s.by[i]) >= box.minY &&
          Math.min(s.ay[i], s.by[i]) <= box.maxY;
        expect(seen.includes(i)).toBe(meets);
      }
    }
  });

  it("empty boxes go in no cell", () => {
    const layout = new GridLayout(0, 0, 100, 100, 4, 4);
    const grid = BoxGrid.ofBoxes(layout, [0, Infinity], [0, Infinity], [10, -Infinity], [10, -Infinity], 2);
    const seen: number[] = [];
    grid.query({ minX: -1e9, minY: -1e9, maxX: 1e9, maxY: 1e9 }, (i) => seen.push(i));
    expect(seen).toEqual([0]);
  });
});
