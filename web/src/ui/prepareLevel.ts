// From untrusted input to something the core can load: validate, then pack.
// Runs on the main thread for JSON files and samples, and in the import worker
// for WAD maps; either way the same steps.

import { loadLevel, packLevel, validateLevel } from "../level/index";
import type { LevelDocument, Problem } from "../level/types";

export interface PreparedLevel {
  /** Present only when there are no errors. */
  document?: LevelDocument;
  problems: Problem[];
  /** The packed blob for the core, in its own ArrayBuffer so it can be transferred. */
  blob?: ArrayBuffer;
}

/** Packs an already validated level (e.g. one opened from a link); errors leave it unpacked. */
export function pack(result: { document?: LevelDocument; problems: Problem[] }): PreparedLevel {
  const { document, problems } = result;
  if (!document || problems.some((problem) => problem.severity === "error")) return { problems };
  const packed = packLevel(document);
  const ownsBuffer = packed.byteOffset === 0 && packed.byteLength === packed.buffer.byteLength && packed.buffer instanceof ArrayBuffer;
  const blob = ownsBuffer ? (packed.buffer as ArrayBuffer) : (packed.slice().buffer as ArrayBuffer);
  return { document, problems, blob };
}

/** Validates a parsed value (e.g. a document built by the importer or given to the test API). */
export function prepareLevel(input: unknown): PreparedLevel {
  return pack(validateLevel(input));
}

/** Parses and validates level JSON text (problems include "invalid-json"). */
export function prepareLevelText(text: string): PreparedLevel {
  return pack(loadLevel(text));
}
