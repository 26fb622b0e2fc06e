declare module "point-in-polygon" {
  /** True when `point` [x, y] is inside the ring of [x, y] points (even-odd). */
  export default function pointInPolygon(point: number[], polygon: number[][]): boolean;
}
