// Properties of several selected sectors, edges or things at once: a partial
// record is applied to each (only the keys it has). Geometry is untouched.

import { edgeKey, type Edge, type LevelDocument, type Sector, type Side, type Thing } from "../../level";
import { loopEdgesByPair, workingCopy } from "../doc";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { EdgePair } from "../selection";

export type SectorPatch = Partial<Omit<Sector, "polygons">>;
export type EdgePatch = Partial<Omit<Edge, "a" | "b">>;
export type ThingPatch = Partial<Thing>;

/** Keys whose value is `undefined` in the patch are removed from the record (e.g. clearing a name). */
function patched<T extends object>(record: T, patch: object): T {
  const next = { ...record, ...patch } as Record<string, unknown>;
  for (const [key, value] of Object.entries(patch)) if (value === undefined) delete next[key];
  return next as T;
}

export function setSectorProperties(doc: LevelDocument, sectors: readonly number[], patch: SectorPatch): OpResult {
  return attempt(() => {
    if ("polygons" in patch) throw new Refusal("Sector geometry changes through the geometry operations, not properties.");
    const work = workingCopy(doc);
    for (const s of new Set(sectors)) {
      if (!work.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
      work.sectors[s] = patched(work.sectors[s], patch);
    }
    return success(work);
  });
}

/**
 * Applies `patch` to the records of the given edges, creating a record (with
 * default properties, directed as given) for an edge that has none.
 */
export function setEdgeProperties(doc: LevelDocument, edges: readonly EdgePair[], patch: EdgePatch): OpResult {
  return attempt(() => update(doc, edges, (edge) => patched(edge, patch)));
}

/**
 * Sets one field of one side (a texture, or an offset) on every given edge,
 * keeping the side's other fields: `undefined` clears the field, and a side
 * left with no field goes.
 */
export function setEdgeSideField(
  doc: LevelDocument,
  edges: readonly EdgePair[],
  side: "front" | "back",
  field: keyof Side,
  value: string | number | undefined,
): OpResult {
  return attempt(() =>
    update(doc, edges, (edge) => {
      const next: Record<string, unknown> = { ...edge[side] };
      if (value === undefined) delete next[field];
      else next[field] = value;
      return patched(edge, { [side]: Object.keys(next).length ? (next as Side) : undefined });
    }),
  );
}

/** Sets (`on`) or clears one flag bit on every given edge, leaving their other flags alone. */
export function setEdgeFlag(doc: LevelDocument, edges: readonly EdgePair[], flag: number, on: boolean): OpResult {
  return attempt(() => update(doc, edges, (edge) => ({ ...edge, flags: on ? edge.flags | flag : edge.flags & ~flag })));
}

function update(doc: LevelDocument, edges: readonly EdgePair[], change: (edge: Edge) => Edge): OpResult {
  const pairs = loopEdgesByPair(doc);
  const work = workingCopy(doc);
  const index = new Map<number, number>();
  work.edges.forEach((e, i) => index.set(edgeKey(e.a, e.b), i));
  for (const [a, b] of edges) {
    const key = edgeKey(a, b);
    if (!pairs.has(key)) throw new Refusal(`Vertices ${a} and ${b} are not joined by an edge of any sector.`);
    const at = index.get(key);
    if (at === undefined) {
      index.set(key, work.edges.length);
      work.edges.push(change({ a, b, flags: 0, special: 0, tag: 0 }));
    } else {
      work.edges[at] = change(work.edges[at]);
    }
  }
  return success(work);
}

export function setThingProperties(doc: LevelDocument, things: readonly number[], patch: ThingPatch): OpResult {
  return attempt(() => {
    const work = workingCopy(doc);
    for (const t of new Set(things)) {
      if (!work.things[t]) throw new Refusal(`There is no thing ${t}.`);
      work.things[t] = patched(work.things[t], patch);
    }
    return success(work);
  });
}

/**
 * Sets (`on`) or clears one Doom flag bit on every given thing, leaving its
 * other flags alone; a thing with no flags counts as on every skill (7), as
 * the WAD export writes it.
 */
export function setThingFlag(doc: LevelDocument, things: readonly number[], flag: number, on: boolean): OpResult {
  return attempt(() => {
    const work = workingCopy(doc);
    for (const t of new Set(things)) {
      const thing = work.things[t];
      if (!thing) throw new Refusal(`There is no thing ${t}.`);
      const flags = thing.flags ?? 7;
      work.things[t] = { ...thing, flags: on ? flags | flag : flags & ~flag };
    }
    return success(work);
  });
}

/** Renames the level (the document's `name`, shown in titles and used for the saved file's name); surrounding spaces are dropped. */
export function setLevelName(doc: LevelDocument, name: string): OpResult {
  const trimmed = name.trim();
  if (!trimmed) return { ok: false, message: "A level needs a name; type one (it also names the saved file)." };
  return success({ ...doc, name: trimmed });
}

export function addThing(doc: LevelDocument, thing: Thing): OpResult {
  if (!Number.isInteger(thing.x) || !Number.isInteger(thing.y)) return { ok: false, message: "A thing's position must be in whole map units; snap it first." };
  return success({ ...doc, things: [...doc.things, { ...thing }] }, { things: [doc.things.length] });
}
