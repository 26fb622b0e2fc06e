// The editor's live preview of a level's units, without a clock or a DOM: the
// engine (web/src/engine/engine.ts) drives it at 60 Hz, tests drive it
// directly. It keeps a ring of snapshots to scrub back through recent history
// (restore the nearest snapshot, re-step to the exact tick: the core is
// deterministic), a log of the orders given in preview (replayed when scrubbing
// forward), and applies document edits to the running simulation without a
// restart (docs/units.md, "Preview").

import type { Core, CoreLevel } from "../core/core";
import { packLevel } from "../level/pack";
import type { GroupId, LevelDocument, OrderPoint, Thing, UnitGroup, UnitOrder } from "../level/types";
import type { CoreWorld, PlayerState } from "../core/world";
import { groupKey, Simulation, SimulationError, STATE_STRIDE, StateField, UNIT_GONE, type ScriptLogEntry, type SurfaceMove, type UnitInfo } from "./simulation";

/** Ticks between two snapshots of the history ring. */
export const SNAPSHOT_INTERVAL = 15;
/** Snapshots kept: 240 x 15 ticks = the last 60 s at 60 Hz. */
export const SNAPSHOT_COUNT = 240;
/**
 * Bytes the ring may hold (a snapshot is about 1.2 kB per unit): a big crowd
 * keeps fewer snapshots, so a shorter history, rather than the page's memory.
 */
export const SNAPSHOT_BUDGET_BYTES = 64 * 1024 * 1024;
/** Points one order may hold (WW_MAX_ORDER_POINTS). */
const MAX_ORDER_POINTS = 16;

interface HistorySnapshot {
  tick: number;
  bytes: Uint8Array;
  /** Each unit's current order when the snapshot was taken (for Shift+right-click appends). */
  orders: (UnitOrder | undefined)[];
}

/** An order given in preview at `tick` (after that many steps, before the next): to a unit, or a move to a whole group. */
type LoggedOrder =
  | { tick: number; unit: number; order: UnitOrder }
  | { tick: number; group: GroupId; members: number[]; to: OrderPoint }
  | { tick: number; player: PlayerInput }
  | { tick: number; use: true }
  | { tick: number; surface: SurfaceMove };

/** The walk-mode player's input (held until the next): map units per second, yaw in radians. */
export interface PlayerInput {
  vx: number;
  vy: number;
  yaw: number;
}

/** What applying an edited document did. */
export interface LiveEditReport {
  /** The level was swapped under the running units. */
  geometry: boolean;
  /** Units whose parameters changed in place. */
  updated: number;
  /** Units created, removed, or re-created at a moved position. */
  added: number;
  removed: number;
  /** Units given their edited document order. */
  reordered: number;
  /** Groups created, removed, given a new formation or a new group order, in place. */
  groups: number;
  /** Entries of the world's move library replaced, added or dropped (docs/moves.md, "Moves in levels"). */
  moves: number;
  /** Units that joined, left or changed group in place. */
  regrouped: number;
  /** The preview had to start again (the core refused a unit); the tick went back to 0. */
  restarted: boolean;
  /** Edits the core refused; the preview keeps the previous values for those. */
  errors: string[];
}

/** Everything the inspector shows about one unit. */
export interface UnitInspection {
  unit: number;
  thingIndex: number;
  state: number;
  x: number;
  y: number;
  speed: number;
  /** Radians, 0 = +x, counter-clockwise. */
  heading: number;
  sector: number;
  flags: number;
  order: UnitOrder | null;
  /** Whether that order was given in preview (not stored in the document). */
  previewOrder: boolean;
  info: UnitInfo;
  /** Collision records naming this unit: the other unit (index), state, cooperation. */
  collisions: { other: number; state: number; cooperation: number; immediate: boolean }[];
}

/** The debug overlays' data, per unit in document order. */
export interface OverlayData {
  /** Path corners left: unit i's points are pathPoints[2*pathStart[i] .. 2*pathStart[i+1]). */
  pathPoints: Float64Array;
  pathStart: Uint32Array;
  /** 8 predicted positions per unit (x y pairs); NaN when a unit has fewer. */
  predictions: Float64Array;
  /** Formation slot per unit (x y), NaN when in no group. */
  slots: Float64Array;
  /** Per record: unit index a, unit index b, state, cooperation, immediate. */
  collisions: Int32Array;
}

export const COLLISION_OVERLAY_STRIDE = 5;

export class PreviewSession {
  private simulation: Simulation;
  private document: LevelDocument;
  private levelBytes: Uint8Array;
  private ring: HistorySnapshot[] = [];
  private ringBytes = 0;
  private log: LoggedOrder[] = [];
  /** Each unit's current order (document or preview), for appends and the inspector. */
  private orders: (UnitOrder | undefined)[] = [];
  private previewOrdered = new Set<number>();
  /** The furthest tick reached since the history began (scrubbing goes up to it). */
  private headTick = 0;

  /**
   * Without `level` the session packs and loads the document's level itself
   * (Node, tests) and applyDocument compares packed bytes to see geometry edits;
   * with `level` (the engine worker's, kept in sync by patches) it runs on that
   * level, and the owner calls levelChanged after each load or patch.
   */
  constructor(
    private readonly core: Core,
    document: LevelDocument,
    private sharedLevel?: CoreLevel,
  ) {
    this.document = document;
    this.levelBytes = sharedLevel ? new Uint8Array(0) : packLevel(document);
    this.simulation = Simulation.create(core, document, { level: sharedLevel });
    this.orders = this.documentOrders(document);
  }

  get tick(): number {
    return this.simulation.tick;
  }

  /** The document the preview runs (its geometry is stale when the level is shared: see the constructor). */
  get currentDocument(): LevelDocument {
    return this.document;
  }

  /** The furthest tick recorded; scrub targets are between `oldestTick` and this. */
  get latestTick(): number {
    return this.headTick;
  }

  get oldestTick(): number {
    return this.ring.length ? this.ring[0].tick : this.tick;
  }

  get unitCount(): number {
    return this.simulation.unitCount;
  }

  hash(): string {
    return this.simulation.hash();
  }

  /**
   * The scripts' prints and runtime errors since the last call. Scrubbing
   * re-steps ticks already played, and their output comes again.
   */
  takeScriptLog(): ScriptLogEntry[] {
    return this.simulation.takeScriptLog();
  }

  /** Back to the document's initial state at tick 0; preview orders and history are dropped. */
  reset(): void {
    const next = Simulation.create(this.core, this.document, { level: this.sharedLevel });
    this.simulation.destroy();
    this.simulation = next;
    this.orders = this.documentOrders(this.document);
    this.previewOrdered.clear();
    this.clearHistory();
    this.headTick = 0;
  }

  /**
   * Steps `ticks` ticks forward from the current tick; a scrubbed-back past is
   * replaced by this new future. `stop`, asked after each tick, ends it early
   * (the script debugger paused the world). Returns the ticks stepped.
   */
  advance(ticks: number, stop?: () => boolean): number {
    if (ticks <= 0) return 0;
    this.truncateFuture();
    let stepped = 0;
    while (stepped < ticks) {
      this.stepOne();
      stepped++;
      if (stop?.()) break;
    }
    this.headTick = this.tick;
    return stepped;
  }

  /** The core world, for the script debugger. */
  get scriptWorld(): CoreWorld {
    return this.simulation.scriptWorld;
  }

  /**
   * Moves to `target` (clamped to the recorded history): restores the nearest
   * snapshot at or before it and re-steps, replaying logged preview orders.
   * `afterStep` runs after each re-stepped tick's step, before its orders (the
   * script debugger finishes a tick it paused). Returns the tick reached.
   */
  scrubTo(target: number, afterStep?: () => void): number {
    const tick = Math.round(Math.min(Math.max(target, this.oldestTick), this.headTick));
    if (tick === this.tick) return tick;
    let base: HistorySnapshot | undefined;
    for (const snapshot of this.ring) if (snapshot.tick <= tick) base = snapshot;
    if (!base) throw new SimulationError(`no snapshot at or before tick ${tick}`);
    if (!(base.tick <= this.tick && this.tick < tick)) {
      // Forward from here when that is nearer than the snapshot.
      this.simulation.restore(base.bytes);
      this.orders = base.orders.slice();
    }
    while (this.tick < tick) this.replayStep(afterStep);
    return tick;
  }

  /**
   * Re-runs the recorded history from its oldest snapshot to `target` (clamped
   * to it), `afterStep` as in scrubTo: the script debugger's log points added
   * after the fact and reverse-continue. Returns the tick reached.
   */
  rerun(target: number, afterStep?: () => void): number {
    const base = this.ring[0];
    if (!base) throw new SimulationError("there is no recorded history to run again");
    const tick = Math.round(Math.min(Math.max(target, base.tick), this.headTick));
    this.simulation.restore(base.bytes);
    this.orders = base.orders.slice();
    while (this.tick < tick) this.replayStep(afterStep);
    return tick;
  }

  /**
   * Orders units in preview only (the document is not changed). `append` adds
   * the point to a move/waypoint route. A move for exactly the members of one
   * group goes to the group, which moves formed.
   */
  order(units: readonly number[], order: UnitOrder, append = false): string[] {
    const errors: string[] = [];
    this.truncateFuture(true);
    const group = !append && order.kind === "move" ? this.wholeGroup(units) : undefined;
    if (group !== undefined && order.kind === "move") {
      try {
        this.giveGroupMove(group, [...units], order.to);
        this.log.push({ tick: this.tick, group, members: [...units], to: order.to });
      } catch (error) {
        errors.push((error as Error).message);
      }
      units = [];
    }
    for (const unit of units) {
      if (unit < 0 || unit >= this.unitCount) {
        errors.push(`there is no unit ${unit}`);
        continue;
      }
      const given = append ? this.appended(unit, order) : order;
      try {
        this.simulation.giveOrder(unit, given);
      } catch (error) {
        errors.push((error as Error).message);
        continue;
      }
      this.orders[unit] = given;
      this.previewOrdered.add(unit);
      this.log.push({ tick: this.tick, unit, order: given });
    }
    // With no snapshot left to replay from, this tick's state (orders given) starts the history.
    if (this.ring.length === 0) this.setRing([{ tick: this.tick, bytes: this.simulation.snapshot(), orders: this.orders.slice() }]);
    return errors;
  }

  /**
   * Applies an edited document to the running simulation (see docs/units.md):
   * new geometry is swapped in under the units, changed unit parameters are set
   * in place, added/removed units are created/destroyed, changed orders are
   * given. Only a change to the groups starts the preview again.
   */
  applyDocument(next: LevelDocument): LiveEditReport {
    const report: LiveEditReport = {
      geometry: false,
      updated: 0,
      added: 0,
      removed: 0,
      reordered: 0,
      groups: 0,
      regrouped: 0,
      moves: 0,
      restarted: false,
      errors: [],
    };
    const previous = this.document;
    const bytes = this.sharedLevel ? this.levelBytes : packLevel(next);
    if (!sameBytes(bytes, this.levelBytes)) {
      try {
        this.simulation.setLevel(next);
        this.levelBytes = bytes;
        report.geometry = true;
      } catch (error) {
        report.errors.push(`the edited level could not be loaded into the preview: ${(error as Error).message}; the units keep moving on the previous level`);
      }
    }
    try {
      // The library first: a unit's edited play order may name a move just added.
      if (previous.moves !== next.moves) report.moves = this.simulation.setMoves(next);
      // New groups first (units may join them), gone groups last (their members have left).
      const before = groupsById(previous);
      const after = groupsById(next);
      for (const [key, group] of after) {
        const old = before.get(key);
        if (!old) this.simulation.createGroup(group);
        else if (JSON.stringify(old.formation ?? null) !== JSON.stringify(group.formation ?? null)) this.simulation.setGroupFormation(group);
        else continue;
        report.groups++;
      }
      this.applyUnitEdits(unitThings(previous), unitThings(next), report);
      for (const [key, group] of before) {
        if (after.has(key)) continue;
        this.simulation.destroyGroup(group.id);
        report.groups++;
      }
      this.document = next;
      this.applyGroupOrders(previous, next, report);
    } catch (error) {
      // A unit the core refuses cannot be left out (units are numbered as in
      // the document): run the edited document from the start, else keep the
      // previous one running.
      report.errors.push(`${(error as Error).message}`);
      this.restartWith(next, previous, report);
      return report;
    }
    const changed = report.geometry || report.updated + report.added + report.removed + report.reordered + report.groups + report.regrouped + report.moves > 0;
    if (changed) this.clearHistory();
    return report;
  }

  private restartWith(next: LevelDocument, previous: LevelDocument, report: LiveEditReport): void {
    try {
      this.document = next;
      this.reset();
      if (!this.sharedLevel) this.levelBytes = packLevel(next);
      report.restarted = true;
    } catch (error) {
      report.errors.push(`the edited level cannot run (${(error as Error).message}); the preview runs the last level that could`);
      this.document = previous;
      this.reset();
    }
  }

  /**
   * The shared level was loaded again or patched in place: the units keep their
   * state and run on it (affected ones repath); the history starts again (older
   * snapshots hold the old level). Throws SimulationError when the core refuses.
   */
  levelChanged(level: CoreLevel): void {
    this.simulation.useLevel(level);
    this.sharedLevel = level;
    this.clearHistory();
  }

  /** Puts the walk-mode player in the running world; the history starts again (older snapshots have no player). */
  createPlayer(x: number, y: number, yaw: number): void {
    this.simulation.createPlayer(x, y, yaw);
    this.clearHistory();
  }

  destroyPlayer(): void {
    this.simulation.destroyPlayer();
    this.clearHistory();
  }

  /** The player's input from this tick on, logged so scrubbing replays the walk exactly. */
  setPlayerInput(input: PlayerInput): void {
    this.truncateFuture(true);
    this.simulation.setPlayerInput(input.vx, input.vy, input.yaw);
    this.log.push({ tick: this.tick, player: { ...input } });
    if (this.ring.length === 0) this.setRing([{ tick: this.tick, bytes: this.simulation.snapshot(), orders: this.orders.slice() }]);
  }

  /** The player presses use at this tick, logged so scrubbing replays it. */
  usePlayer(): void {
    this.truncateFuture(true);
    this.simulation.usePlayer();
    this.log.push({ tick: this.tick, use: true });
    if (this.ring.length === 0) this.setRing([{ tick: this.tick, bytes: this.simulation.snapshot(), orders: this.orders.slice() }]);
  }

  playerState(): PlayerState | undefined {
    return this.simulation.playerState();
  }

  /** Starts a sector mover from this tick on, logged so scrubbing replays it (throws when the core refuses). */
  moveSurface(move: SurfaceMove): void {
    this.truncateFuture(true);
    this.simulation.moveSurface(move);
    this.log.push({ tick: this.tick, surface: { ...move } });
    if (this.ring.length === 0) this.setRing([{ tick: this.tick, bytes: this.simulation.snapshot(), orders: this.orders.slice() }]);
  }

  /** The moved surfaces now (Simulation.movedSurfaces). */
  movedSurfaces(): Float64Array {
    return this.simulation.movedSurfaces();
  }

  /** The units' characters now (Simulation.unitCharacters). */
  unitCharacters(): Float64Array {
    return this.simulation.unitCharacters();
  }

  /** The sectors whose light the world changed (Simulation.litSectors). */
  litSectors(): Float64Array {
    return this.simulation.litSectors();
  }

  /** The whole simulation state now (the world's snapshot bytes). */
  snapshot(): Uint8Array {
    return this.simulation.snapshot();
  }

  /**
   * Continues from a snapshot of this document's simulation (after a crash the
   * engine restarts and the page sends its last snapshot): the history starts
   * there. Throws, leaving tick 0, when the bytes do not fit these units.
   */
  resume(bytes: Uint8Array): void {
    const before = this.simulation.snapshot();
    this.simulation.restore(bytes);
    // A snapshot holds its own units: they must be this document's, slot for slot.
    const handles = new Set(this.simulation.handles());
    let fits = this.simulation.counters().units === handles.size;
    const raw = fits ? this.simulation.states() : new Float64Array(0);
    for (let r = 0; fits && r < handles.size; r++) fits = handles.has(raw[r * STATE_STRIDE + StateField.Handle]);
    if (!fits) {
      this.simulation.restore(before);
      throw new SimulationError("the snapshot holds other units than the document");
    }
    this.headTick = this.tick;
    this.clearHistory();
  }

  /**
   * Unit states in document order, STATE_STRIDE numbers each (see StateField); then the
   * units scripts spawned, in the core's slot order. A document unit a script removed has
   * state UNIT_GONE and NaN coordinates.
   */
  states(): Float64Array {
    const raw = this.simulation.allStates();
    const n = this.unitCount;
    const position = this.slotPositions();
    const result = new Float64Array(n * STATE_STRIDE);
    for (let i = 0; i < n; i++) {
      result[i * STATE_STRIDE + StateField.X] = NaN;
      result[i * STATE_STRIDE + StateField.Y] = NaN;
      result[i * STATE_STRIDE + StateField.State] = UNIT_GONE;
    }
    // One pass: document units to their places, spawned ones (no place) kept aside.
    const spawned: number[] = [];
    for (let r = 0; r < raw.length / STATE_STRIDE; r++) {
      const unit = position.get(raw[r * STATE_STRIDE + StateField.Handle]);
      if (unit === undefined) spawned.push(r);
      else result.set(raw.subarray(r * STATE_STRIDE, (r + 1) * STATE_STRIDE), unit * STATE_STRIDE);
    }
    if (spawned.length === 0) return result;
    const all = new Float64Array((n + spawned.length) * STATE_STRIDE);
    all.set(result);
    spawned.forEach((r, k) => all.set(raw.subarray(r * STATE_STRIDE, (r + 1) * STATE_STRIDE), (n + k) * STATE_STRIDE));
    return all;
  }

  overlays(): OverlayData {
    const n = this.unitCount;
    const paths: Float64Array[] = [];
    const pathStart = new Uint32Array(n + 1);
    const predictions = new Float64Array(n * 16).fill(NaN);
    const slots = new Float64Array(n * 2).fill(NaN);
    let corners = 0;
    for (let i = 0; i < n; i++) {
      const path = this.simulation.unitPath(i);
      paths.push(path);
      pathStart[i] = corners;
      corners += path.length / 2;
      predictions.set(this.simulation.unitPredictions(i), i * 16);
      const slot = this.simulation.unitInfo(i).slot;
      if (slot) {
        slots[2 * i] = slot.x;
        slots[2 * i + 1] = slot.y;
      }
    }
    pathStart[n] = corners;
    const pathPoints = new Float64Array(corners * 2);
    paths.forEach((path, i) => pathPoints.set(path, pathStart[i] * 2));
    const records = this.simulation.collisions();
    const position = this.slotPositions();
    const collisions = new Int32Array((records.length / 6) * COLLISION_OVERLAY_STRIDE);
    for (let r = 0; r < records.length / 6; r++) {
      collisions.set(
        [position.get(records[6 * r]) ?? -1, position.get(records[6 * r + 1]) ?? -1, records[6 * r + 2], records[6 * r + 3], records[6 * r + 4]],
        r * COLLISION_OVERLAY_STRIDE,
      );
    }
    return { pathPoints, pathStart, predictions, slots, collisions };
  }

  inspect(unit: number): UnitInspection | null {
    if (unit < 0 || unit >= this.unitCount) return null;
    const s = this.states().subarray(unit * STATE_STRIDE, (unit + 1) * STATE_STRIDE);
    const handle = this.simulation.handles()[unit];
    const position = this.slotPositions();
    const records = this.simulation.collisions();
    const collisions: UnitInspection["collisions"] = [];
    for (let r = 0; r < records.length / 6; r++) {
      const [a, b, state, cooperation, immediate] = records.subarray(6 * r, 6 * r + 5);
      if (a !== handle && b !== handle) continue;
      collisions.push({ other: position.get(a === handle ? b : a) ?? -1, state, cooperation, immediate: immediate !== 0 });
    }
    return {
      unit,
      thingIndex: this.simulation.unitThings[unit],
      state: s[StateField.State],
      x: s[StateField.X],
      y: s[StateField.Y],
      speed: s[StateField.Speed],
      heading: s[StateField.Heading],
      sector: s[StateField.Sector],
      flags: s[StateField.Flags],
      order: this.orders[unit] ?? null,
      previewOrder: this.previewOrdered.has(unit),
      info: this.simulation.unitInfo(unit),
      collisions,
    };
  }

  /** The document index of unit i's thing. */
  thingIndex(unit: number): number {
    return this.simulation.unitThings[unit];
  }

  destroy(): void {
    this.simulation.destroy();
  }

  // ---- history ----

  /** One tick forward while recording: a snapshot every SNAPSHOT_INTERVAL ticks, taken before stepping. */
  private stepOne(): void {
    const tick = this.tick;
    const last = this.ring[this.ring.length - 1];
    if (tick % SNAPSHOT_INTERVAL === 0 && (!last || last.tick < tick)) {
      const bytes = this.simulation.snapshot();
      this.ring.push({ tick, bytes, orders: this.orders.slice() });
      this.ringBytes += bytes.byteLength;
      if (this.ring.length > SNAPSHOT_COUNT || (this.ringBytes > SNAPSHOT_BUDGET_BYTES && this.ring.length > 2)) {
        this.ringBytes -= this.ring.shift()!.bytes.byteLength;
        const oldest = this.ring[0].tick;
        this.log = this.log.filter((entry) => entry.tick >= oldest);
      }
    }
    this.simulation.step(1);
  }

  /** One tick forward through recorded history: the logged orders of the new tick are given again. */
  private replayStep(afterStep?: () => void): void {
    this.simulation.step(1);
    afterStep?.();
    const tick = this.tick;
    for (const entry of this.log) {
      if (entry.tick !== tick) continue;
      if ("player" in entry) {
        this.simulation.setPlayerInput(entry.player.vx, entry.player.vy, entry.player.yaw);
      } else if ("use" in entry) {
        this.simulation.usePlayer();
      } else if ("surface" in entry) {
        this.simulation.moveSurface(entry.surface);
      } else if ("group" in entry) {
        this.giveGroupMove(entry.group, entry.members, entry.to);
      } else {
        this.simulation.giveOrder(entry.unit, entry.order);
        this.orders[entry.unit] = entry.order;
      }
    }
  }

  /**
   * Forgets the recorded future beyond the current tick (after scrubbing back,
   * playing or ordering makes a new future). An order at this very tick also
   * drops this tick's snapshot, which was taken before it.
   */
  private truncateFuture(orderingNow = false): void {
    const tick = this.tick;
    if (tick >= this.headTick && !orderingNow) return;
    this.setRing(this.ring.filter((s) => (orderingNow ? s.tick < tick : s.tick <= tick)));
    this.log = this.log.filter((entry) => entry.tick <= tick);
    this.headTick = tick;
  }

  private setRing(ring: HistorySnapshot[]): void {
    this.ring = ring;
    this.ringBytes = ring.reduce((sum, s) => sum + s.bytes.byteLength, 0);
  }

  /** History starts again from now (after a live edit: older snapshots hold the old units and level). */
  private clearHistory(): void {
    this.log = [];
    this.headTick = this.tick;
    this.setRing([{ tick: this.tick, bytes: this.simulation.snapshot(), orders: this.orders.slice() }]);
  }

  // ---- live edits ----

  private applyUnitEdits(before: UnitThing[], after: UnitThing[], report: LiveEditReport): void {
    // Match units in order by where they stand (position, facing, group): a
    // common prefix and suffix, then the middle pairwise when the counts agree
    // (moved units), else the middle is removed and added (units inserted or
    // deleted). Matched units then get their parameter and order edits.
    const same = (a: UnitThing, b: UnitThing) => placeKey(a.thing) === placeKey(b.thing);
    let prefix = 0;
    while (prefix < before.length && prefix < after.length && same(before[prefix], after[prefix])) prefix++;
    let suffix = 0;
    while (suffix < before.length - prefix && suffix < after.length - prefix && same(before[before.length - 1 - suffix], after[after.length - 1 - suffix]))
      suffix++;
    const oldMiddle = before.length - prefix - suffix;
    const newMiddle = after.length - prefix - suffix;
    for (let k = 0; k < prefix; k++) this.editUnit(k, before[k].thing, after[k], report);
    if (oldMiddle === newMiddle) {
      for (let k = prefix; k < prefix + oldMiddle; k++) this.editUnit(k, before[k].thing, after[k], report);
    } else {
      for (let k = oldMiddle - 1; k >= 0; k--) this.remove(prefix + k, report);
      for (let k = 0; k < newMiddle; k++) this.add(prefix + k, after[prefix + k], report);
    }
    for (let k = 0; k < suffix; k++) {
      this.editUnit(after.length - 1 - k, before[before.length - 1 - k].thing, after[after.length - 1 - k], report);
    }
    // Thing indices shift when other things are added or removed.
    after.forEach((entry, unit) => this.simulation.setThingIndex(unit, entry.index));
  }

  private editUnit(unit: number, old: Thing, next: UnitThing, report: LiveEditReport): void {
    const thing = next.thing;
    const moved = old.x !== thing.x || old.y !== thing.y || old.angle !== thing.angle;
    if (moved) {
      // A unit dragged to a new place starts again from there.
      this.remove(unit, report);
      this.add(unit, next, report);
      return;
    }
    if (old.unit?.group !== thing.unit?.group) {
      // Grouped, ungrouped or regrouped: in place (a member its group moved stops).
      try {
        this.simulation.setUnitGroup(unit, old.unit?.group, thing.unit?.group);
        report.regrouped++;
      } catch (error) {
        report.errors.push((error as Error).message);
      }
    }
    if (movementKey(old) !== movementKey(thing)) {
      try {
        this.simulation.setUnitFields(unit, thing);
        report.updated++;
      } catch (error) {
        report.errors.push((error as Error).message);
      }
    }
    if (JSON.stringify(old.order ?? null) !== JSON.stringify(thing.order ?? null)) {
      try {
        this.simulation.giveOrder(unit, thing.order);
        this.orders[unit] = thing.order;
        this.previewOrdered.delete(unit);
        report.reordered++;
      } catch (error) {
        report.errors.push((error as Error).message);
      }
    }
  }

  private remove(unit: number, report: LiveEditReport): void {
    this.simulation.removeUnit(unit);
    this.orders.splice(unit, 1);
    this.previewOrdered = shiftIndices(this.previewOrdered, unit, -1);
    report.removed++;
  }

  private add(unit: number, entry: UnitThing, report: LiveEditReport): void {
    // A refusal throws: applyDocument then starts the preview again (see there).
    this.simulation.insertUnit(unit, entry.thing, entry.index);
    this.orders.splice(unit, 0, entry.thing.order);
    this.previewOrdered = shiftIndices(this.previewOrdered, unit - 1, 1);
    report.added++;
  }

  /**
   * Group orders of the edited document, given now: a new or changed order; the
   * same order again when the group's members changed (so newcomers move formed
   * too). A cleared order gives the members their own document orders (none: stop).
   */
  private applyGroupOrders(previous: LevelDocument, next: LevelDocument, report: LiveEditReport): void {
    const before = groupsById(previous);
    const oldMembers = groupMembers(previous);
    const newMembers = groupMembers(next);
    const list = unitThings(next);
    for (const [key, group] of groupsById(next)) {
      const old = before.get(key);
      const members = newMembers.get(key) ?? [];
      const orderChanged = JSON.stringify(old?.order ?? null) !== JSON.stringify(group.order ?? null);
      const membersChanged = (oldMembers.get(key) ?? []).join() !== members.join();
      if (group.order && members.length > 0 && (orderChanged || membersChanged)) {
        try {
          this.giveGroupMove(group.id, members, group.order.to);
          for (const unit of members) this.previewOrdered.delete(unit);
          report.groups++;
        } catch (error) {
          report.errors.push((error as Error).message);
        }
      } else if (!group.order && old?.order && orderChanged) {
        for (const unit of members) {
          const order = list[unit].thing.order;
          this.simulation.giveOrder(unit, order);
          this.orders[unit] = order;
          this.previewOrdered.delete(unit);
        }
        report.groups++;
      }
    }
  }

  private appended(unit: number, order: UnitOrder): UnitOrder {
    const point = order.kind === "move" ? order.to : null;
    const current = this.orders[unit];
    if (!point || !current || (current.kind !== "move" && current.kind !== "waypoints")) return order;
    const points: OrderPoint[] = current.kind === "move" ? [current.to] : current.points;
    const info = this.simulation.unitInfo(unit);
    const left = info.orderKind === "move" ? points.slice(Math.min(info.orderIndex, points.length - 1)) : [];
    const route = [...left, point].slice(-MAX_ORDER_POINTS);
    return route.length === 1 ? { kind: "move", to: route[0] } : { kind: "waypoints", points: route };
  }

  private giveGroupMove(group: GroupId, members: readonly number[], to: OrderPoint): void {
    this.simulation.giveGroupOrder(group, to);
    for (const unit of members) {
      this.orders[unit] = { kind: "move", to };
      this.previewOrdered.add(unit);
    }
  }

  /** The group whose members are exactly these units, if there is one. */
  private wholeGroup(units: readonly number[]): GroupId | undefined {
    const list = unitThings(this.document);
    const first = list[units[0]]?.thing.unit?.group;
    if (first === undefined) return undefined;
    const members = list.flatMap((entry, i) => (entry.thing.unit?.group === first ? [i] : []));
    const chosen = new Set(units);
    return members.length === chosen.size && members.every((i) => chosen.has(i)) ? first : undefined;
  }

  private documentOrders(document: LevelDocument): (UnitOrder | undefined)[] {
    return unitThings(document).map((entry) => entry.thing.order);
  }

  /** Core slot handle -> unit index in document order. */
  private slotPositions(): Map<number, number> {
    const map = new Map<number, number>();
    this.simulation.handles().forEach((handle, i) => map.set(handle, i));
    return map;
  }
}

interface UnitThing {
  thing: Thing;
  index: number;
}

function unitThings(document: LevelDocument): UnitThing[] {
  const list: UnitThing[] = [];
  document.things.forEach((thing, index) => {
    if (thing.type === "unit") list.push({ thing, index });
  });
  return list;
}

/** Where a unit starts: moving it re-creates it (changing its group does not). */
function placeKey(thing: Thing): string {
  return JSON.stringify([thing.x, thing.y, thing.angle]);
}

/** A unit's movement fields (its `unit` without the group): a change is set in place with ww_unit_set_def. */
function movementKey(thing: Thing): string {
  const fields = { ...thing.unit };
  delete fields.group;
  return JSON.stringify(fields);
}

/** The document's groups by the key the core mapping uses (1 and "1" differ). */
function groupsById(document: LevelDocument): Map<string, UnitGroup> {
  return new Map((document.groups ?? []).map((group) => [groupKey(group.id), group]));
}

/** Unit indices (document order) of each group's members. */
function groupMembers(document: LevelDocument): Map<string, number[]> {
  const members = new Map<string, number[]>();
  unitThings(document).forEach((entry, unit) => {
    const group = entry.thing.unit?.group;
    if (group === undefined) return;
    const key = groupKey(group);
    members.set(key, [...(members.get(key) ?? []), unit]);
  });
  return members;
}

function sameBytes(a: Uint8Array, b: Uint8Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** Indices above `after` move by `by` (removal: the index itself goes). */
function shiftIndices(set: Set<number>, after: number, by: number): Set<number> {
  const next = new Set<number>();
  for (const i of set) {
    if (by < 0 && i === after) continue;
    next.add(i > after ? i + by : i);
  }
  return next;
}
