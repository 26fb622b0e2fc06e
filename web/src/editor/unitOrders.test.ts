// The unit order and placement tool, driven as the units panel drives it:
// snapped points, keys, a finish; what it stores is read back from the document.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/create";
import { EditorStore } from "./store";
import { thingCommands } from "./thingOps";
import { UnitOrderTool } from "./tools/unitOrders";

function setUp() {
  const doc = createRoomLevel();
  doc.things.push({ x: 64, y: 64, angle: 0, type: "unit" }, { x: 96, y: 64, angle: 0, type: "unit" }, { x: 128, y: 64, angle: 0, type: "unit" });
  const store = new EditorStore(doc);
  const messages: string[] = [];
  const changes: string[] = [];
  const tool = new UnitOrderTool({
    document: () => store.doc,
    run: (command) => store.run(command).ok,
    notify: (message) => messages.push(message),
    changed: (what) => changes.push(what),
  });
  return { store, tool, messages, changes };
}

describe("UnitOrderTool", () => {
  it("draws a patrol loop point by point and stores it on the units as one undo step", () => {
    const { store, tool, changes } = setUp();
    expect(tool.begin("loop", [1, 2])).toBe(true);
    expect(tool.state).toBe("drawing");
    tool.addPoint({ x: 300, y: 40 });
    tool.addPoint({ x: 300, y: 200 });
    tool.addPoint({ x: 10, y: 10 });
    expect(tool.key("Backspace")).toBe(true);
    expect(tool.key("Enter")).toBe(true);
    expect(tool.state).toBe("idle");
    const patrol = {
      kind: "patrol",
      points: [
        { x: 300, y: 40 },
        { x: 300, y: 200 },
      ],
      mode: "loop",
    };
    expect(store.doc.things.slice(1).map((t) => t.order)).toEqual([patrol, patrol, undefined]);
    expect(changes).toEqual(["draft", "points", "points", "points", "points", "draft"]);
    store.undo();
    expect(store.doc.things[1].order).toBeUndefined();
  });

  it("refuses what cannot be stored and keeps drawing", () => {
    const { store, tool, messages } = setUp();
    expect(tool.begin("route", [])).toBe(false);
    expect(messages.at(-1)).toMatch(/Select units first/);
    tool.begin("pingpong", [1]);
    tool.addPoint({ x: 200, y: 200 });
    expect(tool.finish()).toBe(false);
    expect(messages.at(-1)).toMatch(/at least two points/);
    expect(tool.state).toBe("drawing");
    for (let i = 1; i < 16; i++) expect(tool.addPoint({ x: 200 + i, y: 200 })).toBe(true);
    expect(tool.addPoint({ x: 0, y: 0 })).toBe(false);
    expect(messages.at(-1)).toMatch(/at most 16 points/);
    expect(tool.draft?.points.length).toBe(16);
    expect(tool.key("Escape")).toBe(true);
    expect(tool.state).toBe("idle");
    expect(store.doc.things[1].order).toBeUndefined();
    expect(tool.key("Enter")).toBe(false);
  });

  it("drops a double-click's repeated point, and a one-point route of a whole group moves the group", () => {
    const { store, tool } = setUp();
    expect(store.run(thingCommands.groupUnits([1, 2, 3], { shape: "line", spacing: 32 })).ok).toBe(true);
    const group = store.doc.things[1].unit!.group!;
    tool.begin("route", [1, 2, 3]);
    tool.addPoint({ x: 400, y: 100 });
    tool.addPoint({ x: 400, y: 100 });
    expect(tool.finish(true)).toBe(true);
    expect(store.doc.groups?.find((g) => g.id === group)?.order).toEqual({ kind: "move", to: { x: 400, y: 100 } });
    expect(store.doc.things[1].order).toBeUndefined();
    tool.begin("route", [1, 2]);
    tool.addPoint({ x: 50, y: 60 });
    tool.finish();
    expect(store.doc.things.slice(1).map((t) => t.order)).toEqual([{ kind: "move", to: { x: 50, y: 60 } }, { kind: "move", to: { x: 50, y: 60 } }, undefined]);
  });

  it("places the chosen thing type at whole map units, and sets or clears orders", () => {
    const { store, tool, messages } = setUp();
    tool.placeType = "prop";
    expect(tool.place({ x: 40.4, y: 71.6 })).toBe(true);
    expect(store.doc.things.at(-1)).toMatchObject({ type: "prop", x: 40, y: 72 });
    expect(messages.at(-1)).toBe("Placed a prop at (40, 72). Ctrl+Z undoes it.");
    tool.setOrder([1, 3], { kind: "hold" });
    expect(store.doc.things.slice(1, 4).map((t) => t.order)).toEqual([{ kind: "hold" }, undefined, { kind: "hold" }]);
    tool.setOrder([1], undefined);
    expect(store.doc.things[1].order).toBeUndefined();
    tool.setOrder([], { kind: "stop" });
    expect(messages.at(-1)).toMatch(/Select units first/);
  });
});
