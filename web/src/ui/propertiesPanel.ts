// The properties panel: fields for what is selected. With several items
// selected a field edits all of them at once (one command, so one undo step);
// a field whose values differ shows blank ("mixed"). With nothing selected it
// shows the level's own name. It renders from the document and the selection
// and keeps nothing of its own.

import { commands, type Command, type EdgePair, type Selection } from "../editor";
import { edgeKey, EdgeFlag, type Edge, type LevelDocument } from "../level";
import { el, showContent } from "./dom";

export interface PropertiesHost {
  /** Runs an edit through the store; false when it was refused (the host says why). */
  run(command: Command): boolean;
  /** Whether edits are allowed (not while a shared level is read-only). */
  editable(): boolean;
}

type FieldKind = "number" | "text";

interface FieldSpec {
  key: string;
  label: string;
  kind: FieldKind;
  /** Values of the selected items; equal values show, different ones show blank. */
  values: unknown[];
  /** The command for a new value (already parsed); undefined clears an optional field. */
  apply: (value: number | string | undefined) => Command;
  optional?: boolean;
}

const FLAGS: [string, number][] = [
  ["Blocking", EdgeFlag.Blocking],
  ["Blocks monsters", EdgeFlag.BlockMonsters],
  ["Two-sided", EdgeFlag.TwoSided],
  ["Upper unpegged", EdgeFlag.UpperUnpegged],
  ["Lower unpegged", EdgeFlag.LowerUnpegged],
  ["Secret", EdgeFlag.Secret],
  ["Blocks sound", EdgeFlag.BlockSound],
  ["Not on map", EdgeFlag.NotOnMap],
];

function selectionKey(selection: Selection): string {
  const edges = selection.edges.map(([a, b]) => `${a}-${b}`);
  return `${selection.mode}|${selection.sectors.join(",")}|${edges.join(",")}|${selection.vertices.join(",")}|${selection.things.join(",")}`;
}

function common(values: unknown[]): unknown {
  if (values.length === 0) return undefined;
  return values.every((v) => v === values[0]) ? values[0] : undefined;
}

function edgeRecords(doc: LevelDocument, pairs: readonly EdgePair[]): Edge[] {
  const byKey = new Map<number, Edge>();
  for (const edge of doc.edges) byKey.set(edgeKey(edge.a, edge.b), edge);
  return pairs.map(([a, b]) => byKey.get(edgeKey(a, b)) ?? { a, b, flags: 0, special: 0, tag: 0 });
}

export class PropertiesPanel {
  constructor(
    private readonly root: HTMLElement,
    private readonly host: PropertiesHost,
  ) {}

  render(doc: LevelDocument | null, selection: Selection): void {
    const focused =
      document.activeElement instanceof HTMLElement && this.root.contains(document.activeElement) ? document.activeElement.dataset.prop : undefined;
    const section = el("section", { class: "panel-section", id: "properties" }, el("h2", { text: "Properties" }));
    const body = doc ? this.fields(doc, selection) : [];
    if (body.length === 0) {
      section.append(el("p", { class: "empty" }, "Select sectors (S), edges (L) or things (T) to edit their properties."));
      if (doc) {
        section.append(
          el("h3", { text: "Level" }),
          this.form("level", [{ key: "name", label: "Name", kind: "text", values: [doc.name], apply: (value) => commands.setLevelName(String(value ?? "")) }]),
        );
      }
    } else section.append(...body);
    // The fields' listeners act on the selection: make it part of the markup, so fields for another selection are never kept.
    if (body.length > 0) section.dataset.selection = selectionKey(selection);
    if (showContent(this.root, section) && focused) this.root.querySelector<HTMLElement>(`[data-prop="${focused}"]`)?.focus();
  }

  private fields(doc: LevelDocument, selection: Selection): HTMLElement[] {
    const out: HTMLElement[] = [];
    const sectors = selection.sectors.filter((s) => doc.sectors[s]);
    if (sectors.length && selection.mode !== "things" && selection.mode !== "edges" && selection.mode !== "vertices") {
      const list = sectors.map((s) => doc.sectors[s]);
      const set = (key: string) => (value: number | string | undefined) => commands.setSectorProperties(sectors, { [key]: value });
      out.push(
        el("h3", { text: sectors.length === 1 ? `Sector ${sectors[0]}` : `${sectors.length} sectors` }),
        this.form("sector", [
          { key: "name", label: "Name", kind: "text", values: list.map((s) => s.name ?? ""), apply: set("name"), optional: true },
          { key: "floor", label: "Floor height", kind: "number", values: list.map((s) => s.floor), apply: set("floor") },
          { key: "ceiling", label: "Ceiling height", kind: "number", values: list.map((s) => s.ceiling), apply: set("ceiling") },
          { key: "light", label: "Light", kind: "number", values: list.map((s) => s.light), apply: set("light") },
          { key: "floorMaterial", label: "Floor material", kind: "text", values: list.map((s) => s.floorMaterial), apply: set("floorMaterial") },
          { key: "ceilingMaterial", label: "Ceiling material", kind: "text", values: list.map((s) => s.ceilingMaterial), apply: set("ceilingMaterial") },
          { key: "tag", label: "Tag", kind: "number", values: list.map((s) => s.tag ?? 0), apply: set("tag") },
        ]),
      );
    }
    const edges = selection.edges.filter(([a, b]) => doc.vertices[a] && doc.vertices[b]);
    if (edges.length && selection.mode === "edges") {
      const records = edgeRecords(doc, edges);
      const set = (key: string) => (value: number | string | undefined) => commands.setEdgeProperties(edges, { [key]: value ?? 0 });
      out.push(
        el("h3", { text: edges.length === 1 ? `Edge ${edges[0][0]}–${edges[0][1]}` : `${edges.length} edges` }),
        this.form("edge", [
          { key: "special", label: "Special", kind: "number", values: records.map((e) => e.special), apply: set("special") },
          { key: "tag", label: "Tag", kind: "number", values: records.map((e) => e.tag), apply: set("tag") },
          {
            key: "middle",
            label: "Front middle",
            kind: "text",
            values: records.map((e) => e.front?.middle ?? ""),
            apply: (value) => commands.setEdgeProperties(edges, { front: value ? { middle: String(value) } : undefined }),
            optional: true,
          },
        ]),
        this.flags(edges, records),
      );
    }
    const things = selection.things.filter((t) => doc.things[t]);
    if (things.length && selection.mode === "things") {
      const list = things.map((t) => doc.things[t]);
      const set = (key: string) => (value: number | string | undefined) => commands.setThingProperties(things, { [key]: value });
      out.push(
        el("h3", { text: things.length === 1 ? `Thing ${things[0]}` : `${things.length} things` }),
        this.form("thing", [
          { key: "type", label: "Type", kind: "text", values: list.map((t) => t.type), apply: set("type") },
          { key: "angle", label: "Angle", kind: "number", values: list.map((t) => t.angle), apply: set("angle") },
        ]),
      );
    }
    return out;
  }

  private form(prefix: string, specs: FieldSpec[]): HTMLElement {
    const editable = this.host.editable();
    const rows = specs.map((spec) => {
      const value = common(spec.values);
      const input = el("input", {
        type: spec.kind === "number" ? "number" : "text",
        step: spec.kind === "number" ? 1 : undefined,
        "data-prop": `${prefix}-${spec.key}`,
        "aria-label": spec.label,
        placeholder: spec.values.length > 1 && value === undefined ? "mixed" : "",
        disabled: !editable,
        // As an attribute (a fresh input shows it): showContent compares markup.
        value: value === undefined ? "" : String(value),
      });
      input.addEventListener("change", () => {
        const text = input.value.trim();
        let parsed: number | string | undefined;
        if (spec.kind === "number") {
          if (text === "") return;
          parsed = Number(text);
          if (!Number.isInteger(parsed)) {
            input.setCustomValidity("Enter a whole number.");
            input.reportValidity();
            return;
          }
        } else {
          if (text === "" && !spec.optional) return;
          parsed = text === "" ? undefined : text;
        }
        this.host.run(spec.apply(parsed));
      });
      return el("label", { class: "prop-row" }, el("span", { text: spec.label }), input);
    });
    return el("div", { class: "prop-form" }, ...rows);
  }

  private flags(edges: readonly EdgePair[], records: Edge[]): HTMLElement {
    const editable = this.host.editable();
    const boxes = FLAGS.map(([label, bit]) => {
      const on = records.filter((e) => (e.flags & bit) !== 0).length;
      const box = el("input", {
        type: "checkbox",
        "data-prop": `edge-flag-${bit}`,
        disabled: !editable,
        checked: on === records.length,
        "data-mixed": on > 0 && on < records.length,
      });
      box.indeterminate = on > 0 && on < records.length;
      box.addEventListener("change", () => this.host.run(commands.setEdgeFlag(edges, bit, box.checked)));
      return el("label", { class: "prop-flag" }, box, label);
    });
    return el("fieldset", { class: "prop-flags" }, el("legend", { text: "Flags" }), ...boxes);
  }
}
