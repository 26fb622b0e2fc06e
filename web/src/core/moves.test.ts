// Moves through the wasm core: the document's bounds are the core's, a packed
// move plays as its keys say, and hostile words never trap the core.
import { describe, expect, it } from "vitest";
import { MOVE_CHARACTER_FIELDS, MOVE_EASES, MOVE_LIMITS, type Move } from "../level/types";
import { MOVE_TRACKS } from "../level/validate-moves";
import { MOVE_FORMAT, MOVE_HEADER_WORDS, MOVE_KEY_WORDS, packMove } from "../level/packMove";
import { slashMove, thrustMove } from "../moves/presets";
import { CharacterDefDefaults, Ease, MoveError, MoveKeyWord, MoveLimits, MoveTrack, MoveWord } from "./abi.generated";
import { CharacterPart, MOVE_FRAME_STRIDE, MoveFrameField, MoveWordsError, moveShapes, simulateMove } from "./moves";
import { loadCoreNode } from "./node";
import { random } from "../../../tests/support/randomPoints";

const distance = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe("moves in the core", () => {
  it("the document's move layout, limits and character defaults are the core's", () => {
    expect([MOVE_FORMAT, MOVE_HEADER_WORDS, MOVE_KEY_WORDS]).toEqual([MoveLimits.format, MoveWord.HeaderWords, MoveKeyWord.Words]);
    expect(MOVE_LIMITS).toEqual({
      maxKeys: MoveLimits.maxKeys,
      maxDuration: MoveLimits.maxDuration,
      maxReach: MoveLimits.maxReach,
      maxStrength: MoveLimits.maxStrength,
      maxLead: MoveLimits.maxLead,
    });
    expect(MOVE_TRACKS.map((t) => t.key)).toEqual(["rightHand", "leftHand", "swordTip", "strength"]);
    expect([MoveTrack.RightHand, MoveTrack.LeftHand, MoveTrack.SwordTip, MoveTrack.Strength]).toEqual([0, 1, 2, 3]);
    expect(MOVE_EASES.map((_, i) => i)).toEqual([Ease.Linear, Ease.In, Ease.Out, Ease.InOut, Ease.Hold]);
    for (const [key, f] of Object.entries(MOVE_CHARACTER_FIELDS)) expect(f.default, key).toBe(CharacterDefDefaults[key as keyof typeof CharacterDefDefaults]);
  });

  it("the core accepts each character field at its bounds and refuses it just past them, naming the word", async () => {
    const core = await loadCoreNode();
    const words = packMove(slashMove());
    const word = {
      height: MoveWord.Height,
      mass: MoveWord.Mass,
      strength: MoveWord.Strength,
      swordMass: MoveWord.SwordMass,
      swordLength: MoveWord.SwordLength,
    };
    for (const [key, f] of Object.entries(MOVE_CHARACTER_FIELDS)) {
      const at = word[key as keyof typeof word];
      for (const value of [f.min, f.max]) {
        const w = words.slice();
        w[at] = value;
        expect(() => simulateMove(core, w, 1), `${key} = ${value}`).not.toThrow();
      }
      for (const value of [f.min - 1e-6, f.max + 1e-6, NaN]) {
        const w = words.slice();
        w[at] = value;
        const error = (() => {
          try {
            simulateMove(core, w, 1);
          } catch (e) {
            return e;
          }
        })();
        expect(error, `${key} = ${value}`).toBeInstanceOf(MoveWordsError);
        expect((error as MoveWordsError).code).toBe(MoveError.BadValue);
        expect((error as MoveWordsError).word).toBe(at);
      }
    }
  });

  it("a packed slash passes near its tip keys in the simulation, and replays to the same hash", async () => {
    const core = await loadCoreNode();
    const move = slashMove();
    const words = packMove(move);
    const sim = simulateMove(core, words, 90);
    expect(sim.ticks).toBe(90);
    expect(sim.frames.length).toBe(91 * MOVE_FRAME_STRIDE);
    for (const key of move.tracks.swordTip.slice(1, 3)) {
      let closest = Infinity;
      for (let f = Math.round((key.t - 0.2) * 60); f <= Math.round((key.t + 0.2) * 60); f++) {
        const frame = sim.frames.subarray(f * MOVE_FRAME_STRIDE);
        closest = Math.min(closest, distance(frame.subarray(MoveFrameField.Tip), frame.subarray(MoveFrameField.Targets + 4 * MoveTrack.SwordTip)));
      }
      expect(closest, `tip key at ${key.t} s`).toBeLessThan(0.2);
    }
    expect(simulateMove(core, words, 90).hash).toBe(sim.hash);
    const shapes = moveShapes(core, words);
    expect(shapes.length).toBe(17);
    expect(shapes.every((s) => s.radius > 0 || s.halfExtents.every((h) => h > 0))).toBe(true);
  });

  it("an opponent in reach is hit; the hit names the tick and the part", async () => {
    const core = await loadCoreNode();
    const sim = simulateMove(core, packMove(slashMove()), 90, 1.3);
    const onOpponent = sim.hits.filter((h) => h.attacker === 0 && h.victim === 1);
    expect(onOpponent.length).toBeGreaterThan(0);
    for (const h of onOpponent) {
      expect(h.impulse).toBeGreaterThan(0);
      expect(h.tick).toBeGreaterThanOrEqual(0);
      expect(h.tick).toBeLessThan(90);
    }
  });

  it("mangled words are refused or simulated, never trapping the core", async () => {
    const core = await loadCoreNode();
    const base = packMove(slashMove());
    const next = random(12);
    const specials = [NaN, Infinity, -Infinity, -1, 0, 1e300, 2048, 7];
    for (let round = 0; round < 300; round++) {
      const w = base.slice(0, next() < 0.1 ? Math.floor(next() * base.length) : base.length);
      for (let k = 0; k < 3; k++) w[Math.floor(next() * w.length)] = specials[Math.floor(next() * specials.length)];
      try {
        const sim = simulateMove(core, w, 30);
        expect(sim.frames.every((v) => Number.isFinite(v))).toBe(true);
      } catch (e) {
        expect(e).toBeInstanceOf(MoveWordsError);
      }
    }
    // The core still simulates a good move after them.
    expect(simulateMove(core, base, 10).ticks).toBe(10);
  });

  it("a move of the most keys plays", async () => {
    const core = await loadCoreNode();
    const keys = Array.from({ length: MOVE_LIMITS.maxKeys }, (_, i) => ({
      t: (i * 10) / MOVE_LIMITS.maxKeys,
      at: [0.35, -0.25 + 0.1 * Math.sin(i), 0.25] as [number, number, number],
    }));
    const move: Move = { ...slashMove(), duration: 10, tracks: { rightHand: keys, leftHand: [], swordTip: [], strength: [] } };
    expect(simulateMove(core, packMove(move), 60).ticks).toBe(60);
  });

  it("the intent (the pose the drives ask for) leads the simulated body toward the targets", async () => {
    const core = await loadCoreNode();
    const words = packMove(slashMove());
    const sim = simulateMove(core, words, 90, 0);
    const sword = moveShapes(core, words)[CharacterPart.Sword];
    // The sword capsule's far end (its local z) in a pose record at `at`.
    const tipOf = (f: Float32Array, at: number) => {
      const o = at + 7 * CharacterPart.Sword;
      const [x, y, z, w] = [f[o + 3], f[o + 4], f[o + 5], f[o + 6]];
      const v = [sword.offset[0], sword.offset[1], sword.offset[2] + sword.halfLength];
      const c = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
      return [
        f[o] + v[0] + 2 * (w * c[0] + y * c[2] - z * c[1]),
        f[o + 1] + v[1] + 2 * (w * c[1] + z * c[0] - x * c[2]),
        f[o + 2] + v[2] + 2 * (w * c[2] + x * c[1] - y * c[0]),
      ];
    };
    let intentMiss = 0,
      simulatedMiss = 0,
      worstIntent = 0;
    for (let tick = 0; tick <= sim.ticks; tick++) {
      const f = sim.frames.subarray(tick * MOVE_FRAME_STRIDE, (tick + 1) * MOVE_FRAME_STRIDE);
      const target = f.subarray(MoveFrameField.Targets + 4 * MoveTrack.SwordTip);
      const intent = distance(tipOf(f, MoveFrameField.Intent), target);
      intentMiss += intent;
      worstIntent = Math.max(worstIntent, intent);
      simulatedMiss += distance(f.subarray(MoveFrameField.Tip), target);
      if (tick === 0) {
        // Settled in the first pose: the body is where its drives want it, to a few cm of sag.
        for (let part = 0; part < CharacterPart.Count; part++)
          expect(distance(f.subarray(MoveFrameField.Intent + 7 * part), f.subarray(MoveFrameField.Bodies + 7 * part))).toBeLessThan(0.05);
      }
    }
    expect(worstIntent).toBeLessThan(0.2);
    expect(intentMiss).toBeLessThan(0.6 * simulatedMiss);
  });

  it("a move after another starts from that move's end pose; without `after` it is unchanged", async () => {
    const core = await loadCoreNode();
    const slash = packMove(slashMove());
    const thrust = packMove(thrustMove());
    const first = simulateMove(core, slash, 90, 0);
    const alone = simulateMove(core, thrust, 60, 0);
    const chained = simulateMove(core, thrust, 60, 0, [slash]);
    // Frame 0 of the chained move is the slash's last frame, body for body.
    const end = first.frames.subarray(first.ticks * MOVE_FRAME_STRIDE + MoveFrameField.Bodies, first.ticks * MOVE_FRAME_STRIDE + MoveFrameField.Opponent);
    expect(Array.from(chained.frames.subarray(MoveFrameField.Bodies, MoveFrameField.Opponent))).toEqual(Array.from(end));
    expect(chained.hash).not.toBe(alone.hash);
    expect(simulateMove(core, thrust, 60, 0, []).hash).toBe(alone.hash);
    // A bad lead move is named by its word in the whole buffer.
    const bad = slash.slice();
    bad[MoveWord.Duration] = -1;
    expect(() => simulateMove(core, thrust, 60, 0, [bad])).toThrow(new MoveWordsError(MoveError.BadValue, MoveWord.Duration));
    const badSecond = thrust.slice();
    badSecond[MoveWord.Duration] = -1;
    expect(() => simulateMove(core, badSecond, 60, 0, [slash])).toThrow(new MoveWordsError(MoveError.BadValue, slash.length + MoveWord.Duration));
  });
});
