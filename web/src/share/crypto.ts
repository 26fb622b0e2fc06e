// Private links: the browser encrypts the level with AES-GCM (256-bit key) and
// the key travels in the URL fragment ("#k=<base64url raw key>"), which never
// reaches the server. The server stores only the envelope below.

import type { LevelDocument } from "../level/index";
import { decodeBase64url, encodeBase64url } from "./base64url";
import { ShareError } from "./errors";

export const ENVELOPE_FORMAT = "wrightwood-encrypted";
export const ENVELOPE_VERSION = 1;
const IV_BYTES = 12;
const KEY_BYTES = 32;
/**
 * Largest plaintext accepted from a private level, the same cap as a link's
 * inflated level. The plaintext is not compressed, so it is never larger than
 * the ciphertext: checking the ciphertext's length before decoding bounds the
 * memory and time a hostile envelope can take.
 */
export const MAX_PLAINTEXT_BYTES = 64 * 1024 * 1024;
const GCM_TAG_BYTES = 16;

/** What the server stores for a private level; the plaintext is the level's UTF-8 JSON. */
export interface EncryptedEnvelope {
  format: typeof ENVELOPE_FORMAT;
  version: typeof ENVELOPE_VERSION;
  /** base64url of the 12-byte nonce. */
  iv: string;
  /** base64url of the ciphertext with the 16-byte GCM tag appended. */
  ciphertext: string;
}

function subtle(): SubtleCrypto {
  const api = globalThis.crypto?.subtle;
  if (!api) throw new ShareError("This browser cannot encrypt (Web Crypto is only available on https:// pages and localhost); use a public link instead.");
  return api;
}

/** A new random key for a private level. */
export function generateLinkKey(): Promise<CryptoKey> {
  return subtle().generateKey({ name: "AES-GCM", length: 256 }, true, ["encrypt", "decrypt"]);
}

/** The key as it appears after "#k=". */
export async function exportLinkKey(key: CryptoKey): Promise<string> {
  return encodeBase64url(new Uint8Array(await subtle().exportKey("raw", key)));
}

/** Reads the "#k=" text of a link back into a key. */
export async function importLinkKey(text: string): Promise<CryptoKey> {
  const raw = decodeBase64url(text, "The key in this link");
  if (raw.length !== KEY_BYTES) {
    throw new ShareError(
      `The key in this link is ${raw.length} bytes long; a private link's key is ${KEY_BYTES} bytes (43 characters after "#k="). The link was probably cut short; copy it again in full.`,
    );
  }
  return subtle().importKey("raw", raw as Uint8Array<ArrayBuffer>, { name: "AES-GCM" }, true, ["encrypt", "decrypt"]);
}

export async function encryptLevel(doc: LevelDocument, key: CryptoKey): Promise<EncryptedEnvelope> {
  const iv = globalThis.crypto.getRandomValues(new Uint8Array(IV_BYTES));
  const plaintext = new TextEncoder().encode(JSON.stringify(doc));
  const ciphertext = await subtle().encrypt({ name: "AES-GCM", iv }, key, plaintext);
  return { format: ENVELOPE_FORMAT, version: ENVELOPE_VERSION, iv: encodeBase64url(iv), ciphertext: encodeBase64url(new Uint8Array(ciphertext)) };
}

/** Whether a body from the server is an encrypted envelope (rather than a level). */
export function isEnvelope(value: unknown): boolean {
  return typeof value === "object" && value !== null && (value as { format?: unknown }).format === ENVELOPE_FORMAT;
}

/** Checks an envelope from the network; throws ShareError saying what is wrong. */
export function readEnvelope(value: unknown): EncryptedEnvelope {
  if (!isEnvelope(value)) throw new ShareError(`The private level is not an encrypted envelope (no "format": "${ENVELOPE_FORMAT}").`);
  const envelope = value as Record<string, unknown>;
  if (envelope.version !== ENVELOPE_VERSION)
    throw new ShareError(
      `The private level uses encryption format version ${String(envelope.version)}; this Wrightwood reads version ${ENVELOPE_VERSION}. Update Wrightwood to open it.`,
    );
  if (typeof envelope.iv !== "string" || typeof envelope.ciphertext !== "string")
    throw new ShareError('The private level\'s envelope lacks "iv" or "ciphertext".');
  if (Math.floor((envelope.ciphertext.length * 3) / 4) - GCM_TAG_BYTES > MAX_PLAINTEXT_BYTES) {
    throw new ShareError(
      `The private level is larger than ${MAX_PLAINTEXT_BYTES >> 20} MiB once decrypted; Wrightwood does not open levels that large from a link.`,
    );
  }
  return { format: ENVELOPE_FORMAT, version: ENVELOPE_VERSION, iv: envelope.iv, ciphertext: envelope.ciphertext };
}

/** Decrypts an envelope to the level's UTF-8 JSON bytes. Throws ShareError for a wrong key or damaged data. */
export async function decryptEnvelope(envelope: EncryptedEnvelope, key: CryptoKey): Promise<Uint8Array> {
  const iv = decodeBase64url(envelope.iv, "The private level's nonce");
  if (iv.length !== IV_BYTES) throw new ShareError(`The private level's nonce is ${iv.length} bytes; it must be ${IV_BYTES}.`);
  const ciphertext = decodeBase64url(envelope.ciphertext, "The private level's ciphertext");
  try {
    const plaintext = await subtle().decrypt({ name: "AES-GCM", iv: iv as Uint8Array<ArrayBuffer> }, key, ciphertext as Uint8Array<ArrayBuffer>);
    return new Uint8Array(plaintext);
  } catch {
    // AES-GCM cannot tell a wrong key from altered ciphertext: both fail the tag check.
    throw new ShareError(
      'This link\'s key does not open the level: the key after "#k=" is not the one it was encrypted with (or the stored data was altered). Ask for the link again and copy it in full.',
    );
  }
}
