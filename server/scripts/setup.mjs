#!/usr/bin/env node
// One-command set-up: installs what is missing, then builds.
//   node scripts/setup.mjs              packages for building, npm packages, build
//   node scripts/setup.mjs --for-tests  also the packages the tests need (chromium, freedoom, sanitizer runtimes, postgresql)
//   node scripts/setup.mjs --for-bench  the tests' packages and the benches' anchors (lua5.4)
// As root, missing Debian packages are installed with apt-get; otherwise this
// stops and prints the exact command to run. Uses only Node built-ins, since it
// runs before node_modules exists.

import { spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readdirSync, statSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const args = new Set(process.argv.slice(2));
const forBench = args.has("--for-bench");
const forTests = args.has("--for-tests") || forBench;

const BUILD_PACKAGES = ["clang-19", "lld-19", "wasi-libc", "libclang-rt-19-dev-wasm32", "make"];
const TEST_PACKAGES = [
  "libclang-rt-19-dev",
  "chromium",
  "freedoom",
  "postgresql",
  "clang-format-19",
  "prboom-plus",
  "chocolate-doom",
  "zdbsp",
  "xvfb",
  "xauth",
];
// The anchors `npm run bench` measures against that the tests do not need.
const BENCH_PACKAGES = ["lua5.4"];

function log(message) {
  process.stdout.write(`[setup] ${message}\n`);
}

function fail(message) {
  process.stderr.write(`\n[setup] ${message}\n`);
  process.exit(1);
}

function run(command, commandArgs, options = {}) {
  const result = spawnSync(command, commandArgs, { stdio: "inherit", cwd: root, ...options });
  if (result.error) fail(`could not run ${command}: ${result.error.message}`);
  if (result.status !== 0) fail(`${command} ${commandArgs.join(" ")} failed with exit code ${result.status}`);
}

function checkNode() {
  const [major, minor] = process.versions.node.split(".").map(Number);
  if (major < 20 || (major === 20 && minor < 19)) {
    fail(`Wrightwood needs Node.js 20.19 or newer; this is ${process.version}.`);
  }
}

function isInstalled(pkg) {
  const result = spawnSync("dpkg-query", ["-W", "-f=${Status}", pkg], { encoding: "utf8" });
  return result.status === 0 && result.stdout.includes("install ok installed");
}

function ensureDebianPackages(packages) {
  if (!existsSync("/usr/bin/dpkg-query")) {
    log("not a Debian system: skipping package checks (you need clang-19, lld-19 and wasi-libc)");
    return;
  }
  const missing = packages.filter((pkg) => !isInstalled(pkg));
  if (missing.length === 0) return;
  const command = `apt-get install -y --no-install-recommends ${missing.join(" ")}`;
  if (process.getuid?.() !== 0) {
    fail(`missing Debian packages: ${missing.join(", ")}.\nInstall them with:\n\n  sudo apt-get update && sudo ${command}\n\nthen run this command again.`);
  }
  log(`installing Debian packages: ${missing.join(" ")}`);
  const env = { ...process.env, DEBIAN_FRONTEND: "noninteractive" };
  run("apt-get", ["update"], { env });
  run("apt-get", ["install", "-y", "--no-install-recommends", ...missing], { env });
}

function newestMtime(path) {
  if (!existsSync(path)) return 0;
  const stat = statSync(path);
  if (!stat.isDirectory()) return stat.mtimeMs;
  let newest = stat.mtimeMs;
  for (const entry of readdirSync(path)) {
    if (entry === "node_modules" || entry === "dist" || entry === "build") continue;
    newest = Math.max(newest, newestMtime(join(path, entry)));
  }
  return newest;
}

function ensureNodeModules() {
  const marker = join(root, "node_modules", ".package-lock.json");
  const lock = join(root, "package-lock.json");
  const stale = !existsSync(marker) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(marker).mtimeMs);
  if (!stale) return;
  log("installing npm packages");
  run("npm", existsSync(lock) ? ["ci", "--no-audit", "--no-fund"] : ["install", "--no-audit", "--no-fund"]);
}

function buildCore() {
  log("building the C core to wasm (core-wasm/build/core.wasm)");
  run("make", ["-s", "-C", "core-wasm", "wasm"]);
}

function buildServerAndCli() {
  const out = join(root, "server", "dist");
  const inputs = Math.max(newestMtime(join(root, "server", "src")), newestMtime(join(root, "web", "src")));
  const outputs = ["server.mjs", "cli.mjs"].map((file) => newestMtime(join(out, file)));
  if (Math.min(...outputs) > inputs) return;
  log("bundling the server and the wrightwood CLI (server/dist)");
  mkdirSync(out, { recursive: true });
  const esbuild = join(root, "node_modules", ".bin", "esbuild");
  const common = ["--bundle", "--platform=node", "--format=esm", "--target=node20", "--packages=external", "--sourcemap"];
  run(esbuild, ["server/src/server.ts", `--outfile=${join(out, "server.mjs")}`, ...common, "--log-level=warning"]);
  run(esbuild, ["server/src/check-worker.ts", `--outfile=${join(out, "check-worker.mjs")}`, ...common, "--log-level=warning"]);
  run(esbuild, ["server/src/cli.ts", `--outfile=${join(out, "cli.mjs")}`, ...common, "--log-level=warning"]);
}

function buildWeb() {
  const dist = join(root, "web", "dist", "index.html");
  const inputs = Math.max(newestMtime(join(root, "web")), newestMtime(join(root, "public")), newestMtime(join(root, "core-wasm", "build", "core.wasm")));
  if (newestMtime(dist) > inputs) return;
  log("building the web app (web/dist)");
  run(join(root, "node_modules", ".bin", "vite"), ["build", "--logLevel", "warn"], { cwd: join(root, "web") });
}

checkNode();
ensureDebianPackages(forBench ? [...BUILD_PACKAGES, ...TEST_PACKAGES, ...BENCH_PACKAGES] : forTests ? [...BUILD_PACKAGES, ...TEST_PACKAGES] : BUILD_PACKAGES);
ensureNodeModules();
buildCore();
buildServerAndCli();
buildWeb();
log("ready");
