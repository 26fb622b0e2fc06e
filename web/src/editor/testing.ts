// Helpers for the editor's unit tests (not used by the editor itself).

import { createEmptyLevel, derivePortals, sectorLoops, validateLevel, type LevelDocument, type Problem } from "../level";
import type { Point } from "./doc";
import type { OpResult } from "./result";

/** The document of a successful op, or an exception with the refusal message. */
export function expectOk(result: OpResult): LevelDocument {
  if (!result.ok) throw new Error(`op refused: ${result.message}`);
  return result.doc;
}

/** Problems validateLevel finds that an editor result must not have (errors and editor-strict warnings). */
export function blockingProblems(doc: LevelDocument): Problem[] {
  const { problems } = validateLevel(JSON.parse(JSON.stringify(doc)));
  return problems.filter((p) => p.severity === "error" || p.code === "wrong-winding" || p.code === "duplicate-vertex" || p.code === "unused-vertex");
}

/** Portals as sorted "low-high" sector pairs, one per loop edge side pair (each portal edge counted once). */
export function portalPairs(doc: LevelDocument): string[] {
  const neighbor = derivePortals(doc);
  const loops = sectorLoops(doc);
  const pairs: string[] = [];
  for (const ref of loops) {
    for (let k = 0; k < ref.loop.length; k++) {
      const other = neighbor[ref.firstEdge + k];
      if (other >= 0 && ref.sector < other) pairs.push(`${ref.sector}-${other}`);
    }
  }
  return pairs.sort();
}

/** How many portal edges join sectors a and b (counted from a's side). */
export function portalCount(doc: LevelDocument, a: number, b: number): number {
  const neighbor = derivePortals(doc);
  let count = 0;
  for (const ref of sectorLoops(doc)) {
    if (ref.sector !== a) continue;
    for (let k = 0; k < ref.loop.length; k++) if (neighbor[ref.firstEdge + k] === b) count++;
  }
  return count;
}

export function rect(x0: number, y0: number, x1: number, y1: number): Point[] {
  return [
    { x: x0, y: y0 },
    { x: x1, y: y0 },
    { x: x1, y: y1 },
    { x: x0, y: y1 },
  ];
}

export function emptyDoc(): LevelDocument {
  return createEmptyLevel("test");
}

/** The vertex positions of a sector's outer loop, for readable expectations. */
export function outline(doc: LevelDocument, sector: number, polygon = 0): string {
  return doc.sectors[sector].polygons[polygon].outer.map((v) => `${doc.vertices[v].x},${doc.vertices[v].y}`).join(" ");
}
