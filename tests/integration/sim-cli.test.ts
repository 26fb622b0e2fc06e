// `wrightwood sim` as a user runs it: the built bin, the sample levels, the real wasm core.
import { spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import { loadLevel } from "../../web/src/level/load";
import { Simulation } from "../../web/src/sim/simulation";

const root = fileURLToPath(new URL("../..", import.meta.url));
const bin = join(root, "server", "bin", "wrightwood.mjs");
const level = (name: string) => join(root, "public", "levels", name);

function cli(args: string[]) {
  const result = spawnSync(process.execPath, [bin, ...args], { encoding: "utf8", cwd: root });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

async function hashInProcess(file: string, ticks: number, seed = 0): Promise<string> {
  const { document } = loadLevel(readFileSync(file, "utf8"));
  const simulation = Simulation.create(await loadCoreNode(), document!, { seed });
  simulation.step(ticks);
  const hash = simulation.hash();
  simulation.destroy();
  return hash;
}

let work: string;
beforeAll(() => {
  if (!existsSync(join(root, "server", "dist", "cli.mjs"))) throw new Error('the CLI is not built: run "npm run build"');
  work = mkdtempSync(join(tmpdir(), "ww-sim-"));
});

describe("wrightwood sim", () => {
  for (const file of ["doorway.json", "patrols.json"]) {
    it(`${file}: the same hash on two runs, equal to Simulation in-process`, async () => {
      const a = cli(["sim", level(file), "--ticks", "600", "--hash"]);
      const b = cli(["sim", level(file), "--ticks", "600", "--hash"]);
      expect(a.code, a.stderr).toBe(0);
      expect(a.stdout).toMatch(/^hash [0-9a-f]{16}\n$/);
      expect(b.stdout).toBe(a.stdout);
      expect(a.stdout).toBe(`hash ${await hashInProcess(level(file), 600)}\n`);
    });
  }

  it("more ticks change the hash; so does the seed (the core's random source is state), the same seed never", async () => {
    const at600 = cli(["sim", level("patrols.json"), "--hash"]).stdout;
    expect(cli(["sim", level("patrols.json"), "--ticks", "601", "--hash"]).stdout).not.toBe(at600);
    const seeded = cli(["sim", level("patrols.json"), "--ticks", "600", "--seed", "99", "--hash"]).stdout;
    expect(seeded).not.toBe(at600);
    expect(cli(["sim", level("patrols.json"), "--ticks", "600", "--seed", "99", "--hash"]).stdout).toBe(seeded);
    expect(seeded).toBe(`hash ${await hashInProcess(level("patrols.json"), 600, 99)}\n`);
  });

  it("prints a summary, deterministic stats every 60 ticks, and the hash", () => {
    const r = cli(["sim", level("doorway.json"), "--ticks", "130", "--stats"]);
    expect(r.code).toBe(0);
    const lines = r.stdout.trimEnd().split("\n");
    expect(lines[0]).toMatch(/doorway\.json: 11 units, 2 groups, 130 ticks, seed 0$/);
    expect(lines.slice(1, 4).map((l) => l.split(" ")[1])).toEqual(["60", "120", "130"]);
    for (const line of lines.slice(1, 4)) expect(line).toMatch(/^tick \d+ moving \d+ reached \d+ holding \d+ failed \d+ collisions \d+ blocked \d+$/);
    expect(lines[4]).toMatch(/^hash [0-9a-f]{16}$/);
    expect(cli(["sim", level("doorway.json"), "--ticks", "130", "--stats"]).stdout).toBe(r.stdout);
  });

  it("runs every sample level for 600 ticks, units or not", () => {
    for (const file of JSON.parse(readFileSync(level("index.json"), "utf8")) as { file: string }[]) {
      const r = cli(["sim", level(file.file)]);
      expect(r.code, `${file.file}: ${r.stderr}`).toBe(0);
      expect(r.stdout).toMatch(/\nhash [0-9a-f]{16}\n$/);
    }
  });

  it("exits 1 naming the JSON path of a bad unit field", () => {
    const doc = JSON.parse(readFileSync(level("patrols.json"), "utf8"));
    doc.things[1].unit.group = "missing";
    doc.things[6].unit.hardRadius = -3;
    const file = join(work, "bad-units.json");
    writeFileSync(file, JSON.stringify(doc));
    const r = cli(["sim", file, "--ticks", "10"]);
    expect(r.code).toBe(1);
    expect(r.stdout).toBe("");
    expect(r.stderr).toContain("$.things[1].unit.group");
    expect(r.stderr).toContain("$.things[6].unit.hardRadius");
    expect(r.stderr).toContain('see "wrightwood check"');
  });

  it("exits 2 with the usage for bad arguments", () => {
    for (const args of [
      ["sim"],
      ["sim", level("doorway.json"), "--ticks", "ten"],
      ["sim", level("doorway.json"), "--ticks"],
      ["sim", level("doorway.json"), "--seed", "-1"],
      ["sim", level("doorway.json"), "--fast"],
    ]) {
      const r = cli(args);
      expect(r.code, args.join(" ")).toBe(2);
      expect(r.stderr).toContain("wrightwood sim LEVEL.json");
    }
  });
});
