import { describe, expect, it } from "vitest";
import { levelNames } from "../script/index";
import { completionsAt, handlerSectors, hoverAt, lineTokens, scriptNames, type CompletionLevel } from "./scriptLanguage";

const styled = (line: string) => lineTokens(line).map((t) => `${line.slice(t.start, t.end)}:${t.style}`);

const room = (name: string | undefined, tag = 0) => ({ name, tag, polygons: [], floor: 0, ceiling: 128, light: 160, floorMaterial: "F", ceilingMaterial: "C" });
const level: CompletionLevel = {
  names: levelNames({
    sectors: [room("hall", 1), room("gate", 2), room("lift", 2)],
    things: [
      { x: 0, y: 0, angle: 0, type: "unit" },
      { x: 0, y: 0, angle: 0, type: "unit" },
    ],
  } as never),
  describeSector: (index) => `sector ${index}`,
};

describe("highlighting tokens", () => {
  it("keywords, atoms, built-ins, numbers, durations, strings, operators, brackets and a trailing comment", () => {
    expect(styled('  if is_player(who) and n >= 2 { wait 2s } // the "door"')).toEqual([
      "if:keyword",
      "is_player:builtin",
      "(:bracket",
      "who:variable",
      "):bracket",
      "and:keyword",
      "n:variable",
      ">=:operator",
      "2:number",
      "{:bracket",
      "wait:keyword",
      "2s:number",
      "}:bracket",
      '// the "door":comment',
    ]);
    expect(styled('print("a // not a comment", none, player)')).toEqual([
      "print:builtin",
      "(:bracket",
      '"a // not a comment":string',
      ",:operator",
      "none:atom",
      ",:operator",
      "player:atom",
      "):bracket",
    ]);
  });

  it("an unterminated string runs to the line's end; a bad character is left unstyled", () => {
    expect(styled('raise("alarm')).toEqual(["raise:builtin", "(:bracket", '"alarm:string']);
    expect(styled("x = 1 @ 2")).toEqual(["x:variable", "=:operator", "1:number", "2:number"]);
  });
});

describe("what the scripts declare", () => {
  it("functions with parameters, variables, handler parameters and events raised or waited for", () => {
    const names = scriptNames([
      'var opened = 0\nfn open(door, speed) {\n  raise("opened", door)\n}\non enter sector "hall" (who) {\n  for i in 0..3 {\n  }\n  wait until event "alarm"\n}\n',
    ]);
    expect(names.functions).toEqual([{ name: "open", params: "door, speed" }]);
    expect(names.variables.sort()).toEqual(["door", "i", "opened", "speed", "who"]);
    expect(names.events.sort()).toEqual(["alarm", "opened"]);
  });
});

describe("completion", () => {
  const declared = scriptNames(['fn open_gate() {\n}\non start {\n  raise("alarm")\n}\n']);
  const labels = (text: string, explicit = false) => completionsAt(text, text.length, level, declared, explicit)?.options.map((o) => o.label) ?? null;

  it('sector names after `sector "`, events after `event "` and `raise("`', () => {
    expect(labels('on enter sector "ga')).toEqual(["hall", "gate", "lift"]);
    const answer = completionsAt('on enter sector "ga', 19, level, declared)!;
    expect(answer.from).toBe(17);
    expect(answer.options[1]).toMatchObject({ label: "gate", detail: "sector 1", apply: 'gate"' });
    // The closing quote is there already: only the name goes in.
    expect(completionsAt('move_floor(sector "")', 19, level, declared)!.options[0].apply).toBe("hall");
    expect(labels('  wait until event "')).toEqual(["alarm"]);
    expect(labels('  raise("')).toEqual(["alarm"]);
  });

  it("tags and units by number", () => {
    expect(labels("on enter tag ")).toEqual(["1", "2"]);
    expect(completionsAt("on enter tag ", 13, level, declared)!.options[1]).toMatchObject({ detail: "2 sectors", info: "sector 1\nsector 2" });
    expect(labels("  stop(unit ")).toEqual(["0", "1"]);
  });

  it("names: keywords, built-ins with their signature and doc, the scripts' functions", () => {
    const answer = completionsAt("  mov", 5, level, declared)!;
    expect(answer.from).toBe(2);
    const move = answer.options.find((o) => o.label === "move_floor")!;
    expect(move.detail).toBe("move_floor(sector or list, height, speed)");
    expect(move.info).toMatch(/^move_floor\(sector or list, height, speed\): move floors/);
    expect(answer.options.find((o) => o.label === "open_gate")).toMatchObject({ type: "function", detail: "fn open_gate()" });
    expect(answer.options.find((o) => o.label === "wait")?.type).toBe("keyword");
    expect(labels("  rai")).toContain("raise");
  });

  it("nothing in a comment, after a digit, or on an empty line unless asked", () => {
    expect(labels("  // mov")).toBeNull();
    expect(labels("  x = 12")).toBeNull();
    expect(labels("  ")).toBeNull();
    expect(labels("  ", true)).toContain("print");
  });
});

describe("hover docs", () => {
  it("a built-in's doc, a keyword's line, a sector's facts", () => {
    const text = 'on enter sector "gate" {\n  move_floor(sector "gate", 64, 32)\n}';
    expect(hoverAt(text, text.indexOf("move_floor") + 3, level)).toMatchObject({
      from: text.indexOf("move_floor"),
      to: text.indexOf("move_floor") + 10,
      title: "move_floor(sector or list, height, speed)",
    });
    expect(hoverAt(text, 1, level)?.doc).toMatch(/^on EVENT/);
    expect(hoverAt(text, text.indexOf('"gate"') + 2, level)).toMatchObject({ title: 'sector "gate"', doc: "sector 1", sector: 1 });
    expect(hoverAt(text, text.indexOf("64"), level)).toBeNull();
  });
});

describe("sectors marked on the map", () => {
  it("the sectors handlers wake on, by name and by tag; a name in a body or an unknown name marks nothing", () => {
    const sources = [
      'on enter sector "hall" {\n  move_floor(sector "gate", 0, 8)\n}\n',
      'on unit leave tag 2 (who) {\n}\non player enter sector "nowhere" {\n}\n',
    ];
    expect(handlerSectors(sources, level.names)).toEqual([0, 1, 2]);
    expect(handlerSectors([sources[0]], level.names)).toEqual([0]);
    expect(handlerSectors(['on start {\n  print(sector "lift")\n}\n'], level.names)).toEqual([]);
  });
});
