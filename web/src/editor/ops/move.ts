// Moving vertices, edges, sectors and things by a whole-unit offset. Moved
// vertices drag every loop that uses them (neighbouring sectors stretch, as in
// Doom Builder). The store's validation refuses a move that makes loops cross
// or sectors overlap; the op itself refuses what validation cannot see: a
// vertex dropped onto the middle of an edge, or an edge run over a vertex.

import { pointOnSegment, type LevelDocument } from "../../level";
import { allLoopEdges, place, sectorVertices, workingCopy } from "../doc";
import type { EdgePair } from "../selection";
import { attempt, Refusal, success, type OpResult } from "../result";

function checkOffset(dx: number, dy: number): void {
  if (!Number.isInteger(dx) || !Number.isInteger(dy)) throw new Refusal(`The offset (${dx}, ${dy}) is not in whole map units; snap it first.`);
}

/** Moves the given vertices by (dx, dy). */
export function moveVertices(doc: LevelDocument, vertices: Iterable<number>, dx: number, dy: number): OpResult {
  return attempt(() => {
    checkOffset(dx, dy);
    const moved = new Set(vertices);
    if (dx === 0 && dy === 0) return success(doc);
    const work = workingCopy(doc);
    for (const v of moved) {
      const p = work.vertices[v];
      if (!p) throw new Refusal(`There is no vertex ${v}.`);
      work.vertices[v] = { x: p.x + dx, y: p.y + dy };
    }
    checkNoTouching(work, moved);
    return success(work);
  });
}

/**
 * Refuses when a moved vertex lies inside an edge it does not end, or an edge
 * with a moved end runs through a vertex: shapes would touch without sharing
 * a vertex (validation reports only crossings, not touches).
 */
export function checkNoTouching(doc: LevelDocument, moved: Set<number>): void {
  const edges = allLoopEdges(doc);
  const onLoops = new Set<number>();
  for (const e of edges) onLoops.add(e.from);
  for (const e of edges) {
    const a = doc.vertices[e.from], b = doc.vertices[e.to];
    const edgeMoved = moved.has(e.from) || moved.has(e.to);
    for (const v of edgeMoved ? onLoops : moved) {
      if (v === e.from || v === e.to) continue;
      const p = doc.vertices[v];
      if ((p.x === a.x && p.y === a.y) || (p.x === b.x && p.y === b.y)) continue; // a duplicate vertex; validation reports it
      if (pointOnSegment(a.x, a.y, b.x, b.y, p.x, p.y)) {
        throw new Refusal(`Vertex ${v} would sit at ${place(p)} on the edge ${place(a)}–${place(b)} of sector ${e.sector} without being part of it; move it off the edge, or split the edge there first.`);
      }
    }
  }
}

export function moveEdges(doc: LevelDocument, edges: readonly EdgePair[], dx: number, dy: number): OpResult {
  return moveVertices(doc, edges.flatMap(([a, b]) => [a, b]), dx, dy);
}

export function moveSectors(doc: LevelDocument, sectors: readonly number[], dx: number, dy: number): OpResult {
  return attempt(() => moveVertices(doc, sectorVertices(doc, sectors), dx, dy));
}

export function moveThings(doc: LevelDocument, things: readonly number[], dx: number, dy: number): OpResult {
  return attempt(() => {
    checkOffset(dx, dy);
    const work = workingCopy(doc);
    for (const t of new Set(things)) {
      const thing = work.things[t];
      if (!thing) throw new Refusal(`There is no thing ${t}.`);
      work.things[t] = { ...thing, x: thing.x + dx, y: thing.y + dy };
    }
    return success(work);
  });
}
