// The compiler's tables the debugger reads (docs/scripting.md "Debugging"): the
// per-instruction line table (written into the section, where the core reads
// it), local and global names (the debug table, kept out of the section), the
// instructions a line's breakpoint sits on, and the condition / log point
// expressions evaluated over paused values.
import { describe, expect, it } from "vitest";
import {
  breakableLines,
  breakpointInstructions,
  codeStarts,
  compileScripts,
  conditionHolds,
  evaluate,
  formatLogMessage,
  functionAt,
  type DebugValue,
} from "./index";

const SOURCE = [
  "var doors = 2",
  "fn open(which, speed) {",
  "  var done = false",
  "  for k in [1, 2] {",
  "    print(which, k)",
  "  }",
  "}",
  "on start {",
  "  open(1, 64)",
  "}",
  "",
].join("\n");

function compiled() {
  const result = compileScripts([{ name: "main", source: SOURCE }]);
  expect(result.diagnostics.filter((d) => d.severity === "error")).toEqual([]);
  return result.program!;
}

describe("the debug tables", () => {
  it("name each local slot, parameters first, loop slots hidden, and the globals", () => {
    const program = compiled();
    const open = program.functions.find((f) => f.nameText === "open")!;
    expect(open.localNames.slice(0, 3)).toEqual(["which", "speed", "done"]);
    expect(open.localNames).toContain("k");
    expect(open.localNames.length).toBe(open.localCount);
    expect(open.localNames.filter((n) => n === "").length).toBe(3);
    expect(program.globalNames).toEqual(["doors"]);
  });

  it("put a line's breakpoint on the first instruction of each run on that line", () => {
    const program = compiled();
    const starts = codeStarts(program);
    const all = program.functions.flatMap((f) => f.lines);
    expect(all.length).toBe(starts.at(-1)! + program.functions.at(-1)!.code.length);
    for (const line of breakableLines(program, "main")) {
      const at = breakpointInstructions(program, "main", line);
      expect(at.length).toBeGreaterThan(0);
      for (const i of at) {
        expect(all[i]).toBe(line);
        const where = functionAt(program, i)!;
        if (where.pc > 0) expect(all[i - 1]).not.toBe(line);
      }
    }
    // Line 5 (the print in the loop body) has code; line 6 (a brace) has none.
    expect(breakableLines(program, "main")).toContain(5);
    expect(breakpointInstructions(program, "main", 6)).toEqual([]);
    expect(breakpointInstructions(program, "other", 5)).toEqual([]);
  });

  it("evaluate conditions and log messages with the language's meaning", () => {
    const names = new Map<string, DebugValue>([
      ["count", 6],
      ["name", "gate"],
      ["open", false],
      ["who", { text: "unit 3" }],
    ]);
    expect(conditionHolds("count >= 6 and not open", names)).toBe(true);
    expect(conditionHolds("count % 4 == 2 or open", names)).toBe(true);
    expect(conditionHolds('name == "door"', names)).toBe(false);
    expect(evaluate("(count + 2) * 3", names)).toBe(24);
    expect(evaluate('name + "!"', names)).toBe("gate!");
    expect(formatLogMessage("count {count}, who {who}, {missing}", names)).toBe(
      "count 6, who unit 3, <`missing` is not a local or global here at column 1 of `missing`>",
    );
    expect(() => evaluate("count >", names)).toThrow(/expected a value at the end/);
  });
});
