// import(export(doc)) gives the document back: geometry, sector and edge properties,
// sides and things, for a level drawn in the editor and freedoom2 MAP01 and MAP12, in
// both WAD formats. Split vertices from the node builder are the only extra vertices,
// and no loop uses them.

import { existsSync, readFileSync } from "node:fs";
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../../web/src/core/core";
import { loadCoreNode } from "../../web/src/core/node";
import { exportWad, ExportError, type ExportOptions } from "../../web/src/doom/index";
import { importMap } from "../../web/src/import/index";
import { loadLevel, type LevelDocument, type Side } from "../../web/src/level/index";
import { triangulatePolygon } from "../../web/src/level/triangulate";

const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

function sample(name: string): LevelDocument {
  const { document } = loadLevel(readFileSync(new URL(`../../public/levels/${name}`, import.meta.url), "utf8"));
  if (!document) throw new Error(`${name} does not load`);
  return document;
}

/** Each sector's loops as a sorted list of directed edges "from>to" (loop start and order do not matter). */
function sectorEdges(doc: LevelDocument): string[][] {
  return doc.sectors.map((s) =>
    s.polygons
      .flatMap((p) => [p.outer, ...p.holes])
      .flatMap((loop) => loop.map((v, i) => `${v}>${loop[(i + 1) % loop.length]}`))
      .sort(),
  );
}

/** Edge records by unordered pair, turned so that a < b (front and back swapped with it). */
function edgesByPair(doc: LevelDocument, portals: Set<string>): Map<string, unknown> {
  const out = new Map<string, unknown>();
  const side = (s: Side | undefined) => (s && Object.keys(s).length > 0 ? s : undefined);
  for (const e of doc.edges) {
    const turned = e.a > e.b;
    const key = turned ? `${e.b}-${e.a}` : `${e.a}-${e.b}`;
    // The two-sided flag is set from the sides on export (Doom needs it to match).
    const flags = portals.has(key) ? e.flags | 4 : e.flags & ~4;
    out.set(key, { flags, special: e.special, tag: e.tag, front: side(turned ? e.back : e.front), back: side(turned ? e.front : e.back), args: e.args });
  }
  return out;
}

function portalPairs(doc: LevelDocument): Set<string> {
  const seen = new Map<string, number>();
  for (const loops of sectorEdges(doc))
    for (const edge of loops) {
      const [a, b] = edge.split(">").map(Number);
      const key = a < b ? `${a}-${b}` : `${b}-${a}`;
      seen.set(key, (seen.get(key) ?? 0) + 1);
    }
  return new Set([...seen].filter(([, n]) => n === 2).map(([k]) => k));
}

function roundTrip(doc: LevelDocument, options: ExportOptions & { map: string }) {
  const exported = exportWad(doc, core, options);
  const { document: back } = importMap(exported.bytes, options.map);
  return { exported, back };
}

function expectSameLevel(doc: LevelDocument, back: LevelDocument, materials: (m: string, which: "floor" | "ceiling") => string = (m) => m): void {
  // Vertices keep their indices; any extra ones are split vertices that no loop uses.
  expect(back.vertices.slice(0, doc.vertices.length)).toEqual(doc.vertices);
  const used = new Set(back.sectors.flatMap((s) => s.polygons.flatMap((p) => [p.outer, ...p.holes].flat())));
  for (let i = doc.vertices.length; i < back.vertices.length; i++) expect(used.has(i)).toBe(false);

  expect(sectorEdges(back)).toEqual(sectorEdges(doc));
  expect(
    back.sectors.map((s) => ({
      floor: s.floor,
      ceiling: s.ceiling,
      light: s.light,
      floorMaterial: s.floorMaterial,
      ceilingMaterial: s.ceilingMaterial,
      tag: s.tag ?? 0,
      special: s.special ?? 0,
    })),
  ).toEqual(
    doc.sectors.map((s) => ({
      floor: s.floor,
      ceiling: s.ceiling,
      light: s.light,
      floorMaterial: materials(s.floorMaterial, "floor"),
      ceilingMaterial: materials(s.ceilingMaterial, "ceiling"),
      tag: s.tag ?? 0,
      special: s.special ?? 0,
    })),
  );
  const portals = portalPairs(doc);
  const original = edgesByPair(doc, portals);
  const returned = edgesByPair(back, portals);
  for (const [key, record] of original) expect(returned.get(key), `edge ${key}`).toEqual(record);

  const doomThings = doc.things.filter((t) => t.type === "player-start" || t.type.startsWith("doom:"));
  expect(back.things).toEqual(doomThings.map((t) => ({ x: t.x, y: t.y, angle: t.angle, type: t.type, flags: t.flags ?? 7 })));
}

describe("a level drawn in the editor (courtyard)", () => {
  const doc = sample("courtyard.json");

  it("comes back from a Doom-format WAD with its geometry, heights and player start", () => {
    const { exported, back } = roundTrip(doc, { map: "MAP01", defaultTextures: "never" });
    const defaults = { floor: "FLOOR4_8", ceiling: "CEIL3_5" };
    expectSameLevel(doc, back, (m, which) => (m.startsWith("#") ? defaults[which] : m));
    // Every edge of a loop became a linedef: the reimport has a record for each.
    const pairs = new Set(
      sectorEdges(doc).flatMap((loops) =>
        loops.map((e) =>
          e
            .split(">")
            .map(Number)
            .sort((a, b) => a - b)
            .join("-"),
        ),
      ),
    );
    expect(new Set(back.edges.map((e) => [e.a, e.b].sort((a, b) => a - b).join("-")))).toEqual(pairs);
    expect(exported.report.nodes!.subsectors).toBe(exported.report.nodes!.nodes + 1);
  });

  it("reports what does not travel: units and props", () => {
    const { report } = exportWad(doc, core, { map: "MAP01" });
    const units = doc.things.filter((t) => t.type === "unit").length;
    expect(report.notExported.join("\n")).toContain(`${units} unit(s)`);
    expect(report.notExported.join("\n")).toContain("prop(s)");
    expect(report.changed.join("\n")).toContain("colour");
  });

  it("gives walls a default texture when the level names none", () => {
    const { back } = roundTrip(doc, { map: "MAP01" });
    const walls = back.edges.filter((e) => !e.back);
    expect(walls.length).toBeGreaterThan(0);
    for (const e of walls) expect(e.front?.middle).toBe("STARTAN3");
  });

  it("comes back from a UDMF WAD the same way", () => {
    const { back } = roundTrip(doc, { map: "MAP01", format: "udmf", defaultTextures: "never" });
    const defaults = { floor: "FLOOR4_8", ceiling: "CEIL3_5" };
    expectSameLevel(doc, back, (m, which) => (m.startsWith("#") ? defaults[which] : m));
  });
});

describe("what does not fit the Doom format", () => {
  it("names the element and the value, and UDMF takes it", () => {
    const doc = structuredClone(sample("two-rooms.json"));
    doc.vertices[2] = { x: 40000, y: doc.vertices[2].y };
    doc.edges.push({ a: 1, b: 0, flags: 0, special: 0, tag: 0, front: { middle: "AVERYLONGNAME" } }); // sector 0 runs 0→1: the front of 1→0
    let error: unknown;
    try {
      exportWad(doc, core, { map: "MAP01" });
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(ExportError);
    const messages = (error as ExportError).problems.map((p) => p.message);
    expect(messages).toContain("$.vertices[2].x: x 40000 is outside the Doom format's -32768..32767");
    expect(messages.some((m) => m.includes('texture name "AVERYLONGNAME" is longer than 8 characters'))).toBe(true);
    expect((error as ExportError).message).toContain("--format udmf");
    const { back } = roundTrip(doc, { map: "MAP01", format: "udmf" });
    expect(back.vertices[2].x).toBe(40000);
  });

  it("refuses a bad map name", () => {
    expect(() => exportWad(sample("two-rooms.json"), core, { map: "MAP 1" })).toThrow(/not a WAD lump name/);
  });
});

describe.skipIf(!existsSync(FREEDOOM2))("freedoom2 maps", () => {
  const wad = existsSync(FREEDOOM2) ? new Uint8Array(readFileSync(FREEDOOM2)) : new Uint8Array(0);
  for (const map of ["MAP01", "MAP12"]) {
    it(`${map} comes back the same from a Doom-format WAD, doors and switches included`, () => {
      const doc = importMap(wad, map).document;
      const { exported, back } = roundTrip(doc, { map });
      expectSameLevel(doc, back);
      expect(exported.report.changed).toEqual([]);
      expect(back.edges.filter((e) => e.special !== 0).length).toBe(doc.edges.filter((e) => e.special !== 0).length);
      expect(back.edges.filter((e) => e.special !== 0).length).toBeGreaterThan(5);
    });
  }
  it("MAP01 comes back the same from a UDMF WAD", () => {
    const doc = importMap(wad, "MAP01").document;
    const { back } = roundTrip(doc, { map: "MAP01", format: "udmf" });
    expectSameLevel(doc, back);
  });
});

/** Walks the exported NODES from the root (the last node) as Doom does; returns the sector of the subsector found. */
function sectorByTree(wad: Uint8Array, x: number, y: number): number {
  const view = new DataView(wad.buffer, wad.byteOffset, wad.byteLength);
  const lumps = new Map<string, { offset: number; size: number }>();
  const count = view.getInt32(4, true),
    directory = view.getInt32(8, true);
  for (let i = 0; i < count; i++) {
    const entry = directory + 16 * i;
    const name = String.fromCharCode(...wad.subarray(entry + 8, entry + 16)).replace(/\0.*$/, "");
    lumps.set(name, { offset: view.getInt32(entry, true), size: view.getInt32(entry + 4, true) });
  }
  const at = (lump: string, record: number, size: number, field: number) => lumps.get(lump)!.offset + record * size + field;
  const nodeCount = lumps.get("NODES")!.size / 28;
  let child = nodeCount - 1;
  for (let steps = 0; steps <= nodeCount; steps++) {
    const nx = view.getInt16(at("NODES", child, 28, 0), true),
      ny = view.getInt16(at("NODES", child, 28, 2), true);
    const dx = view.getInt16(at("NODES", child, 28, 4), true),
      dy = view.getInt16(at("NODES", child, 28, 6), true);
    const front = dy * (x - nx) - dx * (y - ny) > 0;
    const next = view.getUint16(at("NODES", child, 28, front ? 24 : 26), true);
    if (next & 0x8000) {
      const firstSeg = view.getInt16(at("SSECTORS", next & 0x7fff, 4, 2), true);
      const line = view.getInt16(at("SEGS", firstSeg, 12, 6), true);
      const side = view.getInt16(at("SEGS", firstSeg, 12, 8), true);
      const sidedef = view.getInt16(at("LINEDEFS", line, 14, side === 0 ? 10 : 12), true);
      return view.getInt16(at("SIDEDEFS", sidedef, 30, 28), true);
    }
    child = next;
  }
  throw new Error("the tree has a cycle");
}

describe.skipIf(!existsSync(FREEDOOM2))("the core's BSP tree on freedoom2 MAP12", () => {
  it("finds a point inside every sector in a subsector of that sector", () => {
    const doc = importMap(new Uint8Array(readFileSync(FREEDOOM2)), "MAP12").document;
    const wad = exportWad(doc, core, { map: "MAP12" }).bytes;
    let checked = 0;
    doc.sectors.forEach((sector, s) => {
      for (const polygon of sector.polygons) {
        // The centroid of the polygon's largest triangle lies inside the sector, off every wall.
        const loops = [polygon.outer, ...polygon.holes];
        const coords = loops.flatMap((loop) => loop.flatMap((v) => [doc.vertices[v].x, doc.vertices[v].y]));
        const starts: number[] = [];
        let n = 0;
        for (const loop of loops.slice(0, -1)) starts.push((n += loop.length));
        const triangles = triangulatePolygon(coords, starts) ?? [];
        let best = { area: 0, x: 0, y: 0 };
        for (let t = 0; t < triangles.length; t += 3) {
          const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]].map((i) => ({ x: coords[2 * i], y: coords[2 * i + 1] }));
          const area = Math.abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
          if (area > best.area) best = { area, x: (a.x + b.x + c.x) / 3, y: (a.y + b.y + c.y) / 3 };
        }
        if (best.area < 64) continue; // a sliver: its centroid may be within rounding of a wall
        expect(sectorByTree(wad, best.x, best.y), `sector ${s} at (${best.x}, ${best.y})`).toBe(s);
        checked++;
      }
    });
    expect(checked).toBeGreaterThan(1500);
  });
});
