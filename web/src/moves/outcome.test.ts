// What a re-simulation says about a move: strikes from per-tick contacts, and the
// keys the real core's simulation misses.
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { CharacterPart, simulateMove, type MoveHit } from "../core/moves";
import { packMove } from "../level/packMove";
import { flagKeys, strikes } from "./outcome";
import type { Move, MovePointTrackName } from "../level/types";
import { blockMove, slashMove } from "./presets";

/** The move with one key of a track moved to `at` (pelvis frame, m). */
function withKey(move: Move, track: MovePointTrackName, index: number, at: [number, number, number]): Move {
  return { ...move, tracks: { ...move.tracks, [track]: move.tracks[track].map((k, i) => (i === index ? { ...k, at } : k)) } };
}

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

  it("a key past the wrist's limit says so; a key the arm is too weak for asks for strength", async () => {
    const core = await loadCoreNode();
    // The block's raised key with the blade hanging straight down from a grip ahead of
    // the chest: the hand would have to bend back past the wrist's cone.
    const down = withKey(withKey(blockMove(), "rightHand", 1, [0.4, -0.25, 0.35]), "swordTip", 1, [0.4, -0.25, -0.55]);
    const limit = flagKeys(down, simulateMove(core, packMove(down), 72)).find((f) => f.track === "swordTip" && f.key === 1);
    expect(limit?.message).toMatch(
      /^Sword tip key at 0\.30 s: missed by \d+ cm: past the right wrist's limit by \d+°.*, a pose no strength reaches\. Move the target, or change where the elbow goes/,
    );
    expect(limit?.message).not.toMatch(/full strength/);
    // The sample block played by a figure a tenth as strong: in reach, within every
    // limit, but the joints cannot carry the sword up in time.
    const weak = { ...blockMove(), character: { strength: 0.1 } };
    const slow = flagKeys(weak, simulateMove(core, packMove(weak), 72));
    expect(slow.length).toBeGreaterThan(0);
    for (const flag of slow) {
      expect(flag.message).toMatch(/was at full strength for \d+% of the way there\. Give the key more time \(drag it later\) or the move more strength\.$/);
      expect(flag.message).not.toMatch(/limit/);
    }
  });
});
