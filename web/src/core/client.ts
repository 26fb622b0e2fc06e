// The UI side of the core worker: typed requests, crash capture, restart.
// The UI thread keeps the level document; after a crash the worker is restarted
// and `onCrash` lets the page load its document into the new core, so the user's
// work is untouched. The client holds no copy of the level itself.

import type { CrashReport, RequestMap, RequestType, WorkerResponse } from "./protocol";

type Pending = { resolve: (value: unknown) => void; reject: (error: Error) => void };

const HISTORY = 20;

export class CoreClient {
  private worker!: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  private readonly history: string[] = [];
  /** Called after a crash, once a fresh worker is running: load the level into it again. */
  onCrash: (report: CrashReport) => void = () => {};
  restarts = 0;

  constructor(private readonly createWorker: () => Worker) {
    this.start();
  }

  private start(): void {
    this.worker = this.createWorker();
    this.worker.onmessage = (event: MessageEvent<WorkerResponse>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.crashed({
        buildId: "unknown",
        message: event.message || "the core worker failed",
        stack: `${event.filename}:${event.lineno}:${event.colno}`,
        lastMessages: [],
        time: new Date().toISOString(),
      });
    };
  }

  request<K extends RequestType>(type: K, payload: RequestMap[K]["request"], transfer: Transferable[] = []): Promise<RequestMap[K]["result"]> {
    const id = this.nextId++;
    this.remember(type, payload);
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (value: unknown) => void, reject });
      this.worker.postMessage({ id, type, ...payload }, transfer);
    });
  }

  private remember(type: string, payload: object): void {
    const summary = Object.entries(payload)
      .map(([key, value]) =>
        value instanceof ArrayBuffer || ArrayBuffer.isView(value) ? `${key}=<${value.byteLength} bytes>` : `${key}=${JSON.stringify(value)}`,
      )
      .join(" ");
    this.history.push(`${new Date().toISOString()} ${type} ${summary}`.trim());
    if (this.history.length > HISTORY) this.history.shift();
  }

  private receive(response: WorkerResponse): void {
    const pending = this.pending.get(response.id);
    this.pending.delete(response.id);
    if ("error" in response) {
      pending?.reject(new Error(response.error.message));
      if (response.crash) this.crashed(response.crash);
    } else {
      pending?.resolve(response.result);
    }
  }

  private crashed(report: CrashReport): void {
    const full: CrashReport = { ...report, lastMessages: [...this.history] };
    this.worker.terminate();
    for (const [, pending] of this.pending) pending.reject(new Error("the core crashed"));
    this.pending.clear();
    this.restarts++;
    this.start();
    this.onCrash(full);
  }
}
