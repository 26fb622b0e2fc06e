// Verifies build/core.wasm: imports exactly env.ww_host_log/ww_host_abort, and exports
// exactly memory plus the table of src/wasm_abi.def (build/abi.json, written by
// scripts/gen-abi.mjs). Usage: node scripts/check-wasm.mjs CORE.wasm ABI.json
import { readFileSync } from "node:fs";

const [file, abiFile] = process.argv.slice(2);
const module = new WebAssembly.Module(readFileSync(file));
const imports = WebAssembly.Module.imports(module)
  .map((i) => `${i.module}.${i.name}:${i.kind}`)
  .sort();
const exports = WebAssembly.Module.exports(module)
  .map((e) => `${e.name}:${e.kind}`)
  .sort();
const wantImports = ["env.ww_host_abort:function", "env.ww_host_log:function"];
const table = JSON.parse(readFileSync(abiFile, "utf8")).exports;
const wantExports = ["memory:memory", ...table.map((e) => `${e.name}:function`)].sort();
const missing = (a, b) => a.filter((x) => !b.includes(x));
const problems = [
  ...missing(wantImports, imports).map((x) => `missing import ${x}`),
  ...missing(imports, wantImports).map((x) => `unexpected import ${x}`),
  ...missing(wantExports, exports).map((x) => `missing export ${x} (in src/wasm_abi.def)`),
  ...missing(exports, wantExports).map((x) => `unexpected export ${x} (not in src/wasm_abi.def)`),
];
console.log(`imports: ${imports.length}, exports: ${exports.length} (table: ${table.length} + memory)`);
if (problems.length) {
  console.error(`wasm interface mismatch:\n  ${problems.join("\n  ")}`);
  process.exit(1);
}
