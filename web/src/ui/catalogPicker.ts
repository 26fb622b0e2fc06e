// A searchable picker over one of Doom's catalogues (thing types, linedef
// specials, sector effects), opened from a properties panel field. Keyboard
// first: it opens with the search box focused; typing filters (names, groups,
// triggers, numbers: searchCatalog), the arrows move through the matches,
// Enter picks, Escape closes; a number the catalogue lacks is offered as it is.
// With nothing typed the entries are listed under
// their group headings; with a query, best match first, each naming its group.
// One picker is open at a time; it sits on the page's body (role dialog, so
// the page's shortcuts leave its keys alone) and is closed by a pick, Escape,
// or a press outside it. It keeps no state beyond the open list.

import { listKeyAction } from "./listKeys";
import { searchCatalog, type CatalogEntry } from "../doom/catalog";
import { el } from "./dom";

export interface PickerOptions<T extends CatalogEntry> {
  /** What is picked, for the dialog's label: "Thing type". */
  title: string;
  entries: readonly T[];
  /** The number the selection has now (marked in the list), when it is one value. */
  current?: number;
  /** A short line under the entry's name (a special's trigger). */
  detail?: (entry: T) => string;
  /** A picture for the entry (a thing's sprite), or null. */
  thumbnail?: (entry: T) => HTMLElement | null;
  /** How a typed number the catalogue lacks is offered ("unknown special 1234"), so Enter can still pick it. */
  unknown?: (number: number) => string;
  /** A line over the list (e.g. why there are no sprites), asked again on each refresh. */
  note?: () => string | undefined;
  pick: (entry: T) => void;
  /** Called when it closes without a pick (Escape, a press outside). */
  cancel?: () => void;
}

interface Open {
  options: PickerOptions<CatalogEntry>;
  root: HTMLElement;
  search: HTMLInputElement;
  note: HTMLElement;
  list: HTMLElement;
  matches: CatalogEntry[];
  active: number;
}

export class CatalogPicker {
  private open: Open | null = null;
  private readonly outside = (event: PointerEvent) => {
    if (this.open && !this.open.root.contains(event.target as Node)) this.close(true);
  };

  /** Opens the picker under `anchor` (closing any other). */
  show<T extends CatalogEntry>(anchor: HTMLElement, options: PickerOptions<T>): void {
    this.close(false);
    const search = el("input", {
      type: "search",
      class: "picker-search",
      "aria-label": `Search ${options.title.toLowerCase()}`,
      placeholder: "Type a name, group or number",
      autocomplete: "off",
      spellcheck: "false",
    });
    const note = el("p", { class: "picker-note" });
    const list = el("ul", { class: `picker-list${options.thumbnail ? " with-thumbs" : ""}`, role: "listbox", "aria-label": options.title });
    const root = el(
      "div",
      { class: "catalog-picker", role: "dialog", "aria-label": options.title, id: "catalog-picker" },
      el("div", { class: "picker-title", text: options.title }),
      search,
      note,
      list,
    );
    const open: Open = { options: options as unknown as PickerOptions<CatalogEntry>, root, search, note, list, matches: [], active: 0 };
    this.open = open;
    search.addEventListener("input", () => this.filter());
    search.addEventListener("keydown", (event) => this.keyDown(event));
    list.addEventListener("click", (event) => {
      const item = (event.target as Element).closest<HTMLElement>("[data-index]");
      if (item) this.pick(Number(item.dataset.index));
    });
    document.body.append(root);
    const box = anchor.getBoundingClientRect();
    const width = Math.max(300, box.width);
    root.style.width = `${width}px`;
    root.style.left = `${Math.max(8, Math.min(box.left, window.innerWidth - width - 8))}px`;
    const below = window.innerHeight - box.bottom;
    if (below >= 320 || below >= box.top) {
      root.style.top = `${box.bottom + 4}px`;
      root.style.maxHeight = `${below - 12}px`;
    } else {
      root.style.bottom = `${window.innerHeight - box.top + 4}px`;
      root.style.maxHeight = `${box.top - 12}px`;
    }
    window.addEventListener("pointerdown", this.outside, { capture: true });
    this.filter();
    search.focus();
  }

  get isOpen(): boolean {
    return this.open !== null;
  }

  /** Draws the list again (e.g. when the thumbnails have arrived), keeping the query and the active entry. */
  refresh(): void {
    if (this.open) this.render();
  }

  /** Closes it; `cancelled` tells the opener nothing was picked. */
  close(cancelled = true): void {
    const open = this.open;
    if (!open) return;
    this.open = null;
    window.removeEventListener("pointerdown", this.outside, { capture: true });
    open.root.remove();
    if (cancelled) open.options.cancel?.();
  }

  private filter(): void {
    const open = this.open!;
    open.matches = searchCatalog(open.options.entries, open.search.value);
    const typed = open.search.value.trim();
    const unknown = open.options.unknown;
    if (unknown && /^\d{1,9}$/.test(typed) && !open.options.entries.some((e) => e.number === Number(typed)))
      // After the entries whose numbers start so ("300" lists 3001 to 3006 first), alone when none do.
      open.matches.push({ number: Number(typed), name: unknown(Number(typed)), group: "Typed number" });
    const current = open.search.value.trim() === "" ? open.matches.findIndex((e) => e.number === open.options.current) : -1;
    open.active = current >= 0 ? current : 0;
    this.render();
  }

  private render(): void {
    const open = this.open!;
    const { options, matches } = open;
    const grouped = open.search.value.trim() === "";
    const note = options.note?.();
    open.note.hidden = !note;
    open.note.textContent = note ?? "";
    const items: HTMLElement[] = [];
    let group = "";
    matches.forEach((entry, index) => {
      if (grouped && entry.group !== group) {
        group = entry.group;
        items.push(el("li", { class: "picker-group", role: "presentation", text: group }));
      }
      const detail = [options.detail?.(entry), grouped ? "" : entry.group].filter(Boolean).join(" · ");
      items.push(
        el(
          "li",
          {
            class: `picker-item${index === open.active ? " active" : ""}${entry.number === options.current ? " current" : ""}`,
            role: "option",
            id: `picker-option-${index}`,
            "data-index": index,
            "data-number": entry.number,
            "aria-selected": index === open.active ? "true" : "false",
          },
          options.thumbnail ? el("span", { class: "picker-thumb" }, options.thumbnail(entry)) : null,
          el("span", { class: "picker-name" }, entry.name, detail ? el("small", { text: detail }) : null),
          el("span", { class: "picker-number", text: String(entry.number) }),
        ),
      );
    });
    if (matches.length === 0) items.push(el("li", { class: "picker-empty", role: "presentation", text: `Nothing matches "${open.search.value.trim()}".` }));
    open.list.replaceChildren(...items);
    open.search.setAttribute("aria-activedescendant", matches.length ? `picker-option-${open.active}` : "");
    open.list.querySelector(".picker-item.active")?.scrollIntoView({ block: "nearest" });
  }

  private keyDown(event: KeyboardEvent): void {
    const open = this.open!;
    const last = open.matches.length - 1;
    const step: Record<string, number> = { ArrowDown: 1, ArrowUp: -1, PageDown: 8, PageUp: -8 };
    const action = listKeyAction(event, open.active, last, step);
    if (action === null) return;
    if (action === "pick") {
      if (open.matches.length) this.pick(open.active);
    } else if (action === "close") this.close(true);
    else {
      open.active = action.to;
      this.render();
    }
    event.preventDefault();
    event.stopPropagation();
  }

  private pick(index: number): void {
    const open = this.open!;
    const entry = open.matches[index];
    if (!entry) return;
    this.close(false);
    open.options.pick(entry);
  }
}
