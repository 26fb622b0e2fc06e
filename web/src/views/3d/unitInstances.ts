// Units in the 3D view: near ones as one InstancedMesh (one draw call for any
// crowd) of a unit cylinder with a nose that shows the facing, far ones (a
// radius under SOLID_PIXELS on screen) as one draw of points. unitPlacement.ts
// writes every unit's matrix and colour into flat arrays; each frame sorts them
// into the two draws. The arrays only grow (doubling).

import * as THREE from "three";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { COLOR_STRIDE, MATRIX_STRIDE, readUnitMatrix, type UnitPose } from "./unitPlacement";

/** Writes `capacity` units at most into the arrays; returns how many it wrote. */
export type UnitWriter = (matrices: Float32Array, colors: Float32Array) => number;

/**
 * A unit whose radius would be drawn smaller than this many device pixels is a
 * point. A software rasteriser pays for every instance of an instanced draw
 * (SwiftShader drew 10,000 instanced units at 1-8 frames a second, even with a
 * one-triangle unit), while points are one vertex each in one plain draw.
 */
const SOLID_PIXELS = 3;

const POINT_VERTEX = `
attribute float radius;
attribute vec3 color;
uniform float focal;
varying vec3 vColor;
void main() {
  vec4 view = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * view;
  gl_PointSize = max(1.5, 2.0 * radius * focal / max(1.0, -view.z));
  vColor = color;
}`;

const POINT_FRAGMENT = `
varying vec3 vColor;
void main() {
  gl_FragColor = vec4(vColor * 0.8, 1.0); // about a cylinder seen from afar: lit top, shaded sides
  #include <colorspace_fragment>
}`;

export class UnitInstances {
  readonly group = new THREE.Group();
  private readonly geometry = unitGeometry();
  private readonly material = new THREE.MeshBasicMaterial({ vertexColors: true });
  private mesh: THREE.InstancedMesh | null = null;
  /** Far units: one point each, at mid-height, sized by the projection. */
  private points: THREE.Points | null = null;
  private readonly pointMaterial = new THREE.ShaderMaterial({ uniforms: { focal: { value: 1 } }, vertexShader: POINT_VERTEX, fragmentShader: POINT_FRAGMENT });
  /** Every unit as placed: its matrix and colour (the draws take the near ones as solids, the rest as points). */
  private matrices = new Float32Array(0);
  private colors = new Float32Array(0);
  private placed = 0;
  private readonly frustum = new THREE.Frustum();
  private readonly viewProjection = new THREE.Matrix4();
  /** Units drawn solid and as points in the last frame (those out of view are neither). */
  solid = 0;
  far = 0;

  /** Units drawn now. */
  get count(): number {
    return this.placed;
  }

  /** Every unit drawn, as placed (for the test API). */
  poses(): UnitPose[] {
    return Array.from({ length: this.placed }, (_, i) => readUnitMatrix(this.matrices, i));
  }

  /** Draws `count` units written by `write` (count: how many it will write at most). */
  show(count: number, write: UnitWriter): void {
    if (this.matrices.length < count * MATRIX_STRIDE) {
      this.matrices = new Float32Array(count * MATRIX_STRIDE);
      this.colors = new Float32Array(count * COLOR_STRIDE);
    }
    this.placed = write(this.matrices, this.colors);
  }

  /**
   * Before a frame: units in view that look at least SOLID_PIXELS in radius from
   * `camera` (`height`: the drawing buffer's height in pixels) go to the
   * instanced mesh, the rest in view to the points.
   */
  prepare(camera: THREE.PerspectiveCamera, height: number): void {
    const n = this.placed;
    const mesh = this.ensure(n);
    const points = this.ensurePoints(n);
    const focal = height / (2 * Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)));
    (this.pointMaterial.uniforms.focal as { value: number }).value = focal;
    const solidMatrices = mesh.instanceMatrix.array as Float32Array,
      solidColors = mesh.instanceColor!.array as Float32Array;
    const position = points.geometry.getAttribute("position") as THREE.BufferAttribute,
      radius = points.geometry.getAttribute("radius") as THREE.BufferAttribute,
      color = points.geometry.getAttribute("color") as THREE.BufferAttribute;
    const at = position.array as Float32Array,
      radii = radius.array as Float32Array,
      tints = color.array as Float32Array;
    camera.updateMatrixWorld();
    this.frustum.setFromProjectionMatrix(this.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse));
    const planes = this.frustum.planes;
    const { x: cx, y: cy, z: cz } = camera.position;
    const m = this.matrices,
      c = this.colors;
    // Solid when radius * focal / distance >= SOLID_PIXELS, compared squared.
    const reach = focal / SOLID_PIXELS;
    let solid = 0,
      far = 0;
    for (let i = 0; i < n; i++) {
      const o = i * MATRIX_STRIDE;
      const r = Math.hypot(m[o], m[o + 2]),
        h = m[o + 5];
      const x = m[o + 12],
        y = m[o + 13] + h / 2,
        z = m[o + 14];
      // Out of view (its bounding sphere outside a plane of the frustum): not drawn.
      const bound = Math.hypot(r, h / 2);
      let seen = true;
      for (let k = 0; k < 6 && seen; k++) {
        const { normal, constant } = planes[k];
        seen = normal.x * x + normal.y * y + normal.z * z + constant >= -bound;
      }
      if (!seen) continue;
      const dx = x - cx,
        dy = y - cy,
        dz = z - cz;
      const limit = r * reach;
      // Copied element by element: a subarray per unit would allocate thousands of views a frame.
      const from = i * COLOR_STRIDE;
      if (dx * dx + dy * dy + dz * dz <= limit * limit) {
        const to = solid * MATRIX_STRIDE;
        for (let k = 0; k < MATRIX_STRIDE; k++) solidMatrices[to + k] = m[o + k];
        for (let k = 0; k < COLOR_STRIDE; k++) solidColors[solid * COLOR_STRIDE + k] = c[from + k];
        solid++;
      } else {
        at[3 * far] = x;
        at[3 * far + 1] = y;
        at[3 * far + 2] = z;
        radii[far] = r;
        for (let k = 0; k < COLOR_STRIDE; k++) tints[far * COLOR_STRIDE + k] = c[from + k];
        far++;
      }
    }
    mesh.count = solid;
    mesh.instanceMatrix.needsUpdate = true;
    mesh.instanceColor!.needsUpdate = true;
    mesh.visible = solid > 0;
    points.geometry.setDrawRange(0, far);
    position.needsUpdate = radius.needsUpdate = color.needsUpdate = true;
    points.visible = far > 0;
    this.solid = solid;
    this.far = far;
  }

  dispose(): void {
    this.mesh?.dispose();
    this.points?.geometry.dispose();
    this.geometry.dispose();
    this.material.dispose();
    this.pointMaterial.dispose();
  }

  private ensure(count: number): THREE.InstancedMesh {
    const capacity = this.mesh ? this.mesh.instanceMatrix.count : 0;
    if (this.mesh && count <= capacity) return this.mesh;
    const next = grown(capacity, count);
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

  private ensurePoints(count: number): THREE.Points {
    const capacity = this.points ? this.points.geometry.getAttribute("radius").count : 0;
    if (this.points && count <= capacity) return this.points;
    const next = grown(capacity, count);
    if (this.points) {
      this.group.remove(this.points);
      this.points.geometry.dispose();
    }
    const geometry = new THREE.BufferGeometry();
    for (const [name, size] of [
      ["position", 3],
      ["radius", 1],
      ["color", COLOR_STRIDE],
    ] as const)
      geometry.setAttribute(name, new THREE.BufferAttribute(new Float32Array(next * size), size).setUsage(THREE.DynamicDrawUsage));
    const points = new THREE.Points(geometry, this.pointMaterial);
    points.frustumCulled = false;
    this.points = points;
    this.group.add(points);
    return points;
  }
}

/** A capacity for `count`: doubling from 64, so a growing crowd reallocates seldom. */
function grown(capacity: number, count: number): number {
  let next = Math.max(64, capacity);
  while (next < count) next *= 2;
  return next;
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
