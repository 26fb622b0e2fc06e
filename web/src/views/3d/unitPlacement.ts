// Where the 3D view draws units, without three.js: one 4x4 matrix (column-major,
// as THREE.Matrix4.elements) and one colour per unit, written into flat arrays
// so a crowd costs no allocation per unit per frame. A unit is a unit cylinder
// (radius 1, height 1, standing on y = 0, its nose toward +x) scaled to its hard
// radius and height, turned to its heading, standing on the floor of its sector.
//
// Map to three.js coordinates as in the level meshes: map x -> x, height -> y,
// map y -> -z; a heading of angle a (counter-clockwise from +x on the map) is a
// rotation by a about +y.

import { pointInPolygon } from "../../level/geometry";
import { BoxGrid, GridLayout } from "../../level/boxGrid";
import { UNIT_DEFAULTS, type LevelDocument, type Polygon } from "../../level/types";
import { STATE_STRIDE, StateField, UNIT_CHARACTER_STRIDE, UNIT_GONE, UnitCharacterField, UnitState, type PreviewFrame } from "../../engine/frames";

export const MATRIX_STRIDE = 16;
export const COLOR_STRIDE = 3;
const DEGREES = Math.PI / 180;

/** Colours (linear RGB 0..1) by what a unit is doing. */
export const UNIT_COLORS = {
  /** A unit thing where it starts (no preview running). */
  start: [0.33, 0.62, 0.85],
  moving: [0.56, 0.83, 1.0],
  arrived: [0.49, 0.94, 0.66],
  failed: [1.0, 0.42, 0.42],
} as const;

/** Writes unit i's matrix: at (x, y) on the map, feet at `floor`, facing `heading` radians. */
export function writeUnitMatrix(out: Float32Array, i: number, x: number, y: number, floor: number, heading: number, radius: number, height: number): void {
  const c = Math.cos(heading),
    s = Math.sin(heading);
  const o = i * MATRIX_STRIDE;
  // Columns: the x axis (c, 0, -s) * r, the y axis (0, 1, 0) * h, the z axis (s, 0, c) * r, the translation.
  out[o] = c * radius;
  out[o + 1] = 0;
  out[o + 2] = -s * radius;
  out[o + 3] = 0;
  out[o + 4] = 0;
  out[o + 5] = height;
  out[o + 6] = 0;
  out[o + 7] = 0;
  out[o + 8] = s * radius;
  out[o + 9] = 0;
  out[o + 10] = c * radius;
  out[o + 11] = 0;
  out[o + 12] = x;
  out[o + 13] = floor;
  out[o + 14] = -y;
  out[o + 15] = 1;
}

/** A unit as drawn, read back from its matrix (the test API and tests). */
export interface UnitPose {
  x: number;
  y: number;
  /** Height of its feet (the floor it stands on), map units. */
  floor: number;
  /** Radians counter-clockwise from +x. */
  heading: number;
  radius: number;
  height: number;
}

/** Unit i's pose from the matrices writeUnitMatrix wrote. */
export function readUnitMatrix(matrices: ArrayLike<number>, i: number): UnitPose {
  const o = i * MATRIX_STRIDE;
  return {
    x: matrices[o + 12],
    y: -matrices[o + 14],
    floor: matrices[o + 13],
    heading: Math.atan2(-matrices[o + 2], matrices[o]),
    radius: Math.hypot(matrices[o], matrices[o + 2]),
    height: matrices[o + 5],
  };
}

function writeColor(out: Float32Array, i: number, color: readonly number[]): void {
  out[i * COLOR_STRIDE] = color[0];
  out[i * COLOR_STRIDE + 1] = color[1];
  out[i * COLOR_STRIDE + 2] = color[2];
}

/**
 * Finds the sector under a point through a grid of the polygons' bounding
 * boxes, each box's polygon tested only when the point is in the box: placing
 * a crowd, or MAP12's things, on a large level stays a quick pass. Where
 * polygons overlap, the first in document order wins.
 */
export class SectorFinder {
  private readonly polygons: Polygon[] = [];
  private readonly sectorOf: number[] = [];
  private readonly grid: BoxGrid;

  constructor(private readonly doc: LevelDocument) {
    doc.sectors.forEach((sector, s) => {
      for (const polygon of sector.polygons) {
        this.polygons.push(polygon);
        this.sectorOf.push(s);
      }
    });
    const n = this.polygons.length;
    const minX = new Float64Array(n),
      minY = new Float64Array(n),
      maxX = new Float64Array(n),
      maxY = new Float64Array(n);
    this.polygons.forEach((polygon, k) => {
      minX[k] = minY[k] = Infinity;
      maxX[k] = maxY[k] = -Infinity;
      for (const v of polygon.outer) {
        const p = doc.vertices[v];
        minX[k] = Math.min(minX[k], p.x);
        maxX[k] = Math.max(maxX[k], p.x);
        minY[k] = Math.min(minY[k], p.y);
        maxY[k] = Math.max(maxY[k], p.y);
      }
    });
    this.grid = BoxGrid.ofSegments(GridLayout.forSegments(minX, minY, maxX, maxY, n, 2, 256), minX, minY, maxX, maxY, n);
  }

  /** The sector whose floor is under (x, y), or -1. */
  at(x: number, y: number): number {
    let first = this.polygons.length;
    this.grid.query({ minX: x, minY: y, maxX: x, maxY: y }, (k) => {
      if (k < first && pointInPolygon(x, y, this.doc.vertices, this.polygons[k]) === "inside") first = k;
    });
    return first < this.polygons.length ? this.sectorOf[first] : -1;
  }
}

/** Floor height of sector s, 0 outside every sector. */
function floorOf(doc: LevelDocument, sector: number): number {
  return sector >= 0 && sector < doc.sectors.length ? doc.sectors[sector].floor : 0;
}

/** Units needed for the document's unit things. */
export function documentUnitCount(doc: LevelDocument): number {
  let n = 0;
  for (const thing of doc.things) if (thing.type === "unit") n++;
  return n;
}

/**
 * The document's unit things where they start; returns how many were written
 * (the arrays hold at least documentUnitCount(doc) units).
 */
export function placeDocumentUnits(doc: LevelDocument, matrices: Float32Array, colors: Float32Array): number {
  const sectors = new SectorFinder(doc);
  let n = 0;
  for (const thing of doc.things) {
    if (thing.type !== "unit") continue;
    const radius = thing.unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius;
    const height = thing.unit?.height ?? UNIT_DEFAULTS.height;
    const floor = floorOf(doc, sectors.at(thing.x, thing.y));
    writeUnitMatrix(matrices, n, thing.x, thing.y, floor, thing.angle * DEGREES, radius, height);
    writeColor(colors, n, UNIT_COLORS.start);
    n++;
  }
  return n;
}

/**
 * The preview's units at `alpha` (0..1) between the frame's previous tick and
 * its current one (as the plan view draws them), on the floor of the sector the
 * core has them in; returns how many were written (frame.things.length but for the
 * units a script removed and those drawn as their characters).
 */
export function placePreviewUnits(doc: LevelDocument, frame: PreviewFrame, alpha: number, matrices: Float32Array, colors: Float32Array): number {
  const s = frame.states,
    p = frame.previous;
  const blend = p.length >= s.length;
  const n = frame.things.length;
  // A unit playing moves is drawn as its character (unitCharacters.ts), not as a cylinder.
  const withCharacter = new Set<number>();
  for (let at = 0; at + UNIT_CHARACTER_STRIDE <= frame.characters.length; at += UNIT_CHARACTER_STRIDE)
    withCharacter.add(frame.characters[at + UnitCharacterField.Unit]);
  let drawn = 0;
  for (let i = 0; i < n; i++) {
    const at = i * STATE_STRIDE;
    const state = s[at + StateField.State];
    if (state === UNIT_GONE || (withCharacter.size > 0 && withCharacter.has(s[at + StateField.Handle]))) continue; // a script removed it, or it is a swordsman
    let x = s[at + StateField.X],
      y = s[at + StateField.Y],
      heading = s[at + StateField.Heading];
    if (blend) {
      x = p[at + StateField.X] + (x - p[at + StateField.X]) * alpha;
      y = p[at + StateField.Y] + (y - p[at + StateField.Y]) * alpha;
      // The shorter way round between the two headings.
      let turn = heading - p[at + StateField.Heading];
      turn -= Math.round(turn / (2 * Math.PI)) * 2 * Math.PI;
      heading = p[at + StateField.Heading] + turn * alpha;
    }
    const unit = doc.things[frame.things[i]]?.unit;
    const radius = unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius;
    const height = unit?.height ?? UNIT_DEFAULTS.height;
    writeUnitMatrix(matrices, drawn, x, y, floorOf(doc, s[at + StateField.Sector]), heading, radius, height);
    writeColor(colors, drawn, state === UnitState.PathFailed ? UNIT_COLORS.failed : state === UnitState.ReachedGoal ? UNIT_COLORS.arrived : UNIT_COLORS.moving);
    drawn++;
  }
  return drawn;
}
