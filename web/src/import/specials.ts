// Doom's door and lift linedef specials, translated on import into one readable
// level script ("doom-specials", docs/doom-import.md "Doors and lifts"). Each
// translated linedef becomes an `on use edge N` (switches, manual doors) or an
// `on player cross edge N` (walk-over lines) handler that starts Doom's action on
// its sectors with Doom's speeds, waits and target heights, through the sector
// movers. Everything else is left as it is (the edge keeps its special) and
// counted in the report.

import type { LevelScript } from "../level/types";
import type { RawMap } from "./wad";

/** Doom's clock: 35 tics a second. */
const TICS_PER_SECOND = 35;

type Trigger = "manual" | "use" | "cross";
type Action = "raise" | "open" | "close" | "closeThenOpen" | "lift";

interface SpecialKind {
  /** manual: use the line, acts on its back sector; use: a switch; cross: walk over it. Both tagged. */
  trigger: Trigger;
  once: boolean;
  action: Action;
  blazing: boolean;
  key?: "blue" | "yellow" | "red";
}

/** Doom's door and lift specials (linuxdoom p_doors.c, p_plats.c, p_spec.c, p_switch.c). */
const KINDS = new Map<number, SpecialKind>();
function kinds(trigger: Trigger, once: boolean, action: Action, blazing: boolean, specials: number[], key?: SpecialKind["key"]): void {
  for (const s of specials) KINDS.set(s, { trigger, once, action, blazing, key });
}
kinds("manual", false, "raise", false, [1]);
kinds("manual", false, "raise", false, [26], "blue");
kinds("manual", false, "raise", false, [27], "yellow");
kinds("manual", false, "raise", false, [28], "red");
kinds("manual", true, "open", false, [31]);
kinds("manual", true, "open", false, [32], "blue");
kinds("manual", true, "open", false, [33], "red");
kinds("manual", true, "open", false, [34], "yellow");
kinds("manual", false, "raise", true, [117]);
kinds("manual", true, "open", true, [118]);
kinds("cross", true, "open", false, [2]);
kinds("cross", true, "close", false, [3]);
kinds("cross", true, "raise", false, [4]);
kinds("cross", true, "closeThenOpen", false, [16]);
kinds("cross", false, "close", false, [75]);
kinds("cross", false, "closeThenOpen", false, [76]);
kinds("cross", false, "open", false, [86]);
kinds("cross", false, "raise", false, [90]);
kinds("cross", false, "raise", true, [105]);
kinds("cross", false, "open", true, [106]);
kinds("cross", false, "close", true, [107]);
kinds("cross", true, "raise", true, [108]);
kinds("cross", true, "open", true, [109]);
kinds("cross", true, "close", true, [110]);
kinds("use", true, "raise", false, [29]);
kinds("use", false, "close", false, [42]);
kinds("use", true, "close", false, [50]);
kinds("use", false, "open", false, [61]);
kinds("use", false, "raise", false, [63]);
kinds("use", true, "open", false, [103]);
kinds("use", true, "raise", true, [111]);
kinds("use", true, "open", true, [112]);
kinds("use", true, "close", true, [113]);
kinds("use", false, "raise", true, [114]);
kinds("use", false, "open", true, [115]);
kinds("use", false, "close", true, [116]);
kinds("use", false, "open", true, [99], "blue");
kinds("use", true, "open", true, [133], "blue");
kinds("use", false, "open", true, [134], "red");
kinds("use", true, "open", true, [135], "red");
kinds("use", false, "open", true, [136], "yellow");
kinds("use", true, "open", true, [137], "yellow");
kinds("cross", true, "lift", false, [10]);
kinds("cross", false, "lift", false, [88]);
kinds("cross", false, "lift", true, [120]);
kinds("cross", true, "lift", true, [121]);
kinds("use", true, "lift", false, [21]);
kinds("use", false, "lift", false, [62]);
kinds("use", true, "lift", true, [122]);
kinds("use", false, "lift", true, [123]);

/** Door and lift specials that are not translated, and why. */
const LEFT_WHY = new Map<number, string>([[46, "a door opened by shooting the line (GR): Wrightwood has no shooting"]]);

/** Whether a Doom special is a door or a lift one (translated or not): the report's coverage is over these. */
export function isDoorOrLiftSpecial(special: number): boolean {
  return KINDS.has(special) || LEFT_WHY.has(special);
}

/** What a special's code letters say: how it is triggered, once or repeatable. */
function describe(special: number, kind: SpecialKind): string {
  const how = kind.trigger === "manual" ? (kind.once ? "D1" : "DR") : kind.trigger === "use" ? (kind.once ? "S1" : "SR") : kind.once ? "W1" : "WR";
  const what =
    kind.action === "lift"
      ? "lift: lowers, waits 3 s, rises"
      : kind.action === "raise"
        ? "door: opens, waits, closes"
        : kind.action === "open"
          ? "door: opens and stays open"
          : kind.action === "close"
            ? "door: closes"
            : "door: closes, opens again after 30 s";
  const key = kind.key ? ` (needs the ${kind.key} key in Doom; opens for anyone here)` : "";
  return `${how}${kind.blazing ? " blazing" : ""} ${what}${key}, special ${special}`;
}

export interface SpecialCount {
  special: number;
  /** Linedefs with it. */
  count: number;
  /** What it does (translated), or why it was left. */
  what: string;
}

export interface SpecialsReport {
  /** Translated specials, most common first. */
  translated: SpecialCount[];
  /** Specials left on the edges untranslated (every kind, not only doors and lifts), most common first. */
  left: SpecialCount[];
  /** Door and lift linedefs: translated, and in all. */
  doorAndLiftLines: { translated: number; total: number };
}

export interface SpecialsTranslation {
  /** The generated script, or null when no linedef was translated. */
  script: LevelScript | null;
  report: SpecialsReport;
}

interface Target {
  sector: number;
  /** Door: the height its ceiling opens to; lift: the height its floor lowers to. */
  height: number;
}

/**
 * Translates a map's door and lift specials. `edgeOfLine[i]` is the document edge record of
 * linedef i (-1: the linedef was skipped or merged into another, so its special is left).
 */
export function translateSpecials(raw: RawMap, edgeOfLine: Int32Array): SpecialsTranslation {
  const { linedefs, sidedefs, sectors } = raw;
  const sideSector = (side: number): number => {
    const sector = side >= 0 && side < sidedefs.length ? sidedefs[side].sector : -1;
    return sector >= 0 && sector < sectors.length ? sector : -1;
  };
  // Neighbours across two-sided lines, in line order (P_FindLowest*Surrounding).
  const neighbours: number[][] = sectors.map(() => []);
  const byTag = new Map<number, number[]>();
  for (const ld of linedefs) {
    const f = sideSector(ld.front),
      b = sideSector(ld.back);
    if (f < 0 || b < 0 || f === b) continue;
    neighbours[f].push(b);
    neighbours[b].push(f);
  }
  sectors.forEach((s, i) => {
    if (!s.tag) return;
    const list = byTag.get(s.tag) ?? [];
    list.push(i);
    byTag.set(s.tag, list);
  });
  // Doom: a door opens to the lowest neighbouring ceiling - 4; a lift lowers to the lowest neighbouring floor (not above its own).
  const doorTop = (s: number): number => (neighbours[s].length ? Math.min(...neighbours[s].map((n) => sectors[n].ceiling)) - 4 : sectors[s].ceiling);
  const liftLow = (s: number): number => Math.min(sectors[s].floor, ...neighbours[s].map((n) => sectors[n].floor));

  const translated = new Map<number, number>();
  const left = new Map<number, { count: number; what: string }>();
  const leave = (special: number, what: string) => {
    const entry = left.get(special) ?? { count: 0, what };
    entry.count++;
    left.set(special, entry);
  };
  const handlers: string[] = [];
  let doorAndLift = 0,
    doorAndLiftDone = 0;
  linedefs.forEach((ld, line) => {
    if (!ld.special) return;
    const kind = KINDS.get(ld.special);
    if (isDoorOrLiftSpecial(ld.special)) doorAndLift++;
    if (!kind || ld.args) {
      leave(ld.special, LEFT_WHY.get(ld.special) ?? (ld.args ? "a Hexen or UDMF special with arguments" : "not a door or lift special"));
      return;
    }
    const edge = edgeOfLine[line];
    if (edge < 0) {
      leave(ld.special, "its linedef was skipped or merged into another on import");
      return;
    }
    let targets: Target[];
    if (kind.trigger === "manual") {
      const door = sideSector(ld.back);
      if (door < 0) {
        leave(ld.special, "a manual door line with no sector behind it");
        return;
      }
      targets = [{ sector: door, height: doorTop(door) }];
    } else {
      const tagged = byTag.get(ld.tag) ?? [];
      if (ld.tag === 0 || tagged.length === 0) {
        leave(ld.special, "a tagged door or lift line whose tag no sector has");
        return;
      }
      targets = tagged.map((sector) => ({ sector, height: kind.action === "lift" ? liftLow(sector) : doorTop(sector) }));
    }
    translated.set(ld.special, (translated.get(ld.special) ?? 0) + 1);
    doorAndLiftDone++;
    handlers.push(handler(edge, line, ld.special, kind, targets));
  });

  const byCount = (a: SpecialCount, b: SpecialCount) => b.count - a.count || a.special - b.special;
  const report: SpecialsReport = {
    translated: [...translated].map(([special, count]) => ({ special, count, what: describe(special, KINDS.get(special)!) })).sort(byCount),
    left: [...left].map(([special, { count, what }]) => ({ special, count, what })).sort(byCount),
    doorAndLiftLines: { translated: doorAndLiftDone, total: doorAndLift },
  };
  if (handlers.length === 0) return { script: null, report };
  return { script: { name: "doom-specials", source: prelude(raw.name) + handlers.join("\n") }, report };
}

/** The report in one line, for the import notes: what became the script and what was left. */
export function specialsSummary(mapName: string, report: SpecialsReport): string | null {
  const { translated, left, doorAndLiftLines } = report;
  if (translated.length === 0 && left.length === 0) return null;
  const list = (counts: SpecialCount[]) => counts.map((c) => `${c.special} ×${c.count}`).join(", ");
  return (
    `${mapName}: ${doorAndLiftLines.translated} of ${doorAndLiftLines.total} door and lift linedefs became the script "doom-specials"` +
    (translated.length ? ` (specials ${list(translated)})` : "") +
    (left.length ? `; specials left on their edges untranslated: ${list(left)}` : "") +
    "."
  );
}

function handler(edge: number, line: number, special: number, kind: SpecialKind, targets: Target[]): string {
  const header = kind.trigger === "cross" ? `on player cross edge ${edge}` : `on use edge ${edge}`;
  const speed = kind.action === "lift" ? (kind.blazing ? "BLAZING_SPEED" : "LIFT_SPEED") : kind.blazing ? "BLAZING_SPEED" : "DOOR_SPEED";
  const fn = { raise: "door_raise", open: "door_open", close: "door_close", closeThenOpen: "door_close_then_open", lift: "lift" }[kind.action];
  const calls = targets.map((t) =>
    kind.action === "close" || kind.action === "closeThenOpen"
      ? `spawn ${fn}(sector ${t.sector}, ${speed})`
      : `spawn ${fn}(sector ${t.sector}, ${t.height}, ${speed})`,
  );
  const indent = kind.once ? "    " : "  ";
  const body = kind.once ? [`  if first_time(${edge}) {`, ...calls.map((c) => indent + c), "  }"] : calls.map((c) => indent + c);
  return [`// linedef ${line}: ${describe(special, kind)}`, `${header} {`, ...body, "}", ""].join("\n");
}

function prelude(mapName: string): string {
  return `// The Doom door and lift specials of ${mapName}, translated on import
// (docs/doom-import.md, "Doors and lifts"). This script is the level's now:
// edit it freely. Doom runs at ${TICS_PER_SECOND} tics a second; its speeds and waits:
var DOOR_SPEED = 70 // map units a second: 2 units a tic
var BLAZING_SPEED = 280 // 8 units a tic: blazing doors and lifts
var LIFT_SPEED = 140 // 4 units a tic
var DOOR_WAIT = 150 / ${TICS_PER_SECOND} // seconds an opened door waits: 150 tics
var LIFT_WAIT = 105 / ${TICS_PER_SECOND} // seconds a lowered lift waits: 105 tics

// The door and lift sectors a thread drives now: Doom leaves such a sector alone
// when another line triggers it, and so do these functions.
var moving = []
// The edges of once-only lines (W1, S1, D1) already triggered.
var spent = []

fn busy(place) {
  for s in moving {
    if s == place {
      return true
    }
  }
  return false
}

fn claim(place) {
  if busy(place) {
    return false
  }
  push(moving, place)
  return true
}

fn release(place) {
  var rest = []
  for s in moving {
    if s != place {
      push(rest, s)
    }
  }
  moving = rest
}

fn first_time(edge_number) {
  for e in spent {
    if e == edge_number {
      return false
    }
  }
  push(spent, edge_number)
  return true
}

// Opens the door to \`top\`, waits, closes it. Something in the way turns the
// closing door back up (the movers' reverse mode); it waits and closes again.
fn door_raise(door, top, speed) {
  if not claim(door) {
    return
  }
  var bottom = floor_height(door)
  move_ceiling(door, top, speed)
  wait until door ceiling stops
  while ceiling_height(door) > bottom {
    wait DOOR_WAIT seconds
    move_ceiling(door, bottom, speed)
    wait until door ceiling stops
  }
  release(door)
}

fn door_open(door, top, speed) {
  if not claim(door) {
    return
  }
  move_ceiling(door, top, speed)
  wait until door ceiling stops
  release(door)
}

fn door_close(door, speed) {
  if not claim(door) {
    return
  }
  move_ceiling(door, floor_height(door), speed)
  wait until door ceiling stops
  release(door)
}

fn door_close_then_open(door, speed) {
  if not claim(door) {
    return
  }
  var top = ceiling_height(door)
  move_ceiling(door, floor_height(door), speed)
  wait until door ceiling stops
  wait 30 seconds
  move_ceiling(door, top, speed)
  wait until door ceiling stops
  release(door)
}

// Lowers the lift's floor to \`low\`, waits, raises it back. Something in the
// way turns the rising floor back down; it waits and rises again.
fn lift(platform, low, speed) {
  if not claim(platform) {
    return
  }
  var high = floor_height(platform)
  move_floor(platform, low, speed)
  wait until platform floor stops
  while floor_height(platform) < high {
    wait LIFT_WAIT seconds
    move_floor(platform, high, speed)
    wait until platform floor stops
  }
  release(platform)
}

// ---- the map's lines ----

`;
}
