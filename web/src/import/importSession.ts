// The UI side of one WAD import: owns a dedicated import worker for one file.

import type { ImportRequest, ImportResponse, MapSummary } from "./importProtocol";

type DocumentResponse = Extract<ImportResponse, { type: "document" }>;

/** An error reported by the import worker, keeping the importer's error name (e.g. "WadError"). */
export class ImportFailure extends Error {
  constructor(name: string, message: string) {
    super(message);
    this.name = name;
  }
}

export class ImportSession {
  private readonly worker = new Worker(new URL("./importWorker.ts", import.meta.url), { type: "module" });
  private waiting: { resolve: (response: ImportResponse) => void; reject: (error: Error) => void } | null = null;
  private onProgress: (fraction: number, stage: string) => void = () => {};

  constructor() {
    this.worker.onmessage = (event: MessageEvent<ImportResponse>) => {
      const response = event.data;
      if (response.type === "progress") {
        this.onProgress(response.fraction, response.stage);
        return;
      }
      const waiting = this.waiting;
      this.waiting = null;
      if (!waiting) return;
      if (response.type === "error") waiting.reject(new ImportFailure(response.name, response.message));
      else waiting.resolve(response);
    };
    this.worker.onerror = (event) => {
      event.preventDefault();
      const waiting = this.waiting;
      this.waiting = null;
      waiting?.reject(new Error(`the import worker failed: ${event.message || "unknown error"}`));
    };
  }

  /** Sends the WAD (transferred) and resolves with its maps. */
  async open(buffer: ArrayBuffer, fileName: string): Promise<MapSummary[]> {
    const response = await this.send({ type: "open", buffer, fileName }, [buffer]);
    if (response.type !== "maps") throw new Error(`the import worker answered "${response.type}" to "open"`);
    return response.maps;
  }

  async importMap(map: string, onProgress: (fraction: number, stage: string) => void): Promise<DocumentResponse> {
    this.onProgress = onProgress;
    const response = await this.send({ type: "import", map });
    if (response.type !== "document") throw new Error(`the import worker answered "${response.type}" to "import"`);
    return response;
  }

  close(): void {
    this.worker.terminate();
    this.waiting?.reject(new Error("the import was cancelled"));
    this.waiting = null;
  }

  private send(request: ImportRequest, transfer: Transferable[] = []): Promise<ImportResponse> {
    if (this.waiting) return Promise.reject(new Error("the import worker is busy"));
    return new Promise((resolve, reject) => {
      this.waiting = { resolve, reject };
      this.worker.postMessage(request, transfer);
    });
  }
}
