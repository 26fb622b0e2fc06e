// Geometric validation of a typed level document. Everything is exact integer
// arithmetic (see geometry.ts). Vertex and edge checks are linear (counting
// sorts, PairIndex); crossings, holes and overlaps are one plane sweep
// (validate-planarity.ts), O(n log n) for n loop edges whatever the shape.

import { MAX_COORDINATE, type LevelDocument } from "./types";
import { loopArea2 } from "./geometry";
import { type ProblemReport, sectorLabel, sectorsLabel } from "./problems";
import { type WorkBudget, WorkBudgetExceeded } from "./sweep";
import { checkPlanarity } from "./validate-planarity";
import { type LoopEdges, type LoopRef, PairIndex, edgeRecordIndex, loopEdgeIndex, loopEdges, loopPath, reversedLoops, sectorLoops } from "./topology";

interface Point {
  x: number;
  y: number;
}

/**
 * Runs every geometric check, adding problems to `report`. The plane check
 * (crossings, holes, overlaps) spends `budget`; when it runs out, the level is
 * refused as too complex rather than accepted unchecked.
 */
export function checkGeometry(doc: LevelDocument, report: ProblemReport, budget: WorkBudget): void {
  const loops = sectorLoops(doc);
  const label = (ref: LoopRef) => loopLabel(doc, ref);
  const edges = loopEdges(loops);
  const edgeIndex = loopEdgeIndex(doc, edges);
  const records = edgeRecordIndex(doc);
  const canonical = checkDuplicateVertices(doc, report);
  checkEdgeRecords(doc, records, report);
  // A loop is "sound" when it has at least 3 vertices and no zero-length
  // edge; only sound loops go through the plane and winding checks.
  const sound = checkLoopEdges(doc, loops, label, report);
  // Every place-to-place segment's users, in edge order (vertices at one place count as one).
  const users = (canonical ? canonicalIndex(doc, edges, canonical) : edgeIndex).chains();
  const reversed = reversedLoops(doc, loops);
  checkEdgeUse(loops, edges, users, reversed, canonical, label, report, doc);
  checkUnclosedLoops(doc, loops, sound, records, label, report);
  checkUnusedRecords(doc, edgeIndex, report);
  checkUnusedVertices(doc, loops, report);
  checkHeights(doc, report);
  let crossed: Uint8Array;
  try {
    crossed = checkPlanarity(doc, loops, edges, users.first, reversed, sound, canonical, label, report, budget);
  } catch (error) {
    if (!(error instanceof WorkBudgetExceeded)) throw error;
    report.add(
      "too-complex",
      "$",
      () =>
        `This level is too complex to check: ${error.stage} took more than the ${budget.limit.toLocaleString("en-US")} steps allowed (${edges.count.toLocaleString("en-US")} loop edges); split it into several smaller levels.`,
    );
    return;
  }
  checkWinding(doc, loops, sound, crossed, label, report);
}

// ---------------------------------------------------------------------------
// Wording

function loopLabel(doc: LevelDocument, ref: LoopRef): string {
  const many = doc.sectors[ref.sector].polygons.length > 1;
  const polygon = many ? ` (polygon ${ref.polygon})` : "";
  const sector = sectorLabel(doc.sectors, ref.sector);
  return ref.hole < 0 ? `${sector}'s outer loop${polygon}` : `${sector}'s hole ${ref.hole}${polygon}`;
}

function place(p: Point): string {
  return `(${p.x}, ${p.y})`;
}

// ---------------------------------------------------------------------------
// Vertices and edge records

const POSITION_OFFSET = MAX_COORDINATE;
const POSITION_SCALE = 2 ** 22;

function positionKey(p: Point): number {
  return (p.x + POSITION_OFFSET) * POSITION_SCALE + (p.y + POSITION_OFFSET);
}

/**
 * Reports vertices at the same place. Returns, when there are any, each
 * vertex's canonical twin (the first vertex at its place), else undefined.
 */
function checkDuplicateVertices(doc: LevelDocument, report: ProblemReport): Int32Array | undefined {
  // Sort the position keys natively; only when two are equal is a map needed.
  const keys = new Float64Array(doc.vertices.length);
  doc.vertices.forEach((vertex, index) => (keys[index] = positionKey(vertex)));
  const sorted = keys.slice().sort();
  const repeated = new Set<number>();
  for (let i = 1; i < sorted.length; i++) if (sorted[i] === sorted[i - 1]) repeated.add(sorted[i]);
  if (repeated.size === 0) return undefined;
  const canonical = Int32Array.from({ length: doc.vertices.length }, (_, index) => index);
  const first = new Map<number, number>();
  doc.vertices.forEach((vertex, index) => {
    const key = keys[index];
    if (!repeated.has(key)) return;
    const earlier = first.get(key);
    if (earlier === undefined) {
      first.set(key, index);
      return;
    }
    canonical[index] = earlier;
    report.add(
      "duplicate-vertex",
      () => `$.vertices[${index}]`,
      () =>
        `Vertex ${index} is at ${place(vertex)}, the same place as vertex ${earlier}; merge the two vertices (an edge between them would have zero length).`,
      vertex,
    );
  });
  return canonical;
}

/** Loop edges indexed by canonical vertex pair, so twins at one place count as one vertex. */
function canonicalIndex(doc: LevelDocument, edges: LoopEdges, canonical: Int32Array): PairIndex {
  const from = edges.from.map((v) => canonical[v]);
  const to = edges.to.map((v) => canonical[v]);
  return new PairIndex(doc.vertices.length, from, to);
}

/** Reports duplicate and zero-length edge records. */
function checkEdgeRecords(doc: LevelDocument, records: PairIndex, report: ProblemReport): void {
  doc.edges.forEach((edge, index) => {
    const a = doc.vertices[edge.a];
    const b = doc.vertices[edge.b];
    if (edge.a === edge.b) {
      report.add(
        "zero-length-edge",
        () => `$.edges[${index}]`,
        () => `Edge ${index} runs from vertex ${edge.a} to itself, a zero-length edge; delete the record or point "b" at another vertex.`,
        a,
      );
      return;
    }
    if (a.x === b.x && a.y === b.y) {
      report.add(
        "zero-length-edge",
        () => `$.edges[${index}]`,
        () =>
          `Edge ${index} joins vertices ${edge.a} and ${edge.b}, which are both at ${place(a)}, a zero-length edge; merge the vertices or delete the record.`,
        a,
      );
    }
    const earlier = records.find(edge.a, edge.b);
    if (earlier !== index) {
      report.add(
        "duplicate-edge-record",
        () => `$.edges[${index}]`,
        () => `Edges ${earlier} and ${index} both describe the edge between vertices ${edge.a} and ${edge.b}; merge them into one record.`,
        a,
      );
    }
  });
}

function checkUnusedRecords(doc: LevelDocument, edgeIndex: PairIndex, report: ProblemReport): void {
  doc.edges.forEach((edge, index) => {
    if (edge.a === edge.b || edgeIndex.find(edge.a, edge.b) >= 0) return;
    report.add(
      "unused-edge-record",
      () => `$.edges[${index}]`,
      () => `Edge ${index} (vertices ${edge.a}–${edge.b}) lies on no sector loop, so its properties apply to nothing; delete it or add that edge to a sector.`,
      doc.vertices[edge.a],
    );
  });
}

function checkUnusedVertices(doc: LevelDocument, loops: LoopRef[], report: ProblemReport): void {
  const used = new Uint8Array(doc.vertices.length);
  for (const ref of loops) for (const index of ref.loop) used[index] = 1;
  doc.vertices.forEach((vertex, index) => {
    if (used[index]) return;
    report.add(
      "unused-vertex",
      () => `$.vertices[${index}]`,
      () => `Vertex ${index} at ${place(vertex)} is on no sector loop; delete it or use it in a sector.`,
      vertex,
    );
  });
}

/** Floors above ceilings: the only geometric check that reads sector properties. */
export function checkHeights(doc: LevelDocument, report: ProblemReport): void {
  doc.sectors.forEach((sector, index) => {
    if (sector.floor <= sector.ceiling) return;
    const at = sector.polygons[0]?.outer[0];
    report.add(
      "floor-above-ceiling",
      () => `$.sectors[${index}].floor`,
      () =>
        `${sectorLabel(doc.sectors, index)}'s floor (${sector.floor}) is above its ceiling (${sector.ceiling}); lower the floor or raise the ceiling (equal heights are fine: a closed door).`,
      at === undefined ? undefined : doc.vertices[at],
    );
  });
}

// ---------------------------------------------------------------------------
// Loops

function checkLoopEdges(doc: LevelDocument, loops: LoopRef[], label: (ref: LoopRef) => string, report: ProblemReport): Uint8Array {
  const sound = new Uint8Array(loops.length);
  loops.forEach((ref, loopIndex) => {
    const loop = ref.loop;
    const n = loop.length;
    if (n < 3) {
      report.add(
        "loop-too-short",
        () => loopPath(ref),
        () =>
          `${label(ref)} has ${n === 0 ? "no vertices" : `only ${n} vertex${n === 1 ? "" : "es"}`}; a loop needs at least 3. Add vertices or delete the ${ref.hole < 0 ? "polygon" : "hole"}.`,
        n > 0 ? doc.vertices[loop[0]] : undefined,
      );
      return;
    }
    let ok = 1;
    for (let k = 0; k < n; k++) {
      const next = k + 1 === n ? 0 : k + 1;
      const a = loop[k];
      const b = loop[next];
      const pa = doc.vertices[a];
      const pb = doc.vertices[b];
      if (a === b) {
        ok = 0;
        report.add(
          "zero-length-edge",
          () => `${loopPath(ref)}[${next}]`,
          () => `${label(ref)} repeats vertex ${a} at positions ${k} and ${next}, making a zero-length edge; remove one of them.`,
          pa,
        );
      } else if (pa.x === pb.x && pa.y === pb.y) {
        ok = 0;
        report.add(
          "zero-length-edge",
          () => `${loopPath(ref)}[${k}]`,
          () =>
            `${label(ref)} goes from vertex ${a} to vertex ${b} (positions ${k} and ${next}), which are both at ${place(pa)}, making a zero-length edge; merge the two vertices or remove one from the loop.`,
          pa,
        );
      }
    }
    sound[loopIndex] = ok;
  });
  return sound;
}

/**
 * Checks that each place-to-place segment has at most two sector sides, with
 * the sectors' interiors on opposite sides of it. Vertices at one place count
 * as one (so two sectors drawn over each other with twin vertices are caught),
 * and directions are corrected for wrongly wound loops (a warning of its own).
 */
function checkEdgeUse(
  loops: LoopRef[],
  edges: LoopEdges,
  users: { first: Int32Array; next: Int32Array },
  reversed: Uint8Array,
  canonical: Int32Array | undefined,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
  doc: LevelDocument,
): void {
  const start = (e: number) => {
    const from = canonical ? canonical[edges.from[e]] : edges.from[e];
    const to = canonical ? canonical[edges.to[e]] : edges.to[e];
    return reversed[edges.loop[e]] ? to : from;
  };
  const position = (e: number) => e - loops[edges.loop[e]].firstEdge;
  const { first, next } = users;
  for (let e = 0; e < edges.count; e++) {
    const a = canonical ? canonical[edges.from[e]] : edges.from[e];
    const b = canonical ? canonical[edges.to[e]] : edges.to[e];
    // Handle each pair once, at its first user.
    if (a === b || first[e] !== e) continue;
    const second = next[e];
    if (second < 0) continue;
    if (start(second) === start(e)) {
      const ref = loops[edges.loop[second]];
      const k = position(second);
      report.add(
        "edge-same-direction",
        () => `${loopPath(ref)}[${k}]`,
        () =>
          `${label(ref)} (from position ${k}) and ${label(loops[edges.loop[e]]).replace(/^S/, "s")} both have their interior on the same side of the edge from vertex ${edges.from[second]} to vertex ${edges.to[second]}, so they overlap there; reverse one loop or move one sector off the other.`,
        doc.vertices[edges.from[second]],
      );
    }
    if (next[second] < 0) continue;
    const sectors: number[] = [];
    for (let m = e; m >= 0; m = next[m]) sectors.push(edges.sector[m]);
    const ref = loops[edges.loop[e]];
    report.add(
      "edge-overused",
      () => `${loopPath(ref)}[${position(e)}]`,
      () =>
        `The edge between vertices ${edges.from[e]} and ${edges.to[e]} is used by ${sectors.length} sector sides (${sectorsLabel(doc.sectors, sectors, false)}); an edge separates at most two sectors. Split the edge or remove it from the extra sectors.`,
      doc.vertices[edges.from[e]],
    );
  }
}

function checkUnclosedLoops(
  doc: LevelDocument,
  loops: LoopRef[],
  sound: Uint8Array,
  records: PairIndex,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
): void {
  if (doc.edges.length === 0) return;
  loops.forEach((ref, loopIndex) => {
    if (!sound[loopIndex]) return;
    const loop = ref.loop;
    const n = loop.length;
    const lastVertex = loop[n - 1];
    if (records.find(lastVertex, loop[0]) >= 0) return;
    for (let k = 0; k + 1 < n; k++) if (records.find(loop[k], loop[k + 1]) < 0) return;
    report.add(
      "unclosed-loop",
      () => `${loopPath(ref)}[${n - 1}]`,
      () =>
        `${label(ref)} has edge records for all its edges except the closing one, from vertex ${lastVertex} (position ${n - 1}) back to vertex ${loop[0]}: the loop was closed implicitly. Check that the boundary really runs there and add an edge record for it.`,
      doc.vertices[lastVertex],
    );
  });
}

function checkWinding(
  doc: LevelDocument,
  loops: LoopRef[],
  sound: Uint8Array,
  crossed: Uint8Array,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
): void {
  loops.forEach((ref, loopIndex) => {
    if (!sound[loopIndex] || crossed[loopIndex]) return;
    const area = loopArea2(doc.vertices, ref.loop);
    if (area === 0) return;
    const outer = ref.hole < 0;
    if (outer === area > 0) return;
    report.add(
      "wrong-winding",
      () => loopPath(ref),
      outer
        ? `${label(ref)} runs clockwise; outer loops run counter-clockwise (interior on the left, y up). Reverse its vertex order.`
        : `${label(ref)} runs counter-clockwise; holes run clockwise (the sector's interior stays on the left, y up). Reverse its vertex order.`,
      doc.vertices[ref.loop[0]],
    );
  });
}
