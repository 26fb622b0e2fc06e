// Thing placement and unit orders: pure operations of the document, and their
// commands for `store.run(...)` (each one undoable history entry).

import {
  MAX_GROUPS,
  MAX_ORDER_POINTS,
  type Formation,
  type GroupId,
  type LevelDocument,
  type OrderPoint,
  type Thing,
  type UnitGroup,
  type UnitOrder,
} from "../level/types";
import { unitThingErrors } from "../level/validate-units";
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
    return refuse(
      `Only units take orders; thing${notUnits.length === 1 ? "" : "s"} ${notUnits.join(", ")} ${notUnits.length === 1 ? "is" : "are"} not a unit. Select units only.`,
    );
  }
  const problem = order ? orderProblem(order, doc) : null;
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

function orderProblem(order: UnitOrder, doc: LevelDocument): string | null {
  if (order.kind === "play" && !(doc.moves ?? []).some((m) => m.name === order.move)) {
    return `The level has no move ${JSON.stringify(order.move)} to play; make it in the Moves panel first.`;
  }
  const points = order.kind === "move" ? [order.to] : order.kind === "waypoints" || order.kind === "patrol" ? order.points : [];
  if (points.some((p) => !Number.isFinite(p.x) || !Number.isFinite(p.y))) return "An order point is not a finite number.";
  if (points.length > MAX_ORDER_POINTS) return `An order holds at most ${MAX_ORDER_POINTS} points.`;
  if (order.kind === "patrol" && points.length < 2) return "A patrol needs at least two points.";
  return null;
}

/** Unit movement fields the units panel edits (docs/units.md). */
export type UnitFieldKey = "maxSpeed" | "hardRadius" | "softRadius" | "turnRadius" | "arriveDistance" | "priority";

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
    // The validator's own rules (a positive radius, the soft radius at least the hard one, …): the core would refuse the unit.
    const [error] = unitThingErrors(thing, doc.groups ?? [], `Unit (thing ${t})`);
    if (error) return refuse(`Not applied: ${error.message}`);
    next[t] = thing;
  }
  return success({ ...doc, things: next });
}

/** Why `formation` cannot be stored, or null: spacing above 0, facing (degrees) a finite number. */
function formationProblem(formation: Formation): string | null {
  if (!(Number.isFinite(formation.spacing) && formation.spacing > 0)) return "A formation's spacing must be a number of map units above 0.";
  if (formation.facing !== undefined && !Number.isFinite(formation.facing))
    return "A formation's facing must be a number of degrees (0 faces +x, 90 faces +y).";
  return null;
}

/** The level's groups without those no unit of `things` belongs to any more. */
function liveGroups(groups: readonly UnitGroup[], things: readonly Thing[]): UnitGroup[] {
  return groups.filter((group) => things.some((t) => t.type === "unit" && t.unit?.group === group.id));
}

function withGroups(doc: LevelDocument, things: Thing[], groups: UnitGroup[]): LevelDocument {
  const next: LevelDocument = { ...doc, things };
  if (groups.length) next.groups = groups;
  else delete next.groups;
  return next;
}

/**
 * Makes the given units one new group (taking them out of the groups they were
 * in; groups left without units are removed), with `formation` or loose.
 * The new group's id is the smallest whole number the remaining groups do not use.
 */
export function groupUnits(doc: LevelDocument, things: readonly number[], formation?: Formation): OpResult {
  const members = [...new Set(things)];
  if (members.length === 0) return refuse("Select the units to group first (things mode, T).");
  if (members.some((t) => doc.things[t]?.type !== "unit")) return refuse("Only units join groups; select units only.");
  const problem = formation ? formationProblem(formation) : null;
  if (problem) return refuse(problem);
  const nextThings = doc.things.slice();
  for (const t of members) {
    const unit = { ...nextThings[t].unit };
    delete unit.group;
    nextThings[t] = { ...nextThings[t], unit };
  }
  // The groups still holding units once these leave; the new id is the smallest whole number none of them uses.
  const kept = liveGroups(doc.groups ?? [], nextThings);
  if (kept.length >= MAX_GROUPS) return refuse(`A level holds at most ${MAX_GROUPS} groups.`);
  const used = new Set(kept.map((g) => g.id).filter((id): id is number => typeof id === "number"));
  let id = 1;
  while (used.has(id)) id++;
  for (const t of members) nextThings[t] = { ...nextThings[t], unit: { ...nextThings[t].unit, group: id } };
  const group: UnitGroup = formation ? { id, formation: { ...formation } } : { id };
  return success(withGroups(doc, nextThings, [...kept, group]), { things: members });
}

/** Takes the given units out of their groups; groups left without units are removed. */
export function ungroupUnits(doc: LevelDocument, things: readonly number[]): OpResult {
  const members = [...new Set(things)].filter((t) => doc.things[t]?.unit?.group !== undefined);
  if (members.length === 0) return refuse("None of the selected things is in a group.");
  const nextThings = doc.things.slice();
  for (const t of members) {
    const unit = { ...nextThings[t].unit };
    delete unit.group;
    const thing: Thing = { ...nextThings[t], unit };
    if (Object.keys(unit).length === 0) delete thing.unit;
    nextThings[t] = thing;
  }
  return success(withGroups(doc, nextThings, liveGroups(doc.groups ?? [], nextThings)));
}

/** Sets the formation of group `id` (undefined: a loose group). */
export function setGroupFormation(doc: LevelDocument, id: GroupId, formation: Formation | undefined): OpResult {
  const groups = doc.groups ?? [];
  const index = groups.findIndex((g) => g.id === id);
  if (index < 0) return refuse(`There is no group ${JSON.stringify(id)}.`);
  const problem = formation ? formationProblem(formation) : null;
  if (problem) return refuse(problem);
  const group: UnitGroup = { ...groups[index] };
  if (formation) group.formation = { ...formation };
  else delete group.formation;
  const next = groups.slice();
  next[index] = group;
  return success({ ...doc, groups: next });
}

/**
 * Sets (or with undefined clears) the move order group `id` starts with. The
 * group's order replaces its members' own orders when the level starts, so
 * setting one clears theirs.
 */
export function setGroupOrder(doc: LevelDocument, id: GroupId, to: OrderPoint | undefined): OpResult {
  const groups = doc.groups ?? [];
  const index = groups.findIndex((g) => g.id === id);
  if (index < 0) return refuse(`There is no group ${JSON.stringify(id)}.`);
  if (to && !(Number.isFinite(to.x) && Number.isFinite(to.y))) return refuse("The group's goal is not a finite point.");
  const group: UnitGroup = { ...groups[index] };
  if (to) group.order = { kind: "move", to: { x: to.x, y: to.y } };
  else delete group.order;
  const next = groups.slice();
  next[index] = group;
  let things = doc.things;
  if (to && things.some((t) => t.order && t.unit?.group === id)) {
    things = things.map((t) => {
      if (!t.order || t.unit?.group !== id) return t;
      const copy = { ...t };
      delete copy.order;
      return copy;
    });
  }
  return success({ ...doc, things, groups: next });
}

/** The one group all of `things` belong to, if they are exactly its members; else undefined. */
export function wholeGroupOf(doc: LevelDocument, things: readonly number[]): GroupId | undefined {
  if (things.length === 0) return undefined;
  const id = doc.things[things[0]]?.unit?.group;
  if (id === undefined || things.some((t) => doc.things[t]?.unit?.group !== id)) return undefined;
  const members = doc.things.filter((t) => t.type === "unit" && t.unit?.group === id).length;
  return members === new Set(things).size ? id : undefined;
}

const ORDER_LABELS: Record<UnitOrder["kind"], string> = {
  move: "Order move",
  waypoints: "Order route",
  patrol: "Order patrol",
  stop: "Order stop",
  hold: "Order hold",
  play: "Order play move",
};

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
  groupUnits: (things: readonly number[], formation?: Formation): Command => ({ label: "Group units", apply: (d) => groupUnits(d, things, formation) }),
  ungroupUnits: (things: readonly number[]): Command => ({ label: "Ungroup units", apply: (d) => ungroupUnits(d, things) }),
  setGroupFormation: (id: GroupId, formation: Formation | undefined): Command => ({
    label: "Edit formation",
    apply: (d) => setGroupFormation(d, id, formation),
  }),
  setGroupOrder: (id: GroupId, to: OrderPoint | undefined): Command => ({
    label: to ? "Order group move" : "Clear group order",
    apply: (d) => setGroupOrder(d, id, to),
  }),
};
