// The texture browser's order (no DOM): recently used first, then the textures
// the current map uses, then the rest by name; a search keeps the names that
// contain every word typed (ignoring case), in the same three groups, names
// starting with the query first within each. Wall textures and flats are
// separate lists (Doom keeps them apart: a flat cannot go on a wall).

import type { LevelDocument } from "../level/types";
import { isTextureName } from "../views/3d/textureAtlas";

export type TextureKind = "wall" | "flat";

export interface TextureGroup {
  title: "Recently used" | "In this map" | "All";
  names: string[];
}

/** The wall textures (upper, middle, lower of every side) or flats (floors, ceilings) the map uses, upper-case. */
export function usedTextures(doc: LevelDocument, kind: TextureKind): Set<string> {
  const used = new Set<string>();
  const add = (material: string | undefined) => {
    if (material && isTextureName(material)) used.add(material.toUpperCase());
  };
  if (kind === "flat") {
    for (const s of doc.sectors) for (const material of [s.floorMaterial, s.ceilingMaterial]) add(material);
  } else {
    for (const e of doc.edges) for (const side of [e.front, e.back]) for (const material of [side?.upper, side?.middle, side?.lower]) add(material);
  }
  return used;
}

/**
 * The names to show, grouped: `recent` (most recent first) and `used`
 * before the rest; only names in `all` (the resource's) appear, and a group
 * left empty is left out. `query` filters as described above.
 */
export function orderTextures(all: readonly string[], recent: readonly string[], used: ReadonlySet<string>, query: string): TextureGroup[] {
  const words = query.trim().toUpperCase().split(/\s+/).filter(Boolean);
  const known = new Set(all.map((n) => n.toUpperCase()));
  const matches = (name: string) => words.every((w) => name.includes(w));
  const starts = (name: string) => (words.length && name.startsWith(words[0]) ? 0 : 1);
  const sorted = (names: Iterable<string>) => [...names].filter(matches).sort((a, b) => starts(a) - starts(b) || (a < b ? -1 : a > b ? 1 : 0));
  const shown = new Set<string>();
  const recentNames = recent.map((n) => n.toUpperCase()).filter((n) => known.has(n) && !shown.has(n) && shown.add(n) && matches(n));
  const usedNames = sorted([...used].filter((n) => known.has(n) && !shown.has(n)));
  for (const n of usedNames) shown.add(n);
  const rest = sorted([...known].filter((n) => !shown.has(n)));
  const groups: TextureGroup[] = [
    { title: "Recently used", names: recentNames },
    { title: "In this map", names: usedNames },
    { title: "All", names: rest },
  ];
  return groups.filter((g) => g.names.length > 0);
}

/** The recently used list after picking `name`: it first, at most `limit` kept. */
export function withRecent(recent: readonly string[], name: string, limit = 16): string[] {
  const upper = name.toUpperCase();
  return [upper, ...recent.filter((n) => n.toUpperCase() !== upper)].slice(0, limit);
}
