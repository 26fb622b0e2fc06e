// The selection: what the user has picked, per kind. Not part of the document
// and not in the history (undo does not change what is selected, except to
// drop indices that no longer exist).

import type { LevelDocument } from "../level";

/** The editing modes: vertices (V), edges (L), sectors (S), things (T), draw (D). */
export type EditMode = "vertices" | "edges" | "sectors" | "things" | "draw";

/** An edge named by its two vertex indices (unordered). */
export type EdgePair = readonly [number, number];

export interface Selection {
  mode: EditMode;
  vertices: readonly number[];
  edges: readonly EdgePair[];
  sectors: readonly number[];
  things: readonly number[];
}

export type SelectionPatch = Partial<Selection>;

export function emptySelection(mode: EditMode = "sectors"): Selection {
  return { mode, vertices: [], edges: [], sectors: [], things: [] };
}

/** Whether nothing is selected. */
export function isEmpty(selection: Selection): boolean {
  return !selection.vertices.length && !selection.edges.length && !selection.sectors.length && !selection.things.length;
}

/** The selection with indices that `doc` no longer has removed. */
export function clampSelection(selection: Selection, doc: LevelDocument): Selection {
  const vertexCount = doc.vertices.length;
  return {
    mode: selection.mode,
    vertices: selection.vertices.filter((v) => v < vertexCount),
    edges: selection.edges.filter(([a, b]) => a < vertexCount && b < vertexCount),
    sectors: selection.sectors.filter((s) => s < doc.sectors.length),
    things: selection.things.filter((t) => t < doc.things.length),
  };
}

/** Sorted unique values, for selection lists. */
export function uniqueSorted(values: Iterable<number>): number[] {
  return [...new Set(values)].sort((a, b) => a - b);
}

/** `base` with `items` added (shift-click) or replaced. */
export function combine(base: readonly number[], items: readonly number[], add: boolean): number[] {
  return add ? uniqueSorted([...base, ...items]) : uniqueSorted(items);
}

export function sameEdge(p: EdgePair, q: EdgePair): boolean {
  return (p[0] === q[0] && p[1] === q[1]) || (p[0] === q[1] && p[1] === q[0]);
}

export function combineEdges(base: readonly EdgePair[], items: readonly EdgePair[], add: boolean): EdgePair[] {
  const result: EdgePair[] = add ? base.slice() : [];
  for (const edge of items) if (!result.some((e) => sameEdge(e, edge))) result.push(edge);
  return result;
}
