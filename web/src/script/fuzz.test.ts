// The compiler on random and mutated sources: it never throws, always ends, keeps
// every span inside its source and renders every diagnostic; whatever it compiles
// without error the core's loader accepts (compiler and validator agree).
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { createRoomLevel } from "../level/create";
import { packLevel } from "../level/pack";
import { compileScripts, ERROR_CODES, renderCompile } from "./index";
import { EXAMPLE_LEVEL } from "./testing";
import { KEYWORDS } from "./lexer";
import { seededRandom } from "../level/validatorFuzz";

const doc = readFileSync(fileURLToPath(new URL("../../../docs/scripting.md", import.meta.url)), "utf8");
const seeds = [...[...doc.matchAll(/```script\n([\s\S]*?)```/g)].map((m) => m[1]), ...ERROR_CODES.flatMap((c) => [c.wrong, c.right])];
// Every keyword, then punctuation, literals and characters the lexer must survive.
const TOKENS = [
  ...KEYWORDS,
  "event",
  "{",
  "}",
  "(",
  ")",
  "[",
  "]",
  "..",
  '"',
  "\n",
  "2s",
  "ticks",
  "tag 1",
  "unit 0",
  "on use edge 2",
  "on cross edge tag 5",
  "edge 9",
  "sector 1",
  "floor_height(",
  "raise(",
  "+",
  "==",
  "=",
  ",",
  "x",
  "é",
  "\u{1F600}",
  "\\",
];

function mutate(source: string, next: () => number): string {
  let s = source;
  const edits = 1 + Math.floor(next() * 6);
  for (let e = 0; e < edits; e++) {
    const at = Math.floor(next() * (s.length + 1));
    const kind = next();
    if (kind < 0.4) s = s.slice(0, at) + s.slice(at + 1 + Math.floor(next() * 8));
    else if (kind < 0.8) s = s.slice(0, at) + TOKENS[Math.floor(next() * TOKENS.length)] + s.slice(at);
    else {
      const from = Math.floor(next() * s.length);
      s = s.slice(0, at) + s.slice(from, from + Math.floor(next() * 30)) + s.slice(at);
    }
  }
  return s;
}

function checkCompile(source: string) {
  const result = compileScripts([{ name: "fuzz", source }], EXAMPLE_LEVEL);
  for (const d of result.diagnostics) {
    for (const l of d.labels) {
      expect(l.span.start).toBeGreaterThanOrEqual(0);
      expect(l.span.end).toBeGreaterThanOrEqual(l.span.start);
      expect(l.span.end).toBeLessThanOrEqual(source.length);
    }
  }
  expect(typeof renderCompile(result)).toBe("string");
  return result;
}

describe("compiler fuzz", () => {
  it("mutated examples: no throw, spans inside the source", () => {
    const next = seededRandom(12);
    for (let i = 0; i < 600; i++) checkCompile(mutate(seeds[i % seeds.length], next));
  });

  it("random token soup and random characters: no throw, no hang", () => {
    const next = seededRandom(99);
    for (let i = 0; i < 200; i++) {
      let s = "";
      const n = Math.floor(next() * 60);
      for (let k = 0; k < n; k++) s += next() < 0.7 ? TOKENS[Math.floor(next() * TOKENS.length)] + " " : String.fromCharCode(Math.floor(next() * 0x3000));
      checkCompile(s);
    }
  });

  it("every program that compiles loads in the core", async () => {
    const core = await loadCoreNode();
    // The room level's one sector named "hall" with tag 1: the examples, then mutants.
    const room = createRoomLevel();
    const next = seededRandom(7);
    let loaded = 0;
    for (let i = 0; i < 300; i++) {
      const source = i < seeds.length ? seeds[i] : mutate(seeds[i % seeds.length], next);
      const level = { ...room, sectors: room.sectors.map((s) => ({ ...s, name: "hall", tag: 1 })), scripts: [{ name: "fuzz", source }] };
      const blob = packLevel(level);
      if (blob.length === packLevel({ ...level, scripts: [] }).length) continue; // did not compile
      const handle = core.loadLevel(blob);
      handle.destroy();
      loaded++;
    }
    expect(loaded).toBeGreaterThan(15);
  });
});
