// WADs kept in this browser (IndexedDB database "wrightwood-resources", store
// "wads", keyed by SHA-256): a WAD the user drops is kept as a resource for
// the levels that name it (resources.ts), so reopening the page or a level
// shows its textures without dropping it again. The page keeps the set of
// kept hashes, lists them and removes them (ResourceLibrary, the "Kept WADs"
// dialog); the texture worker reads the bytes (readStoredWad). Its own
// database, so the autosave's schema never changes.

import type { LevelResource } from "../level/types";
import { layerWads } from "./layer";
import { sourceUrls, STORED_PREFIX } from "./resources";

const DATABASE = "wrightwood-resources";
const STORE = "wads";

/** A kept WAD as the page lists it. */
export interface KeptWad extends LevelResource {
  /** When it was kept, milliseconds since the epoch. */
  storedAt: number;
}

interface StoredWad extends KeptWad {
  bytes: ArrayBuffer;
}

function openDatabase(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    if (typeof indexedDB === "undefined") return reject(new Error("this browser has no IndexedDB"));
    const request = indexedDB.open(DATABASE, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE, { keyPath: "sha256" });
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error("IndexedDB could not be opened"));
  });
}

function requestOf<T>(database: IDBDatabase, mode: IDBTransactionMode, make: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  return new Promise((resolve, reject) => {
    const transaction = database.transaction(STORE, mode);
    const request = make(transaction.objectStore(STORE));
    transaction.oncomplete = () => resolve(request.result);
    transaction.onerror = () => reject(transaction.error ?? request.error ?? new Error("IndexedDB refused the request"));
    transaction.onabort = () => reject(transaction.error ?? new Error("IndexedDB aborted the request"));
  });
}

/** The SHA-256 of `bytes` as 64 lowercase hex digits. */
export async function sha256Hex(bytes: ArrayBuffer): Promise<string> {
  const digest = new Uint8Array(await crypto.subtle.digest("SHA-256", bytes));
  return Array.from(digest, (b) => b.toString(16).padStart(2, "0")).join("");
}

/** The bytes of a kept WAD by its URL ("idb:<sha256>"); throws naming the file when it is not kept. */
export async function readStoredWad(url: string): Promise<Uint8Array> {
  const sha256 = url.slice(STORED_PREFIX.length);
  const database = await openDatabase();
  try {
    const stored = await requestOf<StoredWad | undefined>(database, "readonly", (store) => store.get(sha256) as IDBRequest<StoredWad | undefined>);
    if (!stored) throw new Error(`the WAD with SHA-256 ${sha256.slice(0, 12)}… is no longer kept in this browser; drop it on the page again`);
    return new Uint8Array(stored.bytes);
  } finally {
    database.close();
  }
}

/** One resource WAD: kept in this browser ("idb:<sha256>") or fetched from the server; throws saying why it could not be read. */
async function readResource(url: string): Promise<Uint8Array> {
  if (url.startsWith(STORED_PREFIX)) return readStoredWad(url);
  const response = await fetch(url);
  if (!response.ok) {
    const body = await response.text().catch(() => "");
    let reason = `${response.status} ${response.statusText}`;
    try {
      reason = (JSON.parse(body) as { error: { message: string } }).error.message;
    } catch {
      // not the server's JSON error: keep the status
    }
    throw new Error(`the textures could not be loaded from ${url}: ${reason}`);
  }
  return new Uint8Array(await response.arrayBuffer());
}

/**
 * The WAD a texture source names (resources.ts `TextureSource.url`): one
 * resource as it is, a stack of them layered base first (layer.ts).
 */
export async function readTextureSource(url: string): Promise<Uint8Array> {
  const urls = sourceUrls(url);
  return layerWads(await Promise.all(urls.map(readResource)), urls);
}

/** The page's view of the kept WADs: which hashes are kept (loaded once), and keeping a new one. */
export class ResourceLibrary {
  private readonly kept = new Set<string>();
  /** Resolves when the kept hashes are known (an empty set when IndexedDB is unavailable). */
  readonly ready: Promise<void>;
  /** Called when a WAD was kept (its textures may now show). */
  onChange: () => void = () => {};

  constructor() {
    this.ready = openDatabase()
      .then(async (database) => {
        try {
          const keys = await requestOf(database, "readonly", (store) => store.getAllKeys());
          for (const key of keys) this.kept.add(String(key));
        } finally {
          database.close();
        }
      })
      .catch(() => {});
  }

  /** The hashes of the WADs kept in this browser. */
  get stored(): ReadonlySet<string> {
    return this.kept;
  }

  /** The kept WADs (name, size, hash, when kept), oldest first; their bytes stay in the database. */
  async list(): Promise<KeptWad[]> {
    const database = await openDatabase();
    try {
      const out: KeptWad[] = [];
      await new Promise<void>((resolve, reject) => {
        const transaction = database.transaction(STORE, "readonly");
        const cursor = transaction.objectStore(STORE).openCursor();
        cursor.onsuccess = () => {
          const at = cursor.result;
          if (!at) return;
          const { name, size, sha256, storedAt } = at.value as StoredWad;
          out.push({ name, size, sha256, storedAt });
          at.continue();
        };
        transaction.oncomplete = () => resolve();
        transaction.onerror = () => reject(transaction.error ?? new Error("IndexedDB refused the request"));
      });
      return out.sort((a, b) => a.storedAt - b.storedAt);
    } finally {
      database.close();
    }
  }

  /** Forgets a kept WAD: levels naming it show flat colours (or their other resources) until it is dropped again. */
  async remove(sha256: string): Promise<void> {
    const database = await openDatabase();
    try {
      await requestOf(database, "readwrite", (store) => store.delete(sha256));
    } finally {
      database.close();
    }
    if (this.kept.delete(sha256)) this.onChange();
  }

  /** Keeps a dropped WAD (by its hash; again is harmless); resolves with the resource a document names it by. */
  async keep(name: string, bytes: ArrayBuffer): Promise<LevelResource> {
    const resource: LevelResource = { name, size: bytes.byteLength, sha256: await sha256Hex(bytes) };
    if (!this.kept.has(resource.sha256)) {
      const database = await openDatabase();
      try {
        const record: StoredWad = { ...resource, bytes, storedAt: Date.now() };
        await requestOf(database, "readwrite", (store) => store.put(record));
      } finally {
        database.close();
      }
      this.kept.add(resource.sha256);
      this.onChange();
    }
    return resource;
  }
}
