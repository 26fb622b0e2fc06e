// The document-driven unit simulation over the real wasm core, in Node (the worker runs the same class).
// The unit samples are the committed public/levels/ files (made in the editor by tests/e2e/author-samples.spec.ts).
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { createEmptyLevel, createRoomLevel } from "../level/create";
import { validateLevel } from "../level/validate";
import type { LevelDocument, Thing } from "../level/types";
import { Simulation, SimulationError, STATE_STRIDE, StateField, UnitState } from "./simulation";

/** A sample level as committed in public/levels/ (validated by `valid` where a test uses it). */
function sample(file: "doorway.json" | "patrols.json"): LevelDocument {
  return JSON.parse(readFileSync(new URL(`../../../public/levels/${file}`, import.meta.url), "utf8"));
}

/** The two-room level (west room 0..256, east room 256..512 with a pillar at 352..416 × 96..160) with `units` added. */
function roomsWith(...units: Thing[]): LevelDocument {
  const level = createRoomLevel();
  level.things.push(...units);
  return level;
}

function valid(level: LevelDocument): LevelDocument {
  const { document, problems } = validateLevel(JSON.parse(JSON.stringify(level)));
  expect(problems.filter((p) => p.severity === "error")).toEqual([]);
  return document!;
}

function unitState(simulation: Simulation, unit: number) {
  const s = simulation.states();
  const at = unit * STATE_STRIDE;
  return { x: s[at + StateField.X], y: s[at + StateField.Y], state: s[at + StateField.State], sector: s[at + StateField.Sector] };
}

async function hashAfter(level: LevelDocument, ticks: number, seed = 0): Promise<string> {
  const simulation = Simulation.create(await loadCoreNode(), level, { seed });
  simulation.step(ticks);
  const hash = simulation.hash();
  simulation.destroy();
  return hash;
}

describe("Simulation", () => {
  it("a unit with a move order arrives, through the portal into the other room", async () => {
    const level = valid(roomsWith({ x: 64, y: 64, angle: 0, type: "unit", order: { kind: "move", to: { x: 464, y: 200 } } }));
    const simulation = Simulation.create(await loadCoreNode(), level);
    expect(simulation.unitCount).toBe(1);
    expect(simulation.unitThings).toEqual([1]); // thing 0 is the player start
    simulation.step(600);
    const s = unitState(simulation, 0);
    expect(s.state).toBe(UnitState.ReachedGoal);
    expect(Math.hypot(s.x - 464, s.y - 200)).toBeLessThan(8);
    expect(s.sector).toBe(1);
    simulation.destroy();
  });

  it("a loop patrol keeps going round its points; a ping-pong one turns back", async () => {
    const square = [
      { x: 64, y: 64 },
      { x: 192, y: 64 },
      { x: 192, y: 192 },
      { x: 64, y: 192 },
    ];
    const level = valid(
      roomsWith(
        { x: 64, y: 64, angle: 0, type: "unit", order: { kind: "patrol", mode: "loop", points: square } },
        {
          x: 288,
          y: 224,
          angle: 0,
          type: "unit",
          order: {
            kind: "patrol",
            mode: "pingpong",
            points: [
              { x: 288, y: 224 },
              { x: 480, y: 224 },
            ],
          },
        },
      ),
    );
    const simulation = Simulation.create(await loadCoreNode(), level);
    // Sample the loop unit's position every 10 ticks for 30 s: it visits every corner's quadrant, in order, more than once.
    const visits: number[] = [];
    const xs: number[] = [];
    for (let t = 0; t < 180; t++) {
      simulation.step(10);
      const loop = unitState(simulation, 0);
      expect(loop.state).not.toBe(UnitState.ReachedGoal);
      const corner = square.findIndex((p) => Math.hypot(loop.x - p.x, loop.y - p.y) < 16);
      if (corner >= 0 && visits[visits.length - 1] !== corner) visits.push(corner);
      xs.push(unitState(simulation, 1).x);
    }
    expect(visits.length).toBeGreaterThanOrEqual(8);
    for (let i = 1; i < visits.length; i++) expect(visits[i]).toBe((visits[i - 1] + 1) % 4);
    // The ping-pong unit reaches both ends repeatedly.
    const atEast = xs.filter((x) => x > 460).length,
      atWest = xs.filter((x) => x < 308).length;
    expect(atEast).toBeGreaterThan(0);
    expect(atWest).toBeGreaterThan(1);
    expect(unitState(simulation, 1).state).not.toBe(UnitState.ReachedGoal);
    simulation.destroy();
  });

  it("the same document and seed give the same hash in two fresh cores", async () => {
    for (const level of [sample("doorway.json"), sample("patrols.json")]) {
      const a = await hashAfter(valid(level), 300);
      const b = await hashAfter(valid(level), 300);
      expect(a).toMatch(/^[0-9a-f]{16}$/);
      expect(b).toBe(a);
      expect(await hashAfter(valid(level), 301)).not.toBe(a);
    }
  });

  it("the seed seeds the core's random source: part of the state, so of the hash", async () => {
    const level = valid(sample("patrols.json"));
    expect(await hashAfter(level, 200, 1)).toBe(await hashAfter(level, 200, 1));
    expect(await hashAfter(level, 200, 1)).not.toBe(await hashAfter(level, 200, 2));
    expect(await hashAfter(level, 200, 0)).toBe(await hashAfter(level, 200));
    await expect(hashAfter(level, 1, -1)).rejects.toThrow(/seed must be a whole number/);
  });

  it("snapshot, step, restore, step gives the same hash", async () => {
    const simulation = Simulation.create(await loadCoreNode(), valid(sample("doorway.json")));
    simulation.step(120);
    const bytes = simulation.snapshot();
    const atSnapshot = simulation.hash();
    simulation.step(240);
    const later = simulation.hash();
    expect(later).not.toBe(atSnapshot);
    simulation.restore(bytes);
    expect(simulation.hash()).toBe(atSnapshot);
    expect(simulation.tick).toBe(120);
    simulation.step(240);
    expect(simulation.hash()).toBe(later);
    const broken = bytes.slice();
    broken[0] = 0x58;
    expect(() => simulation.restore(broken)).toThrow(/not a snapshot/);
    expect(() => simulation.restore(bytes.subarray(0, 10))).toThrow(/truncated/);
    expect(simulation.hash()).toBe(later); // left as it was
    simulation.destroy();
    expect(() => simulation.hash()).toThrow(SimulationError);
  });

  it("a document with no units works and its hash is stable", async () => {
    const level = valid(createEmptyLevel("nothing"));
    const simulation = Simulation.create(await loadCoreNode(), valid(createRoomLevel()));
    expect(simulation.unitCount).toBe(0);
    expect(simulation.states().length).toBe(0);
    const before = simulation.hash();
    simulation.step(60);
    expect(simulation.tick).toBe(60);
    simulation.destroy();
    expect(await hashAfter(level, 60)).toBe(await hashAfter(level, 60));
    expect(before).toMatch(/^[0-9a-f]{16}$/);
  });

  it("groups: a formation moves to its goal, and hold units never move", async () => {
    const simulation = Simulation.create(await loadCoreNode(), valid(sample("patrols.json")));
    const start = unitState(simulation, 8); // the holding unit
    simulation.step(900);
    for (let i = 0; i < 5; i++) expect(unitState(simulation, i).state).toBe(UnitState.ReachedGoal);
    const hold = unitState(simulation, 8);
    expect(hold.state).toBe(UnitState.Holding);
    expect([hold.x, hold.y]).toEqual([start.x, start.y]);
    expect(simulation.counters().worstOverlap).toBe(0);
    simulation.destroy();
  });

  it("many simulations in one core are created and destroyed cleanly", async () => {
    const core = await loadCoreNode();
    const level = valid(sample("doorway.json"));
    for (let i = 0; i < 40; i++) Simulation.create(core, level).destroy(); // more than the core's 16 worlds
    const a = Simulation.create(core, level);
    const b = Simulation.create(core, level);
    a.step(100);
    b.step(100);
    expect(a.hash()).toBe(b.hash());
    a.destroy();
    b.destroy();
  });
});

describe("unit fields are checked before they reach the core", () => {
  const unitThing = (extra: Record<string, unknown>) => ({ x: 64, y: 64, angle: 0, type: "unit", ...extra });
  const cases: [string, Record<string, unknown>, string][] = [
    ["zero hard radius", unitThing({ unit: { hardRadius: 0 } }), "$.things[1].unit.hardRadius"],
    ["soft below hard", unitThing({ unit: { hardRadius: 20, softRadius: 18 } }), "$.things[1].unit.softRadius"],
    ["default soft below hard", unitThing({ unit: { hardRadius: 30 } }), "$.things[1].unit.softRadius"],
    ["negative speed", unitThing({ unit: { maxSpeed: -1 } }), "$.things[1].unit.maxSpeed"],
    ["string acceleration", unitThing({ unit: { acceleration: "fast" } }), "$.things[1].unit.acceleration"],
    ["fractional priority", unitThing({ unit: { priority: 1.5 } }), "$.things[1].unit.priority"],
    ["unknown group", unitThing({ unit: { group: "nope" } }), "$.things[1].unit.group"],
    ["unknown order kind", unitThing({ order: { kind: "fly" } }), "$.things[1].order.kind"],
    ["move without goal", unitThing({ order: { kind: "move" } }), "$.things[1].order.to"],
    ["goal off the map", unitThing({ order: { kind: "move", to: { x: 2 ** 21, y: 0 } } }), "$.things[1].order.to.x"],
    ["NaN-like goal", unitThing({ order: { kind: "waypoints", points: [{ x: 1, y: "2" }] } }), "$.things[1].order.points[0].y"],
    ["too many waypoints", unitThing({ order: { kind: "waypoints", points: Array.from({ length: 17 }, () => ({ x: 1, y: 1 })) } }), "$.things[1].order.points"],
    ["patrol of one point", unitThing({ order: { kind: "patrol", mode: "loop", points: [{ x: 1, y: 1 }] } }), "$.things[1].order.points"],
    [
      "patrol without mode",
      unitThing({
        order: {
          kind: "patrol",
          points: [
            { x: 1, y: 1 },
            { x: 2, y: 2 },
          ],
        },
      }),
      "$.things[1].order.mode",
    ],
  ];
  for (const [name, thing, path] of cases) {
    it(`${name}: an error at ${path}`, () => {
      const level = JSON.parse(JSON.stringify(createRoomLevel()));
      level.things.push(thing);
      const { document, problems } = validateLevel(level);
      expect(document).toBeUndefined();
      const problem = problems.find((p) => p.path === path && p.severity === "error");
      expect(problem, JSON.stringify(problems)).toBeDefined();
      expect(problem!.message.length).toBeGreaterThan(20);
    });
  }
});

describe("a wedge through a narrow door (the first hour's report)", () => {
  it("a 4-unit wedge passes a 64-wide door and arrives; no member claims arrival while in the doorway", async () => {
    const level = sample("doorway.json");
    // Narrow the 128-wide doorway (sector 1, y 192..320) to 64 (y 224..288).
    for (const v of [4, 5]) level.vertices[v].y = 224;
    for (const v of [6, 7]) level.vertices[v].y = 288;
    level.things = level.things.filter((t) => t.type !== "unit");
    for (const [x, y] of [
      [224, 256],
      [184, 216],
      [184, 296],
      [144, 176],
    ])
      level.things.push({ x, y, angle: 0, type: "unit", unit: { group: 1 } });
    level.groups = [{ id: 1, formation: { shape: "wedge", spacing: 40 }, order: { kind: "move", to: { x: 864, y: 256 } } }];
    const simulation = Simulation.create(await loadCoreNode(), valid(level));
    const falseClaims: string[] = [];
    for (let tick = 0; tick < 60 * 60; tick += 30) {
      simulation.step(30);
      for (let u = 0; u < 4; u++) {
        const s = unitState(simulation, u);
        if (s.state === UnitState.ReachedGoal && s.sector !== 2) falseClaims.push(`tick ${tick + 30}: unit ${u} in sector ${s.sector}`);
      }
    }
    expect(falseClaims).toEqual([]);
    const end = [0, 1, 2, 3].map((u) => unitState(simulation, u));
    expect(end.map((s) => [s.state, s.sector])).toEqual(end.map(() => [UnitState.ReachedGoal, 2]));
    for (const s of end) expect(Math.hypot(s.x - 864, s.y - 256)).toBeLessThan(120);
    simulation.destroy();
  });
});
