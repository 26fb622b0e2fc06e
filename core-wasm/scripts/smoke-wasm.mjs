// Exercises every export of build/core.wasm once on a hand-packed two-room blob.
// Usage: node scripts/smoke-wasm.mjs build/core.wasm
import { readFileSync } from "node:fs";
import assert from "node:assert/strict";

let memory;
const decode = (ptr, len) => new TextDecoder().decode(new Uint8Array(memory.buffer, ptr, len));
const { instance } = await WebAssembly.instantiate(readFileSync(process.argv[2]), {
  env: {
    ww_host_log: (p, n) => console.error(decode(p, n)),
    ww_host_abort: (p, n) => {
      throw new Error(decode(p, n));
    },
  },
});
const ww = instance.exports;
memory = ww.memory;
const cString = (ptr) => {
  const b = new Uint8Array(memory.buffer);
  let e = ptr;
  while (b[e]) e++;
  return decode(ptr, e - ptr);
};

// Two 100x100 rooms sharing a portal at x = 100 (docs/compiled-level.md).
const verts = [
  [0, 0],
  [100, 0],
  [100, 100],
  [0, 100],
  [100, 0],
  [200, 0],
  [200, 100],
  [100, 100],
];
const V = 8,
  S = 2,
  L = 2,
  E = 8,
  total = 32 + 8 * V + 24 * S + 8 * L + 12 * E;
const dv = new DataView(new ArrayBuffer(total));
[..."WWLV"].forEach((c, i) => dv.setUint8(i, c.charCodeAt(0)));
dv.setUint16(4, 1, true);
dv.setUint16(6, 32, true);
dv.setUint32(8, total, true);
[V, S, L, E].forEach((n, i) => dv.setUint32(12 + 4 * i, n, true));
let o = 32;
for (const [x, y] of verts) {
  dv.setInt32(o, x, true);
  dv.setInt32(o + 4, y, true);
  o += 8;
}
for (let s = 0; s < S; s++) {
  dv.setInt32(o, 0, true);
  dv.setInt32(o + 4, 128, true);
  dv.setUint32(o + 8, 160, true);
  dv.setUint32(o + 12, s, true);
  dv.setUint32(o + 16, 1, true);
  o += 24;
}
for (let l = 0; l < L; l++) {
  dv.setUint32(o, 4 * l, true);
  dv.setUint32(o + 4, 4, true);
  o += 8;
}
const neighbors = [-1, 1, -1, -1, -1, -1, -1, 0];
for (let e = 0; e < E; e++) {
  dv.setUint32(o, e, true);
  dv.setInt32(o + 4, neighbors[e], true);
  dv.setUint32(o + 8, 0, true);
  o += 12;
}
const blob = new Uint8Array(dv.buffer);

const load = (bytes) => {
  const p = ww.ww_alloc(bytes.length);
  new Uint8Array(memory.buffer, p, bytes.length).set(bytes);
  const h = ww.ww_level_load(p, bytes.length, 0);
  ww.ww_free(p);
  return h >>> 0;
};
assert.match(cString(ww.ww_build_id()), /^ww-core 0\.1\.0 \S+ wasm32$/);
const bad = blob.slice();
bad[160 + 12 * 3] = 0x29;
bad[160 + 12 * 3 + 1] = 0x23; // vertex 9001
assert.equal(load(bad), 0);
assert.equal(ww.ww_last_error_code(), 9);
assert.equal(cString(ww.ww_last_error_message()), "vertex index 9001 out of range (V = 8) at byte 196");
const h = load(blob);
assert.notEqual(h, 0);
assert.equal(ww.ww_last_error_code(), 0);
assert.equal(ww.ww_level_sector_count(h), 2);
assert.equal(ww.ww_level_sector_at(h, 150, 50), 1);
for (const m of [0, 1, 2]) assert.equal(ww.ww_level_sector_at_method(h, 50, 50, m), 0);
const xy = ww.ww_alloc(32),
  out = ww.ww_alloc(8);
new Float64Array(memory.buffer, xy, 4).set([50, 50, 250, 50]);
assert.equal(ww.ww_level_sector_at_batch(h, xy, 2, out), 2);
assert.deepEqual(Array.from(new Int32Array(memory.buffer, out, 2)), [0, -1]);
const f = ww.ww_alloc(32);
assert.equal(ww.ww_level_nearest_wall(h, 90, 30, -1, f), 1);
assert.deepEqual(Array.from(new Float64Array(memory.buffer, f, 4)).slice(0, 3), [30, 90, 0]);
assert.equal(ww.ww_level_slide(h, 50, 50, 0, -100, 10, f), 1);
const slid = new Float64Array(memory.buffer, f, 3);
assert.ok(Math.abs(slid[1] - 10) < 1e-9 && slid[2] === 0);
ww.ww_level_stats(h, f);
const stats = new Uint32Array(memory.buffer, f, 8);
assert.ok(stats[0] > 0 && stats[1] > 0 && stats[5] > 0);
assert.ok(ww.ww_memory_peak() >= ww.ww_memory_in_use() && ww.ww_memory_in_use() > 0);
ww.ww_level_destroy(h);
assert.equal(ww.ww_level_sector_at(h, 150, 50), -1); // stale handle
assert.equal(ww.ww_level_sector_count(h), 0);
assert.equal(ww.ww_level_sector_at(0, 150, 50), -1);
assert.throws(() => ww.ww_debug_trap(), WebAssembly.RuntimeError);
console.log("wasm smoke ok");
