// Imports every map of the Debian freedoom package's freedoom1.wad and freedoom2.wad
// and checks the documents against the WAD's own records, read here independently.

import { existsSync, readFileSync } from "node:fs";
import { afterAll, describe, expect, it } from "vitest";
import { importMap, listMaps, type ImportWarning, type MapEntry } from "../../web/src/import/index";
import { compileLevelScripts, renderCompile } from "../../web/src/script/index";
import { validateLevel } from "../../web/src/level/validate";
import type { LevelDocument, Problem } from "../../web/src/level/types";

const WAD_DIR = "/usr/share/games/doom";
const WADS = ["freedoom1.wad", "freedoom2.wad"];

/**
 * Sectors the importer keeps with no polygons although sidedefs refer to them, because
 * their lines enclose no area. Each one must come with an importer warning, and it is
 * the only validation error allowed (validate.ts rejects sectors with no polygons).
 */
const KNOWN_EMPTY_SECTORS = ["freedoom1.wad E3M6 sector 110"];

interface WadRecords {
  vertices: Array<[number, number]>;
  linedefs: Array<{ v1: number; v2: number; flags: number; special: number; tag: number; front: number; back: number }>;
  sidedefSectors: number[];
  sectorCount: number;
}

/** Reads the map's records straight from the lumps, without the importer. */
function readRecords(bytes: Uint8Array, map: MapEntry): WadRecords {
  const view = (name: string) => {
    const lump = map.lumps.get(name)!;
    return { view: new DataView(bytes.buffer, bytes.byteOffset + lump.offset, lump.size), size: lump.size };
  };
  const v = view("VERTEXES");
  const vertices: Array<[number, number]> = [];
  for (let at = 0; at < v.size; at += 4) vertices.push([v.view.getInt16(at, true), v.view.getInt16(at + 2, true)]);
  const l = view("LINEDEFS");
  const linedefs: WadRecords["linedefs"] = [];
  for (let at = 0; at < l.size; at += 14) {
    const side = (o: number) => (l.view.getUint16(at + o, true) === 0xffff ? -1 : l.view.getUint16(at + o, true));
    linedefs.push({
      v1: l.view.getUint16(at, true),
      v2: l.view.getUint16(at + 2, true),
      flags: l.view.getUint16(at + 4, true),
      special: l.view.getUint16(at + 6, true),
      tag: l.view.getUint16(at + 8, true),
      front: side(10),
      back: side(12),
    });
  }
  const s = view("SIDEDEFS");
  const sidedefSectors: number[] = [];
  for (let at = 0; at < s.size; at += 30) sidedefSectors.push(s.view.getUint16(at + 28, true));
  return { vertices, linedefs, sidedefSectors, sectorCount: map.lumps.get("SECTORS")!.size / 26 };
}

const warningTotals = new Map<string, number>();
const problemTotals = new Map<string, number>();
/** Per WAD: door and lift linedefs translated and in all, and linedefs per special translated / left. */
const specialTotals = new Map<string, { translated: number; total: number; done: Map<number, number>; left: Map<number, number> }>();
let mapCount = 0;

function count(totals: Map<string, number>, key: string): void {
  totals.set(key, (totals.get(key) ?? 0) + 1);
}

afterAll(() => {
  if (mapCount === 0) return;
  const show = (totals: Map<string, number>) =>
    [...totals]
      .sort((a, b) => b[1] - a[1])
      .map(([k, n]) => `  ${k}: ${n}`)
      .join("\n");
  console.log(`freedoom import over ${mapCount} maps\nimporter warnings:\n${show(warningTotals)}\nvalidation problems:\n${show(problemTotals)}`);
  for (const [wad, t] of specialTotals) {
    const list = (m: Map<number, number>) =>
      [...m]
        .sort((a, b) => b[1] - a[1] || a[0] - b[0])
        .map(([s, n]) => `${s}:${n}`)
        .join(" ");
    console.log(`${wad} door and lift linedefs translated: ${t.translated} of ${t.total}\n  translated: ${list(t.done)}\n  left: ${list(t.left)}`);
  }
});

const available = WADS.every((wad) => existsSync(`${WAD_DIR}/${wad}`));

describe.skipIf(!available)("freedoom import", () => {
  const wads = WADS.map((name) => ({ name, bytes: new Uint8Array(readFileSync(`${WAD_DIR}/${name}`)) }));

  it("lists the 68 maps", () => {
    const maps = wads.flatMap((wad) => listMaps(wad.bytes).map((m) => `${wad.name} ${m.name} ${m.format}`));
    expect(maps).toHaveLength(68);
    expect(maps.filter((m) => m.endsWith(" doom"))).toHaveLength(68);
  });

  it("gives every map the title its WAD's DEHACKED lump names it by, each title its own", () => {
    for (const wad of wads) {
      const titles = listMaps(wad.bytes).map((m) => m.title ?? "");
      expect(titles.filter((t) => t === "")).toEqual([]);
      expect(new Set(titles).size).toBe(titles.length);
    }
  });

  for (const wad of wads) {
    for (const map of listMaps(wad.bytes)) {
      it(`${wad.name} ${map.name}`, () => {
        mapCount++;
        const { document, warnings, specials } = importMap(wad.bytes, map.name);
        for (const w of warnings) count(warningTotals, w.code);

        // Doors and lifts (web/src/import/specials.ts): the generated script compiles clean against the map.
        const totals = specialTotals.get(wad.name) ?? { translated: 0, total: 0, done: new Map(), left: new Map() };
        specialTotals.set(wad.name, totals);
        totals.translated += specials.doorAndLiftLines.translated;
        totals.total += specials.doorAndLiftLines.total;
        for (const c of specials.translated) totals.done.set(c.special, (totals.done.get(c.special) ?? 0) + c.count);
        for (const c of specials.left) totals.left.set(c.special, (totals.left.get(c.special) ?? 0) + c.count);
        expect(document.scripts.map((s) => s.name)).toEqual(specials.translated.length ? ["doom-specials"] : []);
        const compiled = compileLevelScripts(document);
        expect(renderCompile(compiled)).toBe("");
        const records = readRecords(wad.bytes, map);
        checkAgainstWad(`${wad.name} ${map.name}`, document, warnings, records);

        if (wad.name === "freedoom2.wad" && map.name === "MAP12") {
          expect(document.sectors).toHaveLength(1692);
          expect(document.edges).toHaveLength(10884);
        }

        // Validation (web/src/level/validate.ts): no errors; the known empty sectors are warnings.
        const { problems } = validateLevel(JSON.parse(JSON.stringify(document)));
        for (const p of problems) count(problemTotals, `${p.severity}:${p.code}`);
        const errors = problems.filter((p: Problem) => p.severity === "error");
        expect(errors.map((p) => `${p.path}: ${p.message}`)).toEqual([]);
        const empty = problems.filter((p) => p.code === "empty-sector").map((p) => /^\$\.sectors\[(\d+)\]/.exec(p.path)![1]);
        expect(empty.map((s) => `${wad.name} ${map.name} sector ${s}`).filter((s) => !KNOWN_EMPTY_SECTORS.includes(s))).toEqual([]);

        // Packing and loading into the wasm core: tests/integration/freedoom-core.test.ts.
      });
    }
  }
});

function checkAgainstWad(label: string, document: LevelDocument, warnings: ImportWarning[], records: WadRecords): void {
  // Sectors: one per SECTORS record, in order.
  expect(document.sectors).toHaveLength(records.sectorCount);

  // Vertices: every WAD vertex, coordinates exactly as stored.
  expect(document.vertices).toHaveLength(records.vertices.length);
  records.vertices.forEach(([x, y], i) => {
    if (document.vertices[i].x !== x || document.vertices[i].y !== y) {
      throw new Error(`${label}: vertex ${i} is (${document.vertices[i].x}, ${document.vertices[i].y}), WAD says (${x}, ${y})`);
    }
  });

  // Edges: each record matches the next usable linedef, in order (skipped ones are warned about).
  const skipped = new Set(
    warnings.filter((w) => w.code === "zero-length-linedef" || w.code === "bad-vertex-index" || w.code === "duplicate-linedef").map((w) => w.index),
  );
  const usable = records.linedefs.filter((_, i) => !skipped.has(i));
  expect(document.edges).toHaveLength(usable.length);
  const position = (v: number) => `${records.vertices[v][0]},${records.vertices[v][1]}`;
  document.edges.forEach((edge, i) => {
    const line = usable[i];
    const same =
      position(edge.a) === position(line.v1) &&
      position(edge.b) === position(line.v2) &&
      edge.flags === line.flags &&
      edge.special === line.special &&
      edge.tag === line.tag &&
      (edge.front !== undefined) === line.front >= 0 &&
      (edge.back !== undefined) === line.back >= 0;
    if (!same) throw new Error(`${label}: edge record ${i} ${JSON.stringify(edge)} does not match linedef ${JSON.stringify(line)}`);
  });

  // Every sector that sidedefs refer to has a polygon, unless the importer says why not.
  const referenced = new Set(records.sidedefSectors);
  const emptyExplained = new Set(
    warnings.filter((w) => w.code === "self-referencing-sector" && /enclose no area/.test(w.message)).map((w) => Number(/sector (\d+)/.exec(w.message)![1])),
  );
  for (const s of referenced) {
    if (document.sectors[s].polygons.length > 0) continue;
    const [wadName, mapName] = label.split(" ");
    expect(
      emptyExplained.has(s) && KNOWN_EMPTY_SECTORS.includes(`${wadName} ${mapName} sector ${s}`),
      `${label}: sector ${s} has sidedefs but no polygon`,
    ).toBe(true);
  }

  // Loops never use a half-edge twice (within and across sectors).
  const used = new Set<number>();
  const n = document.vertices.length;
  document.sectors.forEach((sector, s) => {
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        for (let k = 0; k < loop.length; k++) {
          const key = loop[k] * n + loop[(k + 1) % loop.length];
          if (used.has(key)) throw new Error(`${label}: sector ${s} reuses edge ${loop[k]} → ${loop[(k + 1) % loop.length]}`);
          used.add(key);
        }
      }
    }
  });
}
