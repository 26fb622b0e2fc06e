// Splitting: an edge at a point (inserting a vertex), and sectors along a
// drawn line that runs from boundary to boundary.

import { edgeKey, loopArea2, pointOnSegment, sectorLabel, type LevelDocument, type Polygon } from "../../level";
import { compact, loopEdgesByPair, place, sectorProperties, vertexAt, workingCopy, splitEdgeAt, type Point } from "../doc";
import { assemblePolygons, polygonHalfEdges, traceFaces, type HalfEdge } from "../faces";
import { attempt, Refusal, success, type OpResult } from "../result";
import { checkPoints, checkSimple, cleanPoints, joinPath, polygonContaining, insertCrossings } from "./path";

/**
 * Inserts a vertex at `point` on the edge a–b, in every loop that uses it
 * (both sides of a portal), splitting its edge record. The point must lie on
 * the segment (use `nearestPointOnSegment` and round first when it does not).
 */
export function splitEdge(doc: LevelDocument, a: number, b: number, point: Point): OpResult {
  return attempt(() => {
    checkPoints([point]);
    const pa = doc.vertices[a],
      pb = doc.vertices[b];
    if (!pa || !pb) throw new Refusal(`There is no edge between vertices ${a} and ${b}.`);
    if (!loopEdgesByPair(doc).has(edgeKey(a, b))) throw new Refusal(`Vertices ${a} and ${b} are not joined by an edge of any sector.`);
    if (!pointOnSegment(pa.x, pa.y, pb.x, pb.y, point.x, point.y)) {
      throw new Refusal(
        `The point ${place(point)} is not on the edge ${place(pa)}–${place(pb)}; on whole map units, only some points of a slanted edge lie exactly on it.`,
      );
    }
    if ((point.x === pa.x && point.y === pa.y) || (point.x === pb.x && point.y === pb.y))
      throw new Refusal("The point is an end of the edge already; split at a point between its ends.");
    if (vertexAt(doc, point.x, point.y) >= 0) throw new Refusal(`A vertex already exists at ${place(point)}.`);
    const work = workingCopy(doc);
    const v = work.vertices.length;
    work.vertices.push({ x: point.x, y: point.y });
    splitEdgeAt(work, a, b, v);
    return success(work, { vertices: [v] });
  });
}

/**
 * Splits sectors along a polyline. The line may start and end on vertices or
 * on edges (which are split there), may pass through existing vertices, and
 * may run along existing edges for part of its way, and may cross walls
 * (they are split there, see insertCrossings): each stretch of it that crosses a
 * sector's interior from boundary to boundary cuts that sector; stretches
 * outside every sector are ignored.
 * The larger piece keeps the sector's index; the others become new sectors
 * with the same properties (selected afterwards). A line that would leave a
 * dangling end, cross an edge, or join a hole to the boundary without
 * dividing anything is refused.
 */
export function splitSectorByLine(doc: LevelDocument, points: readonly Point[]): OpResult {
  return attempt(() => {
    const line = cleanPoints(points, false);
    if (line.length < 2) throw new Refusal("A split line needs two distinct points, each on a sector's boundary.");
    checkPoints(line);
    checkSimple(line, false);
    const work = workingCopy(doc);
    const path = joinPath(work, insertCrossings(work, line, false), false);
    const pairs = loopEdgesByPair(work);
    const cuts = new Map<string, { sector: number; polygon: number; halfEdges: HalfEdge[] }>();
    for (let i = 0; i + 1 < path.length; i++) {
      const u = path[i],
        v = path[i + 1];
      if (pairs.has(edgeKey(u, v))) continue;
      const a = work.vertices[u],
        b = work.vertices[v];
      const host = polygonContaining(work, (a.x + b.x) / 2, (a.y + b.y) / 2);
      if (!host) continue; // A stretch across the void (or a pillar's hole) cuts nothing.
      const key = `${host.sector}:${host.polygon}`;
      let group = cuts.get(key);
      if (!group) cuts.set(key, (group = { ...host, halfEdges: [] }));
      group.halfEdges.push([u, v], [v, u]);
    }
    if (cuts.size === 0)
      throw new Refusal("The line does not cross any sector's floor (it runs along edges or outside), so it splits nothing; draw it across a sector.");
    const created: number[] = [];
    for (const group of cuts.values()) {
      const host = work.sectors[group.sector];
      const pieces = assemblePolygons(work.vertices, traceFaces(work.vertices, [...polygonHalfEdges(host.polygons[group.polygon]), ...group.halfEdges]));
      if (pieces.length < 2) {
        throw new Refusal(
          `The line does not divide ${sectorLabel(work.sectors, group.sector, false)} into two parts (it must run from one wall to another; a line from a wall to a pillar alone does not split).`,
        );
      }
      const area = (polygon: Polygon) => loopArea2(work.vertices, polygon.outer);
      pieces.sort((p, q) => area(q) - area(p));
      const polygons = host.polygons.slice();
      polygons[group.polygon] = pieces[0];
      work.sectors[group.sector] = { ...host, polygons };
      for (const piece of pieces.slice(1)) {
        created.push(work.sectors.length);
        work.sectors.push({ ...sectorProperties(host), polygons: [piece] });
      }
    }
    return success(compact(work), { sectors: created });
  });
}
