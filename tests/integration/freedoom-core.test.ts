// All 68 Freedoom maps: import, validate (warnings allowed, no errors), pack,
// load into the real wasm core, and locate random points, checked against an
// independent brute-force test on points away from edges.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { importMap, listMaps } from "../../web/src/import/index";
import { packLevel, validateLevel, type LevelDocument } from "../../web/src/level/index";
import { loadCoreNode } from "../../web/src/core/node";
import type { Core } from "../../web/src/core/core";

const WADS = ["/usr/share/games/doom/freedoom1.wad", "/usr/share/games/doom/freedoom2.wad"];
const POINTS_PER_MAP = 300;

interface Segment {
  ax: number;
  ay: number;
  bx: number;
  by: number;
}

function sectorSegments(doc: LevelDocument): Segment[][] {
  return doc.sectors.map((sector) => {
    const segments: Segment[] = [];
    for (const polygon of sector.polygons)
      for (const loop of [polygon.outer, ...polygon.holes])
        for (let i = 0; i < loop.length; i++) {
          const a = doc.vertices[loop[i]],
            b = doc.vertices[loop[(i + 1) % loop.length]];
          segments.push({ ax: a.x, ay: a.y, bx: b.x, by: b.y });
        }
    return segments;
  });
}

/** Even-odd over the sector's segments (a plain crossing count in doubles, independent of the core's code). */
function inside(segments: Segment[], x: number, y: number): boolean {
  let odd = false;
  for (const s of segments) {
    if (s.ay > y !== s.by > y && x < ((s.bx - s.ax) * (y - s.ay)) / (s.by - s.ay) + s.ax) odd = !odd;
  }
  return odd;
}

function nearEdge(all: Segment[], x: number, y: number, margin: number): boolean {
  for (const s of all) {
    if (Math.max(s.ax, s.bx) + margin < x || Math.min(s.ax, s.bx) - margin > x) continue;
    if (Math.max(s.ay, s.by) + margin < y || Math.min(s.ay, s.by) - margin > y) continue;
    const dx = s.bx - s.ax,
      dy = s.by - s.ay;
    const len2 = dx * dx + dy * dy;
    const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - s.ax) * dx + (y - s.ay) * dy) / len2));
    if (Math.hypot(x - (s.ax + t * dx), y - (s.ay + t * dy)) < margin) return true;
  }
  return false;
}

function area(segments: Segment[]): number {
  let sum = 0;
  for (const s of segments) sum += s.ax * s.by - s.bx * s.ay;
  return Math.abs(sum) / 2;
}

let core: Core;

for (const wadPath of WADS) {
  const wad = new Uint8Array(readFileSync(wadPath));
  const maps = listMaps(wad);
  describe(wadPath, () => {
    it("has the expected number of maps", () => {
      expect(maps.length).toBe(wadPath.endsWith("freedoom1.wad") ? 36 : 32);
    });

    for (const map of maps) {
      it(`${map.name} imports, validates, loads into the core and locates like brute force`, async () => {
        core ??= await loadCoreNode();
        const { document } = importMap(wad, map.name);
        const { problems } = validateLevel(document);
        const errors = problems.filter((p) => p.severity === "error");
        expect(errors.slice(0, 5), `${map.name}: ${errors.length} validation errors`).toEqual([]);

        const level = core.loadLevel(packLevel(document));
        try {
          expect(level.sectorCount).toBe(document.sectors.length);
          const perSector = sectorSegments(document);
          const all = perSector.flat();
          const areas = perSector.map(area);
          const xs = document.vertices.map((v) => v.x),
            ys = document.vertices.map((v) => v.y);
          const minX = Math.min(...xs),
            maxX = Math.max(...xs),
            minY = Math.min(...ys),
            maxY = Math.max(...ys);
          let seed = 99 + map.name.length;
          const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
          let checked = 0,
            insideCount = 0;
          for (let attempt = 0; checked < POINTS_PER_MAP && attempt < POINTS_PER_MAP * 20; attempt++) {
            const x = minX + random() * (maxX - minX),
              y = minY + random() * (maxY - minY);
            if (nearEdge(all, x, y, 0.5)) continue;
            checked++;
            let expected = -1;
            for (let s = 0; s < perSector.length; s++) {
              if (inside(perSector[s], x, y) && (expected < 0 || areas[s] < areas[expected])) expected = s;
            }
            const answer = level.sectorAt(x, y);
            if (expected >= 0) {
              insideCount++;
              // Equal-area ties may go to either sector; the core picks the lowest index.
              if (answer !== expected) expect(areas[answer], `${map.name} (${x}, ${y})`).toBe(areas[expected]);
            } else expect(answer, `${map.name} (${x}, ${y})`).toBe(-1);
          }
          expect(checked).toBe(POINTS_PER_MAP);
          expect(insideCount).toBeGreaterThan(0);
        } finally {
          level.destroy();
        }
      });
    }
  });
}
