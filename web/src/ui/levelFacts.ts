// Facts derived once per document for the views: which loop edges are walls
// (one-sided) and which are portals (two-sided), sector areas and bounds.
// Pure functions of the document; no DOM.

import { loopArea2, loopBounds, vertexBounds, type Box } from "../level/geometry";
import type { LevelDocument } from "../level/types";

export interface SectorFacts {
  polygons: number;
  holes: number;
  /** Area in square map units (outer loops minus holes). */
  area: number;
  bounds: Box;
}

export interface LevelFacts {
  bounds: Box;
  sectors: SectorFacts[];
  /** Wall segments as x0, y0, x1, y1, ... (one entry per one-sided loop edge). */
  walls: Float64Array;
  /** Portal segments as x0, y0, x1, y1, ... (each two-sided edge once). */
  portals: Float64Array;
}

const EMPTY_BOX: Box = { minX: -512, minY: -512, maxX: 512, maxY: 512 };

export function computeLevelFacts(doc: LevelDocument): LevelFacts {
  const v = doc.vertices;
  const vertexCount = v.length;
  // Directed loop edges a→b, keyed a * V + b, valued by the sector that owns them.
  const owner = new Map<number, number>();
  doc.sectors.forEach((sector, s) => {
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        for (let i = 0; i < loop.length; i++) owner.set(loop[i] * vertexCount + loop[(i + 1) % loop.length], s);
      }
    }
  });
  const walls: number[] = [];
  const portals: number[] = [];
  for (const [key, sector] of owner) {
    const a = Math.floor(key / vertexCount);
    const b = key - a * vertexCount;
    const twin = owner.get(b * vertexCount + a);
    if (twin === undefined || twin === sector) {
      walls.push(v[a].x, v[a].y, v[b].x, v[b].y);
    } else if (a < b) {
      portals.push(v[a].x, v[a].y, v[b].x, v[b].y);
    }
  }
  const sectors = doc.sectors.map((sector): SectorFacts => {
    let area2 = 0;
    let holes = 0;
    const bounds: Box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    for (const polygon of sector.polygons) {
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
    return { polygons: sector.polygons.length, holes, area: area2 / 2, bounds };
  });
  return {
    bounds: vertexCount > 0 ? vertexBounds(v) : EMPTY_BOX,
    sectors,
    walls: Float64Array.from(walls),
    portals: Float64Array.from(portals),
  };
}
