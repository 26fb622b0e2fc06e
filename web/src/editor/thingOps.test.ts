// Thing placement and unit orders as commands: one undo step each, refusals that say what to do.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/create";
import { EditorStore } from "./store";
import { validateLevel } from "../level/validate";
import { placeThing, routeOrder, setUnitField, setUnitOrders, thingCommands, wholeGroupOf } from "./thingOps";

describe("thing ops", () => {
  it("places a thing at a whole-unit point, selects it, and undoes in one step", () => {
    const store = new EditorStore(createRoomLevel());
    const before = store.doc.things.length;
    expect(store.run(thingCommands.placeThing("unit", { x: 64, y: 96 })).ok).toBe(true);
    expect(store.doc.things.at(-1)).toEqual({ x: 64, y: 96, angle: 0, type: "unit" });
    expect(store.selection.things).toEqual([before]);
    store.undo();
    expect(store.doc.things.length).toBe(before);
    expect(placeThing(store.doc, "unit", { x: 1.5, y: 0 })).toMatchObject({ ok: false, message: expect.stringMatching(/whole map units/) });
  });

  it("stores an order on every selected unit, refuses non-units, clears with undefined", () => {
    const doc = createRoomLevel();
    doc.things.push({ x: 64, y: 64, angle: 0, type: "unit" }, { x: 96, y: 64, angle: 0, type: "unit" });
    const order = routeOrder(
      [
        { x: 300, y: 40 },
        { x: 300, y: 200 },
      ],
      "pingpong",
    );
    expect(order).toEqual({
      kind: "patrol",
      points: [
        { x: 300, y: 40 },
        { x: 300, y: 200 },
      ],
      mode: "pingpong",
    });
    const result = setUnitOrders(doc, [1, 2], order as never);
    expect(result.ok && result.doc.things.slice(1).map((t) => t.order)).toEqual([order, order]);
    expect(setUnitOrders(doc, [0, 1], { kind: "hold" })).toMatchObject({ ok: false, message: expect.stringMatching(/thing 0 is not a unit/) });
    expect(setUnitOrders(doc, [], { kind: "hold" }).ok).toBe(false);
    const cleared = result.ok ? setUnitOrders(result.doc, [1], undefined) : result;
    expect(cleared.ok && cleared.doc.things[1].order).toBeUndefined();
    expect(routeOrder([{ x: 1, y: 2 }], "route")).toEqual({ kind: "move", to: { x: 1, y: 2 } });
    expect(routeOrder([{ x: 1, y: 2 }], "loop")).toMatch(/at least two points/);
    expect(routeOrder([], "route")).toMatch(/at least one point/);
  });

  it("sets one movement field per unit, keeping the others", () => {
    const doc = createRoomLevel();
    doc.things.push({ x: 64, y: 64, angle: 0, type: "unit", unit: { hardRadius: 20, softRadius: 30 } }, { x: 96, y: 64, angle: 0, type: "unit" });
    const result = setUnitField(doc, [1, 2], "maxSpeed", 90);
    expect(result.ok && result.doc.things.slice(1).map((t) => t.unit)).toEqual([{ hardRadius: 20, softRadius: 30, maxSpeed: 90 }, { maxSpeed: 90 }]);
    const reset = result.ok ? setUnitField(result.doc, [2], "maxSpeed", undefined) : result;
    expect(reset.ok && reset.doc.things[2].unit).toBeUndefined();
    const turning = setUnitField(doc, [1], "turnRadius", 32);
    expect(turning.ok && turning.doc.things[1].unit).toEqual({ hardRadius: 20, softRadius: 30, turnRadius: 32 });
  });

  it("refuses a field value the core would refuse the unit for, saying which rule and how to fix it", () => {
    const doc = createRoomLevel();
    doc.things.push({ x: 64, y: 64, angle: 0, type: "unit", unit: { hardRadius: 20, softRadius: 30 } }, { x: 96, y: 64, angle: 0, type: "unit" });
    // Above the default soft radius (24): the soft radius must be raised first.
    expect(setUnitField(doc, [2], "hardRadius", 70)).toEqual({
      ok: false,
      message: 'Not applied: Unit (thing 2)\'s unit has the default softRadius 24, smaller than its hardRadius 70; set "softRadius" to at least 70.',
    });
    expect(setUnitField(doc, [1], "softRadius", 10)).toMatchObject({
      ok: false,
      message: expect.stringContaining("its softRadius 10, smaller than its hardRadius 20"),
    });
    expect(setUnitField(doc, [1, 2], "maxSpeed", 0)).toMatchObject({ ok: false, message: expect.stringContaining("it must be a number above 0") });
    expect(setUnitField(doc, [1], "priority", 1.5)).toMatchObject({ ok: false });
    // In the right order both edits go through.
    const soft = setUnitField(doc, [2], "softRadius", 80);
    expect(soft.ok && setUnitField(soft.doc, [2], "hardRadius", 70).ok).toBe(true);
  });

  it("groups units with a formation, regroups, orders the group and ungroups, each one valid undo step", () => {
    const doc = createRoomLevel();
    const first = doc.things.length;
    for (let i = 0; i < 4; i++) doc.things.push({ x: 64 + 32 * i, y: 64, angle: 0, type: "unit", order: { kind: "hold" } });
    const store = new EditorStore(doc);
    const units = [first, first + 1, first + 2, first + 3];
    expect(store.run(thingCommands.groupUnits(units.slice(0, 3), { shape: "box", spacing: 40 })).ok).toBe(true);
    expect(store.doc.groups).toEqual([{ id: 1, formation: { shape: "box", spacing: 40 } }]);
    expect(wholeGroupOf(store.doc, units.slice(0, 3))).toBe(1);
    expect(wholeGroupOf(store.doc, units.slice(0, 2))).toBeUndefined();
    // Two of them into a second group: the first keeps its last member; a group left empty goes.
    expect(store.run(thingCommands.groupUnits(units.slice(1, 4), { shape: "line", spacing: 32 })).ok).toBe(true);
    expect(store.doc.groups!.map((g) => g.id)).toEqual([1, 2]);
    expect(store.run(thingCommands.groupUnits([first], undefined)).ok).toBe(true);
    expect(store.doc.groups!.map((g) => g.id)).toEqual([2, 1]);
    expect(store.doc.groups!.find((g) => g.id === 1)).toEqual({ id: 1 });
    // A group order replaces its members' own orders (the validator warns about both).
    expect(store.run(thingCommands.setGroupOrder(2, { x: 200, y: 100 })).ok).toBe(true);
    expect(units.slice(1).map((t) => store.doc.things[t].order)).toEqual([undefined, undefined, undefined]);
    expect(store.doc.things[first].order).toEqual({ kind: "hold" });
    expect(store.run(thingCommands.setGroupFormation(2, { shape: "wedge", spacing: 50 })).ok).toBe(true);
    const check = validateLevel(JSON.parse(JSON.stringify(store.doc)));
    expect(check.problems.filter((p) => p.code === "unit-field-ignored" || p.severity === "error")).toEqual([]);
    expect(store.run(thingCommands.ungroupUnits(units)).ok).toBe(true);
    expect(store.doc.groups).toBeUndefined();
    expect(units.map((t) => store.doc.things[t].unit)).toEqual([undefined, undefined, undefined, undefined]);
    // Every step undoes back to the start.
    for (let i = 0; i < 6; i++) store.undo();
    expect(store.doc.groups).toBeUndefined();
    expect(units.map((t) => store.doc.things[t].order)).toEqual(units.map(() => ({ kind: "hold" })));
    expect(store.run(thingCommands.groupUnits([0], undefined))).toMatchObject({ ok: false });
    expect(store.run(thingCommands.groupUnits(units, { shape: "box", spacing: 0 }))).toMatchObject({ ok: false, message: expect.stringMatching(/spacing/) });
    expect(store.run(thingCommands.setGroupOrder(9, { x: 0, y: 0 }))).toMatchObject({ ok: false, message: expect.stringMatching(/no group 9/) });
  });

  it("stores a formation's facing in degrees, as one undo step; refuses a facing that is not a number", () => {
    const doc = createRoomLevel();
    const first = doc.things.length;
    doc.things.push({ x: 64, y: 64, angle: 180, type: "unit" }, { x: 64, y: 112, angle: 180, type: "unit" });
    const store = new EditorStore(doc);
    expect(store.run(thingCommands.groupUnits([first, first + 1], { shape: "line", spacing: 48, facing: 180 })).ok).toBe(true);
    expect(store.doc.groups).toEqual([{ id: 1, formation: { shape: "line", spacing: 48, facing: 180 } }]);
    expect(store.run(thingCommands.setGroupFormation(1, { shape: "line", spacing: 48, facing: 90 })).ok).toBe(true);
    expect(store.doc.groups![0].formation).toEqual({ shape: "line", spacing: 48, facing: 90 });
    expect(validateLevel(JSON.parse(JSON.stringify(store.doc))).problems.filter((p) => p.severity === "error")).toEqual([]);
    store.undo();
    expect(store.doc.groups![0].formation!.facing).toBe(180);
    expect(store.run(thingCommands.setGroupFormation(1, { shape: "line", spacing: 48, facing: Number.NaN }))).toMatchObject({
      ok: false,
      message: expect.stringMatching(/facing must be a number of degrees/),
    });
    expect(store.run(thingCommands.groupUnits([first], { shape: "box", spacing: 48, facing: Infinity }))).toMatchObject({
      ok: false,
      message: expect.stringMatching(/facing/),
    });
    expect(store.doc.groups![0].formation!.facing).toBe(180);
  });
});
