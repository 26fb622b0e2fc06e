// `wrightwood export` from the command line, and the core's node builder refusing
// bad input through its ABI with a message (never a trap).

import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { loadCoreNode } from "../../web/src/core/node";
import { buildNodes, NodeBuildError } from "../../web/src/core/nodes";
import { importMap, listMaps } from "../../web/src/import/index";

const root = new URL("../..", import.meta.url).pathname;
const bin = join(root, "server", "bin", "wrightwood.mjs");
const work = mkdtempSync(join(tmpdir(), "ww-doom-cli-"));
afterAll(() => rmSync(work, { recursive: true, force: true }));

function cli(...args: string[]) {
  return spawnSync(process.execPath, [bin, ...args], { encoding: "utf8", cwd: root });
}

const sample = join(root, "public", "levels", "two-rooms.json");

describe("wrightwood export", () => {
  it("writes a Doom-format WAD and a UDMF one", () => {
    const doom = join(work, "two-rooms.wad");
    const result = cli("export", sample, "-o", doom, "--map", "MAP03");
    expect(result.status, result.stderr).toBe(0);
    expect(result.stderr).toMatch(/MAP03 \(doom\): 2 sectors, \d+ linedefs, .* nodes/);
    const wad = new Uint8Array(readFileSync(doom));
    expect(listMaps(wad).map((m) => [m.name, m.format])).toEqual([["MAP03", "doom"]]);
    const udmf = join(work, "two-rooms-udmf.wad");
    expect(cli("export", sample, "-o", udmf, "--format", "udmf").status).toBe(0);
    const back = importMap(new Uint8Array(readFileSync(udmf)), "MAP01").document;
    expect(back.sectors.length).toBe(2);
  });

  it("says what is wrong, and exits non-zero", () => {
    expect(cli("export", sample).status).toBe(2); // no -o
    const badFormat = cli("export", sample, "-o", join(work, "x.wad"), "--format", "hexen");
    expect(badFormat.status).toBe(2);
    expect(badFormat.stderr).toContain('--format is doom or udmf, not "hexen"');
    const missing = cli("export", join(work, "nope.json"), "-o", join(work, "x.wad"));
    expect(missing.status).toBe(1);
    expect(missing.stderr).toContain("nope.json: cannot read");

    const doc = JSON.parse(readFileSync(sample, "utf8"));
    for (const v of doc.vertices) v.x += 40000; // still a valid level, but beyond int16
    for (const t of doc.things) t.x += 40000;
    const far = join(work, "far.json");
    writeFileSync(far, JSON.stringify(doc));
    const tooFar = cli("export", far, "-o", join(work, "far.wad"));
    expect(tooFar.status).toBe(1);
    expect(tooFar.stderr).toContain("$.vertices[1].x: x 40512 is outside the Doom format's -32768..32767");
    expect(tooFar.stderr).toContain("$.things[0].x");
    expect(tooFar.stderr).toContain("--format udmf");
    expect(cli("export", far, "-o", join(work, "far.wad"), "--format", "udmf").status).toBe(0);
  });
});

describe("the core's node builder on bad input", () => {
  it("refuses with a message that names the element", async () => {
    const core = await loadCoreNode();
    const square = [
      { x: 0, y: 0 },
      { x: 64, y: 0 },
      { x: 64, y: 64 },
      { x: 0, y: 64 },
    ];
    const ring = [0, 1, 2, 3].map((i) => ({ v1: (i + 1) % 4, v2: i, frontSector: 0, backSector: -1 }));
    const built = buildNodes(core, { vertices: square, lines: ring, sectorCount: 1 });
    expect(built.subsectorCount).toBe(1);
    expect(built.nodeCount).toBe(0);
    const attempt = (input: Parameters<typeof buildNodes>[1]) => {
      try {
        buildNodes(core, input);
      } catch (error) {
        return error as NodeBuildError;
      }
      throw new Error("the builder accepted bad input");
    };
    expect(attempt({ vertices: square, lines: [...ring, { v1: 0, v2: 9, frontSector: 0, backSector: -1 }], sectorCount: 1 }).message).toBe(
      "linedef 4 refers to a vertex that does not exist",
    );
    expect(attempt({ vertices: square, lines: ring, sectorCount: 0 }).message).toContain("sector that does not exist");
    expect(attempt({ vertices: [...square, { x: 99999, y: 0 }], lines: ring, sectorCount: 1 }).message).toContain("vertex 4 is outside");
    expect(attempt({ vertices: square, lines: [], sectorCount: 1 })).toBeInstanceOf(NodeBuildError);
    // The core is still fine afterwards.
    expect(buildNodes(core, { vertices: square, lines: ring, sectorCount: 1 }).segCount).toBe(4);
  });
});
