// A scenario: the exact sequence of core calls a Simulation made, as a text file the
// native runner (core-wasm/bench/run_scenario.c) replays against the same C API, so
// "same document and seed, same state hash natively and in wasm" is checked for real
// documents. The calls are not rebuilt from the document here: the recorder wraps the
// Core that Simulation.create and Simulation.step use and writes down what they call,
// so the construction logic exists once (web/src/sim/simulation.ts).
//
// Format (one record per line, numbers in JavaScript's shortest round-trip form,
// "-0" kept; a pointer argument is written as the f64 values it points at, "[a,b,..]"):
//   wrightwood-scenario 1
//   level HANDLE CELLS_PER_EDGE HEX_BLOB
//   call NAME RESULT ARG ARG ...
import type { Core, CoreExports, CoreLevel } from "../../web/src/core/core";

/** Exports replayed natively; for those with a pointer argument: its index and f64 count. */
const REPLAYED: Record<string, ((args: number[]) => [index: number, count: number]) | null> = {
  ww_world_create: null,
  ww_world_set_seed: null,
  ww_world_create_group: null,
  ww_world_create_unit: () => [1, 16],
  ww_unit_move_to: null,
  ww_unit_follow_waypoints: (a) => [2, 2 * a[3]],
  ww_unit_patrol: (a) => [2, 2 * a[3]],
  ww_unit_stop: null,
  ww_unit_hold: null,
  ww_group_add_unit: null,
  ww_group_move_to: null,
  ww_world_step: null,
  ww_world_destroy: null,
};

/** Exports that only read the state: passed through, not written down. */
const READ_ONLY = new Set([
  "ww_world_hash_lo", "ww_world_hash_hi", "ww_world_counters", "ww_world_get_states", "ww_world_get_collisions",
  "ww_world_unit_count", "ww_world_snapshot_size", "ww_world_snapshot", "ww_unit_get_path", "ww_unit_get_predictions",
  "ww_unit_get_info", "ww_level_destroy", "memory",
]);

/** The recorder met a core call the native runner does not replay. */
export class ScenarioError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "ScenarioError";
  }
}

function number(n: number): string {
  return Object.is(n, -0) ? "-0" : String(n);
}

export class ScenarioRecorder {
  private readonly lines: string[] = ["wrightwood-scenario 1"];
  /** Pass this Core to Simulation.create: every call it makes is written down. */
  readonly core: Core;

  constructor(real: Core) {
    const exports = real.raw();
    const lines = this.lines;
    // A plain object with the exports' names (the exports object itself is frozen, so a
    // Proxy over it may not answer with other functions).
    const target = exports as unknown as Record<string, unknown>;
    const raw: Record<string, unknown> = {};
    for (const name of Object.keys(target)) {
      const value = target[name];
      if (typeof value !== "function" || READ_ONLY.has(name)) {
        Object.defineProperty(raw, name, { get: () => target[name], enumerable: true });
      } else if (!(name in REPLAYED)) {
        raw[name] = () => {
          throw new ScenarioError(`Simulation called ${name}, which the scenario format does not replay (add it to server/src/scenario.ts and core-wasm/bench/run_scenario.c)`);
        };
      } else {
        raw[name] = (...args: number[]) => {
          const pointer = REPLAYED[name]?.(args);
          const shown = args.map((a, i) => {
            if (!pointer || i !== pointer[0]) return number(a);
            const view = new Float64Array(exports.memory.buffer, a, pointer[1]);
            return `[${Array.from(view, number).join(",")}]`;
          });
          const result = (value as (...a: number[]) => number)(...args);
          lines.push(`call ${name} ${number(result ?? 0)} ${shown.join(" ")}`);
          return result;
        };
      }
    }
    const rawProxy = raw as unknown as CoreExports;
    this.core = new Proxy(real, {
      get(target, name: string) {
        if (name === "raw") return () => rawProxy;
        if (name === "loadLevel") {
          return (blob: Uint8Array, options: { cellsPerEdge?: number } = {}): CoreLevel => {
            const level = target.loadLevel(blob, options);
            lines.push(`level ${level.handle} ${number(options.cellsPerEdge ?? 0)} ${Buffer.from(blob).toString("hex")}`);
            return level;
          };
        }
        const value = Reflect.get(target, name, target);
        return typeof value === "function" ? value.bind(target) : value;
      },
    });
  }

  /** The scenario so far. */
  text(): string {
    return this.lines.join("\n") + "\n";
  }
}
