// Determinism of scripted worlds: the same level steps to the same state hash in the
// wasm core (what the page and the CLI run) and natively (core-wasm/build/bench_script,
// clang -O3), with threads waiting, waking on events and timers, random numbers,
// strings and lists.
import { execFileSync } from "node:child_process";
import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import { createRoomLevel, packLevel } from "../../web/src/level/index";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));

const SOURCE = `var seen = []

on start {
  for i in 0..50 {
    spawn worker(i)
  }
  wait 20 ticks
  raise("go", "now")
}

fn worker(k) {
  wait random(1, 15) ticks
  push(seen, str(k) + ":" + str(random()))
  wait until event "go"
  if k % 7 == 0 {
    print(join(seen, ","))
  }
}

on every 3 ticks {
  push(seen, [tick(), random(10)])
}
`;

it("a scripted level hashes the same natively and in wasm, tick for tick", async () => {
  execFileSync("make", ["-s", "-C", join(root, "core-wasm"), "build/bench_script"], { stdio: "inherit" });
  const doc = { ...createRoomLevel(), scripts: [{ name: "det", source: SOURCE }] };
  const file = join(mkdtempSync(join(tmpdir(), "ww-det-")), "det.wwlv");
  writeFileSync(file, packLevel(doc));
  const native = JSON.parse(execFileSync(join(root, "core-wasm", "build", "bench_script"), [file, "40"], { encoding: "utf8" }));
  const simulation = Simulation.create(await loadCoreNode(), doc);
  simulation.step(40);
  expect(simulation.takeScriptLog().length).toBeGreaterThan(3);
  expect(simulation.hash()).toBe(native.hash);
  simulation.destroy();
});
