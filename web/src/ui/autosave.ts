// Never lose work: the document and its undo history are saved to IndexedDB
// (database "wrightwood", store "autosave", key "session") shortly after every
// change, and at once when the page is hidden or closed. On start the page
// restores the saved session.

import type { HistoryJSON } from "../editor";

const DATABASE = "wrightwood";
const STORE = "autosave";
const KEY = "session";
const DEBOUNCE_MS = 300;

export interface SavedSession {
  /** The document as plain JSON (validated again when restored: it is input from disk). */
  document: unknown;
  history: HistoryJSON;
  /** Milliseconds since the epoch. */
  savedAt: number;
}

function openDatabase(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DATABASE, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error("IndexedDB could not be opened"));
  });
}

/**
 * What IndexedDB keeps: the session as JSON text. IndexedDB structured-clones
 * what it is given on the page's thread, and a text is one copy, while a
 * document is a graph of thousands of small objects (freedoom2 MAP12: about
 * 50 ms to clone, 10 ms to stringify in Chromium), which would stall typing.
 */
interface SavedRecord {
  json: string;
  savedAt: number;
}

function toRecord(session: SavedSession): SavedRecord {
  return { json: JSON.stringify({ document: session.document, history: session.history }), savedAt: session.savedAt };
}

/** A stored record; sessions saved before records were text are the session itself. */
function fromRecord(stored: unknown): SavedSession | null {
  if (!stored || typeof stored !== "object") return null;
  const record = stored as Partial<SavedRecord>;
  if (typeof record.json !== "string") return stored as SavedSession;
  const { document, history } = JSON.parse(record.json) as Pick<SavedSession, "document" | "history">;
  return { document, history, savedAt: record.savedAt ?? 0 };
}

export class Autosave {
  private database: Promise<IDBDatabase> | undefined;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private source: (() => SavedSession | null) | undefined;
  private writing = 0;
  /** Called when saving fails (e.g. storage full or IndexedDB unavailable). */
  onError: (error: Error) => void = () => {};

  constructor() {
    const flush = () => void this.flush();
    document.addEventListener("visibilitychange", () => {
      if (document.visibilityState === "hidden") flush();
    });
    window.addEventListener("pagehide", flush);
  }

  private db(): Promise<IDBDatabase> {
    this.database ??= openDatabase();
    return this.database;
  }

  /** The saved session, or null when there is none (or IndexedDB is unavailable). */
  async load(): Promise<SavedSession | null> {
    try {
      const db = await this.db();
      return await new Promise<SavedSession | null>((resolve, reject) => {
        const request = db.transaction(STORE, "readonly").objectStore(STORE).get(KEY);
        request.onsuccess = () => {
          try {
            resolve(fromRecord(request.result));
          } catch (error) {
            reject(error as Error); // unreadable text: as if nothing was saved
          }
        };
        request.onerror = () => reject(request.error);
      });
    } catch {
      return null;
    }
  }

  /** Saves what `source` returns after a short quiet time (later calls replace the source). */
  schedule(source: () => SavedSession | null): void {
    this.source = source;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.flush(), DEBOUNCE_MS);
  }

  /** Whether nothing is waiting to be written. */
  idle(): boolean {
    return !this.source && this.writing === 0;
  }

  async flush(): Promise<void> {
    clearTimeout(this.timer);
    const source = this.source;
    this.source = undefined;
    const session = source?.();
    if (!session) return;
    this.writing++;
    try {
      const db = await this.db();
      await new Promise<void>((resolve, reject) => {
        const transaction = db.transaction(STORE, "readwrite");
        transaction.objectStore(STORE).put(toRecord(session), KEY);
        transaction.oncomplete = () => resolve();
        transaction.onerror = () => reject(transaction.error ?? new Error("the autosave transaction failed"));
        transaction.onabort = () => reject(transaction.error ?? new Error("the autosave transaction was aborted"));
      });
    } catch (error) {
      this.onError(error as Error);
    } finally {
      this.writing--;
    }
  }
}
