// What the script editor knows about the language, without CodeMirror: the
// highlighting tokens of a line (from the compiler's own lexer, so the colours
// never disagree with the compiler), completions at a position, and hover docs.
// Every token of the language lies within one line (strings and comments end
// at the line's end), so a line is tokenized on its own.

import { KEYWORDS, lex } from "../script/lexer";
import type { LevelNames } from "../script/index";
import { BUILTINS } from "../script/opcodes.generated";

export type TokenStyle = "keyword" | "builtin" | "atom" | "number" | "string" | "comment" | "operator" | "bracket" | "variable";

export interface LineToken {
  /** Offsets within the line. */
  start: number;
  end: number;
  style: TokenStyle;
}

const ATOMS = new Set(["true", "false", "none", "player"]);
const BUILTIN_NAMES = new Set(["raise", ...BUILTINS.map((b) => b.name)]);

/** The highlighting tokens of one line, in order; whitespace is not covered. */
export function lineTokens(line: string): LineToken[] {
  const out: LineToken[] = [];
  const tokens = lex(line, "", []);
  let covered = 0;
  for (const token of tokens) {
    // The lexer skips comments: a "//" in the gap before a token (or at the end) starts one that runs to the line's end.
    const comment = line.indexOf("//", covered);
    if (comment >= 0 && comment < token.span.start) {
      out.push({ start: comment, end: line.length, style: "comment" });
      return out;
    }
    if (token.kind === "eof") break;
    out.push({ start: token.span.start, end: token.span.end, style: styleOf(token.kind, token.text) });
    covered = token.span.end;
  }
  return out;
}

function styleOf(kind: string, text: string): TokenStyle {
  switch (kind) {
    case "keyword":
      return ATOMS.has(text) ? "atom" : "keyword";
    case "number":
    case "duration":
      return "number";
    case "string":
      return "string";
    case "ident":
      return BUILTIN_NAMES.has(text) ? "builtin" : "variable";
    default:
      return "([{}])".includes(text) ? "bracket" : "operator";
  }
}

// ---- built-in docs ----

export interface BuiltinDoc {
  name: string;
  /** "move(unit, x, y)": the doc string up to its first ": ". */
  signature: string;
  /** The whole doc string (X-macro WW_SCRIPT_BUILTINS in core-wasm/include/ww/script.h). */
  doc: string;
}

/** `raise` compiles to its own opcode (RAISE), not a call of the built-in table, so its doc is here. */
const RAISE_DOC = 'raise("name", args...): raises a custom event: starts its handlers and wakes its waiters, in this tick';

export const BUILTIN_DOCS: readonly BuiltinDoc[] = [...BUILTINS, { name: "raise", doc: RAISE_DOC }].map(({ name, doc }) => {
  const colon = doc.indexOf(": ");
  return { name, signature: colon > 0 ? doc.slice(0, colon) : doc, doc };
});

/** One line on each keyword, for completion and hover (docs/scripting.md has the long form). */
export const KEYWORD_DOCS: Readonly<Record<string, string>> = {
  on: 'on EVENT { ... }: a handler; a thread runs it each time the event happens (on start, on enter sector "name", on every 2s, on event "name")',
  fn: "fn name(params) { ... }: a function; it may wait, and `spawn` runs it as a thread",
  var: "var name = value: a local of the block, or a level global at a script's top level",
  if: "if condition { ... } else { ... }",
  else: "else { ... } or else if condition { ... }",
  while: "while condition { ... }: a loop (give it a wait, or it is stopped as a runaway)",
  for: "for i in a..b { ... } (b excluded) or for x in list { ... }",
  in: "for x in list, for i in a..b",
  return: "return [value]: leaves the function",
  break: "break: leaves the innermost loop",
  continue: "continue: the next turn of the innermost loop",
  wait: 'wait 2s, wait 30 ticks, wait until event "name", wait until SECTOR floor stops, wait until UNIT arrives',
  until: 'wait until event "name" / SECTOR floor stops / SECTOR ceiling stops / UNIT arrives',
  spawn: "spawn f(args): starts f as a new thread; this one goes on at once",
  true: "the boolean true",
  false: "the boolean false",
  none: "no value: what a function without return returns",
  and: "a and b: b only when a is true",
  or: "a or b: b only when a is false",
  not: "not a: true when a is false or none",
  sector: 'sector "name": the sector with that name (checked against the level)',
  tag: "tag N: the list of sectors with tag N",
  unit: "unit N: the level's unit N (numbered from 0 in the level's order); in a header, only units",
  player: "the player reference; in a header (on player enter ...), only the player",
  event: 'event "name": a custom event, raised by raise("name", args...)',
};

// ---- what the scripts declare ----

export interface ScriptNames {
  /** Functions: name and parameter list as written. */
  functions: { name: string; params: string }[];
  /** Names given by `var`, function parameters and handler parameters. */
  variables: string[];
  /** Custom events raised or waited for. */
  events: string[];
}

/** The functions, variables and events the scripts declare or use (by their tokens; a broken script still gives its names). */
export function scriptNames(sources: readonly string[]): ScriptNames {
  const functions = new Map<string, string>();
  const variables = new Set<string>();
  const events = new Set<string>();
  for (const source of sources) {
    const tokens = lex(source, "", []);
    for (let i = 0; i < tokens.length; i++) {
      const t = tokens[i];
      const next = tokens[i + 1];
      if (t.kind === "keyword" && t.text === "fn" && next?.kind === "ident") {
        const params: string[] = [];
        if (tokens[i + 2]?.text === "(") {
          for (let j = i + 3; j < tokens.length && tokens[j].text !== ")" && tokens[j].kind !== "eof"; j++) {
            if (tokens[j].kind === "ident") params.push(tokens[j].text);
          }
        }
        if (!functions.has(next.text)) functions.set(next.text, params.join(", "));
        params.forEach((p) => variables.add(p));
      } else if (t.kind === "keyword" && (t.text === "var" || t.text === "for") && next?.kind === "ident") variables.add(next.text);
      else if (t.kind === "keyword" && t.text === "event" && next?.kind === "string" && next.text) events.add(next.text);
      else if (t.kind === "ident" && t.text === "raise" && next?.text === "(" && tokens[i + 2]?.kind === "string" && tokens[i + 2].text) {
        events.add(tokens[i + 2].text);
      } else if (t.text === ")" && next?.text === "{") {
        // A handler's parameters: `on ... (who) {`.
        for (let j = i - 1; j >= 0 && tokens[j].text !== "("; j--) if (tokens[j].kind === "ident") variables.add(tokens[j].text);
      }
    }
  }
  for (const f of functions.keys()) variables.delete(f);
  return { functions: [...functions].map(([name, params]) => ({ name, params })), variables: [...variables], events: [...events] };
}

// ---- completion ----

export type CompletionKind = "keyword" | "function" | "variable" | "constant" | "text" | "enum";

export interface CompletionOption {
  label: string;
  type: CompletionKind;
  detail?: string;
  info?: string;
  /** The text inserted, when it is not the label. */
  apply?: string;
}

export interface CompletionAnswer {
  /** Where the completed word starts (offset in the text). */
  from: number;
  options: CompletionOption[];
}

export interface CompletionLevel {
  names: LevelNames;
  /** A line on a sector for the completion's info ("sector 3: floor 0, ceiling 128"). */
  describeSector?(index: number): string;
}

/**
 * The completions at `pos` in `text` (the script being edited), given the
 * level's names and what all the level's scripts declare. `explicit` is a
 * request by key (Ctrl+Space): it lists even where nothing is typed yet.
 * Null when nothing fits.
 */
export function completionsAt(text: string, pos: number, level: CompletionLevel, declared: ScriptNames, explicit = false): CompletionAnswer | null {
  const lineStart = text.lastIndexOf("\n", pos - 1) + 1;
  const before = text.slice(lineStart, pos);
  const after = text.slice(pos, pos + 1);
  const tokens = lineTokens(before);
  const last = tokens.at(-1);
  if (last?.style === "comment" && last.end === before.length) return null;
  // In a string: sector names after `sector`, events after `event` and `raise(`, otherwise both.
  const open = openString(before);
  if (open >= 0) {
    const previous = lex(before.slice(0, open), "", []).filter((t) => t.kind !== "eof");
    const p1 = previous.at(-1)?.text;
    const p2 = previous.at(-2)?.text;
    const close = after === '"' ? "" : '"';
    const sectors = [...level.names.sectors].map(([name, index]) => ({
      label: name,
      type: "constant" as const,
      detail: `sector ${index}`,
      info: level.describeSector?.(index),
      apply: name + close,
    }));
    const events = declared.events.map((name) => ({ label: name, type: "enum" as const, detail: "event", apply: name + close }));
    const options = p1 === "sector" ? sectors : p1 === "event" || (p1 === "(" && p2 === "raise") ? events : [...sectors, ...events];
    return options.length ? { from: lineStart + open + 1, options } : null;
  }
  // A number after `tag` or `unit`.
  const numbered = /\b(tag|unit)\s+(\d*)$/.exec(before);
  if (numbered) {
    const from = pos - numbered[2].length;
    if (numbered[1] === "tag") {
      const options = [...level.names.tags].map(([tag, sectors]) => ({
        label: String(tag),
        type: "constant" as const,
        detail: `${sectors.length} sector${sectors.length === 1 ? "" : "s"}`,
        info: sectors.map((s) => (level.describeSector ? level.describeSector(s) : `sector ${s}`)).join("\n"),
      }));
      return options.length ? { from, options } : null;
    }
    const options = Array.from({ length: level.names.unitCount }, (_, i) => ({ label: String(i), type: "constant" as const, detail: `unit ${i}` }));
    return options.length ? { from, options } : null;
  }
  const word = /[A-Za-z_][A-Za-z0-9_]*$/.exec(before);
  if (!word && !explicit) return null;
  if (word && /[0-9]$/.test(before.slice(0, before.length - word[0].length))) return null;
  const options: CompletionOption[] = [
    ...[...KEYWORDS].map((k) => ({ label: k, type: "keyword" as const, info: KEYWORD_DOCS[k] })),
    ...BUILTIN_DOCS.map((b) => ({ label: b.name, type: "function" as const, detail: b.signature, info: b.doc })),
    ...declared.functions.map((f) => ({ label: f.name, type: "function" as const, detail: `fn ${f.name}(${f.params})` })),
    ...declared.variables.map((v) => ({ label: v, type: "variable" as const })),
  ];
  return { from: pos - (word?.[0].length ?? 0), options };
}

/** The offset of the quote that opens an unterminated string at the end of `line`, or -1. */
function openString(line: string): number {
  let open = -1;
  for (let i = 0; i < line.length; i++) {
    const c = line[i];
    if (open < 0) {
      if (c === "/" && line[i + 1] === "/") return -1;
      if (c === '"') open = i;
    } else if (c === "\\") i++;
    else if (c === '"') open = -1;
  }
  return open;
}

// ---- hover ----

export interface HoverAnswer {
  from: number;
  to: number;
  title: string;
  doc: string;
  /** The sector a `sector "name"` names (the map shows it while the doc is up). */
  sector?: number;
}

/** The doc of what is under `pos`: a built-in, a keyword, or a sector name after `sector`. */
export function hoverAt(text: string, pos: number, level: CompletionLevel): HoverAnswer | null {
  const lineStart = text.lastIndexOf("\n", pos - 1) + 1;
  let lineEnd = text.indexOf("\n", pos);
  if (lineEnd < 0) lineEnd = text.length;
  const line = text.slice(lineStart, lineEnd);
  const at = pos - lineStart;
  const tokens = lex(line, "", []);
  const index = tokens.findIndex((t) => t.kind !== "eof" && t.span.start <= at && at < t.span.end);
  if (index < 0) return null;
  const token = tokens[index];
  const range = { from: lineStart + token.span.start, to: lineStart + token.span.end };
  if (token.kind === "ident") {
    const builtin = BUILTIN_DOCS.find((b) => b.name === token.text);
    return builtin ? { ...range, title: builtin.signature, doc: builtin.doc } : null;
  }
  if (token.kind === "keyword") return { ...range, title: token.text, doc: KEYWORD_DOCS[token.text] ?? "" };
  if (token.kind === "string" && tokens[index - 1]?.text === "sector") {
    const sector = level.names.sectors.get(token.text);
    if (sector === undefined) return null;
    return { ...range, title: `sector "${token.text}"`, doc: level.describeSector ? level.describeSector(sector) : `sector ${sector}`, sector };
  }
  return null;
}

// ---- handlers on the map ----

/**
 * The sectors some handler wakes on (`on ... sector "name"`, `on ... tag N`),
 * ascending, from the scripts' tokens (a script with errors still marks its
 * handlers). A name belongs to its first sector, as the compiler resolves it.
 */
export function handlerSectors(sources: readonly string[], names: Pick<LevelNames, "sectors" | "tags">): number[] {
  return handlerTargets(sources).resolve(names);
}

/** The sector names and tags handlers wake on: lexed once per set of sources, resolved against each version of the level. */
export interface HandlerTargets {
  resolve(names: Pick<LevelNames, "sectors" | "tags">): number[];
}

export function handlerTargets(sources: readonly string[]): HandlerTargets {
  const named = new Set<string>(),
    tagged = new Set<number>();
  for (const source of sources) {
    const tokens = lex(source, "", []);
    for (let i = 0; i < tokens.length; i++) {
      if (tokens[i].kind !== "keyword" || tokens[i].text !== "on") continue;
      for (let j = i + 1; j < tokens.length - 1 && tokens[j].text !== "{" && tokens[j].text !== "(" && tokens[j].kind !== "eof"; j++) {
        const next = tokens[j + 1];
        if (tokens[j].text === "sector" && next.kind === "string") named.add(next.text);
        else if (tokens[j].text === "tag" && next.kind === "number") tagged.add(next.value ?? -1);
      }
    }
  }
  return {
    resolve(names) {
      const found = new Set<number>();
      for (const name of named) {
        const index = names.sectors.get(name);
        if (index !== undefined) found.add(index);
      }
      for (const tag of tagged) for (const index of names.tags.get(tag) ?? []) found.add(index);
      return [...found].sort((a, b) => a - b);
    },
  };
}
