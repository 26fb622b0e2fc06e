// The names a script may use from its level: sector names, tags and units.
// Scripts name sectors by their `name`, tags by number, units by their number
// among the level's unit things (the order the engine creates them in).

import type { LevelDocument } from "../level";

export interface LevelNames {
  /** Sector name -> sector indices (names need not be unique; the first one wins). */
  sectors: ReadonlyMap<string, number>;
  /** Tag -> sector indices, in index order. */
  tags: ReadonlyMap<number, readonly number[]>;
  /** How many unit things the level has. */
  unitCount: number;
  sectorCount: number;
}

export function levelNames(doc: Pick<LevelDocument, "sectors" | "things">): LevelNames {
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
  const unitCount = doc.things.filter((t) => t.type === "unit").length;
  return { sectors, tags, unitCount, sectorCount: doc.sectors.length };
}

/** No level: every sector name is unknown (for compiling a script on its own). */
export const NO_LEVEL: LevelNames = { sectors: new Map(), tags: new Map(), unitCount: 0, sectorCount: 0 };
