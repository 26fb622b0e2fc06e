// Cheap comparisons of two versions of one document, by record identity: edits
// copy the arrays they may change but share the records they leave alone, so a
// record that is the same object is unchanged. Views and caches use these to
// decide what an edit can have touched.

import type { LevelDocument } from "./types";

/** Whether `a` and `b` have the same loops: as many vertices, and every sector's polygons the same (positions and sector properties may differ). */
export function sameLoops(a: LevelDocument, b: LevelDocument): boolean {
  if (a.vertices.length !== b.vertices.length || a.sectors.length !== b.sectors.length) return false;
  if (a.sectors === b.sectors) return true;
  for (let s = 0; s < a.sectors.length; s++) if (a.sectors[s] !== b.sectors[s] && a.sectors[s].polygons !== b.sectors[s].polygons) return false;
  return true;
}

/** Whether every vertex of `a` is the same record in `b` (nothing moved, nothing added). */
export function sameVertices(a: LevelDocument, b: LevelDocument): boolean {
  return sameRecords(a.vertices, b.vertices);
}

/** Whether two versions of one array hold the same records, in order (an edit copied the array but changed none of them). */
export function sameRecords<T>(a: readonly T[], b: readonly T[]): boolean {
  if (a === b) return true;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
