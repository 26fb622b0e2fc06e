// Messages between the page and the WAD export worker (exportWorker.ts).

import type { ExportOptions, ExportReport, FitProblem } from "./export";

/**
 * Exports one document; answered by "wad" or "error". The document travels as JSON
 * text: copying a string is a flat copy, while structured-cloning MAP12's object
 * graph costs the page several times more than stringifying it.
 */
export interface ExportRequest {
  type: "export";
  documentJson: string;
  options: ExportOptions;
}

export type ExportResponse =
  /** The WAD's bytes (transferred) and what did not travel. */
  | { type: "wad"; buffer: ArrayBuffer; report: ExportReport }
  /** name "ExportError": the level does not fit; `problems` says what. */
  | { type: "error"; name: string; message: string; problems: FitProblem[] };
