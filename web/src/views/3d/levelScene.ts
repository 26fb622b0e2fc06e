// The three.js side of the 3D view: one mesh per sector from LevelMeshes, kept in
// step with the document per sector, the Doom things as sprites when the level
// is textured (thingBillboards.ts), and picking of a surface under a ray.
// Rendering, camera and input live in the view that owns a LevelScene.

import * as THREE from "three";
import type { LevelDocument } from "../../level/types";
import { LevelMeshes, type RemoteBuild } from "./levelMeshes";
import type { SectorMesh, SurfaceRange } from "./sectorMesh";
import { DoomMaterials } from "./doomMaterial";
import type { TextureAtlas } from "./textureAtlas";
import { ThingBillboards } from "./thingBillboards";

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
  /** The selected sectors' material: their colours tinted towards the plan's selection blue. */
  private readonly selectedMaterial = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.FrontSide, color: 0x7fc8ff });
  private selected = new Set<number>();
  /** The textured look, once the level's textures are loaded (else flat colours). */
  private doom: DoomMaterials | undefined;
  /** Doom things as sprites facing the camera (only with the textured look: the sprites are in its atlas). */
  readonly things = new ThingBillboards(this.group);
  private doc: LevelDocument | undefined;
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

  /** The sector meshes shown (by sector index). */
  get all(): readonly SectorMesh[] {
    return this.meshes.all;
  }

  /** The sectors the last update built again. */
  get lastRebuilt(): readonly number[] {
    return this.meshes.lastRebuilt;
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
    this.showThings(doc);
    return rebuilt;
  }

  /** Only heights changed (sector movers): rebuilds `moved` and their neighbours on the portals already known. */
  updateHeights(doc: LevelDocument, moved: readonly number[]): number[] {
    const rebuilt = this.meshes.updateHeights(doc, moved);
    for (const s of rebuilt) this.place(s);
    this.showThings(doc);
    return rebuilt;
  }

  /** Draws with these textures (and `sky` where the sky flat is) from now on (undefined: flat colours again); every sector is placed again. */
  setTextures(atlas: TextureAtlas | undefined, sky = "SKY1"): void {
    this.doom?.dispose();
    this.doom = atlas ? new DoomMaterials(atlas, sky) : undefined;
    for (const s of this.meshes.setTextureHeights((material) => atlas?.tiles.get(material)?.height)) this.place(s);
    if (this.doc) this.showThings(this.doc);
  }

  private showThings(doc: LevelDocument): void {
    this.doc = doc;
    const uniforms = this.doom?.plain.uniforms;
    this.things.update(
      doc,
      this.doom?.atlas,
      uniforms && { atlas: uniforms.atlas.value as THREE.Texture, lightTable: uniforms.lightTable.value as THREE.Texture },
    );
  }

  /** Textured surfaces darken with distance as in the game (walking, flying), or not (the orbit overview). */
  setDistanceLight(on: boolean): void {
    this.doom?.setDistanceLight(on);
    this.things.setDistanceLight(on);
  }

  /** The atlas drawn with, if any. */
  get textures(): TextureAtlas | undefined {
    return this.doom?.atlas;
  }

  private materialFor(s: number): THREE.Material {
    const selected = this.selected.has(s);
    if (this.doom) return selected ? this.doom.selected : this.doom.plain;
    return selected ? this.selectedMaterial : this.material;
  }

  private place(s: number): void {
    this.remove(s);
    const mesh = this.meshes.all[s];
    let object: THREE.Mesh | THREE.LineSegments;
    if (mesh.outline) object = new THREE.LineSegments(outlineGeometry(mesh.outline), this.outlineMaterial);
    else {
      const geometry = toGeometry(mesh);
      this.doom?.addAttributes(geometry, mesh);
      object = new THREE.Mesh(geometry, this.materialFor(s));
    }
    object.userData.sector = s;
    if (!mesh.outline) object.userData.flats = flatsOf(mesh);
    object.matrixAutoUpdate = false;
    this.objects[s] = object;
    this.group.add(object);
  }

  /**
   * Leaves out of the next frame the ceilings below `eyeHeight` and the floors
   * above it: a flat faces one way, so from the other side it is all back
   * faces (culled anyway, but only after every vertex is transformed: on a
   * CPU-drawn frame of a 20,000-hole sector that is a quarter of the frame).
   * A sector mesh is floor, walls, ceiling, so what is drawn is one range.
   */
  cullFlats(eyeHeight: number): void {
    for (const object of this.objects) {
      const flats = object?.userData.flats as Flats | undefined;
      if (!flats) continue;
      const first = flats.floorHeight > eyeHeight ? flats.floorEnd : 0;
      const end = flats.ceilingHeight < eyeHeight ? flats.ceilingStart : flats.triangles;
      object.geometry.setDrawRange(3 * first, 3 * Math.max(0, end - first));
    }
  }

  /** Shows these sectors as selected (tinted); the others as they are. */
  highlight(sectors: readonly number[]): void {
    const next = new Set(sectors);
    for (const s of new Set([...this.selected, ...next])) {
      const object = this.objects[s];
      if (object instanceof THREE.Mesh) object.material = next.has(s) ? (this.doom?.selected ?? this.selectedMaterial) : (this.doom?.plain ?? this.material);
    }
    this.selected = next;
  }

  /** The sectors shown as selected. */
  get highlighted(): number[] {
    return [...this.selected].sort((a, b) => a - b);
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
    this.selectedMaterial.dispose();
    this.doom?.dispose();
    this.things.dispose();
    this.outlineMaterial.dispose();
  }

  private remove(sector: number): void {
    const object = this.objects[sector];
    if (!object) return;
    this.group.remove(object);
    object.geometry.dispose();
  }
}

/** Where a sector mesh's floor ends and its ceiling starts (triangles), and their heights. */
interface Flats {
  triangles: number;
  floorEnd: number;
  floorHeight: number;
  ceilingStart: number;
  ceilingHeight: number;
}

/** A mesh's Flats (a sector mesh runs floor, walls, ceiling; a flat it has not is never left out). */
function flatsOf(mesh: SectorMesh): Flats {
  const triangles = mesh.indices.length / 3;
  const height = (range: SurfaceRange) => mesh.positions[3 * mesh.indices[3 * range.firstTriangle] + 1];
  const floor = mesh.surfaces[0]?.kind === "floor" ? mesh.surfaces[0] : undefined;
  const last = mesh.surfaces[mesh.surfaces.length - 1];
  const ceiling = last?.kind === "ceiling" ? last : undefined;
  return {
    triangles,
    floorEnd: floor ? floor.triangleCount : 0,
    floorHeight: floor ? height(floor) : Infinity,
    ceilingStart: ceiling ? ceiling.firstTriangle : triangles,
    ceilingHeight: ceiling ? height(ceiling) : -Infinity,
  };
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
