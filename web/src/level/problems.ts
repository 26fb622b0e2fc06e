// Validation problems: the severity of every code, and a collector that caps
// how many problems of one code are kept, so a badly broken map yields a
// readable report instead of a million entries.

import type { Problem, ProblemCode, Severity } from "./types";

/** The severity of each problem code. Errors block loading; warnings do not. */
export const PROBLEM_SEVERITY: Readonly<Record<ProblemCode, Severity>> = {
  "invalid-json": "error",
  "not-an-object": "error",
  "wrong-format": "error",
  "unsupported-version": "error",
  "missing-field": "error",
  "wrong-type": "error",
  "not-integer": "error",
  "out-of-range": "error",
  "dangling-index": "error",
  "loop-too-short": "error",
  "unclosed-loop": "warning",
  "zero-length-edge": "error",
  "self-intersecting-loop": "error",
  "duplicate-vertex": "warning",
  "edge-overused": "error",
  "edge-same-direction": "error",
  "hole-outside-outer": "error",
  "overlapping-sectors": "error",
  "floor-above-ceiling": "warning",
  "wrong-winding": "warning",
  "unused-vertex": "warning",
  "empty-sector": "warning",
  "unused-edge-record": "warning",
  "duplicate-edge-record": "error",
  "duplicate-group-id": "error",
  "duplicate-script-name": "error",
  "duplicate-move-name": "error",
  "move-key-order": "error",
  "move-chain": "error",
  "unit-field-ignored": "warning",
  "unit-too-wide": "warning",
  "formation-too-wide": "warning",
  "goal-unreachable": "warning",
  "too-complex": "error",
};

/** How many problems of one code are reported before a summary replaces the rest. */
export const PROBLEMS_PER_CODE = 200;

/** Longest sector name shown in a message; a longer one is cut with "…". */
const MAX_NAME_IN_MESSAGE = 40;

/**
 * How messages name a sector: `West room (sector 0)` when the user named it,
 * else `Sector 0` (`sector 0` when `start` is false, mid-sentence). The number
 * stays beside the name: the issue list and the WAD import use it too.
 */
export function sectorLabel(sectors: readonly unknown[] | undefined, index: number, start = true): string {
  const name = sectorName(sectors, index);
  return name ? `${name} (sector ${index})` : `${start ? "Sector" : "sector"} ${index}`;
}

/**
 * Several sectors, joined by ", " or " and ": `Sectors 0 and 1` when none is
 * named, else `West room (sector 0) and sector 1`.
 */
export function sectorsLabel(sectors: readonly unknown[] | undefined, indices: readonly number[], start = true, joiner = ", "): string {
  if (indices.every((i) => sectorName(sectors, i) === "")) return `${start ? "Sectors" : "sectors"} ${indices.join(joiner)}`;
  return indices.map((i, k) => sectorLabel(sectors, i, start && k === 0)).join(joiner);
}

/** The name the user gave sector `index` (cut to a readable length), or "". */
function sectorName(sectors: readonly unknown[] | undefined, index: number): string {
  const sector = sectors?.[index];
  const raw = typeof sector === "object" && sector !== null ? (sector as { name?: unknown }).name : undefined;
  const name = typeof raw === "string" ? raw.trim() : "";
  return name.length > MAX_NAME_IN_MESSAGE ? `${name.slice(0, MAX_NAME_IN_MESSAGE - 1)}…` : name;
}

export function hasErrors(problems: readonly Problem[]): boolean {
  return problems.some((problem) => problem.severity === "error");
}

/** Collects problems, keeping at most PROBLEMS_PER_CODE of each code. */
export class ProblemReport {
  private readonly kept: Problem[] = [];
  private readonly counts = new Map<ProblemCode, number>();
  /** Codes whose collection stopped before every instance was found (see truncate). */
  private readonly truncated = new Set<ProblemCode>();
  private errors = 0;

  /**
   * Adds a problem. `path` and `message` may be functions, called only when
   * the problem is kept, so a map with a million problems of one code does
   * not build a million messages.
   */
  add(code: ProblemCode, path: string | (() => string), message: string | (() => string), at?: { x: number; y: number }): void {
    const count = (this.counts.get(code) ?? 0) + 1;
    this.counts.set(code, count);
    const severity = PROBLEM_SEVERITY[code];
    if (severity === "error") this.errors++;
    if (count > PROBLEMS_PER_CODE) return;
    const problem: Problem = { code, severity, path: typeof path === "string" ? path : path(), message: typeof message === "string" ? message : message() };
    if (at) problem.at = { x: at.x, y: at.y };
    this.kept.push(problem);
  }

  /**
   * Says that more problems of `code` exist than were collected: a check
   * stopped looking once it had found PROBLEMS_PER_CODE of them, so the
   * summary gives no total. `code` must already have at least one problem.
   */
  truncate(code: ProblemCode): void {
    this.truncated.add(code);
  }

  get errorCount(): number {
    return this.errors;
  }

  /** The kept problems, plus one summary per code that went over the cap. */
  finish(): Problem[] {
    const problems = this.kept.slice();
    for (const [code, count] of this.counts) {
      if (this.truncated.has(code)) {
        problems.push({
          code,
          severity: PROBLEM_SEVERITY[code],
          path: "$",
          message: `More "${code}" problems not listed: the check stops collecting them after ${Math.min(count, PROBLEMS_PER_CODE)}; fix the ones above and validate again.`,
        });
        continue;
      }
      if (count <= PROBLEMS_PER_CODE) continue;
      const more = count - PROBLEMS_PER_CODE;
      problems.push({
        code,
        severity: PROBLEM_SEVERITY[code],
        path: "$",
        message: `${more} more "${code}" problem${more === 1 ? "" : "s"} not listed (${count} in all); fix the ones above and validate again.`,
      });
    }
    return problems;
  }
}
