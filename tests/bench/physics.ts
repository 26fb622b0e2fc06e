// The swordsman's physics benchmark (npm run bench runs it): core-wasm/bench/bench_physics.c
// built natively and as a wasm32-wasi program of the same C, run under the same CPU-time
// clock, printed as one table with ratios against the goals:
//   one character tick (4 substeps, the sword, its contacts) < 25 µs in wasm; 100
//   characters swinging < 3 ms per tick; wasm/native ≤ 1.5; a 10-second move re-simulated
//   from scratch < 15 ms in wasm;
// beside the published anchors (quoted, not measured here: Box3D's ragdoll, 14 bodies and
// 13 jointed springs at 60 Hz with 4 substeps, 23–29 µs per step natively on one core of a
// Ryzen 7950X; MuJoCo's humanoid 25–36 µs per step per core) and a same-run native anchor,
// the same scene with 1 substep. Quality beside speed: the largest joint anchor gap and
// limit overshoot on the bench move, a limp figure's kinetic energy after 10 s, and the
// native and wasm state hashes of the same scenario (they must agree).
// Times are CPU time of the process (this machine is shared, wall time is not the code's),
// best of several runs; under load they are still noisy.
import { execFileSync } from "node:child_process";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { allPassed, printTable, type BenchRow } from "./table";
import { loadCoreNode } from "../../web/src/core/node";
import { simulateMove } from "../../web/src/core/moves";
import { packMove } from "../../web/src/level/packMove";
import { flagKeys } from "../../web/src/moves/outcome";
import { blockMove, slashMove, thrustMove } from "../../web/src/moves/presets";
import type { Move, MovePointKey } from "../../web/src/level/types";

const root = fileURLToPath(new URL("../..", import.meta.url));
const core = join(root, "core-wasm");
const buildDir = process.env.WW_BUILD ?? "build";
execFileSync("make", ["-C", core, "--no-print-directory", `BUILD=${buildDir}`, `${buildDir}/bench_physics`, `${buildDir}/bench_physics.wasm`], {
  stdio: "inherit",
});

interface Result {
  characterTickUs: number;
  characterTickOneSubstepUs: number;
  crowd100TickMs: number;
  resim10sMs: number;
  maxAnchorGapMm: number;
  maxLimitExcessDeg: number;
  maxTipSpeed: number;
  limpEnergyRatio: number;
  resimHash: string;
  determinismHash: string;
}

function runNative(): Result {
  return JSON.parse(execFileSync(join(core, buildDir, "bench_physics"), { encoding: "utf8" })) as Result;
}

/** The wasm build runs under Node's WASI in a child process (scripts/run-wasi.mjs), its stdout parsed. */
function runWasm(): Result {
  const runner = join(core, "scripts", "run-wasi.mjs");
  const out = execFileSync(process.execPath, ["--no-warnings", runner, join(core, buildDir, "bench_physics.wasm")], { encoding: "utf8" });
  return JSON.parse(out) as Result;
}

const native = runNative();
const wasm = runWasm();
const fmt = (v: number, digits = 1) => v.toFixed(digits);
const rows: BenchRow[] = [
  {
    measure: "one character tick, wasm (4 substeps, sword, contacts)",
    value: `${fmt(wasm.characterTickUs)} µs`,
    anchor: "goal < 25 µs",
    ratio: `${fmt(wasm.characterTickUs / 25, 2)}x`,
    pass: wasm.characterTickUs < 25,
  },
  {
    measure: "one character tick, native",
    value: `${fmt(native.characterTickUs)} µs`,
    anchor: "Box3D ragdoll 23–29 µs (quoted, 7950X)",
    ratio: `${fmt(native.characterTickUs / 26, 2)}x`,
    pass: undefined,
  },
  {
    measure: "one character tick, native",
    value: `${fmt(native.characterTickUs)} µs`,
    anchor: "MuJoCo humanoid 25–36 µs (quoted)",
    ratio: `${fmt(native.characterTickUs / 30.5, 2)}x`,
    pass: undefined,
  },
  {
    measure: "one character tick, native, 4 substeps vs 1 (same run)",
    value: `${fmt(native.characterTickUs)} µs`,
    anchor: `1 substep ${fmt(native.characterTickOneSubstepUs)} µs (it projects a whole tick's drift)`,
    ratio: `${fmt(native.characterTickUs / native.characterTickOneSubstepUs, 2)}x`,
    pass: undefined,
  },
  {
    measure: "wasm / native, one character tick",
    value: `${fmt(wasm.characterTickUs)} / ${fmt(native.characterTickUs)} µs`,
    anchor: "goal ≤ 1.5",
    ratio: `${fmt(wasm.characterTickUs / native.characterTickUs, 2)}`,
    pass: wasm.characterTickUs / native.characterTickUs <= 1.5,
  },
  {
    measure: "100 characters swinging, one tick, wasm",
    value: `${fmt(wasm.crowd100TickMs, 2)} ms`,
    anchor: "goal < 3 ms",
    ratio: `${fmt(wasm.crowd100TickMs / 3, 2)}x`,
    pass: wasm.crowd100TickMs < 3,
  },
  {
    measure: "10-second move re-simulated from scratch, wasm",
    value: `${fmt(wasm.resim10sMs)} ms`,
    anchor: "goal < 15 ms",
    ratio: `${fmt(wasm.resim10sMs / 15, 2)}x`,
    pass: wasm.resim10sMs < 15,
  },
  {
    measure: "largest joint anchor gap, bench move",
    value: `${fmt(wasm.maxAnchorGapMm, 2)} mm`,
    anchor: "goal < 1 mm",
    ratio: `${fmt(wasm.maxAnchorGapMm, 2)}x`,
    pass: wasm.maxAnchorGapMm < 1,
  },
  {
    measure: "largest limit overshoot, bench move",
    value: `${fmt(wasm.maxLimitExcessDeg, 2)}°`,
    anchor: "goal < 0.5°",
    ratio: `${fmt(wasm.maxLimitExcessDeg / 0.5, 2)}x`,
    pass: wasm.maxLimitExcessDeg < 0.5,
  },
  {
    measure: "fastest sword tip, bench move",
    value: `${fmt(wasm.maxTipSpeed)} m/s`,
    anchor: "",
    ratio: "",
    pass: undefined,
  },
  {
    measure: "limp figure's kinetic energy after 10 s (no gravity)",
    value: `x${fmt(wasm.limpEnergyRatio, 3)}`,
    anchor: "≤ x1.01 (no gain)",
    ratio: `${fmt(wasm.limpEnergyRatio, 3)}`,
    pass: wasm.limpEnergyRatio <= 1.01,
  },
  {
    measure: "state hash, 3 characters x 600 ticks",
    value: `wasm ${wasm.determinismHash}`,
    anchor: `native ${native.determinismHash}`,
    ratio: wasm.determinismHash === native.determinismHash ? "equal" : "DIFFER",
    pass: wasm.determinismHash === native.determinismHash && wasm.resimHash === native.resimHash,
  },
];
// The move editor's path: a move's words through ww_move_simulate, every tick's frame
// recorded, from Node (what the engine worker runs after each edit).
const editorCore = await loadCoreNode();
const slash = slashMove();
const repeat = (keys: MovePointKey[]) =>
  Array.from({ length: 7 }, (_, r) => keys.map((k) => ({ ...k, t: k.t + 1.4 * r })))
    .flat()
    .filter((k) => k.t <= 10);
const tenSeconds: Move = {
  ...slash,
  name: "ten",
  duration: 10,
  tracks: { ...slash.tracks, rightHand: repeat(slash.tracks.rightHand), swordTip: repeat(slash.tracks.swordTip) },
};
const tenWords = packMove(tenSeconds);
const cpuMs = () => process.cpuUsage().user / 1000;
/** Best of five CPU-time runs of the editor's re-simulation, with the dummy `opponent` m in front (0: none). */
function editorPath(opponent: number): number {
  let best = Infinity;
  for (let round = 0; round < 5; round++) {
    const t0 = cpuMs();
    simulateMove(editorCore, tenWords, 600, opponent);
    best = Math.min(best, cpuMs() - t0);
  }
  return best;
}
const editorBest = editorPath(1.3);
const editorAlone = editorPath(0);
// Quality beside it: how many of the duel's keys the simulated body misses (moves/outcome.ts).
const duelKeys = [slashMove(), thrustMove(), blockMove()].map((m) => {
  const sim = simulateMove(editorCore, packMove(m), Math.round(m.duration * 60));
  const judged = ["rightHand", "leftHand", "swordTip"].reduce((n, t) => n + m.tracks[t as "rightHand"].length, 0);
  return { flagged: flagKeys(m, sim).length, judged };
});
const flagged = duelKeys.reduce((n, d) => n + d.flagged, 0);
const judged = duelKeys.reduce((n, d) => n + d.judged, 0);
rows.push(
  {
    measure: "10-second move, editor path (ww_move_simulate + frames, opponent), wasm",
    value: `${fmt(editorBest)} ms`,
    anchor: `goal < 15 ms; the C re-simulation ${fmt(wasm.resim10sMs)} ms`,
    ratio: `${fmt(editorBest / 15, 2)}x`,
    pass: editorBest < 15,
  },
  {
    // What the dummy costs: it is a second full figure, so the path above is about twice this.
    measure: "the same editor path without the dummy opponent, wasm",
    value: `${fmt(editorAlone)} ms`,
    anchor: `with the dummy ${fmt(editorBest)} ms`,
    ratio: `${fmt(editorBest / editorAlone, 2)}x`,
    pass: undefined,
  },
  {
    measure: "duel sample's keys met (within 0.2 m near their time)",
    value: `${judged - flagged} of ${judged}`,
    anchor: "all",
    ratio: `${fmt((judged - flagged) / Math.max(1, judged), 2)}`,
    pass: flagged === 0,
  },
);
printTable("Wrightwood physics bench (CPU time; the machine is shared, figures are noisy)", rows);
process.exitCode = allPassed(rows) ? 0 : 1;
