// A plane sweep over segments (Shamos–Hoey): events are the segments'
// endpoints in lexicographic (x, then y) order, and the status holds the
// segments the sweep line crosses, ordered bottom to top, in a treap keyed by
// exact orientation tests (geometry.ts's cross). Each event costs O(log n)
// plus the segments meeting its point, so a sweep over n segments is
// O(n log n) whatever their shape. The validator (validate-geometry.ts)
// checks, at each event, the pairs of segments that have just become
// neighbours: if any two segments cross, some crossing pair is a neighbour
// pair at some event before the status order goes wrong.
//
// Lexicographic order is a sweep line turned by an infinitesimal angle, so a
// vertical segment needs no special case: it runs "left to right" from its
// lower end, and its left side counts as above it.

/**
 * geometry.ts's cross, repeated here: it is the sweep's inner loop, and a
 * local function inlines where an imported one may not (module getters).
 */
function cross(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/** Segments a→b with a lexicographically before b, and their endpoints' event numbers. */
export interface SweepSegments {
  count: number;
  ax: Int32Array;
  ay: Int32Array;
  bx: Int32Array;
  by: Int32Array;
  /** Event number of a and of b (events sorted lexicographically, see SweepEvents). */
  first: Int32Array;
  last: Int32Array;
  /**
   * Who owns the floor just below and just above each segment (>= 0), or -1:
   * it orders collinear segments that overlap. Of two, the one whose floor
   * above is the other's floor below goes under (so the zero-width strip
   * between them agrees); failing that, one with floor only below goes under
   * one with floor on both sides, which goes under one with floor only above.
   */
  claimBelow: Int32Array;
  claimAbove: Int32Array;
}

/** The event points, in lexicographic order. */
export interface SweepEvents {
  count: number;
  x: Float64Array;
  y: Float64Array;
}

/** What the sweep shows the caller at each event. */
export interface SweepVisit {
  event: number;
  x: number;
  y: number;
  /** Segments ending at this point (already removed from the status): ending[endingStart .. endingEnd). */
  ending: Int32Array;
  endingStart: number;
  endingEnd: number;
  /** Status segments meeting the point (starting here or passing through it), bottom to top. */
  block: Int32Array;
  blockCount: number;
  /** Whether block segment s starts here: started[s] === event + 1. */
  started: Int32Array;
  /** The status segments just below and just above the block (-1: none). */
  below: number;
  above: number;
}

/** Thrown inside the sweep when the work budget runs out; caught by the caller. */
export class WorkBudgetExceeded extends Error {
  constructor(readonly stage: string) {
    super(`work budget exceeded in ${stage}`);
  }
}

/** A count of elementary steps with a ceiling, so validation time is bounded deterministically. */
export class WorkBudget {
  used = 0;
  constructor(readonly limit: number) {}

  /** Adds `steps`; throws WorkBudgetExceeded past the limit. */
  spend(steps: number, stage: string): void {
    this.used += steps;
    if (this.used > this.limit) throw new WorkBudgetExceeded(stage);
  }
}

/** How many status segments passing through an event point are shown to the caller. */
const MAX_THROUGH = 64;

/** Runs the sweep, calling `visit` at every event (the visit object is reused) until it returns false. */
export function sweep(segments: SweepSegments, events: SweepEvents, budget: WorkBudget, visit: (v: SweepVisit) => boolean): void {
  const n = segments.count;
  const { ax, ay, bx, by, first, last, claimBelow, claimAbove } = segments;
  const rank = (s: number) => (claimAbove[s] < 0 ? 0 : claimBelow[s] >= 0 ? 1 : 2);
  // Starts and ends bucketed by event (counting sort).
  const startAt = new Int32Array(events.count + 1),
    endAt = new Int32Array(events.count + 1);
  for (let s = 0; s < n; s++) {
    startAt[first[s] + 1]++;
    endAt[last[s] + 1]++;
  }
  for (let e = 0; e < events.count; e++) {
    startAt[e + 1] += startAt[e];
    endAt[e + 1] += endAt[e];
  }
  const starts = new Int32Array(n),
    ends = new Int32Array(n);
  {
    const fillS = startAt.slice(0, events.count),
      fillE = endAt.slice(0, events.count);
    for (let s = 0; s < n; s++) {
      starts[fillS[first[s]]++] = s;
      ends[fillE[last[s]]++] = s;
    }
  }
  budget.spend(n + events.count, "the sweep's events");

  // The status: a treap (random priorities, fixed seed) threaded with a list.
  const left = new Int32Array(n).fill(-1),
    right = new Int32Array(n).fill(-1),
    parent = new Int32Array(n).fill(-1);
  const prev = new Int32Array(n).fill(-1),
    next = new Int32Array(n).fill(-1);
  const priority = new Uint32Array(n);
  let seed = 0x9e3779b9;
  for (let s = 0; s < n; s++) {
    seed ^= seed << 13;
    seed ^= seed >>> 17;
    seed ^= seed << 5;
    priority[s] = seed >>> 0;
  }
  let root = -1,
    head = -1;

  const rotateUp = (x: number) => {
    const p = parent[x],
      g = parent[p];
    if (left[p] === x) {
      left[p] = right[x];
      if (right[x] >= 0) parent[right[x]] = p;
      right[x] = p;
    } else {
      right[p] = left[x];
      if (left[x] >= 0) parent[left[x]] = p;
      left[x] = p;
    }
    parent[p] = x;
    parent[x] = g;
    if (g < 0) root = x;
    else if (left[g] === p) left[g] = x;
    else right[g] = x;
  };

  /** Whether segment s, starting at (px, py), goes above status segment t. */
  const above = (s: number, t: number, px: number, py: number): boolean => {
    const tax = ax[t],
      tay = ay[t],
      tbx = bx[t],
      tby = by[t];
    const side = cross(tax, tay, tbx, tby, px, py);
    if (side !== 0) return side > 0;
    const turn = cross(tax, tay, tbx, tby, bx[s], by[s]);
    if (turn !== 0) return turn > 0;
    if (claimAbove[t] >= 0 && claimAbove[t] === claimBelow[s]) return true;
    if (claimAbove[s] >= 0 && claimAbove[s] === claimBelow[t]) return false;
    const rs = rank(s),
      rt = rank(t);
    return rs !== rt ? rs > rt : s > t;
  };

  let steps = 0;
  const insert = (s: number, px: number, py: number) => {
    let pred = -1,
      succ = -1;
    if (root < 0) root = s;
    else {
      let cur = root;
      for (;;) {
        steps++;
        if (above(s, cur, px, py)) {
          pred = cur;
          if (right[cur] < 0) {
            right[cur] = s;
            break;
          }
          cur = right[cur];
        } else {
          succ = cur;
          if (left[cur] < 0) {
            left[cur] = s;
            break;
          }
          cur = left[cur];
        }
      }
      parent[s] = cur;
    }
    prev[s] = pred;
    next[s] = succ;
    if (pred >= 0) next[pred] = s;
    else head = s;
    if (succ >= 0) prev[succ] = s;
    while (parent[s] >= 0 && priority[s] > priority[parent[s]]) {
      rotateUp(s);
      steps++;
    }
  };

  const remove = (s: number) => {
    while (left[s] >= 0 || right[s] >= 0) {
      const child = right[s] < 0 || (left[s] >= 0 && priority[left[s]] > priority[right[s]]) ? left[s] : right[s];
      rotateUp(child);
      steps++;
    }
    const p = parent[s];
    if (p < 0) root = -1;
    else if (left[p] === s) left[p] = -1;
    else right[p] = -1;
    parent[s] = -1;
    if (prev[s] >= 0) next[prev[s]] = next[s];
    else head = next[s];
    if (next[s] >= 0) prev[next[s]] = prev[s];
    prev[s] = next[s] = -1;
  };

  /** The highest status segment with (px, py) strictly above it, or -1. */
  const below = (px: number, py: number): number => {
    let best = -1;
    for (let cur = root; cur >= 0; steps++) {
      if (cross(ax[cur], ay[cur], bx[cur], by[cur], px, py) > 0) {
        best = cur;
        cur = right[cur];
      } else cur = left[cur];
    }
    return best;
  };

  const block = new Int32Array(n);
  const started = new Int32Array(n);
  const v: SweepVisit = { event: 0, x: 0, y: 0, ending: ends, endingStart: 0, endingEnd: 0, block, blockCount: 0, started, below: -1, above: -1 };
  for (let e = 0; e < events.count; e++) {
    const px = events.x[e],
      py = events.y[e];
    for (let k = endAt[e]; k < endAt[e + 1]; k++) remove(ends[k]);
    for (let k = startAt[e]; k < startAt[e + 1]; k++) {
      const s = starts[k];
      started[s] = e + 1;
      insert(s, px, py);
    }
    // The segment below the block: found down the list from a segment that
    // started here (cheaper than a descent), or by a descent when none did.
    let low: number;
    if (startAt[e + 1] > startAt[e]) {
      low = prev[starts[startAt[e]]];
      for (let through = 0; low >= 0 && (started[low] === e + 1 || cross(ax[low], ay[low], bx[low], by[low], px, py) === 0); steps++) {
        if (started[low] !== e + 1 && ++through > MAX_THROUGH) break;
        low = prev[low];
      }
    } else low = below(px, py);
    let count = 0,
      through = 0;
    let cur = low >= 0 ? next[low] : head;
    while (cur >= 0) {
      if (started[cur] !== e + 1) {
        if (cross(ax[cur], ay[cur], bx[cur], by[cur], px, py) !== 0) break;
        // More than a few segments through one point is already an overlap
        // (see validate-geometry.ts); the first few show it.
        if (++through > MAX_THROUGH) break;
      }
      block[count++] = cur;
      cur = next[cur];
    }
    steps += count + 1;
    v.event = e;
    v.x = px;
    v.y = py;
    v.endingStart = endAt[e];
    v.endingEnd = endAt[e + 1];
    v.blockCount = count;
    v.below = low;
    v.above = cur;
    const more = visit(v);
    steps += v.endingEnd - v.endingStart;
    if (!more) break;
    if (steps > 4096) {
      budget.spend(steps, "the sweep");
      steps = 0;
    }
  }
  budget.spend(steps, "the sweep");
}
