// Drawing around and across existing sectors (Build / Doom Builder style).
import { describe, expect, it } from "vitest";
import { pointInPolygon, type LevelDocument } from "../level";
import { commands } from "./commands";
import { deleteSectors } from "./ops/delete";
import { drawSector } from "./ops/draw";
import { splitSectorByLine } from "./ops/split";
import { EditorStore } from "./store";
import { blockingProblems, emptyDoc, expectOk, portalCount, rect } from "./testing";

const room = () => expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256)));
const sectorsAt = (doc: LevelDocument, x: number, y: number) =>
  doc.sectors.flatMap((sector, s) => (sector.polygons.some((polygon) => pointInPolygon(x, y, doc.vertices, polygon) === "inside") ? [s] : []));
const corners = (doc: LevelDocument, loop: readonly number[]) => loop.map((v) => `${doc.vertices[v].x},${doc.vertices[v].y}`).sort();

describe("drawing around existing sectors", () => {
  it("a loop around a room makes a sector with the room as an island; the room's walls become portals", () => {
    const store = new EditorStore(room());
    const before = store.doc;
    expect(store.run(commands.drawSector(rect(-64, -64, 320, 320))).ok).toBe(true);
    const doc = store.doc;
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[0]).toBe(before.sectors[0]);
    const around = doc.sectors[1].polygons;
    expect(around).toHaveLength(1);
    expect(around[0].holes).toHaveLength(1);
    expect(corners(doc, around[0].holes[0])).toEqual(corners(doc, doc.sectors[0].polygons[0].outer));
    expect(portalCount(doc, 1, 0)).toBe(4);
    expect(store.selection.sectors).toEqual([1]);
    expect(sectorsAt(doc, -32, 100)).toEqual([1]);
    expect(sectorsAt(doc, 100, 100)).toEqual([0]);
    expect(blockingProblems(doc)).toEqual([]);
    store.undo();
    expect(store.doc).toEqual(before);
  });

  it("a loop around two separate rooms gets two holes", () => {
    let doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(200, 0, 300, 100)));
    doc = expectOk(drawSector(doc, rect(-50, -50, 350, 150)));
    expect(doc.sectors).toHaveLength(3);
    expect(doc.sectors[2].polygons[0].holes).toHaveLength(2);
    expect(portalCount(doc, 2, 0)).toBe(4);
    expect(portalCount(doc, 2, 1)).toBe(4);
    expect(sectorsAt(doc, 150, 50)).toEqual([2]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop around two rooms that share a wall gets one hole, their joint outline", () => {
    let doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(100, 0, 200, 100)));
    doc = expectOk(drawSector(doc, rect(-50, -50, 250, 150)));
    const holes = doc.sectors[2].polygons[0].holes;
    expect(holes).toHaveLength(1);
    expect(holes[0]).toHaveLength(6);
    expect(portalCount(doc, 2, 0)).toBe(3);
    expect(portalCount(doc, 2, 1)).toBe(3);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop around a room that has an empty hole: the room's outline is the hole, its own hole stays void", () => {
    let doc = expectOk(drawSector(room(), rect(96, 96, 160, 160)));
    doc = expectOk(deleteSectors(doc, [1])); // the pillar's sector goes: an empty hole in the room
    expect(doc.sectors[0].polygons[0].holes).toHaveLength(1);
    doc = expectOk(drawSector(doc, rect(-64, -64, 320, 320)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[1].polygons).toHaveLength(1);
    expect(doc.sectors[1].polygons[0].holes).toHaveLength(1);
    expect(corners(doc, doc.sectors[1].polygons[0].holes[0])).toEqual(["0,0", "0,256", "256,0", "256,256"]);
    expect(sectorsAt(doc, 128, 128)).toEqual([]); // still void
    expect(portalCount(doc, 1, 0)).toBe(4);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop around a room with a pillar sector takes only the room's outline", () => {
    let doc = expectOk(drawSector(room(), rect(96, 96, 160, 160)));
    doc = expectOk(drawSector(doc, rect(-64, -64, 320, 320)));
    expect(doc.sectors).toHaveLength(3);
    expect(doc.sectors[2].polygons[0].holes).toHaveLength(1);
    expect(sectorsAt(doc, 128, 128)).toEqual([1]);
    expect(portalCount(doc, 2, 1)).toBe(0);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop that runs along two of the room's walls wraps the rest of it", () => {
    const doc = expectOk(drawSector(room(), rect(0, -64, 320, 256)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[1].polygons[0].holes).toEqual([]);
    expect(portalCount(doc, 1, 0)).toBe(2);
    expect(sectorsAt(doc, 288, 128)).toEqual([1]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop that touches the room at one corner: the island touches the new sector's outline there", () => {
    const doc = expectOk(
      drawSector(room(), [
        { x: 0, y: 0 },
        { x: 400, y: -100 },
        { x: 400, y: 400 },
        { x: -100, y: 400 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[1].polygons[0].holes).toHaveLength(1);
    expect(portalCount(doc, 1, 0)).toBe(4);
    expect(blockingProblems(doc)).toEqual([]);
  });
});

describe("drawing across existing sectors", () => {
  it("a square over a room's corner: the part inside is carved out with the room's properties, the part outside is a new sector", () => {
    const base = room();
    base.sectors[0] = { ...base.sectors[0], floor: 24, light: 100 };
    const store = new EditorStore(base);
    expect(store.run(commands.drawSector(rect(128, 128, 384, 384))).ok).toBe(true);
    const doc = store.doc;
    expect(doc.sectors).toHaveLength(3);
    const [inside] = sectorsAt(doc, 192, 192),
      [outside] = sectorsAt(doc, 300, 300),
      [rest] = sectorsAt(doc, 64, 64);
    expect(rest).toBe(0);
    expect(doc.sectors[inside]).toMatchObject({ floor: 24, light: 100 });
    expect(doc.sectors[outside]).toMatchObject({ floor: 0 });
    expect(sectorsAt(doc, 192, 64)).toEqual([0]);
    expect(portalCount(doc, 0, inside)).toBe(2);
    expect(portalCount(doc, inside, outside)).toBe(2);
    expect(portalCount(doc, 0, outside)).toBe(0);
    expect([...store.selection.sectors].sort()).toEqual([inside, outside].sort());
    expect(blockingProblems(doc)).toEqual([]);
    expect(store.history.undoLabels).toEqual(["Draw sector"]);
  });

  it("a band across two rooms carves both and fills the gap between them", () => {
    let doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(200, 0, 300, 100)));
    doc = expectOk(drawSector(doc, rect(50, 25, 250, 75)));
    expect(doc.sectors).toHaveLength(5);
    expect(sectorsAt(doc, 25, 50)).toEqual([0]);
    expect(sectorsAt(doc, 275, 50)).toEqual([1]);
    const [gap] = sectorsAt(doc, 150, 50),
      [left] = sectorsAt(doc, 75, 50),
      [right] = sectorsAt(doc, 225, 50);
    expect(new Set([gap, left, right, 0, 1]).size).toBe(5);
    expect(portalCount(doc, gap, left)).toBe(1);
    expect(portalCount(doc, gap, right)).toBe(1);
    expect(portalCount(doc, left, 0)).toBe(3);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a band right across a room: the room keeps both ends, the band's middle is carved, its two ends outside form one new sector", () => {
    const doc = expectOk(drawSector(room(), rect(-50, 100, 300, 150)));
    expect(doc.sectors).toHaveLength(3);
    expect(doc.sectors[0].polygons).toHaveLength(2);
    expect(doc.sectors[2].polygons).toHaveLength(2);
    expect(sectorsAt(doc, -25, 125)).toEqual([2]);
    expect(sectorsAt(doc, 280, 125)).toEqual([2]);
    expect(sectorsAt(doc, 128, 125)).toEqual([1]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a loop inside a room's empty hole, around an island there, fills only the hole's void", () => {
    let doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 600, 600)));
    doc = expectOk(deleteSectors(expectOk(drawSector(doc, rect(100, 100, 500, 500))), [1]));
    doc = expectOk(drawSector(doc, rect(250, 250, 350, 350))); // an island in the void hole
    doc = expectOk(drawSector(doc, rect(200, 200, 400, 400)));
    expect(doc.sectors).toHaveLength(3);
    expect(doc.sectors[2].polygons[0].holes).toHaveLength(1);
    expect(sectorsAt(doc, 150, 150)).toEqual([]);
    expect(sectorsAt(doc, 220, 220)).toEqual([2]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("crossings between whole map units are rounded to the nearest unit, and validated", () => {
    const doc = expectOk(
      drawSector(room(), [
        { x: 200, y: 100 },
        { x: 300, y: 101 },
        { x: 300, y: 200 },
      ]),
    );
    // (200,100)–(300,101) meets x = 256 at y = 100.56: a vertex at (256, 101) splits the wall.
    expect(doc.vertices.some((v) => v.x === 256 && v.y === 101)).toBe(true);
    expect(doc.sectors).toHaveLength(3);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a split line across a slanted wall is rounded the same way", () => {
    const diamond = expectOk(
      drawSector(emptyDoc(), [
        { x: 0, y: -100 },
        { x: 50, y: 0 },
        { x: 0, y: 100 },
        { x: -50, y: 0 },
      ]),
    );
    // The line meets the wall 2x + y = 100 at (16.67, 66.67): the wall bends through (17, 67).
    const doc = expectOk(
      splitSectorByLine(diamond, [
        { x: 0, y: -100 },
        { x: 30, y: 200 },
      ]),
    );
    expect(doc.vertices.some((v) => v.x === 17 && v.y === 67)).toBe(true);
    expect(doc.sectors).toHaveLength(2);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses redrawing exactly along sectors' edges, which encloses nothing new", () => {
    const doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 100, 100))), rect(100, 0, 200, 100)));
    const result = drawSector(doc, rect(0, 0, 200, 100));
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/no new floor/);
  });
});
