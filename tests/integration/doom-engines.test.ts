// Real Doom engines play what Wrightwood exports. A level drawn in the editor and
// three Freedoom maps (imported into documents first) go out through
// `wrightwood export`; a demo this test writes (a few seconds of walking forward)
// is timed to its end by dsda-doom and by Chocolate Doom, neither of which we wrote.
// zdbsp, run on the same WAD, gives node and subsector counts to compare with the core's.

import { spawn, spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { writeDemo } from "../../web/src/doom/index";
import { importMap, listMaps } from "../../web/src/import/index";

const root = new URL("../..", import.meta.url).pathname;
const bin = join(root, "server", "bin", "wrightwood.mjs");
const IWAD = "/usr/share/games/doom/freedoom2.wad";
const DSDA = "/usr/games/dsda-doom";
const CHOCOLATE = "/usr/games/chocolate-doom";
const TICS = 105; // 3 seconds at 35 tics per second

const work = mkdtempSync(join(tmpdir(), "ww-doom-engines-"));
afterAll(() => rmSync(work, { recursive: true, force: true }));

interface Exported {
  name: string;
  map: string;
  wad: string;
  demo: string;
  stderr: string;
}

function exportLevel(name: string, levelJson: string, map: string): Exported {
  const level = join(work, `${name}.json`);
  const wad = join(work, `${name}.wad`);
  writeFileSync(level, levelJson);
  const result = spawnSync(process.execPath, [bin, "export", level, "-o", wad, "--map", map], { encoding: "utf8", cwd: root });
  expect(result.status, result.stderr).toBe(0);
  // The demo's file name must not be a lump name of the map (Chocolate Doom adds it as a lump).
  const demo = join(work, `walk-${name}.lmp`);
  writeFileSync(demo, writeDemo({ map, tics: TICS }));
  return { name, map, wad, demo, stderr: result.stderr };
}

/** Lump sizes of a WAD's directory, by name (the first of each name). */
function lumpSizes(path: string): Map<string, number> {
  const bytes = readFileSync(path);
  const count = bytes.readInt32LE(4),
    directory = bytes.readInt32LE(8);
  const sizes = new Map<string, number>();
  for (let i = 0; i < count; i++) {
    const entry = directory + 16 * i;
    const name = bytes.toString("latin1", entry + 8, entry + 16).replace(/\0.*$/, "");
    if (!sizes.has(name)) sizes.set(name, bytes.readInt32LE(entry + 4));
  }
  return sizes;
}

/** Runs a command, stopping it (and its children) when `stopAt` matches its output or after `timeoutMs`. */
function run(command: string, args: string[], env: NodeJS.ProcessEnv, stopAt: RegExp | undefined, timeoutMs: number) {
  return new Promise<{ output: string; code: number | null; timedOut: boolean }>((resolve) => {
    const child = spawn(command, args, { cwd: work, env: { ...process.env, ...env }, detached: true, stdio: ["ignore", "pipe", "pipe"] });
    let output = "";
    let timedOut = false;
    const stop = () => {
      try {
        process.kill(-child.pid!, "SIGKILL");
      } catch {
        // already gone
      }
    };
    const timer = setTimeout(() => {
      timedOut = true;
      stop();
    }, timeoutMs);
    const onData = (chunk: Buffer) => {
      output += chunk.toString("latin1");
      if (stopAt && stopAt.test(output)) stop();
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.on("close", (code) => {
      clearTimeout(timer);
      resolve({ output, code, timedOut });
    });
  });
}

const engines = [DSDA, CHOCOLATE, "/usr/bin/zdbsp", "/usr/bin/xvfb-run"];
const missing = engines.filter((path) => !existsSync(path));

describe("exported WADs in real Doom engines", () => {
  it("has the engines installed (setup installs prboom-plus, chocolate-doom, zdbsp, xvfb)", () => {
    expect(missing).toEqual([]);
    expect(existsSync(IWAD)).toBe(true);
  });

  const levels: Exported[] = [];
  it("exports a drawn level and three Freedoom maps through the CLI", () => {
    levels.push(exportLevel("courtyard", readFileSync(join(root, "public", "levels", "courtyard.json"), "utf8"), "MAP01"));
    expect(levels[0].stderr).toContain("not exported:");
    const iwad = new Uint8Array(readFileSync(IWAD));
    expect(listMaps(iwad).length).toBeGreaterThanOrEqual(32);
    for (const map of ["MAP01", "MAP07", "MAP12"]) {
      const { document } = importMap(iwad, map);
      levels.push(exportLevel(`freedoom2-${map}`, JSON.stringify(document), map));
    }
  });

  it("dsda-doom times each demo to its last tic", { timeout: 60_000 }, async () => {
    for (const level of levels) {
      const args = ["-iwad", IWAD, "-file", level.wad, "-nosound", "-nomusic", "-nodraw", "-timedemo", level.demo];
      const result = await run(DSDA, args, { SDL_VIDEODRIVER: "dummy", HOME: work }, undefined, 30_000);
      expect(result.timedOut, `${level.name}: dsda-doom hung:\n${result.output}`).toBe(false);
      expect(result.output, level.name).toMatch(new RegExp(`Timed ${TICS} gametics`));
      expect(result.output, level.name).not.toMatch(/error|warning|not found/i);
      expect(result.code, `${level.name}:\n${result.output}`).toBe(0);
    }
  });

  it("Chocolate Doom (vanilla limits and behaviour) times each demo to its last tic", { timeout: 90_000 }, async () => {
    for (const level of levels) {
      const args = ["-a", CHOCOLATE, "-iwad", IWAD, "-file", level.wad, "-nosound", "-nomusic", "-timedemo", level.demo];
      // Chocolate Doom reports the timing through its error path and then waits: stop it after the line.
      const result = await run("/usr/bin/xvfb-run", args, { HOME: work }, /timed \d+ gametics/, 30_000);
      expect(result.output, level.name).toMatch(new RegExp(`timed ${TICS} gametics`));
      const beforeTiming = result.output.slice(0, result.output.search(/timed \d+ gametics/));
      expect(beforeTiming, level.name).not.toMatch(/error|not found|unknown/i);
    }
  });

  it("zdbsp builds trees of a similar size from the same maps", { timeout: 60_000 }, () => {
    const ratios: string[] = [];
    for (const level of levels) {
      const ours = lumpSizes(level.wad);
      const rebuilt = join(work, `${level.name}-zdbsp.wad`);
      const result = spawnSync("/usr/bin/zdbsp", ["-t", "-o", rebuilt, level.wad], { encoding: "utf8" });
      expect(result.status, result.stderr).toBe(0);
      const theirs = lumpSizes(rebuilt);
      const count = (sizes: Map<string, number>, lump: string, record: number) => (sizes.get(lump) ?? 0) / record;
      const nodes = [count(ours, "NODES", 28), count(theirs, "NODES", 28)];
      const subsectors = [count(ours, "SSECTORS", 4), count(theirs, "SSECTORS", 4)];
      expect(subsectors[0]).toBe(nodes[0] + 1);
      // Sanity only: a different heuristic, a similar tree.
      for (const [a, b] of [nodes, subsectors]) {
        expect(a / b).toBeGreaterThan(0.5);
        expect(a / b).toBeLessThan(2);
      }
      ratios.push(`${level.name}: nodes ${nodes[0]} vs zdbsp ${nodes[1]} (${(nodes[0] / nodes[1]).toFixed(3)}×)`);
    }
    console.log(ratios.join("\n"));
  });
});
