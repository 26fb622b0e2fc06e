// Every error code: its wrong example gives the code, its right example compiles
// clean, and the wrong example's diagnostics render exactly as the golden file
// golden/CODE.txt (UPDATE_GOLDEN=1 rewrites the files).
import { existsSync, readFileSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { compileScripts, ERROR_CODES, explain, renderCompile } from "./index";
import { EXAMPLE_LEVEL } from "./testing";

const golden = (code: string) => fileURLToPath(new URL(`./golden/${code}.txt`, import.meta.url));

describe("error codes", () => {
  for (const c of ERROR_CODES) {
    it(`${c.code}: the wrong example gives it, the right one compiles clean`, () => {
      const wrong = compileScripts([{ name: "example", source: c.wrong }], EXAMPLE_LEVEL);
      expect(wrong.diagnostics.map((d) => d.code)).toContain(c.code);
      const right = compileScripts([{ name: "example", source: c.right }], EXAMPLE_LEVEL);
      expect(right.diagnostics.map((d) => `${d.code} ${d.message}`)).toEqual([]);
      expect(right.bytes).not.toBeNull();
    });

    it(`${c.code}: golden diagnostics`, () => {
      const text = renderCompile(compileScripts([{ name: "example", source: c.wrong }], EXAMPLE_LEVEL)) + "\n";
      if (process.env.UPDATE_GOLDEN || !existsSync(golden(c.code))) writeFileSync(golden(c.code), text);
      expect(text).toBe(readFileSync(golden(c.code), "utf8"));
    });
  }

  it("every code has a unique entry and explain prints both examples", () => {
    expect(new Set(ERROR_CODES.map((c) => c.code)).size).toBe(ERROR_CODES.length);
    const text = explain("S0201")!;
    expect(text).toContain("S0201: unknown name");
    expect(text).toContain("    count = cuont + 1");
    expect(text).toContain("    count = count + 1");
    expect(explain("S9999")).toBeNull();
  });
});
