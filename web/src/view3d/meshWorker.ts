// The mesh worker: builds the meshes of sectors too large to build on the
// page's thread (see LevelMeshes), one at a time, from a SectorJob.

import type { SectorMesh } from "./sectorMesh";
import { buildJob, type SectorJob } from "./sectorJob";

export interface MeshRequest {
  id: number;
  job: SectorJob;
}

export type MeshResponse = { id: number; mesh: SectorMesh } | { id: number; error: string };

self.onmessage = (event: MessageEvent<MeshRequest>) => {
  const { id, job } = event.data;
  try {
    const mesh = buildJob(job, job.sector);
    (self as unknown as Worker).postMessage({ id, mesh } satisfies MeshResponse, [mesh.positions.buffer, mesh.colors.buffer, mesh.indices.buffer]);
  } catch (error) {
    (self as unknown as Worker).postMessage({ id, error: (error as Error).message } satisfies MeshResponse);
  }
};
