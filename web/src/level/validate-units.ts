// Validation of the unit parts of a level document: a unit thing's `unit`
// definition and `order`, and the top-level `groups` (docs/level-format.md,
// "Units"). Ranges are the core's own (wwWorld_CreateUnit, wwWorld_CreateGroup
// refuse anything else), so a validated document never fails in the core.

import {
  MAX_COORDINATE,
  MAX_GROUPS,
  MAX_ORDER_POINTS,
  UNIT_DEFAULTS,
  type Formation,
  type FormationShape,
  type GroupId,
  type OrderPoint,
  type PatrolMode,
  type Problem,
  type Thing,
  type UnitFields,
  type UnitGroup,
  type UnitOrder,
} from "./types";
import { FieldReader, INT32_MAX, INT32_MIN, describe, isObject, readEach } from "./fields";
import { ProblemReport } from "./problems";

/** Group ids of the document, keyed so that 1 and "1" stay different ids. */
export class GroupIndex {
  private readonly ids = new Map<string, UnitGroup>();

  static key(id: GroupId): string {
    return typeof id === "number" ? `n${id}` : `s${id}`;
  }

  add(group: UnitGroup): boolean {
    const key = GroupIndex.key(group.id);
    if (this.ids.has(key)) return false;
    this.ids.set(key, group);
    return true;
  }

  get(id: GroupId): UnitGroup | undefined {
    return this.ids.get(GroupIndex.key(id));
  }

  /** The ids for a message: `"a", "b", 3`. */
  list(): string {
    const all = [...this.ids.values()].map((g) => JSON.stringify(g.id));
    return all.length === 0 ? "none" : all.join(", ");
  }
}

/** How a number must compare with its bound. */
type Bound = "positive" | "non-negative";

/** A finite number in (0, MAX] or [0, MAX]; a missing optional field gives undefined. */
function boundedNumber(fields: FieldReader, key: string, bound: Bound, unit: string): number | undefined {
  const value = fields.object[key];
  if (value === undefined) return undefined;
  const wanted = `${bound === "positive" ? "a number above 0" : "a number of 0 or more"} (${unit})`;
  if (typeof value !== "number" || !Number.isFinite(value)) {
    fields.report.add("wrong-type", `${fields.path}.${key}`, `${fields.label}'s "${key}" is ${describe(value)}; it must be ${wanted}.`);
    return undefined;
  }
  const low = bound === "positive" ? value <= 0 : value < 0;
  if (low || value > MAX_COORDINATE) {
    fields.report.add("out-of-range", `${fields.path}.${key}`, `${fields.label}'s "${key}" is ${value}; it must be ${wanted}, at most ${MAX_COORDINATE}.`);
    return undefined;
  }
  return value;
}

function readGroupId(fields: FieldReader, key: string, required: boolean): GroupId | undefined {
  const value = fields.present(key, required, "a group id (a string or a whole number)");
  if (value === undefined) return undefined;
  if (typeof value === "string" && value.length > 0) return value;
  if (typeof value === "number" && Number.isInteger(value) && value >= INT32_MIN && value <= INT32_MAX) return value;
  fields.report.add(
    "wrong-type",
    `${fields.path}.${key}`,
    `${fields.label}'s "${key}" is ${describe(value)}; a group id is a non-empty string or a whole number.`,
  );
  return undefined;
}

function readPoint(value: unknown, path: string, label: string, report: ProblemReport): OrderPoint | undefined {
  if (!isObject(value)) {
    report.add("wrong-type", path, `${label} is ${describe(value)}; it must be a point {"x": number, "y": number} in map units.`);
    return undefined;
  }
  let ok = true;
  const coordinate = (key: "x" | "y"): number => {
    const v = value[key];
    if (v === undefined) {
      report.add("missing-field", `${path}.${key}`, `${label} has no "${key}" field; add its ${key} coordinate in map units.`);
      ok = false;
      return 0;
    }
    if (typeof v !== "number" || !Number.isFinite(v)) {
      report.add("wrong-type", `${path}.${key}`, `${label}'s "${key}" is ${describe(v)}; it must be a finite number of map units.`);
      ok = false;
      return 0;
    }
    if (Math.abs(v) > MAX_COORDINATE) {
      report.add("out-of-range", `${path}.${key}`, `${label}'s "${key}" is ${v}, outside ±${MAX_COORDINATE}; move the point inside the map.`);
      ok = false;
      return 0;
    }
    return v;
  };
  const point = { x: coordinate("x"), y: coordinate("y") };
  return ok ? point : undefined;
}

function readPoints(fields: FieldReader, key: string, min: number): OrderPoint[] | undefined {
  const items = fields.array(key, true);
  if (!items) return undefined;
  if (items.length < min || items.length > MAX_ORDER_POINTS) {
    fields.report.add("out-of-range", `${fields.path}.${key}`, `${fields.label} has ${items.length} points; it needs ${min} to ${MAX_ORDER_POINTS}.`);
    return undefined;
  }
  const points: OrderPoint[] = [];
  for (let i = 0; i < items.length; i++) {
    const point = readPoint(items[i], `${fields.path}.${key}[${i}]`, `${fields.label}'s point ${i}`, fields.report);
    if (point) points.push(point);
  }
  return points.length === items.length ? points : undefined;
}

const ORDER_KINDS = ["move", "waypoints", "patrol", "stop", "hold", "play"] as const;
const PATROL_MODES: readonly PatrolMode[] = ["loop", "pingpong"];
const SHAPES: readonly FormationShape[] = ["line", "box", "wedge"];

/** One of `choices`, reported as out-of-range otherwise. */
function readChoice<T extends string>(fields: FieldReader, key: string, choices: readonly T[]): T | undefined {
  const value = fields.string(key, true);
  if (value === undefined) return undefined;
  if ((choices as readonly string[]).includes(value)) return value as T;
  fields.report.add(
    "out-of-range",
    `${fields.path}.${key}`,
    `${fields.label}'s "${key}" is ${describe(value)}; use one of ${choices.map((c) => `"${c}"`).join(", ")}.`,
  );
  return undefined;
}

/** An order object; `kinds` limits what is allowed (groups take move orders only). */
function readOrder(fields: FieldReader, kinds: readonly UnitOrder["kind"][]): UnitOrder | undefined {
  const kind = readChoice(fields, "kind", kinds);
  switch (kind) {
    case "move": {
      const value = fields.present("to", true, 'the goal point {"x", "y"}');
      if (value === undefined) return undefined;
      const to = readPoint(value, `${fields.path}.to`, `${fields.label}'s goal`, fields.report);
      return to && { kind, to };
    }
    case "waypoints": {
      const points = readPoints(fields, "points", 1);
      return points && { kind, points };
    }
    case "patrol": {
      const points = readPoints(fields, "points", 2);
      const mode = readChoice(fields, "mode", PATROL_MODES);
      return points && mode && { kind, points, mode };
    }
    case "stop":
    case "hold":
      return { kind };
    case "play": {
      // That the library has the move is checked once the moves are read (checkPlayOrders).
      const move = fields.string("move", true);
      return move === undefined ? undefined : { kind, move };
    }
    default:
      return undefined;
  }
}

/** Reads the top-level `groups`, adding each valid group to `index`. */
export function readGroups(items: unknown[], index: GroupIndex, report: ProblemReport): UnitGroup[] {
  if (items.length > MAX_GROUPS) {
    report.add("out-of-range", "$.groups", `The level has ${items.length} groups, more than the ${MAX_GROUPS} the core holds; merge some.`);
  }
  return readEach(
    items,
    "$.groups",
    (i) => `Group ${i}`,
    report,
    (fields, i) => {
      const id = readGroupId(fields, "id", true);
      const group: UnitGroup = { id: id ?? "" };
      if (id !== undefined && !index.add(group)) {
        report.add(
          "duplicate-group-id",
          `${fields.path}.id`,
          `Group ${i}'s id ${JSON.stringify(id)} is already used by an earlier group; give every group its own id.`,
        );
      }
      const formationObject = fields.record("formation", false);
      if (formationObject) {
        const f = new FieldReader(report, formationObject, `${fields.path}.formation`, `Group ${i}'s formation`);
        const shape = readChoice(f, "shape", SHAPES);
        if (formationObject.spacing === undefined) {
          report.add(
            "missing-field",
            `${f.path}.spacing`,
            `${f.label} has no "spacing" field; add the distance between neighbouring slots in map units (the core's default is 48).`,
          );
        }
        const spacing = boundedNumber(f, "spacing", "positive", "map units");
        const formation: Formation = { shape: shape ?? "box", spacing: spacing ?? 48 };
        if (formationObject.facing !== undefined) formation.facing = f.finite("facing", false);
        const turnRate = boundedNumber(f, "turnRate", "positive", "radians per second");
        if (turnRate !== undefined) formation.turnRate = turnRate;
        group.formation = formation;
      }
      const orderObject = fields.record("order", false);
      if (orderObject) {
        const order = readOrder(new FieldReader(report, orderObject, `${fields.path}.order`, `Group ${i}'s order`), ["move"]);
        if (order?.kind === "move") group.order = order;
      }
      return group;
    },
  );
}

const POSITIVE_FIELDS = ["hardRadius", "softRadius", "height", "maxSpeed", "acceleration", "deceleration", "turnRate"] as const;
const NON_NEGATIVE_FIELDS = ["stepHeight", "turnRadius", "arriveDistance"] as const;
const FIELD_UNITS: Record<(typeof POSITIVE_FIELDS)[number] | (typeof NON_NEGATIVE_FIELDS)[number], string> = {
  hardRadius: "map units",
  softRadius: "map units",
  height: "map units",
  stepHeight: "map units",
  maxSpeed: "map units per second",
  acceleration: "map units per second squared",
  deceleration: "map units per second squared",
  turnRate: "radians per second",
  turnRadius: "map units",
  arriveDistance: "map units",
};

/**
 * Reads a thing's `unit` and `order`. They only mean something on a thing of
 * type "unit"; on another type they are checked, kept, and warned about.
 */
export function readUnitFields(thing: FieldReader, type: string, groups: GroupIndex): { unit?: UnitFields; order?: UnitOrder } {
  const result: { unit?: UnitFields; order?: UnitOrder } = {};
  const report = thing.report;
  const unitObject = thing.record("unit", false);
  let group: UnitGroup | undefined;
  if (unitObject) {
    const fields = new FieldReader(report, unitObject, `${thing.path}.unit`, `${thing.label}'s unit`);
    const unit: UnitFields = {};
    for (const key of POSITIVE_FIELDS) {
      const value = boundedNumber(fields, key, "positive", FIELD_UNITS[key]);
      if (value !== undefined) unit[key] = value;
    }
    for (const key of NON_NEGATIVE_FIELDS) {
      const value = boundedNumber(fields, key, "non-negative", FIELD_UNITS[key]);
      if (value !== undefined) unit[key] = value;
    }
    if (unitObject.priority !== undefined) unit.priority = fields.integer("priority", INT32_MIN, INT32_MAX, false);
    const hard = unit.hardRadius ?? UNIT_DEFAULTS.hardRadius;
    const soft = unit.softRadius ?? UNIT_DEFAULTS.softRadius;
    if (soft < hard) {
      const which = unit.softRadius === undefined ? `the default softRadius ${soft}` : `its softRadius ${soft}`;
      report.add(
        "out-of-range",
        `${fields.path}.softRadius`,
        `${fields.label} has ${which}, smaller than its hardRadius ${hard}; set "softRadius" to at least ${hard}.`,
      );
    }
    const id = readGroupId(fields, "group", false);
    if (id !== undefined) {
      group = groups.get(id);
      if (!group) {
        report.add(
          "dangling-index",
          `${fields.path}.group`,
          `${fields.label} joins group ${JSON.stringify(id)}, but the level's groups are: ${groups.list()}; add that group to "groups" or fix the id.`,
        );
      }
      unit.group = id;
    }
    result.unit = unit;
  }
  const orderObject = thing.record("order", false);
  if (orderObject) {
    const order = readOrder(new FieldReader(report, orderObject, `${thing.path}.order`, `${thing.label}'s order`), ORDER_KINDS);
    if (order) result.order = order;
    if (group?.order) {
      report.add(
        "unit-field-ignored",
        `${thing.path}.order`,
        `${thing.label} has its own order, but its group ${JSON.stringify(group.id)} has an order too, which replaces it when the level starts; remove one of them.`,
      );
    }
  }
  if (type !== "unit" && (unitObject || orderObject)) {
    const what = unitObject && orderObject ? '"unit" and "order" fields' : unitObject ? 'a "unit" field' : 'an "order" field';
    report.add(
      "unit-field-ignored",
      thing.path,
      `${thing.label} has ${what} but its type is ${JSON.stringify(type)}, so the simulation ignores them; set "type" to "unit" or remove them.`,
    );
  }
  return result;
}

/**
 * The errors of one unit thing's fields as the validator would report them
 * (`label` names it), for editor operations that change a unit: so an edit
 * never makes a unit the core would refuse.
 */
export function unitThingErrors(thing: Thing, groups: readonly UnitGroup[], label: string): Problem[] {
  const report = new ProblemReport();
  const index = new GroupIndex();
  for (const group of groups) index.add(group);
  readUnitFields(new FieldReader(report, thing as unknown as Record<string, unknown>, "$", label), thing.type, index);
  return report.finish().filter((p) => p.severity === "error");
}

/** A unit's play order must name a move of the library. */
export function checkPlayOrders(things: readonly Thing[], moves: readonly { name: string }[], report: ProblemReport): void {
  const names = new Set(moves.map((move) => move.name));
  things.forEach((thing, i) => {
    const order = thing.order;
    if (order?.kind !== "play" || names.has(order.move)) return;
    const known = moves.length ? `the library's moves are ${moves.map((m) => JSON.stringify(m.name)).join(", ")}` : "the level has no moves";
    report.add(
      "dangling-index",
      `$.things[${i}].order.move`,
      `Thing ${i}'s order plays move ${JSON.stringify(order.move)}, but ${known}; add the move in the Moves panel or pick one of them.`,
    );
  });
}
