// The page's side of the level check worker: one check at a time; a newer
// check (the user opened something else) ends the older one's worker, so a
// document that takes long to validate never holds up the next.

import { ShareError } from "../share/errors";
import type { PreparedLevel } from "../level/prepare";
import type { CheckResponse, CheckSource } from "./checkProtocol";

/** The check was ended because a newer one started; the caller drops its result. */
export class CheckSuperseded extends Error {
  constructor() {
    super("a newer level was opened");
    this.name = "CheckSuperseded";
  }
}

export type CheckProgress = (stage: string, fraction: number) => void;

interface Running {
  id: number;
  resolve: (level: PreparedLevel) => void;
  reject: (error: Error) => void;
  progress: CheckProgress;
}

export class LevelChecker {
  private worker: Worker | null = null;
  private running: Running | null = null;
  private nextId = 1;

  /** Decodes, validates and packs `source` in the worker. Rejects with ShareError for a link that is not a level. */
  check(source: CheckSource, progress: CheckProgress = () => {}): Promise<PreparedLevel> {
    if (this.running) this.stop(new CheckSuperseded());
    const worker = this.ensureWorker();
    const id = this.nextId++;
    const transfer = "bytes" in source ? [source.bytes] : [];
    return new Promise((resolve, reject) => {
      this.running = { id, resolve, reject, progress };
      worker.postMessage({ id, source }, transfer);
    });
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL("./checkWorker.ts", import.meta.url), { type: "module" });
    worker.onmessage = (event: MessageEvent<CheckResponse>) => this.receive(event.data);
    worker.onerror = (event) => {
      event.preventDefault();
      this.stop(new Error(`the level check worker failed: ${event.message || "unknown error"}`));
    };
    this.worker = worker;
    return worker;
  }

  private receive(response: CheckResponse): void {
    const running = this.running;
    if (!running || running.id !== response.id) return;
    if (response.type === "progress") return running.progress(response.stage, response.fraction);
    this.running = null;
    if (response.type === "done") running.resolve(response.level);
    else running.reject(response.name === "ShareError" ? new ShareError(response.message) : new Error(response.message));
  }

  /** Ends the worker (and with it a check that may run for long) and rejects the running check. */
  private stop(error: Error): void {
    this.worker?.terminate();
    this.worker = null;
    const running = this.running;
    this.running = null;
    running?.reject(error);
  }
}
