import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level";
import { latticePointNear } from "./editor";
import { findValues, replaceValues } from "./ops/findReplace";
import { expectOk } from "./testing";

describe("find and replace", () => {
  it("finds materials ignoring case, on floors, ceilings and wall sides, and replaces only those", () => {
    const start = createRoomLevel();
    const doc = { ...start, edges: [{ a: 0, b: 1, flags: 0, special: 7, tag: 3, front: { middle: start.sectors[0].floorMaterial.toLowerCase() } }] };
    const material = start.sectors[0].floorMaterial;
    const found = findValues(doc, "material", material.toUpperCase());
    const floors = start.sectors.filter((s) => s.floorMaterial === material).length;
    const ceilings = start.sectors.filter((s) => s.ceilingMaterial === material).length;
    expect(found.count).toBe(floors + ceilings + 1);
    expect(found.edges).toEqual([[0, 1]]);
    const replaced = expectOk(replaceValues(doc, "material", material, "NUKAGE1"));
    expect(replaced.sectors.filter((s) => s.floorMaterial === "NUKAGE1").length).toBe(floors);
    expect(replaced.edges[0].front?.middle).toBe("NUKAGE1");
    expect(findValues(replaced, "material", material).count).toBe(0);
    // Other fields are left alone.
    expect(replaced.sectors.map((s) => s.floor)).toEqual(start.sectors.map((s) => s.floor));
  });

  it("replaces tags on sectors and edges and specials on edges; refuses what is not a whole number or not found", () => {
    const start = createRoomLevel();
    const doc = { ...start, sectors: start.sectors.map((s, i) => (i === 1 ? { ...s, tag: 3 } : s)), edges: [{ a: 0, b: 1, flags: 0, special: 7, tag: 3 }] };
    const tags = expectOk(replaceValues(doc, "tag", "3", "9"));
    expect([tags.sectors[1].tag, tags.edges[0].tag, tags.edges[0].special]).toEqual([9, 9, 7]);
    const specials = expectOk(replaceValues(doc, "special", "7", "0"));
    expect(specials.edges[0].special).toBe(0);
    expect(replaceValues(doc, "tag", "x", "1")).toEqual({ ok: false, message: 'The searched tag must be a whole number of 0 or more (got "x").' });
    expect(replaceValues(doc, "special", "5", "1").ok).toBe(false);
  });
});

describe("the point a vertex is inserted at", () => {
  it("is on the grid along an axis, a whole-unit point of a slanted edge, and never an end", () => {
    expect(latticePointNear({ x: 0, y: 0 }, { x: 256, y: 0 }, { x: 70, y: 3 }, 16)).toEqual({ x: 64, y: 0 });
    // Lattice points of (0,0)–(90,60) are every (3k, 2k).
    expect(latticePointNear({ x: 0, y: 0 }, { x: 90, y: 60 }, { x: 31, y: 19 }, 16)).toEqual({ x: 30, y: 20 });
    expect(latticePointNear({ x: 0, y: 0 }, { x: 256, y: 0 }, { x: -40, y: 0 }, 16)).toEqual({ x: 1, y: 0 });
    expect(latticePointNear({ x: 0, y: 0 }, { x: 3, y: 7 }, { x: 1, y: 3 }, 16)).toBeNull();
  });
});
