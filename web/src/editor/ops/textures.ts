// Texture editing on sides and sectors (Doom Builder's): which side of an edge
// faces a sector, copying and pasting texture properties (a side's textures
// and offsets, a sector's flats), moving a side's offsets (a drag or a nudge
// in 3D), and auto-align: from one wall, the connected walls carrying the
// same texture get x and y offsets that continue it. Each is one operation, so
// one undo step. The offsets follow the renderer's rules (views/3d/sectorMesh.ts):
// a wall seen from its sector shows texture column offsetX at its left end
// (the loop edge's `to`) and offsetX + length at its right end (addQuad), and
// row top - z + offsetY at height z, where top is where Doom's pegging puts the
// texture's row 0 (wallTextureTop, middleTextureSpan).

import { EdgeFlag, edgeKey, type LevelDocument, type Side } from "../../level";
import { allLoopEdges, loopEdgesByPair, workingCopy, type LoopEdgeRef } from "../doc";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { EdgePair } from "../selection";

/** One side of an edge record: the record's pair as stored (or as it will be made) and which side. */
export interface SideRef {
  pair: EdgePair;
  side: "front" | "back";
}

/** What "copy texture properties" keeps: a side's textures and offsets, or flats. */
export type TextureClipboard = { kind: "side"; side: Side } | { kind: "flats"; floorMaterial?: string; ceilingMaterial?: string };

const SIDE_FIELDS = ["upper", "middle", "lower", "offsetX", "offsetY"] as const;

function recordIndex(doc: LevelDocument): Map<number, number> {
  const index = new Map<number, number>();
  doc.edges.forEach((e, i) => index.set(edgeKey(e.a, e.b), i));
  return index;
}

/**
 * The side of the edge from → to that faces the sector on its left (a loop
 * edge of that sector): the back side when the record runs the same way, the
 * front side otherwise; without a record, the front side of a record to be
 * made as to → from (a one-sided wall's side is its front, as Doom needs).
 */
export function sideFacing(doc: LevelDocument, from: number, to: number, index = recordIndex(doc)): SideRef {
  const at = index.get(edgeKey(from, to));
  if (at === undefined) return { pair: [to, from], side: "front" };
  const record = doc.edges[at];
  return record.a === from ? { pair: [record.a, record.b], side: "back" } : { pair: [record.a, record.b], side: "front" };
}

/** The side's fields (undefined when the record or the side does not exist). */
export function sideAt(doc: LevelDocument, ref: SideRef, index = recordIndex(doc)): Side | undefined {
  const at = index.get(edgeKey(ref.pair[0], ref.pair[1]));
  return at === undefined ? undefined : doc.edges[at][ref.side];
}

/** Every side facing a sector on the given edges: one for a wall, two for a portal (in the edges' order, front first). */
export function sidesOfEdges(doc: LevelDocument, edges: readonly EdgePair[]): SideRef[] {
  const index = recordIndex(doc);
  const order = new Map(edges.map(([a, b], i) => [edgeKey(a, b), i]));
  // The record each edge has, or the one the first side found will make: a portal's two sides then share it.
  const pairs = new Map<number, EdgePair>();
  const out: SideRef[] = [];
  const seen = new Set<string>();
  for (const ref of allLoopEdges(doc)) {
    const key = edgeKey(ref.from, ref.to);
    if (!order.has(key)) continue;
    const pair = pairs.get(key) ?? sideFacing(doc, ref.from, ref.to, index).pair;
    pairs.set(key, pair);
    const side: SideRef = { pair, side: pair[0] === ref.from ? "back" : "front" };
    if (seen.has(`${key}:${side.side}`)) continue;
    seen.add(`${key}:${side.side}`);
    out.push(side);
  }
  return out.sort((x, y) => order.get(edgeKey(...x.pair))! - order.get(edgeKey(...y.pair))! || (x.side === "front" ? -1 : 1));
}

/** Changes the given sides in one working copy (records made where missing; a side left empty goes). */
export function changeSides(doc: LevelDocument, refs: readonly SideRef[], change: (side: Side, ref: SideRef) => Side): OpResult {
  return attempt(() => {
    const work = workingCopy(doc);
    const index = recordIndex(work);
    for (const ref of refs) {
      const key = edgeKey(ref.pair[0], ref.pair[1]);
      let at = index.get(key);
      if (at === undefined) {
        at = work.edges.length;
        index.set(key, at);
        work.edges.push({ a: ref.pair[0], b: ref.pair[1], flags: 0, special: 0, tag: 0 });
      }
      const record = { ...work.edges[at] };
      const next: Side = {};
      for (const [field, value] of Object.entries(change({ ...record[ref.side] }, ref)) as [keyof Side, never][]) if (value !== undefined) next[field] = value;
      if (Object.keys(next).length) record[ref.side] = next;
      else delete record[ref.side];
      work.edges[at] = record;
    }
    return success(work);
  });
}

/** A side's texture properties for the clipboard (all five fields; absent ones stay absent). */
export function copySide(side: Side | undefined): TextureClipboard {
  const copy: Side = {};
  for (const field of SIDE_FIELDS) if (side?.[field] !== undefined) (copy as Record<string, unknown>)[field] = side[field];
  return { kind: "side", side: copy };
}

/** Pastes copied texture properties onto sides: the five fields become the copy's (one operation). */
export function pasteOnSides(doc: LevelDocument, refs: readonly SideRef[], clip: TextureClipboard): OpResult {
  if (clip.kind !== "side") return { ok: false, message: "The copied texture properties are a sector's flats; paste them on a floor, a ceiling or sectors." };
  if (refs.length === 0) return { ok: false, message: "Nothing to paste on: select edges, or point at a wall in 3D." };
  return changeSides(doc, refs, () => ({ ...clip.side }));
}

/**
 * Pastes copied flats onto sectors: the copied floor and ceiling (only the
 * one surface when `surface` is given: a floor or ceiling picked in 3D takes
 * the copied flat of the same kind, or the other when only that was copied).
 */
export function pasteOnSectors(doc: LevelDocument, sectors: readonly number[], clip: TextureClipboard, surface?: "floor" | "ceiling"): OpResult {
  if (clip.kind !== "flats") return { ok: false, message: "The copied texture properties are a side's; paste them on walls or edges." };
  if (sectors.length === 0) return { ok: false, message: "Nothing to paste on: select sectors, or point at a floor or ceiling in 3D." };
  const patch: { floorMaterial?: string; ceilingMaterial?: string } = {};
  if (surface === "floor") patch.floorMaterial = clip.floorMaterial ?? clip.ceilingMaterial;
  else if (surface === "ceiling") patch.ceilingMaterial = clip.ceilingMaterial ?? clip.floorMaterial;
  else Object.assign(patch, clip.floorMaterial && { floorMaterial: clip.floorMaterial }, clip.ceilingMaterial && { ceilingMaterial: clip.ceilingMaterial });
  return attempt(() => {
    const work = workingCopy(doc);
    for (const s of new Set(sectors)) {
      if (!work.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
      work.sectors[s] = { ...work.sectors[s], ...patch };
    }
    return success(work);
  });
}

/** Moves a side's offsets by (dx, dy) texels from what `doc` has (a drag previews this from its start). */
export function moveOffsets(doc: LevelDocument, ref: SideRef, dx: number, dy: number): OpResult {
  return changeSides(doc, [ref], (side) => {
    const x = (side.offsetX ?? 0) + Math.round(dx),
      y = (side.offsetY ?? 0) + Math.round(dy);
    return { ...side, offsetX: x === 0 ? undefined : x, offsetY: y === 0 ? undefined : y };
  });
}

/** x modulo a positive width, in 0..width-1. */
function wrap(x: number, width: number): number {
  return ((x % width) + width) % width;
}

function carries(side: Side | undefined, texture: string): boolean {
  const name = texture.toUpperCase();
  return !!side && [side.upper, side.middle, side.lower].some((m) => m?.toUpperCase() === name);
}

/** A wall part that can carry a texture. */
export type WallPart = "upper" | "middle" | "lower";

/** Floor and ceiling heights of a sector, as the pegging rules read them. */
interface Span {
  floor: number;
  ceiling: number;
}

/**
 * The height of a wall part's texture row 0 before its y offset, by Doom's
 * pegging (the renderer's wallTextureTop and middleTextureSpan): a one-sided
 * wall hangs from the ceiling, or lower unpegged stands on the floor; an upper
 * stands on the neighbour's ceiling, or upper unpegged hangs from this one; a
 * lower starts at the neighbour's floor, or lower unpegged at this ceiling; a
 * two-sided middle hangs from the opening's top, or lower unpegged stands on
 * its bottom.
 */
function textureTop(part: WallPart, flags: number, front: Span, back: Span | undefined, height: number): number {
  const lowerUnpegged = (flags & EdgeFlag.LowerUnpegged) !== 0;
  if (!back) return lowerUnpegged ? front.floor + height : front.ceiling;
  if (part === "upper") return (flags & EdgeFlag.UpperUnpegged) !== 0 ? front.ceiling : back.ceiling + height;
  if (part === "lower") return lowerUnpegged ? front.ceiling : back.floor;
  return lowerUnpegged ? Math.max(front.floor, back.floor) + height : Math.min(front.ceiling, back.ceiling);
}

/**
 * Doom Builder's auto-align (Shift+A) from the wall from → to: walking right
 * (the next wall starts where this one ends) and left through the walls
 * carrying `texture` on some part, each gets the x offset that continues the
 * texture, the running length modulo `width` (the texture's width in texels),
 * and, given the texture's `height`, the y offset that puts the same texture
 * row at the same height as on the wall started from, modulo `height`, by
 * each wall's pegging (so the texture lines up across walls of different
 * floors and ceilings, upper and lower parts). `part` is the part of the
 * first wall aligned to (default: the first carrying the texture, upper,
 * middle, lower); on the others, the part carrying it (the same kind first).
 * The wall started from keeps its offsets. `aligned` counts the walls changed.
 */
export function autoAlign(
  doc: LevelDocument,
  from: number,
  to: number,
  texture: string,
  width: number,
  height?: number,
  part?: WallPart,
): OpResult & { aligned?: number } {
  if (!(width > 0)) return { ok: false, message: `Auto-align needs the width of ${texture}: its WAD is not loaded.` };
  const index = recordIndex(doc);
  const walls = allLoopEdges(doc);
  const start = walls.find((w) => w.from === from && w.to === to);
  if (!start) return { ok: false, message: `Vertices ${from} and ${to} are not joined by a wall of any sector.` };
  const sideOf = (w: LoopEdgeRef) => sideFacing(doc, w.from, w.to, index);
  const length = (w: LoopEdgeRef) => Math.hypot(doc.vertices[w.to].x - doc.vertices[w.from].x, doc.vertices[w.to].y - doc.vertices[w.from].y);
  const keyOf = (ref: SideRef) => `${edgeKey(ref.pair[0], ref.pair[1])}:${ref.side}`;
  const startRef = sideOf(start);
  const visited = new Set([keyOf(startRef)]);
  const offsets = new Map<string, { ref: SideRef; wall: LoopEdgeRef; x: number }>();
  const byLeftEnd = new Map<number, LoopEdgeRef[]>(),
    byRightEnd = new Map<number, LoopEdgeRef[]>();
  for (const w of walls) {
    if (!carries(sideAt(doc, sideOf(w), index), texture)) continue;
    (byLeftEnd.get(w.to) ?? byLeftEnd.set(w.to, []).get(w.to)!).push(w);
    (byRightEnd.get(w.from) ?? byRightEnd.set(w.from, []).get(w.from)!).push(w);
  }
  const next = (candidates: LoopEdgeRef[] | undefined, sector: number) => {
    const open = (candidates ?? []).filter((w) => !visited.has(keyOf(sideOf(w))));
    return open.find((w) => w.sector === sector) ?? open[0];
  };
  const startX = sideAt(doc, startRef, index)?.offsetX ?? 0;
  // Right: a wall whose left end is this one's right end starts at this one's end column.
  for (let wall = start, x = startX; ;) {
    const following = next(byLeftEnd.get(wall.from), wall.sector);
    if (!following) break;
    x += length(wall);
    const ref = sideOf(following);
    visited.add(keyOf(ref));
    offsets.set(keyOf(ref), { ref, wall: following, x });
    wall = following;
  }
  // Left: a wall whose right end is this one's left end ends at this one's start column.
  for (let wall = start, x = startX; ;) {
    const preceding = next(byRightEnd.get(wall.to), wall.sector);
    if (!preceding) break;
    x -= length(preceding);
    const ref = sideOf(preceding);
    visited.add(keyOf(ref));
    offsets.set(keyOf(ref), { ref, wall: preceding, x });
    wall = preceding;
  }
  if (offsets.size === 0) return { ok: false, message: `No wall next to this one carries ${texture}; nothing to align.` };
  // y: the height of row 0 (top + offsetY) is the start's on every wall, modulo the texture's height.
  const rowZero = height && height > 0 ? rowZeroOf(doc, index, texture, height) : undefined;
  const startRow = rowZero?.(start, part);
  const result = changeSides(
    doc,
    [...offsets.values()].map((o) => o.ref),
    (side, ref) => {
      const { wall, x } = offsets.get(keyOf(ref))!;
      const next: Side = { ...side, offsetX: wrap(Math.round(x), width) || undefined };
      if (rowZero && startRow !== undefined && height) {
        const top = rowZero(wall, part, 0);
        if (top !== undefined) next.offsetY = wrap(Math.round(startRow - top), height) || undefined;
      }
      return next;
    },
  );
  return result.ok ? { ...result, aligned: offsets.size } : result;
}

/**
 * For a wall, the height of its texture's row 0 after its y offset (`offsetY`
 * given: that one instead of its own), on the part carrying `texture` (`prefer`
 * first); undefined when no part carries it.
 */
function rowZeroOf(
  doc: LevelDocument,
  index: Map<number, number>,
  texture: string,
  height: number,
): (wall: LoopEdgeRef, prefer?: WallPart, offsetY?: number) => number | undefined {
  const pairs = loopEdgesByPair(doc);
  const name = texture.toUpperCase();
  return (wall, prefer, offsetY) => {
    const at = index.get(edgeKey(wall.from, wall.to));
    const record = at === undefined ? undefined : doc.edges[at];
    const side = sideAt(doc, sideFacing(doc, wall.from, wall.to, index), index);
    const parts = (["upper", "middle", "lower"] as const).filter((p) => side?.[p]?.toUpperCase() === name);
    const chosen = prefer && parts.includes(prefer) ? prefer : parts[0];
    if (!chosen) return undefined;
    const other = pairs.get(edgeKey(wall.from, wall.to))?.find((r) => r.sector !== wall.sector && r.from === wall.to && r.to === wall.from);
    const front = doc.sectors[wall.sector];
    const back = other ? doc.sectors[other.sector] : undefined;
    return textureTop(chosen, record?.flags ?? 0, front, back, height) + (offsetY ?? side?.offsetY ?? 0);
  };
}
