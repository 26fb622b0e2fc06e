// Reading WAD files: header, directory, map markers, and the binary map lumps of
// the vanilla Doom and Hexen formats. Everything read from the file is checked
// here (the edge of the system); a file that cannot be read throws a WadError
// that names the lump and the byte offset.

/** A WAD that cannot be read, or a map in it that cannot be imported at all. */
export class WadError extends Error {
  /** The lump the problem is in ("header", "directory", "LINEDEFS", ...). */
  readonly lump: string;
  /** Byte offset in the file where the problem is, when known. */
  readonly offset: number | undefined;

  constructor(message: string, lump: string, offset?: number) {
    super(message);
    this.name = "WadError";
    this.lump = lump;
    this.offset = offset;
  }
}

export type ImportWarningCode =
  | "zero-length-linedef"
  | "bad-vertex-index"
  | "bad-sidedef-index"
  | "bad-sector-index"
  | "no-front-sidedef"
  | "duplicate-linedef"
  | "duplicate-half-edge"
  | "self-referencing-linedef"
  | "self-referencing-sector"
  | "cancelled-overlapping-linedefs"
  | "merged-duplicate-vertex"
  | "unclosed-loop"
  | "light-out-of-range"
  | "degenerate-loop"
  | "hole-without-outer"
  | "sector-without-sides"
  | "non-integer-coordinate"
  | "coordinate-out-of-range"
  | "unknown-udmf-block"
  | "bad-udmf-value";

/** Something odd in the map that the importer worked around. Import never throws for these. */
export interface ImportWarning {
  code: ImportWarningCode;
  /** "info" for well-known Doom mapping tricks kept on purpose, "warning" for damage repaired. */
  severity: "warning" | "info";
  message: string;
  /** The lump the record is in (e.g. "LINEDEFS", "TEXTMAP"). */
  lump: string;
  /** Byte offset of the record in the file (binary formats). */
  offset?: number;
  /** Line number in the TEXTMAP (UDMF). */
  line?: number;
  /** Index of the record in its lump (linedef number, sector number, ...). */
  index?: number;
  /** Where on the map, in map units, when the problem has a place. */
  at?: { x: number; y: number };
}

export interface WadLump {
  name: string;
  /** Byte offset of the lump's data in the file. */
  offset: number;
  size: number;
  /** Position of the lump's entry in the directory (0-based). */
  entry: number;
}

export interface Wad {
  kind: "IWAD" | "PWAD";
  lumps: WadLump[];
  byteLength: number;
}

export type MapFormat = "doom" | "hexen" | "udmf";

export interface MapEntry {
  /** The marker lump's name, e.g. "E1M1" or "MAP12". */
  name: string;
  format: MapFormat;
  /** Directory entry of the marker lump. */
  markerEntry: number;
  /** The map's lumps by name (THINGS, LINEDEFS, ..., or TEXTMAP). */
  lumps: Map<string, WadLump>;
  /** The title the WAD gives the map (UMAPINFO, MAPINFO or DEHACKED), when it gives one. */
  title?: string;
}

const HEADER_SIZE = 12;
const DIRECTORY_ENTRY_SIZE = 16;

/** Lumps that may follow a binary-format map marker. */
const BINARY_MAP_LUMPS = new Set([
  "THINGS",
  "LINEDEFS",
  "SIDEDEFS",
  "VERTEXES",
  "SEGS",
  "SSECTORS",
  "NODES",
  "SECTORS",
  "REJECT",
  "BLOCKMAP",
  "BEHAVIOR",
  "SCRIPTS",
]);

/** Lumps without which a binary map cannot be rebuilt (the rest are node-builder output). */
export const REQUIRED_BINARY_LUMPS = ["THINGS", "LINEDEFS", "SIDEDEFS", "VERTEXES", "SECTORS"] as const;

const MAP_MARKER_NAME = /^(E\dM\d+|MAP\d\d+)$/;

/** Reads an 8-byte, NUL-padded ASCII name (upper-cased). */
export function readName(bytes: Uint8Array, offset: number): string {
  let name = "";
  for (let i = 0; i < 8; i++) {
    const c = bytes[offset + i];
    if (c === 0) break;
    name += String.fromCharCode(c);
  }
  return name.toUpperCase();
}

/** Parses the header and directory. Lump bounds are checked later, per map (see mapLump). */
export function readWad(bytes: Uint8Array): Wad {
  if (bytes.length < HEADER_SIZE) {
    throw new WadError(`header: the file is ${bytes.length} bytes, too small for the 12-byte WAD header. Is this a WAD file?`, "header", 0);
  }
  const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
  if (magic !== "IWAD" && magic !== "PWAD") {
    const shown = JSON.stringify(magic);
    throw new WadError(`header: bad magic ${shown} at byte offset 0; a WAD file starts with "IWAD" or "PWAD".`, "header", 0);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const count = view.getInt32(4, true);
  const directoryOffset = view.getInt32(8, true);
  if (count < 0 || directoryOffset < 0) {
    throw new WadError(`header: negative lump count (${count}) or directory offset (${directoryOffset}) at byte offset 4.`, "header", 4);
  }
  const directoryEnd = directoryOffset + count * DIRECTORY_ENTRY_SIZE;
  if (directoryEnd > bytes.length) {
    throw new WadError(
      `directory: the header says ${count} lumps at byte offset ${directoryOffset} (ending at ${directoryEnd}), ` +
        `but the file is only ${bytes.length} bytes. The file is truncated or not a WAD.`,
      "directory",
      directoryOffset,
    );
  }
  const lumps: WadLump[] = new Array(count);
  for (let i = 0; i < count; i++) {
    const at = directoryOffset + i * DIRECTORY_ENTRY_SIZE;
    lumps[i] = {
      offset: view.getInt32(at, true),
      size: view.getInt32(at + 4, true),
      name: readName(bytes, at + 8),
      entry: i,
    };
  }
  return { kind: magic, lumps, byteLength: bytes.length };
}

/** Groups the directory into maps: a marker followed by TEXTMAP...ENDMAP or by binary map lumps. */
export function findMaps(wad: Wad): MapEntry[] {
  const maps: MapEntry[] = [];
  const lumps = wad.lumps;
  let i = 0;
  while (i < lumps.length) {
    const marker = lumps[i];
    const next = lumps[i + 1];
    if (next && next.name === "TEXTMAP") {
      const mapLumps = new Map<string, WadLump>();
      let j = i + 1;
      while (j < lumps.length && lumps[j].name !== "ENDMAP") {
        if (!mapLumps.has(lumps[j].name)) mapLumps.set(lumps[j].name, lumps[j]);
        j++;
      }
      maps.push({ name: marker.name, format: "udmf", markerEntry: i, lumps: mapLumps });
      i = j + 1;
      continue;
    }
    if ((next && BINARY_MAP_LUMPS.has(next.name)) || MAP_MARKER_NAME.test(marker.name)) {
      const mapLumps = new Map<string, WadLump>();
      let j = i + 1;
      while (j < lumps.length && BINARY_MAP_LUMPS.has(lumps[j].name) && !mapLumps.has(lumps[j].name)) {
        mapLumps.set(lumps[j].name, lumps[j]);
        j++;
      }
      const format: MapFormat = mapLumps.has("BEHAVIOR") ? "hexen" : "doom";
      maps.push({ name: marker.name, format, markerEntry: i, lumps: mapLumps });
      i = j;
      continue;
    }
    i++;
  }
  return maps;
}

/** Returns a map lump's bytes after checking that it lies inside the file. */
export function mapLumpBytes(bytes: Uint8Array, map: MapEntry, lumpName: string): Uint8Array {
  const lump = map.lumps.get(lumpName);
  if (!lump) {
    const present = [...map.lumps.keys()].join(", ") || "none";
    throw new WadError(
      `lump ${lumpName} (map ${map.name}) is missing: the map marker at directory entry ${map.markerEntry} ` +
        `is followed by ${present}. The map cannot be imported without ${lumpName}.`,
      lumpName,
    );
  }
  if (lump.offset < 0 || lump.size < 0 || lump.offset + lump.size > bytes.length) {
    throw new WadError(
      `lump ${lumpName} (map ${map.name}) at directory entry ${lump.entry} says offset ${lump.offset} ` +
        `size ${lump.size}, but the file is only ${bytes.length} bytes. The file is truncated or damaged.`,
      lumpName,
      lump.offset,
    );
  }
  return bytes.subarray(lump.offset, lump.offset + lump.size);
}

// ---------------------------------------------------------------------------
// The parsed map: plain records, the same for all three formats.

export interface RawLinedef {
  v1: number;
  v2: number;
  flags: number;
  special: number;
  tag: number;
  /** Sidedef indices; -1 = none. */
  front: number;
  back: number;
  /** Hexen/UDMF special arguments. */
  args?: number[];
}

export interface RawSidedef {
  offsetX: number;
  offsetY: number;
  upper: string;
  lower: string;
  middle: string;
  sector: number;
}

export interface RawSector {
  floor: number;
  ceiling: number;
  floorFlat: string;
  ceilingFlat: string;
  light: number;
  special: number;
  tag: number;
}

export interface RawThing {
  x: number;
  y: number;
  angle: number;
  type: number;
  flags: number;
}

export type RecordKind = "vertex" | "linedef" | "sidedef" | "sector" | "thing";

/** Where a record lives in the file, for warnings. */
export interface RecordPlace {
  lump: string;
  offset?: number;
  line?: number;
}

export interface RawMap {
  name: string;
  format: MapFormat;
  vertexX: Float64Array;
  vertexY: Float64Array;
  linedefs: RawLinedef[];
  sidedefs: RawSidedef[];
  sectors: RawSector[];
  things: RawThing[];
  /** Locates record `index` of `kind` in the file. */
  place(kind: RecordKind, index: number): RecordPlace;
  /** Warnings found while parsing (UDMF values, coordinates). */
  warnings: ImportWarning[];
}

/**
 * Decodes 8-byte texture names through a small open-addressing table keyed by the raw
 * bytes (as two int32s), so each of a map's few hundred distinct names is built once.
 */
class NameTable {
  private mask = 1023;
  private lo = new Int32Array(1024);
  private hi = new Int32Array(1024);
  private names: Array<string | undefined> = new Array(1024);
  private size = 0;

  read(bytes: Uint8Array, offset: number): string {
    const lo = bytes[offset] | (bytes[offset + 1] << 8) | (bytes[offset + 2] << 16) | (bytes[offset + 3] << 24);
    const hi = bytes[offset + 4] | (bytes[offset + 5] << 8) | (bytes[offset + 6] << 16) | (bytes[offset + 7] << 24);
    let slot = (Math.imul(lo, 0x9e3779b1) ^ Math.imul(hi, 0x85ebca6b)) & this.mask;
    for (;;) {
      const name = this.names[slot];
      if (name === undefined) break;
      if (this.lo[slot] === lo && this.hi[slot] === hi) return name;
      slot = (slot + 1) & this.mask;
    }
    const name = readName(bytes, offset);
    this.lo[slot] = lo;
    this.hi[slot] = hi;
    this.names[slot] = name;
    if (++this.size * 2 > this.mask) this.grow();
    return name;
  }

  private grow(): void {
    const { lo, hi, names } = this;
    this.mask = this.mask * 2 + 1;
    this.lo = new Int32Array(this.mask + 1);
    this.hi = new Int32Array(this.mask + 1);
    this.names = new Array(this.mask + 1);
    for (let i = 0; i < names.length; i++) {
      const name = names[i];
      if (name === undefined) continue;
      let slot = (Math.imul(lo[i], 0x9e3779b1) ^ Math.imul(hi[i], 0x85ebca6b)) & this.mask;
      while (this.names[slot] !== undefined) slot = (slot + 1) & this.mask;
      this.lo[slot] = lo[i];
      this.hi[slot] = hi[i];
      this.names[slot] = name;
    }
  }
}

const RECORD_SIZE = {
  doom: { THINGS: 10, LINEDEFS: 14, SIDEDEFS: 30, VERTEXES: 4, SECTORS: 26 },
  hexen: { THINGS: 20, LINEDEFS: 16, SIDEDEFS: 30, VERTEXES: 4, SECTORS: 26 },
} as const;

const KIND_LUMP: Record<RecordKind, keyof typeof RECORD_SIZE.doom> = {
  vertex: "VERTEXES",
  linedef: "LINEDEFS",
  sidedef: "SIDEDEFS",
  sector: "SECTORS",
  thing: "THINGS",
};

/** Parses the binary lumps of a vanilla Doom or Hexen map. */
export function parseBinaryMap(bytes: Uint8Array, map: MapEntry): RawMap {
  const format = map.format === "hexen" ? "hexen" : "doom";
  const sizes = RECORD_SIZE[format];
  const lumpData = {} as Record<keyof typeof sizes, { data: Uint8Array; view: DataView; count: number; offset: number }>;
  for (const name of REQUIRED_BINARY_LUMPS) {
    const data = mapLumpBytes(bytes, map, name);
    const size = sizes[name];
    const lump = map.lumps.get(name)!;
    if (data.length % size !== 0) {
      const hint =
        format === "doom" && name === "LINEDEFS" && data.length % 16 === 0 ? " (it divides by 16: is this a Hexen-format map without its BEHAVIOR lump?)" : "";
      throw new WadError(
        `lump ${name} (map ${map.name}) at byte offset ${lump.offset} is ${data.length} bytes, ` +
          `not a multiple of the ${size}-byte ${format === "hexen" ? "Hexen " : ""}record size${hint}.`,
        name,
        lump.offset,
      );
    }
    lumpData[name] = {
      data,
      view: new DataView(data.buffer, data.byteOffset, data.byteLength),
      count: data.length / size,
      offset: lump.offset,
    };
  }
  const names = new NameTable();

  const vertexes = lumpData.VERTEXES;
  const vertexX = new Float64Array(vertexes.count);
  const vertexY = new Float64Array(vertexes.count);
  for (let i = 0; i < vertexes.count; i++) {
    vertexX[i] = vertexes.view.getInt16(i * 4, true);
    vertexY[i] = vertexes.view.getInt16(i * 4 + 2, true);
  }

  const lines = lumpData.LINEDEFS;
  const linedefs: RawLinedef[] = new Array(lines.count);
  const lineView = lines.view;
  if (format === "doom") {
    for (let i = 0; i < lines.count; i++) {
      const at = i * 14;
      const front = lineView.getUint16(at + 10, true);
      const back = lineView.getUint16(at + 12, true);
      linedefs[i] = {
        v1: lineView.getUint16(at, true),
        v2: lineView.getUint16(at + 2, true),
        flags: lineView.getUint16(at + 4, true),
        special: lineView.getUint16(at + 6, true),
        tag: lineView.getUint16(at + 8, true),
        front: front === 0xffff ? -1 : front,
        back: back === 0xffff ? -1 : back,
      };
    }
  } else {
    const raw = lines.data;
    for (let i = 0; i < lines.count; i++) {
      const at = i * 16;
      const front = lineView.getUint16(at + 12, true);
      const back = lineView.getUint16(at + 14, true);
      linedefs[i] = {
        v1: lineView.getUint16(at, true),
        v2: lineView.getUint16(at + 2, true),
        flags: lineView.getUint16(at + 4, true),
        special: raw[at + 6],
        tag: 0,
        front: front === 0xffff ? -1 : front,
        back: back === 0xffff ? -1 : back,
        args: [raw[at + 7], raw[at + 8], raw[at + 9], raw[at + 10], raw[at + 11]],
      };
    }
  }

  const sides = lumpData.SIDEDEFS;
  const sidedefs: RawSidedef[] = new Array(sides.count);
  for (let i = 0; i < sides.count; i++) {
    const at = i * 30;
    sidedefs[i] = {
      offsetX: sides.view.getInt16(at, true),
      offsetY: sides.view.getInt16(at + 2, true),
      upper: names.read(sides.data, at + 4),
      lower: names.read(sides.data, at + 12),
      middle: names.read(sides.data, at + 20),
      sector: sides.view.getUint16(at + 28, true),
    };
  }

  const secs = lumpData.SECTORS;
  const sectors: RawSector[] = new Array(secs.count);
  for (let i = 0; i < secs.count; i++) {
    const at = i * 26;
    sectors[i] = {
      floor: secs.view.getInt16(at, true),
      ceiling: secs.view.getInt16(at + 2, true),
      floorFlat: names.read(secs.data, at + 4),
      ceilingFlat: names.read(secs.data, at + 12),
      light: secs.view.getInt16(at + 20, true),
      special: secs.view.getUint16(at + 22, true),
      tag: secs.view.getUint16(at + 24, true),
    };
  }

  const thingLump = lumpData.THINGS;
  const things: RawThing[] = new Array(thingLump.count);
  const tv = thingLump.view;
  for (let i = 0; i < thingLump.count; i++) {
    if (format === "doom") {
      const at = i * 10;
      things[i] = {
        x: tv.getInt16(at, true),
        y: tv.getInt16(at + 2, true),
        angle: tv.getInt16(at + 4, true),
        type: tv.getUint16(at + 6, true),
        flags: tv.getUint16(at + 8, true),
      };
    } else {
      // Hexen: tid, x, y, z, angle, type, flags, special, args[5]. tid, z, special and args are dropped.
      const at = i * 20;
      things[i] = {
        x: tv.getInt16(at + 2, true),
        y: tv.getInt16(at + 4, true),
        angle: tv.getInt16(at + 8, true),
        type: tv.getUint16(at + 10, true),
        flags: tv.getUint16(at + 12, true),
      };
    }
  }

  return {
    name: map.name,
    format,
    vertexX,
    vertexY,
    linedefs,
    sidedefs,
    sectors,
    things,
    place(kind, index) {
      const lumpName = KIND_LUMP[kind];
      return { lump: lumpName, offset: lumpData[lumpName].offset + index * sizes[lumpName] };
    },
    warnings: [],
  };
}
