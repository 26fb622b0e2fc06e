import { describe, expect, it } from "vitest";
import { EditorStore } from "./store";
import { createRoomLevel, validateGeometry, type LevelDocument } from "../level";
import { quickFix } from "./quickFixes";

function fixAll(doc: LevelDocument, code: string): EditorStore {
  const store = new EditorStore(doc);
  const problem = store.problems.find((p) => p.code === code);
  expect(problem, code).toBeDefined();
  const fix = quickFix(store.doc, problem!);
  expect(fix).toBeDefined();
  const result = store.run(fix!.command);
  expect(result.ok, result.ok ? "" : result.message).toBe(true);
  return store;
}

describe("quick fixes", () => {
  it("deletes unused vertices", () => {
    const doc = createRoomLevel();
    const store = fixAll({ ...doc, vertices: [...doc.vertices, { x: 5000, y: 5000 }] }, "unused-vertex");
    expect(store.doc.vertices.length).toBe(doc.vertices.length);
    expect(store.problems.filter((p) => p.code === "unused-vertex")).toEqual([]);
  });

  it("merges a duplicate vertex used in a loop into the earlier one", () => {
    const doc = createRoomLevel();
    // Vertex n duplicates vertex 0's place; one loop uses the copy instead of 0.
    const copy = doc.vertices.length;
    const sectors = doc.sectors.map((s, i) =>
      i === 0 ? { ...s, polygons: [{ ...s.polygons[0], outer: s.polygons[0].outer.map((v) => (v === 0 ? copy : v)) }, ...s.polygons.slice(1)] } : s,
    );
    const broken = { ...doc, vertices: [...doc.vertices, { ...doc.vertices[0] }], sectors };
    const store = fixAll(broken, "duplicate-vertex");
    expect(validateGeometry(store.doc).filter((p) => p.code === "duplicate-vertex")).toEqual([]);
    expect(store.doc.vertices.length).toBe(doc.vertices.length);
  });

  it("removes a zero-length edge made by a repeated vertex position", () => {
    const doc = createRoomLevel();
    const copy = doc.vertices.length;
    const outer = doc.sectors[0].polygons[0].outer;
    const sectors = doc.sectors.map((s, i) =>
      i === 0 ? { ...s, polygons: [{ ...s.polygons[0], outer: [outer[0], copy, ...outer.slice(1)] }, ...s.polygons.slice(1)] } : s,
    );
    const broken = { ...doc, vertices: [...doc.vertices, { ...doc.vertices[outer[0]] }], sectors };
    const store = fixAll(broken, "zero-length-edge");
    expect(store.problems.filter((p) => p.code === "zero-length-edge")).toEqual([]);
  });
});
