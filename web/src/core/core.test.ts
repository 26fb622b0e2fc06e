// The TypeScript wrapper over the real wasm core, in Node (the same code runs in the worker).
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "./node";
import { CoreLoadError, LocateMethod } from "./core";
import { packLevel } from "../level/pack";
import type { LevelDocument } from "../level/types";

/** Two 128x128 rooms side by side sharing the wall x = 128 (a portal); room 1 has a 32x32 pillar hole. */
function twoRooms(): LevelDocument {
  return {
    format: "wrightwood-level",
    version: 1,
    name: "two rooms",
    vertices: [
      { x: 0, y: 0 },
      { x: 128, y: 0 },
      { x: 128, y: 128 },
      { x: 0, y: 128 },
      { x: 256, y: 0 },
      { x: 256, y: 128 },
      { x: 176, y: 48 },
      { x: 176, y: 80 },
      { x: 208, y: 80 },
      { x: 208, y: 48 },
    ],
    edges: [],
    sectors: [
      { polygons: [{ outer: [0, 1, 2, 3], holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "#404040", ceilingMaterial: "#202020" },
      { polygons: [{ outer: [1, 4, 5, 2], holes: [[6, 7, 8, 9]] }], floor: 16, ceiling: 128, light: 200, floorMaterial: "#404040", ceilingMaterial: "#202020" },
    ],
    things: [],
    scripts: [],
    moves: [],
  };
}

describe("core wrapper", () => {
  it("loads a packed level and answers sector at point with every method", async () => {
    const core = await loadCoreNode();
    expect(core.buildId()).toMatch(/ww-core/);
    const level = core.loadLevel(packLevel(twoRooms()));
    expect(level.sectorCount).toBe(2);
    const cases: [number, number, number][] = [
      [64, 64, 0],
      [150, 20, 1],
      [192, 64, -1], // inside the pillar hole of room 1
      [300, 64, -1],
      [-5, 64, -1],
    ];
    for (const [x, y, expected] of cases) {
      expect(level.sectorAt(x, y), `(${x}, ${y})`).toBe(expected);
      expect(level.sectorAtMethod(x, y, LocateMethod.BruteCrossing)).toBe(expected);
      expect(level.sectorAtMethod(x, y, LocateMethod.BruteQuadrant)).toBe(expected);
    }
    const xy = new Float64Array(cases.flatMap(([x, y]) => [x, y]));
    expect(Array.from(level.sectorAtBatch(xy))).toEqual(cases.map((c) => c[2]));
    level.destroy();
  });

  it("a coarser grid (as the editor uses for edits) builds fewer cells and answers the same", async () => {
    const core = await loadCoreNode();
    const blob = packLevel(twoRooms());
    const fine = core.loadLevel(blob);
    const coarse = core.loadLevel(blob, { cellsPerEdge: 1 });
    const f = fine.stats(),
      c = coarse.stats();
    expect(c.gridWidth * c.gridHeight).toBeLessThan(f.gridWidth * f.gridHeight);
    for (let x = -8; x <= 264; x += 7) for (let y = -8; y <= 136; y += 7) expect(coarse.sectorAt(x + 0.5, y + 0.5)).toBe(fine.sectorAt(x + 0.5, y + 0.5));
    fine.destroy();
    coarse.destroy();
  });

  it("keeps a body at arm's length: nearest wall and sliding", async () => {
    const core = await loadCoreNode();
    const level = core.loadLevel(packLevel(twoRooms()));
    const wall = level.nearestWall(64, 10, 0);
    expect(wall).toBeDefined();
    expect(wall!.distance).toBeCloseTo(10, 9);
    expect(wall!.y).toBeCloseTo(0, 9);
    // Walk into the bottom wall at a slant: the body stops 16 units from it and slides along x.
    const moved = level.slide(64, 30, 20, -40, 16);
    expect(moved.y).toBeGreaterThanOrEqual(16 - 1e-6);
    expect(moved.x).toBeGreaterThan(64);
    expect(moved.sector).toBe(0);
    level.destroy();
  });

  it("walks a first-person walker: steps up into room 1 across the portal, held off the walls", async () => {
    const core = await loadCoreNode();
    const level = core.loadLevel(packLevel(twoRooms()));
    let state = { x: 64, y: 64, feet: 0, verticalSpeed: 0, sector: 0, onGround: true };
    for (let tick = 0; tick < 40; tick++) state = level.walk(state, 4, 0, 1 / 60);
    expect(state.sector).toBe(1);
    expect(state.feet).toBe(16);
    expect(state.x).toBeCloseTo(176 - 16, 6); // stopped at arm's length from the pillar hole's west wall
    expect(() => level.walk(state, Number.NaN, 0, 1 / 60)).toThrow(RangeError);
    level.destroy();
  });

  it("refuses a bad blob with a code and a message naming the byte offset", async () => {
    const core = await loadCoreNode();
    const blob = packLevel(twoRooms());
    const bad = blob.slice();
    bad[0] = 0x58; // magic
    expect(() => core.loadLevel(bad)).toThrow(CoreLoadError);
    const truncated = blob.slice(0, blob.length - 3);
    try {
      core.loadLevel(truncated);
      expect.unreachable();
    } catch (error) {
      expect(error).toBeInstanceOf(CoreLoadError);
      expect((error as CoreLoadError).message).toMatch(/byte|size/);
    }
    // A vertex index out of range, in the first edge record (header 32 + 10 vertices + 2 sectors + 3 loops).
    const edgeOffset = 32 + 10 * 8 + 2 * 24 + 3 * 8;
    const dangling = blob.slice();
    new DataView(dangling.buffer).setUint32(edgeOffset, 9001, true);
    expect(() => core.loadLevel(dangling)).toThrow(new RegExp(`${edgeOffset}`));
    // The core still works after refusing.
    expect(core.loadLevel(blob).sectorAt(64, 64)).toBe(0);
  });

  it("reports a trap as a WebAssembly.RuntimeError, the signal the worker turns into a crash report", async () => {
    const core = await loadCoreNode();
    expect(() => core.debugTrap()).toThrow(WebAssembly.RuntimeError);
  });

  it("tracks its heap: loading and destroying a level leaks nothing", async () => {
    const core = await loadCoreNode();
    core.loadLevel(packLevel(twoRooms())).destroy(); // the first load may set up the level pool
    const before = core.memoryInUse();
    const level = core.loadLevel(packLevel(twoRooms()));
    expect(core.memoryInUse()).toBeGreaterThan(before);
    expect(core.memoryPeak()).toBeGreaterThanOrEqual(core.memoryInUse());
    level.destroy();
    expect(core.memoryInUse()).toBe(before);
  });
});
