// Links without a server: the whole level travels in the URL fragment as
// "#z=" + base64url(deflate(UTF-8 JSON)). The fragment never reaches the server.

import { deflateSync, Inflate } from "fflate";
import type { LevelDocument, ValidationResult } from "../level/index";
import { decodeBase64url, encodeBase64url } from "./base64url";
import { ShareError } from "./errors";
import { parseLevelJson } from "./levelJson";

/**
 * The longest fragment link offered, in characters of the whole URL. Browsers
 * accept far longer URLs, but chat tools, mail clients and servers' logs cut
 * them; 32 KiB stays safe in all the common ones.
 */
export const FRAGMENT_LINK_LIMIT = 32 * 1024;

/** Largest inflated size accepted from a link (a deflate bomb guard). */
export const MAX_INFLATED_BYTES = 64 * 1024 * 1024;

/**
 * Compressed bytes handed to the inflater at a time. Deflate expands at most
 * about 1032:1, so one slice inflates to at most ~4 MiB: the cap is checked
 * after every slice, long before a bomb has been inflated.
 */
export const INFLATE_SLICE_BYTES = 4 * 1024;

/** The fragment ("#z=...") that carries `doc`. */
export function encodeFragment(doc: LevelDocument): string {
  const json = new TextEncoder().encode(JSON.stringify(doc));
  return `#z=${encodeBase64url(deflateSync(json, { level: 9 }))}`;
}

export interface FragmentLink {
  url: string;
  /** Whether the URL fits FRAGMENT_LINK_LIMIT. */
  fits: boolean;
}

/** The fragment link of `doc` at `base` (e.g. "https://host/"), and whether it is short enough to offer. */
export function fragmentLink(doc: LevelDocument, base: string): FragmentLink {
  const url = base + encodeFragment(doc);
  return { url, fits: url.length <= FRAGMENT_LINK_LIMIT };
}

/**
 * Decodes the data of a "#z=" fragment (the text after "z=") and validates the
 * level. Throws ShareError when the data is not a level at all (empty, bad
 * base64, bad deflate, too large, bad UTF-8, bad JSON); level problems come
 * back in the result.
 */
export function decodeFragment(data: string): ValidationResult {
  if (data === "")
    throw new ShareError(
      'This link carries no level: there is nothing after "#z=". The link was probably cut short when it was copied; copy it again in full.',
    );
  const compressed = decodeBase64url(data, "The level in this link");
  return parseLevelJson(inflateLimited(compressed), "The level in this link");
}

/**
 * Inflates slice by slice and stops as soon as the output passes `cap`, so a
 * tiny hostile link can neither exhaust memory nor hold the thread for long:
 * at most `cap` plus one slice's output is ever produced. `progress` hears the
 * compressed bytes consumed and the bytes produced so far after every slice.
 */
export function inflateLimited(compressed: Uint8Array, cap = MAX_INFLATED_BYTES, progress?: (consumed: number, produced: number) => void): Uint8Array {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let done = false;
  const inflater = new Inflate((chunk, final) => {
    total += chunk.length;
    chunks.push(chunk);
    done = final;
  });
  for (let offset = 0; offset < compressed.length || offset === 0; offset += INFLATE_SLICE_BYTES) {
    const end = Math.min(compressed.length, offset + INFLATE_SLICE_BYTES);
    try {
      inflater.push(compressed.subarray(offset, end), end === compressed.length);
    } catch (error) {
      throw damaged((error as Error).message);
    }
    progress?.(end, total);
    if (total > cap)
      throw new ShareError(`The level in this link inflates to more than ${formatMiB(cap)}; Wrightwood does not open levels that large from a link.`);
    if (end === compressed.length) break;
  }
  if (!done) throw damaged("it ends too early");
  const bytes = new Uint8Array(total);
  let offset = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, offset);
    offset += chunk.length;
  }
  return bytes;
}

function formatMiB(bytes: number): string {
  return bytes >= 1 << 20 ? `${Math.round(bytes / (1 << 20))} MiB` : `${bytes} bytes`;
}

function damaged(reason: string): ShareError {
  return new ShareError(
    `The level in this link is damaged: its compressed data does not inflate (${reason}). The link was probably cut short when it was copied; copy it again in full.`,
  );
}
