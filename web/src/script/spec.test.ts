// Every ```script example of docs/scripting.md compiles without a diagnostic.
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { compileScripts, renderCompile } from "./index";
import { EXAMPLE_LEVEL } from "./testing";

const doc = readFileSync(fileURLToPath(new URL("../../../docs/scripting.md", import.meta.url)), "utf8");
const examples = [...doc.matchAll(/```script\n([\s\S]*?)```/g)].map((m) => m[1]);

describe("docs/scripting.md examples", () => {
  it("has examples", () => expect(examples.length).toBeGreaterThanOrEqual(3));
  examples.forEach((source, i) => {
    it(`example ${i + 1} compiles clean`, () => {
      const result = compileScripts([{ name: `example${i + 1}`, source }], EXAMPLE_LEVEL);
      expect(renderCompile(result)).toBe("");
      expect(result.bytes).not.toBeNull();
    });
  });
});
