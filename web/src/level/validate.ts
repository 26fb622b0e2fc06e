// Validation of untrusted level JSON: first its structure (types, integers,
// ranges, required fields, indices), then, once it has the document's shape,
// its geometry (see validate-geometry.ts).

import {
  LEVEL_FORMAT,
  LEVEL_VERSION,
  MAX_COORDINATE,
  MAX_UNITS,
  type Edge,
  type LevelDocument,
  type Loop,
  type Polygon,
  type Problem,
  type Sector,
  type Side,
  type Thing,
  type UnitGroup,
  type LevelResource,
  type LevelScript,
  type Vertex,
} from "./types";
import { ProblemReport, hasErrors, sectorLabel } from "./problems";
import { FieldReader, INT32_MAX, INT32_MIN, UINT32_MAX, describe, isObject, readEach, type JsonObject } from "./fields";
import { checkPlayOrders, GroupIndex, readGroups, readUnitFields } from "./validate-units";
import { readMoves } from "./validate-moves";
import { sameLoops, sameVertices } from "./compare";
import { checkGeometry, checkHeights } from "./validate-geometry";
import { WorkBudget } from "./sweep";

export { hasErrors } from "./problems";
export { derivePortals } from "./topology";

export interface ValidationResult {
  /** The typed document; present only when there are no errors. */
  document?: LevelDocument;
  problems: Problem[];
  /** With the document: the geometric problems among `problems` (what validateGeometry gives), for the editor's store. */
  geometry?: Problem[];
}

/**
 * The default work budget of one validation, in elementary steps of the plane
 * sweep (tree descents, rotations, neighbour checks, events). Real maps take
 * about 45 steps per loop edge; the most loop edges a document under the
 * 8 MiB cap holds is about 1.8 million (one loop over a few thousand
 * vertices), under 100 million steps, and the sweep stops soon after its
 * first problem anyway. So no level under the cap is expected to run out;
 * one that does is refused ("too-complex") rather than accepted unchecked.
 */
export const VALIDATION_WORK_BUDGET = 200_000_000;

export interface ValidationOptions {
  /** The work budget in steps (default VALIDATION_WORK_BUDGET); tests shrink it. */
  workBudget?: number;
}

/**
 * Validates untrusted JSON as a level document. The document is returned only
 * when no problem is an error; warnings are returned alongside it.
 */
export function validateLevel(input: unknown, options: ValidationOptions = {}): ValidationResult {
  const report = new ProblemReport();
  const document = readDocument(input, report);
  if (!document || report.errorCount > 0) return { problems: report.finish() };
  const geometry = validateGeometry(document, options);
  const problems = [...report.finish(), ...geometry];
  return hasErrors(problems) ? { problems } : { document, problems, geometry };
}

/** Geometric validation of a document that is already typed (e.g. after an edit). */
export function validateGeometry(doc: LevelDocument, options: ValidationOptions = {}): Problem[] {
  const report = new ProblemReport();
  checkGeometry(doc, report, new WorkBudget(options.workBudget ?? VALIDATION_WORK_BUDGET));
  return report.finish();
}

/**
 * The geometric problems of `after` from those of `before` (`problems`), when
 * `after` differs from it only in properties no loop, crossing or containment
 * check reads: sector light, materials, heights, names and tags; edge flags,
 * specials and sides; things. Only the heights are checked again, so an edit
 * of a sector's properties on a large map costs O(sectors) instead of a full
 * validation. Returns undefined when the geometry may differ (validate it in
 * full). The floor-above-ceiling problems come last.
 */
export function revalidateProperties(before: LevelDocument, problems: readonly Problem[], after: LevelDocument): Problem[] | undefined {
  if (!sameVertices(before, after) || !sameLoops(before, after)) return undefined;
  const heights = before.sectors !== after.sectors;
  if (before.edges !== after.edges) {
    if (before.edges.length !== after.edges.length) return undefined;
    for (let e = 0; e < after.edges.length; e++) {
      const a = before.edges[e],
        b = after.edges[e];
      if (a !== b && (a.a !== b.a || a.b !== b.b)) return undefined;
    }
  }
  if (!heights) return problems.slice();
  const report = new ProblemReport();
  checkHeights(after, report);
  return [...problems.filter((p) => p.code !== "floor-above-ceiling"), ...report.finish()];
}

/** Checks the document's structure; returns it typed (a fresh copy with only known fields). */
function readDocument(input: unknown, report: ProblemReport): LevelDocument | undefined {
  if (!isObject(input)) {
    report.add("not-an-object", "$", `The level is ${describe(input)}, not a JSON object; a level file holds one object with "format": "${LEVEL_FORMAT}".`);
    return undefined;
  }
  const root = new FieldReader(report, input, "$", "The level");
  if (input.format === undefined) {
    report.add("missing-field", "$.format", `The level has no "format" field; add "format": "${LEVEL_FORMAT}".`);
  } else if (input.format !== LEVEL_FORMAT) {
    report.add(
      "wrong-format",
      "$.format",
      `The file's format is ${describe(input.format)}, not "${LEVEL_FORMAT}"; this is not a Wrightwood level (import Doom WADs with the importer instead).`,
    );
  }
  if (input.version === undefined) {
    report.add("missing-field", "$.version", `The level has no "version" field; add "version": ${LEVEL_VERSION}.`);
  } else if (input.version !== LEVEL_VERSION) {
    const newer = typeof input.version === "number" && input.version > LEVEL_VERSION;
    report.add(
      "unsupported-version",
      "$.version",
      newer
        ? `The level has format version ${input.version}, newer than this Wrightwood supports (${LEVEL_VERSION}); update Wrightwood to open it.`
        : `The level's version is ${describe(input.version)}; this Wrightwood reads version ${LEVEL_VERSION} (older versions are migrated on load).`,
    );
  }
  const name = root.string("name", true) ?? "";
  const source = root.string("source", false);
  const resourceItems = root.array("resources", false);
  const resources = resourceItems && readResources(resourceItems, report);
  const vertexItems = root.array("vertices", true) ?? [];
  const vertices = readVertices(vertexItems, report);
  // Count the raw entries, so a malformed vertex does not shift later indices.
  const vertexCount = vertexItems.length;
  const edges = readEdges(root.array("edges", true) ?? [], vertexCount, report);
  const sectors = readSectors(root.array("sectors", true) ?? [], vertexCount, report);
  const groupItems = root.array("groups", false);
  const groupIndex = new GroupIndex();
  const groups = groupItems && readGroups(groupItems, groupIndex, report);
  const things = readThings(root.array("things", true) ?? [], groupIndex, report);
  if (groups) checkGroupMembers(groups, things, report);
  const scripts = readScripts(root.array("scripts", true) ?? [], report);
  const moves = readMoves(root.array("moves", true) ?? [], report);
  checkPlayOrders(things, moves, report);
  checkCounts(vertexCount, sectors, report);
  const document: LevelDocument = {
    format: LEVEL_FORMAT,
    version: LEVEL_VERSION,
    name,
    vertices,
    edges,
    sectors,
    things,
    scripts,
    moves,
  };
  if (source !== undefined) document.source = source;
  if (resources) document.resources = resources;
  if (groups) document.groups = groups;
  return document;
}

/** A group order with no unit in the group does nothing: say so. */
function checkGroupMembers(groups: UnitGroup[], things: Thing[], report: ProblemReport): void {
  const joined = new Set<string>();
  for (const thing of things) {
    if (thing.type === "unit" && thing.unit?.group !== undefined) joined.add(GroupIndex.key(thing.unit.group));
  }
  groups.forEach((group, i) => {
    if (group.order && !joined.has(GroupIndex.key(group.id))) {
      report.add(
        "unit-field-ignored",
        `$.groups[${i}].order`,
        `No unit joins group ${JSON.stringify(group.id)}, so its order does nothing; set "unit": {"group": ${JSON.stringify(group.id)}} on some units or remove the order.`,
      );
    }
  });
}

/** Limits of the compiled form (docs/compiled-level.md). */
const MAX_VERTICES = 2 ** 20;
const MAX_SECTORS = 2 ** 20;
const MAX_LOOPS = 2 ** 22;
const MAX_LOOP_EDGES = 2 ** 23;

function checkCounts(vertexCount: number, sectors: Sector[], report: ProblemReport): void {
  let loops = 0;
  let edges = 0;
  for (const sector of sectors) {
    for (const polygon of sector.polygons) {
      loops += 1 + polygon.holes.length;
      edges += polygon.outer.length;
      for (const hole of polygon.holes) edges += hole.length;
    }
  }
  const limits: [number, number, string, string][] = [
    [vertexCount, MAX_VERTICES, "$.vertices", "vertices"],
    [sectors.length, MAX_SECTORS, "$.sectors", "sectors"],
    [loops, MAX_LOOPS, "$.sectors", "loops"],
    [edges, MAX_LOOP_EDGES, "$.sectors", "loop edges"],
  ];
  for (const [count, limit, path, what] of limits) {
    if (count > limit) report.add("out-of-range", path, `The level has ${count} ${what}, more than the ${limit} allowed; split it into several levels.`);
  }
}

function isCoordinate(value: unknown): value is number {
  return typeof value === "number" && Number.isInteger(value) && value >= -MAX_COORDINATE && value <= MAX_COORDINATE;
}

function readResources(items: unknown[], report: ProblemReport): LevelResource[] {
  return readEach(
    items,
    "$.resources",
    (i) => `Resource ${i}`,
    report,
    (fields) => {
      const name = fields.string("name", true) ?? "";
      const size = fields.integer("size", 0, Number.MAX_SAFE_INTEGER, true);
      const sha256 = fields.string("sha256", true) ?? "";
      if (!/^[0-9a-f]{64}$/.test(sha256)) {
        report.add(
          "wrong-type",
          `${fields.path}.sha256`,
          `${fields.label}'s "sha256" is ${describe(sha256)}; it must be the file's SHA-256 as 64 lowercase hex digits.`,
        );
      }
      return { name, size, sha256 };
    },
  );
}

function readScripts(items: unknown[], report: ProblemReport): LevelScript[] {
  const names = new Set<string>();
  return readEach(
    items,
    "$.scripts",
    (i) => `Script ${i}`,
    report,
    (fields, i) => {
      const name = fields.string("name", true) ?? "";
      const source = fields.string("source", true) ?? "";
      if (names.has(name)) {
        report.add(
          "duplicate-script-name",
          `${fields.path}.name`,
          `Script ${i}'s name ${JSON.stringify(name)} is already used by an earlier script; give every script its own name.`,
        );
      }
      names.add(name);
      return { name, source };
    },
  );
}

function readVertices(items: unknown[], report: ProblemReport): Vertex[] {
  return readEach(
    items,
    "$.vertices",
    (i) => `Vertex ${i}`,
    report,
    (fields) => ({ x: fields.coordinate("x", true), y: fields.coordinate("y", true) }),
    (item) => (isCoordinate(item.x) && isCoordinate(item.y) ? { x: item.x, y: item.y } : undefined),
  );
}

function readSide(fields: FieldReader, key: "front" | "back"): Side | undefined {
  const object = fields.record(key, false);
  if (!object) return undefined;
  const side = new FieldReader(fields.report, object, `${fields.path}.${key}`, `${fields.label}'s ${key} side`);
  const result: Side = {};
  for (const slot of ["upper", "middle", "lower"] as const) {
    const material = side.string(slot, false);
    if (material !== undefined) result[slot] = material;
  }
  if (object.offsetX !== undefined) result.offsetX = side.coordinate("offsetX", false);
  if (object.offsetY !== undefined) result.offsetY = side.coordinate("offsetY", false);
  return result;
}

function isIndex(value: unknown, count: number): value is number {
  return typeof value === "number" && Number.isInteger(value) && value >= 0 && value < count;
}

function isInteger(value: unknown, min: number, max: number): value is number {
  return typeof value === "number" && Number.isInteger(value) && value >= min && value <= max;
}

/** A side whose fields are all valid, copied, or undefined (then the field reader words the problems). */
function plainSide(value: unknown): Side | undefined {
  if (!isObject(value)) return undefined;
  const side: Side = {};
  const { upper, middle, lower, offsetX, offsetY } = value;
  if (upper !== undefined) {
    if (typeof upper !== "string") return undefined;
    side.upper = upper;
  }
  if (middle !== undefined) {
    if (typeof middle !== "string") return undefined;
    side.middle = middle;
  }
  if (lower !== undefined) {
    if (typeof lower !== "string") return undefined;
    side.lower = lower;
  }
  if (offsetX !== undefined) {
    if (!isCoordinate(offsetX)) return undefined;
    side.offsetX = offsetX;
  }
  if (offsetY !== undefined) {
    if (!isCoordinate(offsetY)) return undefined;
    side.offsetY = offsetY;
  }
  return side;
}

/** An edge record whose fields are all valid, copied, or undefined. */
function plainEdge(item: JsonObject, vertexCount: number): Edge | undefined {
  const { a, b, flags, special, tag, front, back, args } = item;
  if (!isIndex(a, vertexCount) || !isIndex(b, vertexCount)) return undefined;
  if (!isInteger(flags, 0, UINT32_MAX) || !isInteger(special, INT32_MIN, INT32_MAX) || !isInteger(tag, INT32_MIN, INT32_MAX)) return undefined;
  const edge: Edge = { a, b, flags, special, tag };
  if (front !== undefined) {
    const side = plainSide(front);
    if (!side) return undefined;
    edge.front = side;
  }
  if (back !== undefined) {
    const side = plainSide(back);
    if (!side) return undefined;
    edge.back = side;
  }
  if (args !== undefined) {
    if (!Array.isArray(args) || !args.every((arg) => isInteger(arg, INT32_MIN, INT32_MAX))) return undefined;
    edge.args = args.slice();
  }
  return edge;
}

function readEdges(items: unknown[], vertexCount: number, report: ProblemReport): Edge[] {
  return readEach(
    items,
    "$.edges",
    (i) => `Edge ${i}`,
    report,
    (fields) => {
      const edge: Edge = {
        a: readVertexIndex(fields, "a", vertexCount, report),
        b: readVertexIndex(fields, "b", vertexCount, report),
        flags: fields.integer("flags", 0, UINT32_MAX, true),
        special: fields.integer("special", INT32_MIN, INT32_MAX, true),
        tag: fields.integer("tag", INT32_MIN, INT32_MAX, true),
      };
      const front = readSide(fields, "front");
      if (front) edge.front = front;
      const back = readSide(fields, "back");
      if (back) edge.back = back;
      const args = fields.array("args", false);
      if (args) edge.args = readIntegerList(args, `${fields.path}.args`, `${fields.label}'s args`, report);
      return edge;
    },
    (item) => plainEdge(item, vertexCount),
  );
}

function readVertexIndex(fields: FieldReader, key: string, vertexCount: number, report: ProblemReport): number {
  const value = fields.object[key];
  if (typeof value === "number" && Number.isInteger(value) && (value < 0 || value >= vertexCount)) {
    report.add(
      "dangling-index",
      `${fields.path}.${key}`,
      `${fields.label}'s "${key}" refers to vertex ${value}, but the level has ${vertexCount} vertices (0..${vertexCount - 1}); point it at an existing vertex.`,
    );
    return 0;
  }
  return fields.integer(key, 0, Math.max(vertexCount - 1, 0), true);
}

function readIntegerList(items: unknown[], path: string, label: string, report: ProblemReport): number[] {
  const result: number[] = [];
  for (let i = 0; i < items.length; i++) {
    const value = items[i];
    if (typeof value !== "number" || !Number.isInteger(value) || value < INT32_MIN || value > INT32_MAX) {
      report.add(
        typeof value === "number" ? "not-integer" : "wrong-type",
        `${path}[${i}]`,
        `${label}[${i}] is ${describe(value)}; it must be a 32-bit integer.`,
      );
      result.push(0);
    } else {
      result.push(value);
    }
  }
  return result;
}

/** A required loop of vertex indices. */
function readRequiredLoop(fields: FieldReader, key: string, label: string, vertexCount: number): Loop {
  const value = fields.present(key, true, "an array of vertex indices");
  return value === undefined ? [] : readLoop(value, `${fields.path}.${key}`, label, vertexCount, fields.report);
}

function readLoop(value: unknown, path: string, label: string, vertexCount: number, report: ProblemReport): Loop {
  if (!Array.isArray(value)) {
    report.add("wrong-type", path, `${label} is ${describe(value)}; it must be an array of vertex indices.`);
    return [];
  }
  const loop: Loop = new Array(value.length);
  for (let i = 0; i < value.length; i++) {
    const index = value[i];
    loop[i] = 0;
    if (typeof index !== "number" || !Number.isFinite(index)) {
      report.add("wrong-type", `${path}[${i}]`, `${label}'s position ${i} is ${describe(index)}; it must be a vertex index.`);
    } else if (!Number.isInteger(index)) {
      report.add("not-integer", `${path}[${i}]`, `${label}'s position ${i} is ${index}; vertex indices are whole numbers.`);
    } else if (index < 0 || index >= vertexCount) {
      report.add(
        "dangling-index",
        `${path}[${i}]`,
        `${label} refers at position ${i} to vertex ${index}, but the level has ${vertexCount} vertices (0..${vertexCount - 1}); point it at an existing vertex.`,
      );
    } else {
      loop[i] = index;
    }
  }
  return loop;
}

function readSectors(items: unknown[], vertexCount: number, report: ProblemReport): Sector[] {
  return readEach(
    items,
    "$.sectors",
    (i) => sectorLabel(items, i),
    report,
    (fields, sectorIndex) => {
      const polygonItems = fields.array("polygons", true) ?? [];
      if (Array.isArray(fields.object.polygons) && polygonItems.length === 0) {
        report.add(
          "empty-sector",
          `${fields.path}.polygons`,
          `${sectorLabel(items, sectorIndex)} has no polygons, so it covers no area; draw an outer loop for it or delete it.`,
        );
      }
      const polygons = readEach(
        polygonItems,
        `${fields.path}.polygons`,
        (p) => `${sectorLabel(items, sectorIndex)}'s polygon ${p}`,
        report,
        (polygonFields): Polygon => {
          const outer = readRequiredLoop(polygonFields, "outer", `${polygonFields.label}'s outer loop`, vertexCount);
          const holeItems = polygonFields.array("holes", true) ?? [];
          const holes = holeItems.map((hole, h) =>
            readLoop(hole, `${polygonFields.path}.holes[${h}]`, `${polygonFields.label}'s hole ${h}`, vertexCount, report),
          );
          return { outer, holes };
        },
      );
      const sector: Sector = {
        polygons,
        floor: fields.coordinate("floor", true),
        ceiling: fields.coordinate("ceiling", true),
        light: fields.integer("light", 0, 255, true),
        floorMaterial: fields.string("floorMaterial", true) ?? "",
        ceilingMaterial: fields.string("ceilingMaterial", true) ?? "",
      };
      const name = fields.string("name", false);
      if (name !== undefined) sector.name = name;
      if (fields.object.tag !== undefined) sector.tag = fields.integer("tag", INT32_MIN, INT32_MAX, false);
      if (fields.object.special !== undefined) sector.special = fields.integer("special", INT32_MIN, INT32_MAX, false);
      return sector;
    },
  );
}

function readThings(items: unknown[], groups: GroupIndex, report: ProblemReport): Thing[] {
  const things = readEach(
    items,
    "$.things",
    (i) => `Thing ${i}`,
    report,
    (fields) => {
      const type = fields.string("type", true) ?? "";
      if (fields.object.type !== undefined && typeof fields.object.type === "string" && type.length === 0) {
        report.add("out-of-range", `${fields.path}.type`, `${fields.label}'s type is empty; use "player-start", "unit", "prop" or "doom:<number>".`);
      }
      const thing: Thing = {
        x: fields.coordinate("x", true),
        y: fields.coordinate("y", true),
        angle: fields.finite("angle", true),
        type,
      };
      if (fields.object.flags !== undefined) thing.flags = fields.integer("flags", 0, UINT32_MAX, false);
      const { unit, order } = readUnitFields(fields, type, groups);
      if (unit) thing.unit = unit;
      if (order) thing.order = order;
      return thing;
    },
  );
  const units = things.reduce((count, thing) => count + (thing.type === "unit" ? 1 : 0), 0);
  if (units > MAX_UNITS) report.add("out-of-range", "$.things", `The level has ${units} units, more than the ${MAX_UNITS} the core holds; remove some.`);
  return things;
}
