#!/usr/bin/env node
// npm run bench: every benchmark, one after another, each printing its table of
// measures with ratios against the anchors it names, measured in the same run.
// `npm run bench -- foundation server` runs only those.
import { spawnSync } from "node:child_process";
import { existsSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const benches = [
  { name: "foundation", file: "foundation.ts", about: "import, sector at point, core memory (freedoom2 MAP12)" },
  { name: "server", file: "server.ts", about: "sharing server under load (autocannon, SQLite)" },
  { name: "units", file: "units.ts", about: "unit movement vs dtCrowd and native" },
  { name: "movers", file: "movers.ts", about: "a 1,000-unit tick with 64 sector movers against the same tick without, wasm" },
  { name: "editor", file: "editor.ts", about: "editor frame and edit latency in Chromium" },
  { name: "engine", file: "engine.ts", about: "frame delivery with 10,000 units and walk-mode key latency in Chromium" },
  { name: "hostile", file: "hostile.ts", about: "huge sectors in Chromium: longest main-thread task, time to 3D complete" },
  { name: "validator", file: "validator.ts", about: "validation worst case: hostile levels and fuzz up to the 8 MiB cap" },
  { name: "doom", file: "doom.ts", about: "Doom node builder: MAP12 in the core (wasm, native) vs zdbsp" },
  { name: "moves", file: "moveEditor.ts", about: "the move editor in Chromium: an edit to its outcome shown, a 324-key timeline dragged, scrubbed, played" },
  { name: "physics", file: "physics.ts", about: "the swordsman's physics: character tick, crowd, re-simulation, in wasm and native" },
  { name: "scripts", file: "scripts.ts", about: "script VM vs Lua 5.4 and wasm vs native, waiting threads, compile time" },
  { name: "script-editor", file: "scriptEditor.ts", about: "the Scripts panel in Chromium: keystroke to diagnostics on a 2,000-line script" },
  { name: "textures", file: "textures.ts", about: "the texture browser in Chromium on freedoom2's 903 wall textures: open, filter, thumbnails" },
];
const wanted = process.argv.slice(2);
let failed = 0;
for (const bench of benches) {
  if (wanted.length && !wanted.includes(bench.name)) continue;
  const file = join(here, bench.file);
  if (!existsSync(file)) continue;
  process.stdout.write(`\n##### ${bench.name}: ${bench.about}\n`);
  const result = spawnSync(process.execPath, ["--import", "tsx", file], { stdio: "inherit", cwd: root });
  if (result.status !== 0) {
    failed++;
    process.stdout.write(`(${bench.name}: an anchor was missed or the bench failed, exit ${result.status})\n`);
  }
}
process.exit(failed ? 1 : 0);
