// Geometric validation of a typed level document. Everything is exact integer
// arithmetic (see geometry.ts). Segment crossings are found with a uniform
// grid (boxGrid.ts, shared with the editor's EdgeIndex), and sector
// containment with a sweep over polygon bounding boxes, so a Doom-sized map
// (thousands of sectors, tens of thousands of edges) checks in milliseconds.

import { MAX_COORDINATE, type LevelDocument, type Polygon } from "./types";
import { type Box, cross, loopArea2, loopBounds, pointInLoop, pointInPolygon, segmentContact } from "./geometry";
import { BoxGrid, GridLayout } from "./boxGrid";
import type { ProblemReport } from "./problems";
import { type LoopEdges, type LoopRef, PairIndex, edgeRecordIndex, loopEdgeIndex, loopEdges, loopPath, reversedLoops, sectorLoops } from "./topology";

interface Point {
  x: number;
  y: number;
}

/** Runs every geometric check, adding problems to `report`. */
export function checkGeometry(doc: LevelDocument, report: ProblemReport): void {
  const loops = sectorLoops(doc);
  const label = (ref: LoopRef) => loopLabel(doc, ref);
  const edges = loopEdges(loops);
  const edgeIndex = loopEdgeIndex(doc, edges);
  const records = edgeRecordIndex(doc);
  const canonical = checkDuplicateVertices(doc, report);
  checkEdgeRecords(doc, records, report);
  // A loop is "sound" when it has at least 3 vertices and no zero-length
  // edge; only sound loops go through the intersection and winding checks.
  const sound = checkLoopEdges(doc, loops, label, report);
  checkEdgeUse(doc, loops, edges, canonical ? canonicalIndex(doc, edges, canonical) : edgeIndex, canonical, label, report);
  checkUnclosedLoops(doc, loops, sound, records, label, report);
  checkUnusedRecords(doc, edgeIndex, report);
  checkUnusedVertices(doc, loops, report);
  checkHeights(doc, report);
  // Sector pairs already reported as overlapping, keyed low * 2^21 + high.
  const overlapping = new Set<number>();
  const crossed = checkCrossings(doc, loops, sound, overlapping, label, report);
  checkWinding(doc, loops, sound, crossed, label, report);
  checkHoles(doc, loops, sound, crossed, report);
  checkContainment(doc, loops, sound, overlapping, sharedPolygonPairs(loops, edges, edgeIndex), report);
}

// ---------------------------------------------------------------------------
// Wording

function loopLabel(doc: LevelDocument, ref: LoopRef): string {
  const many = doc.sectors[ref.sector].polygons.length > 1;
  const polygon = many ? ` (polygon ${ref.polygon})` : "";
  return ref.hole < 0 ? `Sector ${ref.sector}'s outer loop${polygon}` : `Sector ${ref.sector}'s hole ${ref.hole}${polygon}`;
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
      `$.vertices[${index}]`,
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
      report.add("zero-length-edge", `$.edges[${index}]`, `Edge ${index} runs from vertex ${edge.a} to itself, a zero-length edge; delete the record or point "b" at another vertex.`, a);
      return;
    }
    if (a.x === b.x && a.y === b.y) {
      report.add("zero-length-edge", `$.edges[${index}]`, `Edge ${index} joins vertices ${edge.a} and ${edge.b}, which are both at ${place(a)}, a zero-length edge; merge the vertices or delete the record.`, a);
    }
    const earlier = records.find(edge.a, edge.b);
    if (earlier !== index) {
      report.add("duplicate-edge-record", `$.edges[${index}]`, `Edges ${earlier} and ${index} both describe the edge between vertices ${edge.a} and ${edge.b}; merge them into one record.`, a);
    }
  });
}

function checkUnusedRecords(doc: LevelDocument, edgeIndex: PairIndex, report: ProblemReport): void {
  doc.edges.forEach((edge, index) => {
    if (edge.a === edge.b || edgeIndex.find(edge.a, edge.b) >= 0) return;
    report.add(
      "unused-edge-record",
      `$.edges[${index}]`,
      `Edge ${index} (vertices ${edge.a}–${edge.b}) lies on no sector loop, so its properties apply to nothing; delete it or add that edge to a sector.`,
      doc.vertices[edge.a],
    );
  });
}

function checkUnusedVertices(doc: LevelDocument, loops: LoopRef[], report: ProblemReport): void {
  const used = new Uint8Array(doc.vertices.length);
  for (const ref of loops) for (const index of ref.loop) used[index] = 1;
  doc.vertices.forEach((vertex, index) => {
    if (used[index]) return;
    report.add("unused-vertex", `$.vertices[${index}]`, `Vertex ${index} at ${place(vertex)} is on no sector loop; delete it or use it in a sector.`, vertex);
  });
}

/** Floors above ceilings: the only geometric check that reads sector properties. */
export function checkHeights(doc: LevelDocument, report: ProblemReport): void {
  doc.sectors.forEach((sector, index) => {
    if (sector.floor <= sector.ceiling) return;
    const at = sector.polygons[0]?.outer[0];
    report.add(
      "floor-above-ceiling",
      `$.sectors[${index}].floor`,
      `Sector ${index}'s floor (${sector.floor}) is above its ceiling (${sector.ceiling}); lower the floor or raise the ceiling (equal heights are fine: a closed door).`,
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
        loopPath(ref),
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
        report.add("zero-length-edge", `${loopPath(ref)}[${next}]`, `${label(ref)} repeats vertex ${a} at positions ${k} and ${next}, making a zero-length edge; remove one of them.`, pa);
      } else if (pa.x === pb.x && pa.y === pb.y) {
        ok = 0;
        report.add(
          "zero-length-edge",
          `${loopPath(ref)}[${k}]`,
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
  doc: LevelDocument,
  loops: LoopRef[],
  edges: LoopEdges,
  index: PairIndex,
  canonical: Int32Array | undefined,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
): void {
  const reversed = reversedLoops(doc, loops);
  const start = (e: number) => {
    const from = canonical ? canonical[edges.from[e]] : edges.from[e];
    const to = canonical ? canonical[edges.to[e]] : edges.to[e];
    return reversed[edges.loop[e]] ? to : from;
  };
  const position = (e: number) => e - loops[edges.loop[e]].firstEdge;
  for (let e = 0; e < edges.count; e++) {
    const a = canonical ? canonical[edges.from[e]] : edges.from[e];
    const b = canonical ? canonical[edges.to[e]] : edges.to[e];
    // Handle each pair once, at its first user.
    if (a === b || index.find(a, b) !== e) continue;
    const second = index.find(a, b, e);
    if (second < 0) continue;
    if (start(second) === start(e)) {
      const ref = loops[edges.loop[second]];
      const k = position(second);
      report.add(
        "edge-same-direction",
        `${loopPath(ref)}[${k}]`,
        `${label(ref)} (from position ${k}) and ${label(loops[edges.loop[e]]).replace(/^S/, "s")} both have their interior on the same side of the edge from vertex ${edges.from[second]} to vertex ${edges.to[second]}, so they overlap there; reverse one loop or move one sector off the other.`,
        doc.vertices[edges.from[second]],
      );
    }
    if (index.find(a, b, second) < 0) continue;
    const sectors: number[] = [];
    for (let m = e; m >= 0; m = index.find(a, b, m)) sectors.push(edges.sector[m]);
    const ref = loops[edges.loop[e]];
    report.add(
      "edge-overused",
      `${loopPath(ref)}[${position(e)}]`,
      `The edge between vertices ${edges.from[e]} and ${edges.to[e]} is used by ${sectors.length} sector sides (sectors ${sectors.join(", ")}); an edge separates at most two sectors. Split the edge or remove it from the extra sectors.`,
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
      `${loopPath(ref)}[${n - 1}]`,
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
      loopPath(ref),
      outer
        ? `${label(ref)} runs clockwise; outer loops run counter-clockwise (interior on the left, y up). Reverse its vertex order.`
        : `${label(ref)} runs counter-clockwise; holes run clockwise (the sector's interior stays on the left, y up). Reverse its vertex order.`,
      doc.vertices[ref.loop[0]],
    );
  });
}

// ---------------------------------------------------------------------------
// Crossings (uniform grid over the edges of sound loops)

/** Finds touching or crossing edges; returns, per loop, whether it crosses itself. */
function checkCrossings(
  doc: LevelDocument,
  loops: LoopRef[],
  sound: Uint8Array,
  overlapping: Set<number>,
  label: (ref: LoopRef) => string, report: ProblemReport): Uint8Array {
  const crossed = new Uint8Array(loops.length);
  let count = 0;
  loops.forEach((ref, loopIndex) => {
    if (sound[loopIndex]) count += ref.loop.length;
  });
  if (count === 0) return crossed;
  const ax = new Int32Array(count), ay = new Int32Array(count), bx = new Int32Array(count), by = new Int32Array(count);
  const segLoop = new Int32Array(count), segPos = new Int32Array(count);
  let s = 0;
  loops.forEach((ref, loopIndex) => {
    if (!sound[loopIndex]) return;
    const loop = ref.loop;
    const n = loop.length;
    for (let k = 0; k < n; k++, s++) {
      const p = doc.vertices[loop[k]];
      const q = doc.vertices[loop[k + 1 === n ? 0 : k + 1]];
      ax[s] = p.x; ay[s] = p.y; bx[s] = q.x; by[s] = q.y;
      segLoop[s] = loopIndex; segPos[s] = k;
    }
  });
  // Cells about half an average edge (measured fastest on Freedoom maps),
  // and never many more cells than edges.
  const grid = BoxGrid.ofSegments(GridLayout.forSegments(ax, ay, bx, by, count, 0.5, 4096), ax, ay, bx, by, count);

  const reportedLoopPairs = new Set<number>();
  const approximate = (i: number, j: number, contact: string): Point => contactPoint(ax[i], ay[i], bx[i], by[i], ax[j], ay[j], bx[j], by[j], contact);

  // Each pair of edges whose boxes meet, once.
  grid.forEachPair((i, j) => {
    const li = segLoop[i], lj = segLoop[j];
    if (li === lj) {
      if (crossed[li]) return;
      const n = loops[li].loop.length;
      const gap = (segPos[j] - segPos[i] + n) % n;
      let bad: Point | undefined;
      if (gap === 1 || gap === n - 1) {
        // Adjacent edges share a vertex; they are bad only if they fold back over each other.
        const [first, second] = gap === 1 ? [i, j] : [j, i];
        const ux = ax[first], uy = ay[first], vx = bx[first], vy = by[first], wx = bx[second], wy = by[second];
        if (cross(ux, uy, vx, vy, wx, wy) === 0 && (ux - vx) * (wx - vx) + (uy - vy) * (wy - vy) > 0) bad = { x: vx, y: vy };
      } else {
        const contact = segmentContact(ax[i], ay[i], bx[i], by[i], ax[j], ay[j], bx[j], by[j]);
        if (contact !== "none") bad = approximate(i, j, contact);
      }
      if (bad) {
        crossed[li] = 1;
        const ref = loops[li];
        report.add(
          "self-intersecting-loop",
          loopPath(ref),
          `${label(ref)} touches or crosses itself at about ${place(bad)} (its edges at positions ${segPos[i]} and ${segPos[j]}); a loop must be simple. Reorder its vertices or split it into separate loops.`,
          bad,
        );
      }
      return;
    }
    if (segmentContact(ax[i], ay[i], bx[i], by[i], ax[j], ay[j], bx[j], by[j]) !== "proper") return;
    const [low, high] = li < lj ? [i, j] : [j, i];
    reportCrossing(
      { ref: loops[segLoop[low]], loop: segLoop[low], position: segPos[low] },
      { ref: loops[segLoop[high]], loop: segLoop[high], position: segPos[high] },
      approximate(low, high, "proper"),
      { overlapping, loopPairs: reportedLoopPairs, crossed },
      label,
      report,
    );
  });
  return crossed;
}

interface CrossingSide {
  ref: LoopRef;
  loop: number;
  position: number;
}

interface CrossingState {
  overlapping: Set<number>;
  loopPairs: Set<number>;
  crossed: Uint8Array;
}

/** Reports one proper crossing between edges of two different loops, once per sector or loop pair. */
function reportCrossing(
  firstSide: CrossingSide,
  secondSide: CrossingSide,
  at: Point,
  state: CrossingState,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
): void {
  const first = firstSide.ref, second = secondSide.ref;
  const firstPos = firstSide.position, secondPos = secondSide.position;
  const where = `at about ${place(at)} (${label(first)} position ${firstPos}, ${label(second).replace(/^S/, "s")} position ${secondPos})`;
  const path = `${loopPath(first)}[${firstPos}]`;
  if (first.sector !== second.sector) {
    const key = sectorPairKey(first.sector, second.sector);
    if (state.overlapping.has(key)) return;
    state.overlapping.add(key);
    report.add(
      "overlapping-sectors",
      path,
      `Sectors ${first.sector} and ${second.sector} overlap: their edges cross ${where}. Sectors must not share floor space; move vertices so the boundaries meet at shared vertices instead.`,
      at,
    );
    return;
  }
  const key = firstSide.loop * 2 ** 22 + secondSide.loop;
  if (state.loopPairs.has(key)) return;
  state.loopPairs.add(key);
  state.crossed[firstSide.loop] = 1;
  state.crossed[secondSide.loop] = 1;
  if (first.polygon !== second.polygon) {
    report.add(
      "overlapping-sectors",
      path,
      `Sector ${first.sector}'s polygons ${first.polygon} and ${second.polygon} overlap: their edges cross ${where}. Merge them into one polygon or move them apart.`,
      at,
    );
  } else if (first.hole < 0 || second.hole < 0) {
    const hole = first.hole < 0 ? second : first;
    report.add(
      "hole-outside-outer",
      `${loopPath(hole)}`,
      `Sector ${first.sector}'s hole ${hole.hole} crosses its outer loop ${where}; a hole must lie inside its outer loop. Move the hole's vertices inside.`,
      at,
    );
  } else {
    report.add(
      "self-intersecting-loop",
      path,
      `Sector ${first.sector}'s holes ${first.hole} and ${second.hole} cross each other ${where}; holes must not overlap. Merge them into one hole.`,
      at,
    );
  }
}

function sectorPairKey(a: number, b: number): number {
  return a < b ? a * 2 ** 21 + b : b * 2 ** 21 + a;
}

/** A representative point of a contact, rounded to map units (for `at` only). */
function contactPoint(
  ax: number, ay: number, bx: number, by: number,
  cx: number, cy: number, dx: number, dy: number,
  contact: string,
): Point {
  if (contact === "proper") {
    const d1 = cross(cx, cy, dx, dy, ax, ay);
    const d2 = cross(cx, cy, dx, dy, bx, by);
    const t = d1 / (d1 - d2);
    return { x: Math.round(ax + t * (bx - ax)), y: Math.round(ay + t * (by - ay)) };
  }
  // A touch: some endpoint lies on the other segment.
  const on = (px: number, py: number, qx: number, qy: number, rx: number, ry: number) =>
    cross(px, py, qx, qy, rx, ry) === 0 && rx >= Math.min(px, qx) && rx <= Math.max(px, qx) && ry >= Math.min(py, qy) && ry <= Math.max(py, qy);
  if (on(cx, cy, dx, dy, ax, ay)) return { x: ax, y: ay };
  if (on(cx, cy, dx, dy, bx, by)) return { x: bx, y: by };
  if (on(ax, ay, bx, by, cx, cy)) return { x: cx, y: cy };
  return { x: dx, y: dy };
}

// ---------------------------------------------------------------------------
// Containment

function checkHoles(doc: LevelDocument, loops: LoopRef[], sound: Uint8Array, crossed: Uint8Array, report: ProblemReport): void {
  let outerIndex = -1;
  loops.forEach((ref, loopIndex) => {
    if (ref.hole < 0) {
      outerIndex = loopIndex;
      return;
    }
    if (!sound[loopIndex] || !sound[outerIndex] || crossed[loopIndex] || crossed[outerIndex]) return;
    const outer = loops[outerIndex].loop;
    const box = loopBounds(doc.vertices, outer);
    for (const index of ref.loop) {
      const p = doc.vertices[index];
      const outside = p.x < box.minX || p.x > box.maxX || p.y < box.minY || p.y > box.maxY || pointInLoop(p.x, p.y, doc.vertices, outer) === "outside";
      if (!outside) continue;
      report.add(
        "hole-outside-outer",
        loopPath(ref),
        `Sector ${ref.sector}'s hole ${ref.hole} has vertex ${index} at ${place(p)} outside its outer loop; a hole must lie inside its outer loop. Move the hole inside or make it a separate polygon.`,
        p,
      );
      return;
    }
  });
}

/** A polygon's index among all polygons of the level, for each loop. */
function polygonIds(loops: readonly LoopRef[]): Int32Array {
  const ids = new Int32Array(loops.length);
  let id = -1;
  for (let l = 0; l < loops.length; l++) {
    if (loops[l].hole < 0) id++;
    ids[l] = id;
  }
  return ids;
}

function polygonPairKey(a: number, b: number): number {
  return a < b ? a * 2 ** 22 + b : b * 2 ** 22 + a;
}

/** Pairs of polygons (by polygonIds) that share at least one edge. */
function sharedPolygonPairs(loops: readonly LoopRef[], edges: LoopEdges, edgeIndex: PairIndex): Set<number> {
  const ids = polygonIds(loops);
  const shared = new Set<number>();
  for (let e = 0; e < edges.count; e++) {
    const a = edges.from[e], b = edges.to[e];
    if (a === b) continue;
    for (let m = edgeIndex.find(a, b, e); m >= 0; m = edgeIndex.find(a, b, m)) {
      const p = ids[edges.loop[e]], q = ids[edges.loop[m]];
      if (p !== q) shared.add(polygonPairKey(p, q));
    }
  }
  return shared;
}

interface PolygonEntry {
  /** Index among all polygons of the level (see polygonIds). */
  id: number;
  sector: number;
  polygon: number;
  shape: Polygon;
  box: Box;
  edgeCount: number;
  /** Built on first use for polygons with many edges. */
  locator?: BandLocator;
  /** Vertices and edge midpoints sorted by x; built on first use for polygons with many edges. */
  points?: { xs: Float64Array; ys: Float64Array };
}

/** The vertices and edge midpoints of a polygon, sorted by x. */
function sortedPoints(doc: LevelDocument, shape: Polygon, edgeCount: number): { xs: Float64Array; ys: Float64Array } {
  const px = new Float64Array(2 * edgeCount), py = new Float64Array(2 * edgeCount);
  let i = 0;
  for (let l = -1; l < shape.holes.length; l++) {
    const loop = l < 0 ? shape.outer : shape.holes[l];
    const n = loop.length;
    for (let k = 0; k < n; k++) {
      const p = doc.vertices[loop[k]];
      const q = doc.vertices[loop[k + 1 === n ? 0 : k + 1]];
      px[i] = p.x; py[i++] = p.y;
      px[i] = (p.x + q.x) / 2; py[i++] = (p.y + q.y) / 2;
    }
  }
  const order = Array.from({ length: i }, (_, k) => k).sort((a, b) => px[a] - px[b]);
  const xs = new Float64Array(i), ys = new Float64Array(i);
  order.forEach((k, rank) => {
    xs[rank] = px[k];
    ys[rank] = py[k];
  });
  return { xs, ys };
}

/** Polygons with more edges than this get a band locator for point queries. */
const LOCATOR_MIN_EDGES = 32;

/**
 * Point-in-polygon in time proportional to the edges near the point's y: the
 * polygon's y range is cut into horizontal bands, each listing the edges whose
 * y range meets it. Same even-odd, half-open rule as geometry.ts.
 */
class BandLocator {
  private readonly ax: Int32Array;
  private readonly ay: Int32Array;
  private readonly bx: Int32Array;
  private readonly by: Int32Array;
  private readonly bandStart: Int32Array;
  private readonly bandEdges: Int32Array;
  private readonly minY: number;
  private readonly scale: number;
  private readonly bands: number;

  constructor(doc: LevelDocument, shape: Polygon, box: Box, edgeCount: number) {
    const ax = (this.ax = new Int32Array(edgeCount));
    const ay = (this.ay = new Int32Array(edgeCount));
    const bx = (this.bx = new Int32Array(edgeCount));
    const by = (this.by = new Int32Array(edgeCount));
    let e = 0;
    for (const loop of [shape.outer, ...shape.holes]) {
      const n = loop.length;
      for (let k = 0; k < n; k++, e++) {
        const p = doc.vertices[loop[k]];
        const q = doc.vertices[loop[k + 1 === n ? 0 : k + 1]];
        ax[e] = p.x; ay[e] = p.y; bx[e] = q.x; by[e] = q.y;
      }
    }
    this.bands = Math.max(1, Math.ceil(edgeCount / 4));
    this.minY = box.minY;
    this.scale = this.bands / (box.maxY - box.minY + 1);
    // Clamped: a hole reaching outside its outer loop (already an error) must not index out of range.
    const band = (y: number) => Math.min(this.bands - 1, Math.max(0, Math.floor((y - this.minY) * this.scale)));
    const start = (this.bandStart = new Int32Array(this.bands + 1));
    for (let i = 0; i < edgeCount; i++) {
      const last = band(Math.max(ay[i], by[i]));
      for (let b = band(Math.min(ay[i], by[i])); b <= last; b++) start[b + 1]++;
    }
    for (let b = 0; b < this.bands; b++) start[b + 1] += start[b];
    const fill = start.slice(0, this.bands);
    const items = (this.bandEdges = new Int32Array(start[this.bands]));
    for (let i = 0; i < edgeCount; i++) {
      const last = band(Math.max(ay[i], by[i]));
      for (let b = band(Math.min(ay[i], by[i])); b <= last; b++) items[fill[b]++] = i;
    }
  }

  /** Whether (px, py), already known to lie inside the polygon's box, is strictly inside. */
  strictlyInside(px: number, py: number): boolean {
    const b = Math.floor((py - this.minY) * this.scale);
    const { ax, ay, bx, by, bandEdges } = this;
    let parity = 0;
    for (let m = this.bandStart[b], end = this.bandStart[b + 1]; m < end; m++) {
      const i = bandEdges[m];
      const x0 = ax[i], y0 = ay[i], x1 = bx[i], y1 = by[i];
      const side = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0);
      if (side === 0 && px >= Math.min(x0, x1) && px <= Math.max(x0, x1) && py >= Math.min(y0, y1) && py <= Math.max(y0, y1)) return false;
      if (y0 <= py && y1 > py && side > 0) parity ^= 1;
      else if (y1 <= py && y0 > py && side < 0) parity ^= 1;
    }
    return parity === 1;
  }
}

/**
 * Finds sector polygons that share no edge and whose interiors overlap without
 * their edges crossing properly (one inside another, or crossing only through
 * vertices): a vertex or edge midpoint of one lies strictly inside the other.
 */
function checkContainment(
  doc: LevelDocument,
  loops: LoopRef[],
  sound: Uint8Array,
  overlapping: Set<number>,
  shared: Set<number>,
  report: ProblemReport,
): void {
  const entries: PolygonEntry[] = [];
  let usable = true;
  let id = -1;
  loops.forEach((ref, loopIndex) => {
    if (ref.hole < 0) id++;
    if (ref.hole < 0) {
      usable = sound[loopIndex] === 1;
      if (usable) {
        const shape = doc.sectors[ref.sector].polygons[ref.polygon];
        let edgeCount = shape.outer.length;
        for (const hole of shape.holes) edgeCount += hole.length;
        entries.push({ id, sector: ref.sector, polygon: ref.polygon, shape, box: loopBounds(doc.vertices, shape.outer), edgeCount });
      }
    } else if (!sound[loopIndex] && usable) {
      entries.pop();
      usable = false;
    }
  });
  // Sort and sweep on x: only polygons whose x ranges overlap are compared.
  entries.sort((p, q) => p.box.minX - q.box.minX);
  for (let e = 0; e < entries.length; e++) {
    const entry = entries[e];
    for (let o = e + 1; o < entries.length && entries[o].box.minX < entry.box.maxX; o++) {
      const other = entries[o];
      if (!(entry.box.minY < other.box.maxY && other.box.minY < entry.box.maxY)) continue;
      // Polygons sharing an edge meet there from opposite sides (the same
      // side is edge-same-direction); any overlap elsewhere would need their
      // edges to cross, which checkCrossings reports.
      if (shared.has(polygonPairKey(entry.id, other.id))) continue;
      const pairKey = sectorPairKey(entry.sector, other.sector);
      if (overlapping.has(pairKey)) continue;
      const at = pointStrictlyInside(doc, entry, other) ?? pointStrictlyInside(doc, other, entry);
      if (!at) continue;
      overlapping.add(pairKey);
      const [inner, outer] = at.inner === entry ? [entry, other] : [other, entry];
      const message =
        inner.sector === outer.sector
          ? `Sector ${inner.sector}'s polygons ${inner.polygon} and ${outer.polygon} overlap: polygon ${inner.polygon} reaches inside polygon ${outer.polygon} at ${place(at.point)}. Merge them or move them apart.`
          : `Sectors ${inner.sector} and ${outer.sector} overlap: sector ${inner.sector} reaches inside sector ${outer.sector} at ${place(at.point)}. If sector ${inner.sector} should sit inside sector ${outer.sector}, cut a hole for it there; otherwise move it.`;
      report.add("overlapping-sectors", `$.sectors[${inner.sector}].polygons[${inner.polygon}]`, message, at.point);
    }
  }
}

/** A vertex or edge midpoint of `inner` strictly inside `outer`, if any. */
function pointStrictlyInside(doc: LevelDocument, inner: PolygonEntry, outer: PolygonEntry): { inner: PolygonEntry; point: Point } | undefined {
  const box = outer.box;
  if (!outer.locator && outer.edgeCount > LOCATOR_MIN_EDGES) outer.locator = new BandLocator(doc, outer.shape, box, outer.edgeCount);
  const locator = outer.locator;
  const test = (x: number, y: number) =>
    x > box.minX && x < box.maxX && y > box.minY && y < box.maxY &&
    (locator ? locator.strictlyInside(x, y) : pointInPolygon(x, y, doc.vertices, outer.shape) === "inside");
  if (inner.edgeCount > LOCATOR_MIN_EDGES) {
    // Many points: visit only those within the other polygon's x range.
    inner.points ??= sortedPoints(doc, inner.shape, inner.edgeCount);
    const { xs, ys } = inner.points;
    let low = 0, high = xs.length;
    while (low < high) {
      const mid = (low + high) >> 1;
      if (xs[mid] <= box.minX) low = mid + 1;
      else high = mid;
    }
    for (let i = low; i < xs.length && xs[i] < box.maxX; i++) {
      if (test(xs[i], ys[i])) return { inner, point: { x: Math.round(xs[i]), y: Math.round(ys[i]) } };
    }
    return undefined;
  }
  const shape = inner.shape;
  for (let l = -1; l < shape.holes.length; l++) {
    const loop = l < 0 ? shape.outer : shape.holes[l];
    const n = loop.length;
    for (let k = 0; k < n; k++) {
      const p = doc.vertices[loop[k]];
      const q = doc.vertices[loop[k + 1 === n ? 0 : k + 1]];
      if (test(p.x, p.y)) return { inner, point: { x: p.x, y: p.y } };
      const mx = (p.x + q.x) / 2, my = (p.y + q.y) / 2;
      if (test(mx, my)) return { inner, point: { x: Math.round(mx), y: Math.round(my) } };
    }
  }
  return undefined;
}
