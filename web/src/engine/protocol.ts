// Messages between the page and the engine worker (worker.ts): requests
// {id, type, ...} answered in order by {id, result} or {id, error}; a trap in
// the core is answered with {id, error, crash} (or pushed as {type: "crash"}
// when it happens on the clock) and the worker is then dead. The engine also
// pushes {type: "frame"} after each batch of ticks (see frames.ts) and
// {type: "previewFailed"} when the core refused to go on with the preview, and
// {type: "scriptLog"} with the scripts' output of the ticks it stepped, and
// {type: "scriptPaused"} / {type: "scriptResumed"} from the script debugger.

import type { LevelPatch } from "../level/pack";
import type { LevelDocument, Problem, UnitOrder } from "../level/types";
import type { LevelStats, NearestWall, WalkerDef, WalkerState } from "../core/core";
import type { PlayerState, ScriptLogEntry, ScriptResume } from "../core/world";
import type { Breakpoint, ScriptSource } from "../script/index";
import type { DebugInspection } from "./scriptDebugger";
import type { LiveEditReport, PlayerInput } from "../sim/preview";
import type { SurfaceMove } from "../sim/simulation";
import type { PreviewFrame, WalkFrame } from "./frames";
import type { Move } from "../level/types";
import type { BodyShape, MoveSimulation } from "../core/moves";
import type { LevelAnswer } from "./levelMirror";

/** The engine's level after a load or a patch; `workerMs` is the time the worker spent on it. */
export interface LevelUpdated {
  sectorCount: number;
  stats: LevelStats;
  memoryPeak: number;
  linearMemory: number;
  workerMs: number;
  /** When the worker had applied it: performance.timeOrigin + performance.now() there (epoch ms, for benchmarks). */
  doneAt: number;
}

/** The parts of a document the units preview reads (its move library too); the geometry comes from the engine's level. */
export type PreviewUnits = Pick<LevelDocument, "things" | "groups" | "moves">;

export interface RequestMap {
  init: { request: Record<string, never>; result: { buildId: string } };
  /** `answer`: where the worker also writes its answer (levelMirror.ts), read by the page in its next animation frame. */
  loadLevel: { request: { blob: ArrayBuffer; cellsPerEdge?: number; answer?: LevelAnswer }; result: LevelUpdated };
  /**
   * Patches the loaded level in place (LevelPacker's patch: the records of
   * wwLevel_Patch) instead of loading a new blob; fails, changing nothing, when no
   * level is loaded or a record is bad: the page then sends the whole blob.
   */
  patchLevel: { request: LevelPatch & { answer?: LevelAnswer }; result: LevelUpdated };
  sectorAt: { request: { x: number; y: number }; result: number };
  nearestWall: { request: { x: number; y: number; sector: number }; result: NearestWall | null };
  slide: { request: { x: number; y: number; dx: number; dy: number; radius: number }; result: { x: number; y: number; sector: number } };
  walk: { request: { state: WalkerState; dx: number; dy: number; dt: number; def?: WalkerDef }; result: WalkerState };
  debugTrap: { request: Record<string, never>; result: never };

  /**
   * Starts (or starts again) a preview of this document's units at tick 0, paused,
   * on the engine's loaded level; with `snapshot` (after a crash) it resumes from it.
   */
  previewStart: { request: { document: LevelDocument; snapshot?: Uint8Array }; result: { units: number; buildId: string; restoredTick: number | null } };
  /** The edited units, groups and moves: applied to the running simulation. */
  previewUnits: { request: { units: PreviewUnits }; result: LiveEditReport };
  previewControl: { request: { playing?: boolean; speed?: number }; result: null };
  previewStep: { request: { ticks: number }; result: null };
  previewReset: { request: Record<string, never>; result: null };
  previewScrub: { request: { tick: number }; result: { tick: number } };
  /** A preview-only order (never stored in the document). */
  previewOrder: { request: { units: number[]; order: UnitOrder; append: boolean }; result: { errors: string[] } };
  /** What each frame carries besides positions: overlay data, the inspected unit (-1 none). */
  previewOptions: { request: { overlays: boolean; inspect: number }; result: null };
  previewStop: { request: Record<string, never>; result: null };

  /**
   * Walk mode: puts the player body in the world (the preview's when it runs,
   * which then plays; else a world of its own on the engine's level) and steps
   * it on the engine's clock; walk frames follow.
   */
  /** `mirror`: a WALK_MIRROR_BYTES SharedArrayBuffer the engine writes each walk frame into as well (frames.ts). */
  walkStart: { request: { x: number; y: number; yaw: number; mirror?: SharedArrayBuffer }; result: PlayerState };
  /** The held keys as the player's move from the next tick on (map units per second, yaw in radians). */
  walkInput: { request: PlayerInput; result: null };
  walkStop: { request: Record<string, never>; result: null };
  /** The player presses use (docs/scripting.md "Edge events"): seen on the next tick. */
  walkUse: { request: Record<string, never>; result: null };

  /**
   * A debug command (before scripts drive movers): starts a sector mover in the world that
   * runs (the preview's, else walk mode's own); the next frames carry the moved heights.
   * Fails when no world runs or the core refuses the move.
   */
  moveSurface: { request: SurfaceMove; result: null };

  /**
   * Width warnings (sim/routeWidths.ts) for this document's units and groups
   * on the engine's loaded level: units too wide for every route, formations
   * that will break at a portal, goals with no route. Empty without a level.
   */
  routeWidths: { request: { document: LevelDocument }; result: Problem[] };

  /**
   * The move editor: the move re-simulated from its start on its character in a
   * physics world of its own (not the preview's), every tick recorded
   * (core/moves.ts); with `shapes`, the character's body shapes too.
   */
  simulateMove: {
    /** `lead`: the moves its `after` chain plays first, oldest first (validate-moves.ts moveLead). */
    request: { move: Move; opponent: number; shapes?: boolean; lead?: Move[] };
    result: { simulation: MoveSimulation; shapes?: BodyShape[] };
  };

  /**
   * The script debugger (docs/scripting.md "Debugging"). Breakpoints replace the
   * previous set; a new log point also prints what it would have printed in the
   * ticks already played (re-run from the history, the world unchanged).
   * `scripts`: the document's scripts now (the preview's document may be older),
   * compiled again for the lines and names of the program the core runs.
   */
  debugBreakpoints: { request: { breakpoints: Breakpoint[]; scripts?: ScriptSource[] }; result: null };
  /** Pause: the world pauses at the next line any thread starts (it plays on until one does). */
  debugPause: { request: Record<string, never>; result: null };
  /** Goes on from a pause: continue, or a step by line in the paused thread. */
  debugResume: { request: { how: ScriptResume }; result: null };
  /** Back one tick (restore the nearest snapshot, re-run to the tick before), paused there. */
  debugStepBack: { request: Record<string, never>; result: { tick: number } };
  /** Back to the latest earlier tick in which a breakpoint pauses, paused at it; tick null when there is none. */
  debugReverseContinue: { request: Record<string, never>; result: { tick: number | null } };
  /** What a pause shows now; null when the world is not paused by the debugger. */
  debugInspect: { request: Record<string, never>; result: DebugInspection | null };
}

export type RequestType = keyof RequestMap;

export type EngineRequest = { [K in RequestType]: { id: number; type: K } & RequestMap[K]["request"] }[RequestType];

/** The engine's requests as levelSync.ts and tests use them (EngineClient implements it). */
export interface EngineRequests {
  /** `transfer`: the buffers to move to the worker (Transferable[]: ArrayBuffer here). */
  request<K extends RequestType>(type: K, payload: RequestMap[K]["request"], transfer?: ArrayBuffer[]): Promise<RequestMap[K]["result"]>;
}

export interface CrashReport {
  /** Build id of the core that trapped. */
  buildId: string;
  /** The trap message, e.g. "unreachable" or "memory access out of bounds". */
  message: string;
  stack: string;
  /** The last messages the page sent to the engine, oldest first (large payloads summarised). */
  lastMessages: string[];
  time: string;
}

export type EngineMessage =
  | { id: number; result: unknown }
  | { id: number; error: { message: string; code?: number }; crash?: CrashReport }
  | { type: "frame"; frame: PreviewFrame }
  | { type: "walkFrame"; frame: WalkFrame }
  | { type: "previewFailed"; message: string }
  /** The scripts' prints and runtime errors of the ticks just stepped (docs/scripting.md), in order. */
  | { type: "scriptLog"; entries: ScriptLogEntry[] }
  /** The script debugger paused the preview's world (it stays frozen until debugResume), or it runs again. */
  | { type: "scriptPaused"; inspection: DebugInspection }
  | { type: "scriptResumed" }
  | { type: "crash"; crash: CrashReport };
