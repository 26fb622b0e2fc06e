// The UI side of the core worker: typed requests, crash capture, restart.
// The UI thread keeps the level document; after a crash the worker is restarted
// and the last loaded blob is loaded again, so the user's work is untouched.

import type { CrashReport, RequestMap, RequestType, WorkerResponse } from "./protocol";

type Pending = { resolve: (value: unknown) => void; reject: (error: Error) => void };

const HISTORY = 20;

export class CoreClient {
  private worker!: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  private readonly history: string[] = [];
  private lastBlob: ArrayBuffer | undefined;
  /** Called after a crash, once the worker has been restarted. */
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

  request<K extends RequestType>(
    type: K,
    payload: RequestMap[K]["request"],
    transfer: Transferable[] = [],
  ): Promise<RequestMap[K]["result"]> {
    const id = this.nextId++;
    this.remember(type, payload);
    // Keep a copy of a level blob (the original may be transferred), and remember it
    // for restarts only once the core has accepted it: a refused level is not reloaded.
    const blob = type === "loadLevel" ? (payload as { blob: ArrayBuffer }).blob.slice(0) : undefined;
    return new Promise((resolve, reject) => {
      const accept = (value: unknown) => {
        if (blob) this.lastBlob = blob;
        resolve(value as RequestMap[K]["result"]);
      };
      this.pending.set(id, { resolve: accept, reject });
      this.worker.postMessage({ id, type, ...payload }, transfer);
    });
  }

  private remember(type: string, payload: object): void {
    const summary = Object.entries(payload)
      .map(([key, value]) => (value instanceof ArrayBuffer ? `${key}=<${value.byteLength} bytes>` : `${key}=${JSON.stringify(value)}`))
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
    const blob = this.lastBlob;
    if (blob) void this.request("loadLevel", { blob: blob.slice(0) }).catch(() => {});
    this.onCrash(full);
  }
}
