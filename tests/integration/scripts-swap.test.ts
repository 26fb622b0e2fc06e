// A script edit while the level plays (docs/scripting.md "Editing while it plays"),
// in the real wasm core: the new code takes over the running world at once. Globals
// keep their values by name; a waiting thread moves to the new code when its waits are
// where they were, and is stopped with a message otherwise; values naming the old code
// (string constants, functions) carry over; the same edit at the same tick is the same run.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import type { LevelDocument } from "../../web/src/level/index";
import { loadLevel } from "../../web/src/level/load";
import { packLevel } from "../../web/src/level/pack";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));

function scripted(source: string): LevelDocument {
  const { document } = loadLevel(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
  return { ...document!, scripts: [{ name: "doors", source }] };
}

const lines = (s: Simulation) => s.takeScriptLog().map((e) => `${e.tick} ${e.kind} ${e.text}`);

const COUNTER = `var count = 0
var label = "old"

on start {
  while true {
    count += 1
    print(label, count)
    wait 10 ticks
  }
}
`;

describe("a script edit while the level plays", () => {
  it("moves a waiting thread to the edited code, after the same wait, and keeps the globals by name", async () => {
    const core = await loadCoreNode();
    const sim = Simulation.create(core, scripted(COUNTER));
    sim.step(35);
    expect(lines(sim)).toEqual(["1 print old 1", "11 print old 2", "21 print old 3", "31 print old 4"]);
    // Edited: another print, a new global before the others, a new initial value for `label`.
    sim.setLevel(
      scripted(`var extra = 5
var count = 100
var label = "fresh"

on start {
  while true {
    count += 1
    print("new", label, count, extra)
    wait 10 ticks
  }
}
`),
    );
    sim.step(20);
    // The thread slept since tick 31: it wakes at 41 in the new code; `on start` does not run again.
    expect(lines(sim)).toEqual(["41 print new old 5 5", "51 print new old 6 5"]);
    sim.destroy();
  });

  it("stops a thread whose waits changed, with a message naming it and its line; the other handlers go on", async () => {
    const core = await loadCoreNode();
    const sim = Simulation.create(
      core,
      scripted(`on start {
  wait 5 ticks
  print("a")
  wait 100 ticks
  print("b")
}

on every 20 ticks {
  print("every")
}
`),
    );
    sim.step(25);
    expect(lines(sim)).toEqual(["6 print a", "21 print every"]);
    sim.setLevel(
      scripted(`on start {
  wait 5 ticks
  print("a")
  wait 50 ticks
  wait 50 ticks
  print("b2")
}

on every 20 ticks {
  print("every", tick())
}
`),
    );
    sim.step(100);
    const log = lines(sim);
    expect(log[0]).toMatch(/^26 error script edit: thread 1 \(on start, started at tick 1\) doors:4: stopped: the code changed where it waits/);
    expect(log[0]).toContain("help: new events run the new code");
    // The timer handler kept its period (its next run is at tick 41, not 20 ticks after the edit) and runs the new code.
    expect(log.slice(1)).toEqual(["41 print every 41", "61 print every 61", "81 print every 81", "101 print every 101", "121 print every 121"]);
    expect(log.some((l) => l.includes(" b"))).toBe(false);
    sim.destroy();
  });

  it("carries string constants and functions over to the new code", async () => {
    const core = await loadCoreNode();
    const before = `var greet = "hello"
var f = none
var names = ["ann", "bo"]

fn shout(x) {
  return x + "!"
}

on start {
  f = shout
  wait 10 ticks
  print(f(greet), names[1])
}
`;
    const sim = Simulation.create(core, scripted(before));
    sim.step(5);
    // The edit puts other strings first, so every constant has another index in the new code.
    sim.setLevel(
      scripted(`var intro = "another string, first in the constants"
var greet = "not this one"
var f = none
var names = ["not", "these"]

fn whisper(x) {
  return x + "..."
}

fn shout(x) {
  return x + "!!"
}

on start {
  f = shout
  wait 10 ticks
  print(f(greet), names[1], intro)
}
`),
    );
    sim.step(10);
    expect(lines(sim)).toEqual(["11 print hello!! bo another string, first in the constants"]);
    sim.destroy();
  });

  it("is deterministic: the same edit at the same tick gives the same run, and a snapshot after it restores to it", async () => {
    const core = await loadCoreNode();
    const edited = scripted(COUNTER.replace("print(label, count)", 'print("edited", label, count)'));
    const runs = [0, 1].map(() => {
      const sim = Simulation.create(core, scripted(COUNTER), { seed: 3 });
      sim.step(15);
      sim.setLevel(edited);
      sim.step(5);
      return sim;
    });
    const [a, b] = runs;
    expect(a.hash()).toBe(b.hash());
    const snapshot = a.snapshot();
    a.step(30);
    const straight = { hash: a.hash(), log: lines(a).filter((l) => Number(l.split(" ")[0]) > 20) };
    b.restore(snapshot);
    b.takeScriptLog();
    b.step(30);
    expect(b.hash()).toBe(straight.hash);
    expect(lines(b)).toEqual(straight.log);
    expect(straight.log).toEqual(["21 print edited old 3", "31 print edited old 4", "41 print edited old 5"]);
    for (const s of runs) s.destroy();
  });

  it("the globals' names travel in the section, and the core refuses one that is not a string", async () => {
    const core = await loadCoreNode();
    const blob = packLevel(scripted('var a = 1\nvar b = "x"\n\non start {\n  print(a, b)\n}\n'));
    const view = new DataView(blob.buffer);
    const scriptStart = blob.length - view.getUint32(28, true);
    expect(view.getUint32(scriptStart + 4, true)).toBe(3); // version 3: with the globals' names
    expect(() => core.loadLevel(blob).destroy()).not.toThrow();
    // The last word of the section is the name of global b: point it at the number constant 1.
    const constants: (number | string)[] = [];
    for (let at = scriptStart + 40, k = 0; k < view.getUint32(scriptStart + 8, true); k++) {
      if (view.getUint32(at, true) === 0) {
        constants.push(view.getFloat64(at + 4, true));
        at += 12;
      } else {
        const n = view.getUint32(at + 4, true);
        constants.push(new TextDecoder().decode(blob.subarray(at + 8, at + 8 + n)));
        at += 8 + ((n + 3) & ~3);
      }
    }
    view.setUint32(blob.length - 4, constants.indexOf(1), true);
    expect(() => core.loadLevel(blob)).toThrow(/script: global name is not a string constant: global 1 at byte \d+/);
  });
});
