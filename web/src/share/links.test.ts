import { describe, expect, it } from "vitest";
import { levelPath, parseLocation, sharedUrl } from "./links";
import { EditTokens, type KeyValueStorage } from "./tokens";

const at = (pathname: string, hash = "") => parseLocation({ pathname, hash });

describe("parseLocation", () => {
  it("reads plain pages as no link", () => {
    expect(at("/")).toEqual({ kind: "none" });
    expect(at("/", "#")).toEqual({ kind: "none" });
    expect(at("/index.html", "#other=1")).toEqual({ kind: "none" });
  });

  it("reads level links with revision and key", () => {
    expect(at("/l/abc123")).toEqual({ kind: "shared", id: "abc123" });
    expect(at("/l/abc123/")).toEqual({ kind: "shared", id: "abc123" });
    expect(at("/l/abc123/7")).toEqual({ kind: "shared", id: "abc123", revision: 7 });
    expect(at("/l/a-b_C/2", "#k=Xy-_z")).toEqual({ kind: "shared", id: "a-b_C", revision: 2, key: "Xy-_z" });
  });

  it("reads fragment links", () => {
    expect(at("/", "#z=eJzLSM3JyQcABiwCFQ")).toEqual({ kind: "fragment", data: "eJzLSM3JyQcABiwCFQ" });
    expect(at("/", "#z=")).toEqual({ kind: "fragment", data: "" });
  });

  it("explains addresses that are not level links", () => {
    expect(at("/l/")).toMatchObject({ kind: "invalid" });
    expect(at("/l/abc/0")).toMatchObject({ kind: "invalid", message: expect.stringMatching(/not a revision number/) });
    expect(at("/l/abc/two")).toMatchObject({ kind: "invalid" });
    expect(at("/l/abc/1/2")).toMatchObject({ kind: "invalid" });
    expect(at("/l/a%20b")).toMatchObject({ kind: "invalid" });
  });

  it("builds the links it reads", () => {
    expect(levelPath("abc")).toBe("/l/abc");
    expect(levelPath("abc", 3)).toBe("/l/abc/3");
    const url = new URL(sharedUrl("http://localhost:8187", "abc", 3, "KEY_-"));
    expect(at(url.pathname, url.hash)).toEqual({ kind: "shared", id: "abc", revision: 3, key: "KEY_-" });
    expect(sharedUrl("http://h", "abc")).toBe("http://h/l/abc");
  });
});

describe("EditTokens", () => {
  function memoryStorage(): KeyValueStorage & { map: Map<string, string> } {
    const map = new Map<string, string>();
    return { map, getItem: (k) => map.get(k) ?? null, setItem: (k, v) => void map.set(k, v), removeItem: (k) => void map.delete(k) };
  }

  it("keeps tokens per level id in the storage", () => {
    const storage = memoryStorage();
    const tokens = new EditTokens(storage);
    expect(tokens.has("a")).toBe(false);
    expect(tokens.set("a", "secret-a")).toBe(true);
    tokens.set("b", "secret-b");
    expect(new EditTokens(storage).get("a")).toBe("secret-a");
    expect(tokens.get("b")).toBe("secret-b");
    tokens.remove("a");
    expect(tokens.has("a")).toBe(false);
  });

  it("falls back to memory when the storage refuses", () => {
    const refusing: KeyValueStorage = {
      getItem: () => null,
      setItem: () => {
        throw new Error("QuotaExceededError");
      },
      removeItem: () => {},
    };
    const tokens = new EditTokens(refusing);
    expect(tokens.set("a", "t")).toBe(false);
    expect(tokens.get("a")).toBe("t");
    expect(new EditTokens(null).get("a")).toBeNull();
  });
});
