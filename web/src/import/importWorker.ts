// The WAD import worker: reads a WAD off the main thread, lists its maps, and
// imports, validates and packs the chosen one, reporting progress.

import { importMap, listMaps, type MapEntry } from "./index";
import { specialsSummary } from "./specials";
import type { ImportRequest, ImportResponse, MapSummary } from "./importProtocol";
import { prepareLevel } from "../level/prepare";

/** Bytes per record in the SECTORS lump of the Doom and Hexen binary formats. */
const BINARY_SECTOR_SIZE = 26;

let wadBytes: Uint8Array | undefined;
let wadName = "";

function post(response: ImportResponse, transfer: Transferable[] = []): void {
  (self as unknown as Worker).postMessage(response, transfer);
}

function summarise(map: MapEntry): MapSummary {
  // Binary maps: the SECTORS lump size gives the count for free. UDMF would need parsing.
  const lump = map.format === "udmf" ? undefined : map.lumps.get("SECTORS");
  return {
    name: map.name,
    title: map.title,
    format: map.format,
    sectors: lump ? Math.floor(lump.size / BINARY_SECTOR_SIZE) : undefined,
  };
}

function fail(error: unknown): void {
  const err = error instanceof Error ? error : new Error(String(error));
  post({ type: "error", name: err.name, message: err.message });
}

function open(buffer: ArrayBuffer, fileName: string): void {
  wadBytes = new Uint8Array(buffer);
  wadName = fileName;
  const maps = listMaps(wadBytes).map(summarise);
  post({ type: "maps", maps });
}

function importChosen(map: string): void {
  if (!wadBytes) throw new Error("no WAD is open in the import worker");
  let lastPost = 0;
  const onProgress = (fraction: number) => {
    const now = performance.now();
    if (now - lastPost < 30) return;
    lastPost = now;
    post({ type: "progress", fraction: 0.8 * Math.min(1, Math.max(0, fraction)), stage: `importing ${map}` });
  };
  post({ type: "progress", fraction: 0, stage: `importing ${map}` });
  const result = importMap(wadBytes, map, onProgress);
  const document = result.document;
  document.source = `${wadName} ${document.source}`;
  post({ type: "progress", fraction: 0.85, stage: "validating" });
  const prepared = prepareLevel(document);
  const warnings = result.warnings.map((w) => ({ message: w.message, severity: w.severity }));
  const specials = specialsSummary(result.document.name, result.specials);
  if (specials) warnings.push({ message: specials, severity: "info" });
  post(
    {
      type: "document",
      map,
      document: prepared.document,
      problems: prepared.problems,
      geometry: prepared.geometry,
      blob: prepared.blob,
      warnings,
      sectorCount: document.sectors.length,
    },
    prepared.blob ? [prepared.blob] : [],
  );
}

self.onmessage = (event: MessageEvent<ImportRequest>) => {
  const request = event.data;
  try {
    if (request.type === "open") open(request.buffer, request.fileName);
    else importChosen(request.map);
  } catch (error) {
    fail(error);
  }
};
