// PostgreSQL backend (pg): any number of stateless servers share one database.
// The schema is created on start (idempotent, under an advisory lock so that
// servers starting together do not race). A publish locks its level's row
// (UPDATE … RETURNING), so concurrent publishes, from any server, get
// consecutive numbers; UNIQUE (level_id, revision) backs that up.

import pg from "pg";
import type { LevelRecord, LevelStore, NewLevel, RevisionMeta, RevisionRecord, StoredBody } from "./store";
import { levelFromRow, type LevelRow, type RevisionRow as SqlRevisionRow } from "./rows";

const SCHEMA_LOCK = 0x77726768; // "wrgh": any constant shared by every server

const SCHEMA = `
CREATE TABLE IF NOT EXISTS levels (
  id TEXT PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('public', 'private')),
  token_hash BYTEA NOT NULL,
  parent_id TEXT,
  parent_revision INTEGER,
  latest INTEGER NOT NULL,
  created_at TIMESTAMPTZ NOT NULL DEFAULT now()
);
CREATE TABLE IF NOT EXISTS revisions (
  level_id TEXT NOT NULL REFERENCES levels (id),
  revision INTEGER NOT NULL CHECK (revision >= 1),
  body BYTEA NOT NULL,
  sha256 TEXT NOT NULL,
  size INTEGER NOT NULL,
  created_at TIMESTAMPTZ NOT NULL DEFAULT now(),
  PRIMARY KEY (level_id, revision)
);
`;

type RevisionRow = SqlRevisionRow<Date>;

export class PostgresLevelStore implements LevelStore {
  readonly backend = "postgres";

  private constructor(private readonly pool: pg.Pool) {}

  /** Connects to `databaseUrl` and creates the schema if it is missing. */
  static async open(databaseUrl: string): Promise<PostgresLevelStore> {
    const pool = new pg.Pool({ connectionString: databaseUrl, max: 10 });
    // An idle client losing its connection (e.g. the database restarting) must not crash the server.
    pool.on("error", () => {});
    const store = new PostgresLevelStore(pool);
    try {
      await store.transaction(async (client) => {
        await client.query("SELECT pg_advisory_xact_lock($1)", [SCHEMA_LOCK]);
        await client.query(SCHEMA);
      });
    } catch (error) {
      await pool.end();
      throw error;
    }
    return store;
  }

  private async transaction<T>(work: (client: pg.PoolClient) => Promise<T>): Promise<T> {
    const client = await this.pool.connect();
    try {
      await client.query("BEGIN");
      const result = await work(client);
      await client.query("COMMIT");
      return result;
    } catch (error) {
      await client.query("ROLLBACK").catch(() => {});
      throw error;
    } finally {
      client.release();
    }
  }

  async createLevel(level: NewLevel): Promise<void> {
    await this.transaction(async (client) => {
      await client.query("INSERT INTO levels (id, kind, token_hash, parent_id, parent_revision, latest) VALUES ($1, $2, $3, $4, $5, 1)", [
        level.id,
        level.kind,
        level.tokenHash,
        level.parent?.id ?? null,
        level.parent?.revision ?? null,
      ]);
      await client.query("INSERT INTO revisions (level_id, revision, body, sha256, size) VALUES ($1, 1, $2, $3, $4)", [
        level.id,
        level.body.bytes,
        level.body.sha256,
        level.body.bytes.length,
      ]);
    });
  }

  async getLevel(id: string): Promise<LevelRecord | undefined> {
    const { rows } = await this.pool.query<LevelRow>("SELECT id, kind, token_hash, parent_id, parent_revision, latest FROM levels WHERE id = $1", [id]);
    const row = rows[0];
    if (!row) return undefined;
    return levelFromRow(row);
  }

  async getRevision(id: string, revision: number): Promise<RevisionRecord | undefined> {
    const { rows } = await this.pool.query<RevisionRow>(
      "SELECT revision, created_at, size, sha256, body FROM revisions WHERE level_id = $1 AND revision = $2",
      [id, revision],
    );
    const row = rows[0];
    if (!row || !row.body) return undefined;
    return { revision: row.revision, createdAt: row.created_at.toISOString(), size: row.size, sha256: row.sha256, bytes: row.body };
  }

  async listRevisions(id: string): Promise<RevisionMeta[] | undefined> {
    const level = await this.pool.query("SELECT 1 FROM levels WHERE id = $1", [id]);
    if (level.rowCount === 0) return undefined;
    const { rows } = await this.pool.query<RevisionRow>("SELECT revision, created_at, size, sha256 FROM revisions WHERE level_id = $1 ORDER BY revision", [id]);
    return rows.map((row) => ({ revision: row.revision, createdAt: row.created_at.toISOString(), size: row.size, sha256: row.sha256 }));
  }

  async addRevision(id: string, body: StoredBody): Promise<number | undefined> {
    return this.transaction(async (client) => {
      // The row lock taken here is held until COMMIT: the next publish to this level waits and sees the new latest.
      const bumped = await client.query<{ latest: number }>("UPDATE levels SET latest = latest + 1 WHERE id = $1 RETURNING latest", [id]);
      const latest = bumped.rows[0]?.latest;
      if (latest === undefined) return undefined;
      await client.query("INSERT INTO revisions (level_id, revision, body, sha256, size) VALUES ($1, $2, $3, $4, $5)", [
        id,
        latest,
        body.bytes,
        body.sha256,
        body.bytes.length,
      ]);
      return latest;
    });
  }

  async close(): Promise<void> {
    await this.pool.end();
  }
}
