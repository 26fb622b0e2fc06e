// The texture browser's order: recently used first, then the map's own
// textures, then the rest by name; a search filters all three by every word.
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../level/create";
import { orderTextures, usedTextures, withRecent } from "./textureOrder";

const ALL = ["BROWN1", "BIGDOOR1", "STARTAN3", "STARG3", "SUPPORT2", "DOOR3", "COMPTALL"];

describe("orderTextures", () => {
  it("lists recently used, then the map's, then the rest, each name once and only names the resource has", () => {
    const groups = orderTextures(ALL, ["DOOR3", "NOTINWAD", "STARTAN3"], new Set(["STARTAN3", "BROWN1"]), "");
    expect(groups).toEqual([
      { title: "Recently used", names: ["DOOR3", "STARTAN3"] },
      { title: "In this map", names: ["BROWN1"] },
      { title: "All", names: ["BIGDOOR1", "COMPTALL", "STARG3", "SUPPORT2"] },
    ]);
  });

  it("filters by every word typed, ignoring case, names starting with the query first", () => {
    expect(orderTextures(ALL, [], new Set(), "tar")).toEqual([{ title: "All", names: ["STARG3", "STARTAN3"] }]);
    expect(orderTextures(ALL, [], new Set(["STARTAN3"]), "st 3")).toEqual([
      { title: "In this map", names: ["STARTAN3"] },
      { title: "All", names: ["STARG3"] },
    ]);
    expect(orderTextures(ALL, [], new Set(), "do")).toEqual([{ title: "All", names: ["DOOR3", "BIGDOOR1"] }]);
    expect(orderTextures(ALL, [], new Set(), "zzz")).toEqual([]);
  });

  it("keeps the last picks first, without repeats, at most 16", () => {
    let recent: string[] = [];
    for (let i = 0; i < 20; i++) recent = withRecent(recent, `T${i}`);
    recent = withRecent(recent, "t5");
    expect(recent[0]).toBe("T5");
    expect(recent).toHaveLength(16);
    expect(new Set(recent).size).toBe(16);
  });
});

describe("usedTextures", () => {
  it("keeps wall textures and flats apart, leaving out colours and '-'", () => {
    const doc = createRoomLevel();
    doc.sectors[0] = { ...doc.sectors[0], floorMaterial: "floor4_8", ceilingMaterial: "#202020" };
    doc.edges = [{ a: 1, b: 2, flags: 4, special: 0, tag: 0, front: { upper: "STARTAN3", middle: "-" }, back: { lower: "STEP1" } }];
    expect([...usedTextures(doc, "wall")].sort()).toEqual(["STARTAN3", "STEP1"]);
    expect(usedTextures(doc, "flat").has("FLOOR4_8")).toBe(true);
    expect(usedTextures(doc, "flat").has("STARTAN3")).toBe(false);
  });
});
