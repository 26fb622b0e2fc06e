// The move library in a level document: a good library reads back as written,
// and every bad field is named by its JSON path with what to do.
import { describe, expect, it } from "vitest";
import { validateLevel } from "./validate";
import { createEmptyLevel } from "./create";
import { blockMove, slashMove, thrustMove } from "../moves/presets";

function problemsOf(moves: unknown[]) {
  const result = validateLevel({ ...createEmptyLevel("duel"), moves });
  return result.problems.filter((p) => p.path.startsWith("$.moves")).map((p) => `${p.code} ${p.path}: ${p.message}`);
}

describe("the move library", () => {
  it("reads a library back as written", () => {
    const moves = [slashMove(), thrustMove(), blockMove()];
    const result = validateLevel({ ...createEmptyLevel("duel"), moves });
    expect(result.problems).toEqual([]);
    expect(result.document?.moves).toEqual(moves);
  });

  it("names each bad field by its path", () => {
    const slash = slashMove();
    const problems = problemsOf([
      { ...slash, duration: 0 },
      { ...slash, name: "thrust", character: { height: 9, twoHanded: "yes" } },
      {
        ...slash,
        name: "cut",
        tracks: {
          ...slash.tracks,
          swordTip: [
            { t: 0.5, at: [1, 0, 0.5] },
            { t: 0.5, at: [1, 0, 0.6] },
          ],
        },
      },
      { ...slash, name: "far", tracks: { ...slash.tracks, rightHand: [{ t: 0, at: [7, 0, 0] }], elbow: [] } },
      { ...slash, name: "thrust", tracks: { ...slash.tracks, strength: [{ t: 0, value: 11, ease: "bounce" }] } },
    ]);
    const paths = problems.map((p) => p.split(":")[0]);
    expect(paths).toContain("out-of-range $.moves[0].duration");
    expect(paths).toContain("out-of-range $.moves[1].character.height");
    expect(paths).toContain("wrong-type $.moves[1].character.twoHanded");
    expect(paths).toContain("move-key-order $.moves[2].tracks.swordTip[1].t");
    expect(paths).toContain("out-of-range $.moves[3].tracks.rightHand[0].at[0]");
    expect(paths).toContain("out-of-range $.moves[3].tracks.elbow");
    expect(paths).toContain("duplicate-move-name $.moves[4].name");
    expect(paths).toContain("out-of-range $.moves[4].tracks.strength[0].value");
    expect(paths).toContain("out-of-range $.moves[4].tracks.strength[0].ease");
    // A key past the move's end says so with the duration.
    const late = problemsOf([{ ...slash, tracks: { ...slash.tracks, rightHand: [{ t: 2, at: [0.3, 0, 0.3] }] } }]);
    expect(late.join("\n")).toMatch(/rightHand\[0\]\.t: Move "slash_lr"'s right hand key 0's "t" is 2, outside 0\.\.1\.5/);
  });

  it("a level holds at most 64 moves, each named in at most 64 bytes (the core's library)", () => {
    const many = Array.from({ length: 65 }, (_, i) => ({ ...slashMove(), name: `slash${i}` }));
    expect(problemsOf(many).some((p) => p.startsWith("out-of-range $.moves: The level has 65 moves"))).toBe(true);
    expect(problemsOf(many.slice(0, 64))).toEqual([]);
    expect(problemsOf([{ ...slashMove(), name: "x".repeat(65) }]).some((p) => p.includes("longer than 64 bytes"))).toBe(true);
  });
});
