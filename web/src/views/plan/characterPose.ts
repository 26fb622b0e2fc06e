// A unit's character reduced to a few points (map units, z up) from the frame's records
// (engine/frames.ts, `characters`): what the plan view draws top-down and the test API
// reports. The sword is a capsule along its body's local z (views/3d/characterParts.ts):
// its ends are the hilt and the tip.

import {
  MAP_UNITS_PER_METRE,
  UNIT_CHARACTER_BODY_WORDS as BODY_WORDS,
  UNIT_CHARACTER_SHAPE_WORDS as SHAPE_WORDS,
  UNIT_CHARACTER_STRIDE,
  UnitCharacterField,
} from "../../engine/frames";
import { CharacterPart } from "../../core/moves";

export type Point3 = [number, number, number];

export interface CharacterPose {
  /** The unit's core handle (match it to a unit by StateField.Handle). */
  unit: number;
  /** The library move it plays, -1 none. */
  move: number;
  pelvis: Point3;
  chest: Point3;
  head: Point3;
  /** The sword's ends: hilt (by the hand) and tip. */
  hilt: Point3;
  tip: Point3;
}

function bodyAt(records: Float64Array, at: number, part: number): Point3 {
  const o = at + UnitCharacterField.Bodies + BODY_WORDS * part;
  return [records[o], records[o + 1], records[o + 2]];
}

/** The point `local` (metres, in the part's frame) of part `part`, in map units. */
function partPoint(records: Float64Array, at: number, part: number, local: Point3): Point3 {
  const o = at + UnitCharacterField.Bodies + BODY_WORDS * part;
  const [x, y, z, w] = [records[o + 3], records[o + 4], records[o + 5], records[o + 6]];
  const [vx, vy, vz] = local;
  // v + 2w(q×v) + 2 q×(q×v)
  const cx = y * vz - z * vy,
    cy = z * vx - x * vz,
    cz = x * vy - y * vx;
  const rx = vx + 2 * (w * cx + y * cz - z * cy);
  const ry = vy + 2 * (w * cy + z * cx - x * cz);
  const rz = vz + 2 * (w * cz + x * cy - y * cx);
  return [records[o] + rx * MAP_UNITS_PER_METRE, records[o + 1] + ry * MAP_UNITS_PER_METRE, records[o + 2] + rz * MAP_UNITS_PER_METRE];
}

export function characterPoses(records: Float64Array): CharacterPose[] {
  const poses: CharacterPose[] = [];
  for (let at = 0; at + UNIT_CHARACTER_STRIDE <= records.length; at += UNIT_CHARACTER_STRIDE) {
    const shape = at + UnitCharacterField.Shapes + SHAPE_WORDS * CharacterPart.Sword;
    const half = records[shape + 2];
    const offset: Point3 = [records[shape + 3], records[shape + 4], records[shape + 5]];
    poses.push({
      unit: records[at + UnitCharacterField.Unit],
      move: records[at + UnitCharacterField.Move],
      pelvis: bodyAt(records, at, CharacterPart.Pelvis),
      chest: bodyAt(records, at, CharacterPart.Chest),
      head: bodyAt(records, at, CharacterPart.Head),
      hilt: partPoint(records, at, CharacterPart.Sword, [offset[0], offset[1], offset[2] - half]),
      tip: partPoint(records, at, CharacterPart.Sword, [offset[0], offset[1], offset[2] + half]),
    });
  }
  return poses;
}
