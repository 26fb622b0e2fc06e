// `wrightwood move` as a user runs it (the built bin, the duel sample, the wasm core),
// and the same move re-simulated natively (core-wasm/bench/run_move.c) to the same hash.
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { loadLevel } from "../../web/src/level/load";
import { packMove } from "../../web/src/level/packMove";

const root = fileURLToPath(new URL("../..", import.meta.url));
const bin = join(root, "server", "bin", "wrightwood.mjs");
const duel = join(root, "public", "levels", "duel.json");
const runner = join(root, "core-wasm", "build", "run_move");

function cli(args: string[]) {
  const result = spawnSync(process.execPath, [bin, ...args], { encoding: "utf8", cwd: root });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

let work: string;
beforeAll(() => {
  if (!existsSync(join(root, "server", "dist", "cli.mjs"))) throw new Error('the CLI is not built: run "npm run build"');
  const make = spawnSync("make", ["-s", "-C", join(root, "core-wasm"), "build/run_move"], { encoding: "utf8" });
  if (make.status !== 0 || !existsSync(runner)) throw new Error(`could not build core-wasm/build/run_move: ${make.stderr}`);
  work = mkdtempSync(join(tmpdir(), "ww-move-"));
});

describe("wrightwood move", () => {
  const { document } = loadLevel(readFileSync(duel, "utf8"));
  for (const move of document!.moves) {
    it(`${move.name}: the CLI in wasm and the native core print the same hash, with and without an opponent`, () => {
      const words = join(work, `${move.name}.bin`);
      writeFileSync(words, packMove(move));
      const ticks = String(Math.round(move.duration * 60));
      for (const opponent of ["0", "1.3"]) {
        const wasm = cli(["move", duel, move.name, "--hash", "--opponent", opponent]);
        expect(wasm.code, wasm.stderr).toBe(0);
        expect(wasm.stdout).toMatch(/^hash [0-9a-f]{16}\n$/);
        const native = spawnSync(runner, [words, ticks, opponent], { encoding: "utf8" });
        expect(native.status, native.stderr).toBe(0);
        expect(native.stdout).toBe(wasm.stdout);
      }
    });
  }

  it("--trace prints the tip every tick and the slash's hits on the opponent", () => {
    const r = cli(["move", duel, "slash_lr", "--trace", "--opponent", "1.3"]);
    expect(r.code, r.stderr).toBe(0);
    const lines = r.stdout.trim().split("\n");
    expect(lines[0]).toMatch(/move "slash_lr", 90 ticks, [1-9]\d* hits?/);
    const tips = lines.filter((l) => /^\d+\ttip /.test(l));
    expect(tips.length).toBe(91);
    const speeds = tips.map((l) => Number(l.split("speed ")[1]));
    expect(Math.max(...speeds)).toBeGreaterThan(2);
    expect(lines.some((l) => /^\d+\thit character 1's [A-Za-z]+ at .* m\/s, impulse [0-9.]+ N s$/.test(l))).toBe(true);
    expect(lines.at(-1)).toMatch(/^hash [0-9a-f]{16}$/);
  });

  it("names the level's moves when asked for one it lacks, exit 1; bad options exit 2", () => {
    const missing = cli(["move", duel, "lunge"]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toContain('no move named "lunge"; the level\'s moves: "slash_lr", "thrust", "block_high"');
    expect(cli(["move", duel, "slash_lr", "--opponent", "far"]).code).toBe(2);
    expect(cli(["move", duel]).code).toBe(2);
  });
});
