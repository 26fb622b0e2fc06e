// Find and replace over the level's names, tags, specials and materials, as
// Doom Builder's Find & Replace: a value is found when it equals the searched
// one (text ignoring case), and Replace all changes every such value at once
// (one command, so one undo step).

import { workingCopy } from "../doc";
import type { Edge, LevelDocument, Sector, Side } from "../../level";
import { refuse, success, type OpResult } from "../result";
import type { EdgePair } from "../selection";

export type FindField = "name" | "tag" | "special" | "material";

export const FIND_FIELDS: Record<FindField, string> = {
  name: "Sector names",
  tag: "Tags (sectors and edges)",
  special: "Edge specials",
  material: "Materials (floors, ceilings, wall textures)",
};

export interface FindResult {
  sectors: number[];
  edges: EdgePair[];
  /** How many values matched (a sector's floor and ceiling count twice). */
  count: number;
}

const SIDE_PARTS = ["upper", "middle", "lower"] as const;

function textMatches(value: string | undefined, find: string): boolean {
  return value !== undefined && value.toLowerCase() === find.toLowerCase();
}

/** How many values of the sector the search finds. */
function sectorHits(sector: Sector, field: FindField, find: string): number {
  if (field === "name") return textMatches(sector.name, find) ? 1 : 0;
  if (field === "tag") return (sector.tag ?? 0) === Number(find) ? 1 : 0;
  if (field === "material") return Number(textMatches(sector.floorMaterial, find)) + Number(textMatches(sector.ceilingMaterial, find));
  return 0;
}

function sideHits(side: Side | undefined, find: string): number {
  return side ? SIDE_PARTS.filter((part) => textMatches(side[part], find)).length : 0;
}

function edgeHits(edge: Edge, field: FindField, find: string): number {
  if (field === "tag") return edge.tag === Number(find) ? 1 : 0;
  if (field === "special") return edge.special === Number(find) ? 1 : 0;
  if (field === "material") return sideHits(edge.front, find) + sideHits(edge.back, find);
  return 0;
}

/** Checks the searched value: tags and specials are whole numbers, text is not empty. */
export function checkFindValue(field: FindField, value: string, what: string): string | null {
  if (field === "tag" || field === "special") {
    return /^\d+$/.test(value.trim()) ? null : `The ${what} ${field} must be a whole number of 0 or more (got "${value}").`;
  }
  return value.trim() ? null : `Type the ${what} ${field === "name" ? "name" : "material"}.`;
}

/** Where the value is used: the sectors and the edge records that have it. */
export function findValues(doc: LevelDocument, field: FindField, find: string): FindResult {
  const result: FindResult = { sectors: [], edges: [], count: 0 };
  doc.sectors.forEach((sector, s) => {
    const hits = sectorHits(sector, field, find);
    if (hits) result.sectors.push(s);
    result.count += hits;
  });
  for (const edge of doc.edges) {
    const hits = edgeHits(edge, field, find);
    if (hits) result.edges.push([edge.a, edge.b]);
    result.count += hits;
  }
  return result;
}

/** Replaces every found value by `replace`. Refused when nothing matches or a value is not valid. */
export function replaceValues(doc: LevelDocument, field: FindField, find: string, replace: string): OpResult {
  const problem = checkFindValue(field, find, "searched") ?? checkFindValue(field, replace, "new");
  if (problem) return refuse(problem);
  const found = findValues(doc, field, find);
  if (!found.count) return refuse(`No ${FIND_FIELDS[field].toLowerCase()} equal "${find}": nothing to replace.`);
  const number = Number(replace.trim());
  const text = replace.trim();
  const work = workingCopy(doc);
  for (const s of found.sectors) {
    const sector = { ...work.sectors[s] };
    if (field === "name") sector.name = text;
    if (field === "tag") sector.tag = number;
    if (field === "material") {
      if (textMatches(sector.floorMaterial, find)) sector.floorMaterial = text;
      if (textMatches(sector.ceilingMaterial, find)) sector.ceilingMaterial = text;
    }
    work.sectors[s] = sector;
  }
  const replaceSide = (side: Side | undefined): Side | undefined => {
    if (!side) return side;
    const next = { ...side };
    for (const part of SIDE_PARTS) if (textMatches(next[part], find)) next[part] = text;
    return next;
  };
  work.edges = work.edges.map((edge) => {
    if (!edgeHits(edge, field, find)) return edge;
    if (field === "tag") return { ...edge, tag: number };
    if (field === "special") return { ...edge, special: number };
    return { ...edge, front: replaceSide(edge.front), back: replaceSide(edge.back) };
  });
  return success(work);
}
