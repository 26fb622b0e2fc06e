// npm run bench -- doom: building freedoom2 MAP12's nodes (SEGS, SSECTORS, NODES,
// BLOCKMAP) in the core, in wasm (what the browser export runs) and natively,
// against Debian's zdbsp on the same map, all in the same run. Runs interleave
// (wasm, zdbsp, native, wasm, ...) so machine load hits them alike; medians of 7.
// Anchor: wasm within 2x zdbsp's own timing of its build.
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { loadCoreNode } from "../../web/src/core/node";
import { buildNodes, type NodeInput } from "../../web/src/core/nodes";
import { exportWad } from "../../web/src/doom/index";
import { mapLines } from "../../web/src/doom/mapLines";
import { importMap } from "../../web/src/import/index";
import { allPassed, printTable, type BenchRow } from "./table";

const root = fileURLToPath(new URL("../..", import.meta.url));
const IWAD = "/usr/share/games/doom/freedoom2.wad";
const ZDBSP = "/usr/bin/zdbsp";
const RUNS = 7;

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

async function main(): Promise<number> {
  if (!existsSync(IWAD) || !existsSync(ZDBSP)) {
    process.stdout.write(`needs ${IWAD} (Debian freedoom) and ${ZDBSP} (Debian zdbsp); run npm test's setup\n`);
    return 1;
  }
  const work = mkdtempSync(join(tmpdir(), "ww-bench-doom-"));
  try {
    const doc = importMap(new Uint8Array(readFileSync(IWAD)), "MAP12").document;
    const core = await loadCoreNode();
    const lines = mapLines(doc).lines.map((l) => ({ v1: l.v1, v2: l.v2, frontSector: l.frontSector, backSector: l.backSector }));
    const input: NodeInput = { vertices: doc.vertices, lines, sectorCount: doc.sectors.length };

    // The same map for zdbsp (our WAD, which it rebuilds) and for the native builder.
    const wadFile = join(work, "map12.wad");
    writeFileSync(wadFile, exportWad(doc, core, { map: "MAP12" }).bytes);
    const inputFile = join(work, "map12.nodes");
    const words = new Int32Array(5 + doc.vertices.length * 2 + lines.length * 4);
    words.set([doc.vertices.length, lines.length, doc.sectors.length, 0, 0]);
    let at = 5;
    for (const v of doc.vertices) words.set([v.x, v.y], (at += 2) - 2);
    for (const l of lines) words.set([l.v1, l.v2, l.frontSector, l.backSector], (at += 4) - 4);
    writeFileSync(inputFile, new Uint8Array(words.buffer));
    execFileSync("make", ["-s", "-C", join(root, "core-wasm"), "build/bench_nodes"], { stdio: "inherit" });

    buildNodes(core, input); // warm up the wasm code
    const wasm: number[] = [],
      zdbsp: number[] = [],
      zdbspWall: number[] = [],
      native: number[] = [];
    let counts = { nodes: 0, segs: 0, zdbspNodes: 0 };
    for (let run = 0; run < RUNS; run++) {
      const t0 = performance.now();
      const built = buildNodes(core, input);
      wasm.push(performance.now() - t0);
      counts = { ...counts, nodes: built.nodeCount, segs: built.segCount };

      const out = join(work, "zdbsp.wad");
      const z0 = performance.now();
      const z = spawnSync(ZDBSP, ["-m", "MAP12", "-o", out, wadFile], { encoding: "utf8" });
      zdbspWall.push(performance.now() - z0);
      const own = /Total time: ([\d.]+) seconds/.exec(z.stdout);
      if (z.status !== 0 || !own) throw new Error(`zdbsp failed:\n${z.stdout}${z.stderr}`);
      zdbsp.push(Number(own[1]) * 1000);
      const rebuilt = readFileSync(out);
      const count = rebuilt.readInt32LE(4),
        directory = rebuilt.readInt32LE(8);
      for (let i = 0; i < count; i++) {
        const entry = directory + 16 * i;
        if (rebuilt.toString("latin1", entry + 8, entry + 13) === "NODES") counts.zdbspNodes = rebuilt.readInt32LE(entry + 4) / 28;
      }

      const line = execFileSync(join(root, "core-wasm", "build", "bench_nodes"), [inputFile, "1"], { encoding: "utf8" });
      native.push(JSON.parse(line).ms);
    }
    const wasmMs = median(wasm),
      zdbspMs = median(zdbsp),
      nativeMs = median(native);
    const rows: BenchRow[] = [
      {
        measure: "MAP12 nodes, core in wasm (median of 7)",
        value: `${wasmMs.toFixed(1)} ms`,
        anchor: `<= 2x zdbsp = ${(2 * zdbspMs).toFixed(1)} ms`,
        ratio: `${(wasmMs / zdbspMs).toFixed(2)}x zdbsp`,
        pass: wasmMs <= 2 * zdbspMs,
      },
      {
        measure: "MAP12 nodes, core native (median of 7)",
        value: `${nativeMs.toFixed(1)} ms`,
        anchor: "zdbsp",
        ratio: `${(nativeMs / zdbspMs).toFixed(2)}x zdbsp`,
        pass: undefined,
      },
      { measure: "MAP12 nodes, zdbsp's own timing (median of 7)", value: `${zdbspMs.toFixed(1)} ms`, anchor: "", ratio: "1.00x", pass: undefined },
      {
        measure: "zdbsp process, wall clock (median of 7)",
        value: `${median(zdbspWall).toFixed(1)} ms`,
        anchor: "",
        ratio: `${(median(zdbspWall) / zdbspMs).toFixed(2)}x`,
        pass: undefined,
      },
      { measure: "wasm / native", value: "", anchor: "", ratio: `${(wasmMs / nativeMs).toFixed(2)}x`, pass: undefined },
      {
        measure: "nodes: core / zdbsp",
        value: `${counts.nodes} / ${counts.zdbspNodes}`,
        anchor: "",
        ratio: `${(counts.nodes / counts.zdbspNodes).toFixed(3)}x`,
        pass: undefined,
      },
    ];
    printTable(`Doom node builder, freedoom2 MAP12 (${doc.edges.length} edge records, ${counts.segs} segs)`, rows);
    return allPassed(rows) ? 0 : 1;
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}

process.exitCode = await main();
