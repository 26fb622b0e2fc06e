// SQLite backend (better-sqlite3): one file, WAL mode, prepared statements.
//
// synchronous=NORMAL in WAL mode: a commit is written to the WAL file (the
// operating system's page cache) before better-sqlite3 returns, and the WAL is
// fsynced at checkpoints. A killed server process (SIGKILL, crash, OOM) loses
// nothing that was acknowledged, because the kernel still holds and later
// writes those pages; only a power cut or kernel crash can lose the last
// commits. SQLITE_SYNCHRONOUS=FULL fsyncs on every commit for that case too,
// at a cost in publish throughput.

import Database from "better-sqlite3";
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import type { LevelRecord, LevelStore, NewLevel, RevisionMeta, RevisionRecord, StoredBody } from "./store";
import { levelFromRow, type LevelRow, type RevisionRow as SqlRevisionRow } from "./rows";

const SCHEMA = `
CREATE TABLE IF NOT EXISTS levels (
  id TEXT PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('public', 'private')),
  token_hash BLOB NOT NULL,
  parent_id TEXT,
  parent_revision INTEGER,
  latest INTEGER NOT NULL,
  created_at TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS revisions (
  level_id TEXT NOT NULL REFERENCES levels (id),
  revision INTEGER NOT NULL CHECK (revision >= 1),
  body BLOB NOT NULL,
  sha256 TEXT NOT NULL,
  size INTEGER NOT NULL,
  created_at TEXT NOT NULL,
  PRIMARY KEY (level_id, revision)
);
`;

type RevisionRow = SqlRevisionRow<string>;

export type SqliteSynchronous = "NORMAL" | "FULL";

export class SqliteLevelStore implements LevelStore {
  readonly backend = "sqlite";
  private readonly db: Database.Database;
  private readonly insertLevel: Database.Statement;
  private readonly insertRevision: Database.Statement;
  private readonly bumpLatest: Database.Statement;
  private readonly selectLevel: Database.Statement<[string], LevelRow>;
  private readonly selectRevision: Database.Statement<[string, number], RevisionRow>;
  private readonly selectRevisions: Database.Statement<[string], RevisionRow>;
  private readonly create: (level: NewLevel, createdAt: string) => void;
  private readonly append: (id: string, body: StoredBody, createdAt: string) => number | undefined;

  /** Opens (or creates) `<dataDir>/wrightwood.sqlite`. */
  constructor(dataDir: string, synchronous: SqliteSynchronous = "NORMAL") {
    mkdirSync(dataDir, { recursive: true });
    this.db = new Database(join(dataDir, "wrightwood.sqlite"));
    // Bodies are up to 8 MiB and SQLite writes run on the event loop: with 64 KiB pages
    // (4 KiB by default) storing an 8 MiB body holds it about half as long (median 54-76 ms
    // instead of 108-129 on the shared 2-core machine). Only a new file takes it (it must
    // precede WAL mode); the cache, and the WAL size that triggers a checkpoint (4 MiB, as
    // with the default 1000 small pages), follow the file's actual page size.
    this.db.pragma("page_size = 65536");
    this.db.pragma("journal_mode = WAL");
    const pageSize = Number(this.db.pragma("page_size", { simple: true }));
    this.db.pragma("cache_size = -65536");
    this.db.pragma(`wal_autocheckpoint = ${Math.max(1, Math.round((4 * 1024 * 1024) / pageSize))}`);
    this.db.pragma(`synchronous = ${synchronous}`);
    this.db.pragma("foreign_keys = ON");
    // Another process holding the write lock (e.g. a second server on the same file) is waited for, not an error.
    this.db.pragma("busy_timeout = 5000");
    this.db.exec(SCHEMA);

    this.insertLevel = this.db.prepare(
      "INSERT INTO levels (id, kind, token_hash, parent_id, parent_revision, latest, created_at) VALUES (?, ?, ?, ?, ?, 1, ?)",
    );
    this.insertRevision = this.db.prepare("INSERT INTO revisions (level_id, revision, body, sha256, size, created_at) VALUES (?, ?, ?, ?, ?, ?)");
    this.bumpLatest = this.db.prepare("UPDATE levels SET latest = latest + 1 WHERE id = ? RETURNING latest");
    this.selectLevel = this.db.prepare("SELECT id, kind, token_hash, parent_id, parent_revision, latest FROM levels WHERE id = ?");
    this.selectRevision = this.db.prepare("SELECT revision, created_at, size, sha256, body FROM revisions WHERE level_id = ? AND revision = ?");
    this.selectRevisions = this.db.prepare("SELECT revision, created_at, size, sha256 FROM revisions WHERE level_id = ? ORDER BY revision");

    // IMMEDIATE takes the write lock at BEGIN, so two processes on one file cannot both read the same latest.
    this.create = this.db.transaction((level: NewLevel, createdAt: string) => {
      this.insertLevel.run(level.id, level.kind, level.tokenHash, level.parent?.id ?? null, level.parent?.revision ?? null, createdAt);
      this.insertRevision.run(level.id, 1, level.body.bytes, level.body.sha256, level.body.bytes.length, createdAt);
    }).immediate as (level: NewLevel, createdAt: string) => void;
    this.append = this.db.transaction((id: string, body: StoredBody, createdAt: string) => {
      const row = this.bumpLatest.get(id) as { latest: number } | undefined;
      if (!row) return undefined;
      this.insertRevision.run(id, row.latest, body.bytes, body.sha256, body.bytes.length, createdAt);
      return row.latest;
    }).immediate as (id: string, body: StoredBody, createdAt: string) => number | undefined;
  }

  async createLevel(level: NewLevel): Promise<void> {
    this.create(level, new Date().toISOString());
  }

  async getLevel(id: string): Promise<LevelRecord | undefined> {
    const row = this.selectLevel.get(id);
    if (!row) return undefined;
    return levelFromRow(row);
  }

  async getRevision(id: string, revision: number): Promise<RevisionRecord | undefined> {
    const row = this.selectRevision.get(id, revision);
    if (!row || !row.body) return undefined;
    return { revision: row.revision, createdAt: row.created_at, size: row.size, sha256: row.sha256, bytes: row.body };
  }

  async listRevisions(id: string): Promise<RevisionMeta[] | undefined> {
    if (!this.selectLevel.get(id)) return undefined;
    return this.selectRevisions.all(id).map((row) => ({ revision: row.revision, createdAt: row.created_at, size: row.size, sha256: row.sha256 }));
  }

  async addRevision(id: string, body: StoredBody): Promise<number | undefined> {
    return this.append(id, body, new Date().toISOString());
  }

  async close(): Promise<void> {
    if (this.db.open) this.db.close();
  }
}
