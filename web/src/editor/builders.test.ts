// The builders: make door (ceiling, textures, the DR special with the front
// facing out, the door's handler, which the wasm core runs: used in front of
// it, the door opens, waits and closes, as an imported one does) and the stair
// builder (N strips parallel to the edge, floors a step apart, the area kept),
// each one undo step.
import { beforeAll, describe, expect, it } from "vitest";
import { EdgeFlag, edgeKey, inFrontOfEdge, loopArea2, type Edge, type LevelDocument } from "../level";
import type { Core } from "../core/core";
import { loadCoreNode } from "../core/node";
import { Simulation } from "../sim/simulation";
import { exportWad } from "../doom/export";
import { importMap } from "../import/index";
import { commands } from "./commands";
import { EditorStore } from "./store";
import { chooseDoorTextures, DEFAULT_DOOR_TEXTURES, makeDoor } from "./ops/builders";
import { blockingProblems, emptyDoc, expectOk, rect } from "./testing";

/** Two rooms (floor 0, ceiling 128) with a 16-unit door sector between them (96..160), drawn as a user draws. */
function roomsWithDoorway(): { store: EditorStore; door: number } {
  const store = new EditorStore(emptyDoc());
  for (const [x0, y0, x1, y1] of [
    [0, 0, 256, 256],
    [272, 0, 528, 256],
    [256, 96, 272, 160],
  ]) {
    const [a, , c] = rect(x0, y0, x1, y1);
    expect(store.run(commands.drawRectangle(a, c)).ok).toBe(true);
  }
  return { store, door: 2 };
}

const at = (doc: LevelDocument, i: number) => doc.vertices[i];
/** Whether the sector's loops run a→b somewhere (then it is the edge's back sector). */
function runs(doc: LevelDocument, sector: number, a: number, b: number): boolean {
  return doc.sectors[sector].polygons.some((p) => [p.outer, ...p.holes].some((loop) => loop.some((v, k) => v === a && loop[(k + 1) % loop.length] === b)));
}
function doorEdges(doc: LevelDocument, door: number): { portals: Edge[]; walls: Edge[] } {
  const portals: Edge[] = [],
    walls: Edge[] = [];
  for (const e of doc.edges) {
    const inDoor = runs(doc, door, e.a, e.b) || runs(doc, door, e.b, e.a);
    if (!inDoor) continue;
    const shared = doc.sectors.some((_, s) => s !== door && (runs(doc, s, e.a, e.b) || runs(doc, s, e.b, e.a)));
    (shared ? portals : walls).push(e);
  }
  return { portals, walls };
}

describe("make door", () => {
  let core: Core;
  beforeAll(async () => {
    core = await loadCoreNode();
  });

  it("closes the door, textures it, puts special 1 on its two-sided edges facing out, and undo gives the level back", () => {
    const { store, door } = roomsWithDoorway();
    const before = store.doc;
    const result = store.run(commands.makeDoor([door]));
    expect(result.ok).toBe(true);
    const doc = store.doc;
    expect(doc.sectors[door].ceiling).toBe(doc.sectors[door].floor);
    const { portals, walls } = doorEdges(doc, door);
    expect(portals).toHaveLength(2);
    expect(walls).toHaveLength(2);
    for (const e of portals) {
      expect(e.special).toBe(1);
      // Front faces out: the door is the back sector (its loop runs a→b), the room the front.
      expect(runs(doc, door, e.a, e.b)).toBe(true);
      expect(e.front?.upper).toBe(DEFAULT_DOOR_TEXTURES.door);
      expect(e.flags & EdgeFlag.TwoSided).toBe(EdgeFlag.TwoSided);
      expect(e.flags & (EdgeFlag.UpperUnpegged | EdgeFlag.LowerUnpegged)).toBe(0);
    }
    for (const e of walls) {
      expect(e.special).toBe(0);
      // A jamb's front faces the door (its loop runs b→a): the track does not move with the door.
      expect(runs(doc, door, e.b, e.a)).toBe(true);
      expect(e.front?.middle).toBe(DEFAULT_DOOR_TEXTURES.track);
      expect(e.flags & EdgeFlag.LowerUnpegged).toBe(EdgeFlag.LowerUnpegged);
      expect(Math.abs(at(doc, e.a).y - at(doc, e.b).y)).toBe(0); // the door's top and bottom sides
    }
    // One handler per door edge, as the importer writes a DR door's, opening to the lowest neighbouring ceiling - 4.
    expect(doc.scripts.map((s) => s.name)).toEqual(["doom-specials"]);
    const source = doc.scripts[0].source;
    for (const e of portals) {
      const index = doc.edges.indexOf(e);
      expect(source).toContain(`on use edge ${index} {\n  spawn door_raise(sector ${door}, 124, DOOR_SPEED)\n}`);
    }
    expect(blockingProblems(doc)).toEqual([]);
    expect(store.undo()).toBe(true);
    expect(store.doc).toEqual(before);
  });

  it("flips a door edge whose front faced into the door, keeping each side's textures on its sector", () => {
    const { store, door } = roomsWithDoorway();
    // The west door edge, recorded with its front on the door's side (a→b as the room's loop runs it).
    const doc0 = store.doc;
    const west = doc0.sectors[door].polygons[0].outer.findIndex((v, k, loop) => at(doc0, v).x === 256 && at(doc0, loop[(k + 1) % loop.length]).x === 256);
    const loop = doc0.sectors[door].polygons[0].outer;
    const [u, v] = [loop[west], loop[(west + 1) % loop.length]];
    const record: Edge = { a: v, b: u, flags: 0, special: 0, tag: 0, front: { lower: "DOORSIDE" }, back: { lower: "ROOMSIDE", offsetX: 3 } };
    expect(store.apply("Set edge", (d) => ({ ok: true, doc: { ...d, edges: [...d.edges, record] } })).ok).toBe(true);
    expect(store.run(commands.makeDoor([door])).ok).toBe(true);
    const e = store.doc.edges.find((r) => edgeKey(r.a, r.b) === edgeKey(u, v))!;
    expect([e.a, e.b]).toEqual([u, v]);
    // The room's side is the front now: its lower kept, its offsets reset under the door texture.
    expect(e.front).toEqual({ lower: "ROOMSIDE", upper: DEFAULT_DOOR_TEXTURES.door });
    expect(e.back).toEqual({ lower: "DOORSIDE" });
    expect(e.special).toBe(1);
  });

  it("opens in the core as an imported door does: use it, it rises to its top, waits Doom's 150 tics and closes", () => {
    const { store, door } = roomsWithDoorway();
    expect(store.run(commands.makeDoor([door])).ok).toBe(true);
    const doc = store.doc;
    const edge = doc.edges.findIndex((e) => e.special === 1 && at(doc, e.a).x === 256);
    const sim = Simulation.create(core, doc);
    try {
      const stand = inFrontOfEdge(doc, edge, 32);
      expect(stand.x).toBeLessThan(256); // in the west room, facing the door
      sim.createPlayer(stand.x, stand.y, stand.yaw);
      sim.step(2);
      expect(sim.surfaceHeight(door, "ceiling")).toBe(0);
      sim.usePlayer();
      const heights: number[] = [];
      for (let t = 0; t < 800; t++) {
        sim.step(1);
        heights.push(sim.surfaceHeight(door, "ceiling"));
      }
      const opened = heights.indexOf(124);
      expect(opened).toBeGreaterThan(0);
      // Doom's door speed, 70 units a second: 124 units take about 106 ticks.
      expect(opened).toBeGreaterThanOrEqual(Math.ceil((124 / 70) * 60) - 1);
      const closing = heights.findIndex((h, t) => t > opened && h < 124);
      expect(closing - opened).toBeGreaterThanOrEqual(Math.floor((150 / 35) * 60));
      expect(heights[heights.length - 1]).toBe(0);
    } finally {
      sim.destroy();
    }
  });

  it("exports as a Doom door: special 1 on two-sided linedefs whose back side is the door, which the importer opens again", () => {
    const { store, door } = roomsWithDoorway();
    expect(store.run(commands.makeDoor([door])).ok).toBe(true);
    const { bytes } = exportWad(store.doc, core, { map: "MAP01" });
    const back = importMap(bytes, "MAP01");
    const lines = back.document.edges.filter((e) => e.special === 1);
    expect(lines).toHaveLength(2);
    // The importer's translation of the exported WAD: a DR handler on each, acting on the sector behind the line.
    const source = back.document.scripts[0].source;
    const doorSectors = [...source.matchAll(/spawn door_raise\(sector (\d+), (\d+), DOOR_SPEED\)/g)].map((m) => [Number(m[1]), Number(m[2])]);
    expect(doorSectors).toHaveLength(2);
    for (const [sector, top] of doorSectors) {
      expect(back.document.sectors[sector].ceiling).toBe(back.document.sectors[sector].floor);
      expect(top).toBe(124);
    }
    expect(back.specials.doorAndLiftLines).toEqual({ translated: 2, total: 2 });
    // The rooms' walls were never textured: the door's textures do not stop them getting the default wall.
    const roomWalls = back.document.edges.filter((e) => !e.back && e.front?.middle !== "DOORTRAK");
    expect(roomWalls.length).toBeGreaterThanOrEqual(8);
    for (const e of roomWalls) expect(e.front?.middle).toBe("STARTAN3");
    expect(lines.every((e) => e.front?.upper === DEFAULT_DOOR_TEXTURES.door || e.back?.upper === DEFAULT_DOOR_TEXTURES.door)).toBe(true);
  });

  it("adds its handlers to the script that has the door functions, once per edge", () => {
    const { store, door } = roomsWithDoorway();
    expect(store.run(commands.makeDoor([door])).ok).toBe(true);
    const first = store.doc.scripts[0].source;
    // Made again (the ceiling is already down): nothing new in the script.
    expect(store.run(commands.makeDoor([door])).ok).toBe(true);
    expect(store.doc.scripts).toHaveLength(1);
    expect(store.doc.scripts[0].source).toBe(first);
    expect(first.match(/^on use edge \d+ \{/gm)).toHaveLength(2);
  });

  it("refuses a sector with no two-sided edge, one with no room to open, and two doors sharing an edge", () => {
    const store = new EditorStore(emptyDoc());
    const [a, , c] = rect(0, 0, 128, 128);
    store.run(commands.drawRectangle(a, c));
    const alone = store.run(commands.makeDoor([0]));
    expect(alone.ok).toBe(false);
    expect(!alone.ok && alone.message).toMatch(/cannot be a door: none of its edges is shared with another sector/);

    const { store: rooms, door } = roomsWithDoorway();
    rooms.run(commands.setSectorProperties([0, 1], { ceiling: 4 }));
    const low = rooms.run(commands.makeDoor([door]));
    expect(!low.ok && low.message).toMatch(/lowest neighbouring ceiling minus 4 \(0\), which is not above its floor \(0\)/);

    const { store: pair } = roomsWithDoorway();
    const both = pair.run(commands.makeDoor([0, 2]));
    expect(!both.ok && both.message).toMatch(/both selected and share an edge/);
  });

  it("picks door textures the WAD has, else those the map uses, else Doom's names", () => {
    const doc = emptyDoc();
    expect(chooseDoorTextures(doc, ["STARTAN3", "DOOR1", "DOORTRAK"])).toEqual({ door: "DOOR1", track: "DOORTRAK" });
    expect(chooseDoorTextures(doc, ["BIGDOOR9", "DOORTRAK2"])).toEqual({ door: "BIGDOOR9", track: "DOORTRAK2" });
    expect(chooseDoorTextures(doc, null)).toEqual(DEFAULT_DOOR_TEXTURES);
    const used = { ...doc, edges: [{ a: 0, b: 1, flags: 0, special: 0, tag: 0, front: { upper: "bigdoor1" } }] };
    expect(chooseDoorTextures(used, null)).toEqual({ door: "bigdoor1", track: "DOORTRAK" });
  });
});

/** The floor area of a sector, in square map units. */
const area = (doc: LevelDocument, s: number) =>
  doc.sectors[s].polygons.reduce((sum, p) => sum + (loopArea2(doc.vertices, p.outer) - p.holes.reduce((h, l) => h - loopArea2(doc.vertices, l), 0)) / 2, 0);
const total = (doc: LevelDocument) => doc.sectors.reduce((sum, _, s) => sum + area(doc, s), 0);
/** The y range of a sector's vertices. */
const ys = (doc: LevelDocument, s: number) => {
  const values = doc.sectors[s].polygons[0].outer.map((v) => doc.vertices[v].y);
  return [Math.min(...values), Math.max(...values)];
};
/** The edge of sector 0 running along y = `y`, as a vertex pair. */
function edgeAlong(doc: LevelDocument, y: number): [number, number] {
  const loop = doc.sectors[0].polygons[0].outer;
  const k = loop.findIndex((v, i) => doc.vertices[v].y === y && doc.vertices[loop[(i + 1) % loop.length]].y === y);
  return [loop[k], loop[(k + 1) % loop.length]];
}

describe("stair builder", () => {
  function corridor(): EditorStore {
    const store = new EditorStore(emptyDoc());
    expect(store.run(commands.drawRectangle({ x: 0, y: 0 }, { x: 256, y: 128 }, { ceiling: 256 })).ok).toBe(true);
    return store;
  }

  it("cuts N strips parallel to the edge, each a step higher, keeping the area; one undo step", () => {
    const store = corridor();
    const before = store.doc;
    const result = store.run(commands.buildStairs(0, edgeAlong(before, 0), { steps: 4, stepHeight: 16, direction: "up" }));
    expect(result.ok).toBe(true);
    const doc = store.doc;
    expect(doc.sectors).toHaveLength(4);
    const strips = doc.sectors.map((s, i) => ({ floor: s.floor, ceiling: s.ceiling, ys: ys(doc, i) })).sort((p, q) => p.ys[0] - q.ys[0]);
    expect(strips).toEqual([
      { floor: 16, ceiling: 256, ys: [0, 32] },
      { floor: 32, ceiling: 256, ys: [32, 64] },
      { floor: 48, ceiling: 256, ys: [64, 96] },
      { floor: 64, ceiling: 256, ys: [96, 128] },
    ]);
    expect(total(doc)).toBe(256 * 128);
    expect(blockingProblems(doc)).toEqual([]);
    expect(store.undo()).toBe(true);
    expect(store.doc).toEqual(before);
  });

  it("steps down from the edge, and from the far edge of the same room", () => {
    const store = corridor();
    expect(store.run(commands.buildStairs(0, edgeAlong(store.doc, 128), { steps: 3, stepHeight: 8, direction: "down" })).ok).toBe(true);
    const doc = store.doc;
    const strips = doc.sectors.map((s, i) => ({ floor: s.floor, ys: ys(doc, i) })).sort((p, q) => p.ys[0] - q.ys[0]);
    // 128 / 3 steps: lines at 43 and 85 units from the top edge, on whole units.
    expect(strips).toEqual([
      { floor: -24, ys: [0, 43] },
      { floor: -16, ys: [43, 85] },
      { floor: -8, ys: [85, 128] },
    ]);
    expect(total(doc)).toBe(256 * 128);
  });

  it("cuts an L-shaped room through its inner corner, and a room with a slanted foot", () => {
    const store = new EditorStore(emptyDoc());
    const L = [
      { x: 0, y: 0 },
      { x: 256, y: 0 },
      { x: 256, y: 128 },
      { x: 128, y: 128 },
      { x: 128, y: 256 },
      { x: 0, y: 256 },
    ];
    expect(store.run(commands.drawSector(L, { ceiling: 256 })).ok).toBe(true);
    expect(store.run(commands.buildStairs(0, edgeAlong(store.doc, 0), { steps: 4, stepHeight: 16, direction: "up" })).ok).toBe(true);
    expect(store.doc.sectors.map((s) => s.floor).sort((a, b) => a - b)).toEqual([16, 32, 48, 64]);
    expect(total(store.doc)).toBe(256 * 128 + 128 * 128);
    expect(blockingProblems(store.doc)).toEqual([]);

    // A room whose foot runs at a slant: the step lines run parallel to it, their ends rounded onto the walls.
    const slanted = new EditorStore(emptyDoc());
    const quad = [
      { x: 0, y: 0 },
      { x: 200, y: 100 },
      { x: 150, y: 250 },
      { x: -50, y: 150 },
    ];
    expect(slanted.run(commands.drawSector(quad, { ceiling: 256 })).ok).toBe(true);
    const original = total(slanted.doc);
    const loop = slanted.doc.sectors[0].polygons[0].outer;
    const foot = loop.findIndex((v, i) => slanted.doc.vertices[v].x === 0 && slanted.doc.vertices[loop[(i + 1) % loop.length]].x === 200);
    expect(slanted.run(commands.buildStairs(0, [loop[foot], loop[(foot + 1) % loop.length]], { steps: 5, stepHeight: 8, direction: "up" })).ok).toBe(true);
    const doc = slanted.doc;
    expect(doc.sectors.map((s) => s.floor).sort((a, b) => a - b)).toEqual([8, 16, 24, 32, 40]);
    // Each cut end moves a wall by under a unit: the area changes by less than a unit per end's wall length.
    expect(Math.abs(total(doc) - original)).toBeLessThan(8 * 250);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses what it cannot cut, saying why", () => {
    const store = corridor();
    const edge = edgeAlong(store.doc, 0);
    const refusal = (options: { steps: number; stepHeight: number; direction: "up" | "down" }, e: readonly [number, number] = edge) => {
      const result = store.run(commands.buildStairs(0, e, options));
      return result.ok ? "" : result.message;
    };
    expect(refusal({ steps: 64, stepHeight: 1, direction: "up" })).toMatch(/128 units deep from that edge: 64 steps would be 2\.0 units each/);
    expect(refusal({ steps: 4, stepHeight: 80, direction: "up" })).toMatch(/top step of sector 0 would be at 320, above its ceiling at 256/i);
    expect(refusal({ steps: 1, stepHeight: 8, direction: "up" })).toMatch(/2 or more/);
    expect(refusal({ steps: 4, stepHeight: 8, direction: "up" }, [0, 2])).toMatch(/is not on the outline of sector 0/i);

    // A U open at the top, stepped from its bottom: the steps above the bar would be two pieces each.
    const u = new EditorStore(emptyDoc());
    const U = [
      { x: 0, y: 0 },
      { x: 192, y: 0 },
      { x: 192, y: 192 },
      { x: 128, y: 192 },
      { x: 128, y: 64 },
      { x: 64, y: 64 },
      { x: 64, y: 192 },
      { x: 0, y: 192 },
    ];
    expect(u.run(commands.drawSector(U, { ceiling: 256 })).ok).toBe(true);
    const before = u.doc;
    const result = u.run(commands.buildStairs(0, edgeAlong(u.doc, 0), { steps: 3, stepHeight: 8, direction: "up" }));
    expect(!result.ok && result.message).toMatch(/cannot be cut into 3 steps from that edge: step 2 would be 2 separate pieces/);
    expect(u.doc).toBe(before);
  });

  it("keeps the neighbours of the stairs as they are", () => {
    const store = corridor();
    expect(store.run(commands.drawRectangle({ x: 0, y: -128 }, { x: 256, y: 0 })).ok).toBe(true);
    const below = store.doc.sectors[1];
    expect(store.run(commands.buildStairs(0, edgeAlong(store.doc, 0), { steps: 2, stepHeight: 24, direction: "up" })).ok).toBe(true);
    expect(store.doc.sectors[1]).toEqual(below);
    expect(store.doc.sectors.map((s) => s.floor)).toEqual([24, 0, 48]);
    expect(expectOk(makeDoor(store.doc, [0])).sectors[0].ceiling).toBe(24);
  });
});
