// Recent levels: every level the page replaces (by opening a sample, a file,
// a WAD map, a link, a recent level or a new level) is kept in the browser's
// IndexedDB (database "wrightwood-recent", store "levels"), newest first, so
// nothing is lost by opening something else. The newest RECENT_LIMIT stay;
// a level kept again with the same content moves to the top instead of
// taking a second place.

const DATABASE = "wrightwood-recent";
const STORE = "levels";
/** How many levels the list keeps. */
export const RECENT_LIMIT = 8;

export interface RecentLevel {
  /** IndexedDB key (increasing: newer entries have larger ids). */
  id: number;
  name: string;
  sectors: number;
  /** Milliseconds since the epoch. */
  savedAt: number;
  /** The document as JSON text (validated again when restored: it is input from disk). */
  json: string;
}

function openDatabase(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DATABASE, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE, { keyPath: "id", autoIncrement: true });
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error("IndexedDB could not be opened"));
  });
}

function done(transaction: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    transaction.oncomplete = () => resolve();
    transaction.onerror = () => reject(transaction.error ?? new Error("the recent-levels transaction failed"));
    transaction.onabort = () => reject(transaction.error ?? new Error("the recent-levels transaction was aborted"));
  });
}

export class RecentLevels {
  private database: Promise<IDBDatabase> | undefined;

  private db(): Promise<IDBDatabase> {
    this.database ??= openDatabase();
    return this.database;
  }

  /** The kept levels, newest first (empty when IndexedDB is unavailable). */
  async list(): Promise<RecentLevel[]> {
    try {
      const db = await this.db();
      const all = await new Promise<RecentLevel[]>((resolve, reject) => {
        const request = db.transaction(STORE, "readonly").objectStore(STORE).getAll();
        request.onsuccess = () => resolve(request.result as RecentLevel[]);
        request.onerror = () => reject(request.error);
      });
      return all.sort((a, b) => b.id - a.id);
    } catch {
      return [];
    }
  }

  /** Keeps a level at the top of the list; drops the oldest beyond RECENT_LIMIT. */
  async add(level: { name: string; sectors: number; json: string }): Promise<void> {
    const existing = await this.list();
    const db = await this.db();
    const transaction = db.transaction(STORE, "readwrite");
    const store = transaction.objectStore(STORE);
    const kept = existing.filter((entry) => entry.json !== level.json);
    for (const entry of existing) if (entry.json === level.json) store.delete(entry.id);
    for (const entry of kept.slice(RECENT_LIMIT - 1)) store.delete(entry.id);
    store.add({ name: level.name, sectors: level.sectors, json: level.json, savedAt: Date.now() });
    await done(transaction);
  }
}
