// The page side of the preview worker: typed requests and the frame stream.

import type { PreviewFrame, PreviewMessage, PreviewRequestMap, PreviewRequestType } from "./previewProtocol";

type Pending = { resolve: (value: unknown) => void; reject: (error: Error) => void };

export class PreviewClient {
  private readonly worker: Worker;
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  /** Every frame the worker publishes. */
  onFrame: (frame: PreviewFrame) => void = () => {};
  /** The worker stopped the preview (the core refused or trapped); the message says why. */
  onFailed: (message: string) => void = () => {};

  constructor(createWorker: () => Worker) {
    this.worker = createWorker();
    this.worker.onmessage = (event: MessageEvent<PreviewMessage>) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.onFailed(event.message || "the preview worker failed");
    };
  }

  request<K extends PreviewRequestType>(type: K, payload: PreviewRequestMap[K]["request"]): Promise<PreviewRequestMap[K]["result"]> {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (value: unknown) => void, reject });
      this.worker.postMessage({ id, type, ...payload });
    });
  }

  private receive(message: PreviewMessage): void {
    if ("type" in message) {
      if (message.type === "frame") this.onFrame(message.frame);
      else this.onFailed(message.message);
      return;
    }
    const pending = this.pending.get(message.id);
    this.pending.delete(message.id);
    if ("error" in message) pending?.reject(new Error(message.error.message));
    else pending?.resolve(message.result);
  }
}
