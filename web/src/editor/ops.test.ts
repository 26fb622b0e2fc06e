import { describe, expect, it } from "vitest";
import { EdgeFlag, createRoomLevel, loopOrientation, type LevelDocument } from "../level";
import { commands } from "./commands";
import { copySelection, paste, readClipboard } from "./ops/clipboard";
import { deleteSectors, deleteVertices, joinSectors, mergeSectors } from "./ops/delete";
import { drawSector } from "./ops/draw";
import { moveSectors, moveThings, moveVertices } from "./ops/move";
import { setEdgeFlag, setEdgeProperties, setEdgeSideField, setLevelName, setSectorProperties, setThingFlag, setThingProperties } from "./ops/properties";
import { splitSectorByLine } from "./ops/split";
import { flipSelection, rotateSelection } from "./ops/transform";
import { emptySelection } from "./selection";
import { EditorStore } from "./store";
import { blockingProblems, emptyDoc, expectOk, portalCount, portalPairs, rect } from "./testing";

const twoRooms = () => expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256))), rect(256, 0, 512, 256)));
const at = (doc: LevelDocument, x: number, y: number) => doc.vertices.findIndex((v) => v.x === x && v.y === y);

describe("edge sides", () => {
  it("sets one texture or offset of a side and keeps the side's others; clearing the last drops the side", () => {
    let doc = twoRooms();
    doc = expectOk(setEdgeProperties(doc, [[0, 1]], { front: { upper: "STARTAN3", middle: "DOOR1", lower: "STEP1", offsetX: 8 } }));
    doc = expectOk(setEdgeSideField(doc, [[0, 1]], "front", "middle", "BRICK7"));
    expect(doc.edges[0].front).toEqual({ upper: "STARTAN3", middle: "BRICK7", lower: "STEP1", offsetX: 8 });
    doc = expectOk(setEdgeSideField(doc, [[0, 1]], "back", "offsetY", 16));
    expect(doc.edges[0].back).toEqual({ offsetY: 16 });
    doc = expectOk(setEdgeSideField(doc, [[0, 1]], "back", "offsetY", undefined));
    expect("back" in doc.edges[0]).toBe(false);
    expect(doc.edges[0].front?.upper).toBe("STARTAN3");
  });
});

describe("move", () => {
  it("moves a shared vertex; both sectors follow", () => {
    const doc = twoRooms();
    const moved = expectOk(moveVertices(doc, [at(doc, 256, 256)], 32, 0));
    expect(moved.vertices[at(doc, 256, 256)]).toEqual({ x: 288, y: 256 });
    expect(portalCount(moved, 0, 1)).toBe(1);
    expect(blockingProblems(moved)).toEqual([]);
    expect(doc.vertices[at(doc, 256, 256)]).toEqual({ x: 256, y: 256 }); // the input is untouched
  });

  it("refuses (through the store) a vertex move that makes an edge cross another; the document is unchanged", () => {
    const store = new EditorStore(twoRooms());
    const before = store.doc;
    const result = store.run(commands.moveVertices([at(before, 0, 256)], 400, 44));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/overlap|cross|touches/);
    expect(store.doc).toBe(before);
    expect(store.history.canUndo).toBe(false);
  });

  it("refuses a vertex dropped onto another sector's edge, and one dropped onto a vertex", () => {
    const doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(200, 0, 300, 100)));
    expect(moveVertices(doc, [at(doc, 100, 100)], 100, -50).ok).toBe(false);
    const store = new EditorStore(doc);
    expect(store.run(commands.moveVertices([at(doc, 100, 100)], 100, 0)).ok).toBe(false);
  });

  it("moves sectors and things", () => {
    const doc = expectOk(moveSectors(createRoomLevel(), [0], -64, 0));
    expect(blockingProblems(doc)).toEqual([]);
    expect(moveThings(doc, [0], 8, 8).ok && expectOk(moveThings(doc, [0], 8, 8)).things[0]).toMatchObject({ x: 136, y: 136 });
  });
});

describe("delete and merge", () => {
  it("deleting a sector removes its orphaned vertices and reindexes", () => {
    const doc = twoRooms();
    const result = expectOk(deleteSectors(doc, [0]));
    expect(result.sectors).toHaveLength(1);
    expect(result.vertices).toHaveLength(4);
    expect(blockingProblems(result)).toEqual([]);
    expect(result.sectors[0].polygons[0].outer.every((v) => v < 4)).toBe(true);
  });

  it("deleting the pillar sector leaves the hole; deleting the room keeps the pillar", () => {
    const level = createRoomLevel();
    const noPillar = expectOk(
      drawSector(level, [
        { x: 352, y: 96 },
        { x: 416, y: 96 },
        { x: 416, y: 160 },
        { x: 352, y: 160 },
      ]),
    );
    expect(noPillar.sectors).toHaveLength(3);
    const withoutRoom = expectOk(deleteSectors(noPillar, [1]));
    expect(withoutRoom.sectors).toHaveLength(2);
    expect(blockingProblems(withoutRoom)).toEqual([]);
  });

  it("deletes a vertex from both sides of a portal, keeping its edge record", () => {
    let doc = twoRooms();
    doc = expectOk(setEdgeProperties(doc, [[at(doc, 256, 0), at(doc, 512, 0)]], { flags: EdgeFlag.Blocking, special: 7 }));
    doc = expectOk(
      splitSectorByLine(doc, [
        { x: 384, y: 0 },
        { x: 384, y: 256 },
      ]),
    );
    const result = expectOk(deleteVertices(doc, [at(doc, 384, 256)]));
    expect(result.vertices).toHaveLength(doc.vertices.length - 1);
    expect(result.sectors[1].polygons[0].outer).toHaveLength(3);
    expect(result.edges.some((e) => e.special === 7)).toBe(true);
    expect(blockingProblems(result)).toEqual([]);
    // A vertex whose loss would leave a triangle with two corners is refused.
    const tri = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 10, y: 0 },
        { x: 0, y: 10 },
      ]),
    );
    expect(deleteVertices(tri, [0]).ok).toBe(false);
    // The refusal names the sector by the name the user gave it.
    tri.sectors[0].name = "Lookout";
    expect(deleteVertices(tri, [0])).toMatchObject({ ok: false, message: expect.stringMatching(/leave Lookout \(sector 0\) with a loop/) });
  });

  it("deleting a collinear vertex joins its edges and keeps the record", () => {
    let doc = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 64, y: 0 },
        { x: 128, y: 0 },
        { x: 128, y: 128 },
        { x: 0, y: 128 },
      ]),
    );
    doc = expectOk(setEdgeProperties(doc, [[0, 1]], { special: 11 }));
    const result = expectOk(deleteVertices(doc, [1]));
    expect(result.vertices).toHaveLength(4);
    expect(result.edges).toHaveLength(1);
    expect(result.edges[0].special).toBe(11);
    expect(blockingProblems(result)).toEqual([]);
  });

  it("merges two rooms: the shared wall goes, its vertices with it", () => {
    const doc = expectOk(mergeSectors(twoRooms(), [0, 1]));
    expect(doc.sectors).toHaveLength(1);
    expect(doc.sectors[0].polygons).toHaveLength(1);
    expect(doc.vertices).toHaveLength(6); // (256,0) and (256,256) stay as collinear corners
    expect(portalPairs(doc)).toEqual([]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("merging a pillar into its room removes the hole", () => {
    const doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256))), rect(96, 96, 160, 160)));
    const merged = expectOk(mergeSectors(doc, [0, 1]));
    expect(merged.sectors).toHaveLength(1);
    expect(merged.sectors[0].polygons[0].holes).toHaveLength(0);
    expect(merged.vertices).toHaveLength(4);
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("merging sectors that share a wall in three rooms in a row", () => {
    let doc = twoRooms();
    doc = expectOk(drawSector(doc, rect(512, 0, 768, 256)));
    const merged = expectOk(mergeSectors(doc, [0, 2]));
    expect(merged.sectors).toHaveLength(2);
    expect(merged.sectors[0].polygons).toHaveLength(2); // not touching: two polygons
    expect(blockingProblems(merged)).toEqual([]);
  });

  it("joins sectors without removing edges", () => {
    const doc = expectOk(joinSectors(twoRooms(), [0, 1]));
    expect(doc.sectors).toHaveLength(1);
    expect(doc.sectors[0].polygons).toHaveLength(2);
    expect(blockingProblems(doc)).toEqual([]);
  });
});

describe("flip and rotate", () => {
  it("flips a room with its hole, keeping windings and edge sides", () => {
    let doc = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 300, y: 0 },
        { x: 0, y: 100 },
      ]),
    );
    doc = expectOk(setEdgeProperties(doc, [[0, 1]], { special: 1 }));
    const selection = { ...emptySelection(), sectors: [0] };
    const flipped = expectOk(flipSelection(doc, selection, "horizontal"));
    expect(loopOrientation(flipped.vertices, flipped.sectors[0].polygons[0].outer)).toBe(1);
    expect(flipped.vertices[0]).toEqual({ x: 300, y: 0 });
    expect(flipped.edges[0]).toMatchObject({ a: 1, b: 0 });
    expect(blockingProblems(flipped)).toEqual([]);
    const level = createRoomLevel();
    const both = expectOk(flipSelection(level, { ...emptySelection(), sectors: [0, 1], things: [0] }, "vertical"));
    expect(blockingProblems(both)).toEqual([]);
    expect(both.things[0].angle).toBe(0);
  });

  it("rotates by quarter turns exactly and by other angles with rounding", () => {
    const level = createRoomLevel();
    const selection = { ...emptySelection(), sectors: [0, 1], things: [0] };
    let doc = level;
    for (let i = 0; i < 4; i++) doc = expectOk(rotateSelection(doc, selection, 90));
    expect(doc.vertices).toEqual(level.vertices);
    expect(doc.things[0].angle).toBe(0);
    const turned = expectOk(rotateSelection(level, selection, 30));
    expect(turned.vertices.every((v) => Number.isInteger(v.x) && Number.isInteger(v.y))).toBe(true);
    expect(blockingProblems(turned)).toEqual([]);
  });

  it("rotating part of a level into its neighbour is refused by the store", () => {
    const store = new EditorStore(twoRooms());
    // Rotating only the west room's free corners about its centre swings them into the east room.
    const result = store.run(commands.rotate({ ...emptySelection(), vertices: [at(store.doc, 0, 0), at(store.doc, 0, 256)] }, 180));
    expect(result.ok).toBe(false);
  });
});

describe("properties", () => {
  it("edits several sectors, edges and things at once", () => {
    let doc = twoRooms();
    doc = expectOk(setSectorProperties(doc, [0, 1], { floor: 24, light: 100, name: "hall" }));
    expect(doc.sectors.map((s) => [s.floor, s.light, s.name])).toEqual([
      [24, 100, "hall"],
      [24, 100, "hall"],
    ]);
    doc = expectOk(setSectorProperties(doc, [1], { name: undefined }));
    expect("name" in doc.sectors[1]).toBe(false);
    doc = expectOk(
      setEdgeFlag(
        doc,
        [
          [0, 1],
          [1, 2],
        ],
        EdgeFlag.Blocking,
        true,
      ),
    );
    doc = expectOk(setEdgeFlag(doc, [[0, 1]], EdgeFlag.Secret, true));
    expect(doc.edges.map((e) => e.flags)).toEqual([EdgeFlag.Blocking | EdgeFlag.Secret, EdgeFlag.Blocking]);
    expect(setEdgeProperties(doc, [[0, 2]], { tag: 1 }).ok).toBe(false);
    doc = {
      ...doc,
      things: [
        { x: 1, y: 1, angle: 0, type: "prop" },
        { x: 5, y: 5, angle: 0, type: "prop" },
      ],
    };
    doc = expectOk(setThingProperties(doc, [0, 1], { type: "unit", angle: 90 }));
    expect(doc.things.every((t) => t.type === "unit" && t.angle === 90)).toBe(true);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("sets a Doom thing flag on several things, a thing without flags counting as every skill; one undo step", () => {
    const doc: LevelDocument = {
      ...twoRooms(),
      things: [
        { x: 1, y: 1, angle: 0, type: "doom:3001" },
        { x: 5, y: 5, angle: 0, type: "doom:3001", flags: 1 | 8 },
      ],
    };
    const store = new EditorStore(doc);
    expect(store.run(commands.setThingFlag([0, 1], 8, true)).ok).toBe(true);
    expect(store.doc.things.map((t) => t.flags)).toEqual([7 | 8, 1 | 8]);
    expect(store.run(commands.setThingFlag([0, 1], 1, false)).ok).toBe(true);
    expect(store.doc.things.map((t) => t.flags)).toEqual([6 | 8, 8]);
    store.undo();
    expect(store.doc.things.map((t) => t.flags)).toEqual([7 | 8, 1 | 8]);
    expect(setThingFlag(doc, [2], 1, true).ok).toBe(false);
  });

  it("renames the level as one undo step; refuses a blank name", () => {
    const store = new EditorStore(twoRooms());
    const before = store.doc.name;
    expect(store.run(commands.setLevelName("  Doorway ")).ok).toBe(true);
    expect(store.doc.name).toBe("Doorway");
    expect(store.doc.sectors).toEqual(twoRooms().sectors);
    store.undo();
    expect(store.doc.name).toBe(before);
    expect(setLevelName(store.doc, "   ")).toMatchObject({ ok: false, message: expect.stringMatching(/needs a name/) });
  });
});

describe("clipboard", () => {
  it("copy/paste round-trips through JSON text", () => {
    const level = createRoomLevel();
    const text = copySelection(level, { sectors: [0, 1], things: [0] });
    expect(typeof JSON.parse(text)).toBe("object");
    const data = readClipboard(text);
    expect(data.sectors).toHaveLength(2);
    expect(data.vertices).toHaveLength(10);
    const pasted = expectOk(paste(level, text, { x: 1000, y: 0 }));
    expect(pasted.sectors).toHaveLength(4);
    expect(pasted.things).toHaveLength(2);
    expect(pasted.things[1]).toMatchObject({ x: 1128, y: 128 });
    expect(portalCount(pasted, 2, 3)).toBe(1);
    expect(blockingProblems(pasted)).toEqual([]);
    // Pasting into a fresh document gives the same geometry (another tab).
    const fresh = expectOk(paste(emptyDoc(), text, { x: 0, y: 0 }));
    expect(fresh.vertices).toEqual(level.vertices);
    expect(fresh.sectors).toEqual(level.sectors);
  });

  it("pasting a room next to another joins it with a portal; a room pasted inside another becomes a pillar", () => {
    const doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256)));
    const text = copySelection(doc, { sectors: [0], things: [] });
    const beside = expectOk(paste(doc, text, { x: 256, y: 0 }));
    expect(portalCount(beside, 0, 1)).toBe(1);
    const small = copySelection(expectOk(drawSector(emptyDoc(), rect(0, 0, 32, 32))), { sectors: [0], things: [] });
    const inside = expectOk(paste(doc, small, { x: 100, y: 100 }));
    expect(inside.sectors[0].polygons[0].holes).toHaveLength(1);
    expect(blockingProblems(inside)).toEqual([]);
  });

  it("refuses clipboard text that is not editor geometry", () => {
    expect(paste(emptyDoc(), "hello", { x: 0, y: 0 }).ok).toBe(false);
    expect(
      paste(emptyDoc(), JSON.stringify({ format: "wrightwood-clipboard", version: 1, vertices: [{ x: 0.5, y: 0 }], edges: [], sectors: [], things: [] }), {
        x: 0,
        y: 0,
      }).ok,
    ).toBe(false);
  });

  it("cut removes what it copies; duplicate pastes beside the original", () => {
    const store = new EditorStore(twoRooms());
    let clipboard = "";
    expect(store.run(commands.cut({ ...emptySelection(), sectors: [1] }, (t) => (clipboard = t))).ok).toBe(true);
    expect(store.doc.sectors).toHaveLength(1);
    expect(store.run(commands.paste(clipboard, { x: 256, y: 0 })).ok).toBe(true);
    expect(portalCount(store.doc, 0, 1)).toBe(1);
    expect(store.run(commands.duplicate({ ...emptySelection(), sectors: [0, 1] }, 0, 512)).ok).toBe(true);
    expect(store.doc.sectors).toHaveLength(4);
    expect(blockingProblems(store.doc)).toEqual([]);
    expect(store.selection.sectors).toEqual([2, 3]);
  });
});
