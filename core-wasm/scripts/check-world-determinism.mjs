// Runs the determinism scenario of test/world_scenario.c in build/core.wasm (seed 0 and
// WW_DETERMINISM_SEED) and
// compares the world hash with the native one (bench_units --determinism), then checks
// that a snapshot restores to the same hash and continues identically.
// Usage: node scripts/check-world-determinism.mjs WASM LEVEL_BLOB NATIVE_JSON
// (the unit and group defs are written at the offsets of abi.json beside WASM).
import { readFileSync } from "node:fs";
import { dirname, join } from "node:path";

const [wasmFile, blobFile, nativeFile] = process.argv.slice(2);
let memory;
const decode = (p, n) => new TextDecoder().decode(new Uint8Array(memory.buffer, p, n));
const { instance } = await WebAssembly.instantiate(readFileSync(wasmFile), {
  env: {
    ww_host_log: () => {},
    ww_host_abort: (p, n) => {
      throw new Error(decode(p, n));
    },
  },
});
const ww = instance.exports;
memory = ww.memory;
const native = JSON.parse(readFileSync(nativeFile, "utf8"));
const structs = JSON.parse(readFileSync(join(dirname(wasmFile), "abi.json"), "utf8")).structs;
const setters = { f64: "setFloat64", i32: "setInt32", u32: "setUint32", u16: "setUint16" };
// Writes fields over the default def the core wrote at ptr (ww_*_def_default).
function writeDef(ptr, layout, values) {
  const view = new DataView(memory.buffer, ptr, layout.size);
  for (const [name, value] of Object.entries(values)) {
    const field = layout.fields.find((f) => f.name === name);
    if (!field) throw new Error(`no field ${name}`);
    view[setters[field.type]](field.offset, value, true);
  }
}

const blob = readFileSync(blobFile);
const blobPtr = ww.ww_alloc(blob.length);
new Uint8Array(memory.buffer, blobPtr, blob.length).set(blob);
const level = ww.ww_level_load(blobPtr, blob.length, 0) >>> 0;
ww.ww_free(blobPtr);
if (level === 0) throw new Error("level load failed");
// The same calls as wwWorld_RunDeterminism / wwWorld_SetupDeterminism, with a seed.
function setup(seed) {
  const world = ww.ww_world_create(level, 1 / 60, 4096) >>> 0;
  if (world === 0) throw new Error("world create failed");
  if (seed !== 0 && ww.ww_world_set_seed(world, seed) !== 1) throw new Error("set seed failed");

  const def = ww.ww_alloc(256);
  ww.ww_group_def_default(def);
  writeDef(def, structs.GroupDef, { shape: 2, spacing: 1.5, turnRate: Math.PI / 2, facing: 0 });
  const group = ww.ww_world_create_group(world, def) >>> 0;
  const pts = ww.ww_alloc(16 * 16);
  for (let i = 0; i < 48; i++) {
    ww.ww_unit_def_default(def);
    const g = i >= 32 ? group : 0;
    writeDef(def, structs.UnitDef, {
      x: 10 + (i % 8) * 2,
      y: 40 + Math.floor(i / 8) * 2,
      heading: 0,
      hardRadius: 0.5,
      softRadius: 0.75,
      height: 2.0,
      stepHeight: 24,
      maxSpeed: 3.0,
      acceleration: 10.0,
      deceleration: 12.0,
      turnRate: 12.0,
      turnRadius: 0,
      arriveDistance: 0,
      priority: i % 3,
      groupIndex1: g & 0xffff,
      groupGeneration: g >>> 16,
      userTag: 0,
    });
    const unit = ww.ww_world_create_unit(world, def) >>> 0;
    if (unit === 0) throw new Error(`unit ${i} create failed`);
    if (i === 0) {
      new Float64Array(memory.buffer, pts, 6).set([30, 30, 60, 30, 60, 90]);
      ww.ww_unit_patrol(world, unit, pts, 3, 1);
    } else if (i < 32) {
      ww.ww_unit_move_to(world, unit, 200 - (i % 8) * 2, 80 - Math.floor(i / 8) * 2);
    }
  }
  ww.ww_group_move_to(world, group, 180, 30);
  return world;
}
const hashOf = (world) => (ww.ww_world_hash_hi(world) >>> 0).toString(16).padStart(8, "0") + (ww.ww_world_hash_lo(world) >>> 0).toString(16).padStart(8, "0");
const seeded = setup(native.seed);
ww.ww_world_step(seeded, native.ticks);
const seedHash = hashOf(seeded);
ww.ww_world_destroy(seeded);
const world = setup(0);
const hash = () => hashOf(world);

ww.ww_world_step(world, 600);
const size = ww.ww_world_snapshot_size(world);
const snap = ww.ww_alloc(size);
if (ww.ww_world_snapshot(world, snap, size) !== size) throw new Error("snapshot failed");
const atSnapshot = hash();
ww.ww_world_step(world, native.ticks - 600);
const wasmHash = hash();
if (ww.ww_world_restore(world, snap, size) !== 0 || hash() !== atSnapshot) throw new Error("restore did not reproduce the hash");
ww.ww_world_step(world, native.ticks - 600);
const replayHash = hash();
const bad = new Uint8Array(memory.buffer, snap, size);
bad[40] ^= 0xff;
const rejected = ww.ww_world_restore(world, snap, size);
// The movers variant (wwWorld_MoverSchedule in test/world_scenario.c): the same calls, with a
// snapshot in the middle of the door's reopening restored and run again.
const REOPEN_TICK = 500;
const CLOSE_TICK = 800;
function moverSchedule(w, tick) {
  if (tick === 0) {
    ww.ww_world_move_surface(w, 1, 1, 1, 120, 0);
    ww.ww_world_move_surface(w, 0, 0, 6, 2, 1);
  } else if (tick === REOPEN_TICK) ww.ww_world_move_surface(w, 1, 1, 128, 16, 0);
  else if (tick === CLOSE_TICK) ww.ww_world_move_surface(w, 1, 1, 1, 60, 0);
}
const movers = setup(0);
let moverSnapshot = 0;
let moverSnapshotSize = 0;
const midMove = REOPEN_TICK + 100; // the door half way up
for (let t = 0; t < native.ticks; t++) {
  if (t === midMove) {
    moverSnapshotSize = ww.ww_world_snapshot_size(movers);
    moverSnapshot = ww.ww_alloc(moverSnapshotSize);
    ww.ww_world_snapshot(movers, moverSnapshot, moverSnapshotSize);
  }
  moverSchedule(movers, t);
  ww.ww_world_step(movers, 1);
}
const moverHash = hashOf(movers);
const midMoving = ww.ww_world_restore(movers, moverSnapshot, moverSnapshotSize) === 0 && ww.ww_world_surface_moving(movers, 1, 1) === 1;
for (let t = midMove; t < native.ticks; t++) {
  moverSchedule(movers, t);
  ww.ww_world_step(movers, 1);
}
const moverReplay = hashOf(movers);
console.log(
  `world hash native ${native.hash} wasm ${wasmHash} replay ${replayHash} (bad snapshot -> error ${rejected}); seed ${native.seed}: native ${native.seedHash} wasm ${seedHash}; movers: native ${native.moverHash} wasm ${moverHash} replay from mid-move ${moverReplay}`,
);
process.exit(
  native.hash === wasmHash &&
    replayHash === wasmHash &&
    rejected !== 0 &&
    hash() === wasmHash &&
    native.seedHash === seedHash &&
    native.moverHash === moverHash &&
    moverReplay === moverHash &&
    midMoving
    ? 0
    : 1,
);
