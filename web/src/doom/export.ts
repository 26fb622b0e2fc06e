// Level document → WAD: a binary Doom-format map (THINGS ... BLOCKMAP, nodes built
// by the core) or a UDMF map (TEXTMAP; the engine builds the nodes). Headless.
// docs/doom-export.md describes what travels and what does not.

import type { Core } from "../core/core";
import { buildNodes, NodeBuildError, type NodeLumps } from "../core/nodes";
import type { LevelDocument, Material, Side } from "../level/types";
import { SKY_FLAT } from "./catalog";
import { mapLines, type MapLine } from "./mapLines";
import { writeTextmap } from "./udmfWriter";
import { writeName, writeWad, type Lump } from "./wadFile";

export type WadFormat = "doom" | "udmf";

export interface ExportOptions {
  /** "doom" (binary, the default) or "udmf". */
  format?: WadFormat;
  /** The map's marker name (MAPxx, or ExMy for Doom 1 maps); default mapNameFor(doc). */
  map?: string;
  /**
   * Textures for sides that show a wall but name none. "auto" (the default): in a
   * level not imported from a WAD (it has no `source`), on the sides that name
   * no texture on any part, so the walls a designer never textured get one even
   * after a door was made, and never on an upper between two sky ceilings (Doom's
   * sky hack); an imported map keeps its sides as they were. "always": every such
   * part of every level; "never".
   */
  defaultTextures?: "auto" | "always" | "never";
  /** The defaults: wall, floor and ceiling (they exist in Doom II and Freedoom). */
  wallTexture?: string;
  floorFlat?: string;
  ceilingFlat?: string;
}

export interface ExportReport {
  format: WadFormat;
  map: string;
  /** What the WAD does not keep, one sentence each (scripts, units, ...). */
  notExported: string[];
  /** What was changed to fit Doom, one sentence each. */
  changed: string[];
  /** Counts of what was written. */
  counts: { vertices: number; linedefs: number; sidedefs: number; sectors: number; things: number };
  /** Set for the Doom format: what the core's node builder made. */
  nodes?: { segs: number; subsectors: number; nodes: number; splitVertices: number; splits: number; blockmapBytes: number };
}

export interface ExportResult {
  bytes: Uint8Array;
  report: ExportReport;
}

/** One thing that does not fit the chosen format, with the JSON path of the element. */
export interface FitProblem {
  path: string;
  message: string;
}

/** The level does not fit the format; `problems` says exactly what (the first 50). */
export class ExportError extends Error {
  constructor(
    message: string,
    readonly problems: FitProblem[],
  ) {
    super(message);
    this.name = "ExportError";
  }
}

const INT16_MIN = -32768;
const INT16_MAX = 32767;
const MAX_PROBLEMS = 50;
/** Doom II's highest vanilla linedef special; Boom's go above (and generalised ones from 0x2F80). */
const VANILLA_LINE_SPECIALS = 141;
const VANILLA_SECTOR_SPECIALS = 17;

/** The map as Doom records: sidedefs made, materials turned into names. */
interface DoomMap {
  lines: MapLine[];
  sides: { side: Side | undefined; sector: number; path: string }[];
  /** Per line: index of its front and back sidedef, -1 none. */
  sideOf: Int32Array;
  floorFlats: string[];
  ceilingFlats: string[];
  textures: { upper: string; middle: string; lower: string }[];
  things: { x: number; y: number; angle: number; type: number; flags: number; path: string }[];
}

/** Exports a document as a WAD. The Doom format needs the core (nodes); UDMF does not. */
export function exportWad(doc: LevelDocument, core: Core | undefined, options: ExportOptions = {}): ExportResult {
  const format = options.format ?? "doom";
  const mapName = (options.map ?? mapNameFor(doc)).toUpperCase();
  if (!/^[A-Z0-9_]{1,8}$/.test(mapName)) {
    throw new ExportError(`map name "${options.map}" is not a WAD lump name (1 to 8 letters, digits or _, e.g. MAP01 or E1M1)`, []);
  }
  const report: ExportReport = {
    format,
    map: mapName,
    notExported: notExported(doc),
    changed: [],
    counts: { vertices: doc.vertices.length, linedefs: 0, sidedefs: 0, sectors: doc.sectors.length, things: 0 },
  };
  const map = doomMap(doc, options, report, format);
  report.counts.linedefs = map.lines.length;
  report.counts.sidedefs = map.sides.length;
  report.counts.things = map.things.length;
  if (!map.things.some((t) => t.type === 1)) report.changed.push("the level has no player start (type 1): Doom engines cannot start it; place a player start.");

  if (format === "udmf") {
    const textmap = writeTextmap(doc, map);
    const lumps: Lump[] = [
      { name: mapName, data: new Uint8Array(0) },
      { name: "TEXTMAP", data: textmap },
      { name: "ENDMAP", data: new Uint8Array(0) },
    ];
    return { bytes: writeWad(lumps), report };
  }

  checkDoomFit(doc, map);
  if (!core) throw new Error("exporting the Doom format needs the core (it builds the nodes)");
  let nodes: NodeLumps;
  try {
    nodes = buildNodes(core, {
      vertices: doc.vertices,
      lines: map.lines.map((l) => ({ v1: l.v1, v2: l.v2, frontSector: l.frontSector, backSector: l.backSector })),
      sectorCount: doc.sectors.length,
    });
  } catch (error) {
    if (error instanceof NodeBuildError) throw new ExportError(`the core's node builder refused the map: ${error.message}. Try --format udmf.`, []);
    throw error;
  }
  report.nodes = {
    segs: nodes.segCount,
    subsectors: nodes.subsectorCount,
    nodes: nodes.nodeCount,
    splitVertices: nodes.splitVertexCount,
    splits: nodes.splits,
    blockmapBytes: nodes.BLOCKMAP.length,
  };
  if (nodes.BLOCKMAP.length > 65534) {
    report.changed.push(`BLOCKMAP is ${nodes.BLOCKMAP.length} bytes: vanilla Doom reads at most 64 KiB of it; source ports (dsda-doom) build their own.`);
  }
  const lumps: Lump[] = [
    { name: mapName, data: new Uint8Array(0) },
    { name: "THINGS", data: thingsLump(map) },
    { name: "LINEDEFS", data: linedefsLump(map) },
    { name: "SIDEDEFS", data: sidedefsLump(map) },
    { name: "VERTEXES", data: nodes.VERTEXES },
    { name: "SEGS", data: nodes.SEGS },
    { name: "SSECTORS", data: nodes.SSECTORS },
    { name: "NODES", data: nodes.NODES },
    { name: "SECTORS", data: sectorsLump(doc, map) },
    { name: "REJECT", data: nodes.REJECT },
    { name: "BLOCKMAP", data: nodes.BLOCKMAP },
  ];
  return { bytes: writeWad(lumps), report };
}

/** The map name a document suggests: the one in its source or name ("freedoom2.wad MAP12"), else MAP01. */
export function mapNameFor(document: LevelDocument): string {
  const found = /\b(MAP\d\d|E\dM\d)\b/i.exec(`${document.source ?? ""} ${document.name}`);
  return found ? found[1].toUpperCase() : "MAP01";
}

function notExported(doc: LevelDocument): string[] {
  const out: string[] = [];
  const count = (type: string) => doc.things.filter((t) => t.type === type).length;
  if (doc.scripts.length > 0) out.push(`${doc.scripts.length} level script(s): Doom maps have no scripts.`);
  if (doc.moves.length > 0) out.push(`${doc.moves.length} move definition(s) (movers): Doom has no movers of this kind.`);
  if (count("unit") > 0) out.push(`${count("unit")} unit(s) with their orders: Doom has no units; they are left out.`);
  if ((doc.groups ?? []).length > 0) out.push(`${doc.groups!.length} unit group(s) and formations.`);
  if (count("prop") > 0) out.push(`${count("prop")} prop(s): a prop has no Doom thing type; they are left out.`);
  const other = doc.things.filter((t) => !isDoomThing(t.type) && t.type !== "unit" && t.type !== "prop").length;
  if (other > 0) out.push(`${other} thing(s) whose type is not "player-start" or "doom:<number>".`);
  const named = doc.sectors.filter((s) => s.name).length;
  if (named > 0) out.push(`${named} sector name(s): Doom sectors have no names.`);
  return out;
}

function isDoomThing(type: string): boolean {
  return type === "player-start" || /^doom:\d+$/.test(type);
}

function isTextureName(material: Material | undefined): material is string {
  return material !== undefined && material !== "" && material !== "-" && !material.startsWith("#");
}

function doomMap(doc: LevelDocument, options: ExportOptions, report: ExportReport, format: WadFormat): DoomMap {
  const derived = mapLines(doc);
  if (derived.errors.length > 0) {
    throw new ExportError(
      `the level's loops do not make a Doom map: ${derived.errors[0]}`,
      derived.errors.slice(0, MAX_PROBLEMS).map((message) => ({ path: message.slice(0, message.indexOf(":")), message })),
    );
  }
  report.changed.push(...derived.dropped);
  if (derived.turned > 0) report.changed.push(`${derived.turned} edge(s) with a sector only behind them were turned round (Doom needs a front side).`);

  const mode = options.defaultTextures ?? (doc.source ? "never" : "auto");
  const wall = (options.wallTexture ?? "STARTAN3").toUpperCase();
  const floorFlat = (options.floorFlat ?? "FLOOR4_8").toUpperCase();
  const ceilingFlat = (options.ceilingFlat ?? "CEIL3_5").toUpperCase();

  let flagFixes = 0;
  const lines = derived.lines.map((line) => {
    const twoSided = line.backSector >= 0;
    const flags = twoSided ? line.flags | 4 : line.flags & ~4;
    if (flags !== line.flags) flagFixes++;
    return { ...line, flags };
  });
  if (flagFixes > 0) report.changed.push(`${flagFixes} edge(s) had the two-sided flag (4) set to match their sides: set on portals, cleared on walls.`);

  const sides: DoomMap["sides"] = [];
  const textures: DoomMap["textures"] = [];
  const sideOf = new Int32Array(lines.length * 2).fill(-1);
  let filled = 0;
  lines.forEach((line, i) => {
    for (const which of [0, 1] as const) {
      const sector = which === 0 ? line.frontSector : line.backSector;
      if (sector < 0) continue;
      const side = which === 0 ? line.front : line.back;
      const other = which === 0 ? line.backSector : line.frontSector;
      const name = (m: Material | undefined) => (isTextureName(m) ? m.toUpperCase() : "-");
      const t = { upper: name(side?.upper), middle: name(side?.middle), lower: name(side?.lower) };
      const bare = t.upper === "-" && t.middle === "-" && t.lower === "-";
      if (mode === "always" || (mode === "auto" && bare)) {
        const here = doc.sectors[sector],
          there = other >= 0 ? doc.sectors[other] : undefined;
        const skyHack = there && mode === "auto" && here.ceilingMaterial === SKY_FLAT && there.ceilingMaterial === SKY_FLAT;
        const before = t.upper + t.middle + t.lower;
        if (!there && t.middle === "-") t.middle = wall;
        if (there && there.ceiling < here.ceiling && t.upper === "-" && !skyHack) t.upper = wall;
        if (there && there.floor > here.floor && t.lower === "-") t.lower = wall;
        if (t.upper + t.middle + t.lower !== before) filled++;
      }
      sideOf[i * 2 + which] = sides.length;
      sides.push({ side, sector, path: `${line.path}.${which === 0 ? "front" : "back"}` });
      textures.push(t);
    }
  });
  if (filled > 0) report.changed.push(`${filled} side(s) that show a wall but name no texture got ${wall}.`);

  let colourFlats = 0;
  const flat = (m: Material, fallback: string) => {
    if (isTextureName(m)) return m.toUpperCase();
    colourFlats++;
    return fallback;
  };
  const floorFlats = doc.sectors.map((s) => flat(s.floorMaterial, floorFlat));
  const ceilingFlats = doc.sectors.map((s) => flat(s.ceilingMaterial, ceilingFlat));
  if (colourFlats > 0)
    report.changed.push(`${colourFlats} floor or ceiling colour(s) became the flats ${floorFlat} and ${ceilingFlat} (Doom flats are named textures).`);

  const things: DoomMap["things"] = [];
  let turnedAngles = 0;
  doc.things.forEach((thing, i) => {
    if (!isDoomThing(thing.type)) return;
    const type = thing.type === "player-start" ? 1 : Number(thing.type.slice(5));
    const angle = ((Math.round(thing.angle) % 360) + 360) % 360;
    if (angle !== thing.angle) turnedAngles++;
    // No flags: on every skill (a Doom thing with flags 0 appears on none).
    things.push({ x: thing.x, y: thing.y, angle, type, flags: thing.flags ?? 7, path: `$.things[${i}]` });
  });
  if (turnedAngles > 0) report.changed.push(`${turnedAngles} thing angle(s) rounded to whole degrees in 0..359.`);
  if (format === "doom") {
    const boomLines = lines.filter((l) => l.special > VANILLA_LINE_SPECIALS).length;
    const boomSectors = doc.sectors.filter((s) => (s.special ?? 0) > VANILLA_SECTOR_SPECIALS).length;
    if (boomLines + boomSectors > 0) {
      report.changed.push(
        `${boomLines} linedef special(s) and ${boomSectors} sector special(s) are Boom's, not vanilla Doom's: ` +
          `Boom-compatible engines (dsda-doom) play them, vanilla ones (Chocolate Doom) ignore the lines and stop in such sectors.`,
      );
    }
  }
  return { lines, sides, sideOf, floorFlats, ceilingFlats, textures, things };
}

/** Every value the binary format cannot hold, with its path. Throws ExportError. */
function checkDoomFit(doc: LevelDocument, map: DoomMap): void {
  const problems: FitProblem[] = [];
  const add = (path: string, message: string) => {
    if (problems.length < MAX_PROBLEMS) problems.push({ path, message: `${path}: ${message}` });
  };
  const int16 = (path: string, what: string, value: number) => {
    if (value < INT16_MIN || value > INT16_MAX) add(path, `${what} ${value} is outside the Doom format's -32768..32767`);
  };
  doc.vertices.forEach((v, i) => {
    int16(`$.vertices[${i}].x`, "x", v.x);
    int16(`$.vertices[${i}].y`, "y", v.y);
  });
  const limit = (what: string, count: number) => {
    if (count > INT16_MAX) add("$", `${count} ${what}, more than the Doom format's 32767`);
  };
  limit("vertices", doc.vertices.length);
  limit("linedefs", map.lines.length);
  limit("sidedefs", map.sides.length);
  limit("sectors", doc.sectors.length);
  doc.sectors.forEach((s, i) => {
    int16(`$.sectors[${i}].floor`, "floor height", s.floor);
    int16(`$.sectors[${i}].ceiling`, "ceiling height", s.ceiling);
    int16(`$.sectors[${i}].special`, "special", s.special ?? 0);
    int16(`$.sectors[${i}].tag`, "tag", s.tag ?? 0);
    if (map.floorFlats[i].length > 8) add(`$.sectors[${i}].floorMaterial`, `flat name "${map.floorFlats[i]}" is longer than 8 characters`);
    if (map.ceilingFlats[i].length > 8) add(`$.sectors[${i}].ceilingMaterial`, `flat name "${map.ceilingFlats[i]}" is longer than 8 characters`);
  });
  map.lines.forEach((line) => {
    if (line.args && line.args.some((a) => a !== 0)) add(`${line.path}.args`, `special arguments (Hexen style) do not exist in the Doom format`);
    if (line.flags > 0xffff) add(`${line.path}.flags`, `flags ${line.flags} do not fit 16 bits`);
    int16(`${line.path}.special`, "special", line.special);
    int16(`${line.path}.tag`, "tag", line.tag);
  });
  map.sides.forEach((s, i) => {
    const t = map.textures[i];
    for (const [slot, name] of Object.entries(t)) if (name.length > 8) add(`${s.path}.${slot}`, `texture name "${name}" is longer than 8 characters`);
    int16(`${s.path}.offsetX`, "x offset", s.side?.offsetX ?? 0);
    int16(`${s.path}.offsetY`, "y offset", s.side?.offsetY ?? 0);
  });
  map.things.forEach((t) => {
    int16(`${t.path}.x`, "x", t.x);
    int16(`${t.path}.y`, "y", t.y);
    if (t.type > INT16_MAX) add(`${t.path}.type`, `Doom thing type ${t.type} is above 32767`);
    if (t.flags > 0xffff || t.flags < 0) add(`${t.path}.flags`, `flags ${t.flags} do not fit 16 bits`);
  });
  if (problems.length > 0) {
    throw new ExportError(
      `the level does not fit the Doom format (${problems.length === MAX_PROBLEMS ? "at least " : ""}${problems.length} problem(s); the first: ${problems[0].message}). ` +
        `UDMF (--format udmf) holds it.`,
      problems,
    );
  }
}

function thingsLump(map: DoomMap): Uint8Array {
  const out = new Uint8Array(map.things.length * 10);
  const view = new DataView(out.buffer);
  map.things.forEach((t, i) => {
    const at = i * 10;
    view.setInt16(at, t.x, true);
    view.setInt16(at + 2, t.y, true);
    view.setInt16(at + 4, t.angle, true);
    view.setInt16(at + 6, t.type, true);
    view.setUint16(at + 8, t.flags, true);
  });
  return out;
}

function linedefsLump(map: DoomMap): Uint8Array {
  const out = new Uint8Array(map.lines.length * 14);
  const view = new DataView(out.buffer);
  map.lines.forEach((line, i) => {
    const at = i * 14;
    view.setUint16(at, line.v1, true);
    view.setUint16(at + 2, line.v2, true);
    view.setUint16(at + 4, line.flags, true);
    view.setInt16(at + 6, line.special, true);
    view.setInt16(at + 8, line.tag, true);
    view.setInt16(at + 10, map.sideOf[i * 2], true);
    view.setInt16(at + 12, map.sideOf[i * 2 + 1], true);
  });
  return out;
}

function sidedefsLump(map: DoomMap): Uint8Array {
  const out = new Uint8Array(map.sides.length * 30);
  const view = new DataView(out.buffer);
  map.sides.forEach((s, i) => {
    const at = i * 30;
    view.setInt16(at, s.side?.offsetX ?? 0, true);
    view.setInt16(at + 2, s.side?.offsetY ?? 0, true);
    writeName(out, at + 4, map.textures[i].upper);
    writeName(out, at + 12, map.textures[i].lower);
    writeName(out, at + 20, map.textures[i].middle);
    view.setInt16(at + 28, s.sector, true);
  });
  return out;
}

function sectorsLump(doc: LevelDocument, map: DoomMap): Uint8Array {
  const out = new Uint8Array(doc.sectors.length * 26);
  const view = new DataView(out.buffer);
  doc.sectors.forEach((s, i) => {
    const at = i * 26;
    view.setInt16(at, s.floor, true);
    view.setInt16(at + 2, s.ceiling, true);
    writeName(out, at + 4, map.floorFlats[i]);
    writeName(out, at + 12, map.ceilingFlats[i]);
    view.setInt16(at + 20, s.light, true);
    view.setInt16(at + 22, s.special ?? 0, true);
    view.setInt16(at + 24, s.tag ?? 0, true);
  });
  return out;
}

export type { DoomMap };
