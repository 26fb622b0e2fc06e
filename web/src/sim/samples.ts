// The unit sample levels of public/levels/ (doorway.json, patrols.json), built
// in code so tests and the files agree. Regenerate the files with
//   node --import tsx web/src/sim/write-samples.ts
//
// Scale: units keep the core's default size (hard radius 16, soft 24 map
// units). The "4-unit doorway" is 4 unit diameters wide, 128 map units: the
// proportions of the core's own door test (a 4-map-unit door for units of
// radius 0.5, core-wasm/test/test_world.c) scaled by 32. A door two
// diameters wide (64) jams when the groups meet head-on in it (a known weak
// spot of the core, docs/units.md "Benchmarks").

import { createEmptyLevel } from "../level/create";
import { EdgeFlag, type Edge, type LevelDocument, type Loop, type Sector, type Thing, type UnitFields, type UnitOrder } from "../level/types";

function sector(outer: Loop, holes: Loop[], floor: number, ceiling: number, light: number, name: string): Sector {
  return { polygons: [{ outer, holes }], floor, ceiling, light, floorMaterial: "#5a5a5a", ceilingMaterial: "#303030", name };
}

function portal(a: number, b: number): Edge {
  return { a, b, flags: EdgeFlag.TwoSided, special: 0, tag: 0 };
}

function unit(x: number, y: number, angle: number, fields?: UnitFields, order?: UnitOrder): Thing {
  const thing: Thing = { x, y, angle, type: "unit" };
  if (fields) thing.unit = fields;
  if (order) thing.order = order;
  return thing;
}

/**
 * Two 512×512 rooms joined by a doorway 128 map units wide and 32 deep (its
 * own sector, with a lower ceiling). Group "west" (6 units, box formation,
 * priority 1) crosses east while group "east" (5 units, line formation,
 * starting further from the door) crosses west; they meet at the door.
 */
export function createDoorwayLevel(): LevelDocument {
  const level = createEmptyLevel("Doorway");
  level.vertices = [
    { x: 0, y: 0 }, { x: 512, y: 0 }, { x: 512, y: 192 }, { x: 512, y: 320 }, { x: 512, y: 512 }, { x: 0, y: 512 },
    { x: 544, y: 192 }, { x: 544, y: 320 },
    { x: 544, y: 0 }, { x: 1056, y: 0 }, { x: 1056, y: 512 }, { x: 544, y: 512 },
  ];
  level.sectors = [
    sector([0, 1, 2, 3, 4, 5], [], 0, 128, 192, "west room"),
    sector([2, 6, 7, 3], [], 0, 96, 160, "doorway"),
    sector([8, 9, 10, 11, 7, 6], [], 0, 128, 192, "east room"),
  ];
  level.edges = [portal(2, 3), portal(6, 7)];
  level.groups = [
    { id: "west", formation: { shape: "box", spacing: 48, facing: 0 }, order: { kind: "move", to: { x: 864, y: 256 } } },
    { id: "east", formation: { shape: "line", spacing: 48, facing: 180 }, order: { kind: "move", to: { x: 192, y: 256 } } },
  ];
  level.things = [{ x: 64, y: 64, angle: 0, type: "player-start" }];
  for (const [x, y] of [[224, 304], [224, 256], [224, 208], [176, 304], [176, 256], [176, 208]]) {
    level.things.push(unit(x, y, 0, { group: "west", priority: 1 }));
  }
  for (const y of [160, 208, 256, 304, 352]) level.things.push(unit(1000, y, 180, { group: "east" }));
  return level;
}

/**
 * A 1280×1024 courtyard with four 64×64 pillars (holes). A wedge of five
 * crosses to the east side; one unit patrols a loop round the south-east
 * pillar, one patrols back and forth along the south wall, one follows
 * waypoints along the north, one holds its ground in the way of nobody, and
 * a slower, bigger unit stands (stop order).
 */
export function createPatrolsLevel(): LevelDocument {
  const level = createEmptyLevel("Patrols");
  const vertices = [{ x: 0, y: 0 }, { x: 1280, y: 0 }, { x: 1280, y: 1024 }, { x: 0, y: 1024 }];
  const holes: Loop[] = [];
  for (const [x, y] of [[320, 288], [320, 672], [896, 288], [896, 672]]) {
    const base = vertices.length;
    // Clockwise: a hole.
    vertices.push({ x, y }, { x, y: y + 64 }, { x: x + 64, y: y + 64 }, { x: x + 64, y });
    holes.push([base, base + 1, base + 2, base + 3]);
  }
  level.vertices = vertices;
  level.sectors = [sector([0, 1, 2, 3], holes, 0, 160, 208, "courtyard")];
  level.groups = [{ id: "squad", formation: { shape: "wedge", spacing: 48, facing: 0 }, order: { kind: "move", to: { x: 1120, y: 512 } } }];
  level.things = [{ x: 64, y: 960, angle: 0, type: "player-start" }];
  for (const [x, y] of [[208, 512], [160, 560], [160, 464], [112, 608], [112, 416]]) {
    level.things.push(unit(x, y, 0, { group: "squad" }));
  }
  level.things.push(
    unit(832, 224, 0, { maxSpeed: 96 }, {
      kind: "patrol",
      mode: "loop",
      points: [{ x: 1024, y: 224 }, { x: 1024, y: 416 }, { x: 832, y: 416 }, { x: 832, y: 224 }],
    }),
    unit(160, 128, 0, { priority: 2 }, { kind: "patrol", mode: "pingpong", points: [{ x: 160, y: 128 }, { x: 640, y: 128 }, { x: 1120, y: 128 }] }),
    unit(160, 896, 0, undefined, { kind: "waypoints", points: [{ x: 640, y: 848 }, { x: 1120, y: 896 }] }),
    unit(640, 976, 270, { priority: 5 }, { kind: "hold" }),
    unit(1184, 960, 180, { hardRadius: 24, softRadius: 32, maxSpeed: 80, turnRadius: 32 }, { kind: "stop" }),
  );
  return level;
}
