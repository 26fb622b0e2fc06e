// Things as sprites in 3D: on freedoom2 MAP01 every thing the game draws gets
// its front sprite from the level's atlas, standing on its sector's floor with
// the picture's origin at its position; hanging things hang from the ceiling;
// player starts and things outside every sector are not drawn.
import { existsSync, readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { thingTypeOf } from "../../doom/catalog";
import { decodePicture } from "../../import/graphics";
import { importMap } from "../../import/index";
import { readWad } from "../../import/wad";
import { createRoomLevel } from "../../level/create";
import type { LevelDocument } from "../../level/types";
import * as THREE from "three";
import { billboardLayout, ThingBillboards, thingSectors } from "./thingBillboards";
import { buildAtlas } from "./textureAtlas";
import { materialNames } from "./textureClient";
import { SectorFinder } from "./unitPlacement";

const WAD = "/usr/share/games/doom/freedoom2.wad";

describe.skipIf(!existsSync(WAD))("thing billboards", () => {
  const wad = new Uint8Array(readFileSync(WAD));

  it("draws every drawable thing of freedoom2 MAP01 with its sprite, on its floor, origin at its position", () => {
    const doc = importMap(wad, "MAP01").document;
    const atlas = buildAtlas(wad, materialNames(doc));
    expect(atlas.missing).toEqual([]);
    const layout = billboardLayout(doc, atlas.tiles);
    const finder = new SectorFinder(doc);
    // The grid's answer is SectorFinder's (the units' placement), thing by thing.
    expect([...thingSectors(doc)]).toEqual(doc.things.map((t) => finder.at(t.x, t.y)));
    const expected = doc.things.flatMap((t, i) => {
      const type = thingTypeOf(t.type);
      return type?.sprite && type.category !== "players" && finder.at(t.x, t.y) >= 0 ? [i] : [];
    });
    expect(expected.length).toBeGreaterThan(50);
    expect(layout.things).toEqual(expected);
    expect(layout.indices.length).toBe(6 * expected.length);
    // The imp: its sprite's lump, its offsets, its sector's floor and light.
    const i = layout.things.findIndex((t) => doc.things[t].type === "doom:3001");
    expect(i).toBeGreaterThanOrEqual(0);
    const thing = doc.things[layout.things[i]];
    const sector = doc.sectors[finder.at(thing.x, thing.y)];
    const lump = readWad(wad).lumps.find((l) => l.name === "TROOA1")!;
    const picture = decodePicture(wad.subarray(lump.offset, lump.offset + lump.size), "TROOA1");
    for (let k = 0; k < 4; k++) {
      const c = 4 * i + k;
      expect([...layout.base.slice(3 * c, 3 * c + 3)]).toEqual([thing.x, sector.floor, -thing.y]);
      expect(layout.light[c]).toBe(sector.light);
      expect([...layout.tile.slice(4 * c + 2, 4 * c + 4)]).toEqual([picture.width, picture.height]);
    }
    // Bottom-left and top-right corners: the picture spans -left..width-left and top-height..top.
    expect([...layout.corner.slice(8 * i, 8 * i + 2)]).toEqual([-picture.left, picture.top - picture.height]);
    expect([...layout.corner.slice(8 * i + 4, 8 * i + 6)]).toEqual([picture.width - picture.left, picture.top]);
    expect([...layout.uv.slice(8 * i, 8 * i + 2)]).toEqual([0, picture.height]);
  });

  it("hangs ceiling things from the ceiling, and leaves out player starts and things outside every sector", () => {
    const base = createRoomLevel();
    const doc: LevelDocument = {
      ...base,
      source: "freedoom2.wad MAP01",
      things: [
        { x: 64, y: 64, angle: 0, type: "player-start" },
        { x: 96, y: 96, angle: 0, type: "doom:63" },
        { x: 128, y: 128, angle: 0, type: "doom:2035" },
        { x: -500, y: -500, angle: 0, type: "doom:3001" },
        { x: 100, y: 100, angle: 0, type: "doom:9999" },
      ],
    };
    const atlas = buildAtlas(wad, materialNames(doc));
    const layout = billboardLayout(doc, atlas.tiles);
    expect(layout.things).toEqual([1, 2]);
    const room = doc.sectors[new SectorFinder(doc).at(96, 96)];
    expect(layout.base[1]).toBe(room.ceiling - 68); // hanging victim, 68 high
    expect(layout.base[12 + 1]).toBe(room.floor); // the barrel stands
  });

  it("follows a floor edit in place, and rebuilds when the things change", () => {
    const doc: LevelDocument = { ...createRoomLevel(), source: "freedoom2.wad MAP01", things: [{ x: 96, y: 96, angle: 0, type: "doom:2035" }] };
    const atlas = buildAtlas(wad, materialNames(doc));
    const group = new THREE.Group();
    const billboards = new ThingBillboards(group);
    const textures = { atlas: new THREE.Texture(), lightTable: new THREE.Texture() };
    billboards.update(doc, atlas, textures);
    expect(billboards.drawn).toEqual([0]);
    const mesh = group.children[0] as THREE.Mesh;
    const feet = () => (mesh.geometry.getAttribute("base").array as Float32Array)[1];
    expect(feet()).toBe(0);
    // Raise the room's floor and dim it: the same mesh, its feet and light moved (the
    // editor's commands hand over copied arrays of the records they left alone).
    const raised = {
      ...doc,
      vertices: [...doc.vertices],
      things: [...doc.things],
      sectors: doc.sectors.map((s, i) => (i === 0 ? { ...s, floor: 24, light: 96 } : s)),
    };
    billboards.update(raised, atlas, textures);
    expect(group.children).toEqual([mesh]);
    expect(feet()).toBe(24);
    expect((mesh.geometry.getAttribute("light").array as Float32Array)[0]).toBe(96);
    // A thing moved to the other room: a new mesh on that room's floor (16).
    billboards.update({ ...raised, things: [{ ...doc.things[0], x: 300 }] }, atlas, textures);
    expect(group.children.length).toBe(1);
    expect(group.children[0]).not.toBe(mesh);
    expect(((group.children[0] as THREE.Mesh).geometry.getAttribute("base").array as Float32Array)[1]).toBe(16);
    // No atlas (the flat-colour look): nothing drawn.
    billboards.update(raised, undefined, undefined);
    expect(group.children).toEqual([]);
    billboards.dispose();
  });
});
