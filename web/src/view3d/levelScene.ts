// The three.js side of the 3D view: one mesh per sector from LevelMeshes, kept in
// step with the document per sector, and picking of a surface under a ray.
// Rendering, camera and input live in the view that owns a LevelScene.

import * as THREE from "three";
import type { LevelDocument } from "../level/types";
import { LevelMeshes } from "./levelMeshes";
import type { SectorMesh, SurfaceRange } from "./sectorMesh";

export interface Pick {
  sector: number;
  surface: SurfaceRange;
  point: { x: number; y: number; height: number };
}

export class LevelScene {
  readonly group = new THREE.Group();
  private readonly meshes = new LevelMeshes();
  private readonly objects: THREE.Mesh[] = [];
  private readonly material = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.FrontSide });

  /** Rebuilds every sector, or with `touched`, only those sectors and their neighbours. */
  update(doc: LevelDocument, touched?: readonly number[]): number[] {
    const rebuilt = this.meshes.update(doc, touched);
    for (let s = doc.sectors.length; s < this.objects.length; s++) this.remove(s);
    this.objects.length = Math.min(this.objects.length, doc.sectors.length);
    for (const s of rebuilt) {
      this.remove(s);
      const object = new THREE.Mesh(toGeometry(this.meshes.all[s]), this.material);
      object.userData.sector = s;
      object.matrixAutoUpdate = false;
      this.objects[s] = object;
      this.group.add(object);
    }
    return rebuilt;
  }

  /** The first surface hit by a ray (world coordinates), or undefined. */
  pick(raycaster: THREE.Raycaster): Pick | undefined {
    const hits = raycaster.intersectObjects(this.objects.filter(Boolean), false);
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
  }

  private remove(sector: number): void {
    const object = this.objects[sector];
    if (!object) return;
    this.group.remove(object);
    object.geometry.dispose();
  }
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
