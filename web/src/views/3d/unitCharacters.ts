// The characters of units playing moves (docs/moves.md, "Moves in levels"), in the level's
// 3D view: one figure per unit, its parts placed from the frame's records
// (engine/frames.ts, `characters`). The core's characters are z-up in map units; the view
// is y-up with the map's y to -z, so the figures hang under one turned group.

import * as THREE from "three";
import { MAP_UNITS_PER_METRE, UNIT_CHARACTER_BODY_WORDS, UNIT_CHARACTER_SHAPE_WORDS, UNIT_CHARACTER_STRIDE, UnitCharacterField } from "../../engine/frames";
import { CharacterPart, type BodyShape } from "../../core/moves";
import { partMesh } from "./characterParts";

const BODY = new THREE.Color(0xc9b79c);
const SWORD = new THREE.Color(0xdfe6ee);

function shapesOf(records: Float64Array, at: number): BodyShape[] {
  const shapes: BodyShape[] = [];
  for (let k = 0; k < CharacterPart.Count; k++) {
    const r = records.subarray(at + UnitCharacterField.Shapes + UNIT_CHARACTER_SHAPE_WORDS * k);
    shapes.push({ type: r[0], radius: r[1], halfLength: r[2], offset: [r[3], r[4], r[5]], halfExtents: [r[6], r[7], r[8]] });
  }
  return shapes;
}

export class UnitCharacters {
  readonly group = new THREE.Group();
  private readonly figures = new Map<number, THREE.Mesh[]>();

  constructor() {
    this.group.rotation.x = -Math.PI / 2; // z-up map coordinates to the view's y-up
  }

  /** Figures drawn now (the test API). */
  get count(): number {
    return this.figures.size;
  }

  /** Shows the frame's characters: new units get a figure, gone ones lose theirs. */
  update(records: Float64Array): void {
    const seen = new Set<number>();
    for (let at = 0; at + UNIT_CHARACTER_STRIDE <= records.length; at += UNIT_CHARACTER_STRIDE) {
      const unit = records[at + UnitCharacterField.Unit];
      seen.add(unit);
      let meshes = this.figures.get(unit);
      if (!meshes) {
        meshes = shapesOf(records, at).map((shape, part) => partMesh(shape, part === CharacterPart.Sword ? SWORD : BODY, MAP_UNITS_PER_METRE, true));
        for (const m of meshes) this.group.add(m);
        this.figures.set(unit, meshes);
      }
      meshes.forEach((mesh, part) => {
        const o = at + UnitCharacterField.Bodies + UNIT_CHARACTER_BODY_WORDS * part;
        mesh.position.set(records[o], records[o + 1], records[o + 2]);
        mesh.quaternion.set(records[o + 3], records[o + 4], records[o + 5], records[o + 6]);
      });
    }
    for (const [unit, meshes] of this.figures) {
      if (seen.has(unit)) continue;
      for (const m of meshes) {
        this.group.remove(m);
        m.geometry.dispose();
        (m.material as THREE.Material).dispose();
      }
      this.figures.delete(unit);
    }
  }
}
