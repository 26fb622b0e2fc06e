// Timing of validation and packing on a Doom-sized synthetic level.
// Run: cd /work/main && npx vitest bench web/src/level --run
import { bench, describe } from "vitest";
import { createGridLevel } from "./create";
import { packLevel } from "./pack";
import { validateLevel } from "./validate";

// 41 × 41 rooms, 3 edges per side, inside one surrounding sector: 1,682
// sectors and about 20,000 loop edges (Freedoom 2 MAP12: 1,692 and 16,977).
const level = createGridLevel(41, 41, 3, true);
const json: unknown = JSON.parse(JSON.stringify(level));

describe("level module", () => {
  bench("validateLevel, 1682 sectors", () => {
    validateLevel(json);
  });
  bench("packLevel, 1682 sectors", () => {
    packLevel(level);
  });
});
