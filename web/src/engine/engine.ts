// The engine: one wasm core, the loaded level (kept equal to the page's
// document by levelSync.ts: in-place patches or a whole load), and the units
// preview's world (PreviewSession) stepped on a fixed 60 Hz clock times the
// speed, independent of the page's rendering. Requests are answered in the
// order given; queries (sectorAt, nearestWall, slide, walk) at once, never
// waiting for a tick. After each batch of ticks it publishes a frame
// (frames.ts). Headless: worker.ts runs it in the page's worker, tests run the
// same class in Node.

import type { Core, CoreLevel } from "../core/core";
import type { PlayerState } from "../core/world";
import type { LevelDocument } from "../level/types";
import { PreviewSession, type PlayerInput } from "../sim/preview";
import { routeWidthProblems } from "../sim/routeWidths";
import { moveShapes, simulateMove } from "../core/moves";
import { packMove } from "../level/packMove";
import { Simulation, SimulationError, STATE_STRIDE } from "../sim/simulation";
import { PREVIEW_SPEEDS, TICK_RATE, WALK_MIRROR_BYTES, writeWalkMirror, type PreviewFrame } from "./frames";
import { writeLevelMirror, type LevelAnswer } from "./levelMirror";
import type { EngineMessage, EngineRequest, LevelUpdated, RequestMap } from "./protocol";
import { ScriptDebugger, type DebugInspection } from "./scriptDebugger";
import type { ScriptLogEntry } from "../core/world";
import type { Breakpoint, ScriptSource } from "../script/index";

/** Longest catch-up in one batch (a tab in the background must not freeze the engine when it returns). */
const MAX_TICKS_PER_BATCH = 30;
/** Shortest wall time between two snapshots sent with frames (for the restore after a crash). */
const SNAPSHOT_EVERY_MS = 1000;

/** Where the engine's pushed messages go (the worker posts them to the page), with the buffers to transfer. */
export type EnginePost = (message: EngineMessage, transfer: ArrayBuffer[]) => void;

/** An error the engine throws for a trap is recognised by this (worker.ts turns it into a crash report). */
export type TrapTest = (error: unknown) => boolean;

export class Engine {
  private level: CoreLevel | undefined;
  private session: PreviewSession | undefined;
  private playing = false;
  private speed = 1;
  private overlays = false;
  private inspect = -1;
  /** Fractional ticks owed to the clock. */
  private owed = 0;
  private lastClock = 0;
  private timer: ReturnType<typeof setInterval> | undefined;
  /** The states of the last frame (the "previous" of the next one). */
  private lastPublished: Float64Array | undefined;
  private snapshotSentAt = -Infinity;
  private snapshotTick = -1;
  /**
   * Walk mode: the player is in the preview's world when it runs, else in a
   * world of its own (`own`, no units) on the engine's level.
   */
  private walk: { own: Simulation | undefined; input: PlayerInput; last: PlayerState } | undefined;
  /** The page's walk mirror (frames.ts), from walkStart; and the walk frames published, counted over the engine's life. */
  private walkMirror: SharedArrayBuffer | undefined;
  private walkSeq = 0;
  /** The script debugger: breakpoints, and the pause the preview's world is frozen in (null: none). */
  private readonly scriptDebugger = new ScriptDebugger();
  private paused: DebugInspection | null = null;
  /** A step resumed whose thread waits: the world plays until the step pauses it. */
  private stepping = false;
  /** The page's scripts as last sent with the breakpoints (the preview's document may hold older ones). */
  private debugScripts: ScriptSource[] | null = null;
  private debugDocumentCache: { base: LevelDocument; scripts: ScriptSource[] | null; document: LevelDocument } | null = null;
  /** Log point lines not yet posted (they go out with the scripts' log). */
  private debugLog: ScriptLogEntry[] = [];
  /** Called when stepping on the clock threw (the preview is paused). */
  onClockError: (error: unknown) => void = () => {};

  constructor(
    private readonly core: Core,
    private readonly post: EnginePost,
    private readonly isTrap: TrapTest,
  ) {}

  /** Answers one request with its RequestMap result (the worker handles them one after another). */
  handle(request: EngineRequest): unknown {
    const c = this.core;
    switch (request.type) {
      case "init":
        return { buildId: c.buildId() };
      case "loadLevel": {
        const started = performance.now();
        const next = c.loadLevel(new Uint8Array(request.blob), { cellsPerEdge: request.cellsPerEdge });
        // The world moves to the new level before the old one is freed.
        this.levelChangedUnderPreview(next);
        this.level?.destroy();
        this.level = next;
        return this.updated(next, performance.now() - started, request.answer);
      }
      case "patchLevel": {
        if (!this.level) throw new Error("no level is loaded to patch; send the whole level");
        const started = performance.now();
        this.level.patch({ sectors: request.sectors, edges: request.edges, vertices: request.vertices });
        this.levelChangedUnderPreview(this.level);
        return this.updated(this.level, performance.now() - started, request.answer);
      }
      case "sectorAt":
        return this.level ? this.level.sectorAt(request.x, request.y) : -1;
      case "nearestWall":
        return this.level?.nearestWall(request.x, request.y, request.sector) ?? null;
      case "slide":
        return this.requireLevel().slide(request.x, request.y, request.dx, request.dy, request.radius);
      case "walk":
        return this.requireLevel().walk(request.state, request.dx, request.dy, request.dt, request.def);
      case "debugTrap":
        c.debugTrap();
        throw new Error("the debug trap returned");

      case "previewStart":
        return this.startPreview(request.document, request.snapshot);
      case "previewUnits": {
        const s = this.requireSession();
        const report = s.applyDocument({ ...s.currentDocument, things: request.units.things, groups: request.units.groups, moves: request.units.moves });
        if (report.restarted) this.inspect = -1;
        this.keepPlayerInPreview();
        this.pump(true);
        return report;
      }
      case "previewControl":
        if (request.speed !== undefined) {
          if (!PREVIEW_SPEEDS.includes(request.speed as (typeof PREVIEW_SPEEDS)[number])) {
            throw new Error(`speed ${request.speed} is not one of ${PREVIEW_SPEEDS.join(", ")}`);
          }
          this.speed = request.speed;
        }
        // Play while the debugger holds the world paused is Continue.
        if (request.playing && this.paused) {
          this.resume("continue");
          return null;
        }
        if (request.playing !== undefined) this.setPlaying(request.playing && !!this.session);
        this.pump(true);
        return null;
      case "previewStep": {
        this.setPlaying(false);
        const s = this.requireSession();
        if (request.ticks > 0) {
          const started = performance.now();
          const stepped = this.advanceSession(request.ticks);
          this.publish(stepped, performance.now() - started);
          this.postLog(s.takeScriptLog());
        }
        return null;
      }
      case "previewReset":
        this.paused = null;
        this.requireSession().reset();
        this.keepPlayerInPreview();
        this.setPlaying(false);
        this.pump(true);
        return null;
      case "previewScrub": {
        this.setPlaying(false);
        const tick = this.scrubQuietly(request.tick, false);
        this.pump(true);
        return { tick };
      }
      case "previewOrder": {
        const errors = this.requireSession().order(request.units, request.order, request.append);
        this.pump(true);
        return { errors };
      }
      case "debugBreakpoints":
        if (request.scripts) this.debugScripts = request.scripts;
        this.setBreakpoints(request.breakpoints);
        return null;
      case "debugResume":
        this.resume(request.how);
        return null;
      case "debugPause": {
        const s = this.requireSession();
        if (this.paused) return null;
        if (!s.scriptWorld.pauseScripts()) throw new Error("the level has no scripts to pause in (or they do not compile)");
        this.stepping = true;
        return null;
      }
      case "debugStepBack":
        return { tick: this.stepBack() };
      case "debugReverseContinue":
        return { tick: this.reverseContinue() };
      case "debugInspect":
        return this.paused;
      case "previewOptions":
        this.overlays = request.overlays;
        this.inspect = request.inspect;
        this.pump(true);
        return null;
      case "previewStop": {
        this.paused = null;
        const player = this.takePlayer();
        this.stopPreview();
        if (player) this.placePlayer(player.x, player.y, player.yaw);
        return null;
      }

      case "walkStart":
        this.stopWalk();
        this.walkMirror = request.mirror?.byteLength === WALK_MIRROR_BYTES ? request.mirror : undefined;
        return this.placePlayer(request.x, request.y, request.yaw);
      case "walkInput":
        if (!this.walk) throw new Error("not walking; start walk mode first");
        this.walk.input = { vx: request.vx, vy: request.vy, yaw: request.yaw };
        if (this.walk.own) this.walk.own.setPlayerInput(request.vx, request.vy, request.yaw);
        else this.requireSession().setPlayerInput(this.walk.input);
        this.pump(false, true);
        return null;
      case "walkStop":
        this.stopWalk();
        return null;
      case "walkUse":
        if (!this.walk) throw new Error("not walking; start walk mode first");
        if (this.walk.own) this.walk.own.usePlayer();
        else this.requireSession().usePlayer();
        return null;

      case "moveSurface": {
        const move = { sector: request.sector, surface: request.surface, height: request.height, speed: request.speed, mode: request.mode };
        if (this.session) this.session.moveSurface(move);
        else if (this.walk?.own) this.walk.own.moveSurface(move);
        else throw new Error("no world is running to move a surface in; start the preview or walk mode first");
        this.pump(true);
        return null;
      }
      case "routeWidths":
        return this.routeWidths(request.document);
      case "simulateMove": {
        const words = packMove(request.move);
        const lead = (request.lead ?? []).map((m) => packMove(m));
        const simulation = simulateMove(this.core, words, Math.round(request.move.duration * 60), request.opponent, lead);
        return request.shapes ? { simulation, shapes: moveShapes(this.core, words) } : { simulation };
      }
    }
  }

  /** The running preview (tests read its state). */
  get preview(): PreviewSession | undefined {
    return this.session;
  }

  /** Stops the clock (a crashed engine must not step again). */
  halt(): void {
    this.walk = undefined;
    this.setPlaying(false);
  }

  // ---- walk mode ----

  /** Puts the player at (x, y) in the preview's world (playing it) or a world of its own; starts the clock. */
  private placePlayer(x: number, y: number, yaw: number): PlayerState {
    const input = { vx: 0, vy: 0, yaw };
    let own: Simulation | undefined;
    if (this.session) {
      this.session.createPlayer(x, y, yaw);
      this.setPlaying(true);
    } else {
      own = Simulation.empty(this.core, this.requireLevel());
      try {
        own.createPlayer(x, y, yaw);
      } catch (error) {
        own.destroy();
        throw error;
      }
    }
    const state = own ? own.playerState()! : this.session!.playerState()!;
    this.walk = { own, input, last: state };
    this.updateClock();
    this.publishWalk(0);
    return state;
  }

  /** The player's place when walking (for moving it to another world), after removing it. */
  private takePlayer(): { x: number; y: number; yaw: number } | undefined {
    const walk = this.walk;
    if (!walk) return undefined;
    const state = walk.own ? walk.own.playerState() : this.session?.playerState();
    this.stopWalk();
    return state ? { x: state.x, y: state.y, yaw: walk.input.yaw } : { x: walk.last.x, y: walk.last.y, yaw: walk.input.yaw };
  }

  private stopWalk(): void {
    const walk = this.walk;
    if (!walk) return;
    this.walk = undefined;
    if (walk.own) walk.own.destroy();
    else if (this.session?.playerState()) this.session.destroyPlayer();
    this.updateClock();
  }

  /** A preview reset or restart made a new world: the walking player goes into it where it was. */
  private keepPlayerInPreview(): void {
    const walk = this.walk;
    if (!walk || walk.own || !this.session || this.session.playerState()) return;
    this.session.createPlayer(walk.last.x, walk.last.y, walk.input.yaw);
    this.session.setPlayerInput(walk.input);
  }

  private publishWalk(stepped: number): void {
    const walk = this.walk;
    if (!walk) return;
    const state = walk.own ? walk.own.playerState() : this.session?.playerState();
    if (!state) return;
    const previous = stepped > 0 ? walk.last : state;
    walk.last = state;
    const surfaces = walk.own ? walk.own.movedSurfaces() : this.session!.movedSurfaces();
    const lights = walk.own ? walk.own.litSectors() : this.session!.litSectors();
    const frame = { state, previous, stepped, speed: walk.own ? 1 : this.speed, seq: ++this.walkSeq, at: performance.timeOrigin + performance.now() };
    if (this.walkMirror) writeWalkMirror(this.walkMirror, frame);
    this.post({ type: "walkFrame", frame: { ...frame, surfaces, lights } }, [surfaces.buffer as ArrayBuffer, lights.buffer as ArrayBuffer]);
  }

  private requireLevel(): CoreLevel {
    if (!this.level) throw new Error("no level is loaded");
    return this.level;
  }

  private requireSession(): PreviewSession {
    if (!this.session) throw new Error("the preview is not running; start it first");
    return this.session;
  }

  /** The answer to a level update, written to the page's level mirror too when it sent one. */
  private updated(next: CoreLevel, workerMs: number, answer: LevelAnswer | undefined): LevelUpdated {
    const doneAt = performance.timeOrigin + performance.now();
    const result = {
      sectorCount: next.sectorCount,
      stats: next.stats(),
      memoryPeak: this.core.memoryPeak(),
      linearMemory: this.core.linearMemoryBytes(),
      workerMs,
      doneAt,
    };
    if (answer) writeLevelMirror(answer, result);
    return result;
  }

  // ---- the preview ----

  /** A world of its own on the loaded level, laid out from `document`'s units and groups, asked and thrown away. */
  private routeWidths(document: LevelDocument): RequestMap["routeWidths"]["result"] {
    if (!this.level) return [];
    let sim: Simulation;
    try {
      sim = Simulation.create(this.core, document, { level: this.level });
    } catch (error) {
      if (error instanceof SimulationError) return []; // units the core refuses: the validator says why
      throw error;
    }
    try {
      return routeWidthProblems(sim, document);
    } finally {
      sim.destroy();
    }
  }

  private startPreview(document: LevelDocument, snapshot: Uint8Array | undefined): RequestMap["previewStart"]["result"] {
    this.paused = null;
    this.stepping = false;
    const next = new PreviewSession(this.core, document, this.level);
    const player = this.takePlayer();
    this.stopPreview();
    this.session = next;
    let restoredTick: number | null = null;
    if (snapshot) {
      try {
        next.resume(snapshot);
        restoredTick = next.tick;
      } catch (error) {
        if (this.isTrap(error)) throw error;
        // The document's units changed since the snapshot: start at tick 0.
      }
    }
    if (player) this.placePlayer(player.x, player.y, player.yaw);
    this.pump(true);
    return { units: next.unitCount, buildId: this.core.buildId(), restoredTick };
  }

  private stopPreview(): void {
    this.setPlaying(false);
    this.session?.destroy();
    this.session = undefined;
    this.lastPublished = undefined;
    this.inspect = -1;
    this.snapshotSentAt = -Infinity;
    this.snapshotTick = -1;
  }

  /** The engine's level was loaded again or patched: the running preview's units go on on it. */
  private levelChangedUnderPreview(next: CoreLevel): void {
    this.walk?.own?.useLevel(next);
    if (!this.session) return;
    try {
      this.session.levelChanged(next);
    } catch (error) {
      if (this.isTrap(error)) throw error;
      // The world cannot run on the edited level: the preview stops; the level edit itself stands.
      this.stopPreview();
      this.post({ type: "previewFailed", message: (error as Error).message }, []);
      return;
    }
    this.pump(true);
  }

  /**
   * Steps what the clock owes (when playing) and publishes a frame; `force`
   * publishes even without ticks. `early` (the player's input changed): a tick
   * that is partly due is stepped now, so a key moves the player within a frame
   * instead of at the clock's next beat. The clock then owes less: the world
   * runs at most one tick ahead of wall time, and at its rate on average.
   */
  private pump(force: boolean, early = false): void {
    const own = this.walk?.own;
    if (!this.session && !own) return;
    const now = performance.now();
    let ticks = 0;
    if (this.playing || own) {
      this.owed += ((now - this.lastClock) / 1000) * TICK_RATE * (own ? 1 : this.speed);
      ticks = Math.max(0, Math.min(MAX_TICKS_PER_BATCH, Math.floor(this.owed)));
      if (early && ticks === 0 && this.owed > 0) ticks = 1;
      this.owed = Math.min(this.owed - ticks, 1);
    }
    this.lastClock = now;
    if (ticks === 0 && !force) return;
    if (own) {
      own.step(ticks);
    } else {
      const started = performance.now();
      const stepped = this.advanceSession(ticks);
      this.publish(stepped, performance.now() - started);
    }
    this.postLog((own ?? this.session!).takeScriptLog());
    if (ticks > 0 || force) this.publishWalk(ticks);
  }

  /**
   * Publishes the state now with the previously published one (the page draws
   * between the two over the time the stepped ticks take); without ticks
   * (pause, scrub, edit) both are the state now.
   */
  private publish(stepped: number, stepMs: number): void {
    const s = this.session!;
    const states = s.states();
    const previous = stepped > 0 && this.lastPublished && this.lastPublished.length === states.length ? this.lastPublished : states.slice();
    this.lastPublished = states.slice();
    // Units scripts spawned come after the document's: no thing (-1).
    const things = new Int32Array(states.length / STATE_STRIDE).fill(-1);
    for (let i = 0; i < s.unitCount; i++) things[i] = s.thingIndex(i);
    const now = performance.now();
    // Never a snapshot of a world paused mid-tick (it would restore as a tick half done).
    const snapshot = !this.paused && s.tick !== this.snapshotTick && now - this.snapshotSentAt >= SNAPSHOT_EVERY_MS ? s.snapshot() : null;
    if (snapshot) {
      this.snapshotSentAt = now;
      this.snapshotTick = s.tick;
    }
    const frame: PreviewFrame = {
      tick: s.tick,
      oldest: s.oldestTick,
      latest: s.latestTick,
      playing: this.playing,
      speed: this.speed,
      stepped,
      states,
      previous,
      things,
      overlays: this.overlays ? s.overlays() : null,
      inspection: this.inspect >= 0 ? s.inspect(this.inspect) : null,
      stepMs,
      snapshot,
      surfaces: s.movedSurfaces(),
      lights: s.litSectors(),
      characters: s.unitCharacters(),
    };
    const transfer = [states.buffer, previous.buffer, things.buffer, frame.surfaces.buffer, frame.lights.buffer, frame.characters.buffer] as ArrayBuffer[];
    if (snapshot) transfer.push(snapshot.buffer as ArrayBuffer);
    if (frame.overlays) {
      const o = frame.overlays;
      transfer.push(...([o.pathPoints.buffer, o.pathStart.buffer, o.predictions.buffer, o.slots.buffer, o.collisions.buffer] as ArrayBuffer[]));
    }
    this.post({ type: "frame", frame }, transfer);
  }

  // ---- the script debugger ----

  /** The preview's document with the page's latest scripts (one object while neither changes: the debugger caches by it). */
  private debugDocument(): LevelDocument {
    const base = this.session!.currentDocument;
    const c = this.debugDocumentCache;
    if (c && c.base === base && c.scripts === this.debugScripts) return c.document;
    const document = this.debugScripts ? { ...base, scripts: this.debugScripts } : base;
    this.debugDocumentCache = { base, scripts: this.debugScripts, document };
    return document;
  }

  private postLog(entries: ScriptLogEntry[]): void {
    const log = this.debugLog.length ? [...this.debugLog.splice(0), ...entries] : entries;
    if (log.length > 0) this.post({ type: "scriptLog", entries: log }, []);
  }

  /** Steps the preview up to `ticks`, stopping where the debugger pauses it; frozen while paused. */
  private advanceSession(ticks: number): number {
    const s = this.session!;
    if (this.paused) return 0;
    if (!this.scriptDebugger.active && !this.stepping) return s.advance(ticks);
    this.scriptDebugger.arm(s.scriptWorld, this.debugDocument());
    const stepped = s.advance(ticks, () => this.checkPause());
    if (this.paused) this.pausedNow();
    return stepped;
  }

  /** After a tick or a resume: whether the world stays paused (the debugger's breakpoint rules). */
  private checkPause(): boolean {
    const s = this.session!;
    if (!this.scriptDebugger.settle(s.scriptWorld, this.debugDocument(), s.tick, this.debugLog, () => s.takeScriptLog())) return false;
    this.paused = this.scriptDebugger.inspect(s.scriptWorld, this.debugDocument(), s.tick);
    return true;
  }

  private pausedNow(): void {
    this.stepping = false;
    this.setPlaying(false);
    if (this.paused) this.post({ type: "scriptPaused", inspection: this.paused }, []);
  }

  private setBreakpoints(breakpoints: Breakpoint[]): void {
    const before = new Set(this.scriptDebugger.breakpointKeys());
    this.scriptDebugger.setBreakpoints(breakpoints);
    const s = this.session;
    if (!s) return;
    // A new log point prints what it would have in the ticks already played.
    const added = breakpoints.filter((b) => b.logMessage !== undefined && !before.has(ScriptDebugger.key(b)));
    if (added.length > 0 && !this.paused) this.backfill(added);
    this.scriptDebugger.arm(s.scriptWorld, this.debugDocument());
  }

  /**
   * Re-runs the recorded history with only these log points armed and posts
   * what they print, then is back where it was (the run is deterministic; the
   * scripts' own output of those ticks is not repeated).
   */
  private backfill(logPoints: Breakpoint[]): void {
    const s = this.session!;
    const world = s.scriptWorld;
    const now = s.tick;
    if (now <= s.oldestTick) return;
    const keys = new Set(logPoints.map((b) => ScriptDebugger.key(b)));
    this.postLog(s.takeScriptLog());
    this.scriptDebugger.arm(world, this.debugDocument(), (b) => keys.has(ScriptDebugger.key(b)));
    const lines: ScriptLogEntry[] = [];
    s.rerun(now, () => {
      this.scriptDebugger.settle(world, this.debugDocument(), s.tick, lines, () => []);
    });
    s.takeScriptLog();
    this.scriptDebugger.disarm(world);
    if (lines.length > 0) this.post({ type: "scriptLog", entries: lines }, []);
  }

  /** A scrub with the breakpoints out (replayed ticks do not pause), the log of the replayed ticks dropped when `quiet`. */
  private scrubQuietly(target: number, quiet: boolean, afterStep?: () => void): number {
    const s = this.requireSession();
    this.paused = null;
    this.stepping = false;
    this.scriptDebugger.disarm(s.scriptWorld);
    const tick = s.scrubTo(target, afterStep);
    if (quiet) s.takeScriptLog();
    if (this.scriptDebugger.active) this.scriptDebugger.arm(s.scriptWorld, this.debugDocument());
    return tick;
  }

  private resume(how: "continue" | "stepIn" | "stepOver" | "stepOut"): void {
    const s = this.requireSession();
    const world = s.scriptWorld;
    const was = this.paused;
    this.paused = null;
    if (world.scriptPause().reason !== "none") {
      this.scriptDebugger.arm(world, this.debugDocument());
      if (world.resumeScripts(how)) this.checkPause();
    } else if (was && how !== "continue") {
      // Between ticks (after a step back) there is no line to step from: a step runs one tick.
      this.stepping = false;
      this.advanceSession(1);
      if (!this.paused) this.paused = this.scriptDebugger.inspect(world, this.debugDocument(), s.tick, true);
    }
    if (this.paused) {
      this.pausedNow();
      this.pump(true);
      return;
    }
    this.stepping = how !== "continue";
    this.post({ type: "scriptResumed" }, []);
    this.setPlaying(true);
    this.pump(true);
  }

  /** Back one tick: restore the nearest snapshot, re-run to the tick before, paused there between ticks. */
  private stepBack(): number {
    const s = this.requireSession();
    const tick = this.scrubQuietly(Math.max(s.oldestTick, s.tick - 1), true);
    this.paused = this.scriptDebugger.inspect(s.scriptWorld, this.debugDocument(), tick, true);
    this.pausedNow();
    this.pump(true);
    return tick;
  }

  /**
   * Back to the latest earlier tick in which a breakpoint pauses: re-runs the
   * history with the breakpoints (conditions checked, nothing logged or
   * counted) to find it, then runs to that tick's pause.
   */
  private reverseContinue(): number | null {
    const s = this.requireSession();
    const world = s.scriptWorld;
    // Paused mid-tick, that tick's earlier hits do not count: search the ticks before it.
    const now = world.scriptPause().reason !== "none" ? s.tick - 1 : s.tick;
    this.paused = null;
    this.stepping = false;
    let found = -1;
    this.scriptDebugger.arm(world, this.debugDocument());
    s.rerun(now, () => {
      while (world.scriptPause().reason !== "none") {
        if (this.scriptDebugger.wouldPause(world, this.debugDocument())) found = s.tick;
        world.resumeScripts("continue");
      }
    });
    s.takeScriptLog();
    if (found < 0) {
      this.paused = this.scriptDebugger.inspect(world, this.debugDocument(), s.tick, true);
      this.pausedNow();
      this.pump(true);
      return null;
    }
    this.scrubQuietly(found - 1, true);
    this.advanceSession(1);
    if (!this.paused) this.paused = this.scriptDebugger.inspect(world, this.debugDocument(), s.tick, true);
    this.pausedNow();
    this.pump(true);
    return found;
  }

  private setPlaying(next: boolean): void {
    this.playing = next;
    this.owed = 0;
    this.lastClock = performance.now();
    this.updateClock();
  }

  /** The clock runs while the preview plays or the player walks in a world of its own. */
  private updateClock(): void {
    const running = this.playing || !!this.walk?.own;
    if (running && this.timer === undefined) {
      this.lastClock = performance.now();
      this.timer = setInterval(() => this.clockTick(), 1000 / TICK_RATE);
    }
    if (!running && this.timer !== undefined) {
      clearInterval(this.timer);
      this.timer = undefined;
    }
  }

  private clockTick(): void {
    try {
      this.pump(false);
    } catch (error) {
      this.setPlaying(false);
      if (!this.isTrap(error)) this.post({ type: "previewFailed", message: (error as Error).message ?? String(error) }, []);
      this.onClockError(error);
    }
  }
}
