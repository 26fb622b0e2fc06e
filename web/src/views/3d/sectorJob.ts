// One sector cut out of its level, with everything its mesh reads and nothing
// else: so a huge sector (tens of thousands of holes or vertices) is built in
// the mesh worker from a small message, not from a copy of the whole level.

import type { Edge, LevelDocument, Sector } from "../../level/types";
import { buildSectorMesh, type SectorMesh } from "./sectorMesh";

/** What buildJob needs to build one sector. */
export interface SectorJob {
  /** The sector's index in the level. */
  sector: number;
  /** Sector 0 is the sector; the others stand for its neighbours (heights only). */
  doc: LevelDocument;
  neighbors: Int32Array;
  offsets: Uint32Array;
  /** The level's index of each of the job's vertices (walls name their edges in the level's numbering). */
  levelVertices: Uint32Array;
}

/** Builds the job's sector, its walls' edges numbered as in the whole level. */
export function buildJob(job: SectorJob, sector: number): SectorMesh {
  const mesh = buildSectorMesh(job.doc, 0, job.neighbors, job.offsets);
  for (const surface of mesh.surfaces) {
    if (surface.edge) surface.edge = { a: job.levelVertices[surface.edge.a], b: job.levelVertices[surface.edge.b] };
  }
  return { ...mesh, sector };
}

/** Loop vertices of a sector: what its mesh costs to build. */
export function sectorSize(doc: LevelDocument, sector: number): { vertices: number; holes: number } {
  let vertices = 0,
    holes = 0;
  for (const polygon of doc.sectors[sector].polygons) {
    vertices += polygon.outer.length;
    holes += polygon.holes.length;
    for (const hole of polygon.holes) vertices += hole.length;
  }
  return { vertices, holes };
}

/** Cuts sector `sector` out of `doc` (`neighbors` and `offsets` as LevelMeshes has them). */
export function sectorJob(doc: LevelDocument, sector: number, neighbors: ArrayLike<number>, offsets: Uint32Array): SectorJob {
  const source = doc.sectors[sector];
  const vertexIndex = new Map<number, number>();
  const vertices: LevelDocument["vertices"] = [];
  const remap = (v: number) => {
    let i = vertexIndex.get(v);
    if (i === undefined) {
      i = vertices.length;
      vertexIndex.set(v, i);
      vertices.push(doc.vertices[v]);
    }
    return i;
  };
  const polygons = source.polygons.map((p) => ({ outer: p.outer.map(remap), holes: p.holes.map((h) => h.map(remap)) }));
  const count = offsets[sector + 1] - offsets[sector];
  const localNeighbors = new Int32Array(count);
  const sectors: Sector[] = [{ ...source, polygons }];
  const neighborIndex = new Map<number, number>();
  for (let k = 0; k < count; k++) {
    const n = neighbors[offsets[sector] + k];
    if (n < 0) {
      localNeighbors[k] = -1;
      continue;
    }
    let i = neighborIndex.get(n);
    if (i === undefined) {
      i = sectors.length;
      neighborIndex.set(n, i);
      sectors.push({ ...doc.sectors[n], polygons: [] });
    }
    localNeighbors[k] = i;
  }
  // The edge records of its loop edges (for wall materials), in the sector's vertex numbering.
  const edges: Edge[] = [];
  for (const e of doc.edges) {
    const a = vertexIndex.get(e.a),
      b = vertexIndex.get(e.b);
    if (a !== undefined && b !== undefined) edges.push({ ...e, a, b });
  }
  return {
    sector,
    doc: { ...doc, vertices, edges, sectors, things: [], scripts: [], moves: [] } as LevelDocument,
    neighbors: localNeighbors,
    offsets: Uint32Array.of(0, count),
    levelVertices: Uint32Array.from(vertexIndex.keys()),
  };
}
