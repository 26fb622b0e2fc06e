// The move library's chaining ops: a move starts after another, a rename keeps the
// chain, a delete ends it, and a chain that would loop or run too long is refused.
import { describe, expect, it } from "vitest";
import { createEmptyLevel } from "../../level/create";
import { validateLevel } from "../../level/validate";
import { moveLead } from "../../level/validate-moves";
import { MOVE_LIMITS, type LevelDocument } from "../../level/types";
import { guardMove, slashMove, thrustMove } from "../../moves/presets";
import { deleteMove, renameMove, setMoveAfter } from "./moves";

function library(...names: string[]): LevelDocument {
  return { ...createEmptyLevel("chain"), moves: names.map((n) => guardMove(n)) };
}

function ok(result: ReturnType<typeof setMoveAfter>): LevelDocument {
  if (!result.ok) throw new Error(result.message);
  expect(validateLevel(result.doc).problems).toEqual([]);
  return result.doc;
}

describe("chaining moves", () => {
  it("a move starts after another; its lead is the chain, oldest first", () => {
    let doc = library("guard", "slash", "recover");
    doc = ok(setMoveAfter(doc, 1, "guard"));
    doc = ok(setMoveAfter(doc, 2, "slash"));
    expect(doc.moves.map((m) => m.after)).toEqual([undefined, "guard", "slash"]);
    expect(moveLead(doc.moves, doc.moves[2]).map((m) => m.name)).toEqual(["guard", "slash"]);
    expect(moveLead(doc.moves, doc.moves[0])).toEqual([]);
    // Back to its own first pose.
    doc = ok(setMoveAfter(doc, 2, undefined));
    expect("after" in doc.moves[2]).toBe(false);
  });

  it("refuses itself, an unknown move, a loop and a chain longer than the core plays", () => {
    let doc = library("a", "b", "c");
    doc = ok(setMoveAfter(doc, 1, "a"));
    doc = ok(setMoveAfter(doc, 2, "b"));
    const refused = (r: ReturnType<typeof setMoveAfter>) => (r.ok ? "" : r.message);
    expect(refused(setMoveAfter(doc, 0, "a"))).toContain("itself");
    expect(refused(setMoveAfter(doc, 0, "zz"))).toContain('no move "zz"');
    expect(refused(setMoveAfter(doc, 0, "c"))).toContain("a chain must have a first move");
    let long = library(...Array.from({ length: MOVE_LIMITS.maxLead + 2 }, (_, i) => `m${i}`));
    for (let i = 1; i <= MOVE_LIMITS.maxLead; i++) long = ok(setMoveAfter(long, i, `m${i - 1}`));
    expect(refused(setMoveAfter(long, MOVE_LIMITS.maxLead + 1, `m${MOVE_LIMITS.maxLead}`))).toContain(`At most ${MOVE_LIMITS.maxLead}`);
  });

  it("a rename keeps the chain; a delete starts the moves after it from their own first pose", () => {
    let doc = library("guard", "slash");
    doc = ok(setMoveAfter(doc, 1, "guard"));
    const renamed = renameMove(doc, 0, "stance");
    if (!renamed.ok) throw new Error(renamed.message);
    expect(renamed.doc.moves[1].after).toBe("stance");
    const deleted = deleteMove(renamed.doc, 0);
    if (!deleted.ok) throw new Error(deleted.message);
    expect(deleted.doc.moves.map((m) => m.name)).toEqual(["slash"]);
    expect("after" in deleted.doc.moves[0]).toBe(false);
    expect(validateLevel(deleted.doc).problems).toEqual([]);
  });

  it("the validator names a bad chain by its path", () => {
    const moves = [
      { ...slashMove(), after: "lunge" },
      { ...thrustMove(), after: "thrust" },
      { ...guardMove("x"), after: "y" },
      { ...guardMove("y"), after: "x" },
    ];
    const problems = validateLevel({ ...createEmptyLevel("chain"), moves }).problems.map((p) => [p.code, p.path]);
    expect(problems).toEqual([
      ["dangling-index", "$.moves[0].after"],
      ["dangling-index", "$.moves[1].after"],
      ["move-chain", "$.moves[2].after"],
      ["move-chain", "$.moves[3].after"],
    ]);
  });
});
