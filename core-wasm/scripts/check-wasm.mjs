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
  "ww_level_sector_at_method", "ww_level_nearest_wall", "ww_level_slide", "ww_level_walk", "ww_level_stats", "ww_memory_peak",
  "ww_memory_in_use", "ww_debug_trap",
].sort();
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
console.log(`imports: ${imports.join(" ")}`);
console.log(`exports: ${exports.join(" ")}`);
if (!same(imports, wantImports) || !same(exports, wantExports)) {
  console.error("wasm interface mismatch");
  process.exit(1);
}
