import { describe, expect, it } from "vitest";
import { listMaps } from "./build";
import { buildWad, mapLumps, squareRoom, type TestMap } from "./testWad";

const room: TestMap = {
  vertices: [
    [0, 0],
    [64, 0],
    [64, 64],
    [0, 64],
  ],
  lines: squareRoom(0, 0),
  sectors: [{ floor: 0, ceiling: 128 }],
};
const text = (name: string, body: string) => ({ name, data: new TextEncoder().encode(body) });

function titlesOf(...lumps: { name: string; data: Uint8Array }[]): Record<string, string | undefined> {
  const wad = buildWad([...mapLumps("MAP01", room), ...mapLumps("MAP02", room), ...mapLumps("E1M1", room), ...lumps]);
  return Object.fromEntries(listMaps(wad).map((m) => [m.name, m.title]));
}

describe("map titles for the picker", () => {
  it("reads UMAPINFO's levelname per map block", () => {
    const umapinfo = 'map MAP01 { levelname = "Entryway" music = "D_RUNNIN" }\nmap map02\n{\n  levelname = "Underhalls"\n}\n';
    expect(titlesOf(text("UMAPINFO", umapinfo))).toEqual({ MAP01: "Entryway", MAP02: "Underhalls", E1M1: undefined });
  });

  it("reads MAPINFO's quoted titles and skips the lookup form", () => {
    const mapinfo = 'map MAP01 "The Gantlet"\n{\n}\nmap MAP02 lookup "HUSTR_2"\n';
    expect(titlesOf(text("MAPINFO", mapinfo))).toEqual({ MAP01: "The Gantlet", MAP02: undefined, E1M1: undefined });
  });

  it("reads a DEHACKED lump's [STRINGS], with continued lines, preferring HUSTR to PHUSTR", () => {
    const dehacked = [
      "Patch File for DeHackEd v3.0",
      "HUSTR_1 = not in a strings section",
      "[STRINGS]",
      "PHUSTR_1 = level 1: Congo",
      "HUSTR_1 = MAP01: Hydroelectric \\",
      "  Plant",
      "PHUSTR_2 = level 2: Well of Souls",
      "HUSTR_E1M1 = E1M1: Hangar",
      "[PARS]",
      "HUSTR_2 = not a string either",
    ].join("\r\n");
    expect(titlesOf(text("DEHACKED", dehacked))).toEqual({
      MAP01: "MAP01: Hydroelectric Plant",
      MAP02: "level 2: Well of Souls",
      E1M1: "E1M1: Hangar",
    });
  });

  it("ignores a title lump that runs past the end of the file", () => {
    const wad = buildWad([...mapLumps("MAP01", room), text("UMAPINFO", 'map MAP01 { levelname = "X" }')]);
    const view = new DataView(wad.buffer, wad.byteOffset, wad.byteLength);
    const directory = view.getInt32(8, true);
    const last = view.getInt32(4, true) - 1;
    view.setInt32(directory + 16 * last + 4, wad.length * 2, true);
    expect(listMaps(wad).map((m) => m.title)).toEqual([undefined]);
  });
});
