// The interpreter's superinstructions (docs/scripting.md "How the interpreter is fast")
// against the plain instructions, in the real wasm core: a world with a breakpoint set
// runs one instruction at a time (the debugger's way), so every superinstruction falls
// back to its plain first instruction there. Both worlds must print, fail and hash alike
// on every tick, through type fallbacks, runtime errors and budgets that run out in the
// middle of a fused sequence.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import type { LevelDocument } from "../../web/src/level/index";
import { loadLevel } from "../../web/src/level/load";
import { compileLevelScripts } from "../../web/src/script/index";
import { FUSED, OP_INFO } from "../../web/src/script/opcodes.generated";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));

const SOURCE = `var total = 0

fn fib(n) {
  if n < 2 {
    return n
  }
  return fib(n - 1) + fib(n - 2)
}

fn mix(a, b) {
  var s = 0
  for i in 0..40 {
    s += i * i % 7
    s += a * b - a / b + a - b
    var k = i
    k += 3
    k -= 1
    s += k / 2
    s += k % 3 + k * 2 - k
    s += k
    var e = k + 1
    var f = k - 1
    s += a + b
    s += e * f
    var d = a - b
    var q = a / b
    s += d + q
    if k * 2 < 10 {
      s += 1
    }
    if k * 2 <= 10 {
      s += 1
    }
    if k * 2 > 10 {
      s += 1
    }
    if k * 2 >= 10 {
      s += 1
    }
    if i <= 20 {
      s -= 1
    }
    if i > 30 {
      s += 2
    }
    if i >= 35 {
      s += 1
    }
    if a < b {
      s += 1
    }
    if a <= b {
      s += 1
    }
    if a > b {
      s -= 1
    }
    if a >= b {
      s -= 1
    }
    if a == b {
      s += 5
    }
    if a != b {
      s += 7
    }
    if k < 10 {
      s += 1
    }
  }
  print("pair", a, b)
  return s
}

fn words(xs) {
  var out = ""
  for i in 0..len(xs) {
    var w = xs[i]
    if w == "b" {
      out += "!"
    }
    out += w
    out += i
  }
  for w in xs {
    out += w
  }
  return out
}

fn mods() {
  var four = 4
  var differ = 0
  var xs = [0, -0, 1, -1, 3, -3, 4, -4, 5, -5, 7.5, -7.5, 0.25, 2147483647, -2147483647, 2147483648, -2147483648, 4294967296, 1000000000000001, -1000000000000003]
  for x in xs {
    if x % 4 != x % four or 1 / (x % 4) != 1 / (x % four) {
      differ += 1
    }
    if x % 1 != x % (four - 3) or x % 8 != x % (four * 2) or x % 3 != x % (four - 1) {
      differ += 1
    }
  }
  for i in -20..20 {
    if i % 4 != i % four or i % 16 != i % (four * 4) {
      differ += 1
    }
  }
  return differ
}

fn loops() {
  var last = 0
  for i in 0..10 {
    last = i * 2
  }
  var acc = 0
  for j in 0..10 {
    acc += j * 2
  }
  return last + acc
}

fn bad_loop() {
  for i in 0..3 {
    i = "x"
  }
}

fn bad_compare() {
  var s = "text"
  if s < 2 {
    print("unreachable")
  }
}

fn bad_index() {
  var xs = [1, 2]
  var i = 2
  print(xs[i])
}

fn bad_arith() {
  var a = "x"
  var b = 2
  print(a * b)
}

fn spin(id) {
  for j in 0..id {
  }
  var n = 0
  var m = 1
  while true {
    n = n + 1
    m = n * m % 1000
    total += 1
    if n > id {
      n -= id
    }
    if n < 1000000 {
      m += 1
    }
    var x = m
    if x {
      x -= 1
    }
  }
}

on start {
  print("fib", fib(15))
  print("mix", mix(3, 4), mix(4, 4), mix(5, 4))
  print("words", words(["a", "b", "c"]))
  print("mods differ", mods())
  print("loops", loops())
  spawn bad_loop()
  var label = "n"
  label += 1
  print(label, label == "n1", label != "n1")
  var flag = none
  if flag {
    print("never")
  }
  spawn bad_compare()
  spawn bad_index()
  spawn bad_arith()
  for id in 1..33 {
    spawn spin(id)
  }
}

on every 1 ticks {
  print("total", total)
}

fn never() {
  print("never")
}
`;

function scripted(source: string): LevelDocument {
  const { document } = loadLevel(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
  return { ...document!, scripts: [{ name: "fused", source }] };
}

describe("superinstructions", () => {
  it("print, fail, run out of budget and hash exactly as the plain instructions do", async () => {
    const doc = scripted(SOURCE);
    const program = compileLevelScripts(doc).program!;
    const index = program.functions.findIndex((f) => f.nameText === "never");
    const neverStart = program.functions.slice(0, index).reduce((n, f) => n + f.code.length, 0);
    // Every superinstruction is dispatched in this program: where the loader's rule (the
    // first sequence of the table that starts at an instruction) puts one, at a place the
    // interpreter reaches (a function's start, a jump's target, or the instruction after
    // what it ran last, a superinstruction covering its whole sequence).
    const used = new Set<string>();
    for (const f of program.functions) {
      const ops = f.code.map((word) => OP_INFO[word & 0xff].name);
      const fusedAt = ops.map((_, i) => FUSED.find((s) => s.ops.every((op, k) => ops[i + k] === op)));
      const starts = [0];
      f.code.forEach((word, i) => {
        if (["JUMP", "JUMP_IF_FALSE", "JUMP_IF_TRUE"].includes(ops[i])) starts.push(word >>> 8);
        if (ops[i] === "FOR_LOOP" || ops[i] === "FOR_PREP") starts.push(word >>> 16);
      });
      const seen = new Set<number>();
      for (let i of starts) {
        while (i < ops.length && !seen.has(i)) {
          seen.add(i);
          const fused = fusedAt[i];
          if (fused) used.add(fused.name);
          if (ops[i] === "JUMP" || ops[i] === "RETURN") break;
          i += fused ? fused.ops.length : 1;
        }
      }
    }
    expect(FUSED.map((s) => s.name).filter((name) => !used.has(name))).toEqual([]);
    const core = await loadCoreNode();
    const fast = Simulation.create(core, doc);
    const plain = Simulation.create(core, doc);
    // A breakpoint no thread reaches: the plain world runs under the debugger throughout.
    expect(plain.scriptWorld.setScriptBreakpoints([neverStart])).toBe(true);
    const logs: string[] = [];
    for (let tick = 1; tick <= 4; tick++) {
      fast.step(1);
      plain.step(1);
      const a = fast.takeScriptLog().map((e) => `${e.tick} ${e.kind} ${e.line} ${e.text}`);
      const b = plain.takeScriptLog().map((e) => `${e.tick} ${e.kind} ${e.line} ${e.text}`);
      expect(a).toEqual(b);
      expect(fast.hash()).toBe(plain.hash());
      logs.push(...a);
    }
    expect(plain.scriptWorld.scriptPause().reason).toBe("none");
    const text = logs.join("\n");
    // The run went through what it is meant to: results, each fallback's error, the
    // thread budget, and the tick's budget (32 spinning threads need more than one
    // tick's: the last ones go on at tick 2). Each spins after a warm-up of its own
    // length, so the budgets run out at every place of the loop.
    expect(text).toContain("1 print 0 fib 610");
    expect(text).toContain("1 print 0 words a0!b1c2abc");
    // x % 4 (a literal: by a power of two, whole numbers take their low bits) against
    // x % four (a variable: the division), on both sides of 0, -0 and 2^31, and fractions.
    expect(text).toContain("1 print 0 mods differ 0");
    expect(text).toContain("1 print 0 loops 108");
    expect(text).toMatch(/thread \d+ \(spawn bad_loop, started at tick 1\) fused:\d+: the loop variable was set to a string/);
    expect(text).toContain("1 print 0 n1 true false");
    const lineOf = (code: string) => SOURCE.split("\n").findIndex((l) => l.includes(code)) + 1;
    const failed = (fn: string, code: string, message: string) =>
      `1 error ${lineOf(code)} runtime error: thread N (spawn ${fn}, started at tick 1) fused:${lineOf(code)}: ${message}`;
    const errors = logs.filter((l) => l.includes(" error ")).map((l) => l.replace(/thread \d+ /, "thread N "));
    expect(errors).toContain(failed("bad_compare", "if s < 2", "cannot compare a string"));
    expect(errors).toContain(failed("bad_index", "print(xs[i])", "list index out of range"));
    expect(errors).toContain(failed("bad_arith", "print(a * b)", "arithmetic needs numbers, not a string"));
    const budget = logs.filter((l) => l.includes("(the thread budget)"));
    expect(budget.length).toBe(32);
    expect(budget.some((l) => l.startsWith("2 error"))).toBe(true);
    expect(text).toMatch(/2 print 0 total [1-9]/);
  });
});
