// Level documents that are valid-looking but expensive to check (issue 11),
// shared by the hostile-upload tests and the server bench.

function level(name: string, vertices: { x: number; y: number }[], loops: number[][]): string {
  const sectors = loops.map((outer) => ({
    polygons: [{ outer, holes: [] }],
    floor: 0,
    ceiling: 128,
    light: 128,
    floorMaterial: "#000000",
    ceilingMaterial: "#000000",
  }));
  return JSON.stringify({ format: "wrightwood-level", version: 1, name, vertices, edges: [], sectors, things: [], scripts: [], moves: [] });
}

/**
 * n thin parallel diagonal strips across a 2,000,000-unit square: every
 * bounding box overlaps every other and no edges cross (a quadratic pair
 * check's worst case). n = 8000 is 2 MB; n = 32000, 8.2 MB, is near the cap.
 */
export function stripsLevel(n: number): string {
  const L = 1e6;
  const vertices: { x: number; y: number }[] = [];
  const loops: number[][] = [];
  for (let i = 0; i < n; i++) {
    const o = -L + 4 * i;
    const k = vertices.length;
    vertices.push({ x: o, y: -L }, { x: o + 2, y: -L }, { x: o + 2 + 2 * L - 4 * n, y: L }, { x: o + 2 * L - 4 * n, y: L });
    loops.push([k, k + 1, k + 2, k + 3]);
  }
  return level("strips", vertices, loops);
}

/** n stacked triangles that all overlap (sector i: (i, 0), (1e6 + i, 1), (i, 1e6 − i)); 6,000 is 1.2 MB. */
export function stackedTrianglesLevel(n: number): string {
  const vertices: { x: number; y: number }[] = [];
  const loops: number[][] = [];
  for (let i = 0; i < n; i++) {
    const k = vertices.length;
    vertices.push({ x: i, y: 0 }, { x: 1e6 + i, y: 1 }, { x: i, y: 1e6 - i });
    loops.push([k, k + 1, k + 2]);
  }
  return level("stacked triangles", vertices, loops);
}
