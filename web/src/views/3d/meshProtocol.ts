// Messages between the 3D view and the mesh worker (meshWorker.ts).

import type { SectorMesh, SurfaceKind, SurfaceRange } from "./sectorMesh";
import type { SectorJob } from "./sectorJob";

export interface MeshRequest {
  id: number;
  job: SectorJob;
}

/**
 * A built mesh, its surfaces packed six numbers each (kind, first triangle,
 * triangle count, edge a, edge b, material; -1 without an edge) in one
 * transferred array, the materials as indices into `materials`: a huge sector
 * has one surface per wall, and 80,000 small objects cost the page's thread
 * far more to receive than one buffer.
 */
export type MeshResponse = { id: number; mesh: Omit<SectorMesh, "surfaces">; surfaces: PackedSurfaces } | { id: number; error: string };

export interface PackedSurfaces {
  ranges: Int32Array;
  materials: string[];
}

export const SURFACE_KINDS: readonly SurfaceKind[] = ["floor", "ceiling", "wall", "lower", "upper", "middle"];

const STRIDE = 6;

export function packSurfaces(surfaces: readonly SurfaceRange[]): PackedSurfaces {
  const ranges = new Int32Array(surfaces.length * STRIDE);
  const materials: string[] = [];
  const index = new Map<string, number>();
  surfaces.forEach((r, i) => {
    let m = index.get(r.material);
    if (m === undefined) {
      m = materials.push(r.material) - 1;
      index.set(r.material, m);
    }
    ranges.set([SURFACE_KINDS.indexOf(r.kind), r.firstTriangle, r.triangleCount, r.edge?.a ?? -1, r.edge?.b ?? -1, m], i * STRIDE);
  });
  return { ranges, materials };
}

export function unpackSurfaces({ ranges, materials }: PackedSurfaces): SurfaceRange[] {
  const surfaces: SurfaceRange[] = new Array(ranges.length / STRIDE);
  for (let i = 0, o = 0; o < ranges.length; i++, o += STRIDE) {
    const surface: SurfaceRange = {
      kind: SURFACE_KINDS[ranges[o]],
      firstTriangle: ranges[o + 1],
      triangleCount: ranges[o + 2],
      material: materials[ranges[o + 5]],
    };
    if (ranges[o + 3] >= 0) surface.edge = { a: ranges[o + 3], b: ranges[o + 4] };
    surfaces[i] = surface;
  }
  return surfaces;
}
