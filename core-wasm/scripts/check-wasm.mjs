// Verifies build/core.wasm: imports exactly env.ww_host_log/ww_host_abort, and the
// export list the JavaScript side depends on. Usage: node scripts/check-wasm.mjs FILE
import { readFileSync } from "node:fs";

const file = process.argv[2];
const module = new WebAssembly.Module(readFileSync(file));
const imports = WebAssembly.Module.imports(module).map((i) => `${i.module}.${i.name}:${i.kind}`).sort();
const exports = WebAssembly.Module.exports(module).map((e) => e.name).sort();
const wantImports = ["env.ww_host_abort:function", "env.ww_host_log:function"];
const wantExports = [
  "memory", "ww_alloc", "ww_free", "ww_build_id", "ww_level_load", "ww_last_error_code", "ww_last_error_message",
  "ww_level_destroy", "ww_level_sector_count", "ww_level_sector_at", "ww_level_sector_at_batch",
  "ww_level_sector_at_method", "ww_level_nearest_wall", "ww_level_slide", "ww_level_walk", "ww_level_stats",
  "ww_level_patch", "ww_level_hash_lo", "ww_level_hash_hi", "ww_memory_peak",
  "ww_memory_in_use", "ww_debug_trap",
  "ww_world_create", "ww_world_destroy", "ww_world_set_level", "ww_world_create_unit", "ww_world_destroy_unit",
  "ww_unit_move_to", "ww_unit_follow_waypoints", "ww_unit_patrol", "ww_unit_stop", "ww_unit_hold",
  "ww_world_create_group", "ww_group_add_unit", "ww_group_move_to", "ww_group_remove_unit", "ww_group_set_def",
  "ww_world_destroy_group", "ww_world_step", "ww_world_unit_count",
  "ww_world_get_states", "ww_world_get_collisions", "ww_world_counters", "ww_world_hash_lo", "ww_world_hash_hi",
  "ww_world_snapshot_size", "ww_world_snapshot", "ww_world_restore",
  "ww_unit_set_def", "ww_unit_get_path", "ww_unit_get_predictions", "ww_unit_get_info",
  "ww_world_set_seed",
].sort();
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
console.log(`imports: ${imports.join(" ")}`);
console.log(`exports: ${exports.join(" ")}`);
if (!same(imports, wantImports) || !same(exports, wantExports)) {
  console.error("wasm interface mismatch");
  process.exit(1);
}
