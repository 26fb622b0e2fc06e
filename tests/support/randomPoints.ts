// Random points inside a level, the same sequence for the same seed: the navmesh
// test and its bench draw their routes from here.

import type { LevelDocument } from "../../web/src/level/types";

/** A small deterministic generator (mulberry32), uniform in [0, 1). */
export function random(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Draws points uniformly in the level's bounding box until one lies in a sector (`sectorAt` answers the core's way). */
export function pointsInLevel(doc: LevelDocument, sectorAt: (x: number, y: number) => number, seed: number): () => { x: number; y: number } {
  const rand = random(seed);
  const b = doc.vertices.reduce((a, v) => ({ x0: Math.min(a.x0, v.x), y0: Math.min(a.y0, v.y), x1: Math.max(a.x1, v.x), y1: Math.max(a.y1, v.y) }), {
    x0: Infinity,
    y0: Infinity,
    x1: -Infinity,
    y1: -Infinity,
  });
  return () => {
    for (;;) {
      const x = b.x0 + rand() * (b.x1 - b.x0),
        y = b.y0 + rand() * (b.y1 - b.y0);
      if (sectorAt(x, y) >= 0) return { x, y };
    }
  };
}
