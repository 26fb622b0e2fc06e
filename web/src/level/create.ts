// Sample documents: an empty level, a small two-room level, and a synthetic
// grid of rooms the size of a large Doom map (for tests and benchmarks).

import { EdgeFlag, LEVEL_FORMAT, LEVEL_VERSION, type Edge, type LevelDocument, type Loop, type Sector, type Vertex } from "./types";
import { edgeKey } from "./topology";

export function createEmptyLevel(name: string): LevelDocument {
  return { format: LEVEL_FORMAT, version: LEVEL_VERSION, name, vertices: [], edges: [], sectors: [], things: [], scripts: [], moves: [] };
}

function room(outer: Loop, holes: Loop[], floor: number, ceiling: number, light: number): Sector {
  return { polygons: [{ outer, holes }], floor, ceiling, light, floorMaterial: "#5a5a5a", ceilingMaterial: "#303030" };
}

/**
 * Two 256×256 rooms sharing the wall x = 256 (a portal), the east room with
 * a 64×64 pillar (a hole), and a player start in the west room.
 */
export function createRoomLevel(): LevelDocument {
  const level = createEmptyLevel("Two rooms");
  level.vertices = [
    { x: 0, y: 0 },
    { x: 256, y: 0 },
    { x: 256, y: 256 },
    { x: 0, y: 256 },
    { x: 512, y: 0 },
    { x: 512, y: 256 },
    { x: 352, y: 96 },
    { x: 352, y: 160 },
    { x: 416, y: 160 },
    { x: 416, y: 96 },
  ];
  level.sectors = [room([0, 1, 2, 3], [], 0, 128, 192), room([1, 4, 5, 2], [[6, 7, 8, 9]], 16, 128, 160)];
  level.edges = [{ a: 1, b: 2, flags: EdgeFlag.TwoSided, special: 0, tag: 0 }];
  level.things = [{ x: 128, y: 128, angle: 0, type: "player-start" }];
  return level;
}

/**
 * A columns × rows grid of square rooms, each side split into `segments`
 * edges, every wall between rooms a portal, with an edge record per wall.
 * With `surround`, one large sector encloses the grid as a hole.
 * 41 × 41 rooms with 3 segments per side is about MAP12 of freedoom2 in size.
 */
export function createGridLevel(columns: number, rows: number, segments: number, surround = false): LevelDocument {
  const level = createEmptyLevel(`Grid ${columns}x${rows}`);
  const size = 96 * segments;
  const indexOf = new Map<number, number>();
  const vertex = (x: number, y: number): number => {
    const key = (x + 2 ** 20) * 2 ** 22 + (y + 2 ** 20);
    let index = indexOf.get(key);
    if (index === undefined) {
      index = level.vertices.length;
      level.vertices.push({ x, y } satisfies Vertex);
      indexOf.set(key, index);
    }
    return index;
  };
  /** The vertices from (x0, y0) towards (x1, y1), `count` edges apart, excluding the end. */
  const side = (loop: Loop, x0: number, y0: number, x1: number, y1: number, count = segments) => {
    for (let k = 0; k < count; k++) {
      loop.push(vertex(x0 + ((x1 - x0) / count) * k, y0 + ((y1 - y0) / count) * k));
    }
  };
  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < columns; i++) {
      const x0 = i * size,
        y0 = j * size,
        x1 = x0 + size,
        y1 = y0 + size;
      const outer: Loop = [];
      side(outer, x0, y0, x1, y0);
      side(outer, x1, y0, x1, y1);
      side(outer, x1, y1, x0, y1);
      side(outer, x0, y1, x0, y0);
      level.sectors.push(room(outer, [], ((i + j) % 4) * 8, 128 + (i % 3) * 16, 128 + ((i * 7 + j) % 128)));
    }
  }
  if (surround) {
    const w = columns * size,
      h = rows * size,
      margin = size;
    const hole: Loop = [];
    side(hole, 0, 0, 0, h, rows * segments);
    side(hole, 0, h, w, h, columns * segments);
    side(hole, w, h, w, 0, rows * segments);
    side(hole, w, 0, 0, 0, columns * segments);
    const outer = [vertex(-margin, -margin), vertex(w + margin, -margin), vertex(w + margin, h + margin), vertex(-margin, h + margin)];
    level.sectors.push(room(outer, [hole], 0, 256, 255));
  }
  const seen = new Set<number>();
  for (const sector of level.sectors) {
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        for (let k = 0; k < loop.length; k++) {
          const a = loop[k],
            b = loop[(k + 1) % loop.length];
          const key = edgeKey(a, b);
          if (seen.has(key)) continue;
          seen.add(key);
          level.edges.push({ a, b, flags: EdgeFlag.Blocking, special: 0, tag: 0 } satisfies Edge);
        }
      }
    }
  }
  level.things.push({ x: size / 2, y: size / 2, angle: 90, type: "player-start" });
  return level;
}
