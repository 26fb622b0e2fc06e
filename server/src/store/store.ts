// The storage interface of shared levels, implemented by SQLite (the embedded
// default) and PostgreSQL (several stateless servers sharing one database).
// A level is an id, a kind, the hash of its edit token, an optional parent and
// a sequence of immutable revisions numbered 1, 2, 3… without holes.

export type LevelKind = "public" | "private";

export interface RevisionRef {
  id: string;
  revision: number;
}

/** An uploaded body: the exact bytes received, with their SHA-256 (hex) and size. */
export interface StoredBody {
  bytes: Buffer;
  sha256: string;
}

export interface NewLevel {
  id: string;
  kind: LevelKind;
  /** SHA-256 of the edit token; the token itself is never stored. */
  tokenHash: Buffer;
  parent: RevisionRef | null;
  /** Revision 1. */
  body: StoredBody;
}

export interface LevelRecord {
  id: string;
  kind: LevelKind;
  tokenHash: Buffer;
  parent: RevisionRef | null;
  /** The number of the latest revision (= the number of revisions). */
  latest: number;
}

export interface RevisionMeta {
  revision: number;
  /** ISO 8601, UTC. */
  createdAt: string;
  size: number;
  sha256: string;
}

export interface RevisionRecord extends RevisionMeta {
  bytes: Buffer;
}

export interface LevelStore {
  readonly backend: "sqlite" | "postgres";
  /** Creates the level with its revision 1; resolves only after the commit. */
  createLevel(level: NewLevel): Promise<void>;
  getLevel(id: string): Promise<LevelRecord | undefined>;
  getRevision(id: string, revision: number): Promise<RevisionRecord | undefined>;
  /** Every revision of the level, oldest first; undefined if the level is unknown. */
  listRevisions(id: string): Promise<RevisionMeta[] | undefined>;
  /**
   * Appends a revision and returns its number, the previous latest + 1, chosen
   * inside the transaction that inserts it, so concurrent publishes never share
   * a number. Resolves only after the commit; undefined if the level is unknown.
   */
  addRevision(id: string, body: StoredBody): Promise<number | undefined>;
  close(): Promise<void>;
}
