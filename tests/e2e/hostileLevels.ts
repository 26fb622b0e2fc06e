// Valid levels whose size is hostile to the page: one sector with tens of
// thousands of holes (earcut's hole bridging is quadratic in them), and one
// sector with a 100,000-vertex outline. Shared by hostile.spec.ts and the
// editor benchmark.

import type { LevelDocument } from "../../web/src/level/types";

function level(name: string): LevelDocument {
  return { format: "wrightwood-level", version: 1, name, vertices: [], edges: [], sectors: [], things: [], scripts: [], moves: [] } as unknown as LevelDocument;
}

function sector(outer: number[], holes: number[][]) {
  return { polygons: [{ outer, holes }], floor: 0, ceiling: 128, light: 160, floorMaterial: "FLAT1", ceilingMaterial: "CEIL1" };
}

/** One square sector with `holes` square pillars (8 × 8, every 32 units) in a grid, and a player start. */
export function manyHolesLevel(holes: number): LevelDocument {
  const doc = level(`${holes} holes`);
  const side = Math.ceil(Math.sqrt(holes));
  const size = side * 32 + 32;
  doc.vertices.push({ x: 0, y: 0 }, { x: size, y: 0 }, { x: size, y: size }, { x: 0, y: size });
  const loops: number[][] = [];
  for (let i = 0; i < holes; i++) {
    const x = 32 + (i % side) * 32,
      y = 32 + Math.floor(i / side) * 32;
    const k = doc.vertices.length;
    doc.vertices.push({ x, y }, { x, y: y + 8 }, { x: x + 8, y: y + 8 }, { x: x + 8, y });
    loops.push([k, k + 1, k + 2, k + 3]);
  }
  doc.sectors.push(sector([0, 1, 2, 3], loops) as LevelDocument["sectors"][number]);
  doc.things.push({ x: 16, y: 16, angle: 0, type: "player-start" } as LevelDocument["things"][number]);
  return doc;
}

/** One sector whose outline has `vertices` vertices: a flat base under a zigzag top (a comb), and a player start. */
export function manyVerticesLevel(vertices: number): LevelDocument {
  const doc = level(`${vertices}-vertex sector`);
  const teeth = vertices - 2;
  const width = teeth * 4;
  doc.vertices.push({ x: 0, y: 0 }, { x: width, y: 0 });
  for (let i = teeth - 1; i >= 0; i--) doc.vertices.push({ x: i * 4, y: 256 + (i % 2) * 64 });
  doc.sectors.push(
    sector(
      doc.vertices.map((_, i) => i),
      [],
    ) as LevelDocument["sectors"][number],
  );
  doc.things.push({ x: 8, y: 8, angle: 0, type: "player-start" } as LevelDocument["things"][number]);
  return doc;
}
