// Fresh, empty storage for tests, on either backend: a temp DATA_DIR for
// SQLite, a new database on one throwaway PostgreSQL server (started on first
// use) for PostgreSQL. cleanup() stops the server and removes every directory.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { StoreOptions } from "../store/open";
import { startTestPostgres, type TestPostgres } from "./postgres";

export type BackendName = "sqlite" | "postgres";
export const BACKENDS: BackendName[] = ["sqlite", "postgres"];

export class TestStorage {
  private postgres?: Promise<TestPostgres>;
  private readonly dirs: string[] = [];
  private databases = 0;

  async fresh(backend: BackendName): Promise<StoreOptions> {
    if (backend === "sqlite") {
      const dir = mkdtempSync(join(tmpdir(), "ww-data-"));
      this.dirs.push(dir);
      return { dataDir: dir };
    }
    this.postgres ??= startTestPostgres();
    return { databaseUrl: await (await this.postgres).createDatabase(`wrightwood_${++this.databases}`) };
  }

  /** The environment variables that point the server process at this storage. */
  static env(options: StoreOptions): Record<string, string> {
    return options.databaseUrl ? { DATABASE_URL: options.databaseUrl } : { DATA_DIR: options.dataDir ?? "" };
  }

  async cleanup(): Promise<void> {
    for (const dir of this.dirs.splice(0)) rmSync(dir, { recursive: true, force: true });
    const postgres = this.postgres;
    this.postgres = undefined;
    if (postgres) await (await postgres).stop();
  }
}
