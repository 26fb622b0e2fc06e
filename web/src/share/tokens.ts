// Edit tokens live in the creator's browser only (localStorage, keyed by level
// id), never in a URL: whoever holds a level's token can publish revisions.

/** The part of the Storage interface used here, so tests can pass a plain object. */
export interface KeyValueStorage {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

const PREFIX = "wrightwood:edit-token:";

export class EditTokens {
  /** Tokens kept for this page only when the storage refuses them (e.g. private browsing, full quota). */
  private readonly unsaved = new Map<string, string>();

  constructor(private readonly storage: KeyValueStorage | null = defaultStorage()) {}

  get(levelId: string): string | null {
    const memory = this.unsaved.get(levelId);
    if (memory) return memory;
    try {
      return this.storage?.getItem(PREFIX + levelId) ?? null;
    } catch {
      return null;
    }
  }

  has(levelId: string): boolean {
    return this.get(levelId) !== null;
  }

  /** Stores a token; returns false when the browser would not keep it past this page. */
  set(levelId: string, token: string): boolean {
    try {
      if (!this.storage) throw new Error("no storage");
      this.storage.setItem(PREFIX + levelId, token);
      this.unsaved.delete(levelId);
      return true;
    } catch {
      this.unsaved.set(levelId, token);
      return false;
    }
  }

  remove(levelId: string): void {
    this.unsaved.delete(levelId);
    try {
      this.storage?.removeItem(PREFIX + levelId);
    } catch {
      // Nothing stored, nothing to remove.
    }
  }
}

function defaultStorage(): KeyValueStorage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // Access itself throws when storage is disabled.
  }
}
