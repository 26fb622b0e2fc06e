// The level check worker: decodes, validates and packs documents that arrive
// from outside, off the page's thread (see checkProtocol.ts).

import { loadLevel } from "../level/index";
import { decodeFragment } from "../share/fragment";
import { checkLevel, parseLevelJson } from "../share/levelJson";
import type { CheckRequest, CheckResponse, CheckSource } from "./checkProtocol";
import { prepare } from "../level/prepare";

function post(response: CheckResponse, transfer: Transferable[] = []): void {
  (self as unknown as Worker).postMessage(response, transfer);
}

function check(id: number, source: CheckSource): void {
  const progress = (stage: string, fraction: number) => post({ id, type: "progress", stage, fraction });
  progress(source.kind === "fragment" ? "inflating the link" : "reading", 0.05);
  const parsed =
    source.kind === "file"
      ? loadLevel(new TextDecoder().decode(source.bytes))
      : source.kind === "fragment"
        ? decodeFragment(source.data)
        : source.kind === "json-bytes"
          ? parseLevelJson(new Uint8Array(source.bytes), source.what)
          : checkLevel(source.value);
  progress("checking the geometry", 0.6);
  const level = prepare(parsed);
  post({ id, type: "done", level }, level.blob ? [level.blob] : []);
}

self.onmessage = (event: MessageEvent<CheckRequest>) => {
  const { id, source } = event.data;
  try {
    check(id, source);
  } catch (error) {
    const err = error instanceof Error ? error : new Error(String(error));
    post({ id, type: "error", name: err.name, message: err.message });
  }
};
