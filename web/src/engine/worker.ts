// The engine worker: runs one Engine (engine.ts) on the page's one wasm core
// and answers {id, type, ...} requests in the order sent.
//
// A trap in the core (WebAssembly.RuntimeError or a CoreAbortError), in a
// request or on the clock, is reported as a crash; the worker is then dead and
// the page restarts it, loads its document into it again and restores the
// preview from the last snapshot it received (client.ts).

import wasmUrl from "../../../core-wasm/build/core.wasm?url";
import { Core, CoreAbortError, CoreLoadError } from "../core/core";
import { Engine } from "./engine";
import type { CrashReport, EngineMessage, EngineRequest } from "./protocol";

let enginePromise: Promise<Engine> | undefined;
let engine: Engine | undefined;
let buildId = "unknown";
let dead = false;

function post(message: EngineMessage, transfer: Transferable[] = []): void {
  (self as unknown as Worker).postMessage(message, transfer);
}

/** Instantiates the core once; requests that arrive meanwhile wait for the same engine, in order. */
function ensureEngine(): Promise<Engine> {
  enginePromise ??= (async () => {
    const response = await fetch(wasmUrl);
    if (!response.ok) throw new Error(`could not fetch the core (${wasmUrl}): HTTP ${response.status}`);
    const core = await Core.create(await WebAssembly.compileStreaming(response));
    buildId = core.buildId();
    engine = new Engine(core, post, isTrap);
    engine.onClockError = (error) => {
      if (isTrap(error)) post({ type: "crash", crash: crashed(error as Error) });
    };
    return engine;
  })();
  // A failed start (e.g. the network) may be retried by the next request.
  enginePromise.catch(() => (enginePromise = undefined));
  return enginePromise;
}

function isTrap(error: unknown): boolean {
  return error instanceof WebAssembly.RuntimeError || error instanceof CoreAbortError;
}

/** The core trapped: nothing in it can be trusted any more; the page restarts the worker. */
function crashed(error: Error): CrashReport {
  dead = true;
  engine?.halt();
  return { buildId, message: error.message, stack: error.stack ?? "", lastMessages: [], time: new Date().toISOString() };
}

async function answer(request: EngineRequest): Promise<void> {
  if (dead) {
    post({ id: request.id, error: { message: "the core has crashed; the engine is restarting" } });
    return;
  }
  try {
    post({ id: request.id, result: (await ensureEngine()).handle(request) });
  } catch (error) {
    const err = error instanceof Error ? error : new Error(String(error));
    if (isTrap(error)) {
      post({ id: request.id, error: { message: `the core crashed: ${err.message}` }, crash: crashed(err) });
    } else {
      post({ id: request.id, error: { message: err.message, code: error instanceof CoreLoadError ? error.code : undefined } });
    }
  }
}

// Requests are handled one after another, in the order sent: the first waits for
// the core, and one sent right after it (a "play" after "previewStart") must not
// be handled before it.
let queue: Promise<void> = Promise.resolve();
self.onmessage = (event: MessageEvent<EngineRequest>) => {
  const request = event.data;
  queue = queue.then(() => answer(request));
};
