// Unit things, orders and groups in the level document (docs/level-format.md, "Units").
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "./create";
import { loadLevel } from "./load";
import { validateLevel } from "./validate";
import { guardMove } from "../moves/presets";

function withUnits(patch: Record<string, unknown>): Record<string, unknown> {
  return { ...JSON.parse(JSON.stringify(createRoomLevel())), ...patch };
}

describe("unit fields", () => {
  it("keep every field through validation, and a v1 document without them is unchanged", () => {
    const things = [
      {
        x: 64,
        y: 64,
        angle: 90,
        type: "unit",
        unit: {
          hardRadius: 12,
          softRadius: 20,
          height: 40,
          stepHeight: 8,
          maxSpeed: 100,
          acceleration: 300,
          deceleration: 400,
          turnRate: 3,
          turnRadius: 24,
          arriveDistance: 4,
          priority: -2,
          group: "b",
        },
        order: {
          kind: "patrol",
          mode: "pingpong",
          points: [
            { x: 10.5, y: 20 },
            { x: 30, y: 40 },
          ],
        },
      },
      { x: 96, y: 64, angle: 0, type: "unit", unit: { group: 7 } },
      { x: 96, y: 96, angle: 0, type: "unit", order: { kind: "hold" } },
      { x: 128, y: 64, angle: 0, type: "unit", order: { kind: "stop" } },
      { x: 160, y: 64, angle: 0, type: "unit", order: { kind: "waypoints", points: [{ x: 200, y: 200 }] } },
    ];
    const groups = [
      { id: 7, formation: { shape: "wedge", spacing: 40, facing: 45, turnRate: 1 }, order: { kind: "move", to: { x: 400, y: 200 } } },
      { id: "b" },
    ];
    const { document, problems } = validateLevel(withUnits({ things, groups }));
    expect(problems).toEqual([]);
    expect(document!.things).toEqual(things);
    expect(document!.groups).toEqual(groups);
    const plain = createRoomLevel();
    expect(validateLevel(JSON.parse(JSON.stringify(plain))).document).toEqual(plain);
    expect("groups" in validateLevel(JSON.parse(JSON.stringify(plain))).document!).toBe(false);
  });

  it("report group problems with their paths", () => {
    const { problems } = validateLevel(
      withUnits({
        groups: [
          { id: "a" },
          { id: "a" },
          { id: "" },
          { id: "c", formation: { shape: "circle" } },
          { id: "d", formation: { shape: "line", spacing: 0 } },
          { id: "e", order: { kind: "patrol", points: [] } },
        ],
      }),
    );
    const at = (path: string) => problems.find((p) => p.path === path)?.code;
    expect(at("$.groups[1].id")).toBe("duplicate-group-id");
    expect(at("$.groups[2].id")).toBe("wrong-type");
    expect(at("$.groups[3].formation.shape")).toBe("out-of-range");
    expect(at("$.groups[3].formation.spacing")).toBe("missing-field");
    expect(at("$.groups[4].formation.spacing")).toBe("out-of-range");
    expect(at("$.groups[5].order.kind")).toBe("out-of-range");
  });

  it("warn about orders that do nothing and unit fields on other things", () => {
    const { document, problems } = validateLevel(
      withUnits({
        groups: [
          { id: "g", order: { kind: "move", to: { x: 1, y: 1 } } },
          { id: "empty", order: { kind: "move", to: { x: 1, y: 1 } } },
        ],
        things: [
          { x: 64, y: 64, angle: 0, type: "unit", unit: { group: "g" }, order: { kind: "hold" } },
          { x: 96, y: 64, angle: 0, type: "prop", order: { kind: "hold" } },
        ],
      }),
    );
    expect(document).toBeDefined();
    expect(problems.map((p) => [p.code, p.path])).toEqual([
      ["unit-field-ignored", "$.things[0].order"],
      ["unit-field-ignored", "$.things[1]"],
      ["unit-field-ignored", "$.groups[1].order"],
    ]);
    expect(problems.every((p) => p.severity === "warning")).toBe(true);
  });

  it("read a play order and check its move is in the library", () => {
    const { document, problems } = validateLevel(
      withUnits({
        moves: [guardMove("guard")],
        things: [
          { x: 64, y: 64, angle: 0, type: "unit", order: { kind: "play", move: "guard" } },
          { x: 96, y: 64, angle: 0, type: "unit", order: { kind: "play", move: "lunge" } },
          { x: 128, y: 64, angle: 0, type: "unit", order: { kind: "play" } },
        ],
      }),
    );
    expect(document).toBeUndefined();
    expect(problems.map((p) => [p.code, p.path])).toEqual([
      ["missing-field", "$.things[2].order.move"],
      ["dangling-index", "$.things[1].order.move"],
    ]);
    expect(problems[1].message).toContain('"lunge"');
    expect(problems[1].message).toContain('"guard"');
    const ok = validateLevel(
      withUnits({ moves: [guardMove("guard")], things: [{ x: 64, y: 64, angle: 0, type: "unit", order: { kind: "play", move: "guard" } }] }),
    );
    expect(ok.problems).toEqual([]);
    expect(ok.document!.things[0].order).toEqual({ kind: "play", move: "guard" });
  });

  it("load through loadLevel (migration keeps version 1)", () => {
    const text = JSON.stringify(withUnits({ groups: [{ id: 1 }], things: [{ x: 1, y: 1, angle: 0, type: "unit", unit: { group: 1 } }] }));
    const { document, problems } = loadLevel(text);
    expect(problems).toEqual([]);
    expect(document!.version).toBe(1);
    expect(document!.things[0].unit).toEqual({ group: 1 });
  });
});
