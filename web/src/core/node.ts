// Loads the wasm core in Node (CLI, tests, bench). Browsers use engine/worker.ts instead.
import { existsSync, readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { Core } from "./core";

const WASM_RELATIVE = join("core-wasm", "build", "core.wasm");

/** Finds core-wasm/build/core.wasm: $WRIGHTWOOD_CORE_WASM, else walking up from this file. */
export function findCoreWasm(): string {
  const fromEnv = process.env.WRIGHTWOOD_CORE_WASM;
  if (fromEnv) return fromEnv;
  let dir = dirname(fileURLToPath(import.meta.url));
  for (;;) {
    const candidate = join(dir, WASM_RELATIVE);
    if (existsSync(candidate)) return candidate;
    const parent = resolve(dir, "..");
    if (parent === dir) break;
    dir = parent;
  }
  throw new Error(`core.wasm not found (looked for ${WASM_RELATIVE} above ${fileURLToPath(import.meta.url)}); run "npm run build" first`);
}

let compiled: WebAssembly.Module | undefined;

/** A fresh core instance; the module is compiled once per process. */
export async function loadCoreNode(): Promise<Core> {
  compiled ??= new WebAssembly.Module(readFileSync(findCoreWasm()));
  return Core.create(compiled);
}
