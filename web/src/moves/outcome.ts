// What a move did, read from its re-simulation (core/moves.ts): each point key
// met or missed, and why a missed one was missed, in a sentence the timeline
// shows beside the key.

import type { Move, MovePointTrackName } from "../level/types";
import { CharacterJoint, CharacterPart, MOVE_FRAME_STRIDE, MoveFrameField, type MoveHit, type MoveSimulation } from "../core/moves";

/** A key whose target the simulated body did not reach. */
export interface KeyFlag {
  track: MovePointTrackName;
  key: number;
  /** The closest the hand or tip came to the target near the key's time, m. */
  miss: number;
  message: string;
}

/** A key counts as met when the body passes within this of its target, m. */
export const MET_DISTANCE = 0.2;
/** Around a key's time the closest approach is looked for, s. */
const WINDOW = 0.15;
/** A joint at this share of its budget or more is at full strength. */
const SATURATED = 0.95;
/** An intended pose this far past a joint's limit or more (rad) is why a key is missed: no strength gets the joint there. */
const PAST_LIMIT = 0.1;

const TRACK_INDEX: Record<MovePointTrackName, number> = { rightHand: 0, leftHand: 1, swordTip: 2 };
const TRACK_LABEL: Record<MovePointTrackName, string> = { rightHand: "Right hand", leftHand: "Left hand", swordTip: "Sword tip" };
/** The joints that carry each track's point, shoulder first. */
const TRACK_JOINTS: Record<MovePointTrackName, { joint: number; name: string }[]> = {
  rightHand: [
    { joint: CharacterJoint.ShoulderR, name: "right shoulder" },
    { joint: CharacterJoint.ElbowR, name: "right elbow" },
  ],
  leftHand: [
    { joint: CharacterJoint.ShoulderL, name: "left shoulder" },
    { joint: CharacterJoint.ElbowL, name: "left elbow" },
  ],
  swordTip: [
    { joint: CharacterJoint.ShoulderR, name: "right shoulder" },
    { joint: CharacterJoint.ElbowR, name: "right elbow" },
    { joint: CharacterJoint.WristR, name: "right wrist" },
  ],
};

function frame(sim: MoveSimulation, tick: number): Float32Array {
  return sim.frames.subarray(tick * MOVE_FRAME_STRIDE, (tick + 1) * MOVE_FRAME_STRIDE);
}

/** Where the body's point of a track is in a frame (world, m). */
export function actualPoint(f: Float32Array, track: MovePointTrackName): [number, number, number] {
  const at = track === "swordTip" ? MoveFrameField.Tip : track === "rightHand" ? MoveFrameField.Grip : MoveFrameField.Bodies + 7 * CharacterPart.HandL;
  return [f[at], f[at + 1], f[at + 2]];
}

/** The track's target in a frame (world, m), or null when the track is off then. */
export function targetPoint(f: Float32Array, track: MovePointTrackName): [number, number, number] | null {
  const at = MoveFrameField.Targets + 4 * TRACK_INDEX[track];
  return f[at + 3] > 0 ? [f[at], f[at + 1], f[at + 2]] : null;
}

/** Every point key the simulation missed by more than MET_DISTANCE, with why. */
export function flagKeys(move: Move, sim: MoveSimulation): KeyFlag[] {
  const flags: KeyFlag[] = [];
  const last = sim.ticks;
  const struck = strikes(sim.hits);
  for (const track of ["rightHand", "leftHand", "swordTip"] as const) {
    if (track === "leftHand" && move.character.twoHanded) continue;
    move.tracks[track].forEach((key, index) => {
      const from = Math.max(0, Math.round((key.t - WINDOW) * 60));
      const to = Math.min(last, Math.round((key.t + WINDOW) * 60));
      let miss = Infinity;
      for (let tick = from; tick <= to; tick++) {
        const f = frame(sim, tick);
        const target = targetPoint(f, track);
        if (!target) continue;
        const actual = actualPoint(f, track);
        miss = Math.min(miss, Math.hypot(actual[0] - target[0], actual[1] - target[1], actual[2] - target[2]));
      }
      if (!Number.isFinite(miss) || miss <= MET_DISTANCE) return;
      flags.push({ track, key: index, miss, message: missReason(move, sim, struck, track, index, miss) });
    });
  }
  return flags;
}

function missReason(move: Move, sim: MoveSimulation, struck: readonly Strike[], track: MovePointTrackName, index: number, miss: number): string {
  const key = move.tracks[track][index];
  const start = index > 0 ? move.tracks[track][index - 1].t : 0;
  const head = `${TRACK_LABEL[track]} key at ${key.t.toFixed(2)} s: missed by ${(miss * 100).toFixed(0)} cm`;
  // The blade met the other character on the way: that, not the joints, stopped it.
  const keyTick = Math.round(key.t * 60);
  const stop = struck.find((s) => s.attacker === 0 && s.from <= keyTick && s.to >= Math.round(start * 60));
  if (stop) {
    const what = stop.blocked ? "was blocked by the opponent's sword" : "hit the opponent";
    return `${head}: the sword ${what} at ${(stop.from / 60).toFixed(2)} s and was stopped there.`;
  }
  // A joint asked to bend past its limit at the key: the drive presses it into its stop
  // (at full strength, too), so the advice is the pose, not time or strength.
  const past = pastLimit(sim, track, keyTick);
  if (past.length > 0) {
    const [worst, ...more] = past;
    const also = more.map((p) => ` and the ${p.name}'s by ${degrees(p.excess)}`).join("");
    return (
      `${head}: past the ${worst.name}'s limit by ${degrees(worst.excess)}${also}, a pose no strength reaches. ` +
      `Move the target, or change where the elbow goes (the hand's key) or the hand's orientation (the tip's key against the hand's) so the ${worst.name} bends less.`
    );
  }
  // The joint that spent the most of the segment before the key at full strength.
  let worst = { name: "", share: 0 };
  const from = Math.round(start * 60);
  const to = Math.max(from + 1, Math.min(sim.ticks, Math.round(key.t * 60)));
  for (const { joint, name } of TRACK_JOINTS[track]) {
    let saturated = 0;
    for (let tick = from; tick <= to; tick++) if (frame(sim, tick)[MoveFrameField.Effort + joint] >= SATURATED) saturated++;
    const share = saturated / (to - from + 1);
    if (share > worst.share) worst = { name, share };
  }
  if (worst.share >= 0.25) {
    return `${head}; the ${worst.name} was at full strength for ${Math.round(worst.share * 100)}% of the way there. Give the key more time (drag it later) or the move more strength.`;
  }
  return `${head} with strength to spare: the target is out of the arm's reach. Bring it closer to the body.`;
}

/** The track's joints whose intended pose at the key's tick (one either side) lies PAST_LIMIT or more past their limits, worst first. */
function pastLimit(sim: MoveSimulation, track: MovePointTrackName, keyTick: number): { name: string; excess: number }[] {
  const past: { name: string; excess: number }[] = [];
  for (const { joint, name } of TRACK_JOINTS[track]) {
    let excess = 0;
    for (let tick = Math.max(0, keyTick - 1); tick <= Math.min(sim.ticks, keyTick + 1); tick++) {
      excess = Math.max(excess, frame(sim, tick)[MoveFrameField.PastLimit + joint]);
    }
    if (excess >= PAST_LIMIT) past.push({ name, excess });
  }
  return past.sort((a, b) => b.excess - a.excess);
}

function degrees(radians: number): string {
  return `${Math.round((radians * 180) / Math.PI)}°`;
}

/** The fastest the sword tip moved, m/s, and when (s). */
export function fastestTip(sim: MoveSimulation): { speed: number; time: number } {
  let best = { speed: 0, time: 0 };
  for (let tick = 0; tick <= sim.ticks; tick++) {
    const speed = frame(sim, tick)[MoveFrameField.TipSpeed];
    if (speed > best.speed) best = { speed, time: tick / 60 };
  }
  return best;
}

/** One strike: the ticks in a row in which one character's sword touched another (the core reports every tick of contact). */
export interface Strike {
  attacker: number;
  victim: number;
  /** The first tick and the last, as frames show them (hit tick + 1). */
  from: number;
  to: number;
  /** Whether the sword met the victim's sword first (a block). */
  blocked: boolean;
  /** The largest impulse of a tick in it, N s. */
  impulse: number;
}

/** The hits grouped into strikes: a pair's contacts with no tick between them are one. */
export function strikes(hits: readonly MoveHit[]): Strike[] {
  const open = new Map<string, Strike>();
  const all: Strike[] = [];
  for (const hit of hits) {
    const key = `${hit.attacker}:${hit.victim}`;
    const tick = hit.tick + 1;
    const current = open.get(key);
    if (current && tick <= current.to + 1) {
      current.to = tick;
      current.impulse = Math.max(current.impulse, hit.impulse);
      continue;
    }
    const strike = { attacker: hit.attacker, victim: hit.victim, from: tick, to: tick, blocked: hit.part === CharacterPart.Sword, impulse: hit.impulse };
    open.set(key, strike);
    all.push(strike);
  }
  return all;
}
