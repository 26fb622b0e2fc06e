// The sector heights and lights a running world has changed (sector movers: doors, lifts;
// scripts' set_light), as the 3D view draws them: the document with those sectors' floors,
// ceilings and lights replaced, and which sectors changed since the last frame (only those
// and their neighbours are rebuilt). The frames carry them (engine/frames.ts, `surfaces`
// and `lights`).

import { LIT_SECTOR_STRIDE, LitSectorField, MOVED_SURFACE_STRIDE, MovedSurfaceField } from "../../engine/frames";
import type { LevelDocument } from "../../level/types";

/** floor, ceiling and light per changed sector (what the world did not change keeps the document's). */
export type MovedHeights = Map<number, { floor?: number; ceiling?: number; light?: number }>;

const NO_LIGHTS = new Float64Array(0);

/**
 * The moved heights of a frame's `surfaces` and its `lights` (rounded to Doom's whole
 * levels: a fade rebuilds a sector only when the drawn level changes); sectors the
 * document does not have are left out.
 */
export function movedHeights(surfaces: Float64Array, sectorCount: number, lights: Float64Array = NO_LIGHTS): MovedHeights {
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
  const L = LitSectorField;
  for (let at = 0; at + LIT_SECTOR_STRIDE <= lights.length; at += LIT_SECTOR_STRIDE) {
    const sector = lights[at + L.Sector];
    if (sector < 0 || sector >= sectorCount) continue;
    heights.set(sector, { ...heights.get(sector), light: Math.round(lights[at + L.Light]) });
  }
  return heights;
}

/** `doc` with the moved sectors' heights; the same object when nothing moved. */
export function withMovedHeights(doc: LevelDocument, heights: MovedHeights): LevelDocument {
  if (heights.size === 0) return doc;
  const sectors = doc.sectors.slice();
  for (const [s, h] of heights) {
    sectors[s] = { ...sectors[s], floor: h.floor ?? sectors[s].floor, ceiling: h.ceiling ?? sectors[s].ceiling, light: h.light ?? sectors[s].light };
  }
  return { ...doc, sectors };
}

/** Sectors whose drawn heights differ between two sets of moved heights (over the same document). */
export function changedSectors(before: MovedHeights, after: MovedHeights): number[] {
  const changed = new Set<number>();
  for (const [s, h] of after) {
    const old = before.get(s);
    if (!old || old.floor !== h.floor || old.ceiling !== h.ceiling || old.light !== h.light) changed.add(s);
  }
  for (const s of before.keys()) if (!after.has(s)) changed.add(s);
  return [...changed].sort((a, b) => a - b);
}
