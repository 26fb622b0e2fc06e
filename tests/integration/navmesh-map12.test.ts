// The core's navigation mesh on freedoom2 MAP12 (1,692 sectors, holes touching their
// outlines and each other): every sector's triangles cover exactly its area (outer
// loops minus holes, computed here from the document), every portal side finds its
// twin, paths between random reachable points stay inside the level, and units sent
// along them arrive (most: see the known weak spots in docs/units.md).
import { existsSync, readFileSync } from "node:fs";
import { beforeAll, describe, expect, it } from "vitest";
import { UnitState } from "../../web/src/core/abi.generated";
import type { Core, CoreLevel } from "../../web/src/core/core";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreWorld, STATE_STRIDE, StateField } from "../../web/src/core/world";
import { importMap } from "../../web/src/import/index";
import { packLevel, type LevelDocument } from "../../web/src/level/index";
import { pointsInLevel } from "../support/randomPoints";

const WAD = "/usr/share/games/doom/freedoom2.wad";
// The default unit: radius 16, height 56, step 24, 160 map units per second.
const RADIUS = 16,
  HEIGHT = 56,
  STEP = 24;

/** Twice a loop's area, from the document's vertices (exact: integer coordinates). */
function loopDoubleArea(doc: LevelDocument, loop: number[]): number {
  let sum = 0;
  for (let i = 0; i < loop.length; i++) {
    const a = doc.vertices[loop[i]],
      b = doc.vertices[loop[(i + 1) % loop.length]];
    sum += a.x * b.y - b.x * a.y;
  }
  return Math.abs(sum);
}

describe.runIf(existsSync(WAD))("navmesh on freedoom2 MAP12", () => {
  let core: Core, level: CoreLevel, world: CoreWorld, doc: LevelDocument;
  beforeAll(async () => {
    doc = importMap(new Uint8Array(readFileSync(WAD)), "MAP12").document;
    core = await loadCoreNode();
    level = core.loadLevel(packLevel(doc));
    world = CoreWorld.create(core, level)!;
  });

  it("covers every sector exactly and joins every portal side", () => {
    const info = world.navMeshInfo();
    expect(info).toMatchObject({ unmeshedSectors: 0, unlinkedPortals: 0, rebuiltSectors: doc.sectors.length });
    expect(info.triangles).toBeGreaterThan(doc.sectors.length);
    const wrong: string[] = [];
    doc.sectors.forEach((sector, s) => {
      let area = 0;
      for (const polygon of sector.polygons) {
        area += loopDoubleArea(doc, polygon.outer);
        for (const hole of polygon.holes) area -= loopDoubleArea(doc, hole);
      }
      const mesh = world.navSectorDoubleArea(s);
      if (mesh !== area) wrong.push(`sector ${s}: triangles ${mesh}, document ${area}`);
    });
    expect(wrong.slice(0, 5)).toEqual([]);
  });

  it("finds paths between random reachable points that stay inside the level, and units arrive along them", () => {
    const point = pointsInLevel(doc, (x, y) => level.sectorAt(x, y), 12);
    const routes: { from: { x: number; y: number }; to: { x: number; y: number }; length: number }[] = [];
    for (let i = 0; i < 300; i++) {
      const from = point(),
        to = point();
      const corners = world.findPath(from.x, from.y, to.x, to.y, RADIUS, HEIGHT, STEP);
      if (corners.length === 0) continue;
      let length = 0,
        px = from.x,
        py = from.y;
      for (let k = 0; k < corners.length; k += 2) {
        // Every corner lies in the level, and every leg's middle (no leg jumps over the void).
        expect(level.sectorAt(corners[k], corners[k + 1]), `path ${i} corner ${k / 2}`).toBeGreaterThanOrEqual(0);
        expect(level.sectorAt((px + corners[k]) / 2, (py + corners[k + 1]) / 2), `path ${i} leg ${k / 2}`).toBeGreaterThanOrEqual(0);
        length += Math.hypot(corners[k] - px, corners[k + 1] - py);
        px = corners[k];
        py = corners[k + 1];
      }
      routes.push({ from, to, length });
    }
    expect(routes.length).toBeGreaterThanOrEqual(25); // MAP12 has separate areas (doors, lifts, high ledges, gaps narrower than a unit between raised floors): not every pair joins
    // One unit per route in its own world, three times the unhindered time (160 map units per second) and 10 s.
    const state = new Float64Array(STATE_STRIDE);
    let arrived = 0;
    const tried = routes.slice(0, 20);
    for (const route of tried) {
      const w = CoreWorld.create(core, level)!;
      const unit = w.createUnit({ x: route.from.x, y: route.from.y });
      expect(w.moveTo(unit, route.to.x, route.to.y)).toBe(true);
      const ticks = Math.ceil((3 * route.length) / 160) * 60 + 600;
      for (let t = 0; t < ticks; t++) {
        w.step(1);
        w.states(state, 1);
        if (state[StateField.State] === UnitState.ReachedGoal || state[StateField.State] === UnitState.PathFailed) break;
      }
      if (state[StateField.State] === UnitState.ReachedGoal && Math.hypot(state[0] - route.to.x, state[1] - route.to.y) < 9) arrived++;
      w.destroy();
    }
    // Gaps narrower than the unit between raised floors are no way through for it (docs/units.md, clearance).
    expect(arrived / tried.length).toBeGreaterThanOrEqual(0.95);
  });

  // The path searches are tuned for speed (heaps, caches); every such change must give the
  // same corners bit for bit (unit runs, and their pinned hashes, follow the paths). The pin
  // was taken before the tuning; a change that moves it on purpose says why and takes a new one.
  it("gives the same corners, bit for bit, as before the searches were tuned", () => {
    const point = pointsInLevel(doc, (x, y) => level.sectorAt(x, y), 12);
    let hash = 0xcbf29ce484222325n,
      joined = 0;
    const mix = (byte: number) => {
      hash = ((hash ^ BigInt(byte)) * 0x100000001b3n) & 0xffffffffffffffffn;
    };
    for (let i = 0; i < 3000; i++) {
      const from = point(),
        to = point();
      const corners = world.findPath(from.x, from.y, to.x, to.y, RADIUS, HEIGHT, STEP);
      joined += corners.length > 0 ? 1 : 0;
      mix(corners.length);
      for (const byte of new Uint8Array(Float64Array.from(corners).buffer)) mix(byte);
    }
    expect(joined).toBeGreaterThan(200);
    // Moved on purpose: legs keep the radius from the corners of the sides they cross, a gap one
    // body wide costs a detour, and the start's triangle is left by any side (docs/units.md, Pathfinding).
    expect(hash.toString(16)).toBe("7175c3d0eaed16a4");
  });
});
