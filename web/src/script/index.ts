// The script compiler (docs/scripting.md): one compiler for the editor's worker,
// the CLI and the tests. Source text in; diagnostics and, when there is no
// error, the bytecode section of the compiled level blob out. It never throws.

import type { LevelDocument } from "../level";
import { encodeProgram, type Program } from "./bytecode";
import { generate } from "./codegen";
import type { Diagnostic } from "./diagnostics";
import { renderDiagnostics } from "./diagnostics";
import { levelNames, NO_LEVEL, type LevelNames } from "./levelNames";
import { parse } from "./parser";
import { resolve } from "./resolve";

export type { Diagnostic, Label, Span } from "./diagnostics";
export { renderDiagnostic, renderDiagnostics, lineColumn } from "./diagnostics";
export { explain, ERROR_CODES, type ErrorCode } from "./codes";
export { levelNames, sectorNames, NO_LEVEL, type LevelNames, type EdgeSegment } from "./levelNames";
export type { Program } from "./bytecode";
export { SCRIPT_LIMITS } from "./opcodes.generated";

/** One script of a level document: `{ name, source }` in its `scripts`. */
export interface ScriptSource {
  name: string;
  source: string;
}

export interface CompileResult {
  /** Errors and warnings, in source order per script. */
  diagnostics: Diagnostic[];
  /** The program, or null when there is an error. */
  program: Program | null;
  /** The script section's bytes, or null when there is an error or no script. */
  bytes: Uint8Array | null;
  /** The sources by script name, for rendering the diagnostics. */
  sources: Map<string, string>;
}

/** The world's tick rate: `2s` in a timer handler is 120 ticks. */
export const TICKS_PER_SECOND = 60;

export function compileScripts(scripts: readonly ScriptSource[], level: LevelNames = NO_LEVEL): CompileResult {
  const diagnostics: Diagnostic[] = [];
  const sources = new Map<string, string>();
  const parsed = scripts.map((s) => {
    sources.set(s.name, s.source);
    const local: Diagnostic[] = [];
    const script = parse(s.source, s.name, local);
    diagnostics.push(...local);
    return script;
  });
  const resolution = resolve(parsed, level, diagnostics);
  const order = new Map(scripts.map((s, i) => [s.name, i]));
  diagnostics.sort((a, b) => (order.get(a.file) ?? 0) - (order.get(b.file) ?? 0) || a.span.start - b.span.start);
  if (diagnostics.some((d) => d.severity === "error")) return { diagnostics, program: null, bytes: null, sources };
  const program = generate(resolution, sources, TICKS_PER_SECOND);
  const bytes = scripts.length ? encodeProgram(program) : null;
  return { diagnostics, program, bytes, sources };
}

/** The `scripts` of a level document, checked against its sectors, edges, tags and units. */
export function compileLevelScripts(
  doc: Pick<LevelDocument, "scripts" | "sectors" | "things" | "edges" | "vertices"> & Partial<Pick<LevelDocument, "moves">>,
): CompileResult {
  return compileScripts(doc.scripts as ScriptSource[], levelNames(doc));
}

/** The text `wrightwood check` prints for a compile. */
export function renderCompile(result: CompileResult): string {
  return renderDiagnostics(result.diagnostics, result.sources);
}
export {
  breakpointInstructions,
  breakableLines,
  functionAt,
  codeStarts,
  debugValue,
  showValue,
  evaluate,
  conditionHolds,
  formatLogMessage,
  DebugExpressionError,
  type Breakpoint,
  type DebugValue,
} from "./debugInfo";
