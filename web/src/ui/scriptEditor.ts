// The script panel's code editor: CodeMirror 6 with the script language's
// highlighting (scriptLanguage.ts, on the compiler's lexer), the compiler's
// diagnostics as lint marks with a gutter and one-click "did you mean" fixes,
// completion and hover docs. The panel loads this module only when it opens,
// so CodeMirror is not part of the page's first load.
//
// The editor has no undo history of its own: its text is committed to the
// level document (the panel does that after a pause in typing), and Ctrl+Z in
// it is the app's undo, so one history covers the map and the scripts.

import { autocompletion, closeBrackets, closeBracketsKeymap, completionStatus, type CompletionContext, type CompletionResult } from "@codemirror/autocomplete";
import { defaultKeymap, indentWithTab } from "@codemirror/commands";
import { bracketMatching, HighlightStyle, indentOnInput, StreamLanguage, syntaxHighlighting, type StringStream } from "@codemirror/language";
import { lintGutter, setDiagnostics, type Diagnostic as LintDiagnostic } from "@codemirror/lint";
import { Annotation, Compartment, EditorState, Prec, RangeSet, StateEffect, StateField } from "@codemirror/state";
import {
  Decoration,
  drawSelection,
  EditorView,
  gutter,
  GutterMarker,
  highlightActiveLine,
  highlightActiveLineGutter,
  hoverTooltip,
  keymap,
  lineNumbers,
  type DecorationSet,
} from "@codemirror/view";
import { tags } from "@lezer/highlight";
import { renderDiagnostic, type Diagnostic } from "../script/index";
import { completionsAt, hoverAt, lineTokens, type CompletionLevel, type LineToken, type ScriptNames } from "./scriptLanguage";

export interface ScriptEditorHost {
  /** The text changed by typing (not by setText). */
  typed(text: string): void;
  /** Escape with no completion or tooltip open: leave the editor. */
  escape(): void;
  /** The editor lost the keyboard. */
  blurred(): void;
  undo(): void;
  redo(): void;
  /** The level's names and what the scripts declare, for completion and hover. */
  level(): CompletionLevel;
  declared(): ScriptNames;
  /** Show sector `index` on the map while its hover doc is up (-1: no longer). */
  showSector(index: number): void;
  /** A click in the breakpoint gutter on `line` (1-based): set or clear its breakpoint. */
  toggleBreakpoint(line: number): void;
  /** A right-click there: edit its condition, hit count or log message. */
  editBreakpoint(line: number): void;
}

/** How the breakpoint gutter marks a line: a plain breakpoint, one with a condition or hit count, a log point. */
export type BreakpointMark = { line: number; kind: "plain" | "conditional" | "log" };

const setBreakpointMarks = StateEffect.define<readonly BreakpointMark[]>();
const setDebugLine = StateEffect.define<number>();

class BreakpointMarker extends GutterMarker {
  constructor(readonly kind: BreakpointMark["kind"] | "spacer") {
    super();
  }
  override eq(other: BreakpointMarker): boolean {
    return other.kind === this.kind;
  }
  override toDOM(): Node {
    const dot = document.createElement("span");
    dot.className = `cm-breakpoint ${this.kind}`;
    dot.textContent = this.kind === "log" ? "◆" : "●";
    return dot;
  }
}

/** The breakpoints' gutter marks (moved with the text as it is edited, replaced when the panel sends them). */
const breakpointField = StateField.define<RangeSet<GutterMarker>>({
  create: () => RangeSet.empty,
  update(set, tr) {
    set = set.map(tr.changes);
    for (const effect of tr.effects) {
      if (!effect.is(setBreakpointMarks)) continue;
      const doc = tr.state.doc;
      const marks = effect.value.filter((m) => m.line >= 1 && m.line <= doc.lines).sort((a, b) => a.line - b.line);
      set = RangeSet.of(marks.map((m) => new BreakpointMarker(m.kind).range(doc.line(m.line).from)));
    }
    return set;
  },
});

/** The paused thread's line (0: none), highlighted. */
const debugLineField = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(set, tr) {
    set = set.map(tr.changes);
    for (const effect of tr.effects) {
      if (!effect.is(setDebugLine)) continue;
      const doc = tr.state.doc;
      set =
        effect.value >= 1 && effect.value <= doc.lines
          ? Decoration.set([Decoration.line({ class: "cm-debug-line" }).range(doc.line(effect.value).from)])
          : Decoration.none;
    }
    return set;
  },
  provide: (field) => EditorView.decorations.from(field),
});

/** Marks a change that came from the document, not from typing. */
const fromDocument = Annotation.define<boolean>();

let cachedLine = "";
let cachedTokens: LineToken[] = [];

function tokenAt(stream: StringStream): string | null {
  if (stream.string !== cachedLine || stream.sol()) {
    cachedLine = stream.string;
    cachedTokens = lineTokens(stream.string);
  }
  const token = cachedTokens.find((t) => t.end > stream.pos);
  if (!token) {
    stream.skipToEnd();
    return null;
  }
  if (token.start > stream.pos) {
    stream.pos = token.start;
    return null;
  }
  stream.pos = token.end;
  return token.style;
}

export const scriptLanguage = StreamLanguage.define<null>({
  name: "wrightwood-script",
  startState: () => null,
  token: tokenAt,
  tokenTable: { builtin: tags.standard(tags.variableName), variable: tags.variableName, bracket: tags.bracket },
  languageData: { commentTokens: { line: "//" } },
});

const highlightStyle = HighlightStyle.define([
  { tag: tags.keyword, color: "#c792ea" },
  { tag: tags.atom, color: "#f78c6c" },
  { tag: tags.number, color: "#f78c6c" },
  { tag: tags.string, color: "#c3e88d" },
  { tag: tags.comment, color: "#6b7386", fontStyle: "italic" },
  { tag: tags.standard(tags.variableName), color: "#82aaff" },
  { tag: tags.operator, color: "#89ddff" },
]);

const theme = EditorView.theme(
  {
    "&": { height: "100%", fontSize: "12px", backgroundColor: "#0f1115", color: "#d6dae3" },
    ".cm-scroller": { fontFamily: "ui-monospace, SFMono-Regular, Menlo, Consolas, monospace", lineHeight: "1.5" },
    ".cm-gutters": { backgroundColor: "#14161c", color: "#5c6370", border: "none" },
    ".cm-activeLine": { backgroundColor: "#1a1d25" },
    ".cm-activeLineGutter": { backgroundColor: "#1a1d25" },
    "&.cm-focused .cm-cursor": { borderLeftColor: "#e6e6e6" },
    ".cm-tooltip": { backgroundColor: "#1b1e26", border: "1px solid #333844", color: "#d6dae3" },
    ".cm-diagnosticText pre, .cm-script-doc pre": { margin: 0, whiteSpace: "pre", fontSize: "11px" },
    ".cm-breakpoint-gutter .cm-gutterElement": { width: "14px", cursor: "pointer", textAlign: "center" },
    ".cm-breakpoint": { color: "#e5484d", fontSize: "11px" },
    ".cm-breakpoint.conditional": { color: "#f5a524" },
    ".cm-breakpoint.log": { color: "#4cc38a" },
    ".cm-breakpoint.spacer": { visibility: "hidden" },
    ".cm-debug-line": { backgroundColor: "#4a3b12 !important", outline: "1px solid #f5a524" },
  },
  { dark: true },
);

export class ScriptEditor {
  readonly view: EditorView;
  private readonly editable = new Compartment();

  constructor(parent: HTMLElement, host: ScriptEditorHost, text: string, readOnly: boolean) {
    const complete = (context: CompletionContext): CompletionResult | null => {
      const line = context.state.doc.lineAt(context.pos);
      const answer = completionsAt(line.text, context.pos - line.from, host.level(), host.declared(), context.explicit);
      if (!answer) return null;
      return { from: line.from + answer.from, options: answer.options, validFor: /^[A-Za-z0-9_ ]*$/ };
    };
    const hover = hoverTooltip((view, pos) => {
      const line = view.state.doc.lineAt(pos);
      const answer = hoverAt(line.text, pos - line.from, host.level());
      if (!answer) return null;
      return {
        pos: line.from + answer.from,
        end: line.from + answer.to,
        above: true,
        create: () => {
          const dom = document.createElement("div");
          dom.className = "cm-script-doc";
          const title = document.createElement("strong");
          title.textContent = answer.title;
          const doc = document.createElement("div");
          doc.textContent = answer.doc;
          dom.append(title, doc);
          const sector = answer.sector;
          if (sector === undefined) return { dom };
          host.showSector(sector);
          return { dom, destroy: () => host.showSector(-1) };
        },
      };
    });
    this.view = new EditorView({
      parent,
      state: EditorState.create({
        doc: text,
        extensions: [
          // Before autocompletion(), whose own keymap is also of the highest precedence.
          Prec.highest(
            keymap.of([
              { key: "Mod-z", run: () => (host.undo(), true), preventDefault: true },
              { key: "Mod-y", run: () => (host.redo(), true), preventDefault: true },
              { key: "Mod-Shift-z", run: () => (host.redo(), true), preventDefault: true },
              // Escape closes a completion list that is shown; otherwise (a query still pending included) it leaves the editor.
              { key: "Escape", run: (view) => completionStatus(view.state) !== "active" && (host.escape(), true) },
            ]),
          ),
          breakpointField,
          debugLineField,
          gutter({
            class: "cm-breakpoint-gutter",
            markers: (view) => view.state.field(breakpointField),
            initialSpacer: () => new BreakpointMarker("spacer"),
            domEventHandlers: {
              mousedown: (view, block, event) => {
                if ((event as MouseEvent).button !== 0) return false;
                host.toggleBreakpoint(view.state.doc.lineAt(block.from).number);
                return true;
              },
              contextmenu: (view, block, event) => {
                event.preventDefault();
                host.editBreakpoint(view.state.doc.lineAt(block.from).number);
                return true;
              },
            },
          }),
          lineNumbers(),
          highlightActiveLineGutter(),
          drawSelection(),
          highlightActiveLine(),
          indentOnInput(),
          bracketMatching(),
          closeBrackets(),
          scriptLanguage,
          syntaxHighlighting(highlightStyle),
          lintGutter(),
          autocompletion({ override: [complete], icons: false }),
          hover,
          theme,
          this.editable.of(readOnlyExtensions(readOnly)),
          keymap.of([...closeBracketsKeymap, indentWithTab, ...defaultKeymap]),
          EditorView.updateListener.of((update) => {
            if (update.docChanged && !update.transactions.some((t) => t.annotation(fromDocument))) host.typed(update.state.doc.toString());
            if (update.focusChanged && !update.view.hasFocus) host.blurred();
          }),
        ],
      }),
    });
  }

  get text(): string {
    return this.view.state.doc.toString();
  }

  /** Shows `text` (the document's): only the part that differs is replaced, so the caret stays where it can. */
  setText(text: string): void {
    const old = this.text;
    if (old === text) return;
    let start = 0;
    const shorter = Math.min(old.length, text.length);
    while (start < shorter && old.charCodeAt(start) === text.charCodeAt(start)) start++;
    let end = 0;
    while (end < shorter - start && old.charCodeAt(old.length - 1 - end) === text.charCodeAt(text.length - 1 - end)) end++;
    this.view.dispatch({
      changes: { from: start, to: old.length - end, insert: text.slice(start, text.length - end) },
      annotations: fromDocument.of(true),
    });
  }

  setReadOnly(readOnly: boolean): void {
    this.view.dispatch({ effects: this.editable.reconfigure(readOnlyExtensions(readOnly)) });
  }

  /** Shows the compiler's diagnostics for the editor's current text. */
  showDiagnostics(diagnostics: readonly Diagnostic[]): void {
    const source = this.text;
    const length = source.length;
    const marks: LintDiagnostic[] = diagnostics.map((d) => {
      const from = Math.min(d.span.start, length);
      const to = Math.max(from, Math.min(d.span.end, length));
      const fix = d.fix;
      return {
        from,
        to,
        severity: d.severity,
        source: d.code,
        message: d.message,
        renderMessage: () => {
          const pre = document.createElement("pre");
          pre.textContent = renderDiagnostic(d, source);
          return pre;
        },
        actions: fix
          ? [
              {
                name: `Replace with ${fix.text}`,
                // `from` is where the mark is now (typing since the compile moved it); the fix keeps its place relative to it.
                apply: (view: EditorView, markFrom: number) => {
                  const start = markFrom + (fix.span.start - d.span.start);
                  view.dispatch({ changes: { from: start, to: start + (fix.span.end - fix.span.start), insert: fix.text } });
                  view.focus();
                },
              },
            ]
          : [],
      };
    });
    this.view.dispatch(setDiagnostics(this.view.state, marks));
  }

  focus(): void {
    this.view.focus();
  }

  /** Marks the shown script's breakpoints in the gutter. */
  showBreakpoints(marks: readonly BreakpointMark[]): void {
    this.view.dispatch({ effects: setBreakpointMarks.of(marks) });
  }

  /** Highlights the paused thread's line (0: none) and scrolls to it. */
  showDebugLine(line: number): void {
    const doc = this.view.state.doc;
    const effects: StateEffect<unknown>[] = [setDebugLine.of(line)];
    if (line >= 1 && line <= doc.lines) effects.push(EditorView.scrollIntoView(doc.line(line).from, { y: "center" }));
    this.view.dispatch({ effects });
  }

  /** The lines marked now (after edits moved them). */
  breakpointLines(): number[] {
    const lines: number[] = [];
    const iter = this.view.state.field(breakpointField).iter();
    for (; iter.value; iter.next()) lines.push(this.view.state.doc.lineAt(iter.from).number);
    return lines;
  }

  /** Puts the caret at the start of `line` (1-based) and scrolls it into view. */
  gotoLine(line: number, column = 1): void {
    const doc = this.view.state.doc;
    const at = doc.line(Math.max(1, Math.min(line, doc.lines)));
    const pos = Math.min(at.to, at.from + Math.max(0, column - 1));
    this.view.dispatch({ selection: { anchor: pos }, effects: EditorView.scrollIntoView(pos, { y: "center" }) });
  }

  /** Places the caret at an offset and selects `length` characters after it. */
  select(from: number, length = 0): void {
    const size = this.view.state.doc.length;
    const anchor = Math.min(from, size);
    this.view.dispatch({ selection: { anchor, head: Math.min(size, anchor + length) }, effects: EditorView.scrollIntoView(anchor, { y: "center" }) });
  }

  destroy(): void {
    this.view.destroy();
  }
}

/** A read-only editor stays focusable (so keys typed in it never reach the map's shortcuts); it only refuses changes. */
function readOnlyExtensions(readOnly: boolean) {
  return EditorState.readOnly.of(readOnly);
}
