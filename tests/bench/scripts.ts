// Script VM benchmark: the same small programs written idiomatically in the level
// script language and in Lua 5.4 (Debian's lua5.4), the VM native (clang -O3,
// core-wasm/build/bench_script) against lua5.4 and the VM in wasm (build/core_bench.wasm,
// the same C) against native; 10,000 waiting threads' idle tick and waking 1,000 on one
// event (wasm, the page's core); compiling a 2,000-line script in Node. Each figure is
// the best of a few runs (the machine is shared); all anchors are measured in this run.
// The VM's programs are timed in CPU time on all three sides (Lua's os.clock, the native
// runner's process clock, Node's process.cpuUsage), so another process on the machine
// does not count against one side; the rest in wall time.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { createRoomLevel, packLevel } from "../../web/src/level/index";
import { compileScripts, renderCompile } from "../../web/src/script/index";
import { allPassed, printTable, type BenchRow } from "./table";

const root = fileURLToPath(new URL("../..", import.meta.url));
const build = join(root, "core-wasm", "build");
execFileSync("make", ["-s", "-C", join(root, "core-wasm"), "build/bench_script", "build/core_bench.wasm"], { stdio: "inherit" });
const work = mkdtempSync(join(tmpdir(), "ww-bench-scripts-"));
const RUNS = 3;
const PROGRAM_ROUNDS = 5;

interface Program {
  name: string;
  script: string;
  lua: string;
}

const PROGRAMS: Program[] = [
  {
    name: "recursive fib(27)",
    script: "fn fib(n) {\n  if n < 2 {\n    return n\n  }\n  return fib(n - 1) + fib(n - 2)\n}\n\non start {\n  print(fib(27))\n}\n",
    lua: "local function fib(n) if n < 2 then return n end return fib(n - 1) + fib(n - 2) end\nresult = fib(27)",
  },
  {
    name: "numeric loop, 5M",
    script: "on start {\n  var s = 0\n  for i in 0..5000000 {\n    s += i * i % 7\n  }\n  print(s)\n}\n",
    lua: "local s = 0\nfor i = 0, 4999999 do s = s + i * i % 7 end\nresult = s",
  },
  {
    name: "string building, 200k",
    script: 'on start {\n  var parts = []\n  for i in 0..200000 {\n    push(parts, str(i))\n  }\n  print(len(join(parts, ",")))\n}\n',
    lua: 'local parts = {}\nfor i = 0, 199999 do parts[#parts + 1] = tostring(i) end\nresult = #table.concat(parts, ",")',
  },
  {
    name: "calls through a list, 2M",
    script:
      "fn inc(x) {\n  return x + 1\n}\n\nfn dec(x) {\n  return x - 1\n}\n\nfn dbl(x) {\n  return x + x\n}\n\nfn half(x) {\n  return x / 2\n}\n\non start {\n  var fs = [inc, dbl, half, dec]\n  var acc = 1\n  for i in 0..2000000 {\n    acc = fs[i % 4](acc)\n  }\n  print(acc)\n}\n",
    lua: "local fs = { function(x) return x + 1 end, function(x) return x + x end, function(x) return x / 2 end, function(x) return x - 1 end }\nlocal acc = 1\nfor i = 0, 1999999 do acc = fs[i % 4 + 1](acc) end\nresult = acc",
  },
];

function levelBlob(source: string): Uint8Array {
  const compiled = compileScripts([{ name: "bench", source }]);
  if (!compiled.bytes) throw new Error(renderCompile(compiled));
  const doc = { ...createRoomLevel(), scripts: [{ name: "bench", source }] };
  return packLevel(doc);
}

function best(samples: number[]): number {
  return Math.min(...samples);
}

// ---- native and Lua ----

function native(file: string, ticks: number): { tickMs: number[]; hash: string; last: string } {
  return JSON.parse(execFileSync(join(build, "bench_script"), [file, String(ticks)], { encoding: "utf8" }));
}

function lua(program: Program): { ms: number; result: string } {
  const code = `local t0 = os.clock()\n${program.lua}\nlocal t1 = os.clock()\nio.write(string.format("%.3f %s", (t1 - t0) * 1000, tostring(result)))`;
  const [ms, result] = execFileSync("lua5.4", ["-e", code], { encoding: "utf8" }).split(" ");
  return { ms: Number(ms), result };
}

// ---- wasm (the same VM, the page's build without budgets) ----

const { instance } = await WebAssembly.instantiate(readFileSync(join(build, "core_bench.wasm")), {
  env: {
    ww_host_log: () => {},
    ww_host_abort: () => {
      throw new Error("ww abort");
    },
  },
});
const ww = instance.exports as Record<string, (...a: number[]) => number> & { memory: WebAssembly.Memory };

/** Each tick's wall time, and its CPU time (the process's: what Lua's os.clock and the native runner count). */
function wasmRun(blob: Uint8Array, ticks: number): { tickMs: number[]; cpuMs: number[]; hash: string } {
  const ptr = ww.ww_alloc(blob.length);
  new Uint8Array(ww.memory.buffer, ptr, blob.length).set(blob);
  const level = ww.ww_level_load(ptr, blob.length, 0);
  ww.ww_free(ptr);
  if (!level) throw new Error("the wasm core refused the bench level");
  const world = ww.ww_world_create(level, 0, 0);
  const tickMs: number[] = [];
  const cpuMs: number[] = [];
  for (let t = 0; t < ticks; t++) {
    const c0 = process.cpuUsage();
    const t0 = performance.now();
    ww.ww_world_step(world, 1);
    tickMs.push(performance.now() - t0);
    const c = process.cpuUsage(c0);
    cpuMs.push((c.user + c.system) / 1000);
    ww.ww_world_script_log_clear(world);
  }
  const hex = (n: number) => (n >>> 0).toString(16).padStart(8, "0");
  const hash = hex(ww.ww_world_hash_hi(world)) + hex(ww.ww_world_hash_lo(world));
  ww.ww_world_destroy(world);
  ww.ww_level_destroy(level);
  return { tickMs, cpuMs, hash };
}

const rows: BenchRow[] = [];
const speedRatios: number[] = [];
const wasmRatios: number[] = [];
for (const program of PROGRAMS) {
  const file = join(work, `${program.name.replace(/\W+/g, "_")}.wwlv`);
  const blob = levelBlob(program.script);
  writeFileSync(file, blob);
  // Two untimed runs first: V8 runs new wasm code in its baseline compiler until the
  // optimized code is ready (a page playing a level for a while runs the latter).
  for (let k = 0; k < 2; k++) wasmRun(blob, 1);
  // Rounds of one run each, so a spell of load on the machine falls on all three sides.
  const nativeRuns: ReturnType<typeof native>[] = [];
  const luaRuns: ReturnType<typeof lua>[] = [];
  const wasmRuns: ReturnType<typeof wasmRun>[] = [];
  for (let round = 0; round < PROGRAM_ROUNDS; round++) {
    nativeRuns.push(native(file, 1));
    luaRuns.push(lua(program));
    wasmRuns.push(wasmRun(blob, 1));
  }
  const nativeMs = best(nativeRuns.map((r) => r.tickMs[0]));
  const luaMs = best(luaRuns.map((r) => r.ms));
  const wasmMs = best(wasmRuns.map((r) => r.cpuMs[0]));
  if (Number(nativeRuns[0].last) !== Number(luaRuns[0].result))
    throw new Error(`${program.name}: the VM printed ${nativeRuns[0].last}, Lua ${luaRuns[0].result}`);
  if (wasmRuns[0].hash !== nativeRuns[0].hash) throw new Error(`${program.name}: wasm hash ${wasmRuns[0].hash} != native ${nativeRuns[0].hash}`);
  const speed = luaMs / nativeMs;
  speedRatios.push(speed);
  wasmRatios.push(wasmMs / nativeMs);
  rows.push({
    measure: `${program.name}: VM native`,
    value: `${nativeMs.toFixed(1)} ms`,
    anchor: `lua5.4 ${luaMs.toFixed(1)} ms`,
    ratio: `${speed.toFixed(2)}× Lua's speed`,
    pass: speed >= 0.7,
  });
  rows.push({
    measure: `${program.name}: VM wasm`,
    value: `${wasmMs.toFixed(1)} ms`,
    anchor: `native ${nativeMs.toFixed(1)} ms`,
    ratio: `${(wasmMs / nativeMs).toFixed(2)}× native`,
    pass: wasmMs / nativeMs <= 1.6,
  });
}
const geo = (xs: number[]) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
rows.push({
  measure: "geometric mean, VM native vs lua5.4",
  value: `${geo(speedRatios).toFixed(2)}× Lua's speed`,
  anchor: "≥ 1× Lua",
  ratio: "",
  pass: geo(speedRatios) >= 1,
});
rows.push({
  measure: "geometric mean, VM wasm vs native",
  value: `${geo(wasmRatios).toFixed(2)}× native`,
  anchor: "≤ 1.6×",
  ratio: "",
  pass: geo(wasmRatios) <= 1.6,
});

// ---- waiting threads (wasm) ----
const WAITERS = `on start {
  for i in 0..10000 {
    spawn sleeper(i < 1000)
  }
  wait 30 ticks
  raise("go")
}

fn sleeper(listens) {
  if listens {
    wait until event "go"
  } else {
    wait until event "never"
  }
}

on start {
  wait 1000000 ticks
  raise("never")
}
`;
const waitBlob = levelBlob(WAITERS);
const waitRuns = Array.from({ length: RUNS }, () => wasmRun(waitBlob, 40));
// Tick 31 is the raise; ticks 5..29 are idle with 10,000 threads waiting.
const idleMs = best(waitRuns.map((r) => r.tickMs.slice(4, 29).reduce((a, b) => a + b, 0) / 25));
const wakeMs = best(waitRuns.map((r) => r.tickMs[30]));
const emptyBlob = packLevel(createRoomLevel());
const emptyMs = best(Array.from({ length: RUNS }, () => wasmRun(emptyBlob, 40)).map((r) => r.tickMs.slice(4, 29).reduce((a, b) => a + b, 0) / 25));
rows.push({
  measure: "idle tick, 10,000 waiting threads (wasm)",
  value: `${(idleMs * 1000).toFixed(1)} µs`,
  anchor: "< 100 µs",
  ratio: `empty world ${(emptyMs * 1000).toFixed(1)} µs`,
  pass: idleMs < 0.1,
});
rows.push({
  measure: "waking 1,000 threads on one event (wasm)",
  value: `${wakeMs.toFixed(3)} ms`,
  anchor: "< 0.5 ms",
  ratio: `${((wakeMs / 1000) * 1e6).toFixed(0)} ns per thread`,
  pass: wakeMs < 0.5,
});

// ---- compile time ----
const lines: string[] = [];
for (let i = 0; lines.length < 2000; i++) {
  lines.push(
    `fn helper${i}(a, b) {`,
    `  var total = a + b * ${i}`,
    `  for k in 0..b {`,
    `    total += k % 3`,
    `  }`,
    `  if total > ${i} {`,
    `    print("big", total)`,
    `  }`,
    `  return total`,
    `}`,
    ``,
  );
  lines.push(`on event "e${i % 20}" (x) {`, `  wait 1 tick`, `  print(helper${i}(x, 2))`, `}`, ``, `on start {`, `  raise("e${i % 20}", ${i})`, `}`, ``);
}
const big = lines.slice(0, 2000).join("\n");
const bigFixed = big.slice(0, big.lastIndexOf("\nfn ")) + "\n";
const lineCount = bigFixed.split("\n").length;
compileScripts([{ name: "big", source: bigFixed }]); // warm up the JIT
const compileMs = best(
  Array.from({ length: 10 }, () => {
    const t0 = performance.now();
    const r = compileScripts([{ name: "big", source: bigFixed }]);
    const ms = performance.now() - t0;
    if (!r.bytes) throw new Error(renderCompile(r).slice(0, 2000));
    return ms;
  }),
);
rows.push({
  measure: `compile a ${lineCount}-line script (Node)`,
  value: `${compileMs.toFixed(1)} ms`,
  anchor: "< 20 ms",
  ratio: `${((compileMs / lineCount) * 1000).toFixed(1)} µs per line`,
  pass: compileMs < 20,
});

rmSync(work, { recursive: true, force: true });
printTable("Level scripts: the VM against Lua 5.4 (CPU time), wasm against native, waits, compile (best of a few runs; a shared machine, so noisy)", rows);
process.exit(allPassed(rows) ? 0 : 1);
