// Families of levels built to be slow to validate: shapes where bounding
// boxes all overlap, loops nest deeply, one vertex or one line is shared by
// thousands of edges, or edges cross everywhere. Each family takes a count and
// builds a plain JSON document; sizedFamily scales the count to a byte size
// (the 8 MiB document cap). Shared by the validator's tests
// (hostile.test.ts, the validator fuzz) and tests/bench/validator.ts.

import { LEVEL_FORMAT, LEVEL_VERSION, type LevelDocument, type Sector, type Vertex } from "./types";

/** The server's and the CLI's cap on one level document. */
export const MAX_DOCUMENT_BYTES = 8 * 1024 * 1024;

export interface HostileFamily {
  name: string;
  /** What the validator must say: no problems, or errors (which codes). */
  expect: "valid" | "invalid";
  /** The codes an invalid level must report (at least one of each). */
  codes?: string[];
  build(count: number): LevelDocument;
}

function sector(outer: number[], holes: number[][] = []): Sector {
  return { polygons: [{ outer, holes }], floor: 0, ceiling: 128, light: 128, floorMaterial: "#000000", ceilingMaterial: "#000000" };
}

function level(name: string, vertices: Vertex[], sectors: Sector[]): LevelDocument {
  return { format: LEVEL_FORMAT, version: LEVEL_VERSION, name, vertices, edges: [], sectors, things: [], scripts: [], moves: [] };
}

const L = 1_000_000;

export const HOSTILE_FAMILIES: readonly HostileFamily[] = [
  {
    // Issue 11's first family: every box overlaps every other, no edge crosses.
    name: "thin parallel diagonal strips",
    expect: "valid",
    build(n) {
      const v: Vertex[] = [],
        s: Sector[] = [];
      for (let i = 0; i < n; i++) {
        const o = -L + 4 * i,
          k = v.length;
        v.push({ x: o, y: -L }, { x: o + 2, y: -L }, { x: o + 2 + 2 * L - 4 * n, y: L }, { x: o + 2 * L - 4 * n, y: L });
        s.push(sector([k, k + 1, k + 2, k + 3]));
      }
      return level("strips", v, s);
    },
  },
  {
    // Issue 11's second family: every pair of sectors overlaps.
    name: "stacked overlapping triangles",
    expect: "invalid",
    codes: ["overlapping-sectors"],
    build(n) {
      const v: Vertex[] = [],
        s: Sector[] = [];
      for (let i = 0; i < n; i++) {
        const k = v.length;
        v.push({ x: i, y: 0 }, { x: L + i, y: 1 }, { x: i, y: L - i });
        s.push(sector([k, k + 1, k + 2]));
      }
      return level("triangles", v, s);
    },
  },
  {
    // Concentric rings: sector i is a square with a square hole that sector i + 1 fills.
    name: "concentric rings, each filling the last one's hole",
    expect: "valid",
    build(n) {
      const v: Vertex[] = [],
        s: Sector[] = [];
      const step = Math.floor(L / (n + 1));
      const square = (r: number) => {
        const k = v.length;
        v.push({ x: -r, y: -r }, { x: r, y: -r }, { x: r, y: r }, { x: -r, y: r });
        return k;
      };
      let outer = square(L);
      for (let i = 1; i <= n; i++) {
        const inner = square(L - i * step);
        s.push(sector([outer, outer + 1, outer + 2, outer + 3], [[inner + 3, inner + 2, inner + 1, inner]]));
        outer = inner;
      }
      s.push(sector([outer, outer + 1, outer + 2, outer + 3]));
      return level("rings", v, s);
    },
  },
  {
    // The same squares with no holes: each lies inside all the larger ones.
    name: "nested squares without holes",
    expect: "invalid",
    codes: ["overlapping-sectors"],
    build(n) {
      const v: Vertex[] = [],
        s: Sector[] = [];
      const step = Math.floor(L / (n + 1));
      for (let i = 0; i < n; i++) {
        const r = L - i * step,
          k = v.length;
        v.push({ x: -r, y: -r }, { x: r, y: -r }, { x: r, y: r }, { x: -r, y: r });
        s.push(sector([k, k + 1, k + 2, k + 3]));
      }
      return level("nested", v, s);
    },
  },
  {
    // One sector: a square with a grid of small square holes.
    name: "one sector with a grid of holes",
    expect: "valid",
    build(n) {
      const side = Math.max(1, Math.ceil(Math.sqrt(n)));
      const pitch = Math.floor((2 * L) / (side + 1));
      const v: Vertex[] = [
        { x: -L, y: -L },
        { x: L, y: -L },
        { x: L, y: L },
        { x: -L, y: L },
      ];
      const holes: number[][] = [];
      for (let i = 0; i < n; i++) {
        const x = -L + pitch * (1 + (i % side)),
          y = -L + pitch * (1 + Math.floor(i / side)),
          k = v.length;
        v.push({ x, y }, { x: x + 2, y }, { x: x + 2, y: y + 2 }, { x, y: y + 2 });
        holes.push([k + 3, k + 2, k + 1, k]);
      }
      return level("holes", v, [sector([0, 1, 2, 3], holes)]);
    },
  },
  {
    // A fan: n triangles round one centre vertex, each sharing its sides with its neighbours.
    name: "a fan of triangles on one shared vertex",
    expect: "valid",
    build(n) {
      const v: Vertex[] = [{ x: 0, y: 0 }];
      for (let i = 0; i < n; i++) {
        const angle = (2 * Math.PI * i) / n;
        v.push({ x: Math.round(L * Math.cos(angle)), y: Math.round(L * Math.sin(angle)) });
      }
      const s: Sector[] = [];
      for (let i = 0; i < n; i++) s.push(sector([0, 1 + i, 1 + ((i + 1) % n)]));
      return level("fan", v, s);
    },
  },
  {
    // A comb: n rooms standing on one long corridor, its top wall n collinear edges.
    name: "a comb of rooms on one collinear wall",
    expect: "valid",
    build(n) {
      const width = Math.max(1, Math.floor((2 * L) / n));
      const v: Vertex[] = [];
      for (let i = 0; i <= n; i++) v.push({ x: -L + i * width, y: 0 }, { x: -L + i * width, y: L });
      const bottom = v.length;
      v.push({ x: -L, y: -L }, { x: -L + n * width, y: -L });
      const s: Sector[] = [];
      const top: number[] = [];
      for (let i = n; i >= 0; i--) top.push(2 * i);
      s.push(sector([bottom, bottom + 1, ...top]));
      for (let i = 0; i < n; i++) s.push(sector([2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1]));
      return level("comb", v, s);
    },
  },
  {
    // A lattice: n/2 thin horizontal strips crossing n/2 thin vertical ones, (n/2)^2 crossings.
    name: "a lattice of crossing strips",
    expect: "invalid",
    codes: ["overlapping-sectors"],
    build(n) {
      const half = Math.max(1, n >> 1);
      const pitch = Math.floor((2 * L) / (half + 1));
      const v: Vertex[] = [],
        s: Sector[] = [];
      for (let i = 0; i < half; i++) {
        const c = -L + pitch * (i + 1);
        let k = v.length;
        v.push({ x: -L, y: c }, { x: L, y: c }, { x: L, y: c + 1 }, { x: -L, y: c + 1 });
        s.push(sector([k, k + 1, k + 2, k + 3]));
        k = v.length;
        v.push({ x: c, y: -L }, { x: c + 1, y: -L }, { x: c + 1, y: L }, { x: c, y: L });
        s.push(sector([k, k + 1, k + 2, k + 3]));
      }
      return level("lattice", v, s);
    },
  },
  {
    // One loop wandering at random over a few thousand vertices: the most
    // loop edges 8 MiB can hold (short indices), crossing itself everywhere.
    name: "one loop of random edges over 3,000 vertices",
    expect: "invalid",
    codes: ["self-intersecting-loop"],
    build(n) {
      let state = 12345;
      const next = () => {
        state = (Math.imul(state, 1103515245) + 12345) >>> 0;
        return state / 2 ** 32;
      };
      const vertexCount = 3000;
      const v: Vertex[] = Array.from({ length: vertexCount }, () => ({ x: Math.floor(next() * 2 * L) - L, y: Math.floor(next() * 2 * L) - L }));
      const loop: number[] = [];
      for (let i = 0; i < Math.max(3, n); i++) {
        let vertex = Math.floor(next() * vertexCount);
        if (vertex === loop[loop.length - 1]) vertex = (vertex + 1) % vertexCount;
        loop.push(vertex);
      }
      if (loop[loop.length - 1] === loop[0]) loop[loop.length - 1] = (loop[0] + 1) % vertexCount;
      return level("random loop", v, [sector(loop)]);
    },
  },
  {
    // Holes of one sector all outside its outer loop.
    name: "a sector whose holes are all outside it",
    expect: "invalid",
    codes: ["hole-outside-outer"],
    build(n) {
      const v: Vertex[] = [
        { x: -L, y: -L },
        { x: -L + 2, y: -L },
        { x: -L + 2, y: -L + 2 },
        { x: -L, y: -L + 2 },
      ];
      const side = Math.max(1, Math.ceil(Math.sqrt(n)));
      const pitch = Math.floor(L / (side + 1));
      const holes: number[][] = [];
      for (let i = 0; i < n; i++) {
        const x = pitch * (1 + (i % side)),
          y = pitch * (1 + Math.floor(i / side)),
          k = v.length;
        v.push({ x, y }, { x: x + 2, y }, { x: x + 2, y: y + 2 }, { x, y: y + 2 });
        holes.push([k + 3, k + 2, k + 1, k]);
      }
      return level("outside holes", v, [sector([0, 1, 2, 3], holes)]);
    },
  },
];

/** The JSON text of a level, as a client would send it. */
export function levelText(doc: LevelDocument): string {
  return JSON.stringify(doc);
}

/** A family's level scaled to just under `bytes` of JSON, with its count and size. */
export function sizedFamily(family: HostileFamily, bytes: number): { doc: LevelDocument; count: number; size: number } {
  // Size is about fixed + perItem * count: measure two counts, extrapolate, then step down.
  const small = levelText(family.build(1000)).length,
    large = levelText(family.build(11000)).length;
  const perItem = (large - small) / 10000,
    fixed = small - 1000 * perItem;
  let count = Math.floor(((bytes - fixed) / perItem) * 0.99);
  for (;;) {
    const doc = family.build(count);
    const size = levelText(doc).length;
    if (size <= bytes) return { doc, count, size };
    count = Math.floor(count * 0.99);
  }
}
