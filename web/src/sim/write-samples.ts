// Writes the unit sample levels (samples.ts) to public/levels/:
//   node --import tsx web/src/sim/write-samples.ts
import { writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { createDoorwayLevel, createPatrolsLevel } from "./samples";

const dir = fileURLToPath(new URL("../../../public/levels/", import.meta.url));
for (const [file, level] of [["doorway.json", createDoorwayLevel()], ["patrols.json", createPatrolsLevel()]] as const) {
  writeFileSync(dir + file, JSON.stringify(level, null, 1) + "\n");
  process.stdout.write(`wrote ${dir + file}\n`);
}
