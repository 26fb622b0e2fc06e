// The resolver: scopes and names. It binds every name to a local slot, a level
// global, a function or a built-in, checks sector names, tags, units and events
// against the level and the scripts, counts arguments, and warns about unused
// variables and loops that never wait. Its result drives the code generator.

import type { Block, EdgeRef, Expr, FunctionDecl, Handler, Name, Script, Stmt } from "./ast";
import type { Diagnostic, Span } from "./diagnostics";
import { diagnostic } from "./diagnostics";
import type { LevelNames } from "./levelNames";
import { BUILTINS, SCRIPT_LIMITS } from "./opcodes.generated";
import { suggest, type Candidate } from "./suggest";

export type Binding =
  | { kind: "local"; slot: number }
  | { kind: "global"; index: number }
  | { kind: "function"; index: number }
  | { kind: "builtin"; id: number }
  | { kind: "raise" }
  | { kind: "unknown" };

/** A function or handler body to compile, with its slot count. */
export interface Body {
  name: string;
  file: string;
  params: Name[];
  body: Block;
  /** Locals including parameters and the loops' hidden slots. */
  localCount: number;
  /** The debugger's name of each local slot ("" for a loop's hidden slots). */
  localNames: string[];
  isHandler: boolean;
}

export interface Resolution {
  bindings: Map<Expr, Binding>;
  /** Slot of each `var`, loop variable and loop's hidden slots. */
  slots: Map<Stmt | Name, number>;
  functions: Body[];
  /** Handler i's body is functions[handlerBody[i]]. */
  handlers: { handler: Handler; file: string; body: number; description: string }[];
  globals: { name: Name; file: string; init: Expr | null }[];
  events: string[];
  /** Sector indices of `sector "name"`, `sector N` and `tag N` (empty: unknown). */
  places: Map<Expr, number[]>;
  /** Edge record indices of `edge N` and `edge tag N` (empty: unknown). */
  edges: Map<EdgeRef, number[]>;
  /** The level's edge segments, by record (for the program's edge table). */
  edgeSegments: LevelNames["edges"];
}

interface Scope {
  names: Map<string, { slot: number; name: Name; used: boolean; warnUnused: boolean }>;
}

interface FunctionContext {
  scopes: Scope[];
  nextSlot: number;
  /** Name of each slot given so far (the debug table). */
  slotNames: string[];
  loopDepth: number;
  isHandler: boolean;
  file: string;
}

const BUILTIN_BY_NAME = new Map(BUILTINS.map((b) => [b.name, b]));

export function resolve(scripts: readonly Script[], level: LevelNames, diagnostics: Diagnostic[]): Resolution {
  return new Resolver(level, diagnostics).run(scripts);
}

class Resolver {
  private readonly bindings = new Map<Expr, Binding>();
  private readonly slots = new Map<Stmt | Name, number>();
  private readonly places = new Map<Expr, number[]>();
  private readonly edges = new Map<EdgeRef, number[]>();
  private readonly functions: Body[] = [];
  private readonly functionIndex = new Map<string, { index: number; decl: FunctionDecl; file: string }>();
  private readonly globalIndex = new Map<string, { index: number; name: Name; file: string; used: boolean }>();
  private readonly globals: Resolution["globals"] = [];
  private readonly handlers: Resolution["handlers"] = [];
  private readonly raised = new Map<string, Span>();
  private readonly listened: { name: Name; file: string }[] = [];
  private readonly events: string[] = [];
  private ctx: FunctionContext | null = null;
  private source = "";

  constructor(
    private readonly level: LevelNames,
    private readonly diagnostics: Diagnostic[],
  ) {}

  run(scripts: readonly Script[]): Resolution {
    // Declarations first: functions and globals are visible from every script.
    for (const script of scripts) {
      for (const item of script.items) {
        if (item.kind === "function") this.declareFunction(item, script.file);
        else if (item.kind === "global") this.declareGlobal(item.name, item.init, script.file);
      }
    }
    for (const script of scripts) this.collectRaises(script);
    for (const script of scripts) {
      this.source = script.source;
      for (const item of script.items) {
        if (item.kind === "global") this.globalInit(item.init, script.file);
        else if (item.kind === "function") this.functionBody(item, script.file);
        else this.handler(item, script.file);
      }
    }
    for (const { name, file } of this.listened) {
      if (this.raised.has(name.text)) continue;
      const near = suggest(
        name.text,
        [...this.raised.keys()].map((e) => ({ name: e, what: "event" })),
      );
      this.diagnostics.push(
        diagnostic("S0504", file, name.span, `event "${name.text}" is never raised by these scripts`, {
          label: "nothing raises this event",
          help: near.length ? `did you mean "${near[0].name}"?` : `raise it with \`raise("${name.text}")\``,
          fix: near.length ? { span: name.span, text: JSON.stringify(near[0].name) } : undefined,
        }),
      );
    }
    return {
      bindings: this.bindings,
      slots: this.slots,
      functions: this.functions,
      handlers: this.handlers,
      globals: this.globals,
      events: this.events,
      places: this.places,
      edges: this.edges,
      edgeSegments: this.level.edges,
    };
  }

  eventId(name: string): number {
    let id = this.events.indexOf(name);
    if (id < 0) {
      id = this.events.length;
      this.events.push(name);
    }
    return id;
  }

  // ---- declarations ----

  private declareFunction(decl: FunctionDecl, file: string): void {
    const clash = this.functionIndex.get(decl.name.text) ?? this.globalIndex.get(decl.name.text);
    if (clash || BUILTIN_BY_NAME.has(decl.name.text) || decl.name.text === "raise") {
      this.duplicate(decl.name, file, clash ? ("decl" in clash ? clash.decl.name : clash.name) : null, clash?.file);
      return;
    }
    const index = this.functions.length;
    this.functions.push({ name: decl.name.text, file, params: decl.params, body: decl.body, localCount: 0, localNames: [], isHandler: false });
    this.functionIndex.set(decl.name.text, { index, decl, file });
  }

  private declareGlobal(name: Name, init: Expr | null, file: string): void {
    const clash = this.functionIndex.get(name.text) ?? this.globalIndex.get(name.text);
    if (clash || BUILTIN_BY_NAME.has(name.text)) {
      this.duplicate(name, file, clash ? ("decl" in clash ? clash.decl.name : clash.name) : null, clash?.file);
      return;
    }
    this.globalIndex.set(name.text, { index: this.globals.length, name, file, used: false });
    this.globals.push({ name, file, init });
  }

  private duplicate(name: Name, file: string, first: Name | null, firstFile?: string): void {
    const builtin = !first;
    this.diagnostics.push(
      diagnostic("S0203", file, name.span, `\`${name.text}\` is defined twice`, {
        label: builtin ? "a built-in has this name" : "redefined here",
        secondary: first && firstFile === file ? [{ span: first.span, message: "first defined here" }] : [],
        note: first && firstFile !== file ? `the first definition is in script "${firstFile}"` : undefined,
        help: "give one of them another name",
      }),
    );
  }

  private collectRaises(script: Script): void {
    const visit = (node: unknown): void => {
      if (!node || typeof node !== "object") return;
      if (Array.isArray(node)) {
        node.forEach(visit);
        return;
      }
      const n = node as Record<string, unknown>;
      if (n.kind === "call") {
        const call = n as unknown as Extract<Expr, { kind: "call" }>;
        const first = call.args[0];
        if (call.callee.kind === "name" && call.callee.name.text === "raise" && first?.kind === "string") {
          if (!this.raised.has(first.value)) this.raised.set(first.value, first.span);
          this.eventId(first.value);
        }
      }
      for (const key of Object.keys(n)) if (key !== "span" && key !== "name") visit(n[key]);
    };
    visit(script.items);
  }

  // ---- bodies ----

  private begin(file: string, isHandler: boolean, params: Name[]): void {
    this.ctx = { scopes: [{ names: new Map() }], nextSlot: 0, slotNames: [], loopDepth: 0, isHandler, file };
    for (const p of params) {
      const scope = this.ctx.scopes[0];
      if (scope.names.has(p.text)) {
        this.diagnostics.push(
          diagnostic("S0203", file, p.span, `parameter \`${p.text}\` is defined twice`, {
            label: "redefined here",
            secondary: [{ span: scope.names.get(p.text)!.name.span, message: "first defined here" }],
            help: "give one of them another name",
          }),
        );
      }
      this.ctx.slotNames[this.ctx.nextSlot] = p.text;
      scope.names.set(p.text, { slot: this.ctx.nextSlot++, name: p, used: true, warnUnused: false });
    }
  }

  private end(body: Body): void {
    const ctx = this.ctx!;
    this.endScope(ctx.scopes[0]);
    body.localCount = ctx.nextSlot;
    body.localNames = Array.from({ length: ctx.nextSlot }, (_, i) => ctx.slotNames[i] ?? "");
    if (ctx.nextSlot > SCRIPT_LIMITS.maxLocals) {
      this.diagnostics.push(
        diagnostic(
          "S0307",
          ctx.file,
          body.params[0]?.span ?? body.body.span,
          `\`${body.name}\` needs ${ctx.nextSlot} local slots, more than ${SCRIPT_LIMITS.maxLocals}`,
          {
            label: "in this function",
            help: "split it into smaller functions, or keep values in a list",
          },
        ),
      );
    }
    this.ctx = null;
  }

  private functionBody(decl: FunctionDecl, file: string): void {
    const entry = this.functionIndex.get(decl.name.text);
    if (!entry || entry.decl !== decl) return; // a duplicate: already reported
    const body = this.functions[entry.index];
    this.begin(file, false, decl.params);
    this.block(decl.body, false);
    this.end(body);
  }

  private handler(h: Handler, file: string): void {
    const description = this.source.slice(h.headerSpan.start, h.headerSpan.end).replace(/\s+/g, " ");
    const kind = h.trigger.kind;
    const maxParams =
      kind === "event"
        ? SCRIPT_LIMITS.maxArgs
        : kind === "hit"
          ? 2
          : kind === "enter" || kind === "leave" || kind === "use" || kind === "cross" || kind === "arrive" || kind === "fail"
            ? 1
            : 0;
    if (h.params.length > maxParams) {
      const extra = h.params[maxParams];
      this.diagnostics.push(
        diagnostic(
          "S0301",
          file,
          { start: extra.span.start, end: h.params[h.params.length - 1].span.end },
          `this handler takes at most ${maxParams} parameter${maxParams === 1 ? "" : "s"}`,
          {
            label: "extra parameters",
            note:
              h.trigger.kind === "enter" || h.trigger.kind === "leave"
                ? "an enter or leave handler gets one value: who entered or left (a unit or the player)"
                : h.trigger.kind === "use" || h.trigger.kind === "cross"
                  ? "a use or cross handler gets one value: who used or crossed the edge (a unit or the player)"
                  : h.trigger.kind === "event"
                    ? `an event carries at most ${SCRIPT_LIMITS.maxArgs} arguments`
                    : h.trigger.kind === "arrive" || h.trigger.kind === "fail"
                      ? "an arrive or fail handler gets one value: the unit"
                      : h.trigger.kind === "hit"
                        ? "a hit handler gets two values: who struck and who was hit"
                        : "start and timer handlers get no values",
          },
        ),
      );
    }
    if (h.trigger.kind === "enter" || h.trigger.kind === "leave") this.place(h.trigger.place, file);
    if (h.trigger.kind === "use" || h.trigger.kind === "cross") this.edge(h.trigger.edge, file);
    if ((h.trigger.kind === "arrive" || h.trigger.kind === "fail") && h.trigger.unit) {
      this.ctx = { scopes: [{ names: new Map() }], nextSlot: 0, slotNames: [], loopDepth: 0, isHandler: false, file };
      this.expr(h.trigger.unit);
      this.ctx = null;
    }
    if (h.trigger.kind === "event") {
      this.listened.push({ name: h.trigger.event, file });
      this.eventId(h.trigger.event.text);
    }
    if (h.trigger.kind === "every") {
      const seconds = h.trigger.unit === "s";
      const amount = h.trigger.amount.kind === "number" ? h.trigger.amount.value : 0;
      if (!(amount > 0) || (!seconds && !Number.isInteger(amount))) {
        this.diagnostics.push(
          diagnostic("S0309", file, h.trigger.amount.span, "a timer's period must be a positive duration", {
            label: "not a positive number of seconds or a whole number of ticks",
            help: "write `on every 2s` or `on every 30 ticks`",
          }),
        );
      }
    }
    const body: Body = { name: description, file, params: h.params.slice(0, maxParams), body: h.body, localCount: 0, localNames: [], isHandler: true };
    const index = this.functions.length;
    this.functions.push(body);
    this.handlers.push({ handler: h, file, body: index, description });
    this.begin(file, true, body.params);
    this.block(h.body, false);
    this.end(body);
  }

  private globalInit(init: Expr | null, file: string): void {
    if (!init) return;
    this.ctx = { scopes: [{ names: new Map() }], nextSlot: 0, slotNames: [], loopDepth: 0, isHandler: false, file };
    this.expr(init);
    const waits = this.callsWaiting(init);
    if (waits) {
      this.diagnostics.push(
        diagnostic("S0302", file, waits.span, `\`${waits.name}\` may wait, and a level global's initial value cannot`, {
          label: "this call may wait",
          note: "globals are set before the first tick, outside any thread, so nothing there can wait",
          help: "set the global from `on start { ... }` instead",
        }),
      );
    }
    this.ctx = null;
  }

  private block(block: Block, newScope = true): void {
    const ctx = this.ctx!;
    if (newScope) ctx.scopes.push({ names: new Map() });
    for (const stmt of block.stmts) this.stmt(stmt);
    if (newScope) this.endScope(ctx.scopes.pop()!);
  }

  private endScope(scope: Scope): void {
    for (const [text, v] of scope.names) {
      if (!v.used && v.warnUnused && !text.startsWith("_")) {
        this.diagnostics.push(
          diagnostic("S0502", this.ctx!.file, v.name.span, `unused variable \`${text}\``, {
            label: "never read",
            help: `remove it, or name it \`_${text}\` if it is meant to be unused`,
          }),
        );
      }
    }
  }

  private declareLocal(name: Name, owner: Stmt | Name, warnUnused: boolean, extraSlots = 0): number {
    const ctx = this.ctx!;
    const scope = ctx.scopes[ctx.scopes.length - 1];
    const previous = scope.names.get(name.text);
    if (previous) {
      this.diagnostics.push(
        diagnostic("S0203", ctx.file, name.span, `\`${name.text}\` is defined twice in this block`, {
          label: "redefined here",
          secondary: [{ span: previous.name.span, message: "first defined here" }],
          help: "assign to it (`name = value`) instead of declaring it again, or choose another name",
        }),
      );
    }
    const slot = ctx.nextSlot;
    ctx.slotNames[slot] = name.text;
    ctx.nextSlot += 1 + extraSlots;
    scope.names.set(name.text, { slot, name, used: false, warnUnused });
    this.slots.set(owner, slot);
    return slot;
  }

  private stmt(stmt: Stmt): void {
    const ctx = this.ctx!;
    switch (stmt.kind) {
      case "var":
        if (stmt.init) this.expr(stmt.init);
        this.declareLocal(stmt.name, stmt, true);
        break;
      case "assign":
        this.assignTarget(stmt.target, stmt.op !== "=");
        this.expr(stmt.value);
        break;
      case "expr":
        this.expr(stmt.expr);
        break;
      case "if":
        this.expr(stmt.cond);
        this.block(stmt.then);
        if (stmt.otherwise) this.block(stmt.otherwise);
        break;
      case "while":
        this.expr(stmt.cond);
        ctx.loopDepth++;
        this.block(stmt.body);
        ctx.loopDepth--;
        if (!this.blockWaits(stmt.body) && !this.blockExits(stmt.body)) {
          this.diagnostics.push(
            diagnostic("S0501", ctx.file, stmt.keywordSpan, "this loop never waits", {
              label: "loops without waiting",
              note: "a thread runs until it waits; a loop that never waits can run out of its instruction budget and be stopped",
              help: "add a wait inside this loop (`wait 1 tick`), or make sure it ends quickly",
            }),
          );
        }
        break;
      case "forRange":
        this.expr(stmt.from);
        this.expr(stmt.to);
        ctx.scopes.push({ names: new Map() });
        this.declareLocal(stmt.variable, stmt, false, 1);
        ctx.loopDepth++;
        this.block(stmt.body);
        ctx.loopDepth--;
        ctx.scopes.pop();
        break;
      case "forEach": {
        this.expr(stmt.list);
        ctx.scopes.push({ names: new Map() });
        // Hidden slots: the list, the index and its limit, then the variable.
        const hidden = ctx.nextSlot;
        ctx.nextSlot += 3;
        this.slots.set(stmt, hidden);
        this.declareLocal(stmt.variable, stmt.variable, false);
        ctx.loopDepth++;
        this.block(stmt.body);
        ctx.loopDepth--;
        ctx.scopes.pop();
        break;
      }
      case "return":
        if (stmt.value) {
          this.expr(stmt.value);
          if (ctx.isHandler) {
            this.diagnostics.push(
              diagnostic("S0303", ctx.file, stmt.value.span, "a handler cannot return a value", {
                label: "nothing receives this value",
                note: "a handler's thread ends when it returns; no caller is waiting for a result",
                help: "write `return` alone, or move the code into a function",
              }),
            );
          }
        }
        break;
      case "break":
      case "continue":
        if (ctx.loopDepth === 0) {
          this.diagnostics.push(
            diagnostic("S0304", ctx.file, stmt.span, `\`${stmt.kind}\` outside a loop`, {
              label: `there is no loop to ${stmt.kind === "break" ? "leave" : "continue"}`,
              help: "use `return` to leave a function or handler",
            }),
          );
        }
        break;
      case "wait":
        this.waitTarget(stmt);
        break;
      case "spawn": {
        const call = stmt.call as Extract<Expr, { kind: "call" }>;
        if (call.callee.kind !== "name" || !this.functionIndex.has(call.callee.name.text)) {
          if (
            call.callee.kind === "name" &&
            !this.lookupLocal(call.callee.name.text) &&
            !this.globalIndex.has(call.callee.name.text) &&
            !BUILTIN_BY_NAME.has(call.callee.name.text)
          ) {
            this.expr(call);
            break;
          }
          this.diagnostics.push(
            diagnostic("S0310", ctx.file, call.callee.span, "`spawn` needs the name of a script function", {
              label: "not a function declared with `fn`",
              note: "a spawned thread starts in a function of the scripts; built-ins and values cannot be spawned",
            }),
          );
          for (const a of call.args) this.expr(a);
          break;
        }
        this.expr(call);
        break;
      }
    }
  }

  private waitTarget(stmt: Extract<Stmt, { kind: "wait" }>): void {
    const t = stmt.target;
    switch (t.kind) {
      case "ticks":
      case "seconds":
        this.expr(t.amount);
        break;
      case "event":
        this.listened.push({ name: t.event, file: this.ctx!.file });
        this.eventId(t.event.text);
        break;
      case "mover":
        this.expr(t.sector);
        break;
      case "arrive":
        this.expr(t.unit);
        break;
    }
  }

  private assignTarget(target: Expr, reads: boolean): void {
    const ctx = this.ctx!;
    if (target.kind === "index") {
      this.expr(target.target);
      this.expr(target.index);
      return;
    }
    if (target.kind === "name") {
      const local = this.lookupLocal(target.name.text);
      if (local) {
        if (reads) local.used = true;
        this.bindings.set(target, { kind: "local", slot: local.slot });
        return;
      }
      const global = this.globalIndex.get(target.name.text);
      if (global) {
        global.used = true;
        this.bindings.set(target, { kind: "global", index: global.index });
        return;
      }
      if (this.functionIndex.has(target.name.text) || BUILTIN_BY_NAME.has(target.name.text)) {
        this.diagnostics.push(
          diagnostic("S0305", ctx.file, target.span, `cannot assign to \`${target.name.text}\`, a function`, {
            label: "functions are not variables",
            help: "declare a variable with `var` to hold a value",
          }),
        );
        return;
      }
      this.unknownName(target.name, true);
      return;
    }
    this.diagnostics.push(
      diagnostic("S0305", ctx.file, target.span, "cannot assign to this expression", {
        label: "not a variable or a list element",
        help: "assign to a variable (`x = 1`) or a list element (`list[0] = 1`); `==` compares",
      }),
    );
    this.expr(target);
  }

  private lookupLocal(text: string): { slot: number; used: boolean } | null {
    const ctx = this.ctx;
    if (!ctx) return null;
    for (let i = ctx.scopes.length - 1; i >= 0; i--) {
      const v = ctx.scopes[i].names.get(text);
      if (v) return v;
    }
    return null;
  }

  private expr(e: Expr): void {
    switch (e.kind) {
      case "name":
        this.nameExpr(e);
        break;
      case "list":
        e.items.forEach((i) => this.expr(i));
        break;
      case "sector":
      case "sectorNumber":
      case "tag":
        this.place(e, this.ctx!.file);
        break;
      case "unit":
        if (e.index >= this.level.unitCount) {
          this.diagnostics.push(
            diagnostic("S0204", this.ctx!.file, e.indexSpan, `the level has no unit ${e.index}`, {
              label: this.level.unitCount ? `units are numbered 0 to ${this.level.unitCount - 1}` : "the level has no units",
              note: "units are numbered from 0 in the order of the level's unit things",
            }),
          );
        }
        break;
      case "unary":
        this.expr(e.operand);
        break;
      case "binary":
        this.expr(e.left);
        this.expr(e.right);
        break;
      case "call":
        this.call(e);
        break;
      case "index":
        this.expr(e.target);
        this.expr(e.index);
        break;
    }
  }

  private nameExpr(e: Extract<Expr, { kind: "name" }>): void {
    const text = e.name.text;
    const local = this.lookupLocal(text);
    if (local) {
      local.used = true;
      this.bindings.set(e, { kind: "local", slot: local.slot });
      return;
    }
    const global = this.globalIndex.get(text);
    if (global) {
      global.used = true;
      this.bindings.set(e, { kind: "global", index: global.index });
      return;
    }
    const fn = this.functionIndex.get(text);
    if (fn) {
      this.bindings.set(e, { kind: "function", index: fn.index });
      return;
    }
    if (BUILTIN_BY_NAME.has(text) || text === "raise") {
      this.diagnostics.push(
        diagnostic("S0308", this.ctx!.file, e.span, `the built-in \`${text}\` can only be called`, {
          label: "used as a value",
          help: `wrap it in a function: \`fn my_${text}(x) { return ${text}(x) }\``,
        }),
      );
      this.bindings.set(e, { kind: "unknown" });
      return;
    }
    this.unknownName(e.name, false);
    this.bindings.set(e, { kind: "unknown" });
  }

  private call(e: Extract<Expr, { kind: "call" }>): void {
    const ctx = this.ctx!;
    if (e.callee.kind === "name") {
      const text = e.callee.name.text;
      const shadowed = this.lookupLocal(text) || this.globalIndex.has(text);
      if (!shadowed && text === "raise") {
        this.bindings.set(e.callee, { kind: "raise" });
        const first = e.args[0];
        if (!first || first.kind !== "string") {
          this.diagnostics.push(
            diagnostic("S0306", ctx.file, first?.span ?? e.span, "`raise` needs the event's name as a string literal", {
              label: first ? "not a string literal" : "no event name",
              note: "event names are checked when the scripts compile, so they must be written out",
              help: 'write `raise("alarm")` or `raise("alarm", value)`',
            }),
          );
        }
        if (first && first.kind !== "string") this.expr(first);
        if (e.args.length - 1 > SCRIPT_LIMITS.maxArgs) this.argumentCount(e, "raise", 1, SCRIPT_LIMITS.maxArgs + 1);
        e.args.slice(1).forEach((a) => this.expr(a));
        return;
      }
      const builtin = !shadowed ? BUILTIN_BY_NAME.get(text) : undefined;
      if (builtin) {
        this.bindings.set(e.callee, { kind: "builtin", id: builtin.id });
        if (e.args.length < builtin.minArgs || e.args.length > builtin.maxArgs) this.argumentCount(e, text, builtin.minArgs, builtin.maxArgs, builtin.doc);
        if (text === "play") this.moveName(e.args[1]);
        e.args.forEach((a) => this.expr(a));
        return;
      }
      const fn = !this.lookupLocal(text) ? this.functionIndex.get(text) : undefined;
      if (fn && !this.globalIndex.has(text)) {
        this.bindings.set(e.callee, { kind: "function", index: fn.index });
        const n = fn.decl.params.length;
        if (e.args.length !== n) {
          this.argumentCount(e, text, n, n, undefined, { span: { start: fn.decl.name.span.start, end: fn.decl.body.span.start - 1 }, file: fn.file });
        }
        e.args.forEach((a) => this.expr(a));
        return;
      }
    }
    this.expr(e.callee);
    e.args.forEach((a) => this.expr(a));
  }

  private argumentCount(e: Extract<Expr, { kind: "call" }>, name: string, min: number, max: number, doc?: string, decl?: { span: Span; file: string }): void {
    const ctx = this.ctx!;
    const expected = min === max ? `${min}` : max > 8 ? `at least ${min}` : `${min} to ${max}`;
    this.diagnostics.push(
      diagnostic(
        "S0301",
        ctx.file,
        e.span,
        `\`${name}\` takes ${expected} argument${max === 1 && min === 1 ? "" : "s"}, but ${e.args.length} ${e.args.length === 1 ? "was" : "were"} given`,
        {
          label: `${e.args.length} argument${e.args.length === 1 ? "" : "s"}`,
          secondary: decl && decl.file === ctx.file ? [{ span: decl.span, message: "defined here" }] : [],
          note: doc,
        },
      ),
    );
  }

  private place(e: Expr, file: string): void {
    if (e.kind === "sector") {
      const index = this.level.sectors.get(e.name.text);
      if (index === undefined) {
        const near = suggest(
          e.name.text,
          [...this.level.sectors.keys()].map((n) => ({ name: n, what: "sector" })),
        );
        this.diagnostics.push(
          diagnostic("S0503", file, e.name.span, `the level has no sector named "${e.name.text}"`, {
            label: "unknown sector",
            note: "a handler on it never runs, and the reference is `none`",
            help: near.length ? `did you mean "${near[0].name}"?` : "name a sector in its properties, then refer to it here",
            fix: near.length ? { span: e.name.span, text: JSON.stringify(near[0].name) } : undefined,
          }),
        );
        this.places.set(e, []);
      } else this.places.set(e, [index]);
    } else if (e.kind === "sectorNumber") {
      const known = e.index < this.level.sectorCount;
      if (!known) {
        this.diagnostics.push(
          diagnostic("S0206", file, e.indexSpan, `the level has no sector ${e.index}`, {
            label: this.level.sectorCount ? `sectors are numbered 0 to ${this.level.sectorCount - 1}` : "the level has no sectors",
            note: "sectors are numbered from 0 in the order of the level's sectors",
          }),
        );
      }
      this.places.set(e, known ? [e.index] : []);
    } else if (e.kind === "tag") {
      const sectors = this.level.tags.get(e.tag) ?? [];
      if (!sectors.length) {
        this.diagnostics.push(
          diagnostic("S0205", file, e.tagSpan, `no sector has tag ${e.tag}`, {
            label: "unknown tag",
            help: this.level.tags.size
              ? `tags in this level: ${[...this.level.tags.keys()]
                  .sort((a, b) => a - b)
                  .slice(0, 10)
                  .join(", ")}`
              : "give a sector this tag in its properties",
          }),
        );
      }
      this.places.set(e, [...sectors]);
    }
  }

  private edge(e: EdgeRef, file: string): void {
    if (e.kind === "edgeNumber") {
      const known = this.level.edges[e.index] != null;
      if (!known) {
        const count = this.level.edges.length;
        this.diagnostics.push(
          diagnostic("S0206", file, e.indexSpan, `the level has no edge ${e.index}`, {
            label:
              e.index < count ? "this edge's vertices are missing or at one point" : count ? `edges are numbered 0 to ${count - 1}` : "the level has no edges",
            note: "edges are numbered from 0 in the order of the level's edge records",
          }),
        );
      }
      this.edges.set(e, known ? [e.index] : []);
      return;
    }
    const edges = (this.level.edgeTags.get(e.tag) ?? []).filter((i) => this.level.edges[i] != null);
    if (!edges.length) {
      this.diagnostics.push(
        diagnostic("S0207", file, e.tagSpan, `no edge has tag ${e.tag}`, {
          label: "unknown edge tag",
          help: this.level.edgeTags.size
            ? `edge tags in this level: ${[...this.level.edgeTags.keys()]
                .sort((a, b) => a - b)
                .slice(0, 10)
                .join(", ")}`
            : "give an edge this tag in its properties",
        }),
      );
    }
    this.edges.set(e, edges);
  }

  private unknownName(name: Name, assigning: boolean): void {
    const ctx = this.ctx!;
    const candidates: Candidate[] = [];
    for (let i = ctx.scopes.length - 1; i >= 0; i--) for (const n of ctx.scopes[i].names.keys()) candidates.push({ name: n, what: "local variable" });
    for (const n of this.globalIndex.keys()) candidates.push({ name: n, what: "level global" });
    for (const n of this.functionIndex.keys()) candidates.push({ name: n, what: "function" });
    for (const b of BUILTINS) candidates.push({ name: b.name, what: "built-in" });
    candidates.push({ name: "raise", what: "built-in" });
    const near = suggest(name.text, candidates);
    const sector = this.level.sectors.has(name.text);
    this.diagnostics.push(
      diagnostic("S0201", ctx.file, name.span, `unknown name \`${name.text}\``, {
        label: "not found in this scope",
        help: near.length
          ? `did you mean \`${near[0].name}\` (${near[0].what})?`
          : sector
            ? `to refer to the sector, write \`sector "${name.text}"\``
            : assigning
              ? `declare it first: \`var ${name.text} = ...\``
              : undefined,
        fix: near.length ? { span: name.span, text: near[0].name } : sector ? { span: name.span, text: `sector "${name.text}"` } : undefined,
      }),
    );
  }

  /** A move `play` names as a string literal must be in the level's library (S0208). */
  private moveName(arg: Expr | undefined): void {
    if (!arg || arg.kind !== "string" || this.level.moves.includes(arg.value)) return;
    const near = suggest(
      arg.value,
      this.level.moves.map((name) => ({ name, what: "a move" })),
    );
    this.diagnostics.push(
      diagnostic("S0208", this.ctx!.file, arg.span, `the level has no move \`${arg.value}\``, {
        label: this.level.moves.length ? "not in the level's move library" : "the level has no moves",
        help: near.length
          ? `did you mean \`${near[0].name}\`?`
          : this.level.moves.length
            ? `the level's moves: ${this.level.moves.join(", ")}`
            : "make one in the Moves panel",
        fix: near.length ? { span: arg.span, text: JSON.stringify(near[0].name) } : undefined,
      }),
    );
  }

  // ---- waits ----

  private readonly waitMemo = new Map<number, boolean>();

  /** Does a function (by index) wait, directly or through the functions it calls? */
  private functionWaits(index: number, visiting = new Set<number>()): boolean {
    const memo = this.waitMemo.get(index);
    if (memo !== undefined) return memo;
    if (visiting.has(index)) return false;
    visiting.add(index);
    const result = this.blockWaits(this.functions[index].body, visiting);
    this.waitMemo.set(index, result);
    return result;
  }

  private blockWaits(block: Block, visiting = new Set<number>()): boolean {
    let found = false;
    const visit = (node: unknown): void => {
      if (found || !node || typeof node !== "object") return;
      if (Array.isArray(node)) return node.forEach(visit);
      const n = node as Record<string, unknown>;
      if (n.kind === "wait") found = true;
      if (n.kind === "call") {
        const callee = (n as unknown as Extract<Expr, { kind: "call" }>).callee;
        if (callee.kind === "name") {
          const fn = this.functionIndex.get(callee.name.text);
          if (fn && this.functionWaits(fn.index, visiting)) found = true;
        } else found = true; // a call through a value may wait
      }
      for (const key of Object.keys(n)) if (key !== "span") visit(n[key]);
    };
    visit(block.stmts);
    return found;
  }

  private blockExits(block: Block): boolean {
    let found = false;
    const visit = (node: unknown, depth: number): void => {
      if (found || !node || typeof node !== "object") return;
      if (Array.isArray(node)) return node.forEach((x) => visit(x, depth));
      const n = node as Record<string, unknown>;
      if (n.kind === "return" || (n.kind === "break" && depth === 0)) found = true;
      const inner = n.kind === "while" || n.kind === "forRange" || n.kind === "forEach" ? depth + 1 : depth;
      for (const key of Object.keys(n)) if (key !== "span") visit(n[key], inner);
    };
    visit(block.stmts, 0);
    return found;
  }

  /** The first call in an expression that may wait, if any. */
  private callsWaiting(e: Expr): { name: string; span: Span } | null {
    let found: { name: string; span: Span } | null = null;
    const visit = (node: unknown): void => {
      if (found || !node || typeof node !== "object") return;
      if (Array.isArray(node)) return node.forEach(visit);
      const n = node as Record<string, unknown>;
      if (n.kind === "call") {
        const call = n as unknown as Extract<Expr, { kind: "call" }>;
        if (call.callee.kind === "name") {
          const fn = this.functionIndex.get(call.callee.name.text);
          if (fn && this.functionWaits(fn.index)) found = { name: call.callee.name.text, span: call.span };
        }
      }
      for (const key of Object.keys(n)) if (key !== "span") visit(n[key]);
    };
    visit(e);
    return found;
  }
}
