// The level the error-code examples and the spec's examples compile against:
// sectors "hall" (tag 1), "gate" (tag 2) and "lift" (tag 2), edges 0 to 3 (edges 2
// and 3 with tag 5: the gate's two sides), and one unit.

import type { LevelNames } from "./levelNames";

export const EXAMPLE_LEVEL: LevelNames = {
  sectors: new Map([
    ["hall", 0],
    ["gate", 1],
    ["lift", 2],
  ]),
  tags: new Map([
    [1, [0]],
    [2, [1, 2]],
  ]),
  unitCount: 1,
  sectorCount: 3,
  edges: [
    [0, 1, 0, 0, 128, 0],
    [1, 2, 128, 0, 128, 128],
    [3, 4, 128, 32, 128, 96],
    [5, 6, 160, 96, 160, 32],
  ],
  edgeTags: new Map([[5, [2, 3]]]),
  moves: ["slash_lr", "block_high"],
};
