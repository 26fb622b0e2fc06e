// The names a script may use from its level: sector names, tags and numbers, edge
// numbers and tags, and units. Scripts name sectors by their `name` (or their number),
// tags by number, edges by their number in the level's `edges` or their tag, units by
// their number among the level's unit things (the order the engine creates them in).

import type { LevelDocument } from "../level";

/**
 * An edge record's vertices, and where its ends are (map units) for the ends no sector's
 * loop uses (0 for the others: the core reads those from the level, so a dragged
 * vertex patches the level without recompiling the scripts).
 */
export type EdgeSegment = readonly [a: number, b: number, ax: number, ay: number, bx: number, by: number];

export interface LevelNames {
  /** Sector name -> sector indices (names need not be unique; the first one wins). */
  sectors: ReadonlyMap<string, number>;
  /** Tag -> sector indices, in index order. */
  tags: ReadonlyMap<number, readonly number[]>;
  /** How many unit things the level has. */
  unitCount: number;
  sectorCount: number;
  /** Per edge record (the document's `edges`), its segment; null when a vertex is missing. */
  edges: readonly (EdgeSegment | null)[];
  /** Tag -> edge record indices, in index order. */
  edgeTags: ReadonlyMap<number, readonly number[]>;
  /** The names of the level's moves (its move library), in order: what `play` may name. */
  moves: readonly string[];
}

/** Sector names (the first sector of a name) and tags, the part of LevelNames that handlers on sectors read. */
export function sectorNames(doc: Pick<LevelDocument, "sectors">): Pick<LevelNames, "sectors" | "tags"> {
  const sectors = new Map<string, number>();
  const tags = new Map<number, number[]>();
  doc.sectors.forEach((sector, index) => {
    if (sector.name && !sectors.has(sector.name)) sectors.set(sector.name, index);
    if (sector.tag) {
      const list = tags.get(sector.tag) ?? [];
      list.push(index);
      tags.set(sector.tag, list);
    }
  });
  return { sectors, tags };
}

export function levelNames(doc: Pick<LevelDocument, "sectors" | "things"> & Partial<Pick<LevelDocument, "edges" | "vertices" | "moves">>): LevelNames {
  const { sectors, tags } = sectorNames(doc);
  const vertices = doc.vertices ?? [];
  const inLoop = new Set<number>();
  for (const sector of doc.sectors)
    for (const polygon of sector.polygons) for (const loop of [polygon.outer, ...polygon.holes]) for (const v of loop) inLoop.add(v);
  const edgeTags = new Map<number, number[]>();
  const edges = (doc.edges ?? []).map((edge, index): EdgeSegment | null => {
    if (edge.tag) {
      const list = edgeTags.get(edge.tag) ?? [];
      list.push(index);
      edgeTags.set(edge.tag, list);
    }
    const a = vertices[edge.a],
      b = vertices[edge.b];
    if (!a || !b || (a.x === b.x && a.y === b.y)) return null;
    const at = (v: number, p: { x: number; y: number }) => (inLoop.has(v) ? [0, 0] : [p.x, p.y]);
    return [edge.a, edge.b, ...at(edge.a, a), ...at(edge.b, b)] as unknown as EdgeSegment;
  });
  const unitCount = doc.things.filter((t) => t.type === "unit").length;
  return { sectors, tags, unitCount, sectorCount: doc.sectors.length, edges, edgeTags, moves: (doc.moves ?? []).map((m) => m.name) };
}

/** No level: every sector name is unknown (for compiling a script on its own). */
export const NO_LEVEL: LevelNames = { sectors: new Map(), tags: new Map(), unitCount: 0, sectorCount: 0, edges: [], edgeTags: new Map(), moves: [] };
