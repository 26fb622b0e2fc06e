// Levels built to be slow to validate, each near the 8 MiB document cap: the
// validator gives the right answer on every one, never throws, caps what it
// lists, and finishes (the bound here only catches a hang; the speed figures
// are in tests/bench/validator.ts).
import { describe, expect, it } from "vitest";
import { HOSTILE_FAMILIES, MAX_DOCUMENT_BYTES, levelText, sizedFamily } from "./hostileLevels";
import { PROBLEMS_PER_CODE } from "./problems";
import { validateLevel } from "./validate";

/** Far above the 2 s anchor: a hang, not a slow run, fails here. */
const HANG_MS = 10_000;

describe("hostile levels near the 8 MiB cap", () => {
  for (const family of HOSTILE_FAMILIES) {
    it(`${family.name}: ${family.expect}`, () => {
      const { doc, size } = sizedFamily(family, MAX_DOCUMENT_BYTES);
      expect(size).toBeGreaterThan(0.9 * MAX_DOCUMENT_BYTES);
      const input: unknown = JSON.parse(levelText(doc));
      const start = performance.now();
      const result = validateLevel(input);
      const ms = performance.now() - start;
      expect(ms).toBeLessThan(HANG_MS);
      if (family.expect === "valid") {
        expect(result.problems).toEqual([]);
        expect(result.document).toBeDefined();
        return;
      }
      expect(result.document).toBeUndefined();
      for (const code of family.codes ?? []) {
        const listed = result.problems.filter((p) => p.code === code);
        expect(listed.length, code).toBeGreaterThan(0);
        // At most the cap, plus one summary.
        expect(listed.length, code).toBeLessThanOrEqual(PROBLEMS_PER_CODE + 1);
      }
      expect(result.problems.some((p) => p.code === "too-complex")).toBe(false);
    }, 60_000);
  }

  it("stacked triangles list 200 overlapping pairs, each real, and one summary", () => {
    const family = HOSTILE_FAMILIES.find((f) => f.name === "stacked overlapping triangles")!;
    const result = validateLevel(JSON.parse(levelText(family.build(6000))));
    const overlaps = result.problems.filter((p) => p.code === "overlapping-sectors");
    expect(overlaps).toHaveLength(PROBLEMS_PER_CODE + 1);
    const summary = overlaps[PROBLEMS_PER_CODE];
    expect(summary.path).toBe("$");
    expect(summary.message).toMatch(/^More "overlapping-sectors" problems not listed/);
    // Every listed pair names two different sectors, once.
    const pairs = overlaps.slice(0, PROBLEMS_PER_CODE).map((p) =>
      /Sectors (\d+) and (\d+)/
        .exec(p.message)!
        .slice(1)
        .map(Number)
        .sort((a, b) => a - b)
        .join("-"),
    );
    expect(new Set(pairs).size).toBe(PROBLEMS_PER_CODE);
  });

  it("a level beyond the work budget is refused as too complex, not accepted", () => {
    const family = HOSTILE_FAMILIES.find((f) => f.name === "thin parallel diagonal strips")!;
    const input = JSON.parse(levelText(family.build(2000)));
    expect(validateLevel(input).problems).toEqual([]);
    const result = validateLevel(input, { workBudget: 10_000 });
    expect(result.document).toBeUndefined();
    expect(result.problems.map((p) => p.code)).toEqual(["too-complex"]);
    expect(result.problems[0].message).toMatch(/^This level is too complex to check: .*; split it into several smaller levels\.$/);
  });
});
