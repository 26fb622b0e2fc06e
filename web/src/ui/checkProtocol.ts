// Messages between the page and the level check worker (checkWorker.ts):
// every document that arrives from outside (a file, a sample, a link, a shared
// level, the last session) is decoded, validated and packed there, so the page
// never blocks on a document however costly it is to check.

import type { PreparedLevel } from "../level/prepare";

/** What to check. Buffers are transferred. */
export type CheckSource =
  /** A level file's bytes (a dropped or opened .json, a sample): decoded as UTF-8, then parsed. */
  | { kind: "file"; bytes: ArrayBuffer }
  /** The data of a "#z=" link (the text after "z="). */
  | { kind: "fragment"; data: string }
  /** UTF-8 JSON that must be text and JSON (a private level's plaintext); `what` names it in errors. */
  | { kind: "json-bytes"; bytes: ArrayBuffer; what: string }
  /** Parsed JSON (a public shared level, the autosaved document, a document given to the test API). */
  | { kind: "value"; value: unknown };

export interface CheckRequest {
  id: number;
  source: CheckSource;
}

export type CheckResponse =
  | { id: number; type: "progress"; fraction: number; stage: string }
  | { id: number; type: "done"; level: PreparedLevel }
  /** `name` is the error's type: "ShareError" for a link that is not a level at all. */
  | { id: number; type: "error"; name: string; message: string };
