import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/index";
import { decodeBase64url, encodeBase64url } from "./base64url";
import { decryptEnvelope, encryptLevel, exportLinkKey, generateLinkKey, importLinkKey, isEnvelope, MAX_PLAINTEXT_BYTES, readEnvelope } from "./crypto";
import { ShareError } from "./errors";
import { parseLevelJson } from "./levelJson";

describe("private link encryption", () => {
  it("round-trips a level through the envelope and the link key", async () => {
    const doc = createRoomLevel();
    const key = await generateLinkKey();
    const keyText = await exportLinkKey(key);
    expect(keyText).toMatch(/^[A-Za-z0-9_-]{43}$/);
    const envelope = await encryptLevel(doc, key);
    expect(envelope.format).toBe("wrightwood-encrypted");
    expect(envelope.version).toBe(1);
    expect(decodeBase64url(envelope.iv, "iv")).toHaveLength(12);
    // The envelope carries nothing of the level in the clear.
    const stored = JSON.stringify(envelope);
    expect(stored).not.toContain(doc.name);
    expect(stored).not.toContain("vertices");
    expect(isEnvelope(JSON.parse(stored))).toBe(true);
    const plaintext = await decryptEnvelope(readEnvelope(JSON.parse(stored)), await importLinkKey(keyText));
    expect(parseLevelJson(plaintext, "x").document).toEqual(doc);
  });

  it("uses a fresh nonce each time", async () => {
    const key = await generateLinkKey();
    const a = await encryptLevel(createRoomLevel(), key);
    const b = await encryptLevel(createRoomLevel(), key);
    expect(a.iv).not.toBe(b.iv);
    expect(a.ciphertext).not.toBe(b.ciphertext);
  });

  it("says so when the key does not open the level", async () => {
    const envelope = await encryptLevel(createRoomLevel(), await generateLinkKey());
    const other = await generateLinkKey();
    await expect(decryptEnvelope(envelope, other)).rejects.toThrow(ShareError);
    await expect(decryptEnvelope(envelope, other)).rejects.toThrow(/this link's key does not open the level/i);
  });

  it("detects altered ciphertext", async () => {
    const key = await generateLinkKey();
    const envelope = await encryptLevel(createRoomLevel(), key);
    const bytes = decodeBase64url(envelope.ciphertext, "c");
    bytes[5] ^= 1;
    await expect(decryptEnvelope({ ...envelope, ciphertext: encodeBase64url(bytes) }, key)).rejects.toThrow(/does not open the level/);
  });

  it("rejects malformed keys and envelopes with a reason", async () => {
    await expect(importLinkKey("abcd")).rejects.toThrow(/3 bytes/);
    await expect(importLinkKey("a*b")).rejects.toThrow(/not valid base64url/);
    expect(() => readEnvelope({ format: "wrightwood-level" })).toThrow(/not an encrypted envelope/);
    expect(() => readEnvelope({ format: "wrightwood-encrypted", version: 2, iv: "", ciphertext: "" })).toThrow(/version 2/);
    expect(() => readEnvelope({ format: "wrightwood-encrypted", version: 1 })).toThrow(/"iv" or "ciphertext"/);
    const key = await generateLinkKey();
    const envelope = await encryptLevel(createRoomLevel(), key);
    await expect(decryptEnvelope({ ...envelope, iv: "AAAA" }, key)).rejects.toThrow(/nonce is 3 bytes/);
  });

  it("refuses an envelope whose plaintext would pass the cap before decoding it", async () => {
    const key = await generateLinkKey();
    const envelope = await encryptLevel(createRoomLevel(), key);
    const justOver = "A".repeat(Math.ceil(((MAX_PLAINTEXT_BYTES + 17) * 4) / 3));
    expect(() => readEnvelope({ ...envelope, ciphertext: justOver })).toThrow(/larger than 64 MiB once decrypted/);
    const atCap = "A".repeat(Math.floor(((MAX_PLAINTEXT_BYTES + 16) * 4) / 3));
    expect(readEnvelope({ ...envelope, ciphertext: atCap }).ciphertext).toBe(atCap);
  });
});
