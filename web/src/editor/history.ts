// Undo history as patches. A patch records, for each array of the document,
// the one stretch that changed (common prefix and suffix trimmed, comparing
// elements by identity, which ops keep for what they do not touch), plus the
// scalar fields. Patches apply forwards (redo) and backwards (undo), are plain
// JSON, and so the history serialises for autosave.

import type { LevelDocument } from "../level";

type ArrayField = "vertices" | "edges" | "sectors" | "things" | "scripts" | "moves";
const ARRAY_FIELDS: readonly ArrayField[] = ["vertices", "edges", "sectors", "things", "scripts", "moves"];

/** One changed stretch of an array: at `start`, `removed` was replaced by `added`. */
export interface Splice {
  start: number;
  removed: unknown[];
  added: unknown[];
}

export interface DocPatch {
  arrays: Partial<Record<ArrayField, Splice>>;
  /** Top-level scalar fields (name, source) that changed: [before, after]. */
  fields?: Record<string, [unknown, unknown]>;
}

export interface HistoryEntry {
  label: string;
  patch: DocPatch;
}

export function diffDocuments(before: LevelDocument, after: LevelDocument): DocPatch {
  const patch: DocPatch = { arrays: {} };
  for (const field of ARRAY_FIELDS) {
    const p = before[field] as unknown[],
      q = after[field] as unknown[];
    if (p === q) continue;
    let start = 0;
    while (start < p.length && start < q.length && p[start] === q[start]) start++;
    let end = 0;
    while (end < p.length - start && end < q.length - start && p[p.length - 1 - end] === q[q.length - 1 - end]) end++;
    if (start === p.length && start === q.length) continue;
    patch.arrays[field] = { start, removed: p.slice(start, p.length - end), added: q.slice(start, q.length - end) };
  }
  for (const key of new Set([...Object.keys(before), ...Object.keys(after)])) {
    if ((ARRAY_FIELDS as readonly string[]).includes(key)) continue;
    const p = (before as unknown as Record<string, unknown>)[key],
      q = (after as unknown as Record<string, unknown>)[key];
    if (p !== q) (patch.fields ??= {})[key] = [p, q];
  }
  return patch;
}

/** Applies a patch forwards (`direction` 1) or backwards (-1). */
export function applyPatch(doc: LevelDocument, patch: DocPatch, direction: 1 | -1): LevelDocument {
  const next = { ...doc } as unknown as Record<string, unknown>;
  for (const field of ARRAY_FIELDS) {
    const splice = patch.arrays[field];
    if (!splice) continue;
    const array = (doc[field] as unknown[]).slice();
    const [remove, add] = direction === 1 ? [splice.removed, splice.added] : [splice.added, splice.removed];
    array.splice(splice.start, remove.length, ...add);
    next[field] = array;
  }
  for (const [key, [before, after]] of Object.entries(patch.fields ?? {})) {
    const value = direction === 1 ? after : before;
    if (value === undefined || value === null) delete next[key];
    else next[key] = value;
  }
  return next as unknown as LevelDocument;
}

/** Serialised history: plain JSON. */
export interface HistoryJSON {
  version: 1;
  undo: HistoryEntry[];
  redo: HistoryEntry[];
}

/** Unlimited undo and redo stacks of patches. */
export class History {
  private undoStack: HistoryEntry[] = [];
  private redoStack: HistoryEntry[] = [];

  push(entry: HistoryEntry): void {
    this.undoStack.push(entry);
    this.redoStack = [];
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0;
  }

  /** Labels, oldest first, for a history panel. */
  get undoLabels(): string[] {
    return this.undoStack.map((e) => e.label);
  }

  get redoLabels(): string[] {
    return this.redoStack.map((e) => e.label).reverse();
  }

  /** Moves the newest entry to the redo stack and returns it. */
  takeUndo(): HistoryEntry | undefined {
    const entry = this.undoStack.pop();
    if (entry) this.redoStack.push(entry);
    return entry;
  }

  takeRedo(): HistoryEntry | undefined {
    const entry = this.redoStack.pop();
    if (entry) this.undoStack.push(entry);
    return entry;
  }

  clear(): void {
    this.undoStack = [];
    this.redoStack = [];
  }

  /** A JSON-safe copy (entries are deep-copied, so later edits cannot reach them). */
  toJSON(): HistoryJSON {
    return JSON.parse(JSON.stringify({ version: 1, undo: this.undoStack, redo: this.redoStack })) as HistoryJSON;
  }

  static fromJSON(json: HistoryJSON): History {
    if (json?.version !== 1 || !Array.isArray(json.undo) || !Array.isArray(json.redo))
      throw new Error("Not a saved editor history (expected version 1 with undo and redo lists).");
    const history = new History();
    history.undoStack = json.undo.slice();
    history.redoStack = json.redo.slice();
    return history;
  }
}
