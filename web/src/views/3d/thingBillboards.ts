// Doom things in the 3D view as the game draws them: each a flat picture of
// its sprite's front frame, standing on its sector's floor (hanging things
// from its ceiling), turned about the vertical to face the camera, lit by its
// sector's light with Doom's distance fall-off (the same light table as the
// walls, doomMaterial.ts). One mesh for all of them, from the level's texture
// atlas (the sprites are packed there as "TROOA*", spriteRequest). Player
// starts are not drawn (the game does not draw them either). The layout is
// computed without three.js (billboardLayout) so tests check it directly.

import * as THREE from "three";
import { thingTypeOf } from "../../doom/catalog";
import { spriteRequest } from "../../doom/catalog/sprites";
import type { LevelDocument } from "../../level/types";
import { DOOM_LIT_GLSL } from "./doomMaterial";
import type { AtlasTile, TextureAtlas } from "./textureAtlas";
import { SectorFinder } from "./unitPlacement";
import { sameLoops, sameRecords, sameVertices } from "../../level/compare";

/** The sector each thing stands in (-1: none), as SectorFinder answers. */
export function thingSectors(doc: LevelDocument): Int32Array {
  const finder = new SectorFinder(doc);
  return Int32Array.from(doc.things, (thing) => finder.at(thing.x, thing.y));
}

/** Four corners per thing, two triangles each. */
export interface BillboardLayout {
  /** Thing indices drawn, in order. */
  things: number[];
  /** Per corner: the thing's foot point in three.js coordinates (map x, height, -map y). */
  base: Float32Array;
  /** Per corner: its offset from the foot, map units: sideways (along the camera's right) and up. */
  corner: Float32Array;
  /** Per corner: texel coordinates in the sprite (0,0 its top-left). */
  uv: Float32Array;
  /** Per corner: the sprite's atlas tile (x, y, width, height). */
  tile: Float32Array;
  /** Per corner: the sector's light level. */
  light: Float32Array;
  indices: Uint32Array;
}

/**
 * Where each drawn thing's picture goes: a thing with a catalogue sprite that
 * the atlas has, in a sector. Its picture's origin (the sprite's left and top
 * offsets) sits at the thing's position: the picture spans -left..width-left
 * sideways and top-height..top upwards from its foot, which is the floor, or
 * for a thing that hangs the ceiling less the thing's height, as in the game.
 */
export function billboardLayout(doc: LevelDocument, tiles: ReadonlyMap<string, AtlasTile>, sectorOf = thingSectors(doc)): BillboardLayout {
  const drawn: { index: number; tile: AtlasTile; sector: number; foot: number }[] = [];
  doc.things.forEach((thing, index) => {
    const type = thingTypeOf(thing.type);
    if (!type || type.category === "players") return;
    const request = spriteRequest(type);
    const tile = request ? tiles.get(request) : undefined;
    if (!tile?.origin) return;
    const sector = sectorOf[index];
    if (sector < 0) return;
    const s = doc.sectors[sector];
    drawn.push({ index, tile, sector, foot: type.hangs ? s.ceiling - type.height : s.floor });
  });
  const n = drawn.length;
  const layout: BillboardLayout = {
    things: drawn.map((d) => d.index),
    base: new Float32Array(n * 12),
    corner: new Float32Array(n * 8),
    uv: new Float32Array(n * 8),
    tile: new Float32Array(n * 16),
    light: new Float32Array(n * 4),
    indices: new Uint32Array(n * 6),
  };
  drawn.forEach(({ index, tile, sector, foot }, i) => {
    const thing = doc.things[index];
    const { left, top } = tile.origin!;
    // Corners: bottom-left, bottom-right, top-right, top-left (as seen facing the picture).
    const sideways = [-left, tile.width - left, tile.width - left, -left];
    const up = [top - tile.height, top - tile.height, top, top];
    const u = [0, tile.width, tile.width, 0];
    const v = [tile.height, tile.height, 0, 0];
    for (let k = 0; k < 4; k++) {
      const c = 4 * i + k;
      layout.base.set([thing.x, foot, -thing.y], 3 * c);
      layout.corner.set([sideways[k], up[k]], 2 * c);
      layout.uv.set([u[k], v[k]], 2 * c);
      layout.tile.set([tile.x, tile.y, tile.width, tile.height], 4 * c);
      layout.light[c] = doc.sectors[sector].light;
    }
    layout.indices.set([4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3], 6 * i);
  });
  return layout;
}

const VERTEX = /* glsl */ `
in vec3 base;
in vec2 corner;
in vec2 uv;
in vec4 tile;
in float light;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;
out vec2 vUv;
out float vLight;
out float vDepth;
flat out vec4 vTile;
void main() {
  // The camera's right, flattened to the ground: the picture turns only about the vertical, as Doom's sprites do.
  vec3 right = vec3(viewMatrix[0][0], 0.0, viewMatrix[2][0]);
  right = length(right) > 1e-4 ? normalize(right) : vec3(1.0, 0.0, 0.0);
  vec3 world = base + right * corner.x + vec3(0.0, corner.y, 0.0);
  vec4 eye = viewMatrix * vec4(world, 1.0);
  vUv = uv;
  vLight = light;
  vTile = tile;
  vDepth = -eye.z;
  gl_Position = projectionMatrix * eye;
}
`;

const FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D atlas;
uniform sampler2D lightTable;
uniform vec2 atlasSize;
uniform float fixedDepth;
in vec2 vUv;
in float vLight;
in float vDepth;
flat in vec4 vTile;
out vec4 outColor;
${DOOM_LIT_GLSL}
void main() {
  vec2 t = clamp(floor(vUv), vec2(0.0), vTile.zw - 1.0);
  vec4 texel = texture(atlas, (vTile.xy + t + 0.5) / atlasSize);
  if (texel.a < 0.5) discard;
  outColor = vec4(doomLit(texel.r, vLight, vDepth), 1.0);
}
`;

/** The billboards of a level's things: one mesh, rebuilt when the things, the sectors or the atlas change. */
export class ThingBillboards {
  private mesh: THREE.Mesh | undefined;
  private material: THREE.RawShaderMaterial | undefined;
  private shown: { things: unknown; sectors: unknown; vertices: unknown; atlas: unknown } = { things: null, sectors: null, vertices: null, atlas: null };
  /** thingSectors of the last document, kept while its things, vertices and sector polygons are the same records (a height or light edit). */
  private placed: { doc: LevelDocument; sectors: Int32Array } | undefined;
  /** The things drawn (indices into the document), for tests and the test API. */
  drawn: number[] = [];

  /** The mesh goes into `group` while there are things to draw (and only then: an empty level has no children). */
  constructor(private readonly group: THREE.Group) {}

  /**
   * Shows `doc`'s things with `atlas` (undefined: none, as the flat-colour view
   * draws no things). `textures` are the atlas's GPU textures, shared with the walls.
   */
  update(doc: LevelDocument, atlas: TextureAtlas | undefined, textures: { atlas: THREE.Texture; lightTable: THREE.Texture } | undefined): void {
    const key = { things: doc.things, sectors: doc.sectors, vertices: doc.vertices, atlas };
    const s = this.shown;
    if (s.things === key.things && s.sectors === key.sectors && s.vertices === key.vertices && s.atlas === key.atlas) return;
    const placedBefore = this.placed?.sectors;
    const sectorOf = this.thingSectors(doc);
    // Same things, atlas and sectors under them (a height or light edit; thingSectors kept its answer only
    // when the things are the same records): only the feet and the light change, in place.
    if (this.mesh && s.atlas === key.atlas && sectorOf === placedBefore) {
      this.shown = key;
      this.refreshHeights(doc, sectorOf);
      return;
    }
    this.shown = key;
    this.clearMesh();
    if (!atlas || !textures) {
      this.material?.dispose();
      this.material = undefined;
      this.drawn = [];
      return;
    }
    const layout = billboardLayout(doc, atlas.tiles, sectorOf);
    this.drawn = layout.things;
    if (layout.things.length === 0) return;
    if (!this.material || this.material.uniforms.atlas.value !== textures.atlas) {
      this.material?.dispose();
      this.material = new THREE.RawShaderMaterial({
        glslVersion: THREE.GLSL3,
        vertexShader: VERTEX,
        fragmentShader: FRAGMENT,
        side: THREE.DoubleSide,
        uniforms: {
          atlas: { value: textures.atlas },
          lightTable: { value: textures.lightTable },
          atlasSize: { value: new THREE.Vector2(atlas.width, atlas.height) },
          fixedDepth: { value: 0 },
        },
      });
    }
    const geometry = new THREE.BufferGeometry();
    // "position" is what three.js bounds and culls by: the foot points (the pictures stand within a sprite's size of them).
    geometry.setAttribute("position", new THREE.BufferAttribute(layout.base, 3));
    geometry.setAttribute("base", new THREE.BufferAttribute(layout.base, 3));
    geometry.setAttribute("corner", new THREE.BufferAttribute(layout.corner, 2));
    geometry.setAttribute("uv", new THREE.BufferAttribute(layout.uv, 2));
    geometry.setAttribute("tile", new THREE.BufferAttribute(layout.tile, 4));
    geometry.setAttribute("light", new THREE.BufferAttribute(layout.light, 1));
    geometry.setIndex(new THREE.BufferAttribute(layout.indices, 1));
    geometry.computeBoundingSphere();
    // Pictures reach up to a few hundred units from their feet (the tallest sprites): keep them from being culled at the edges.
    if (geometry.boundingSphere) geometry.boundingSphere.radius += 256;
    this.mesh = new THREE.Mesh(geometry, this.material);
    this.mesh.matrixAutoUpdate = false;
    this.mesh.frustumCulled = true;
    this.group.add(this.mesh);
  }

  /** Writes each drawn thing's foot height and light again (the layout's rule), marking the attributes changed only when one did. */
  private refreshHeights(doc: LevelDocument, sectorOf: Int32Array): void {
    const geometry = this.mesh!.geometry;
    const base = geometry.getAttribute("base") as THREE.BufferAttribute;
    const light = geometry.getAttribute("light") as THREE.BufferAttribute;
    const feet = base.array as Float32Array,
      lights = light.array as Float32Array;
    let moved = false,
      relit = false;
    this.drawn.forEach((index, i) => {
      const sector = doc.sectors[sectorOf[index]];
      const type = thingTypeOf(doc.things[index].type)!;
      const foot = type.hangs ? sector.ceiling - type.height : sector.floor;
      if (feet[12 * i + 1] !== foot) {
        for (let k = 0; k < 4; k++) feet[12 * i + 3 * k + 1] = foot;
        moved = true;
      }
      if (lights[4 * i] !== sector.light) {
        lights.fill(sector.light, 4 * i, 4 * i + 4);
        relit = true;
      }
    });
    if (moved) {
      base.needsUpdate = true;
      (geometry.getAttribute("position") as THREE.BufferAttribute).needsUpdate = true;
      geometry.computeBoundingSphere();
      if (geometry.boundingSphere) geometry.boundingSphere.radius += 256;
    }
    if (relit) light.needsUpdate = true;
  }

  private thingSectors(doc: LevelDocument): Int32Array {
    const p = this.placed;
    // Records, not arrays (level/compare): an edit copies the arrays it passes through even when it changes none of their records.
    if (p && sameRecords(p.doc.things, doc.things) && sameVertices(p.doc, doc) && sameLoops(p.doc, doc)) return p.sectors;
    const sectors = thingSectors(doc);
    this.placed = { doc, sectors };
    return sectors;
  }

  /** As the walls: lit by distance when walking or flying, as if 256 units away in the orbit overview. */
  setDistanceLight(on: boolean): void {
    if (this.material) this.material.uniforms.fixedDepth.value = on ? 0 : 256;
  }

  dispose(): void {
    this.clearMesh();
    this.material?.dispose();
  }

  private clearMesh(): void {
    if (!this.mesh) return;
    this.group.remove(this.mesh);
    this.mesh.geometry.dispose();
    this.mesh = undefined;
  }
}
