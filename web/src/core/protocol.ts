// Messages between the UI thread and the core worker: {id, type, ...} answered
// by {id, result} or {id, error}. A trap inside the core is answered with
// {id, error, crash} and the worker is then considered dead.

import type { LevelPatch } from "../level/pack";
import type { LevelStats, NearestWall, WalkerDef, WalkerState } from "./core";

/** The worker's level after a load or a patch; `workerMs` is the time the worker spent on it. */
export interface LevelUpdated {
  sectorCount: number;
  stats: LevelStats;
  memoryPeak: number;
  linearMemory: number;
  workerMs: number;
  /** When the worker had applied it: performance.timeOrigin + performance.now() there (epoch ms, for benchmarks). */
  doneAt: number;
}

export interface RequestMap {
  init: { request: Record<string, never>; result: { buildId: string } };
  loadLevel: { request: { blob: ArrayBuffer; cellsPerEdge?: number }; result: LevelUpdated };
  /**
   * Patches the loaded level in place (LevelPacker's patch: the records of
   * wwLevel_Patch) instead of loading a new blob; fails, changing nothing, when no
   * level is loaded or a record is bad: the UI then sends the whole blob.
   */
  patchLevel: { request: LevelPatch; result: LevelUpdated };
  sectorAt: { request: { x: number; y: number }; result: number };
  nearestWall: { request: { x: number; y: number; sector: number }; result: NearestWall | null };
  slide: { request: { x: number; y: number; dx: number; dy: number; radius: number }; result: { x: number; y: number; sector: number } };
  walk: { request: { state: WalkerState; dx: number; dy: number; dt: number; def?: WalkerDef }; result: WalkerState };
  debugTrap: { request: Record<string, never>; result: never };
}

export type RequestType = keyof RequestMap;

export type WorkerRequest = { [K in RequestType]: { id: number; type: K } & RequestMap[K]["request"] }[RequestType];

export interface CrashReport {
  /** Build id of the core that trapped. */
  buildId: string;
  /** The trap message, e.g. "unreachable" or "memory access out of bounds". */
  message: string;
  stack: string;
  /** The last messages the UI sent to the worker, oldest first (large payloads summarised). */
  lastMessages: string[];
  time: string;
}

export type WorkerResponse = { id: number; result: unknown } | { id: number; error: { message: string; code?: number }; crash?: CrashReport };
