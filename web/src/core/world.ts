// Typed wrapper over the core's unit world (include/ww/world.h), beside CoreLevel:
// units, groups and walk mode's player. Handles are plain numbers, definitions cross
// as the C structs (wwUnitDef, wwGroupDef, wwPlayerDef) filled by the core's own
// wwDefault...Def() and edited field by field at the offsets generated from the C
// headers (abi.generated.ts). Nothing outside web/src/core/ calls the raw exports;
// sim/simulation.ts drives the world through this.

import {
  CounterField,
  GroupDefLayout,
  InfoField,
  Limits,
  MoverEventField,
  PlayerDefLayout,
  PlayerField,
  Strides,
  UnitDefLayout,
  type FieldType,
  type GroupDefFields,
  type PlayerDefFields,
  type StructLayout,
  type UnitDefFields,
} from "./abi.generated";
import type { Core, CoreLevel } from "./core";

export { CollisionField, LitSectorField, MovedSurfaceField, StateField, UnitCharacterField } from "./abi.generated";
export {
  MoverEventKind,
  MoverMode,
  Surface,
  CollisionState,
  Cooperation,
  FormationShape,
  PatrolMode,
  RestoreError,
  UnitFlag,
  UnitState,
  Limits,
  UnitDefDefaults,
  GroupDefDefaults,
  PlayerDefDefaults,
} from "./abi.generated";
export type { UnitDefFields, GroupDefFields, PlayerDefFields } from "./abi.generated";

/** Numbers per unit in `states()` (ww_world_get_states): x, y, heading, speed, state, sector, flags, handle (StateField). */
export const STATE_STRIDE = Strides.state;
/** Numbers per record in `collisions()` (ww_world_get_collisions; CollisionField). */
export const COLLISION_STRIDE = Strides.collision;

/** Numbers per moved surface in `movedSurfaces()` (ww_world_moved_surfaces): sector, surface, height, moving (MovedSurfaceField). */
export const MOVED_SURFACE_STRIDE = Strides.movedSurface;
/** Numbers per unit character in `unitCharacters()` (ww_world_unit_characters; UnitCharacterField). */
export const UNIT_CHARACTER_STRIDE = Strides.unitCharacter;
/** Numbers per body pose in a unit character record, from UnitCharacterField.Bodies: x, y, z (map units), qx, qy, qz, qw. */
export const UNIT_CHARACTER_BODY_WORDS = 7;
/** Numbers per body shape, from UnitCharacterField.Shapes: type, radius, half length, offset xyz, half extents xyz (metres, as ww_move_shapes). */
export const UNIT_CHARACTER_SHAPE_WORDS = 9;
/** Map units per metre of a character (WW_MAP_UNITS_PER_METRE). */
export const MAP_UNITS_PER_METRE = Limits.mapUnitsPerMetre;
/** Numbers per lit sector in `litSectors()` (ww_world_lit_sectors): sector, light, fading (LitSectorField). */
export const LIT_SECTOR_STRIDE = Strides.litSector;

/** What a sector mover did in the last step (wwMoverEvent, include/ww/mover.h). */
export interface MoverEvent {
  sector: number;
  /** Surface.Floor or Surface.Ceiling. */
  surface: number;
  /** MoverEventKind. */
  kind: number;
  /** The surface's height after the step, map units. */
  height: number;
  /** The unit in the way (REVERSED, BLOCKED, CRUSHED), 0 none or the player. */
  unit: number;
  player: boolean;
}

/** A unit's definition: wwUnitDef's fields (radians, map units, seconds), plus its group's handle (0 none). */
export type UnitDef = Omit<UnitDefFields, "groupIndex1" | "groupGeneration"> & { group: number };
/** A group's definition: wwGroupDef without custom slots. */
export type GroupDef = Omit<GroupDefFields, "slotCount">;

/** The walk-mode player's definition: wwPlayerDef's fields (map units, seconds, radians). */
export type PlayerDef = PlayerDefFields;

/** The player after a step (ww_player_get_state, wwPlayerState). */
export interface PlayerState {
  x: number;
  y: number;
  /** Height of the feet, map units. */
  feet: number;
  /** Map units per second, up positive. */
  verticalSpeed: number;
  /** Radians, as last set by setPlayerInput. */
  yaw: number;
  /** Sector under the player, -1 outside every sector. */
  sector: number;
  onGround: boolean;
  /** A unit cut its last move short. */
  blocked: boolean;
}

/** The core's counters after the last step (wwWorldCounters). */
export interface WorldCounters {
  tick: number;
  units: number;
  pathsSolved: number;
  pathsQueued: number;
  /** Live collision records. */
  collisions: number;
  /** Sub-steps refused in the last step to keep hard radii apart. */
  blockedMoves: number;
  repaths: number;
  /** Largest hard-radius overlap in the last step, map units (0 when none). */
  worstOverlap: number;
}

const ORDER_KINDS = ["none", "move", "patrol", "formation"] as const;

/** ww_unit_get_info: what a unit is doing beyond its state record. */
export interface UnitInfo {
  orderKind: (typeof ORDER_KINDS)[number];
  /** Order point it heads for (0-based) and the points of its order. */
  orderIndex: number;
  orderCount: number;
  cornersLeft: number;
  /** Group handle, 0 when in no group. */
  group: number;
  groupIndex: number;
  /** Its formation slot now, map units; null when in no group. */
  slot: { x: number; y: number } | null;
}

function writeField(view: DataView, offset: number, type: FieldType, value: number): void {
  if (type === "f64") view.setFloat64(offset, value, true);
  else if (type === "i32") view.setInt32(offset, value, true);
  else if (type === "u32") view.setUint32(offset, value, true);
  else view.setUint16(offset, value, true);
}

/** Writes the given fields of a struct at `ptr` by its generated layout; other fields keep their bytes. */
function writeStruct<F extends string>(memory: WebAssembly.Memory, ptr: number, layout: StructLayout<F>, values: Partial<Record<F, number>>): void {
  const view = new DataView(memory.buffer, ptr, layout.size);
  for (const name of Object.keys(values) as F[]) {
    const value = values[name];
    if (value !== undefined) writeField(view, layout.fields[name].offset, layout.fields[name].type, value);
  }
}

/** A world on a level in the core. Orders and edits answer false when the core refuses them. */
/** One line of a world's script log (docs/scripting.md): a print or a runtime error. */
export interface ScriptLogEntry {
  tick: number;
  /** "log": a debugger log point's message (docs/scripting.md "Debugging"), not the world's. */
  kind: "print" | "error" | "log";
  /** Source line, 0 when unknown. */
  line: number;
  text: string;
}

/** Counters of a world's scripts (all 0 when its level has none). */
export interface ScriptStats {
  threads: number;
  waiting: number;
  bytes: number;
  handlers: number;
  functions: number;
  codeWords: number;
}

/** Where the script debugger paused a world (docs/scripting.md "Debugging"); reason "none": it is not paused. */
export interface ScriptPause {
  reason: "none" | "breakpoint" | "step";
  thread: number;
  /** Index of the instruction the thread runs next (into the program's code). */
  instruction: number;
  line: number;
}

/** How a paused world goes on (wwScriptResume). */
export type ScriptResume = "continue" | "stepIn" | "stepOver" | "stepOut";
const RESUME_CODES: Record<ScriptResume, number> = { continue: 0, stepIn: 1, stepOver: 2, stepOut: 3 };

/** A live script thread as the core reports it (wwScriptThreadInfo). */
export interface ScriptThreadRecord {
  id: number;
  /** 1 ready, 2 waiting for ticks, 3 for an event, 4 for a mover, 5 for a unit to arrive. */
  state: number;
  /** Ticks: the tick it wakes at; event: its index; mover: sector << 1 | surface; unit: handle. */
  waitArg: number;
  /** The handler that started it, -1 when spawned. */
  handler: number;
  /** Id of the thread that spawned it, 0 none. */
  parent: number;
  startTick: number;
  frames: number;
  function: number;
  line: number;
}

/** One call frame, top first (wwScriptFrameInfo). */
export interface ScriptFrameRecord {
  function: number;
  instruction: number;
  line: number;
  localCount: number;
}

/** A script value as print writes it, with its type (wwScriptType). */
export interface ScriptValueText {
  type: number;
  text: string;
}

/** The world's navigation mesh (docs/units.md, "Pathfinding"): derived from the level. */
export interface NavMeshInfo {
  triangles: number;
  /** Sectors without triangles (over 4,096 edges, or loops the cutter cannot cut): paths there stay straight. */
  unmeshedSectors: number;
  /** Portal sides with no twin side in the neighbour sector. */
  unlinkedPortals: number;
  /** Sectors cut by the last build (the others kept their triangles). */
  rebuiltSectors: number;
}

/** The narrowest portal on the widest route between two points (CoreWorld.routeNarrowest). */
export interface RouteNarrowest {
  /** Map units; Infinity when the route crosses no portal. */
  width: number;
  /** The two sectors that portal joins, -1 when none. */
  sectors: [number, number];
  /** The portal's midpoint. */
  x: number;
  y: number;
}

const utf8 = new TextDecoder();

export class CoreWorld {
  private destroyed = false;

  private constructor(
    private readonly core: Core,
    readonly handle: number,
  ) {}

  /** A world on `level`; dt in seconds (default 1/60), pathBudget A* expansions per tick (default 4096). Undefined when the core refuses. */
  static create(core: Core, level: CoreLevel, options: { dt?: number; pathBudget?: number } = {}): CoreWorld | undefined {
    const handle = core.raw().ww_world_create(level.handle, options.dt ?? 0, options.pathBudget ?? 0);
    return handle === 0 ? undefined : new CoreWorld(core, handle);
  }

  private get e() {
    return this.core.raw();
  }

  setSeed(seed: number): boolean {
    return this.e.ww_world_set_seed(this.handle, seed) !== 0;
  }

  /** Swaps in an edited level: units keep their state, affected ones repath. */
  setLevel(level: CoreLevel): boolean {
    return this.e.ww_world_set_level(this.handle, level.handle) !== 0;
  }

  step(ticks = 1): void {
    this.e.ww_world_step(this.handle, ticks);
  }

  /** wwDefaultUnitDef() with `def`'s fields written over it, in scratch memory; returns the pointer. */
  private unitDef(def: Partial<UnitDef>): number {
    const { group, ...fields } = def;
    const values: Partial<UnitDefFields> = fields;
    if (group !== undefined) Object.assign(values, { groupIndex1: group & 0xffff, groupGeneration: group >>> 16 });
    return this.defStruct(UnitDefLayout, this.e.ww_unit_def_default, values);
  }

  /** A definition struct in scratch memory: the core's default (`writeDefault`), then `values` written over it. */
  private defStruct<F extends string>(layout: StructLayout<F>, writeDefault: (ptr: number) => void, values: Partial<Record<F, number>>): number {
    const ptr = this.core.scratch(layout.size);
    writeDefault(ptr);
    writeStruct(this.e.memory, ptr, layout, values);
    return ptr;
  }

  /** A unit from wwDefaultUnitDef() and the fields given; its handle, 0 when the core refuses the def. */
  createUnit(def: Partial<UnitDef>): number {
    return this.e.ww_world_create_unit(this.handle, this.unitDef(def)) >>> 0;
  }

  /** A live edit of a unit's body and movement (wwUnit_SetDef: x, y, heading, group and userTag are ignored). */
  setUnitDef(unit: number, def: Partial<UnitDef>): boolean {
    return this.e.ww_unit_set_def(this.handle, unit, this.unitDef(def)) !== 0;
  }

  destroyUnit(unit: number): void {
    this.e.ww_world_destroy_unit(this.handle, unit);
  }

  moveTo(unit: number, x: number, y: number): boolean {
    return this.e.ww_unit_move_to(this.handle, unit, x, y) !== 0;
  }

  followWaypoints(unit: number, points: readonly { x: number; y: number }[]): boolean {
    return this.e.ww_unit_follow_waypoints(this.handle, unit, this.points(points), points.length) !== 0;
  }

  patrol(unit: number, points: readonly { x: number; y: number }[], mode: "loop" | "pingpong"): boolean {
    return this.e.ww_unit_patrol(this.handle, unit, this.points(points), points.length, mode === "pingpong" ? 1 : 0) !== 0;
  }

  stop(unit: number): boolean {
    return this.e.ww_unit_stop(this.handle, unit) !== 0;
  }

  hold(unit: number): boolean {
    return this.e.ww_unit_hold(this.handle, unit) !== 0;
  }

  /** wwDefaultGroupDef() with `def`'s fields written over it, in scratch memory. */
  private groupDef(def: Partial<GroupDef>): number {
    return this.defStruct(GroupDefLayout, this.e.ww_group_def_default, def);
  }

  /** A group from wwDefaultGroupDef() and the fields given; its handle, 0 when refused. */
  createGroup(def: Partial<GroupDef>): number {
    return this.e.ww_world_create_group(this.handle, this.groupDef(def)) >>> 0;
  }

  /** A live edit of a group's formation (wwGroup_SetDef). */
  setGroupDef(group: number, def: Partial<GroupDef>): boolean {
    return this.e.ww_group_set_def(this.handle, group, this.groupDef(def)) !== 0;
  }

  addToGroup(group: number, unit: number): boolean {
    return this.e.ww_group_add_unit(this.handle, group, unit) !== 0;
  }

  removeFromGroup(group: number, unit: number): boolean {
    return this.e.ww_group_remove_unit(this.handle, group, unit) !== 0;
  }

  groupMoveTo(group: number, x: number, y: number): boolean {
    return this.e.ww_group_move_to(this.handle, group, x, y) !== 0;
  }

  destroyGroup(group: number): boolean {
    return this.e.ww_world_destroy_group(this.handle, group) !== 0;
  }

  /**
   * The world's walk-mode player (one per world: a second call replaces it) from
   * wwDefaultPlayerDef() and the fields given; its handle, 0 when the core refuses the def.
   * ww_world_step moves it on the tick, among the units.
   */
  createPlayer(def: Partial<PlayerDef>): number {
    return this.e.ww_world_create_player(this.handle, this.defStruct(PlayerDefLayout, this.e.ww_player_def_default, def)) >>> 0;
  }

  destroyPlayer(player: number): void {
    this.e.ww_world_destroy_player(this.handle, player);
  }

  /**
   * The player's move for the next ticks, held until the next call (the input stream a
   * scenario records): velocity in map units per second (clamped to maxSpeed), yaw in radians.
   */
  setPlayerInput(player: number, vx: number, vy: number, yaw: number): boolean {
    return this.e.ww_player_set_input(this.handle, player, vx, vy, yaw) !== 0;
  }

  /**
   * The player presses use: the next step looks along its yaw for an edge with `on use`
   * handlers within 64 map units (docs/scripting.md "Edge events"); false for a stale handle.
   */
  usePlayer(player: number): boolean {
    return this.e.ww_player_use(this.handle, player) !== 0;
  }

  /** The player after the last step; undefined for a stale handle. */
  playerState(player: number): PlayerState | undefined {
    const ptr = this.core.scratch(Strides.player * 8);
    if (!this.e.ww_player_get_state(this.handle, player, ptr)) return undefined;
    const v = new Float64Array(this.e.memory.buffer, ptr, Strides.player);
    const F = PlayerField;
    return {
      x: v[F.X],
      y: v[F.Y],
      feet: v[F.Feet],
      verticalSpeed: v[F.VerticalSpeed],
      yaw: v[F.Yaw],
      sector: v[F.Sector],
      onGround: v[F.OnGround] !== 0,
      blocked: v[F.Blocked] !== 0,
    };
  }

  // ---- sector movers (include/ww/mover.h, docs/units.md "Sector movers") ----

  /**
   * Moves a sector's floor (Surface.Floor) or ceiling (Surface.Ceiling) to `height` at `speed`
   * map units per second from the next step on; `mode` (MoverMode) says what it does when it
   * would close on a body. False when the core refuses (bad sector, surface, height or speed).
   */
  moveSurface(sector: number, surface: number, height: number, speed: number, mode: number): boolean {
    return this.e.ww_world_move_surface(this.handle, sector, surface, height, speed, mode) !== 0;
  }

  /** Stops a moving surface where it is; false when it was not moving. */
  stopSurface(sector: number, surface: number): boolean {
    return this.e.ww_world_stop_surface(this.handle, sector, surface) !== 0;
  }

  /** The surface's height as the world has it (moved, else the level's); NaN for a bad sector or surface. */
  surfaceHeight(sector: number, surface: number): number {
    return this.e.ww_world_surface_height(this.handle, sector, surface);
  }

  surfaceMoving(sector: number, surface: number): boolean {
    return this.e.ww_world_surface_moving(this.handle, sector, surface) !== 0;
  }

  /**
   * Every surface a mover has moved (first moved first), MOVED_SURFACE_STRIDE numbers each
   * (MovedSurfaceField: sector, surface, height, moving); empty in a world where none ran.
   * `capacity`: the most to read (two per sector is all there can be).
   */
  movedSurfaces(capacity: number): Float64Array {
    const n = Math.max(1, capacity);
    const ptr = this.core.scratch(n * MOVED_SURFACE_STRIDE * 8);
    const written = this.e.ww_world_moved_surfaces(this.handle, ptr, n);
    return new Float64Array(this.e.memory.buffer, ptr, written * MOVED_SURFACE_STRIDE).slice();
  }

  /**
   * Every sector whose light the world changed (first set first), Strides.litSector numbers
   * each (LitSectorField: sector, light 0..255, fading 0/1); empty when none was set.
   */
  litSectors(capacity: number): Float64Array {
    const n = Math.max(1, capacity);
    const ptr = this.core.scratch(n * LIT_SECTOR_STRIDE * 8);
    const written = this.e.ww_world_lit_sectors(this.handle, ptr, n);
    return new Float64Array(this.e.memory.buffer, ptr, written * LIT_SECTOR_STRIDE).slice();
  }

  /** Sets a sector's light (0..255), at once or fading over `fadeTicks`; false when the core refuses it. */
  setSectorLight(sector: number, light: number, fadeTicks = 0): boolean {
    return this.e.ww_world_set_sector_light(this.handle, sector, light, fadeTicks) !== 0;
  }

  /** What the movers did in the last step (the core keeps one step's list), at most `capacity`. */
  moverEvents(capacity = 64): MoverEvent[] {
    const n = Math.max(1, capacity);
    const ptr = this.core.scratch(n * Strides.moverEvent * 8);
    const written = this.e.ww_world_mover_events(this.handle, ptr, n);
    const v = new Float64Array(this.e.memory.buffer, ptr, written * Strides.moverEvent);
    const F = MoverEventField;
    const events: MoverEvent[] = [];
    for (let i = 0; i < written; i++) {
      const at = i * Strides.moverEvent;
      events.push({
        sector: v[at + F.Sector],
        surface: v[at + F.Surface],
        kind: v[at + F.Kind],
        height: v[at + F.Height],
        unit: v[at + F.Unit],
        player: v[at + F.Player] !== 0,
      });
    }
    return events;
  }

  get unitCount(): number {
    return this.e.ww_world_unit_count(this.handle);
  }

  /** The 64-bit state hash (wwWorld_Hash) as 16 hex digits. */
  /** The script log since the last call (prints and runtime errors, in order); the call empties it. */
  takeScriptLog(): ScriptLogEntry[] {
    const size = this.e.ww_world_script_log(this.handle, 0, 0);
    if (size === 0) return [];
    const ptr = this.core.scratch(size);
    this.e.ww_world_script_log(this.handle, ptr, size);
    const bytes = new Uint8Array(this.e.memory.buffer, ptr, size).slice();
    this.e.ww_world_script_log_clear(this.handle);
    const view = new DataView(bytes.buffer);
    const entries: ScriptLogEntry[] = [];
    for (let at = 0; at + 16 <= size;) {
      const length = view.getUint32(at + 12, true);
      entries.push({
        tick: view.getUint32(at, true),
        kind: view.getUint32(at + 4, true) === 1 ? "error" : "print",
        line: view.getUint32(at + 8, true),
        text: utf8.decode(bytes.subarray(at + 16, at + 16 + length)),
      });
      at += 16 + ((length + 3) & ~3);
    }
    return entries;
  }

  /** Replaces the script breakpoints (instruction indices of the level's program); false when the core refuses. */
  setScriptBreakpoints(instructions: readonly number[]): boolean {
    const ptr = this.core.scratch(Math.max(4, 4 * instructions.length));
    new Uint32Array(this.e.memory.buffer, ptr, instructions.length).set(instructions);
    return this.e.ww_world_script_breakpoints(this.handle, ptr, 4 * instructions.length) === 1;
  }

  scriptPause(): ScriptPause {
    const ptr = this.core.scratch(16);
    this.e.ww_world_script_pause(this.handle, ptr);
    const v = new Uint32Array(this.e.memory.buffer, ptr, 4);
    const reasons = ["none", "breakpoint", "step"] as const;
    return { reason: reasons[v[0]] ?? "none", thread: v[1], instruction: v[2], line: v[3] };
  }

  /** The next line any script thread starts pauses the world (the debugger's Pause); false when there are no scripts or it is paused. */
  pauseScripts(): boolean {
    return this.e.ww_world_script_pause_next(this.handle) === 1;
  }

  /** Goes on from a pause (the rest of the paused tick); true when it paused again. */
  resumeScripts(how: ScriptResume): boolean {
    return this.e.ww_world_script_resume(this.handle, RESUME_CODES[how]) === 1;
  }

  scriptThreads(): ScriptThreadRecord[] {
    const n = this.e.ww_world_script_threads(this.handle, 0, 0);
    if (n === 0) return [];
    const ptr = this.core.scratch(36 * n);
    this.e.ww_world_script_threads(this.handle, ptr, n);
    const v = new Uint32Array(this.e.memory.buffer, ptr, 9 * n).slice();
    const threads: ScriptThreadRecord[] = [];
    for (let i = 0; i < n; i++) {
      const r = v.subarray(9 * i, 9 * i + 9);
      threads.push({
        id: r[0],
        state: r[1],
        waitArg: r[2],
        handler: r[3] === 0xffffffff ? -1 : r[3],
        parent: r[4],
        startTick: r[5],
        frames: r[6],
        function: r[7],
        line: r[8],
      });
    }
    return threads;
  }

  scriptFrames(thread: number): ScriptFrameRecord[] {
    const n = this.e.ww_world_script_frames(this.handle, thread, 0, 0);
    if (n === 0) return [];
    const ptr = this.core.scratch(16 * n);
    this.e.ww_world_script_frames(this.handle, thread, ptr, n);
    const v = new Uint32Array(this.e.memory.buffer, ptr, 4 * n).slice();
    const frames: ScriptFrameRecord[] = [];
    for (let i = 0; i < n; i++) frames.push({ function: v[4 * i], instruction: v[4 * i + 1], line: v[4 * i + 2], localCount: v[4 * i + 3] });
    return frames;
  }

  /** The locals of a thread's frame (0 the top), or the level globals with `frame` "globals". */
  scriptValues(thread: number, frame: number | "globals"): ScriptValueText[] {
    const index = frame === "globals" ? 0xffffffff : frame;
    const size = this.e.ww_world_script_values(this.handle, thread, index, 0, 0);
    if (size === 0) return [];
    const ptr = this.core.scratch(size);
    this.e.ww_world_script_values(this.handle, thread, index, ptr, size);
    const bytes = new Uint8Array(this.e.memory.buffer, ptr, size).slice();
    const view = new DataView(bytes.buffer);
    const values: ScriptValueText[] = [];
    for (let at = 0; at + 8 <= size;) {
      const length = view.getUint32(at + 4, true);
      values.push({ type: view.getUint32(at, true), text: utf8.decode(bytes.subarray(at + 8, at + 8 + length)) });
      at += 8 + ((length + 3) & ~3);
    }
    return values;
  }

  scriptStats(): ScriptStats {
    const ptr = this.core.scratch(24);
    this.e.ww_world_script_stats(this.handle, ptr);
    const v = new Uint32Array(this.e.memory.buffer, ptr, 6);
    return { threads: v[0], waiting: v[1], bytes: v[2], handlers: v[3], functions: v[4], codeWords: v[5] };
  }

  hash(): string {
    const hex = (n: number) => (n >>> 0).toString(16).padStart(8, "0");
    return hex(this.e.ww_world_hash_hi(this.handle)) + hex(this.e.ww_world_hash_lo(this.handle));
  }

  /** Up to `count` unit records (STATE_STRIDE numbers each, creation order) into `out`; returns the number written. */
  states(out: Float64Array, count: number): number {
    const ptr = this.core.scratch(Math.max(1, count) * STATE_STRIDE * 8);
    const written = this.e.ww_world_get_states(this.handle, ptr, count);
    // The call may grow memory: take the view afterwards.
    out.set(new Float64Array(this.e.memory.buffer, ptr, written * STATE_STRIDE));
    return written;
  }

  /** Live collision records, COLLISION_STRIDE numbers each (see CollisionField). */
  collisions(capacity: number): Int32Array {
    const ptr = this.core.scratch(Math.max(1, capacity) * COLLISION_STRIDE * 4);
    const n = this.e.ww_world_get_collisions(this.handle, ptr, Math.max(1, capacity));
    return new Int32Array(this.e.memory.buffer, ptr, n * COLLISION_STRIDE).slice();
  }

  counters(): WorldCounters {
    const ptr = this.core.scratch(Strides.counter * 8);
    this.e.ww_world_counters(this.handle, ptr);
    const v = new Float64Array(this.e.memory.buffer, ptr, Strides.counter);
    const F = CounterField;
    return {
      tick: v[F.Tick],
      units: v[F.Units],
      pathsSolved: v[F.PathsSolved],
      pathsQueued: v[F.PathsQueued],
      collisions: v[F.Collisions],
      blockedMoves: v[F.BlockedMoves],
      repaths: v[F.Repaths],
      worstOverlap: v[F.WorstOverlap],
    };
  }

  /** The unit's path corners not yet reached, x y pairs, the next one first. */
  unitPath(unit: number): Float64Array {
    return this.readPoints((ptr) => this.e.ww_unit_get_path(this.handle, unit, ptr, Limits.maxPathPoints), Limits.maxPathPoints);
  }

  /** The navigation mesh's counts. */
  navMeshInfo(): NavMeshInfo {
    const ptr = this.core.scratch(16);
    this.e.ww_world_nav_info(this.handle, ptr);
    const v = new Uint32Array(this.e.memory.buffer, ptr, 4);
    return { triangles: v[0], unmeshedSectors: v[1], unlinkedPortals: v[2], rebuiltSectors: v[3] };
  }

  /** Twice the summed area of a sector's triangles (an exact integer); -1 for a bad sector. */
  navSectorDoubleArea(sector: number): number {
    return this.e.ww_world_nav_sector_area(this.handle, sector);
  }

  /** The path a unit of this size would get from (x0, y0) to (x1, y1), x y pairs, the goal last; empty: no path. */
  findPath(x0: number, y0: number, x1: number, y1: number, radius: number, height: number, step: number): Float64Array {
    return this.readPoints(
      (ptr) => this.e.ww_world_find_path(this.handle, x0, y0, x1, y1, radius, height, step, ptr, Limits.maxPathPoints),
      Limits.maxPathPoints,
    );
  }

  /**
   * The narrowest portal on the widest route from (x0, y0) to (x1, y1) for a
   * body of this height and step height (wwWorld_GetRouteNarrowest): every
   * body wider than `width` is refused on every route. Undefined: no route at
   * any width. Within one sector: width Infinity, sectors -1.
   */
  routeNarrowest(x0: number, y0: number, x1: number, y1: number, height: number, step: number): RouteNarrowest | undefined {
    const ptr = this.core.scratch(40);
    if (!this.e.ww_world_route_narrowest(this.handle, x0, y0, x1, y1, height, step, ptr)) return undefined;
    const v = new Float64Array(this.e.memory.buffer, ptr, 5);
    return { width: v[0], sectors: [v[1], v[2]], x: v[3], y: v[4] };
  }

  /** A group's formation width across its facing (0 before its first order); NaN for a stale group. */
  groupWidth(group: number): number {
    return this.e.ww_group_width(this.handle, group);
  }

  /** The unit's predicted positions, x y pairs, oldest first. */
  unitPredictions(unit: number): Float64Array {
    return this.readPoints((ptr) => this.e.ww_unit_get_predictions(this.handle, unit, ptr, Limits.predictionCount), Limits.predictionCount);
  }

  /** What the unit is doing beyond its state record; undefined when it is not alive. */
  unitInfo(unit: number): UnitInfo | undefined {
    const ptr = this.core.scratch(Strides.info * 8);
    if (!this.e.ww_unit_get_info(this.handle, unit, ptr)) return undefined;
    const v = new Float64Array(this.e.memory.buffer, ptr, Strides.info);
    const F = InfoField;
    return {
      orderKind: ORDER_KINDS[v[F.OrderKind]] ?? "none",
      orderIndex: v[F.OrderIndex],
      orderCount: v[F.OrderCount],
      cornersLeft: v[F.CornersLeft],
      group: v[F.Group],
      groupIndex: v[F.GroupIndex],
      slot: Number.isNaN(v[F.SlotX]) ? null : { x: v[F.SlotX], y: v[F.SlotY] },
    };
  }

  /** The whole simulation state as bytes (not the level); undefined when the core could not write it. */
  snapshot(): Uint8Array | undefined {
    const size = this.e.ww_world_snapshot_size(this.handle);
    const ptr = this.core.scratch(size);
    const written = this.e.ww_world_snapshot(this.handle, ptr, size);
    return written === 0 ? undefined : new Uint8Array(this.e.memory.buffer, ptr, written).slice();
  }

  /** Replaces the state with a snapshot; returns the wwRestoreError (0 ok, the state unchanged otherwise). */
  /** Adds a move (packMove's words) to the world's library under `name`; its index, -1 when the core refuses it. */
  addMove(words: Float64Array, name: string): number {
    const nameBytes = new TextEncoder().encode(name);
    const wordBytes = words.byteLength;
    const ptr = this.core.scratch(wordBytes + nameBytes.byteLength + 8);
    new Float64Array(this.e.memory.buffer, ptr, words.length).set(words);
    new Uint8Array(this.e.memory.buffer, ptr + wordBytes, nameBytes.byteLength).set(nameBytes);
    return this.e.ww_world_add_move(this.handle, ptr, wordBytes, ptr + wordBytes, nameBytes.byteLength);
  }

  /** Replaces library move `index` with these words and name (its own or a free one); `index`, -1 when the core refuses. */
  setMove(index: number, words: Float64Array, name: string): number {
    const nameBytes = new TextEncoder().encode(name);
    const wordBytes = words.byteLength;
    const ptr = this.core.scratch(wordBytes + nameBytes.byteLength + 8);
    new Float64Array(this.e.memory.buffer, ptr, words.length).set(words);
    new Uint8Array(this.e.memory.buffer, ptr + wordBytes, nameBytes.byteLength).set(nameBytes);
    return this.e.ww_world_set_move(this.handle, index, ptr, wordBytes, ptr + wordBytes, nameBytes.byteLength);
  }

  /** Keeps the library's first `count` moves; units playing a dropped one stop playing it. */
  truncateMoves(count: number): boolean {
    return this.e.ww_world_truncate_moves(this.handle, count) !== 0;
  }

  /** The unit plays library move `move` from the next tick (its character does; the first play gives it one). */
  playMove(unit: number, move: number): boolean {
    return this.e.ww_unit_play_move(this.handle, unit, move) !== 0;
  }

  /**
   * The units' characters now, UNIT_CHARACTER_STRIDE numbers each (UnitCharacterField:
   * unit handle, playing move or -1, then per body x, y, z in map units and a quaternion).
   */
  unitCharacters(capacity = 64): Float64Array {
    const n = Math.max(1, capacity);
    const ptr = this.core.scratch(n * UNIT_CHARACTER_STRIDE * 8);
    const written = this.e.ww_world_unit_characters(this.handle, ptr, n);
    return new Float64Array(this.e.memory.buffer, ptr, written * UNIT_CHARACTER_STRIDE).slice();
  }

  restore(bytes: Uint8Array): number {
    const ptr = this.core.scratch(Math.max(1, bytes.byteLength));
    new Uint8Array(this.e.memory.buffer, ptr, bytes.byteLength).set(bytes);
    return this.e.ww_world_restore(this.handle, ptr, bytes.byteLength);
  }

  /** Frees the world (not its level). Safe to call twice. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.e.ww_world_destroy(this.handle);
  }

  private readPoints(read: (ptr: number) => number, capacity: number): Float64Array {
    const ptr = this.core.scratch(capacity * 16);
    const n = read(ptr);
    return new Float64Array(this.e.memory.buffer, ptr, n * 2).slice();
  }

  /** Copies order points into scratch memory; returns the pointer. */
  private points(points: readonly { x: number; y: number }[]): number {
    const ptr = this.core.scratch(Math.max(1, points.length) * 16);
    const view = new Float64Array(this.e.memory.buffer, ptr, points.length * 2);
    points.forEach((p, i) => {
      view[2 * i] = p.x;
      view[2 * i + 1] = p.y;
    });
    return ptr;
  }
}
