// Which WADs a level's textures come from (docs/level-format.md "resources"):
// the document names its resources by file name, size and SHA-256, base first
// (an IWAD, then the PWADs over it, as Doom loads them); a viewer has a WAD
// kept in this browser by its hash (resourceStore.ts), or one of the server's
// built-in Freedoom IWADs by name. A level from Freedoom's IWADs made before
// documents named resources names it by `source`. No DOM: the rule is the
// same for the page, its workers and the tests.

import type { LevelDocument, LevelResource } from "../level/types";

/** The IWADs the server serves at /resources/NAME (server/src/resources.ts). */
export const BUILT_IN_RESOURCES = ["freedoom1.wad", "freedoom2.wad"] as const;

/** The URL scheme of a WAD kept in this browser's IndexedDB: "idb:" and its SHA-256. */
export const STORED_PREFIX = "idb:";

/** Between the URLs of a stack of resources (sourceUrls splits them). */
const STACK_SEPARATOR = "|";

/** Where the textures come from, and the resources the level names that this viewer lacks. */
export interface TextureSource {
  /**
   * The WADs to read, base first, as one key: each "/resources/freedoom2.wad" or
   * "idb:<sha256>", joined by "|" (sourceUrls); undefined when there is none.
   */
  url: string | undefined;
  /** Their file names, for messages ("freedoom2.wad + mine.wad"). */
  name: string | undefined;
  /** Resources named by the level that are neither kept here nor built in. */
  missing: LevelResource[];
}

function builtIn(name: string): string | undefined {
  const lower = name.toLowerCase();
  return (BUILT_IN_RESOURCES as readonly string[]).includes(lower) ? `/resources/${lower}` : undefined;
}

/**
 * The level's texture source: every resource it names that this viewer has
 * (kept in the browser, `stored` holding their hashes, before a built-in of
 * the same name, since the kept copy is the exact file), in the level's order,
 * each layered over the ones before (doom/layer.ts). Levels that name none
 * fall back to their `source` ("freedoom2.wad MAP01").
 */
export function textureSource(doc: LevelDocument, stored: ReadonlySet<string>): TextureSource {
  const missing: LevelResource[] = [];
  const found: { url: string; name: string }[] = [];
  for (const resource of doc.resources ?? []) {
    const url = stored.has(resource.sha256) ? STORED_PREFIX + resource.sha256 : builtIn(resource.name);
    if (!url) missing.push(resource);
    else found.push({ url, name: resource.name });
  }
  if (!found.length && !doc.resources?.length) {
    const match = /^(freedoom[12]\.wad)\b/i.exec(doc.source ?? "");
    if (match) found.push({ url: builtIn(match[1])!, name: match[1].toLowerCase() });
  }
  if (!found.length) return { url: undefined, name: undefined, missing };
  return { url: found.map((f) => f.url).join(STACK_SEPARATOR), name: found.map((f) => f.name).join(" + "), missing };
}

/** The WAD URLs of a texture source's `url`, base first. */
export function sourceUrls(url: string): string[] {
  return url.split(STACK_SEPARATOR);
}

/**
 * The built-in IWAD a PWAD's map was made for, by its marker's name: Doom II's
 * MAPxx on freedoom2.wad, Doom's ExMy on freedoom1.wad.
 */
export function baseIwadFor(map: string): (typeof BUILT_IN_RESOURCES)[number] | undefined {
  if (/^MAP\d\d$/i.test(map)) return "freedoom2.wad";
  if (/^E\dM\d$/i.test(map)) return "freedoom1.wad";
  return undefined;
}

/** A size for people: "28.6 MB", "412 KB". */
export function describeSize(bytes: number): string {
  if (bytes >= 1e6) return `${(bytes / 1e6).toFixed(1)} MB`;
  if (bytes >= 1e3) return `${Math.round(bytes / 1e3)} KB`;
  return `${bytes} bytes`;
}

/** What to tell a viewer who lacks resources: which files, and what to do. */
export function describeMissing(missing: readonly LevelResource[], texturedBy: string | undefined): string {
  const files = missing.map((r) => `${r.name} (${describeSize(r.size)}, SHA-256 ${r.sha256.slice(0, 12)}…)`).join(", ");
  const what = missing.length === 1 ? "that WAD" : "those WADs";
  const shown = texturedBy ? `its textures come from ${texturedBy} only` : "it shows flat colours";
  return `This level uses textures from ${files}, which this browser does not have; ${shown}. Drop ${what} on the page to add ${missing.length === 1 ? "it" : "them"}.`;
}
