// Row shapes shared by the SQL backends (both use the same schema column names).
import type { LevelKind, LevelRecord } from "./store";

export interface LevelRow {
  id: string;
  kind: LevelKind;
  token_hash: Buffer;
  parent_id: string | null;
  parent_revision: number | null;
  latest: number;
}

/** A revision row; `Time` is how the driver returns created_at (SQLite: ISO text, pg: Date). */
export interface RevisionRow<Time> {
  revision: number;
  created_at: Time;
  size: number;
  sha256: string;
  body?: Buffer;
}

export function levelFromRow(row: LevelRow): LevelRecord {
  return {
    id: row.id,
    kind: row.kind,
    tokenHash: row.token_hash,
    parent: row.parent_id === null ? null : { id: row.parent_id, revision: row.parent_revision ?? 1 },
    latest: row.latest,
  };
}
