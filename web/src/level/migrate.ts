// The migration hook: upgrades an older level document, one version at a time,
// to the current format before validation. A step takes a document of version
// n and returns one of version n + 1; it never mutates its input.

import { LEVEL_VERSION, type Problem } from "./types";
import { PROBLEM_SEVERITY } from "./problems";

export type MigrationStep = (level: Record<string, unknown>) => Record<string, unknown>;

/**
 * Upgrade steps keyed by the version they upgrade from. Version 1 is current,
 * so the table is empty; the first format change adds `1: (level) => ...`.
 */
export const MIGRATIONS: Readonly<Record<number, MigrationStep>> = {};

/** Thrown by migrateLevel when a level cannot be brought to the current version. */
export class LevelMigrationError extends Error {
  constructor(readonly problem: Problem) {
    super(problem.message);
    this.name = "LevelMigrationError";
  }
}

function unsupported(message: string): LevelMigrationError {
  return new LevelMigrationError({ code: "unsupported-version", severity: PROBLEM_SEVERITY["unsupported-version"], path: "$.version", message });
}

/**
 * Reads `version` and applies the upgrade steps from it to `currentVersion`.
 * Input that is not an object or has no integer version is returned unchanged
 * (validation reports it). Throws LevelMigrationError for versions newer than
 * supported, below 1, or with no upgrade step.
 */
export function migrateLevel(json: unknown, steps: Readonly<Record<number, MigrationStep>> = MIGRATIONS, currentVersion: number = LEVEL_VERSION): unknown {
  if (typeof json !== "object" || json === null || Array.isArray(json)) return json;
  let level = json as Record<string, unknown>;
  const version = level.version;
  if (typeof version !== "number" || !Number.isInteger(version)) return json;
  if (version > currentVersion) {
    throw unsupported(`The level has format version ${version}, newer than this Wrightwood supports (${currentVersion}); update Wrightwood to open it.`);
  }
  if (version < 1) throw unsupported(`The level's version is ${version}; versions start at 1. Set "version" to the version the file was written in.`);
  for (let from = version; from < currentVersion; from++) {
    const step = steps[from];
    if (!step) throw unsupported(`There is no upgrade from level format version ${from} to ${from + 1}; this Wrightwood cannot open version ${version} files.`);
    level = { ...step(level), version: from + 1 };
  }
  return level;
}
