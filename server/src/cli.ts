// The wrightwood command line: import WADs, check levels, locate points and run units with the wasm core.
import { createHash } from "node:crypto";
import { closeSync, fstatSync, mkdirSync, openSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { basename, dirname, extname, join, resolve } from "node:path";
import { createInterface } from "node:readline";
import { importMap, listMaps, WadError } from "../../web/src/import/index";
import { loadLevel, packLevel, type LevelDocument, type LevelResource, type Problem } from "../../web/src/level/index";
import { baseIwadFor } from "../../web/src/doom/resources";
import { DEFAULT_IWAD_DIR } from "./resources";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreLoadError } from "../../web/src/core/core";
import { Simulation, StateField, STATE_STRIDE, UnitState } from "../../web/src/sim/index";
import { compileLevelScripts, explain, renderCompile } from "../../web/src/script/index";
import { ScenarioRecorder } from "./scenario";
import { MOVE_FRAME_STRIDE, MoveFrameField, CharacterPart, simulateMove } from "../../web/src/core/moves";
import { packMove } from "../../web/src/level/packMove";
import { moveLead } from "../../web/src/level/validate-moves";
import { exportWad, ExportError, type WadFormat } from "../../web/src/doom/index";

const USAGE = `usage:
  wrightwood import FILE.wad [--map MAP01 | --all] [--iwad IWAD.wad] [-o OUT.json|DIR]
      write level documents from a Doom WAD (vanilla, Hexen or UDMF maps),
      naming the WAD as the level's resource; a PWAD's levels name an IWAD
      under it (--iwad, else Freedoom's for the map's name when installed)
  wrightwood export LEVEL.json -o OUT.wad [--format doom|udmf] [--map MAP01]
      write the level as a Doom map in a PWAD (the map named in its source,
      else MAP01): the binary Doom format (nodes,
      blockmap and reject built by the core) or UDMF (TEXTMAP; the engine
      builds nodes); prints what does not travel; exit 1 if it does not fit
  wrightwood check LEVEL.json
      print validation problems and the scripts' diagnostics; exit 1 if there are errors
  wrightwood explain CODE
      explain a script diagnostic code (e.g. S0201), with a wrong and a right example
  wrightwood locate LEVEL.json < points
      for each stdin line "x y", print the index of the sector containing it, or -1
  wrightwood sim LEVEL.json [--ticks N] [--seed S] [--hash] [--stats] [--log] [--scenario OUT]
      run the level's units headless in the wasm core for N ticks of 1/60 s
      (default 600) and print the state hash; --seed seeds the core's random
      source (0 to 4294967295, default 0: jammed units draw their escape from
      it, so seeds can change the run; the same seed always gives the same);
      --hash prints only "hash <hex>", --stats adds a line every 60 ticks;
      --log prints each script print and runtime error as "TICK<TAB>text";
      --scenario writes the core calls made (core-wasm/bench/run_scenario
      replays them natively to the same hash); exit 1 if the level or its
      scripts have errors
  wrightwood move LEVEL.json NAME [--ticks N] [--opponent M] [--hash] [--trace]
      simulate the level's move NAME on its character headless in the core
      (the move's own duration unless --ticks; --opponent stands a dummy M
      metres in front) and print the physics state hash; --trace prints per
      tick the sword tip position (m) and speed (m/s), and each hit; exit 1
      if the level has errors or no move of that name
`;

/** A mistake in the command line: printed with the usage, exit 2. */
class UsageError extends Error {}
/** Anything else the user can fix (a file that cannot be read or written, a level that cannot be checked): one line, exit 1. */
class CliError extends Error {}

/** Node's system-call errors (ENOENT, EACCES, …), worded for a user. */
const REASONS: Record<string, string> = {
  ENOENT: "no such file or directory",
  ENOTDIR: "a part of the path is not a directory",
  EISDIR: "is a directory",
  EACCES: "permission denied",
  EPERM: "operation not permitted",
  EROFS: "read-only file system",
  ENOSPC: "no space left on the device",
  EDQUOT: "disk quota exceeded",
  EEXIST: "already exists",
  EIO: "input/output error",
  EINVAL: "not a regular file",
  ENAMETOOLONG: "the name is too long",
  ELOOP: "too many symbolic links",
  EMFILE: "too many open files",
  EFBIG: "the file is too large",
};

function reasonOf(error: unknown): string {
  const code = (error as NodeJS.ErrnoException)?.code;
  if (code && REASONS[code]) return REASONS[code];
  return error instanceof Error ? error.message : String(error);
}

function isSystemError(error: unknown): error is NodeJS.ErrnoException {
  return error instanceof Error && typeof (error as NodeJS.ErrnoException).syscall === "string";
}

function out(text: string): void {
  process.stdout.write(text);
}

function err(text: string): void {
  process.stderr.write(text);
}

function formatProblem(file: string, p: Problem): string {
  const at = p.at ? ` at (${p.at.x}, ${p.at.y})` : "";
  return `${file}: ${p.severity} ${p.code} ${p.path}${at}: ${p.message}\n`;
}

function readFileOrThrow(path: string): Buffer {
  try {
    if (statSync(path).isDirectory()) throw new CliError(`${path}: is a directory, expected a file`);
    return readFileSync(path);
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(`${path}: cannot read: ${reasonOf(error)}`);
  }
}

const utf8 = new TextDecoder("utf-8", { fatal: true });

/** A level file's text: strict UTF-8, as the server reads uploads (a leading BOM is dropped by loadLevel, as there). */
function readLevelText(path: string): string {
  const bytes = readFileOrThrow(path);
  try {
    return utf8.decode(bytes);
  } catch {
    throw new CliError(`${path}: is not valid UTF-8 text; save the level as UTF-8 JSON`);
  }
}

/** loadLevel, with a validator failure (a bug, or a level too complex for it) reported as one line. */
function loadLevelFile(path: string): ReturnType<typeof loadLevel> {
  const text = readLevelText(path);
  try {
    return loadLevel(text);
  } catch (error) {
    const reason = error instanceof Error ? `${error.name}: ${error.message}` : String(error);
    throw new CliError(`${path}: could not check the level (the validator failed: ${reason}); simplify the level, or report it with the file`);
  }
}

/** Opens an output file for writing now, so a bad path is reported before any work; returns its descriptor. */
function openOutput(path: string): number {
  try {
    if (statSync(path, { throwIfNoEntry: false })?.isDirectory()) throw new CliError(`${path}: is a directory; name a file to write`);
    return openSync(path, "w");
  } catch (error) {
    if (error instanceof CliError) throw error;
    throw new CliError(`${path}: cannot write: ${reasonOf(error)}`);
  }
}

function writeOutput(fd: number, path: string, text: string | Uint8Array): void {
  try {
    writeFileSync(fd, text);
    closeSync(fd);
  } catch (error) {
    throw new CliError(`${path}: cannot write: ${reasonOf(error)}`);
  }
}

/**
 * Makes an output directory and any missing parents, one level at a time
 * (mkdirSync's recursive mode never returns on some paths under /proc).
 */
function ensureDirectory(path: string): void {
  const missing: string[] = [];
  let dir = resolve(path);
  for (;;) {
    const stat = statSync(dir, { throwIfNoEntry: false });
    if (stat) {
      if (!stat.isDirectory()) throw new CliError(`${path}: cannot make the directory: ${dir} is not a directory`);
      break;
    }
    missing.unshift(dir);
    const parent = dirname(dir);
    if (parent === dir) break;
    dir = parent;
  }
  for (const part of missing) {
    try {
      mkdirSync(part);
    } catch (error) {
      throw new CliError(`${path}: cannot make the directory: ${reasonOf(error)}`);
    }
  }
}

function parseOptions(args: string[], flags: Record<string, "value" | "bool">) {
  const options: Record<string, string | boolean> = {};
  const positional: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    if (arg.startsWith("-")) {
      const kind = flags[arg];
      if (!kind) throw new UsageError(`unknown option ${arg}`);
      if (kind === "value") {
        const value = args[++i];
        if (value === undefined) throw new UsageError(`option ${arg} needs a value`);
        options[arg] = value;
      } else options[arg] = true;
    } else positional.push(arg);
  }
  return { options, positional };
}

/** Loads and validates a level file; prints problems; returns undefined on errors. */
function readLevel(path: string, printWarnings: boolean): LevelDocument | undefined {
  const { document, problems } = loadLevelFile(path);
  for (const p of problems) if (p.severity === "error" || printWarnings) err(formatProblem(path, p));
  if (!document || problems.some((p) => p.severity === "error")) return undefined;
  return document;
}

/** A WAD file as a level document names it (docs/level-format.md "Resources"). */
function resourceOf(path: string, bytes: Uint8Array): LevelResource {
  return { name: basename(path), size: bytes.length, sha256: createHash("sha256").update(bytes).digest("hex") };
}

const wadKind = (bytes: Uint8Array) => String.fromCharCode(...bytes.subarray(0, 4));

/**
 * The resources a WAD's imported maps name: the WAD itself, over an IWAD when
 * it is a PWAD (`iwad`, else the installed Freedoom IWAD its map's name is
 * for; each IWAD read and hashed once). A PWAD with no IWAD found names
 * itself alone, and the user is told.
 */
function importResources(file: string, bytes: Uint8Array, iwad: string | undefined): (map: string) => LevelResource[] {
  const own = resourceOf(file, bytes);
  const bases = new Map<string, LevelResource>();
  const baseAt = (path: string) => {
    let base = bases.get(path);
    if (!base) {
      const iwadBytes = new Uint8Array(readFileOrThrow(path));
      if (wadKind(iwadBytes) !== "IWAD") throw new CliError(`${path} is not an IWAD (its header does not start with "IWAD")`);
      base = resourceOf(path, iwadBytes);
      bases.set(path, base);
    }
    return base;
  };
  return (map) => {
    if (wadKind(bytes) === "IWAD") return [own];
    const builtIn = baseIwadFor(map) && join(DEFAULT_IWAD_DIR, baseIwadFor(map)!);
    const path = iwad ?? (builtIn && statSync(builtIn, { throwIfNoEntry: false })?.isFile() ? builtIn : undefined);
    if (path) return [baseAt(path), own];
    err(`${file} ${map}: note: a PWAD with no IWAD under it; its textures come from ${basename(file)} alone (name one with --iwad)\n`);
    return [own];
  };
}

function commandImport(args: string[]): number {
  const { options, positional } = parseOptions(args, { "--map": "value", "--all": "bool", "--iwad": "value", "-o": "value", "--output": "value" });
  if (positional.length !== 1) throw new UsageError("import needs exactly one WAD file");
  const file = positional[0];
  const bytes = new Uint8Array(readFileOrThrow(file));
  const resources = importResources(file, bytes, options["--iwad"] as string | undefined);
  const maps = listMaps(bytes);
  if (maps.length === 0) {
    err(`${file}: this WAD contains no maps\n`);
    return 1;
  }
  const output = (options["-o"] ?? options["--output"]) as string | undefined;
  let selected: string[];
  if (options["--all"]) selected = maps.map((m) => m.name);
  else if (options["--map"]) {
    const wanted = String(options["--map"]).toUpperCase();
    const found = maps.find((m) => m.name.toUpperCase() === wanted);
    if (!found) {
      err(`${file}: no map ${wanted}; the maps are: ${maps.map((m) => m.name).join(" ")}\n`);
      return 1;
    }
    selected = [found.name];
  } else if (maps.length === 1) selected = [maps[0].name];
  else {
    err(`${file} has ${maps.length} maps; choose one with --map NAME or use --all:\n  ${maps.map((m) => m.name).join(" ")}\n`);
    return 1;
  }

  // Several maps go into a directory; one map goes to stdout, a file, or into an existing directory (or one named with a trailing /).
  const isDirectory = output !== undefined && (/[\\/]$/.test(output) || statSync(output, { throwIfNoEntry: false })?.isDirectory() === true);
  const outDir = selected.length > 1 ? (output ?? ".") : isDirectory ? output : undefined;
  if (outDir) ensureDirectory(outDir);
  const single = output !== undefined && !outDir ? openOutput(output) : undefined;
  for (const name of selected) {
    const { document, warnings } = importMap(bytes, name);
    for (const w of warnings) err(`${file} ${name}: warning: ${w.message}\n`);
    document.source = `${basename(file)} ${document.source}`;
    document.resources = resources(name);
    const json = JSON.stringify(document) + "\n";
    const target = outDir ? join(outDir, `${basename(file, extname(file))}-${name}.json`) : output;
    if (target === undefined) {
      out(json);
      continue;
    }
    writeOutput(single ?? openOutput(target), target, json);
    err(`${name}: ${document.sectors.length} sectors, ${document.edges.length} edges, ${document.things.length} things -> ${target}\n`);
  }
  return 0;
}

function commandCheck(args: string[]): number {
  const { positional } = parseOptions(args, {});
  if (positional.length !== 1) throw new UsageError("check needs exactly one level file");
  const path = positional[0];
  const { document, problems } = loadLevelFile(path);
  for (const p of problems) out(formatProblem(path, p));
  let errors = problems.filter((p) => p.severity === "error").length;
  let warnings = problems.length - errors;
  if (document && document.scripts.length > 0) {
    const compiled = compileLevelScripts(document);
    if (compiled.diagnostics.length) out(renderCompile(compiled) + "\n\n");
    const scriptErrors = compiled.diagnostics.filter((d) => d.severity === "error").length;
    errors += scriptErrors;
    warnings += compiled.diagnostics.length - scriptErrors;
  }
  out(`${path}: ${errors} error${errors === 1 ? "" : "s"}, ${warnings} warning${warnings === 1 ? "" : "s"}\n`);
  return errors > 0 ? 1 : 0;
}

async function commandLocate(args: string[]): Promise<number> {
  const { positional } = parseOptions(args, {});
  if (positional.length !== 1) throw new UsageError("locate needs exactly one level file");
  const document = readLevel(positional[0], false);
  if (!document) {
    err(`${positional[0]}: the level has errors; fix them first (see "wrightwood check")\n`);
    return 1;
  }
  const core = await loadCoreNode();
  let level;
  try {
    level = core.loadLevel(packLevel(document));
  } catch (error) {
    if (error instanceof CoreLoadError) {
      err(`${positional[0]}: the core refused the level: ${error.message}\n`);
      return 1;
    }
    throw error;
  }
  // Node reads a directory as stdin as an empty stream; say so instead of answering nothing.
  if (fstatSync(0).isDirectory()) throw new CliError('stdin: cannot read: is a directory; pipe in lines of "x y"');
  const lines = createInterface({ input: process.stdin, crlfDelay: Infinity });
  // readline ends the lines quietly when stdin fails; the failure is reported after them.
  let inputError: unknown;
  process.stdin.once("error", (error) => {
    inputError = error;
    lines.close();
  });
  let lineNumber = 0;
  let buffer = "";
  for await (const line of lines) {
    lineNumber++;
    const trimmed = line.trim();
    if (trimmed === "" || trimmed.startsWith("#")) continue;
    const parts = trimmed.split(/[\s,]+/);
    const x = Number(parts[0]);
    const y = Number(parts[1]);
    if (parts.length !== 2 || !Number.isFinite(x) || !Number.isFinite(y)) {
      out(buffer);
      err(`stdin line ${lineNumber}: expected two numbers "x y", got "${trimmed}"\n`);
      return 1;
    }
    buffer += `${level.sectorAt(x, y)}\n`;
    if (buffer.length > 1 << 16) {
      out(buffer);
      buffer = "";
    }
  }
  out(buffer);
  level.destroy();
  if (inputError !== undefined) throw new CliError(`stdin: cannot read: ${reasonOf(inputError)}`);
  return 0;
}

const DEFAULT_TICKS = 600;
const STATS_INTERVAL = 60;
const MAX_TICKS = 10_000_000;
/** Twice the longest move (the core refuses more). */
const MAX_MOVE_TICKS = 7200;

function parseWhole(option: string, text: string, max: number): number {
  if (!/^\d+$/.test(text) || Number(text) > max) throw new UsageError(`${option} needs a whole number from 0 to ${max}, got "${text}"`);
  return Number(text);
}

/** One stats line: units by movement state and the core's live collision records. */
function statsLine(simulation: Simulation, states: Float64Array): string {
  let moving = 0,
    reached = 0,
    holding = 0,
    failed = 0;
  for (let i = 0; i < simulation.unitCount; i++) {
    const state = states[i * STATE_STRIDE + StateField.State];
    if (state === UnitState.Moving || state === UnitState.WaitingForPath || state === UnitState.IncrementWaypoint) moving++;
    else if (state === UnitState.ReachedGoal) reached++;
    else if (state === UnitState.Holding) holding++;
    else if (state === UnitState.PathFailed) failed++;
  }
  const c = simulation.counters();
  return `tick ${c.tick} moving ${moving} reached ${reached} holding ${holding} failed ${failed} collisions ${c.collisions} blocked ${c.blockedMoves}\n`;
}

function commandExplain(args: string[]): number {
  const { positional } = parseOptions(args, {});
  if (positional.length !== 1) throw new UsageError("explain needs exactly one code, e.g. S0201");
  const text = explain(positional[0]);
  if (text === null) throw new CliError(`no diagnostic code ${positional[0]}; codes look like S0201 (see docs/scripting.md)`);
  out(text);
  return 0;
}

async function commandSim(args: string[]): Promise<number> {
  const { options, positional } = parseOptions(args, {
    "--ticks": "value",
    "--seed": "value",
    "--hash": "bool",
    "--stats": "bool",
    "--log": "bool",
    "--scenario": "value",
  });
  if (positional.length !== 1) throw new UsageError("sim needs exactly one level file");
  const ticks = options["--ticks"] === undefined ? DEFAULT_TICKS : parseWhole("--ticks", String(options["--ticks"]), MAX_TICKS);
  const seed = options["--seed"] === undefined ? 0 : parseWhole("--seed", String(options["--seed"]), 0xffffffff);
  const path = positional[0];
  const document = readLevel(path, false);
  if (!document) {
    err(`${path}: the level has errors; fix them first (see "wrightwood check")\n`);
    return 1;
  }
  if (document.scripts.length > 0) {
    const compiled = compileLevelScripts(document);
    if (compiled.diagnostics.some((d) => d.severity === "error")) {
      err(renderCompile(compiled) + "\n");
      err(`${path}: the scripts have errors; fix them first (see "wrightwood check")\n`);
      return 1;
    }
  }
  const scenarioPath = options["--scenario"] === undefined ? undefined : String(options["--scenario"]);
  const scenarioFile = scenarioPath === undefined ? undefined : openOutput(scenarioPath);
  const core = await loadCoreNode();
  const recorder = scenarioPath === undefined ? undefined : new ScenarioRecorder(core);
  let simulation: Simulation;
  try {
    simulation = Simulation.create(recorder ? recorder.core : core, document, { seed });
  } catch (error) {
    if (error instanceof CoreLoadError) {
      err(`${path}: the core refused the level: ${error.message}\n`);
      return 1;
    }
    throw error;
  }
  const groups = document.groups?.length ?? 0;
  if (!options["--hash"])
    out(
      `${path}: ${simulation.unitCount} unit${simulation.unitCount === 1 ? "" : "s"}, ${groups} group${groups === 1 ? "" : "s"}, ${ticks} ticks, seed ${seed}\n`,
    );
  const states = new Float64Array(simulation.unitCount * STATE_STRIDE);
  let text = "";
  const log = Boolean(options["--log"]);
  for (let done = 0; done < ticks;) {
    // With --log, step in slices so the core's log (256 KiB between reads) never overflows.
    const slice = log ? Math.min(STATS_INTERVAL, ticks - done) : ticks - done;
    const n = options["--stats"] ? Math.min(STATS_INTERVAL, slice) : slice;
    simulation.step(n);
    done += n;
    if (log) for (const entry of simulation.takeScriptLog()) text += `${entry.tick}\t${entry.text.replace(/\n/g, "\n\t")}\n`;
    if (options["--stats"]) text += statsLine(simulation, simulation.states(states));
    if (text.length > 1 << 16) {
      out(text);
      text = "";
    }
  }
  if (!options["--hash"] && !options["--stats"]) text += statsLine(simulation, simulation.states(states));
  out(`${text}hash ${simulation.hash()}\n`);
  if (recorder) writeOutput(scenarioFile!, scenarioPath!, recorder.text());
  simulation.destroy();
  return 0;
}

const PART_NAMES = Object.fromEntries(Object.entries(CharacterPart).map(([name, value]) => [value, name]));

async function commandMove(args: string[]): Promise<number> {
  const { options, positional } = parseOptions(args, { "--ticks": "value", "--opponent": "value", "--hash": "bool", "--trace": "bool" });
  if (positional.length !== 2) throw new UsageError("move needs a level file and a move name");
  const [path, name] = positional;
  const document = readLevel(path, false);
  if (!document) {
    err(`${path}: the level has errors; fix them first (see "wrightwood check")\n`);
    return 1;
  }
  const move = document.moves.find((m) => m.name === name);
  if (!move) {
    const names = document.moves.map((m) => JSON.stringify(m.name)).join(", ");
    err(`${path}: no move named ${JSON.stringify(name)}; the level's moves: ${names || "none"}\n`);
    return 1;
  }
  const ticks = options["--ticks"] === undefined ? Math.round(move.duration * 60) : parseWhole("--ticks", String(options["--ticks"]), MAX_MOVE_TICKS);
  const opponent = options["--opponent"] === undefined ? 0 : Number(options["--opponent"]);
  if (!Number.isFinite(opponent) || opponent < 0 || opponent > 10)
    throw new UsageError(`--opponent is a distance from 0 to 10 metres, not "${options["--opponent"]}"`);
  const core = await loadCoreNode();
  // From the end pose of the moves it starts after, as the move editor simulates it.
  const lead = moveLead(document.moves, move).map((m) => packMove(m));
  const sim = simulateMove(core, packMove(move), ticks, opponent, lead);
  let text = options["--hash"] ? "" : `${path}: move ${JSON.stringify(name)}, ${sim.ticks} ticks, ${sim.hits.length} hit${sim.hits.length === 1 ? "" : "s"}\n`;
  if (options["--trace"]) {
    const hits = new Map<number, typeof sim.hits>();
    for (const hit of sim.hits) hits.set(hit.tick + 1, [...(hits.get(hit.tick + 1) ?? []), hit]);
    for (let tick = 0; tick <= sim.ticks; tick++) {
      const f = sim.frames.subarray(tick * MOVE_FRAME_STRIDE);
      const tip = [0, 1, 2].map((i) => f[MoveFrameField.Tip + i].toFixed(3)).join(" ");
      text += `${tick}\ttip ${tip}\tspeed ${f[MoveFrameField.TipSpeed].toFixed(2)}\n`;
      for (const h of hits.get(tick) ?? []) {
        const what = h.part === CharacterPart.Sword ? "blocked by" : "hit";
        text += `${tick}\t${what} character ${h.victim}'s ${PART_NAMES[h.part]} at ${h.point.map((v) => v.toFixed(3)).join(" ")}, ${h.relativeSpeed.toFixed(2)} m/s, impulse ${h.impulse.toFixed(3)} N s\n`;
      }
    }
  }
  out(`${text}hash ${sim.hash}\n`);
  return 0;
}

async function commandExport(args: string[]): Promise<number> {
  const { options, positional } = parseOptions(args, { "-o": "value", "--output": "value", "--format": "value", "--map": "value" });
  if (positional.length !== 1) throw new UsageError("export needs exactly one level file");
  const output = (options["-o"] ?? options["--output"]) as string | undefined;
  if (output === undefined) throw new UsageError("export needs -o OUT.wad");
  const format = String(options["--format"] ?? "doom");
  if (format !== "doom" && format !== "udmf") throw new UsageError(`--format is doom or udmf, not "${format}"`);
  const path = positional[0];
  const document = readLevel(path, false);
  if (!document) {
    err(`${path}: the level has errors; fix them first (see "wrightwood check")\n`);
    return 1;
  }
  const fd = openOutput(output);
  let result;
  try {
    const core = format === "doom" ? await loadCoreNode() : undefined;
    result = exportWad(document, core, { format: format as WadFormat, map: options["--map"] as string | undefined });
  } catch (error) {
    closeSync(fd);
    if (!(error instanceof ExportError)) throw error;
    err(`${path}: cannot export: ${error.message}\n`);
    for (const p of error.problems.slice(1)) err(`  ${p.message}\n`);
    return 1;
  }
  writeOutput(fd, output, result.bytes);
  const { report } = result;
  for (const line of report.notExported) err(`${path}: not exported: ${line}\n`);
  for (const line of report.changed) err(`${path}: changed: ${line}\n`);
  const c = report.counts;
  const nodes = report.nodes ? `, ${report.nodes.nodes} nodes, ${report.nodes.subsectors} subsectors, ${report.nodes.segs} segs` : "";
  err(`${report.map} (${report.format}): ${c.sectors} sectors, ${c.linedefs} linedefs, ${c.sidedefs} sidedefs, ${c.things} things${nodes} -> ${output}\n`);
  return 0;
}

export async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  // A closed pipe (wrightwood import … | head) ends the output, not with a stack trace.
  process.stdout.on("error", (error: NodeJS.ErrnoException) => {
    if (error.code === "EPIPE") process.exit(0);
    err(`wrightwood: cannot write to stdout: ${reasonOf(error)}\n`);
    process.exit(1);
  });
  try {
    switch (command) {
      case "import":
        return commandImport(rest);
      case "export":
        return await commandExport(rest);
      case "check":
        return commandCheck(rest);
      case "locate":
        return await commandLocate(rest);
      case "sim":
        return await commandSim(rest);
      case "explain":
        return commandExplain(rest);
      case "move":
        return await commandMove(rest);
      case undefined:
      case "help":
      case "--help":
      case "-h":
        out(USAGE);
        return command === undefined ? 2 : 0;
      default:
        throw new UsageError(`unknown command "${command}"`);
    }
  } catch (error) {
    if (error instanceof UsageError) {
      err(`wrightwood: ${error.message}\n\n${USAGE}`);
      return 2;
    }
    if (error instanceof WadError || error instanceof CliError) {
      err(`wrightwood: ${error.message}\n`);
      return 1;
    }
    if (isSystemError(error)) {
      err(`wrightwood: ${error.path ?? error.syscall}: ${reasonOf(error)}\n`);
      return 1;
    }
    // A bug, not a user error: one line, the stack only when asked for.
    if (process.env.WRIGHTWOOD_DEBUG) throw error;
    err(`wrightwood: internal error: ${error instanceof Error ? error.message : String(error)} (please report it; WRIGHTWOOD_DEBUG=1 prints the stack)\n`);
    return 70;
  }
}
