// Which WAD a level's textures come from: a kept copy by hash first, a built-in
// Freedoom IWAD by name, the source for levels that name no resources, and the
// resources a viewer lacks, named so the viewer can be told which file.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/create";
import { validateLevel } from "../level/validate";
import { describeMissing, textureSource } from "./resources";

const doc = createRoomLevel();
const sha = (c: string) => c.repeat(64);
const none = new Set<string>();

describe("textureSource", () => {
  it("falls back to the source for levels that name no resources", () => {
    expect(textureSource({ ...doc, source: "freedoom2.wad MAP01" }, none).url).toBe("/resources/freedoom2.wad");
    expect(textureSource({ ...doc, source: "FREEDOOM1.WAD E1M1" }, none).url).toBe("/resources/freedoom1.wad");
    expect(textureSource({ ...doc, source: "mymap.wad MAP01" }, none)).toEqual({ url: undefined, name: undefined, missing: [] });
    expect(textureSource({ ...doc, source: undefined }, none).url).toBeUndefined();
  });

  it("takes a kept copy by its hash before the built-in of the same name", () => {
    const resources = [{ name: "freedoom2.wad", size: 10, sha256: sha("a") }];
    expect(textureSource({ ...doc, resources }, none).url).toBe("/resources/freedoom2.wad");
    expect(textureSource({ ...doc, resources }, new Set([sha("a")])).url).toBe(`idb:${sha("a")}`);
  });

  it("names the resources the viewer lacks, and uses the first it has", () => {
    const mine = { name: "mine.wad", size: 2_400_000, sha256: sha("b") };
    const source = textureSource({ ...doc, source: "freedoom2.wad MAP01", resources: [mine, { name: "freedoom2.wad", size: 1, sha256: sha("c") }] }, none);
    expect(source).toEqual({ url: "/resources/freedoom2.wad", name: "freedoom2.wad", missing: [mine] });
    // A level naming only a WAD the viewer lacks has no textures, even when its source looks like Freedoom's.
    expect(textureSource({ ...doc, source: "freedoom2.wad MAP01", resources: [mine] }, none)).toEqual({ url: undefined, name: undefined, missing: [mine] });
    expect(describeMissing([mine], undefined)).toBe(
      "This level uses textures from mine.wad (2.4 MB, SHA-256 bbbbbbbbbbbb…), which this browser does not have; it shows flat colours. Drop that WAD on the page to add it.",
    );
  });
});

describe("the document's resources", () => {
  it("are kept through validation, and a bad hash is reported at its path", () => {
    const resources = [{ name: "mine.wad", size: 12, sha256: sha("d") }];
    expect(validateLevel({ ...doc, resources }).document?.resources).toEqual(resources);
    const bad = validateLevel({ ...doc, resources: [{ name: "mine.wad", size: 12, sha256: "xyz" }] });
    expect(bad.problems.map((p) => [p.path, p.severity])).toContainEqual(["$.resources[0].sha256", "error"]);
  });
});
