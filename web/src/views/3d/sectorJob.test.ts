import { describe, expect, it } from "vitest";
import { createGridLevel } from "../../level/create";
import { derivePortals } from "../../level/index";
import type { LevelDocument } from "../../level/types";
import { LevelMeshes, REMOTE_SECTOR_HOLES } from "./levelMeshes";
import { buildSectorMesh, sectorEdgeOffsets, type SectorMesh } from "./sectorMesh";
import { buildJob, sectorJob, type SectorJob } from "./sectorJob";
import { packSurfaces, unpackSurfaces } from "./meshProtocol";

/** A room with `holes` pillars in a row, and a neighbour east of it with a raised floor and a lower ceiling. */
function pillaredRoom(holes: number): LevelDocument {
  const width = 32 * holes + 32;
  const vertices = [
    { x: 0, y: 0 },
    { x: width, y: 0 },
    { x: width, y: 64 },
    { x: 0, y: 64 },
    { x: width + 128, y: 0 },
    { x: width + 128, y: 64 },
  ];
  const loops: number[][] = [];
  for (let i = 0; i < holes; i++) {
    const k = vertices.length,
      x = 32 + 32 * i;
    vertices.push({ x, y: 24 }, { x, y: 40 }, { x: x + 16, y: 40 }, { x: x + 16, y: 24 });
    loops.push([k, k + 1, k + 2, k + 3]);
  }
  return {
    format: "wrightwood-level",
    version: 1,
    name: "pillars",
    vertices,
    edges: [{ a: 1, b: 2, flags: 4, special: 0, tag: 0, front: { upper: "UPPER", lower: "LOWER", middle: "MID" } }],
    sectors: [
      { polygons: [{ outer: [0, 1, 2, 3], holes: loops }], floor: 0, ceiling: 128, light: 200, floorMaterial: "FLAT1", ceilingMaterial: "CEIL1" },
      { polygons: [{ outer: [1, 4, 5, 2], holes: [] }], floor: 16, ceiling: 96, light: 128, floorMaterial: "#808080", ceilingMaterial: "#404040" },
    ],
    things: [],
    scripts: [],
    moves: [],
  } as LevelDocument;
}

const plain = (mesh: SectorMesh) => ({ positions: [...mesh.positions], colors: [...mesh.colors], indices: [...mesh.indices], surfaces: mesh.surfaces });

describe("a sector cut out of its level", () => {
  it("builds the same mesh as in the whole level, portal walls and materials included", () => {
    for (const doc of [pillaredRoom(5), createGridLevel(4, 3, 2, true)]) {
      const neighbors = derivePortals(doc);
      const offsets = sectorEdgeOffsets(doc);
      for (let s = 0; s < doc.sectors.length; s++) {
        const job = sectorJob(doc, s, neighbors, offsets);
        expect(job.doc.sectors.length).toBeLessThan(doc.sectors.length + 1);
        const cut = buildJob(job, s);
        expect(plain(cut)).toEqual(plain(buildSectorMesh(doc, s, neighbors, offsets)));
      }
    }
  });
});

describe("huge sectors built elsewhere", () => {
  it("sends surfaces packed and gets them back the same", () => {
    const doc = pillaredRoom(3);
    const mesh = buildSectorMesh(doc, 0, derivePortals(doc), sectorEdgeOffsets(doc));
    expect(mesh.surfaces.some((r) => r.edge) && mesh.surfaces.some((r) => !r.edge)).toBe(true);
    expect(unpackSurfaces(packSurfaces(mesh.surfaces))).toEqual(mesh.surfaces);
  });

  /** A remote builder run by hand: the test decides when each build arrives. */
  function heldRemote() {
    const jobs: { job: SectorJob; arrive: () => void }[] = [];
    const remote = (job: SectorJob) => new Promise<SectorMesh>((resolve) => jobs.push({ job, arrive: () => resolve(buildJob(job, job.sector)) }));
    return { jobs, remote };
  }

  it("shows a huge sector as its outline until its mesh arrives, small ones at once", async () => {
    const doc = pillaredRoom(REMOTE_SECTOR_HOLES + 1);
    const { jobs, remote } = heldRemote();
    const meshes = new LevelMeshes(remote);
    const built: number[][] = [];
    meshes.onBuilt = (sectors) => built.push(sectors);
    meshes.update(doc);
    expect(jobs).toHaveLength(1);
    expect(meshes.pending).toBe(1);
    const outline = meshes.all[0];
    expect(outline.indices.length).toBe(0);
    // One segment (two points) per loop edge, at floor height.
    expect(outline.outline!.length).toBe(6 * (4 + 4 * (REMOTE_SECTOR_HOLES + 1)));
    expect(meshes.all[1].indices.length).toBeGreaterThan(0);

    jobs[0].arrive();
    await Promise.resolve();
    await Promise.resolve();
    expect(built).toEqual([[0]]);
    expect(meshes.pending).toBe(0);
    const neighbors = derivePortals(doc);
    expect(plain(meshes.all[0])).toEqual(plain(buildSectorMesh(doc, 0, neighbors, sectorEdgeOffsets(doc))));
    expect(meshes.all[0].sector).toBe(0);
  });

  it("drops a build that a newer edit superseded", async () => {
    const doc = pillaredRoom(REMOTE_SECTOR_HOLES + 1);
    const { jobs, remote } = heldRemote();
    const meshes = new LevelMeshes(remote);
    meshes.update(doc);
    const raised = { ...doc, sectors: [{ ...doc.sectors[0], floor: 8 }, doc.sectors[1]] };
    meshes.update(raised, [0]);
    expect(jobs).toHaveLength(2);
    jobs[0].arrive();
    await Promise.resolve();
    await Promise.resolve();
    expect(meshes.pending).toBe(1);
    expect(meshes.all[0].outline).toBeDefined();
    jobs[1].arrive();
    await Promise.resolve();
    await Promise.resolve();
    expect(meshes.pending).toBe(0);
    expect(Math.min(...[...meshes.all[0].positions].filter((_, i) => i % 3 === 1))).toBe(8);
  });
});
