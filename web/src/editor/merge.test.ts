import { describe, expect, it } from "vitest";
import type { LevelDocument } from "../level";
import { commands } from "./commands";
import { Editor } from "./editor";
import { drawSector } from "./ops/draw";
import { moveAndMerge } from "./ops/merge";
import { EditorStore } from "./store";
import { blockingProblems, emptyDoc, expectOk, outline, portalCount, rect } from "./testing";

const at = (doc: LevelDocument, x: number, y: number) => doc.vertices.findIndex((v) => v.x === x && v.y === y);
const apart = () => expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(200, 0, 300, 100)));

describe("merging vertices on drop", () => {
  it("a wall dropped on another wall's ends merges them: one edge, a portal, one undo step", () => {
    const store = new EditorStore(apart());
    const before = store.doc;
    const result = store.run(commands.moveAndMerge([at(before, 200, 0), at(before, 200, 100)], -100, 0));
    expect(result.ok).toBe(true);
    const doc = store.doc;
    expect(doc.vertices).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
    expect(store.selection.vertices.map((v) => doc.vertices[v])).toEqual([
      { x: 100, y: 0 },
      { x: 100, y: 100 },
    ]);
    expect(store.history.undoLabels).toHaveLength(1);
    store.undo();
    expect(store.doc).toEqual(before);
  });

  it("one vertex dropped on another's corner merges just that vertex", () => {
    const doc = apart();
    const merged = expectOk(moveAndMerge(doc, [at(doc, 200, 0)], -100, 0));
    expect(merged.vertices).toHaveLength(7);
    expect(outline(merged, 1)).toBe("100,0 300,0 300,100 200,100");
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("keeps the edge record of both walls: the first's properties, the second's side textures", () => {
    let doc = apart();
    const a = at(doc, 100, 0),
      b = at(doc, 100, 100),
      c = at(doc, 200, 0),
      d = at(doc, 200, 100);
    doc = {
      ...doc,
      edges: [
        { a: b, b: a, flags: 1, special: 0, tag: 7, front: { middle: "WALL_A" } },
        { a: c, b: d, flags: 1, special: 0, tag: 0, front: { middle: "WALL_B" } },
      ],
    };
    const merged = expectOk(moveAndMerge(doc, [c, d], -100, 0));
    expect(merged.edges).toHaveLength(1);
    expect(merged.edges[0]).toMatchObject({ tag: 7, front: { middle: "WALL_A" }, back: { middle: "WALL_B" } });
  });

  it("an edge that shrinks to zero length is removed", () => {
    const pentagon = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 150, y: 50 },
        { x: 100, y: 100 },
        { x: 0, y: 100 },
      ]),
    );
    const merged = expectOk(moveAndMerge(pentagon, [at(pentagon, 150, 50)], -50, -50));
    expect(outline(merged, 0)).toBe("0,0 100,0 100,100 0,100");
    expect(merged.vertices).toHaveLength(4);
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("a loop that collapses below 3 vertices is removed, and its sector with it", () => {
    let doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100)));
    doc = expectOk(
      drawSector(doc, [
        { x: 200, y: 0 },
        { x: 300, y: 0 },
        { x: 250, y: 80 },
      ]),
    );
    const merged = expectOk(moveAndMerge(doc, [at(doc, 250, 80)], 50, -80));
    expect(merged.sectors).toHaveLength(1);
    expect(merged.vertices).toHaveLength(4);
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("a pillar that collapses leaves its hole and sector behind cleanly", () => {
    let doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 300, 300)));
    doc = expectOk(
      drawSector(doc, [
        { x: 100, y: 100 },
        { x: 200, y: 100 },
        { x: 150, y: 180 },
      ]),
    );
    expect(doc.sectors[0].polygons[0].holes).toHaveLength(1);
    const merged = expectOk(moveAndMerge(doc, [at(doc, 150, 180)], 50, -80));
    expect(merged.sectors).toHaveLength(1);
    expect(merged.sectors[0].polygons[0].holes).toEqual([]);
    expect(merged.vertices).toHaveLength(4);
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("a U whose tips are merged pinches: the notch becomes a hole touching the outer loop", () => {
    const u = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 300, y: 0 },
        { x: 300, y: 200 },
        { x: 200, y: 200 },
        { x: 200, y: 100 },
        { x: 100, y: 100 },
        { x: 100, y: 200 },
        { x: 0, y: 200 },
      ]),
    );
    const store = new EditorStore(u);
    expect(store.run(commands.moveAndMerge([at(u, 200, 200)], -100, 0)).ok).toBe(true);
    const polygon = store.doc.sectors[0].polygons[0];
    expect(polygon.outer).toHaveLength(5);
    expect(polygon.holes).toHaveLength(1);
    expect(polygon.holes[0]).toHaveLength(3);
    expect(blockingProblems(store.doc)).toEqual([]);
  });

  it("refuses a merge that lays one sector over another (an edge walked twice the same way); nothing changes", () => {
    const doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(0, 200, 100, 300)));
    const store = new EditorStore(doc);
    const result = store.run(commands.moveAndMerge([at(doc, 0, 200), at(doc, 100, 200)], 0, -200));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/overlap|same side|twice|would sit/);
    expect(store.doc).toBe(doc);
    expect(store.history.canUndo).toBe(false);
  });

  it("dragging a vertex near another snaps onto it and merges on release, as one undo step", () => {
    const editor = new Editor(apart());
    editor.key({ key: "v" });
    editor.snap.grid = 64; // off-grid target: the vertex snap must win
    const doc = editor.store.doc;
    editor.pointerDown({ x: 200, y: 0 });
    editor.pointerMove({ x: 150, y: 2 });
    editor.pointerMove({ x: 104, y: 3 });
    editor.pointerUp({ x: 104, y: 3 });
    expect(editor.message).toBe("");
    expect(editor.store.doc.vertices).toHaveLength(7);
    expect(at(editor.store.doc, 200, 0)).toBe(-1);
    expect(editor.store.history.undoLabels).toEqual(["Move 1 vertex"]);
    // The selection follows the merged vertex to its new index.
    expect(editor.store.selection.vertices.map((v) => editor.store.doc.vertices[v])).toEqual([{ x: 100, y: 0 }]);
    editor.key({ key: "z", ctrl: true });
    expect(editor.store.doc).toEqual(doc);
  });
});

describe("snapping a dragged selection onto vertices", () => {
  it("a room dragged in sectors mode snaps its corners onto the neighbour's and merges them: a portal", () => {
    const editor = new Editor(apart());
    editor.snap.grid = 64;
    editor.key({ key: "s" });
    editor.pointerDown({ x: 250, y: 50 });
    editor.pointerUp({ x: 250, y: 50 });
    expect(editor.store.selection.sectors).toEqual([1]);
    editor.pointerDown({ x: 250, y: 50 });
    editor.pointerMove({ x: 200, y: 52 });
    editor.pointerMove({ x: 153, y: 54 }); // corner (200, 0) comes within 8 units of (100, 0)
    editor.pointerUp({ x: 153, y: 54 });
    expect(editor.message).toBe("");
    const doc = editor.store.doc;
    expect(doc.vertices).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
    expect(editor.store.history.undoLabels).toHaveLength(1);
  });

  it("away from vertices the drag snaps to the grid as before", () => {
    const editor = new Editor(apart());
    editor.key({ key: "s" });
    editor.pointerDown({ x: 250, y: 50 });
    editor.pointerUp({ x: 250, y: 50 });
    editor.pointerDown({ x: 250, y: 50 });
    editor.pointerMove({ x: 260, y: 70 });
    editor.pointerMove({ x: 281, y: 97 });
    editor.pointerUp({ x: 281, y: 97 });
    // The press point (250, 50) snaps to (256, 64) on the 32 grid; moved by (31, 47) it goes to (288, 96): offset (32, 32).
    expect(editor.store.doc.vertices.map((v) => `${v.x},${v.y}`)).toContain("232,32");
  });
});
