// Recursive-descent parser with error recovery: a syntax error is reported
// (S0104, S0105) and the parser skips to the start of the next statement or item,
// so one compile reports every independent mistake. It never throws.

import type { Block, EdgeRef, Expr, FunctionDecl, GlobalDecl, Handler, Item, Name, Script, Stmt, Trigger, WaitTarget } from "./ast";
import type { Diagnostic, Span } from "./diagnostics";
import { diagnostic } from "./diagnostics";
import { lex, type Token } from "./lexer";

const ITEM_START = new Set(["on", "fn"]);

class ParseError extends Error {}

export function parse(source: string, file: string, diagnostics: Diagnostic[]): Script {
  const tokens = lex(source, file, diagnostics);
  return new Parser(source, file, tokens, diagnostics).script();
}

class Parser {
  private pos = 0;

  constructor(
    private readonly source: string,
    private readonly file: string,
    private readonly tokens: Token[],
    private readonly diagnostics: Diagnostic[],
  ) {}

  script(): Script {
    const items: Item[] = [];
    while (!this.at("eof")) {
      const before = this.pos;
      try {
        items.push(this.item());
      } catch (e) {
        if (!(e instanceof ParseError)) throw e;
        this.syncItem();
      }
      if (this.pos === before) this.pos++;
    }
    return { file: this.file, source: this.source, items };
  }

  // ---- items ----

  private item(): Item {
    const t = this.peek();
    if (this.isKeyword("on")) return this.handler();
    if (this.isKeyword("fn")) return this.functionDecl();
    if (this.isKeyword("var")) return this.globalDecl();
    throw this.expected("`on`, `fn` or `var` at the top level", t, "handlers, functions and level globals live at the top level; statements go inside them");
  }

  private handler(): Handler {
    const on = this.next();
    const trigger = this.trigger();
    const params = this.check("(") ? this.params() : [];
    const headerSpan = { start: on.span.start, end: this.prev().span.end };
    const body = this.block();
    return { kind: "handler", trigger, params, body, headerSpan, span: { start: on.span.start, end: body.span.end } };
  }

  private trigger(): Trigger {
    const t = this.peek();
    if (t.kind === "ident" && t.text === "start") {
      this.next();
      return { kind: "start" };
    }
    if (t.kind === "ident" && t.text === "every") {
      this.next();
      const amount = this.expression();
      if (amount.kind === "number" && this.peek().kind === "ident" && (this.peek().text === "ticks" || this.peek().text === "tick")) {
        this.next();
        return { kind: "every", amount, unit: "ticks" };
      }
      if (amount.kind === "number" && this.durationSeconds.has(amount)) return { kind: "every", amount, unit: "s" };
      throw this.expected("a duration such as `2s` or `30 ticks`", this.peek());
    }
    if (this.isKeyword("event")) {
      this.next();
      return { kind: "event", event: this.stringName("the event's name in quotes") };
    }
    let who: "any" | "player" | "unit" = "any";
    if (this.isKeyword("player")) {
      this.next();
      who = "player";
    } else if (this.isKeyword("unit")) {
      this.next();
      who = "unit";
    }
    const verb = this.peek();
    if (verb.kind === "ident" && (verb.text === "enter" || verb.text === "enters" || verb.text === "leave" || verb.text === "leaves")) {
      this.next();
      const place = this.placeExpr();
      return { kind: verb.text.startsWith("enter") ? "enter" : "leave", who, place };
    }
    if (verb.kind === "ident" && (verb.text === "use" || verb.text === "uses" || verb.text === "cross" || verb.text === "crosses")) {
      this.next();
      const use = verb.text.startsWith("use");
      if (use && who === "unit") throw this.fail(verb.span, "units do not use edges", "only the player uses", "write `on use edge ...` (the player's use key)");
      return { kind: use ? "use" : "cross", who, edge: this.edgeRef() };
    }
    if (verb.kind === "ident" && ["arrive", "arrives", "fail", "fails"].includes(verb.text)) {
      this.next();
      if (who === "player")
        throw this.fail(verb.span, "the player has no orders", "only units arrive or fail", "write `on unit arrives` or `on arrive unit 3`");
      const unit = this.isKeyword("unit") ? this.primary() : null;
      return { kind: verb.text.startsWith("arrive") ? "arrive" : "fail", unit: unit?.kind === "unit" ? unit : null };
    }
    if (verb.kind === "ident" && (verb.text === "hit" || verb.text === "hits") && who === "any") {
      this.next();
      return { kind: "hit" };
    }
    throw this.expected(
      "`start`, `enter`, `leave`, `use`, `cross`, `arrive`, `fail`, `hit`, `every` or `event`",
      verb,
      'for example `on enter sector "hall" { ... }`',
    );
  }

  private edgeRef(): EdgeRef {
    if (!this.isKeyword("edge")) throw this.expected("`edge N` or `edge tag N`", this.peek(), "edges are named by their number in the level or by their tag");
    const edge = this.next();
    const isTag = this.isKeyword("tag");
    if (isTag) this.next();
    const n = this.peek();
    if (n.kind !== "number" || !Number.isInteger(n.value) || (n.value ?? 0) < 0)
      throw this.expected(
        isTag ? "a tag number" : "an edge number",
        n,
        isTag ? "write `edge tag 3`" : "edges are numbered from 0 in the level's order: `edge 12`",
      );
    this.next();
    const span = { start: edge.span.start, end: n.span.end };
    return isTag ? { kind: "edgeTag", tag: n.value ?? 0, span, tagSpan: n.span } : { kind: "edgeNumber", index: n.value ?? 0, span, indexSpan: n.span };
  }

  private placeExpr(): Expr {
    if (this.isKeyword("sector") || this.isKeyword("tag")) return this.primary();
    throw this.expected('`sector "name"` or `tag N`', this.peek());
  }

  private functionDecl(): FunctionDecl {
    const fn = this.next();
    const name = this.name("the function's name");
    const params = this.params();
    const body = this.block();
    return { kind: "function", name, params, body, span: { start: fn.span.start, end: body.span.end } };
  }

  private globalDecl(): GlobalDecl {
    const v = this.next();
    const name = this.name("a variable name");
    let init: Expr | null = null;
    if (this.match("=")) init = this.expression();
    this.endOfStatement();
    return { kind: "global", name, init, span: { start: v.span.start, end: this.prev().span.end } };
  }

  private params(): Name[] {
    this.expect("(");
    const params: Name[] = [];
    if (!this.check(")")) {
      do params.push(this.name("a parameter name"));
      while (this.match(","));
    }
    this.expect(")");
    return params;
  }

  // ---- statements ----

  private block(): Block {
    const open = this.expect("{");
    const stmts: Stmt[] = [];
    while (!this.check("}")) {
      if (this.at("eof")) {
        this.report(
          diagnostic("S0105", this.file, this.peek().span, "unclosed block: expected `}`", {
            label: "the script ends here",
            secondary: [{ span: open.span, message: "this `{` is never closed" }],
            help: "add `}` after the block's last statement",
          }),
        );
        throw new ParseError();
      }
      if (ITEM_START.has(this.peek().text) && this.peek().kind === "keyword") {
        this.report(
          diagnostic("S0105", this.file, this.peek().span, "unclosed block: expected `}`", {
            label: "a new handler or function starts here",
            secondary: [{ span: open.span, message: "this `{` is never closed" }],
            help: "add `}` before this line",
          }),
        );
        return { stmts, span: { start: open.span.start, end: this.prev().span.end } };
      }
      const before = this.pos;
      try {
        stmts.push(this.statement());
      } catch (e) {
        if (!(e instanceof ParseError)) throw e;
        this.syncStatement(before);
      }
      if (this.pos === before) this.pos++;
    }
    const close = this.next();
    return { stmts, span: { start: open.span.start, end: close.span.end } };
  }

  private statement(): Stmt {
    const t = this.peek();
    if (t.kind === "keyword") {
      switch (t.text) {
        case "var": {
          this.next();
          const name = this.name("a variable name");
          const init = this.match("=") ? this.expression() : null;
          this.endOfStatement();
          return { kind: "var", name, init, span: this.from(t) };
        }
        case "if":
          return this.ifStatement();
        case "while": {
          this.next();
          const cond = this.expression();
          const body = this.block();
          return { kind: "while", cond, body, span: this.from(t), keywordSpan: t.span };
        }
        case "for":
          return this.forStatement();
        case "return": {
          this.next();
          const value = this.onNewLine() || this.check("}") ? null : this.expression();
          this.endOfStatement();
          return { kind: "return", value, span: this.from(t) };
        }
        case "break":
        case "continue":
          this.next();
          this.endOfStatement();
          return { kind: t.text, span: t.span };
        case "wait": {
          this.next();
          const target = this.waitTarget();
          this.endOfStatement();
          return { kind: "wait", target, span: this.from(t) };
        }
        case "spawn": {
          this.next();
          const call = this.expression();
          if (call.kind !== "call")
            throw this.fail(call.span, "expected a call after `spawn`", "a new thread starts with a call", "write `spawn name(arguments)`");
          this.endOfStatement();
          return { kind: "spawn", call, span: this.from(t) };
        }
      }
    }
    const expr = this.expression();
    const op = this.peek();
    if (op.kind === "punct" && (op.text === "=" || op.text === "+=" || op.text === "-=")) {
      this.next();
      const value = this.expression();
      this.endOfStatement();
      return { kind: "assign", target: expr, op: op.text, value, span: this.from(t) };
    }
    this.endOfStatement();
    return { kind: "expr", expr, span: this.from(t) };
  }

  private ifStatement(): Stmt {
    const t = this.next();
    const cond = this.expression();
    const then = this.block();
    let otherwise: Block | null = null;
    if (this.isKeyword("else")) {
      this.next();
      if (this.isKeyword("if")) {
        const nested = this.ifStatement();
        otherwise = { stmts: [nested], span: nested.span };
      } else otherwise = this.block();
    }
    return { kind: "if", cond, then, otherwise, span: this.from(t) };
  }

  private forStatement(): Stmt {
    const t = this.next();
    const variable = this.name("the loop variable's name");
    if (!this.isKeyword("in")) throw this.expected("`in`", this.peek(), "write `for i in 0..10 { ... }` or `for x in list { ... }`");
    this.next();
    const first = this.expression();
    if (this.match("..")) {
      const to = this.expression();
      const body = this.block();
      return { kind: "forRange", variable, from: first, to, body, span: this.from(t), keywordSpan: t.span };
    }
    const body = this.block();
    return { kind: "forEach", variable, list: first, body, span: this.from(t), keywordSpan: t.span };
  }

  private waitTarget(): WaitTarget {
    if (this.isKeyword("until")) {
      this.next();
      if (this.isKeyword("event")) {
        this.next();
        return { kind: "event", event: this.stringName("the event's name in quotes") };
      }
      const subject = this.expression();
      const word = this.peek();
      if (word.kind === "ident" && (word.text === "floor" || word.text === "ceiling")) {
        this.next();
        const stops = this.peek();
        if (stops.kind !== "ident" || stops.text !== "stops") throw this.expected("`stops`", stops);
        this.next();
        return { kind: "mover", sector: subject, surface: word.text };
      }
      if (word.kind === "ident" && word.text === "arrives") {
        this.next();
        return { kind: "arrive", unit: subject };
      }
      throw this.expected('`event "name"`, `SECTOR floor stops`, `SECTOR ceiling stops` or `UNIT arrives`', word);
    }
    const amount = this.expression();
    if (amount.kind === "number" && this.durationSeconds.has(amount)) return { kind: "seconds", amount };
    const word = this.peek();
    if (word.kind === "ident" && (word.text === "ticks" || word.text === "tick")) {
      this.next();
      return { kind: "ticks", amount };
    }
    if (word.kind === "ident" && (word.text === "s" || word.text === "seconds" || word.text === "second")) {
      this.next();
      return { kind: "seconds", amount };
    }
    throw this.fail(
      this.onNewLine() ? amount.span : word.span,
      "expected a unit after the wait's amount",
      "`ticks` or `seconds` expected",
      "write `wait 2s`, `wait 30 ticks` or `wait n seconds`",
    );
  }

  // ---- expressions ----

  /** Number literals that were written as durations (`2s`). */
  private readonly durationSeconds = new WeakSet<Expr>();

  expression(): Expr {
    return this.or();
  }

  private or(): Expr {
    let left = this.and();
    while (this.isKeyword("or")) {
      const op = this.next();
      const right = this.and();
      left = { kind: "binary", op: "or", left, right, span: { start: left.span.start, end: right.span.end }, opSpan: op.span };
    }
    return left;
  }

  private and(): Expr {
    let left = this.not();
    while (this.isKeyword("and")) {
      const op = this.next();
      const right = this.not();
      left = { kind: "binary", op: "and", left, right, span: { start: left.span.start, end: right.span.end }, opSpan: op.span };
    }
    return left;
  }

  private not(): Expr {
    if (this.isKeyword("not")) {
      const t = this.next();
      const operand = this.not();
      return { kind: "unary", op: "not", operand, span: { start: t.span.start, end: operand.span.end } };
    }
    return this.comparison();
  }

  private comparison(): Expr {
    let left = this.additive();
    for (;;) {
      const t = this.peek();
      if (t.kind !== "punct" || !["==", "!=", "<", "<=", ">", ">="].includes(t.text)) return left;
      this.next();
      const right = this.additive();
      left = { kind: "binary", op: t.text as "==", left, right, span: { start: left.span.start, end: right.span.end }, opSpan: t.span };
    }
  }

  private additive(): Expr {
    let left = this.multiplicative();
    for (;;) {
      const t = this.peek();
      if (t.kind !== "punct" || (t.text !== "+" && t.text !== "-")) return left;
      this.next();
      const right = this.multiplicative();
      left = { kind: "binary", op: t.text, left, right, span: { start: left.span.start, end: right.span.end }, opSpan: t.span };
    }
  }

  private multiplicative(): Expr {
    let left = this.unary();
    for (;;) {
      const t = this.peek();
      if (t.kind !== "punct" || (t.text !== "*" && t.text !== "/" && t.text !== "%")) return left;
      this.next();
      const right = this.unary();
      left = { kind: "binary", op: t.text, left, right, span: { start: left.span.start, end: right.span.end }, opSpan: t.span };
    }
  }

  private unary(): Expr {
    if (this.check("-")) {
      const t = this.next();
      const operand = this.unary();
      return { kind: "unary", op: "-", operand, span: { start: t.span.start, end: operand.span.end } };
    }
    return this.postfix();
  }

  private postfix(): Expr {
    let expr = this.primary();
    for (;;) {
      // A call or an index must start on the callee's line (statements end at newlines).
      if (this.check("(") && !this.onNewLine()) {
        this.next();
        const args: Expr[] = [];
        if (!this.check(")")) {
          do args.push(this.expression());
          while (this.match(","));
        }
        const close = this.expect(")");
        expr = { kind: "call", callee: expr, args, span: { start: expr.span.start, end: close.span.end } };
      } else if (this.check("[") && !this.onNewLine()) {
        this.next();
        const index = this.expression();
        const close = this.expect("]");
        expr = { kind: "index", target: expr, index, span: { start: expr.span.start, end: close.span.end } };
      } else return expr;
    }
  }

  private primary(): Expr {
    const t = this.peek();
    switch (t.kind) {
      case "number":
        this.next();
        return { kind: "number", value: t.value ?? 0, span: t.span };
      case "duration": {
        this.next();
        const e: Expr = { kind: "number", value: t.value ?? 0, span: t.span };
        this.durationSeconds.add(e);
        return e;
      }
      case "string":
        this.next();
        return { kind: "string", value: t.text, span: t.span };
      case "ident":
        this.next();
        return { kind: "name", name: { text: t.text, span: t.span }, span: t.span };
      case "keyword":
        switch (t.text) {
          case "true":
          case "false":
            this.next();
            return { kind: "bool", value: t.text === "true", span: t.span };
          case "none":
            this.next();
            return { kind: "none", span: t.span };
          case "player":
            this.next();
            return { kind: "player", span: t.span };
          case "sector": {
            this.next();
            const n = this.peek();
            if (n.kind === "number" && Number.isInteger(n.value) && (n.value ?? 0) >= 0) {
              this.next();
              return { kind: "sectorNumber", index: n.value ?? 0, span: { start: t.span.start, end: n.span.end }, indexSpan: n.span };
            }
            const name = this.stringName('the sector\'s name in quotes, as in `sector "hall"`');
            return { kind: "sector", name, span: { start: t.span.start, end: name.span.end } };
          }
          case "tag":
          case "unit": {
            this.next();
            const n = this.peek();
            if (n.kind !== "number" || !Number.isInteger(n.value) || (n.value ?? 0) < 0)
              throw this.expected(
                t.text === "tag" ? "a tag number" : "a unit number",
                n,
                t.text === "tag" ? "write `tag 3`" : "units are numbered in the level's order from 0: `unit 0`",
              );
            this.next();
            const span = { start: t.span.start, end: n.span.end };
            return t.text === "tag"
              ? { kind: "tag", tag: n.value ?? 0, span, tagSpan: n.span }
              : { kind: "unit", index: n.value ?? 0, span, indexSpan: n.span };
          }
        }
        break;
      case "punct":
        if (t.text === "(") {
          this.next();
          const inner = this.expression();
          this.expect(")");
          return inner;
        }
        if (t.text === "[") {
          this.next();
          const items: Expr[] = [];
          if (!this.check("]")) {
            do items.push(this.expression());
            while (this.match(","));
          }
          const close = this.expect("]");
          return { kind: "list", items, span: { start: t.span.start, end: close.span.end } };
        }
    }
    throw this.expected("an expression", t);
  }

  // ---- tokens ----

  private peek(): Token {
    return this.tokens[this.pos];
  }

  private prev(): Token {
    return this.tokens[Math.max(0, this.pos - 1)];
  }

  private next(): Token {
    const t = this.tokens[this.pos];
    if (t.kind !== "eof") this.pos++;
    return t;
  }

  private at(kind: Token["kind"]): boolean {
    return this.peek().kind === kind;
  }

  private check(punct: string): boolean {
    const t = this.peek();
    return t.kind === "punct" && t.text === punct;
  }

  private isKeyword(word: string): boolean {
    const t = this.peek();
    return t.kind === "keyword" && t.text === word;
  }

  private match(punct: string): boolean {
    if (!this.check(punct)) return false;
    this.next();
    return true;
  }

  private expect(punct: string): Token {
    if (this.check(punct)) return this.next();
    throw this.expected(`\`${punct}\``, this.peek());
  }

  private name(what: string): Name {
    const t = this.peek();
    if (t.kind !== "ident") {
      throw this.expected(what, t, t.kind === "keyword" ? `\`${t.text}\` is a keyword and cannot be used as a name` : undefined);
    }
    this.next();
    return { text: t.text, span: t.span };
  }

  private stringName(what: string): Name {
    const t = this.peek();
    if (t.kind !== "string") throw this.expected(what, t);
    this.next();
    return { text: t.text, span: t.span };
  }

  /** True when a line break separates the previous token from the next one. */
  private onNewLine(): boolean {
    if (this.pos === 0) return true;
    const t = this.peek();
    if (t.kind === "eof") return true;
    return this.source.slice(this.prev().span.end, t.span.start).includes("\n");
  }

  private endOfStatement(): void {
    if (this.onNewLine() || this.check("}")) return;
    throw this.expected("the end of the statement (a new line)", this.peek(), "put each statement on its own line");
  }

  private from(t: Token): Span {
    return { start: t.span.start, end: this.prev().span.end };
  }

  private describe(t: Token): string {
    if (t.kind === "eof") return "the end of the script";
    if (t.kind === "string") return "a string";
    if (t.kind === "number" || t.kind === "duration") return `\`${t.text}\``;
    return `\`${t.text}\``;
  }

  private expected(what: string, found: Token, help?: string): ParseError {
    return this.fail(found.span, `expected ${what}, found ${this.describe(found)}`, "unexpected here", help);
  }

  private fail(span: Span, message: string, label: string, help?: string): ParseError {
    this.report(diagnostic("S0104", this.file, span, message, { label, help }));
    return new ParseError();
  }

  private report(d: Diagnostic): void {
    // One error per position: recovery must not repeat itself.
    const last = this.diagnostics[this.diagnostics.length - 1];
    if (last && last.file === d.file && last.span.start === d.span.start && last.code === d.code) return;
    this.diagnostics.push(d);
  }

  /** Skips to the next line (or the block's end) after a statement that began at token `from`. */
  private syncStatement(from: number): void {
    for (;;) {
      const t = this.peek();
      if (t.kind === "eof" || (t.kind === "punct" && t.text === "}")) return;
      if (this.pos > from && this.onNewLine()) return;
      if (t.kind === "punct" && t.text === "{") this.skipBraces();
      else this.next();
    }
  }

  private skipBraces(): void {
    let depth = 0;
    do {
      const t = this.next();
      if (t.kind === "eof") return;
      if (t.kind === "punct" && t.text === "{") depth++;
      if (t.kind === "punct" && t.text === "}") depth--;
    } while (depth > 0);
  }

  private syncItem(): void {
    // Skip to the next top-level `on`, `fn` or `var` at the start of a line.
    for (;;) {
      const t = this.peek();
      if (t.kind === "eof") return;
      if (t.kind === "keyword" && (t.text === "on" || t.text === "fn" || t.text === "var") && this.onNewLine()) {
        const line = this.source.lastIndexOf("\n", t.span.start - 1) + 1;
        if (this.source.slice(line, t.span.start).trim() === "") return;
      }
      this.next();
    }
  }
}
