// The syntax tree of one script (docs/scripting.md). Every node has the span of
// the text it came from, so a diagnostic can point at it.

import type { Span } from "./diagnostics";

export interface Name {
  text: string;
  span: Span;
}

export type Expr =
  | { kind: "number"; value: number; span: Span }
  | { kind: "string"; value: string; span: Span }
  | { kind: "bool"; value: boolean; span: Span }
  | { kind: "none"; span: Span }
  | { kind: "name"; name: Name; span: Span }
  | { kind: "list"; items: Expr[]; span: Span }
  | { kind: "sector"; name: Name; span: Span }
  | { kind: "sectorNumber"; index: number; span: Span; indexSpan: Span }
  | { kind: "tag"; tag: number; span: Span; tagSpan: Span }
  | { kind: "unit"; index: number; span: Span; indexSpan: Span }
  | { kind: "player"; span: Span }
  | { kind: "unary"; op: "-" | "not"; operand: Expr; span: Span }
  | { kind: "binary"; op: BinaryOp; left: Expr; right: Expr; span: Span; opSpan: Span }
  | { kind: "call"; callee: Expr; args: Expr[]; span: Span }
  | { kind: "index"; target: Expr; index: Expr; span: Span }
  | { kind: "error"; span: Span };

/** `edge N` (the level's edge record N) or `edge tag N` (every edge with the tag), in handler headers. */
export type EdgeRef = { kind: "edgeNumber"; index: number; span: Span; indexSpan: Span } | { kind: "edgeTag"; tag: number; span: Span; tagSpan: Span };

export type BinaryOp = "+" | "-" | "*" | "/" | "%" | "==" | "!=" | "<" | "<=" | ">" | ">=" | "and" | "or";

export type WaitTarget =
  | { kind: "ticks"; amount: Expr }
  | { kind: "seconds"; amount: Expr }
  | { kind: "event"; event: Name }
  | { kind: "mover"; sector: Expr; surface: "floor" | "ceiling" }
  | { kind: "arrive"; unit: Expr };

export type Stmt =
  | { kind: "var"; name: Name; init: Expr | null; span: Span }
  | { kind: "assign"; target: Expr; op: "=" | "+=" | "-="; value: Expr; span: Span }
  | { kind: "expr"; expr: Expr; span: Span }
  | { kind: "if"; cond: Expr; then: Block; otherwise: Block | null; span: Span }
  | { kind: "while"; cond: Expr; body: Block; span: Span; keywordSpan: Span }
  | { kind: "forRange"; variable: Name; from: Expr; to: Expr; body: Block; span: Span; keywordSpan: Span }
  | { kind: "forEach"; variable: Name; list: Expr; body: Block; span: Span; keywordSpan: Span }
  | { kind: "return"; value: Expr | null; span: Span }
  | { kind: "break"; span: Span }
  | { kind: "continue"; span: Span }
  | { kind: "wait"; target: WaitTarget; span: Span }
  | { kind: "spawn"; call: Expr; span: Span };

export interface Block {
  stmts: Stmt[];
  span: Span;
}

export type Trigger =
  | { kind: "start" }
  | { kind: "enter" | "leave"; who: "any" | "player" | "unit"; place: Expr }
  | { kind: "use" | "cross"; who: "any" | "player" | "unit"; edge: EdgeRef }
  | { kind: "every"; amount: Expr; unit: "s" | "ticks" }
  | { kind: "event"; event: Name }
  /** A unit reaches its order's goal (arrive) or finds no path to it (fail); `unit` null: any unit. */
  | { kind: "arrive" | "fail"; unit: Extract<Expr, { kind: "unit" }> | null }
  | { kind: "hit" };

export interface Handler {
  kind: "handler";
  trigger: Trigger;
  params: Name[];
  body: Block;
  /** The header, from `on` to the parameters: what a thread started by it is called. */
  headerSpan: Span;
  span: Span;
}

export interface FunctionDecl {
  kind: "function";
  name: Name;
  params: Name[];
  body: Block;
  span: Span;
}

export interface GlobalDecl {
  kind: "global";
  name: Name;
  init: Expr | null;
  span: Span;
}

export type Item = Handler | FunctionDecl | GlobalDecl;

export interface Script {
  file: string;
  source: string;
  items: Item[];
}
