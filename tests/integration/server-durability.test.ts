// Nothing acknowledged is lost: the real server (server/dist/server.mjs) is
// killed with SIGKILL in the middle of a stream of publishes, restarted on the
// same storage, and every acknowledged revision must be there with its exact
// bytes, in a revision list without holes. Both backends.
import { createHash } from "node:crypto";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, describe, expect, it } from "vitest";
import { BACKENDS, TestStorage } from "../../server/src/testing/storage";
import type { StoreOptions } from "../../server/src/store/open";
import { startServerProcess, type ServerProcess } from "../../server/src/testing/server-process";

const root = fileURLToPath(new URL("../..", import.meta.url));
const TWO_ROOMS = JSON.parse(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
const sha256 = (text: string) => createHash("sha256").update(text).digest("hex");

const storage = new TestStorage();
afterAll(() => storage.cleanup());

/** The built server on `store`, with the request rate limits raised (one client makes every request). */
function startServer(store: StoreOptions): Promise<ServerProcess> {
  return startServerProcess({ ...TestStorage.env(store), RATE_LIMIT_WRITES: "1000000", RATE_LIMIT_READS: "1000000" });
}

describe.each(BACKENDS)("durability on %s", (backend) => {
  it("keeps every acknowledged revision when the server is killed mid-stream", async () => {
    const store = await storage.fresh(backend);
    let server = await startServer(store);
    const created = await fetch(`${server.origin}/api/levels`, {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(TWO_ROOMS),
    });
    expect(created.status).toBe(201);
    const { id, editToken } = (await created.json()) as { id: string; editToken: string };

    /** revision → sha256 of the body the server acknowledged for it. */
    const acknowledged = new Map<number, string>();
    let inFlight = 0;
    let inFlightAtKill = -1;
    let killed = false;
    let sequence = 0;
    const publisher = async (worker: number) => {
      while (!killed) {
        const body = JSON.stringify({ ...TWO_ROOMS, name: `worker ${worker}, publish ${sequence++}` });
        inFlight++;
        try {
          const response = await fetch(`${server.origin}/api/levels/${id}/revisions`, {
            method: "POST",
            headers: { "content-type": "application/json", authorization: `Bearer ${editToken}` },
            body,
          });
          if (response.status !== 201) throw new Error(`publish answered ${response.status}: ${await response.text()}`);
          const { revision } = (await response.json()) as { revision: number };
          // Counted even when read just after the kill: the server sent the 201 before it died.
          acknowledged.set(revision, sha256(body));
        } catch (error) {
          if (!killed) throw error;
        } finally {
          inFlight--;
        }
      }
    };
    // One sequential stream and three concurrent ones.
    const publishers = [0, 1, 2, 3].map(publisher);
    const killer = (async () => {
      while (acknowledged.size < 150) await new Promise((resolve) => setTimeout(resolve, 2));
      inFlightAtKill = inFlight;
      server.child.kill("SIGKILL");
      killed = true;
    })();
    await Promise.all([killer, ...publishers]);
    await server.exited;
    expect(server.child.signalCode).toBe("SIGKILL");
    expect(inFlightAtKill).toBeGreaterThan(0);

    server = await startServer(store);
    try {
      const list = (await (await fetch(`${server.origin}/api/levels/${id}/revisions`)).json()) as {
        revisions: { revision: number; sha256: string }[];
      };
      const numbers = list.revisions.map((r) => r.revision);
      expect(numbers).toEqual(Array.from({ length: numbers.length }, (_, i) => i + 1));
      const listed = new Map(list.revisions.map((r) => [r.revision, r.sha256]));
      expect(acknowledged.size).toBeGreaterThanOrEqual(150);
      for (const [revision, hash] of acknowledged) {
        expect(listed.get(revision), `revision ${revision}`).toBe(hash);
        const body = await (await fetch(`${server.origin}/api/levels/${id}/revisions/${revision}`)).text();
        expect(sha256(body), `bytes of revision ${revision}`).toBe(hash);
      }
      // The server still takes publishes after the restart, numbered after the last stored one.
      const next = await fetch(`${server.origin}/api/levels/${id}/revisions`, {
        method: "POST",
        headers: { "content-type": "application/json", authorization: `Bearer ${editToken}` },
        body: JSON.stringify(TWO_ROOMS),
      });
      expect(next.status).toBe(201);
      expect(((await next.json()) as { revision: number }).revision).toBe(numbers.length + 1);
    } finally {
      server.child.kill("SIGTERM");
      await server.exited;
    }
  });
});
