// The Doom catalogues: lookups, the tables' own consistency, and that every
// thing type, linedef special and sector effect Freedoom's maps use is known,
// with a front sprite in the IWAD for every thing the game draws.
import { existsSync, readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { importMap } from "../../import";
import { findMaps, parseBinaryMap, readWad } from "../../import/wad";
import {
  describeLineSpecial,
  describeSectorEffect,
  describeThingType,
  EFFECT_ENTRIES,
  LINE_SPECIALS,
  lineSpecialOf,
  searchCatalog,
  SECTOR_EFFECTS,
  sectorEffectOf,
  SPECIAL_ENTRIES,
  SPECIAL_GROUPS,
  THING_CATEGORIES,
  THING_ENTRIES,
  THING_TYPES,
  thingTypeOf,
} from "./index";
import { frontSpriteLump, readThingSprites } from "./sprites";
import { thingKind } from "../../views/plan/thingKinds";

const FREEDOOM = ["/usr/share/games/doom/freedoom1.wad", "/usr/share/games/doom/freedoom2.wad"];

const duplicates = (numbers: number[]) => numbers.filter((n, i) => numbers.indexOf(n) !== i);

describe("the thing catalogue", () => {
  it("has each number once, every category filled, and sizes that make sense", () => {
    expect(duplicates(THING_TYPES.map((t) => t.number))).toEqual([]);
    for (const category of THING_CATEGORIES) expect(THING_TYPES.filter((t) => t.category === category.id).length, category.label).toBeGreaterThan(0);
    for (const t of THING_TYPES) {
      expect(t.radius, t.name).toBeGreaterThan(0);
      expect(t.height, t.name).toBeGreaterThan(0);
      if (t.sprite) expect(`${t.sprite}${t.frame}`, t.name).toMatch(/^[A-Z0-9]{4}[A-Z]$/);
    }
  });

  it("looks up document types and describes unknown ones", () => {
    expect(thingTypeOf("doom:3001")).toMatchObject({ name: "Imp", category: "monsters", radius: 20, sprite: "TROO" });
    expect(thingTypeOf("doom:2019")?.name).toBe("Blue armour");
    expect(thingTypeOf("player-start")?.name).toBe("Player 1 start");
    expect(thingTypeOf("unit")).toBeUndefined();
    expect(describeThingType("player-start")).toBe("Player 1 start");
    expect(describeThingType("doom:3004")).toBe("Zombieman (3004)");
    expect(describeThingType("doom:1234")).toBe("unknown thing 1234");
    expect(describeThingType("prop")).toBe("prop");
  });

  it("gives the plan's kinds from the catalogue's categories", () => {
    expect(thingKind("doom:1")).toBe("player");
    expect(thingKind("doom:3005")).toBe("monster");
    expect(["doom:2001", "doom:2048", "doom:2012", "doom:2022", "doom:40"].map(thingKind)).toEqual(["item", "item", "item", "item", "item"]);
    expect(thingKind("doom:2035")).toBe("decoration");
    expect(thingKind("doom:9999")).toBe("decoration");
    expect(thingKind("unit")).toBe("wrightwood");
  });
});

describe("the linedef special and sector effect catalogues", () => {
  it("has vanilla Doom's specials 1 to 141 (78 and 85 are not Doom's), each once, every group filled", () => {
    expect(duplicates(LINE_SPECIALS.map((s) => s.number))).toEqual([]);
    const numbers = LINE_SPECIALS.filter((s) => !s.boom)
      .map((s) => s.number)
      .sort((a, b) => a - b);
    expect(numbers).toEqual(Array.from({ length: 141 }, (_, i) => i + 1).filter((n) => n !== 78 && n !== 85));
    for (const group of SPECIAL_GROUPS) expect(LINE_SPECIALS.filter((s) => s.group === group.id).length, group.label).toBeGreaterThan(0);
    // Locked doors say their key; the key is in the name too.
    for (const s of LINE_SPECIALS.filter((x) => x.key)) expect(s.name, String(s.number)).toContain(`${s.key} key`);
    expect(
      LINE_SPECIALS.filter((s) => s.key)
        .map((s) => s.number)
        .sort((a, b) => a - b),
    ).toEqual([26, 27, 28, 32, 33, 34, 99, 133, 134, 135, 136, 137]);
  });

  it("names specials with their trigger, Boom's generalised ones by range, others as unknown", () => {
    expect(lineSpecialOf(1)).toMatchObject({ group: "doors", trigger: "DR" });
    expect(lineSpecialOf(97)).toMatchObject({ group: "teleports", trigger: "WR" });
    expect(describeLineSpecial(0)).toBe("none");
    expect(describeLineSpecial(11)).toBe("S1 Exit level");
    expect(describeLineSpecial(48)).toBe("Scroll wall texture left");
    expect(describeLineSpecial(0x3c01)).toBe("Boom generalised door, WR");
    expect(describeLineSpecial(1234)).toBe("unknown special 1234");
    expect(describeLineSpecial(260)).toBe("Translucent middle texture (Boom)");
    expect(describeLineSpecial(160)).toBe("Boom extended special 160");
  });

  it("has sector effects 0 to 17 but Doom's unused 6 and 15, and reads Boom's bits", () => {
    expect(SECTOR_EFFECTS.map((e) => e.number).sort((a, b) => a - b)).toEqual([0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11, 12, 13, 14, 16, 17]);
    expect(sectorEffectOf(9)?.name).toBe("Secret");
    expect(describeSectorEffect(7)).toBe("Damage 5%/s");
    expect(describeSectorEffect(1 + 64 + 128)).toBe("Light blinks (randomly), damage 10%/s, secret (Boom)");
    expect(describeSectorEffect(6)).toBe("unknown effect 6");
    expect(EFFECT_ENTRIES.length).toBe(SECTOR_EFFECTS.length);
  });
});

describe("searching a catalogue", () => {
  const names = (list: { name: string }[]) => list.map((e) => e.name);
  it("finds things by name, category or number, best match first", () => {
    expect(names(searchCatalog(THING_ENTRIES, "imp"))[0]).toBe("Imp");
    // Names that start with it, then words that start with it, then anywhere.
    expect(names(searchCatalog(THING_ENTRIES, "IMP"))).toEqual(["Imp", "Impaled human", "Twitching impaled human", "Dead imp", "Stimpack"]);
    expect(searchCatalog(THING_ENTRIES, "3001")[0].name).toBe("Imp");
    // A number's start lists every thing whose number starts so.
    expect(
      searchCatalog(THING_ENTRIES, "300")
        .map((e) => e.number)
        .sort(),
    ).toEqual([3001, 3002, 3003, 3004, 3005, 3006]);
    expect(searchCatalog(THING_ENTRIES, "key").every((e) => e.group === "Keys")).toBe(true);
    expect(searchCatalog(THING_ENTRIES, "key").length).toBe(6);
    expect(searchCatalog(THING_ENTRIES, "")).toHaveLength(THING_ENTRIES.length);
    expect(searchCatalog(THING_ENTRIES, "no such thing")).toEqual([]);
  });

  it("finds specials by every word: name, group and trigger", () => {
    const found = searchCatalog(SPECIAL_ENTRIES, "sr door");
    expect(found.length).toBeGreaterThan(3);
    for (const e of found) expect(e.special).toMatchObject({ group: "doors", trigger: "SR" });
    expect(searchCatalog(SPECIAL_ENTRIES, "exit").map((e) => e.number)).toEqual([52, 11, 124, 51]);
    expect(searchCatalog(SPECIAL_ENTRIES, "yellow").map((e) => e.number)).toEqual([27, 34, 137, 136]);
    expect(searchCatalog(SPECIAL_ENTRIES, "teleport monsters").map((e) => e.number)).toEqual([125, 126]);
  });
});

describe.skipIf(!FREEDOOM.every((f) => existsSync(f)))("Freedoom's maps against the catalogues", () => {
  it("freedoom2 MAP01, imported: every thing, edge special and sector effect is known", () => {
    const { document } = importMap(new Uint8Array(readFileSync(FREEDOOM[1])), "MAP01");
    expect(document.things.length).toBeGreaterThan(50);
    expect(document.things.filter((t) => !thingTypeOf(t.type)).map((t) => t.type)).toEqual([]);
    expect(document.edges.filter((e) => e.special !== 0 && !lineSpecialOf(e.special)).map((e) => e.special)).toEqual([]);
    expect(document.edges.some((e) => e.special !== 0)).toBe(true);
    expect(document.sectors.filter((s) => !sectorEffectOf(s.special ?? 0)).map((s) => s.special)).toEqual([]);
  });

  it("every map of both IWADs uses only known numbers, and each IWAD has a front sprite for its things", () => {
    for (const file of FREEDOOM) {
      const bytes = new Uint8Array(readFileSync(file));
      const wad = readWad(bytes);
      const doom2 = file.endsWith("freedoom2.wad");
      const unknown = new Set<string>();
      const used = new Set<number>();
      for (const map of findMaps(wad)) {
        const raw = parseBinaryMap(bytes, map);
        for (const t of raw.things) {
          used.add(t.type);
          if (!thingTypeOf(`doom:${t.type}`)) unknown.add(`${map.name} thing ${t.type}`);
        }
        // Specials and effects: named, or at least said what they are (Boom's generalised and extended ones).
        for (const l of raw.linedefs) if (describeLineSpecial(l.special).startsWith("unknown")) unknown.add(`${map.name} special ${l.special}`);
        for (const s of raw.sectors) if (describeSectorEffect(s.special).startsWith("unknown")) unknown.add(`${map.name} effect ${s.special}`);
      }
      expect([...unknown], file).toEqual(doom2 ? [] : ["E2M1 special 340"]);
      // Sprites: every drawn thing of the game the IWAD is for (Doom II's only in freedoom2).
      const drawn = THING_TYPES.filter((t) => t.sprite && (doom2 || !t.doom2));
      const sprites = readThingSprites(bytes, drawn);
      const names = wad.lumps.map((l) => l.name);
      expect(
        drawn.filter((t) => !sprites.has(t.number)).map((t) => `${t.number} ${t.sprite}${t.frame}`),
        file,
      ).toEqual([]);
      for (const t of drawn) expect(frontSpriteLump(t, names)).toMatch(new RegExp(`^${t.sprite}${t.frame}[01]([A-Z][0-9])?$`));
      // The imp's picture is a real sprite: some pixels drawn, some transparent.
      const imp = sprites.get(3001)!;
      const alpha = Array.from({ length: imp.width * imp.height }, (_, i) => imp.rgba[i * 4 + 3]);
      expect(imp.width).toBeGreaterThan(20);
      expect(alpha.filter((a) => a === 255).length).toBeGreaterThan(100);
      expect(alpha.filter((a) => a === 0).length).toBeGreaterThan(100);
      expect(used.size).toBeGreaterThan(40);
    }
  });
});
