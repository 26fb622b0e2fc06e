#!/usr/bin/env node
// Runs every test suite in order and prints a summary; exits non-zero if any failed.
// Suites: lint and format checks, C unit tests (native, then ASan+UBSan), a short fuzz run of the blob
// loader, TypeScript unit and integration tests (vitest, incl. the Freedoom
// import), Playwright end-to-end tests in Debian's Chromium.

import { spawnSync } from "node:child_process";
import { availableParallelism } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const bin = (name) => join(root, "node_modules", ".bin", name);
// The C suites build several binaries of the whole core (native, ASan, fuzzers, wasm): one per core at once.
const jobs = `-j${Math.max(2, availableParallelism())}`;

const suites = [
  { name: "lint and format (ESLint, Prettier, clang-format)", command: "node", args: [join(root, "server", "scripts", "lint.mjs")] },
  {
    name: "C core unit tests (native + ASan/UBSan), native = wasm answers",
    command: "make",
    args: ["-s", jobs, "-C", "core-wasm", "test", "check-determinism"],
  },
  { name: "TypeScript type check (strict)", command: bin("tsc"), args: ["-p", "tests"] },
  // The headless layers (engine/ and doom/: all but their workers and clients), with no DOM lib: a page global used there fails (web/tsconfig.headless.json).
  ...["level", "editor", "sim", "engine", "doom", "script"].map((layer) => ({
    name: `TypeScript layer check (web/src/${layer}/, no DOM)`,
    command: bin("tsc"),
    args: ["-p", `web/src/${layer}`],
  })),
  { name: "C core blob-loader fuzz (20 s)", command: "make", args: ["-s", jobs, "-C", "core-wasm", "fuzz-smoke"] },
  { name: "TypeScript unit + integration tests (vitest)", command: bin("vitest"), args: ["run", "-c", "tests/vitest.config.ts"] },
  { name: "end-to-end tests (Playwright, Chromium)", command: bin("playwright"), args: ["test", "-c", "tests/playwright.config.ts"] },
];

const only = process.argv.slice(2);
const results = [];
for (const suite of suites) {
  if (only.length && !only.some((word) => suite.name.toLowerCase().includes(word.toLowerCase()))) continue;
  process.stdout.write(`\n=== ${suite.name}\n`);
  const started = Date.now();
  const result = spawnSync(suite.command, suite.args, { stdio: "inherit", cwd: root, env: { ...process.env } });
  const ok = result.status === 0;
  results.push({ name: suite.name, ok, seconds: (Date.now() - started) / 1000 });
}

process.stdout.write("\n=== summary\n");
for (const r of results) process.stdout.write(`${r.ok ? "PASS" : "FAIL"}  ${r.name}  (${r.seconds.toFixed(1)} s)\n`);
process.exit(results.every((r) => r.ok) ? 0 : 1);
