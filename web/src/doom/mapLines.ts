// The Doom map a level document describes: linedefs (with their sides' sectors)
// derived from the sector loops and the edge records, in the importer's terms
// (docs/doom-import.md, read backwards). Both WAD formats are written from this.

import type { Edge, LevelDocument, Side } from "../level/types";

/** One linedef of the exported map. */
export interface MapLine {
  v1: number;
  v2: number;
  /** Sector of the front (right of v1→v2) side; -1 none. */
  frontSector: number;
  /** Sector of the back side; -1 none. */
  backSector: number;
  flags: number;
  special: number;
  tag: number;
  front?: Side;
  back?: Side;
  args?: number[];
  /** The edge record it came from (index in document.edges), -1 when the edge had none. */
  edgeRecord: number;
  /** JSON path of what it came from, for messages. */
  path: string;
}

export interface MapLinesResult {
  lines: MapLine[];
  /** Problems that stop any export: the document's loops do not make a map. */
  errors: string[];
  /** Edge records on no loop that lie in no sector, left out. */
  dropped: string[];
  /** Edge records on no loop written as self-referencing lines (both sides in the sector around them). */
  selfReferencing: number;
  /** Edge records turned round so that the side with a sector is the front. */
  turned: number;
}

interface PairUse {
  /** The sector whose loop runs lo→hi, and the one whose loop runs hi→lo (-1 none). */
  forward: number;
  backward: number;
  path: string;
}

/** Derives the map's linedefs: one per loop edge, then the edge records on no loop. */
export function mapLines(doc: LevelDocument): MapLinesResult {
  const errors: string[] = [];
  const dropped: string[] = [];
  const n = doc.vertices.length;
  const uses = new Map<number, PairUse>();
  const order: number[] = [];
  const key = (a: number, b: number) => (a < b ? a * n + b : b * n + a);
  doc.sectors.forEach((sector, s) => {
    sector.polygons.forEach((polygon, p) => {
      [polygon.outer, ...polygon.holes].forEach((loop, l) => {
        const loopPath = l === 0 ? `$.sectors[${s}].polygons[${p}].outer` : `$.sectors[${s}].polygons[${p}].holes[${l - 1}]`;
        for (let i = 0; i < loop.length; i++) {
          const from = loop[i],
            to = loop[(i + 1) % loop.length];
          const k = key(from, to);
          let use = uses.get(k);
          if (!use) {
            use = { forward: -1, backward: -1, path: `${loopPath}[${i}]` };
            uses.set(k, use);
            order.push(k);
          }
          const slot = from < to ? "forward" : "backward";
          if (use[slot] >= 0) {
            errors.push(
              `${loopPath}[${i}]: the edge from vertex ${from} to vertex ${to} is used twice in the same direction ` +
                `(sectors ${use[slot]} and ${s}); a Doom linedef has one front and one back side.`,
            );
            continue;
          }
          use[slot] = s;
        }
      });
    });
  });

  const recordOf = new Map<number, number>();
  doc.edges.forEach((edge, i) => recordOf.set(key(edge.a, edge.b), i));

  const lines: MapLine[] = [];
  let turned = 0;
  for (const k of order) {
    const use = uses.get(k)!;
    const lo = Math.floor(k / n),
      hi = k % n;
    const recordIndex = recordOf.get(k) ?? -1;
    const record: Edge | undefined = recordIndex >= 0 ? doc.edges[recordIndex] : undefined;
    // Front = the sector whose loop runs b→a for a linedef a→b.
    let v1: number, v2: number;
    if (record) {
      v1 = record.a;
      v2 = record.b;
    } else if (use.forward >= 0) {
      v1 = hi; // the loop runs lo→hi, so its sector is right of hi→lo
      v2 = lo;
    } else {
      v1 = lo;
      v2 = hi;
    }
    const sectorRunning = (from: number, to: number) => (from === lo && to === hi ? use.forward : use.backward);
    let frontSector = sectorRunning(v2, v1);
    let backSector = sectorRunning(v1, v2);
    let front = record?.front;
    let back = record?.back;
    if (frontSector < 0) {
      // Doom needs a front side: turn the line round, its sides with it.
      [v1, v2] = [v2, v1];
      [frontSector, backSector] = [backSector, frontSector];
      [front, back] = [back, front];
      turned++;
    }
    const line: MapLine = {
      v1,
      v2,
      frontSector,
      backSector,
      flags: record?.flags ?? 0,
      special: record?.special ?? 0,
      tag: record?.tag ?? 0,
      edgeRecord: recordIndex,
      path: recordIndex >= 0 ? `$.edges[${recordIndex}]` : use.path,
    };
    if (front) line.front = front;
    if (back) line.back = back;
    if (record?.args) line.args = record.args;
    lines.push(line);
  }

  // Edge records on no loop (an imported self-referencing line, say): a line with both
  // sides in the sector around its middle.
  let selfReferencing = 0;
  const locate = sectorLocator(doc);
  doc.edges.forEach((edge, i) => {
    if (uses.has(key(edge.a, edge.b)) || edge.a === edge.b || edge.a >= n || edge.b >= n) return;
    const a = doc.vertices[edge.a],
      b = doc.vertices[edge.b];
    const sector = locate((a.x + b.x) / 2, (a.y + b.y) / 2);
    if (sector < 0) {
      dropped.push(`$.edges[${i}]: the edge from vertex ${edge.a} to vertex ${edge.b} is on no sector's loop and inside no sector; it is left out.`);
      return;
    }
    const line: MapLine = {
      v1: edge.a,
      v2: edge.b,
      frontSector: sector,
      backSector: sector,
      flags: edge.flags,
      special: edge.special,
      tag: edge.tag,
      edgeRecord: i,
      path: `$.edges[${i}]`,
    };
    if (edge.front) line.front = edge.front;
    if (edge.back) line.back = edge.back;
    if (edge.args) line.args = edge.args;
    lines.push(line);
    selfReferencing++;
  });
  return { lines, errors, dropped, selfReferencing, turned };
}

/** Point → sector by the even-odd rule over each sector's loops (bounding boxes first). */
function sectorLocator(doc: LevelDocument): (x: number, y: number) => number {
  const boxes = doc.sectors.map((sector) => {
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const polygon of sector.polygons)
      for (const i of polygon.outer) {
        const v = doc.vertices[i];
        if (!v) continue;
        minX = Math.min(minX, v.x);
        maxX = Math.max(maxX, v.x);
        minY = Math.min(minY, v.y);
        maxY = Math.max(maxY, v.y);
      }
    return { minX, minY, maxX, maxY };
  });
  return (x, y) => {
    let best = -1;
    let bestArea = Infinity;
    doc.sectors.forEach((sector, s) => {
      const box = boxes[s];
      if (x < box.minX || x > box.maxX || y < box.minY || y > box.maxY) return;
      let inside = false;
      for (const polygon of sector.polygons)
        for (const loop of [polygon.outer, ...polygon.holes])
          for (let i = 0; i < loop.length; i++) {
            const a = doc.vertices[loop[i]],
              b = doc.vertices[loop[(i + 1) % loop.length]];
            if (a.y > y !== b.y > y && x < a.x + ((y - a.y) * (b.x - a.x)) / (b.y - a.y)) inside = !inside;
          }
      const area = (box.maxX - box.minX) * (box.maxY - box.minY);
      if (inside && area < bestArea) {
        best = s;
        bestArea = area;
      }
    });
    return best;
  };
}
