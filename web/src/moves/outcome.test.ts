// What a re-simulation says about a move: strikes from per-tick contacts, and the
// keys the real core's simulation misses.
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { CharacterPart, simulateMove, type MoveHit } from "../core/moves";
import { packMove } from "../level/packMove";
import { flagKeys, strikes } from "./outcome";
import { slashMove } from "./presets";

const hit = (tick: number, attacker: number, victim: number, part: number = CharacterPart.Chest): MoveHit => ({
  tick,
  attacker,
  victim,
  part,
  point: [0, 0, 1],
  relativeSpeed: 3,
  impulse: tick,
});

describe("move outcomes", () => {
  it("contacts on consecutive ticks are one strike; a gap or another pair starts another", () => {
    const s = strikes([hit(1, 0, 1), hit(2, 0, 1), hit(2, 1, 0, CharacterPart.Sword), hit(3, 0, 1), hit(7, 0, 1)]);
    expect(s.map((x) => [x.attacker, x.victim, x.from, x.to, x.blocked])).toEqual([
      [0, 1, 2, 4, false],
      [1, 0, 3, 3, true],
      [0, 1, 8, 8, false],
    ]);
    expect(s[0].impulse).toBe(3);
  });

  it("a key moved out of reach is flagged with the reason; the sample's keys are met", async () => {
    const core = await loadCoreNode();
    const move = slashMove();
    const met = flagKeys(move, simulateMove(core, packMove(move), 90));
    expect(met).toEqual([]);
    const far = {
      ...move,
      tracks: { ...move.tracks, rightHand: move.tracks.rightHand.map((k, i) => (i === 1 ? { ...k, at: [1.6, 0.05, 0.35] as [number, number, number] } : k)) },
    };
    const flags = flagKeys(far, simulateMove(core, packMove(far), 90));
    expect(flags.map((f) => [f.track, f.key])).toContainEqual(["rightHand", 1]);
    expect(flags.find((f) => f.track === "rightHand" && f.key === 1)!.message).toMatch(/^Right hand key at 0\.40 s: missed by \d+ cm/);
    // Against the dummy the blade is stopped in it, and the flag says so.
    const stopped = flagKeys(move, simulateMove(core, packMove(move), 90, 1.3)).find((f) => f.track === "swordTip" && f.key === 3);
    expect(stopped?.message).toMatch(/^Sword tip key at 0\.90 s: missed by \d+ cm: the sword hit the opponent at 0\.\d\d s and was stopped there\.$/);
  });
});
