// Messages between the script panel and the script worker (scriptWorker.ts),
// which runs the one compiler's front end (web/src/script/: lexer, parser,
// resolver; scriptCheck.ts) as the user types, off the page's thread. The page sends the level's scripts (the one being edited with
// its text as typed) and the level's names; the worker answers with the
// diagnostics. Only the newest request matters: the worker skips any request
// that a newer one has overtaken while it was busy.

import type { Diagnostic, LevelNames, ScriptSource } from "../script/index";

export interface ScriptCompileRequest {
  id: number;
  scripts: ScriptSource[];
  names: LevelNames;
}

export interface ScriptCompileResponse {
  id: number;
  diagnostics: Diagnostic[];
  /** Milliseconds the check took in the worker. */
  compileMs: number;
}
