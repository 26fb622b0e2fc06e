// Doom's door and lift linedef specials, translated on import into one readable
// level script ("doom-specials", docs/doom-import.md "Doors and lifts"). Each
// translated linedef becomes an `on use edge N` (switches, manual doors) or an
// `on player cross edge N` (walk-over lines) handler that starts Doom's action on
// its sectors with Doom's speeds, waits and target heights, through the sector
// movers. Everything else is left as it is (the edge keeps its special) and
// counted in the report.

import type { LevelScript } from "../level/types";
import { describeSpecial, KINDS, SPECIALS_SCRIPT, specialHandler, specialsPrelude, type Target } from "../doom/specialScripts";
import type { RawMap } from "./wad";

/** Door and lift specials that are not translated, and why. */
const LEFT_WHY = new Map<number, string>([[46, "a door opened by shooting the line (GR): Wrightwood has no shooting"]]);

/** Whether a Doom special is a door or a lift one (translated or not): the report's coverage is over these. */
export function isDoorOrLiftSpecial(special: number): boolean {
  return KINDS.has(special) || LEFT_WHY.has(special);
}

export interface SpecialCount {
  special: number;
  /** Linedefs with it. */
  count: number;
  /** What it does (translated), or why it was left. */
  what: string;
}

export interface SpecialsReport {
  /** Translated specials, most common first. */
  translated: SpecialCount[];
  /** Specials left on the edges untranslated (every kind, not only doors and lifts), most common first. */
  left: SpecialCount[];
  /** Door and lift linedefs: translated, and in all. */
  doorAndLiftLines: { translated: number; total: number };
}

export interface SpecialsTranslation {
  /** The generated script, or null when no linedef was translated. */
  script: LevelScript | null;
  report: SpecialsReport;
}

/**
 * Translates a map's door and lift specials. `edgeOfLine[i]` is the document edge record of
 * linedef i (-1: the linedef was skipped or merged into another, so its special is left).
 */
export function translateSpecials(raw: RawMap, edgeOfLine: Int32Array): SpecialsTranslation {
  const { linedefs, sidedefs, sectors } = raw;
  const sideSector = (side: number): number => {
    const sector = side >= 0 && side < sidedefs.length ? sidedefs[side].sector : -1;
    return sector >= 0 && sector < sectors.length ? sector : -1;
  };
  // Neighbours across two-sided lines, in line order (P_FindLowest*Surrounding).
  const neighbours: number[][] = sectors.map(() => []);
  const byTag = new Map<number, number[]>();
  for (const ld of linedefs) {
    const f = sideSector(ld.front),
      b = sideSector(ld.back);
    if (f < 0 || b < 0 || f === b) continue;
    neighbours[f].push(b);
    neighbours[b].push(f);
  }
  sectors.forEach((s, i) => {
    if (!s.tag) return;
    const list = byTag.get(s.tag) ?? [];
    list.push(i);
    byTag.set(s.tag, list);
  });
  // Doom: a door opens to the lowest neighbouring ceiling - 4; a lift lowers to the lowest neighbouring floor (not above its own).
  const doorTop = (s: number): number => (neighbours[s].length ? Math.min(...neighbours[s].map((n) => sectors[n].ceiling)) - 4 : sectors[s].ceiling);
  const liftLow = (s: number): number => Math.min(sectors[s].floor, ...neighbours[s].map((n) => sectors[n].floor));

  const translated = new Map<number, number>();
  const left = new Map<number, { count: number; what: string }>();
  const leave = (special: number, what: string) => {
    const entry = left.get(special) ?? { count: 0, what };
    entry.count++;
    left.set(special, entry);
  };
  const handlers: string[] = [];
  let doorAndLift = 0,
    doorAndLiftDone = 0;
  linedefs.forEach((ld, line) => {
    if (!ld.special) return;
    const kind = KINDS.get(ld.special);
    if (isDoorOrLiftSpecial(ld.special)) doorAndLift++;
    if (!kind || ld.args) {
      leave(ld.special, LEFT_WHY.get(ld.special) ?? (ld.args ? "a Hexen or UDMF special with arguments" : "not a door or lift special"));
      return;
    }
    const edge = edgeOfLine[line];
    if (edge < 0) {
      leave(ld.special, "its linedef was skipped or merged into another on import");
      return;
    }
    let targets: Target[];
    if (kind.trigger === "manual") {
      const door = sideSector(ld.back);
      if (door < 0) {
        leave(ld.special, "a manual door line with no sector behind it");
        return;
      }
      targets = [{ sector: door, height: doorTop(door) }];
    } else {
      const tagged = byTag.get(ld.tag) ?? [];
      if (ld.tag === 0 || tagged.length === 0) {
        leave(ld.special, "a tagged door or lift line whose tag no sector has");
        return;
      }
      targets = tagged.map((sector) => ({ sector, height: kind.action === "lift" ? liftLow(sector) : doorTop(sector) }));
    }
    translated.set(ld.special, (translated.get(ld.special) ?? 0) + 1);
    doorAndLiftDone++;
    handlers.push(specialHandler(edge, `linedef ${line}`, ld.special, kind, targets));
  });

  const byCount = (a: SpecialCount, b: SpecialCount) => b.count - a.count || a.special - b.special;
  const report: SpecialsReport = {
    translated: [...translated].map(([special, count]) => ({ special, count, what: describeSpecial(special, KINDS.get(special)!) })).sort(byCount),
    left: [...left].map(([special, { count, what }]) => ({ special, count, what })).sort(byCount),
    doorAndLiftLines: { translated: doorAndLiftDone, total: doorAndLift },
  };
  if (handlers.length === 0) return { script: null, report };
  return {
    script: { name: SPECIALS_SCRIPT, source: specialsPrelude(`The Doom door and lift specials of ${raw.name}, translated on import`) + handlers.join("\n") },
    report,
  };
}

/** The report in one line, for the import notes: what became the script and what was left. */
export function specialsSummary(mapName: string, report: SpecialsReport): string | null {
  const { translated, left, doorAndLiftLines } = report;
  if (translated.length === 0 && left.length === 0) return null;
  const list = (counts: SpecialCount[]) => counts.map((c) => `${c.special} ×${c.count}`).join(", ");
  return (
    `${mapName}: ${doorAndLiftLines.translated} of ${doorAndLiftLines.total} door and lift linedefs became the script "doom-specials"` +
    (translated.length ? ` (specials ${list(translated)})` : "") +
    (left.length ? `; specials left on their edges untranslated: ${list(left)}` : "") +
    "."
  );
}
