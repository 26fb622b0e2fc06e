// In-place level patches through the real wasm core on a real map (freedoom2 MAP12):
// after each edit the patched level must hold the same bytes (wwLevel_Hash) and give
// the same answers as a fresh load of the same blob at the same cellsPerEdge.
import { existsSync, readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { importMap } from "../import/index";
import { LevelPacker } from "../level/pack";
import type { LevelDocument } from "../level/types";
import { CoreLoadError, type Core, type CoreLevel } from "./core";
import { loadCoreNode } from "./node";

const WAD = "/usr/share/games/doom/freedoom2.wad";
const CELLS_PER_EDGE = 3; // as the editor loads edits (app.ts EDIT_CELLS_PER_EDGE)

function random(seed: number): () => number {
  return () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
}

function bounds(doc: LevelDocument) {
  const xs = doc.vertices.map((v) => v.x),
    ys = doc.vertices.map((v) => v.y);
  return { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
}

/** Every answer of `patched` equals `fresh`'s, for random points over the map. */
function expectSameAnswers(patched: CoreLevel, fresh: CoreLevel, doc: LevelDocument, next: () => number, label: string): void {
  expect(patched.hash(), `${label}: level bytes`).toBe(fresh.hash());
  const { patchRows: _rows, patchFullRebuilds: _full, heapBytes, ...stats } = patched.stats();
  const { patchRows: _r, patchFullRebuilds: _f, heapBytes: freshBytes, ...freshStats } = fresh.stats();
  expect(stats, label).toEqual(freshStats);
  // A patched grid may keep spare room for the next patch, never more than half again.
  expect(heapBytes, label).toBeGreaterThanOrEqual(freshBytes);
  expect(heapBytes, label).toBeLessThanOrEqual(freshBytes * 1.5 + 4096);
  const b = bounds(doc);
  for (let q = 0; q < 300; q++) {
    let x = b.minX - 16 + next() * (b.maxX - b.minX + 32),
      y = b.minY - 16 + next() * (b.maxY - b.minY + 32);
    if (q % 3 === 0) {
      x = Math.round(x);
      y = Math.round(y);
    } // integer points meet vertices and edges
    const sector = fresh.sectorAt(x, y);
    expect(patched.sectorAt(x, y), `${label}: sectorAt(${x}, ${y})`).toBe(sector);
    if (q % 6 === 0) expect(patched.nearestWall(x, y, -1), `${label}: nearestWall(${x}, ${y})`).toEqual(fresh.nearestWall(x, y, -1));
    if (q % 15 === 0) {
      const dx = (next() - 0.5) * 300,
        dy = (next() - 0.5) * 300;
      expect(patched.slide(x, y, dx, dy, 16), `${label}: slide`).toEqual(fresh.slide(x, y, dx, dy, 16));
      if (sector >= 0) {
        const start = { x, y, feet: doc.sectors[sector].floor, verticalSpeed: 0, sector, onGround: true };
        expect(patched.walk(start, dx / 10, dy / 10, 1 / 35), `${label}: walk`).toEqual(fresh.walk(start, dx / 10, dy / 10, 1 / 35));
      }
    }
  }
}

/** The vertices within `radius` of vertex v (a selection being dragged). */
function near(doc: LevelDocument, v: number, radius: number, limit: number): number[] {
  const p = doc.vertices[v];
  const out = [v];
  for (let u = 0; u < doc.vertices.length && out.length < limit; u++) {
    if (u !== v && Math.abs(doc.vertices[u].x - p.x) + Math.abs(doc.vertices[u].y - p.y) < radius) out.push(u);
  }
  return out;
}

function quantile(values: number[], q: number): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

describe.skipIf(!existsSync(WAD))("level patches on freedoom2 MAP12", () => {
  let core: Core;
  let doc: LevelDocument;

  it("drags, selection moves, sector and edge edits patch in place exactly as fresh loads", async () => {
    core = await loadCoreNode();
    doc = importMap(new Uint8Array(readFileSync(WAD)), "MAP12").document;
    expect(doc.sectors.length).toBe(1692);
    const packer = new LevelPacker();
    let level = core.loadLevel(packer.pack(doc).blob!, { cellsPerEdge: CELLS_PER_EDGE });
    const next = random(2026);
    const patchMs: number[] = [],
      loadMs: number[] = [];
    let patches = 0,
      rowPatches = 0,
      fullPacks = 0;
    for (let step = 0; step < 60; step++) {
      const kind = step % 10;
      if (kind < 6) {
        // A drag: the same vertex (or selection) a few units further each step.
        const picked = near(doc, Math.floor(next() * doc.vertices.length), kind < 3 ? 1 : 96, kind < 3 ? 1 : 6);
        const dx = Math.round((next() - 0.5) * 8),
          dy = Math.round((next() - 0.5) * 8);
        const vertices = doc.vertices.slice();
        for (const v of picked) vertices[v] = { x: vertices[v].x + dx, y: vertices[v].y + dy };
        doc = { ...doc, vertices };
      } else if (kind < 8) {
        const sectors = doc.sectors.slice();
        const s = Math.floor(next() * sectors.length);
        sectors[s] = { ...sectors[s], floor: sectors[s].floor + 8, light: Math.floor(next() * 256) };
        doc = { ...doc, sectors };
      } else {
        const edges = doc.edges.slice();
        const r = Math.floor(next() * edges.length);
        edges[r] = { ...edges[r], flags: edges[r].flags ^ 1 }; // blocking: a portal becomes a wall
        doc = { ...doc, edges };
      }
      const { blob, patch } = packer.pack(doc);
      const started = performance.now();
      if (patch) {
        level.patch(patch);
        patchMs.push(performance.now() - started);
        patches++;
        const stats = level.stats();
        if (patch.vertices.length > 0 && stats.patchRows < stats.gridHeight) rowPatches++;
      } else {
        level.destroy();
        level = core.loadLevel(blob!, { cellsPerEdge: CELLS_PER_EDGE });
        loadMs.push(performance.now() - started);
        fullPacks++;
      }
      const fresh = core.loadLevel(packer.current(), { cellsPerEdge: CELLS_PER_EDGE });
      try {
        expectSameAnswers(level, fresh, doc, next, `step ${step}`);
      } finally {
        fresh.destroy();
      }
      if (loadMs.length < 10) {
        const again = performance.now();
        core.loadLevel(packer.current(), { cellsPerEdge: CELLS_PER_EDGE }).destroy();
        loadMs.push(performance.now() - again);
      }
    }
    console.log(
      `MAP12 patches: ${patches} (${rowPatches} vertex patches rebuilt only some rows), full packs ${fullPacks}; ` +
        `patch median ${quantile(patchMs, 0.5).toFixed(2)} ms, p95 ${quantile(patchMs, 0.95).toFixed(2)} ms; ` +
        `fresh load median ${quantile(loadMs, 0.5).toFixed(2)} ms (Node wasm, cellsPerEdge ${CELLS_PER_EDGE})`,
    );
    expect(patches).toBeGreaterThan(50); // small moves keep windings: almost every edit is a patch
    expect(rowPatches).toBeGreaterThan(25);
    level.destroy();
  });

  it("refuses a bad patch with the loader's error and changes nothing", async () => {
    core ??= await loadCoreNode();
    const level = core.loadLevel(new LevelPacker().pack(doc).blob!, { cellsPerEdge: CELLS_PER_EDGE });
    try {
      const before = level.hash();
      const inUse = core.memoryInUse();
      const bad = (patch: { sectors?: number[]; edges?: number[]; vertices?: number[] }) => {
        try {
          level.patch({
            sectors: Int32Array.from(patch.sectors ?? []),
            edges: Uint32Array.from(patch.edges ?? []),
            vertices: Int32Array.from(patch.vertices ?? []),
          });
        } catch (error) {
          expect(error).toBeInstanceOf(CoreLoadError);
          return error as CoreLoadError;
        }
        throw new Error("the patch was accepted");
      };
      // A good record first: it must not land either.
      const x = bad({ vertices: [0, 10, 10, 5, 2 ** 20 + 1, 0] });
      expect(x.code).toBe(6);
      expect(x.message).toBe(`vertex x ${2 ** 20 + 1} out of range (limit ${2 ** 20}) at byte ${32 + 8 * 5}`);
      const light = bad({ sectors: [3, 0, 128, 300] });
      expect(light.code).toBe(6);
      expect(light.message).toBe(`sector light 300 out of range (max 255) at byte ${32 + 8 * doc.vertices.length + 24 * 3 + 8}`);
      const index = bad({ sectors: [0, 0, 128, 100, 1692, 0, 128, 100] });
      expect(index.code).toBe(15);
      expect(index.message).toBe("patch sector index 1692 out of range (S = 1692) in sector record 1");
      expect(bad({ edges: [1e9, 1] }).code).toBe(15);
      expect(level.hash()).toBe(before);
      expect(core.memoryInUse()).toBe(inUse);
      expect(() => level.patch({ sectors: new Int32Array(3), edges: new Uint32Array(0), vertices: new Int32Array(0) })).toThrow(RangeError);
    } finally {
      level.destroy();
    }
  });
});
