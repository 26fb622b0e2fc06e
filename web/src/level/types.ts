// The level document, format v1: the only source of truth for a level.
// Editor, CLI and server all read and write this shape; `validate.ts` checks it.
// All geometry is in integer map units (as Doom and Build do). The y axis points
// up (Doom convention): a loop whose interior lies on its left runs counter-clockwise.

export const LEVEL_FORMAT = "wrightwood-level";
export const LEVEL_VERSION = 1;

/** Largest absolute coordinate or height accepted, in map units. */
export const MAX_COORDINATE = 1 << 20;

export interface Vertex {
  x: number;
  y: number;
}

/**
 * A closed loop of vertex indices. The loop is implicitly closed (last vertex
 * joins the first). The sector's interior lies on the left of every edge:
 * outer loops run counter-clockwise, hole loops clockwise.
 */
export type Loop = number[];

/** One connected piece of a sector: an outer boundary and the holes cut in it. */
export interface Polygon {
  outer: Loop;
  holes: Loop[];
}

/** A colour "#rrggbb" or a texture name (e.g. "FLOOR4_8"). */
export type Material = string;

export interface Sector {
  /** Usually one polygon; imported Doom sectors may have several disjoint pieces. */
  polygons: Polygon[];
  /** Floor height, map units. */
  floor: number;
  /** Ceiling height, map units. */
  ceiling: number;
  /** Light level, 0 (dark) to 255 (full). */
  light: number;
  floorMaterial: Material;
  ceilingMaterial: Material;
  name?: string;
  /** Numeric tag, for specials and scripts (0 = none). */
  tag?: number;
  /** Doom sector special, kept from imports (0 = none). */
  special?: number;
}

/** Texture slots of one side of an edge (a Doom sidedef). */
export interface Side {
  upper?: Material;
  middle?: Material;
  lower?: Material;
  offsetX?: number;
  offsetY?: number;
}

/** Edge flags (Doom linedef flag bits, kept as they are). */
export const EdgeFlag = {
  Blocking: 1 << 0,
  BlockMonsters: 1 << 1,
  TwoSided: 1 << 2,
  UpperUnpegged: 1 << 3,
  LowerUnpegged: 1 << 4,
  Secret: 1 << 5,
  BlockSound: 1 << 6,
  NotOnMap: 1 << 7,
  AlreadyOnMap: 1 << 8,
} as const;

/**
 * Properties of the segment between vertices `a` and `b` (a Doom linedef).
 * Edges without a record have default properties. The record is keyed by the
 * unordered pair {a, b}; its direction a→b says which side is `front`:
 * the front side is on the right of a→b (Doom convention), so the front
 * sector is the one whose loop runs b→a.
 */
export interface Edge {
  a: number;
  b: number;
  flags: number;
  special: number;
  tag: number;
  front?: Side;
  back?: Side;
  /** Hexen/UDMF special arguments, when imported. */
  args?: number[];
}

export interface Thing {
  x: number;
  y: number;
  /** Facing, degrees counter-clockwise from +x. */
  angle: number;
  /** "player-start", "unit", "prop", or "doom:<number>" for imported Doom things. */
  type: string;
  /** Doom thing flags (skill levels, ambush, ...), kept from imports. */
  flags?: number;
  /** Only for type "unit": its movement definition; missing fields take UNIT_DEFAULTS. */
  unit?: UnitFields;
  /** Only for type "unit": the order it starts with (none: it stands idle). */
  order?: UnitOrder;
}

/**
 * A unit's movement definition (docs/units.md, wwUnitDef). Every field is
 * optional; a missing field takes its value from UNIT_DEFAULTS.
 */
export interface UnitFields {
  /** Never overlapped by another unit's hard radius; kept from walls. Map units, > 0. */
  hardRadius?: number;
  /** Preferred spacing, for predicted collisions. Map units, >= hardRadius. */
  softRadius?: number;
  /** Ceiling clearance it needs. Map units, > 0. */
  height?: number;
  /** Highest floor step it climbs. Map units, >= 0. */
  stepHeight?: number;
  /** Map units per second, > 0. */
  maxSpeed?: number;
  /** Map units per second squared, > 0. */
  acceleration?: number;
  /** Map units per second squared, > 0. */
  deceleration?: number;
  /** Radians per second, > 0. */
  turnRate?: number;
  /** Tightest turn circle at speed, map units; 0 = turnRate only. */
  turnRadius?: number;
  /** A waypoint counts as reached within this, map units; 0 = hardRadius / 2. */
  arriveDistance?: number;
  /** Higher wins cooperation; ties go to the unit listed first. Integer. */
  priority?: number;
  /** The id of a group in the document's `groups`. */
  group?: GroupId;
}

/** The defaults of UnitFields: exactly wwDefaultUnitDef() of the core. */
export const UNIT_DEFAULTS: Readonly<Required<Omit<UnitFields, "group">>> = {
  hardRadius: 16,
  softRadius: 24,
  height: 56,
  stepHeight: 24,
  maxSpeed: 160,
  acceleration: 640,
  deceleration: 960,
  turnRate: 2 * Math.PI,
  turnRadius: 0,
  arriveDistance: 0,
  priority: 0,
};

/** A point of an order, map units (need not be whole). */
export interface OrderPoint {
  x: number;
  y: number;
}

/** Most points one waypoints or patrol order holds (WW_MAX_ORDER_POINTS). */
export const MAX_ORDER_POINTS = 16;

/** A unit's standing order (docs/units.md, "Movement state machine"). */
export type UnitOrder =
  | { kind: "move"; to: OrderPoint }
  | { kind: "waypoints"; points: OrderPoint[] }
  | { kind: "patrol"; points: OrderPoint[]; mode: PatrolMode }
  | { kind: "stop" }
  | { kind: "hold" }
  /** Its character plays the library move of that name once (docs/moves.md); the unit's movement goes on as it was. */
  | { kind: "play"; move: string };

export type PatrolMode = "loop" | "pingpong";

/** A group id: a string or an integer, unique within the document. */
export type GroupId = string | number;

export type FormationShape = "line" | "box" | "wedge";

export interface Formation {
  shape: FormationShape;
  /** Distance between neighbouring slots, map units, > 0. */
  spacing: number;
  /** Initial facing, degrees counter-clockwise from +x (like Thing.angle); default 0. */
  facing?: number;
  /** How fast the formation wheels, radians per second, > 0; default pi / 2. */
  turnRate?: number;
}

/** A group of units; with a formation, its members keep formation slots. */
export interface UnitGroup {
  id: GroupId;
  /** Absent: a loose group (members keep their offsets from the group centre). */
  formation?: Formation;
  /** The order the whole group starts with; groups take move orders only. */
  order?: { kind: "move"; to: OrderPoint };
}

/** Most groups in one level (WW_MAX_GROUPS). */
export const MAX_GROUPS = 1024;
/** Most units in one level (WW_MAX_UNITS). */
export const MAX_UNITS = 65535;

/** One script of a level: its name (in diagnostics, unique in the level) and its source text. */
export interface LevelScript {
  name: string;
  source: string;
}

/**
 * A WAD whose textures and flats the level uses (docs/level-format.md
 * "resources"): named by its file name, size in bytes and SHA-256, so a
 * viewer finds its own copy (the server's built-in IWADs, a WAD kept in the
 * browser) and can say which one it lacks.
 */
export interface LevelResource {
  name: string;
  size: number;
  /** SHA-256 of the file, 64 lowercase hex digits. */
  sha256: string;
}

export interface LevelDocument {
  format: typeof LEVEL_FORMAT;
  version: typeof LEVEL_VERSION;
  name: string;
  /** Where the level came from (e.g. "freedoom2.wad MAP12"); informational. */
  source?: string;
  /** The WADs its textures come from; absent when none is named (a level from Freedoom's IWADs names it by `source`). */
  resources?: LevelResource[];
  vertices: Vertex[];
  edges: Edge[];
  sectors: Sector[];
  things: Thing[];
  /** Unit groups and formations; absent means none (documents before units had none). */
  groups?: UnitGroup[];
  /** Level scripts (docs/scripting.md), compiled together into the compiled level. */
  scripts: LevelScript[];
  /** The move library (docs/moves.md): motion targets over time, played by characters. */
  moves: Move[];
}

/** The core's bounds on a move (include/ww/move.h; web/src/core/abi.test.ts checks them). */
export const MOVE_LIMITS = { maxKeys: 2048, maxDuration: 60, maxReach: 5, maxStrength: 10, maxLead: 16 } as const;

/** A move character's fields: the core's default and its range (the core refuses a value outside). */
export const MOVE_CHARACTER_FIELDS = {
  height: { default: 1.8, min: 0.5, max: 3, unit: "m" },
  mass: { default: 75, min: 10, max: 500, unit: "kg" },
  strength: { default: 1, min: 0.05, max: 10, unit: "× an ordinary adult's" },
  swordMass: { default: 1.4, min: 0, max: 50, unit: "kg" },
  swordLength: { default: 1, min: 0.2, max: 3, unit: "m" },
} as const;

export const MOVE_EASES = ["linear", "in", "out", "inOut", "hold"] as const;

/** How a key's value goes to the next key's on its track. */
export type MoveEase = (typeof MOVE_EASES)[number];

/** A point key: where a hand or the sword tip should be at time `t` (s), in the pelvis frame (m: x forward, y left, z up). */
export interface MovePointKey {
  t: number;
  at: [number, number, number];
  /** The segment to the next key; absent means "inOut". */
  ease?: MoveEase;
}

/** A strength key: a multiplier of the character's strength at time `t` (s). */
export interface MoveStrengthKey {
  t: number;
  value: number;
  ease?: MoveEase;
}

export interface MoveTracks {
  rightHand: MovePointKey[];
  leftHand: MovePointKey[];
  swordTip: MovePointKey[];
  strength: MoveStrengthKey[];
}

export type MoveTrackName = keyof MoveTracks;
export type MovePointTrackName = Exclude<MoveTrackName, "strength">;

/** The character a move is made for; absent fields take the core's defaults. */
export interface MoveCharacter {
  /** m */
  height?: number;
  /** kg, without the sword */
  mass?: number;
  /** multiplier of every joint's torque budget */
  strength?: number;
  /** kg */
  swordMass?: number;
  /** m, pommel to tip */
  swordLength?: number;
  twoHanded?: boolean;
}

/** One move of the library. */
export interface Move {
  /** Unique in the level; scripts and orders play a move by it. */
  name: string;
  tags: string[];
  /** s */
  duration: number;
  character: MoveCharacter;
  tracks: MoveTracks;
  /**
   * The move it follows (another move's name): the move editor simulates that move (and
   * what it follows) first and starts this one from its end pose. Absent: from the first pose.
   */
  after?: string;
}

export type Severity = "error" | "warning";

/** One validation problem. Errors block loading; warnings do not. */
export interface Problem {
  code: ProblemCode;
  severity: Severity;
  /** JSON path into the document, e.g. "$.sectors[3].polygons[0].outer[2]". */
  path: string;
  /** A human sentence: what is wrong and what to do. */
  message: string;
  /** Where on the map, in map units, when the problem has a place. */
  at?: { x: number; y: number };
}

export type ProblemCode =
  | "invalid-json"
  | "not-an-object"
  | "wrong-format"
  | "unsupported-version"
  | "missing-field"
  | "wrong-type"
  | "not-integer"
  | "out-of-range"
  | "dangling-index"
  | "loop-too-short"
  | "unclosed-loop"
  | "zero-length-edge"
  | "self-intersecting-loop"
  | "duplicate-vertex"
  | "edge-overused"
  | "edge-same-direction"
  | "hole-outside-outer"
  | "overlapping-sectors"
  | "floor-above-ceiling"
  | "wrong-winding"
  | "unused-vertex"
  | "empty-sector"
  | "unused-edge-record"
  | "duplicate-edge-record"
  | "duplicate-group-id"
  | "duplicate-script-name"
  | "duplicate-move-name"
  | "move-key-order"
  | "move-chain"
  | "unit-field-ignored"
  | "unit-too-wide"
  | "formation-too-wide"
  | "goal-unreachable"
  | "too-complex";
