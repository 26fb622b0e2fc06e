// Hash parity for documents: every sample level, run by Simulation in the wasm core,
// and the same core calls replayed natively (core-wasm/bench/run_scenario.c) give the
// same state hash; so does the scenario `wrightwood sim --scenario` writes.
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { ScenarioRecorder } from "../../server/src/scenario";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreWorld, MoverEventKind } from "../../web/src/core/world";
import { loadLevel } from "../../web/src/level/load";
import { packLevel } from "../../web/src/level/pack";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));
const runner = join(root, "core-wasm", "build", "run_scenario");
const levelsDir = join(root, "public", "levels");
const levels = readdirSync(levelsDir)
  .filter((f) => f.endsWith(".json") && f !== "index.json")
  .sort();
const TICKS = 600;

function native(file: string, extraTicks = 0): string {
  const args = extraTicks ? [file, "--ticks", String(extraTicks)] : [file];
  const r = spawnSync(runner, args, { encoding: "utf8" });
  if (r.status !== 0) throw new Error(`run_scenario ${args.join(" ")} failed (${r.status}): ${r.stderr}`);
  return r.stdout.trim();
}

/** Runs a sample level in wasm through the recorder; returns the wasm hash and the scenario file. */
async function record(name: string, ticks: number, seed: number): Promise<{ hash: string; file: string }> {
  const { document } = loadLevel(readFileSync(join(levelsDir, name), "utf8"));
  const recorder = new ScenarioRecorder(await loadCoreNode());
  const simulation = Simulation.create(recorder.core, document!, { seed });
  simulation.step(ticks);
  const hash = simulation.hash();
  const file = join(work, `${name}-${ticks}-${seed}.scenario`);
  writeFileSync(file, recorder.text()); // before destroy(), which would be recorded too
  simulation.destroy();
  return { hash, file };
}

let work: string;
beforeAll(() => {
  // The runner is built from the same sources as build/core.wasm (make wasm): rebuild both
  // if the C changed, or the hashes differ for that reason alone.
  const make = spawnSync("make", ["-s", "-C", join(root, "core-wasm"), "build/run_scenario"], { encoding: "utf8" });
  if (make.status !== 0 || !existsSync(runner)) throw new Error(`could not build core-wasm/build/run_scenario: ${make.stderr}`);
  work = mkdtempSync(join(tmpdir(), "ww-native-"));
});

describe("native scenario runner", () => {
  it("finds the sample levels", () => {
    expect(levels).toEqual(expect.arrayContaining(["courtyard.json", "doorway.json", "patrols.json", "two-rooms.json"]));
  });

  for (const name of levels) {
    it(`${name}: the native replay gives the wasm hash (seeds 0 and 5)`, async () => {
      for (const seed of [0, 5]) {
        const { hash, file } = await record(name, TICKS, seed);
        expect(hash).toMatch(/^[0-9a-f]{16}$/);
        expect(native(file)).toBe(`hash ${hash}`);
      }
    });
  }

  it("extra native ticks match extra wasm ticks", async () => {
    const short = await record("doorway.json", 300, 0);
    const long = await record("doorway.json", 420, 0);
    expect(native(short.file, 120)).toBe(`hash ${long.hash}`);
    expect(native(short.file)).not.toBe(`hash ${long.hash}`);
  });

  it("live edits (unit fields, orders, removal, formation, an edited level) replay natively to the wasm hash", async () => {
    const { document } = loadLevel(readFileSync(join(levelsDir, "doorway.json"), "utf8"));
    const doc = document!;
    const recorder = new ScenarioRecorder(await loadCoreNode());
    const simulation = Simulation.create(recorder.core, doc, { seed: 2 });
    simulation.step(120);
    const units = simulation.unitCount;
    expect(units).toBeGreaterThan(2);
    const first = doc.things[simulation.unitThings[0]];
    simulation.setUnitFields(0, { ...first, unit: { ...first.unit, maxSpeed: 60 } });
    simulation.giveOrder(1, { kind: "hold" });
    simulation.removeUnit(units - 1);
    const group = doc.groups?.[0];
    if (group) simulation.setGroupFormation({ ...group, formation: { shape: "line", spacing: 40 } });
    simulation.setLevel({ ...doc, sectors: doc.sectors.map((sector) => ({ ...sector, light: Math.min(255, sector.light + 1) })) });
    simulation.step(240);
    const file = join(work, "live-edits.scenario");
    writeFileSync(file, recorder.text());
    const hash = simulation.hash();
    simulation.destroy();
    const text = readFileSync(file, "utf8");
    for (const call of ["ww_unit_set_def", "ww_unit_hold", "ww_world_destroy_unit", "ww_world_set_level"]) expect(text).toContain(` ${call} `);
    expect(native(file)).toBe(`hash ${hash}`);
  });

  it("a walk-mode player among units (its input stream) replays natively to the wasm hash", async () => {
    const { document } = loadLevel(readFileSync(join(levelsDir, "doorway.json"), "utf8"));
    const doc = document!;
    const recorder = new ScenarioRecorder(await loadCoreNode());
    const level = recorder.core.loadLevel(packLevel(doc));
    const world = CoreWorld.create(recorder.core, level)!;
    const start = doc.things.find((t) => t.type === "player-start")!;
    // Every unit is ordered to where the player walks, so they meet it.
    for (const thing of doc.things.filter((t) => t.type === "unit")) world.moveTo(world.createUnit({ x: thing.x, y: thing.y }), start.x, start.y);
    const player = world.createPlayer({ x: start.x, y: start.y });
    expect(player).not.toBe(0);
    let blocked = false;
    // The input stream: a new intended move every 10 ticks, held in between (as the engine sends key changes).
    for (let tick = 0; tick < 600; tick += 10) {
      const yaw = tick * 0.05;
      expect(world.setPlayerInput(player, 200 * Math.cos(yaw), 200 * Math.sin(yaw), yaw)).toBe(true);
      world.step(10);
      blocked ||= world.playerState(player)!.blocked;
    }
    const end = world.playerState(player)!;
    expect(Math.hypot(end.x - start.x, end.y - start.y)).toBeGreaterThan(1); // it did walk
    expect(blocked).toBe(true); // and a unit stood in its way at least once
    const file = join(work, "player-walk.scenario");
    writeFileSync(file, recorder.text());
    const text = readFileSync(file, "utf8");
    for (const call of ["ww_world_create_player", "ww_player_set_input"]) expect(text).toContain(` ${call} `);
    expect(native(file)).toBe(`hash ${world.hash()}`);
    // A different stream gives a different hash: the replay compares the player too.
    const lines = text.split("\n");
    const input = lines.findIndex((l) => / ww_player_set_input /.test(l));
    lines[input] = lines[input].replace(/ (\S+) (\S+) (\S+)$/, " 10 0 0");
    writeFileSync(file, lines.join("\n"));
    expect(native(file)).not.toBe(`hash ${world.hash()}`);
    world.destroy();
    level.destroy();
  });

  it("sector movers driven by their events (a door that shuts and opens again) replay natively to the wasm hash", async () => {
    const { document } = loadLevel(readFileSync(join(levelsDir, "doorway.json"), "utf8"));
    const recorder = new ScenarioRecorder(await loadCoreNode());
    const simulation = Simulation.create(recorder.core, document!);
    // Sector 1 is the doorway (ceiling 96): it shuts on the units passing and opens again,
    // each move started on the tick the last one's REACHED event came, as a script would.
    simulation.moveSurface({ sector: 1, surface: "ceiling", height: 0, speed: 120 });
    let reversed = 0,
      reached = 0;
    for (let tick = 0; tick < 900; tick++) {
      simulation.step(1);
      for (const e of simulation.moverEvents()) {
        if (e.kind === MoverEventKind.Reversed) reversed++;
        if (e.kind !== MoverEventKind.Reached) continue;
        reached++;
        simulation.moveSurface({ sector: 1, surface: "ceiling", height: e.height === 0 ? 96 : 0, speed: 120 });
      }
    }
    expect(reached).toBeGreaterThan(2);
    expect(reversed).toBeGreaterThan(0); // it closed on a unit at least once
    const file = join(work, "movers.scenario");
    writeFileSync(file, recorder.text());
    expect(readFileSync(file, "utf8")).toContain(" ww_world_move_surface ");
    expect(native(file)).toBe(`hash ${simulation.hash()}`);
    simulation.destroy();
  });

  it("refuses a damaged scenario with the line and the reason", async () => {
    const { file } = await record("doorway.json", 10, 0);
    const lines = readFileSync(file, "utf8").split("\n");
    const unit = lines.findIndex((l) => /^call \d+ ww_world_create_unit /.test(l));
    lines[unit] = lines[unit].replace(/#[0-9a-f]+/, "#010203");
    const bad = join(work, "bad.scenario");
    writeFileSync(bad, lines.join("\n"));
    const r = spawnSync(runner, [bad], { encoding: "utf8" });
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(new RegExp(`line ${unit + 1}: argument 2 \\(UNITDEF\\) holds 3 bytes, \\d+ expected`));
    writeFileSync(bad, "hello\n");
    expect(spawnSync(runner, [bad], { encoding: "utf8" }).stderr).toMatch(/not a scenario/);
  });

  it("the CLI's --scenario file replays to the hash the CLI printed", () => {
    const bin = join(root, "server", "bin", "wrightwood.mjs");
    const file = join(work, "cli.scenario");
    const r = spawnSync(process.execPath, [bin, "sim", join(levelsDir, "patrols.json"), "--ticks", "600", "--seed", "3", "--hash", "--scenario", file], {
      encoding: "utf8",
      cwd: root,
    });
    expect(r.status).toBe(0);
    expect(native(file)).toBe(r.stdout.trim());
  });
});
