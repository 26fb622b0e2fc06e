// The units bench's MAP12 crossing: 200 default-sized units (radius 16, speed 160) sent
// across freedoom2 MAP12 between random reachable points, and the same level as a
// triangle soup for Recast, so dtCrowd runs the same routes on the same geometry.
//
// Pairs: points drawn uniformly in the level (tests/support/randomPoints, seeded) where
// the unit can stand (its sector and 8 points round it at radius + 2 are in sectors it
// may enter: a step of at most 24, an opening of at least its height), starts at least 3
// radii from every other start and goals from every other goal (two units cannot both
// stand on one point), and joined by a path the core finds for that body that ends at
// the goal (one piece: at most 24 corners). The run lasts 1.3 times the longest of those
// paths at top speed, plus 3 s for starting, braking and turns: long enough for every unit
// to arrive unhindered, and both engines get the same ticks.
//
// Recast's input: each sector's floor triangles at its floor height (facing up), its
// ceiling triangles at its ceiling height (facing down, so a low opening or a shut door
// leaves no headroom), and a wall quad over every edge with the blocking flag (the core
// treats those as walls whatever is behind them). Steps come from Recast's climb (24).
import { existsSync, readFileSync } from "node:fs";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreWorld } from "../../web/src/core/world";
import { importMap } from "../../web/src/import/index";
import { EdgeFlag, packLevel, type LevelDocument } from "../../web/src/level/index";
import { triangulateFlat } from "../../web/src/views/3d/sectorMesh";
import { pointsInLevel } from "../support/randomPoints";

export const MAP12_WAD = "/usr/share/games/doom/freedoom2.wad";

export interface Map12Crossing {
  doc: LevelDocument;
  blob: Uint8Array;
  units: number;
  ticks: number;
  start: number[];
  goal: number[];
  /** Floor height under each start and goal (dtCrowd's y). */
  startFloor: number[];
  goalFloor: number[];
  /** Summed path length over the pairs and the longest one, map units. */
  pathLength: number;
  longestPath: number;
  /** Recast input: x, y (height), z per vertex; triangles facing up where walkable. */
  positions: number[];
  indices: number[];
}

const RADIUS = 16,
  HEIGHT = 56,
  STEP = 24,
  SPEED = 160;

export async function map12Crossing(units: number, seed: number): Promise<Map12Crossing | undefined> {
  if (!existsSync(MAP12_WAD)) return undefined;
  const doc = importMap(new Uint8Array(readFileSync(MAP12_WAD)), "MAP12").document;
  const blob = packLevel(doc);
  const core = await loadCoreNode();
  const level = core.loadLevel(blob);
  const world = CoreWorld.create(core, level)!;
  const sectorAt = (x: number, y: number) => level.sectorAt(x, y);
  const standable = (x: number, y: number): boolean => {
    const s = sectorAt(x, y);
    if (s < 0) return false;
    const { floor } = doc.sectors[s];
    if (doc.sectors[s].ceiling - floor < HEIGHT) return false;
    for (let k = 0; k < 8; k++) {
      const a = (k * Math.PI) / 4,
        t = sectorAt(x + (RADIUS + 2) * Math.cos(a), y + (RADIUS + 2) * Math.sin(a));
      if (t < 0) return false;
      const o = doc.sectors[t];
      if (Math.abs(o.floor - floor) > STEP || Math.min(o.ceiling, doc.sectors[s].ceiling) - Math.max(o.floor, floor) < HEIGHT) return false;
    }
    return true;
  };
  const point = pointsInLevel(doc, sectorAt, seed);
  const far = (list: number[], x: number, y: number) => {
    for (let i = 0; i < list.length; i += 2) if (Math.hypot(list[i] - x, list[i + 1] - y) < 3 * RADIUS) return false;
    return true;
  };
  const start: number[] = [],
    goal: number[] = [];
  let pathLength = 0,
    longestPath = 0;
  for (let tries = 0; start.length < 2 * units && tries < 200000; tries++) {
    const a = point(),
      b = point();
    if (!standable(a.x, a.y) || !standable(b.x, b.y) || !far(start, a.x, a.y) || !far(goal, b.x, b.y)) continue;
    const p = world.findPath(a.x, a.y, b.x, b.y, RADIUS, HEIGHT, STEP);
    if (p.length === 0 || p[p.length - 2] !== b.x || p[p.length - 1] !== b.y) continue;
    let length = 0,
      px = a.x,
      py = a.y;
    for (let k = 0; k < p.length; k += 2) {
      length += Math.hypot(p[k] - px, p[k + 1] - py);
      px = p[k];
      py = p[k + 1];
    }
    start.push(a.x, a.y);
    goal.push(b.x, b.y);
    pathLength += length;
    longestPath = Math.max(longestPath, length);
  }
  const floorAt = (xy: number[]) => xy.filter((_, i) => i % 2 === 0).map((x, i) => doc.sectors[sectorAt(x, xy[2 * i + 1])].floor);
  const startFloor = floorAt(start),
    goalFloor = floorAt(goal);
  world.destroy();
  level.destroy();
  const { positions, indices } = recastSoup(doc);
  return {
    doc,
    blob,
    units: start.length / 2,
    ticks: 60 * Math.ceil((1.3 * longestPath) / SPEED + 3),
    start,
    goal,
    startFloor,
    goalFloor,
    pathLength,
    longestPath,
    positions,
    indices,
  };
}

/** The level as Recast input (map x, y become Recast x, z; heights are Recast y). */
function recastSoup(doc: LevelDocument): { positions: number[]; indices: number[] } {
  const positions: number[] = [],
    indices: number[] = [];
  let lowest = Infinity,
    highest = -Infinity;
  for (const sector of doc.sectors) {
    lowest = Math.min(lowest, sector.floor);
    highest = Math.max(highest, sector.ceiling);
    for (const polygon of sector.polygons) {
      const loops = [polygon.outer, ...polygon.holes];
      const flat = new Float64Array(2 * loops.reduce((n, l) => n + l.length, 0));
      const holeStarts: number[] = [];
      let o = 0;
      for (const loop of loops) {
        if (o > 0) holeStarts.push(o / 2);
        for (const v of loop) {
          flat[o++] = doc.vertices[v].x;
          flat[o++] = doc.vertices[v].y;
        }
      }
      const triangles = triangulateFlat(flat, holeStarts);
      for (const [height, up] of [
        [sector.floor, true],
        [sector.ceiling, false],
      ] as const) {
        const base = positions.length / 3;
        for (let i = 0; i < flat.length; i += 2) positions.push(flat[i], height, flat[i + 1]);
        for (let t = 0; t < triangles.length; t += 3) {
          const i = triangles[t];
          let j = triangles[t + 1],
            k = triangles[t + 2];
          const area2 = (flat[2 * j] - flat[2 * i]) * (flat[2 * k + 1] - flat[2 * i + 1]) - (flat[2 * k] - flat[2 * i]) * (flat[2 * j + 1] - flat[2 * i + 1]);
          // Map-counter-clockwise (x, y) faces down in Recast's (x, up, z = map y): reverse it for an up face.
          if (area2 > 0 === up) [j, k] = [k, j];
          indices.push(base + i, base + j, base + k);
        }
      }
    }
  }
  for (const edge of doc.edges) {
    if ((edge.flags & EdgeFlag.Blocking) === 0) continue;
    const a = doc.vertices[edge.a],
      b = doc.vertices[edge.b],
      base = positions.length / 3;
    positions.push(a.x, lowest - 8, a.y, b.x, lowest - 8, b.y, b.x, highest + 8, b.y, a.x, highest + 8, a.y);
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions, indices };
}
