// Messages between the UI and the WAD import worker (importWorker.ts).

import type { LevelDocument, Problem } from "../level/types";

export interface MapSummary {
  name: string;
  /** The map's title in the WAD (e.g. "MAP12: Railroads"), when it has one. */
  title?: string;
  format?: string;
  /** Number of sectors, when it can be read cheaply from the directory. */
  sectors?: number;
}

export type ImportRequest =
  /** Opens a WAD; the buffer is transferred. Answered by "maps" or "error". */
  | { type: "open"; buffer: ArrayBuffer; fileName: string }
  /** Imports one map of the opened WAD. Answered by "progress"* then "document" or "error". */
  | { type: "import"; map: string };

export type ImportResponse =
  | { type: "maps"; maps: MapSummary[] }
  | { type: "progress"; fraction: number; stage: string }
  | {
      type: "document";
      map: string;
      /** Present when the imported document passed validation. */
      document?: LevelDocument;
      problems: Problem[];
      /** The document's geometric problems (see PreparedLevel in level/prepare.ts). */
      geometry?: Problem[];
      blob?: ArrayBuffer;
      warnings: { message: string; severity?: string }[];
      sectorCount: number;
    }
  | { type: "error"; name: string; message: string };
