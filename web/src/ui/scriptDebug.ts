// The Scripts panel's debugger (docs/scripting.md "Debugging"): the breakpoints
// (a click in the editor's gutter sets or clears one; a right-click edits its
// condition, hit count or log message), the controls (Continue F5, Step over
// F10, Step in F11, Step out Shift+F11, Step back, Reverse continue), and while
// the preview's world is paused the thread list, the call stack and the
// variables. The engine holds the pause and answers with what to show
// (web/src/engine/scriptDebugger.ts); this view holds only the breakpoints,
// which are the user's and not the document's.

import type { ScriptResume } from "../core/world";
import type { DebugInspection } from "../engine/scriptDebugger";
import type { EngineRequests } from "../engine/protocol";
import type { Breakpoint, ScriptSource } from "../script/index";
import { el } from "./dom";
import type { BreakpointMark } from "./scriptEditor";

export interface ScriptDebugHost {
  request: EngineRequests["request"];
  /** The document's scripts (the engine compiles the same program for names and lines). */
  scripts(): ScriptSource[];
  /** The shown script. */
  selected(): string;
  /** Shows a script's line in the editor (the paused line, a frame's line). */
  reveal(file: string, line: number): void;
  /** The breakpoints or the paused line changed: the editor marks them again. */
  marksChanged(): void;
  setStatus(message: string): void;
}

/** The view's state for the window test API. */
export interface ScriptDebugState {
  breakpoints: Breakpoint[];
  paused: DebugInspection | null;
}

export class ScriptDebugView {
  readonly root = el("section", { class: "script-debug", id: "script-debug", "aria-label": "Debugger" });
  private readonly bar = el("div", { class: "script-debug-bar", role: "toolbar", "aria-label": "Debugger controls" });
  private readonly where = el("div", { class: "script-debug-where", id: "script-debug-where", role: "status" });
  private readonly editor = el("form", { class: "script-breakpoint-edit", id: "script-breakpoint-edit", hidden: true });
  private readonly panes = el("div", { class: "script-debug-panes" });
  private breakpoints: Breakpoint[] = [];
  private paused: DebugInspection | null = null;
  private frame = 0;
  private sentScripts: ScriptSource[] | null = null;
  private readonly buttons: Record<string, HTMLButtonElement> = {};

  constructor(private readonly host: ScriptDebugHost) {
    const control = (id: string, label: string, keys: string, run: () => void) => {
      const b = el("button", { type: "button", id: `debug-${id}`, title: `${label} (${keys})`, disabled: true }, label);
      b.addEventListener("click", run);
      this.buttons[id] = b;
      return b;
    };
    this.bar.append(
      control("pause", "Pause", "F6: at the next line a thread runs", () => this.pause()),
      control("continue", "Continue", "F5", () => this.resume("continue")),
      control("step-over", "Step over", "F10", () => this.resume("stepOver")),
      control("step-in", "Step in", "F11", () => this.resume("stepIn")),
      control("step-out", "Step out", "Shift+F11", () => this.resume("stepOut")),
      control("step-back", "Step back", "one tick", () => this.stepBack()),
      control("reverse", "Reverse continue", "to the last earlier hit", () => this.reverseContinue()),
    );
    this.root.append(el("h3", { text: "Debugger" }), this.bar, this.where, this.editor, this.panes);
    this.render();
  }

  state(): ScriptDebugState {
    return { breakpoints: this.breakpoints.map((b) => ({ ...b })), paused: this.paused };
  }

  /** The gutter marks of one script. */
  marks(file: string): BreakpointMark[] {
    return this.breakpoints
      .filter((b) => b.file === file)
      .map((b) => ({ line: b.line, kind: b.logMessage !== undefined ? "log" : b.condition || b.hitCount ? "conditional" : "plain" }));
  }

  /** The paused line in `file` (0: none there). */
  pausedLine(file: string): number {
    const p = this.paused;
    if (!p) return 0;
    const top = p.stack[this.frame];
    if (top) return top.file === file ? top.line : 0;
    return p.file === file ? p.line : 0;
  }

  toggle(file: string, line: number): void {
    const at = this.breakpoints.findIndex((b) => b.file === file && b.line === line);
    if (at >= 0) this.breakpoints.splice(at, 1);
    else this.breakpoints.push({ file, line });
    this.send();
  }

  /** Opens the form for the breakpoint on `file:line` (made when there is none). */
  edit(file: string, line: number): void {
    let b = this.breakpoints.find((x) => x.file === file && x.line === line);
    if (!b) {
      b = { file, line };
      this.breakpoints.push(b);
      this.send();
    }
    const target = b;
    const field = (id: string, label: string, value: string, placeholder: string) => {
      const input = el("input", { type: "text", id, value, placeholder, spellcheck: "false" });
      return { input, row: el("label", {}, el("span", { text: label }), input) };
    };
    const condition = field("breakpoint-condition", "Condition", target.condition ?? "", "e.g. count > 3");
    const hits = field("breakpoint-hits", "Hit count", target.hitCount ? String(target.hitCount) : "", "pause from this hit on");
    const log = field("breakpoint-log", "Log message", target.logMessage ?? "", "log point: e.g. count is {count}");
    const save = el("button", { type: "submit", id: "breakpoint-save" }, "Save");
    const remove = el("button", { type: "button", id: "breakpoint-remove" }, "Remove");
    const cancel = el("button", { type: "button" }, "Cancel");
    this.editor.replaceChildren(el("strong", { text: `Breakpoint ${file}:${line}` }), condition.row, hits.row, log.row, el("div", {}, save, remove, cancel));
    this.editor.hidden = false;
    this.editor.onsubmit = (event) => {
      event.preventDefault();
      const count = Number(hits.input.value.trim());
      if (hits.input.value.trim() && !(Number.isInteger(count) && count >= 1)) {
        this.host.setStatus(`The hit count must be a whole number from 1, not "${hits.input.value}".`);
        return;
      }
      target.condition = condition.input.value.trim() || undefined;
      target.hitCount = hits.input.value.trim() ? count : undefined;
      target.logMessage = log.input.value.length ? log.input.value : undefined;
      this.editor.hidden = true;
      this.send();
    };
    remove.onclick = () => {
      this.editor.hidden = true;
      this.toggle(file, line);
    };
    cancel.onclick = () => (this.editor.hidden = true);
    condition.input.focus();
  }

  /** Typing moved the editor's marks: the script's breakpoints follow (sent with the next commit). */
  moveLines(file: string, lines: readonly number[]): void {
    const mine = this.breakpoints.filter((b) => b.file === file).sort((a, b) => a.line - b.line);
    if (mine.length !== lines.length) return;
    mine.forEach((b, i) => (b.line = lines[i]));
  }

  /** The document's scripts changed: the engine compiles them again for lines and names. */
  scriptsChanged(): void {
    if (this.breakpoints.length > 0 || this.sentScripts) this.send();
  }

  /** The engine paused the world (null: it runs again). */
  setPaused(inspection: DebugInspection | null): void {
    this.paused = inspection;
    this.frame = 0;
    this.render();
    this.host.marksChanged();
    if (inspection?.file && inspection.line) this.host.reveal(inspection.file, inspection.line);
  }

  /** F5, F10, F11, Shift+F11 while the world is paused, F6 (Pause) while it is not; true when the key was the debugger's. */
  key(event: KeyboardEvent): boolean {
    if (event.key === "F6" && !this.paused && this.panelShown()) {
      event.preventDefault();
      this.pause();
      return true;
    }
    if (!this.paused) return false;
    const how: ScriptResume | null =
      event.key === "F5" ? "continue" : event.key === "F10" ? "stepOver" : event.key === "F11" ? (event.shiftKey ? "stepOut" : "stepIn") : null;
    if (!how) return false;
    event.preventDefault();
    this.resume(how);
    return true;
  }

  /** F6 is the debugger's only while the Scripts panel is open (else it is the browser's). */
  private panelShown(): boolean {
    return !this.root.closest("[hidden]");
  }

  private send(): void {
    const scripts = this.host.scripts();
    this.sentScripts = scripts;
    this.host.marksChanged();
    this.render();
    void this.host
      .request("debugBreakpoints", { breakpoints: this.breakpoints.map((b) => ({ ...b })), scripts })
      .catch((error: Error) => this.host.setStatus(`The breakpoints could not be set: ${error.message}.`));
  }

  private resume(how: ScriptResume): void {
    if (!this.paused) return;
    void this.host.request("debugResume", { how }).catch((error: Error) => this.host.setStatus(`The debugger could not go on: ${error.message}.`));
  }

  private pause(): void {
    void this.host.request("debugPause", {}).catch((error: Error) => this.host.setStatus(`Pause failed: ${error.message}.`));
  }

  private stepBack(): void {
    void this.host.request("debugStepBack", {}).catch((error: Error) => this.host.setStatus(`Step back failed: ${error.message}.`));
  }

  private reverseContinue(): void {
    void this.host
      .request("debugReverseContinue", {})
      .then(({ tick }) => {
        if (tick === null) this.host.setStatus("No breakpoint pauses in the recorded history before this tick.");
      })
      .catch((error: Error) => this.host.setStatus(`Reverse continue failed: ${error.message}.`));
  }

  private render(): void {
    const p = this.paused;
    this.root.classList.toggle("paused", !!p);
    for (const id of ["continue", "step-over", "step-in", "step-out"]) this.buttons[id].disabled = !p;
    this.buttons["pause"].disabled = !!p;
    // Step back and reverse continue need a running preview, paused or not (the engine says when there is none).
    this.buttons["step-back"].disabled = !p;
    this.buttons["reverse"].disabled = !p && this.breakpoints.length === 0;
    if (!p) {
      this.where.textContent = this.breakpoints.length
        ? `${this.breakpoints.length} breakpoint${this.breakpoints.length === 1 ? "" : "s"}; the world runs.`
        : "Click the gutter beside a line to set a breakpoint.";
      this.panes.replaceChildren();
      return;
    }
    const why = p.reason === "stepBack" ? "stepped back, between ticks" : p.reason === "breakpoint" ? "breakpoint" : "step";
    this.where.textContent = p.reason === "stepBack" ? `Paused at tick ${p.tick} (${why}).` : `Paused at ${p.file}:${p.line} (${why}), tick ${p.tick}.`;
    this.where.dataset.line = String(p.line);
    this.where.dataset.tick = String(p.tick);
    const threads = el(
      "ol",
      { class: "script-threads", id: "script-threads" },
      ...p.threads.map((t) =>
        el(
          "li",
          { class: t.id === p.thread ? "current" : "" },
          el("strong", { text: `thread ${t.id}` }),
          ` ${t.state}; ${t.startedBy}${t.parent ? `, spawned by thread ${t.parent}` : ""}, started at tick ${t.startTick}; at ${t.file}:${t.line}`,
        ),
      ),
    );
    const stack = el(
      "ol",
      { class: "script-stack", id: "script-stack" },
      ...p.stack.map((f, k) => {
        const b = el(
          "button",
          { type: "button", class: k === this.frame ? "current" : "", title: "Show this frame's variables and line" },
          `${f.function} — ${f.file}:${f.line}`,
        );
        b.addEventListener("click", () => {
          this.frame = k;
          this.render();
          this.host.marksChanged();
          this.host.reveal(f.file, f.line);
        });
        return el("li", {}, b);
      }),
    );
    const rows = (list: { name: string; value: string }[]) =>
      list.map((v) => el("tr", {}, el("th", { scope: "row", text: v.name }), el("td", { text: v.value })));
    const locals = p.stack[this.frame]?.locals ?? [];
    const variables = el(
      "table",
      { class: "script-variables", id: "script-variables" },
      el(
        "tbody",
        {},
        ...(locals.length ? [el("tr", {}, el("th", { colspan: 2, class: "group", text: "Locals" })), ...rows(locals)] : []),
        ...(p.globals.length ? [el("tr", {}, el("th", { colspan: 2, class: "group", text: "Globals" })), ...rows(p.globals)] : []),
      ),
    );
    this.panes.replaceChildren(el("h4", { text: "Threads" }), threads, el("h4", { text: "Call stack" }), stack, el("h4", { text: "Variables" }), variables);
  }
}
