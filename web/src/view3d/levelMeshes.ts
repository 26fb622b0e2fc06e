// All sector meshes of a level, rebuilt per sector: an edit that touches some
// sectors rebuilds those and their neighbours (whose portal walls depend on them).

import { derivePortals } from "../level/validate";
import type { LevelDocument } from "../level/types";
import { buildSectorMesh, sectorEdgeOffsets, type SectorMesh } from "./sectorMesh";

export class LevelMeshes {
  /** The document the meshes show, with its portals: the "before" side of the next edit. */
  private shown: Topology | undefined;
  private meshes: SectorMesh[] = [];
  /** Sectors rebuilt by the last update (for views and for the benchmark). */
  lastRebuilt: number[] = [];

  get all(): readonly SectorMesh[] {
    return this.meshes;
  }

  /**
   * Brings the meshes up to `doc`. With `touched` (sector indices changed by an
   * edit, sector count unchanged), only those and their neighbours are rebuilt.
   */
  update(doc: LevelDocument, touched?: readonly number[]): number[] {
    const after: Topology = { doc, neighbors: derivePortals(doc), offsets: sectorEdgeOffsets(doc) };
    const before = this.shown;
    let rebuild: number[];
    if (!touched || !before || before.doc.sectors.length !== doc.sectors.length) {
      rebuild = doc.sectors.map((_, i) => i);
      this.meshes = new Array(doc.sectors.length);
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
    for (const s of rebuild) this.meshes[s] = buildSectorMesh(doc, s, after.neighbors, after.offsets);
    this.shown = after;
    this.lastRebuilt = rebuild;
    return rebuild;
  }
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
