// The 3D view draws the heights a running world's movers have moved: the moved sector and
// its neighbours (whose portal walls face it) are rebuilt at those heights, nothing else.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../../level/create";
import { MOVED_SURFACE_STRIDE } from "../../engine/frames";
import { LevelScene } from "./levelScene";
import { changedSectors, movedHeights, withMovedHeights } from "./movedSurfaces";

/** A frame's surfaces: (sector, surface 0 floor / 1 ceiling, height, moving) records. */
const surfaces = (...records: number[][]) => new Float64Array(records.flat());

describe("moved surfaces in the 3D view", () => {
  it("draws a lowered ceiling and the upper wall it opens on the neighbour's side", () => {
    const doc = createRoomLevel(); // west room 0 (ceiling 128), east room 1 (floor 16, ceiling 128), one portal
    const scene = new LevelScene();
    scene.update(doc);
    expect(scene.all[0].surfaces.some((r) => r.kind === "upper")).toBe(false);

    const moved = movedHeights(surfaces([1, 1, 40, 1]), doc.sectors.length);
    expect(moved.get(1)).toEqual({ ceiling: 40 });
    const drawn = withMovedHeights(doc, moved);
    expect(drawn.sectors[1].ceiling).toBe(40);
    expect(doc.sectors[1].ceiling).toBe(128); // the document is not touched
    expect(changedSectors(new Map(), moved)).toEqual([1]);
    const rebuilt = scene.updateHeights(drawn, changedSectors(new Map(), moved));
    expect(rebuilt).toEqual([0, 1]);
    // The west room now shows the wall from the east ceiling (40) up to its own (128).
    const upper = scene.all[0].surfaces.find((r) => r.kind === "upper")!;
    expect(upper).toBeDefined();
    const heights = new Set<number>();
    const positions = scene.all[0].positions;
    const indices = scene.all[0].indices;
    for (let t = upper.firstTriangle; t < upper.firstTriangle + upper.triangleCount; t++) {
      for (let k = 0; k < 3; k++) heights.add(positions[3 * indices[3 * t + k] + 1]);
    }
    expect([...heights].sort((a, b) => a - b)).toEqual([40, 128]);
    // The east room's ceiling vertices are at 40.
    const ceiling = scene.all[1].surfaces.find((r) => r.kind === "ceiling")!;
    const v = scene.all[1].indices[3 * ceiling.firstTriangle];
    expect(scene.all[1].positions[3 * v + 1]).toBe(40);

    // Back to the document's heights when the world's movers are gone (a preview reset).
    const none = movedHeights(new Float64Array(0), doc.sectors.length);
    expect(changedSectors(moved, none)).toEqual([1]);
    scene.updateHeights(withMovedHeights(doc, none), changedSectors(moved, none));
    expect(scene.all[0].surfaces.some((r) => r.kind === "upper")).toBe(false);
  });

  it("ignores records of sectors the document does not have, and keeps unmoved surfaces", () => {
    const doc = createRoomLevel();
    const moved = movedHeights(surfaces([0, 0, 8, 0], [7, 1, 0, 1]), doc.sectors.length);
    expect([...moved.keys()]).toEqual([0]);
    const drawn = withMovedHeights(doc, moved);
    expect(drawn.sectors[0].floor).toBe(8);
    expect(drawn.sectors[0].ceiling).toBe(doc.sectors[0].ceiling);
    expect(surfaces([0, 0, 8, 0]).length).toBe(MOVED_SURFACE_STRIDE);
  });

  it("draws a sector at the light a script set, rebuilding it only when the drawn level changes", () => {
    const doc = createRoomLevel();
    const scene = new LevelScene();
    scene.update(doc);
    const colorsBefore = [...scene.all[1].colors];
    // Sector 1 fading: 100.4 draws as 100; a sector the document lacks is left out.
    const lights = (level: number) => new Float64Array([1, level, 1, 9, 200, 0]);
    const lit = movedHeights(surfaces(), doc.sectors.length, lights(100.4));
    expect(lit.get(1)).toEqual({ light: 100 });
    expect(lit.has(9)).toBe(false);
    const drawn = withMovedHeights(doc, lit);
    expect(drawn.sectors[1].light).toBe(100);
    expect(drawn.sectors[0].light).toBe(doc.sectors[0].light);
    scene.updateHeights(drawn, changedSectors(new Map(), lit));
    // Darker than the document's light: the vertex colours of the lit sector changed.
    expect(doc.sectors[1].light).toBeGreaterThan(100);
    expect([...scene.all[1].colors]).not.toEqual(colorsBefore);
    // 100.2 still draws as 100: nothing to rebuild; 101 does.
    expect(changedSectors(lit, movedHeights(surfaces(), doc.sectors.length, lights(100.2)))).toEqual([]);
    expect(changedSectors(lit, movedHeights(surfaces(), doc.sectors.length, lights(101)))).toEqual([1]);
  });
});
