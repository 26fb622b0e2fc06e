import { describe, expect, it } from "vitest";
import { compileScripts, ERROR_CODES, type ScriptSource } from "../script/index";
import { EXAMPLE_LEVEL } from "../script/testing";
import { checkScripts } from "./scriptCheck";

/** Deterministic pseudo-random cuts, so broken scripts of every kind are compared too. */
function* mutations(source: string, count: number): Generator<string> {
  let seed = source.length * 7919 + 17;
  const next = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  for (let i = 0; i < count; i++) {
    const at = Math.floor(next() * source.length);
    const length = 1 + Math.floor(next() * 4);
    yield next() < 0.5 ? source.slice(0, at) + source.slice(at + length) : source.slice(0, at) + '"{('[i % 3] + source.slice(at);
  }
}

const same = (scripts: ScriptSource[]) => expect(checkScripts(scripts, EXAMPLE_LEVEL)).toEqual(compileScripts(scripts, EXAMPLE_LEVEL).diagnostics);

describe("the script worker's check", () => {
  it("gives compileScripts' diagnostics for every error code's examples and cuts of them", () => {
    for (const c of ERROR_CODES) {
      same([{ name: "example", source: c.wrong }]);
      same([{ name: "example", source: c.right }]);
      for (const source of mutations(c.wrong + "\n" + c.right, 20)) same([{ name: "example", source }]);
    }
  });

  it("over several scripts: in the level's order, names shared between them", () => {
    const codes = ERROR_CODES.slice(0, 6);
    same(codes.map((c, i) => ({ name: `s${i}`, source: i % 2 ? c.wrong : c.right })));
    same([
      { name: "b", source: "on start {\n  helper(1)\n  print(cuont)\n}\n" },
      { name: "a", source: "var count = 0\nfn helper(x) {\n  return x\n}\n" },
    ]);
  });
});
