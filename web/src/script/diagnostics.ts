// Compiler diagnostics and their text form, laid out as Rust's:
//
//   error[S0201]: unknown name `cuont`
//    --> doors:3:9
//     |
//   3 |   print(cuont)
//     |         ^^^^^ not found in this scope
//     |
//     = help: did you mean `count`?
//
// Spans are UTF-16 offsets into the script's source (what an editor uses); the
// rendered column counts code points from 1.

export interface Span {
  start: number;
  end: number;
}

export type DiagnosticSeverity = "error" | "warning";

export interface Label {
  span: Span;
  message: string;
  /** The primary label is drawn with ^^^, the others with ---. */
  primary: boolean;
}

export interface Diagnostic {
  code: string;
  severity: DiagnosticSeverity;
  message: string;
  /** The script's name (its `name` in the level's `scripts`). */
  file: string;
  /** The primary label's span. */
  span: Span;
  labels: Label[];
  notes: string[];
  helps: string[];
  /** A replacement that fixes it ("did you mean"), for editors' quick fixes. */
  fix?: { span: Span; text: string };
}

export interface DiagnosticOptions {
  label?: string;
  secondary?: { span: Span; message: string }[];
  note?: string;
  help?: string;
  fix?: { span: Span; text: string };
}

/** Codes S05xx are warnings; every other code is an error. */
export function severityOf(code: string): DiagnosticSeverity {
  return code.startsWith("S05") ? "warning" : "error";
}

export function diagnostic(code: string, file: string, span: Span, message: string, options: DiagnosticOptions = {}): Diagnostic {
  const labels: Label[] = [{ span, message: options.label ?? "", primary: true }];
  for (const s of options.secondary ?? []) labels.push({ span: s.span, message: s.message, primary: false });
  return {
    code,
    severity: severityOf(code),
    message,
    file,
    span,
    labels,
    notes: options.note ? [options.note] : [],
    helps: options.help ? [options.help] : [],
    fix: options.fix,
  };
}

/** Line (1-based) and column (1-based, in code points) of a UTF-16 offset. */
export function lineColumn(source: string, offset: number): { line: number; column: number; lineStart: number } {
  let line = 1;
  let lineStart = 0;
  const end = Math.min(offset, source.length);
  for (let i = 0; i < end; i++) {
    if (source.charCodeAt(i) === 10) {
      line++;
      lineStart = i + 1;
    }
  }
  return { line, column: codePoints(source, lineStart, end) + 1, lineStart };
}

function codePoints(source: string, from: number, to: number): number {
  let count = 0;
  for (let i = from; i < to; i++) {
    const c = source.charCodeAt(i);
    if (c < 0xdc00 || c > 0xdfff) count++;
  }
  return count;
}

function lineText(source: string, lineStart: number): string {
  const end = source.indexOf("\n", lineStart);
  return source.slice(lineStart, end < 0 ? source.length : end).replace(/\r$/, "");
}

/** The text of one diagnostic, as `wrightwood check` prints it. */
export function renderDiagnostic(d: Diagnostic, source: string): string {
  const at = lineColumn(source, d.span.start);
  const labels = [...d.labels].sort((a, b) => a.span.start - b.span.start || Number(b.primary) - Number(a.primary));
  const placed = labels.map((l) => ({ label: l, at: lineColumn(source, l.span.start) }));
  const gutter = String(Math.max(...placed.map((p) => p.at.line))).length;
  const pad = " ".repeat(gutter);
  const out = [`${d.severity}[${d.code}]: ${d.message}`, `${pad}--> ${d.file}:${at.line}:${at.column}`, `${pad} |`];
  let lastLine = -1;
  for (const { label, at: where } of placed) {
    const text = lineText(source, where.lineStart);
    if (where.line !== lastLine) {
      if (lastLine >= 0 && where.line > lastLine + 1) out.push(`${pad} |`);
      out.push(`${String(where.line).padStart(gutter)} | ${text}`.trimEnd());
      lastLine = where.line;
    }
    const lineEnd = where.lineStart + text.length;
    const width = Math.max(1, codePoints(source, label.span.start, Math.min(label.span.end, lineEnd)));
    const mark = (label.primary ? "^" : "-").repeat(width);
    const indent = " ".repeat(where.column - 1);
    out.push(`${pad} | ${indent}${mark}${label.message ? " " + label.message : ""}`.trimEnd());
  }
  if (d.notes.length || d.helps.length) out.push(`${pad} |`);
  for (const note of d.notes) out.push(`${pad} = note: ${note}`);
  for (const help of d.helps) out.push(`${pad} = help: ${help}`);
  return out.join("\n");
}

/** Every diagnostic, errors and warnings in source order, with a summary line. */
export function renderDiagnostics(diagnostics: readonly Diagnostic[], sources: ReadonlyMap<string, string>): string {
  const blocks = diagnostics.map((d) => renderDiagnostic(d, sources.get(d.file) ?? ""));
  const errors = diagnostics.filter((d) => d.severity === "error").length;
  const warnings = diagnostics.length - errors;
  if (errors || warnings) {
    const parts: string[] = [];
    if (errors) parts.push(`${errors} error${errors === 1 ? "" : "s"}`);
    if (warnings) parts.push(`${warnings} warning${warnings === 1 ? "" : "s"}`);
    blocks.push(`${errors ? "error" : "warning"}: ${parts.join(", ")}`);
  }
  return blocks.join("\n\n");
}
