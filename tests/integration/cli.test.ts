// The wrightwood CLI as a user runs it: the built bin, real WADs, real wasm core.
import { spawnSync } from "node:child_process";
import { createHash } from "node:crypto";
import { closeSync, existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, readdirSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import type { LevelDocument } from "../../web/src/level/types";

const root = fileURLToPath(new URL("../..", import.meta.url));
const bin = join(root, "server", "bin", "wrightwood.mjs");
const FREEDOOM1 = "/usr/share/games/doom/freedoom1.wad";

function cli(args: string[], input?: string) {
  const result = spawnSync(process.execPath, [bin, ...args], { input, encoding: "utf8", cwd: root, maxBuffer: 1 << 28 });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

/** An independent point-in-sector test: even-odd over every loop of the sector. */
function insideSector(doc: LevelDocument, sector: number, x: number, y: number): boolean {
  let inside = false;
  for (const polygon of doc.sectors[sector].polygons) {
    for (const loop of [polygon.outer, ...polygon.holes]) {
      for (let i = 0, j = loop.length - 1; i < loop.length; j = i++) {
        const a = doc.vertices[loop[i]],
          b = doc.vertices[loop[j]];
        if (a.y > y !== b.y > y && x < ((b.x - a.x) * (y - a.y)) / (b.y - a.y) + a.x) inside = !inside;
      }
    }
  }
  return inside;
}

function distanceToSegment(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax,
    dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2));
  return Math.hypot(x - (ax + t * dx), y - (ay + t * dy));
}

let work: string;
beforeAll(() => {
  if (!existsSync(join(root, "server", "dist", "cli.mjs"))) throw new Error('the CLI is not built: run "npm run build"');
  work = mkdtempSync(join(tmpdir(), "ww-cli-"));
});

describe("wrightwood check", () => {
  it("passes every sample level", () => {
    const levels = readdirSync(join(root, "public", "levels")).filter((f) => f.endsWith(".json") && f !== "index.json");
    expect(levels.length).toBeGreaterThanOrEqual(2);
    for (const file of levels) {
      const r = cli(["check", join(root, "public", "levels", file)]);
      expect(r.stdout, file).toContain("0 errors");
      expect(r.code, file).toBe(0);
    }
  });

  it("exits 1 and names the JSON path of a dangling vertex index", () => {
    const doc = JSON.parse(readFileSync(join(root, "public", "levels", "two-rooms.json"), "utf8"));
    doc.sectors[0].polygons[0].outer[1] = 9999;
    const file = join(work, "broken.json");
    writeFileSync(file, JSON.stringify(doc));
    const r = cli(["check", file]);
    expect(r.code).toBe(1);
    expect(r.stdout).toContain("$.sectors[0].polygons[0].outer[1]");
    expect(r.stdout).toMatch(/error/);
  });

  it("reports a JSON syntax error with line and column", () => {
    const file = join(work, "syntax.json");
    writeFileSync(file, '{\n  "format": "wrightwood-level",\n  "version": 1,,\n}');
    const r = cli(["check", file]);
    expect(r.code).toBe(1);
    expect(r.stdout).toMatch(/line 3/);
  });
});

describe("wrightwood import", () => {
  it("asks which map when the WAD has many, listing them", () => {
    const r = cli(["import", FREEDOOM1]);
    expect(r.code).toBe(1);
    expect(r.stderr).toContain("E1M1");
    expect(r.stderr).toContain("--map");
  });

  it("imports one map to a file that checks clean", () => {
    const out = join(work, "e1m1.json");
    const r = cli(["import", FREEDOOM1, "--map", "e1m1", "-o", out]);
    expect(r.code, r.stderr).toBe(0);
    const doc = JSON.parse(readFileSync(out, "utf8")) as LevelDocument;
    expect(doc.format).toBe("wrightwood-level");
    expect(doc.sectors.length).toBeGreaterThan(10);
    expect(cli(["check", out]).code).toBe(0);
    // It names the WAD it came from, as a viewer finds its textures (docs/level-format.md "Resources").
    const iwad = readFileSync(FREEDOOM1);
    expect(doc.source).toBe("freedoom1.wad E1M1");
    expect(doc.resources).toEqual([{ name: "freedoom1.wad", size: iwad.length, sha256: createHash("sha256").update(iwad).digest("hex") }]);
  });

  it("names a PWAD's IWAD under it: Freedoom's for the map's name, or the one given with --iwad", () => {
    const pwad = join(work, "mine.wad");
    expect(cli(["export", join(root, "public", "levels", "two-rooms.json"), "-o", pwad, "--map", "MAP03"]).code).toBe(0);
    const sha = (path: string) => createHash("sha256").update(readFileSync(path)).digest("hex");
    const imported = (extra: string[]) => {
      const r = cli(["import", pwad, ...extra]);
      expect(r.code, r.stderr).toBe(0);
      return JSON.parse(r.stdout) as LevelDocument;
    };
    const mine = { name: "mine.wad", size: readFileSync(pwad).length, sha256: sha(pwad) };
    const FREEDOOM2 = "/usr/share/games/doom/freedoom2.wad";
    expect(imported([]).resources).toEqual([{ name: "freedoom2.wad", size: readFileSync(FREEDOOM2).length, sha256: sha(FREEDOOM2) }, mine]);
    expect(imported(["--iwad", FREEDOOM1]).resources).toEqual([{ name: "freedoom1.wad", size: readFileSync(FREEDOOM1).length, sha256: sha(FREEDOOM1) }, mine]);
    const notIwad = cli(["import", pwad, "--iwad", pwad]);
    expect(notIwad.code).toBe(1);
    expect(notIwad.stderr).toMatch(/mine\.wad is not an IWAD/);
  });

  it("imports every map with --all into a directory", () => {
    const dir = join(work, "all");
    const r = cli(["import", FREEDOOM1, "--all", "-o", dir]);
    expect(r.code, r.stderr).toBe(0);
    expect(readdirSync(dir).filter((f) => f.endsWith(".json")).length).toBe(36);
  });

  it("refuses a truncated WAD with the byte offset, exit 1", () => {
    const file = join(work, "truncated.wad");
    writeFileSync(file, readFileSync(FREEDOOM1).subarray(0, 5000));
    const r = cli(["import", file, "--all", "-o", join(work, "none")]);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/offset|byte/i);
  });

  it("refuses unknown options with usage, exit 2", () => {
    const r = cli(["import", FREEDOOM1, "--bogus"]);
    expect(r.code).toBe(2);
    expect(r.stderr).toContain("usage");
  });
});

describe("wrightwood locate", () => {
  it("agrees with an independent brute-force test on random points away from edges", () => {
    const file = join(work, "e1m1-locate.json");
    expect(cli(["import", FREEDOOM1, "--map", "E1M1", "-o", file]).code).toBe(0);
    const doc = JSON.parse(readFileSync(file, "utf8")) as LevelDocument;
    const xs = doc.vertices.map((v) => v.x),
      ys = doc.vertices.map((v) => v.y);
    const [minX, maxX, minY, maxY] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const segments: number[][] = [];
    for (const s of doc.sectors)
      for (const p of s.polygons)
        for (const loop of [p.outer, ...p.holes])
          for (let i = 0; i < loop.length; i++) {
            const a = doc.vertices[loop[i]],
              b = doc.vertices[loop[(i + 1) % loop.length]];
            segments.push([a.x, a.y, b.x, b.y]);
          }
    let seed = 7;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const points: [number, number][] = [];
    while (points.length < 1500) {
      const x = minX + random() * (maxX - minX),
        y = minY + random() * (maxY - minY);
      if (segments.every((s) => distanceToSegment(x, y, s[0], s[1], s[2], s[3]) > 0.5)) points.push([x, y]);
    }
    const r = cli(["locate", file], points.map(([x, y]) => `${x} ${y}`).join("\n") + "\n");
    expect(r.code, r.stderr).toBe(0);
    const answers = r.stdout.trim().split("\n").map(Number);
    expect(answers.length).toBe(points.length);
    let inside = 0;
    points.forEach(([x, y], i) => {
      const containing = doc.sectors.map((_, s) => s).filter((s) => insideSector(doc, s, x, y));
      if (containing.length === 0) expect(answers[i], `point ${x} ${y}`).toBe(-1);
      else {
        inside++;
        expect(containing, `point ${x} ${y}`).toContain(answers[i]);
      }
    });
    expect(inside).toBeGreaterThan(100);
  });

  it("stops at a bad input line, naming it, exit 1", () => {
    const r = cli(["locate", join(root, "public", "levels", "two-rooms.json")], "1 2\nhello world\n");
    expect(r.code).toBe(1);
    expect(r.stderr).toContain("line 2");
  });
});

describe("errors a user can make", () => {
  const twoRooms = join(root, "public", "levels", "two-rooms.json");
  const doorway = join(root, "public", "levels", "doorway.json");
  /** One line on stderr naming the file and the reason, no stack trace, exit 1. */
  const expectOneLine = (r: ReturnType<typeof cli>, file: string, reason: RegExp) => {
    expect(r.code, r.stderr).toBe(1);
    const lines = r.stderr.split("\n").filter((line) => line !== "" && !line.includes(": warning: "));
    expect(lines, r.stderr).toHaveLength(1);
    expect(lines[0]).toContain(file);
    expect(lines[0]).toMatch(reason);
    expect(r.stderr).not.toMatch(/\n\s+at |node:internal|Error:/);
  };

  it("names an output file that cannot be written", () => {
    expectOneLine(cli(["import", FREEDOOM1, "--map", "E1M1", "-o", "/proc/x.json"]), "/proc/x.json", /cannot write: no such file or directory/);
    expectOneLine(
      cli(["import", FREEDOOM1, "--map", "E1M1", "-o", "/nonexistent/dir/x.json"]),
      "/nonexistent/dir/x.json",
      /cannot write: no such file or directory/,
    );
    const file = join(work, "plain-file");
    writeFileSync(file, "x");
    expectOneLine(cli(["import", FREEDOOM1, "--map", "E1M1", "-o", join(file, "x.json")]), join(file, "x.json"), /not a directory/);
  });

  it("writes one map into a directory named by -o", () => {
    const dir = join(work, "one-map");
    mkdirSync(dir);
    const r = cli(["import", FREEDOOM1, "--map", "E1M2", "-o", dir]);
    expect(r.code, r.stderr).toBe(0);
    expect(JSON.parse(readFileSync(join(dir, "freedoom1-E1M2.json"), "utf8")).format).toBe("wrightwood-level");
  });

  it("names an output directory that cannot be made", () => {
    expectOneLine(cli(["import", FREEDOOM1, "--all", "-o", "/proc/ww-maps"]), "/proc/ww-maps", /cannot make the directory/);
    const file = join(work, "not-a-dir");
    writeFileSync(file, "x");
    expectOneLine(cli(["import", FREEDOOM1, "--all", "-o", file]), file, /not a directory/);
  });

  it("names a scenario file that cannot be written, before simulating", () => {
    const r = cli(["sim", doorway, "--ticks", "1", "--scenario", "/proc/nope"]);
    expectOneLine(r, "/proc/nope", /cannot write: no such file or directory/);
    expect(r.stdout).toBe("");
    expectOneLine(cli(["sim", doorway, "--ticks", "1", "--scenario", work]), work, /is a directory/);
  });

  it("names an input that cannot be read or is not UTF-8", () => {
    expectOneLine(cli(["check", join(work, "missing.json")]), "missing.json", /cannot read: no such file or directory/);
    expectOneLine(cli(["check", work]), work, /is a directory/);
    expectOneLine(cli(["import", "/proc/self/mem"]), "/proc/self/mem", /cannot read: input\/output error/);
    expectOneLine(cli(["locate", join(work, "missing.json")], "1 2\n"), "missing.json", /no such file/);
    const latin1 = join(work, "latin1.json");
    writeFileSync(latin1, Buffer.concat([Buffer.from(readFileSync(twoRooms, "utf8").replace('"name":', '"name": "caf\u00e9", "x":')), Buffer.from([0xe9])]));
    expectOneLine(cli(["check", latin1]), latin1, /not valid UTF-8/);
  });

  it("says when stdin cannot be read", () => {
    const directory = openSync(work, "r");
    try {
      const result = spawnSync(process.execPath, [bin, "locate", twoRooms], { stdio: [directory, "pipe", "pipe"], encoding: "utf8" });
      expectOneLine({ code: result.status, stdout: result.stdout, stderr: result.stderr }, "stdin", /cannot read: is a directory/);
    } finally {
      closeSync(directory);
    }
  });

  it("accepts a level with a UTF-8 byte-order mark", () => {
    const file = join(work, "bom.json");
    writeFileSync(file, Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), readFileSync(twoRooms)]));
    const r = cli(["check", file]);
    expect(r.code, r.stdout + r.stderr).toBe(0);
    expect(r.stdout).toContain("0 errors");
  });

  it("ends quietly when its output pipe closes early", () => {
    const result = spawnSync("sh", ["-c", `"${process.execPath}" "${bin}" import "${FREEDOOM1}" --map E1M1 2>/dev/null | head -c 10`], { encoding: "utf8" });
    expect(result.stdout).toBe('{"format":');
    expect(result.stderr).toBe("");
  });
});
