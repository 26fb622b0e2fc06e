// "Did you mean": candidates ranked by edit distance (Damerau-Levenshtein with
// adjacent transpositions, so `cuont` is one step from `count`).

export function editDistance(a: string, b: string): number {
  const n = a.length;
  const m = b.length;
  if (Math.abs(n - m) > 3) return Math.abs(n - m);
  let prev2 = new Array<number>(m + 1).fill(0);
  let prev = Array.from({ length: m + 1 }, (_, j) => j);
  for (let i = 1; i <= n; i++) {
    const row = new Array<number>(m + 1);
    row[0] = i;
    for (let j = 1; j <= m; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      row[j] = Math.min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) row[j] = Math.min(row[j], prev2[j - 2] + 1);
    }
    prev2 = prev;
    prev = row;
  }
  return prev[m];
}

export interface Candidate {
  name: string;
  /** What it is, for the help line: "local variable", "sector", "built-in", ... */
  what: string;
}

/**
 * The closest candidates (at most `limit`), nearest first; ties keep the order
 * given (callers list the nearest scope first). A candidate farther than a third
 * of the name's length (at least 1, at most 3) is no suggestion.
 */
export function suggest(name: string, candidates: readonly Candidate[], limit = 1): Candidate[] {
  const bound = Math.min(3, Math.max(1, Math.floor(name.length / 3)));
  const scored: { c: Candidate; d: number; order: number }[] = [];
  const seen = new Set<string>();
  candidates.forEach((c, order) => {
    if (seen.has(c.name) || c.name === name) return;
    seen.add(c.name);
    const d = editDistance(name.toLowerCase(), c.name.toLowerCase());
    if (d <= bound || (d === 0 && c.name !== name)) scored.push({ c, d, order });
  });
  scored.sort((x, y) => x.d - y.d || x.order - y.order);
  return scored.slice(0, limit).map((s) => s.c);
}
