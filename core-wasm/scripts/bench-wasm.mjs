// Runs the sector-at-point batch in build/core.wasm under Node and prints the same
// JSON line as bench_locate, so native and wasm checksums can be compared.
// Usage: node scripts/bench-wasm.mjs BLOB_FILE POINTS_FILE [repeat] [wasm]
import { readFileSync } from "node:fs";
import { performance } from "node:perf_hooks";

const [blobFile, pointsFile, repeatArg, wasmFile = new URL("../build/core.wasm", import.meta.url)] = process.argv.slice(2);
const repeat = Number(repeatArg ?? 5);
let memory;
const text = (ptr, len) => new TextDecoder().decode(new Uint8Array(memory.buffer, ptr, len));
const { instance } = await WebAssembly.instantiate(readFileSync(wasmFile), {
  env: {
    ww_host_log: (ptr, len) => console.error(text(ptr, len)),
    ww_host_abort: (ptr, len) => {
      throw new Error(`ww abort: ${text(ptr, len)}`);
    },
  },
});
const ww = instance.exports;
memory = ww.memory;
const cString = (ptr) => {
  const b = new Uint8Array(memory.buffer);
  let e = ptr;
  while (b[e]) e++;
  return text(ptr, e - ptr);
};

const blob = readFileSync(blobFile);
const points = readFileSync(pointsFile);
const count = points.byteLength / 16;
const blobPtr = ww.ww_alloc(blob.byteLength);
new Uint8Array(memory.buffer, blobPtr, blob.byteLength).set(blob);
const loadStart = performance.now();
const handle = ww.ww_level_load(blobPtr, blob.byteLength, 0);
const loadSeconds = (performance.now() - loadStart) / 1000;
if (handle === 0) throw new Error(`load failed ${ww.ww_last_error_code()}: ${cString(ww.ww_last_error_message())}`);
ww.ww_free(blobPtr);
const xyPtr = ww.ww_alloc(points.byteLength);
const outPtr = ww.ww_alloc(count * 4);
new Uint8Array(memory.buffer, xyPtr, points.byteLength).set(points);
let best = Infinity;
for (let r = 0; r < repeat; r++) {
  const t = performance.now();
  ww.ww_level_sector_at_batch(handle, xyPtr, count, outPtr);
  best = Math.min(best, (performance.now() - t) / 1000);
}
const out = new Int32Array(memory.buffer, outPtr, count);
let checksum = 0;
for (let i = 0; i < count; i++) checksum += out[i];
const statsPtr = ww.ww_alloc(32);
ww.ww_level_stats(handle, statsPtr);
const stats = Array.from(new Uint32Array(memory.buffer, statsPtr, 8));
console.log(
  JSON.stringify({
    queries: count,
    seconds: Number(best.toFixed(6)),
    qps: Math.round(count / best),
    checksum,
    loadSeconds: Number(loadSeconds.toFixed(4)),
    buildId: cString(ww.ww_build_id()),
    stats,
    memoryPeak: ww.ww_memory_peak(),
    memoryInUse: ww.ww_memory_in_use(),
  }),
);
