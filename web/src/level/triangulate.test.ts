// The sweep triangulation: triangles that exactly cover the polygon, checked
// in exact integers (areas, orientation, each centroid inside the floor), on
// random polygons with holes, collinear runs, holes touching the outer loop or
// each other at a vertex, every polygon of freedoom2 MAP12 and the hostile
// huge sectors.

import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { manyHolesLevel, manyVerticesLevel } from "../../../tests/e2e/hostileLevels";
import { cross, pointInPolygon } from "./geometry";
import { triangulatePolygon } from "./triangulate";
import type { LevelDocument, Vertex } from "./types";

/** A polygon as triangulatePolygon takes it: the outer loop, then the holes. */
interface Flat {
  coords: number[];
  holeStarts: number[];
}

function flatten(loops: [number, number][][]): Flat {
  const coords: number[] = [],
    holeStarts: number[] = [];
  for (const loop of loops) {
    if (coords.length) holeStarts.push(coords.length / 2);
    for (const [x, y] of loop) coords.push(x, y);
  }
  return { coords, holeStarts };
}

function polygonsOf(doc: LevelDocument): Flat[] {
  const out: Flat[] = [];
  for (const sector of doc.sectors)
    for (const polygon of sector.polygons)
      out.push(flatten([polygon.outer, ...polygon.holes].map((loop) => loop.map((v) => [doc.vertices[v].x, doc.vertices[v].y] as [number, number]))));
  return out;
}

/** Twice the floor area: |outer| minus |holes|, exact. */
function floorArea2({ coords, holeStarts }: Flat): number {
  const starts = [0, ...holeStarts, coords.length / 2];
  let total = 0;
  for (let k = 0; k + 1 < starts.length; k++) {
    let a2 = 0;
    for (let i = starts[k] + 1; i + 1 < starts[k + 1]; i++)
      a2 += cross(coords[2 * starts[k]], coords[2 * starts[k] + 1], coords[2 * i], coords[2 * i + 1], coords[2 * i + 2], coords[2 * i + 3]);
    total += k === 0 ? Math.abs(a2) : -Math.abs(a2);
  }
  return total;
}

/**
 * Asserts that `triangles` exactly cover the polygon: each counter-clockwise
 * and not degenerate, areas summing to the floor's, and the centroid of each
 * (of every `centroidStride`-th, for huge ones) inside the floor. Coordinates
 * are scaled by 3 so centroids are integers and the point test is exact.
 */
function expectExactCover(flat: Flat, triangles: number[] | undefined, centroidStride = 1): void {
  expect(triangles).toBeDefined();
  const t = triangles!;
  const { coords, holeStarts } = flat;
  expect(t.length % 3).toBe(0);
  let sum = 0;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i], t[i + 1], t[i + 2]];
    const area2 = cross(coords[2 * a], coords[2 * a + 1], coords[2 * b], coords[2 * b + 1], coords[2 * c], coords[2 * c + 1]);
    if (area2 <= 0) expect.fail(`triangle ${i / 3} (${a}, ${b}, ${c}) is not counter-clockwise: twice its area is ${area2}`);
    sum += area2;
  }
  expect(sum).toBe(floorArea2(flat));
  const vertices: Vertex[] = [];
  for (let i = 0; i < coords.length; i += 2) vertices.push({ x: 3 * coords[i], y: 3 * coords[i + 1] });
  const starts = [0, ...holeStarts, vertices.length];
  const loops = starts.slice(0, -1).map((s, k) => Array.from({ length: starts[k + 1] - s }, (_, i) => s + i));
  const polygon = { outer: loops[0], holes: loops.slice(1) };
  for (let i = 0; i < t.length; i += 3 * centroidStride) {
    const [a, b, c] = [t[i], t[i + 1], t[i + 2]];
    const cx = coords[2 * a] + coords[2 * b] + coords[2 * c],
      cy = coords[2 * a + 1] + coords[2 * b + 1] + coords[2 * c + 1];
    if (pointInPolygon(cx, cy, vertices, polygon) !== "inside") expect.fail(`triangle ${i / 3}'s centroid (${cx / 3}, ${cy / 3}) is not inside the floor`);
  }
}

/** A deterministic pseudo-random sequence in [0, 1). */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** A star-shaped loop of `count` vertices about (cx, cy), radii in [rMin, rMax], counter-clockwise. */
function starLoop(next: () => number, cx: number, cy: number, count: number, rMin: number, rMax: number): [number, number][] {
  const loop: [number, number][] = [];
  for (let i = 0; i < count; i++) {
    const angle = ((i + 0.1 + 0.8 * next()) / count) * 2 * Math.PI;
    const r = rMin + (rMax - rMin) * next();
    loop.push([Math.round(cx + r * Math.cos(angle)), Math.round(cy + r * Math.sin(angle))]);
  }
  return loop;
}

describe("triangulatePolygon", () => {
  it("covers a square, and a square with a square hole", () => {
    const square: [number, number][] = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    const plain = flatten([square]);
    expectExactCover(plain, triangulatePolygon(plain.coords, plain.holeStarts));
    const holed = flatten([
      square,
      [
        [2, 2],
        [2, 4],
        [4, 4],
        [4, 2],
      ],
    ]);
    const triangles = triangulatePolygon(holed.coords, holed.holeStarts);
    expectExactCover(holed, triangles);
    // n vertices and h holes give n + 2h - 2 triangles.
    expect(triangles!.length / 3).toBe(8 + 2 - 2);
  });

  it("covers random star-shaped polygons with random holes, either winding", () => {
    for (let seed = 1; seed <= 60; seed++) {
      const next = random(seed);
      const outer = starLoop(next, 0, 0, 3 + Math.floor(next() * 40), 800, 1000);
      const holes: [number, number][][] = [];
      // Holes in separate cells of a grid well inside the outer loop's inner radius.
      for (let gx = -4; gx <= 4; gx++)
        for (let gy = -4; gy <= 4; gy++)
          if (Math.hypot(gx, gy) <= 4.5 && next() < 0.5) {
            const hole = starLoop(next, gx * 120, gy * 120, 3 + Math.floor(next() * 8), 15, 50);
            holes.push(next() < 0.8 ? hole.reverse() : hole);
          }
      const flat = flatten([next() < 0.8 ? outer : outer.reverse(), ...holes]);
      expectExactCover(flat, triangulatePolygon(flat.coords, flat.holeStarts));
    }
  });

  it("covers polygons with long collinear runs and holes in rows", () => {
    // A 100 × 100 square with a vertex every 10 units along each side.
    const outer: [number, number][] = [];
    for (let i = 0; i < 10; i++) outer.push([i * 10, 0]);
    for (let i = 0; i < 10; i++) outer.push([100, i * 10]);
    for (let i = 10; i > 0; i--) outer.push([i * 10, 100]);
    for (let i = 10; i > 0; i--) outer.push([0, i * 10]);
    // Holes whose tops, bottoms and sides line up with each other and with the outer loop's vertices.
    const holes: [number, number][][] = [];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        const x = 10 + 20 * i,
          y = 10 + 20 * j;
        holes.push([
          [x, y],
          [x, y + 5],
          [x, y + 10],
          [x + 5, y + 10],
          [x + 10, y + 10],
          [x + 10, y],
          [x + 5, y],
        ]);
      }
    const flat = flatten([outer, ...holes]);
    expectExactCover(flat, triangulatePolygon(flat.coords, flat.holeStarts));
  });

  it("covers polygons whose holes touch the outer loop or each other at a vertex", () => {
    const square: [number, number][] = [
      [0, 0],
      [100, 0],
      [100, 50],
      [100, 100],
      [50, 100],
      [0, 100],
    ];
    const cases: [number, number][][][] = [
      // A triangle hanging from the middle of the top side.
      [
        square,
        [
          [50, 100],
          [60, 80],
          [40, 80],
        ],
      ],
      // A wedge in the bottom-left corner.
      [
        square,
        [
          [0, 0],
          [10, 20],
          [20, 10],
        ],
      ],
      // One on the right side, with a second hole touching it at a vertex.
      [
        square,
        [
          [100, 50],
          [80, 40],
          [80, 60],
        ],
        [
          [80, 60],
          [70, 50],
          [60, 60],
          [70, 70],
        ],
      ],
      // Two holes touching at a vertex, neither touching the outer loop.
      [
        square,
        [
          [20, 20],
          [30, 40],
          [40, 20],
        ],
        [
          [30, 40],
          [20, 60],
          [40, 60],
        ],
      ],
    ];
    // A row of diamonds from the left side to the right, each touching the next: the floor above and below meet only at points.
    const row: [number, number][][] = [
      [
        [0, 0],
        [100, 0],
        [100, 50],
        [100, 100],
        [0, 100],
        [0, 50],
      ],
    ];
    for (let x = 0; x < 100; x += 20)
      row.push([
        [x, 50],
        [x + 10, 60],
        [x + 20, 50],
        [x + 10, 40],
      ]);
    cases.push(row);
    for (const loops of cases) {
      const flat = flatten(loops);
      expectExactCover(flat, triangulatePolygon(flat.coords, flat.holeStarts));
    }
  });

  it("refuses loops that are not a polygon with holes", () => {
    // A bow tie crosses itself: its signed areas cancel.
    expect(triangulatePolygon([0, 0, 10, 10, 10, 0, 0, 10])).toBeUndefined();
    // A hole larger than its outer loop.
    const flat = flatten([
      [
        [0, 0],
        [1, 0],
        [0, 1],
      ],
      [
        [-10, -10],
        [-10, 10],
        [10, 10],
        [10, -10],
      ],
    ]);
    expect(triangulatePolygon(flat.coords, flat.holeStarts)).toBeUndefined();
  });

  it("on random loops that may cross themselves, either refuses or gives an exact cover, and never throws", () => {
    let refused = 0;
    for (let seed = 1; seed <= 400; seed++) {
      const next = random(seed);
      const loop = (count: number, size: number, ox: number, oy: number) =>
        Array.from({ length: count }, () => [ox + Math.floor(next() * size), oy + Math.floor(next() * size)] as [number, number]);
      const loops = [loop(3 + Math.floor(next() * 10), 100, 0, 0)];
      for (let k = Math.floor(next() * 3); k > 0; k--) loops.push(loop(3 + Math.floor(next() * 5), 40, 30, 30));
      const flat = flatten(loops);
      const triangles = triangulatePolygon(flat.coords, flat.holeStarts);
      if (triangles) expectExactCover(flat, triangles);
      else refused++;
    }
    // Most such loops cross themselves; some do not, and those are covered.
    expect(refused).toBeGreaterThan(0);
    expect(refused).toBeLessThan(400);
  });

  it("covers every polygon of freedoom2 MAP12", async () => {
    const { importMap } = await import("../import/index");
    const doc = importMap(new Uint8Array(readFileSync("/usr/share/games/doom/freedoom2.wad")), "MAP12").document;
    const polygons = polygonsOf(doc);
    expect(polygons.length).toBeGreaterThan(1500);
    for (const flat of polygons) expectExactCover(flat, triangulatePolygon(flat.coords, flat.holeStarts));
  });

  it("covers the 20,000-hole and the 100,000-vertex sectors without hanging", { timeout: 60_000 }, () => {
    for (const doc of [manyHolesLevel(20_000), manyVerticesLevel(100_000)]) {
      const [flat] = polygonsOf(doc);
      const t0 = performance.now();
      const triangles = triangulatePolygon(flat.coords, flat.holeStarts);
      // A bound that only catches a hang: it takes well under a second here, earcut about 26 s on the holes.
      expect(performance.now() - t0).toBeLessThan(10_000);
      expectExactCover(flat, triangles, 997);
    }
  });
});
