// Doom's and Doom II's thing types (the editor numbers of linuxdoom's mobjinfo,
// as the Doom wiki lists them): what the thing browser offers and the plan
// colours by. A thing's document type is "doom:<number>"; a number not here is
// allowed and shown as unknown.

export type ThingCategory = "players" | "monsters" | "weapons" | "ammo" | "health" | "powerups" | "keys" | "obstacles" | "decorations" | "special";

/** The categories in the order the browser lists them, with their headings. */
export const THING_CATEGORIES: readonly { id: ThingCategory; label: string }[] = [
  { id: "players", label: "Player starts" },
  { id: "monsters", label: "Monsters" },
  { id: "weapons", label: "Weapons" },
  { id: "ammo", label: "Ammunition" },
  { id: "health", label: "Health and armour" },
  { id: "powerups", label: "Power-ups" },
  { id: "keys", label: "Keys" },
  { id: "obstacles", label: "Obstacles" },
  { id: "decorations", label: "Decorations" },
  { id: "special", label: "Teleports and spawners" },
];

export interface ThingType {
  number: number;
  name: string;
  category: ThingCategory;
  /** Collision radius, map units. */
  radius: number;
  /** Height, map units. */
  height: number;
  /**
   * The sprite's four-letter name and frame letter ("POSS" + "A"): the
   * picture is the lump of that frame seen from the front (rotation 1, or 0
   * for sprites with no rotations), e.g. "POSSA1" or "BON1A0". Undefined for
   * things the game never draws (spawn spots).
   */
  sprite?: string;
  frame?: string;
  /** Only in Doom II (the rest are in both games). */
  doom2?: true;
  /** Hangs from the ceiling (Doom's MF_SPAWNCEILING): its top at the ceiling, not its feet on the floor. */
  hangs?: true;
}

type Row = [number, string, number, number, string?, string?];

/** The things that hang from the ceiling: the hanging victims and torsos, and Commander Keen. */
const HANGING = new Set([49, 50, 51, 52, 53, 59, 60, 61, 62, 63, 72, 73, 74, 75, 76, 77, 78]);

function rows(category: ThingCategory, list: Row[], doom2: number[] = []): ThingType[] {
  return list.map(([number, name, radius, height, sprite, frame]) => {
    const thing: ThingType = { number, name, category, radius, height };
    if (sprite) {
      thing.sprite = sprite;
      thing.frame = frame ?? "A";
    }
    if (doom2.includes(number)) thing.doom2 = true;
    if (HANGING.has(number)) thing.hangs = true;
    return thing;
  });
}

/** Every known thing type, in browser order (category, then as the games list them). */
export const THING_TYPES: readonly ThingType[] = [
  ...rows("players", [
    [1, "Player 1 start", 16, 56, "PLAY", "A"],
    [2, "Player 2 start", 16, 56, "PLAY", "A"],
    [3, "Player 3 start", 16, 56, "PLAY", "A"],
    [4, "Player 4 start", 16, 56, "PLAY", "A"],
    [11, "Deathmatch start", 16, 56, "PLAY", "F"],
  ]),
  ...rows(
    "monsters",
    [
      [3004, "Zombieman", 20, 56, "POSS"],
      [9, "Shotgun guy", 20, 56, "SPOS"],
      [65, "Heavy weapon dude", 20, 56, "CPOS"],
      [3001, "Imp", 20, 56, "TROO"],
      [3002, "Demon", 30, 56, "SARG"],
      [58, "Spectre", 30, 56, "SARG"],
      [3006, "Lost soul", 16, 56, "SKUL"],
      [3005, "Cacodemon", 31, 56, "HEAD"],
      [69, "Hell knight", 24, 64, "BOS2"],
      [3003, "Baron of Hell", 24, 64, "BOSS"],
      [68, "Arachnotron", 64, 64, "BSPI"],
      [71, "Pain elemental", 31, 56, "PAIN"],
      [66, "Revenant", 20, 56, "SKEL"],
      [67, "Mancubus", 48, 64, "FATT"],
      [64, "Arch-vile", 20, 56, "VILE"],
      [7, "Spider Mastermind", 128, 100, "SPID"],
      [16, "Cyberdemon", 40, 110, "CYBR"],
      [84, "Wolfenstein SS", 20, 56, "SSWV"],
      [72, "Commander Keen", 16, 72, "KEEN"],
      [88, "Boss brain (Icon of Sin)", 16, 16, "BBRN"],
    ],
    [65, 69, 68, 71, 66, 67, 64, 84, 72, 88],
  ),
  ...rows(
    "weapons",
    [
      [2005, "Chainsaw", 20, 16, "CSAW"],
      [2001, "Shotgun", 20, 16, "SHOT"],
      [82, "Super shotgun", 20, 16, "SGN2"],
      [2002, "Chaingun", 20, 16, "MGUN"],
      [2003, "Rocket launcher", 20, 16, "LAUN"],
      [2004, "Plasma gun", 20, 16, "PLAS"],
      [2006, "BFG9000", 20, 16, "BFUG"],
    ],
    [82],
  ),
  ...rows("ammo", [
    [2007, "Ammo clip", 20, 16, "CLIP"],
    [2048, "Box of ammo", 20, 16, "AMMO"],
    [2008, "Shotgun shells", 20, 16, "SHEL"],
    [2049, "Box of shells", 20, 16, "SBOX"],
    [2010, "Rocket", 20, 16, "ROCK"],
    [2046, "Box of rockets", 20, 16, "BROK"],
    [2047, "Energy cell", 20, 16, "CELL"],
    [17, "Energy cell pack", 20, 16, "CELP"],
    [8, "Backpack", 20, 16, "BPAK"],
  ]),
  ...rows("health", [
    [2011, "Stimpack", 20, 16, "STIM"],
    [2012, "Medikit", 20, 16, "MEDI"],
    [2014, "Health bonus", 20, 16, "BON1"],
    [2015, "Armour bonus", 20, 16, "BON2"],
    [2018, "Green armour", 20, 16, "ARM1"],
    [2019, "Blue armour", 20, 16, "ARM2"],
  ]),
  ...rows(
    "powerups",
    [
      [2013, "Soulsphere", 20, 16, "SOUL"],
      [83, "Megasphere", 20, 16, "MEGA"],
      [2022, "Invulnerability", 20, 16, "PINV"],
      [2023, "Berserk", 20, 16, "PSTR"],
      [2024, "Partial invisibility", 20, 16, "PINS"],
      [2025, "Radiation shielding suit", 20, 16, "SUIT"],
      [2026, "Computer area map", 20, 16, "PMAP"],
      [2045, "Light amplification visor", 20, 16, "PVIS"],
    ],
    [83],
  ),
  ...rows("keys", [
    [5, "Blue keycard", 20, 16, "BKEY"],
    [6, "Yellow keycard", 20, 16, "YKEY"],
    [13, "Red keycard", 20, 16, "RKEY"],
    [40, "Blue skull key", 20, 16, "BSKU"],
    [39, "Yellow skull key", 20, 16, "YSKU"],
    [38, "Red skull key", 20, 16, "RSKU"],
  ]),
  ...rows(
    "obstacles",
    [
      [2035, "Exploding barrel", 10, 42, "BAR1"],
      [70, "Burning barrel", 16, 32, "FCAN"],
      [48, "Tall techno column", 16, 128, "ELEC"],
      [30, "Tall green pillar", 16, 52, "COL1"],
      [32, "Tall red pillar", 16, 52, "COL3"],
      [31, "Short green pillar", 16, 40, "COL2"],
      [33, "Short red pillar", 16, 40, "COL4"],
      [36, "Short green pillar with heart", 16, 40, "COL5"],
      [37, "Short red pillar with skull", 16, 40, "COL6"],
      [41, "Evil eye", 16, 54, "CEYE"],
      [42, "Floating skull rock", 16, 26, "FSKU"],
      [43, "Burnt tree", 16, 64, "TRE1"],
      [54, "Large brown tree", 32, 108, "TRE2"],
      [47, "Brown stump", 16, 40, "SMIT"],
      [2028, "Floor lamp", 16, 48, "COLU"],
      [85, "Tall techno floor lamp", 16, 80, "TLMP"],
      [86, "Short techno floor lamp", 16, 60, "TLP2"],
      [35, "Candelabra", 16, 56, "CBRA"],
      [44, "Tall blue firestick", 16, 96, "TBLU"],
      [45, "Tall green firestick", 16, 96, "TGRN"],
      [46, "Tall red firestick", 16, 96, "TRED"],
      [55, "Short blue firestick", 16, 56, "SMBT"],
      [56, "Short green firestick", 16, 56, "SMGT"],
      [57, "Short red firestick", 16, 56, "SMRT"],
      [25, "Impaled human", 16, 64, "POL1"],
      [26, "Twitching impaled human", 16, 64, "POL6"],
      [27, "Skull on a pole", 16, 56, "POL4"],
      [28, "Five skulls shish kebab", 16, 64, "POL2"],
      [29, "Pile of skulls and candles", 16, 40, "POL3"],
      [49, "Hanging victim, twitching", 16, 68, "GOR1"],
      [50, "Hanging victim, arms out", 16, 84, "GOR2"],
      [51, "Hanging victim, one-legged", 16, 84, "GOR3"],
      [52, "Hanging pair of legs", 16, 68, "GOR4"],
      [53, "Hanging leg", 16, 52, "GOR5"],
      [73, "Hanging victim, guts removed", 16, 88, "HDB1"],
      [74, "Hanging victim, guts and brain removed", 16, 88, "HDB2"],
      [75, "Hanging torso, looking down", 16, 64, "HDB3"],
      [76, "Hanging torso, open skull", 16, 64, "HDB4"],
      [77, "Hanging torso, looking up", 16, 64, "HDB5"],
      [78, "Hanging torso, brain removed", 16, 64, "HDB6"],
    ],
    [70, 85, 86, 73, 74, 75, 76, 77, 78],
  ),
  ...rows(
    "decorations",
    [
      [34, "Candle", 16, 16, "CAND"],
      [59, "Hanging victim, arms out (passable)", 16, 84, "GOR2"],
      [60, "Hanging pair of legs (passable)", 16, 68, "GOR4"],
      [61, "Hanging victim, one-legged (passable)", 16, 52, "GOR3"],
      [62, "Hanging leg (passable)", 16, 52, "GOR5"],
      [63, "Hanging victim, twitching (passable)", 16, 68, "GOR1"],
      [10, "Bloody mess", 16, 16, "PLAY", "W"],
      [12, "Bloody mess 2", 16, 16, "PLAY", "W"],
      [15, "Dead player", 16, 16, "PLAY", "N"],
      [18, "Dead zombieman", 20, 16, "POSS", "L"],
      [19, "Dead shotgun guy", 20, 16, "SPOS", "L"],
      [20, "Dead imp", 20, 16, "TROO", "M"],
      [21, "Dead demon", 30, 16, "SARG", "N"],
      [22, "Dead cacodemon", 31, 16, "HEAD", "L"],
      [23, "Dead lost soul (invisible)", 16, 16],
      [24, "Pool of blood and bones", 16, 16, "POL5"],
      [79, "Pool of blood", 16, 16, "POB1"],
      [80, "Small pool of blood", 16, 16, "POB2"],
      [81, "Pool of brains", 16, 16, "BRS1"],
    ],
    [79, 80, 81],
  ),
  ...rows(
    "special",
    [
      [14, "Teleport destination", 20, 16],
      [89, "Monster spawner (boss shooter)", 20, 32],
      [87, "Spawn spot (boss target)", 20, 32],
      [32000, "Doom Builder camera (editor only)", 16, 16],
    ],
    [89, 87],
  ),
];

const BY_NUMBER = new Map(THING_TYPES.map((t) => [t.number, t]));

/** The thing type of a Doom editor number, or undefined when the catalogue does not know it. */
export function thingTypeOfNumber(number: number): ThingType | undefined {
  return BY_NUMBER.get(number);
}

/** The Doom number of a document thing type ("doom:3001" → 3001; "player-start" is Doom's 1), or undefined for other types. */
export function doomNumberOf(type: string): number | undefined {
  if (type === "player-start") return 1;
  const match = /^doom:(\d+)$/.exec(type);
  return match ? Number(match[1]) : undefined;
}

/** The document type of a Doom number, as the importer writes it (Player 1's start is "player-start"). */
export function documentThingType(number: number): string {
  return number === 1 ? "player-start" : `doom:${number}`;
}

/** The catalogue entry of a document thing type, or undefined (a Wrightwood type, or an unknown number). */
export function thingTypeOf(type: string): ThingType | undefined {
  const number = doomNumberOf(type);
  return number === undefined ? undefined : BY_NUMBER.get(number);
}

/** What the panel shows for a document thing type: "Imp (3001)", "unknown thing 1234", or the type itself. */
export function describeThingType(type: string): string {
  const number = doomNumberOf(type);
  if (number === undefined) return type;
  if (type === "player-start") return "Player 1 start";
  const known = BY_NUMBER.get(number);
  return known ? `${known.name} (${number})` : `unknown thing ${number}`;
}

/**
 * Doom's thing flag bits (linuxdoom's mapthing_t options). A thing with no
 * `flags` in the document counts as on every skill (the export writes 7).
 */
export const THING_FLAGS: readonly { bit: number; label: string }[] = [
  { bit: 1, label: "Easy" },
  { bit: 2, label: "Medium" },
  { bit: 4, label: "Hard" },
  { bit: 8, label: "Ambush" },
  { bit: 16, label: "Multiplayer only" },
];

/** The flags a thing has in effect: its own, or every skill when it has none. */
export const DEFAULT_THING_FLAGS = 7;
