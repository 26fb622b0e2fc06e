// What an operation returns: the next document, or a refusal the user reads.

import type { LevelDocument } from "../level";
import type { SelectionPatch } from "./selection";

export interface OpSuccess {
  ok: true;
  doc: LevelDocument;
  /** What to select afterwards (e.g. the sector just drawn), when the op has an opinion. */
  select?: SelectionPatch;
}

export interface OpRefusal {
  ok: false;
  /** What happened, where, and what to do instead. */
  message: string;
}

export type OpResult = OpSuccess | OpRefusal;

export function success(doc: LevelDocument, select?: SelectionPatch): OpSuccess {
  return select ? { ok: true, doc, select } : { ok: true, doc };
}

export function refuse(message: string): OpRefusal {
  return { ok: false, message };
}

/** Thrown inside an operation to abandon it; `attempt` turns it into a refusal. */
export class Refusal extends Error {}

/** Runs an operation body that may throw `Refusal`, returning a result either way. */
export function attempt(body: () => OpResult): OpResult {
  try {
    return body();
  } catch (error) {
    if (error instanceof Refusal) return refuse(error.message);
    throw error;
  }
}
