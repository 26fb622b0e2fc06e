import { describe, expect, it } from "vitest";
import { loopOrientation } from "../level";
import { drawCircle, drawRectangle, drawSector } from "./ops/draw";
import { splitSectorByLine, splitEdge } from "./ops/split";
import { blockingProblems, emptyDoc, expectOk, outline, portalCount, portalPairs, rect } from "./testing";

const room = () => expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256)));

describe("drawSector", () => {
  it("draws a free-standing room, counter-clockwise", () => {
    const doc = room();
    expect(doc.sectors).toHaveLength(1);
    expect(doc.vertices).toHaveLength(4);
    expect(loopOrientation(doc.vertices, doc.sectors[0].polygons[0].outer)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("stores clockwise clicks counter-clockwise", () => {
    const doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256).reverse()));
    expect(loopOrientation(doc.vertices, doc.sectors[0].polygons[0].outer)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("accepts a concave outline and ignores a closing repeat of the first point", () => {
    const points = [
      { x: 0, y: 0 },
      { x: 200, y: 0 },
      { x: 200, y: 200 },
      { x: 100, y: 50 },
      { x: 0, y: 200 },
      { x: 0, y: 0 },
    ];
    const doc = expectOk(drawSector(emptyDoc(), points));
    expect(doc.vertices).toHaveLength(5);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses a self-intersecting drawing", () => {
    const result = drawSector(emptyDoc(), [
      { x: 0, y: 0 },
      { x: 100, y: 100 },
      { x: 100, y: 0 },
      { x: 0, y: 100 },
    ]);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toMatch(/crosses itself/);
  });

  it("refuses fewer than 3 points and collinear points", () => {
    expect(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 10, y: 0 },
      ]).ok,
    ).toBe(false);
    expect(
      drawSector(emptyDoc(), [
        { x: 0, y: 0 },
        { x: 10, y: 0 },
        { x: 20, y: 0 },
      ]).ok,
    ).toBe(false);
  });

  it("two rooms sharing a wall get a portal, both directions", () => {
    const doc = expectOk(drawSector(room(), rect(256, 0, 512, 256)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.vertices).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(portalCount(doc, 1, 0)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a wall along part of an existing edge splits the edge; the shared part becomes a portal", () => {
    // The new room's west wall x = 256 runs from y = 64 to 192, inside the old room's east wall 0..256.
    const doc = expectOk(drawSector(room(), rect(256, 64, 400, 192)));
    expect(doc.vertices).toHaveLength(8);
    expect(doc.sectors[0].polygons[0].outer).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(portalCount(doc, 1, 0)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a wall longer than the existing edge takes in its vertices", () => {
    // New room west wall x = 256 from y = -64 to 320 covers the whole old east wall.
    const doc = expectOk(drawSector(room(), rect(256, -64, 400, 320)));
    expect(doc.sectors[1].polygons[0].outer).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a pillar inside a room becomes a hole and an inner sector, neighbours all round", () => {
    const doc = expectOk(drawSector(room(), rect(96, 96, 160, 160)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[0].polygons[0].holes).toHaveLength(1);
    expect(loopOrientation(doc.vertices, doc.sectors[0].polygons[0].holes[0])).toBe(-1);
    expect(portalCount(doc, 1, 0)).toBe(4);
    expect(doc.sectors[1].floor).toBe(doc.sectors[0].floor);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a room drawn around a pillar inside a bigger room takes the pillar's hole", () => {
    let doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 512, 512)));
    doc = expectOk(drawSector(doc, rect(224, 224, 288, 288)));
    doc = expectOk(drawSector(doc, rect(128, 128, 384, 384)));
    expect(doc.sectors).toHaveLength(3);
    expect(doc.sectors[0].polygons[0].holes).toHaveLength(1);
    expect(doc.sectors[2].polygons[0].holes).toHaveLength(1);
    expect(portalCount(doc, 1, 2)).toBe(4);
    expect(portalCount(doc, 2, 0)).toBe(4);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("an alcove drawn against the inside of a wall splits the room", () => {
    const doc = expectOk(drawSector(room(), rect(0, 64, 64, 192)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[0].polygons[0].holes).toHaveLength(0);
    expect(portalCount(doc, 0, 1)).toBe(3);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a corner box sharing two walls carves the corner", () => {
    const doc = expectOk(drawSector(room(), rect(0, 0, 128, 128)));
    expect(doc.sectors).toHaveLength(2);
    expect(portalCount(doc, 0, 1)).toBe(2);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses redrawing an existing sector's outline", () => {
    expect(drawSector(room(), rect(0, 0, 256, 256)).ok).toBe(false);
  });

  it("fills an empty hole exactly (the pillar becomes a sector)", () => {
    let doc = expectOk(drawSector(room(), rect(96, 96, 160, 160)));
    doc = { ...doc, sectors: [doc.sectors[0]] };
    doc = expectOk(drawSector(doc, rect(96, 96, 160, 160)));
    expect(portalCount(doc, 1, 0)).toBe(4);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("draws rectangles and circles", () => {
    let doc = expectOk(drawRectangle(emptyDoc(), { x: 10, y: 10 }, { x: -90, y: 60 }));
    doc = expectOk(drawCircle(doc, { x: 500, y: 500 }, 100, 12));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[1].polygons[0].outer).toHaveLength(12);
    expect(blockingProblems(doc)).toEqual([]);
    expect(drawCircle(doc, { x: 0, y: 500 }, 2, 32).ok).toBe(false);
  });
});

describe("splitSectorByLine", () => {
  it("splits a room in two along a line from wall to wall", () => {
    const doc = expectOk(
      splitSectorByLine(room(), [
        { x: 128, y: 0 },
        { x: 128, y: 256 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(doc.vertices).toHaveLength(6);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("splits through existing vertices (corner to corner)", () => {
    const doc = expectOk(
      splitSectorByLine(room(), [
        { x: 0, y: 0 },
        { x: 256, y: 256 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(doc.vertices).toHaveLength(4);
    expect(portalPairs(doc)).toEqual(["0-1"]);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("splits through a vertex in the middle of the line (an L-shaped room's inner corner)", () => {
    const l = [
      { x: 0, y: 0 },
      { x: 256, y: 0 },
      { x: 256, y: 128 },
      { x: 128, y: 128 },
      { x: 128, y: 256 },
      { x: 0, y: 256 },
    ];
    let doc = expectOk(drawSector(emptyDoc(), l));
    // From the west wall through the inner corner (128,128) to the east wall.
    doc = expectOk(
      splitSectorByLine(doc, [
        { x: 0, y: 128 },
        { x: 256, y: 128 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a line whose collinear middle point and extra clicks are on one straight line", () => {
    const doc = expectOk(
      splitSectorByLine(room(), [
        { x: 0, y: 128 },
        { x: 64, y: 128 },
        { x: 128, y: 128 },
        { x: 256, y: 128 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(portalCount(doc, 0, 1)).toBe(3);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a line that runs along an existing wall first, then across", () => {
    // From (0,0) along the south wall to (128,0), then north across the room.
    const doc = expectOk(
      splitSectorByLine(room(), [
        { x: 0, y: 0 },
        { x: 128, y: 0 },
        { x: 128, y: 256 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(portalCount(doc, 0, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a line across two rooms splits both", () => {
    let doc = expectOk(drawSector(room(), rect(256, 0, 512, 256)));
    doc = expectOk(
      splitSectorByLine(doc, [
        { x: 0, y: 128 },
        { x: 512, y: 128 },
      ]),
    );
    expect(doc.sectors).toHaveLength(4);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a line across a room with a pillar, through the pillar, splits it in two", () => {
    let doc = expectOk(drawSector(room(), rect(96, 96, 160, 160)));
    doc = { ...doc, sectors: [doc.sectors[0]] };
    expect(
      splitSectorByLine(doc, [
        { x: 0, y: 128 },
        { x: 96, y: 128 },
      ]).ok,
    ).toBe(false); // wall to pillar alone does not split
    doc = expectOk(
      splitSectorByLine(doc, [
        { x: 0, y: 128 },
        { x: 256, y: 128 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors.every((s) => s.polygons[0].holes.length === 0)).toBe(true);
    expect(portalCount(doc, 0, 1)).toBe(2);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses a line that ends inside the sector", () => {
    const result = splitSectorByLine(room(), [
      { x: 0, y: 128 },
      { x: 128, y: 128 },
    ]);
    expect(result.ok).toBe(false);
  });

  it("refuses a line that leaves the sector", () => {
    expect(
      splitSectorByLine(room(), [
        { x: 128, y: 0 },
        { x: 128, y: -100 },
      ]).ok,
    ).toBe(false);
  });
});

describe("splitEdge", () => {
  it("inserts a vertex in both sides of a portal", () => {
    let doc = expectOk(drawSector(room(), rect(256, 0, 512, 256)));
    const a = doc.vertices.findIndex((v) => v.x === 256 && v.y === 0);
    const b = doc.vertices.findIndex((v) => v.x === 256 && v.y === 256);
    doc = expectOk(splitEdge(doc, a, b, { x: 256, y: 100 }));
    expect(doc.sectors[0].polygons[0].outer).toHaveLength(5);
    expect(doc.sectors[1].polygons[0].outer).toHaveLength(5);
    expect(portalCount(doc, 0, 1)).toBe(2);
    expect(outline(doc, 0)).toContain("256,100");
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("refuses a point off the edge", () => {
    const doc = room();
    expect(splitEdge(doc, 0, 1, { x: 10, y: 5 }).ok).toBe(false);
  });
});

describe("drawSector, more nasty cases", () => {
  it("a room whose wall is collinear with a neighbour's wall, meeting only at a corner", () => {
    // Both rooms have their south walls on y = 0; they touch at (256, 0) only... and share x = 256 up to 128.
    const doc = expectOk(drawSector(room(), rect(256, 0, 384, 128)));
    expect(portalCount(doc, 0, 1)).toBe(1);
    const far = expectOk(
      drawSector(room(), [
        { x: 256, y: 0 },
        { x: 400, y: 0 },
        { x: 400, y: -100 },
      ]),
    );
    expect(portalPairs(far)).toEqual([]);
    expect(blockingProblems(far)).toEqual([]);
  });

  it("a wall drawn along two neighbours' walls at once joins both", () => {
    let doc = expectOk(drawSector(room(), rect(256, 0, 512, 256)));
    doc = expectOk(drawSector(doc, rect(0, 256, 512, 384)));
    expect(portalCount(doc, 2, 0)).toBe(1);
    expect(portalCount(doc, 2, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("drawing through an existing vertex in the middle of a new wall reuses it", () => {
    let doc = expectOk(drawSector(room(), rect(256, 0, 512, 256)));
    // A room north of both, wall from (128, 256) to (384, 256) passes the shared corner (256, 256).
    doc = expectOk(drawSector(doc, rect(128, 256, 384, 400)));
    expect(doc.vertices.filter((v) => v.x === 256 && v.y === 256)).toHaveLength(1);
    expect(portalCount(doc, 2, 0)).toBe(1);
    expect(portalCount(doc, 2, 1)).toBe(1);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("an inner sector touching the room wall at one corner only", () => {
    const doc = expectOk(
      drawSector(room(), [
        { x: 0, y: 128 },
        { x: 64, y: 96 },
        { x: 64, y: 160 },
      ]),
    );
    expect(doc.sectors).toHaveLength(2);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a drawing whose edges cross an existing wall gets vertices there and splits per sector (more in drawOverlap.test.ts)", () => {
    const doc = expectOk(
      drawSector(room(), [
        { x: 200, y: 100 },
        { x: 300, y: 100 },
        { x: 300, y: 200 },
      ]),
    );
    expect(doc.vertices.some((v) => v.x === 256 && v.y === 100)).toBe(true);
    expect(doc.vertices.some((v) => v.x === 256 && v.y === 156)).toBe(true);
    expect(doc.sectors).toHaveLength(3);
    expect(blockingProblems(doc)).toEqual([]);
  });

  it("a pillar inside a split room: draw platform touching two walls splits into three pieces", () => {
    // A band across the room from the west wall to the east wall.
    const doc = expectOk(drawSector(room(), rect(0, 96, 256, 160)));
    expect(doc.sectors).toHaveLength(2);
    expect(doc.sectors[0].polygons).toHaveLength(2); // the room keeps both remaining pieces
    expect(portalCount(doc, 1, 0)).toBe(2);
    expect(blockingProblems(doc)).toEqual([]);
  });
});
