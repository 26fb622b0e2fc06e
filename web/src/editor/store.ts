// The editor's document store: the current document (an immutable value), the
// selection (not in the history), the undo history, change listeners, and the
// one door every edit goes through: `run(command)`, which validates the
// result and refuses a command that would introduce geometry errors.

import { revalidateProperties, sameRecords, validateGeometry, type LevelDocument, type Problem } from "../level";
import { edgeIndexOf, movedVertices, onlyVerticesMoved, type EdgeIndex } from "./edgeIndex";
import { keepScriptReferences } from "./scriptRefs";
import { applyPatch, diffDocuments, History, type DocPatch } from "./history";
import { checkMove, LOCAL_CHECK_MAX_POLYGONS, touchedPolygonCount } from "./moveCheck";
import type { OpResult } from "./result";
import { clampSelection, emptySelection, type Selection, type SelectionPatch } from "./selection";

/** An edit: a label for the history and a pure function of the document. */
export interface Command {
  label: string;
  apply(doc: LevelDocument): OpResult;
}

export type RunResult = { ok: true; doc: LevelDocument } | { ok: false; message: string; problems?: Problem[] };

/** What a change touched, so views rebuild only that. */
export interface ChangeSummary {
  /** Why: a command label, "Undo …", "Redo …", "Preview …", "Load". */
  reason: string;
  /** Sector indices (in the new document) whose geometry or properties may have changed. */
  sectors: number[];
  /** True when indices shifted (counts changed), so views should rebuild everything. */
  all: boolean;
  /** Whether things changed. */
  things: boolean;
}

export type Listener = (doc: LevelDocument, change: ChangeSummary) => void;

/**
 * Problem codes that are warnings in a loaded file but that an edit must not
 * introduce: they mean the edit broke the geometry (a vertex dropped on
 * another, a loop turned inside out).
 */
const STRICT_WARNINGS = new Set(["duplicate-vertex", "wrong-winding"]);

/** Counts of blocking problems per code. */
function blockingCounts(problems: readonly Problem[]): Map<string, number> {
  const counts = new Map<string, number>();
  for (const p of problems) if (p.severity === "error" || STRICT_WARNINGS.has(p.code)) counts.set(p.code, (counts.get(p.code) ?? 0) + 1);
  return counts;
}

/**
 * The first problem `after` has that `before` did not (per code, by count),
 * or undefined when the edit introduced no blocking problem.
 */
export function newProblems(before: readonly Problem[], after: readonly Problem[]): Problem[] {
  const old = blockingCounts(before);
  const found: Problem[] = [];
  const seen = new Map<string, number>();
  for (const p of after) {
    if (p.severity !== "error" && !STRICT_WARNINGS.has(p.code)) continue;
    const count = (seen.get(p.code) ?? 0) + 1;
    seen.set(p.code, count);
    if (count > (old.get(p.code) ?? 0)) found.push(p);
  }
  return found;
}

/**
 * The blocking problems a pure vertex move from `start` to `doc` introduced, by
 * the local check (moveCheck.ts), or undefined when it is not such a move or
 * touches too many polygons for the check.
 */
function localMoveProblems(start: LevelDocument, doc: LevelDocument): Problem[] | undefined {
  if (!onlyVerticesMoved(start, doc)) return undefined;
  const moved = movedVertices(start, doc);
  if (moved.length === 0) return [];
  if (touchedPolygonCount(start, moved) > LOCAL_CHECK_MAX_POLYGONS) return undefined;
  return newProblems(checkMove(start, start, moved), checkMove(start, doc, moved));
}

/**
 * The blocking problems a committed drag introduced, by the local check alone,
 * or undefined when the full validator must decide. The local check sees every
 * blocking problem that involves a moved edge (its tests compare it with the
 * validator on random moves), and a problem that involves none compares
 * unmoved geometry, as the start had it. So when the start has no blocking
 * problem, the local check's answer is the full validator's. The last preview
 * usually checked this very document already.
 */
function localCommitCheck(transaction: Transaction, final: LevelDocument): Problem[] | undefined {
  if (blockingCounts(transaction.startProblems).size > 0) return undefined;
  if (transaction.local?.doc === final) return transaction.local.problems;
  return localMoveProblems(transaction.start, final);
}

interface Transaction {
  label: string;
  start: LevelDocument;
  startProblems: Problem[];
  /** The last preview that the local check decided, and what it found. */
  local?: { doc: LevelDocument; problems: Problem[] };
}

export class EditorStore {
  private current: LevelDocument;
  /** Problems of `current`; undefined while a preview's full validation is deferred (computed on demand). */
  private currentProblems: Problem[] | undefined;
  private currentSelection: Selection;
  private transaction: Transaction | undefined;
  private lastPreviewProblems: Problem[] = [];
  private readonly listeners = new Set<Listener>();
  private readonly selectionListeners = new Set<(selection: Selection) => void>();
  history: History;

  constructor(doc: LevelDocument, history = new History()) {
    this.current = doc;
    this.currentProblems = validateGeometry(doc);
    this.currentSelection = emptySelection();
    this.history = history;
  }

  get doc(): LevelDocument {
    return this.current;
  }

  /** Validation problems of the current document (kept up to date). */
  get problems(): Problem[] {
    return (this.currentProblems ??= validateGeometry(this.current));
  }

  /** Whether `problems` is known without validating (false after a drag committed on the local check). */
  get problemsKnown(): boolean {
    return this.currentProblems !== undefined;
  }

  get selection(): Selection {
    return this.currentSelection;
  }

  /** The blocking problems the current preview introduced (empty outside a transaction): views draw the drag as invalid. */
  get previewProblems(): Problem[] {
    return this.transaction ? this.lastPreviewProblems : [];
  }

  get inTransaction(): boolean {
    return this.transaction !== undefined;
  }

  /**
   * Builds the current document's spatial index now (an idle moment after a
   * change), so the first frame of the next drag does not pay for it.
   */
  prepareForDrag(): void {
    edgeIndexOf(this.current);
  }

  /** Called with the new document after every change; returns an unsubscribe function. */
  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  subscribeSelection(listener: (selection: Selection) => void): () => void {
    this.selectionListeners.add(listener);
    return () => this.selectionListeners.delete(listener);
  }

  setSelection(patch: SelectionPatch): void {
    this.currentSelection = clampSelection({ ...this.currentSelection, ...patch }, this.current);
    for (const listener of this.selectionListeners) listener(this.currentSelection);
  }

  /**
   * Replaces the document (a load or import): clears history and selection.
   * `problems` are its geometric problems when already known (validated off the page's thread).
   */
  load(doc: LevelDocument, problems?: Problem[]): void {
    this.cancel();
    const before = this.current;
    this.current = doc;
    this.currentProblems = problems ?? validateGeometry(doc);
    this.history.clear();
    this.currentSelection = emptySelection(this.currentSelection.mode);
    this.emit(before, "Load");
  }

  /**
   * Applies a command: on success the result becomes the document and one
   * history entry; a refusal, or a result with new geometry errors, leaves
   * everything unchanged and returns the message.
   */
  run(command: Command): RunResult {
    if (this.transaction) return { ok: false, message: `Finish "${this.transaction.label}" before "${command.label}".` };
    const result = command.apply(this.current);
    if (!result.ok) return result;
    // Scripts keep naming the same edges and sectors when the command renumbered them.
    const doc = keepScriptReferences(this.current, result.doc);
    const check = this.check(doc);
    if (!check.ok) return check;
    this.commitDocument(command.label, doc, check.problems);
    if (result.select) this.setSelection(result.select);
    return { ok: true, doc };
  }

  /** Shorthand: `run({label, apply: op})`. */
  apply(label: string, op: (doc: LevelDocument) => OpResult): RunResult {
    return this.run({ label, apply: op });
  }

  /** Starts a transaction (a drag): previews are shown but not recorded until commit. */
  begin(label: string): void {
    if (this.transaction) this.cancel();
    this.transaction = { label, start: this.current, startProblems: this.problems };
    this.lastPreviewProblems = [];
  }

  /** The document the running transaction started from. */
  get transactionStart(): LevelDocument | undefined {
    return this.transaction?.start;
  }

  /**
   * Shows `next` (a document, or an op result computed from transactionStart)
   * as the current document, outside the history. Returns the blocking
   * problems it has that the start did not, so a view can warn while dragging;
   * a refused op result leaves the last preview in place.
   *
   * A pure vertex move (same sectors and edge records as the start) is checked
   * only around the moved vertices (see moveCheck.ts); the full validation is
   * deferred to `problems` or `commit`. Anything else is validated in full.
   */
  preview(next: LevelDocument | OpResult): RunResult {
    const transaction = this.transaction;
    if (!transaction) return { ok: false, message: "preview() needs begin() first." };
    let doc: LevelDocument;
    if ("format" in next) doc = next;
    else if (!next.ok) return next;
    else doc = next.doc;
    const before = this.current;
    this.current = doc;
    const start = transaction.start;
    let fresh = localMoveProblems(start, doc);
    if (fresh) {
      this.currentProblems = undefined;
      transaction.local = { doc, problems: fresh };
    } else {
      this.currentProblems = validateGeometry(doc);
      fresh = newProblems(transaction.startProblems, this.currentProblems);
    }
    this.lastPreviewProblems = fresh;
    this.emit(before, `Preview ${transaction.label}`);
    return fresh.length ? { ok: false, message: fresh[0].message, problems: fresh } : { ok: true, doc };
  }

  /**
   * Ends the transaction: the last preview becomes one history entry. If it
   * has new geometry errors, the document goes back to the start and the
   * message is returned.
   */
  commit(): RunResult {
    const transaction = this.transaction;
    if (!transaction) return { ok: false, message: "commit() needs begin() first." };
    this.transaction = undefined;
    const final = this.current;
    if (final === transaction.start) return { ok: true, doc: final };
    const local = localCommitCheck(transaction, final);
    const fresh = local ?? newProblems(transaction.startProblems, this.problems);
    if (fresh.length) {
      this.restore(transaction.start, `Refuse ${transaction.label}`, transaction.startProblems);
      return { ok: false, message: `Not applied: ${fresh[0].message}`, problems: fresh };
    }
    this.history.push({ label: transaction.label, patch: diffDocuments(transaction.start, final) });
    // Decided locally: the full problem list (warnings included) is left for `problems` to work out when asked.
    if (local) this.currentProblems = undefined;
    this.emit(transaction.start, transaction.label);
    return { ok: true, doc: final };
  }

  /** Abandons the transaction, restoring the document it started from. */
  cancel(): void {
    const transaction = this.transaction;
    if (!transaction) return;
    this.transaction = undefined;
    this.restore(transaction.start, `Cancel ${transaction.label}`, transaction.startProblems);
  }

  undo(): boolean {
    if (this.transaction) this.cancel();
    const entry = this.history.takeUndo();
    if (!entry) return false;
    this.restore(applyPatch(this.current, entry.patch, -1), `Undo ${entry.label}`);
    return true;
  }

  redo(): boolean {
    if (this.transaction) this.cancel();
    const entry = this.history.takeRedo();
    if (!entry) return false;
    this.restore(applyPatch(this.current, entry.patch, 1), `Redo ${entry.label}`);
    return true;
  }

  private check(doc: LevelDocument): { ok: true; problems: Problem[] } | { ok: false; message: string; problems: Problem[] } {
    const problems = this.problemsOf(doc);
    const fresh = newProblems(this.problems, problems);
    if (fresh.length) return { ok: false, message: `Not applied: ${fresh[0].message}`, problems: fresh };
    return { ok: true, problems };
  }

  /** The problems of `doc`, a successor of the current document: only its heights are checked again when nothing else geometric changed. */
  private problemsOf(doc: LevelDocument): Problem[] {
    return revalidateProperties(this.current, this.problems, doc) ?? validateGeometry(doc);
  }

  private commitDocument(label: string, doc: LevelDocument, problems: Problem[]): void {
    const before = this.current;
    const patch: DocPatch = diffDocuments(before, doc);
    this.history.push({ label, patch });
    this.current = doc;
    this.currentProblems = problems;
    this.emit(before, label);
  }

  private restore(doc: LevelDocument, reason: string, problems?: Problem[]): void {
    if (doc === this.current) return;
    const before = this.current;
    this.currentProblems = problems ?? this.problemsOf(doc);
    this.current = doc;
    this.currentSelection = clampSelection(this.currentSelection, doc);
    this.emit(before, reason);
  }

  private emit(before: LevelDocument, reason: string): void {
    if (!this.listeners.size) return;
    // Within a drag of vertices, the start's index says which sectors the moved vertices belong to.
    const start = this.transaction?.start;
    const change =
      start && onlyVerticesMoved(start, before) && onlyVerticesMoved(start, this.current)
        ? summarizeMove(edgeIndexOf(start), before, this.current, reason)
        : summarize(before, this.current, reason);
    for (const listener of this.listeners) listener(this.current, change);
  }
}

/** Which sectors changed between two documents that differ only in vertex positions (same loops as `index`'s document). */
function summarizeMove(index: EdgeIndex, before: LevelDocument, after: LevelDocument, reason: string): ChangeSummary {
  const touched = new Set<number>();
  for (const v of movedVertices(before, after)) for (const e of index.incident(v)) touched.add(index.loops[index.loop[e]].sector);
  return { reason, sectors: [...touched].sort((a, b) => a - b), all: false, things: !sameRecords(before.things, after.things) };
}

/** Which sectors changed between two documents. */
export function summarize(before: LevelDocument, after: LevelDocument, reason: string): ChangeSummary {
  const all = before.sectors.length !== after.sectors.length || before.vertices.length !== after.vertices.length;
  const touched = new Set<number>();
  const moved = new Set<number>();
  if (!all) {
    after.vertices.forEach((v, i) => {
      if (v !== before.vertices[i]) moved.add(i);
    });
    after.sectors.forEach((sector, s) => {
      if (sector !== before.sectors[s]) {
        touched.add(s);
        return;
      }
      if (!moved.size) return;
      for (const polygon of sector.polygons) {
        for (const loop of [polygon.outer, ...polygon.holes]) {
          if (loop.some((v) => moved.has(v))) {
            touched.add(s);
            return;
          }
        }
      }
    });
    if (!sameRecords(before.edges, after.edges)) {
      // Edge properties show on the sectors either side; rebuild those.
      const changed = new Set<number>();
      const same = before.edges.length === after.edges.length;
      const old = same ? null : new Set(before.edges);
      after.edges.forEach((edge, i) => {
        if (same ? edge !== before.edges[i] : !old!.has(edge)) {
          changed.add(edge.a);
          changed.add(edge.b);
        }
      });
      if (changed.size > 0)
        after.sectors.forEach((sector, s) => {
          if (sector.polygons.some((p) => [p.outer, ...p.holes].some((l) => l.some((v) => changed.has(v))))) touched.add(s);
        });
    }
  }
  return {
    reason,
    sectors: all ? after.sectors.map((_, i) => i) : [...touched].sort((a, b) => a - b),
    all,
    things: !sameRecords(before.things, after.things),
  };
}
