// Map titles a WAD declares, for the map picker: UMAPINFO's `levelname`, the
// ZDoom MAPINFO forms `map MAP01 "Title"`, and a DEHACKED lump's BEX [STRINGS]
// (HUSTR_1, HUSTR_E1M1, PHUSTR_1, THUSTR_1: the names Doom's automap shows).
// Titles are best effort: an unreadable lump gives no titles, never an error.

import type { Wad } from "./wad";

/** The longest lump read for titles; a bigger one is skipped (titles are a few KiB). */
const MAX_TITLE_LUMP = 1 << 20;
const MAX_TITLE_LENGTH = 80;

/** Titles by map marker name (upper case), from every title lump in the WAD; later lumps win. */
export function mapTitles(bytes: Uint8Array, wad: Wad): Map<string, string> {
  const titles = new Map<string, string>();
  for (const lump of wad.lumps) {
    const parse = PARSERS[lump.name];
    if (!parse || lump.size > MAX_TITLE_LUMP || lump.offset < 0 || lump.size < 0 || lump.offset + lump.size > bytes.length) continue;
    const text = new TextDecoder("latin1").decode(bytes.subarray(lump.offset, lump.offset + lump.size));
    for (const [map, title] of parse(text)) {
      const clean = title.replace(/\s+/g, " ").trim().slice(0, MAX_TITLE_LENGTH);
      if (clean) titles.set(map.toUpperCase(), clean);
    }
  }
  return titles;
}

type TitleParser = (text: string) => Iterable<[string, string]>;

const PARSERS: Record<string, TitleParser> = {
  UMAPINFO: umapinfoTitles,
  MAPINFO: mapinfoTitles,
  ZMAPINFO: mapinfoTitles,
  DEHACKED: dehackedTitles,
};

/** `map MAP01 { levelname = "Entryway" ... }` */
function* umapinfoTitles(text: string): Iterable<[string, string]> {
  const block = /\bmap\s+([A-Za-z0-9_]+)\s*\{([^}]*)\}/gi;
  for (const m of text.matchAll(block)) {
    const name = /\blevelname\s*=\s*"([^"]*)"/i.exec(m[2]);
    if (name) yield [m[1], name[1]];
  }
}

/** `map MAP01 "Entryway"`; the `lookup` form names a string table entry, which is not read. */
function* mapinfoTitles(text: string): Iterable<[string, string]> {
  for (const m of text.matchAll(/^\s*map\s+([A-Za-z0-9_]+)\s+"([^"]*)"/gim)) yield [m[1], m[2]];
}

/** The map a Doom automap title string names, and whether it is Doom's own (HUSTR) name. */
function mapOfString(key: string): { map: string; primary: boolean } | undefined {
  const episode = /^HUSTR_E(\d)M(\d)$/.exec(key);
  if (episode) return { map: `E${episode[1]}M${episode[2]}`, primary: true };
  const numbered = /^(P|T)?HUSTR_(\d{1,2})$/.exec(key);
  if (numbered) return { map: `MAP${numbered[2].padStart(2, "0")}`, primary: numbered[1] === undefined };
  return undefined;
}

/**
 * BEX `[STRINGS]` sections: `KEY = text`, a trailing backslash continuing the
 * text. Plutonia's and TNT's names (PHUSTR, THUSTR) stand in only where the
 * lump gives no HUSTR name for the map.
 */
function dehackedTitles(text: string): Iterable<[string, string]> {
  const titles = new Map<string, string>();
  const fallback = new Map<string, string>();
  let inStrings = false;
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    const section = /^\s*\[([A-Za-z]+)\]/.exec(line);
    if (section) {
      inStrings = section[1].toUpperCase() === "STRINGS";
      continue;
    }
    if (!inStrings) continue;
    const entry = /^\s*([A-Za-z0-9_]+)\s*=\s*(.*)$/.exec(line);
    if (!entry) continue;
    let value = entry[2];
    while (value.endsWith("\\") && i + 1 < lines.length) value = value.slice(0, -1) + lines[++i].trim();
    const named = mapOfString(entry[1].toUpperCase());
    if (named) (named.primary ? titles : fallback).set(named.map, value);
  }
  for (const [map, title] of fallback) if (!titles.has(map)) titles.set(map, title);
  return titles;
}
