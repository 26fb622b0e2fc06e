// What the debugger needs of a compiled program (docs/scripting.md "Debugging"):
// where a source line's breakpoint sits in the bytecode (the first instruction of
// each run of instructions on that line, as the core's line table says), and the
// expressions of conditional breakpoints and log points, evaluated over the
// values the core reports while paused (locals and globals as text and type).
// The core holds breakpoints as instruction indices and never sees these.

import type { Program } from "./bytecode";
import { lex, type Token } from "./lexer";

/** A breakpoint as the Scripts panel keeps it (Debug Adapter Protocol's SourceBreakpoint). */
export interface Breakpoint {
  /** The script's name. */
  file: string;
  /** 1-based source line. */
  line: number;
  /** Pause only when this expression is true (the thread's locals and the level globals in scope). */
  condition?: string;
  /** Pause from this hit on (1: every hit). */
  hitCount?: number;
  /** A log point: print this message (`{expr}` replaced by its value) and go on, never pause. */
  logMessage?: string;
}

/** The program's global instruction index of each function's first instruction (the section tiles them in order). */
export function codeStarts(program: Program): number[] {
  const starts: number[] = [];
  let at = 0;
  for (const f of program.functions) {
    starts.push(at);
    at += f.code.length;
  }
  return starts;
}

/** The instructions a breakpoint on `file:line` stops at: each one that starts a run of instructions on that line. */
export function breakpointInstructions(program: Program, file: string, line: number): number[] {
  const starts = codeStarts(program);
  const found: number[] = [];
  program.functions.forEach((f, index) => {
    if (f.fileText !== file) return;
    f.lines.forEach((l, pc) => {
      if (l === line && (pc === 0 || f.lines[pc - 1] !== line)) found.push(starts[index] + pc);
    });
  });
  return found;
}

/** The lines of `file` that have code (where a breakpoint can stop), in order. */
export function breakableLines(program: Program, file: string): number[] {
  const lines = new Set<number>();
  for (const f of program.functions) if (f.fileText === file) for (const l of f.lines) lines.add(l);
  return [...lines].sort((a, b) => a - b);
}

/** The function an instruction index belongs to, and its pc in it. */
export function functionAt(program: Program, instruction: number): { function: number; pc: number } | null {
  const starts = codeStarts(program);
  for (let i = program.functions.length - 1; i >= 0; i--) {
    if (instruction >= starts[i]) return instruction - starts[i] < program.functions[i].code.length ? { function: i, pc: instruction - starts[i] } : null;
  }
  return null;
}

/** A value the debugger evaluates with: as the core reported it (text and type, docs/scripting.md "Values"). */
export type DebugValue = number | boolean | string | null | { text: string };

/** Value types of the core (wwScriptType). */
const TYPE_NONE = 0;
const TYPE_BOOL = 1;
const TYPE_NUMBER = 2;
const TYPE_STRING = 3;

/** A core value record (type, text) as a value to compute with; lists and references stay text. */
export function debugValue(type: number, text: string): DebugValue {
  if (type === TYPE_NONE) return null;
  if (type === TYPE_BOOL) return text === "true";
  if (type === TYPE_NUMBER) return Number(text);
  if (type === TYPE_STRING) return text;
  return { text };
}

export function showValue(value: DebugValue): string {
  if (value === null) return "none";
  if (typeof value === "object") return value.text;
  return String(value);
}

/** An expression the debugger cannot evaluate (what is wrong, and at which column of it). */
export class DebugExpressionError extends Error {}

/**
 * Evaluates a condition or a `{...}` of a log message: numbers, strings,
 * true/false/none, names (locals, then globals), parentheses, not/and/or,
 * comparisons and arithmetic, with the language's meaning (docs/scripting.md).
 */
export function evaluate(expression: string, names: ReadonlyMap<string, DebugValue>): DebugValue {
  const tokens = lex(expression, "<condition>", []);
  let at = 0;
  const peek = (): Token => tokens[at];
  const fail = (message: string, t: Token = peek()): never => {
    throw new DebugExpressionError(`${message} at column ${t.span.start + 1} of \`${expression}\``);
  };
  const take = (text: string): boolean => {
    const t = peek();
    if ((t.kind === "punct" || t.kind === "keyword") && t.text === text) {
      at++;
      return true;
    }
    return false;
  };
  const truthy = (v: DebugValue) => v !== null && v !== false;
  const number = (v: DebugValue, t: Token): number => (typeof v === "number" ? v : fail(`${showValue(v)} is not a number`, t));
  const primary = (): DebugValue => {
    const t = peek();
    at++;
    if (t.kind === "number") return t.value ?? 0;
    if (t.kind === "string") return t.text;
    if (t.kind === "keyword" && (t.text === "true" || t.text === "false")) return t.text === "true";
    if (t.kind === "keyword" && t.text === "none") return null;
    if (t.kind === "ident") {
      if (!names.has(t.text)) fail(`\`${t.text}\` is not a local or global here`, t);
      return names.get(t.text)!;
    }
    if (t.kind === "punct" && t.text === "(") {
      const v = or();
      if (!take(")")) fail("expected `)`");
      return v;
    }
    return fail(t.kind === "eof" ? "expected a value at the end" : `unexpected \`${t.text}\``, t);
  };
  const unary = (): DebugValue => {
    if (take("not")) return !truthy(unary());
    const t = peek();
    if (take("-")) return -number(unary(), t);
    return primary();
  };
  const product = (): DebugValue => {
    let v = unary();
    for (;;) {
      const t = peek();
      if (take("*")) v = number(v, t) * number(unary(), t);
      else if (take("/")) v = number(v, t) / number(unary(), t);
      else if (take("%")) {
        const a = number(v, t);
        const b = number(unary(), t);
        v = a - Math.floor(a / b) * b;
      } else return v;
    }
  };
  const sum = (): DebugValue => {
    let v = product();
    for (;;) {
      const t = peek();
      if (take("+")) {
        const r = product();
        v = typeof v === "string" || typeof r === "string" ? showValue(v) + showValue(r) : number(v, t) + number(r, t);
      } else if (take("-")) v = number(v, t) - number(product(), t);
      else return v;
    }
  };
  const comparison = (): DebugValue => {
    const v = sum();
    const t = peek();
    for (const op of ["==", "!=", "<=", ">=", "<", ">"]) {
      if (!take(op)) continue;
      const r = sum();
      if (op === "==" || op === "!=") {
        const same = typeof v === "object" && v !== null && typeof r === "object" && r !== null ? v.text === r.text : v === r;
        return op === "==" ? same : !same;
      }
      if (typeof v === "string" && typeof r === "string") return op === "<" ? v < r : op === "<=" ? v <= r : op === ">" ? v > r : v >= r;
      const a = number(v, t);
      const b = number(r, t);
      return op === "<" ? a < b : op === "<=" ? a <= b : op === ">" ? a > b : a >= b;
    }
    return v;
  };
  const and = (): DebugValue => {
    let v = comparison();
    while (take("and")) {
      const r = comparison();
      v = truthy(v) ? r : v;
    }
    return v;
  };
  const or = (): DebugValue => {
    let v = and();
    while (take("or")) {
      const r = and();
      v = truthy(v) ? v : r;
    }
    return v;
  };
  const value = or();
  if (peek().kind !== "eof") fail(`unexpected \`${peek().text}\``);
  return value;
}

/** Whether a condition holds (the language's truth: none and false are false). */
export function conditionHolds(condition: string, names: ReadonlyMap<string, DebugValue>): boolean {
  const v = evaluate(condition, names);
  return v !== null && v !== false;
}

/** A log point's message with each `{expr}` replaced by its value (an error in one shows in its place). */
export function formatLogMessage(message: string, names: ReadonlyMap<string, DebugValue>): string {
  return message.replace(/\{([^{}]*)\}/g, (_, expression: string) => {
    try {
      return showValue(evaluate(expression, names));
    } catch (error) {
      return `<${(error as Error).message}>`;
    }
  });
}
