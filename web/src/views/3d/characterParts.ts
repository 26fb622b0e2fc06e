// A character's body parts as three.js meshes, from the core's body shapes (capsules along
// their local z, boxes): the move view draws its swordsman with them, the level's 3D view
// the units' characters.

import * as THREE from "three";
import { ShapeType, type BodyShape } from "../../core/moves";

/**
 * One part: its shape's geometry (metres, its own frame) times `scale`, in `colour`; shaded
 * by the scene's lights (the move view), or `unlit` (the level's view has none: it shades
 * in its own materials).
 */
export function partMesh(shape: BodyShape, colour: THREE.Color, scale = 1, unlit = false): THREE.Mesh {
  let geometry: THREE.BufferGeometry;
  if (shape.type === ShapeType.Capsule) {
    geometry = new THREE.CapsuleGeometry(shape.radius, 2 * shape.halfLength, 4, 10);
    geometry.rotateX(Math.PI / 2); // three's capsule runs along y, the core's along z
  } else {
    geometry = new THREE.BoxGeometry(2 * shape.halfExtents[0], 2 * shape.halfExtents[1], 2 * shape.halfExtents[2]);
  }
  geometry.translate(shape.offset[0], shape.offset[1], shape.offset[2]);
  if (scale !== 1) geometry.scale(scale, scale, scale);
  const material = unlit ? new THREE.MeshBasicMaterial({ color: colour.clone() }) : new THREE.MeshStandardMaterial({ color: colour.clone(), roughness: 0.7 });
  return new THREE.Mesh(geometry, material);
}
