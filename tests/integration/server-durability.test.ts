// Nothing acknowledged is lost: the real server (server/dist/server.mjs) is
// killed with SIGKILL in the middle of a stream of publishes, restarted on the
// same storage, and every acknowledged revision must be there with its exact
// bytes, in a revision list without holes. Both backends.
import { spawn, type ChildProcess } from "node:child_process";
import { createHash } from "node:crypto";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, describe, expect, it } from "vitest";
import { BACKENDS, TestStorage } from "../../server/src/testing/storage";
import type { StoreOptions } from "../../server/src/store/open";

const root = fileURLToPath(new URL("../..", import.meta.url));
const serverScript = join(root, "server", "dist", "server.mjs");
const TWO_ROOMS = JSON.parse(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
const sha256 = (text: string) => createHash("sha256").update(text).digest("hex");

const storage = new TestStorage();
afterAll(() => storage.cleanup());

interface Running {
  child: ChildProcess;
  origin: string;
  exited: Promise<void>;
}

/** Starts the built server on a free port and resolves once it prints its URL. */
function startServer(store: StoreOptions): Promise<Running> {
  if (!existsSync(serverScript)) throw new Error('the server is not built: run "node server/scripts/setup.mjs"');
  const child = spawn(process.execPath, [serverScript], {
    cwd: root,
    env: { ...process.env, ...TestStorage.env(store), PORT: "0", HOST: "127.0.0.1", CI: "true", RATE_LIMIT_WRITES: "1000000", RATE_LIMIT_READS: "1000000" },
    stdio: ["ignore", "pipe", "pipe"],
  });
  const exited = new Promise<void>((resolve) => child.once("exit", () => resolve()));
  return new Promise((resolve, reject) => {
    let output = "";
    const timer = setTimeout(() => reject(new Error(`the server did not start within 20 s:\n${output}`)), 20_000);
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      const match = /running at (http:\/\/[^/\s]+)\//.exec(output);
      if (match) {
        clearTimeout(timer);
        resolve({ child, origin: match[1], exited });
      }
    };
    child.stdout!.on("data", onData);
    child.stderr!.on("data", onData);
    child.once("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`the server exited with ${code} before starting:\n${output}`));
    });
  });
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
