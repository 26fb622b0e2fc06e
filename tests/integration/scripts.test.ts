// Level scripts as users meet them: `wrightwood check`, `explain` and `sim --log`
// through the built CLI, and scripted worlds in the real wasm core (threads,
// waits, events, the runaway budget, snapshots taken mid-wait).
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import type { LevelDocument } from "../../web/src/level/index";
import { loadLevel } from "../../web/src/level/load";
import { packLevel } from "../../web/src/level/pack";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));
const bin = join(root, "server", "bin", "wrightwood.mjs");

function cli(args: string[]) {
  const result = spawnSync(process.execPath, [bin, ...args], { encoding: "utf8", cwd: root });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

/** The two-rooms sample ("West room", "East room" with tag 1) with these scripts. */
function scripted(...sources: string[]): LevelDocument {
  const { document } = loadLevel(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
  return { ...document!, scripts: sources.map((source, i) => ({ name: `script${i + 1}`, source })) };
}

let work: string;
const write = (name: string, doc: LevelDocument) => {
  const path = join(work, name);
  writeFileSync(path, JSON.stringify(doc));
  return path;
};

beforeAll(() => {
  if (!existsSync(join(root, "server", "dist", "cli.mjs"))) throw new Error('the CLI is not built: run "npm run build"');
  work = mkdtempSync(join(tmpdir(), "ww-scripts-"));
});

const RUNAWAY = `var count = 0

on start {
  spawn ticker()
  wait 2 ticks
  raise("spin", 3)
}

fn ticker() {
  for i in 0..5 {
    count += 1
    print("tick", tick(), "count", count)
    wait 1 tick
  }
}

on event "spin" (n) {
  print("spinning", n)
  var x = 0
  while x >= 0 {
    x += 1
  }
}
`;

describe("wrightwood check and explain", () => {
  it("prints every script error with its caret line and exits 1", () => {
    const path = write("typo.json", scripted('var count = 0\n\non enter sector "West rom" {\n  count = cuont + 1\n  print(count\n}\n'));
    const r = cli(["check", path]);
    expect(r.code).toBe(1);
    expect(r.stdout).toContain(
      ["error[S0201]: unknown name `cuont`", " --> script1:4:11", "  |", "4 |   count = cuont + 1", "  |           ^^^^^ not found in this scope"].join("\n"),
    );
    expect(r.stdout).toContain('warning[S0503]: the level has no sector named "West rom"');
    expect(r.stdout).toContain('= help: did you mean "West room"?');
    expect(r.stdout).toContain("error[S0104]");
    expect(r.stdout).toMatch(/typo\.json: 2 errors, 1 warning/);
  });

  it("passes a clean script with exit 0", () => {
    const r = cli(["check", write("clean.json", scripted('on enter tag 1 (who) {\n  print("east", who)\n}\n'))]);
    expect(r.stdout).toContain("0 errors, 0 warnings");
    expect(r.code).toBe(0);
  });

  it("explains a code with its examples, and refuses an unknown one", () => {
    const r = cli(["explain", "S0501"]);
    expect(r.code).toBe(0);
    expect(r.stdout).toContain("S0501: warning: a loop that never waits");
    expect(r.stdout).toContain("Wrong:");
    expect(r.stdout).toContain("    while not open {");
    const bad = cli(["explain", "S9"]);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toContain("no diagnostic code S9");
  });
});

describe("wrightwood sim --log", () => {
  it("prints prints and runtime errors by tick; a runaway thread stops, the others go on", () => {
    const r = cli(["sim", write("runaway.json", scripted(RUNAWAY)), "--ticks", "8", "--log"]);
    expect(r.code).toBe(0);
    const lines = r.stdout.split("\n");
    expect(lines).toContain("1\ttick 1 count 1");
    expect(lines).toContain("3\tspinning 3");
    const error = lines.find((l) => l.includes("runtime error"))!;
    // The line is one of the loop's (20: `while`, 21: `x += 1`), wherever the budget ran out.
    expect(error).toMatch(
      /^3\truntime error: thread 4 \(on event "spin" \(n\), started at tick 3\) script1:2[01]: ran 100000 instructions in one tick without waiting \(the thread budget\)$/,
    );
    expect(lines[lines.indexOf(error) + 1]).toBe("\t  help: add a wait inside this loop (`wait 1 tick`)");
    // The ticker thread goes on after the runaway was stopped.
    expect(lines).toContain("4\ttick 4 count 4");
    expect(lines).toContain("5\ttick 5 count 5");
  });

  it("refuses to run scripts with errors", () => {
    const r = cli(["sim", write("broken.json", scripted("on start {\n  print(nope)\n}\n")), "--ticks", "5"]);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain("error[S0201]: unknown name `nope`");
  });
});

describe("scripted worlds in the wasm core", () => {
  const WAITS = `var log = []

on start {
  for i in 0..3 {
    spawn sleeper(i)
  }
  wait 10 ticks
  raise("go")
}

fn sleeper(k) {
  wait k * 7 + 1 ticks
  push(log, k)
  wait until event "go"
  print("woke", k, "at", tick(), join(log, ","), random(100))
}

on every 4 ticks {
  print("every", tick())
}
`;

  it("a snapshot taken mid-wait restores to the same run (hash and output)", async () => {
    const core = await loadCoreNode();
    const doc = scripted(WAITS);
    const straight = Simulation.create(core, doc, { seed: 5 });
    straight.step(30);
    const straightLog = straight.takeScriptLog().filter((e) => e.tick > 6);
    const straightHash = straight.hash();
    straight.destroy();

    const first = Simulation.create(core, doc, { seed: 5 });
    first.step(6);
    // The start thread and three sleepers.
    expect(first.scriptStats().waiting).toBe(4);
    const snapshot = first.snapshot();
    first.step(9);
    first.restore(snapshot);
    first.takeScriptLog();
    first.step(24);
    expect(first.takeScriptLog()).toEqual(straightLog);
    expect(first.hash()).toBe(straightHash);
    first.destroy();
    // Sleeper 2 starts waiting for "go" at tick 16, after it was raised (tick 11): it misses it.
    expect(straightLog.filter((e) => e.text.startsWith("woke")).map((e) => e.text.split(" at ")[0])).toEqual(["woke 0", "woke 1"]);
  });

  it("scripts feed the hash; a level without scripts hashes as before", async () => {
    const core = await loadCoreNode();
    const plain = scripted();
    const a = Simulation.create(core, plain);
    const b = Simulation.create(core, { ...plain, scripts: [] });
    const c = Simulation.create(core, scripted("on every 3 ticks {\n  print(1)\n}\n"));
    for (const s of [a, b, c]) s.step(20);
    expect(a.hash()).toBe(b.hash());
    expect(c.hash()).not.toBe(a.hash());
    for (const s of [a, b, c]) s.destroy();
  });

  it("a door: move_floor starts the core's mover, the thread waits until the floor stops", async () => {
    const core = await loadCoreNode();
    const doc = scripted(
      'on start {\n  print("moved", move_floor(sector "East room", 64, 120))\n  wait until sector "East room" floor stops\n  print("stopped at", tick())\n}\n',
    );
    const simulation = Simulation.create(core, doc);
    simulation.step(60);
    const log = simulation.takeScriptLog().map((e) => `${e.tick} ${e.text}`);
    expect(log[0]).toBe("1 moved 1");
    const stopped = Number(log[1].split(" ").pop());
    // From the East room's floor to 64 at 120 units per second (2 a tick).
    expect(stopped).toBeGreaterThan(10);
    expect(stopped).toBeLessThan(40);
    simulation.destroy();
  });

  it("the core refuses a blob whose bytecode was tampered with, with a message", async () => {
    const core = await loadCoreNode();
    const blob = packLevel(scripted("on start {\n  print(1)\n}\n"));
    const view = new DataView(blob.buffer);
    // The last instruction word of the code (the lines table follows it): make its opcode 250.
    const scriptStart = blob.length - view.getUint32(28, true);
    const codeCount = view.getUint32(scriptStart + 28, true);
    const lastWord = blob.length - 4 * codeCount - 4;
    blob[lastWord] = 250;
    expect(() => core.loadLevel(blob)).toThrow(/script: unknown opcode 250 at byte \d+/);
  });
});
