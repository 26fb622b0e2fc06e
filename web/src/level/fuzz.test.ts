// The validator must be total: any JSON in, problems out, never an exception.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "./create";
import { pointInPolygon, segmentContact } from "./geometry";
import { packLevel } from "./pack";
import type { LevelDocument } from "./types";
import { derivePortals, validateLevel } from "./validate";
import { fuzzCase, runFuzzCase, seededRandom as random } from "./validatorFuzz";

/** The anchor: no input takes longer to validate (these inputs are small, so this only catches a blow-up). */
const PER_INPUT_MS = 2000;

const oddValues: unknown[] = [null, true, -1, 0.5, 2 ** 21, "x", "", [], {}, [1, 2], { x: 1 }, 1e308, -0];

function mutate(value: unknown, next: () => number, depth = 0): unknown {
  if (next() < 0.08 || depth > 6) return oddValues[Math.floor(next() * oddValues.length)];
  if (Array.isArray(value)) {
    const copy = value.map((item) => (next() < 0.3 ? mutate(item, next, depth + 1) : item));
    if (next() < 0.1) copy.pop();
    return copy;
  }
  if (typeof value === "object" && value !== null) {
    const copy: Record<string, unknown> = {};
    for (const [key, item] of Object.entries(value)) {
      if (next() < 0.05) continue;
      copy[key] = next() < 0.3 ? mutate(item, next, depth + 1) : item;
    }
    return copy;
  }
  return value;
}

describe("validator robustness", () => {
  it("never throws on mutated documents", () => {
    const next = random(1234);
    const base = JSON.parse(JSON.stringify(createRoomLevel()));
    for (let i = 0; i < 2000; i++) {
      const input = mutate(base, next);
      const result = validateLevel(input);
      expect(Array.isArray(result.problems)).toBe(true);
      if (result.document) packLevel(result.document);
    }
  });

  // FUZZ_SEED and FUZZ_COUNT run a longer search by hand.
  it("never throws on random geometry; what it accepts is simple, disjoint and packs", () => {
    const next = random(Number(process.env.FUZZ_SEED ?? 99));
    let accepted = 0;
    for (let i = 0; i < Number(process.env.FUZZ_COUNT ?? 1500); i++) {
      const level = createRoomLevel();
      const vertexCount = 3 + Math.floor(next() * 12);
      level.vertices = Array.from({ length: vertexCount }, () => ({ x: Math.floor(next() * 9) * 32, y: Math.floor(next() * 9) * 32 }));
      level.edges = [];
      level.things = [];
      const loop = () => Array.from({ length: 2 + Math.floor(next() * 5) }, () => Math.floor(next() * vertexCount));
      level.sectors = Array.from({ length: 1 + Math.floor(next() * 4) }, () => ({
        ...createRoomLevel().sectors[0],
        polygons: [{ outer: loop(), holes: next() < 0.3 ? [loop()] : [] }],
      }));
      const result = validateLevel(level);
      if (result.document) {
        accepted++;
        expectSimpleAndDisjoint(result.document);
        const blob = packLevel(result.document);
        expect(blob.length).toBeGreaterThan(32);
        expect(derivePortals(result.document).length).toBeGreaterThan(0);
      }
    }
    expect(accepted).toBeGreaterThan(20);
  });
});

describe("validator fuzz with a time bound per input", () => {
  // FUZZ_SEED moves the window of seeds; tests/bench/validator.ts runs more, larger ones.
  it("validates seeded hostile and disturbed levels up to 256 KB, each within the bound", () => {
    const first = Number(process.env.FUZZ_SEED ?? 1);
    let valid = 0,
      invalid = 0;
    for (let seed = first; seed < first + 80; seed++) {
      const result = runFuzzCase(fuzzCase(seed, 256 * 1024));
      expect(result.ms, `seed ${seed} (${result.label}, ${result.bytes} bytes)`).toBeLessThan(PER_INPUT_MS);
      if (result.valid) valid++;
      else invalid++;
    }
    // Both outcomes are exercised.
    expect(valid).toBeGreaterThan(5);
    expect(invalid).toBeGreaterThan(5);
  });
});

/** Brute-force oracle: loops are simple and no sample point is inside two sectors. */
function expectSimpleAndDisjoint(doc: LevelDocument): void {
  const v = doc.vertices;
  for (const sector of doc.sectors) {
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        const n = loop.length;
        for (let i = 0; i < n; i++) {
          for (let j = i + 2; j < n; j++) {
            if (i === 0 && j === n - 1) continue;
            const [a, b, c, d] = [v[loop[i]], v[loop[(i + 1) % n]], v[loop[j]], v[loop[(j + 1) % n]]];
            expect(segmentContact(a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y)).toBe("none");
          }
        }
      }
    }
  }
  for (let x = -7.3; x < 300; x += 5.9) {
    for (let y = -7.7; y < 300; y += 6.1) {
      let inside = 0;
      for (const sector of doc.sectors) {
        for (const polygon of sector.polygons) if (pointInPolygon(x, y, v, polygon) === "inside") inside++;
      }
      if (inside > 1) expect.fail(`(${x}, ${y}) is inside ${inside} sectors of ${JSON.stringify({ v: doc.vertices, s: doc.sectors.map((s) => s.polygons) })}`);
    }
  }
}
