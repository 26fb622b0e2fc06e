// The level script Doom's door and lift specials become (docs/doom-import.md,
// "Doors and lifts"): Doom's table of door and lift specials, the handler each
// translated line gets and the script's prelude (Doom's speeds, waits and the
// functions the handlers call). The importer (import/specials.ts) translates a
// map's lines with it; the make-door builder (editor/ops/builders.ts) writes its
// doors' handlers with it, so a made door opens as an imported one does.

/** The name of the script the translated specials go to. */
export const SPECIALS_SCRIPT = "doom-specials";

/** Doom's clock: 35 tics a second. */
const TICS_PER_SECOND = 35;

export type Trigger = "manual" | "use" | "cross";
export type Action = "raise" | "open" | "close" | "closeThenOpen" | "lift";

export interface SpecialKind {
  /** manual: use the line, acts on its back sector; use: a switch; cross: walk over it. Both tagged. */
  trigger: Trigger;
  once: boolean;
  action: Action;
  blazing: boolean;
  key?: "blue" | "yellow" | "red";
}

/** Doom's door and lift specials (linuxdoom p_doors.c, p_plats.c, p_spec.c, p_switch.c). */
export const KINDS = new Map<number, SpecialKind>();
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

/** What a special's code letters say: how it is triggered, once or repeatable. */
export function describeSpecial(special: number, kind: SpecialKind): string {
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

/** A door's or lift's sector and the height it moves to (door: its ceiling opens to; lift: its floor lowers to). */
export interface Target {
  sector: number;
  height: number;
}

/**
 * The handler of one translated line: `on use edge N` (switches, manual doors) or
 * `on player cross edge N` (walk-over lines), starting Doom's action on `targets`;
 * `origin` names where the line came from for its comment ("linedef 12").
 */
export function specialHandler(edge: number, origin: string, special: number, kind: SpecialKind, targets: readonly Target[]): string {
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
  return [`// ${origin}: ${describeSpecial(special, kind)}`, `${header} {`, ...body, "}", ""].join("\n");
}

/**
 * The script's head: Doom's speeds and waits and the functions the handlers call.
 * `title` says whose specials these are ("The Doom door and lift specials of MAP01,
 * translated on import").
 */
export function specialsPrelude(title: string): string {
  return `// ${title}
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
