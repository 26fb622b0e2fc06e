// The dialogs behind Doom Builder's keys: F4 map analysis (the validator's
// problems, as in the issue panel), ? the key reference, Ctrl+F find and
// replace over names, tags, specials and materials.

import { checkFindValue, commands, FIND_FIELDS, findValues, type Command, type FindField, type FindResult } from "../editor";
import type { LevelDocument, Problem } from "../level";
import { modal } from "./dialogs";
import { el } from "./dom";
import { IssuePanel, type IssueHost } from "./issuePanel";

/** F4: every problem of the level in a dialog; clicking one closes it and shows the place on the map. */
export function showAnalysis(doc: LevelDocument, problems: readonly Problem[], host: IssueHost, done: () => void): void {
  const errors = problems.filter((p) => p.severity === "error").length;
  const warnings = problems.length - errors;
  const body = el("div", { class: "analysis-body" });
  const close = el("button", { type: "button", text: "Close" });
  const dialog = el(
    "div",
    { class: "modal analysis", role: "dialog", "aria-modal": "true", "aria-labelledby": "analysis-title" },
    el("h2", {
      id: "analysis-title",
      text: problems.length
        ? `Map analysis: ${errors} error${errors === 1 ? "" : "s"}, ${warnings} warning${warnings === 1 ? "" : "s"}`
        : "Map analysis: no problems found",
    }),
    body,
    el("div", { class: "modal-actions" }, close),
  );
  const shut = modal(dialog, "analysis-dialog", done);
  const finish = () => {
    shut();
    done();
  };
  new IssuePanel(body, {
    ...host,
    zoomTo: (point) => {
      finish();
      host.zoomTo(point);
    },
    fix: (fix) => {
      host.fix(fix);
      finish();
    },
  }).render(doc, problems);
  close.addEventListener("click", finish);
  close.focus();
}

/** The keys, as the key reference (?) lists them and docs/editor.md describes them. */
export const KEY_REFERENCE: [string, string][] = [
  ["V  L  S  T", "Vertices, edges (lines), sectors, things mode"],
  ["D", "Draw: click corners, close on the first point (the shape list picks rectangle or circle)"],
  ["Ctrl+A", "Select every element of the current mode"],
  ["Delete", "Delete the selection (a portal edge: merge the sectors either side)"],
  ["J / Shift+J", "Join the selected sectors (walls kept) / merge them (walls between them removed)"],
  ["M", "Merge the selected sectors"],
  ["I, Insert, double-click an edge", "Insert a vertex on the edge under the mouse (things mode: Insert places a thing)"],
  ["H / Shift+H", "Flip the selection horizontally / vertically"],
  ["R / Shift+R, Ctrl+R", "Rotate the selection 90° / −90°; rotate or scale by typed amounts"],
  ["Ctrl+C  Ctrl+X  Ctrl+V  Ctrl+D", "Copy, cut, paste at the mouse, duplicate"],
  ["Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y", "Undo / redo"],
  [
    "Ctrl+Shift+C / Ctrl+Shift+V",
    "Copy / paste texture properties (a side's textures and offsets, a sector's flats): the selection, or the surface under the mouse in 3D",
  ],
  ["Enter (3D, over a surface)", "Choose its texture or flat in the texture browser (also the right-click menu)"],
  [
    "Ctrl+drag, arrows, Shift+A (3D, on a wall)",
    "Move its texture offsets with the mouse / by 1 (Shift: 8); auto-align the walls carrying its texture (walking: the wall ahead)",
  ],
  ["Right-click a sector", "Make door, build stairs (also the sector's properties), or add a script handler"],
  ["[  ]", "Grid smaller / larger"],
  ["G", "Snap to vertices and edges on or off"],
  ["F", "Fit the level in the view"],
  ["F4", "Map analysis: every problem of the level"],
  ["Ctrl+F, F3", "Find and replace names, tags, specials and materials"],
  ["3, Shift+3", "3D view beside the plan, full screen 3D"],
  ["P", "Walk from the mouse (W A S D, Esc stops)"],
  ["Ctrl+S, Ctrl+O", "Save the level as a file, open a file"],
  ["F5, F10, F11, Shift+F11", "Scripts debugger, while paused: continue, step over, step in, step out (click the editor's gutter for a breakpoint)"],
  ["F6", "Scripts debugger (panel open): pause at the next line a script thread runs"],
  ["Enter, Escape in a field", "Commit, or put the value back; the map has the keyboard again"],
  ["?", "This list"],
];

export function showKeyReference(done: () => void): void {
  const close = el("button", { type: "button", text: "Close" });
  const rows = KEY_REFERENCE.map(([keys, what]) => el("tr", {}, el("th", { scope: "row" }, el("kbd", { text: keys })), el("td", { text: what })));
  const dialog = el(
    "div",
    { class: "modal keys", role: "dialog", "aria-modal": "true", "aria-labelledby": "keys-title" },
    el("h2", { id: "keys-title", text: "Keys" }),
    el("table", { class: "key-table" }, el("tbody", {}, ...rows)),
    el("div", { class: "modal-actions" }, close),
  );
  const shut = modal(dialog, "keys-dialog", done);
  close.addEventListener("click", () => {
    shut();
    done();
  });
  close.focus();
}

export interface FindHost {
  document(): LevelDocument;
  /** Selects what was found (sectors in sectors mode, else the edges). */
  select(found: FindResult): void;
  /** Runs an edit; false when refused (the host's status line says why). */
  run(command: Command): boolean;
  editable(): boolean;
}

/** Ctrl+F: find a name, tag, special or material; select where it is used, or replace it everywhere. */
export function showFindReplace(host: FindHost, done: () => void): void {
  const field = el("select", { id: "find-field", "aria-label": "Search in" });
  for (const [value, label] of Object.entries(FIND_FIELDS)) field.append(el("option", { value, text: label }));
  const find = el("input", { type: "text", id: "find-value", "aria-label": "Find" });
  const replace = el("input", { type: "text", id: "replace-value", "aria-label": "Replace with", disabled: !host.editable() });
  const result = el("p", { id: "find-result", class: "muted", role: "status", text: "Type a value and press Enter to select where it is used." });
  const findButton = el("button", { type: "submit", class: "primary", text: "Find and select" });
  const replaceButton = el("button", { type: "button", id: "replace-all", text: "Replace all", disabled: !host.editable() });
  const close = el("button", { type: "button", text: "Close" });
  const form = el(
    "form",
    { class: "modal find", role: "dialog", "aria-modal": "true", "aria-labelledby": "find-title" },
    el("h2", { id: "find-title", text: "Find and replace" }),
    el("label", { class: "prop-row" }, el("span", { text: "In" }), field),
    el("label", { class: "prop-row" }, el("span", { text: "Find" }), find),
    el("label", { class: "prop-row" }, el("span", { text: "Replace with" }), replace),
    result,
    el("div", { class: "modal-actions" }, close, replaceButton, findButton),
  );
  const shut = modal(form, "find-dialog", done);
  const which = () => field.value as FindField;
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    const problem = checkFindValue(which(), find.value, "searched");
    if (problem) return void (result.textContent = problem);
    const found = findValues(host.document(), which(), find.value.trim());
    host.select(found);
    result.textContent = found.count
      ? `Found ${found.count} use${found.count === 1 ? "" : "s"}: ${found.sectors.length} sector${found.sectors.length === 1 ? "" : "s"} and ${found.edges.length} edge${found.edges.length === 1 ? "" : "s"}, now selected.`
      : `No ${FIND_FIELDS[which()].toLowerCase()} equal "${find.value.trim()}".`;
  });
  replaceButton.addEventListener("click", () => {
    const before = findValues(host.document(), which(), find.value.trim()).count;
    const command = commands.replaceValues(which(), find.value, replace.value);
    const applied = command.apply(host.document());
    if (!applied.ok) return void (result.textContent = applied.message);
    if (host.run(command))
      result.textContent = `Replaced ${before} use${before === 1 ? "" : "s"} of "${find.value.trim()}" with "${replace.value.trim()}". Ctrl+Z undoes it.`;
  });
  close.addEventListener("click", () => {
    shut();
    done();
  });
  find.focus();
}
