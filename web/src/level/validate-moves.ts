// Validation of the move library (docs/moves.md): names, durations, the
// character's fields and every key of every track, each problem at its JSON
// path. The ranges are the core's own (wwMove_Read refuses anything else), so a
// validated move never fails in the core.

import { MOVE_CHARACTER_FIELDS, MOVE_EASES, MOVE_LIMITS, type Move, type MoveCharacter, type MoveEase, type MoveTracks } from "./types";
import { FieldReader, describe, readEach } from "./fields";
import { ProblemReport } from "./problems";

/** The tracks of a move, in the core's order, with how messages name them. */
export const MOVE_TRACKS: readonly { key: keyof MoveTracks; label: string }[] = [
  { key: "rightHand", label: "right hand" },
  { key: "leftHand", label: "left hand" },
  { key: "swordTip", label: "sword tip" },
  { key: "strength", label: "strength" },
];

/** A number in [min, max]; reported and undefined otherwise (also when missing and required). */
function rangedNumber(fields: FieldReader, key: string, min: number, max: number, unit: string, required: boolean): number | undefined {
  const value = fields.present(key, required, `a number from ${min} to ${max} (${unit})`);
  if (value === undefined) return undefined;
  if (typeof value !== "number" || !Number.isFinite(value)) {
    fields.report.add(
      "wrong-type",
      `${fields.path}.${key}`,
      `${fields.label}'s "${key}" is ${describe(value)}; it must be a number from ${min} to ${max} (${unit}).`,
    );
    return undefined;
  }
  if (value < min || value > max) {
    fields.report.add(
      "out-of-range",
      `${fields.path}.${key}`,
      `${fields.label}'s "${key}" is ${value}, outside ${min}..${max} (${unit}); bring it into that range.`,
    );
    return undefined;
  }
  return value;
}

function readCharacter(fields: FieldReader): MoveCharacter {
  const character: MoveCharacter = {};
  for (const [key, f] of Object.entries(MOVE_CHARACTER_FIELDS) as [
    keyof typeof MOVE_CHARACTER_FIELDS,
    (typeof MOVE_CHARACTER_FIELDS)[keyof typeof MOVE_CHARACTER_FIELDS],
  ][]) {
    const value = rangedNumber(fields, key, f.min, f.max, f.unit, false);
    if (value !== undefined) character[key] = value;
  }
  const twoHanded = fields.object.twoHanded;
  if (twoHanded !== undefined) {
    if (typeof twoHanded === "boolean") character.twoHanded = twoHanded;
    else fields.report.add("wrong-type", `${fields.path}.twoHanded`, `${fields.label}'s "twoHanded" is ${describe(twoHanded)}; it must be true or false.`);
  }
  return character;
}

function readEase(fields: FieldReader): MoveEase | undefined {
  const value = fields.object.ease;
  if (value === undefined) return undefined;
  if (typeof value === "string" && (MOVE_EASES as readonly string[]).includes(value)) return value as MoveEase;
  fields.report.add(
    "out-of-range",
    `${fields.path}.ease`,
    `${fields.label}'s "ease" is ${describe(value)}; use one of ${MOVE_EASES.map((e) => `"${e}"`).join(", ")}.`,
  );
  return undefined;
}

function readAt(fields: FieldReader): [number, number, number] | undefined {
  const at = fields.present("at", true, `a point [x, y, z] in metres (pelvis frame: x forward, y left, z up)`);
  if (at === undefined) return undefined;
  const reach = MOVE_LIMITS.maxReach;
  if (!Array.isArray(at) || at.length !== 3 || !at.every((v) => typeof v === "number" && Number.isFinite(v))) {
    fields.report.add("wrong-type", `${fields.path}.at`, `${fields.label}'s "at" is ${describe(at)}; it must be [x, y, z], three numbers in metres.`);
    return undefined;
  }
  const far = at.findIndex((v: number) => Math.abs(v) > reach);
  if (far >= 0) {
    fields.report.add(
      "out-of-range",
      `${fields.path}.at[${far}]`,
      `${fields.label}'s "at"[${far}] is ${at[far]} m, farther than ${reach} m from the pelvis; bring the key closer.`,
    );
    return undefined;
  }
  return [at[0], at[1], at[2]];
}

interface ReadKey<K> {
  t: number;
  value: K;
  ease: MoveEase | undefined;
}

/** A track's keys; `point` tracks have `at`, the strength track `value`. */
function readTrack<K>(
  items: unknown[],
  path: string,
  label: string,
  duration: number,
  report: ProblemReport,
  readValue: (fields: FieldReader) => K | undefined,
): ReadKey<K>[] {
  const keys = readEach<ReadKey<K> | undefined>(
    items,
    path,
    (i) => `${label} key ${i}`,
    report,
    (fields) => {
      const t = rangedNumber(fields, "t", 0, duration, "s from the move's start, within its duration", true);
      const value = readValue(fields);
      const ease = readEase(fields);
      return t === undefined || value === undefined ? undefined : { t, value, ease };
    },
  );
  for (let i = 1; i < keys.length; i++) {
    const a = keys[i - 1];
    const b = keys[i];
    if (a && b && !(b.t > a.t)) {
      report.add(
        "move-key-order",
        `${path}[${i}].t`,
        `${label} key ${i} is at ${b.t} s, not after key ${i - 1} at ${a.t} s; keys of a track go in time order, one per time.`,
      );
    }
  }
  return keys.filter((k): k is ReadKey<K> => k !== undefined);
}

function withEase<T extends object>(key: T, ease: MoveEase | undefined): T & { ease?: MoveEase } {
  return ease === undefined ? key : { ...key, ease };
}

function readMove(fields: FieldReader, names: Set<string>, index: number): Move {
  const name = fields.string("name", true) ?? "";
  if (fields.object.name !== undefined && name.trim() === "")
    fields.report.add("out-of-range", `${fields.path}.name`, `Move ${index}'s name is empty; give it a name scripts can call it by, e.g. "slash".`);
  if (names.has(name))
    fields.report.add(
      "duplicate-move-name",
      `${fields.path}.name`,
      `Move ${index}'s name ${JSON.stringify(name)} is already used by an earlier move; give every move its own name.`,
    );
  names.add(name);
  if (new TextEncoder().encode(name).length > MOVE_NAME_MAX_BYTES)
    fields.report.add(
      "out-of-range",
      `${fields.path}.name`,
      `Move ${index}'s name is longer than ${MOVE_NAME_MAX_BYTES} bytes; scripts play moves by name, so keep it short.`,
    );
  const label = name ? `Move "${name}"` : `Move ${index}`;
  const own = new FieldReader(fields.report, fields.object, fields.path, label);
  const tags = (own.array("tags", false) ?? []).filter((tag, i) => {
    if (typeof tag === "string") return true;
    own.report.add("wrong-type", `${own.path}.tags[${i}]`, `${label}'s tag ${i} is ${describe(tag)}; tags are strings.`);
    return false;
  }) as string[];
  const duration = rangedNumber(own, "duration", 0.001, MOVE_LIMITS.maxDuration, "s", true) ?? MOVE_LIMITS.maxDuration;
  const characterObject = own.record("character", false);
  const character = characterObject ? readCharacter(new FieldReader(own.report, characterObject, `${own.path}.character`, `${label}'s character`)) : {};
  const tracksObject = own.record("tracks", true) ?? {};
  const tracks: MoveTracks = { rightHand: [], leftHand: [], swordTip: [], strength: [] };
  const trackFields = new FieldReader(own.report, tracksObject, `${own.path}.tracks`, `${label}'s tracks`);
  for (const key of Object.keys(tracksObject)) {
    if (!MOVE_TRACKS.some((t) => t.key === key)) {
      own.report.add(
        "out-of-range",
        `${own.path}.tracks.${key}`,
        `${label} has a track "${key}"; the tracks are ${MOVE_TRACKS.map((t) => `"${t.key}"`).join(", ")}.`,
      );
    }
  }
  let keyCount = 0;
  for (const { key, label: trackLabel } of MOVE_TRACKS) {
    const items = trackFields.array(key, false) ?? [];
    const path = `${own.path}.tracks.${key}`;
    const name = `${label}'s ${trackLabel}`;
    keyCount += items.length;
    if (key === "strength") {
      tracks.strength = readTrack(items, path, name, duration, own.report, (f) =>
        rangedNumber(f, "value", 0, MOVE_LIMITS.maxStrength, "× the character's strength", true),
      ).map((k) => withEase({ t: k.t, value: k.value }, k.ease));
    } else {
      tracks[key] = readTrack(items, path, name, duration, own.report, readAt).map((k) => withEase({ t: k.t, at: k.value }, k.ease));
    }
  }
  if (keyCount > MOVE_LIMITS.maxKeys) {
    own.report.add(
      "out-of-range",
      `${own.path}.tracks`,
      `${label} has ${keyCount} keys, more than the ${MOVE_LIMITS.maxKeys} a move may hold; split it into several moves.`,
    );
  }
  const move: Move = { name, tags, duration, character, tracks };
  const after = own.string("after", false);
  if (after !== undefined) move.after = after;
  return move;
}

/**
 * A move's `after` names another move of the library, and following the names never
 * comes back to a move nor runs past MOVE_LIMITS.maxLead moves (the core plays at most so
 * many before a move).
 */
function checkChains(moves: readonly Move[], report: ProblemReport): void {
  const byName = new Map(moves.map((move) => [move.name, move]));
  moves.forEach((move, i) => {
    if (move.after === undefined) return;
    const path = `$.moves[${i}].after`;
    if (!byName.has(move.after) || move.after === move.name) {
      const why = move.after === move.name ? "itself" : `${JSON.stringify(move.after)}, which the library does not have`;
      report.add("dangling-index", path, `Move "${move.name}" starts after ${why}; name another move of the library, or remove "after".`);
      return;
    }
    const seen = new Set([move.name]);
    let at: Move | undefined = byName.get(move.after);
    let lead = 0;
    while (at) {
      if (seen.has(at.name)) {
        report.add("move-chain", path, `Move "${move.name}"'s "after" chain comes back to "${at.name}"; a chain of moves must have a first move.`);
        return;
      }
      seen.add(at.name);
      lead++;
      at = at.after === undefined ? undefined : byName.get(at.after);
    }
    if (lead > MOVE_LIMITS.maxLead) {
      report.add("move-chain", path, `Move "${move.name}" starts after a chain of ${lead} moves; at most ${MOVE_LIMITS.maxLead} may come before a move.`);
    }
  });
}

/** The moves a move's `after` chain plays before it, oldest first (a validated library: no cycles). */
export function moveLead(moves: readonly Move[], move: Move): Move[] {
  const byName = new Map(moves.map((m) => [m.name, m]));
  const lead: Move[] = [];
  for (let at = move.after === undefined ? undefined : byName.get(move.after); at && lead.length < MOVE_LIMITS.maxLead;) {
    if (at === move || lead.includes(at)) break;
    lead.unshift(at);
    at = at.after === undefined ? undefined : byName.get(at.after);
  }
  return lead;
}

/** Moves a level may have and the longest name, bytes: what the core's world library holds (WW_WORLD_MOVES, WW_MOVE_NAME_MAX). */
export const MAX_MOVES = 64;
export const MOVE_NAME_MAX_BYTES = 64;

export function readMoves(items: unknown[], report: ProblemReport): Move[] {
  const names = new Set<string>();
  if (items.length > MAX_MOVES)
    report.add(
      "out-of-range",
      "$.moves",
      `The level has ${items.length} moves; a level holds at most ${MAX_MOVES} (the world's move library). Delete some or move them to another level.`,
    );
  const moves = readEach(
    items,
    "$.moves",
    (i) => `Move ${i}`,
    report,
    (fields, i) => readMove(fields, names, i),
  );
  checkChains(moves, report);
  return moves;
}
