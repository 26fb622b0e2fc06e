import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level";
import { Editor } from "./editor";
import { snapToGrid, stepGrid, snapToGeometry } from "./snap";
import { blockingProblems, emptyDoc, portalCount } from "./testing";

const click = (editor: Editor, x: number, y: number, shift = false) => {
  editor.pointerDown({ x, y, shift });
  editor.pointerUp({ x, y, shift });
};

describe("snapping", () => {
  it("snaps to the grid and steps grid sizes", () => {
    expect(snapToGrid({ x: 17, y: -17 }, 32)).toEqual({ x: 32, y: -32 });
    expect(snapToGrid({ x: 15.4, y: 0.2 }, 1)).toEqual({ x: 15, y: 0 });
    expect(stepGrid(32, 1)).toBe(64);
    expect(stepGrid(32, -1)).toBe(16);
    expect(stepGrid(1024, 1)).toBe(1024);
    expect(stepGrid(1, -1)).toBe(1);
  });

  it("snaps to a near vertex, else to a point on an edge", () => {
    const doc = createRoomLevel();
    expect(snapToGeometry(doc, { x: 3, y: 4 }, 8)).toMatchObject({ point: { x: 0, y: 0 }, vertex: 0 });
    expect(snapToGeometry(doc, { x: 100, y: 3 }, 8)).toMatchObject({ point: { x: 100, y: 0 }, edge: [0, 1] });
    expect(snapToGeometry(doc, { x: 100, y: 100 }, 8)).toBeUndefined();
  });
});

describe("DrawTool", () => {
  it("draws a room by clicking points and closing on the first", () => {
    const editor = new Editor(emptyDoc());
    editor.key({ key: "d" });
    expect(editor.mode).toBe("draw");
    for (const [x, y] of [
      [0, 0],
      [256, 0],
      [256, 256],
      [0, 256],
    ])
      click(editor, x + 3, y - 2);
    expect(editor.draw.state).toBe("drawing");
    expect(editor.draw.overlay().points).toHaveLength(4);
    click(editor, 2, 2); // snaps to the first point
    expect(editor.draw.state).toBe("idle");
    expect(editor.store.doc.sectors).toHaveLength(1);
    expect(editor.store.selection.sectors).toEqual([0]);
    // A second room beside it snaps onto the shared corners: a portal.
    for (const [x, y] of [
      [256, 0],
      [512, 0],
      [512, 256],
      [256, 256],
    ])
      click(editor, x, y);
    editor.key({ key: "Enter" });
    expect(editor.store.doc.sectors).toHaveLength(2);
    expect(portalCount(editor.store.doc, 0, 1)).toBe(1);
    expect(editor.store.history.undoLabels).toEqual(["Draw sector", "Draw sector"]);
  });

  it("an open line from wall to wall, ended with Enter, splits the sector", () => {
    const editor = new Editor(createRoomLevel());
    editor.setMode("draw");
    click(editor, 128, 1);
    click(editor, 128, 255);
    editor.key({ key: "Enter" });
    expect(editor.message).toBe("");
    expect(editor.store.doc.sectors).toHaveLength(3);
    expect(blockingProblems(editor.store.doc)).toEqual([]);
  });

  it("keeps the points after a refused drawing, and Escape abandons them", () => {
    const editor = new Editor(emptyDoc());
    editor.setMode("draw");
    for (const [x, y] of [
      [0, 0],
      [128, 128],
      [128, 0],
      [0, 128],
    ])
      click(editor, x, y);
    click(editor, 0, 0);
    expect(editor.message).toMatch(/crosses itself/);
    expect(editor.draw.state).toBe("drawing");
    editor.key({ key: "Escape" });
    expect(editor.draw.state).toBe("idle");
    expect(editor.store.doc.sectors).toHaveLength(0);
  });

  it("drags out rectangles and circles", () => {
    const editor = new Editor(emptyDoc());
    editor.setMode("draw");
    editor.draw.shape = "rectangle";
    editor.pointerDown({ x: 0, y: 0 });
    editor.pointerMove({ x: 100, y: 60 });
    editor.pointerUp({ x: 128, y: 64 });
    editor.draw.shape = "circle";
    editor.pointerDown({ x: 512, y: 512 });
    editor.pointerUp({ x: 640, y: 512 });
    expect(editor.store.doc.sectors).toHaveLength(2);
    expect(editor.store.doc.sectors[1].polygons[0].outer).toHaveLength(16);
    expect(blockingProblems(editor.store.doc)).toEqual([]);
  });
});

describe("SelectTool", () => {
  it("click, shift-click and box-select sectors", () => {
    const editor = new Editor(createRoomLevel());
    editor.key({ key: "s" });
    click(editor, 100, 100);
    expect(editor.store.selection.sectors).toEqual([0]);
    click(editor, 300, 100, true);
    expect(editor.store.selection.sectors).toEqual([0, 1]);
    click(editor, 300, 100, true);
    expect(editor.store.selection.sectors).toEqual([0]);
    click(editor, -500, -500);
    expect(editor.store.selection.sectors).toEqual([]);
    editor.pointerDown({ x: -10, y: -10 });
    editor.pointerMove({ x: 200, y: 100 });
    editor.pointerUp({ x: 600, y: 300 });
    expect(editor.store.selection.sectors).toEqual([0, 1]);
  });

  it("dragging a vertex is one undo step, snapped to the grid", () => {
    const editor = new Editor(createRoomLevel());
    editor.key({ key: "v" });
    const start = editor.store.doc;
    editor.pointerDown({ x: 1, y: 255 });
    for (let i = 1; i <= 10; i++) editor.pointerMove({ x: 1 - 4 * i, y: 255 + 3 * i });
    expect(editor.store.inTransaction).toBe(true);
    editor.pointerUp({ x: -39, y: 285 });
    expect(editor.store.doc.vertices[3]).toEqual({ x: -32, y: 288 });
    expect(editor.store.history.undoLabels).toEqual(["Move 1 vertex"]);
    editor.key({ key: "z", ctrl: true });
    expect(editor.store.doc).toEqual(start);
  });

  it("a drag that would break the geometry is refused on release", () => {
    const editor = new Editor(createRoomLevel());
    editor.setMode("vertices");
    editor.pointerDown({ x: 0, y: 0 });
    editor.pointerMove({ x: 200, y: 100 });
    editor.pointerUp({ x: 384, y: 128 });
    expect(editor.message).toMatch(/Not applied|would sit/);
    expect(editor.store.doc).toEqual(createRoomLevel());
  });

  it("drags a sector and a thing", () => {
    const editor = new Editor(createRoomLevel());
    editor.setMode("sectors");
    editor.pointerDown({ x: 100, y: 100 });
    editor.pointerMove({ x: 60, y: 100 });
    editor.pointerUp({ x: 36, y: 100 });
    expect(editor.store.doc.vertices[0]).toEqual({ x: -64, y: 0 });
    editor.setMode("things");
    editor.pointerDown({ x: 128, y: 128 });
    editor.pointerUp({ x: 128, y: 128 });
    editor.pointerDown({ x: 128, y: 128 });
    editor.pointerMove({ x: 150, y: 150 });
    editor.pointerUp({ x: 160, y: 160 });
    expect(editor.store.doc.things[0]).toMatchObject({ x: 160, y: 160 });
    expect(editor.store.history.undoLabels).toHaveLength(2);
  });

  it("keys: delete a portal to merge, copy and paste, grid steps", () => {
    const editor = new Editor(createRoomLevel());
    editor.setMode("edges");
    click(editor, 256, 128);
    expect(editor.store.selection.edges).toHaveLength(1);
    editor.key({ key: "Delete" });
    expect(editor.store.doc.sectors).toHaveLength(1);
    editor.setMode("sectors");
    click(editor, 100, 100);
    editor.key({ key: "c", ctrl: true });
    expect(editor.paste({ x: 0, y: 1000 }).ok).toBe(true);
    expect(editor.store.doc.sectors).toHaveLength(2);
    editor.key({ key: "]" });
    expect(editor.snap.grid).toBe(64);
    expect(blockingProblems(editor.store.doc)).toEqual([]);
  });
});

describe("Tool.grabs (which presses the units preview leaves to the tool)", () => {
  it("select tools grab their handles and a selected sector; the draw tool grabs while an outline is drawn", () => {
    const editor = new Editor(createRoomLevel());
    editor.snap.radius = 8;
    editor.setMode("vertices");
    expect(editor.grabsAt({ x: 3, y: 2 })).toBe(true); // vertex 0
    expect(editor.grabsAt({ x: 100, y: 100 })).toBe(false);
    editor.setMode("edges");
    expect(editor.grabsAt({ x: 100, y: 3 })).toBe(true);
    expect(editor.grabsAt({ x: 100, y: 100 })).toBe(false);
    editor.setMode("sectors");
    expect(editor.grabsAt({ x: 100, y: 100 })).toBe(false); // a sector, but not selected: a click or a box
    click(editor, 100, 100);
    expect(editor.store.selection.sectors).toEqual([0]);
    expect(editor.grabsAt({ x: 100, y: 100 })).toBe(true); // selected: a drag moves it
    editor.setMode("things");
    expect(editor.grabsAt({ x: 130, y: 126 })).toBe(true); // the player start at (128, 128)
    expect(editor.grabsAt({ x: 60, y: 60 })).toBe(false);
    editor.setMode("draw");
    expect(editor.grabsAt({ x: 600, y: 600 })).toBe(false);
    click(editor, 600, 600);
    expect(editor.grabsAt({ x: 700, y: 600 })).toBe(true);
  });
});
