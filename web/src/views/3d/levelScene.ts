// The three.js side of the 3D view: one mesh per sector from LevelMeshes, kept in
// step with the document per sector, and picking of a surface under a ray.
// Rendering, camera and input live in the view that owns a LevelScene.

import * as THREE from "three";
import type { LevelDocument } from "../../level/types";
import { LevelMeshes, type RemoteBuild } from "./levelMeshes";
import type { SectorMesh, SurfaceRange } from "./sectorMesh";

export interface Pick {
  sector: number;
  surface: SurfaceRange;
  point: { x: number; y: number; height: number };
}

export class LevelScene {
  readonly group = new THREE.Group();
  private readonly meshes: LevelMeshes;
  private readonly objects: (THREE.Mesh | THREE.LineSegments)[] = [];
  private readonly material = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.FrontSide });
  private readonly outlineMaterial = new THREE.LineBasicMaterial({ color: 0x8a8f98 });
  /** Called when sectors built in the worker replace their outlines (the view draws again). */
  onChange: () => void = () => {};

  /** With `remote`, huge sectors are built there and shown as outlines until they arrive. */
  constructor(remote?: RemoteBuild) {
    this.meshes = new LevelMeshes(remote);
    this.meshes.onBuilt = (sectors) => {
      for (const s of sectors) this.place(s);
      this.onChange();
    };
  }

  /** Sectors still shown as outlines while the worker builds them. */
  get pending(): number {
    return this.meshes.pending;
  }

  /** Triangles in the sector meshes built so far (outlines have none). */
  get triangleCount(): number {
    let count = 0;
    for (const mesh of this.meshes.all) if (mesh) count += mesh.indices.length / 3;
    return count;
  }

  /** Rebuilds every sector, or with `touched`, only those sectors and their neighbours. */
  update(doc: LevelDocument, touched?: readonly number[]): number[] {
    const rebuilt = this.meshes.update(doc, touched);
    for (let s = doc.sectors.length; s < this.objects.length; s++) this.remove(s);
    this.objects.length = Math.min(this.objects.length, doc.sectors.length);
    for (const s of rebuilt) this.place(s);
    return rebuilt;
  }

  private place(s: number): void {
    this.remove(s);
    const mesh = this.meshes.all[s];
    const object = mesh.outline ? new THREE.LineSegments(outlineGeometry(mesh.outline), this.outlineMaterial) : new THREE.Mesh(toGeometry(mesh), this.material);
    object.userData.sector = s;
    object.matrixAutoUpdate = false;
    this.objects[s] = object;
    this.group.add(object);
  }

  /** The first surface hit by a ray (world coordinates), or undefined. */
  pick(raycaster: THREE.Raycaster): Pick | undefined {
    const hits = raycaster.intersectObjects(
      this.objects.filter((o) => o instanceof THREE.Mesh),
      false,
    );
    for (const hit of hits) {
      const sector = hit.object.userData.sector as number;
      const triangle = hit.faceIndex ?? -1;
      const surface = this.meshes.all[sector].surfaces.find((r) => triangle >= r.firstTriangle && triangle < r.firstTriangle + r.triangleCount);
      if (surface) return { sector, surface, point: { x: hit.point.x, y: -hit.point.z, height: hit.point.y } };
    }
    return undefined;
  }

  dispose(): void {
    for (let s = 0; s < this.objects.length; s++) this.remove(s);
    this.material.dispose();
    this.outlineMaterial.dispose();
  }

  private remove(sector: number): void {
    const object = this.objects[sector];
    if (!object) return;
    this.group.remove(object);
    object.geometry.dispose();
  }
}

function outlineGeometry(segments: Float32Array): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(segments, 3));
  geometry.computeBoundingSphere();
  return geometry;
}

function toGeometry(mesh: SectorMesh): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(mesh.positions, 3));
  geometry.setAttribute("color", new THREE.BufferAttribute(mesh.colors, 3));
  geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
  geometry.computeBoundingSphere();
  geometry.computeBoundingBox();
  return geometry;
}
