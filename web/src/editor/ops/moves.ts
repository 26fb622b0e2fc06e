// The move library (docs/moves.md): add, delete and rename moves, change a
// move's duration, and add, change, retime and delete keys. Every op returns a
// document the validator accepts or refuses with a sentence, so the timeline
// never writes a move the core would refuse.

import { MOVE_LIMITS, type LevelDocument, type Move, type MoveEase, type MovePointKey, type MoveStrengthKey, type MoveTrackName } from "../../level/types";
import { guardMove } from "../../moves/presets";
import { refuse, success, type OpResult } from "../result";

const NAME = /^[A-Za-z_][A-Za-z0-9_.-]*$/;
/** Keys closer in time than this are one key (a tick is 1/60 s). */
export const KEY_TIME_EPSILON = 1 / 240;

/** Where a key is: the move, the track and the key's index on it. */
export interface KeyRef {
  move: number;
  track: MoveTrackName;
  key: number;
}

/** A key's new fields; `at` for point tracks, `value` for strength. */
export interface KeyPatch {
  t?: number;
  at?: [number, number, number];
  value?: number;
  ease?: MoveEase;
}

type AnyKey = MovePointKey | MoveStrengthKey;

/** Why `name` cannot name a move of `doc` (`except`: the move being renamed), or null. */
export function moveNameProblem(doc: LevelDocument, name: string, except = -1): string | null {
  if (!NAME.test(name)) return `"${name}" is not a move name: use letters, digits, "_", "-" or ".", starting with a letter (e.g. slash_lr).`;
  if (doc.moves.some((m, i) => m.name === name && i !== except)) return `There is already a move named "${name}"; give every move its own name.`;
  return null;
}

/** A name like "move2" that no move of `doc` has. */
export function freshMoveName(doc: LevelDocument, base = "move"): string {
  const names = new Set(doc.moves.map((m) => m.name));
  if (!names.has(base)) return base;
  for (let n = 2; ; n++) if (!names.has(`${base}${n}`)) return `${base}${n}`;
}

function withMove(doc: LevelDocument, index: number, change: (move: Move) => Move | string): OpResult {
  const move = doc.moves[index];
  if (!move) return refuse(`The level has no move ${index}.`);
  const next = change(move);
  if (typeof next === "string") return refuse(next);
  return success({ ...doc, moves: doc.moves.map((m, i) => (i === index ? next : m)) });
}

/** Adds `move` (a guard held for 1.5 s when absent) at the end of the library. */
export function addMove(doc: LevelDocument, name: string, move?: Move): OpResult {
  const problem = moveNameProblem(doc, name);
  if (problem) return refuse(problem);
  return success({ ...doc, moves: [...doc.moves, { ...(move ?? guardMove(name)), name }] });
}

/** Deletes a move; moves that started after it start from their own first pose again. */
export function deleteMove(doc: LevelDocument, index: number): OpResult {
  const gone = doc.moves[index];
  if (!gone) return refuse(`The level has no move ${index}.`);
  const moves = doc.moves.filter((_, i) => i !== index).map((m) => (m.after === gone.name ? withoutAfter(m) : m));
  return success({ ...doc, moves });
}

/** Renames a move; moves that start after it follow the new name. */
export function renameMove(doc: LevelDocument, index: number, name: string): OpResult {
  const problem = moveNameProblem(doc, name, index);
  if (problem) return refuse(problem);
  const old = doc.moves[index]?.name;
  const renamed = withMove(doc, index, (m) => (m.name === name ? `The move is already named "${name}".` : { ...m, name }));
  if (!renamed.ok) return renamed;
  return success({ ...renamed.doc, moves: renamed.doc.moves.map((m) => (m.after === old && m.name !== name ? { ...m, after: name } : m)) });
}

function withoutAfter(move: Move): Move {
  const next = { ...move };
  delete next.after;
  return next;
}

/**
 * Makes move `index` start after move `after` (its simulation starts from that move's end
 * pose), or from its own first pose (undefined). Refused for an unknown move, itself, a
 * chain that would come back to it, or one longer than MOVE_LIMITS.maxLead.
 */
export function setMoveAfter(doc: LevelDocument, index: number, after: string | undefined): OpResult {
  return withMove(doc, index, (m) => {
    if (after === undefined) return m.after === undefined ? "The move already starts from its own first pose." : withoutAfter(m);
    if (after === m.name) return "A move cannot start after itself.";
    const byName = new Map(doc.moves.map((move) => [move.name, move]));
    if (!byName.has(after)) return `The level has no move "${after}" to start after.`;
    let lead = 0;
    for (let at = byName.get(after); at; at = at.after === undefined ? undefined : byName.get(at.after)) {
      if (at.name === m.name) return `"${after}" already comes after "${m.name}" (directly or through others): a chain must have a first move.`;
      if (++lead > MOVE_LIMITS.maxLead) return `At most ${MOVE_LIMITS.maxLead} moves may come before a move.`;
    }
    return { ...m, after };
  });
}

/** A new duration; refused when it would leave keys past the end (delete or move them first). */
export function setMoveDuration(doc: LevelDocument, index: number, duration: number): OpResult {
  if (!(Number.isFinite(duration) && duration > 0 && duration <= MOVE_LIMITS.maxDuration))
    return refuse(`A move lasts more than 0 and at most ${MOVE_LIMITS.maxDuration} s, not ${duration}.`);
  return withMove(doc, index, (m) => {
    const last = Math.max(0, ...Object.values(m.tracks).flatMap((keys: AnyKey[]) => keys.map((k) => k.t)));
    if (last > duration) return `A key is at ${last.toFixed(2)} s, after ${duration} s; move or delete it first.`;
    return { ...m, duration };
  });
}

function sortedKeys<K extends AnyKey>(keys: K[]): K[] {
  return [...keys].sort((a, b) => a.t - b.t);
}

function checkTime(move: Move, t: number): string | null {
  if (!(Number.isFinite(t) && t >= 0 && t <= move.duration)) return `A key's time is from 0 to the move's ${move.duration} s, not ${t}.`;
  return null;
}

function checkPoint(at: readonly number[]): string | null {
  const far = at.findIndex((v) => !Number.isFinite(v) || Math.abs(v) > MOVE_LIMITS.maxReach);
  return far >= 0 ? `A target is within ${MOVE_LIMITS.maxReach} m of the pelvis on each axis; ${"xyz"[far]} = ${at[far]} is not.` : null;
}

function checkValue(value: number): string | null {
  return Number.isFinite(value) && value >= 0 && value <= MOVE_LIMITS.maxStrength ? null : `Strength is from 0 to ${MOVE_LIMITS.maxStrength}, not ${value}.`;
}

function countKeys(move: Move): number {
  return Object.values(move.tracks).reduce((n, keys: AnyKey[]) => n + keys.length, 0);
}

/** Adds a key (replacing one at the same time on that track). */
export function addKey(doc: LevelDocument, moveIndex: number, track: MoveTrackName, key: KeyPatch & { t: number }): OpResult {
  return withMove(doc, moveIndex, (m) => {
    const problem = checkTime(m, key.t) ?? (track === "strength" ? checkValue(key.value ?? 1) : checkPoint(key.at ?? [0, 0, 0]));
    if (problem) return problem;
    const keys: AnyKey[] = m.tracks[track].filter((k: AnyKey) => Math.abs(k.t - key.t) >= KEY_TIME_EPSILON);
    if (keys.length === m.tracks[track].length && countKeys(m) >= MOVE_LIMITS.maxKeys)
      return `A move holds at most ${MOVE_LIMITS.maxKeys} keys; delete some first.`;
    const made: AnyKey = track === "strength" ? { t: key.t, value: key.value ?? 1 } : { t: key.t, at: key.at ?? [0, 0, 0] };
    if (key.ease) made.ease = key.ease;
    return { ...m, tracks: { ...m.tracks, [track]: sortedKeys([...keys, made]) } };
  });
}

/** Changes a key; a new time must not land on another key of its track. */
export function setKey(doc: LevelDocument, ref: KeyRef, patch: KeyPatch): OpResult {
  return withMove(doc, ref.move, (m) => {
    const keys: AnyKey[] = m.tracks[ref.track];
    const old = keys[ref.key];
    if (!old) return `The move "${m.name}" has no ${ref.track} key ${ref.key}.`;
    const next: AnyKey = { ...old };
    if (patch.t !== undefined) {
      const problem = checkTime(m, patch.t);
      if (problem) return problem;
      if (keys.some((k, i) => i !== ref.key && Math.abs(k.t - patch.t!) < KEY_TIME_EPSILON)) return `Another key of this track is at ${patch.t.toFixed(2)} s.`;
      next.t = patch.t;
    }
    if (patch.at !== undefined) {
      if (!("at" in next)) return "A strength key has a value, not a point.";
      const problem = checkPoint(patch.at);
      if (problem) return problem;
      next.at = [...patch.at];
    }
    if (patch.value !== undefined) {
      if (!("value" in next)) return "A point key has a point, not a value.";
      const problem = checkValue(patch.value);
      if (problem) return problem;
      next.value = patch.value;
    }
    if (patch.ease !== undefined) next.ease = patch.ease;
    return { ...m, tracks: { ...m.tracks, [ref.track]: sortedKeys(keys.map((k, i) => (i === ref.key ? next : k))) } };
  });
}

/**
 * Shifts the keys of `refs` (all of one move) by `dt` seconds; with `ripple`,
 * every later key of the move's tracks moves with them. Refused when a key
 * would leave the move or land on another.
 */
export function shiftKeys(doc: LevelDocument, refs: readonly KeyRef[], dt: number, ripple = false): OpResult {
  if (refs.length === 0) return refuse("No keys are selected.");
  const moveIndex = refs[0].move;
  return withMove(doc, moveIndex, (m) => {
    const earliest = Math.min(...refs.map((r) => m.tracks[r.track][r.key]?.t ?? Infinity));
    if (!Number.isFinite(earliest)) return "A selected key is not in the move.";
    const chosen = (track: MoveTrackName, i: number, k: AnyKey) => refs.some((r) => r.track === track && r.key === i) || (ripple && k.t > earliest);
    const tracks = { ...m.tracks };
    for (const track of Object.keys(tracks) as MoveTrackName[]) {
      const keys: AnyKey[] = tracks[track].map((k: AnyKey, i: number) => (chosen(track, i, k) ? { ...k, t: Math.round((k.t + dt) * 1e6) / 1e6 } : k));
      for (const k of keys) {
        const problem = checkTime(m, k.t);
        if (problem) return `Not moved: a key would be at ${k.t.toFixed(2)} s, outside the move's 0–${m.duration} s.`;
      }
      const sorted = sortedKeys(keys);
      for (let i = 1; i < sorted.length; i++)
        if (sorted[i].t - sorted[i - 1].t < KEY_TIME_EPSILON) return `Not moved: two ${track} keys would be at ${sorted[i].t.toFixed(2)} s.`;
      (tracks as Record<MoveTrackName, AnyKey[]>)[track] = sorted;
    }
    return { ...m, tracks };
  });
}

export function deleteKeys(doc: LevelDocument, refs: readonly KeyRef[]): OpResult {
  if (refs.length === 0) return refuse("No keys are selected.");
  return withMove(doc, refs[0].move, (m) => {
    const tracks = { ...m.tracks };
    for (const track of Object.keys(tracks) as MoveTrackName[]) {
      (tracks as Record<MoveTrackName, AnyKey[]>)[track] = tracks[track].filter((_: AnyKey, i: number) => !refs.some((r) => r.track === track && r.key === i));
    }
    return { ...m, tracks };
  });
}
