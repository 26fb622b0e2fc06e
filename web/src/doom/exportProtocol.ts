// Messages between the page and the WAD export worker (exportWorker.ts).

import type { LevelDocument } from "../level/types";
import type { ExportOptions, ExportReport, FitProblem } from "./export";

/** Exports one document; answered by "wad" or "error". */
export interface ExportRequest {
  type: "export";
  document: LevelDocument;
  options: ExportOptions;
}

export type ExportResponse =
  /** The WAD's bytes (transferred) and what did not travel. */
  | { type: "wad"; buffer: ArrayBuffer; report: ExportReport }
  /** name "ExportError": the level does not fit; `problems` says what. */
  | { type: "error"; name: string; message: string; problems: FitProblem[] };
