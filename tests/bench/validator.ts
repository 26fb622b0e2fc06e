// Validator worst case: every hostile family (web/src/level/hostileLevels.ts)
// scaled to just under the 8 MiB document cap, then the validator fuzz at
// sizes up to the cap, each judged against the anchor "no input under the
// 8 MiB cap takes more than 2 s to validate in Node on this machine".
// Freedoom 2's MAP12 is timed too, for comparison with a real map.
// Run: node --import tsx tests/bench/validator.ts  (VALIDATOR_FUZZ_COUNT=N for a longer fuzz)
import { existsSync, readFileSync } from "node:fs";
import { importMap } from "../../web/src/import/index";
import { HOSTILE_FAMILIES, MAX_DOCUMENT_BYTES, levelText, sizedFamily } from "../../web/src/level/hostileLevels";
import { validateLevel } from "../../web/src/level/validate";
import { fuzzCase, runFuzzCase } from "../../web/src/level/validatorFuzz";
import { allPassed, printTable, type BenchRow } from "./table";

const ANCHOR_MS = 2000;
const WAD = "/usr/share/games/doom/freedoom2.wad";
const rows: BenchRow[] = [];

function timeValidation(input: unknown): number {
  const start = performance.now();
  validateLevel(input);
  return performance.now() - start;
}

const mb = (bytes: number) => `${(bytes / 2 ** 20).toFixed(2)} MiB`;

// 1. Each family near the cap: the slowest of three runs, after a warm-up on
// the same family at a tenth of the size (as in a server that has been
// validating uploads; a cold process adds JIT compilation on its first one).
let worst = { ms: 0, name: "" };
for (const family of HOSTILE_FAMILIES) {
  const { doc, size, count } = sizedFamily(family, MAX_DOCUMENT_BYTES);
  validateLevel(JSON.parse(levelText(family.build(Math.max(10, Math.floor(count / 10))))));
  const input: unknown = JSON.parse(levelText(doc));
  const ms = Math.max(timeValidation(input), timeValidation(input), timeValidation(input));
  if (ms > worst.ms) worst = { ms, name: family.name };
  rows.push({
    measure: `validate ${family.name} (${mb(size)}, ${count.toLocaleString("en-US")} items, ${family.expect}), slowest of 3 warm`,
    value: `${ms.toFixed(0)} ms`,
    anchor: `${ANCHOR_MS} ms`,
    ratio: `${(ms / ANCHOR_MS).toFixed(3)}x`,
    pass: ms < ANCHOR_MS,
  });
}
rows.push({
  measure: `worst validation over the ${HOSTILE_FAMILIES.length} hostile families at ~8 MiB (${worst.name})`,
  value: `${worst.ms.toFixed(0)} ms`,
  anchor: `${ANCHOR_MS} ms`,
  ratio: `${(worst.ms / ANCHOR_MS).toFixed(3)}x`,
  pass: worst.ms < ANCHOR_MS,
});

// 2. The fuzz, up to the cap.
const count = Number(process.env.VALIDATOR_FUZZ_COUNT ?? 150);
let fuzzWorst = { ms: 0, seed: 0, label: "", bytes: 0 };
let valid = 0;
for (let seed = 1; seed <= count; seed++) {
  const result = runFuzzCase(fuzzCase(seed, MAX_DOCUMENT_BYTES));
  if (result.valid) valid++;
  if (result.ms > fuzzWorst.ms) fuzzWorst = result;
}
rows.push({
  measure: `validator fuzz: ${count} seeded inputs up to 8 MiB (${valid} valid), slowest: seed ${fuzzWorst.seed}, ${fuzzWorst.label}, ${mb(fuzzWorst.bytes)}`,
  value: `${fuzzWorst.ms.toFixed(0)} ms`,
  anchor: `${ANCHOR_MS} ms`,
  ratio: `${(fuzzWorst.ms / ANCHOR_MS).toFixed(3)}x`,
  pass: fuzzWorst.ms < ANCHOR_MS,
});

// 3. A real map, for scale: the fastest of 20 warm runs.
if (existsSync(WAD)) {
  const input: unknown = JSON.parse(JSON.stringify(importMap(new Uint8Array(readFileSync(WAD)), "MAP12").document));
  for (let i = 0; i < 5; i++) validateLevel(input);
  let best = Infinity;
  for (let i = 0; i < 20; i++) best = Math.min(best, timeValidation(input));
  rows.push({
    measure: "validate freedoom2 MAP12 (1,692 sectors), fastest of 20 warm runs",
    value: `${best.toFixed(1)} ms`,
    anchor: `${ANCHOR_MS} ms`,
    ratio: `${(best / ANCHOR_MS).toFixed(4)}x`,
    pass: best < ANCHOR_MS,
  });
}

printTable("Validator worst case", rows);
process.exit(allPassed(rows) ? 0 : 1);
