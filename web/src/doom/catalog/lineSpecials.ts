// Doom's linedef specials 1–141 (linuxdoom p_spec.c, p_switch.c, p_doors.c,
// p_floor.c, p_plats.c, p_ceilng.c, p_lights.c, p_telept.c semantics, named as
// the Doom wiki's list names them), with their group and trigger; and a
// description of Boom's generalised specials by range, so a number the list
// does not have still says what it is (Boom's extended specials 142–272 are
// named only for the static effects Freedoom uses).

export type SpecialGroup = "doors" | "lifts" | "floors" | "ceilings" | "stairs" | "crushers" | "teleports" | "exits" | "lights" | "scrolling" | "other";

export const SPECIAL_GROUPS: readonly { id: SpecialGroup; label: string }[] = [
  { id: "doors", label: "Doors" },
  { id: "lifts", label: "Lifts" },
  { id: "floors", label: "Floors" },
  { id: "ceilings", label: "Ceilings" },
  { id: "stairs", label: "Stairs" },
  { id: "crushers", label: "Crushers" },
  { id: "teleports", label: "Teleports" },
  { id: "exits", label: "Exits" },
  { id: "lights", label: "Lights" },
  { id: "scrolling", label: "Scrolling" },
  { id: "other", label: "Donuts and other" },
];

/**
 * How the player sets a special off: W walk over, S switch (use), G gun
 * (shoot), D a door used directly (acts on the line's back sector, no tag);
 * 1 once, R repeatable. "none": always active (scrolling).
 */
export type Trigger = "W1" | "WR" | "S1" | "SR" | "G1" | "GR" | "D1" | "DR" | "none";

export const TRIGGER_LABELS: Record<Trigger, string> = {
  W1: "walk over, once",
  WR: "walk over, repeatable",
  S1: "switch, once",
  SR: "switch, repeatable",
  G1: "shoot, once",
  GR: "shoot, repeatable",
  D1: "use the door, once",
  DR: "use the door, repeatable",
  none: "always active",
};

export type Key = "blue" | "yellow" | "red";

export interface LineSpecial {
  number: number;
  name: string;
  group: SpecialGroup;
  trigger: Trigger;
  /** The key the player needs, for locked doors. */
  key?: Key;
  /** Boom's, not vanilla Doom's (vanilla engines ignore it). */
  boom?: true;
}

type Row = [number, Trigger, string, Key?];

function rows(group: SpecialGroup, list: Row[]): LineSpecial[] {
  return list.map(([number, trigger, name, key]) => (key ? { number, name, group, trigger, key } : { number, name, group, trigger }));
}

/** Every vanilla Doom / Doom II linedef special by group, then the Boom static effects named here. */
export const LINE_SPECIALS: readonly LineSpecial[] = [
  ...rows("doors", [
    [1, "DR", "Door open, wait, close"],
    [26, "DR", "Door open, wait, close (blue key)", "blue"],
    [27, "DR", "Door open, wait, close (yellow key)", "yellow"],
    [28, "DR", "Door open, wait, close (red key)", "red"],
    [117, "DR", "Door open, wait, close (fast)"],
    [31, "D1", "Door open, stay"],
    [32, "D1", "Door open, stay (blue key)", "blue"],
    [33, "D1", "Door open, stay (red key)", "red"],
    [34, "D1", "Door open, stay (yellow key)", "yellow"],
    [118, "D1", "Door open, stay (fast)"],
    [2, "W1", "Door open, stay"],
    [3, "W1", "Door close"],
    [4, "W1", "Door open, wait, close"],
    [16, "W1", "Door close, wait 30 s, open"],
    [108, "W1", "Door open, wait, close (fast)"],
    [109, "W1", "Door open, stay (fast)"],
    [110, "W1", "Door close (fast)"],
    [75, "WR", "Door close"],
    [76, "WR", "Door close, wait 30 s, open"],
    [86, "WR", "Door open, stay"],
    [90, "WR", "Door open, wait, close"],
    [105, "WR", "Door open, wait, close (fast)"],
    [106, "WR", "Door open, stay (fast)"],
    [107, "WR", "Door close (fast)"],
    [29, "S1", "Door open, wait, close"],
    [50, "S1", "Door close"],
    [103, "S1", "Door open, stay"],
    [111, "S1", "Door open, wait, close (fast)"],
    [112, "S1", "Door open, stay (fast)"],
    [113, "S1", "Door close (fast)"],
    [133, "S1", "Door open, stay (fast, blue key)", "blue"],
    [135, "S1", "Door open, stay (fast, red key)", "red"],
    [137, "S1", "Door open, stay (fast, yellow key)", "yellow"],
    [42, "SR", "Door close"],
    [61, "SR", "Door open, stay"],
    [63, "SR", "Door open, wait, close"],
    [114, "SR", "Door open, wait, close (fast)"],
    [115, "SR", "Door open, stay (fast)"],
    [116, "SR", "Door close (fast)"],
    [99, "SR", "Door open, stay (fast, blue key)", "blue"],
    [134, "SR", "Door open, stay (fast, red key)", "red"],
    [136, "SR", "Door open, stay (fast, yellow key)", "yellow"],
    [46, "GR", "Door open, stay"],
  ]),
  ...rows("lifts", [
    [10, "W1", "Lift lower, wait, raise"],
    [88, "WR", "Lift lower, wait, raise"],
    [21, "S1", "Lift lower, wait, raise"],
    [62, "SR", "Lift lower, wait, raise"],
    [121, "W1", "Lift lower, wait, raise (fast)"],
    [120, "WR", "Lift lower, wait, raise (fast)"],
    [122, "S1", "Lift lower, wait, raise (fast)"],
    [123, "SR", "Lift lower, wait, raise (fast)"],
    [53, "W1", "Perpetual lift start"],
    [87, "WR", "Perpetual lift start"],
    [54, "W1", "Perpetual lift stop"],
    [89, "WR", "Perpetual lift stop"],
  ]),
  ...rows("floors", [
    [5, "W1", "Floor raise to lowest neighbouring ceiling"],
    [91, "WR", "Floor raise to lowest neighbouring ceiling"],
    [101, "S1", "Floor raise to lowest neighbouring ceiling"],
    [64, "SR", "Floor raise to lowest neighbouring ceiling"],
    [24, "G1", "Floor raise to lowest neighbouring ceiling"],
    [56, "W1", "Floor raise to 8 below lowest ceiling, crush"],
    [94, "WR", "Floor raise to 8 below lowest ceiling, crush"],
    [55, "S1", "Floor raise to 8 below lowest ceiling, crush"],
    [65, "SR", "Floor raise to 8 below lowest ceiling, crush"],
    [119, "W1", "Floor raise to next higher floor"],
    [128, "WR", "Floor raise to next higher floor"],
    [18, "S1", "Floor raise to next higher floor"],
    [69, "SR", "Floor raise to next higher floor"],
    [130, "W1", "Floor raise to next higher floor (fast)"],
    [129, "WR", "Floor raise to next higher floor (fast)"],
    [131, "S1", "Floor raise to next higher floor (fast)"],
    [132, "SR", "Floor raise to next higher floor (fast)"],
    [22, "W1", "Floor raise to next higher floor, change texture"],
    [95, "WR", "Floor raise to next higher floor, change texture"],
    [20, "S1", "Floor raise to next higher floor, change texture"],
    [68, "SR", "Floor raise to next higher floor, change texture"],
    [47, "G1", "Floor raise to next higher floor, change texture"],
    [58, "W1", "Floor raise by 24"],
    [92, "WR", "Floor raise by 24"],
    [59, "W1", "Floor raise by 24, change texture and effect"],
    [93, "WR", "Floor raise by 24, change texture and effect"],
    [15, "S1", "Floor raise by 24, change texture"],
    [66, "SR", "Floor raise by 24, change texture"],
    [14, "S1", "Floor raise by 32, change texture"],
    [67, "SR", "Floor raise by 32, change texture"],
    [140, "S1", "Floor raise by 512"],
    [30, "W1", "Floor raise by shortest lower texture"],
    [96, "WR", "Floor raise by shortest lower texture"],
    [38, "W1", "Floor lower to lowest neighbouring floor"],
    [82, "WR", "Floor lower to lowest neighbouring floor"],
    [23, "S1", "Floor lower to lowest neighbouring floor"],
    [60, "SR", "Floor lower to lowest neighbouring floor"],
    [37, "W1", "Floor lower to lowest neighbouring floor, change texture and effect"],
    [84, "WR", "Floor lower to lowest neighbouring floor, change texture and effect"],
    [19, "W1", "Floor lower to highest neighbouring floor"],
    [83, "WR", "Floor lower to highest neighbouring floor"],
    [102, "S1", "Floor lower to highest neighbouring floor"],
    [45, "SR", "Floor lower to highest neighbouring floor"],
    [36, "W1", "Floor lower to 8 above highest neighbouring floor (fast)"],
    [98, "WR", "Floor lower to 8 above highest neighbouring floor (fast)"],
    [71, "S1", "Floor lower to 8 above highest neighbouring floor (fast)"],
    [70, "SR", "Floor lower to 8 above highest neighbouring floor (fast)"],
  ]),
  ...rows("ceilings", [
    [40, "W1", "Ceiling raise to highest neighbouring ceiling"],
    [44, "W1", "Ceiling lower to 8 above floor"],
    [72, "WR", "Ceiling lower to 8 above floor"],
    [41, "S1", "Ceiling lower to floor"],
    [43, "SR", "Ceiling lower to floor"],
  ]),
  ...rows("stairs", [
    [8, "W1", "Stairs raise by 8"],
    [7, "S1", "Stairs raise by 8"],
    [100, "W1", "Stairs raise by 16 (fast)"],
    [127, "S1", "Stairs raise by 16 (fast)"],
  ]),
  ...rows("crushers", [
    [6, "W1", "Crusher start (fast)"],
    [77, "WR", "Crusher start (fast)"],
    [25, "W1", "Crusher start (slow)"],
    [73, "WR", "Crusher start (slow)"],
    [49, "S1", "Crusher start (slow)"],
    [141, "W1", "Crusher start (slow, silent)"],
    [57, "W1", "Crusher stop"],
    [74, "WR", "Crusher stop"],
  ]),
  ...rows("teleports", [
    [39, "W1", "Teleport"],
    [97, "WR", "Teleport"],
    [125, "W1", "Teleport (monsters only)"],
    [126, "WR", "Teleport (monsters only)"],
  ]),
  ...rows("exits", [
    [52, "W1", "Exit level"],
    [11, "S1", "Exit level"],
    [124, "W1", "Secret exit"],
    [51, "S1", "Secret exit"],
  ]),
  ...rows("lights", [
    [35, "W1", "Light to 35"],
    [79, "WR", "Light to 35"],
    [139, "SR", "Light to 35"],
    [13, "W1", "Light to 255"],
    [81, "WR", "Light to 255"],
    [138, "SR", "Light to 255"],
    [12, "W1", "Light to brightest neighbouring level"],
    [80, "WR", "Light to brightest neighbouring level"],
    [104, "W1", "Light to dimmest neighbouring level"],
    [17, "W1", "Light starts blinking (1 s)"],
  ]),
  ...rows("scrolling", [[48, "none", "Scroll wall texture left"]]),
  ...rows("other", [[9, "S1", "Donut (lower pillar, raise surrounding floor)"]]),
  // Boom's static effects that Freedoom's maps use (always active, tagged sectors or the line itself).
  ...rows("scrolling", [
    [85, "none", "Scroll wall texture right"],
    [250, "none", "Scroll tagged ceilings"],
    [251, "none", "Scroll tagged floors"],
    [252, "none", "Carry things on tagged floors"],
    [253, "none", "Scroll tagged floors and carry things"],
    [254, "none", "Scroll wall texture along the line"],
    [255, "none", "Scroll wall texture by its side's offsets"],
  ]).map(boom),
  ...rows("other", [
    [213, "none", "Transfer this line's front sector light to tagged floors"],
    [261, "none", "Transfer this line's front sector light to tagged ceilings"],
    [242, "none", "Transfer heights (deep water, fake floors)"],
    [260, "none", "Translucent middle texture"],
    [271, "none", "Transfer the upper texture as the sky of tagged sectors"],
    [272, "none", "Transfer the upper texture as the sky, flipped"],
  ]).map(boom),
];

function boom(special: LineSpecial): LineSpecial {
  return { ...special, boom: true };
}

const BY_NUMBER = new Map(LINE_SPECIALS.map((s) => [s.number, s]));

/** The special of a number, or undefined when the list has none (0, Boom's, or an unknown number). */
export function lineSpecialOf(number: number): LineSpecial | undefined {
  return BY_NUMBER.get(number);
}

/** Boom's generalised linedef ranges (boomref.txt), highest first: a special at or above `from` is of that kind. */
const GENERALISED: readonly { from: number; kind: string }[] = [
  { from: 0x6000, kind: "floor" },
  { from: 0x4000, kind: "ceiling" },
  { from: 0x3c00, kind: "door" },
  { from: 0x3800, kind: "locked door" },
  { from: 0x3400, kind: "lift" },
  { from: 0x3000, kind: "stairs" },
  { from: 0x2f80, kind: "crusher" },
];

/** The trigger bits (0–2) of a Boom generalised special, as Doom's trigger names. */
const GENERALISED_TRIGGERS = ["W1", "WR", "S1", "SR", "G1", "GR", "D1", "DR"] as const;

/**
 * What the panel shows for a linedef special: "none" for 0, the list's name
 * with its trigger ("S1 Door open, stay"), a Boom generalised special by its
 * kind ("Boom generalised door, SR"), else "unknown special 1234".
 */
export function describeLineSpecial(number: number): string {
  if (number === 0) return "none";
  const known = BY_NUMBER.get(number);
  if (known) return `${known.trigger === "none" ? "" : `${known.trigger} `}${known.name}${known.boom ? " (Boom)" : ""}`;
  if (number >= 142 && number <= 272) return `Boom extended special ${number}`;
  if (number >= 0x2f80 && number <= 0x7fff) {
    const range = GENERALISED.find((g) => number >= g.from)!;
    return `Boom generalised ${range.kind}, ${GENERALISED_TRIGGERS[number & 7]}`;
  }
  return `unknown special ${number}`;
}
