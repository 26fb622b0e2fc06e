// The level's scripts (docs/scripting.md): add, rename, delete, and set a
// script's source. A script's name names it in diagnostics, so it must be
// unique in the level and written so that `doors:3:9` reads back.

import type { LevelDocument } from "../../level";
import { refuse, success, type OpResult } from "../result";

const NAME = /^[A-Za-z_][A-Za-z0-9_.-]*$/;

/** Why `name` cannot name a new or renamed script of `doc` (`except`: the script being renamed), or null. */
export function scriptNameProblem(doc: LevelDocument, name: string, except = -1): string | null {
  if (!NAME.test(name)) return `"${name}" is not a script name: use letters, digits, "_", "-" or ".", starting with a letter (e.g. doors).`;
  const taken = doc.scripts.findIndex((s, i) => s.name === name && i !== except);
  if (taken >= 0) return `There is already a script named "${name}"; give every script its own name.`;
  return null;
}

/** A name like "script2" that no script of `doc` has. */
export function freshScriptName(doc: LevelDocument, base = "script"): string {
  const names = new Set(doc.scripts.map((s) => s.name));
  if (!names.has(base)) return base;
  for (let n = 2; ; n++) if (!names.has(`${base}${n}`)) return `${base}${n}`;
}

export function addScript(doc: LevelDocument, name: string, source = ""): OpResult {
  const problem = scriptNameProblem(doc, name);
  if (problem) return refuse(problem);
  return success({ ...doc, scripts: [...doc.scripts, { name, source }] });
}

export function renameScript(doc: LevelDocument, index: number, name: string): OpResult {
  if (!doc.scripts[index]) return refuse(`The level has no script ${index}.`);
  if (doc.scripts[index].name === name) return refuse(`The script is already named "${name}".`);
  const problem = scriptNameProblem(doc, name, index);
  if (problem) return refuse(problem);
  return success({ ...doc, scripts: doc.scripts.map((s, i) => (i === index ? { ...s, name } : s)) });
}

export function deleteScript(doc: LevelDocument, index: number): OpResult {
  if (!doc.scripts[index]) return refuse(`The level has no script ${index}.`);
  return success({ ...doc, scripts: doc.scripts.filter((_, i) => i !== index) });
}

export function setScriptSource(doc: LevelDocument, index: number, source: string): OpResult {
  const script = doc.scripts[index];
  if (!script) return refuse(`The level has no script ${index}.`);
  if (script.source === source) return refuse(`The script "${script.name}" already has this text.`);
  return success({ ...doc, scripts: doc.scripts.map((s, i) => (i === index ? { ...s, source } : s)) });
}

/** The handlers the map offers for a sector (docs/scripting.md "Handlers"). */
export type SectorHandlerEvent = "enter" | "leave" | "player enter" | "unit enter";

/** A name for sector `index` that no other sector has ("sector3", "sector3b", ...). */
export function freshSectorName(doc: LevelDocument, index: number): string {
  const names = new Set(doc.sectors.map((s) => s.name));
  let name = `sector${index}`;
  for (let n = 2; names.has(name); n++) name = `sector${index}_${n}`;
  return name;
}

/**
 * Adds the skeleton of a handler on sector `sector` at the end of script
 * `scriptName` (made when the level has no script of that name), naming the
 * sector first when it has no name (handlers name sectors). The body is one
 * indented empty line, the script's last but one.
 */
export function addSectorHandler(doc: LevelDocument, sector: number, event: SectorHandlerEvent, scriptName: string): OpResult {
  const target = doc.sectors[sector];
  if (!target) return refuse(`The level has no sector ${sector}.`);
  const name = target.name || freshSectorName(doc, sector);
  const sectors = target.name ? doc.sectors : doc.sectors.map((s, i) => (i === sector ? { ...s, name } : s));
  const header = `on ${event} sector ${JSON.stringify(name)} (who) {\n`;
  const index = doc.scripts.findIndex((s) => s.name === scriptName);
  const old = index >= 0 ? doc.scripts[index].source : "";
  const separator = old === "" ? "" : old.endsWith("\n\n") ? "" : old.endsWith("\n") ? "\n" : "\n\n";
  const source = `${old}${separator}${header}  \n}\n`;
  if (index < 0) {
    const problem = scriptNameProblem(doc, scriptName);
    if (problem) return refuse(problem);
  }
  const scripts = index < 0 ? [...doc.scripts, { name: scriptName, source }] : doc.scripts.map((s, i) => (i === index ? { ...s, source } : s));
  return success({ ...doc, sectors, scripts });
}
