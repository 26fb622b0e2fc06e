import { describe, expect, it } from "vitest";
import { listMaps } from "../import/index";
import { mapNumbers, writeDemo } from "./demo";
import { writeWad } from "./wadFile";

describe("writeDemo", () => {
  it("writes a v1.9 header, one ticcmd per tic and the end marker", () => {
    const demo = writeDemo({ map: "MAP12", tics: 3, skill: 3, forward: 50, turn: -2 });
    expect(demo.length).toBe(13 + 3 * 4 + 1);
    expect([...demo.subarray(0, 13)]).toEqual([109, 3, 1, 12, 0, 0, 0, 0, 0, 1, 0, 0, 0]);
    expect([...demo.subarray(13, 17)]).toEqual([50, 0, 0xfe, 0]);
    expect(demo[demo.length - 1]).toBe(0x80);
  });

  it("reads Doom and Doom II map names, and refuses others", () => {
    expect(mapNumbers("e3m7")).toEqual({ episode: 3, map: 7 });
    expect(mapNumbers("MAP07")).toEqual({ episode: 1, map: 7 });
    expect(() => mapNumbers("START")).toThrow(/MAPxx or ExMy/);
    expect(() => writeDemo({ map: "MAP01", tics: 0 })).toThrow(/at least one tic/);
  });
});

describe("writeWad", () => {
  it("writes a directory the importer reads back", () => {
    const wad = writeWad([
      { name: "MAP01", data: new Uint8Array(0) },
      { name: "textmap", data: new TextEncoder().encode('namespace = "doom";') },
      { name: "ENDMAP", data: new Uint8Array(0) },
    ]);
    expect(String.fromCharCode(...wad.subarray(0, 4))).toBe("PWAD");
    const maps = listMaps(wad);
    expect(maps.map((m) => [m.name, m.format])).toEqual([["MAP01", "udmf"]]);
    expect(maps[0].lumps.get("TEXTMAP")).toMatchObject({ offset: 12, size: 19 });
  });
});
