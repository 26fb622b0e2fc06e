// Drawing sectors: a clicked outline (any winding, concave allowed) joins the
// existing geometry, getting vertices where it crosses existing edges. Its
// part outside every sector becomes a new sector, sharing (as portals) the
// edges it draws along and holding the sectors it encloses as islands; its
// part inside each sector is carved out of that sector: a hole with the new
// sector filling it when it floats free (a pillar, a platform), or a split
// when it touches the sector's walls.

import { edgeKey, loopArea2, loopBounds, pointInLoop, sectorLabel, type LevelDocument, type Loop, type Polygon, type Sector } from "../../level";
import { DEFAULT_SECTOR, loopEdgesByPair, sectorProperties, workingCopy, type LoopEdgeRef, type Point } from "../doc";
import { assemblePolygons, polygonHalfEdges, sameCycle, traceFaces, type HalfEdge } from "../faces";
import { attempt, Refusal, success, type OpResult } from "../result";
import { checkPoints, checkSimple, cleanPoints, insertCrossings, joinPath, polygonContaining } from "./path";

export type SectorProperties = Omit<Sector, "polygons">;

/**
 * Draws a sector through `points` (closed implicitly; a repeat of the first
 * point at the end is ignored). `properties` default to those of the sector it
 * is drawn inside, else to DEFAULT_SECTOR. Selects the new sector.
 */
export function drawSector(doc: LevelDocument, points: readonly Point[], properties?: Partial<SectorProperties>): OpResult {
  return attempt(() => {
    let outline = cleanPoints(points, true);
    if (outline.length < 3) throw new Refusal("A sector needs at least 3 distinct points; keep clicking, then close on the first point.");
    checkPoints(outline);
    checkSimple(outline, true);
    const area = signedArea(outline);
    if (area === 0) throw new Refusal("The drawn points are all on one line, so they enclose no floor; draw an outline with some area.");
    if (area < 0) outline = outline.reverse();
    const work = workingCopy(doc);
    const loop = joinPath(work, insertCrossings(work, outline, true), true);
    return carveOrAdd(work, loop, properties);
  });
}

/** An axis-aligned rectangle between two corners. */
export function drawRectangle(doc: LevelDocument, corner: Point, opposite: Point, properties?: Partial<SectorProperties>): OpResult {
  if (corner.x === opposite.x || corner.y === opposite.y) return { ok: false, message: "The rectangle has no width or no height; drag out a larger one." };
  return drawSector(doc, rectanglePoints(corner, opposite), properties);
}

export function rectanglePoints(corner: Point, opposite: Point): Point[] {
  return [
    { x: corner.x, y: corner.y },
    { x: opposite.x, y: corner.y },
    { x: opposite.x, y: opposite.y },
    { x: corner.x, y: opposite.y },
  ];
}

/** A regular polygon of `segments` sides inscribed in the circle, corners rounded to map units. */
export function drawCircle(doc: LevelDocument, center: Point, radius: number, segments = 16, properties?: Partial<SectorProperties>): OpResult {
  if (!(radius > 0) || segments < 3) return { ok: false, message: "A circle needs a radius above 0 and at least 3 segments." };
  const points = circlePoints(center, radius, segments);
  if (cleanPoints(points, true).length !== points.length) {
    return {
      ok: false,
      message: `A circle of radius ${radius} is too small for ${segments} segments on whole map units; use fewer segments or a larger radius.`,
    };
  }
  return drawSector(doc, points, properties);
}

export function circlePoints(center: Point, radius: number, segments: number): Point[] {
  const points: Point[] = [];
  for (let k = 0; k < segments; k++) {
    const angle = (2 * Math.PI * k) / segments;
    points.push({ x: Math.round(center.x + radius * Math.cos(angle)), y: Math.round(center.y + radius * Math.sin(angle)) });
  }
  return points;
}

function signedArea(points: readonly Point[]): number {
  return loopArea2(
    points,
    points.map((_, i) => i),
  );
}

/**
 * Adds the counter-clockwise vertex loop `loop` (already joined into `work`,
 * crossings split) as sectors, the way Build and Doom Builder draw:
 * - the part inside each existing sector polygon it runs through is carved
 *   out of it as a new sector with that sector's properties (a pillar when it
 *   floats free, a split when it meets the walls);
 * - the part outside every sector becomes one new sector, with the sectors it
 *   encloses as islands (their outer boundaries become its holes) and every
 *   edge it shares with a sector a portal.
 * Only void reached from the drawn edges is filled: a void hole inside an
 * enclosed sector stays void. Selects the new sectors.
 */
export function carveOrAdd(work: LevelDocument, loop: Loop, properties?: Partial<SectorProperties>): OpResult {
  const pairs = loopEdgesByPair(work);
  const cuts = new Map<string, { sector: number; polygon: number; halfEdges: HalfEdge[] }>();
  const voidEdges: HalfEdge[] = [];
  const followed = new Set<number>();
  const n = loop.length;
  for (let k = 0; k < n; k++) {
    const u = loop[k],
      v = loop[(k + 1) % n];
    const users = pairs.get(edgeKey(u, v));
    if (users) {
      // A sector walking u→v lies inside the loop along it; one walking v→u only is outside, so the new floor meets it there (a portal).
      const inside = users.find((user) => user.from === u);
      if (inside) followed.add(inside.sector);
      else voidEdges.push([u, v]);
      continue;
    }
    const a = work.vertices[u],
      b = work.vertices[v];
    const host = polygonContaining(work, (a.x + b.x) / 2, (a.y + b.y) / 2);
    if (!host) {
      voidEdges.push([u, v]);
      continue;
    }
    const key = `${host.sector}:${host.polygon}`;
    let group = cuts.get(key);
    if (!group) cuts.set(key, (group = { ...host, halfEdges: [] }));
    group.halfEdges.push([u, v], [v, u]);
  }
  const loopPairs = new Set(loop.map((v, k) => edgeKey(v, loop[(k + 1) % n])));
  const voidPolygons = voidEdges.length ? fillVoid(work, loop, loopPairs, pairs, voidEdges) : [];
  if (!cuts.size && !voidPolygons.length) {
    const only = followed.size === 1 ? [...followed][0] : -1;
    throw new Refusal(
      only >= 0 && work.sectors[only].polygons.some((polygon) => sameCycle(polygon.outer, loop))
        ? `${sectorLabel(work.sectors, only)} already has exactly this outline; select it and change its properties instead.`
        : "The outline runs only along existing sectors' edges and encloses no new floor; select those sectors instead.",
    );
  }
  // Carve each host polygon: its pieces inside the loop go to a new sector per host sector.
  const carved = new Map<number, Polygon[]>();
  const replaced = new Map<string, Polygon[]>();
  for (const group of cuts.values()) {
    const host = work.sectors[group.sector];
    const pieces = assemblePolygons(work.vertices, traceFaces(work.vertices, [...polygonHalfEdges(host.polygons[group.polygon]), ...group.halfEdges]));
    const inside: Polygon[] = [],
      rest: Polygon[] = [];
    for (const piece of pieces) (pieceInsideLoop(work, piece, loop, loopPairs) ? inside : rest).push(piece);
    if (rest.length === 0)
      throw new Refusal(
        `The outline covers all of ${sectorLabel(work.sectors, group.sector, false)}'s polygon ${group.polygon} yet cuts through it; draw it again without lines inside that sector.`,
      );
    replaced.set(`${group.sector}:${group.polygon}`, rest);
    carved.set(group.sector, [...(carved.get(group.sector) ?? []), ...inside]);
  }
  const created: number[] = [];
  const hostSectors = [...carved.keys()].sort((p, q) => p - q);
  const originals = work.sectors.slice();
  for (const s of hostSectors) {
    const host = originals[s];
    work.sectors[s] = { ...host, polygons: host.polygons.flatMap((polygon, p) => replaced.get(`${s}:${p}`) ?? [polygon]) };
    created.push(work.sectors.length);
    work.sectors.push({ ...sectorProperties(host), ...properties, polygons: carved.get(s)! });
  }
  if (voidPolygons.length) {
    created.push(work.sectors.length);
    work.sectors.push({ ...DEFAULT_SECTOR, ...properties, polygons: voidPolygons });
  }
  return success(work, { sectors: created });
}

/**
 * The polygons of the void inside the loop that the drawn edges reach: traced
 * from the loop's edges over empty space (`voidEdges`) and, reversed, every
 * wall (a loop edge with floor on one side only) strictly inside the loop.
 */
function fillVoid(work: LevelDocument, loop: Loop, loopPairs: Set<number>, pairs: Map<number, LoopEdgeRef[]>, voidEdges: HalfEdge[]): Polygon[] {
  const halfEdges: HalfEdge[] = voidEdges.slice();
  const box = loopBounds(work.vertices, loop);
  for (const [key, users] of pairs) {
    if (loopPairs.has(key)) continue;
    for (const user of users) {
      if (users.some((other) => other.from === user.to && other.to === user.from)) continue; // a portal: floor on both sides
      const a = work.vertices[user.from],
        b = work.vertices[user.to];
      const mx = (a.x + b.x) / 2,
        my = (a.y + b.y) / 2;
      if (mx <= box.minX || mx >= box.maxX || my <= box.minY || my >= box.maxY) continue;
      if (pointInLoop(mx, my, work.vertices, loop) === "inside") halfEdges.push([user.to, user.from]);
    }
  }
  const drawn = new Set(voidEdges.map(([u, v]) => `${u}>${v}`));
  const polygons = assemblePolygons(work.vertices, traceFaces(work.vertices, halfEdges));
  return polygons.filter((polygon) => polygon.outer.some((v, k) => drawn.has(`${v}>${polygon.outer[(k + 1) % polygon.outer.length]}`)));
}

/** Whether a traced piece lies inside the drawn loop (its edges off the loop decide). */
function pieceInsideLoop(work: LevelDocument, piece: Polygon, loop: Loop, loopPairs: Set<number>): boolean {
  const outer = piece.outer;
  for (let k = 0; k < outer.length; k++) {
    const u = outer[k],
      v = outer[(k + 1) % outer.length];
    if (loopPairs.has(edgeKey(u, v))) continue;
    const a = work.vertices[u],
      b = work.vertices[v];
    return pointInLoop((a.x + b.x) / 2, (a.y + b.y) / 2, work.vertices, loop) === "inside";
  }
  return true;
}
