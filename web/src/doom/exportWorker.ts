// The WAD export worker: builds the WAD (nodes in its own core instance) off the
// main thread, so exporting a large map never stalls the page. It holds no world:
// one document in, one WAD out.

import wasmUrl from "../../../core-wasm/build/core.wasm?url";
import { Core } from "../core/core";
import { exportWad, ExportError } from "./export";
import type { ExportRequest, ExportResponse } from "./exportProtocol";

let corePromise: Promise<Core> | undefined;

function post(response: ExportResponse, transfer: Transferable[] = []): void {
  (self as unknown as Worker).postMessage(response, transfer);
}

function ensureCore(): Promise<Core> {
  corePromise ??= (async () => {
    const response = await fetch(wasmUrl);
    if (!response.ok) throw new Error(`could not fetch the core (${wasmUrl}): HTTP ${response.status}`);
    return Core.create(await WebAssembly.compileStreaming(response));
  })();
  corePromise.catch(() => (corePromise = undefined));
  return corePromise;
}

self.onmessage = async (event: MessageEvent<ExportRequest>) => {
  const { document, options } = event.data;
  try {
    const core = options.format === "udmf" ? undefined : await ensureCore();
    const { bytes, report } = exportWad(document, core, options);
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    post({ type: "wad", buffer, report }, [buffer]);
  } catch (error) {
    const err = error instanceof Error ? error : new Error(String(error));
    post({ type: "error", name: err.name, message: err.message, problems: error instanceof ExportError ? error.problems : [] });
  }
};
