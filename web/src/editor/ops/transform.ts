// Flipping, rotating (by any angle) and scaling a selection about the centre
// of its bounding box. Positions are rounded to whole map units; loops that a
// mirror turns inside out are reversed (and edge records re-aimed so each
// side keeps its sector); a unit's order points travel with it; the store
// refuses a result that makes geometry cross.

import { MAX_COORDINATE, vertexBounds, type LevelDocument, type OrderPoint, type Thing, type UnitOrder, type Vertex } from "../../level";
import { mapSectorLoops, sectorVertices, workingCopy, type Point } from "../doc";
import { checkNoTouching } from "./move";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { Selection } from "../selection";

/** The vertices a selection moves: its vertices, its edges' ends and its sectors' vertices. */
export function selectionVertices(doc: LevelDocument, selection: Pick<Selection, "vertices" | "edges" | "sectors">): Set<number> {
  const result = sectorVertices(doc, selection.sectors);
  for (const v of selection.vertices) result.add(v);
  for (const [a, b] of selection.edges) {
    result.add(a);
    result.add(b);
  }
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
      work.things[t] = { ...thing, ...mirror(thing), angle: normalizeAngle(angle), ...(thing.order ? { order: mapOrder(thing.order, mirror) } : {}) };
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
    if (!Number.isFinite(degrees)) throw new Refusal(`The angle ${degrees} is not a number of degrees.`);
    const radians = (degrees * Math.PI) / 180;
    // Exact for quarter turns, so four of them give back the start.
    const quarter = Number.isInteger(degrees / 90);
    const cos = quarter ? Math.round(Math.cos(radians)) : Math.cos(radians);
    const sin = quarter ? Math.round(Math.sin(radians)) : Math.sin(radians);
    return transformSelection(
      doc,
      selection,
      `Rotating by ${degrees}°`,
      (x, y) => ({ x: x * cos - y * sin, y: x * sin + y * cos }),
      (angle) => angle + degrees,
      false,
    );
  });
}

/**
 * Scales the selection by `sx` horizontally and `sy` vertically (default:
 * uniformly) about its box centre, rounding to map units. A negative factor
 * mirrors, reversing the loops it carries whole as flipping does.
 */
export function scaleSelection(doc: LevelDocument, selection: Selection, sx: number, sy = sx): OpResult {
  return attempt(() => {
    if (!Number.isFinite(sx) || !Number.isFinite(sy) || sx === 0 || sy === 0)
      throw new Refusal(`Cannot scale by ${sx} × ${sy}: a factor must be a number other than 0.`);
    const mirrored = sx * sy < 0;
    const turn = (angle: number) => (Math.atan2(sy * Math.sin((angle * Math.PI) / 180), sx * Math.cos((angle * Math.PI) / 180)) * 180) / Math.PI;
    const label = sx === sy ? `Scaling by ${sx}` : `Scaling by ${sx} × ${sy}`;
    return transformSelection(
      doc,
      selection,
      label,
      (x, y) => ({ x: x * sx, y: y * sy }),
      (angle) => Math.round(turn(angle) * 1e6) / 1e6,
      mirrored,
    );
  });
}

/**
 * Moves the selection's vertices and things by `map` (relative to the box
 * centre), rounded to map units; things also turn by `turn`, and their
 * units' order points go with them. Refuses when two moved vertices round to
 * one place or a vertex lands on an edge; the store refuses the rest.
 */
function transformSelection(
  doc: LevelDocument,
  selection: Selection,
  label: string,
  map: (x: number, y: number) => Point,
  turn: (angle: number) => number,
  mirrored: boolean,
): OpResult {
  const moved = selectionVertices(doc, selection);
  const c = selectionCentre(doc, moved, selection.things);
  const place = (p: Point) => {
    const q = map(p.x - c.x, p.y - c.y);
    return { x: Math.round(c.x + q.x) + 0, y: Math.round(c.y + q.y) + 0 };
  };
  const exact = (p: Point) => {
    const q = map(p.x - c.x, p.y - c.y);
    return { x: c.x + q.x, y: c.y + q.y };
  };
  const work = workingCopy(doc);
  const at = new Map<string, number>();
  for (const v of moved) {
    const p = place(doc.vertices[v]);
    if (Math.abs(p.x) > MAX_COORDINATE || Math.abs(p.y) > MAX_COORDINATE)
      throw new Refusal(`${label} would put vertex ${v} at (${p.x}, ${p.y}), outside the map (coordinates up to ±${MAX_COORDINATE}).`);
    const key = `${p.x},${p.y}`;
    const other = at.get(key);
    if (other !== undefined)
      throw new Refusal(`${label} would put vertices ${other} and ${v} both at (${p.x}, ${p.y}) on whole map units; use a larger factor or a smaller step.`);
    at.set(key, v);
    work.vertices[v] = p;
  }
  for (const t of new Set(selection.things)) {
    const thing = doc.things[t];
    if (!thing) throw new Refusal(`There is no thing ${t}.`);
    work.things[t] = { ...thing, ...place(thing), angle: normalizeAngle(turn(thing.angle)), ...(thing.order ? { order: mapOrder(thing.order, exact) } : {}) };
  }
  if (mirrored) {
    work.sectors = work.sectors.map((sector) => mapSectorLoops(sector, (loop) => (loop.every((v) => moved.has(v)) ? loop.slice().reverse() : loop)));
    work.edges = work.edges.map((e) => (moved.has(e.a) && moved.has(e.b) ? { ...e, a: e.b, b: e.a } : e));
  }
  checkNoTouching(work, moved, doc);
  return success(work);
}

/** A unit order with every point passed through `map` (order points need not be whole units). */
export function mapOrder(order: UnitOrder, map: (p: OrderPoint) => OrderPoint): UnitOrder {
  const point = (p: OrderPoint) => {
    const q = map(p);
    return { x: q.x + 0, y: q.y + 0 };
  };
  switch (order.kind) {
    case "move":
      return { ...order, to: point(order.to) };
    case "waypoints":
      return { ...order, points: order.points.map(point) };
    case "patrol":
      return { ...order, points: order.points.map(point) };
    default:
      return order;
  }
}
