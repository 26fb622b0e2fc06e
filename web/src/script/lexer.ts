// Tokens of the script language (docs/scripting.md). The lexer never throws: a
// character it cannot read becomes an S0101 diagnostic and is skipped, an
// unterminated string S0102, a malformed number S0103.

import type { Diagnostic, Span } from "./diagnostics";
import { diagnostic } from "./diagnostics";

export type TokenKind = "number" | "duration" | "string" | "ident" | "keyword" | "punct" | "eof";

export interface Token {
  kind: TokenKind;
  /** The text as written (for strings: the decoded value). */
  text: string;
  span: Span;
  /** number and duration: the value; duration: in its unit. */
  value?: number;
  /** duration: "s" or "ticks". */
  unit?: "s" | "ticks";
}

export const KEYWORDS = new Set([
  "on",
  "fn",
  "var",
  "if",
  "else",
  "while",
  "for",
  "in",
  "return",
  "break",
  "continue",
  "wait",
  "until",
  "spawn",
  "edge",
  "true",
  "false",
  "none",
  "and",
  "or",
  "not",
  "sector",
  "tag",
  "unit",
  "player",
  "event",
]);

// Longest first, so "==" wins over "=".
const PUNCTUATION = ["..", "==", "!=", "<=", ">=", "+=", "-=", "(", ")", "{", "}", "[", "]", ",", "+", "-", "*", "/", "%", "<", ">", "="];

export function lex(source: string, file: string, diagnostics: Diagnostic[]): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  const n = source.length;
  while (i < n) {
    const c = source[i];
    if (c === " " || c === "\t" || c === "\r" || c === "\n") {
      i++;
      continue;
    }
    if (c === "/" && source[i + 1] === "/") {
      while (i < n && source[i] !== "\n") i++;
      continue;
    }
    const start = i;
    if (isDigit(c)) {
      i = lexNumber(source, i, file, tokens, diagnostics);
      continue;
    }
    if (isIdentStart(c)) {
      while (i < n && isIdentPart(source[i])) i++;
      const text = source.slice(start, i);
      tokens.push({ kind: KEYWORDS.has(text) ? "keyword" : "ident", text, span: { start, end: i } });
      continue;
    }
    if (c === '"') {
      i = lexString(source, i, file, tokens, diagnostics);
      continue;
    }
    const punct = PUNCTUATION.find((p) => source.startsWith(p, i));
    if (punct) {
      i += punct.length;
      tokens.push({ kind: "punct", text: punct, span: { start, end: i } });
      continue;
    }
    const code = source.codePointAt(i) ?? 0;
    const width = code > 0xffff ? 2 : 1;
    diagnostics.push(
      diagnostic("S0101", file, { start, end: i + width }, `unexpected character \`${source.slice(i, i + width)}\``, {
        label: "not part of the language",
        help: c === "'" ? 'strings are written in double quotes: "like this"' : undefined,
      }),
    );
    i += width;
  }
  tokens.push({ kind: "eof", text: "", span: { start: n, end: n } });
  return tokens;
}

function lexNumber(source: string, start: number, file: string, tokens: Token[], diagnostics: Diagnostic[]): number {
  let i = start;
  const n = source.length;
  while (i < n && isDigit(source[i])) i++;
  // "1..5" is a range: the dot belongs to "..".
  if (source[i] === "." && source[i + 1] !== "." && isDigit(source[i + 1] ?? "")) {
    i++;
    while (i < n && isDigit(source[i])) i++;
  }
  const numberEnd = i;
  const value = Number(source.slice(start, numberEnd));
  if (i < n && isIdentPart(source[i])) {
    let j = i;
    while (j < n && isIdentPart(source[j])) j++;
    const suffix = source.slice(i, j);
    if (suffix === "s") {
      tokens.push({ kind: "duration", text: source.slice(start, j), span: { start, end: j }, value, unit: "s" });
      return j;
    }
    diagnostics.push(
      diagnostic("S0103", file, { start, end: j }, `malformed number \`${source.slice(start, j)}\``, {
        label: `\`${suffix}\` is not a unit`,
        help: "durations are written `2s` or `30 ticks`; names cannot start with a digit",
      }),
    );
    tokens.push({ kind: "number", text: source.slice(start, j), span: { start, end: j }, value });
    return j;
  }
  if (source[i] === "." && isDigit(source[i + 1] ?? "") === false && source[i + 1] !== ".") {
    diagnostics.push(
      diagnostic("S0103", file, { start, end: i + 1 }, `malformed number \`${source.slice(start, i + 1)}\``, {
        label: "a digit must follow the point",
        help: `write \`${source.slice(start, i)}\` or \`${source.slice(start, i)}.0\``,
      }),
    );
    i++;
  }
  tokens.push({ kind: "number", text: source.slice(start, numberEnd), span: { start, end: i }, value });
  return i;
}

function lexString(source: string, start: number, file: string, tokens: Token[], diagnostics: Diagnostic[]): number {
  let i = start + 1;
  const n = source.length;
  let value = "";
  while (i < n && source[i] !== '"' && source[i] !== "\n") {
    if (source[i] === "\\" && i + 1 < n) {
      const e = source[i + 1];
      value += e === "n" ? "\n" : e === "t" ? "\t" : e;
      i += 2;
      continue;
    }
    value += source[i];
    i++;
  }
  if (source[i] !== '"') {
    diagnostics.push(
      diagnostic("S0102", file, { start, end: i }, "unterminated string", {
        label: "this string has no closing quote",
        help: 'close it with `"` on the same line',
      }),
    );
    tokens.push({ kind: "string", text: value, span: { start, end: i } });
    return i;
  }
  tokens.push({ kind: "string", text: value, span: { start, end: i + 1 } });
  return i + 1;
}

function isDigit(c: string): boolean {
  return c >= "0" && c <= "9";
}

function isIdentStart(c: string): boolean {
  return (c >= "a" && c <= "z") || (c >= "A" && c <= "Z") || c === "_";
}

function isIdentPart(c: string): boolean {
  return isIdentStart(c) || isDigit(c);
}
