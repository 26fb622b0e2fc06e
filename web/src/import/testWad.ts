// A tiny WAD writer for the importer's tests: builds IWAD/PWAD bytes from lumps,
// and vanilla Doom or Hexen map lumps from a compact description.

export interface TestLump {
  name: string;
  data: Uint8Array;
}

/** Lays out the header, the lumps' data, then the directory. */
export function buildWad(lumps: TestLump[], kind: "IWAD" | "PWAD" = "PWAD"): Uint8Array {
  const dataSize = lumps.reduce((sum, lump) => sum + lump.data.length, 0);
  const directoryOffset = 12 + dataSize;
  const bytes = new Uint8Array(directoryOffset + lumps.length * 16);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < 4; i++) bytes[i] = kind.charCodeAt(i);
  view.setInt32(4, lumps.length, true);
  view.setInt32(8, directoryOffset, true);
  let offset = 12;
  lumps.forEach((lump, i) => {
    bytes.set(lump.data, offset);
    const entry = directoryOffset + i * 16;
    view.setInt32(entry, lump.data.length === 0 ? 0 : offset, true);
    view.setInt32(entry + 4, lump.data.length, true);
    writeName(bytes, entry + 8, lump.name);
    offset += lump.data.length;
  });
  return bytes;
}

function writeName(bytes: Uint8Array, offset: number, name: string): void {
  for (let i = 0; i < 8 && i < name.length; i++) bytes[offset + i] = name.charCodeAt(i);
}

export interface TestSide {
  sector: number;
  upper?: string;
  middle?: string;
  lower?: string;
  offsetX?: number;
  offsetY?: number;
}

export interface TestLine {
  v1: number;
  v2: number;
  front?: TestSide;
  back?: TestSide;
  flags?: number;
  special?: number;
  tag?: number;
  /** Hexen only. */
  args?: number[];
  /** Raw sidedef numbers, overriding front/back (to test bad indices). */
  frontIndex?: number;
  backIndex?: number;
}

export interface TestSector {
  floor?: number;
  ceiling?: number;
  floorFlat?: string;
  ceilingFlat?: string;
  light?: number;
  special?: number;
  tag?: number;
}

export interface TestMap {
  vertices: Array<[number, number]>;
  lines: TestLine[];
  sectors: TestSector[];
  things?: Array<{ x: number; y: number; angle?: number; type: number; flags?: number }>;
}

/** The lumps of a binary map: marker, THINGS, LINEDEFS, SIDEDEFS, VERTEXES, SECTORS (+ BEHAVIOR for Hexen). */
export function mapLumps(name: string, map: TestMap, format: "doom" | "hexen" = "doom"): TestLump[] {
  const hexen = format === "hexen";
  const sides: TestSide[] = [];
  const lineSize = hexen ? 16 : 14;
  const lines = new Uint8Array(map.lines.length * lineSize);
  const lineView = new DataView(lines.buffer);
  map.lines.forEach((line, i) => {
    const at = i * lineSize;
    const front = line.frontIndex ?? (line.front ? sides.push(line.front) - 1 : 0xffff);
    const back = line.backIndex ?? (line.back ? sides.push(line.back) - 1 : 0xffff);
    lineView.setUint16(at, line.v1, true);
    lineView.setUint16(at + 2, line.v2, true);
    lineView.setUint16(at + 4, line.flags ?? (line.back ? 4 : 1), true);
    if (hexen) {
      lines[at + 6] = line.special ?? 0;
      (line.args ?? []).forEach((arg, k) => (lines[at + 7 + k] = arg));
      lineView.setUint16(at + 12, front, true);
      lineView.setUint16(at + 14, back, true);
    } else {
      lineView.setUint16(at + 6, line.special ?? 0, true);
      lineView.setUint16(at + 8, line.tag ?? 0, true);
      lineView.setUint16(at + 10, front, true);
      lineView.setUint16(at + 12, back, true);
    }
  });
  const sidedefs = new Uint8Array(sides.length * 30);
  const sideView = new DataView(sidedefs.buffer);
  sides.forEach((side, i) => {
    const at = i * 30;
    sideView.setInt16(at, side.offsetX ?? 0, true);
    sideView.setInt16(at + 2, side.offsetY ?? 0, true);
    writeName(sidedefs, at + 4, side.upper ?? "-");
    writeName(sidedefs, at + 12, side.lower ?? "-");
    writeName(sidedefs, at + 20, side.middle ?? "-");
    sideView.setUint16(at + 28, side.sector, true);
  });
  const vertexes = new Uint8Array(map.vertices.length * 4);
  const vertexView = new DataView(vertexes.buffer);
  map.vertices.forEach(([x, y], i) => {
    vertexView.setInt16(i * 4, x, true);
    vertexView.setInt16(i * 4 + 2, y, true);
  });
  const sectors = new Uint8Array(map.sectors.length * 26);
  const sectorView = new DataView(sectors.buffer);
  map.sectors.forEach((sector, i) => {
    const at = i * 26;
    sectorView.setInt16(at, sector.floor ?? 0, true);
    sectorView.setInt16(at + 2, sector.ceiling ?? 128, true);
    writeName(sectors, at + 4, sector.floorFlat ?? "FLOOR4_8");
    writeName(sectors, at + 12, sector.ceilingFlat ?? "CEIL3_5");
    sectorView.setInt16(at + 20, sector.light ?? 160, true);
    sectorView.setUint16(at + 22, sector.special ?? 0, true);
    sectorView.setUint16(at + 24, sector.tag ?? 0, true);
  });
  const thingList = map.things ?? [];
  const thingSize = hexen ? 20 : 10;
  const things = new Uint8Array(thingList.length * thingSize);
  const thingView = new DataView(things.buffer);
  thingList.forEach((thing, i) => {
    const at = i * thingSize;
    if (hexen) {
      thingView.setInt16(at + 2, thing.x, true);
      thingView.setInt16(at + 4, thing.y, true);
      thingView.setInt16(at + 8, thing.angle ?? 0, true);
      thingView.setUint16(at + 10, thing.type, true);
      thingView.setUint16(at + 12, thing.flags ?? 7, true);
    } else {
      thingView.setInt16(at, thing.x, true);
      thingView.setInt16(at + 2, thing.y, true);
      thingView.setInt16(at + 4, thing.angle ?? 0, true);
      thingView.setUint16(at + 6, thing.type, true);
      thingView.setUint16(at + 8, thing.flags ?? 7, true);
    }
  });
  const lumps: TestLump[] = [
    { name, data: new Uint8Array(0) },
    { name: "THINGS", data: things },
    { name: "LINEDEFS", data: lines },
    { name: "SIDEDEFS", data: sidedefs },
    { name: "VERTEXES", data: vertexes },
    { name: "SEGS", data: new Uint8Array(0) },
    { name: "SSECTORS", data: new Uint8Array(0) },
    { name: "NODES", data: new Uint8Array(0) },
    { name: "SECTORS", data: sectors },
    { name: "REJECT", data: new Uint8Array(0) },
    { name: "BLOCKMAP", data: new Uint8Array(0) },
  ];
  if (hexen) lumps.push({ name: "BEHAVIOR", data: new Uint8Array([0x41, 0x43, 0x53, 0, 8, 0, 0, 0]) });
  return lumps;
}

/** The lumps of a UDMF map: marker, TEXTMAP, ENDMAP. */
export function udmfLumps(name: string, textmap: string): TestLump[] {
  return [
    { name, data: new Uint8Array(0) },
    { name: "TEXTMAP", data: new TextEncoder().encode(textmap) },
    { name: "ENDMAP", data: new Uint8Array(0) },
  ];
}

/** Counter-clockwise square of one-sided lines facing inwards into `sector`, starting at vertex `first`. */
export function squareRoom(first: number, sector: number): TestLine[] {
  // Vertices first..first+3 run counter-clockwise; a one-sided line whose front faces
  // the inside must run clockwise (front = right side), so v1 → v2 goes backwards.
  return [0, 1, 2, 3].map((k) => ({
    v1: first + ((k + 1) % 4),
    v2: first + k,
    front: { sector, middle: "STARTAN3" },
  }));
}
