// The plane check of the validator: no loop touches or crosses itself, no two
// loops cross, every hole lies inside its outer loop, and no two polygons share
// floor space. One sweep (sweep.ts) over the loop edges decides all of it in
// O(n log n) for n loop edges, with exact integer predicates (geometry.ts).
//
// How overlap is seen without comparing polygons: every segment knows whose
// floor lies just below it and just above it (its "claims": the polygon whose
// interior is on that side, or none). Identical segments (a portal walked by
// two sectors) are one segment with both claims. Walking up any vertical
// line, the floor you stand on changes only where you cross a segment, so in
// a valid level two segments that are neighbours in the sweep's status always
// agree about the floor between them: the lower one's claim above equals the
// upper one's claim below, and nothing is claimed below the lowest or above
// the highest. Any disagreement is an overlap, a hole outside its outer loop,
// or a loop folded over itself; checking the neighbour pairs that each event
// creates finds the first such disagreement (or crossing) before the status
// order can go wrong. Past the first crossing the order is no longer
// trustworthy, so after it only crossings themselves (checked exactly) and
// self-touches are reported.

import type { LevelDocument } from "./types";
import { cross, segmentContact } from "./geometry";
import { PROBLEMS_PER_CODE, type ProblemReport, sectorLabel, sectorsLabel } from "./problems";
import { type LoopEdges, type LoopRef, loopPath } from "./topology";
import { type SweepVisit, type WorkBudget, sweep } from "./sweep";
import { MAX_COORDINATE } from "./types";

interface Point {
  x: number;
  y: number;
}

const POSITION_OFFSET = MAX_COORDINATE;
const POSITION_SCALE = 2 ** 22;

/** Sector or loop pairs remembered for reporting once; past this many, reporting stops (with a summary). */
const REPORTED_PAIRS = PROBLEMS_PER_CODE;

/**
 * Steps the sweep goes on for after its first problem, to list more. A valid
 * level never gets here; an invalid one costs at most this much more than the
 * sweep up to its first problem.
 */
const LISTING_STEPS = 4_000_000;

function place(p: Point): string {
  return `(${p.x}, ${p.y})`;
}

/**
 * Runs the plane check over the sound loops (and only polygons whose outer
 * loop is sound). Returns, per loop, whether it touches or crosses itself or
 * another loop (the winding check skips those).
 */
export function checkPlanarity(
  doc: LevelDocument,
  loops: LoopRef[],
  edges: LoopEdges,
  firstUser: Int32Array,
  reversed: Uint8Array,
  sound: Uint8Array,
  canonical: Int32Array | undefined,
  label: (ref: LoopRef) => string,
  report: ProblemReport,
  budget: WorkBudget,
): Uint8Array {
  return new PlaneCheck(doc, loops, edges, firstUser, reversed, sound, canonical, label, report, budget).run();
}

class PlaneCheck {
  readonly crossed: Uint8Array;
  /** Per loop: the polygon's index among all polygons of the level. */
  private readonly polygonOfLoop: Int32Array;
  /** Per polygon: a problem involving it has been reported, so its claims are no longer trusted. */
  private readonly poisoned: Uint8Array;
  private readonly holeReported: Uint8Array;
  private readonly reportedSectorPairs = new Set<number>();
  private readonly reportedLoopPairs = new Set<number>();
  /** Once true, the status order may be wrong: claims are no longer compared. */
  private crossingFound = false;
  /** The budget reading at which the sweep stops listing problems (set at the first one), or -1. */
  private stopAt = -1;

  // Included loop edges ("members"), each with its loop, position and the group it belongs to.
  private memberCount = 0;
  private memberEdge!: Int32Array;
  private memberLoop!: Int32Array;
  private memberPos!: Int32Array;
  /** +1 when the member's floor is above (left of) its group's left-to-right direction, -1 below. */
  private memberSide!: Int8Array;
  // Groups: distinct segments (identical loop edges merged), the sweep's items.
  private groupCount = 0;
  private groupStart!: Int32Array;
  private groupMembers!: Int32Array;
  /** The member whose floor is just below / above the group, or -1. */
  private floorBelow!: Int32Array;
  private floorAbove!: Int32Array;
  private gx0!: Int32Array;
  private gy0!: Int32Array;
  private gx1!: Int32Array;
  private gy1!: Int32Array;
  /** The (canonical) vertices at each group's left and right end. */
  private gv0!: Int32Array;
  private gv1!: Int32Array;
  private started!: Int32Array;
  private event = 0;
  /** Per loop, scratch: half-edges counted at the current event. */
  private readonly halfEdges: Int32Array;
  private readonly halfEdgePos: Int32Array;
  private readonly touchedLoops: number[] = [];

  constructor(
    private readonly doc: LevelDocument,
    private readonly loops: LoopRef[],
    private readonly edges: LoopEdges,
    /** Per loop edge, the first loop edge between the same two places (PairIndex.chains). */
    private readonly firstUser: Int32Array,
    /** Per loop, whether it is wound against the convention (topology.ts reversedLoops). */
    private readonly reversed: Uint8Array,
    private readonly sound: Uint8Array,
    private readonly canonical: Int32Array | undefined,
    private readonly label: (ref: LoopRef) => string,
    private readonly report: ProblemReport,
    private readonly budget: WorkBudget,
  ) {
    this.crossed = new Uint8Array(loops.length);
    this.polygonOfLoop = new Int32Array(loops.length);
    let polygon = -1;
    for (let l = 0; l < loops.length; l++) {
      if (loops[l].hole < 0) polygon++;
      this.polygonOfLoop[l] = polygon;
    }
    this.poisoned = new Uint8Array(polygon + 1);
    this.holeReported = new Uint8Array(loops.length);
    this.halfEdges = new Int32Array(loops.length);
    this.halfEdgePos = new Int32Array(loops.length);
  }

  run(): Uint8Array {
    this.collectMembers();
    this.checkFoldBacks();
    if (this.memberCount === 0) return this.crossed;
    this.buildGroups();
    const events = this.buildEvents();
    this.started = new Int32Array(this.groupCount);
    sweep(
      {
        count: this.groupCount,
        ax: this.gx0,
        ay: this.gy0,
        bx: this.gx1,
        by: this.gy1,
        first: events.first,
        last: events.last,
        claimBelow: events.claimBelow,
        claimAbove: events.claimAbove,
      },
      events,
      this.budget,
      (visit) => this.visit(visit) && (this.stopAt < 0 || this.budget.used < this.stopAt),
    );
    return this.crossed;
  }

  // -------------------------------------------------------------------------
  // Building the segments

  /** The edges of sound loops whose polygon's outer loop is sound. */
  private collectMembers(): void {
    const { loops, sound, edges } = this;
    const included = new Uint8Array(loops.length);
    let outerSound = false,
      count = 0;
    for (let l = 0; l < loops.length; l++) {
      if (loops[l].hole < 0) outerSound = sound[l] === 1;
      if (outerSound && sound[l]) {
        included[l] = 1;
        count += loops[l].loop.length;
      }
    }
    this.memberCount = count;
    this.memberEdge = new Int32Array(count);
    this.memberLoop = new Int32Array(count);
    this.memberPos = new Int32Array(count);
    let m = 0;
    for (let l = 0; l < loops.length; l++) {
      if (!included[l]) continue;
      const first = loops[l].firstEdge,
        n = loops[l].loop.length;
      for (let k = 0; k < n; k++, m++) {
        this.memberEdge[m] = first + k;
        this.memberLoop[m] = l;
        this.memberPos[m] = k;
      }
    }
    this.budget.spend(edges.count, "collecting the loop edges");
  }

  /** Adjacent edges folding back over each other (a→b→c with c on the ray b→a). */
  private checkFoldBacks(): void {
    const v = this.doc.vertices;
    for (let m = 0; m < this.memberCount; m++) {
      const l = this.memberLoop[m],
        ref = this.loops[l];
      const n = ref.loop.length,
        k = this.memberPos[m];
      const u = v[ref.loop[k]],
        w = v[ref.loop[(k + 1) % n]],
        x = v[ref.loop[(k + 2) % n]];
      if (this.crossed[l]) continue;
      if (cross(u.x, u.y, w.x, w.y, x.x, x.y) === 0 && (u.x - w.x) * (x.x - w.x) + (u.y - w.y) * (x.y - w.y) > 0) {
        this.selfTouch(l, { x: w.x, y: w.y }, k, (k + 1) % n);
      }
    }
  }

  /** Merges identical segments (same places, either direction) into groups and gives each its floor claims. */
  private buildGroups(): void {
    const { memberCount, edges, doc } = this;
    const reversed = this.reversed;
    const from = new Int32Array(memberCount),
      to = new Int32Array(memberCount);
    const canonical = this.canonical,
      memberEdge = this.memberEdge;
    for (let m = 0; m < memberCount; m++) {
      const e = memberEdge[m];
      from[m] = canonical ? canonical[edges.from[e]] : edges.from[e];
      to[m] = canonical ? canonical[edges.to[e]] : edges.to[e];
    }
    // Members are in edge order, so a place pair's first included member leads its group.
    const groupOfFirstUser = new Int32Array(edges.count).fill(-1);
    const groupOf = new Int32Array(memberCount);
    let groups = 0;
    for (let m = 0; m < memberCount; m++) {
      const root = this.firstUser[this.memberEdge[m]];
      if (groupOfFirstUser[root] < 0) groupOfFirstUser[root] = groups++;
      groupOf[m] = groupOfFirstUser[root];
    }
    this.budget.spend(memberCount * 2, "grouping the loop edges");
    this.groupCount = groups;
    const start = (this.groupStart = new Int32Array(groups + 1));
    for (let m = 0; m < memberCount; m++) start[groupOf[m] + 1]++;
    for (let g = 0; g < groups; g++) start[g + 1] += start[g];
    const fill = start.slice(0, groups);
    const members = (this.groupMembers = new Int32Array(memberCount));
    for (let m = 0; m < memberCount; m++) members[fill[groupOf[m]]++] = m;

    const gx0 = (this.gx0 = new Int32Array(groups)),
      gy0 = (this.gy0 = new Int32Array(groups));
    const gx1 = (this.gx1 = new Int32Array(groups)),
      gy1 = (this.gy1 = new Int32Array(groups));
    const below = (this.floorBelow = new Int32Array(groups).fill(-1));
    const above = (this.floorAbove = new Int32Array(groups).fill(-1));
    const side = (this.memberSide = new Int8Array(memberCount));
    const gv0 = (this.gv0 = new Int32Array(groups)),
      gv1 = (this.gv1 = new Int32Array(groups));
    const v = doc.vertices;
    for (let g = 0; g < groups; g++) {
      const lead = members[start[g]];
      const p = v[from[lead]],
        q = v[to[lead]];
      const leadForward = p.x < q.x || (p.x === q.x && p.y < q.y);
      const a = leadForward ? p : q,
        b = leadForward ? q : p;
      gx0[g] = a.x;
      gy0[g] = a.y;
      gx1[g] = b.x;
      gy1[g] = b.y;
      gv0[g] = leadForward ? from[lead] : to[lead];
      gv1[g] = leadForward ? to[lead] : from[lead];
      for (let k = start[g]; k < start[g + 1]; k++) {
        const m = members[k];
        // Same direction as the lead when it starts where the lead starts.
        const forward = from[m] === from[lead] ? leadForward : !leadForward;
        // A loop's floor is on the left of its effective direction.
        const up = forward !== (reversed[this.memberLoop[m]] === 1);
        side[m] = up ? 1 : -1;
        const claims = up ? above : below;
        const other = claims[g];
        if (other < 0) {
          claims[g] = m;
          continue;
        }
        // Two floors on one side of one segment: edge-same-direction or
        // edge-overused already says so, or one loop runs over itself.
        if (this.memberLoop[other] === this.memberLoop[m]) this.selfTouch(this.memberLoop[m], a, this.memberPos[other], this.memberPos[m]);
        this.poisonPolygon(this.polygonOfLoop[this.memberLoop[other]]);
        this.poisonPolygon(this.polygonOfLoop[this.memberLoop[m]]);
      }
      const up = above[g],
        down = below[g];
      if (up >= 0 && down >= 0 && this.memberLoop[up] === this.memberLoop[down]) {
        // One loop walks a segment both ways: it touches itself there.
        this.selfTouch(this.memberLoop[up], a, this.memberPos[up], this.memberPos[down]);
      } else if (up >= 0 && down >= 0 && this.polygonOfMember(up) === this.polygonOfMember(down)) {
        // A hole walking its outer loop's edge (or two holes sharing one) the
        // other way: the floor is on neither side, the hole is a notch.
        above[g] = below[g] = -1;
      }
    }
  }

  /**
   * Event points in lexicographic order: the (canonical) vertices at segment
   * ends, one place each, and each group's first and last event.
   */
  private buildEvents() {
    const groups = this.groupCount,
      vertices = this.doc.vertices;
    const eventOf = new Int32Array(vertices.length).fill(-1);
    let count = 0;
    for (let g = 0; g < groups; g++) {
      for (const vertex of [this.gv0[g], this.gv1[g]]) if (eventOf[vertex] < 0) eventOf[vertex] = count++;
    }
    // Sort the places natively; the canonical vertices have distinct places, so a key names one vertex.
    const keys = new Float64Array(count),
      owner = new Int32Array(count);
    for (let vertex = 0; vertex < vertices.length; vertex++) {
      const e = eventOf[vertex];
      if (e < 0) continue;
      keys[e] = (vertices[vertex].x + POSITION_OFFSET) * POSITION_SCALE + (vertices[vertex].y + POSITION_OFFSET);
      owner[e] = vertex;
    }
    const order = new Float64Array(keys).sort();
    const x = new Float64Array(count),
      y = new Float64Array(count);
    for (let e = 0; e < count; e++) {
      const high = Math.floor(order[e] / POSITION_SCALE);
      x[e] = high - POSITION_OFFSET;
      y[e] = order[e] - high * POSITION_SCALE - POSITION_OFFSET;
    }
    // Renumber the vertices' events in sorted order (a binary search per event point).
    for (let e = 0; e < count; e++) {
      let low = 0,
        high = count - 1;
      while (low < high) {
        const mid = (low + high) >> 1;
        if (order[mid] < keys[e]) low = mid + 1;
        else high = mid;
      }
      eventOf[owner[e]] = low;
    }
    const first = new Int32Array(groups),
      last = new Int32Array(groups);
    const claimBelow = new Int32Array(groups),
      claimAbove = new Int32Array(groups);
    for (let g = 0; g < groups; g++) {
      first[g] = eventOf[this.gv0[g]];
      last[g] = eventOf[this.gv1[g]];
      claimBelow[g] = this.floorBelow[g] >= 0 ? this.polygonOfMember(this.floorBelow[g]) : -1;
      claimAbove[g] = this.floorAbove[g] >= 0 ? this.polygonOfMember(this.floorAbove[g]) : -1;
    }
    this.budget.spend(groups + count * 24, "sorting the event points");
    return { count, x, y, first, last, claimBelow, claimAbove };
  }

  // -------------------------------------------------------------------------
  // At each event

  /** Checks one event; returns whether to go on. */
  private visit(v: SweepVisit): boolean {
    this.event = v.event;
    const p = { x: v.x, y: v.y };
    // Crossings first: a crossing explains a disagreement of claims next to it.
    for (let pass = 0; pass < 2; pass++) {
      let lower = v.below;
      for (let k = 0; k <= v.blockCount; k++) {
        const upper = k < v.blockCount ? v.block[k] : v.above;
        if (pass === 0) this.checkCrossing(lower, upper);
        else this.checkClaims(lower, upper, p, v.started);
        lower = upper;
      }
    }
    this.checkHalfEdges(v, p);
    return true;
  }

  /** Whether neighbours g (lower) and h (upper) in the status cross; -1 is the open plane below or above everything. */
  private checkCrossing(g: number, h: number): void {
    if (g < 0 || h < 0) return;
    const contact = segmentContact(this.gx0[g], this.gy0[g], this.gx1[g], this.gy1[g], this.gx0[h], this.gy0[h], this.gx1[h], this.gy1[h]);
    if (contact === "proper") this.reportGroupCrossing(g, h);
  }

  /** Whether neighbours g (lower) and h (upper) agree about the floor between them. */
  private checkClaims(g: number, h: number, p: Point, started: Int32Array): void {
    if (this.crossingFound) return;
    const claimAbove = g >= 0 ? this.floorAbove[g] : -1;
    const claimBelow = h >= 0 ? this.floorBelow[h] : -1;
    const polygonAbove = claimAbove >= 0 ? this.polygonOfMember(claimAbove) : -1;
    const polygonBelow = claimBelow >= 0 ? this.polygonOfMember(claimBelow) : -1;
    if (polygonAbove === polygonBelow) return;
    if (this.anyPoisoned(g) || this.anyPoisoned(h)) return;
    this.reportDisagreement(g, h, claimAbove, claimBelow, p, started);
    this.poisonGroup(g);
    this.poisonGroup(h);
  }

  /**
   * The floor between neighbours g and h is claimed differently by the two:
   * g says `claimAbove` (a member, or -1 for none), h says `claimBelow`.
   */
  private reportDisagreement(g: number, h: number, claimAbove: number, claimBelow: number, p: Point, started: Int32Array): void {
    const isHole = (m: number) => m >= 0 && this.loops[this.memberLoop[m]].hole >= 0;
    // A hole claiming its polygon's floor where another sector's floor, or none, is.
    if (claimBelow >= 0 && isHole(claimBelow)) return this.holeOutside(claimBelow, p);
    if (claimAbove >= 0 && claimBelow >= 0 && isHole(claimAbove)) return this.holeOutside(claimAbove, p);
    let inner: number, outer: number;
    if (claimAbove >= 0 && claimBelow >= 0) {
      // The segment that starts here is the one reaching into the other's floor.
      const gNew = g >= 0 && started[g] === this.event + 1,
        hNew = h >= 0 && started[h] === this.event + 1;
      [inner, outer] = gNew && !hNew ? [claimAbove, claimBelow] : [claimBelow, claimAbove];
    } else if (claimAbove >= 0) {
      // h's boundary lies inside g's floor.
      inner = h >= 0 ? this.floorAbove[h] : -1;
      outer = claimAbove;
    } else {
      // g's boundary lies inside h's floor.
      inner = g >= 0 ? this.floorBelow[g] : -1;
      outer = claimBelow;
    }
    if (inner < 0 || outer < 0) return this.floorClash(inner >= 0 ? inner : outer, p);
    if (this.polygonOfMember(inner) === this.polygonOfMember(outer)) {
      if (isHole(inner)) return this.holeOutside(inner, p);
      if (isHole(outer)) return this.holeOutside(outer, p);
      return this.selfTouch(this.memberLoop[inner], p, this.memberPos[inner], this.memberPos[outer]);
    }
    this.reportOverlap(inner, outer, p);
  }

  /** A loop meeting the event point with more than two of its edge ends touches itself there. */
  private checkHalfEdges(v: SweepVisit, p: Point): void {
    for (let k = v.endingStart; k < v.endingEnd; k++) this.countHalfEdges(v.ending[k], 1, p);
    for (let k = 0; k < v.blockCount; k++) this.countHalfEdges(v.block[k], v.started[v.block[k]] === v.event + 1 ? 1 : 2, p);
    const touched = this.touchedLoops;
    this.budget.spend(touched.length, "counting edge ends");
    for (let k = 0; k < touched.length; k++) this.halfEdges[touched[k]] = 0;
    touched.length = 0;
  }

  /** Counts group g's edge ends at the event point (2 for a group passing through it) per loop. */
  private countHalfEdges(g: number, times: number, p: Point): void {
    const count = this.halfEdges;
    for (let k = this.groupStart[g]; k < this.groupStart[g + 1]; k++) {
      const m = this.groupMembers[k],
        l = this.memberLoop[m];
      if (count[l] === 0) {
        this.touchedLoops.push(l);
        this.halfEdgePos[l] = this.memberPos[m];
      }
      count[l] += times;
      if (count[l] > 2 && !this.crossed[l]) this.selfTouch(l, p, this.halfEdgePos[l], this.memberPos[m]);
    }
  }

  // -------------------------------------------------------------------------
  // Reporting

  private polygonOfMember(m: number): number {
    return this.polygonOfLoop[this.memberLoop[m]];
  }

  private poisonPolygon(polygon: number): void {
    this.poisoned[polygon] = 1;
    this.problemFound();
  }

  /** Starts the countdown of listing steps at the first problem. */
  private problemFound(): void {
    if (this.stopAt < 0) this.stopAt = this.budget.used + LISTING_STEPS;
  }

  private poisonGroup(g: number): void {
    if (g < 0) return;
    this.problemFound();
    for (let k = this.groupStart[g]; k < this.groupStart[g + 1]; k++) this.poisoned[this.polygonOfMember(this.groupMembers[k])] = 1;
  }

  private anyPoisoned(g: number): boolean {
    if (g < 0) return false;
    for (let k = this.groupStart[g]; k < this.groupStart[g + 1]; k++) if (this.poisoned[this.polygonOfMember(this.groupMembers[k])]) return true;
    return false;
  }

  private selfTouch(l: number, at: Point, first: number, second: number): void {
    if (this.crossed[l]) return;
    this.crossed[l] = 1;
    this.poisonPolygon(this.polygonOfLoop[l]);
    const ref = this.loops[l];
    const [i, j] = first < second ? [first, second] : [second, first];
    this.report.add(
      "self-intersecting-loop",
      () => loopPath(ref),
      () =>
        `${this.label(ref)} touches or crosses itself at about ${place(at)} (its edges at positions ${i} and ${j}); a loop must be simple. Reorder its vertices or split it into separate loops.`,
      at,
    );
  }

  private holeOutside(m: number, p: Point): void {
    const l = this.memberLoop[m];
    if (this.holeReported[l] || this.crossed[l]) return;
    this.holeReported[l] = 1;
    const ref = this.loops[l];
    const e = this.memberEdge[m];
    const v = this.doc.vertices;
    const vertex = [this.edges.from[e], this.edges.to[e]].find((index) => v[index].x === p.x && v[index].y === p.y);
    const where = vertex === undefined ? `reaches outside its outer loop at about ${place(p)}` : `has vertex ${vertex} at ${place(p)} outside its outer loop`;
    this.report.add(
      "hole-outside-outer",
      () => loopPath(ref),
      () =>
        `${this.sector(ref.sector)}'s hole ${ref.hole} ${where}; a hole must lie inside its outer loop. Move the hole inside or make it a separate polygon.`,
      p,
    );
  }

  /** `inner`'s polygon reaches into the floor of `outer`'s polygon at p, without edges crossing. */
  private reportOverlap(inner: number, outer: number, p: Point): void {
    const a = this.loops[this.memberLoop[inner]],
      b = this.loops[this.memberLoop[outer]];
    if (!this.rememberSectorPair(a.sector, b.sector)) return;
    const message =
      a.sector === b.sector
        ? `${this.sector(a.sector)}'s polygons ${a.polygon} and ${b.polygon} overlap: polygon ${a.polygon} reaches inside polygon ${b.polygon} at ${place(p)}. Merge them or move them apart.`
        : `${sectorsLabel(this.doc.sectors, [a.sector, b.sector], true, " and ")} overlap: sector ${a.sector} reaches inside sector ${b.sector} at ${place(p)}. If sector ${a.sector} should sit inside sector ${b.sector}, cut a hole for it there; otherwise move it.`;
    this.report.add("overlapping-sectors", () => `$.sectors[${a.sector}].polygons[${a.polygon}]`, message, p);
  }

  /** A polygon's boundary where the floor is not what its neighbours say (seen from one side only). */
  private floorClash(m: number, p: Point): void {
    const ref = this.loops[this.memberLoop[m]];
    if (ref.hole >= 0) return this.holeOutside(m, p);
    if (!this.rememberSectorPair(ref.sector, ref.sector)) return;
    this.report.add(
      "overlapping-sectors",
      () => `$.sectors[${ref.sector}].polygons[${ref.polygon}]`,
      () =>
        `${this.sector(ref.sector)} overlaps other floor space at about ${place(p)}, where its boundary meets others without shared edges; move vertices so sectors meet only along shared edges.`,
      p,
    );
  }

  /** How messages name sector `index` (with its name when it has one). */
  private sector(index: number, start = true): string {
    return sectorLabel(this.doc.sectors, index, start);
  }

  /** Whether the sector pair is new (and then remembers it); false once enough pairs are reported. */
  private rememberSectorPair(a: number, b: number): boolean {
    const key = a < b ? a * 2 ** 21 + b : b * 2 ** 21 + a;
    if (this.reportedSectorPairs.has(key)) return false;
    if (this.reportedSectorPairs.size >= REPORTED_PAIRS) {
      this.report.truncate("overlapping-sectors");
      return false;
    }
    this.reportedSectorPairs.add(key);
    return true;
  }

  /** Reports the crossing of two groups for each pair of their loops (a few members at most each). */
  private reportGroupCrossing(g: number, h: number): void {
    this.crossingFound = true;
    this.poisonGroup(g);
    this.poisonGroup(h);
    const at = crossingPoint(this.gx0[g], this.gy0[g], this.gx1[g], this.gy1[g], this.gx0[h], this.gy0[h], this.gx1[h], this.gy1[h]);
    const endG = Math.min(this.groupStart[g + 1], this.groupStart[g] + 3),
      endH = Math.min(this.groupStart[h + 1], this.groupStart[h] + 3);
    for (let i = this.groupStart[g]; i < endG; i++) {
      for (let j = this.groupStart[h]; j < endH; j++) {
        const mi = this.groupMembers[i],
          mj = this.groupMembers[j];
        const li = this.memberLoop[mi],
          lj = this.memberLoop[mj];
        if (li === lj) {
          this.selfTouch(li, at, this.memberPos[mi], this.memberPos[mj]);
          continue;
        }
        const [low, high] = li < lj ? [mi, mj] : [mj, mi];
        this.reportCrossing(low, high, at);
      }
    }
  }

  /** One proper crossing between edges of two different loops, reported once per sector or loop pair. */
  private reportCrossing(firstMember: number, secondMember: number, at: Point): void {
    const firstLoop = this.memberLoop[firstMember],
      secondLoop = this.memberLoop[secondMember];
    const first = this.loops[firstLoop],
      second = this.loops[secondLoop];
    const firstPos = this.memberPos[firstMember],
      secondPos = this.memberPos[secondMember];
    const where = `at about ${place(at)} (${this.label(first)} position ${firstPos}, ${this.label(second).replace(/^S/, "s")} position ${secondPos})`;
    const path = `${loopPath(first)}[${firstPos}]`;
    if (first.sector !== second.sector) {
      if (!this.rememberSectorPair(first.sector, second.sector)) return;
      this.report.add(
        "overlapping-sectors",
        path,
        () =>
          `${sectorsLabel(this.doc.sectors, [first.sector, second.sector], true, " and ")} overlap: their edges cross ${where}. Sectors must not share floor space; move vertices so the boundaries meet at shared vertices instead.`,
        at,
      );
      return;
    }
    const key = firstLoop * 2 ** 22 + secondLoop;
    if (this.reportedLoopPairs.has(key)) return;
    this.crossed[firstLoop] = 1;
    this.crossed[secondLoop] = 1;
    const code = first.polygon !== second.polygon ? "overlapping-sectors" : first.hole < 0 || second.hole < 0 ? "hole-outside-outer" : "self-intersecting-loop";
    if (this.reportedLoopPairs.size >= REPORTED_PAIRS) {
      this.report.truncate(code);
      return;
    }
    this.reportedLoopPairs.add(key);
    if (first.polygon !== second.polygon) {
      this.report.add(
        "overlapping-sectors",
        path,
        () =>
          `${this.sector(first.sector)}'s polygons ${first.polygon} and ${second.polygon} overlap: their edges cross ${where}. Merge them into one polygon or move them apart.`,
        at,
      );
    } else if (first.hole < 0 || second.hole < 0) {
      const hole = first.hole < 0 ? second : first;
      this.report.add(
        "hole-outside-outer",
        () => `${loopPath(hole)}`,
        () =>
          `${this.sector(first.sector)}'s hole ${hole.hole} crosses its outer loop ${where}; a hole must lie inside its outer loop. Move the hole's vertices inside.`,
        at,
      );
    } else {
      this.report.add(
        "self-intersecting-loop",
        path,
        () =>
          `${this.sector(first.sector)}'s holes ${first.hole} and ${second.hole} cross each other ${where}; holes must not overlap. Merge them into one hole.`,
        at,
      );
    }
  }
}

/** Where two properly crossing segments a–b and c–d meet, rounded to map units (for `at` only). */
function crossingPoint(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): Point {
  const d1 = cross(cx, cy, dx, dy, ax, ay);
  const d2 = cross(cx, cy, dx, dy, bx, by);
  const t = d1 / (d1 - d2);
  return { x: Math.round(ax + t * (bx - ax)), y: Math.round(ay + t * (by - ay)) };
}
