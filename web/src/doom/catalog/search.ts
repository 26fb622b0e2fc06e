// Search-as-you-type over a catalogue (things, linedef specials, sector
// effects): every word typed must match, either the start of the entry's
// number or a piece of its name, group or keywords. The best matches come
// first: the exact number, then names that start with what was typed, then
// words matched at their start, then anywhere; ties keep catalogue order.

export interface CatalogEntry {
  number: number;
  name: string;
  /** The group heading it is listed under ("Monsters", "Doors"). */
  group: string;
  /** More words to match, e.g. a special's trigger ("SR switch, repeatable") or a key colour. */
  keywords?: string;
}

const escape = (word: string) => word.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");

/** -1: no match; else lower is better (see the file comment). */
function rank(entry: CatalogEntry, query: string, words: string[]): number {
  const number = String(entry.number);
  if (query === number) return 0;
  const name = entry.name.toLowerCase();
  const text = `${name} ${entry.group} ${entry.keywords ?? ""}`.toLowerCase();
  let atStarts = true;
  for (const word of words) {
    if (/^\d+$/.test(word) && number.startsWith(word)) continue;
    if (!text.includes(word)) return -1;
    if (!new RegExp(`(^|[^a-z0-9])${escape(word)}`).test(text)) atStarts = false;
  }
  if (name.startsWith(query)) return 1;
  return atStarts ? 2 : 3;
}

/** The entries matching `query` (case-insensitive), best first; all of them, in order, for an empty query. */
export function searchCatalog<T extends CatalogEntry>(entries: readonly T[], query: string): T[] {
  const q = query.trim().toLowerCase().replace(/\s+/g, " ");
  if (!q) return [...entries];
  const words = q.split(" ");
  const ranked: { entry: T; rank: number; order: number }[] = [];
  entries.forEach((entry, order) => {
    const r = rank(entry, q, words);
    if (r >= 0) ranked.push({ entry, rank: r, order });
  });
  ranked.sort((a, b) => a.rank - b.rank || a.order - b.order);
  return ranked.map((r) => r.entry);
}
