// Flipping and rotating a selection about the centre of its bounding box.
// Positions are rounded to whole map units; loops that a mirror turns inside
// out are reversed (and edge records re-aimed so each side keeps its sector);
// the store refuses a result that makes geometry cross.

import { vertexBounds, type LevelDocument, type Thing, type Vertex } from "../../level";
import { mapSectorLoops, sectorVertices, workingCopy, type Point } from "../doc";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { Selection } from "../selection";

/** The vertices a selection moves: its vertices, its edges' ends and its sectors' vertices. */
export function selectionVertices(doc: LevelDocument, selection: Pick<Selection, "vertices" | "edges" | "sectors">): Set<number> {
  const result = sectorVertices(doc, selection.sectors);
  for (const v of selection.vertices) result.add(v);
  for (const [a, b] of selection.edges) (result.add(a), result.add(b));
  for (const v of result) if (!doc.vertices[v]) throw new Refusal(`There is no vertex ${v}.`);
  return result;
}

/** Centre of the selection's bounding box (vertices and things), possibly half-integer. */
export function selectionCentre(doc: LevelDocument, vertices: Set<number>, things: readonly number[]): Point {
  const points: Vertex[] = [...vertices].map((v) => doc.vertices[v]);
  for (const t of things) points.push(doc.things[t]);
  if (!points.length) throw new Refusal("Nothing is selected.");
  const box = vertexBounds(points);
  return { x: (box.minX + box.maxX) / 2, y: (box.minY + box.maxY) / 2 };
}

function normalizeAngle(angle: number): number {
  const a = angle % 360;
  return a < 0 ? a + 360 : a + 0; // + 0 turns -0 into 0
}

/**
 * Mirrors the selection: "horizontal" swaps left and right (about a vertical
 * line), "vertical" swaps top and bottom. Exact: the box centre doubled is an integer.
 */
export function flipSelection(doc: LevelDocument, selection: Selection, direction: "horizontal" | "vertical"): OpResult {
  return attempt(() => {
    const moved = selectionVertices(doc, selection);
    const c = selectionCentre(doc, moved, selection.things);
    const work = workingCopy(doc);
    const mirror = (p: { x: number; y: number }) => (direction === "horizontal" ? { x: 2 * c.x - p.x, y: p.y } : { x: p.x, y: 2 * c.y - p.y });
    for (const v of moved) work.vertices[v] = mirror(doc.vertices[v]);
    for (const t of new Set(selection.things)) {
      const thing: Thing = doc.things[t];
      const angle = direction === "horizontal" ? 180 - thing.angle : -thing.angle;
      work.things[t] = { ...thing, ...mirror(thing), angle: normalizeAngle(angle) };
    }
    // A mirror reverses the winding of every loop it carries whole.
    work.sectors = work.sectors.map((sector) => mapSectorLoops(sector, (loop) => (loop.every((v) => moved.has(v)) ? loop.slice().reverse() : loop)));
    work.edges = work.edges.map((e) => (moved.has(e.a) && moved.has(e.b) ? { ...e, a: e.b, b: e.a } : e));
    return success(work);
  });
}

/** Rotates the selection by `degrees` counter-clockwise about its box centre, rounding to map units. */
export function rotateSelection(doc: LevelDocument, selection: Selection, degrees: number): OpResult {
  return attempt(() => {
    const moved = selectionVertices(doc, selection);
    const c = selectionCentre(doc, moved, selection.things);
    const radians = (degrees * Math.PI) / 180;
    // Exact for quarter turns, so four of them give back the start.
    const quarter = Number.isInteger(degrees / 90);
    const cos = quarter ? Math.round(Math.cos(radians)) : Math.cos(radians);
    const sin = quarter ? Math.round(Math.sin(radians)) : Math.sin(radians);
    const turn = (p: { x: number; y: number }) => {
      const x = p.x - c.x, y = p.y - c.y;
      return { x: Math.round(c.x + x * cos - y * sin), y: Math.round(c.y + x * sin + y * cos) };
    };
    const work = workingCopy(doc);
    for (const v of moved) work.vertices[v] = turn(doc.vertices[v]);
    for (const t of new Set(selection.things)) {
      const thing = doc.things[t];
      work.things[t] = { ...thing, ...turn(thing), angle: normalizeAngle(thing.angle + degrees) };
    }
    return success(work);
  });
}
