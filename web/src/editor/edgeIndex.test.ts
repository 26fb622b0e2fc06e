import { describe, expect, it } from "vitest";
import { createGridLevel } from "../level/create";
import type { LevelDocument } from "../level/types";
import { edgeIndexOf } from "./edgeIndex";

describe("edgeIndexOf", () => {
  it("shares the index across edits of properties and builds a new one when geometry changes", () => {
    const doc = createGridLevel(3, 3, 1);
    const index = edgeIndexOf(doc);
    // A property edit as the editor makes it: copied arrays, the same vertex and polygon records.
    const lit: LevelDocument = { ...doc, vertices: doc.vertices.slice(), sectors: doc.sectors.map((s, i) => (i === 4 ? { ...s, light: 32, floor: 8 } : s)) };
    expect(edgeIndexOf(lit)).toBe(index);
    const moved: LevelDocument = { ...lit, vertices: lit.vertices.map((v, i) => (i === 5 ? { x: v.x + 16, y: v.y } : v)) };
    const after = edgeIndexOf(moved);
    expect(after).not.toBe(index);
    // The new index sees the vertex at its new place, the old one at the old place.
    expect(after.verticesAt(moved.vertices[5].x, moved.vertices[5].y)).toContain(5);
    expect(index.verticesAt(doc.vertices[5].x, doc.vertices[5].y)).toContain(5);
    const reshaped: LevelDocument = { ...moved, sectors: moved.sectors.slice(0, 8) };
    expect(edgeIndexOf(reshaped)).not.toBe(after);
  });
});
