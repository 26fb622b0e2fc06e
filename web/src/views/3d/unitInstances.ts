// Units in the 3D view: one InstancedMesh (one draw call for any crowd) of a
// unit cylinder with a nose that shows the facing. unitPlacement.ts writes the
// instance matrices and colours straight into the mesh's arrays; the mesh only
// grows (doubling) when more units than it holds appear.

import * as THREE from "three";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { COLOR_STRIDE, readUnitMatrix, type UnitPose } from "./unitPlacement";

/** Writes `capacity` units at most into the arrays; returns how many it wrote. */
export type UnitWriter = (matrices: Float32Array, colors: Float32Array) => number;

export class UnitInstances {
  readonly group = new THREE.Group();
  private readonly geometry = unitGeometry();
  private readonly material = new THREE.MeshBasicMaterial({ vertexColors: true });
  private mesh: THREE.InstancedMesh | null = null;

  /** Units drawn now. */
  get count(): number {
    return this.mesh?.count ?? 0;
  }

  /** Every unit drawn, as placed (for the test API). */
  poses(): UnitPose[] {
    const mesh = this.mesh;
    if (!mesh) return [];
    return Array.from({ length: mesh.count }, (_, i) => readUnitMatrix(mesh.instanceMatrix.array, i));
  }

  /** Draws `count` units written by `write` (count: how many it will write at most). */
  show(count: number, write: UnitWriter): void {
    const mesh = this.ensure(count);
    mesh.count = write(mesh.instanceMatrix.array as Float32Array, mesh.instanceColor!.array as Float32Array);
    mesh.instanceMatrix.needsUpdate = true;
    mesh.instanceColor!.needsUpdate = true;
  }

  dispose(): void {
    this.mesh?.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }

  private ensure(count: number): THREE.InstancedMesh {
    const capacity = this.mesh ? this.mesh.instanceMatrix.count : 0;
    if (this.mesh && count <= capacity) return this.mesh;
    let next = Math.max(64, capacity);
    while (next < count) next *= 2;
    if (this.mesh) {
      this.group.remove(this.mesh);
      this.mesh.dispose();
    }
    const mesh = new THREE.InstancedMesh(this.geometry, this.material, next);
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    mesh.instanceColor = new THREE.InstancedBufferAttribute(new Float32Array(next * COLOR_STRIDE), COLOR_STRIDE);
    mesh.instanceColor.setUsage(THREE.DynamicDrawUsage);
    // Units move every frame: bounds computed once would go stale, and culling one mesh saves nothing.
    mesh.frustumCulled = false;
    mesh.count = 0;
    this.mesh = mesh;
    this.group.add(mesh);
    return mesh;
  }
}

/**
 * Radius 1, height 1, feet at y = 0, with a nose box out of the front (+x) near
 * the top. Vertex colours shade it (no lights in the scene): sides by how they
 * face, the top lighter, the nose white; the instance colour tints all of it.
 */
function unitGeometry(): THREE.BufferGeometry {
  const body = new THREE.CylinderGeometry(1, 1, 1, 16, 1).translate(0, 0.5, 0);
  const nose = new THREE.BoxGeometry(0.7, 0.18, 0.3).translate(0.85, 0.8, 0);
  const shade = (geometry: THREE.BufferGeometry, light: (nx: number, ny: number, nz: number) => number) => {
    const normals = geometry.getAttribute("normal");
    const colors = new Float32Array(normals.count * 3);
    for (let v = 0; v < normals.count; v++) colors.fill(light(normals.getX(v), normals.getY(v), normals.getZ(v)), v * 3, v * 3 + 3);
    geometry.setAttribute("color", new THREE.BufferAttribute(colors, 3));
  };
  shade(body, (nx, ny, nz) => (ny > 0.5 ? 1 : ny < -0.5 ? 0.35 : 0.6 + 0.25 * nx - 0.15 * nz));
  shade(nose, () => 1.25);
  const merged = mergeGeometries([body, nose]);
  body.dispose();
  nose.dispose();
  if (!merged) throw new Error("the unit geometry could not be built");
  return merged;
}
