// Width warnings from the real core: the doorway sample (a 128-wide door) and units sized to fit or not.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import type { LevelDocument, Thing } from "../level/types";
import { routeWidthProblems } from "./routeWidths";
import { Simulation } from "./simulation";

function doorway(): LevelDocument {
  return JSON.parse(readFileSync(new URL("../../../public/levels/doorway.json", import.meta.url), "utf8"));
}

/** The doorway sample without its units, plus `units`. */
function doorwayWith(...units: Thing[]): LevelDocument {
  const level = doorway();
  level.things = level.things.filter((t) => t.type !== "unit").concat(units);
  level.groups = [];
  return level;
}

async function problemsOf(level: LevelDocument) {
  const sim = Simulation.create(await loadCoreNode(), level);
  try {
    return routeWidthProblems(sim, level);
  } finally {
    sim.destroy();
  }
}

const unit = (x: number, y: number, to: { x: number; y: number }, fields: Thing["unit"] = {}): Thing => ({
  x,
  y,
  angle: 0,
  type: "unit",
  unit: fields,
  order: { kind: "move", to },
});

describe("routeWidthProblems", () => {
  it("warns that the doorway sample's line of five breaks at the 128-wide door, not its 3-wide box", async () => {
    const problems = await problemsOf(doorway());
    expect(problems.map((p) => [p.code, p.path])).toEqual([["formation-too-wide", "$.groups[1].formation"]]);
    const [line] = problems;
    // Five at spacing 48 plus a hard radius of 16 each side: 224 wide.
    expect(line.message).toContain("Group 2's line of 5 is 224 wide");
    expect(line.message).toContain("128 wide, between");
    expect(line.message).toContain("doorway (sector 1)");
    expect(line.at!.y).toBe(256);
    expect([512, 544]).toContain(line.at!.x);
  });

  it("names the portal a unit too wide for every route would stop at; a unit that fits gets none", async () => {
    const problems = await problemsOf(
      doorwayWith(
        unit(100, 100, { x: 900, y: 400 }, { hardRadius: 70, softRadius: 80 }),
        unit(100, 400, { x: 900, y: 100 }, { hardRadius: 64, softRadius: 80 }),
      ),
    );
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatchObject({ code: "unit-too-wide", severity: "warning", path: "$.things[1].order" });
    expect(problems[0].message).toMatch(
      /^Unit \(thing 1\) is 140 wide \(hard radius 70\), but every route to \(900, 400\) has a narrower portal: the widest route passes one 128 wide, between/,
    );
    expect(problems[0].at!.y).toBe(256);
  });

  it("says when a goal has no route at any width: off the map, or behind a ceiling lower than the unit", async () => {
    const problems = await problemsOf(doorwayWith(unit(100, 100, { x: 2000, y: 100 }), unit(100, 100, { x: 900, y: 100 }, { height: 100 })));
    expect(problems.map((p) => [p.code, p.path])).toEqual([
      ["goal-unreachable", "$.things[1].order"],
      ["goal-unreachable", "$.things[2].order"],
    ]);
    expect(problems[0].message).toContain("outside every sector");
    expect(problems[1].message).toContain("ceilings lower than its height (100)");
  });

  it("checks every leg of a patrol loop, the way back to its first point too", async () => {
    const level = doorwayWith({
      x: 100,
      y: 100,
      angle: 0,
      type: "unit",
      unit: { height: 100 },
      order: {
        kind: "patrol",
        mode: "loop",
        points: [
          { x: 400, y: 100 },
          { x: 100, y: 400 },
        ],
      },
    });
    expect(await problemsOf(level)).toEqual([]); // the patrol stays in the west room: the low doorway never matters
    level.things[1].order = {
      kind: "patrol",
      mode: "loop",
      points: [
        { x: 400, y: 100 },
        { x: 900, y: 400 },
      ],
    };
    expect((await problemsOf(level)).map((p) => p.code)).toEqual(["goal-unreachable"]);
  });
});
