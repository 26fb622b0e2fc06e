// The drag preview's local check: the blocking problems a pure vertex move
// can cause (zero-length edges, vertices dropped on others, crossings, loops
// turned inside out, holes leaving their outer loop, polygons overlapping),
// looked for only around the moved vertices. It reads the start document's
// EdgeIndex, so a preview costs time proportional to the moved edges and what
// lies near them, not to the level. The store still runs the full validator
// on commit; this only decides whether a preview is flagged.

import { cross, pointInPolygon, sectorLabel, sectorsLabel, segmentContact, type LevelDocument, type Problem, type ProblemCode } from "../level";
import { PROBLEM_SEVERITY } from "../level/problems";
import { edgeIndexOf, loopBox, type EdgeIndex } from "./edgeIndex";

/** More touched polygons than this and the caller should validate the whole document instead. */
export const LOCAL_CHECK_MAX_POLYGONS = 256;

/**
 * The blocking problems of `doc` (`start` with only the vertices in `moved`
 * displaced) that involve the moved vertices' edges. Compare the result with
 * `checkMove(start, start, moved)` to find what the move introduced.
 */
export function checkMove(start: LevelDocument, doc: LevelDocument, moved: readonly number[]): Problem[] {
  return new MoveCheck(edgeIndexOf(start), doc, moved).run();
}

/** How many polygons a move of these vertices touches (for choosing between the local and the full check). */
export function touchedPolygonCount(start: LevelDocument, moved: readonly number[]): number {
  const index = edgeIndexOf(start);
  const polygons = new Set<number>();
  for (const v of moved) for (const e of index.incident(v)) polygons.add(index.polygonOfLoop[index.loop[e]]);
  return polygons.size;
}

class MoveCheck {
  private readonly problems: Problem[] = [];
  private readonly isMoved: Uint8Array;
  private readonly touched: number[] = [];
  private readonly isTouched: Uint8Array;
  private readonly touchedLoops = new Set<number>();
  private readonly touchedPolygons = new Set<number>();
  /** Per loop: 0 not yet known, 1 sound, 2 unsound (fewer than 3 vertices or a zero-length edge). */
  private readonly soundness: Uint8Array;
  private readonly crossed = new Set<number>();
  private readonly reportedPairs = new Set<number>();

  constructor(
    private readonly index: EdgeIndex,
    private readonly doc: LevelDocument,
    private readonly moved: readonly number[],
  ) {
    this.isMoved = new Uint8Array(doc.vertices.length);
    for (const v of moved) this.isMoved[v] = 1;
    this.isTouched = new Uint8Array(index.count);
    for (const v of moved) {
      for (const e of index.incident(v)) {
        if (this.isTouched[e]) continue;
        this.isTouched[e] = 1;
        this.touched.push(e);
        this.touchedLoops.add(index.loop[e]);
        this.touchedPolygons.add(index.polygonOfLoop[index.loop[e]]);
      }
    }
    this.soundness = new Uint8Array(index.loops.length);
  }

  run(): Problem[] {
    this.zeroLengthEdges();
    this.duplicateVertices();
    this.crossings();
    this.winding();
    this.holes();
    this.containment();
    return this.problems;
  }

  private add(code: ProblemCode, message: string, at: { x: number; y: number }): void {
    this.problems.push({ code, severity: PROBLEM_SEVERITY[code], path: "$", message, at: { x: at.x, y: at.y } });
  }

  private point(v: number) {
    return this.doc.vertices[v];
  }

  private sound(l: number): boolean {
    if (!this.soundness[l]) {
      const loop = this.index.loops[l].loop;
      let ok = loop.length >= 3;
      for (let k = 0; ok && k < loop.length; k++) {
        const p = this.point(loop[k]),
          q = this.point(loop[(k + 1) % loop.length]);
        if (loop[k] === loop[(k + 1) % loop.length] || (p.x === q.x && p.y === q.y)) ok = false;
      }
      this.soundness[l] = ok ? 1 : 2;
    }
    return this.soundness[l] === 1;
  }

  private zeroLengthEdges(): void {
    for (const e of this.touched) {
      const a = this.index.from[e],
        b = this.index.to[e];
      const p = this.point(a),
        q = this.point(b);
      if (a !== b && p.x === q.x && p.y === q.y)
        this.add("zero-length-edge", `The edge from vertex ${a} to vertex ${b} would have zero length at (${p.x}, ${p.y}).`, p);
    }
  }

  private duplicateVertices(): void {
    const movedAt = new Map<number, number>();
    for (const v of this.moved) {
      const p = this.point(v);
      for (const u of this.index.verticesAt(p.x, p.y)) {
        if (u !== v && !this.isMoved[u]) this.add("duplicate-vertex", `Vertex ${v} would land on vertex ${u} at (${p.x}, ${p.y}).`, p);
      }
      const key = (p.x + 2 ** 21) * 2 ** 23 + (p.y + 2 ** 21);
      const other = movedAt.get(key);
      if (other === undefined) movedAt.set(key, v);
      else this.add("duplicate-vertex", `Vertex ${v} would land on vertex ${other} at (${p.x}, ${p.y}).`, p);
    }
  }

  /** Moved edges against the static edges near them (the start index) and against each other (a local grid). */
  private crossings(): void {
    const index = this.index;
    const cell = index.cell;
    const local = new Map<number, number[]>();
    for (const e of this.touched) {
      const p = this.point(index.from[e]),
        q = this.point(index.to[e]);
      const box = { minX: Math.min(p.x, q.x), minY: Math.min(p.y, q.y), maxX: Math.max(p.x, q.x), maxY: Math.max(p.y, q.y) };
      index.query(box, (f) => {
        if (!this.isTouched[f]) this.testPair(e, f);
      });
      const candidates = new Set<number>();
      for (let y = Math.floor(box.minY / cell); y <= Math.floor(box.maxY / cell); y++) {
        for (let x = Math.floor(box.minX / cell); x <= Math.floor(box.maxX / cell); x++) {
          const key = (x + 2 ** 21) * 2 ** 23 + (y + 2 ** 21);
          const list = local.get(key);
          if (list) {
            for (const f of list) candidates.add(f);
            list.push(e);
          } else local.set(key, [e]);
        }
      }
      for (const f of candidates) this.testPair(f, e);
    }
  }

  private testPair(e: number, f: number): void {
    const index = this.index;
    const le = index.loop[e],
      lf = index.loop[f];
    if (!this.sound(le) || !this.sound(lf)) return;
    const p = this.point(index.from[e]),
      q = this.point(index.to[e]);
    const r = this.point(index.from[f]),
      s = this.point(index.to[f]);
    if (Math.max(p.x, q.x) < Math.min(r.x, s.x) || Math.max(r.x, s.x) < Math.min(p.x, q.x)) return;
    if (Math.max(p.y, q.y) < Math.min(r.y, s.y) || Math.max(r.y, s.y) < Math.min(p.y, q.y)) return;
    if (le === lf) {
      if (this.crossed.has(le)) return;
      const n = index.loops[le].loop.length;
      const gap = (index.pos[f] - index.pos[e] + n) % n;
      let bad: boolean;
      if (gap === 1 || gap === n - 1) {
        // Adjacent edges share a vertex; they are bad only if they fold back over each other.
        const [first, second] = gap === 1 ? [e, f] : [f, e];
        const u = this.point(index.from[first]),
          v = this.point(index.to[first]),
          w = this.point(index.to[second]);
        bad = cross(u.x, u.y, v.x, v.y, w.x, w.y) === 0 && (u.x - v.x) * (w.x - v.x) + (u.y - v.y) * (w.y - v.y) > 0;
      } else {
        bad = segmentContact(p.x, p.y, q.x, q.y, r.x, r.y, s.x, s.y) !== "none";
      }
      if (!bad) return;
      this.crossed.add(le);
      const at = contactPoint(p, q, r, s);
      this.add("self-intersecting-loop", `${label(this.doc, index, le)} would touch or cross itself near (${at.x}, ${at.y}).`, at);
      return;
    }
    if (segmentContact(p.x, p.y, q.x, q.y, r.x, r.y, s.x, s.y) !== "proper") return;
    const key = le < lf ? le * 2 ** 22 + lf : lf * 2 ** 22 + le;
    if (this.reportedPairs.has(key)) return;
    this.reportedPairs.add(key);
    this.crossed.add(le);
    this.crossed.add(lf);
    const a = index.loops[le],
      b = index.loops[lf];
    const code: ProblemCode =
      a.sector !== b.sector || a.polygon !== b.polygon ? "overlapping-sectors" : a.hole < 0 || b.hole < 0 ? "hole-outside-outer" : "self-intersecting-loop";
    const at = contactPoint(p, q, r, s);
    this.add(code, `${label(this.doc, index, le)} would cross ${label(this.doc, index, lf).replace(/^S/, "s")} near (${at.x}, ${at.y}).`, at);
  }

  private winding(): void {
    for (const l of this.touchedLoops) {
      if (!this.sound(l) || this.crossed.has(l)) continue;
      const ref = this.index.loops[l];
      let area = 0;
      const loop = ref.loop;
      for (let k = 0; k < loop.length; k++) {
        const p = this.point(loop[k]),
          q = this.point(loop[(k + 1) % loop.length]);
        area += p.x * q.y - q.x * p.y;
      }
      if (area === 0 || ref.hole < 0 === area > 0) continue;
      this.add("wrong-winding", `${label(this.doc, this.index, l)} would turn inside out.`, this.point(loop[0]));
    }
  }

  private holes(): void {
    const index = this.index;
    for (const polygon of this.touchedPolygons) {
      const first = index.polygonFirstLoop[polygon];
      const outer = index.loops[first];
      if (!this.sound(first) || this.crossed.has(first)) continue;
      const shape = this.doc.sectors[outer.sector].polygons[outer.polygon];
      const [minX, minY, maxX, maxY] = loopBox(this.doc, shape.outer);
      for (let l = first + 1; l < first + index.polygonLoopCount[polygon]; l++) {
        if (!this.sound(l) || this.crossed.has(l)) continue;
        for (const v of index.loops[l].loop) {
          const p = this.point(v);
          const outside =
            p.x < minX ||
            p.x > maxX ||
            p.y < minY ||
            p.y > maxY ||
            pointInPolygon(p.x, p.y, this.doc.vertices, { outer: shape.outer, holes: [] }) === "outside";
          if (!outside) continue;
          this.add("hole-outside-outer", `${label(this.doc, index, l)} would have vertex ${v} outside its outer loop.`, p);
          break;
        }
      }
    }
  }

  /** Touched polygons against every polygon whose box meets theirs and that shares no edge with them. */
  private containment(): void {
    const index = this.index;
    const boxes = index.polygonBoxes;
    const boxOf = (p: number): ArrayLike<number> =>
      this.touchedPolygons.has(p) ? loopBox(this.doc, index.loops[index.polygonFirstLoop[p]].loop) : boxes.subarray(4 * p, 4 * p + 4);
    const done = new Set<number>();
    for (const p of this.touchedPolygons) {
      if (!this.polygonSound(p)) continue;
      const a = boxOf(p);
      const neighbours = this.sharingEdges(p);
      const test = (q: number) => {
        if (q === p || neighbours.has(q)) return;
        const b = boxOf(q);
        if (!(a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3])) return;
        const key = p < q ? p * 2 ** 22 + q : q * 2 ** 22 + p;
        if (done.has(key)) return;
        done.add(key);
        if (!this.polygonSound(q) || this.polygonCrossed(p) || this.polygonCrossed(q)) return;
        const at = this.pointInside(p, q, b) ?? this.pointInside(q, p, a);
        if (!at) return;
        const sp = index.loops[index.polygonFirstLoop[p]].sector,
          sq = index.loops[index.polygonFirstLoop[q]].sector;
        this.add("overlapping-sectors", `${sectorsLabel(this.doc.sectors, [sp, sq], true, " and ")} would overlap at (${at.x}, ${at.y}).`, at);
      };
      // Untouched polygons are where the start index has them; touched ones are compared directly.
      index.queryPolygons({ minX: a[0], minY: a[1], maxX: a[2], maxY: a[3] }, (q) => {
        if (!this.touchedPolygons.has(q)) test(q);
      });
      for (const q of this.touchedPolygons) test(q);
    }
  }

  private polygonSound(p: number): boolean {
    const first = this.index.polygonFirstLoop[p];
    for (let l = first; l < first + this.index.polygonLoopCount[p]; l++) if (!this.sound(l)) return false;
    return true;
  }

  private polygonCrossed(p: number): boolean {
    const first = this.index.polygonFirstLoop[p];
    for (let l = first; l < first + this.index.polygonLoopCount[p]; l++) if (this.crossed.has(l)) return true;
    return false;
  }

  /** Polygons that share a vertex pair with polygon p. */
  private sharingEdges(p: number): Set<number> {
    const index = this.index;
    const result = new Set<number>();
    const first = index.polygonFirstLoop[p];
    for (let l = first; l < first + index.polygonLoopCount[p]; l++) {
      const { loop } = index.loops[l];
      for (let k = 0; k < loop.length; k++) {
        const a = loop[k],
          b = loop[(k + 1) % loop.length];
        for (const e of index.incident(a)) {
          const f = index.from[e],
            t = index.to[e];
          if ((f === a && t === b) || (f === b && t === a)) result.add(index.polygonOfLoop[index.loop[e]]);
        }
      }
    }
    return result;
  }

  /** A vertex or edge midpoint of polygon `inner` strictly inside polygon `outer` (whose box is given), if any. */
  private pointInside(inner: number, outer: number, box: ArrayLike<number>): { x: number; y: number } | undefined {
    const index = this.index;
    const ref = index.loops[index.polygonFirstLoop[outer]];
    const shape = this.doc.sectors[ref.sector].polygons[ref.polygon];
    const vertices = this.doc.vertices;
    const test = (x: number, y: number) => x > box[0] && x < box[2] && y > box[1] && y < box[3] && pointInPolygon(x, y, vertices, shape) === "inside";
    const first = index.polygonFirstLoop[inner];
    for (let l = first; l < first + index.polygonLoopCount[inner]; l++) {
      const { loop } = index.loops[l];
      for (let k = 0; k < loop.length; k++) {
        const p = vertices[loop[k]],
          q = vertices[loop[(k + 1) % loop.length]];
        if (test(p.x, p.y)) return { x: p.x, y: p.y };
        const mx = (p.x + q.x) / 2,
          my = (p.y + q.y) / 2;
        if (test(mx, my)) return { x: Math.round(mx), y: Math.round(my) };
      }
    }
    return undefined;
  }
}

type XY = { x: number; y: number };

/**
 * Where segments p–q and r–s meet, rounded to whole units: their crossing,
 * or for segments along one line, the first end of r–s that lies on p–q.
 * (Naming the start of p–q instead once put a crossing at x ≈ 570 "near (0, 0)".)
 */
export function contactPoint(p: XY, q: XY, r: XY, s: XY): XY {
  const dx = q.x - p.x,
    dy = q.y - p.y,
    ex = s.x - r.x,
    ey = s.y - r.y;
  const denominator = dx * ey - dy * ex;
  if (denominator !== 0) {
    const t = Math.min(1, Math.max(0, ((r.x - p.x) * ey - (r.y - p.y) * ex) / denominator));
    return { x: Math.round(p.x + t * dx), y: Math.round(p.y + t * dy) };
  }
  const onPq = (v: XY) => cross(p.x, p.y, q.x, q.y, v.x, v.y) === 0 && (v.x - p.x) * (v.x - q.x) + (v.y - p.y) * (v.y - q.y) <= 0;
  return onPq(r) ? { x: r.x, y: r.y } : onPq(s) ? { x: s.x, y: s.y } : { x: p.x, y: p.y };
}

function label(doc: LevelDocument, index: EdgeIndex, l: number): string {
  const ref = index.loops[l];
  const sector = sectorLabel(doc.sectors, ref.sector);
  return ref.hole < 0 ? `${sector}'s outer loop` : `${sector}'s hole ${ref.hole}`;
}
