// Moving vertices, edges, sectors and things by a whole-unit offset. Moved
// vertices drag every loop that uses them (neighbouring sectors stretch, as in
// Doom Builder). The store's validation refuses a move that makes loops cross
// or sectors overlap; the op itself refuses what validation cannot see: a
// vertex dropped onto the middle of an edge, or an edge run over a vertex.

import { pointOnSegment, sectorLabel, type LevelDocument } from "../../level";
import { allLoopEdges, place, sectorVertices, workingCopy } from "../doc";
import { edgeIndexOf, onlyVerticesMoved } from "../edgeIndex";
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
    checkNoTouching(work, moved, doc);
    return success(work);
  });
}

/**
 * Refuses when a moved vertex lies inside an edge it does not end, or an edge
 * with a moved end runs through a vertex: shapes would touch without sharing
 * a vertex (validation reports only crossings, not touches). When `doc` is
 * `before` with only vertices moved, only the edges near the moved ones are
 * looked at (through `before`'s EdgeIndex); otherwise every edge is.
 */
export function checkNoTouching(doc: LevelDocument, moved: Set<number>, before?: LevelDocument): void {
  if (before && onlyVerticesMoved(before, doc)) checkNoTouchingNear(before, doc, moved);
  else checkNoTouchingAll(doc, moved);
}

function refuseTouch(doc: LevelDocument, v: number, from: number, to: number, sector: number): never {
  const p = doc.vertices[v],
    a = doc.vertices[from],
    b = doc.vertices[to];
  throw new Refusal(
    `Vertex ${v} would sit at ${place(p)} on the edge ${place(a)}–${place(b)} of ${sectorLabel(doc.sectors, sector, false)} without being part of it; move it off the edge, or split the edge there first.`,
  );
}

/** Whether vertex v lies inside the edge from–to (not at an end, not on a twin of an end). */
function touches(doc: LevelDocument, v: number, from: number, to: number): boolean {
  if (v === from || v === to) return false;
  const p = doc.vertices[v],
    a = doc.vertices[from],
    b = doc.vertices[to];
  if ((p.x === a.x && p.y === a.y) || (p.x === b.x && p.y === b.y)) return false; // a duplicate vertex; validation reports it
  return pointOnSegment(a.x, a.y, b.x, b.y, p.x, p.y);
}

function checkNoTouchingAll(doc: LevelDocument, moved: Set<number>): void {
  const edges = allLoopEdges(doc);
  const onLoops = new Set<number>();
  for (const e of edges) onLoops.add(e.from);
  for (const e of edges) {
    const edgeMoved = moved.has(e.from) || moved.has(e.to);
    for (const v of edgeMoved ? onLoops : moved) if (touches(doc, v, e.from, e.to)) refuseTouch(doc, v, e.from, e.to, e.sector);
  }
}

function checkNoTouchingNear(before: LevelDocument, doc: LevelDocument, moved: Set<number>): void {
  const index = edgeIndexOf(before);
  const { from, to } = index;
  const sectorOf = (e: number) => index.loops[index.loop[e]].sector;
  const cell = index.cell;
  const cellKey = (x: number, y: number) => (Math.floor(x / cell) + 2 ** 21) * 2 ** 23 + (Math.floor(y / cell) + 2 ** 21);
  // Moved vertices on loops, by their new cell.
  const movedCells = new Map<number, number[]>();
  for (const v of moved) {
    if (!index.incident(v).length) continue;
    const p = doc.vertices[v],
      key = cellKey(p.x, p.y);
    const list = movedCells.get(key);
    if (list) list.push(v);
    else movedCells.set(key, [v]);
  }
  // Edges with a moved end, against the loop vertices near them.
  const done = new Uint8Array(index.count);
  for (const v of moved) {
    for (const e of index.incident(v)) {
      if (done[e]) continue;
      done[e] = 1;
      const a = doc.vertices[from[e]],
        b = doc.vertices[to[e]];
      const box = { minX: Math.min(a.x, b.x), minY: Math.min(a.y, b.y), maxX: Math.max(a.x, b.x), maxY: Math.max(a.y, b.y) };
      // Unmoved vertices sit where they were, inside the start box of an edge they end.
      index.query(box, (f) => {
        for (const w of [from[f], to[f]]) if (!moved.has(w) && touches(doc, w, from[e], to[e])) refuseTouch(doc, w, from[e], to[e], sectorOf(e));
      });
      for (let y = Math.floor(box.minY / cell); y <= Math.floor(box.maxY / cell); y++) {
        for (let x = Math.floor(box.minX / cell); x <= Math.floor(box.maxX / cell); x++) {
          for (const w of movedCells.get((x + 2 ** 21) * 2 ** 23 + (y + 2 ** 21)) ?? [])
            if (touches(doc, w, from[e], to[e])) refuseTouch(doc, w, from[e], to[e], sectorOf(e));
        }
      }
    }
  }
  // Edges that stayed, against every moved vertex.
  for (const v of moved) {
    const p = doc.vertices[v];
    index.query({ minX: p.x, minY: p.y, maxX: p.x, maxY: p.y }, (f) => {
      if (!moved.has(from[f]) && !moved.has(to[f]) && touches(doc, v, from[f], to[f])) refuseTouch(doc, v, from[f], to[f], sectorOf(f));
    });
  }
}

export function moveEdges(doc: LevelDocument, edges: readonly EdgePair[], dx: number, dy: number): OpResult {
  return moveVertices(
    doc,
    edges.flatMap(([a, b]) => [a, b]),
    dx,
    dy,
  );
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
