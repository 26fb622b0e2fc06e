import { describe, expect, it } from "vitest";
import { createGridLevel } from "./create";
import type { LevelDocument } from "./types";
import { LevelFacts } from "./facts";

/** A 3 × 2 grid of 96-unit rooms: 6 sectors, walls round the outside, portals between. */
const grid = () => createGridLevel(3, 2, 1);

describe("LevelFacts", () => {
  it("counts walls and portals and measures sectors", () => {
    const facts = LevelFacts.of(grid());
    // Outside: 2 × (3 + 2) room sides; inside: 2 vertical lines of 2, 1 horizontal line of 3.
    expect(facts.wallCount).toBe(10);
    expect(facts.portalCount).toBe(7);
    expect(facts.sector(0)).toMatchObject({ polygons: 1, holes: 0, area: 96 * 96 });
    expect(facts.sector(6)).toBeUndefined();
    expect(facts.sector(-1)).toBeUndefined();
    expect(facts.bounds).toEqual({ minX: 0, minY: 0, maxX: 288, maxY: 192 });
  });

  it("follows a vertex move and a property edit of the previous document", () => {
    const doc = grid();
    const before = LevelFacts.of(doc);
    expect(before.wallCount).toBe(10);
    // Move the far corner out: the room's area and the bounds change, the counts do not.
    const corner = doc.vertices.findIndex((v) => v.x === 288 && v.y === 192);
    const moved: LevelDocument = { ...doc, vertices: doc.vertices.map((v, i) => (i === corner ? { x: 384, y: 192 } : v)) };
    const after = LevelFacts.of(moved, before);
    expect(after.bounds.maxX).toBe(384);
    const room = moved.sectors.findIndex((s) => s.polygons[0].outer.includes(corner));
    expect(after.sector(room)!.area).toBe(96 * 96 + (96 * 96) / 2);
    expect(after.wallCount).toBe(10);
    const lit: LevelDocument = { ...moved, sectors: moved.sectors.map((s, i) => (i === 0 ? { ...s, light: 40 } : s)) };
    expect(LevelFacts.of(lit, after).portalCount).toBe(7);
  });

  it("counts again when the loops change", () => {
    const doc = grid();
    const before = LevelFacts.of(doc);
    expect(before.portalCount).toBe(7);
    // Drop the last room: its two portals become walls of its neighbours, and its own two outer walls go.
    const fewer: LevelDocument = { ...doc, sectors: doc.sectors.slice(0, 5) };
    const after = LevelFacts.of(fewer, before);
    expect(after.portalCount).toBe(5);
    expect(after.wallCount).toBe(10);
  });
});
