// The Scripts panel (docs/editor.md "Scripts"): the level's scripts (add,
// rename, delete), a code editor for the selected one (scriptEditor.ts, loaded
// when the panel first opens), the compiler's diagnostics as you type
// (compiled in scriptWorker.ts), and a console of the running world's prints
// and runtime errors, each one a link to its line.
//
// The document is the only source of truth: typing is committed to it as one
// "Edit script" command after a pause (or when the editor loses the keyboard),
// so undo steps are pauses, not keystrokes, and the preview, pack and the
// engine see the text as committed. The panel holds only what the document
// does not: which script is shown, the typing not yet committed, the last
// diagnostics and the log.

import { commands, freshScriptName, scriptNameProblem, type Command, type SectorHandlerEvent } from "../editor";
import type { ScriptLogEntry } from "../core/world";
import type { LevelDocument } from "../level/types";
import { levelNames, lineColumn, sectorNames, type Diagnostic, type LevelNames, type ScriptSource } from "../script/index";
import { el } from "./dom";
import { ScriptCompiler } from "./scriptClient";
import type { EngineRequests } from "../engine/protocol";
import type { DebugInspection } from "../engine/scriptDebugger";
import { ScriptDebugView, type ScriptDebugState } from "./scriptDebug";
import type { ScriptEditor } from "./scriptEditor";
import { handlerTargets, scriptNames, type CompletionLevel, type HandlerTargets, type ScriptNames } from "./scriptLanguage";

export interface ScriptPanelHost {
  document(): LevelDocument | null;
  /** Runs an edit through the store; false when refused (the host says why). */
  run(command: Command): boolean;
  editable(): boolean;
  undo(): void;
  redo(): void;
  focusMap(): void;
  setStatus(message: string): void;
  /** The panel was shown or hidden (the plan view's width changes). */
  toggled(open: boolean): void;
  /** Highlights a sector in the plan view (-1: back to the one under the mouse). */
  showSector(index: number): void;
  /** The engine's requests (the debugger's). */
  request: EngineRequests["request"];
}

/** Typing is committed to the document after this long without a keystroke. */
const COMMIT_DELAY_MS = 600;
/** The console keeps this many lines. */
const LOG_LIMIT = 500;
/** What a new script starts with. */
const NEW_SCRIPT = 'on start {\n  print("hello from the level")\n}\n';

export interface ScriptPanelState {
  open: boolean;
  /** The script shown, "" when the level has none. */
  selected: string;
  /** The editor's text (typing included), "" before the editor has loaded. */
  text: string;
  /** Whether typing waits to be committed. */
  pending: boolean;
  /** The diagnostics of the last compile, of every script. */
  diagnostics: { file: string; code: string; severity: string; message: string; line: number; column: number }[];
  log: ScriptLogEntry[];
  /** The sectors the plan view marks as woken by a handler. */
  markedSectors: number[];
  /** The sector the editor's hover doc shows on the map, -1 for none. */
  shownSector: number;
  /** The debugger's breakpoints and pause. */
  debug: ScriptDebugState;
}

export class ScriptPanel {
  private readonly head = el("div", { class: "script-head" });
  private readonly editorHost = el("div", { class: "script-editor", id: "script-editor" });
  private readonly status = el("div", { class: "script-status", id: "script-status", role: "status" });
  private readonly problems = el("ol", { class: "script-problems", id: "script-problems" });
  private readonly console = el("ol", { class: "script-console", id: "script-console" });
  private readonly compiler = new ScriptCompiler();
  private readonly debug: ScriptDebugView;
  private debugScripts: unknown = null;
  private editor: ScriptEditor | null = null;
  private loading: Promise<ScriptEditor | null> | null = null;
  private selected = "";
  private pending: { name: string; text: string } | null = null;
  private commitTimer: ReturnType<typeof setTimeout> | undefined;
  private diagnostics: Diagnostic[] = [];
  private sources = new Map<string, string>();
  private readonly log: ScriptLogEntry[] = [];
  private names: LevelNames = levelNames({ sectors: [], things: [] });
  /** What the scripts declare, worked out when completion first asks after a change (not on every keystroke). */
  private declared: { scripts: ScriptSource[]; names: ScriptNames } | null = null;
  /** What the last compile was asked about (a new request only when one of them changes). */
  private compiled: { scripts: ScriptSource[]; sectors: unknown; things: unknown; moves: unknown } | null = null;
  private headKey = "";
  /** The sector a hover doc in the editor shows on the map, -1 for none. */
  private shownSector = -1;
  private marks: { scripts: unknown; sectors: unknown; targets: HandlerTargets; list: number[] } | null = null;
  /** When the text last changed by typing, for the latency of its diagnostics. */
  private typedAt = -1;
  /** Milliseconds from a keystroke to its diagnostics shown, and each compile's own time in the worker (for benchmarks; the caller empties them). */
  readonly timings = { diagnostics: [] as number[], compile: [] as number[] };
  isOpen = false;

  constructor(
    private readonly root: HTMLElement,
    private readonly host: ScriptPanelHost,
  ) {
    const clear = el("button", { type: "button", class: "script-console-clear", title: "Clear the console" }, "Clear");
    clear.addEventListener("click", () => {
      this.log.length = 0;
      this.console.replaceChildren();
    });
    this.debug = new ScriptDebugView({
      request: host.request,
      scripts: () => (this.host.document()?.scripts ?? []).map((x) => ({ name: x.name, source: x.source })),
      selected: () => this.selected,
      reveal: (file, line) => this.showLine(file, line),
      marksChanged: () => this.showMarks(),
      setStatus: (message) => this.host.setStatus(message),
    });
    // The debugger's keys work wherever the keyboard is while the world is paused (they are its only meaning then).
    window.addEventListener("keydown", (event) => this.debug.key(event), true);
    root.append(
      this.head,
      this.editorHost,
      this.status,
      this.problems,
      this.debug.root,
      el("div", { class: "script-console-head" }, el("h3", { text: "Console" }), clear),
      this.console,
    );
    this.compiler.onResult = (response) => {
      this.timings.compile.push(response.compileMs);
      this.compiledResult(response.diagnostics);
    };
    this.compiler.onError = (message) => (this.status.textContent = `Diagnostics are unavailable: ${message}.`);
  }

  // ---- showing ----

  toggle(): void {
    this.setOpen(!this.isOpen);
  }

  setOpen(open: boolean): void {
    if (open === this.isOpen) return;
    if (!open) this.flush();
    this.isOpen = open;
    this.root.hidden = !open;
    this.host.toggled(open);
    if (open) {
      this.render();
      this.renderLog();
      void this.ensureEditor();
    }
  }

  /** Opens the panel on `name` (or the selected script) and gives the editor the keyboard. */
  async focusScript(name?: string): Promise<ScriptEditor | null> {
    if (name !== undefined && name !== this.selected) this.select(name);
    this.setOpen(true);
    const editor = await this.ensureEditor();
    editor?.focus();
    return editor;
  }

  private ensureEditor(): Promise<ScriptEditor | null> {
    if (!this.loading) {
      this.status.textContent = "Loading the script editor…";
      this.loading = import("./scriptEditor").then(
        ({ ScriptEditor }) => {
          const editor = new ScriptEditor(this.editorHost, this.editorHostCallbacks(), this.selectedSource(), !this.host.editable());
          this.editor = editor;
          this.sync();
          return editor;
        },
        (error: Error) => {
          this.loading = null;
          this.status.textContent = `The script editor could not load: ${error.message}. Reload the page to try again.`;
          return null;
        },
      );
    }
    return this.loading;
  }

  private editorHostCallbacks() {
    return {
      typed: (text: string) => this.typed(text),
      escape: () => {
        this.flush();
        this.host.focusMap();
      },
      blurred: () => this.flush(),
      undo: () => {
        this.flush();
        this.host.undo();
      },
      redo: () => {
        this.flush();
        this.host.redo();
      },
      level: (): CompletionLevel => ({ names: this.names, describeSector: (index: number) => this.describeSector(index) }),
      declared: () => this.declaredNames(),
      showSector: (index: number) => {
        this.shownSector = index;
        this.host.showSector(index);
      },
      toggleBreakpoint: (line: number) => this.selected && this.debug.toggle(this.selected, line),
      editBreakpoint: (line: number) => this.selected && this.debug.edit(this.selected, line),
    };
  }

  /** The engine paused the preview's world at a breakpoint or step (null: it runs again). */
  debugPaused(inspection: DebugInspection | null): void {
    this.debug.setPaused(inspection);
  }

  /** The editor's breakpoint marks and paused line for the shown script. */
  private showMarks(): void {
    this.editor?.showBreakpoints(this.debug.marks(this.selected));
    this.editor?.showDebugLine(this.debug.pausedLine(this.selected));
  }

  /** Shows a script's line (the paused one): opens the panel on it without taking the keyboard. */
  private showLine(file: string, line: number): void {
    if (file && file !== this.selected && this.host.document()?.scripts.some((x) => x.name === file)) this.select(file);
    this.setOpen(true);
    void this.ensureEditor().then((editor) => {
      if (!editor) return;
      this.showMarks();
      if (line > 0) editor.showDebugLine(this.debug.pausedLine(this.selected));
    });
  }

  // ---- the document ----

  /** Every document change (the store's listener). */
  documentChanged(doc: LevelDocument, reason: string): void {
    if (reason.startsWith("Preview ")) return;
    if (reason === "Load") {
      clearTimeout(this.commitTimer);
      this.pending = null;
      // Another level: the old one's log is not this one's.
      this.log.length = 0;
      this.console.replaceChildren();
      this.selected = doc.scripts[0]?.name ?? "";
    }
    if (doc.scripts !== this.debugScripts) {
      this.debugScripts = doc.scripts;
      this.debug.scriptsChanged();
    }
    if (this.isOpen) this.sync();
  }

  /** The running world's prints and runtime errors (the engine's scriptLog messages). */
  appendLog(entries: readonly ScriptLogEntry[]): void {
    this.log.push(...entries);
    const dropped = Math.max(0, this.log.length - LOG_LIMIT);
    this.log.splice(0, dropped);
    if (!this.isOpen) return;
    this.console.append(...entries.map((entry) => this.logLine(entry)));
    while (this.console.childElementCount > LOG_LIMIT) this.console.firstElementChild?.remove();
    this.console.lastElementChild?.scrollIntoView({ block: "nearest" });
  }

  /**
   * Writes the skeleton of a handler on a sector into the shown script (a new
   * "main" when the level has none), naming the sector first if it has no
   * name, and puts the caret in its body.
   */
  async addHandler(sector: number, event: SectorHandlerEvent): Promise<void> {
    this.flush();
    const script = this.selected || "main";
    if (!this.host.run(commands.addSectorHandler(sector, event, script))) return;
    this.selected = script;
    this.sync();
    const editor = await this.focusScript(script);
    const source = this.selectedSource();
    editor?.select(source.lastIndexOf("\n}\n"));
  }

  /** Commits the typing now (before an undo, a switch of script, leaving the editor). */
  flush(): void {
    clearTimeout(this.commitTimer);
    const pending = this.pending;
    this.pending = null;
    const doc = this.host.document();
    if (!pending || !doc) return;
    const index = doc.scripts.findIndex((s) => s.name === pending.name);
    if (index < 0 || doc.scripts[index].source === pending.text) return;
    // Refused while a drag on the map runs: the typing waits for the next try rather than being lost.
    if (!this.host.run(commands.setScriptSource(index, pending.name, pending.text)) && this.host.editable()) {
      this.pending = pending;
      this.commitTimer = setTimeout(() => this.flush(), COMMIT_DELAY_MS);
    }
  }

  state(): ScriptPanelState {
    return {
      open: this.isOpen,
      selected: this.selected,
      text: this.editor?.text ?? "",
      pending: this.pending !== null,
      diagnostics: this.diagnostics.map((d) => {
        const at = lineColumn(this.sources.get(d.file) ?? "", d.span.start);
        return { file: d.file, code: d.code, severity: d.severity, message: d.message, line: at.line, column: at.column };
      }),
      log: this.log.slice(),
      markedSectors: this.markedSectors(),
      shownSector: this.shownSector,
      debug: this.debug.state(),
    };
  }

  /** The sectors some handler of the document's scripts wakes on (kept until the scripts or the sectors change). */
  markedSectors(): number[] {
    const doc = this.host.document();
    if (!doc || doc.scripts.length === 0) return [];
    const marks = this.marks;
    if (marks && marks.scripts === doc.scripts && marks.sectors === doc.sectors) return marks.list;
    // The scripts are lexed again only when they change; a sector edit resolves the same names and tags
    // (only names and tags: the whole LevelNames walks every loop and edge, 8 ms on MAP12).
    const targets = marks?.scripts === doc.scripts ? marks.targets : handlerTargets(doc.scripts.map((s) => s.source));
    const list = targets.resolve(sectorNames(doc));
    this.marks = { scripts: doc.scripts, sectors: doc.sectors, targets, list };
    return list;
  }

  private typed(text: string): void {
    if (!this.selected) return;
    if (this.editor) this.debug.moveLines(this.selected, this.editor.breakpointLines());
    this.pending = { name: this.selected, text };
    this.typedAt = performance.now();
    clearTimeout(this.commitTimer);
    this.commitTimer = setTimeout(() => this.flush(), COMMIT_DELAY_MS);
    this.requestCompile();
  }

  /** Brings the list, the editor and the diagnostics up to the document. */
  private sync(): void {
    const doc = this.host.document();
    const scripts = doc?.scripts ?? [];
    if (!scripts.some((s) => s.name === this.selected)) this.selected = scripts[0]?.name ?? "";
    this.render();
    const editor = this.editor;
    if (editor) {
      if (!this.pending) editor.setText(this.selectedSource());
      editor.setReadOnly(!this.host.editable() || !this.selected);
      this.editorHost.classList.toggle("empty", !this.selected);
      this.showMarks();
    }
    this.requestCompile();
  }

  private requestCompile(): void {
    const doc = this.host.document();
    if (!doc || !this.editor) return;
    const last = this.compiled;
    const namesChanged = !last || last.sectors !== doc.sectors || last.things !== doc.things || last.moves !== doc.moves;
    const scripts: ScriptSource[] = doc.scripts.map((s) => (this.pending && s.name === this.pending.name ? { name: s.name, source: this.pending.text } : s));
    // Committing the typing changes the document, not the text: nothing to compile again.
    if (!namesChanged && last && sameScripts(last.scripts, scripts)) return;
    if (namesChanged) this.names = levelNames(doc);
    this.compiled = { scripts, sectors: doc.sectors, things: doc.things, moves: doc.moves };
    this.sources = new Map(scripts.map((s) => [s.name, s.source]));
    this.compiler.compile(scripts, this.names);
  }

  private declaredNames(): ScriptNames {
    const scripts = this.compiled?.scripts ?? [];
    if (this.declared?.scripts !== scripts) this.declared = { scripts, names: scriptNames(scripts.map((s) => s.source)) };
    return this.declared.names;
  }

  private compiledResult(diagnostics: Diagnostic[]): void {
    const editor = this.editor;
    this.diagnostics = diagnostics;
    if (editor && this.sources.get(this.selected) === editor.text) {
      editor.showDiagnostics(diagnostics.filter((d) => d.file === this.selected));
      if (this.typedAt >= 0) {
        this.timings.diagnostics.push(performance.now() - this.typedAt);
        this.typedAt = -1;
      }
    }
    this.renderProblems();
  }

  // ---- the script list ----

  private select(name: string): void {
    if (name === this.selected) return;
    this.flush();
    this.selected = name;
    this.sync();
  }

  private add(): void {
    const doc = this.host.document();
    if (!doc) return;
    const name = freshScriptName(doc, doc.scripts.length ? "script" : "main");
    this.flush();
    if (!this.host.run(commands.addScript(name, NEW_SCRIPT))) return;
    this.selected = name;
    this.sync();
    void this.focusScript();
  }

  private rename(input: HTMLInputElement): void {
    const doc = this.host.document();
    const index = doc?.scripts.findIndex((s) => s.name === this.selected) ?? -1;
    const name = input.value.trim();
    if (!doc || index < 0 || name === this.selected) return;
    const problem = scriptNameProblem(doc, name, index);
    if (problem) {
      input.value = this.selected;
      return this.host.setStatus(problem);
    }
    this.flush();
    const old = this.selected;
    this.selected = name;
    if (!this.host.run(commands.renameScript(index, name))) this.selected = old;
    this.sync();
  }

  private remove(): void {
    const doc = this.host.document();
    const index = doc?.scripts.findIndex((s) => s.name === this.selected) ?? -1;
    if (index < 0) return;
    this.flush();
    this.host.run(commands.deleteScript(index, this.selected));
    this.sync();
  }

  private selectedSource(): string {
    return this.host.document()?.scripts.find((s) => s.name === this.selected)?.source ?? "";
  }

  private describeSector(index: number): string {
    const sector = this.host.document()?.sectors[index];
    if (!sector) return `sector ${index}`;
    return `sector ${index}: floor ${sector.floor}, ceiling ${sector.ceiling}, light ${sector.light}${sector.tag ? `, tag ${sector.tag}` : ""}`;
  }

  // ---- rendering ----

  private render(): void {
    const doc = this.host.document();
    const scripts = doc?.scripts ?? [];
    const editable = this.host.editable();
    const key = JSON.stringify([scripts.map((s) => s.name), this.selected, editable, doc === null]);
    if (key === this.headKey) return;
    this.headKey = key;
    const close = el("button", { type: "button", class: "script-close", title: "Close the Scripts panel", "aria-label": "Close" }, "×");
    close.addEventListener("click", () => this.setOpen(false));
    const title = el("div", { class: "script-title" }, el("h2", { text: "Scripts" }), close);
    if (!doc) return this.head.replaceChildren(title, el("p", { class: "empty" }, "No level is open."));
    const add = el("button", { type: "button", id: "script-add", title: "Add a script to the level", disabled: !editable }, "Add");
    add.addEventListener("click", () => this.add());
    if (scripts.length === 0) {
      this.head.replaceChildren(title, el("p", { class: "empty" }, "This level has no scripts. Add one to give it doors, lifts and events."), add);
      return;
    }
    const list = el("select", { id: "script-select", "aria-label": "Script" });
    for (const s of scripts) list.append(el("option", { value: s.name, text: s.name, selected: s.name === this.selected }));
    list.addEventListener("change", () => this.select(list.value));
    const name = el("input", { type: "text", id: "script-name", "aria-label": "Script name", value: this.selected, disabled: !editable, spellcheck: "false" });
    name.addEventListener("change", () => this.rename(name));
    const remove = el("button", { type: "button", id: "script-delete", title: "Delete this script (Ctrl+Z brings it back)", disabled: !editable }, "Delete");
    remove.addEventListener("click", () => this.remove());
    this.head.replaceChildren(title, el("div", { class: "script-list" }, list, name, add, remove));
  }

  private renderProblems(): void {
    const errors = this.diagnostics.filter((d) => d.severity === "error").length;
    const warnings = this.diagnostics.length - errors;
    const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? "" : "s"}`;
    this.status.textContent =
      errors || warnings
        ? `${[errors ? plural(errors, "error") : "", warnings ? plural(warnings, "warning") : ""].filter(Boolean).join(", ")}${errors ? ": the level runs without its scripts until they are fixed." : "."}`
        : this.host.document()?.scripts.length
          ? "No problems."
          : "";
    this.status.dataset.errors = String(errors);
    this.status.dataset.warnings = String(warnings);
    this.problems.replaceChildren(
      ...this.diagnostics.map((d) => {
        const at = lineColumn(this.sources.get(d.file) ?? "", d.span.start);
        const go = el(
          "button",
          { type: "button", class: `script-problem ${d.severity}`, title: "Show it in the script" },
          `${d.severity}[${d.code}] ${d.file}:${at.line}:${at.column} ${d.message}`,
        );
        go.addEventListener("click", () => void this.reveal(d.file, d.span.start, d.span.end - d.span.start));
        const fix = d.fix;
        if (!fix || !this.host.editable()) return el("li", {}, go);
        const apply = el("button", { type: "button", class: "script-fix", title: `Replace with ${fix.text}` }, `Fix: ${fix.text}`);
        apply.addEventListener("click", () => this.applyFix(d));
        return el("li", {}, go, apply);
      }),
    );
  }

  /** Applies a diagnostic's "did you mean" to the source it was compiled from. */
  private applyFix(d: Diagnostic): void {
    const fix = d.fix;
    const source = this.sources.get(d.file);
    const doc = this.host.document();
    if (!fix || source === undefined || !doc) return;
    const text = source.slice(0, fix.span.start) + fix.text + source.slice(fix.span.end);
    if (d.file === this.selected && this.editor) {
      // Typed since that compile: the list is about to show the new diagnostics, with their own fixes.
      if (this.editor.text !== source) return;
      // Through the editor, as typing: the caret stays and the commit follows.
      this.editor.view.dispatch({ changes: { from: fix.span.start, to: fix.span.end, insert: fix.text } });
      this.flush();
      return;
    }
    const index = doc.scripts.findIndex((s) => s.name === d.file);
    if (index >= 0) this.host.run(commands.setScriptSource(index, d.file, text));
  }

  /** Shows a place in a script: selects the script, selects the text, gives the editor the keyboard. */
  private async reveal(file: string, offset: number, length: number): Promise<void> {
    const editor = await this.focusScript(file);
    editor?.select(offset, length);
  }

  private renderLog(): void {
    this.console.replaceChildren(...this.log.map((entry) => this.logLine(entry)));
  }

  private logLine(entry: ScriptLogEntry): HTMLElement {
    // A runtime error names its script and line ("doors:5: ..."); a print only its line, in the shown script when there are several.
    const named = entry.kind === "error" ? /\) ([A-Za-z_][A-Za-z0-9_.-]*):(\d+): /.exec(entry.text) : null;
    const item = el(
      "li",
      { class: `script-log ${entry.kind}` },
      el("span", { class: "script-log-tick", text: String(entry.tick) }),
      el("span", { class: "script-log-text", text: entry.text }),
    );
    const line = named ? Number(named[2]) : entry.line;
    if (line > 0) {
      item.tabIndex = 0;
      item.title = `Go to line ${line}`;
      item.addEventListener("click", () => {
        const scripts = this.host.document()?.scripts ?? [];
        const file = named?.[1] ?? (scripts.length === 1 ? scripts[0].name : this.selected);
        void this.focusScript(file).then((editor) => editor?.gotoLine(line));
      });
    }
    return item;
  }
}

function sameScripts(a: readonly ScriptSource[], b: readonly ScriptSource[]): boolean {
  return a.length === b.length && a.every((s, i) => s.name === b[i].name && s.source === b[i].source);
}
