// The page side of WAD export: one export worker, started on first use, answering
// one request at a time.

import type { LevelDocument } from "../level/types";
import { ExportError, type ExportOptions, type ExportReport } from "./export";
import type { ExportRequest, ExportResponse } from "./exportProtocol";

export class WadExporter {
  private worker: Worker | undefined;
  private busy = false;

  /** Resolves with the WAD; rejects with ExportError when the level does not fit the format. */
  export(document: LevelDocument, options: ExportOptions): Promise<{ bytes: Uint8Array; report: ExportReport }> {
    if (this.busy) return Promise.reject(new Error("an export is already running"));
    this.busy = true;
    const worker = (this.worker ??= new Worker(new URL("./exportWorker.ts", import.meta.url), { type: "module" }));
    return new Promise<{ bytes: Uint8Array; report: ExportReport }>((resolve, reject) => {
      worker.onmessage = (event: MessageEvent<ExportResponse>) => {
        const response = event.data;
        if (response.type === "wad") resolve({ bytes: new Uint8Array(response.buffer), report: response.report });
        else if (response.name === "ExportError") reject(new ExportError(response.message, response.problems));
        else reject(new Error(response.message));
      };
      worker.onerror = (event) => {
        event.preventDefault();
        this.worker?.terminate();
        this.worker = undefined;
        reject(new Error(`the export worker failed: ${event.message || "unknown error"}`));
      };
      const request: ExportRequest = { type: "export", document, options };
      worker.postMessage(request);
    }).finally(() => (this.busy = false));
  }
}
