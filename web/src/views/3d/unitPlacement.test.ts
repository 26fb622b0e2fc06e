// Where the 3D view puts units: the matrices match three.js's conventions (map
// x -> x, height -> y, map y -> -z; the nose points along the heading), units
// stand on the floor of their sector, and preview units glide between ticks.
import * as THREE from "three";
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../../level/create";
import { STATE_STRIDE, StateField, UnitState, type PreviewFrame } from "../../engine/frames";
import {
  COLOR_STRIDE,
  MATRIX_STRIDE,
  UNIT_COLORS,
  documentUnitCount,
  placeDocumentUnits,
  placePreviewUnits,
  readUnitMatrix,
  writeUnitMatrix,
} from "./unitPlacement";

/** Map coordinates (x, y, height) of a point of the unit cylinder under unit i's matrix. */
function mapPoint(matrices: Float32Array, i: number, local: [number, number, number]) {
  const m = new THREE.Matrix4().fromArray(matrices, i * MATRIX_STRIDE);
  const p = new THREE.Vector3(...local).applyMatrix4(m);
  return { x: p.x, y: -p.z, height: p.y };
}

describe("unit matrices", () => {
  it("stand the cylinder on the floor at the map point, scaled to radius and height, its nose along the heading", () => {
    const out = new Float32Array(2 * MATRIX_STRIDE);
    writeUnitMatrix(out, 1, 100, 50, 16, Math.PI / 2, 12, 40);
    const feet = mapPoint(out, 1, [0, 0, 0]);
    expect(feet.x).toBeCloseTo(100, 4);
    expect(feet.y).toBeCloseTo(50, 4);
    expect(feet.height).toBeCloseTo(16, 4);
    const head = mapPoint(out, 1, [0, 1, 0]);
    expect(head.height).toBeCloseTo(56, 4);
    // Facing +y on the map (a quarter turn counter-clockwise): the nose (+x local) is 12 units north.
    const nose = mapPoint(out, 1, [1, 0, 0]);
    expect(nose.x).toBeCloseTo(100, 4);
    expect(nose.y).toBeCloseTo(62, 4);
    expect(readUnitMatrix(out, 1)).toMatchObject({ x: 100, y: 50, floor: 16, radius: expect.closeTo(12, 4), height: 40 });
    expect(readUnitMatrix(out, 1).heading).toBeCloseTo(Math.PI / 2, 5);
  });
});

describe("document units", () => {
  it("places each unit thing on the floor of the sector it is in, with its radius and height", () => {
    const doc = createRoomLevel();
    doc.sectors[1].floor = 24;
    doc.things.push(
      { x: 64, y: 64, angle: 90, type: "unit" },
      { x: 460, y: 200, angle: 0, type: "unit", unit: { hardRadius: 20, height: 70 } },
      { x: 900, y: 900, angle: 0, type: "unit" },
    );
    expect(documentUnitCount(doc)).toBe(3); // the player start is not a unit
    const matrices = new Float32Array(3 * MATRIX_STRIDE),
      colors = new Float32Array(3 * COLOR_STRIDE);
    expect(placeDocumentUnits(doc, matrices, colors)).toBe(3);
    expect(readUnitMatrix(matrices, 0)).toMatchObject({ x: 64, y: 64, floor: doc.sectors[0].floor, radius: 16, height: 56 });
    expect(readUnitMatrix(matrices, 0).heading).toBeCloseTo(Math.PI / 2, 5);
    expect(readUnitMatrix(matrices, 1)).toMatchObject({ x: 460, y: 200, floor: 24, radius: 20, height: 70 });
    expect(readUnitMatrix(matrices, 2).floor).toBe(0); // outside every sector
    expect(Array.from(colors.subarray(0, 3))).toEqual(Array.from(new Float32Array(UNIT_COLORS.start)));
  });
});

describe("preview units", () => {
  function frame(previous: number[][], states: number[][]): PreviewFrame {
    const pack = (rows: number[][]) => {
      const out = new Float64Array(rows.length * STATE_STRIDE);
      rows.forEach(([x, y, heading, sector, state], i) => {
        out.set([x, y, heading, 0, state, sector, 0, i + 1], i * STATE_STRIDE);
      });
      return out;
    };
    return {
      tick: 10,
      oldest: 0,
      latest: 10,
      playing: true,
      speed: 1,
      stepped: 1,
      states: pack(states),
      previous: pack(previous),
      things: new Int32Array([1, 2]),
      overlays: null,
      inspection: null,
      stepMs: 0,
      snapshot: null,
      surfaces: new Float64Array(0),
      lights: new Float64Array(0),
      characters: new Float64Array(0),
    };
  }

  it("interpolates positions and headings (the short way round) and stands on the core's sector", () => {
    const doc = createRoomLevel();
    doc.sectors[1].floor = 24;
    doc.things.push({ x: 0, y: 0, angle: 0, type: "unit" }, { x: 0, y: 0, angle: 0, type: "unit", unit: { hardRadius: 10 } });
    const f = frame(
      [
        [100, 100, 3.0, 0, UnitState.Moving],
        [300, 40, 0, 1, UnitState.Moving],
      ],
      [
        [110, 120, -3.0, 0, UnitState.Moving],
        [300, 40, 0, 1, UnitState.ReachedGoal],
      ],
    );
    const matrices = new Float32Array(2 * MATRIX_STRIDE),
      colors = new Float32Array(2 * COLOR_STRIDE);
    expect(placePreviewUnits(doc, f, 0.5, matrices, colors)).toBe(2);
    const a = readUnitMatrix(matrices, 0);
    expect(a.x).toBeCloseTo(105, 4);
    expect(a.y).toBeCloseTo(110, 4);
    // From 3.0 to -3.0 through pi, not through 0.
    expect(Math.abs(Math.abs(a.heading) - Math.PI)).toBeLessThan(1e-3);
    const b = readUnitMatrix(matrices, 1);
    expect(b).toMatchObject({ x: 300, y: 40, floor: 24, radius: 10 });
    expect(Array.from(colors.subarray(3, 6))).toEqual(Array.from(new Float32Array(UNIT_COLORS.arrived)));
    // alpha 1: the current tick.
    placePreviewUnits(doc, f, 1, matrices, colors);
    expect(readUnitMatrix(matrices, 0).x).toBeCloseTo(110, 4);
    expect(f.states[StateField.X]).toBe(110);
  });
});
