// Picks the backend: PostgreSQL when a database URL is given, else SQLite in the data directory.
import type { LevelStore } from "./store";
import { SqliteLevelStore, type SqliteSynchronous } from "./sqlite";
import { PostgresLevelStore } from "./postgres";

export interface StoreOptions {
  /** PostgreSQL connection string (DATABASE_URL); selects the PostgreSQL backend. */
  databaseUrl?: string;
  /** Directory of the SQLite file (DATA_DIR). */
  dataDir?: string;
  sqliteSynchronous?: SqliteSynchronous;
}

export async function openStore(options: StoreOptions & { dataDir: string }): Promise<LevelStore> {
  if (options.databaseUrl) return PostgresLevelStore.open(options.databaseUrl);
  return new SqliteLevelStore(options.dataDir, options.sqliteSynchronous);
}
