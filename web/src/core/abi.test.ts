// The ABI generated from core-wasm/src/wasm_abi.def: the boundary it draws (raw
// exports only inside web/src/core/), the constants the document layer shares with
// the core, and definitions crossing as the core's structs.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { packLevel } from "../level/pack";
import { MAX_ORDER_POINTS, UNIT_DEFAULTS } from "../level/types";
import { MAX_MOVES, MOVE_NAME_MAX_BYTES } from "../level/validate-moves";
import { ABI, Limits, PlayerDefDefaults, UnitDefDefaults } from "./abi.generated";
import { loadCoreNode } from "./node";
import { CoreWorld } from "./world";

const root = fileURLToPath(new URL("../../..", import.meta.url));

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return name === "node_modules" || name === "dist" ? [] : sources(path);
    return /\.tsx?$/.test(name) ? [path] : [];
  });
}

/** Folders allowed to touch the raw exports: the wrapper, and the engine worker that will own the core. */
const ALLOWED = ["web/src/core/", "web/src/engine/"];

describe("the ABI boundary", () => {
  it("nothing outside web/src/core/ calls raw exports or imports the generated binding", () => {
    const offenders: string[] = [];
    for (const file of [...sources(join(root, "web", "src")), ...sources(join(root, "server", "src"))]) {
      const path = relative(root, file).split("\\").join("/");
      if (ALLOWED.some((dir) => path.startsWith(dir))) continue;
      readFileSync(file, "utf8")
        .split("\n")
        .forEach((line, i) => {
          if (/\.raw\(\)|\bRawExports\b|abi\.generated|\.ww_[a-z_]+\s*\(/.test(line)) offenders.push(`${path}:${i + 1}: ${line.trim()}`);
        });
    }
    expect(offenders).toEqual([]);
  });

  it("the table names every export core.wasm has, and only those", async () => {
    const core = await loadCoreNode();
    const names = Object.keys(core.raw())
      .filter((n) => n !== "memory")
      .sort();
    expect(names).toEqual(ABI.map((e) => e.name).sort());
  });

  it("the document's unit defaults and order limit are the core's", () => {
    const { hardRadius, softRadius, height, stepHeight, maxSpeed, acceleration, deceleration, turnRate, turnRadius, arriveDistance, priority } =
      UnitDefDefaults;
    expect(UNIT_DEFAULTS).toEqual({
      hardRadius,
      softRadius,
      height,
      stepHeight,
      maxSpeed,
      acceleration,
      deceleration,
      turnRate,
      turnRadius,
      arriveDistance,
      priority,
    });
    expect(MAX_ORDER_POINTS).toBe(Limits.maxOrderPoints);
    expect(MAX_MOVES).toBe(Limits.worldMoves);
    expect(MOVE_NAME_MAX_BYTES).toBe(Limits.moveNameMax);
  });
});

describe("definitions cross as the core's structs", () => {
  /** An open 512 x 512 room. */
  async function world() {
    const core = await loadCoreNode();
    const level = core.loadLevel(
      packLevel({
        format: "wrightwood-level",
        version: 1,
        name: "room",
        vertices: [
          { x: 0, y: 0 },
          { x: 512, y: 0 },
          { x: 512, y: 512 },
          { x: 0, y: 512 },
        ],
        edges: [],
        sectors: [{ polygons: [{ outer: [0, 1, 2, 3], holes: [] }], floor: 0, ceiling: 128, light: 160, floorMaterial: "#404040", ceilingMaterial: "#202020" }],
        things: [],
        scripts: [],
        moves: [],
      }),
    );
    return CoreWorld.create(core, level)!;
  }

  it("a unit made from only a position takes wwDefaultUnitDef()'s speed", async () => {
    const w = await world();
    const unit = w.createUnit({ x: 64, y: 64 });
    expect(unit).not.toBe(0);
    expect(w.moveTo(unit, 400, 64)).toBe(true);
    w.step(60); // one second: at most maxSpeed map units
    const states = new Float64Array(8);
    w.states(states, 1);
    expect(states[0] - 64).toBeGreaterThan(UnitDefDefaults.maxSpeed * 0.5);
    expect(states[0] - 64).toBeLessThanOrEqual(UnitDefDefaults.maxSpeed + 1e-9);
  });

  it("a field written by offset reaches the core: a slower unit covers less ground", async () => {
    const w = await world();
    const slow = w.createUnit({ x: 64, y: 64, maxSpeed: 40 });
    const fast = w.createUnit({ x: 64, y: 300 });
    w.moveTo(slow, 400, 64);
    w.moveTo(fast, 400, 300);
    w.step(60);
    const states = new Float64Array(16);
    w.states(states, 2);
    expect(states[0] - 64).toBeLessThanOrEqual(40 + 1e-9);
    expect(states[8] - 64).toBeGreaterThan(80);
  });

  it("the core refuses an invalid def (a negative radius) as it did positional numbers", async () => {
    const w = await world();
    expect(w.createUnit({ x: 64, y: 64, hardRadius: -1 })).toBe(0);
    expect(w.createGroup({ shape: 9 })).toBe(0);
    expect(w.createPlayer({ x: 64, y: 64, radius: 0 })).toBe(0);
  });

  it("the player made from a position takes wwDefaultPlayerDef(): its speed cap and its radius against a holding unit", async () => {
    const w = await world();
    const unit = w.createUnit({ x: 300, y: 64 });
    w.hold(unit);
    const player = w.createPlayer({ x: 64, y: 64, yaw: 0.25 });
    expect(player).not.toBe(0);
    expect(w.unitCount).toBe(1); // the player is not a unit to the API
    expect(w.setPlayerInput(player, 10_000, 0, 0.5)).toBe(true); // clamped to maxSpeed
    w.step(6);
    let state = w.playerState(player)!;
    expect(state.x - 64).toBeCloseTo((PlayerDefDefaults.maxSpeed * 6) / 60, 9);
    expect(state).toMatchObject({ y: 64, feet: 0, onGround: true, sector: 0, yaw: 0.5, blocked: false });
    w.step(120);
    state = w.playerState(player)!;
    expect(state.blocked).toBe(true);
    expect(300 - state.x).toBeCloseTo(PlayerDefDefaults.radius + UnitDefDefaults.hardRadius, 6);
    w.destroyPlayer(player);
    expect(w.playerState(player)).toBeUndefined();
  });
});

describe("the unit character record", () => {
  it("holds a pose and a shape of the words the views read for every part", async () => {
    const { UNIT_CHARACTER_BODY_WORDS, UNIT_CHARACTER_SHAPE_WORDS, UNIT_CHARACTER_STRIDE, UnitCharacterField } = await import("./world");
    const { CharacterPart } = await import("./moves");
    const parts = CharacterPart.Count;
    expect(UnitCharacterField.Shapes - UnitCharacterField.Bodies).toBe(UNIT_CHARACTER_BODY_WORDS * parts);
    expect(UNIT_CHARACTER_STRIDE - UnitCharacterField.Shapes).toBe(UNIT_CHARACTER_SHAPE_WORDS * parts);
  });
});
