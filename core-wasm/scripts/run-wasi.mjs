// Runs a wasm32-wasi program (a bench built from the core's C) under Node's WASI and
// exits with its code: node scripts/run-wasi.mjs PROGRAM.wasm [ARGS...].
import { readFileSync } from "node:fs";
import { WASI } from "node:wasi";

const [file, ...args] = process.argv.slice(2);
const wasi = new WASI({ version: "preview1", args: [file, ...args], env: {}, returnOnExit: true });
const module = new WebAssembly.Module(readFileSync(file));
const instance = new WebAssembly.Instance(module, wasi.getImportObject());
process.exitCode = wasi.start(instance);
