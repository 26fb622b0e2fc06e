// Unit movement benchmark (npm run bench runs it): the scenarios (circle swap,
// crowds on an open area and through 41 pillars, the RTS storm, 10,000 units, and the engine
// bench's crowd: 10,000 default-sized units on a 64-unit grid patrolling 48 north and back) run
//   1. in build/core.wasm through its exports,
//   2. natively (core-wasm/build/bench_units, the same C),
//   3. in @recast-navigation/core's Crowd (dtCrowd) on a navmesh of the same rectangles,
//      with the same agent counts, radius, speed and acceleration,
// printed as one table with ratios against the targets of the issue:
//   ≤ 1.5 µs per unit per tick in wasm at 1,000 dense units (circle swap; issues 10 and 14,
//   tighter than the units issue's 2), ≥ 3x faster than
//   dtCrowd there, a 10,000-unit tick under 8 ms in wasm (the circle stress and the patrol
//   crowd), wasm/native ≤ 1.3.
// Quality beside speed: share of units within 1 map unit of their goal at the end (strict,
// the same test for both engines), the share the core counts as arrived (its crowded-goal
// rule, docs/units.md), the worst hard-radius overlap, and (storm) the time until both
// door groups are through and the share of them through at the end; (patrol) the patrol
// points reached in turn per unit (the crowd's throughput, dtCrowd has no patrol).
// map12-200: 200 default units crossing freedoom2 MAP12 between random reachable points
// (./map12Crowd.ts: how the pairs and the run time are chosen, and the level as Recast's
// input for dtCrowd); no native run (the level comes from the WAD importer, in TypeScript).
// Then the navigation mesh rows on freedoom2 MAP12 (./navmesh.ts).
// Timing: native and wasm time whole runs (best of 3..40 runs, at least 1 s; one run when it takes over 3 s, after an
// untimed quality pass that also lets V8 tier the wasm up); dtCrowd sums its update calls per
// run (its ticks are long enough for the timer) by the same rule, its quality figures from
// its first run. Every engine is timed in two rounds a few minutes apart (this shared machine
// has slow spells of seconds), the faster round kept.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, readdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { performance } from "node:perf_hooks";
import { init, Crowd, type CrowdAgent } from "@recast-navigation/core";
import { generateSoloNavMesh } from "@recast-navigation/generators";
import { GroupDefLayout, UnitDefLayout, type StructLayout } from "../../web/src/core/abi.generated";
import { map12Crossing } from "./map12Crowd";
import { navMeshBench } from "./navmesh";

const root = fileURLToPath(new URL("../..", import.meta.url));
const core = join(root, "core-wasm");
const buildDir = process.env.WW_BUILD ?? "build"; // e.g. WW_BUILD=build-units for a private build
execFileSync("make", ["-C", core, "--no-print-directory", `BUILD=${buildDir}`, `${buildDir}/bench_units`, `${buildDir}/core.wasm`], { stdio: "inherit" });

interface Scenario {
  scenario: string;
  units: number;
  ticks: number;
  hardRadius: number;
  softRadius: number;
  maxSpeed: number;
  acceleration: number;
  deceleration: number;
  height: number;
  turnRate: number;
  heading: number;
  spacing: number;
  /** 1: each unit patrols start -> goal and back (ping-pong) instead of moving to goal. */
  patrol: number;
  rects: [number, number, number, number][];
  start: number[];
  goal: number[];
  group: number[];
  groupGoal: number[];
  doorGroup: number[];
  /** map12: the packed level, the Recast input and the floor height (dtCrowd's y) under each start and goal. */
  blob?: Uint8Array;
  soup?: { positions: number[]; indices: number[] };
  startFloor?: number[];
  goalFloor?: number[];
}
interface Result {
  runs?: number;
  arrived?: number;
  doorThrough?: number;
  legs?: number;
  usPerUnitTick: number;
  tickMs: number;
  reached: number;
  worstOverlap: number;
  doorClearSeconds: number;
}

const dir = mkdtempSync(join(tmpdir(), "ww-units-"));
execFileSync(join(core, buildDir, "bench_units"), ["--write", dir]);
const names = readdirSync(dir).filter((f) => f.endsWith(".json"));
const order = [
  "circle-250",
  "circle-1000",
  "circle-4000",
  "crowd-25",
  "crowd-250",
  "crowd-1000",
  "pillars-25",
  "pillars-250",
  "pillars-1000",
  "storm-1024",
  "stress-10000",
  "patrol-10000",
  "map12-200",
];
const only = process.env.WW_BENCH_ONLY?.split(","); // e.g. WW_BENCH_ONLY=crowd-25,circle-1000 (iteration; the full run has none)
const scenarios: Scenario[] = order
  .filter((n) => names.includes(`${n}.json`) && (!only || only.includes(n)))
  .map((n) => JSON.parse(readFileSync(join(dir, `${n}.json`), "utf8")));
const map12 = !only || only.includes("map12-200") ? await map12Crossing(200, 1412) : undefined;
if (map12)
  scenarios.push({
    scenario: "map12",
    units: map12.units,
    ticks: map12.ticks,
    hardRadius: 16,
    softRadius: 24,
    maxSpeed: 160,
    acceleration: 640,
    deceleration: 960,
    height: 56,
    turnRate: 2 * Math.PI,
    heading: 0,
    spacing: 0,
    patrol: 0,
    rects: [],
    start: map12.start,
    goal: map12.goal,
    group: map12.start.filter((_, i) => i % 2 === 0).map(() => -1),
    groupGoal: [],
    doorGroup: [],
    blob: map12.blob,
    soup: { positions: map12.positions, indices: map12.indices },
    startFloor: map12.startFloor,
    goalFloor: map12.goalFloor,
  });

/** Within this of its goal a unit has reached it: 1 map unit (2 hard radii in the rectangle scenes), and never less than the core's arrive distance (half the hard radius: MAP12's units). */
const reachOf = (s: Scenario) => Math.max(1, s.hardRadius / 2);

// ---- native ----
// Run twice, before and after the wasm and dtCrowd runs, the faster kept per scenario: this
// shared machine has slow spells of seconds, and each engine gets two windows of time.
function runNative(): Map<string, Result> {
  const lines = execFileSync(join(core, buildDir, "bench_units"), { encoding: "utf8" })
    .trim()
    .split("\n")
    .map((l) => JSON.parse(l));
  return new Map<string, Result>(lines.map((r) => [`${r.scenario}-${r.units}`, r]));
}
const native = runNative();

// ---- wasm ----
const { instance } = await WebAssembly.instantiate(readFileSync(join(core, buildDir, "core.wasm")), {
  env: {
    ww_host_log: () => {},
    ww_host_abort: () => {
      throw new Error("ww abort");
    },
  },
});
const ww = instance.exports as Record<string, (...a: number[]) => number> & { memory: WebAssembly.Memory };
const memory = ww.memory;

function doorClear(s: Scenario, x: (i: number) => number): boolean {
  for (let i = 0; i < s.units; i++) if (s.group[i] >= 0 && s.doorGroup[s.group[i]] && x(i) <= 124) return false;
  return true;
}

function worstOverlap(s: Scenario, xs: Float64Array, ys: Float64Array): number {
  // Grid of 2r cells: each pair within 2r is in neighbouring cells.
  const cell = 2 * s.hardRadius,
    buckets = new Map<string, number[]>();
  for (let i = 0; i < s.units; i++) {
    const k = `${Math.floor(xs[i] / cell)},${Math.floor(ys[i] / cell)}`;
    (buckets.get(k) ?? buckets.set(k, []).get(k)!).push(i);
  }
  let worst = 0;
  for (let i = 0; i < s.units; i++) {
    const cx = Math.floor(xs[i] / cell),
      cy = Math.floor(ys[i] / cell);
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++) {
        for (const j of buckets.get(`${cx + dx},${cy + dy}`) ?? []) {
          if (j <= i) continue;
          const d = Math.hypot(xs[i] - xs[j], ys[i] - ys[j]);
          worst = Math.max(worst, 2 * s.hardRadius - d);
        }
      }
  }
  return worst;
}

/** Writes fields over the default def the core wrote at ptr (ww_*_def_default), at the generated offsets. */
function writeDef<F extends string>(ptr: number, layout: StructLayout<F>, values: Partial<Record<F, number>>): void {
  const view = new DataView(memory.buffer, ptr, layout.size);
  for (const name of Object.keys(values) as F[]) {
    const { offset, type } = layout.fields[name];
    const value = values[name]!;
    if (type === "f64") view.setFloat64(offset, value, true);
    else if (type === "i32") view.setInt32(offset, value, true);
    else if (type === "u32") view.setUint32(offset, value, true);
    else view.setUint16(offset, value, true);
  }
}

/** Builds the scenario's world in the wasm core (the calls bench_units.c makes natively). */
function buildWasm(s: Scenario): { world: number; level: number; groupCount: number } {
  const blob = s.blob ?? readFileSync(join(dir, `${s.scenario}-${s.units}.wwlv`));
  const bp = ww.ww_alloc(blob.length);
  new Uint8Array(memory.buffer, bp, blob.length).set(blob);
  const level = ww.ww_level_load(bp, blob.length) >>> 0;
  ww.ww_free(bp);
  const world = ww.ww_world_create(level, 1 / 60, 4096) >>> 0;
  const groupCount = s.groupGoal.length / 2;
  const groups: number[] = [];
  const def = ww.ww_alloc(Math.max(UnitDefLayout.size, GroupDefLayout.size));
  for (let g = 0; g < groupCount; g++) {
    ww.ww_group_def_default(def);
    writeDef(def, GroupDefLayout, { shape: 2, spacing: s.spacing, turnRate: 1.0, facing: 0 });
    groups.push(ww.ww_world_create_group(world, def) >>> 0);
  }
  const units: number[] = [];
  for (let i = 0; i < s.units; i++) {
    const group = s.group[i] >= 0 ? groups[s.group[i]] : 0;
    ww.ww_unit_def_default(def);
    writeDef(def, UnitDefLayout, {
      x: s.start[2 * i],
      y: s.start[2 * i + 1],
      heading: s.heading,
      hardRadius: s.hardRadius,
      softRadius: s.softRadius,
      height: s.height,
      stepHeight: 24,
      maxSpeed: s.maxSpeed,
      acceleration: s.acceleration,
      deceleration: s.deceleration,
      turnRate: s.turnRate,
      turnRadius: 0,
      arriveDistance: 0,
      priority: 0,
      groupIndex1: group & 0xffff,
      groupGeneration: group >>> 16,
      userTag: 0,
    });
    units.push(ww.ww_world_create_unit(world, def) >>> 0);
  }
  ww.ww_free(def);
  const points = s.patrol ? ww.ww_alloc(32) : 0;
  for (let i = 0; i < s.units; i++) {
    if (s.patrol) {
      new Float64Array(memory.buffer, points, 4).set([s.start[2 * i], s.start[2 * i + 1], s.goal[2 * i], s.goal[2 * i + 1]]);
      ww.ww_unit_patrol(world, units[i], points, 2, 1); // wwPatrolMode 1: ping-pong
    } else if (s.group[i] < 0) ww.ww_unit_move_to(world, units[i], s.goal[2 * i], s.goal[2 * i + 1]);
  }
  if (points) ww.ww_free(points);
  for (let g = 0; g < groupCount; g++) ww.ww_group_move_to(world, groups[g], s.groupGoal[2 * g], s.groupGoal[2 * g + 1]);
  return { world, level, groupCount };
}

// Timing as in bench_units.c: whole runs, one clock read around all the ticks, repeated
// until 1 s is spent and at least 3 runs are done (a single run over 3 s, the storm,
// counts as enough), at most 40, the fastest reported: one run of a large scenario
// moved 20-40% between runs on this shared 2-core machine. The quality pass before
// them also warms the module up (V8 starts wasm in its baseline compiler and tiers up
// hot functions later), so the timed runs measure the optimised code, as natively.
const TIMED_SECONDS = 1.0,
  TIMED_RUNS = 40,
  MIN_RUNS = 3,
  LONG_RUN_MS = 3000;

function runWasm(s: Scenario): Result & { runs: number; arrived: number; doorThrough: number; legs: number } {
  const { world, level } = buildWasm(s);
  const out = ww.ww_alloc(64 * s.units),
    counters = ww.ww_alloc(64);
  let worst = 0,
    clear = -1;
  const read = () => {
    ww.ww_world_get_states(world, out, s.units);
    return new Float64Array(memory.buffer, out, 8 * s.units);
  };
  // Patrol: legs[i] counts the patrol points unit i reached in turn (within its arrive
  // distance, hardRadius / 2, plus 1 map unit; goal first), as bench_units.c does.
  const legs = s.patrol ? new Uint32Array(s.units) : undefined,
    legReach = 0.5 * s.hardRadius + 1;
  for (let t = 0; t < s.ticks; t++) {
    ww.ww_world_step(world, 1);
    ww.ww_world_counters(world, counters);
    worst = Math.max(worst, new Float64Array(memory.buffer, counters, 8)[7]);
    if (legs) {
      const st = read();
      for (let i = 0; i < s.units; i++) {
        const next = legs[i] & 1 ? s.start : s.goal;
        const dx = st[8 * i] - next[2 * i],
          dy = st[8 * i + 1] - next[2 * i + 1];
        if (dx * dx + dy * dy <= legReach * legReach) legs[i]++;
      }
    }
    if (s.scenario === "storm" && clear < 0 && t % 10 === 9) {
      const st = read();
      if (doorClear(s, (i) => st[8 * i])) clear = (t + 1) / 60;
    }
  }
  const st = read();
  let reached = 0,
    arrived = 0,
    doorUnits = 0,
    doorThrough = 0;
  for (let i = 0; i < s.units; i++) {
    reached += Math.hypot(st[8 * i] - s.goal[2 * i], st[8 * i + 1] - s.goal[2 * i + 1]) <= reachOf(s) ? 1 : 0;
    arrived += st[8 * i + 4] === 4 ? 1 : 0; // ReachedGoal: the core's rule (a crowded goal counts near it)
    const door = s.group[i] >= 0 && s.doorGroup[s.group[i]] === 1;
    doorUnits += door ? 1 : 0;
    doorThrough += door && st[8 * i] > 124 ? 1 : 0;
  }
  ww.ww_world_destroy(world);
  ww.ww_level_destroy(level);
  ww.ww_free(out);
  ww.ww_free(counters);
  const { best, runs } = timeWasm(s);
  return {
    usPerUnitTick: (best * 1000) / s.ticks / s.units,
    tickMs: best / s.ticks,
    reached: reached / s.units,
    worstOverlap: worst,
    doorClearSeconds: clear,
    runs,
    arrived: arrived / s.units,
    doorThrough: doorUnits ? doorThrough / doorUnits : -1,
    legs: legs ? legs.reduce((a, b) => a + b, 0) / s.units : -1,
  };
}

/** The timed runs alone: the fastest whole run, in ms. */
function timeWasm(s: Scenario): { best: number; runs: number } {
  let best = Infinity,
    spent = 0,
    runs = 0;
  while (runs === 0 || (runs < TIMED_RUNS && (spent < TIMED_SECONDS * 1000 || (runs < MIN_RUNS && best < LONG_RUN_MS)))) {
    const b = buildWasm(s);
    const t0 = performance.now();
    ww.ww_world_step(b.world, s.ticks);
    const ms = performance.now() - t0;
    ww.ww_world_destroy(b.world);
    ww.ww_level_destroy(b.level);
    best = Math.min(best, ms);
    spent += ms;
    runs++;
  }
  return { best, runs };
}

// ---- dtCrowd ----
await init();
// The same timing rule as for the core: whole runs (here the sum of the update calls),
// repeated until TIMED_SECONDS are spent and MIN_RUNS are done (one run over
// LONG_RUN_MS is enough), at most TIMED_RUNS, the fastest reported; the quality figures
// come from the first run.
function runCrowd(s: Scenario): (Result & { runs: number }) | undefined {
  const positions: number[] = s.soup?.positions ?? [],
    indices: number[] = s.soup?.indices ?? [];
  for (const [x0, y0, x1, y1] of s.rects) {
    const b = positions.length / 3;
    positions.push(x0, 0, y0, x1, 0, y0, x1, 0, y1, x0, 0, y1);
    indices.push(b, b + 2, b + 1, b, b + 3, b + 2); // counter-clockwise seen from +y (up)
  }
  // The rectangle scenes (radius 0.5) on 0.2 cells; MAP12 (radius 16, steps of 24) on 4 x 2 cells, a quarter radius wide.
  const cs = s.soup ? s.hardRadius / 4 : 0.2,
    ch = s.soup ? 2 : 0.2;
  const { success, navMesh } = generateSoloNavMesh(positions, indices, {
    cs,
    ch,
    walkableRadius: Math.ceil(s.hardRadius / cs),
    walkableHeight: Math.ceil(s.height / ch),
    walkableClimb: s.soup ? Math.floor(24 / ch) : 2,
    maxEdgeLen: s.soup ? 48 : 12,
  });
  if (!success || !navMesh) return undefined;
  let quality: Omit<Result, "usPerUnitTick" | "tickMs"> | undefined;
  let best = Infinity,
    spent = 0,
    runs = 0;
  while (runs === 0 || (runs < TIMED_RUNS && (spent < TIMED_SECONDS * 1000 || (runs < MIN_RUNS && best < LONG_RUN_MS)))) {
    const first = runs === 0;
    const crowd = new Crowd(navMesh, { maxAgents: s.units, maxAgentRadius: s.hardRadius + 0.1 });
    // Targets snap to the mesh within two radii across and three up or down (the library's default is 1 map unit).
    crowd.navMeshQuery.defaultQueryHalfExtents = { x: 2 * s.hardRadius, y: 3 * s.hardRadius, z: 2 * s.hardRadius };
    const agents: CrowdAgent[] = [];
    for (let i = 0; i < s.units; i++) {
      // collisionQueryRange: the library's default 2.5 is 5 radii of the rectangle scenes' units; the same 5 radii on MAP12.
      const a = crowd.addAgent(
        { x: s.start[2 * i], y: s.startFloor?.[i] ?? 0, z: s.start[2 * i + 1] },
        { radius: s.hardRadius, height: s.height, maxSpeed: s.maxSpeed, maxAcceleration: s.acceleration, collisionQueryRange: 5 * s.hardRadius },
      );
      a.requestMoveTarget({ x: s.goal[2 * i], y: s.goalFloor?.[i] ?? 0, z: s.goal[2 * i + 1] });
      agents.push(a);
    }
    let elapsed = 0,
      worst = 0,
      clear = -1;
    const xs = new Float64Array(s.units),
      ys = new Float64Array(s.units);
    const read = () => {
      for (let i = 0; i < s.units; i++) {
        const p = agents[i].position();
        xs[i] = p.x;
        ys[i] = p.z;
      }
    };
    for (let t = 0; t < s.ticks; t++) {
      const t0 = performance.now();
      crowd.update(1 / 60);
      elapsed += performance.now() - t0;
      if (first && (t % 30 === 29 || (s.scenario === "storm" && clear < 0 && t % 10 === 9))) {
        read();
        if (t % 30 === 29) worst = Math.max(worst, worstOverlap(s, xs, ys));
        if (s.scenario === "storm" && clear < 0 && doorClear(s, (i) => xs[i])) clear = (t + 1) / 60;
      }
    }
    if (first) {
      read();
      let reached = 0,
        doorUnits = 0,
        doorThrough = 0;
      for (let i = 0; i < s.units; i++) {
        reached += Math.hypot(xs[i] - s.goal[2 * i], ys[i] - s.goal[2 * i + 1]) <= reachOf(s) ? 1 : 0;
        const door = s.group[i] >= 0 && s.doorGroup[s.group[i]] === 1;
        doorUnits += door ? 1 : 0;
        doorThrough += door && xs[i] > 124 ? 1 : 0;
      }
      quality = { reached: reached / s.units, worstOverlap: worst, doorClearSeconds: clear, doorThrough: doorUnits ? doorThrough / doorUnits : -1 };
    }
    crowd.destroy();
    best = Math.min(best, elapsed);
    spent += elapsed;
    runs++;
  }
  navMesh.destroy();
  return { usPerUnitTick: (best * 1000) / s.ticks / s.units, tickMs: best / s.ticks, runs, ...quality! };
}

// ---- table ----
const f = (x: number, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : "-");
const rows: string[][] = [
  [
    "scenario",
    "units",
    "ticks",
    "runs w|n|dt",
    "wasm µs/u/t",
    "native µs/u/t",
    "dtCrowd µs/u/t",
    "dtCrowd/wasm",
    "wasm/native",
    "wasm tick ms",
    "reached wasm|dtCrowd",
    "arrived wasm",
    "worst overlap wasm|dtCrowd",
    "door clear s wasm|dtCrowd",
    "door through wasm|dtCrowd",
    "patrol legs/unit wasm|native",
  ],
];
let ok = true;
const checks: string[] = [];
let worstRatio = 0;
// First round: wasm (quality and timing) and dtCrowd; second round: native, wasm and dtCrowd timed again.
const firstRound = scenarios.map((s) => ({ s, w: runWasm(s), c: s.units <= 4096 ? runCrowd(s) : undefined }));
const nativeAgain = runNative();
for (const { s, w, c } of firstRound) {
  const again = timeWasm(s);
  if (again.best / s.ticks < w.tickMs) {
    w.tickMs = again.best / s.ticks;
    w.usPerUnitTick = (again.best * 1000) / s.ticks / s.units;
  }
  w.runs += again.runs;
  const crowdAgain = c ? runCrowd(s) : undefined;
  if (c && crowdAgain) {
    c.usPerUnitTick = Math.min(c.usPerUnitTick, crowdAgain.usPerUnitTick);
    c.tickMs = Math.min(c.tickMs, crowdAgain.tickMs);
    c.runs += crowdAgain.runs;
  }
}
for (const { s, w, c } of firstRound) {
  const key = `${s.scenario}-${s.units}`;
  // No native run for map12 (its level is imported in TypeScript): native columns "-".
  const n0 = native.get(key),
    n1 = nativeAgain.get(key);
  const n = n0 && n1 ? { ...(n1.usPerUnitTick < n0.usPerUnitTick ? n1 : n0), runs: (n0.runs ?? 0) + (n1.runs ?? 0) } : undefined;
  const ratioNative = n ? w.usPerUnitTick / n.usPerUnitTick : NaN;
  if (n) worstRatio = Math.max(worstRatio, ratioNative);
  rows.push([
    s.scenario,
    String(s.units),
    String(s.ticks),
    `${w.runs}|${n?.runs ?? "-"}|${c?.runs ?? "-"}`,
    f(w.usPerUnitTick, 3),
    f(n?.usPerUnitTick ?? NaN, 3),
    c ? f(c.usPerUnitTick, 3) : "-",
    c ? f(c.usPerUnitTick / w.usPerUnitTick) : "-",
    f(ratioNative),
    f(w.tickMs, 3),
    `${f(w.reached)}|${c ? f(c.reached) : "-"}`,
    f(w.arrived ?? NaN),
    `${f(w.worstOverlap, 3)}|${c ? f(c.worstOverlap, 3) : "-"}`,
    s.scenario === "storm"
      ? `${w.doorClearSeconds < 0 ? "not in run" : f(w.doorClearSeconds, 1)}|${c ? (c.doorClearSeconds < 0 ? "not in run" : f(c.doorClearSeconds, 1)) : "-"}`
      : "",
    s.scenario === "storm" ? `${f(w.doorThrough ?? NaN)}|${c ? f(c.doorThrough ?? NaN) : "-"}` : "",
    s.patrol ? `${f(w.legs, 3)}|${f(n?.legs ?? NaN, 3)}` : "",
  ]);
  if (key === "circle-1000") {
    const a = w.usPerUnitTick <= 1.5,
      b = c !== undefined && c.usPerUnitTick / w.usPerUnitTick >= 3;
    checks.push(
      `1,000 dense units (circle swap): wasm ${f(w.usPerUnitTick, 3)} µs/unit/tick (target ≤ 1.5, issues 10 and 14) ${a ? "PASS" : "MISS"}; dtCrowd/wasm ${c ? f(c.usPerUnitTick / w.usPerUnitTick) : "-"} (target ≥ 3) ${b ? "PASS" : "MISS"}`,
    );
    ok &&= a && b;
  }
  if (key === "stress-10000" || key === "patrol-10000") {
    const a = w.tickMs < 8;
    const what = key === "stress-10000" ? "10,000 units (circle swap)" : "10,000 units patrolling (the engine bench's crowd)";
    checks.push(`${what}: wasm tick ${f(w.tickMs, 3)} ms (target < 8) ${a ? "PASS" : "MISS"}`);
    ok &&= a;
  }
}
checks.push(`wasm/native worst over scenarios: ${f(worstRatio)} (target ≤ 1.3) ${worstRatio <= 1.3 ? "PASS" : "MISS"}`);
ok &&= worstRatio <= 1.3;
const widths = rows[0].map((_, i) => Math.max(...rows.map((r) => r[i].length)));
for (const r of rows) console.log(r.map((c, i) => c.padEnd(widths[i])).join("  "));
console.log("");
for (const c of checks) console.log(c);
console.log(
  "reached: within 1 map unit of the goal (storm: of the final formation slot, facing the straight start-goal line) after the run's ticks; map12: within 8, the arrive distance of its units (radius 16).",
);
console.log(
  "runs: crowd and pillars 40 s (25, 250 units) and 53 s (1,000: 1.3 × the longest way, 114, at 3 per second + 3 s), long enough for every unit unhindered; circle swap 20 s (250), 15 s (1,000), 5 s (4,000), too short for the outer rings; storm 80 s.",
);
if (map12)
  console.log(
    `map12: ${map12.units} random reachable pairs on freedoom2 MAP12 (seed 1412), paths ${(map12.pathLength / map12.units).toFixed(0)} map units on average, ${map12.longestPath.toFixed(0)} the longest; run ${map12.ticks / 60} s = 1.3 × longest / 160 + 3 s, rounded up: every unit could arrive unhindered.`,
  );
console.log("arrived: in the core's ReachedGoal state (counts units stopped near a goal taken by arrived units, docs/units.md).");
console.log("patrol legs: patrol points reached in turn per unit in the run (within hardRadius / 2 + 1), wasm|native: equal when the runs agree.");
rmSync(dir, { recursive: true, force: true });
ok = (await navMeshBench()) && ok;
process.exit(ok ? 0 : 1);
