// Drawing sectors: a clicked outline (any winding, concave allowed) joins the
// existing geometry. Outside every sector it becomes a new sector, sharing
// (as portals) the edges it draws along; inside one sector it is carved out
// of it: a hole with the new sector filling it when it floats free (a pillar,
// a platform), or a split when it touches the sector's walls.

import { edgeKey, loopArea2, pointInLoop, type LevelDocument, type Loop, type Polygon, type Sector } from "../../level";
import { DEFAULT_SECTOR, loopEdgesByPair, place, sectorProperties, usedVertices, workingCopy, type Point } from "../doc";
import { assemblePolygons, polygonHalfEdges, traceFaces, type HalfEdge } from "../faces";
import { attempt, Refusal, success, type OpResult } from "../result";
import { checkPoints, checkSimple, cleanPoints, joinPath, polygonContaining } from "./path";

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
    const loop = joinPath(work, outline, true);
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
    return { ok: false, message: `A circle of radius ${radius} is too small for ${segments} segments on whole map units; use fewer segments or a larger radius.` };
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
  return loopArea2(points, points.map((_, i) => i));
}

/**
 * Adds the counter-clockwise vertex loop `loop` (already joined into `work`)
 * as a sector: free-standing, or carved out of the one sector polygon it lies in.
 */
export function carveOrAdd(work: LevelDocument, loop: Loop, properties?: Partial<SectorProperties>): OpResult {
  const pairs = loopEdgesByPair(work);
  const hosts = new Map<string, { sector: number; polygon: number }>();
  let outside: Point | undefined;
  const cuts: HalfEdge[] = [];
  const n = loop.length;
  for (let k = 0; k < n; k++) {
    const u = loop[k], v = loop[(k + 1) % n];
    const users = pairs.get(edgeKey(u, v));
    if (users) {
      for (const user of users) {
        if (user.from === u) hosts.set(`${user.sector}:${user.polygon}`, { sector: user.sector, polygon: user.polygon });
      }
      continue;
    }
    cuts.push([u, v], [v, u]);
    const a = work.vertices[u], b = work.vertices[v];
    const mx = (a.x + b.x) / 2, my = (a.y + b.y) / 2;
    const host = polygonContaining(work, mx, my);
    if (host) hosts.set(`${host.sector}:${host.polygon}`, host);
    else outside ??= { x: Math.round(mx), y: Math.round(my) };
  }
  const list = [...hosts.values()];
  if (list.length === 0) {
    const used = usedVertices(work);
    const enclosed = work.vertices.findIndex((p, i) => used[i] && !loop.includes(i) && pointInLoop(p.x, p.y, work.vertices, loop) === "inside");
    if (enclosed >= 0) {
      throw new Refusal(
        `The new sector would enclose existing geometry (vertex ${enclosed} at ${place(work.vertices[enclosed])}); ` +
          `draw around the outside of existing sectors by following their edges, or draw inside a sector to carve it.`,
      );
    }
    work.sectors.push({ ...DEFAULT_SECTOR, ...properties, polygons: [{ outer: loop, holes: [] }] });
    return success(work, { sectors: [work.sectors.length - 1] });
  }
  const sectors = [...new Set(list.map((h) => h.sector))];
  if (list.length > 1 || outside) {
    const names = sectors.length === 1 ? `sector ${sectors[0]}` : `sectors ${sectors.join(", ")}`;
    throw new Refusal(
      outside
        ? `The new sector lies partly inside ${names} and partly outside (near ${place(outside)}); draw it entirely inside one sector or entirely outside.`
        : `The new sector would overlap ${names}; draw it inside one sector, or split the sectors with lines instead.`,
    );
  }
  const { sector: s, polygon: p } = list[0];
  const host = work.sectors[s];
  const pieces = assemblePolygons(work.vertices, traceFaces(work.vertices, [...polygonHalfEdges(host.polygons[p]), ...cuts]));
  const loopPairs = new Set(loop.map((v, k) => edgeKey(v, loop[(k + 1) % n])));
  const inside: Polygon[] = [], rest: Polygon[] = [];
  for (const piece of pieces) (pieceInsideLoop(work, piece, loop, loopPairs) ? inside : rest).push(piece);
  if (rest.length === 0) throw new Refusal(`Sector ${s} already has exactly this outline; select it and change its properties instead.`);
  const polygons = host.polygons.slice();
  polygons.splice(p, 1, ...rest);
  work.sectors[s] = { ...host, polygons };
  work.sectors.push({ ...sectorProperties(host), ...properties, polygons: inside });
  return success(work, { sectors: [work.sectors.length - 1] });
}

/** Whether a traced piece lies inside the drawn loop (its edges off the loop decide). */
function pieceInsideLoop(work: LevelDocument, piece: Polygon, loop: Loop, loopPairs: Set<number>): boolean {
  const outer = piece.outer;
  for (let k = 0; k < outer.length; k++) {
    const u = outer[k], v = outer[(k + 1) % outer.length];
    if (loopPairs.has(edgeKey(u, v))) continue;
    const a = work.vertices[u], b = work.vertices[v];
    return pointInLoop((a.x + b.x) / 2, (a.y + b.y) / 2, work.vertices, loop) === "inside";
  }
  return true;
}
