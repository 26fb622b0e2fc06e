// Level ids and edit tokens: random, base64url, unguessable. Tokens are kept
// only as SHA-256 hashes and compared in constant time.
import { createHash, randomBytes, timingSafeEqual } from "node:crypto";

/** 128 random bits → 22 base64url characters. */
export const LEVEL_ID = /^[A-Za-z0-9_-]{22}$/;
/** 256 random bits → 43 base64url characters. */
const EDIT_TOKEN = /^[A-Za-z0-9_-]{43}$/;

export function newLevelId(): string {
  return randomBytes(16).toString("base64url");
}

export function newEditToken(): string {
  return randomBytes(32).toString("base64url");
}

export function hashToken(token: string): Buffer {
  return createHash("sha256").update(token, "utf8").digest();
}

export function tokenMatches(token: string, hash: Buffer): boolean {
  if (!EDIT_TOKEN.test(token)) return false;
  const candidate = hashToken(token);
  return candidate.length === hash.length && timingSafeEqual(candidate, hash);
}

export function sha256Hex(bytes: Uint8Array): string {
  return createHash("sha256").update(bytes).digest("hex");
}
