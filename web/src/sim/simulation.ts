// A level document running in the wasm core: the unit simulation of
// docs/units.md, built from the document's unit things and groups. DOM-free:
// the CLI and tests run it in Node, the worker runs the same class.
//
// The document is trusted here (validate it first: validateLevel / loadLevel);
// a refusal by the core is then a bug and throws SimulationError.

import type { Core, CoreExports, CoreLevel } from "../core/core";
import { packLevel } from "../level/pack";
import { UNIT_DEFAULTS, type GroupId, type LevelDocument, type OrderPoint, type Thing, type UnitGroup, type UnitOrder } from "../level/types";

/** wwUnitState: the movement state of a unit. */
export const UnitState = {
  Idle: 0,
  WaitingForPath: 1,
  Moving: 2,
  IncrementWaypoint: 3,
  ReachedGoal: 4,
  Holding: 5,
  PathFailed: 6,
} as const;
export type UnitState = (typeof UnitState)[keyof typeof UnitState];

/** Numbers per unit in `states()`: x, y, heading, speed, state, sector, flags, handle. */
export const STATE_STRIDE = 8;
export const StateField = { X: 0, Y: 1, Heading: 2, Speed: 3, State: 4, Sector: 5, Flags: 6, Handle: 7 } as const;

/** Numbers per record in `collisions()`. */
export const COLLISION_STRIDE = 6;
export const CollisionField = { A: 0, B: 1, State: 2, Cooperation: 3, Immediate: 4, TicksAhead: 5 } as const;
/** wwCollisionState. */
export const CollisionState = { Unresolved: 0, Resolving: 1, Resolved: 2 } as const;
const PATH_CAPACITY = 24; // WW_MAX_PATH_POINTS
const PREDICTION_CAPACITY = 8; // WW_PREDICTION_COUNT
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

const FORMATION_SHAPES = { none: 0, line: 1, box: 2, wedge: 3 } as const;
/** wwDefaultGroupDef(): spacing in map units, turn rate in radians per second. */
const GROUP_DEFAULTS = { spacing: 48, turnRate: Math.PI / 2 } as const;
const DEGREES = Math.PI / 180;

const RESTORE_ERRORS: Record<number, string> = {
  1: "the snapshot is truncated",
  2: 'the bytes are not a snapshot (no "WWSN" magic)',
  3: "the snapshot has an unsupported version",
  4: "the snapshot holds a value out of range",
  5: "the core ran out of memory restoring the snapshot",
  6: "the world is no longer valid",
};

export interface SimulationOptions {
  /**
   * Seeds the core's random source (ww_world_set_seed; a whole number from 0 to
   * 2^32 - 1, default 0). Units stuck in a jam draw their escape from it, so two
   * seeds can give different runs; the same seed always gives the same run.
   */
  seed?: number;
}

/** The core's counters after the last step (wwWorldCounters). */
export interface SimulationCounters {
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

/** The core refused something the validated document asked for. */
export class SimulationError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "SimulationError";
  }
}

export class Simulation {
  private destroyed = false;

  /** Group handles by document group id (see groupKey), for units added by live edits. */
  private groupHandles = new Map<string, number>();

  private constructor(
    private readonly core: Core,
    private level: CoreLevel,
    private readonly world: number,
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
    const level = core.loadLevel(packLevel(document));
    const e = core.raw();
    const world = e.ww_world_create(level.handle, 0, 0);
    if (world === 0) {
      level.destroy();
      throw new SimulationError("the core could not create a world (more than 16 simulations alive at once?)");
    }
    let simulation: Simulation | undefined;
    try {
      const seed = options.seed ?? 0;
      if (!Number.isInteger(seed) || seed < 0 || seed > 0xffffffff) throw new RangeError(`seed must be a whole number from 0 to 4294967295, got ${seed}`);
      if (seed !== 0 && !e.ww_world_set_seed(world, seed)) throw new SimulationError("the core refused the seed");
      const groups = new Map<string, number>();
      for (const group of document.groups ?? []) groups.set(groupKey(group.id), createGroup(e, world, group));
      const units: number[] = [];
      const unitThings: number[] = [];
      document.things.forEach((thing, index) => {
        if (thing.type !== "unit") return;
        units.push(createUnit(core, world, thing, index, groups));
        unitThings.push(index);
      });
      simulation = new Simulation(core, level, world, units, unitThings, options.seed ?? 0);
      simulation.groupHandles = groups;
      units.forEach((unit, i) => {
        const order = document.things[unitThings[i]].order;
        if (order) simulation!.order(unit, order, `$.things[${unitThings[i]}].order`);
      });
      for (const group of document.groups ?? []) {
        const handle = groups.get(groupKey(group.id))!;
        // A group nobody joined has nothing to move (the validator warns).
        const hasMembers = document.things.some((t) => t.type === "unit" && t.unit?.group !== undefined && groupKey(t.unit.group) === groupKey(group.id));
        if (group.order && hasMembers && !e.ww_group_move_to(world, handle, group.order.to.x, group.order.to.y)) {
          throw new SimulationError(`the core refused group ${JSON.stringify(group.id)}'s move order`);
        }
      }
      return simulation;
    } catch (error) {
      if (simulation) simulation.destroy();
      else {
        e.ww_world_destroy(world);
        level.destroy();
      }
      throw error;
    }
  }

  get unitCount(): number {
    return this.units.length;
  }

  /** Ticks stepped so far. */
  get tick(): number {
    return this.counters().tick;
  }

  /** Advances `ticks` fixed ticks (1/60 s each). */
  step(ticks = 1): void {
    this.check();
    if (!Number.isInteger(ticks) || ticks < 0 || ticks > 0xffffffff) throw new RangeError(`step: ticks must be a whole number >= 0, got ${ticks}`);
    this.raw().ww_world_step(this.world, ticks);
  }

  /** The 64-bit state hash (wwWorld_Hash) as 16 hex digits. */
  hash(): string {
    this.check();
    const e = this.raw();
    const hex = (n: number) => (n >>> 0).toString(16).padStart(8, "0");
    return hex(e.ww_world_hash_hi(this.world)) + hex(e.ww_world_hash_lo(this.world));
  }

  /**
   * A copy of every unit's state, STATE_STRIDE numbers per unit in creation
   * order (x, y, heading, speed, state, sector, flags, handle: see StateField).
   * After live edits (removeUnit, insertUnit) this is the core's slot order;
   * match records to units by handle (see handles()).
   */
  states(out: Float64Array = new Float64Array(this.units.length * STATE_STRIDE)): Float64Array {
    this.check();
    const e = this.raw();
    const n = this.units.length;
    if (out.length < n * STATE_STRIDE) throw new RangeError(`states: the output holds ${out.length} numbers, ${n * STATE_STRIDE} needed`);
    const ptr = this.core.scratch(Math.max(1, n) * STATE_STRIDE * 8);
    const written = e.ww_world_get_states(this.world, ptr, n);
    // The call may grow memory: take the view afterwards.
    out.set(new Float64Array(e.memory.buffer, ptr, written * STATE_STRIDE));
    return out;
  }

  counters(): SimulationCounters {
    this.check();
    const e = this.raw();
    const ptr = this.core.scratch(64);
    e.ww_world_counters(this.world, ptr);
    const v = new Float64Array(e.memory.buffer, ptr, 8);
    return { tick: v[0], units: v[1], pathsSolved: v[2], pathsQueued: v[3], collisions: v[4], blockedMoves: v[5], repaths: v[6], worstOverlap: v[7] };
  }

  /** The whole simulation state as bytes (not the level): for rewind and replay. */
  snapshot(): Uint8Array {
    this.check();
    const e = this.raw();
    const size = e.ww_world_snapshot_size(this.world);
    const ptr = this.core.scratch(size);
    const written = e.ww_world_snapshot(this.world, ptr, size);
    if (written === 0) throw new SimulationError("the core could not write a snapshot");
    return new Uint8Array(e.memory.buffer, ptr, written).slice();
  }

  /** Replaces the state with a snapshot of this level's simulation; throws (leaving the state as it was) on bad bytes. */
  restore(bytes: Uint8Array): void {
    this.check();
    const e = this.raw();
    const ptr = this.core.scratch(Math.max(1, bytes.byteLength));
    new Uint8Array(e.memory.buffer, ptr, bytes.byteLength).set(bytes);
    const code = e.ww_world_restore(this.world, ptr, bytes.byteLength);
    if (code !== 0) throw new SimulationError(`restore failed: ${RESTORE_ERRORS[code] ?? `error ${code}`}`);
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
    if (!this.raw().ww_world_set_level(this.world, next.handle)) {
      next.destroy();
      throw new SimulationError("the core refused the edited level for the running simulation");
    }
    this.level.destroy();
    this.level = next;
  }

  /** Creates a unit for `thing` (at `document.things[thingIndex]`) as unit number `at`, with its order. */
  insertUnit(at: number, thing: Thing, thingIndex: number): void {
    this.check();
    const handle = createUnit(this.core, this.world, thing, thingIndex, this.groupHandles);
    this.units.splice(at, 0, handle);
    this.unitThings.splice(at, 0, thingIndex);
    if (thing.order) this.order(handle, thing.order, `$.things[${thingIndex}].order`);
  }

  removeUnit(at: number): void {
    this.check();
    this.raw().ww_world_destroy_unit(this.world, this.units[at]);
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
    const e = this.raw();
    writeUnitDef(this.core, thing, this.unitThings[unit], 0);
    if (!e.ww_unit_set_def(this.world, this.units[unit], this.core.scratch(16 * 8))) {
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
    if (handle === undefined || !this.raw().ww_group_move_to(this.world, handle, to.x, to.y)) {
      throw new SimulationError(`the core refused a move order for group ${JSON.stringify(group)}`);
    }
  }

  /** Creates a document group (no members yet) for live edits; throws when the core refuses it. */
  createGroup(group: UnitGroup): void {
    this.check();
    this.groupHandles.set(groupKey(group.id), createGroup(this.raw(), this.world, group));
  }

  /** Changes a group's formation in place (ww_group_set_def): a moving formation takes its new slots at once. */
  setGroupFormation(group: UnitGroup): void {
    this.check();
    const f = formationArgs(group);
    if (!this.raw().ww_group_set_def(this.world, this.groupHandle(group.id), f.shape, f.spacing, f.turnRate, f.facing)) {
      throw new SimulationError(`the core refused the edited formation of group ${JSON.stringify(group.id)}`);
    }
  }

  /** Destroys a document group; its members leave it (those it moved in formation stop). */
  destroyGroup(id: GroupId): void {
    this.check();
    this.raw().ww_world_destroy_group(this.world, this.groupHandle(id));
    this.groupHandles.delete(groupKey(id));
  }

  /** Moves unit i from group `from` to group `to` (undefined: none), keeping its state. */
  setUnitGroup(unit: number, from: GroupId | undefined, to: GroupId | undefined): void {
    this.check();
    const e = this.raw();
    const handle = this.units[unit];
    if (from !== undefined && this.groupHandles.has(groupKey(from))) e.ww_group_remove_unit(this.world, this.groupHandle(from), handle);
    if (to !== undefined && !e.ww_group_add_unit(this.world, this.groupHandle(to), handle)) {
      throw new SimulationError(`the core refused unit ${unit} joining group ${JSON.stringify(to)}`);
    }
  }

  private groupHandle(id: GroupId): number {
    const handle = this.groupHandles.get(groupKey(id));
    if (handle === undefined) throw new SimulationError(`the preview has no group ${JSON.stringify(id)}`);
    return handle;
  }

  /** Unit i's path corners not yet reached, x y pairs, the next one first. */
  unitPath(unit: number): Float64Array {
    return this.readPoints((ptr) => this.raw().ww_unit_get_path(this.world, this.units[unit], ptr, PATH_CAPACITY), PATH_CAPACITY);
  }

  /** Unit i's predicted positions, x y pairs, oldest first. */
  unitPredictions(unit: number): Float64Array {
    return this.readPoints((ptr) => this.raw().ww_unit_get_predictions(this.world, this.units[unit], ptr, PREDICTION_CAPACITY), PREDICTION_CAPACITY);
  }

  /** What unit i is doing beyond its state record (ww_unit_get_info). */
  unitInfo(unit: number): UnitInfo {
    this.check();
    const e = this.raw();
    const ptr = this.core.scratch(64);
    if (!e.ww_unit_get_info(this.world, this.units[unit], ptr)) throw new SimulationError(`unit ${unit} is not alive in the core`);
    const v = new Float64Array(e.memory.buffer, ptr, 8);
    return {
      orderKind: ORDER_KINDS[v[0]] ?? "none",
      orderIndex: v[1],
      orderCount: v[2],
      cornersLeft: v[3],
      group: v[4],
      groupIndex: v[5],
      slot: Number.isNaN(v[6]) ? null : { x: v[6], y: v[7] },
    };
  }

  /** Live collision records, COLLISION_STRIDE numbers each: unit handle a, unit handle b, state, cooperation, immediate, ticksAhead. */
  collisions(): Int32Array {
    this.check();
    const e = this.raw();
    const capacity = Math.max(1, this.counters().collisions);
    const ptr = this.core.scratch(capacity * COLLISION_STRIDE * 4);
    const n = e.ww_world_get_collisions(this.world, ptr, capacity);
    return new Int32Array(e.memory.buffer, ptr, n * COLLISION_STRIDE).slice();
  }

  private readPoints(read: (ptr: number) => number, capacity: number): Float64Array {
    this.check();
    const ptr = this.core.scratch(capacity * 16);
    const n = read(ptr);
    return new Float64Array(this.raw().memory.buffer, ptr, n * 2).slice();
  }

  /** Frees the world and the level in the core. Safe to call twice. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.raw().ww_world_destroy(this.world);
    this.level.destroy();
  }

  private order(unit: number, order: UnitOrder, path: string): void {
    const e = this.raw();
    let ok: number;
    switch (order.kind) {
      case "move":
        ok = e.ww_unit_move_to(this.world, unit, order.to.x, order.to.y);
        break;
      case "waypoints":
        ok = e.ww_unit_follow_waypoints(this.world, unit, this.points(order.points), order.points.length);
        break;
      case "patrol":
        ok = e.ww_unit_patrol(this.world, unit, this.points(order.points), order.points.length, order.mode === "pingpong" ? 1 : 0);
        break;
      case "stop":
        ok = e.ww_unit_stop(this.world, unit);
        break;
      case "hold":
        ok = e.ww_unit_hold(this.world, unit);
        break;
    }
    if (!ok) throw new SimulationError(`the core refused the order at ${path}`);
  }

  /** Copies order points into scratch memory; returns the pointer. */
  private points(points: readonly OrderPoint[]): number {
    const e = this.raw();
    const ptr = this.core.scratch(points.length * 16);
    const view = new Float64Array(e.memory.buffer, ptr, points.length * 2);
    points.forEach((p, i) => {
      view[2 * i] = p.x;
      view[2 * i + 1] = p.y;
    });
    return ptr;
  }

  private raw(): CoreExports {
    return this.core.raw();
  }

  private check(): void {
    if (this.destroyed) throw new SimulationError("the simulation was destroyed");
  }
}

/** A document group id as a map key: 1 and "1" are two groups. */
export function groupKey(id: GroupId): string {
  return typeof id === "number" ? `n${id}` : `s${id}`;
}

/** ww_world_create_group's and ww_group_set_def's numbers for a document group. */
function formationArgs(group: UnitGroup): { shape: number; spacing: number; turnRate: number; facing: number } {
  const f = group.formation;
  return {
    shape: f ? FORMATION_SHAPES[f.shape] : FORMATION_SHAPES.none,
    spacing: f?.spacing ?? GROUP_DEFAULTS.spacing,
    turnRate: f?.turnRate ?? GROUP_DEFAULTS.turnRate,
    facing: (f?.facing ?? 0) * DEGREES,
  };
}

function createGroup(e: CoreExports, world: number, group: UnitGroup): number {
  const f = formationArgs(group);
  const handle = e.ww_world_create_group(world, f.shape, f.spacing, f.turnRate, f.facing);
  if (handle === 0) throw new SimulationError(`the core refused group ${JSON.stringify(group.id)}`);
  return handle;
}

/** The 16 numbers of ww_world_create_unit's def, in its order (wasm_api.c). */
function createUnit(core: Core, world: number, thing: Thing, index: number, groups: Map<string, number>): number {
  const e = core.raw();
  const group = thing.unit?.group === undefined ? 0 : (groups.get(groupKey(thing.unit.group)) ?? 0);
  const ptr = writeUnitDef(core, thing, index, group);
  const handle = e.ww_world_create_unit(world, ptr);
  if (handle === 0) throw new SimulationError(`the core refused the unit at $.things[${index}]`);
  return handle;
}

/** Writes a unit's 16-number def (ww_world_create_unit's layout) to scratch memory; returns the pointer. */
function writeUnitDef(core: Core, thing: Thing, index: number, group: number): number {
  const u = { ...UNIT_DEFAULTS, ...thing.unit };
  const ptr = core.scratch(16 * 8);
  new Float64Array(core.raw().memory.buffer, ptr, 16).set([
    thing.x, thing.y, thing.angle * DEGREES,
    u.hardRadius, u.softRadius, u.height, u.stepHeight,
    u.maxSpeed, u.acceleration, u.deceleration, u.turnRate, u.turnRadius, u.arriveDistance,
    u.priority, group, index,
  ]);
  return ptr;
}
