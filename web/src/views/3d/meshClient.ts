// The page's side of the mesh worker (meshWorker.ts): builds sent one by one,
// answered in order.

import { unpackSurfaces, type MeshRequest, type MeshResponse } from "./meshProtocol";
import type { SectorMesh } from "./sectorMesh";
import type { SectorJob } from "./sectorJob";

export class MeshWorkerClient {
  private worker: Worker | null = null;
  private readonly waiting = new Map<number, { resolve: (mesh: SectorMesh) => void; reject: (error: Error) => void }>();
  private nextId = 1;

  build(job: SectorJob): Promise<SectorMesh> {
    const worker = this.ensureWorker();
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      worker.postMessage({ id, job } satisfies MeshRequest, [job.neighbors.buffer, job.offsets.buffer, job.levelVertices.buffer]);
    });
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const { reject } of this.waiting.values()) reject(new Error("the 3D view was closed"));
    this.waiting.clear();
  }

  private ensureWorker(): Worker {
    if (this.worker) return this.worker;
    const worker = new Worker(new URL("./meshWorker.ts", import.meta.url), { type: "module" });
    worker.onmessage = (event: MessageEvent<MeshResponse>) => {
      const response = event.data;
      const waiting = this.waiting.get(response.id);
      this.waiting.delete(response.id);
      if (!waiting) return;
      if ("mesh" in response) waiting.resolve({ ...response.mesh, surfaces: unpackSurfaces(response.surfaces) });
      else waiting.reject(new Error(response.error));
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const pending = [...this.waiting.values()];
      this.waiting.clear();
      this.worker?.terminate();
      this.worker = null;
      for (const { reject } of pending) reject(new Error(`the mesh worker failed: ${event.message || "unknown error"}`));
    };
    this.worker = worker;
    return worker;
  }
}
