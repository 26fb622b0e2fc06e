// The script debugger's engine side (docs/scripting.md "Debugging"), shaped like
// the Debug Adapter Protocol: the page's breakpoints (by script and line) become
// instruction indices in the core (wwWorld_SetScriptBreakpoints); when the core
// pauses a thread at one, this decides with the breakpoint's condition, hit count
// and log message whether the world stays paused (a log point prints and goes on),
// and describes what the page shows: the threads and why they wait, the call
// stack with lines, locals by name (the compiler's debug table) and the globals.
// Breakpoints live here and in the core's debugger state, never in the world's.

import type { CoreWorld, ScriptLogEntry, ScriptThreadRecord } from "../core/world";
import type { LevelDocument } from "../level/types";
import {
  breakpointInstructions,
  compileLevelScripts,
  conditionHolds,
  debugValue,
  formatLogMessage,
  functionAt,
  showValue,
  type Breakpoint,
  type DebugValue,
  type Program,
} from "../script/index";

/** A variable as the variables pane lists it. */
export interface DebugVariable {
  name: string;
  value: string;
}

export interface DebugThread {
  id: number;
  /** Why it is where it is: "paused here", "ready", "waiting 34 more ticks", "waiting for the floor of "gate" to stop", ... */
  state: string;
  /** The handler that started it (`on start`, `on enter sector "hall"`), or `spawn name`. */
  startedBy: string;
  /** The id of the thread that spawned it, 0 none. */
  parent: number;
  startTick: number;
  file: string;
  line: number;
}

export interface DebugFrame {
  function: string;
  file: string;
  line: number;
  locals: DebugVariable[];
}

/** What the page shows while the world is paused. */
export interface DebugInspection {
  tick: number;
  /** "breakpoint", "step", or "stepBack" (between two ticks after Step back: no thread is mid-line). */
  reason: "breakpoint" | "step" | "stepBack";
  /** The paused thread (0 after a step back) and where it is. */
  thread: number;
  file: string;
  line: number;
  threads: DebugThread[];
  /** The paused thread's call stack, top first. */
  stack: DebugFrame[];
  globals: DebugVariable[];
}

const SURFACES = ["floor", "ceiling"];

export class ScriptDebugger {
  private breakpoints: Breakpoint[] = [];
  private hits = new Map<Breakpoint, number>();
  private compiled: { scripts: unknown; sectors: unknown; program: Program | null } | null = null;
  /** Instruction -> the breakpoints on its line. */
  private byInstruction = new Map<number, Breakpoint[]>();
  private armedFor: { world: CoreWorld; program: Program | null; breakpoints: Breakpoint[] } | null = null;

  /** Replaces the breakpoints; hit counts start again. */
  setBreakpoints(breakpoints: readonly Breakpoint[]): void {
    this.breakpoints = breakpoints.map((b) => ({ ...b }));
    this.hits.clear();
    this.armedFor = null;
  }

  /** Identifies a breakpoint across sets (the page sends the whole list each time). */
  static key(b: Breakpoint): string {
    return JSON.stringify([b.file, b.line, b.condition ?? "", b.hitCount ?? 0, b.logMessage ?? null]);
  }

  breakpointKeys(): string[] {
    return this.breakpoints.map((b) => ScriptDebugger.key(b));
  }

  /** Whether the pause the world is in is one a breakpoint keeps (its condition true; not a log point), without counting a hit. */
  wouldPause(world: CoreWorld, document: LevelDocument): boolean {
    const pause = world.scriptPause();
    return (this.byInstruction.get(pause.instruction) ?? []).some((b) => {
      if (b.logMessage !== undefined) return false;
      try {
        return !b.condition?.trim() || conditionHolds(b.condition, this.scope(world, document, pause.thread));
      } catch {
        return true;
      }
    });
  }

  get active(): boolean {
    return this.breakpoints.length > 0;
  }

  /** The program of the document's scripts (compiled again only when they or the sectors change; null with errors). */
  program(document: LevelDocument): Program | null {
    const c = this.compiled;
    if (c && c.scripts === document.scripts && c.sectors === document.sectors) return c.program;
    const program = document.scripts.length ? compileLevelScripts(document).program : null;
    this.compiled = { scripts: document.scripts, sectors: document.sectors, program };
    return program;
  }

  /**
   * Puts the breakpoints into the world's core (again after the world or the
   * program changed; `only` arms just those). Returns the lines that have code,
   * per breakpoint (false: no instruction on that line).
   */
  arm(world: CoreWorld, document: LevelDocument, only?: (b: Breakpoint) => boolean): void {
    const program = this.program(document);
    const chosen = only ? this.breakpoints.filter(only) : this.breakpoints;
    const a = this.armedFor;
    if (!only && a && a.world === world && a.program === program && a.breakpoints === this.breakpoints) return;
    this.byInstruction.clear();
    if (program) {
      for (const b of chosen) {
        for (const at of breakpointInstructions(program, b.file, b.line)) this.byInstruction.set(at, [...(this.byInstruction.get(at) ?? []), b]);
      }
    }
    world.setScriptBreakpoints([...this.byInstruction.keys()]);
    this.armedFor = only ? null : { world, program, breakpoints: this.breakpoints };
  }

  /** Takes the breakpoints out of the world (a scrub replays ticks without them). */
  disarm(world: CoreWorld): void {
    world.setScriptBreakpoints([]);
    this.armedFor = null;
  }

  /**
   * After a step or a resume: while the world is paused at a breakpoint whose
   * condition is false, whose hit count is not reached, or that is a log point
   * (its message goes to `log`), it goes on. True when it stays paused.
   * `drain` gives the scripts' output so far (it goes before a log point's line).
   */
  settle(world: CoreWorld, document: LevelDocument, tick: number, log: ScriptLogEntry[], drain: () => ScriptLogEntry[]): boolean {
    for (;;) {
      const pause = world.scriptPause();
      if (pause.reason === "none") return false;
      if (pause.reason === "step") return true;
      let stay = false;
      for (const b of this.byInstruction.get(pause.instruction) ?? []) {
        if (this.decide(b, world, document, pause.thread, tick, log, drain)) stay = true;
      }
      if (stay) return true;
      if (!world.resumeScripts("continue")) return false;
    }
  }

  private decide(
    b: Breakpoint,
    world: CoreWorld,
    document: LevelDocument,
    thread: number,
    tick: number,
    log: ScriptLogEntry[],
    drain: () => ScriptLogEntry[],
  ): boolean {
    const names = () => this.scope(world, document, thread);
    if (b.condition?.trim()) {
      try {
        if (!conditionHolds(b.condition, names())) return false;
      } catch (error) {
        // A condition that cannot be evaluated pauses, saying why (the user fixes it).
        log.push(...drain(), { tick, kind: "error", line: b.line, text: `breakpoint ${b.file}:${b.line}: the condition ${(error as Error).message}` });
        return true;
      }
    }
    const hits = (this.hits.get(b) ?? 0) + 1;
    this.hits.set(b, hits);
    if (b.hitCount && hits < b.hitCount) return false;
    if (b.logMessage !== undefined) {
      log.push(...drain(), { tick, kind: "log", line: b.line, text: formatLogMessage(b.logMessage, names()) });
      return false;
    }
    return true;
  }

  /** The names a condition sees: the top frame's locals over the level globals. */
  private scope(world: CoreWorld, document: LevelDocument, thread: number): Map<string, DebugValue> {
    const program = this.program(document);
    const names = new Map<string, DebugValue>();
    if (!program) return names;
    world.scriptValues(0, "globals").forEach((v, i) => names.set(program.globalNames[i] ?? `global${i}`, debugValue(v.type, v.text)));
    const top = world.scriptFrames(thread)[0];
    if (top) {
      const f = program.functions[top.function];
      world.scriptValues(thread, 0).forEach((v, i) => {
        const name = f?.localNames[i];
        if (name) names.set(name, debugValue(v.type, v.text));
      });
    }
    return names;
  }

  /** What the page shows now (the world paused mid-tick, or between ticks after a step back). */
  inspect(world: CoreWorld, document: LevelDocument, tick: number, stepBack = false): DebugInspection {
    const program = this.program(document);
    const pause = world.scriptPause();
    const fn = (index: number) => program?.functions[index];
    const threads = world.scriptThreads().map((t) => this.describeThread(world, t, program, document, tick, pause.reason !== "none" && t.id === pause.thread));
    const stack: DebugFrame[] = [];
    if (pause.reason !== "none") {
      world.scriptFrames(pause.thread).forEach((frame, k) => {
        const f = fn(frame.function);
        const values = world.scriptValues(pause.thread, k);
        const locals = values.flatMap((v, i) => (f?.localNames[i] ? [{ name: f.localNames[i], value: showValue(debugValue(v.type, v.text)) }] : []));
        stack.push({ function: f?.nameText ?? `function ${frame.function}`, file: f?.fileText ?? "", line: frame.line, locals });
      });
    }
    const globals = world
      .scriptValues(0, "globals")
      .map((v, i) => ({ name: program?.globalNames[i] ?? `global ${i}`, value: showValue(debugValue(v.type, v.text)) }));
    const at = program && pause.reason !== "none" ? functionAt(program, pause.instruction) : null;
    return {
      tick,
      reason: stepBack || pause.reason === "none" ? "stepBack" : pause.reason,
      thread: pause.reason !== "none" ? pause.thread : 0,
      file: at ? (fn(at.function)?.fileText ?? "") : "",
      line: pause.reason !== "none" ? pause.line : 0,
      threads,
      stack,
      globals,
    };
  }

  private describeThread(
    world: CoreWorld,
    t: ScriptThreadRecord,
    program: Program | null,
    document: LevelDocument,
    tick: number,
    paused: boolean,
  ): DebugThread {
    const text = (constant: number | undefined) => {
      const c = constant === undefined ? undefined : program?.constants[constant];
      return typeof c === "string" ? c : "";
    };
    const sectorName = (index: number) => {
      const name = document.sectors[index]?.name;
      return name ? `"${name}"` : `sector ${index}`;
    };
    let state: string;
    switch (t.state) {
      case 2: {
        const left = t.waitArg - tick;
        state = `waiting ${left} more tick${left === 1 ? "" : "s"}`;
        break;
      }
      case 3:
        state = `waiting for event "${text(program?.events[t.waitArg])}"`;
        break;
      case 4:
        state = `waiting for the ${SURFACES[t.waitArg & 1]} of ${sectorName(t.waitArg >>> 1)} to stop`;
        break;
      case 5:
        state = `waiting for unit ${(t.waitArg & 0xffff) - 1} to arrive`;
        break;
      default:
        state = paused ? "paused here" : "ready to run this tick";
    }
    const handler = t.handler >= 0 ? program?.handlers[t.handler] : undefined;
    const bottom = world.scriptFrames(t.id).at(-1)?.function ?? t.function;
    const startedBy = handler ? text(handler.description) : `spawn ${program?.functions[bottom]?.nameText ?? "?"}`;
    return { id: t.id, state, startedBy, parent: t.parent, startTick: t.startTick, file: program?.functions[t.function]?.fileText ?? "", line: t.line };
  }
}
