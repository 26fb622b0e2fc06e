// Reading an upload: the exact bytes, decoded as strict UTF-8 and parsed as
// JSON, then recognised as a level document (checked with the shared level
// validator) or a private-link envelope (checked structurally: the server
// never has the key, so the ciphertext is opaque to it).
//
// checkUpload is proportional to the document (and the validator may be much
// worse than linear on hostile geometry), so the server runs it only in the
// check workers (check-worker.ts, scheduled by check-pool.ts), never on the
// event loop. Only parseSmallJson runs on the event loop, on bodies it caps.
import { validateLevel } from "../../web/src/level/index";
import { ApiError } from "./errors";
import { sha256Hex } from "./ids";
import type { LevelKind } from "./store/store";

const ENVELOPE_FORMAT = "wrightwood-encrypted";
const ENVELOPE_KEYS = ["ciphertext", "format", "iv", "version"];
const BASE64URL = /^[A-Za-z0-9_-]*$/;
/** Problems listed in a 400 answer; the first error's sentence is also the message. */
const PROBLEMS_IN_ANSWER = 50;
/** A UTF-8 byte-order mark, which some editors (on Windows) write at the start of a file. */
const BOM = [0xef, 0xbb, 0xbf];

/** A JSON body as the content-type parser hands it to the routes: the bytes only, parsed later. */
export interface JsonBody {
  bytes: Buffer;
}

/** What a check worker answers for an acceptable upload. */
export interface CheckedUpload {
  kind: LevelKind;
  /** Bytes to skip before the stored body: 3 for a UTF-8 BOM, else 0. */
  start: number;
  /** SHA-256 (hex) of the stored bytes, bytes[start..]. */
  sha256: string;
}

const utf8 = new TextDecoder("utf-8", { fatal: true });

/** The length of a leading UTF-8 BOM (3) or 0. A BOM is accepted and dropped, as `wrightwood check` does. */
export function bomLength(bytes: Uint8Array): number {
  return BOM.every((byte, i) => bytes[i] === byte) ? BOM.length : 0;
}

/** Decodes strict UTF-8 (dropping a BOM) and parses JSON; throws a 400 ApiError. */
export function parseJson(bytes: Uint8Array): unknown {
  let text: string;
  try {
    text = utf8.decode(bytes);
  } catch {
    throw new ApiError(400, "invalid-utf8", "The body is not valid UTF-8 text; save the level as UTF-8 JSON.");
  }
  try {
    return JSON.parse(text);
  } catch (error) {
    const detail = error instanceof Error ? error.message : String(error);
    throw new ApiError(400, "malformed-json", `The body is not valid JSON (${detail}).`);
  }
}

/** Parses a body the event loop may parse itself (a fork request): at most `limit` bytes, else 400 with `tooLarge`. */
export function parseSmallJson(bytes: Uint8Array, limit: number, tooLarge: ApiError): unknown {
  if (bytes.length > limit) throw tooLarge;
  return bytes.length === 0 ? undefined : parseJson(bytes);
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/** The number of bytes a canonical unpadded base64url string encodes, or -1 if it is not one. */
function base64urlLength(text: unknown): number {
  if (typeof text !== "string" || !BASE64URL.test(text) || text.length % 4 === 1) return -1;
  const bytes = Buffer.from(text, "base64url");
  return bytes.toString("base64url") === text ? bytes.length : -1;
}

function checkEnvelope(value: Record<string, unknown>): void {
  const fail = (path: string, message: string): never => {
    throw new ApiError(400, "invalid-envelope", `${path}: ${message}`, [{ code: "invalid-envelope", path, message }]);
  };
  const keys = Object.keys(value).sort();
  const extra = keys.find((key) => !ENVELOPE_KEYS.includes(key));
  if (extra !== undefined) fail(`$.${extra}`, `An encrypted level has only the keys ${ENVELOPE_KEYS.join(", ")}; remove "${extra}".`);
  const missing = ENVELOPE_KEYS.find((key) => !keys.includes(key));
  if (missing !== undefined) fail(`$.${missing}`, `An encrypted level needs the key "${missing}".`);
  if (value.version !== 1) fail("$.version", "The encrypted-level version must be the number 1.");
  if (base64urlLength(value.iv) !== 12) fail("$.iv", "The iv must be 12 bytes in unpadded base64url (16 characters).");
  if (base64urlLength(value.ciphertext) < 16) {
    fail("$.ciphertext", "The ciphertext must be unpadded base64url of at least 16 bytes (AES-GCM's tag alone is 16).");
  }
}

/**
 * Classifies and checks a non-empty body for storing; throws a 400 ApiError
 * naming the JSON path of the first problem. Runs in a check worker.
 */
export function checkUpload(bytes: Uint8Array): CheckedUpload {
  const start = bomLength(bytes);
  const value = parseJson(bytes);
  const sha256 = sha256Hex(bytes.subarray(start));
  if (isObject(value) && value.format === ENVELOPE_FORMAT) {
    checkEnvelope(value);
    return { kind: "private", start, sha256 };
  }
  const result = validateLevel(value);
  if (!result.document) {
    const errors = result.problems.filter((problem) => problem.severity === "error");
    const first = errors[0];
    const problems = errors.slice(0, PROBLEMS_IN_ANSWER).map(({ code, path, message }) => ({ code, path, message }));
    const summary = first ? `${first.path}: ${first.message}` : "The level document is invalid.";
    const more = errors.length > 1 ? ` (${errors.length - 1} more problem${errors.length > 2 ? "s" : ""})` : "";
    throw new ApiError(400, "invalid-document", summary + more, problems);
  }
  return { kind: "public", start, sha256 };
}
