import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/index";
import { ApiError, LevelApi } from "./api";
import { ShareSession } from "./session";
import { EditTokens, type KeyValueStorage } from "./tokens";

/** An in-memory stand-in for the server's /api/levels contract. */
function fakeServer() {
  const levels = new Map<string, { token: string; bodies: string[]; parent: { id: string; revision: number } | null }>();
  let next = 1;
  const json = (status: number, value: unknown, headers: Record<string, string> = {}) =>
    new Response(JSON.stringify(value), { status, headers: { "Content-Type": "application/json", ...headers } });
  const error = (status: number, code: string, message: string) => json(status, { error: { code, message } });
  const create = (body: string, parent: { id: string; revision: number } | null) => {
    const id = `level${next++}`;
    const token = `token-${id}`;
    levels.set(id, { token, bodies: [body], parent });
    return { id, revision: 1, editToken: token, url: `http://test/l/${id}`, ...(parent ? { parent } : {}) };
  };
  const fetcher = async (url: string, init?: RequestInit): Promise<Response> => {
    const method = init?.method ?? "GET";
    const parts = url.split("/").slice(3); // after /api/levels
    const level = parts[0] ? levels.get(decodeURIComponent(parts[0])) : undefined;
    if (method === "POST" && parts.length === 0) return json(201, create(String(init!.body), null));
    if (!level) return error(404, "not-found", `There is no level ${parts[0]}.`);
    if (method === "GET" && parts.length === 1) return new Response(level.bodies.at(-1), { headers: { "X-Revision": String(level.bodies.length) } });
    if (method === "GET" && parts[1] === "revisions" && parts.length === 2) {
      return json(200, {
        id: parts[0],
        kind: "public",
        parent: level.parent,
        revisions: level.bodies.map((b, i) => ({ revision: i + 1, createdAt: "2026-01-01T00:00:00Z", size: b.length, sha256: "" })),
      });
    }
    if (method === "GET" && parts[1] === "revisions") return new Response(level.bodies[Number(parts[2]) - 1]);
    if (method === "POST" && parts[1] === "revisions") {
      const auth = new Headers(init?.headers).get("Authorization");
      if (!auth) return error(401, "no-token", "Publishing needs the level's edit token.");
      if (auth !== `Bearer ${level.token}`) return error(403, "wrong-token", "This edit token does not belong to this level.");
      level.bodies.push(String(init!.body));
      return json(201, { revision: level.bodies.length, url: `http://test/l/${parts[0]}/${level.bodies.length}` });
    }
    if (method === "POST" && parts[1] === "fork") {
      const revision = (JSON.parse(String(init?.body ?? "{}")) as { revision?: number }).revision ?? level.bodies.length;
      const forked = create(level.bodies[revision - 1], { id: parts[0], revision });
      return json(201, forked);
    }
    return error(400, "bad-request", "not in the fake");
  };
  return { levels, api: new LevelApi("", fetcher) };
}

function memoryTokens(): EditTokens {
  const map = new Map<string, string>();
  const storage: KeyValueStorage = { getItem: (k) => map.get(k) ?? null, setItem: (k, v) => void map.set(k, v), removeItem: (k) => void map.delete(k) };
  return new EditTokens(storage);
}

describe("ShareSession against the API contract", () => {
  it("shares publicly, opens, publishes with the token and forks", async () => {
    const { api, levels } = fakeServer();
    const creator = new ShareSession(api, memoryTokens());
    const doc = createRoomLevel();
    const level = await creator.create("public", doc);
    expect(level).toEqual({ id: "level1", revision: 1, key: undefined });
    expect(creator.canPublish(level)).toBe(true);

    const viewer = new ShareSession(api, memoryTokens());
    const opened = await viewer.open("level1", undefined, undefined);
    expect(opened.result.document).toEqual(doc);
    expect(opened.level.revision).toBe(1);
    expect(viewer.canPublish(opened.level)).toBe(false);
    await expect(viewer.publish(opened.level, doc)).rejects.toThrow(/holds no edit token/);

    const changed = { ...doc, name: "Changed" };
    expect(await creator.publish(level, changed)).toBe(2);
    expect((await viewer.open("level1", undefined, undefined)).result.document?.name).toBe("Changed");
    expect((await viewer.open("level1", 1, undefined)).result.document?.name).toBe(doc.name);

    const fork = await viewer.fork(opened.level);
    expect(fork.id).toBe("level2");
    expect(viewer.canPublish(fork)).toBe(true);
    expect((await viewer.revisions("level2")).parent).toEqual({ id: "level1", revision: 1 });
    expect(levels.get("level2")!.bodies).toHaveLength(1);
  });

  it("stores only ciphertext for a private level and needs the key to open it", async () => {
    const { api, levels } = fakeServer();
    const creator = new ShareSession(api, memoryTokens());
    const doc = createRoomLevel();
    const level = await creator.create("private", doc);
    expect(level.key?.text).toMatch(/^[A-Za-z0-9_-]{43}$/);
    const stored = levels.get(level.id)!.bodies[0];
    expect(stored).not.toContain(doc.name);
    expect(stored).not.toContain("vertices");
    expect(creator.url("http://h", level)).toBe(`http://h/l/${level.id}#k=${level.key!.text}`);

    const viewer = new ShareSession(api, memoryTokens());
    expect((await viewer.open(level.id, undefined, level.key!.text)).result.document).toEqual(doc);
    await expect(viewer.open(level.id, undefined, undefined)).rejects.toThrow(/is private/);
    const other = (await creator.create("private", doc)).key!.text;
    await expect(viewer.open(level.id, undefined, other)).rejects.toThrow(/this link's key does not open the level/i);

    // A revision published by the creator is encrypted with the same key.
    expect(await creator.publish(level, { ...doc, name: "Second" })).toBe(2);
    expect(levels.get(level.id)!.bodies[1]).not.toContain("Second");
    expect((await viewer.open(level.id, 2, level.key!.text)).result.document?.name).toBe("Second");
  });

  it("turns server errors into ApiError with the server's message and status", async () => {
    const { api } = fakeServer();
    await expect(api.publish("nope", "t", createRoomLevel())).rejects.toMatchObject({ status: 404, message: "There is no level nope." });
    const created = await api.create(createRoomLevel());
    const noToken = await api.publish(created.id, "", createRoomLevel()).catch((e: ApiError) => e);
    expect(noToken).toBeInstanceOf(ApiError);
    expect((noToken as ApiError).status).toBe(401);
    await expect(api.publish(created.id, "wrong", createRoomLevel())).rejects.toMatchObject({ status: 403, code: "wrong-token" });
    await expect(new ShareSession(api, memoryTokens()).open("missing", undefined, undefined)).rejects.toThrow(/no level missing/);
  });
});
