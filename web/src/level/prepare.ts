// From untrusted input to something the core can load: validate, then pack.
// Runs in workers only (the level check worker for files, samples, links and
// shared levels; the import worker for WAD maps), so the page never spends
// its thread on it.

import { packLevel } from "./pack";
import type { LevelDocument, Problem } from "./types";
import { validateGeometry, validateLevel, type ValidationResult } from "./validate";

/** A level ready for the core, or the problems that keep it out: `document` and `blob` only when there are no errors. */
export interface PreparedLevel {
  document?: LevelDocument;
  /** Everything the validator found, warnings included. */
  problems: Problem[];
  /** The document's geometric problems, as the editor's store keeps them (so it need not validate again). */
  geometry?: Problem[];
  /** The packed blob for the core. */
  blob?: ArrayBuffer;
}

/** Packs a validated level and lists its geometric problems for the editor's store; errors leave it unpacked. */
export function prepare(result: ValidationResult): PreparedLevel {
  const { document, problems, geometry } = result;
  if (!document || problems.some((problem) => problem.severity === "error")) return { problems };
  const packed = packLevel(document);
  const ownsBuffer = packed.byteOffset === 0 && packed.byteLength === packed.buffer.byteLength && packed.buffer instanceof ArrayBuffer;
  const blob = ownsBuffer ? (packed.buffer as ArrayBuffer) : (packed.slice().buffer as ArrayBuffer);
  return { document, problems, geometry: geometry ?? validateGeometry(document), blob };
}

/** Validates a parsed value (e.g. a document built by the importer) and packs it. */
export function prepareLevel(input: unknown): PreparedLevel {
  return prepare(validateLevel(input));
}
