// The core worker: owns one wasm core instance, answers {id, type, ...} requests.
// A trap in the core (WebAssembly.RuntimeError or a CoreAbortError) is reported
// as a crash; the UI then restarts the worker and loads its document into it again.

import wasmUrl from "../../../core-wasm/build/core.wasm?url";
import { Core, CoreAbortError, CoreLevel, CoreLoadError } from "./core";
import type { CrashReport, LevelUpdated, WorkerRequest, WorkerResponse } from "./protocol";

let corePromise: Promise<Core> | undefined;
let level: CoreLevel | undefined;
let buildId = "unknown";
let dead = false;

/** Instantiates the core once; requests that arrive meanwhile wait for the same instance, in order. */
function ensureCore(): Promise<Core> {
  corePromise ??= (async () => {
    const response = await fetch(wasmUrl);
    if (!response.ok) throw new Error(`could not fetch the core (${wasmUrl}): HTTP ${response.status}`);
    const module = await WebAssembly.compileStreaming(response);
    const core = await Core.create(module);
    buildId = core.buildId();
    return core;
  })();
  // A failed start (e.g. the network) may be retried by the next request.
  corePromise.catch(() => (corePromise = undefined));
  return corePromise;
}

async function handle(request: WorkerRequest): Promise<unknown> {
  const c = await ensureCore();
  switch (request.type) {
    case "init":
      return { buildId };
    case "loadLevel": {
      const started = performance.now();
      const next = c.loadLevel(new Uint8Array(request.blob), { cellsPerEdge: request.cellsPerEdge });
      level?.destroy();
      level = next;
      return updated(c, next, performance.now() - started);
    }
    case "patchLevel": {
      if (!level) throw new Error("no level is loaded to patch; send the whole level");
      const started = performance.now();
      level.patch({ sectors: request.sectors, edges: request.edges, vertices: request.vertices });
      return updated(c, level, performance.now() - started);
    }
    case "sectorAt":
      return level ? level.sectorAt(request.x, request.y) : -1;
    case "nearestWall": {
      return level?.nearestWall(request.x, request.y, request.sector) ?? null;
    }
    case "slide":
      if (!level) throw new Error("no level is loaded");
      return level.slide(request.x, request.y, request.dx, request.dy, request.radius);
    case "walk":
      if (!level) throw new Error("no level is loaded");
      return level.walk(request.state, request.dx, request.dy, request.dt, request.def);
    case "debugTrap":
      c.debugTrap();
      throw new Error("the debug trap returned");
  }
}

function updated(c: Core, next: CoreLevel, workerMs: number): LevelUpdated {
  const doneAt = performance.timeOrigin + performance.now();
  return { sectorCount: next.sectorCount, stats: next.stats(), memoryPeak: c.memoryPeak(), linearMemory: c.linearMemoryBytes(), workerMs, doneAt };
}

function isTrap(error: unknown): boolean {
  return error instanceof WebAssembly.RuntimeError || error instanceof CoreAbortError;
}

self.onmessage = async (event: MessageEvent<WorkerRequest>) => {
  const request = event.data;
  let response: WorkerResponse;
  if (dead) {
    response = { id: request.id, error: { message: "the core has crashed; the worker is restarting" } };
  } else {
    try {
      response = { id: request.id, result: await handle(request) };
    } catch (error) {
      const err = error instanceof Error ? error : new Error(String(error));
      if (isTrap(error)) {
        dead = true;
        const crash: CrashReport = {
          buildId,
          message: err.message,
          stack: err.stack ?? "",
          lastMessages: [],
          time: new Date().toISOString(),
        };
        response = { id: request.id, error: { message: `the core crashed: ${err.message}` }, crash };
      } else {
        response = {
          id: request.id,
          error: { message: err.message, code: error instanceof CoreLoadError ? error.code : undefined },
        };
      }
    }
  }
  (self as unknown as Worker).postMessage(response);
};
