// Copy, cut, paste and duplicate through a plain-JSON clipboard format, so a
// selection travels between tabs (or editors) as text. The clipboard holds
// the selected sectors (re-indexed over their own vertices), the edge records
// on their loops, and the selected things, with positions relative to the
// selection's lower-left corner (units' order points too), and the unit
// groups the copied units join.

import {
  LEVEL_FORMAT,
  LEVEL_VERSION,
  edgeKey,
  loopArea2,
  validateLevel,
  vertexBounds,
  type Edge,
  type GroupId,
  type LevelDocument,
  type Sector,
  type Thing,
  type UnitGroup,
  type Vertex,
} from "../../level";
import { mapSectorLoops, polygonLoops, vertexAt, workingCopy, type Point } from "../doc";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { Selection } from "../selection";
import { carveOrAdd } from "./draw";
import { deleteSectors, deleteThings } from "./delete";
import { checkNoTouching } from "./move";
import { checkSimple, cleanPoints, insertCrossings, joinPath } from "./path";
import { mapOrder } from "./transform";

export const CLIPBOARD_FORMAT = "wrightwood-clipboard";

export interface ClipboardData {
  format: typeof CLIPBOARD_FORMAT;
  version: 1;
  vertices: Vertex[];
  edges: Edge[];
  sectors: Sector[];
  things: Thing[];
  /** The unit groups the copied units join (absent when none). */
  groups?: UnitGroup[];
}

/** The selection's sectors and things as clipboard JSON text (vertices and edges select their sectors' geometry only through sectors). */
export function copySelection(doc: LevelDocument, selection: Pick<Selection, "sectors" | "things">): string {
  const remap = new Map<number, number>();
  const vertices: Vertex[] = [];
  const sectors = [...new Set(selection.sectors)]
    .sort((a, b) => a - b)
    .map((s) =>
      mapSectorLoops(doc.sectors[s], (loop) =>
        loop.map((v) => {
          let index = remap.get(v);
          if (index === undefined) {
            index = vertices.length;
            remap.set(v, index);
            vertices.push(doc.vertices[v]);
          }
          return index;
        }),
      ),
    );
  const pairs = new Set<number>();
  for (const sector of sectors)
    for (const polygon of sector.polygons) for (const loop of polygonLoops(polygon)) loop.forEach((v, k) => pairs.add(edgeKey(v, loop[(k + 1) % loop.length])));
  const edges: Edge[] = [];
  for (const edge of doc.edges) {
    const a = remap.get(edge.a),
      b = remap.get(edge.b);
    if (a !== undefined && b !== undefined && pairs.has(edgeKey(a, b))) edges.push({ ...edge, a, b });
  }
  const things = [...new Set(selection.things)].sort((a, b) => a - b).map((t) => doc.things[t]);
  const box = vertexBounds([...vertices, ...things]);
  const ox = Number.isFinite(box.minX) ? box.minX : 0,
    oy = Number.isFinite(box.minY) ? box.minY : 0;
  const joined = new Set(things.flatMap((t) => (t.unit?.group !== undefined ? [groupKey(t.unit.group)] : [])));
  const groups = (doc.groups ?? []).filter((g) => joined.has(groupKey(g.id)));
  const data: ClipboardData = {
    format: CLIPBOARD_FORMAT,
    version: 1,
    vertices: vertices.map((v) => ({ x: v.x - ox, y: v.y - oy })),
    edges,
    sectors,
    things: things.map((t) => shiftThing(t, -ox, -oy)),
    ...(groups.length
      ? { groups: groups.map((g) => (g.order ? { ...g, order: mapOrder(g.order, (p) => ({ x: p.x - ox, y: p.y - oy })) as UnitGroup["order"] } : g)) }
      : {}),
  };
  return JSON.stringify(data);
}

/** Reads clipboard text, validating it as untrusted input. */
export function readClipboard(text: string): ClipboardData {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    throw new Refusal("The clipboard does not hold Wrightwood geometry (it is not JSON); copy sectors or things in the editor first.");
  }
  const data = json as Partial<ClipboardData> | null;
  if (!data || typeof data !== "object" || data.format !== CLIPBOARD_FORMAT)
    throw new Refusal(`The clipboard does not hold Wrightwood geometry (no "format": "${CLIPBOARD_FORMAT}").`);
  if (data.version !== 1)
    throw new Refusal(`The clipboard holds version ${String(data.version)} geometry; this editor reads version 1. Update the editor that pasted it.`);
  const level = {
    format: LEVEL_FORMAT,
    version: LEVEL_VERSION,
    name: "clipboard",
    vertices: data.vertices,
    edges: data.edges,
    sectors: data.sectors,
    things: data.things,
    ...(data.groups ? { groups: data.groups } : {}),
    scripts: [],
    moves: [],
  };
  const { document, problems } = validateLevel(level);
  if (!document) throw new Refusal(`The clipboard geometry is broken: ${problems.find((p) => p.severity === "error")?.message ?? "unknown problem"}`);
  return {
    format: CLIPBOARD_FORMAT,
    version: 1,
    vertices: document.vertices,
    edges: document.edges,
    sectors: document.sectors,
    things: document.things,
    ...(document.groups?.length ? { groups: document.groups } : {}),
  };
}

/**
 * Pastes clipboard text with its lower-left corner at `at`. A single simple
 * sector goes in as if drawn (joining, carving holes, splitting what it
 * touches); other geometry is added as is, sharing vertices with existing
 * ones at the same places (so coinciding edges become portals). Selects what
 * was pasted.
 */
export function paste(doc: LevelDocument, text: string, at: Point): OpResult {
  return attempt(() => {
    const data = readClipboard(text);
    if (!Number.isInteger(at.x) || !Number.isInteger(at.y)) throw new Refusal("Paste at a whole map unit position; snap it first.");
    const moved = data.vertices.map((v) => ({ x: v.x + at.x, y: v.y + at.y }));
    const things = data.things.map((t) => shiftThing(t, at.x, at.y));
    let work = workingCopy(doc);
    const firstSector = work.sectors.length;
    const single = data.sectors.length === 1 && data.sectors[0].polygons.length === 1 && data.sectors[0].polygons[0].holes.length === 0;
    if (single) {
      const { polygons, ...properties } = data.sectors[0];
      const result = drawOnto(
        work,
        polygons[0].outer.map((v) => moved[v]),
        properties,
      );
      if (!result.ok) throw new Refusal(result.message);
      work = result.doc;
    } else if (data.sectors.length) {
      const index = moved.map((p) => {
        const existing = vertexAt(work, p.x, p.y);
        if (existing >= 0) return existing;
        work.vertices.push(p);
        return work.vertices.length - 1;
      });
      const records = new Set(work.edges.map((e) => edgeKey(e.a, e.b)));
      for (const edge of data.edges) {
        const a = index[edge.a],
          b = index[edge.b];
        if (!records.has(edgeKey(a, b))) work.edges.push({ ...edge, a, b });
      }
      for (const sector of data.sectors) work.sectors.push(mapSectorLoops(sector, (loop) => loop.map((v) => index[v])));
      checkNoTouching(work, new Set(index));
    }
    const firstThing = work.things.length;
    work.things.push(...things);
    // Groups the pasted units join: ones the document lacks come along; an existing group with the same id is joined.
    const have = new Set((work.groups ?? []).map((g) => groupKey(g.id)));
    const missing = (data.groups ?? []).filter((g) => !have.has(groupKey(g.id)));
    if (missing.length)
      work.groups = [
        ...(work.groups ?? []),
        ...missing.map((g) => (g.order ? { ...g, order: mapOrder(g.order, (p) => ({ x: p.x + at.x, y: p.y + at.y })) as UnitGroup["order"] } : g)),
      ];
    return success(work, {
      sectors: Array.from({ length: work.sectors.length - firstSector }, (_, i) => firstSector + i),
      things: things.map((_, i) => firstThing + i),
    });
  });
}

/** A group id as a map key (1 and "1" are different ids). */
function groupKey(id: GroupId): string {
  return typeof id === "number" ? `n${id}` : `s${id}`;
}

/** A thing moved by (dx, dy), its unit's order points with it. */
function shiftThing(thing: Thing, dx: number, dy: number): Thing {
  const moved: Thing = { ...thing, x: thing.x + dx, y: thing.y + dy };
  if (thing.order) moved.order = mapOrder(thing.order, (p) => ({ x: p.x + dx, y: p.y + dy }));
  return moved;
}

/** Adds a pasted outline as drawing would, on the working copy. */
function drawOnto(work: LevelDocument, points: Point[], properties: Omit<Sector, "polygons">): OpResult {
  let outline = cleanPoints(points, true);
  checkSimple(outline, true);
  if (
    loopArea2(
      outline,
      outline.map((_, i) => i),
    ) < 0
  )
    outline = outline.reverse();
  return carveOrAdd(work, joinPath(work, insertCrossings(work, outline, true), true), properties);
}

/** Copies the selection and deletes it: the text for the clipboard and the op result. */
export function cutSelection(doc: LevelDocument, selection: Pick<Selection, "sectors" | "things">): { text: string; result: OpResult } {
  const text = copySelection(doc, selection);
  const afterThings = deleteThings(doc, selection.things);
  const result = afterThings.ok ? deleteSectors(afterThings.doc, selection.sectors) : afterThings;
  return { text, result };
}

/** Pastes a copy of the selection offset by (dx, dy) from where it is. */
export function duplicateSelection(doc: LevelDocument, selection: Pick<Selection, "sectors" | "things">, dx: number, dy: number): OpResult {
  const text = copySelection(doc, selection);
  const data = JSON.parse(text) as ClipboardData;
  if (!data.vertices.length && !data.things.length) return { ok: false, message: "Nothing is selected to duplicate; select sectors or things." };
  const points: Point[] = [
    ...selection.sectors.flatMap((s) => doc.sectors[s].polygons.flatMap((p) => p.outer.map((v) => doc.vertices[v]))),
    ...selection.things.map((t) => doc.things[t]),
  ];
  const box = vertexBounds(points);
  return paste(doc, text, { x: box.minX + dx, y: box.minY + dy });
}
