// The level the error-code examples and the spec's examples compile against:
// sectors "hall" (tag 1), "gate" (tag 2) and "lift" (tag 2), and one unit.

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
};
