// Scripts keep naming the same edges and sectors when an edit renumbers them.
import { describe, expect, it } from "vitest";
import type { LevelDocument } from "../level";
import { commands } from "./commands";
import { EditorStore } from "./store";
import { renumberSource } from "./scriptRefs";
import { setEdgeProperties } from "./ops/properties";
import { drawSector } from "./ops/draw";
import { emptyDoc, expectOk, rect } from "./testing";

describe("edge and sector references in scripts", () => {
  it("renumbers `edge N` only, keeping `edge tag N`, other numbers and the layout", () => {
    const source = "on use edge 2 {\n  print(2)\n}\non cross edge tag 2 {\n}\non use edge  0 { // edge 2\n}\n";
    expect(renumberSource(source, { edge: new Map([[2, 5]]) })).toBe(
      "on use edge 5 {\n  print(2)\n}\non cross edge tag 2 {\n}\non use edge  0 { // edge 2\n}\n",
    );
    expect(renumberSource(source, {})).toBe(source);
  });

  it("a split before a door's edge moves its handler to the edge's new number; undo restores both", () => {
    let doc = expectOk(drawSector(expectOk(drawSector(emptyDoc(), rect(0, 0, 256, 256))), rect(256, 0, 512, 256)));
    const v = (x: number, y: number) => doc.vertices.findIndex((p) => p.x === x && p.y === y);
    // Record 0 on the west wall, record 1 (the door) on the south wall of the east room.
    doc = expectOk(setEdgeProperties(doc, [[v(0, 256), v(0, 0)]], { special: 0, tag: 0, front: { middle: "STARTAN3" } }));
    doc = expectOk(setEdgeProperties(doc, [[v(256, 0), v(512, 0)]], { special: 1, tag: 0 }));
    expect(doc.edges.length).toBe(2);
    const door = 1;
    const withScript: LevelDocument = { ...doc, scripts: [{ name: "doors", source: `on use edge ${door} {\n  print("door")\n}\n` }] };
    const store = new EditorStore(withScript);
    const e0 = doc.edges[0];
    const a = doc.vertices[e0.a],
      b = doc.vertices[e0.b];
    const r = store.run(commands.splitEdge(e0.a, e0.b, { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 }));
    expect(r.ok).toBe(true);
    const after = store.doc;
    const key = (d: LevelDocument, i: number) => [d.vertices[d.edges[i].a], d.vertices[d.edges[i].b]].map((p) => `${p.x},${p.y}`).join(";");
    const moved = after.edges.findIndex((_, i) => key(after, i) === key(doc, door));
    expect(moved).toBeGreaterThanOrEqual(0);
    expect(after.scripts[0].source).toBe(`on use edge ${moved} {\n  print("door")\n}\n`);
    expect(moved).not.toBe(door); // the split did renumber it
    store.undo();
    expect(store.doc.scripts[0].source).toBe(withScript.scripts[0].source);
  });

  it("deleting a sector moves `sector N` of the ones after it", () => {
    let doc = expectOk(drawSector(emptyDoc(), rect(0, 0, 128, 128)));
    doc = expectOk(drawSector(doc, rect(256, 0, 384, 128)));
    doc = expectOk(drawSector(doc, rect(512, 0, 640, 128)));
    const source = "on enter sector 2 {\n  move_floor(sector 2, 8, 8)\n}\non enter sector 0 {\n}\n";
    const store = new EditorStore({ ...doc, scripts: [{ name: "s", source }] });
    expect(store.run(commands.deleteSectors([1])).ok).toBe(true);
    expect(store.doc.sectors.length).toBe(2);
    expect(store.doc.scripts[0].source).toBe("on enter sector 1 {\n  move_floor(sector 1, 8, 8)\n}\non enter sector 0 {\n}\n");
  });
});
