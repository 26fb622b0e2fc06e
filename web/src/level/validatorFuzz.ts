// The validator fuzz: seeded random and adversarial levels, each validated
// with its time measured. The hostile families (hostileLevels.ts) at random
// sizes, then disturbed (vertices moved, loops reversed or rotated, sectors
// duplicated), and random vertex soups. Shared by fuzz.test.ts (a few seconds,
// small inputs) and tests/bench/validator.ts (a longer run up to the 8 MiB cap).

import { HOSTILE_FAMILIES, levelText } from "./hostileLevels";
import { MAX_COORDINATE, type LevelDocument } from "./types";
import { validateLevel } from "./validate";

/** A small deterministic generator (mulberry32), so a failing input reproduces from its seed. */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface FuzzCase {
  seed: number;
  /** Which family and disturbance, for the failure message. */
  label: string;
  text: string;
}

/** One fuzz input from `seed`, of at most about `maxBytes` of JSON. */
export function fuzzCase(seed: number, maxBytes: number): FuzzCase {
  const next = seededRandom(seed);
  const pick = Math.floor(next() * (HOSTILE_FAMILIES.length + 1));
  let doc: LevelDocument;
  let label: string;
  // Sizes spread log-uniformly up to the cap: most inputs small, some near it.
  const target = Math.max(2000, Math.floor(maxBytes * Math.pow(next(), 2)));
  if (pick === HOSTILE_FAMILIES.length) {
    doc = soup(next, target);
    label = "random soup";
  } else {
    const family = HOSTILE_FAMILIES[pick];
    const perItem = levelText(family.build(100)).length / 100;
    doc = family.build(Math.max(2, Math.floor(target / perItem)));
    label = family.name;
  }
  const disturbances = Math.floor(next() * 4);
  for (let d = 0; d < disturbances; d++) label += `, ${disturb(doc, next)}`;
  return { seed, label, text: levelText(doc) };
}

/** Random vertices on a coarse grid and random loops over them: mostly invalid, every kind of touch. */
function soup(next: () => number, bytes: number): LevelDocument {
  const sectors = Math.max(1, Math.floor(bytes / 400));
  const vertexCount = Math.max(3, Math.floor(sectors * (1 + next() * 4)));
  const grid = 2 + Math.floor(next() * 2000);
  const scale = Math.floor(MAX_COORDINATE / grid);
  const vertices = Array.from({ length: vertexCount }, () => ({ x: Math.floor(next() * grid) * scale, y: Math.floor(next() * grid) * scale }));
  const loop = () => Array.from({ length: 3 + Math.floor(next() * 6) }, () => Math.floor(next() * vertexCount));
  return {
    format: "wrightwood-level",
    version: 1,
    name: "soup",
    vertices,
    edges: [],
    sectors: Array.from({ length: sectors }, () => ({
      polygons: [{ outer: loop(), holes: next() < 0.3 ? [loop()] : [] }],
      floor: 0,
      ceiling: 128,
      light: 128,
      floorMaterial: "#000000",
      ceilingMaterial: "#000000",
    })),
    things: [],
    scripts: [],
    moves: [],
  };
}

/** One random change to a level; returns what it did. */
function disturb(doc: LevelDocument, next: () => number): string {
  const kind = Math.floor(next() * 4);
  const clamp = (c: number) => Math.max(-MAX_COORDINATE, Math.min(MAX_COORDINATE, Math.round(c)));
  if (kind === 0 && doc.vertices.length) {
    // Move a few vertices, by a little or a lot.
    const count = 1 + Math.floor(next() * 20),
      reach = next() < 0.5 ? 4 : MAX_COORDINATE;
    for (let i = 0; i < count; i++) {
      const v = doc.vertices[Math.floor(next() * doc.vertices.length)];
      v.x = clamp(v.x + (next() - 0.5) * reach);
      v.y = clamp(v.y + (next() - 0.5) * reach);
    }
    return `moved ${count} vertices`;
  }
  if (kind === 1 && doc.sectors.length) {
    // Reverse or rotate some loops.
    const count = 1 + Math.floor(next() * 20);
    for (let i = 0; i < count; i++) {
      const polygon = doc.sectors[Math.floor(next() * doc.sectors.length)].polygons[0];
      if (!polygon) continue;
      if (next() < 0.5) polygon.outer.reverse();
      else polygon.outer.push(polygon.outer.shift()!);
    }
    return `reversed or rotated ${count} loops`;
  }
  if (kind === 2 && doc.sectors.length) {
    // Duplicate a sector: the copy overlaps its original exactly.
    const original = doc.sectors[Math.floor(next() * doc.sectors.length)];
    doc.sectors.push(JSON.parse(JSON.stringify(original)));
    return "duplicated a sector";
  }
  // Snap some vertices onto others' places (twins, T-junctions, collinear runs).
  const count = 1 + Math.floor(next() * 20);
  for (let i = 0; i < count && doc.vertices.length > 1; i++) {
    const a = doc.vertices[Math.floor(next() * doc.vertices.length)],
      b = doc.vertices[Math.floor(next() * doc.vertices.length)];
    a.x = b.x;
    if (next() < 0.5) a.y = b.y;
  }
  return `snapped ${count} vertices`;
}

export interface FuzzResult {
  seed: number;
  label: string;
  bytes: number;
  ms: number;
  valid: boolean;
}

/** Parses and validates one case, timing the validation (parsing excluded). Throws if validation throws. */
export function runFuzzCase(fuzz: FuzzCase): FuzzResult {
  const input: unknown = JSON.parse(fuzz.text);
  const start = performance.now();
  const result = validateLevel(input);
  const ms = performance.now() - start;
  if (!Array.isArray(result.problems)) throw new Error(`seed ${fuzz.seed}: no problem list`);
  if (!result.document && result.problems.every((p) => p.severity !== "error")) throw new Error(`seed ${fuzz.seed}: refused without an error`);
  return { seed: fuzz.seed, label: fuzz.label, bytes: fuzz.text.length, ms, valid: result.document !== undefined };
}
