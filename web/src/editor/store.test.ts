import { describe, expect, it } from "vitest";
import { EdgeFlag, createRoomLevel, validateGeometry, type LevelDocument } from "../level";
import { commands, copySelection } from "./commands";
import { History } from "./history";
import { moveVertices } from "./ops/move";
import { emptySelection } from "./selection";
import { EditorStore, type ChangeSummary } from "./store";
import { blockingProblems, emptyDoc, rect } from "./testing";

const clone = (doc: LevelDocument) => JSON.parse(JSON.stringify(doc)) as LevelDocument;

describe("EditorStore", () => {
  it("undo and redo restore exact documents through a sequence of mixed ops", () => {
    const store = new EditorStore(emptyDoc());
    const snapshots = [clone(store.doc)];
    const steps = [
      commands.drawSector(rect(0, 0, 256, 256)),
      commands.drawSector(rect(256, 0, 512, 256)),
      commands.drawRectangle({ x: 96, y: 96 }, { x: 160, y: 160 }),
      commands.splitSectorByLine([
        { x: 384, y: 0 },
        { x: 384, y: 256 },
      ]),
      commands.setSectorProperties([2], { floor: 32, name: "pillar" }),
      commands.moveVertices([1], 0, -16),
      commands.setEdgeFlag([[0, 1]], EdgeFlag.Blocking, true),
      commands.addThing({ x: 32, y: 32, angle: 0, type: "player-start" }),
      commands.moveThings([0], 16, 0),
      commands.drawCircle({ x: 1000, y: 1000 }, 128, 12),
      commands.mergeSectors([1, 3]),
      commands.rotate({ ...emptySelection(), sectors: [3] }, 90),
      commands.flip({ ...emptySelection(), sectors: [3] }, "horizontal"),
      commands.deleteSectors([3]),
      commands.paste(copySelection(createRoomLevel(), { sectors: [0, 1], things: [] }), { x: 2000, y: 0 }),
    ];
    for (const step of steps) {
      const result = store.run(step);
      if (!result.ok) throw new Error(`${step.label}: ${result.message}`);
      expect(blockingProblems(store.doc)).toEqual([]);
      snapshots.push(clone(store.doc));
    }
    expect(store.history.undoLabels).toHaveLength(steps.length);
    for (let i = steps.length - 1; i >= 0; i--) {
      expect(store.undo()).toBe(true);
      expect(store.doc).toEqual(snapshots[i]);
    }
    expect(store.undo()).toBe(false);
    for (let i = 1; i <= steps.length; i++) {
      expect(store.redo()).toBe(true);
      expect(store.doc).toEqual(snapshots[i]);
    }
    expect(store.redo()).toBe(false);
    // The serialised history, restored into a new store with the same document, undoes just the same.
    const restored = new EditorStore(store.doc, History.fromJSON(JSON.parse(JSON.stringify(store.history.toJSON()))));
    for (let i = steps.length - 1; i >= 0; i--) {
      restored.undo();
      expect(restored.doc).toEqual(snapshots[i]);
    }
  });

  it("a new command clears the redo stack", () => {
    const store = new EditorStore(emptyDoc());
    store.run(commands.drawSector(rect(0, 0, 64, 64)));
    store.undo();
    expect(store.history.canRedo).toBe(true);
    store.run(commands.drawSector(rect(0, 0, 32, 32)));
    expect(store.history.canRedo).toBe(false);
  });

  it("a drag (begin, preview × N, commit) is one undo step", () => {
    const store = new EditorStore(createRoomLevel());
    const start = store.doc;
    store.begin("Move vertex");
    for (let dx = 1; dx <= 20; dx++) expect(store.preview(moveVertices(start, [3], -dx, 0)).ok).toBe(true);
    expect(store.doc.vertices[3]).toEqual({ x: -20, y: 256 });
    expect(store.history.canUndo).toBe(false);
    expect(store.commit().ok).toBe(true);
    expect(store.history.undoLabels).toEqual(["Move vertex"]);
    store.undo();
    expect(store.doc).toEqual(start);
    store.redo();
    expect(store.doc.vertices[3]).toEqual({ x: -20, y: 256 });
  });

  it("cancel restores the start; a commit that breaks the geometry is refused and restores", () => {
    const store = new EditorStore(createRoomLevel());
    const start = store.doc;
    store.begin("Move vertex");
    store.preview(moveVertices(start, [3], 50, 0));
    store.cancel();
    expect(store.doc).toBe(start);
    store.begin("Move vertex");
    const preview = store.preview(moveVertices(start, [0], 300, 100));
    expect(preview.ok).toBe(false); // shown, but flagged
    const commit = store.commit();
    expect(commit.ok).toBe(false);
    expect(store.doc).toBe(start);
    expect(store.history.canUndo).toBe(false);
  });

  it("decides a committed vertex drag on a clean level by the local check, leaving the full problem list for later, equal to the validator's", () => {
    const store = new EditorStore(createRoomLevel());
    const start = store.doc;
    expect(blockingProblems(store.doc)).toEqual([]);
    store.begin("Move vertex");
    store.preview(moveVertices(start, [3], -24, 8));
    expect(store.commit().ok).toBe(true);
    expect(store.problemsKnown).toBe(false);
    expect(store.problems).toEqual(validateGeometry(store.doc));
    expect(store.problemsKnown).toBe(true);
    // A drag that crosses walls is refused by the same local check.
    const moved = store.doc;
    store.begin("Move vertex");
    store.preview(moveVertices(moved, [0], 300, 100));
    const commit = store.commit();
    expect(commit.ok).toBe(false);
    expect(commit.ok ? "" : commit.message).toMatch(/^Not applied: /);
    expect(store.doc).toBe(moved);
  });

  it("validates a committed drag in full when the start already has blocking problems", () => {
    // Two rooms overlapping from the start: an error the local check cannot see around the moved vertex.
    const doc = emptyDoc();
    doc.vertices.push(...rect(0, 0, 100, 100), ...rect(50, 50, 150, 150));
    const room = (outer: number[]) => ({ polygons: [{ outer, holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "F", ceilingMaterial: "C" });
    doc.sectors.push(room([0, 1, 2, 3]), room([4, 5, 6, 7]));
    const store = new EditorStore(doc);
    expect(store.problems.filter((p) => p.severity === "error").length).toBeGreaterThan(0);
    store.begin("Move vertex");
    store.preview(moveVertices(store.doc, [0], -10, 0));
    expect(store.commit().ok).toBe(true);
    expect(store.problemsKnown).toBe(true);
  });

  it("tells listeners which sectors changed, not counting selection", () => {
    const store = new EditorStore(createRoomLevel());
    const changes: ChangeSummary[] = [];
    store.subscribe((_, change) => changes.push(change));
    store.run(commands.setSectorProperties([1], { light: 10 }));
    // The operation copies the things and edges arrays but changes none of them: neither counts as changed.
    expect(changes.at(-1)).toMatchObject({ sectors: [1], all: false, things: false });
    store.run(commands.addThing({ x: 32, y: 32, angle: 0, type: "player-start" }));
    expect(changes.at(-1)).toMatchObject({ sectors: [], things: true });
    store.run(commands.moveVertices([0], -8, 0));
    expect(changes.at(-1)).toMatchObject({ sectors: [0], all: false });
    store.run(commands.moveVertices([1], 0, -8));
    expect(changes.at(-1)).toMatchObject({ sectors: [0, 1], all: false });
    store.run(commands.drawSector(rect(1000, 0, 1100, 100)));
    expect(changes.at(-1)?.all).toBe(true);
    const count = changes.length;
    store.setSelection({ sectors: [0] });
    expect(changes.length).toBe(count);
    store.undo();
    expect(store.selection.sectors).toEqual([0]);
    expect(changes.at(-1)?.reason).toBe("Undo Draw sector");
  });

  it("refuses a command that introduces errors and reports the validator's message", () => {
    const store = new EditorStore(createRoomLevel());
    const result = store.run({ label: "Break", apply: (doc) => ({ ok: true, doc: { ...doc, sectors: [...doc.sectors, doc.sectors[0]] } }) });
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/^Not applied: /);
    expect(store.history.canUndo).toBe(false);
  });
});
