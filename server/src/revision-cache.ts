// Revisions never change, so their bodies, and a gzip of each, can be kept in
// memory by (level, number) in any server instance, even when several share
// one database. Least recently used entries are dropped beyond a byte budget
// of raw bodies (the gzip copies, kept only when smaller, add at most as much).
import { promisify } from "node:util";
import { gzip } from "node:zlib";
import type { LevelStore, RevisionRecord } from "./store/store";

const gzipAsync = promisify(gzip);
/** Bodies smaller than this are sent as they are: gzip would save next to nothing. */
const GZIP_FROM = 1024;

export class CachedRevision {
  private gzipped?: Promise<Buffer | undefined>;
  constructor(readonly record: RevisionRecord) {}

  /** The body gzipped (computed once, off the event loop), or undefined when not worth it. */
  gzip(): Promise<Buffer | undefined> {
    this.gzipped ??=
      this.record.size < GZIP_FROM
        ? Promise.resolve(undefined)
        : gzipAsync(this.record.bytes).then((bytes) => (bytes.length < this.record.size ? bytes : undefined));
    return this.gzipped;
  }
}

export class RevisionCache {
  private readonly entries = new Map<string, CachedRevision>();
  private bytes = 0;

  constructor(
    private readonly store: LevelStore,
    private readonly maxBytes = 64 * 1024 * 1024,
  ) {}

  async get(id: string, revision: number): Promise<CachedRevision | undefined> {
    const key = `${id}/${revision}`;
    const hit = this.entries.get(key);
    if (hit) {
      this.entries.delete(key);
      this.entries.set(key, hit);
      return hit;
    }
    const record = await this.store.getRevision(id, revision);
    if (!record) return undefined;
    const cached = new CachedRevision(record);
    if (record.size > this.maxBytes / 8) return cached;
    this.entries.set(key, cached);
    this.bytes += record.size;
    for (const [oldKey, old] of this.entries) {
      if (this.bytes <= this.maxBytes) break;
      this.entries.delete(oldKey);
      this.bytes -= old.record.size;
    }
    return cached;
  }
}
