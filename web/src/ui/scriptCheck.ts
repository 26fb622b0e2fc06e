// The diagnostics of a compile without its code generation: what the script
// worker runs on each keystroke. Every diagnostic comes from the lexer, the
// parser and the resolver (code generation reports nothing), and code
// generation with the encoding is most of a compile's time, so the panel runs
// the front end only. scriptCheck.test.ts holds the result equal to
// compileScripts' diagnostics, so the two cannot drift apart.

import type { Diagnostic, LevelNames, ScriptSource } from "../script/index";
import { parse } from "../script/parser";
import { resolve } from "../script/resolve";

/** The diagnostics compileScripts(scripts, level) gives, in its order (per script in the level's order, then by offset). */
export function checkScripts(scripts: readonly ScriptSource[], level: LevelNames): Diagnostic[] {
  const diagnostics: Diagnostic[] = [];
  const parsed = scripts.map((s) => parse(s.source, s.name, diagnostics));
  resolve(parsed, level, diagnostics);
  const order = new Map(scripts.map((s, i) => [s.name, i]));
  return diagnostics.sort((a, b) => (order.get(a.file) ?? 0) - (order.get(b.file) ?? 0) || a.span.start - b.span.start);
}
