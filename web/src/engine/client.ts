// The page side of the engine worker, the one client the page uses for the
// core: typed requests, the frame stream, crash capture and restart. The page
// keeps the level document; after a crash the worker is restarted and
// `onCrash` lets the page load its document into the new engine (and the
// preview resume from its last snapshot), so the user's work is untouched.

import type { ScriptLogEntry } from "../core/world";
import type { PreviewFrame, WalkFrame } from "./frames";
import type { DebugInspection } from "./scriptDebugger";
import type { CrashReport, EngineMessage, EngineRequests, RequestMap, RequestType } from "./protocol";

type Pending = { resolve: (value: unknown) => void; reject: (error: Error) => void };

const HISTORY = 20;

export class EngineClient implements EngineRequests {
  private worker!: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  private readonly history: string[] = [];
  /** Called after a crash, once a fresh worker is running: load the level into it again. */
  onCrash: (report: CrashReport) => void = () => {};
  /** Every frame the engine publishes. */
  onFrame: (frame: PreviewFrame) => void = () => {};
  /** Every walk frame (the player after a batch of ticks). */
  onWalkFrame: (frame: WalkFrame) => void = () => {};
  /** The engine stopped the preview (the core refused to go on); the message says why. */
  onPreviewFailed: (message: string) => void = () => {};
  /** The scripts' prints and runtime errors, as the engine steps them (the script panel's console). */
  onScriptLog: (entries: ScriptLogEntry[]) => void = () => {};
  /** The script debugger paused the preview (null: it runs again). */
  onScriptPaused: (inspection: DebugInspection | null) => void = () => {};
  restarts = 0;

  constructor(private readonly createWorker: () => Worker) {
    this.start();
  }

  private start(): void {
    this.worker = this.createWorker();
    this.worker.onmessage = (event: MessageEvent<EngineMessage>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.crashed({
        buildId: "unknown",
        message: event.message || "the engine worker failed",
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
      .map(([key, value]) => (value instanceof ArrayBuffer || ArrayBuffer.isView(value) ? `${key}=<${value.byteLength} bytes>` : `${key}=${summarise(value)}`))
      .join(" ");
    this.history.push(`${new Date().toISOString()} ${type} ${summary}`.trim());
    if (this.history.length > HISTORY) this.history.shift();
  }

  private receive(message: EngineMessage): void {
    if ("type" in message) {
      if (message.type === "frame") this.onFrame(message.frame);
      else if (message.type === "walkFrame") this.onWalkFrame(message.frame);
      else if (message.type === "previewFailed") this.onPreviewFailed(message.message);
      else if (message.type === "scriptLog") this.onScriptLog(message.entries);
      else if (message.type === "scriptPaused") this.onScriptPaused(message.inspection);
      else if (message.type === "scriptResumed") this.onScriptPaused(null);
      else this.crashed(message.crash);
      return;
    }
    const pending = this.pending.get(message.id);
    this.pending.delete(message.id);
    if ("error" in message) {
      pending?.reject(new Error(message.error.message));
      if (message.crash) this.crashed(message.crash);
    } else {
      pending?.resolve(message.result);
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

/** A request field for the crash report's message list: documents are summarised, not copied whole. */
function summarise(value: unknown): string {
  const text = JSON.stringify(value) ?? String(value);
  return text.length > 200 ? `${text.slice(0, 200)}… (${text.length} characters)` : text;
}
