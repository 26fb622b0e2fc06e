// Turning a parsed Doom map (any of the three formats) into a level document.
// Indices are kept: document vertex i is WAD vertex i, document sector i is
// SECTORS record i. Geometric damage is repaired and reported, never thrown.

import { LEVEL_FORMAT, LEVEL_VERSION, MAX_COORDINATE, type Edge, type LevelDocument, type Sector, type Side, type Thing } from "../level/types";
import { buildSectorPolygons, type HalfEdges, type LoopEvent } from "./loops";
import { mapTitles } from "./mapTitles";
import { translateSpecials, type SpecialsReport } from "./specials";
import { parseUdmfMap } from "./udmf";
import {
  WadError,
  findMaps,
  parseBinaryMap,
  readWad,
  type ImportWarning,
  type ImportWarningCode,
  type MapEntry,
  type MapFormat,
  type RawMap,
  type RawSidedef,
  type RecordKind,
} from "./wad";

export interface ImportResult {
  document: LevelDocument;
  warnings: ImportWarning[];
  /** The Doom door and lift specials translated into the "doom-specials" script, and those left (specials.ts). */
  specials: SpecialsReport;
}

export interface MapImport {
  name: string;
  format: MapFormat;
  /** Set when the map was imported. */
  result?: ImportResult;
  /** Set when the map could not be imported at all. */
  error?: WadError;
}

/** The maps in a WAD, in directory order, with their titles. Throws WadError if the header or directory is unreadable. */
export function listMaps(bytes: Uint8Array): MapEntry[] {
  const wad = readWad(bytes);
  const titles = mapTitles(bytes, wad);
  return findMaps(wad).map((map) => (titles.has(map.name) ? { ...map, title: titles.get(map.name) } : map));
}

/** Imports one map by its marker name (case-insensitive). Throws WadError if the map cannot be read. */
export function importMap(bytes: Uint8Array, mapName: string, onProgress?: (fraction: number) => void): ImportResult {
  const maps = listMaps(bytes);
  const wanted = mapName.toUpperCase();
  const map = maps.find((m) => m.name === wanted);
  if (!map) {
    const names = maps.map((m) => m.name).join(", ") || "none";
    throw new WadError(`map ${mapName} is not in this WAD; its maps are: ${names}.`, mapName);
  }
  return importEntry(bytes, map, onProgress);
}

/** Imports every map; a map that cannot be read is reported in its `error` instead of stopping the rest. */
export function importAllMaps(bytes: Uint8Array): MapImport[] {
  return listMaps(bytes).map((map) => {
    try {
      return { name: map.name, format: map.format, result: importEntry(bytes, map) };
    } catch (error) {
      if (error instanceof WadError) return { name: map.name, format: map.format, error };
      throw error;
    }
  });
}

function importEntry(bytes: Uint8Array, map: MapEntry, onProgress?: (fraction: number) => void): ImportResult {
  onProgress?.(0);
  const raw = map.format === "udmf" ? parseUdmfMap(bytes, map) : parseBinaryMap(bytes, map);
  onProgress?.(0.3);
  const result = buildDocument(raw, onProgress);
  // Where it came from; the importers that know the file name put it first ("freedoom2.wad MAP01").
  result.document.source = map.name;
  onProgress?.(1);
  return result;
}

/** Position key for merging vertices; exact for |coordinate| < 2^25. */
function positionKey(x: number, y: number): number {
  return (x + 0x2000000) * 0x4000000 + (y + 0x2000000);
}

function sideOf(raw: RawSidedef): Side {
  const side: Side = {};
  if (raw.upper !== "-" && raw.upper !== "") side.upper = raw.upper;
  if (raw.middle !== "-" && raw.middle !== "") side.middle = raw.middle;
  if (raw.lower !== "-" && raw.lower !== "") side.lower = raw.lower;
  if (raw.offsetX !== 0) side.offsetX = raw.offsetX;
  if (raw.offsetY !== 0) side.offsetY = raw.offsetY;
  return side;
}

/** Doom thing types: 1 is the (single) player start; everything else keeps its number. */
export function thingTypeName(doomType: number): string {
  return doomType === 1 ? "player-start" : `doom:${doomType}`;
}

export function buildDocument(raw: RawMap, onProgress?: (fraction: number) => void): ImportResult {
  const warnings: ImportWarning[] = raw.warnings.slice();
  const mapName = raw.name;
  const { vertexX, vertexY, linedefs, sidedefs } = raw;
  const vertexCount = vertexX.length;
  const sectorCount = raw.sectors.length;

  const warn = (code: ImportWarningCode, kind: RecordKind, index: number, message: string, severity: "warning" | "info" = "warning", vertex?: number): void => {
    const place = raw.place(kind, index);
    const where =
      place.line !== undefined
        ? `${place.lump} (map ${mapName}) ${kind} ${index}, line ${place.line}`
        : `${place.lump} (map ${mapName}) record ${index} at byte offset ${place.offset}`;
    const warning: ImportWarning = { code, severity, message: `${where}: ${message}`, lump: place.lump, index };
    if (place.offset !== undefined) warning.offset = place.offset;
    if (place.line !== undefined) warning.line = place.line;
    if (vertex !== undefined && vertex >= 0 && vertex < vertexCount) warning.at = { x: vertexX[vertex], y: vertexY[vertex] };
    warnings.push(warning);
  };

  // Vertices: kept as they are. Vertices sharing a position are merged for the topology
  // (edges and loops use the first one), so loops close where the lines meet.
  const canonical = new Int32Array(vertexCount);
  const byPosition = new Map<number, number>();
  let outOfRange = -1;
  for (let i = 0; i < vertexCount; i++) {
    const vx = vertexX[i],
      vy = vertexY[i];
    if (outOfRange < 0 && (Math.abs(vx) > MAX_COORDINATE || Math.abs(vy) > MAX_COORDINATE)) outOfRange = i;
    const key = positionKey(vx, vy);
    const first = byPosition.get(key);
    if (first === undefined) {
      byPosition.set(key, i);
      canonical[i] = i;
    } else {
      canonical[i] = first;
    }
  }
  if (outOfRange >= 0) {
    warn(
      "coordinate-out-of-range",
      "vertex",
      outOfRange,
      `vertex at (${vertexX[outOfRange]}, ${vertexY[outOfRange]}) is beyond ±${MAX_COORDINATE} map units; ` + `the level will not validate until it is moved.`,
    );
  }

  // Edges and half-edges from linedefs.
  const edges: Edge[] = [];
  const heFrom = new Int32Array(linedefs.length * 2);
  const heTo = new Int32Array(linedefs.length * 2);
  const heLine = new Int32Array(linedefs.length * 2);
  const heSector = new Int32Array(linedefs.length * 2);
  const heFront = new Uint8Array(linedefs.length * 2);
  let heCount = 0;
  const sectorHasSides = new Uint8Array(sectorCount);
  const edgeByPair = new Map<number, number>();
  // The edge record each linedef became (-1: skipped, or a duplicate kept as an earlier one).
  const edgeOfLine = new Int32Array(linedefs.length).fill(-1);
  const mergedVertices = new Set<number>();
  let usableLines = 0;

  const sideSector = (lineIndex: number, sideIndex: number, which: "front" | "back"): number => {
    if (sideIndex < 0) return -1;
    if (sideIndex >= sidedefs.length) {
      warn("bad-sidedef-index", "linedef", lineIndex, `${which} sidedef ${sideIndex} does not exist (SIDEDEFS has ${sidedefs.length}); that side is left out.`);
      return -2;
    }
    const sectorIndex = sidedefs[sideIndex].sector;
    if (sectorIndex < 0 || sectorIndex >= sectorCount) {
      warn(
        "bad-sector-index",
        "sidedef",
        sideIndex,
        `sector ${sectorIndex} does not exist (SECTORS has ${sectorCount}); the ${which} side of linedef ` +
          `${lineIndex} keeps its textures but bounds no sector.`,
      );
      return -1;
    }
    sectorHasSides[sectorIndex] = 1;
    return sectorIndex;
  };

  for (let i = 0; i < linedefs.length; i++) {
    const ld = linedefs[i];
    if (ld.v1 < 0 || ld.v1 >= vertexCount || ld.v2 < 0 || ld.v2 >= vertexCount) {
      warn(
        "bad-vertex-index",
        "linedef",
        i,
        `vertex ${ld.v1 < 0 || ld.v1 >= vertexCount ? ld.v1 : ld.v2} does not exist ` + `(VERTEXES has ${vertexCount}); the linedef is skipped.`,
      );
      continue;
    }
    const a = canonical[ld.v1],
      b = canonical[ld.v2];
    if (a === b) {
      warn("zero-length-linedef", "linedef", i, `linedef from vertex ${ld.v1} to vertex ${ld.v2} has zero length; it is skipped.`, "warning", ld.v1);
      continue;
    }
    usableLines++;
    if (a !== ld.v1) mergedVertices.add(ld.v1);
    if (b !== ld.v2) mergedVertices.add(ld.v2);

    const frontSector = sideSector(i, ld.front, "front");
    const backSector = sideSector(i, ld.back, "back");
    if (ld.front === -1) {
      warn("no-front-sidedef", "linedef", i, `linedef has no front sidedef.`, "warning", ld.v1);
    }
    if (frontSector >= 0) {
      heFrom[heCount] = b;
      heTo[heCount] = a;
      heLine[heCount] = i;
      heSector[heCount] = frontSector;
      heFront[heCount] = 1;
      heCount++;
    }
    if (backSector >= 0) {
      heFrom[heCount] = a;
      heTo[heCount] = b;
      heLine[heCount] = i;
      heSector[heCount] = backSector;
      heCount++;
    }

    const pairKey = a < b ? a * vertexCount + b : b * vertexCount + a;
    const existing = edgeByPair.get(pairKey);
    if (existing !== undefined) {
      warn(
        "duplicate-linedef",
        "linedef",
        i,
        `linedef joins the same vertices as linedef ${existing}; its sides still bound their sectors, ` + `but only linedef ${existing}'s properties are kept.`,
        "warning",
        ld.v1,
      );
      continue;
    }
    edgeByPair.set(pairKey, i);
    const edge: Edge = { a, b, flags: ld.flags, special: ld.special, tag: ld.tag };
    if (frontSector !== -2 && ld.front >= 0) edge.front = sideOf(sidedefs[ld.front]);
    if (backSector !== -2 && ld.back >= 0) edge.back = sideOf(sidedefs[ld.back]);
    if (ld.args) edge.args = ld.args;
    edgeOfLine[i] = edges.length;
    edges.push(edge);
  }
  if (linedefs.length > 0 && usableLines === 0) {
    const place = raw.place("linedef", 0);
    throw new WadError(
      `lump ${place.lump} (map ${mapName}) at byte offset ${place.offset}: none of its ${linedefs.length} ` +
        `linedefs is usable (bad vertex indices or zero length), so the map has no geometry.`,
      place.lump,
      place.offset,
    );
  }
  if (mergedVertices.size > 0) {
    const first = mergedVertices.values().next().value as number;
    warn(
      "merged-duplicate-vertex",
      "vertex",
      first,
      `${mergedVertices.size} vertex(es) used by linedefs lie exactly on an earlier vertex ` +
        `(vertex ${first} on vertex ${canonical[first]}); edges and loops use the earlier vertex.`,
      "info",
      first,
    );
  }
  onProgress?.(0.5);

  // Sector loops.
  const halfEdges: HalfEdges = {
    from: heFrom.subarray(0, heCount),
    to: heTo.subarray(0, heCount),
    line: heLine.subarray(0, heCount),
    sector: heSector.subarray(0, heCount),
    front: heFront.subarray(0, heCount),
    count: heCount,
  };
  const report = (event: LoopEvent): void => {
    switch (event.kind) {
      case "duplicate-half-edge":
        warn(
          "duplicate-half-edge",
          "linedef",
          event.line,
          `sector ${event.sector} is bounded twice in the same direction by this linedef and linedef ` +
            `${event.firstLine} (vertices ${event.from} → ${event.to}); the second is left out of its loop.`,
          "warning",
          event.from,
        );
        break;
      case "self-referencing-linedef":
        warn(
          "self-referencing-linedef",
          "linedef",
          event.line,
          `both sides are in sector ${event.sector} (a self-referencing line); it is not part of the sector's loops.`,
          "info",
          linedefs[event.line].v1,
        );
        break;
      case "cancelled-overlapping-linedefs":
        warn(
          "cancelled-overlapping-linedefs",
          "linedef",
          event.line,
          `this linedef and linedef ${event.otherLine} overlap with sector ${event.sector} on both sides; ` + `both are left out of the sector's loops.`,
          "info",
          linedefs[event.line].v1,
        );
        break;
      case "self-referencing-sector":
        warn(
          "self-referencing-sector",
          "linedef",
          event.line,
          event.rebuilt
            ? `every line of sector ${event.sector} has the sector on both sides (a self-referencing sector); ` +
                `its shape was rebuilt from the lines' front sides.`
            : `every line of sector ${event.sector} has the sector on both sides and they enclose no area; ` + `the sector is kept with no polygons.`,
          event.rebuilt ? "info" : "warning",
          linedefs[event.line].v1,
        );
        break;
      case "cut-self-referencing-sector":
        warn(
          "self-referencing-sector",
          "sector",
          event.sector,
          `self-referencing sector ${event.sector} lies inside sector ${event.into}; it was cut out of ` +
            `sector ${event.into} as a hole so the two do not overlap.`,
          "info",
        );
        break;
      case "unclosed-loop":
        warn(
          "unclosed-loop",
          "linedef",
          event.lastLine,
          `the boundary of sector ${event.sector} is not closed: it runs from vertex ${event.first} ` +
            `(linedef ${event.firstLine}) to vertex ${event.last} (linedef ${event.lastLine}); ` +
            `it was closed with an implicit edge from vertex ${event.last} to vertex ${event.first}.`,
          "warning",
          event.last,
        );
        break;
      case "degenerate-loop":
        warn(
          "degenerate-loop",
          "linedef",
          event.line,
          `a boundary piece of sector ${event.sector} through vertices ${event.vertices.join(", ")} ` + `encloses no area; it is dropped.`,
          "warning",
          event.vertices[0],
        );
        break;
      case "hole-without-outer":
        warn(
          "hole-without-outer",
          "linedef",
          event.line,
          `sector ${event.sector} has a clockwise (hole) loop through vertices ` +
            `${event.vertices.slice(0, 8).join(", ")}${event.vertices.length > 8 ? ", ..." : ""} that no outer ` +
            `loop of the sector contains; the hole is dropped.`,
          "warning",
          event.vertices[0],
        );
        break;
    }
  };
  const polygons = buildSectorPolygons(halfEdges, sectorCount, vertexX, vertexY, report);
  onProgress?.(0.9);

  const sectors: Sector[] = new Array(sectorCount);
  for (let s = 0; s < sectorCount; s++) {
    const rs = raw.sectors[s];
    const light = Math.min(255, Math.max(0, rs.light));
    if (light !== rs.light) {
      warn("light-out-of-range", "sector", s, `light level ${rs.light} is outside 0..255; it was set to ${light}.`);
    }
    const sector: Sector = {
      polygons: polygons[s],
      floor: rs.floor,
      ceiling: rs.ceiling,
      light,
      floorMaterial: rs.floorFlat,
      ceilingMaterial: rs.ceilingFlat,
    };
    if (rs.tag !== 0) sector.tag = rs.tag;
    if (rs.special !== 0) sector.special = rs.special;
    sectors[s] = sector;
    if (!sectorHasSides[s]) {
      warn("sector-without-sides", "sector", s, `no sidedef refers to sector ${s}; it is kept with no polygons so sector numbers stay the same.`);
    }
  }

  const things: Thing[] = raw.things.map((t) => ({
    x: t.x,
    y: t.y,
    angle: t.angle,
    type: thingTypeName(t.type),
    flags: t.flags,
  }));

  const vertices = new Array(vertexCount);
  for (let i = 0; i < vertexCount; i++) vertices[i] = { x: vertexX[i], y: vertexY[i] };

  const specials = translateSpecials(raw, edgeOfLine);

  const document: LevelDocument = {
    format: LEVEL_FORMAT,
    version: LEVEL_VERSION,
    name: mapName,
    vertices,
    edges,
    sectors,
    things,
    scripts: specials.script ? [specials.script] : [],
    moves: [],
  };
  return { document, warnings, specials: specials.report };
}
