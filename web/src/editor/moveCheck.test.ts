import { describe, expect, it } from "vitest";
import { createGridLevel, createRoomLevel, validateGeometry, type LevelDocument } from "../level";
import { movedVertices } from "./edgeIndex";
import { checkMove } from "./moveCheck";
import { drawSector } from "./ops/draw";
import { checkNoTouching, moveVertices } from "./ops/move";
import { Refusal } from "./result";
import { EditorStore, newProblems } from "./store";
import { emptyDoc, expectOk, rect } from "./testing";

/** A small deterministic random generator (mulberry32). */
function random(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Separate rooms with gaps, a room with a pillar, and a grid of rooms: moves can cross, contain and invert. */
function islands(): LevelDocument {
  let doc = emptyDoc();
  for (const [x, y, w, h] of [
    [0, 0, 64, 64],
    [96, 0, 32, 48],
    [0, 96, 160, 96],
    [200, 40, 16, 16],
    [40, 120, 24, 24],
  ]) {
    doc = expectOk(drawSector(doc, rect(x, y, x + w, y + h)));
  }
  return doc;
}

const levels: [string, () => LevelDocument, number][] = [
  ["islands", islands, 120],
  ["two rooms and a pillar", createRoomLevel, 300],
  ["a 5×4 grid with a surround", () => createGridLevel(5, 4, 2, true), 200],
];

function touchRefused(check: () => void): boolean {
  try {
    check();
    return false;
  } catch (error) {
    if (error instanceof Refusal) return true;
    throw error;
  }
}

describe("the drag preview's local check", () => {
  for (const [name, make, reach] of levels) {
    it(`flags exactly the vertex moves the full validator refuses (${name}, random moves)`, () => {
      const start = make();
      const next = random(name.length * 7919);
      const full = validateGeometry(start);
      let flagged = 0,
        checked = 0;
      for (let trial = 0; trial < 400; trial++) {
        const count = 1 + Math.floor(next() * (trial % 5 === 0 ? 8 : 2));
        const chosen = new Set<number>();
        for (let i = 0; i < count; i++) chosen.add(Math.floor(next() * start.vertices.length));
        const dx = Math.round((next() - 0.5) * reach),
          dy = Math.round((next() - 0.5) * reach);
        const moved = { ...start, vertices: start.vertices.map((p, v) => (chosen.has(v) ? { x: p.x + dx, y: p.y + dy } : p)) };
        // The indexed touch check agrees with the scan of every edge.
        const near = touchRefused(() => checkNoTouching(moved, chosen, start));
        expect(near, `touch check, trial ${trial}`).toBe(touchRefused(() => checkNoTouching(moved, chosen)));
        const op = moveVertices(start, chosen, dx, dy);
        expect(op.ok).toBe(!near);
        if (!op.ok) continue;
        checked++;
        const list = movedVertices(start, op.doc);
        const local = newProblems(checkMove(start, start, list), checkMove(start, op.doc, list));
        const expected = newProblems(full, validateGeometry(op.doc));
        if (expected.length) flagged++;
        expect(local.length > 0, `trial ${trial}: moving ${[...chosen]} by (${dx}, ${dy}); full: ${expected.map((p) => p.message).join(" | ")}`).toBe(
          expected.length > 0,
        );
      }
      // The random moves exercise both outcomes.
      expect(flagged).toBeGreaterThan(3);
      expect(checked - flagged).toBeGreaterThan(5);
    });
  }

  it("flags a sector dragged inside another (containment without crossing)", () => {
    const start = islands();
    const small = new Set(start.sectors[3].polygons[0].outer);
    const result = expectOk(moveVertices(start, small, -150, 60)); // (50, 100) inside the wide room
    const list = movedVertices(start, result);
    expect(newProblems(checkMove(start, start, list), checkMove(start, result, list)).map((p) => p.code)).toEqual(["overlapping-sectors"]);
  });

  it("the store defers full validation of a preview to problems and commit", () => {
    const store = new EditorStore(createGridLevel(4, 4, 1));
    const start = store.doc;
    store.begin("Move vertex");
    expect(store.preview(moveVertices(start, [6], 8, 8)).ok).toBe(true);
    expect(store.problems).toEqual(validateGeometry(store.doc));
    expect(store.commit().ok).toBe(true);
  });
});

describe("where the local check says a crossing is", () => {
  it("names the crossing point, not the start of the crossed edge", () => {
    // A long room along y = 0..100 and a room above it whose corner is dragged down into it.
    let start = expectOk(drawSector(emptyDoc(), rect(0, 0, 1000, 100)));
    start = expectOk(drawSector(start, rect(500, 200, 640, 300)));
    const corner = start.vertices.findIndex((v) => v.x === 500 && v.y === 200);
    const moved = expectOk(moveVertices(start, [corner], 70, -150)); // to (570, 50), inside the long room
    const list = movedVertices(start, moved);
    const problems = newProblems(checkMove(start, start, list), checkMove(start, moved, list));
    expect(problems.length).toBeGreaterThan(0);
    for (const problem of problems) {
      const near = /near \((-?\d+), (-?\d+)\)/.exec(problem.message);
      expect(near, problem.message).not.toBeNull();
      const [x, y] = [Number(near![1]), Number(near![2])];
      // The moved walls meet the long room's top (y = 100) at x = 556 and x ≈ 593.
      expect(y, problem.message).toBe(100);
      expect([556, 593], problem.message).toContain(x);
    }
  });
});
