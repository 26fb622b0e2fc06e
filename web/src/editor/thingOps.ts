// Thing placement and unit orders: pure operations of the document, and their
// commands for `store.run(...)` (each one undoable history entry).

import { MAX_ORDER_POINTS, type LevelDocument, type OrderPoint, type Thing, type UnitOrder } from "../level/types";
import type { Point } from "./doc";
import { refuse, success, type OpResult } from "./result";
import type { Command } from "./store";

/** Thing types the placement tool offers. */
export const PLACEABLE_THINGS = ["unit", "player-start", "prop"] as const;
export type PlaceableThing = (typeof PLACEABLE_THINGS)[number];

/** Adds a thing of `type` at a snapped point, facing `angle` degrees; selects it. */
export function placeThing(doc: LevelDocument, type: PlaceableThing, at: Point, angle = 0): OpResult {
  if (!Number.isInteger(at.x) || !Number.isInteger(at.y)) return refuse("A thing is placed at whole map units; turn the grid on or snap the point first.");
  if (!PLACEABLE_THINGS.includes(type)) return refuse(`There is no thing type "${type}" to place; choose one of ${PLACEABLE_THINGS.join(", ")}.`);
  const thing: Thing = { x: at.x, y: at.y, angle, type };
  return success({ ...doc, things: [...doc.things, thing] }, { things: [doc.things.length] });
}

/** Sets (or with `undefined` clears) the order of every given thing; all must be units. */
export function setUnitOrders(doc: LevelDocument, things: readonly number[], order: UnitOrder | undefined): OpResult {
  if (things.length === 0) return refuse("Select one or more units first (things mode, T), then give the order.");
  const notUnits = things.filter((t) => doc.things[t]?.type !== "unit");
  if (notUnits.length) {
    return refuse(`Only units take orders; thing${notUnits.length === 1 ? "" : "s"} ${notUnits.join(", ")} ${notUnits.length === 1 ? "is" : "are"} not a unit. Select units only.`);
  }
  const problem = order ? orderProblem(order) : null;
  if (problem) return refuse(problem);
  const next = doc.things.slice();
  for (const t of new Set(things)) {
    const thing = { ...next[t] };
    if (order) thing.order = structuredClone(order);
    else delete thing.order;
    next[t] = thing;
  }
  return success({ ...doc, things: next });
}

/** Builds the order a clicked route makes: one point moves, more follow waypoints or patrol. */
export function routeOrder(points: readonly OrderPoint[], kind: "route" | "loop" | "pingpong"): UnitOrder | string {
  if (points.length === 0) return "Click at least one point in the plan view for the route.";
  if (points.length > MAX_ORDER_POINTS) return `A route holds at most ${MAX_ORDER_POINTS} points; this one has ${points.length}.`;
  const copy = points.map((p) => ({ x: p.x, y: p.y }));
  if (kind === "route") return copy.length === 1 ? { kind: "move", to: copy[0] } : { kind: "waypoints", points: copy };
  if (copy.length < 2) return "A patrol needs at least two points.";
  return { kind: "patrol", points: copy, mode: kind === "loop" ? "loop" : "pingpong" };
}

function orderProblem(order: UnitOrder): string | null {
  const points = order.kind === "move" ? [order.to] : order.kind === "waypoints" || order.kind === "patrol" ? order.points : [];
  if (points.some((p) => !Number.isFinite(p.x) || !Number.isFinite(p.y))) return "An order point is not a finite number.";
  if (points.length > MAX_ORDER_POINTS) return `An order holds at most ${MAX_ORDER_POINTS} points.`;
  if (order.kind === "patrol" && points.length < 2) return "A patrol needs at least two points.";
  return null;
}

/** Unit movement fields the units panel edits (docs/units.md). */
export type UnitFieldKey = "maxSpeed" | "hardRadius" | "softRadius" | "arriveDistance" | "priority";

/** Sets one movement field on every given unit, keeping each unit's other fields; undefined clears it (default). */
export function setUnitField(doc: LevelDocument, things: readonly number[], key: UnitFieldKey, value: number | undefined): OpResult {
  if (things.some((t) => doc.things[t]?.type !== "unit")) return refuse("Only units have movement fields; select units only.");
  if (value !== undefined && !Number.isFinite(value)) return refuse(`${key} must be a number.`);
  const next = doc.things.slice();
  for (const t of new Set(things)) {
    const unit = { ...next[t].unit };
    if (value === undefined) delete unit[key];
    else unit[key] = value;
    const thing: Thing = { ...next[t], unit };
    if (Object.keys(unit).length === 0) delete thing.unit;
    next[t] = thing;
  }
  return success({ ...doc, things: next });
}

const ORDER_LABELS: Record<UnitOrder["kind"], string> = { move: "Order move", waypoints: "Order route", patrol: "Order patrol", stop: "Order stop", hold: "Order hold" };

export const thingCommands = {
  placeThing: (type: PlaceableThing, at: Point, angle = 0): Command => ({ label: `Place ${type}`, apply: (d) => placeThing(d, type, at, angle) }),
  setUnitField: (things: readonly number[], key: UnitFieldKey, value: number | undefined): Command => ({
    label: `Edit unit ${key}`,
    apply: (d) => setUnitField(d, things, key, value),
  }),
  setUnitOrders: (things: readonly number[], order: UnitOrder | undefined): Command => ({
    label: order ? ORDER_LABELS[order.kind] : "Clear order",
    apply: (d) => setUnitOrders(d, things, order),
  }),
};
