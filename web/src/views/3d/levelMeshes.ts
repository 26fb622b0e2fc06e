// All sector meshes of a level, rebuilt per sector: an edit that touches some
// sectors rebuilds those and their neighbours (whose portal walls depend on them).
// A huge sector (a 20,000-hole one takes about a second to triangulate) is
// built by `remote` (the mesh worker) when there is one; until it answers the sector is
// shown as its outline, so no level holds up the page's thread.

import { derivePortals } from "../../level/validate";
import { sameLoops, sameVertices } from "../../level/compare";
import type { LevelDocument } from "../../level/types";
import { buildSectorMesh, sectorEdgeOffsets, type SectorMesh, type TextureHeights } from "./sectorMesh";
import { sectorJob, sectorSize, type SectorJob } from "./sectorJob";

/** Builds one sector's mesh elsewhere (the mesh worker). */
export type RemoteBuild = (job: SectorJob) => Promise<SectorMesh>;

/**
 * Sectors with more loop vertices or holes than this are built by `remote`:
 * on this machine a 4,000-vertex sector takes ~5 ms, and the sweep
 * triangulation of many holes about 35 µs per hole (20,000: 0.7 s).
 */
export const REMOTE_SECTOR_VERTICES = 4000;
export const REMOTE_SECTOR_HOLES = 64;

export class LevelMeshes {
  /** The document the meshes show, with its portals: the "before" side of the next edit. */
  private shown: Topology | undefined;
  private meshes: SectorMesh[] = [];
  /** Sectors whose mesh the worker is building, with the number of that build (a newer one supersedes it). */
  private readonly waiting = new Map<number, number>();
  private builds = 0;
  /** Sectors rebuilt by the last update (for views and for the benchmark). */
  lastRebuilt: number[] = [];
  /** Called when remotely built sectors' meshes arrive (their placeholders are replaced). */
  onBuilt: (sectors: number[]) => void = () => {};

  /** The textures' heights, for alignment and two-sided middle textures (none known: flat colours). */
  private heights: TextureHeights = () => undefined;

  constructor(private readonly remote?: RemoteBuild) {}

  /**
   * Builds every sector again with these texture heights (the textures
   * arrived or went): alignment depends on them, and a two-sided edge's
   * middle texture is drawn only when its texture is known. Returns the
   * sectors rebuilt; huge sectors go to the worker, which aligns with the
   * default height.
   */
  setTextureHeights(heights: TextureHeights): number[] {
    this.heights = heights;
    return this.shown ? this.update(this.shown.doc) : [];
  }

  /** How many sectors show their outline while the worker builds them. */
  get pending(): number {
    return this.waiting.size;
  }

  get all(): readonly SectorMesh[] {
    return this.meshes;
  }

  /**
   * Brings the meshes up to `doc`. With `touched` (sector indices changed by an
   * edit, sector count unchanged), only those and their neighbours are rebuilt.
   */
  update(doc: LevelDocument, touched?: readonly number[]): number[] {
    const before = this.shown;
    // An edit that moved no vertex and changed no sector's loops (heights, materials, sides) keeps the portals.
    const after: Topology =
      before && sameLoops(before.doc, doc) && sameVertices(before.doc, doc)
        ? { doc, neighbors: before.neighbors, offsets: before.offsets }
        : { doc, neighbors: derivePortals(doc), offsets: sectorEdgeOffsets(doc) };
    let rebuild: number[];
    if (!touched || !before || before.doc.sectors.length !== doc.sectors.length) {
      rebuild = doc.sectors.map((_, i) => i);
      this.meshes = new Array(doc.sectors.length);
      this.waiting.clear();
    } else {
      const set = new Set<number>();
      for (const s of touched) {
        if (s < 0 || s >= doc.sectors.length) continue;
        set.add(s);
        // Neighbours before and after the edit: their portal walls face this sector.
        addNeighbors(before, s, set);
        addNeighbors(after, s, set);
      }
      rebuild = [...set].sort((a, b) => a - b);
    }
    for (const s of rebuild) {
      if (this.remote && isLarge(doc, s)) {
        this.meshes[s] = this.buildRemotely(after, s);
      } else {
        this.waiting.delete(s);
        this.meshes[s] = buildSectorMesh(doc, s, after.neighbors, after.offsets, this.heights);
      }
    }
    this.shown = after;
    this.lastRebuilt = rebuild;
    return rebuild;
  }

  /**
   * Heights only changed (a running world's sector movers): `doc` has the shown document's
   * topology, with some sectors' floors or ceilings moved. Rebuilds those sectors and their
   * neighbours on the portals already derived (no pass over the whole level), so a moving
   * door costs the meshes of the door and the rooms beside it. Falls back to update() when
   * nothing is shown yet or the sector count differs.
   */
  updateHeights(doc: LevelDocument, moved: readonly number[]): number[] {
    const shown = this.shown;
    if (!shown || shown.doc.sectors.length !== doc.sectors.length) return this.update(doc, moved);
    const topology: Topology = { doc, neighbors: shown.neighbors, offsets: shown.offsets };
    const set = new Set<number>();
    for (const s of moved) {
      if (s < 0 || s >= doc.sectors.length) continue;
      set.add(s);
      addNeighbors(topology, s, set);
    }
    const rebuild = [...set].sort((a, b) => a - b);
    for (const s of rebuild) {
      if (this.remote && isLarge(doc, s)) {
        this.meshes[s] = this.buildRemotely(topology, s);
      } else {
        this.waiting.delete(s);
        this.meshes[s] = buildSectorMesh(doc, s, topology.neighbors, topology.offsets, this.heights);
      }
    }
    this.shown = topology;
    this.lastRebuilt = rebuild;
    return rebuild;
  }

  /** Asks the worker for sector `s` and returns its outline to show meanwhile. */
  private buildRemotely(topology: Topology, s: number): SectorMesh {
    const build = ++this.builds;
    this.waiting.set(s, build);
    const arrived = (mesh: SectorMesh | null) => {
      if (this.waiting.get(s) !== build) return; // rebuilt since, or the level was replaced
      this.waiting.delete(s);
      if (mesh) this.meshes[s] = mesh;
      this.onBuilt([s]);
    };
    // A worker that fails leaves the outline: the sector is still seen and pickable in the plan.
    this.remote!(sectorJob(topology.doc, s, topology.neighbors, topology.offsets)).then(arrived, () => arrived(null));
    return outlineMesh(topology.doc, s);
  }
}

function isLarge(doc: LevelDocument, s: number): boolean {
  const size = sectorSize(doc, s);
  return size.vertices > REMOTE_SECTOR_VERTICES || size.holes > REMOTE_SECTOR_HOLES;
}

/** A sector as line segments along its loops at floor height: what shows while its mesh is built. */
function outlineMesh(doc: LevelDocument, s: number): SectorMesh {
  const sector = doc.sectors[s];
  const { vertices } = sectorSize(doc, s);
  const outline = new Float32Array(vertices * 6);
  let o = 0;
  for (const polygon of sector.polygons) {
    for (const loop of [polygon.outer, ...polygon.holes]) {
      for (let i = 0; i < loop.length; i++) {
        const a = doc.vertices[loop[i]],
          b = doc.vertices[loop[(i + 1) % loop.length]];
        outline.set([a.x, sector.floor, -a.y, b.x, sector.floor, -b.y], o);
        o += 6;
      }
    }
  }
  return {
    sector: s,
    positions: new Float32Array(0),
    colors: new Float32Array(0),
    uvs: new Float32Array(0),
    lights: new Float32Array(0),
    indices: new Uint32Array(0),
    surfaces: [],
    outline,
  };
}

interface Topology {
  doc: LevelDocument;
  neighbors: Int32Array;
  offsets: Uint32Array;
}

function addNeighbors(t: Topology, sector: number, into: Set<number>): void {
  if (sector >= t.doc.sectors.length) return;
  for (let k = t.offsets[sector]; k < t.offsets[sector + 1]; k++) if (t.neighbors[k] >= 0) into.add(t.neighbors[k]);
}
