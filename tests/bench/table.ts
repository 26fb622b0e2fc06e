// The table every benchmark prints: one row per measure, with the anchor it is
// judged against and the ratio, measured in the same run.
import { cpus } from "node:os";
import { fileURLToPath } from "node:url";

export interface BenchRow {
  measure: string;
  value: string;
  anchor: string;
  ratio: string;
  /** undefined: informational, no anchor to pass or fail. */
  pass: boolean | undefined;
}

export function printTable(title: string, rows: readonly BenchRow[]): void {
  const header = ["measure", "value", "anchor", "ratio", "ok"];
  const table = rows.map((r) => [r.measure, r.value, r.anchor, r.ratio, r.pass === undefined ? "" : r.pass ? "PASS" : "FAIL"]);
  const widths = header.map((h, i) => Math.max(h.length, ...table.map((t) => t[i].length)));
  const line = (cells: string[]) => `| ${cells.map((c, i) => c.padEnd(widths[i])).join(" | ")} |`;
  process.stdout.write(`\n${title} — ${cpus().length} cores (${cpus()[0]?.model ?? "?"}), Node ${process.version}\n\n`);
  process.stdout.write(`${line(header)}\n|${widths.map((w) => "-".repeat(w + 2)).join("|")}|\n`);
  for (const t of table) process.stdout.write(`${line(t)}\n`);
}

/** True when no row failed its anchor. */
export function allPassed(rows: readonly BenchRow[]): boolean {
  return rows.every((r) => r.pass !== false);
}

/**
 * Runs a bench's `main` when its file is the one Node was started with
 * (`node --import tsx tests/bench/X.ts`), not when all.mjs imports it: exit 0
 * when every anchor held, 1 when one was missed, 2 when the bench failed.
 */
export function runIfMain(moduleUrl: string, main: () => Promise<boolean>): void {
  if (!process.argv[1] || fileURLToPath(moduleUrl) !== process.argv[1]) return;
  main().then(
    (ok) => process.exit(ok ? 0 : 1),
    (error) => {
      console.error(error);
      process.exit(2);
    },
  );
}
