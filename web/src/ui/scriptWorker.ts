// The script worker: compiles the level's scripts as they are typed and
// answers with the diagnostics (see scriptProtocol.ts).

import { compileScripts } from "../script/index";
import type { ScriptCompileRequest, ScriptCompileResponse } from "./scriptProtocol";

let latest: ScriptCompileRequest | null = null;
let scheduled = false;

function compileLatest(): void {
  scheduled = false;
  const request = latest;
  latest = null;
  if (!request) return;
  const started = performance.now();
  const result = compileScripts(request.scripts, request.names);
  const response: ScriptCompileResponse = { id: request.id, diagnostics: result.diagnostics, compileMs: performance.now() - started };
  (self as unknown as Worker).postMessage(response);
}

self.onmessage = (event: MessageEvent<ScriptCompileRequest>) => {
  // Requests that arrived while a compile ran queue up as messages: only the last of them is compiled.
  latest = event.data;
  if (!scheduled) {
    scheduled = true;
    setTimeout(compileLatest, 0);
  }
};
