// The compiled program and its bytes: the script section of the compiled level
// blob (docs/compiled-level.md, "Scripts"). The core's loader
// (core-wasm/src/script_load.c) checks every field written here.

import { SCRIPT_LIMITS } from "./opcodes.generated";

export interface ProgramFunction {
  nameText: string;
  fileText: string;
  /** Constant indices of the name and the script's name. */
  name: number;
  file: number;
  paramCount: number;
  localCount: number;
  code: number[];
  /** Source line of each instruction (1-based); written into the section (the core's line table). */
  lines: number[];
  /** The debugger's name of each local slot, parameters first ("" for hidden slots); not in the section. */
  localNames: string[];
}

export interface ProgramHandler {
  kind: number;
  arg: number;
  function: number;
  flags: number;
  /** Constant index of the handler's header text, e.g. `on enter sector "hall"`. */
  description: number;
}

export interface Program {
  constants: (number | string)[];
  functions: ProgramFunction[];
  handlers: ProgramHandler[];
  globalCount: number;
  /** The debugger's name of each level global. */
  globalNames: string[];
  /**
   * The string constant of each global's name, written at the section's end (version 3):
   * a script edit while the level plays keeps the globals by name. Empty without globals.
   */
  globalNameConstants: number[];
  /** Constant index of each event's name. */
  events: number[];
  /** The function that sets the level globals, or -1. */
  init: number;
  /** The edge table, 6 numbers per edge (vertex a, vertex b; ax, ay, bx, by in map units): the edges use and cross handlers name. */
  edges: number[];
}

export const SCRIPT_MAGIC = "WWSC";
export const SCRIPT_HEADER_SIZE = 40;
export const SCRIPT_FUNCTION_SIZE = 24;
export const SCRIPT_HANDLER_SIZE = 20;
export const SCRIPT_EDGE_SIZE = 24;

const encoder = new TextEncoder();

export function encodeProgram(p: Program): Uint8Array {
  const strings = p.constants.map((c) => (typeof c === "string" ? encoder.encode(c) : null));
  let constantBytes = 0;
  for (const s of strings) constantBytes += s ? 8 + ((s.length + 3) & ~3) : 12;
  const codeCount = p.functions.reduce((n, f) => n + f.code.length, 0);
  const size =
    SCRIPT_HEADER_SIZE +
    constantBytes +
    4 * p.events.length +
    SCRIPT_FUNCTION_SIZE * p.functions.length +
    SCRIPT_HANDLER_SIZE * p.handlers.length +
    (SCRIPT_EDGE_SIZE / 6) * p.edges.length +
    8 * codeCount +
    4 * p.globalNameConstants.length;
  const bytes = new Uint8Array(size);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < 4; i++) bytes[i] = SCRIPT_MAGIC.charCodeAt(i);
  // Version 1 has no edge table (its last header word is 0); version 2 has one; version 3
  // has one (maybe empty) and the level globals' names at the end.
  const edgeCount = p.edges.length / 6;
  const version = p.globalNameConstants.length ? SCRIPT_LIMITS.versionGlobals : edgeCount ? SCRIPT_LIMITS.versionEdges : SCRIPT_LIMITS.version;
  view.setUint32(4, version, true);
  view.setUint32(8, p.constants.length, true);
  view.setUint32(12, p.events.length, true);
  view.setUint32(16, p.functions.length, true);
  view.setUint32(20, p.handlers.length, true);
  view.setUint32(24, p.globalCount, true);
  view.setUint32(28, codeCount, true);
  view.setInt32(32, p.init, true);
  view.setUint32(36, edgeCount, true);
  let o = SCRIPT_HEADER_SIZE;
  p.constants.forEach((c, i) => {
    const s = strings[i];
    if (s) {
      view.setUint32(o, 1, true);
      view.setUint32(o + 4, s.length, true);
      bytes.set(s, o + 8);
      o += 8 + ((s.length + 3) & ~3);
    } else {
      view.setUint32(o, 0, true);
      view.setFloat64(o + 4, c as number, true);
      o += 12;
    }
  });
  for (const e of p.events) {
    view.setUint32(o, e, true);
    o += 4;
  }
  let codeStart = 0;
  for (const f of p.functions) {
    view.setUint32(o, codeStart, true);
    view.setUint32(o + 4, f.code.length, true);
    view.setUint16(o + 8, f.paramCount, true);
    view.setUint16(o + 10, f.localCount, true);
    view.setUint32(o + 12, f.name, true);
    view.setUint32(o + 16, f.file, true);
    view.setUint32(o + 20, 0, true);
    codeStart += f.code.length;
    o += SCRIPT_FUNCTION_SIZE;
  }
  for (const h of p.handlers) {
    view.setUint32(o, h.kind, true);
    view.setInt32(o + 4, h.arg, true);
    view.setUint32(o + 8, h.function, true);
    view.setUint32(o + 12, h.flags, true);
    view.setUint32(o + 16, h.description, true);
    o += SCRIPT_HANDLER_SIZE;
  }
  for (const c of p.edges) {
    view.setInt32(o, c, true);
    o += 4;
  }
  for (const f of p.functions) {
    for (const word of f.code) {
      view.setUint32(o, word, true);
      o += 4;
    }
  }
  for (const f of p.functions) {
    for (const line of f.lines) {
      view.setUint32(o, line, true);
      o += 4;
    }
  }
  for (const name of p.globalNameConstants) {
    view.setUint32(o, name, true);
    o += 4;
  }
  return bytes;
}
