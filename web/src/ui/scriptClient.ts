// The page's side of the script worker: sends each version of the scripts and
// hands back the diagnostics of the newest one (an answer for a version that a
// newer one replaced is dropped).

import type { LevelNames, ScriptSource } from "../script/index";
import type { ScriptCompileRequest, ScriptCompileResponse } from "./scriptProtocol";

export class ScriptCompiler {
  private worker: Worker | null = null;
  private nextId = 1;
  private latestId = 0;
  /** The diagnostics of the newest request, when they arrive. */
  onResult: (response: ScriptCompileResponse) => void = () => {};
  /** The worker failed to start or threw. */
  onError: (message: string) => void = () => {};

  /** Compiles `scripts` against `names` in the worker; returns the request's id. */
  compile(scripts: ScriptSource[], names: LevelNames): number {
    const id = this.nextId++;
    this.latestId = id;
    const request: ScriptCompileRequest = { id, scripts, names };
    this.ensureWorker().postMessage(request);
    return id;
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL("./scriptWorker.ts", import.meta.url), { type: "module" });
    worker.onmessage = (event: MessageEvent<ScriptCompileResponse>) => {
      if (event.data.id === this.latestId) this.onResult(event.data);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      this.worker?.terminate();
      this.worker = null;
      this.onError(`the script worker failed: ${event.message || "unknown error"}`);
    };
    this.worker = worker;
    return worker;
  }
}
