// The mesh worker: builds the meshes of sectors too large to build on the
// page's thread (see LevelMeshes), one at a time, from a SectorJob.

import { packSurfaces, type MeshRequest, type MeshResponse } from "./meshProtocol";
import { buildJob } from "./sectorJob";

self.onmessage = (event: MessageEvent<MeshRequest>) => {
  const { id, job } = event.data;
  try {
    const { surfaces: ranges, ...mesh } = buildJob(job, job.sector);
    const surfaces = packSurfaces(ranges);
    (self as unknown as Worker).postMessage({ id, mesh, surfaces } satisfies MeshResponse, [
      mesh.positions.buffer,
      mesh.colors.buffer,
      mesh.uvs.buffer,
      mesh.lights.buffer,
      mesh.indices.buffer,
      surfaces.ranges.buffer,
    ]);
  } catch (error) {
    (self as unknown as Worker).postMessage({ id, error: (error as Error).message } satisfies MeshResponse);
  }
};
