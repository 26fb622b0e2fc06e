// The code generator: resolved scripts to the bytecode program (bytecode.ts).
// Opcode numbers come from the core's table (opcodes.generated.ts). Each
// function's code is self-contained: jump targets are relative to its start.

import type { Block, Expr, Stmt } from "./ast";
import type { Program, ProgramFunction } from "./bytecode";
import { HandlerKind, Op } from "./opcodes.generated";
import type { Body, Resolution } from "./resolve";

const INT24_MIN = -(1 << 23);
const INT24_MAX = (1 << 23) - 1;

export function generate(resolution: Resolution, sources: ReadonlyMap<string, string>, ticksPerSecond: number): Program {
  const constants: (number | string)[] = [];
  const constantIndex = new Map<string, number>();
  const constant = (value: number | string): number => {
    const key = typeof value === "number" ? `n${Object.is(value, -0) ? "-0" : value}` : `s${value}`;
    let index = constantIndex.get(key);
    if (index === undefined) {
      index = constants.length;
      constants.push(value);
      constantIndex.set(key, index);
    }
    return index;
  };
  const lines = new LineIndex();
  const functions = resolution.functions.map((body) => new FunctionEmitter(body, resolution, sources.get(body.file) ?? "", constant, lines).emit());
  let init = -1;
  if (resolution.globals.some((g) => g.init)) {
    init = functions.length;
    functions.push(new FunctionEmitter(null, resolution, "", constant, lines, sources).emitInit());
  }
  const handlers = [];
  // The edge table: each edge record a handler names, once, in first-named order.
  const edges: number[] = [];
  const edgeEntry = new Map<number, number>();
  const entryOf = (record: number): number => {
    let entry = edgeEntry.get(record);
    if (entry === undefined) {
      entry = edgeEntry.size;
      edgeEntry.set(record, entry);
      edges.push(...(resolution.edgeSegments[record] ?? [0, 0, 0, 0, 0, 0]));
    }
    return entry;
  };
  for (const h of resolution.handlers) {
    const t = h.handler.trigger;
    const base = { function: h.body, description: constant(h.description) };
    switch (t.kind) {
      case "start":
        handlers.push({ ...base, kind: HandlerKind.Start, arg: 0, flags: 0 });
        break;
      case "enter":
      case "leave": {
        const flags = t.who === "player" ? 1 : t.who === "unit" ? 2 : 3;
        for (const sector of resolution.places.get(t.place) ?? [])
          handlers.push({ ...base, kind: t.kind === "enter" ? HandlerKind.Enter : HandlerKind.Leave, arg: sector, flags });
        break;
      }
      case "use":
      case "cross": {
        // Only the player uses; a cross handler says who may cross, as enter and leave do.
        const flags = t.kind === "use" || t.who === "player" ? 1 : t.who === "unit" ? 2 : 3;
        for (const record of resolution.edges.get(t.edge) ?? [])
          handlers.push({ ...base, kind: t.kind === "use" ? HandlerKind.Use : HandlerKind.Cross, arg: entryOf(record), flags });
        break;
      }
      case "every": {
        const amount = t.amount.kind === "number" ? t.amount.value : 1;
        const ticks = Math.max(1, t.unit === "s" ? Math.ceil(amount * ticksPerSecond - 1e-9) : Math.round(amount));
        handlers.push({ ...base, kind: HandlerKind.Timer, arg: ticks, flags: 0 });
        break;
      }
      case "event":
        handlers.push({ ...base, kind: HandlerKind.Event, arg: resolution.events.indexOf(t.event.text), flags: 0 });
        break;
      case "arrive":
      case "fail":
        // arg: the unit's slot + 1, 0 for any unit.
        handlers.push({ ...base, kind: t.kind === "arrive" ? HandlerKind.Arrive : HandlerKind.Fail, arg: t.unit ? t.unit.index + 1 : 0, flags: 0 });
        break;
      case "hit":
        handlers.push({ ...base, kind: HandlerKind.Hit, arg: 0, flags: 0 });
        break;
    }
  }
  for (const f of functions) {
    f.name = constant(f.nameText);
    f.file = constant(f.fileText);
  }
  const events = resolution.events.map((e) => constant(e));
  const globalNameConstants = resolution.globals.map((g) => constant(g.name.text));
  return {
    constants,
    functions,
    handlers,
    globalCount: resolution.globals.length,
    globalNames: resolution.globals.map((g) => g.name.text),
    globalNameConstants,
    events,
    init,
    edges,
  };
}

/** The line of an offset, by binary search over each source's line starts (indexed once per source). */
class LineIndex {
  private readonly starts = new Map<string, number[]>();

  lineOf(source: string, offset: number): number {
    let starts = this.starts.get(source);
    if (!starts) {
      starts = [0];
      for (let i = 0; i < source.length; i++) if (source.charCodeAt(i) === 10) starts.push(i + 1);
      this.starts.set(source, starts);
    }
    let lo = 0,
      hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid] <= offset) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  }
}

class FunctionEmitter {
  private readonly code: number[] = [];
  private readonly lineOfCode: number[] = [];
  private line = 0;
  private readonly loops: { breaks: number[]; continues: number[] }[] = [];

  constructor(
    private readonly body: Body | null,
    private readonly r: Resolution,
    private source: string,
    private readonly constant: (v: number | string) => number,
    private readonly lines: LineIndex,
    private readonly sources?: ReadonlyMap<string, string>,
  ) {}

  emit(): ProgramFunction {
    const body = this.body!;
    this.block(body.body);
    this.op(Op.PUSH_NONE);
    this.op(Op.RETURN);
    return this.result(body.name, body.file, body.params.length, body.localCount, body.localNames);
  }

  emitInit(): ProgramFunction {
    this.r.globals.forEach((g, index) => {
      if (!g.init) return;
      this.source = this.sources?.get(g.file) ?? "";
      this.at(g.init.span.start);
      this.expr(g.init);
      this.op(Op.STORE_GLOBAL, index);
    });
    this.op(Op.PUSH_NONE);
    this.op(Op.RETURN);
    return this.result("<globals>", this.r.globals[0]?.file ?? "", 0, 0, []);
  }

  private result(name: string, file: string, params: number, locals: number, localNames: string[]): ProgramFunction {
    return { nameText: name, fileText: file, name: 0, file: 0, paramCount: params, localCount: locals, code: this.code, lines: this.lineOfCode, localNames };
  }

  private at(offset: number): void {
    this.line = this.lines.lineOf(this.source, offset);
  }

  private op(op: number, a = 0): number {
    this.code.push((op | (a << 8)) >>> 0);
    this.lineOfCode.push(this.line);
    return this.code.length - 1;
  }

  private op2(op: number, a8: number, b16: number): number {
    this.code.push((op | (a8 << 8) | (b16 << 16)) >>> 0);
    this.lineOfCode.push(this.line);
    return this.code.length - 1;
  }

  /** Points the jump at `at` to the current end of the code. */
  private patch(at: number, target = this.code.length): void {
    const word = this.code[at];
    const op = word & 0xff;
    if (op === Op.FOR_LOOP || op === Op.FOR_PREP) this.code[at] = ((word & 0xffff) | (target << 16)) >>> 0;
    else this.code[at] = (op | (target << 8)) >>> 0;
  }

  private block(block: Block): void {
    for (const s of block.stmts) this.stmt(s);
  }

  private stmt(s: Stmt): void {
    this.at(s.span.start);
    switch (s.kind) {
      case "var":
        if (s.init) this.expr(s.init);
        else this.op(Op.PUSH_NONE);
        this.op(Op.STORE_LOCAL, this.r.slots.get(s) ?? 0);
        break;
      case "assign":
        this.assign(s);
        break;
      case "expr":
        this.expr(s.expr);
        this.op(Op.POP);
        break;
      case "if": {
        this.expr(s.cond);
        const skip = this.op(Op.JUMP_IF_FALSE);
        this.block(s.then);
        if (s.otherwise) {
          const over = this.op(Op.JUMP);
          this.patch(skip);
          this.block(s.otherwise);
          this.patch(over);
        } else this.patch(skip);
        break;
      }
      case "while": {
        const top = this.code.length;
        this.expr(s.cond);
        const exit = this.op(Op.JUMP_IF_FALSE);
        this.loops.push({ breaks: [], continues: [] });
        this.block(s.body);
        const loop = this.loops.pop()!;
        loop.continues.forEach((c) => this.patch(c, top));
        this.at(s.span.start);
        this.op(Op.JUMP, top);
        this.patch(exit);
        loop.breaks.forEach((b) => this.patch(b));
        break;
      }
      case "forRange": {
        const slot = this.r.slots.get(s) ?? 0;
        this.expr(s.from);
        this.op(Op.STORE_LOCAL, slot);
        this.expr(s.to);
        this.op(Op.STORE_LOCAL, slot + 1);
        this.loopBody(slot, s.body, () => {});
        break;
      }
      case "forEach": {
        const hidden = this.r.slots.get(s) ?? 0;
        const variable = this.r.slots.get(s.variable) ?? 0;
        this.expr(s.list);
        this.op(Op.DUP);
        this.op(Op.STORE_LOCAL, hidden);
        this.op(Op.ITER_LEN);
        this.op(Op.STORE_LOCAL, hidden + 2);
        this.op(Op.PUSH_INT, 0);
        this.op(Op.STORE_LOCAL, hidden + 1);
        this.loopBody(hidden + 1, s.body, () => {
          this.op(Op.LOAD_LOCAL, hidden);
          this.op(Op.LOAD_LOCAL, hidden + 1);
          this.op(Op.INDEX);
          this.op(Op.STORE_LOCAL, variable);
        });
        break;
      }
      case "return":
        if (s.value && !this.body?.isHandler) this.expr(s.value);
        else this.op(Op.PUSH_NONE);
        this.op(Op.RETURN);
        break;
      case "break":
        this.loops[this.loops.length - 1]?.breaks.push(this.op(Op.JUMP));
        break;
      case "continue":
        this.loops[this.loops.length - 1]?.continues.push(this.op(Op.JUMP));
        break;
      case "wait":
        this.wait(s.target);
        break;
      case "spawn": {
        const call = s.call as Extract<Expr, { kind: "call" }>;
        const binding = this.r.bindings.get(call.callee);
        if (binding?.kind !== "function") {
          this.expr(call);
          this.op(Op.POP);
          break;
        }
        call.args.forEach((a) => this.expr(a));
        this.op(Op.SPAWN, binding.index);
        this.op(Op.POP);
        break;
      }
    }
  }

  /** Counter in `slot`, its limit in `slot + 1`; `head` runs at the start of each pass. */
  private loopBody(slot: number, body: Block, head: () => void): void {
    const prep = this.op2(Op.FOR_PREP, slot, 0);
    const top = this.code.length;
    head();
    this.loops.push({ breaks: [], continues: [] });
    this.block(body);
    const loop = this.loops.pop()!;
    loop.continues.forEach((c) => this.patch(c));
    this.op2(Op.FOR_LOOP, slot, top);
    this.patch(prep);
    loop.breaks.forEach((b) => this.patch(b));
  }

  private wait(t: Extract<Stmt, { kind: "wait" }>["target"]): void {
    switch (t.kind) {
      case "ticks":
        this.expr(t.amount);
        this.op(Op.WAIT_TICKS);
        break;
      case "seconds":
        this.expr(t.amount);
        this.op(Op.WAIT_SECONDS);
        break;
      case "event":
        this.op(Op.WAIT_EVENT, this.r.events.indexOf(t.event.text));
        break;
      case "mover":
        this.expr(t.sector);
        this.op(Op.WAIT_MOVER, t.surface === "floor" ? 0 : 1);
        break;
      case "arrive":
        this.expr(t.unit);
        this.op(Op.WAIT_ARRIVE);
        break;
    }
  }

  private assign(s: Extract<Stmt, { kind: "assign" }>): void {
    const compound = s.op === "+=" ? Op.ADD : s.op === "-=" ? Op.SUB : -1;
    if (s.target.kind === "index") {
      this.expr(s.target.target);
      this.expr(s.target.index);
      if (compound >= 0) this.expr(s.target);
      this.expr(s.value);
      if (compound >= 0) this.op(compound);
      this.op(Op.STORE_INDEX);
      return;
    }
    const binding = this.r.bindings.get(s.target);
    if (compound >= 0 && binding?.kind === "local") {
      this.expr(s.value);
      this.op(s.op === "+=" ? Op.ADD_LOCAL : Op.SUB_LOCAL, binding.slot);
      return;
    }
    if (compound >= 0) {
      this.expr(s.target);
      this.expr(s.value);
      this.op(compound);
    } else this.expr(s.value);
    if (binding?.kind === "local") this.op(Op.STORE_LOCAL, binding.slot);
    else if (binding?.kind === "global") this.op(Op.STORE_GLOBAL, binding.index);
    else this.op(Op.POP);
  }

  private number(value: number): void {
    if (Number.isInteger(value) && value >= INT24_MIN && value <= INT24_MAX && !Object.is(value, -0)) this.op(Op.PUSH_INT, value & 0xffffff);
    else this.op(Op.PUSH_CONST, this.constant(value));
  }

  private expr(e: Expr): void {
    switch (e.kind) {
      case "number":
        this.number(e.value);
        break;
      case "string":
        this.op(Op.PUSH_STRING, this.constant(e.value));
        break;
      case "bool":
        this.op(e.value ? Op.PUSH_TRUE : Op.PUSH_FALSE);
        break;
      case "none":
      case "error":
        this.op(Op.PUSH_NONE);
        break;
      case "player":
        this.op(Op.PUSH_PLAYER);
        break;
      case "unit":
        this.op(Op.PUSH_UNIT, e.index & 0xffffff);
        break;
      case "sector":
      case "sectorNumber": {
        const sectors = this.r.places.get(e) ?? [];
        if (sectors.length) this.op(Op.PUSH_SECTOR, sectors[0]);
        else this.op(Op.PUSH_NONE);
        break;
      }
      case "tag": {
        const sectors = this.r.places.get(e) ?? [];
        for (const s of sectors) this.op(Op.PUSH_SECTOR, s);
        this.op(Op.MAKE_LIST, sectors.length);
        break;
      }
      case "name": {
        const b = this.r.bindings.get(e);
        if (b?.kind === "local") this.op(Op.LOAD_LOCAL, b.slot);
        else if (b?.kind === "global") this.op(Op.LOAD_GLOBAL, b.index);
        else if (b?.kind === "function") this.op(Op.PUSH_FUNC, b.index);
        else this.op(Op.PUSH_NONE);
        break;
      }
      case "list":
        e.items.forEach((i) => this.expr(i));
        this.op(Op.MAKE_LIST, e.items.length);
        break;
      case "unary":
        this.expr(e.operand);
        this.op(e.op === "-" ? Op.NEG : Op.NOT);
        break;
      case "binary":
        this.binary(e);
        break;
      case "index":
        this.expr(e.target);
        this.expr(e.index);
        this.op(Op.INDEX);
        break;
      case "call":
        this.call(e);
        break;
    }
  }

  private binary(e: Extract<Expr, { kind: "binary" }>): void {
    if (e.op === "and" || e.op === "or") {
      this.expr(e.left);
      this.op(Op.DUP);
      const jump = this.op(e.op === "and" ? Op.JUMP_IF_FALSE : Op.JUMP_IF_TRUE);
      this.op(Op.POP);
      this.expr(e.right);
      this.patch(jump);
      return;
    }
    this.expr(e.left);
    // An integer literal on the right: one instruction with an immediate operand.
    const r = e.right;
    const immediate = {
      "+": Op.ADD_INT,
      "-": Op.SUB_INT,
      "*": Op.MUL_INT,
      "%": Op.MOD_INT,
      "<": Op.LT_INT,
      "<=": Op.LE_INT,
      ">": Op.GT_INT,
      ">=": Op.GE_INT,
    } as const;
    if (r.kind === "number" && Number.isInteger(r.value) && r.value >= INT24_MIN && r.value <= INT24_MAX && !Object.is(r.value, -0) && e.op in immediate) {
      this.op(immediate[e.op as keyof typeof immediate], r.value & 0xffffff);
      return;
    }
    this.expr(e.right);
    const ops = {
      "+": Op.ADD,
      "-": Op.SUB,
      "*": Op.MUL,
      "/": Op.DIV,
      "%": Op.MOD,
      "==": Op.EQ,
      "!=": Op.NE,
      "<": Op.LT,
      "<=": Op.LE,
      ">": Op.GT,
      ">=": Op.GE,
    } as const;
    this.op(ops[e.op]);
  }

  private call(e: Extract<Expr, { kind: "call" }>): void {
    const b = this.r.bindings.get(e.callee);
    if (b?.kind === "builtin") {
      e.args.forEach((a) => this.expr(a));
      this.op2(Op.CALL_BUILTIN, e.args.length, b.id);
      return;
    }
    if (b?.kind === "raise") {
      const first = e.args[0];
      const event = first?.kind === "string" ? this.r.events.indexOf(first.value) : -1;
      const args = e.args.slice(1, 9);
      args.forEach((a) => this.expr(a));
      if (event >= 0) this.op2(Op.RAISE, args.length, event);
      else {
        args.forEach(() => this.op(Op.POP));
        this.op(Op.PUSH_NONE);
      }
      return;
    }
    if (b?.kind === "function" && e.callee.kind === "name") {
      const n = this.r.functions[b.index].params.length;
      e.args.slice(0, n).forEach((a) => this.expr(a));
      for (let i = e.args.length; i < n; i++) this.op(Op.PUSH_NONE);
      this.op(Op.CALL, b.index);
      return;
    }
    this.expr(e.callee);
    const args = e.args.slice(0, 8);
    args.forEach((a) => this.expr(a));
    this.op(Op.CALL_VALUE, args.length);
  }
}
