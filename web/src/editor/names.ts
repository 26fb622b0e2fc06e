// How messages name what the user works on: a sector by the name they gave
// it when it has one (with its number, which the issue list and the WAD
// import also use), and a selection as a short sentence.

import { sectorLabel as levelSectorLabel, type LevelDocument } from "../level";
import type { Selection } from "./selection";

/** "West room (sector 0)" when the sector has a name, else "sector 0" (the validator's wording, mid-sentence). */
export function sectorLabel(doc: LevelDocument, sector: number): string {
  return levelSectorLabel(doc.sectors, sector, false);
}

const plural = (n: number, one: string, many: string) => `${n} ${n === 1 ? one : many}`;

/** What is selected, for the status line: "Selected West room (sector 0).", "Selected 3 edges.", "Nothing selected." */
export function describeSelection(doc: LevelDocument, selection: Selection): string {
  const parts: string[] = [];
  if (selection.sectors.length === 1 && selection.mode === "sectors") parts.push(sectorLabel(doc, selection.sectors[0]));
  else if (selection.sectors.length && selection.mode === "sectors") parts.push(plural(selection.sectors.length, "sector", "sectors"));
  if (selection.edges.length && selection.mode === "edges") parts.push(plural(selection.edges.length, "edge", "edges"));
  if (selection.vertices.length && selection.mode === "vertices") parts.push(plural(selection.vertices.length, "vertex", "vertices"));
  if (selection.things.length === 1 && selection.mode === "things") {
    const thing = doc.things[selection.things[0]];
    parts.push(thing ? `thing ${selection.things[0]} (${thing.type})` : `thing ${selection.things[0]}`);
  } else if (selection.things.length && selection.mode === "things") parts.push(plural(selection.things.length, "thing", "things"));
  return parts.length ? `Selected ${parts.join(" and ")}.` : "Nothing selected.";
}
