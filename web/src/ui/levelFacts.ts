// Facts derived from a document for the panels and views: which loop edges
// are walls (one-sided) and which are portals (two-sided), sector areas and
// bounds. The page computes them per committed change, not per drag preview.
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
          const a = loop[i], b = loop[(i + 1) % loop.length];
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

/** Segments as x0, y0, x1, y1, ... for vertex pairs of every sector. */
function coordinates(doc: LevelDocument, pairs: Int32Array[]): Float64Array {
  let count = 0;
  for (const list of pairs) count += list.length;
  const out = new Float64Array(2 * count);
  let o = 0;
  for (const list of pairs) {
    for (let i = 0; i < list.length; i++, o += 2) {
      const p = doc.vertices[list[i]];
      out[o] = p.x;
      out[o + 1] = p.y;
    }
  }
  return out;
}

export function computeLevelFacts(doc: LevelDocument): LevelFacts {
  const v = doc.vertices;
  const vertexCount = v.length;
  const segments = sectorSegments(doc);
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
    walls: coordinates(doc, segments.walls),
    portals: coordinates(doc, segments.portals),
  };
}
