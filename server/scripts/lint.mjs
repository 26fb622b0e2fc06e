#!/usr/bin/env node
// Lint and format checks: ESLint (typescript-eslint) and Prettier over the
// TypeScript, clang-format over the C core. `--fix` rewrites instead of checking.
//   node server/scripts/lint.mjs          check (npm run lint; npm test runs it)
//   node server/scripts/lint.mjs --fix    format and apply ESLint's fixes (npm run format)

import { spawnSync } from "node:child_process";
import { readdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const fix = process.argv.includes("--fix");
const bin = (name) => join(root, "node_modules", ".bin", name);

function cFiles() {
  const folders = ["src", "include/ww", "test", "bench", "fuzz"].map((folder) => join(root, "core-wasm", folder));
  return folders.flatMap((folder) =>
    readdirSync(folder)
      .filter((name) => /\.[ch]$/.test(name))
      .map((name) => join(folder, name)),
  );
}

const steps = [
  { name: "ESLint", command: bin("eslint"), args: fix ? ["--fix", "."] : ["."] },
  { name: "Prettier", command: bin("prettier"), args: [fix ? "--write" : "--check", "--log-level", "warn", "."] },
  { name: "clang-format", command: "clang-format-19", args: fix ? ["-i", ...cFiles()] : ["--dry-run", "-Werror", ...cFiles()] },
];

let failed = false;
for (const step of steps) {
  const result = spawnSync(step.command, step.args, { stdio: "inherit", cwd: root });
  if (result.error) {
    process.stderr.write(`lint: could not run ${step.name} (${step.command}): ${result.error.message}\n`);
    failed = true;
  } else if (result.status !== 0) {
    process.stderr.write(`lint: ${step.name} found problems${fix ? "" : "; `npm run format` fixes formatting"}\n`);
    failed = true;
  }
}
process.exit(failed ? 1 : 0);
