import { describe, expect, it } from "vitest";
import { createRoomLevel, validateLevel, type LevelDocument, type Thing } from "../level";
import { commands } from "./commands";
import { Editor } from "./editor";
import { copySelection, duplicateSelection, paste } from "./ops/clipboard";
import { drawSector } from "./ops/draw";
import { moveThings } from "./ops/move";
import { flipSelection, rotateSelection, scaleSelection } from "./ops/transform";
import { emptySelection, type Selection } from "./selection";
import { EditorStore } from "./store";
import { blockingProblems, emptyDoc, expectOk, outline, rect } from "./testing";

const select = (patch: Partial<Selection>): Selection => ({ ...emptySelection(), ...patch });
const room = () => expectOk(drawSector(emptyDoc(), rect(0, 0, 200, 100)));

describe("rotate by any angle", () => {
  it("rotates a sector by 45° about its centre, rounding to map units, and turns things", () => {
    let doc = room();
    doc = { ...doc, things: [{ x: 150, y: 50, angle: 10, type: "prop" }] };
    const rotated = expectOk(rotateSelection(doc, select({ sectors: [0], things: [0] }), 45));
    // (0,0) is (-100,-50) from the centre (100,50): turned 45° it is (-35.36,-106.07).
    expect(outline(rotated, 0)).toBe("65,-56 206,85 135,156 -6,15");
    expect(rotated.things[0]).toMatchObject({ x: 135, y: 85, angle: 55 });
    expect(blockingProblems(rotated)).toEqual([]);
  });

  it("refuses (through the store) a rotation of part of a room that makes it cross itself", () => {
    const doc = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 400, y: 0 },
        { x: 400, y: 100 },
        { x: 200, y: 20 },
        { x: 0, y: 100 },
      ]),
    );
    const store = new EditorStore(doc);
    const two = [doc.vertices.findIndex((v) => v.x === 400 && v.y === 0), doc.vertices.findIndex((v) => v.x === 400 && v.y === 100)];
    const refused = store.run(commands.rotate(select({ vertices: two }), 180));
    expect(refused.ok).toBe(false);
    expect(store.doc).toBe(doc);
  });
});

describe("scale", () => {
  it("scales a sector uniformly about its centre", () => {
    const scaled = expectOk(scaleSelection(room(), select({ sectors: [0] }), 1.5));
    expect(outline(scaled, 0)).toBe("-50,-25 250,-25 250,125 -50,125");
    expect(blockingProblems(scaled)).toEqual([]);
  });

  it("a negative factor mirrors and keeps loops counter-clockwise", () => {
    const scaled = expectOk(scaleSelection(room(), select({ sectors: [0] }), -2, 1));
    expect(blockingProblems(scaled)).toEqual([]);
    const xs = scaled.vertices.map((v) => v.x).sort((a, b) => a - b);
    expect(xs).toEqual([-100, -100, 300, 300]);
  });

  it("refuses a factor of 0 and one that rounds two vertices onto one place", () => {
    expect(scaleSelection(room(), select({ sectors: [0] }), 0).ok).toBe(false);
    const tiny = scaleSelection(room(), select({ sectors: [0] }), 0.001);
    expect(tiny.ok).toBe(false);
    if (!tiny.ok) expect(tiny.message).toMatch(/both at/);
  });

  it("refuses (through the store) scaling one room into its neighbour; one undo step otherwise", () => {
    const doc = expectOk(drawSector(room(), rect(300, 0, 500, 100)));
    const store = new EditorStore(doc);
    expect(store.run(commands.scale(select({ sectors: [0] }), 2)).ok).toBe(false);
    expect(store.doc).toBe(doc);
    expect(store.run(commands.scale(select({ sectors: [0] }), 0.5)).ok).toBe(true);
    expect(store.history.undoLabels).toEqual(["Scale ×0.5"]);
    store.undo();
    expect(store.doc).toEqual(doc);
  });
});

describe("units keep their order and group through edits and the clipboard", () => {
  const unitLevel = (): LevelDocument => {
    const doc = createRoomLevel();
    const unit: Thing = {
      x: 64,
      y: 64,
      angle: 0,
      type: "unit",
      unit: { group: "squad", maxSpeed: 99 },
      order: {
        kind: "patrol",
        points: [
          { x: 64, y: 64 },
          { x: 160.5, y: 64 },
        ],
        mode: "pingpong",
      },
    };
    return { ...doc, things: [...doc.things, unit], groups: [{ id: "squad", formation: { shape: "line", spacing: 40 } }] };
  };
  const unitIndex = (doc: LevelDocument) => doc.things.findIndex((t) => t.type === "unit");

  it("moving keeps the fields (orders stay where they are); flip, rotate and scale carry the order points", () => {
    const doc = unitLevel();
    const u = unitIndex(doc);
    const moved = expectOk(moveThings(doc, [u], 8, 0)).things[u];
    expect(moved.unit).toEqual({ group: "squad", maxSpeed: 99 });
    expect(moved.order).toEqual(doc.things[u].order);
    const turned = expectOk(rotateSelection(doc, select({ things: [u] }), 90)).things[u];
    expect(turned.unit?.group).toBe("squad");
    expect(turned.order).toEqual({
      kind: "patrol",
      mode: "pingpong",
      points: [
        { x: 64, y: 64 },
        { x: 64, y: 160.5 },
      ],
    });
    const flipped = expectOk(flipSelection(doc, select({ things: [u] }), "horizontal")).things[u];
    expect(flipped.order).toMatchObject({
      points: [
        { x: 64, y: 64 },
        { x: -32.5, y: 64 },
      ],
    });
    const scaled = expectOk(scaleSelection(doc, select({ things: [u] }), 2)).things[u];
    expect(scaled.order).toMatchObject({
      points: [
        { x: 64, y: 64 },
        { x: 257, y: 64 },
      ],
    });
  });

  it("copy and paste into another document brings the unit's group along and moves its order with it", () => {
    const doc = unitLevel();
    const u = unitIndex(doc);
    const text = copySelection(doc, { sectors: [], things: [u] });
    const target = createRoomLevel();
    const pasted = expectOk(paste(target, text, { x: 100, y: 100 }));
    const thing = pasted.things[pasted.things.length - 1];
    expect(thing.unit).toEqual({ group: "squad", maxSpeed: 99 });
    expect(thing.order).toEqual({
      kind: "patrol",
      mode: "pingpong",
      points: [
        { x: 100, y: 100 },
        { x: 196.5, y: 100 },
      ],
    });
    expect(pasted.groups).toEqual([{ id: "squad", formation: { shape: "line", spacing: 40 } }]);
    expect(validateLevel(JSON.parse(JSON.stringify(pasted))).problems.filter((p) => p.severity === "error")).toEqual([]);
  });

  it("duplicating in the same document joins the existing group", () => {
    const doc = unitLevel();
    const u = unitIndex(doc);
    const dup = expectOk(duplicateSelection(doc, { sectors: [], things: [u] }, 32, 0));
    expect(dup.groups).toHaveLength(1);
    expect(dup.things[dup.things.length - 1]).toMatchObject({
      x: 96,
      unit: { group: "squad" },
      order: {
        points: [
          { x: 96, y: 64 },
          { x: 192.5, y: 64 },
        ],
      },
    });
  });
});

describe("rotating by dragging with Alt", () => {
  it("Alt+drag on a selected sector turns it about its centre in 15° steps, one undo step", () => {
    const editor = new Editor(room());
    editor.key({ key: "s" });
    editor.pointerDown({ x: 150, y: 50 });
    editor.pointerUp({ x: 150, y: 50 });
    expect(editor.store.selection.sectors).toEqual([0]);
    const before = editor.store.doc;
    // From (150, 50), east of the centre (100, 50), round to north of it: a quarter turn.
    editor.pointerDown({ x: 150, y: 50, alt: true });
    editor.pointerMove({ x: 140, y: 80, alt: true });
    editor.pointerMove({ x: 102, y: 100, alt: true });
    editor.pointerUp({ x: 102, y: 100, alt: true });
    expect(editor.message).toBe("");
    expect(editor.store.doc.vertices.map((v) => `${v.x},${v.y}`).sort()).toEqual(["150,-50", "150,150", "50,-50", "50,150"].sort());
    expect(editor.store.history.undoLabels).toEqual(["Rotate selection"]);
    editor.key({ key: "z", ctrl: true });
    expect(editor.store.doc).toEqual(before);
  });
});
