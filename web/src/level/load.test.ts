import { describe, expect, it } from "vitest";
import { createRoomLevel } from "./create";
import { jsonErrorOffset, lineColumn, loadLevel } from "./load";
import { LevelMigrationError, migrateLevel, type MigrationStep } from "./migrate";

describe("migrateLevel", () => {
  it("leaves a current document unchanged", () => {
    const doc = createRoomLevel();
    expect(migrateLevel(doc)).toBe(doc);
  });

  it("applies injected steps in order up to the current version", () => {
    const steps: Record<number, MigrationStep> = {
      1: (level) => ({ ...level, renamed: `${level.name} (v2)` }),
      2: (level) => ({ ...level, renamed: `${level.renamed} (v3)` }),
    };
    const v1 = createRoomLevel();
    const migrated = migrateLevel(v1, steps, 3) as Record<string, unknown>;
    expect(migrated.version).toBe(3);
    expect(migrated.renamed).toBe("Two rooms (v2) (v3)");
    expect(v1.version).toBe(1); // input untouched
    const v2 = migrateLevel({ ...v1, version: 2, renamed: "x" }, steps, 3) as Record<string, unknown>;
    expect(v2.renamed).toBe("x (v3)");
  });

  it("refuses newer versions, versions below 1, and gaps in the table", () => {
    const problemOf = (run: () => unknown) => {
      try {
        run();
      } catch (error) {
        expect(error).toBeInstanceOf(LevelMigrationError);
        return (error as LevelMigrationError).problem;
      }
      throw new Error("expected a LevelMigrationError");
    };
    const newer = problemOf(() => migrateLevel({ version: 2 }));
    expect(newer).toMatchObject({ code: "unsupported-version", severity: "error", path: "$.version" });
    expect(newer.message).toMatch(/newer than this Wrightwood supports \(1\)/);
    expect(problemOf(() => migrateLevel({ version: 0 })).code).toBe("unsupported-version");
    expect(problemOf(() => migrateLevel({ version: 1 }, {}, 2)).message).toMatch(/no upgrade from level format version 1 to 2/);
  });

  it("passes through input without an integer version, for validation to report", () => {
    expect(migrateLevel("text")).toBe("text");
    const noVersion = { format: "wrightwood-level" };
    expect(migrateLevel(noVersion)).toBe(noVersion);
  });
});

describe("loadLevel", () => {
  it("loads valid text", () => {
    const result = loadLevel(JSON.stringify(createRoomLevel(), null, 2));
    expect(result.problems).toEqual([]);
    expect(result.document?.sectors).toHaveLength(2);
  });

  it("reports JSON syntax errors with line and column", () => {
    const result = loadLevel('{\n  "name": "x",\n  "vertices": [1, 2,]\n}');
    expect(result.document).toBeUndefined();
    expect(result.problems).toHaveLength(1);
    expect(result.problems[0]).toMatchObject({ code: "invalid-json", severity: "error", path: "$" });
    expect(result.problems[0].message).toContain("line 3, column 21");
  });

  it("reports truncated text at its end", () => {
    const text = '{"name": "x"';
    expect(jsonErrorOffset(text)).toBe(text.length);
    expect(loadLevel(text).problems[0].message).toContain("line 1, column 13 (found the end of the file)");
    expect(loadLevel("").problems[0].message).toContain("line 1, column 1");
  });

  it("locates errors in strings, numbers and literals", () => {
    expect(jsonErrorOffset('{"a": tru}')).toBe(9);
    expect(jsonErrorOffset('{"a": 01}')).toBe(7);
    expect(jsonErrorOffset('{"a": "\\q"}')).toBe(8);
    expect(jsonErrorOffset('{"a": 1} x')).toBe(9);
    expect(jsonErrorOffset("[1.]")).toBe(3);
    expect(lineColumn("ab\ncd", 4)).toEqual({ line: 2, column: 2 });
  });

  it("reports a level from a newer Wrightwood", () => {
    const result = loadLevel(JSON.stringify({ ...createRoomLevel(), version: 5 }));
    expect(result.problems.map((p) => p.code)).toEqual(["unsupported-version"]);
  });

  it("reports validation problems", () => {
    const result = loadLevel(JSON.stringify({ ...createRoomLevel(), vertices: "none" }));
    expect(result.document).toBeUndefined();
    expect(result.problems.some((p) => p.code === "wrong-type" && p.path === "$.vertices")).toBe(true);
  });
});

describe("docs/level-format.md", () => {
  it("has an example that loads without problems and matches createRoomLevel()", async () => {
    const { readFileSync } = await import("node:fs");
    const markdown = readFileSync(new URL("../../../docs/level-format.md", import.meta.url), "utf8");
    const example = /## A complete example[\s\S]*?```json\n([\s\S]*?)```/.exec(markdown);
    expect(example).not.toBeNull();
    const result = loadLevel(example![1]);
    expect(result.problems).toEqual([]);
    expect(result.document).toEqual(createRoomLevel());
  });

  it("has a move example that a level's library accepts", async () => {
    const { readFileSync } = await import("node:fs");
    const markdown = readFileSync(new URL("../../../docs/level-format.md", import.meta.url), "utf8");
    const example = /## Moves[\s\S]*?```json\n([\s\S]*?)```/.exec(markdown);
    expect(example).not.toBeNull();
    const result = loadLevel(JSON.stringify({ ...createRoomLevel(), moves: [JSON.parse(example![1])] }));
    expect(result.problems).toEqual([]);
    expect(result.document!.moves[0].name).toBe("slash_lr");
  });
});

describe("loadLevel and byte-order marks", () => {
  it("accepts a leading BOM", () => {
    expect(loadLevel("\ufeff" + JSON.stringify(createRoomLevel())).problems).toEqual([]);
  });
});
