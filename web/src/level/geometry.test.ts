import { describe, expect, it } from "vitest";
import { boxesOverlap, boxesTouch, cross, loopArea2, loopBounds, loopOrientation, pointInLoop, pointInPolygon, segmentContact } from "./geometry";

const square = [
  { x: 0, y: 0 },
  { x: 10, y: 0 },
  { x: 10, y: 10 },
  { x: 0, y: 10 },
  { x: 3, y: 3 },
  { x: 3, y: 6 },
  { x: 6, y: 6 },
  { x: 6, y: 3 },
];

describe("geometry", () => {
  it("signed area and orientation (y up, counter-clockwise positive)", () => {
    expect(loopArea2(square, [0, 1, 2, 3])).toBe(200);
    expect(loopArea2(square, [3, 2, 1, 0])).toBe(-200);
    expect(loopOrientation(square, [0, 1, 2, 3])).toBe(1);
    expect(loopOrientation(square, [4, 5, 6, 7])).toBe(-1);
    expect(loopOrientation(square, [0, 1])).toBe(0);
    expect(cross(0, 0, 1, 0, 0, 1)).toBe(1);
  });

  it("is exact at the coordinate limit", () => {
    const m = 2 ** 20;
    const big = [
      { x: -m, y: -m },
      { x: m, y: -m },
      { x: m, y: m },
      { x: -m, y: m },
    ];
    expect(loopArea2(big, [0, 1, 2, 3])).toBe(2 * (2 * m) ** 2);
    expect(cross(-m, -m, m, m, m - 1, m)).toBe(2 * m);
  });

  it("classifies segment contacts", () => {
    expect(segmentContact(0, 0, 10, 10, 0, 10, 10, 0)).toBe("proper");
    expect(segmentContact(0, 0, 10, 0, 5, 0, 5, 5)).toBe("touch");
    expect(segmentContact(0, 0, 10, 0, 10, 0, 20, 0)).toBe("touch");
    expect(segmentContact(0, 0, 10, 0, 2, 0, 8, 0)).toBe("touch");
    expect(segmentContact(0, 0, 10, 0, 11, 0, 20, 0)).toBe("none");
    expect(segmentContact(0, 0, 10, 0, 0, 1, 10, 1)).toBe("none");
  });

  it("locates points in loops and polygons (even-odd, boundary exact)", () => {
    expect(pointInLoop(5, 5, square, [0, 1, 2, 3])).toBe("inside");
    expect(pointInLoop(5, 5, square, [3, 2, 1, 0])).toBe("inside");
    expect(pointInLoop(10, 5, square, [0, 1, 2, 3])).toBe("boundary");
    expect(pointInLoop(10, 10, square, [0, 1, 2, 3])).toBe("boundary");
    expect(pointInLoop(11, 10, square, [0, 1, 2, 3])).toBe("outside");
    expect(pointInLoop(-1, 0, square, [0, 1, 2, 3])).toBe("outside");
    const polygon = { outer: [0, 1, 2, 3], holes: [[4, 5, 6, 7]] };
    expect(pointInPolygon(1, 1, square, polygon)).toBe("inside");
    expect(pointInPolygon(4.5, 4.5, square, polygon)).toBe("outside");
    expect(pointInPolygon(3, 4, square, polygon)).toBe("boundary");
  });

  it("bounding boxes", () => {
    const box = loopBounds(square, [4, 5, 6, 7]);
    expect(box).toEqual({ minX: 3, minY: 3, maxX: 6, maxY: 6 });
    const right = { minX: 6, minY: 3, maxX: 9, maxY: 6 };
    expect(boxesTouch(box, right)).toBe(true);
    expect(boxesOverlap(box, right)).toBe(false);
  });
});
