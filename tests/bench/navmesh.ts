// The navigation mesh's figures on freedoom2 MAP12, in wasm (the core the engine runs),
// printed by the units bench (npm run bench -- units) after its scenarios; alone:
//   node --import tsx tests/bench/navmesh.ts
import { existsSync, readFileSync } from "node:fs";
import { performance } from "node:perf_hooks";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreWorld } from "../../web/src/core/world";
import { importMap } from "../../web/src/import/index";
import { packLevel } from "../../web/src/level/index";
import { pointsInLevel } from "../support/randomPoints";
import { printTable, type BenchRow } from "./table";

// ---- the navigation mesh on freedoom2 MAP12, in wasm (the core the engine runs) ----
// Build: a world created on the level (its portal graph and navmesh), median of 9.
// Patch: one vertex moved by a map unit and wwWorld_SetLevel told (the mesh re-cuts the
// sectors at that vertex; the level's own patch is not counted), median of 41.
// Query: wwWorld_FindPath for the default unit (radius 16) between 2,000 random points
// that a path joins (the portal path, checked against the mesh, else A* over triangles
// guided by landmarks), one JS call each, mean of the best of 3 passes. The first query
// on a fresh world is timed alone: it works out the landmark table for the body size.
// Path length: summed over the pairs, against the straight lines between them (a lower
// bound no path beats: the ratio says how far round the walls the paths go).
export async function navMeshBench(): Promise<boolean> {
  const wadFile = "/usr/share/games/doom/freedoom2.wad";
  if (!existsSync(wadFile)) {
    console.log(`\nnavmesh rows skipped: ${wadFile} is missing (Debian package freedoom)`);
    return false;
  }
  const doc = importMap(new Uint8Array(readFileSync(wadFile)), "MAP12").document;
  const meshCore = await loadCoreNode();
  const level = meshCore.loadLevel(packLevel(doc));
  const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const builds: number[] = [];
  for (let i = 0; i < 9; i++) {
    const t0 = performance.now();
    const w = CoreWorld.create(meshCore, level)!;
    builds.push(performance.now() - t0);
    w.destroy();
  }
  const world = CoreWorld.create(meshCore, level)!;
  const info = world.navMeshInfo();
  // A vertex of the first sector's first polygon, moved to and fro.
  const vertex = doc.sectors[0].polygons[0].outer[0];
  const { x, y } = doc.vertices[vertex];
  const patches: number[] = [];
  let recut = 0;
  for (let i = 0; i < 41; i++) {
    level.patch({ sectors: new Int32Array(0), edges: new Uint32Array(0), vertices: Int32Array.of(vertex, i % 2 === 0 ? x + 1 : x, y) });
    const t0 = performance.now();
    world.setLevel(level);
    patches.push(performance.now() - t0);
    recut = Math.max(recut, world.navMeshInfo().rebuiltSectors);
  }
  const point = pointsInLevel(doc, (x, y) => level.sectorAt(x, y), 12);
  // Twice: the first time the code is cold (V8's baseline tier), the second time warm.
  const firstMs: number[] = [];
  for (let i = 0; i < 2; i++) {
    const fresh = CoreWorld.create(meshCore, level)!,
      freshPoint = pointsInLevel(doc, (x, y) => level.sectorAt(x, y), 13);
    const t0 = performance.now();
    for (let found = false; !found;) {
      const { x: x0, y: y0 } = freshPoint(),
        { x: x1, y: y1 } = freshPoint();
      found = fresh.findPath(x0, y0, x1, y1, 16, 56, 24).length > 0;
    }
    firstMs.push(performance.now() - t0);
    fresh.destroy();
  }
  const pairs: number[][] = [];
  let tried = 0;
  while (pairs.length < 2000 && tried < 200000) {
    tried++;
    const { x: x0, y: y0 } = point(),
      { x: x1, y: y1 } = point();
    if (world.findPath(x0, y0, x1, y1, 16, 56, 24).length > 0) pairs.push([x0, y0, x1, y1]);
  }
  let queryMs = Infinity;
  for (let pass = 0; pass < 3; pass++) {
    const t0 = performance.now();
    for (const [x0, y0, x1, y1] of pairs) world.findPath(x0, y0, x1, y1, 16, 56, 24);
    queryMs = Math.min(queryMs, (performance.now() - t0) / pairs.length);
  }
  // Only the paths that end at the goal: a longer one comes back as its first piece.
  let pathLength = 0,
    straightLength = 0,
    whole = 0;
  for (const [x0, y0, x1, y1] of pairs) {
    const p = world.findPath(x0, y0, x1, y1, 16, 56, 24);
    if (p[p.length - 2] !== x1 || p[p.length - 1] !== y1) continue;
    let x = x0,
      y = y0;
    for (let k = 0; k < p.length; k += 2) {
      pathLength += Math.hypot(p[k] - x, p[k + 1] - y);
      x = p[k];
      y = p[k + 1];
    }
    straightLength += Math.hypot(x1 - x0, y1 - y0);
    whole++;
  }
  world.destroy();
  const buildMs = median(builds),
    patchMs = median(patches);
  const rows: BenchRow[] = [
    {
      measure: `navmesh build, MAP12 (${doc.sectors.length} sectors, ${info.triangles} triangles; world creation, median of 9)`,
      value: `${buildMs.toFixed(2)} ms`,
      anchor: "goal < 50 ms",
      ratio: `${(buildMs / 50).toFixed(2)}x of goal`,
      pass: buildMs < 50,
    },
    {
      measure: `one-vertex patch: wwWorld_SetLevel re-cuts ${recut} sector(s), median of 41`,
      value: `${patchMs.toFixed(3)} ms`,
      anchor: "goal < 2 ms",
      ratio: `${(patchMs / 2).toFixed(2)}x of goal`,
      pass: patchMs < 2,
    },
    {
      measure: `path query, ${pairs.length} random reachable pairs (of ${tried} tried), radius 16, mean`,
      value: `${(queryMs * 1000).toFixed(1)} µs`,
      anchor: "goal < 100 µs",
      ratio: `${(queryMs / 0.1).toFixed(2)}x of goal`,
      pass: queryMs < 0.1,
    },
    {
      measure: "first path query on a fresh world (works out the landmark table), cold | warm",
      value: `${firstMs[0].toFixed(1)} | ${firstMs[1].toFixed(1)} ms`,
      anchor: "the navmesh build",
      ratio: `${(firstMs[1] / buildMs).toFixed(2)}x warm`,
      pass: undefined,
    },
    {
      measure: `path length, the ${whole} pairs whose path ends at the goal (the rest: a first piece)`,
      value: `${(pathLength / whole).toFixed(1)} mean`,
      anchor: `straight lines: ${(straightLength / whole).toFixed(1)} mean`,
      ratio: `${(pathLength / straightLength).toFixed(3)}x`,
      pass: undefined,
    },
  ];
  printTable("navigation mesh, freedoom2 MAP12, wasm in Node (shared machine: noisy)", rows);
  return rows.every((r) => r.pass !== false);
}

if (process.argv[1]?.endsWith("navmesh.ts")) process.exit((await navMeshBench()) ? 0 : 1);
