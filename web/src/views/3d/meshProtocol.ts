// Messages between the 3D view and the mesh worker (meshWorker.ts).

import type { SectorMesh, SurfaceKind, SurfaceRange } from "./sectorMesh";
import type { SectorJob } from "./sectorJob";

export interface MeshRequest {
  id: number;
  job: SectorJob;
}

/**
 * A built mesh, its surfaces packed five numbers each (kind, first triangle,
 * triangle count, edge a, edge b; -1 without an edge) in one transferred
 * array: a huge sector has one surface per wall, and 80,000 small objects cost
 * the page's thread far more to receive than one buffer.
 */
export type MeshResponse = { id: number; mesh: Omit<SectorMesh, "surfaces">; surfaces: Int32Array } | { id: number; error: string };

export const SURFACE_KINDS: readonly SurfaceKind[] = ["floor", "ceiling", "wall", "lower", "upper"];

export function packSurfaces(surfaces: readonly SurfaceRange[]): Int32Array {
  const packed = new Int32Array(surfaces.length * 5);
  surfaces.forEach((r, i) => packed.set([SURFACE_KINDS.indexOf(r.kind), r.firstTriangle, r.triangleCount, r.edge?.a ?? -1, r.edge?.b ?? -1], i * 5));
  return packed;
}

export function unpackSurfaces(packed: Int32Array): SurfaceRange[] {
  const surfaces: SurfaceRange[] = new Array(packed.length / 5);
  for (let i = 0, o = 0; o < packed.length; i++, o += 5) {
    const surface: SurfaceRange = { kind: SURFACE_KINDS[packed[o]], firstTriangle: packed[o + 1], triangleCount: packed[o + 2] };
    if (packed[o + 3] >= 0) surface.edge = { a: packed[o + 3], b: packed[o + 4] };
    surfaces[i] = surface;
  }
  return surfaces;
}
