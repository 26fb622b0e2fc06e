// Thing placement and unit orders as commands: one undo step each, refusals that say what to do.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/create";
import { EditorStore } from "./store";
import { placeThing, routeOrder, setUnitField, setUnitOrders, thingCommands } from "./thingOps";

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
    const order = routeOrder([{ x: 300, y: 40 }, { x: 300, y: 200 }], "pingpong");
    expect(order).toEqual({ kind: "patrol", points: [{ x: 300, y: 40 }, { x: 300, y: 200 }], mode: "pingpong" });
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
  });
});
