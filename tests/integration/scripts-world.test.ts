// Level scripts acting on the world, in the real wasm core: unit patrols, units spawned
// and removed, a unit's arrival and failure waking handlers, sector lights set and faded.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import type { LevelDocument, Thing } from "../../web/src/level/index";
import { loadLevel } from "../../web/src/level/load";
import { compileLevelScripts } from "../../web/src/script/index";
import { Simulation, STATE_STRIDE, StateField, UNIT_CHARACTER_STRIDE, UnitCharacterField } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));

/** The two-rooms sample (West room 0..512, East room 512..1024 joined by a door at y 128..384) with units and scripts. */
function level(units: Thing[], ...sources: string[]): LevelDocument {
  const { document } = loadLevel(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
  return { ...document!, things: [...document!.things, ...units], scripts: sources.map((source, i) => ({ name: `script${i + 1}`, source })) };
}

const unitAt = (x: number, y: number): Thing => ({ type: "unit", x, y, angle: 0 });
const texts = (s: Simulation) => s.takeScriptLog().map((e) => `${e.tick} ${e.text}`);

describe("scripts that act on the world", () => {
  it("patrol walks a unit round its points; a bad point list is a runtime error naming the line", async () => {
    const core = await loadCoreNode();
    const doc = level(
      [unitAt(100, 100)],
      'on start {\n  print(patrol(unit 0, [[100, 100], [400, 100]], "back"))\n}\n',
      'on event "bad" {\n  patrol(unit 0, [[1, 2, 3]])\n}\non every 2s {\n  raise("bad")\n}\n',
    );
    const s = Simulation.create(core, doc);
    let east = 0,
      west = 0;
    const states = new Float64Array(STATE_STRIDE);
    for (let t = 0; t < 60 * 12; t++) {
      s.step(1);
      s.states(states);
      const x = states[StateField.X];
      if (x > 380) east++;
      if (x < 120 && t > 60) west++;
    }
    const log = s.takeScriptLog();
    expect(log[0].text).toBe("true");
    // It went to the far point and came back, more than once in 12 s (300 units each way at 160/s).
    expect(east).toBeGreaterThan(0);
    expect(west).toBeGreaterThan(0);
    const errors = log.filter((e) => e.kind === "error");
    expect(errors.length).toBeGreaterThan(0);
    expect(errors[0].text).toContain("each patrol point is a list of two numbers, [x, y]");
    expect(errors[0].line).toBe(2);
    s.destroy();
  });

  it("spawn_unit makes a unit a script can order; a taken spot gives none; remove_unit takes it out", async () => {
    const core = await loadCoreNode();
    const doc = level(
      [unitAt(100, 100)],
      [
        "on start {",
        "  var a = spawn_unit(300, 300)",
        "  var b = spawn_unit(100, 100)",
        "  var c = spawn_unit(5000, 5000)",
        "  print(a != none, b, c)",
        "  move(a, 300, 420)",
        "  wait until a arrives",
        '  print("arrived", remove_unit(a), remove_unit(a))',
        '  print("gone", move(a, 1, 1))',
        "}",
      ].join("\n"),
    );
    const s = Simulation.create(core, doc);
    s.step(2);
    expect(s.counters().units).toBe(2);
    s.step(300);
    const log = texts(s);
    expect(log[0]).toBe("1 true none none");
    expect(log[1]).toMatch(/^\d+ arrived true false$/);
    // Orders to a removed unit do nothing.
    expect(log[2]).toMatch(/^\d+ gone none$/);
    expect(s.counters().units).toBe(1);
    s.destroy();
  });

  it("on arrive wakes for the unit that reached its goal, on fail for the one with no path", async () => {
    const core = await loadCoreNode();
    const doc = level(
      [unitAt(100, 100), unitAt(100, 400)],
      [
        "on start {",
        "  move(unit 0, 300, 100)",
        // Outside every sector: no path.
        "  move(unit 1, 3000, 3000)",
        "}",
        "on arrive unit 0 {",
        '  print("unit 0 arrived")',
        "}",
        "on unit arrives (who) {",
        '  print("arrived", who == unit 0)',
        "}",
        "on arrive unit 1 {",
        '  print("unit 1 arrived")',
        "}",
        "on fail (who) {",
        '  print("failed", who == unit 1)',
        "}",
      ].join("\n"),
    );
    const s = Simulation.create(core, doc);
    s.step(240);
    const log = texts(s).map((l) => l.replace(/^\d+ /, ""));
    // Handlers of one arrival start in the order they are written.
    expect(log).toEqual(["failed true", "unit 0 arrived", "arrived true"]);
    // Once each: standing at the goal does not arrive again.
    s.step(120);
    expect(texts(s)).toEqual([]);
    s.destroy();
  });

  it("set_light sets at once or fades over seconds; light() reads it; the world's hash and snapshot hold it", async () => {
    const core = await loadCoreNode();
    const doc = level(
      [],
      [
        "on start {",
        '  print(light(sector "West room"), set_light(sector "West room", 40), light(sector "West room"))',
        "  set_light(tag 1, 255, 1)",
        "  wait 30 ticks",
        '  print(light(sector "East room"))',
        "  wait 30 ticks",
        '  print(light(sector "East room"))',
        "}",
      ].join("\n"),
    );
    const s = Simulation.create(core, doc);
    s.step(10);
    const snapshot = s.snapshot();
    s.step(60);
    const log = texts(s);
    expect(log[0]).toBe("1 192 1 40");
    // East room from 144 to 255 over 60 ticks: half way after 30.
    expect(Number(log[1].split(" ")[1])).toBeCloseTo(144 + (255 - 144) / 2, 6);
    expect(log[2]).toBe("61 255");
    const lit = s.litSectors();
    expect(Array.from(lit)).toEqual([0, 40, 0, 1, 255, 0]);
    const hash = s.hash();
    s.restore(snapshot);
    s.takeScriptLog();
    expect(Array.from(s.litSectors()).slice(0, 3)).toEqual([0, 40, 0]);
    s.step(60);
    expect(s.hash()).toBe(hash);
    s.destroy();
  });

  it("play gives a unit the move's character; its sword's hit on another unit's character wakes on hit", async () => {
    const core = await loadCoreNode();
    const { document: duel } = loadLevel(readFileSync(join(root, "public", "levels", "duel.json"), "utf8"));
    const doc: LevelDocument = {
      ...duel!,
      // 1.3 m apart (the move editor's opponent distance), facing each other.
      things: [
        ...duel!.things.filter((t) => t.type !== "unit"),
        { type: "unit", x: 200, y: 192, angle: 0 },
        { type: "unit", x: 200 + 1.3 * 32, y: 192, angle: 180 },
      ],
      scripts: [
        {
          name: "duel",
          source: [
            "on start {",
            '  print(play(unit 1, "block_high"), play(unit 0, "slash_lr"))',
            "}",
            "on hit (attacker, target) {",
            '  print("hit", attacker == unit 0, target == unit 1)',
            "}",
            'on event "again" {',
            // A name made at run time is checked when it plays (a literal would be S0208).
            '  play(unit 0, "no such " + "move")',
            "}",
            "on every 2s {",
            '  raise("again")',
            "}",
          ].join("\n"),
        },
      ],
    };
    const s = Simulation.create(core, doc);
    s.step(170);
    const log = s.takeScriptLog();
    expect(log[0].text).toBe("true true");
    const hits = log.filter((e) => e.text.startsWith("hit"));
    expect(hits.length).toBeGreaterThan(0);
    // Each strike once (a blade resting on a body is one hit): unit 0's slash on unit 1, and
    // unit 1's blade meeting unit 0 (attacker unit 1, target unit 0).
    expect(hits.every((e) => e.text === "hit true true" || e.text === "hit false false")).toBe(true);
    expect(hits.some((e) => e.text === "hit true true")).toBe(true);
    expect(hits.length).toBeLessThan(20);
    // Two characters, each at its unit (map units), standing on the arena floor.
    const characters = s.unitCharacters();
    expect(characters.length).toBe(2 * UNIT_CHARACTER_STRIDE);
    // Records come in character order (unit 1 played first): find unit 0's by its handle.
    const of = (unit: number) => {
      for (let at = 0; at < characters.length; at += UNIT_CHARACTER_STRIDE) if (characters[at + UnitCharacterField.Unit] === s.handles()[unit]) return at;
      return -1;
    };
    const pelvisX = characters[of(0) + UnitCharacterField.Bodies];
    expect(Math.abs(pelvisX - 200)).toBeLessThan(16);
    // A move the level lacks is a runtime error saying so.
    const errors = log.filter((e) => e.kind === "error");
    expect(errors.length).toBe(1);
    expect(errors[0].text).toContain("the level's move library has no move of that name");
    // Deterministic: the same run hashes the same, and a snapshot mid-move restores to it.
    const again = Simulation.create(core, doc);
    again.step(60);
    const snapshot = again.snapshot();
    again.step(40);
    again.restore(snapshot);
    again.step(110);
    expect(again.hash()).toBe(s.hash());
    s.destroy();
    again.destroy();
  });

  it("the duel sample: the attacker's strikes land, the guard raises its blade when the player comes near", async () => {
    const core = await loadCoreNode();
    const { document: duel } = loadLevel(readFileSync(join(root, "public", "levels", "duel.json"), "utf8"));
    expect(compileLevelScripts(duel!).diagnostics).toEqual([]);
    const s = Simulation.create(core, duel!);
    s.step(300);
    let log = s.takeScriptLog();
    expect(log.filter((e) => e.kind === "error")).toEqual([]);
    expect(log.some((e) => e.text === "a strike lands on the guard")).toBe(true);
    expect(log.some((e) => e.text === "the guard sees you")).toBe(false);
    // The player walks up to the guard (as walk mode puts it in the preview's world).
    s.createPlayer(274 + 100, 192, Math.PI);
    s.step(20);
    log = s.takeScriptLog();
    expect(log.filter((e) => e.text === "the guard sees you").length).toBe(1);
    const characters = s.unitCharacters();
    let guard = -1;
    for (let at = 0; at < characters.length; at += UNIT_CHARACTER_STRIDE) if (characters[at + UnitCharacterField.Unit] === s.handles()[1]) guard = at;
    expect(characters[guard + UnitCharacterField.Move]).toBe(duel!.moves.findIndex((m) => m.name === "block_high"));
    s.destroy();
  });

  it("the compiler checks the new handlers: the player has no orders, a hit takes two values", () => {
    const doc = level([unitAt(100, 100)]);
    const errors = (source: string) => compileLevelScripts({ ...doc, scripts: [{ name: "s", source }] }).diagnostics.map((d) => d.code);
    expect(errors("on player arrives {\n}\n")).toContain("S0104");
    expect(errors("on arrive unit 4 {\n}\n")).toContain("S0204");
    expect(errors("on hit (a, b, c) {\n}\n")).toContain("S0301");
    expect(errors('on start {\n  play(unit 0, "slash")\n}\n')).toContain("S0208");
    expect(errors("on hit (attacker, target) {\n  print(attacker, target)\n}\non unit fails (who) {\n  print(who)\n}\n")).toEqual([]);
  });
});
