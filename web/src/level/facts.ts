// Facts derived from a document for the panels and views: which loop edges
// are walls (one-sided) and which are portals (two-sided), sector areas and
// bounds. Computed when first read (see LevelFacts); no DOM.

import { loopArea2, loopBounds, vertexBounds, type Box } from "./geometry";
import { sameLoops } from "./compare";
import type { LevelDocument } from "./types";

export interface SectorFacts {
  polygons: number;
  holes: number;
  /** Area in square map units (outer loops minus holes). */
  area: number;
  bounds: Box;
}

const EMPTY_BOX: Box = { minX: -512, minY: -512, maxX: 512, maxY: 512 };

/**
 * Per sector, the loop edges it draws, as vertex pairs [a0, b0, a1, b1, ...]:
 * its walls (edges no other sector walks the other way) and the portals it
 * owns (each two-sided edge once, by the sector walking it from the lower
 * vertex index to the higher). Depends only on the loops, not on positions.
 */
export interface SectorSegments {
  walls: Int32Array[];
  portals: Int32Array[];
}

export function sectorSegments(doc: LevelDocument): SectorSegments {
  const vertexCount = doc.vertices.length;
  // Directed loop edges a→b, keyed a * V + b, valued by the sector that owns them.
  const owner = new Map<number, number>();
  doc.sectors.forEach((sector, s) => {
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        for (let i = 0; i < loop.length; i++) owner.set(loop[i] * vertexCount + loop[(i + 1) % loop.length], s);
      }
    }
  });
  const walls: Int32Array[] = [];
  const portals: Int32Array[] = [];
  doc.sectors.forEach((sector, s) => {
    const wall: number[] = [];
    const portal: number[] = [];
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        for (let i = 0; i < loop.length; i++) {
          const a = loop[i],
            b = loop[(i + 1) % loop.length];
          const twin = owner.get(b * vertexCount + a);
          if (twin === undefined || twin === s) wall.push(a, b);
          else if (a < b) portal.push(a, b);
        }
      }
    }
    walls.push(Int32Array.from(wall));
    portals.push(Int32Array.from(portal));
  });
  return { walls, portals };
}

function sectorFacts(doc: LevelDocument, s: number): SectorFacts {
  const v = doc.vertices;
  let area2 = 0;
  let holes = 0;
  const bounds: Box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const polygon of doc.sectors[s].polygons) {
    area2 += Math.abs(loopArea2(v, polygon.outer));
    const box = loopBounds(v, polygon.outer);
    bounds.minX = Math.min(bounds.minX, box.minX);
    bounds.minY = Math.min(bounds.minY, box.minY);
    bounds.maxX = Math.max(bounds.maxX, box.maxX);
    bounds.maxY = Math.max(bounds.maxY, box.maxY);
    for (const hole of polygon.holes) {
      area2 -= Math.abs(loopArea2(v, hole));
      holes++;
    }
  }
  return { polygons: doc.sectors[s].polygons.length, holes, area: area2 / 2, bounds };
}

/**
 * The facts of one document, computed when first asked for: the side panel
 * reads one sector's facts and the level's counts, so an edit costs nothing
 * until then, and the wall and portal counts (which depend only on the
 * loops) are carried over from the previous document's facts when its loops
 * are the same.
 */
export class LevelFacts {
  private readonly sectorCache: (SectorFacts | undefined)[] = [];
  private boundsValue: Box | undefined;
  /** Wall and portal vertex pairs: they depend only on the loops, so they survive moves and property edits. */
  private pairsValue: SectorSegments | undefined;

  private constructor(readonly doc: LevelDocument) {}

  /** The facts of `doc`, reusing what `previous` (the facts of the document before an edit) computed that still holds. */
  static of(doc: LevelDocument, previous?: LevelFacts | null): LevelFacts {
    const facts = new LevelFacts(doc);
    if (previous?.pairsValue && sameLoops(previous.doc, doc)) {
      facts.pairsValue = previous.pairsValue;
    }
    return facts;
  }

  get bounds(): Box {
    return (this.boundsValue ??= this.doc.vertices.length > 0 ? vertexBounds(this.doc.vertices) : EMPTY_BOX);
  }

  /** Facts of sector `s`, undefined for an index out of range. */
  sector(s: number): SectorFacts | undefined {
    if (!Number.isInteger(s) || s < 0 || s >= this.doc.sectors.length) return undefined;
    return (this.sectorCache[s] ??= sectorFacts(this.doc, s));
  }

  /** Number of wall segments (one-sided loop edges). */
  get wallCount(): number {
    return countPairs(this.pairs().walls);
  }

  /** Number of portals (two-sided edges, each once). */
  get portalCount(): number {
    return countPairs(this.pairs().portals);
  }

  private pairs(): SectorSegments {
    return (this.pairsValue ??= sectorSegments(this.doc));
  }
}

function countPairs(lists: readonly Int32Array[]): number {
  let count = 0;
  for (const list of lists) count += list.length / 2;
  return count;
}
