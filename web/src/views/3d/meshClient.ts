// The page's side of the mesh worker (meshWorker.ts): builds sent one by one,
// answered in order.

import { unpackSurfaces, type MeshRequest, type MeshResponse } from "./meshProtocol";
import type { SectorMesh } from "./sectorMesh";
import type { SectorJob } from "./sectorJob";
import { WorkerCalls } from "./workerCalls";

export class MeshWorkerClient {
  private readonly calls = new WorkerCalls<MeshRequest, MeshResponse, SectorMesh>(
    () => new Worker(new URL("./meshWorker.ts", import.meta.url), { type: "module" }),
    "the mesh worker",
    (response) => ({ ...response.mesh, surfaces: unpackSurfaces(response.surfaces) }),
  );

  build(job: SectorJob): Promise<SectorMesh> {
    return this.calls.call({ job }, [job.neighbors.buffer, job.offsets.buffer, job.levelVertices.buffer]);
  }

  dispose(): void {
    this.calls.dispose("the 3D view was closed");
  }
}
