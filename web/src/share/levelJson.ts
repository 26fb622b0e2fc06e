// Levels that arrive from a link or the network: bytes → JSON → migrated,
// validated document. Not-JSON is a ShareError; level problems are returned.

import { LevelMigrationError, migrateLevel, validateLevel, type ValidationResult } from "../level/index";
import { ShareError } from "./errors";

/** Parses UTF-8 JSON bytes and checks the level; `what` names the data in errors ("The level in this link"). */
export function parseLevelJson(bytes: Uint8Array, what: string): ValidationResult {
  let text: string;
  try {
    text = new TextDecoder("utf-8", { fatal: true }).decode(bytes);
  } catch {
    throw new ShareError(`${what} is not UTF-8 text, so it cannot be a level.`);
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    throw new ShareError(`${what} is not valid JSON (${(error as Error).message}).`);
  }
  return checkLevel(json);
}

/** Migrates and validates parsed JSON; the document is present only when there are no errors. */
export function checkLevel(json: unknown): ValidationResult {
  try {
    return validateLevel(migrateLevel(json));
  } catch (error) {
    if (error instanceof LevelMigrationError) return { problems: [error.problem] };
    throw error;
  }
}

/** A level as the server hands it over: parsed JSON (a public level) or a private level's decrypted UTF-8 JSON. */
export type LevelContent = { kind: "value"; value: unknown } | { kind: "json-bytes"; bytes: Uint8Array; what: string };

/** Checks content from the server on this thread (the page hands it to its check worker instead). */
export function checkContent(content: LevelContent): ValidationResult {
  return content.kind === "value" ? checkLevel(content.value) : parseLevelJson(content.bytes, content.what);
}
