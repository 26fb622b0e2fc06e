// A level document running in the wasm core: the unit simulation of
// docs/units.md, built from the document's unit things and groups. DOM-free:
// the CLI and tests run it in Node, the worker runs the same class.
//
// The document is trusted here (validate it first: validateLevel / loadLevel);
// a refusal by the core is then a bug and throws SimulationError.

import type { Core, CoreLevel } from "../core/core";
import {
  CoreWorld,
  FormationShape,
  GroupDefDefaults,
  MoverMode,
  RestoreError,
  STATE_STRIDE,
  Surface,
  type GroupDef,
  type MoverEvent,
  type PlayerState,
  type RouteNarrowest,
  type UnitDef,
  type ScriptLogEntry,
  type ScriptStats,
  type UnitInfo,
  type WorldCounters,
} from "../core/world";
import { packLevel } from "../level/pack";
import { packMove } from "../level/packMove";
import { UNIT_DEFAULTS, type GroupId, type LevelDocument, type OrderPoint, type Thing, type UnitGroup, type UnitOrder } from "../level/types";

export {
  CollisionField,
  CollisionState,
  COLLISION_STRIDE,
  StateField,
  STATE_STRIDE,
  UnitState,
  type UnitInfo,
  type ScriptLogEntry,
  type ScriptStats,
} from "../core/world";
export {
  MOVED_SURFACE_STRIDE,
  MovedSurfaceField,
  LIT_SECTOR_STRIDE,
  LitSectorField,
  UNIT_CHARACTER_STRIDE,
  UNIT_CHARACTER_BODY_WORDS,
  UNIT_CHARACTER_SHAPE_WORDS,
  UnitCharacterField,
  MAP_UNITS_PER_METRE,
} from "../core/world";

/** The state a frame gives a document unit a script removed (remove_unit): not a core state. */
export const UNIT_GONE = -1;

/**
 * A sector mover started by hand (the engine's moveSurface, before scripts drive them):
 * the sector's floor or ceiling goes to `height` at `speed` map units per second; `mode`
 * (default "reverse", a Doom door) says what it does when it would close on a body.
 */
export interface SurfaceMove {
  sector: number;
  surface: "floor" | "ceiling";
  height: number;
  speed: number;
  mode?: "reverse" | "wait" | "crush";
}

const MOVER_MODES = { reverse: MoverMode.Reverse, wait: MoverMode.Wait, crush: MoverMode.Crush } as const;

const FORMATION_SHAPES = { none: FormationShape.None, line: FormationShape.Line, box: FormationShape.Box, wedge: FormationShape.Wedge } as const;
const DEGREES = Math.PI / 180;

const RESTORE_ERRORS: Record<number, string> = {
  [RestoreError.Truncated]: "the snapshot is truncated",
  [RestoreError.BadMagic]: 'the bytes are not a snapshot (no "WWSN" magic)',
  [RestoreError.BadVersion]: "the snapshot has an unsupported version",
  [RestoreError.BadValue]: "the snapshot holds a value out of range",
  [RestoreError.OutOfMemory]: "the core ran out of memory restoring the snapshot",
  [RestoreError.BadWorld]: "the world is no longer valid",
};

export interface SimulationOptions {
  /**
   * Seeds the core's random source (ww_world_set_seed; a whole number from 0 to
   * 2^32 - 1, default 0). Units stuck in a jam draw their escape from it, so two
   * seeds can give different runs; the same seed always gives the same run.
   */
  seed?: number;
  /**
   * Runs on this loaded level instead of loading the document's own (the engine
   * worker's level, kept in sync by in-place patches). The simulation does not
   * own it: destroy() leaves it, and the owner calls useLevel after a patch.
   */
  level?: CoreLevel;
}

/** The core's counters after the last step (wwWorldCounters). */
export type SimulationCounters = WorldCounters;

/** The core refused something the validated document asked for. */
export class SimulationError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "SimulationError";
  }
}

export class Simulation {
  private destroyed = false;

  /** The walk-mode player's handle, 0 when the world has none. */
  private player = 0;

  /** The names of the world's move library, in library order (a play order names its move). */
  private moveNames: string[] = [];
  /** The packed words of each library move, to see which ones an edit changed. */
  private moveWords: Float64Array[] = [];

  /** Group handles by document group id (see groupKey), for units added by live edits. */
  private groupHandles = new Map<string, number>();

  private constructor(
    private readonly core: Core,
    private level: CoreLevel,
    /** Whether destroy() frees the level (false for a level given in SimulationOptions.level). */
    private ownsLevel: boolean,
    private readonly world: CoreWorld,
    /** Unit handles in document order (creation order until a live edit adds or removes units). */
    private readonly units: number[],
    /** For unit i, the index of its thing in `document.things`. */
    readonly unitThings: number[],
    readonly seed: number,
  ) {}

  /**
   * Loads the level into `core`, creates a world and, in thing order, one unit
   * per thing of type "unit"; then groups get their members and every order
   * is given (unit orders first, then group orders, which replace them).
   */
  static create(core: Core, document: LevelDocument, options: SimulationOptions = {}): Simulation {
    const ownsLevel = !options.level;
    const level = options.level ?? core.loadLevel(packLevel(document));
    const world = CoreWorld.create(core, level);
    if (!world) {
      if (ownsLevel) level.destroy();
      throw new SimulationError("the core could not create a world (more than 16 simulations alive at once?)");
    }
    let simulation: Simulation | undefined;
    try {
      const seed = options.seed ?? 0;
      if (!Number.isInteger(seed) || seed < 0 || seed > 0xffffffff) throw new RangeError(`seed must be a whole number from 0 to 4294967295, got ${seed}`);
      if (seed !== 0 && !world.setSeed(seed)) throw new SimulationError("the core refused the seed");
      const groups = new Map<string, number>();
      for (const group of document.groups ?? []) groups.set(groupKey(group.id), createGroup(world, group));
      const units: number[] = [];
      const unitThings: number[] = [];
      document.things.forEach((thing, index) => {
        if (thing.type !== "unit") return;
        units.push(createUnit(world, thing, index, groups));
        unitThings.push(index);
      });
      simulation = new Simulation(core, level, ownsLevel, world, units, unitThings, seed);
      simulation.groupHandles = groups;
      simulation.addMoves(document);
      units.forEach((unit, i) => {
        const order = document.things[unitThings[i]].order;
        if (order) simulation!.order(unit, order, `$.things[${unitThings[i]}].order`);
      });
      for (const group of document.groups ?? []) {
        const handle = groups.get(groupKey(group.id))!;
        // A group nobody joined has nothing to move (the validator warns).
        const hasMembers = document.things.some((t) => t.type === "unit" && t.unit?.group !== undefined && groupKey(t.unit.group) === groupKey(group.id));
        if (group.order && hasMembers && !world.groupMoveTo(handle, group.order.to.x, group.order.to.y)) {
          throw new SimulationError(`the core refused group ${JSON.stringify(group.id)}'s move order`);
        }
      }
      return simulation;
    } catch (error) {
      if (simulation) simulation.destroy();
      else {
        world.destroy();
        if (ownsLevel) level.destroy();
      }
      throw error;
    }
  }

  /** A world with no units on a loaded level it does not own (walk mode without the preview); `document` gives its move library. */
  static empty(core: Core, level: CoreLevel, document?: LevelDocument): Simulation {
    const world = CoreWorld.create(core, level);
    if (!world) throw new SimulationError("the core could not create a world (more than 16 simulations alive at once?)");
    const simulation = new Simulation(core, level, false, world, [], [], 0);
    if (document) simulation.addMoves(document);
    return simulation;
  }

  /** The document's moves, in its order, as the world's library (units and scripts play them by name). */
  private addMoves(document: LevelDocument): void {
    for (const move of document.moves ?? []) this.appendMove(move.name, packMove(move));
  }

  private appendMove(name: string, words: Float64Array): void {
    if (this.world.addMove(words, name) < 0) throw new SimulationError(`the core refused move ${JSON.stringify(name)} of the level's library`);
    this.moveNames.push(name);
    this.moveWords.push(words);
  }

  /**
   * Makes the world's library the document's moves (the editor's live edit of the
   * library): a move edited or renamed in place is replaced where it is, and a unit
   * playing it drives toward its new keys from the next tick; when moves were added,
   * deleted or reordered, the library is cut where the names first differ and the rest
   * added again (units playing a move past that point stop playing it). Returns how many
   * library entries changed; throws SimulationError when the core refuses a move.
   */
  setMoves(document: LevelDocument): number {
    this.check();
    const next = (document.moves ?? []).map((move) => ({ name: move.name, words: packMove(move) }));
    let changed = 0;
    let keep = Math.min(next.length, this.moveNames.length);
    if (next.length !== this.moveNames.length) {
      keep = 0;
      while (keep < next.length && keep < this.moveNames.length && next[keep].name === this.moveNames[keep]) keep++;
    }
    for (let i = 0; i < keep; i++) {
      if (next[i].name === this.moveNames[i] && sameWords(next[i].words, this.moveWords[i])) continue;
      // Refused when another move still holds the name (two moves swapped): cut here.
      if (this.world.setMove(i, next[i].words, next[i].name) !== i) {
        keep = i;
        break;
      }
      this.moveNames[i] = next[i].name;
      this.moveWords[i] = next[i].words;
      changed++;
    }
    if (keep < this.moveNames.length) {
      if (!this.world.truncateMoves(keep)) throw new SimulationError("the core refused to cut the move library");
      changed += this.moveNames.length - keep;
      this.moveNames.length = keep;
      this.moveWords.length = keep;
    }
    for (let i = keep; i < next.length; i++) {
      this.appendMove(next[i].name, next[i].words);
      changed++;
    }
    return changed;
  }

  /** The units' characters now (UNIT_CHARACTER_STRIDE numbers each: unit handle, move, bodies in map units). */
  unitCharacters(): Float64Array {
    this.check();
    return this.world.unitCharacters();
  }

  get unitCount(): number {
    return this.units.length;
  }

  // ---- The walk-mode player (docs/units.md, "The player") ----

  /** Puts the player in the world at (x, y), feet on the floor there, facing `yaw`; replaces an earlier one. */
  createPlayer(x: number, y: number, yaw: number): void {
    this.check();
    const handle = this.world.createPlayer({ x, y, yaw });
    if (handle === 0) throw new SimulationError(`the core refused a player at (${x}, ${y})`);
    this.player = handle;
  }

  destroyPlayer(): void {
    this.check();
    if (this.player) this.world.destroyPlayer(this.player);
    this.player = 0;
  }

  /** The player's move for the next ticks: map units per second, yaw in radians. */
  setPlayerInput(vx: number, vy: number, yaw: number): void {
    this.check();
    if (!this.player || !this.world.setPlayerInput(this.player, vx, vy, yaw)) throw new SimulationError("there is no player in the world to move");
  }

  /** The player presses use (a Doom door or switch), seen on the next step. */
  usePlayer(): void {
    this.check();
    if (!this.player || !this.world.usePlayer(this.player)) throw new SimulationError("there is no player in the world to use anything");
  }

  /** The player after the last step; undefined when the world has none. */
  playerState(): PlayerState | undefined {
    this.check();
    return this.player ? this.world.playerState(this.player) : undefined;
  }

  // ---- Sector movers (docs/units.md, "Sector movers") ----

  /** Starts a surface moving from the next tick on; throws SimulationError when the core refuses it. */
  moveSurface(move: SurfaceMove): void {
    this.check();
    const surface = move.surface === "floor" ? Surface.Floor : Surface.Ceiling;
    const mode = MOVER_MODES[move.mode ?? "reverse"];
    if (mode === undefined || !this.world.moveSurface(move.sector, surface, move.height, move.speed, mode)) {
      throw new SimulationError(
        `the core refused to move the ${move.surface} of sector ${move.sector} to ${move.height} at ${move.speed} map units per second` +
          ` (mode ${move.mode ?? "reverse"}): the sector must exist, the height be within ±2^20 and the speed above 0`,
      );
    }
  }

  /** Every moved surface now, MOVED_SURFACE_STRIDE numbers each (sector, surface, height, moving); empty when none moved. */
  movedSurfaces(): Float64Array {
    this.check();
    return this.world.movedSurfaces(2 * this.level.sectorCount);
  }

  /** Every sector whose light the world changed, LIT_SECTOR_STRIDE numbers each (sector, light, fading); empty when none was. */
  litSectors(): Float64Array {
    this.check();
    return this.world.litSectors(this.level.sectorCount);
  }

  /** What the movers did in the last step (REACHED, STOPPED, REVERSED, BLOCKED, CRUSHED: MoverEventKind). */
  moverEvents(): MoverEvent[] {
    this.check();
    return this.world.moverEvents(256);
  }

  /** The surface's height in this world (moved, or the level's). */
  surfaceHeight(sector: number, surface: "floor" | "ceiling"): number {
    this.check();
    return this.world.surfaceHeight(sector, surface === "floor" ? Surface.Floor : Surface.Ceiling);
  }

  /** Ticks stepped so far. */
  get tick(): number {
    return this.counters().tick;
  }

  /** The core world, for the script debugger (web/src/engine/scriptDebugger.ts): breakpoints, pause, inspection. */
  get scriptWorld(): CoreWorld {
    this.check();
    return this.world;
  }

  /** Advances `ticks` fixed ticks (1/60 s each). */
  step(ticks = 1): void {
    this.check();
    if (!Number.isInteger(ticks) || ticks < 0 || ticks > 0xffffffff) throw new RangeError(`step: ticks must be a whole number >= 0, got ${ticks}`);
    this.world.step(ticks);
  }

  /** The 64-bit state hash (wwWorld_Hash) as 16 hex digits. */
  hash(): string {
    this.check();
    return this.world.hash();
  }

  /** The scripts' prints and runtime errors since the last call (docs/scripting.md). */
  takeScriptLog(): ScriptLogEntry[] {
    this.check();
    return this.world.takeScriptLog();
  }

  scriptStats(): ScriptStats {
    this.check();
    return this.world.scriptStats();
  }

  /**
   * A copy of every unit's state, STATE_STRIDE numbers per unit in creation
   * order (x, y, heading, speed, state, sector, flags, handle: see StateField).
   * After live edits (removeUnit, insertUnit) this is the core's slot order;
   * match records to units by handle (see handles()).
   */
  states(out: Float64Array = new Float64Array(this.units.length * STATE_STRIDE)): Float64Array {
    this.check();
    const n = this.units.length;
    if (out.length < n * STATE_STRIDE) throw new RangeError(`states: the output holds ${out.length} numbers, ${n * STATE_STRIDE} needed`);
    this.world.states(out, n);
    return out;
  }

  /**
   * Every live unit's state in the core's slot order, STATE_STRIDE numbers each: the
   * document's units and those scripts spawned (docs/scripting.md, spawn_unit), without
   * those scripts removed. Match records to document units by handle (see handles()).
   */
  allStates(): Float64Array {
    this.check();
    const n = this.counters().units;
    const out = new Float64Array(n * STATE_STRIDE);
    this.world.states(out, n);
    return out;
  }

  counters(): SimulationCounters {
    this.check();
    return this.world.counters();
  }

  /** The whole simulation state as bytes (not the level): for rewind and replay. */
  snapshot(): Uint8Array {
    this.check();
    const bytes = this.world.snapshot();
    if (!bytes) throw new SimulationError("the core could not write a snapshot");
    return bytes;
  }

  /** Replaces the state with a snapshot of this level's simulation; throws (leaving the state as it was) on bad bytes. */
  restore(bytes: Uint8Array): void {
    this.check();
    const code = this.world.restore(bytes);
    if (code !== RestoreError.Ok) throw new SimulationError(`restore failed: ${RESTORE_ERRORS[code] ?? `error ${code}`}`);
  }

  // ---- Live edits and debug reads (the editor's preview, sim/preview.ts) ----
  // Unit i below is the i-th unit thing of the document, whatever core slot it has.

  /** Unit handles in document order. */
  handles(): readonly number[] {
    return this.units;
  }

  /** Swaps in the level of an edited document (ww_world_set_level): units keep their state, affected ones repath. */
  setLevel(document: LevelDocument): void {
    this.check();
    const next = this.core.loadLevel(packLevel(document));
    if (!this.world.setLevel(next)) {
      next.destroy();
      throw new SimulationError("the core refused the edited level for the running simulation");
    }
    if (this.ownsLevel) this.level.destroy();
    this.level = next;
    this.ownsLevel = true;
  }

  /**
   * Runs on `level` from now on (not owned), or on the same level after it was
   * patched in place (wwWorld_SetLevel with the same level rebuilds the portal
   * graph and repaths the moving units); throws SimulationError when refused.
   */
  useLevel(level: CoreLevel): void {
    this.check();
    if (!this.world.setLevel(level)) throw new SimulationError("the core refused the edited level for the running simulation");
    if (this.ownsLevel && level !== this.level) this.level.destroy();
    this.level = level;
    this.ownsLevel = false;
  }

  /** Creates a unit for `thing` (at `document.things[thingIndex]`) as unit number `at`, with its order. */
  insertUnit(at: number, thing: Thing, thingIndex: number): void {
    this.check();
    const handle = createUnit(this.world, thing, thingIndex, this.groupHandles);
    this.units.splice(at, 0, handle);
    this.unitThings.splice(at, 0, thingIndex);
    if (thing.order) this.order(handle, thing.order, `$.things[${thingIndex}].order`);
  }

  removeUnit(at: number): void {
    this.check();
    this.world.destroyUnit(this.units[at]);
    this.units.splice(at, 1);
    this.unitThings.splice(at, 1);
  }

  /** Renumbers unit i's thing after things were inserted or removed before it. */
  setThingIndex(unit: number, thingIndex: number): void {
    this.unitThings[unit] = thingIndex;
  }

  /** Changes unit i's movement definition in place (ww_unit_set_def); throws SimulationError when refused. */
  setUnitFields(unit: number, thing: Thing): void {
    this.check();
    if (!this.world.setUnitDef(this.units[unit], unitDef(thing, this.unitThings[unit], 0))) {
      throw new SimulationError(`the core refused the edited unit at $.things[${this.unitThings[unit]}] (check its radii and speeds)`);
    }
  }

  /** Gives unit i an order now; no order means stop. */
  giveOrder(unit: number, order: UnitOrder | undefined): void {
    this.check();
    this.order(this.units[unit], order ?? { kind: "stop" }, `unit ${unit}`);
  }

  /** Orders a document group to move (formed, ww_group_move_to); throws when the group is unknown or refused. */
  giveGroupOrder(group: GroupId, to: OrderPoint): void {
    this.check();
    const handle = this.groupHandles.get(groupKey(group));
    if (handle === undefined || !this.world.groupMoveTo(handle, to.x, to.y)) {
      throw new SimulationError(`the core refused a move order for group ${JSON.stringify(group)}`);
    }
  }

  /** Creates a document group (no members yet) for live edits; throws when the core refuses it. */
  createGroup(group: UnitGroup): void {
    this.check();
    this.groupHandles.set(groupKey(group.id), createGroup(this.world, group));
  }

  /** Changes a group's formation in place (ww_group_set_def): a moving formation takes its new slots at once. */
  setGroupFormation(group: UnitGroup): void {
    this.check();
    if (!this.world.setGroupDef(this.groupHandle(group.id), groupDef(group))) {
      throw new SimulationError(`the core refused the edited formation of group ${JSON.stringify(group.id)}`);
    }
  }

  /** Destroys a document group; its members leave it (those it moved in formation stop). */
  destroyGroup(id: GroupId): void {
    this.check();
    this.world.destroyGroup(this.groupHandle(id));
    this.groupHandles.delete(groupKey(id));
  }

  /** Moves unit i from group `from` to group `to` (undefined: none), keeping its state. */
  setUnitGroup(unit: number, from: GroupId | undefined, to: GroupId | undefined): void {
    this.check();
    const handle = this.units[unit];
    if (from !== undefined && this.groupHandles.has(groupKey(from))) this.world.removeFromGroup(this.groupHandle(from), handle);
    if (to !== undefined && !this.world.addToGroup(this.groupHandle(to), handle)) {
      throw new SimulationError(`the core refused unit ${unit} joining group ${JSON.stringify(to)}`);
    }
  }

  private groupHandle(id: GroupId): number {
    const handle = this.groupHandles.get(groupKey(id));
    if (handle === undefined) throw new SimulationError(`the preview has no group ${JSON.stringify(id)}`);
    return handle;
  }

  /** The narrowest portal on the widest route between two points (CoreWorld.routeNarrowest); undefined: no route. */
  routeNarrowest(from: OrderPoint, to: OrderPoint, height: number, step: number): RouteNarrowest | undefined {
    this.check();
    return this.world.routeNarrowest(from.x, from.y, to.x, to.y, height, step);
  }

  /** The sector of the level under (x, y), -1 outside every sector. */
  sectorAt(x: number, y: number): number {
    this.check();
    return this.level.sectorAt(x, y);
  }

  /** A document group's formation width across its facing, as laid out by its last order (0 before one). */
  groupWidth(id: GroupId): number {
    this.check();
    return this.world.groupWidth(this.groupHandle(id));
  }

  /** Unit i's path corners not yet reached, x y pairs, the next one first. */
  unitPath(unit: number): Float64Array {
    this.check();
    return this.world.unitPath(this.units[unit]);
  }

  /** Unit i's predicted positions, x y pairs, oldest first. */
  unitPredictions(unit: number): Float64Array {
    this.check();
    return this.world.unitPredictions(this.units[unit]);
  }

  /** What unit i is doing beyond its state record (ww_unit_get_info). */
  unitInfo(unit: number): UnitInfo {
    this.check();
    const info = this.world.unitInfo(this.units[unit]);
    if (!info) throw new SimulationError(`unit ${unit} is not alive in the core`);
    return info;
  }

  /** Live collision records, COLLISION_STRIDE numbers each: unit handle a, unit handle b, state, cooperation, immediate, ticksAhead. */
  collisions(): Int32Array {
    this.check();
    return this.world.collisions(this.counters().collisions);
  }

  /** Frees the world and the level in the core. Safe to call twice. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.world.destroy();
    if (this.ownsLevel) this.level.destroy();
  }

  private order(unit: number, order: UnitOrder, path: string): void {
    const w = this.world;
    let ok: boolean;
    switch (order.kind) {
      case "move":
        ok = w.moveTo(unit, order.to.x, order.to.y);
        break;
      case "waypoints":
        ok = w.followWaypoints(unit, order.points);
        break;
      case "patrol":
        ok = w.patrol(unit, order.points, order.mode === "pingpong" ? "pingpong" : "loop");
        break;
      case "stop":
        ok = w.stop(unit);
        break;
      case "hold":
        ok = w.hold(unit);
        break;
      case "play": {
        // The same core path as a script's play (wwUnit_PlayMove): the movement order stays.
        const index = this.moveNames.indexOf(order.move);
        if (index < 0) throw new SimulationError(`the order at ${path} plays move ${JSON.stringify(order.move)}, which the level's library does not have`);
        ok = w.playMove(unit, index);
        break;
      }
    }
    if (!ok) throw new SimulationError(`the core refused the order at ${path}`);
  }

  private check(): void {
    if (this.destroyed) throw new SimulationError("the simulation was destroyed");
  }
}

/** A document group id as a map key: 1 and "1" are two groups. */
export function groupKey(id: GroupId): string {
  return typeof id === "number" ? `n${id}` : `s${id}`;
}

/** A document group's wwGroupDef: its formation, the core's defaults for what it leaves out. */
function groupDef(group: UnitGroup): GroupDef {
  const f = group.formation;
  return {
    shape: f ? FORMATION_SHAPES[f.shape] : FORMATION_SHAPES.none,
    spacing: f?.spacing ?? GroupDefDefaults.spacing,
    turnRate: f?.turnRate ?? GroupDefDefaults.turnRate,
    facing: (f?.facing ?? 0) * DEGREES,
  };
}

function createGroup(world: CoreWorld, group: UnitGroup): number {
  const handle = world.createGroup(groupDef(group));
  if (handle === 0) throw new SimulationError(`the core refused group ${JSON.stringify(group.id)}`);
  return handle;
}

function createUnit(world: CoreWorld, thing: Thing, index: number, groups: Map<string, number>): number {
  const group = thing.unit?.group === undefined ? 0 : (groups.get(groupKey(thing.unit.group)) ?? 0);
  const handle = world.createUnit(unitDef(thing, index, group));
  if (handle === 0) throw new SimulationError(`the core refused the unit at $.things[${index}]`);
  return handle;
}

/** A unit thing's wwUnitDef: the document's fields over UNIT_DEFAULTS, its thing index as the user tag. */
function unitDef(thing: Thing, index: number, group: number): UnitDef {
  const u = { ...UNIT_DEFAULTS, ...thing.unit };
  return {
    x: thing.x,
    y: thing.y,
    heading: thing.angle * DEGREES,
    hardRadius: u.hardRadius,
    softRadius: u.softRadius,
    height: u.height,
    stepHeight: u.stepHeight,
    maxSpeed: u.maxSpeed,
    acceleration: u.acceleration,
    deceleration: u.deceleration,
    turnRate: u.turnRate,
    turnRadius: u.turnRadius,
    arriveDistance: u.arriveDistance,
    priority: u.priority,
    group,
    userTag: index,
  };
}

function sameWords(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}
