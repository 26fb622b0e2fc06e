// The headless layers (web/src/level, editor, sim, script) are type-checked with no
// DOM: their tsconfig.json must reject a file that touches the page, and
// accept what headless code legitimately uses (WebAssembly, TextDecoder,
// structuredClone, performance). Each layer's own project options are used,
// on two small probe files, so this runs in a few seconds.
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import ts from "typescript";
import { afterAll, describe, expect, it } from "vitest";

const web = fileURLToPath(new URL("../../web", import.meta.url));
const probes = mkdtempSync(join(tmpdir(), "ww-layers-"));
afterAll(() => rmSync(probes, { recursive: true, force: true }));

const pageCode = join(probes, "page.ts");
writeFileSync(
  pageCode,
  [
    "export const title = (): string => document.title;",
    "export const width = (): number => window.innerWidth;",
    "export const isElement = (value: unknown): boolean => value instanceof HTMLElement;",
    "export const spawn = (): unknown => new Worker('x.js');",
    "",
  ].join("\n"),
);
const headlessCode = join(probes, "headless.ts");
writeFileSync(
  headlessCode,
  [
    "export async function load(bytes: ArrayBuffer): Promise<number> {",
    "  const started = performance.now();",
    "  const { instance } = await WebAssembly.instantiate(bytes, { env: { log: (n: number) => n } });",
    "  const memory = instance.exports.memory as WebAssembly.Memory;",
    "  const text = new TextDecoder().decode(new Uint8Array(memory.buffer, 0, 4));",
    "  return structuredClone({ n: text.length }).n + performance.now() - started;",
    "}",
    "",
  ].join("\n"),
);

/** Type errors of the probes under a layer's project options, by probe file. */
function check(layer: string): Map<string, string[]> {
  const config = ts.getParsedCommandLineOfConfigFile(
    join(web, "src", layer, "tsconfig.json"),
    {},
    {
      ...ts.sys,
      onUnRecoverableConfigFileDiagnostic: (d) => {
        throw new Error(ts.flattenDiagnosticMessageText(d.messageText, "\n"));
      },
    },
  )!;
  expect(config.errors).toEqual([]);
  // The project's own ambient declarations (types/headless.d.ts) plus the probes.
  const ambient = config.fileNames.filter((f) => f.endsWith(".d.ts"));
  const program = ts.createProgram([...ambient, pageCode, headlessCode], config.options);
  const errors = new Map<string, string[]>([
    [pageCode, []],
    [headlessCode, []],
  ]);
  for (const d of ts.getPreEmitDiagnostics(program)) {
    const file = d.file?.fileName ?? "(none)";
    const list = errors.get(file) ?? errors.set(file, []).get(file)!;
    list.push(ts.flattenDiagnosticMessageText(d.messageText, " "));
  }
  return errors;
}

describe("headless layer projects", () => {
  for (const layer of ["level", "editor", "sim", "script"]) {
    it(`${layer}/ rejects DOM and worker globals and accepts the headless ones`, () => {
      const errors = check(layer);
      const page = errors.get(pageCode)!.join("\n");
      for (const name of ["document", "window", "HTMLElement", "Worker"]) expect(page).toContain(`Cannot find name '${name}'`);
      expect(errors.get(headlessCode)).toEqual([]);
      expect([...errors.keys()].sort()).toEqual([headlessCode, pageCode].sort());
    });
  }
});
