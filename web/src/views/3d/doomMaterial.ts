// The textured look of the 3D view (docs/doom-graphics.md): one shader over
// the texture atlas. Each texel is a palette index; the light level of the
// surface and its distance from the eye choose one of COLORMAP's 32 rows, as
// Doom's renderer does (r_main.c: startmap = (15 - light / 16) * 4, minus
// 1280 / (distance + 16), clamped to 0..31), so distant walls darken in the
// game's bands (the orbit overview lights everything as if 256 units away).
// The sky flat shows the map's sky texture by view direction, as the game
// draws it. Surfaces with no texture keep their flat colour; a surface naming
// a texture the resources lack is a magenta checker, so it is seen.

import * as THREE from "three";
import { SKY_FLAT, type SectorMesh } from "./sectorMesh";
import { isTextureName, LIGHT_LEVELS, type TextureAtlas } from "./textureAtlas";

/** The tile of a surface whose texture the resources lack: the shader draws a checker. */
const MISSING_TILE = [0, 0, -1, 1] as const;

const VERTEX = /* glsl */ `
in vec3 position;
in vec3 color;
in vec2 uv;
in float light;
in vec4 tile;
uniform mat4 modelMatrix;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
out vec3 vWorld;
out vec3 vColor;
out vec2 vUv;
out float vLight;
out float vDepth;
flat out vec4 vTile;
void main() {
  vec4 eye = modelViewMatrix * vec4(position, 1.0);
  vColor = color;
  vUv = uv;
  vLight = light;
  vDepth = -eye.z;
  vTile = tile;
  vWorld = (modelMatrix * vec4(position, 1.0)).xyz;
  gl_Position = projectionMatrix * eye;
}
`;

/**
 * GLSL: a palette index lit as Doom lights it, by its sector's light and its
 * distance from the eye (fixedDepth > 0: at that distance); the walls' shader
 * and the things' (thingBillboards.ts) share it. Needs the lightTable and
 * fixedDepth uniforms.
 */
export const DOOM_LIT_GLSL = /* glsl */ `
vec3 doomLit(float index, float light, float depth) {
  float startmap = (15.0 - floor(clamp(light, 0.0, 255.0) / 16.0)) * 4.0;
  float d = fixedDepth > 0.0 ? fixedDepth : max(depth, 0.0);
  float level = clamp(floor(startmap - 1280.0 / (d + 16.0)), 0.0, ${LIGHT_LEVELS - 1}.0);
  return texture(lightTable, vec2((floor(index * 255.0 + 0.5) + 0.5) / 256.0, (level + 0.5) / ${LIGHT_LEVELS}.0)).rgb;
}
`;

const FRAGMENT = /* glsl */ `
precision highp float;
uniform sampler2D atlas;
uniform sampler2D lightTable;
uniform vec2 atlasSize;
uniform vec3 tint;
uniform float fixedDepth;
uniform vec3 cameraPosition;
in vec3 vWorld;
in vec3 vColor;
in vec2 vUv;
in float vLight;
in float vDepth;
flat in vec4 vTile;
out vec4 outColor;
${DOOM_LIT_GLSL}
vec3 toSrgb(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  if (vTile.z < 0.0) {
    // A texture the resources lack: a magenta and black checker of 16-texel squares, as editors mark it.
    vec2 square = floor(vUv / 16.0);
    float odd = mod(square.x + square.y, 2.0);
    outColor = vec4(mix(vec3(0.0), vec3(1.0, 0.0, 1.0), odd) * tint, 1.0);
    return;
  }
  if (vTile.z == 0.0) {
    // No texture: the flat colour, lit and shown as the untextured view shows it.
    outColor = vec4(toSrgb(vColor) * tint, 1.0);
    return;
  }
  if (vTile.w < 0.0) {
    // The sky: by the direction looked in, not the surface: 1024 texels round the horizon
    // (a 256-wide sky covers 90 degrees, as in the game), row 100 on the horizon, never lit.
    vec3 d = vWorld - cameraPosition;
    vec2 size = vec2(vTile.z, -vTile.w);
    float u = atan(d.x, -d.z) / 6.2831853 * 1024.0;
    float v = clamp(100.0 - d.y / max(length(d.xz), 0.001) * 160.0, 0.0, size.y - 1.0);
    vec4 sky = texture(atlas, (vTile.xy + floor(vec2(mod(u, size.x), v)) + 0.5) / atlasSize);
    outColor = vec4(texture(lightTable, vec2((floor(sky.r * 255.0 + 0.5) + 0.5) / 256.0, 0.5 / ${LIGHT_LEVELS}.0)).rgb * tint, 1.0);
    return;
  }
  vec2 t = mod(vUv, vTile.zw);
  vec4 texel = texture(atlas, (vTile.xy + floor(t) + 0.5) / atlasSize);
  if (texel.a < 0.5) discard;
  outColor = vec4(doomLit(texel.r, vLight, vDepth) * tint, 1.0);
}
`;

/** The distance the orbit overview lights every surface at (map units). */
const OVERVIEW_DEPTH = 256;

function dataTexture(data: Uint8Array, width: number, height: number): THREE.DataTexture {
  const texture = new THREE.DataTexture(data, width, height, THREE.RGBAFormat, THREE.UnsignedByteType);
  texture.magFilter = THREE.NearestFilter;
  texture.minFilter = THREE.NearestFilter;
  texture.generateMipmaps = false;
  texture.flipY = false;
  texture.needsUpdate = true;
  return texture;
}

/** The atlas on the GPU and the two materials drawn with it (plain, and tinted for the selection). */
export class DoomMaterials {
  readonly plain: THREE.RawShaderMaterial;
  readonly selected: THREE.RawShaderMaterial;
  private readonly textures: THREE.DataTexture[];

  constructor(
    readonly atlas: TextureAtlas,
    /** The texture drawn where a surface is the sky flat (SKY_FLAT). */
    private readonly sky: string,
  ) {
    const atlasTexture = dataTexture(atlas.texels, atlas.width, atlas.height);
    const lightTable = dataTexture(atlas.lightTable, 256, LIGHT_LEVELS);
    this.textures = [atlasTexture, lightTable];
    const make = (tint: THREE.Color) =>
      new THREE.RawShaderMaterial({
        glslVersion: THREE.GLSL3,
        vertexShader: VERTEX,
        fragmentShader: FRAGMENT,
        side: THREE.FrontSide,
        uniforms: {
          atlas: { value: atlasTexture },
          lightTable: { value: lightTable },
          atlasSize: { value: new THREE.Vector2(atlas.width, atlas.height) },
          tint: { value: tint },
          fixedDepth: { value: 0 },
        },
      });
    this.plain = make(new THREE.Color(1, 1, 1));
    this.selected = make(new THREE.Color(0x7fc8ff));
  }

  /**
   * With distance light off, every texel is lit as if 256 units away: the
   * orbit overview shows the sectors' own light levels, not a map gone dark
   * because the camera is far above it.
   */
  setDistanceLight(on: boolean): void {
    for (const m of [this.plain, this.selected]) m.uniforms.fixedDepth.value = on ? 0 : OVERVIEW_DEPTH;
  }

  /** Adds what the shader reads to a sector's geometry: texel coordinates, light levels and each vertex's atlas tile. */
  addAttributes(geometry: THREE.BufferGeometry, mesh: SectorMesh): void {
    const tile = new Float32Array((mesh.positions.length / 3) * 4);
    const sky = this.atlas.tiles.get(this.sky);
    for (const surface of mesh.surfaces) {
      const isSky = surface.material === SKY_FLAT && sky !== undefined;
      const t = isSky ? sky : this.atlas.tiles.get(surface.material);
      if (!t) {
        // A name the resources lack is marked (a negative width), a colour keeps its colour.
        if (isTextureName(surface.material) && surface.material !== SKY_FLAT) this.fill(tile, mesh, surface, MISSING_TILE);
        continue;
      }
      // A negative height marks the sky for the shader.
      this.fill(tile, mesh, surface, [t.x, t.y, t.width, isSky ? -t.height : t.height]);
    }
    geometry.setAttribute("uv", new THREE.BufferAttribute(mesh.uvs, 2));
    geometry.setAttribute("light", new THREE.BufferAttribute(mesh.lights, 1));
    geometry.setAttribute("tile", new THREE.BufferAttribute(tile, 4));
  }

  /** Sets the tile of every vertex of a surface's triangles. */
  private fill(tile: Float32Array, mesh: SectorMesh, surface: SectorMesh["surfaces"][number], value: readonly number[]): void {
    for (let k = 3 * surface.firstTriangle; k < 3 * (surface.firstTriangle + surface.triangleCount); k++) {
      const o = mesh.indices[k] * 4;
      tile[o] = value[0];
      tile[o + 1] = value[1];
      tile[o + 2] = value[2];
      tile[o + 3] = value[3];
    }
  }

  dispose(): void {
    this.plain.dispose();
    this.selected.dispose();
    for (const t of this.textures) t.dispose();
  }
}
