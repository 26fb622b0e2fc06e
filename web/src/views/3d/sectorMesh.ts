// Sector meshes for the 3D view, as plain typed arrays (no three.js, no DOM), so
// they are built and tested anywhere and handed to the GPU by scene.ts.
//
// World axes: map x → x, map height → y (up), map y → -z. Floors and ceilings are
// the sector's polygons triangulated by triangulate.ts; walls are the solid edges from
// floor to ceiling, and the lower and upper parts of portals where the neighbour's
// floor is higher or its ceiling lower. Each sector builds the faces that look
// into it, so the two sides of a portal come from the two sectors.

import earcut from "earcut";
import { triangulatePolygon } from "../../level/triangulate";
import { EdgeFlag, type LevelDocument, type Material } from "../../level/types";
import { SKY_FLAT } from "../../doom/catalog";

export type SurfaceKind = "floor" | "ceiling" | "wall" | "lower" | "upper" | "middle";

/** A run of triangles in a sector mesh, for picking: which surface they belong to. */
export interface SurfaceRange {
  kind: SurfaceKind;
  /** First triangle of the run. */
  firstTriangle: number;
  triangleCount: number;
  /** For walls: the loop edge's vertex pair (a → b, the sector on the left). */
  edge?: { a: number; b: number };
  /** The material drawn on it ("#rrggbb" or a texture or flat name). */
  material: Material;
}

export interface SectorMesh {
  sector: number;
  /** x, y, z per vertex. */
  positions: Float32Array;
  /** r, g, b per vertex, already lit by the sector's light level. */
  colors: Float32Array;
  /**
   * u, v per vertex in texels (one per map unit), by Doom's alignment rules
   * (wallTextureTop): divide by the texture's size to sample it. Flats: map
   * x and -y, so a 64-unit flat repeats on Doom's grid.
   */
  uvs: Float32Array;
  /**
   * Doom light level per vertex (0–255): the sector's, with the game's fake
   * contrast on walls (one step of 16 brighter along map y, darker along x).
   * The textured view turns it and the distance into a COLORMAP row.
   */
  lights: Float32Array;
  /** Three vertex indices per triangle, counter-clockwise seen from the front. */
  indices: Uint32Array;
  surfaces: SurfaceRange[];
  /** Only while the sector is being built elsewhere: line segments (x, y, z pairs) along its loops. */
  outline?: Float32Array;
}

const colorCache = new Map<Material, [number, number, number]>();

/** A colour for a material: "#rrggbb" as it is, a texture name as a stable muted hue. */
export function materialColor(material: Material): [number, number, number] {
  let color = colorCache.get(material);
  if (!color) {
    color = computeMaterialColor(material);
    if (colorCache.size > 4096) colorCache.clear();
    colorCache.set(material, color);
  }
  return color;
}

function computeMaterialColor(material: Material): [number, number, number] {
  const hex = /^#([0-9a-f]{6})$/i.exec(material);
  if (hex) {
    const n = parseInt(hex[1], 16);
    return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
  }
  let hash = 2166136261;
  for (let i = 0; i < material.length; i++) hash = Math.imul(hash ^ material.charCodeAt(i), 16777619);
  const hue = ((hash >>> 0) % 360) / 360;
  return hslToRgb(hue, 0.28, 0.5);
}

function hslToRgb(h: number, s: number, l: number): [number, number, number] {
  const q = l < 0.5 ? l * (1 + s) : l + s - l * s;
  const p = 2 * l - q;
  const channel = (t: number) => {
    const u = t < 0 ? t + 1 : t > 1 ? t - 1 : t;
    if (u < 1 / 6) return p + (q - p) * 6 * u;
    if (u < 1 / 2) return q;
    if (u < 2 / 3) return p + (q - p) * (2 / 3 - u) * 6;
    return p;
  };
  return [channel(h + 1 / 3), channel(h), channel(h - 1 / 3)];
}

/** Growable output buffers for one sector. */
class MeshBuilder {
  positions: number[] = [];
  colors: number[] = [];
  uvs: number[] = [];
  lights: number[] = [];
  /** The light level of the vertices added next. */
  light = 255;
  indices: number[] = [];
  surfaces: SurfaceRange[] = [];

  get vertexCount(): number {
    return this.positions.length / 3;
  }

  get triangleCount(): number {
    return this.indices.length / 3;
  }

  vertex(x: number, height: number, y: number, rgb: readonly number[], u: number, v: number): number {
    this.positions.push(x, height, -y);
    this.colors.push(rgb[0], rgb[1], rgb[2]);
    this.uvs.push(u, v);
    this.lights.push(this.light);
    return this.vertexCount - 1;
  }

  surface(kind: SurfaceKind, firstTriangle: number, material: Material, edge?: { a: number; b: number }): void {
    const triangleCount = this.triangleCount - firstTriangle;
    if (triangleCount > 0) this.surfaces.push(edge ? { kind, firstTriangle, triangleCount, edge, material } : { kind, firstTriangle, triangleCount, material });
  }

  finish(sector: number): SectorMesh {
    return {
      sector,
      positions: new Float32Array(this.positions),
      colors: new Float32Array(this.colors),
      uvs: new Float32Array(this.uvs),
      lights: new Float32Array(this.lights),
      indices: new Uint32Array(this.indices),
      surfaces: this.surfaces,
    };
  }
}

function lit(rgb: readonly number[], light: number, shade = 1): number[] {
  const k = (0.15 + 0.85 * (Math.max(0, Math.min(255, light)) / 255)) * shade;
  return [rgb[0] * k, rgb[1] * k, rgb[2] * k];
}

/** One sector's polygons triangulated in the map plane: x, y pairs and three indices per map-CCW triangle. */
type FlatTriangles = { flat: Float64Array; triangles: ArrayLike<number> }[];

function triangulateSector(doc: LevelDocument, sectorIndex: number): FlatTriangles {
  const polygons: FlatTriangles = [];
  for (const polygon of doc.sectors[sectorIndex].polygons) {
    let count = polygon.outer.length;
    for (const hole of polygon.holes) count += hole.length;
    const flat = new Float64Array(2 * count);
    const holeStarts: number[] = [];
    let o = 0;
    for (const loop of [polygon.outer, ...polygon.holes]) {
      if (o > 0) holeStarts.push(o / 2);
      for (const v of loop) {
        flat[o++] = doc.vertices[v].x;
        flat[o++] = doc.vertices[v].y;
      }
    }
    polygons.push({ flat, triangles: triangulateFlat(flat, holeStarts) });
  }
  return polygons;
}

/**
 * The floor or the ceiling of a sector, from its triangulation in the map
 * plane; a triangle counter-clockwise in the map (y up) faces up once map y
 * becomes -z, so floors keep map-CCW triangles and ceilings reverse them.
 */
function addFlat(out: MeshBuilder, doc: LevelDocument, sectorIndex: number, polygons: FlatTriangles, kind: "floor" | "ceiling"): void {
  const sector = doc.sectors[sectorIndex];
  const material = kind === "floor" ? sector.floorMaterial : sector.ceilingMaterial;
  const color = lit(materialColor(material), sector.light, kind === "floor" ? 1 : 0.85);
  const height = kind === "floor" ? sector.floor : sector.ceiling;
  const firstTriangle = out.triangleCount;
  out.light = sector.light;
  for (const { flat, triangles } of polygons) {
    const base = out.vertexCount;
    for (let i = 0; i < flat.length; i += 2) out.vertex(flat[i], height, flat[i + 1], color, flat[i], -flat[i + 1]);
    for (let t = 0; t < triangles.length; t += 3) {
      const i = triangles[t];
      let [j, k] = [triangles[t + 1], triangles[t + 2]];
      const area2 = (flat[2 * j] - flat[2 * i]) * (flat[2 * k + 1] - flat[2 * i + 1]) - (flat[2 * k] - flat[2 * i]) * (flat[2 * j + 1] - flat[2 * i + 1]);
      const counterClockwise = area2 > 0;
      if (counterClockwise !== (kind === "floor")) [j, k] = [k, j];
      out.indices.push(base + i, base + j, base + k);
    }
  }
  out.surface(kind, firstTriangle, material);
}

/**
 * Polygons with more holes than this are triangulated by triangulate.ts's
 * sweep, O(n log n); fewer, by earcut, which is faster on small polygons (on
 * freedoom2 MAP12's 2,008 polygons, about 4x) but bridges holes in O(holes × n).
 */
export const SWEEP_TRIANGULATION_HOLES = 32;

/**
 * Triangles of one polygon (x, y pairs, outer loop then holes). Earcut also
 * takes what the sweep refuses (loops that are not a valid polygon with
 * holes), so a level with problems is still shown.
 */
export function triangulateFlat(flat: Float64Array, holeStarts: number[]): ArrayLike<number> {
  const swept = holeStarts.length > SWEEP_TRIANGULATION_HOLES ? triangulatePolygon(flat, holeStarts) : undefined;
  return swept ?? earcut(flat as unknown as number[], holeStarts, 2);
}

export { SKY_FLAT };

/** Heights of a sector's floor and ceiling. */
export interface Span {
  floor: number;
  ceiling: number;
}

/** Texture height used for alignment when the texture's own is not known (Doom's most common). */
export const DEFAULT_TEXTURE_HEIGHT = 128;

/**
 * The height of a wall texture's row 0 (before the side's y offset), by
 * Doom's pegging rules (r_segs.c): a one-sided wall hangs from the ceiling,
 * or with "lower unpegged" stands on the floor; an upper part stands on the
 * neighbour's ceiling, or with "upper unpegged" hangs from this ceiling; a
 * lower part starts at the neighbour's floor, or with "lower unpegged" at
 * this sector's ceiling (so it lines up with the wall above). The row drawn
 * at height z is then top - z + offsetY.
 */
export function wallTextureTop(kind: "wall" | "upper" | "lower", flags: number, front: Span, back: Span | undefined, textureHeight: number): number {
  const lowerUnpegged = (flags & EdgeFlag.LowerUnpegged) !== 0;
  if (kind === "wall" || !back) return lowerUnpegged ? front.floor + textureHeight : front.ceiling;
  if (kind === "upper") return (flags & EdgeFlag.UpperUnpegged) !== 0 ? front.ceiling : back.ceiling + textureHeight;
  return lowerUnpegged ? front.ceiling : back.floor;
}

/**
 * Where a two-sided edge's middle texture shows: once, in the opening
 * between the higher floor and the lower ceiling, hanging from the lower
 * ceiling or, lower unpegged, standing on the higher floor; the side's y
 * offset moves it (rowZero: the height of its row 0). Clipped to the opening.
 */
export function middleTextureSpan(
  flags: number,
  front: Span,
  back: Span,
  textureHeight: number,
  offsetY: number,
): { bottom: number; top: number; rowZero: number } {
  const floor = Math.max(front.floor, back.floor),
    ceiling = Math.min(front.ceiling, back.ceiling);
  const rowZero = ((flags & EdgeFlag.LowerUnpegged) !== 0 ? floor + textureHeight : ceiling) + offsetY;
  return { bottom: Math.max(floor, rowZero - textureHeight), top: Math.min(ceiling, rowZero), rowZero };
}

/** How a quad's texture lies: row 0's height, and the x and y offsets (texels). */
interface QuadTexture {
  top: number;
  offsetX: number;
  offsetY: number;
}

/**
 * A vertical quad along a → b between two heights, facing the left of a → b
 * (into the sector). Seen from the sector, b is on the left: the texture's
 * column 0 (plus the x offset) starts there, as each Doom side starts at the
 * end on its viewer's left.
 */
function addQuad(out: MeshBuilder, ax: number, ay: number, bx: number, by: number, bottom: number, top: number, rgb: number[], tex: QuadTexture): void {
  if (top <= bottom) return;
  const ua = Math.hypot(bx - ax, by - ay) + tex.offsetX,
    ub = tex.offsetX;
  const vBottom = tex.top - bottom + tex.offsetY,
    vTop = tex.top - top + tex.offsetY;
  const i0 = out.vertex(ax, bottom, ay, rgb, ua, vBottom);
  const i1 = out.vertex(bx, bottom, by, rgb, ub, vBottom);
  const i2 = out.vertex(bx, top, by, rgb, ub, vTop);
  const i3 = out.vertex(ax, top, ay, rgb, ua, vTop);
  // Seen from inside (the left of a → b), a is on the viewer's right and b on the
  // left, so bottom-a → top-b → bottom-b runs counter-clockwise: the front face.
  out.indices.push(i0, i2, i1, i0, i3, i2);
}

/**
 * Walls of one sector. `neighbors[k]` is the sector across its k-th loop edge (in
 * the order of derivePortals: polygons, outer then holes), or -1 for a solid wall.
 */
function addWalls(out: MeshBuilder, doc: LevelDocument, sectorIndex: number, neighbors: ArrayLike<number>, firstEdge: number, sizes: TextureHeights): void {
  const sector = doc.sectors[sectorIndex];
  let k = firstEdge;
  for (const polygon of sector.polygons) {
    for (const loop of [polygon.outer, ...polygon.holes]) {
      for (let i = 0; i < loop.length; i++, k++) {
        const a = loop[i],
          b = loop[(i + 1) % loop.length];
        const va = doc.vertices[a],
          vb = doc.vertices[b];
        const record = edgeRecordFor(doc, a, b);
        // The side facing this sector: front is the right of record.a → record.b.
        const side = record ? (record.a === a ? record.back : record.front) : undefined;
        // Walls shade by direction, so corners read in the flat colouring.
        const shade = 0.75 + 0.25 * Math.abs((vb.x - va.x) / (Math.hypot(vb.x - va.x, vb.y - va.y) || 1));
        // Doom's fake contrast (r_segs.c): walls along map x one light step darker, along y one brighter.
        out.light = Math.max(0, Math.min(255, sector.light + (va.y === vb.y ? -16 : va.x === vb.x ? 16 : 0)));
        const neighbor = neighbors[k];
        const other = neighbor < 0 ? undefined : doc.sectors[neighbor];
        const flags = record?.flags ?? 0;
        const offsetX = side?.offsetX ?? 0,
          offsetY = side?.offsetY ?? 0;
        const part = (kind: "wall" | "lower" | "upper", material: Material, bottom: number, top: number) => {
          const first = out.triangleCount;
          const tex = { top: wallTextureTop(kind, flags, sector, other, sizes(material) ?? DEFAULT_TEXTURE_HEIGHT), offsetX, offsetY };
          addQuad(out, va.x, va.y, vb.x, vb.y, bottom, top, lit(materialColor(material), sector.light, shade), tex);
          out.surface(kind, first, material, { a, b });
        };
        if (!other) part("wall", side?.middle ?? "#8a8f98", sector.floor, sector.ceiling);
        else {
          part("lower", side?.lower ?? "#7a7468", sector.floor, Math.min(other.floor, sector.ceiling));
          // Between two sky ceilings Doom draws no upper wall but sky (the "sky hack"): an outdoor step in the skyline.
          const skyline = sector.ceilingMaterial === SKY_FLAT && other.ceilingMaterial === SKY_FLAT;
          part("upper", skyline ? SKY_FLAT : (side?.upper ?? "#6d7480"), Math.max(other.ceiling, sector.floor), sector.ceiling);
          const middle = side?.middle;
          const height = middle === undefined ? undefined : sizes(middle);
          if (middle !== undefined && height !== undefined) {
            // A masked middle texture (a grate, a fence) is drawn once, not tiled up the opening (r_segs.c).
            const span = middleTextureSpan(flags, sector, other, height, offsetY);
            const first = out.triangleCount;
            addQuad(out, va.x, va.y, vb.x, vb.y, span.bottom, span.top, lit(materialColor(middle), sector.light, shade), {
              top: span.rowZero,
              offsetX,
              offsetY: 0,
            });
            out.surface("middle", first, middle, { a, b });
          }
        }
      }
    }
  }
}

const recordIndexCache = new WeakMap<LevelDocument, Map<number, number>>();

function edgeRecordFor(doc: LevelDocument, a: number, b: number) {
  let index = recordIndexCache.get(doc);
  if (!index) {
    index = new Map();
    const stride = doc.vertices.length + 1;
    doc.edges.forEach((e, i) => index!.set(Math.min(e.a, e.b) * stride + Math.max(e.a, e.b), i));
    recordIndexCache.set(doc, index);
  }
  const i = index.get(Math.min(a, b) * (doc.vertices.length + 1) + Math.max(a, b));
  return i === undefined ? undefined : doc.edges[i];
}

/** Index of each sector's first loop edge in the derivePortals order. */
export function sectorEdgeOffsets(doc: LevelDocument): Uint32Array {
  const offsets = new Uint32Array(doc.sectors.length + 1);
  for (let s = 0; s < doc.sectors.length; s++) {
    let count = 0;
    for (const polygon of doc.sectors[s].polygons) {
      count += polygon.outer.length;
      for (const hole of polygon.holes) count += hole.length;
    }
    offsets[s + 1] = offsets[s] + count;
  }
  return offsets;
}

/**
 * A wall texture's height in texels, for its alignment; undefined when the
 * texture is not known (flat colours, or a name the WAD lacks): alignment
 * then takes DEFAULT_TEXTURE_HEIGHT, and no middle texture of a two-sided
 * edge is drawn (only a known, masked texture may stand in a portal).
 */
export type TextureHeights = (material: Material) => number | undefined;

const noTextures: TextureHeights = () => undefined;

/** Builds the mesh of one sector. */
export function buildSectorMesh(
  doc: LevelDocument,
  sector: number,
  neighbors: ArrayLike<number>,
  offsets: Uint32Array,
  heights: TextureHeights = noTextures,
): SectorMesh {
  const out = new MeshBuilder();
  // Floor first and ceiling last, so a view can leave out either by drawing one index range (LevelScene.cullFlats).
  const polygons = triangulateSector(doc, sector);
  addFlat(out, doc, sector, polygons, "floor");
  addWalls(out, doc, sector, neighbors, offsets[sector], heights);
  addFlat(out, doc, sector, polygons, "ceiling");
  return out.finish(sector);
}
