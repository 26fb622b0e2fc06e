import { deflateSync } from "fflate";
import { describe, expect, it } from "vitest";
import { createGridLevel, createRoomLevel } from "../level/index";
import { decodeBase64url, encodeBase64url } from "./base64url";
import { ShareError } from "./errors";
import { decodeFragment, encodeFragment, FRAGMENT_LINK_LIMIT, fragmentLink, INFLATE_SLICE_BYTES, inflateLimited } from "./fragment";

const data = (fragment: string) => fragment.slice("#z=".length);
const deflated = (text: string) => encodeBase64url(deflateSync(new TextEncoder().encode(text)));

describe("base64url", () => {
  it("round-trips every length and byte value", () => {
    for (let n = 0; n < 40; n++) {
      const bytes = Uint8Array.from({ length: n }, (_, i) => (i * 97 + n * 31) & 255);
      const text = encodeBase64url(bytes);
      expect(text).toMatch(/^[A-Za-z0-9_-]*$/);
      expect(decodeBase64url(text, "x")).toEqual(bytes);
    }
    expect(encodeBase64url(Uint8Array.of(0xfb, 0xff))).toBe("-_8");
    expect(decodeBase64url("-_8=", "x")).toEqual(Uint8Array.of(0xfb, 0xff));
  });

  it("rejects characters outside the alphabet and impossible lengths", () => {
    expect(() => decodeBase64url("ab+c", "The data")).toThrow(/The data is not valid base64url: character 3 is "\+"/);
    expect(() => decodeBase64url("abcde", "The data")).toThrow(/cut short/);
  });
});

describe("fragment links", () => {
  it("round-trips a level", () => {
    const doc = createRoomLevel();
    doc.sectors[0].floor = 24;
    const fragment = encodeFragment(doc);
    expect(fragment).toMatch(/^#z=[A-Za-z0-9_-]+$/);
    const result = decodeFragment(data(fragment));
    expect(result.document).toEqual(doc);
  });

  it("says whether the link fits the limit", () => {
    const small = fragmentLink(createRoomLevel(), "http://localhost:8187/");
    expect(small.fits).toBe(true);
    expect(small.url.startsWith("http://localhost:8187/#z=")).toBe(true);
    const large = fragmentLink(createGridLevel(40, 40, 4), "http://localhost:8187/");
    expect(large.url.length).toBeGreaterThan(FRAGMENT_LINK_LIMIT);
    expect(large.fits).toBe(false);
  });

  it("explains bad base64", () => {
    expect(() => decodeFragment("abc!def")).toThrow(ShareError);
    expect(() => decodeFragment("abc!def")).toThrow(/not valid base64url/);
  });

  it("explains data that does not inflate, including a cut-short link", () => {
    expect(() => decodeFragment(encodeBase64url(Uint8Array.of(0xff, 0xff, 0xff, 0xff)))).toThrow(/damaged/);
    const whole = data(encodeFragment(createRoomLevel()));
    expect(() => decodeFragment(whole.slice(0, Math.floor(whole.length / 2)))).toThrow(/damaged|cut short/);
  });

  it("explains data that is not JSON", () => {
    expect(() => decodeFragment(deflated("{not json"))).toThrow(/not valid JSON/);
    expect(() => decodeFragment(encodeBase64url(deflateSync(Uint8Array.of(0xc3, 0x28))))).toThrow(/not UTF-8/);
  });

  it("validates the level and returns its problems", () => {
    const result = decodeFragment(deflated(JSON.stringify({ format: "something-else" })));
    expect(result.document).toBeUndefined();
    expect(result.problems.some((p) => p.severity === "error")).toBe(true);
    const broken = createRoomLevel();
    broken.sectors[0].polygons[0].outer[0] = 999;
    const invalid = decodeFragment(data(encodeFragment(broken)));
    expect(invalid.document).toBeUndefined();
    expect(invalid.problems.map((p) => p.code)).toContain("dangling-index");
  });

  it("refuses a deflate bomb without inflating all of it", () => {
    const bomb = encodeBase64url(deflateSync(new Uint8Array(80 * 1024 * 1024), { level: 9 }));
    expect(() => decodeFragment(bomb)).toThrow(/more than 64 MiB/);
  });

  it("stops inflating a bomb one slice past the cap", () => {
    // 32 MiB of zeros in ~32 KB: the old guard inflated all of it before refusing.
    const bomb = deflateSync(new Uint8Array(32 * 1024 * 1024), { level: 6 });
    const cap = 1024 * 1024;
    let produced = 0;
    let consumed = 0;
    expect(() =>
      inflateLimited(bomb, cap, (inBytes, outBytes) => {
        consumed = inBytes;
        produced = outBytes;
      }),
    ).toThrow(/inflates to more than 1 MiB/);
    // Deflate expands at most 1032:1, plus fflate's 32 KiB window carried between slices.
    expect(produced).toBeGreaterThan(cap);
    expect(produced).toBeLessThanOrEqual(cap + INFLATE_SLICE_BYTES * 1032 + 32 * 1024);
    expect(consumed).toBeLessThan(bomb.length / 4);
  });

  it("inflates a level pushed slice by slice exactly", () => {
    const json = new TextEncoder().encode(JSON.stringify(createGridLevel(16, 16, 2)));
    const compressed = deflateSync(json, { level: 6 });
    expect(compressed.length).toBeGreaterThan(3 * INFLATE_SLICE_BYTES);
    expect(inflateLimited(compressed)).toEqual(json);
  });

  it("says an empty link carries no level", () => {
    expect(() => decodeFragment("")).toThrow(/This link carries no level: there is nothing after "#z="/);
  });
});
