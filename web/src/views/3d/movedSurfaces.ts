// The sector heights a running world has moved (sector movers: doors, lifts), as the 3D
// view draws them: the document with those sectors' floors and ceilings replaced, and
// which sectors changed since the last frame (only those and their neighbours are
// rebuilt). The frames carry the moved surfaces (engine/frames.ts, `surfaces`).

import { MOVED_SURFACE_STRIDE, MovedSurfaceField } from "../../engine/frames";
import type { LevelDocument } from "../../level/types";

/** floor, ceiling per moved sector (a surface not moved keeps the document's). */
export type MovedHeights = Map<number, { floor?: number; ceiling?: number }>;

/** The moved heights of a frame's `surfaces` (sectors the document does not have are left out). */
export function movedHeights(surfaces: Float64Array, sectorCount: number): MovedHeights {
  const heights: MovedHeights = new Map();
  const F = MovedSurfaceField;
  for (let at = 0; at + MOVED_SURFACE_STRIDE <= surfaces.length; at += MOVED_SURFACE_STRIDE) {
    const sector = surfaces[at + F.Sector];
    if (sector < 0 || sector >= sectorCount) continue;
    const entry = heights.get(sector) ?? {};
    if (surfaces[at + F.Surface] === 0) entry.floor = surfaces[at + F.Height];
    else entry.ceiling = surfaces[at + F.Height];
    heights.set(sector, entry);
  }
  return heights;
}

/** `doc` with the moved sectors' heights; the same object when nothing moved. */
export function withMovedHeights(doc: LevelDocument, heights: MovedHeights): LevelDocument {
  if (heights.size === 0) return doc;
  const sectors = doc.sectors.slice();
  for (const [s, h] of heights) sectors[s] = { ...sectors[s], floor: h.floor ?? sectors[s].floor, ceiling: h.ceiling ?? sectors[s].ceiling };
  return { ...doc, sectors };
}

/** Sectors whose drawn heights differ between two sets of moved heights (over the same document). */
export function changedSectors(before: MovedHeights, after: MovedHeights): number[] {
  const changed = new Set<number>();
  for (const [s, h] of after) {
    const old = before.get(s);
    if (!old || old.floor !== h.floor || old.ceiling !== h.ceiling) changed.add(s);
  }
  for (const s of before.keys()) if (!after.has(s)) changed.add(s);
  return [...changed].sort((a, b) => a - b);
}
