// The script debugger through the engine (docs/scripting.md "Debugging"), on the
// real wasm core in Node: a breakpoint freezes the preview mid-tick at its line,
// with the threads, call stack and variables by name; steps go by line; a paused
// and resumed run ends in the same state as one never paused; step back re-runs
// to the tick before; conditions, hit counts and log points, also after the fact.
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../core/core";
import { loadCoreNode } from "../core/node";
import { createRoomLevel, packLevel } from "../level";
import type { LevelDocument } from "../level/types";
import type { Breakpoint } from "../script/index";
import { Engine } from "./engine";
import type { EngineMessage, EngineRequest, RequestMap, RequestType } from "./protocol";
import type { DebugInspection } from "./scriptDebugger";

const SOURCE = [
  "var count = 0", // 1
  "fn bump(by) {", // 2
  "  count += by", // 3
  "  return count", // 4
  "}", // 5
  "on start {", // 6
  "  var i = 0", // 7
  "  while i < 5 {", // 8
  "    bump(2)", // 9
  '    print("count", count)', // 10
  "    i += 1", // 11
  "    wait 3 ticks", // 12
  "  }", // 13
  "}", // 14
  "",
].join("\n");

function scripted(): LevelDocument {
  const level = createRoomLevel();
  level.scripts = [{ name: "main", source: SOURCE }];
  return level;
}

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

/** An engine on the real core with `document` loaded and its preview started at tick 0. */
function startEngine(document: LevelDocument = scripted()) {
  const pushed: EngineMessage[] = [];
  const engine = new Engine(
    core,
    (message) => pushed.push(message),
    () => false,
  );
  const ask = <K extends RequestType>(type: K, payload: RequestMap[K]["request"]) =>
    engine.handle({ id: 0, type, ...payload } as EngineRequest) as RequestMap[K]["result"];
  const blob = packLevel(document);
  ask("loadLevel", { blob: blob.buffer.slice(blob.byteOffset, blob.byteOffset + blob.byteLength) as ArrayBuffer });
  ask("previewStart", { document });
  const logs = () => pushed.flatMap((m) => ("type" in m && m.type === "scriptLog" ? m.entries : []));
  const pauses = () => pushed.flatMap((m) => ("type" in m && m.type === "scriptPaused" ? [m.inspection] : []));
  return { engine, ask, logs, pauses };
}

const at = (line: number, extra: Partial<Breakpoint> = {}): Breakpoint => ({ file: "main", line, ...extra });

describe("the script debugger", () => {
  it("pauses at a breakpoint mid-tick, shows the stack and variables, steps by line, and ends as an unpaused run", () => {
    const reference = startEngine();
    reference.ask("previewStep", { ticks: 20 });
    const referenceHash = reference.engine.preview!.hash();

    const { engine, ask, logs, pauses } = startEngine();
    ask("debugBreakpoints", { breakpoints: [at(3)] });
    ask("previewStep", { ticks: 20 });
    // Tick 1: the start handler calls bump: paused on line 3 before count changes, the world frozen.
    expect(engine.preview!.tick).toBe(1);
    const first = pauses()[0];
    expect(first).toMatchObject({ reason: "breakpoint", file: "main", line: 3, tick: 1 });
    expect(first.stack.map((f) => [f.function, f.line])).toEqual([
      ["bump", 3],
      ["on start", 9],
    ]);
    expect(first.stack[0].locals).toEqual([{ name: "by", value: "2" }]);
    expect(first.stack[1].locals).toContainEqual({ name: "i", value: "0" });
    expect(first.globals).toEqual([{ name: "count", value: "0" }]);
    expect(first.threads).toHaveLength(1);
    expect(first.threads[0]).toMatchObject({ state: "paused here", startedBy: "on start", line: 3 });
    ask("previewStep", { ticks: 5 });
    expect(engine.preview!.tick).toBe(1);

    // Step over: line 4, count now 2. Step out: back in the handler on line 9. Step over: line 10.
    ask("debugResume", { how: "stepOver" });
    expect(pauses().at(-1)).toMatchObject({ reason: "step", line: 4 });
    expect(pauses().at(-1)!.globals).toEqual([{ name: "count", value: "2" }]);
    ask("debugResume", { how: "stepOut" });
    expect(pauses().at(-1)).toMatchObject({ reason: "step", line: 9 });
    ask("debugResume", { how: "stepOver" });
    expect(pauses().at(-1)).toMatchObject({ line: 10 });
    expect(logs()).toEqual([]);
    // Step over the print and the wait: the thread sleeps, the world plays on until it wakes on line 8.
    ask("debugResume", { how: "stepOver" });
    ask("debugResume", { how: "stepOver" });
    expect(pauses().at(-1)).toMatchObject({ line: 12 });
    ask("debugResume", { how: "stepOver" });
    ask("previewStep", { ticks: 10 });
    const woke = pauses().at(-1)!;
    expect(woke.line).toBe(8);
    expect(woke.tick).toBe(4);

    // Without breakpoints it plays to the same state as the run never paused.
    ask("debugBreakpoints", { breakpoints: [] });
    ask("debugResume", { how: "continue" });
    ask("previewControl", { playing: false });
    ask("previewStep", { ticks: 20 - engine.preview!.tick });
    expect(engine.preview!.tick).toBe(20);
    expect(engine.preview!.hash()).toBe(referenceHash);
    expect(logs().map((l) => l.text)).toEqual(["count 2", "count 4", "count 6", "count 8", "count 10"]);
  });

  it("Pause stops at the next line any thread runs, however many ticks away", () => {
    const { engine, ask, pauses } = startEngine();
    ask("previewStep", { ticks: 2 });
    ask("debugPause", {});
    ask("previewStep", { ticks: 10 });
    // The only thread waits until tick 4; it wakes on the loop's line.
    expect(engine.preview!.tick).toBe(4);
    expect(pauses().at(-1)).toMatchObject({ reason: "step", tick: 4, line: 8 });
    ask("debugResume", { how: "continue" });
    ask("previewControl", { playing: false });
    ask("previewStep", { ticks: 10 });
    expect(pauses()).toHaveLength(1);
  });

  it("steps back one tick and reverse-continues to the last earlier hit", () => {
    const { engine, ask, pauses } = startEngine();
    ask("previewStep", { ticks: 9 });
    const hashAt8 = (() => {
      const other = startEngine();
      other.ask("previewStep", { ticks: 8 });
      return other.engine.preview!.hash();
    })();
    expect(ask("debugStepBack", {})).toEqual({ tick: 8 });
    expect(engine.preview!.tick).toBe(8);
    expect(engine.preview!.hash()).toBe(hashAt8);
    expect(pauses().at(-1)).toMatchObject({ reason: "stepBack", tick: 8 });
    expect(pauses().at(-1)!.threads[0].state).toBe("waiting 2 more ticks");
    // Line 10 runs at ticks 1, 4, 7 (and 10): the latest before tick 8 is 7.
    ask("debugBreakpoints", { breakpoints: [at(10)] });
    expect(ask("debugReverseContinue", {})).toEqual({ tick: 7 });
    expect(pauses().at(-1)).toMatchObject({ reason: "breakpoint", tick: 7, line: 10 });
    expect(pauses().at(-1)!.globals).toEqual([{ name: "count", value: "6" }]);
  });

  it("keeps conditions and hit counts, and log points print, also for ticks already played", () => {
    const { engine, ask, logs, pauses } = startEngine();
    ask("debugBreakpoints", { breakpoints: [at(10, { condition: "count >= 6 and i != 99" })] });
    ask("previewStep", { ticks: 30 });
    expect(pauses().at(-1)).toMatchObject({ tick: 7, line: 10 });
    ask("debugBreakpoints", { breakpoints: [at(10, { hitCount: 2 })] });
    ask("debugResume", { how: "continue" });
    ask("previewControl", { playing: false });
    ask("previewStep", { ticks: 30 });
    // Hits at ticks 7 (the resumed pause is past it) 10, 13: the second is tick 13.
    expect(pauses().at(-1)).toMatchObject({ tick: 13, line: 10 });
    ask("debugBreakpoints", { breakpoints: [] });
    ask("debugResume", { how: "continue" });
    ask("previewControl", { playing: false });
    ask("previewStep", { ticks: 2 });
    const before = engine.preview!.hash();
    const tick = engine.preview!.tick;
    // A log point added now prints for the five passes already played; the world is where it was.
    ask("debugBreakpoints", { breakpoints: [at(3, { logMessage: "bump by {by}, count {count}" })] });
    expect(engine.preview!.tick).toBe(tick);
    expect(engine.preview!.hash()).toBe(before);
    const lines = logs().filter((l) => l.kind === "log");
    expect(lines.map((l) => `${l.tick} ${l.text}`)).toEqual([
      "1 bump by 2, count 0",
      "4 bump by 2, count 2",
      "7 bump by 2, count 4",
      "10 bump by 2, count 6",
      "13 bump by 2, count 8",
    ]);
    const inspection: DebugInspection | null = ask("debugInspect", {});
    expect(inspection).toBeNull();
  });

  it("says why each thread waits, what started it and who spawned it", () => {
    const document = createRoomLevel();
    document.sectors[1].name = "gate";
    document.scripts = [
      {
        name: "main",
        source: [
          "fn sleeper() {", // 1
          "  wait 40 ticks", // 2
          "}", // 3
          "on start {", // 4
          "  spawn sleeper()", // 5
          '  move_floor(sector "gate", 64, 8)', // 6
          '  wait until sector "gate" floor stops', // 7
          "}", // 8
          "on start {", // 9
          '  wait until event "alarm"', // 10
          "}", // 11
          "on every 5 ticks {", // 12
          "  var t = tick()", // 13
          "}", // 14
          "",
        ].join("\n"),
      },
    ];
    const { ask } = startEngine(document);
    ask("debugBreakpoints", { breakpoints: [at(13)], scripts: document.scripts });
    ask("previewStep", { ticks: 10 });
    const paused = ask("debugInspect", {})!;
    expect(paused).toMatchObject({ tick: 6, line: 13, reason: "breakpoint" });
    const byStart = paused.threads.map((t) => [t.startedBy, t.state, t.parent === 0 ? "" : "spawned"]);
    expect(byStart).toEqual(
      expect.arrayContaining([
        ["on start", 'waiting for the floor of "gate" to stop', ""],
        ["spawn sleeper", "waiting 35 more ticks", "spawned"],
        ["on start", 'waiting for event "alarm"', ""],
        ["on every 5 ticks", "paused here", ""],
      ]),
    );
    expect(paused.threads).toHaveLength(4);
    const spawned = paused.threads.find((t) => t.startedBy === "spawn sleeper")!;
    const parent = paused.threads.find((t) => t.state.includes("gate"))!;
    expect(spawned.parent).toBe(parent.id);
  });
});
