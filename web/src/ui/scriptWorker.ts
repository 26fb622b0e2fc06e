// The script worker: checks the level's scripts as they are typed (the
// compiler's front end, scriptCheck.ts) and answers with the diagnostics (see
// scriptProtocol.ts).

import { checkScripts } from "./scriptCheck";
import type { ScriptCompileRequest, ScriptCompileResponse } from "./scriptProtocol";

let latest: ScriptCompileRequest | null = null;
let scheduled = false;

function compileLatest(): void {
  scheduled = false;
  const request = latest;
  latest = null;
  if (!request) return;
  const started = performance.now();
  const diagnostics = checkScripts(request.scripts, request.names);
  const response: ScriptCompileResponse = { id: request.id, diagnostics, compileMs: performance.now() - started };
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
