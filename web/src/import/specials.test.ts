// Doom's doors and lifts on the real freedoom2 MAP01: the importer's script opens a
// door when the player uses it and closes it after Doom's wait, and a lift lowers
// when the player walks over its line and comes back up, in the wasm core.
import { existsSync, readFileSync } from "node:fs";
import { beforeAll, describe, expect, it } from "vitest";
import type { Core } from "../core/core";
import { loadCoreNode } from "../core/node";
import type { LevelDocument } from "../level/types";
import { Simulation } from "../sim/simulation";
import { inFrontOfEdge } from "../level/geometry";
import { importMap } from "./index";

const WAD = "/usr/share/games/doom/freedoom2.wad";
const TICKS = 60;

describe.skipIf(!existsSync(WAD))("Doom specials on freedoom2 MAP01", () => {
  let core: Core;
  let doc: LevelDocument;
  let source: string;
  beforeAll(async () => {
    core = await loadCoreNode();
    const result = importMap(new Uint8Array(readFileSync(WAD)), "MAP01");
    doc = result.document;
    source = doc.scripts[0].source;
    // Every door and lift linedef of the map is translated.
    expect(result.specials.doorAndLiftLines.translated).toBe(result.specials.doorAndLiftLines.total);
    expect(result.specials.doorAndLiftLines.total).toBeGreaterThan(10);
  });

  it("a manual door opens on use at Doom's speed, waits 150 tics and closes", () => {
    // The first manual (DR) door of the script: its edge, sector, top and speed.
    const m = /\/\/ linedef \d+: DR blazing door.*\non use edge (\d+) \{\n {2}spawn door_raise\(sector (\d+), (-?\d+), BLAZING_SPEED\)/.exec(source)!;
    expect(m).not.toBeNull();
    const [edge, door, top] = [Number(m[1]), Number(m[2]), Number(m[3])];
    const bottom = doc.sectors[door].floor;
    expect(doc.sectors[door].ceiling).toBe(bottom); // a shut door
    expect(top).toBeGreaterThan(bottom);
    const sim = Simulation.create(core, doc);
    try {
      const at = inFrontOfEdge(doc, edge, 32);
      sim.createPlayer(at.x, at.y, at.yaw);
      sim.step(2);
      // Not facing it (turned away): nothing opens.
      sim.setPlayerInput(0, 0, at.yaw + Math.PI);
      sim.usePlayer();
      sim.step(30);
      expect(sim.surfaceHeight(door, "ceiling")).toBe(bottom);
      sim.setPlayerInput(0, 0, at.yaw);
      sim.usePlayer();
      const heights: number[] = [];
      for (let t = 0; t < 700; t++) {
        sim.step(1);
        heights.push(sim.surfaceHeight(door, "ceiling"));
      }
      const opened = heights.indexOf(top);
      const closing = heights.findIndex((h, t) => t > opened && h < top);
      const shut = heights.findIndex((h, t) => t > closing && h === bottom);
      // Blazing: 8 units a tic = 280 a second; the wait 150 tics = 257 ticks at 60 Hz.
      const openTicks = Math.ceil(((top - bottom) / 280) * TICKS);
      expect(opened).toBeGreaterThanOrEqual(openTicks - 1);
      expect(opened).toBeLessThanOrEqual(openTicks + 2);
      expect(closing - opened).toBeGreaterThanOrEqual(Math.floor((150 / 35) * TICKS));
      expect(closing - opened).toBeLessThanOrEqual(Math.ceil((150 / 35) * TICKS) + 2);
      expect(shut - closing).toBeLessThanOrEqual(openTicks + 2);
      expect(shut).toBeGreaterThan(closing);
    } finally {
      sim.destroy();
    }
  });

  it("a lift lowers when the player walks over its line, waits 3 s and rises", () => {
    const m = /on player cross edge (\d+) \{\n {2}spawn lift\(sector (\d+), (-?\d+), (\w+)\)/.exec(source)!;
    expect(m).not.toBeNull();
    const [edge, lift, low] = [Number(m[1]), Number(m[2]), Number(m[3])];
    const high = doc.sectors[lift].floor;
    expect(low).toBeLessThan(high);
    const sim = Simulation.create(core, doc);
    try {
      // Start on one side of the line, walk over it (either side crosses).
      for (const side of [16, -16]) {
        const at = inFrontOfEdge(doc, edge, side);
        sim.createPlayer(at.x, at.y, at.yaw);
        sim.step(2);
        sim.setPlayerInput(Math.cos(at.yaw) * 240, Math.sin(at.yaw) * 240, at.yaw);
        sim.step(12);
        sim.setPlayerInput(0, 0, at.yaw);
        if (sim.surfaceHeight(lift, "floor") < high) break;
      }
      const heights: number[] = [];
      for (let t = 0; t < 600; t++) {
        sim.step(1);
        heights.push(sim.surfaceHeight(lift, "floor"));
      }
      const down = heights.indexOf(low);
      expect(down).toBeGreaterThanOrEqual(0);
      const rising = heights.findIndex((h, t) => t > down && h > low);
      expect(rising - down).toBeGreaterThanOrEqual(Math.floor(3 * TICKS));
      expect(rising - down).toBeLessThanOrEqual(3 * TICKS + 2);
      expect(heights[heights.length - 1]).toBe(high);
    } finally {
      sim.destroy();
    }
  });
});
