// The properties panel: fields for what is selected. With several items
// selected a field edits all of them at once (one command, so one undo step);
// a field whose values differ shows blank ("mixed"). With nothing selected it
// shows the level's own name. Doom's numbers have named pickers (catalogPicker.ts):
// a thing's type opens the thing browser, an edge's special and a sector's
// effect their catalogues, a side's textures and a sector's flats the texture
// browser (textureBrowser.ts); the number, type or name stays editable beside it. It
// renders from the document and the selection and keeps nothing of its own
// (the last ones are kept only to draw again when the sprites arrive).

import { commands, type Command, type EdgePair, type Selection } from "../editor";
import { edgeKey, EdgeFlag, type Edge, type LevelDocument } from "../level";
import {
  DEFAULT_THING_FLAGS,
  describeLineSpecial,
  describeSectorEffect,
  describeThingType,
  documentThingType,
  doomNumberOf,
  EFFECT_ENTRIES,
  SPECIAL_ENTRIES,
  THING_FLAGS,
  lineSpecialOf,
  TRIGGER_LABELS,
  type CatalogEntry,
} from "../doom/catalog";
import { CatalogPicker, type PickerOptions } from "./catalogPicker";
import { el, showContent } from "./dom";
import { thingBrowserOptions, thingThumbnail, ThingSprites } from "./thingBrowser";
import type { TextureBrowser, TextureBrowserOptions } from "./textureBrowser";

export interface PropertiesHost {
  /** Runs an edit through the store; false when it was refused (the host says why). */
  run(command: Command): boolean;
  /** Whether edits are allowed (not while a shared level is read-only). */
  editable(): boolean;
  /** Gives the keyboard back to the map (after a pick). */
  focusMap?(): void;
  /** The texture browser the texture and flat fields open (none: the names are typed only). */
  textureBrowser?: TextureBrowser;
  /** The hashes of the WADs kept in this browser, for the thing sprites' resource. */
  keptResources?: () => ReadonlySet<string>;
  /** The builders (docs/editor.md, "Builders"): make doors of sectors; the stairs dialog for one sector. */
  makeDoor?(sectors: readonly number[]): void;
  /** The stairs dialog for a sector, starting from `edge` when given (a selected edge). */
  buildStairs?(sector: number, edge?: EdgePair): void;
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
  /** A named picker beside the field: the button's text and picture, and what it opens. */
  picker?: { label: string; thumbnail?: HTMLElement; open: (anchor: HTMLElement) => void };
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

/** A special's trigger for the picker: "S1 · switch, once"; "" for none. */
function triggerText(number: number): string {
  const special = lineSpecialOf(number);
  if (!special) return "";
  return special.trigger === "none" ? TRIGGER_LABELS.none : `${special.trigger} · ${TRIGGER_LABELS[special.trigger]}`;
}

/** What a field's picker button says for the selected values: the one value's name, or how many differ. */
function pickerLabel(values: unknown[], describe: (value: never) => string): string {
  const value = common(values);
  if (value === undefined) return values.length > 1 ? `mixed (${new Set(values).size} values)` : "";
  return describe(value as never);
}

export class PropertiesPanel {
  private readonly picker = new CatalogPicker();
  private readonly sprites = new ThingSprites(
    () => {
      this.picker.refresh();
      if (this.last) this.render(...this.last);
    },
    () => this.host.keptResources?.() ?? new Set(),
  );
  private last: [LevelDocument | null, Selection] | null = null;

  constructor(
    private readonly root: HTMLElement,
    private readonly host: PropertiesHost,
  ) {}

  render(doc: LevelDocument | null, selection: Selection): void {
    this.last = [doc, selection];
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
          this.flatField(
            doc,
            sectors,
            "floorMaterial",
            "Floor material",
            list.map((s) => s.floorMaterial),
          ),
          this.flatField(
            doc,
            sectors,
            "ceilingMaterial",
            "Ceiling material",
            list.map((s) => s.ceilingMaterial),
          ),
          { key: "tag", label: "Tag", kind: "number", values: list.map((s) => s.tag ?? 0), apply: set("tag") },
          {
            key: "special",
            label: "Effect",
            kind: "number",
            values: list.map((s) => s.special ?? 0),
            // 0 is no effect: the field is left out of the document, as the importer leaves it.
            apply: (value) => commands.setSectorProperties(sectors, { special: value === 0 ? undefined : Number(value) }),
            picker: {
              label: pickerLabel(
                list.map((s) => s.special ?? 0),
                describeSectorEffect,
              ),
              open: (anchor) =>
                this.openPicker(anchor, {
                  title: "Sector effect",
                  entries: EFFECT_ENTRIES,
                  unknown: describeSectorEffect,
                  current: common(list.map((s) => s.special ?? 0)) as number | undefined,
                  pick: (entry) => this.host.run(commands.setSectorProperties(sectors, { special: entry.number === 0 ? undefined : entry.number })),
                }),
            },
          },
        ]),
        this.builders(sectors),
      );
    }
    const edges = selection.edges.filter(([a, b]) => doc.vertices[a] && doc.vertices[b]);
    if (edges.length && selection.mode === "edges") {
      const records = edgeRecords(doc, edges);
      const set = (key: string) => (value: number | string | undefined) => commands.setEdgeProperties(edges, { [key]: value ?? 0 });
      out.push(
        el("h3", { text: edges.length === 1 ? `Edge ${edges[0][0]}–${edges[0][1]}` : `${edges.length} edges` }),
        this.form("edge", [
          {
            key: "special",
            label: "Special",
            kind: "number",
            values: records.map((e) => e.special),
            apply: set("special"),
            picker: {
              label: pickerLabel(
                records.map((e) => e.special),
                describeLineSpecial,
              ),
              open: (anchor) =>
                this.openPicker(anchor, {
                  title: "Linedef special",
                  unknown: describeLineSpecial,
                  entries: [{ number: 0, name: "None", group: "No special", keywords: "none" }, ...SPECIAL_ENTRIES],
                  current: common(records.map((e) => e.special)) as number | undefined,
                  detail: (entry) => triggerText(entry.number),
                  pick: (entry) => this.host.run(commands.setEdgeProperties(edges, { special: entry.number })),
                }),
            },
          },
          { key: "tag", label: "Tag", kind: "number", values: records.map((e) => e.tag), apply: set("tag") },
        ]),
        ...(["front", "back"] as const).map((side) => this.sideForm(doc, edges, records, side)),
        this.flags(edges, records),
        ...(edges.length === 1 ? [this.edgeStairs(doc, edges[0])] : []),
      );
    }
    const things = selection.things.filter((t) => doc.things[t]);
    if (things.length && selection.mode === "things") {
      const list = things.map((t) => doc.things[t]);
      const set = (key: string) => (value: number | string | undefined) => commands.setThingProperties(things, { [key]: value });
      const types = list.map((t) => t.type);
      // The Doom number of the selection's one type (undefined when mixed or not a Doom thing).
      const typeNumber = doomNumberOf(String(common(types) ?? ""));
      out.push(
        el("h3", { text: things.length === 1 ? `Thing ${things[0]}` : `${things.length} things` }),
        this.form("thing", [
          {
            key: "type",
            label: "Type",
            kind: "text",
            values: types,
            // A bare number is a Doom thing number.
            apply: (value) => this.setThingType(things, /^\d+$/.test(String(value)) ? documentThingType(Number(value)) : String(value)),
            picker: {
              label: pickerLabel(types, describeThingType),
              thumbnail: typeNumber === undefined ? undefined : thingThumbnail(this.sprites, doc, typeNumber),
              open: (anchor) =>
                this.openPicker(anchor, {
                  ...thingBrowserOptions(this.sprites, doc, typeNumber),
                  unknown: (number) => describeThingType(`doom:${number}`),
                  pick: (entry) => this.host.run(this.setThingType(things, documentThingType(entry.number))),
                }),
            },
          },
          { key: "angle", label: "Angle", kind: "number", values: list.map((t) => t.angle), apply: set("angle") },
        ]),
        this.thingFlags(
          things,
          list.map((t) => t.flags ?? DEFAULT_THING_FLAGS),
        ),
      );
    }
    return out;
  }

  /** Doom Builder's builders on the selected sectors: Make door, and Stairs… for one sector. */
  private builders(sectors: readonly number[]): HTMLElement {
    const editable = this.host.editable();
    const door = el("button", {
      type: "button",
      "data-prop": "sector-make-door",
      disabled: !editable || !this.host.makeDoor,
      title: "Ceiling to floor, door textures, special 1 (DR) on its two-sided edges; opens in walk mode",
      text: sectors.length === 1 ? "Make door" : `Make ${sectors.length} doors`,
    });
    door.addEventListener("click", () => this.host.makeDoor?.(sectors));
    const stairs = el("button", {
      type: "button",
      "data-prop": "sector-stairs",
      disabled: !editable || !this.host.buildStairs || sectors.length !== 1,
      title: sectors.length === 1 ? "Cut the sector into steps parallel to one of its walls" : "Select one sector to build stairs in",
      text: "Stairs…",
    });
    stairs.addEventListener("click", () => this.host.buildStairs?.(sectors[0]));
    return el("div", { class: "prop-builders" }, el("span", { text: "Builders" }), door, stairs);
  }

  /** With one edge selected: stairs from it, in each sector whose outline it is on (two for a portal). */
  private edgeStairs(doc: LevelDocument, edge: EdgePair): HTMLElement {
    const key = edgeKey(edge[0], edge[1]);
    const sectors = doc.sectors.flatMap((s, i) =>
      s.polygons.length === 1 && s.polygons[0].outer.some((v, k, loop) => edgeKey(v, loop[(k + 1) % loop.length]) === key) ? [i] : [],
    );
    const buttons = sectors.map((sector) => {
      const button = el("button", {
        type: "button",
        "data-prop": `edge-stairs-${sector}`,
        disabled: !this.host.editable() || !this.host.buildStairs,
        title: `Cut sector ${sector} into steps parallel to this edge`,
        text: `Stairs in sector ${sector}…`,
      });
      button.addEventListener("click", () => this.host.buildStairs?.(sector, edge));
      return button;
    });
    return el("div", { class: "prop-builders" }, el("span", { text: "Builders" }), ...(buttons.length ? buttons : [el("span", { text: "—" })]));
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
      if (!spec.picker) return el("label", { class: "prop-row" }, el("span", { text: spec.label }), input);
      const { picker } = spec;
      const button = el(
        "button",
        {
          type: "button",
          class: "picker-button",
          "data-prop": `${prefix}-${spec.key}-pick`,
          "aria-haspopup": "dialog",
          "aria-label": `Choose ${spec.label.toLowerCase()}: ${picker.label}`,
          title: `${picker.label} — click or press Enter to choose from the list`,
          disabled: !editable,
        },
        picker.thumbnail ?? null,
        el("span", { class: "picker-button-text", text: picker.label || "—" }),
      );
      button.addEventListener("click", () => picker.open(button));
      input.classList.add("picker-value");
      return el("div", { class: "prop-row" }, el("span", { text: spec.label }), el("div", { class: "picker-field" }, button, input));
    });
    return el("div", { class: "prop-form" }, ...rows);
  }

  /** Opens a picker; after a pick the map has the keyboard, after Escape the button has it again. */
  private openPicker<T extends CatalogEntry>(anchor: HTMLElement, options: PickerOptions<T>): void {
    const prop = anchor.dataset.prop;
    this.picker.show(anchor, {
      ...options,
      pick: (entry) => {
        options.pick(entry);
        this.host.focusMap?.();
      },
      cancel: () => this.root.querySelector<HTMLElement>(`[data-prop="${prop}"]`)?.focus(),
    });
  }

  /** A texture browser beside a field (when the host has one): after a pick the map has the keyboard, after Escape the button. */
  private texturePicker(anchorProp: string, options: Omit<TextureBrowserOptions, "cancel">): FieldSpec["picker"] {
    const browser = this.host.textureBrowser;
    if (!browser) return undefined;
    return {
      label: options.current ?? "",
      thumbnail: browser.thumbnail(options.doc, options.kind, options.current),
      open: (anchor) =>
        browser.show(anchor, {
          ...options,
          pick: (name) => {
            options.pick(name);
            this.host.focusMap?.();
          },
          cancel: () => this.root.querySelector<HTMLElement>(`[data-prop="${anchorProp}"]`)?.focus(),
        }),
    };
  }

  /** A sector's floor or ceiling material, typed or chosen in the texture browser's flats. */
  private flatField(doc: LevelDocument, sectors: number[], key: "floorMaterial" | "ceilingMaterial", label: string, values: string[]): FieldSpec {
    const current = common(values) as string | undefined;
    return {
      key,
      label,
      kind: "text",
      values,
      apply: (value) => commands.setSectorProperties(sectors, { [key]: value }),
      picker: this.texturePicker(`sector-${key}-pick`, {
        kind: "flat",
        title: `${label} of ${sectors.length === 1 ? `sector ${sectors[0]}` : `${sectors.length} sectors`}`,
        current,
        doc,
        pick: (name) => this.host.run(commands.setSectorProperties(sectors, { [key]: name })),
      }),
    };
  }

  /** A new type for things; a unit's movement fields and order go with it (one undo step brings them back). */
  private setThingType(things: readonly number[], type: string): Command {
    return commands.setThingProperties(things, type === "unit" ? { type } : { type, unit: undefined, order: undefined });
  }

  private thingFlags(things: readonly number[], flags: number[]): HTMLElement {
    const editable = this.host.editable();
    const boxes = THING_FLAGS.map(({ bit, label }) => {
      const on = flags.filter((f) => (f & bit) !== 0).length;
      const box = el("input", {
        type: "checkbox",
        "data-prop": `thing-flag-${bit}`,
        disabled: !editable,
        checked: on === flags.length,
        "data-mixed": on > 0 && on < flags.length,
      });
      box.indeterminate = on > 0 && on < flags.length;
      box.addEventListener("change", () => this.host.run(commands.setThingFlag(things, bit, box.checked)));
      return el("label", { class: "prop-flag" }, box, label);
    });
    return el("fieldset", { class: "prop-flags" }, el("legend", { text: "Skills and flags" }), ...boxes);
  }

  /**
   * A side's textures and offsets (Doom's sidedef): each field edits that one
   * field of the side on every selected edge, keeping the side's others.
   */
  private sideForm(doc: LevelDocument, edges: readonly EdgePair[], records: Edge[], side: "front" | "back"): HTMLElement {
    const texture = (field: "upper" | "middle" | "lower", label: string): FieldSpec => {
      const values = records.map((e) => e[side]?.[field] ?? "");
      const current = common(values) as string | undefined;
      return {
        key: `${side}-${field}`,
        label,
        kind: "text",
        values,
        apply: (value) => commands.setEdgeSide(edges, side, field, value === undefined ? undefined : String(value)),
        optional: true,
        picker: this.texturePicker(`edge-${side}-${field}-pick`, {
          kind: "wall",
          title: `${side === "front" ? "Front" : "Back"} ${label.toLowerCase()} texture of ${edges.length === 1 ? `edge ${edges[0][0]}–${edges[0][1]}` : `${edges.length} edges`}`,
          current: current || undefined,
          doc,
          pick: (name) => this.host.run(commands.setEdgeSide(edges, side, field, name)),
        }),
      };
    };
    const offset = (field: "offsetX" | "offsetY", label: string): FieldSpec => ({
      key: `${side}-${field}`,
      label,
      kind: "number",
      values: records.map((e) => e[side]?.[field] ?? 0),
      apply: (value) => commands.setEdgeSide(edges, side, field, value === 0 ? undefined : Number(value)),
    });
    return el(
      "fieldset",
      { class: "prop-side" },
      el("legend", { text: side === "front" ? "Front side" : "Back side" }),
      this.form("edge", [
        texture("upper", "Upper"),
        texture("middle", "Middle"),
        texture("lower", "Lower"),
        offset("offsetX", "Offset X"),
        offset("offsetY", "Offset Y"),
      ]),
    );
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
