// Deleting sectors, vertices and things, and merging or joining sectors.
// Everything that deletes geometry ends with `compact`: orphaned vertices and
// edge records go, and vertex indices are renumbered everywhere.

import { edgeKey, sectorLabel, type Edge, type LevelDocument, type Loop } from "../../level";
import { compact, forEachLoop, mapSectorLoops, workingCopy } from "../doc";
import { assemblePolygons, polygonHalfEdges, traceFaces, type HalfEdge } from "../faces";
import { attempt, Refusal, success, type OpResult } from "../result";
import { uniqueSorted } from "../selection";

/** Removes sectors, then the vertices and edge records only they used. Things stay. */
export function deleteSectors(doc: LevelDocument, sectors: readonly number[]): OpResult {
  return attempt(() => {
    const remove = new Set(sectors);
    for (const s of remove) if (!doc.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
    if (!remove.size) return success(doc);
    const work = workingCopy(doc);
    work.sectors = work.sectors.filter((_, s) => !remove.has(s));
    return success(compact(work), { sectors: [] });
  });
}

export function deleteThings(doc: LevelDocument, things: readonly number[]): OpResult {
  const remove = new Set(things);
  return success({ ...doc, things: doc.things.filter((_, t) => !remove.has(t)) }, { things: [] });
}

/**
 * Removes vertices from every loop that uses them, joining their neighbours
 * with one edge (which keeps the properties of one of the two joined edges).
 * Refused when a loop would drop below 3 vertices (delete the sector instead).
 */
export function deleteVertices(doc: LevelDocument, vertices: readonly number[]): OpResult {
  return attempt(() => {
    const remove = new Set(vertices);
    if (!remove.size) return success(doc);
    const work = workingCopy(doc);
    const records = new Map<number, Edge>();
    work.edges.forEach((e) => records.set(edgeKey(e.a, e.b), e));
    const joined = new Map<number, Edge>();
    let problem: string | undefined;
    forEachLoop(doc, (loop, sector) => {
      const kept = loop.filter((v) => !remove.has(v));
      if (kept.length !== loop.length && kept.length < 3)
        problem ??= `Deleting those vertices would leave ${sectorLabel(doc.sectors, sector, false)} with a loop of fewer than 3 vertices; delete the sector instead.`;
    });
    if (problem) throw new Refusal(problem);
    work.sectors = work.sectors.map((sector) =>
      mapSectorLoops(sector, (loop) => {
        if (!loop.some((v) => remove.has(v))) return loop;
        const n = loop.length;
        const kept: Loop = [];
        for (let k = 0; k < n; k++) {
          if (remove.has(loop[k])) continue;
          kept.push(loop[k]);
          // The joining edge from this kept vertex to the next kept one takes a removed edge's record.
          let j = (k + 1) % n;
          if (!remove.has(loop[j])) continue;
          const first = records.get(edgeKey(loop[k], loop[j]));
          while (remove.has(loop[j])) j = (j + 1) % n;
          const a = loop[k],
            b = loop[j];
          const source = first ?? records.get(edgeKey(loop[(j - 1 + n) % n], b));
          if (source && !joined.has(edgeKey(a, b)) && !records.has(edgeKey(a, b))) {
            // Keep the record's sense: its front stays on the same sector.
            const forward = source.a === loop[k] || source.b === b;
            joined.set(edgeKey(a, b), { ...source, a: forward ? a : b, b: forward ? b : a });
          }
        }
        return kept;
      }),
    );
    work.edges = [...work.edges, ...joined.values()];
    return success(compact(work), { vertices: [] });
  });
}

/**
 * Merges sectors into the first (lowest index): the edges between them are
 * removed and their loops joined. Vertices left on no loop are removed. The
 * merged sector keeps the first sector's properties.
 */
export function mergeSectors(doc: LevelDocument, sectors: readonly number[]): OpResult {
  return attempt(() => {
    const list = uniqueSorted(sectors);
    if (list.length < 2) throw new Refusal("Select at least two sectors to merge.");
    for (const s of list) if (!doc.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
    const halfEdges: HalfEdge[] = [];
    for (const s of list) for (const polygon of doc.sectors[s].polygons) halfEdges.push(...polygonHalfEdges(polygon));
    const directed = new Set(halfEdges.map(([a, b]) => `${a}>${b}`));
    const kept = halfEdges.filter(([a, b]) => !directed.has(`${b}>${a}`));
    const polygons = assemblePolygons(doc.vertices, traceFaces(doc.vertices, kept));
    const work = workingCopy(doc);
    const remove = new Set(list.slice(1));
    work.sectors[list[0]] = { ...doc.sectors[list[0]], polygons };
    work.sectors = work.sectors.filter((_, s) => !remove.has(s));
    return success(compact(work), { sectors: [list[0]] });
  });
}

/** Joins sectors into the first without removing edges: one sector (one set of properties) with all their polygons. */
export function joinSectors(doc: LevelDocument, sectors: readonly number[]): OpResult {
  return attempt(() => {
    const list = uniqueSorted(sectors);
    if (list.length < 2) throw new Refusal("Select at least two sectors to join.");
    for (const s of list) if (!doc.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
    const work = workingCopy(doc);
    const remove = new Set(list.slice(1));
    work.sectors[list[0]] = { ...doc.sectors[list[0]], polygons: list.flatMap((s) => doc.sectors[s].polygons) };
    work.sectors = work.sectors.filter((_, s) => !remove.has(s));
    return success(work, { sectors: [list[0]] });
  });
}
