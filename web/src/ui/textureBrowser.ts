// The texture browser: the level's resource textures as thumbnails, wall
// textures and flats on two tabs (the kind the surface takes is the one that
// can be picked), a search box, and the order of textureOrder.ts (recently
// used, then the textures this map uses, then the rest). Opened from a
// texture field of the properties panel or on a surface in 3D. Keyboard
// first, like the catalogue picker: it opens with the search box focused;
// the arrows move through the grid, Enter picks, Escape closes (the opener
// gets the keyboard back). The names and sizes come from the texture worker
// once per resource (the same decoded WAD the 3D view's atlas is built from);
// thumbnails are asked for only as their items scroll into view
// (IntersectionObserver), in batches. An item's element, with its drawn
// thumbnail, is made once per resource and kept for the page's life, so an
// open or a keystroke only orders the names and puts the kept elements in
// place, a screenful at once and the rest over the next frames (laying out
// a thousand grid items in one go took tens of milliseconds): freedoom2's
// 903 textures open at once and filter as you type (tests/bench/textures.ts).

import { listKeyAction } from "./listKeys";
import type { LevelDocument } from "../level/types";
import type { TextureSource } from "../doom/resources";
import type { TextureClient } from "../views/3d/textureClient";
import type { TextureCatalogue, Thumbnail } from "../views/3d/textureCatalogue";
import { orderTextures, usedTextures, withRecent, type TextureKind } from "./textureOrder";
import { el } from "./dom";

/** Items put in the list at once (more than a screenful), and then per frame. */
const FIRST_ITEMS = 120;
const ITEMS_PER_FRAME = 200;
/** Thumbnail size in texels (shown in a 64-pixel box). */
const THUMB_BOX = 64;
const RECENT_KEY = "wrightwood.recentTextures.";

export interface TextureBrowserOptions {
  /** The kind the surface takes: its tab is shown first and only its names can be picked. */
  kind: TextureKind;
  /** What is being chosen, for the title ("Front middle texture of edge 3–4"). */
  title: string;
  /** The name the surface has now (marked, and active when nothing is typed). */
  current?: string;
  doc: LevelDocument;
  pick: (name: string) => void;
  /** Closed without a pick (Escape, a press outside). */
  cancel?: () => void;
}

interface Item {
  name: string;
  element: HTMLElement;
}

let nextItemId = 0;

interface Open {
  options: TextureBrowserOptions;
  tab: TextureKind;
  root: HTMLElement;
  search: HTMLInputElement;
  note: HTMLElement;
  list: HTMLElement;
  tabs: Record<TextureKind, HTMLButtonElement>;
  items: Item[];
  /** Each shown name's place in `items`. */
  indexOf: Map<string, number>;
  active: number;
  /** The elements marked active and current now (elements are shared between opens). */
  marked: { active?: HTMLElement; current?: HTMLElement };
  /** Names waiting for their thumbnails (batched per frame). */
  wanted: Set<string>;
  flushing: boolean;
  /** Counts renders, so a list still being appended stops when a newer one is shown. */
  renderToken: number;
}

function readRecent(kind: TextureKind): string[] {
  try {
    const parsed: unknown = JSON.parse(localStorage.getItem(RECENT_KEY + kind) ?? "[]");
    return Array.isArray(parsed) ? parsed.filter((n): n is string => typeof n === "string") : [];
  } catch {
    return [];
  }
}

function writeRecent(kind: TextureKind, names: string[]): void {
  try {
    localStorage.setItem(RECENT_KEY + kind, JSON.stringify(names));
  } catch {
    // Storage full or off: the list lives for this page only.
  }
}

export class TextureBrowser {
  private open: Open | null = null;
  private readonly catalogues = new Map<string, Promise<TextureCatalogue>>();
  private readonly loadedCatalogues = new Map<string, TextureCatalogue>();
  private readonly thumbs = new Map<string, Thumbnail | null>();
  /** The field buttons' pictures (data URLs) by thumbKey, made once. */
  private readonly buttonPictures = new Map<string, string>();
  /** The field buttons' thumbnails asked for since the last request (thumbnail). */
  private buttonBatch: { url: string; wanted: Map<string, { kind: TextureKind; name: string; boxes: HTMLElement[] }> } | null = null;
  /** Item elements by resource, tab and name (thumbKey), made once. */
  private readonly elements = new Map<string, HTMLElement>();
  /** Watches the items waiting for a thumbnail; clipped by the list's scrolling, so only those in view intersect. */
  private observer: IntersectionObserver | null = null;
  private readonly outside = (event: PointerEvent) => {
    if (this.open && !this.open.root.contains(event.target as Node)) this.close(true);
  };

  constructor(
    private readonly client: () => TextureClient,
    private readonly source: (doc: LevelDocument) => TextureSource,
  ) {}

  /** Opens the browser by `anchor` (a field's button, or the 3D canvas), closing any other. */
  show(anchor: HTMLElement, options: TextureBrowserOptions): void {
    this.close(false);
    const search = el("input", {
      type: "search",
      class: "picker-search",
      "aria-label": "Search textures by name",
      placeholder: "Type part of a name",
      autocomplete: "off",
      spellcheck: "false",
    });
    const tab = (kind: TextureKind, label: string) =>
      el("button", {
        type: "button",
        class: "texture-tab",
        role: "tab",
        "data-kind": kind,
        "aria-selected": kind === options.kind ? "true" : "false",
        text: label,
      });
    const tabs = { wall: tab("wall", "Wall textures"), flat: tab("flat", "Flats") };
    const note = el("p", { class: "picker-note" });
    const list = el("ul", { class: "texture-grid", role: "listbox", "aria-label": options.title });
    const root = el(
      "div",
      { class: "catalog-picker texture-browser", role: "dialog", "aria-label": options.title, id: "texture-browser" },
      el("div", { class: "picker-title", text: options.title }),
      el("div", { class: "texture-tabs", role: "tablist" }, tabs.wall, tabs.flat),
      search,
      note,
      list,
    );
    this.observer ??= new IntersectionObserver((entries) => this.visible(entries), { rootMargin: "128px" });
    const open: Open = {
      options,
      tab: options.kind,
      root,
      search,
      note,
      list,
      tabs,
      items: [],
      indexOf: new Map(),
      active: 0,
      marked: {},
      wanted: new Set(),
      flushing: false,
      renderToken: 0,
    };
    this.open = open;
    search.addEventListener("input", () => this.render());
    search.addEventListener("keydown", (event) => this.keyDown(event));
    for (const kind of ["wall", "flat"] as const) tabs[kind].addEventListener("click", () => this.switchTab(kind));
    list.addEventListener("click", (event) => {
      const item = (event.target as Element).closest<HTMLElement>(".texture-item");
      const index = item && open.indexOf.get(item.dataset.name!);
      if (index !== undefined && index !== null) this.pick(index);
    });
    document.body.append(root);
    this.place(anchor);
    window.addEventListener("pointerdown", this.outside, { capture: true });
    this.render();
    search.focus();
    const url = this.source(options.doc).url;
    if (url && !this.loadedCatalogues.has(url)) {
      this.catalogue(url).then(
        () => {
          if (this.open === open) this.render();
        },
        (error: Error) => {
          if (this.open === open) this.showNote(`No thumbnails: ${error.message}.`);
        },
      );
    }
  }

  /**
   * A small picture of one texture or flat for a field's button (the
   * properties panel), when the level's resource has it: drawn at once when
   * its thumbnail is known, else when it arrives (the fields of one panel are
   * asked for in one batch). Undefined when the level has no resource here.
   */
  thumbnail(doc: LevelDocument, kind: TextureKind, name: string | undefined): HTMLElement | undefined {
    const url = this.source(doc).url;
    if (!url || !name) return undefined;
    const upper = name.toUpperCase();
    const box = el("span", { class: "texture-thumb picker-thumb", "data-thumb-for": upper });
    const key = this.thumbKey(url, kind, upper);
    const known = this.thumbs.get(key);
    if (known) this.drawButtonThumb(box, key, known);
    else if (known === undefined) {
      const batch = this.buttonBatch ?? { url, wanted: new Map<string, { kind: TextureKind; name: string; boxes: HTMLElement[] }>() };
      if (batch.url === url) {
        const entry = batch.wanted.get(key) ?? { kind, name: upper, boxes: [] };
        entry.boxes.push(box);
        batch.wanted.set(key, entry);
      }
      if (!this.buttonBatch) {
        this.buttonBatch = batch;
        queueMicrotask(() => void this.fetchButtonThumbs());
      }
    }
    return box;
  }

  /** Asks for the buttons' thumbnails gathered by `thumbnail`, one request per kind, and draws them. */
  private async fetchButtonThumbs(): Promise<void> {
    const batch = this.buttonBatch!;
    this.buttonBatch = null;
    for (const kind of ["wall", "flat"] as const) {
      const entries = [...batch.wanted].filter(([, e]) => e.kind === kind);
      if (!entries.length) continue;
      let got: Thumbnail[];
      try {
        got = await this.client().thumbnails(batch.url, kind, [...new Set(entries.map(([, e]) => e.name))], THUMB_BOX);
      } catch {
        continue; // no picture on the button; the browser says why when opened
      }
      const byName = new Map(got.map((t) => [t.name, t]));
      for (const [key, entry] of entries) {
        const thumb = byName.get(entry.name) ?? null;
        this.thumbs.set(key, thumb);
        if (thumb) for (const box of entry.boxes) this.drawButtonThumb(box, key, thumb);
      }
    }
  }

  /** The wall texture names of the level's resource WAD (loaded once, as the browser's), or null when it has none this browser can read. */
  async wallTextures(doc: LevelDocument): Promise<string[] | null> {
    const url = this.source(doc).url;
    if (!url) return null;
    try {
      return (await this.catalogue(url)).textures.map((t) => t.name);
    } catch {
      return null;
    }
  }

  /** The catalogue of a resource, read once per page (a failed read is tried again next time). */
  private catalogue(url: string): Promise<TextureCatalogue> {
    const loaded = this.loadedCatalogues.get(url);
    if (loaded) return Promise.resolve(loaded);
    let loading = this.catalogues.get(url);
    if (!loading) {
      loading = this.client()
        .catalogue(url)
        .then(
          (catalogue) => {
            this.loadedCatalogues.set(url, catalogue);
            return catalogue;
          },
          (error: Error) => {
            this.catalogues.delete(url);
            throw error;
          },
        );
      this.catalogues.set(url, loading);
    }
    return loading;
  }

  /** Closes it; `cancelled` tells the opener nothing was picked. */
  close(cancelled = true): void {
    const open = this.open;
    if (!open) return;
    this.open = null;
    this.unmark(open);
    window.removeEventListener("pointerdown", this.outside, { capture: true });
    open.root.remove();
    if (cancelled) open.options.cancel?.();
  }

  private place(anchor: HTMLElement): void {
    const root = this.open!.root;
    const box = anchor.getBoundingClientRect();
    const width = Math.min(window.innerWidth - 16, 460);
    root.style.width = `${width}px`;
    root.style.left = `${Math.max(8, Math.min(box.left, window.innerWidth - width - 8))}px`;
    const below = window.innerHeight - box.bottom;
    if (anchor instanceof HTMLCanvasElement) {
      // Over the 3D view, from its top: the surface stays in sight beside it.
      root.style.top = `${Math.max(8, box.top + 8)}px`;
      root.style.maxHeight = `${window.innerHeight - Math.max(8, box.top + 8) - 8}px`;
    } else if (below >= 360 || below >= box.top) {
      root.style.top = `${box.bottom + 4}px`;
      root.style.maxHeight = `${below - 12}px`;
    } else {
      root.style.bottom = `${window.innerHeight - box.top + 4}px`;
      root.style.maxHeight = `${box.top - 12}px`;
    }
  }

  private switchTab(kind: TextureKind): void {
    const open = this.open!;
    open.tab = kind;
    open.wanted.clear();
    for (const k of ["wall", "flat"] as const) open.tabs[k].setAttribute("aria-selected", String(k === kind));
    this.render();
    open.search.focus();
  }

  private showNote(text: string | undefined): void {
    const note = this.open!.note;
    note.hidden = !text;
    note.textContent = text ?? "";
  }

  /** The names of the open tab: the resource's when its catalogue is in, else those the map uses. */
  private names(open: Open, url: string | undefined): { names: string[]; sizes: Map<string, string> } {
    const catalogue = url ? this.loadedCatalogues.get(url) : undefined;
    const sizes = new Map<string, string>();
    if (!catalogue) return { names: [...usedTextures(open.options.doc, open.tab)], sizes };
    if (open.tab === "flat") return { names: catalogue.flats, sizes };
    for (const t of catalogue.textures) sizes.set(t.name, `${t.width}×${t.height}`);
    return { names: catalogue.textures.map((t) => t.name), sizes };
  }

  private render(): void {
    const open = this.open!;
    const { options } = open;
    const source = this.source(options.doc);
    const { names, sizes } = this.names(open, source.url);
    const query = open.search.value;
    const groups = orderTextures(names, readRecent(open.tab), usedTextures(options.doc, open.tab), query);
    const pickable = open.tab === options.kind;
    const current = options.current?.toUpperCase();
    if (!source.url) this.showNote("No thumbnails: this level names no WAD this browser has; the names listed are the ones the map uses.");
    else if (!this.loadedCatalogues.has(source.url)) this.showNote(`Loading the textures of ${source.name}…`);
    else if (!pickable)
      this.showNote(
        options.kind === "wall"
          ? "Flats go on floors and ceilings; a wall takes a wall texture."
          : "Wall textures go on walls; a floor or ceiling takes a flat.",
      );
    else this.showNote(undefined);
    this.unmark(open);
    open.items = [];
    open.indexOf = new Map();
    const elements: HTMLElement[] = [];
    for (const group of groups) {
      elements.push(el("li", { class: "picker-group texture-group", role: "presentation", text: group.title }));
      for (const name of group.names) {
        const element = this.itemElement(source.url, open.tab, name, sizes.get(name));
        open.indexOf.set(name, open.items.length);
        open.items.push({ name, element });
        elements.push(element);
      }
    }
    if (open.items.length === 0)
      elements.push(el("li", { class: "picker-empty", role: "presentation", text: query.trim() ? `No texture matches "${query.trim()}".` : "No textures." }));
    // A screenful (and the current name) now, the rest over the next frames: laying out a thousand items at once takes tens of ms.
    const currentAt = current === undefined ? -1 : elements.findIndex((e) => e.dataset.name === current);
    const now = Math.max(FIRST_ITEMS, currentAt + FIRST_ITEMS);
    open.list.replaceChildren(...elements.slice(0, now));
    const token = ++open.renderToken;
    const append = (from: number) => {
      if (this.open !== open || open.renderToken !== token || from >= elements.length) return;
      open.list.append(...elements.slice(from, from + ITEMS_PER_FRAME));
      requestAnimationFrame(() => append(from + ITEMS_PER_FRAME));
    };
    requestAnimationFrame(() => append(now));
    if (pickable) open.list.removeAttribute("aria-disabled");
    else open.list.setAttribute("aria-disabled", "true");
    const currentIndex = current === undefined ? undefined : open.indexOf.get(current);
    if (currentIndex !== undefined) {
      open.marked.current = open.items[currentIndex].element;
      open.marked.current.classList.add("current");
    }
    // The current name is active while nothing is typed; else the best match.
    open.active = query.trim() === "" && currentIndex !== undefined ? currentIndex : 0;
    this.markActive();
  }

  /** The kept element of a name (made the first time, watched until its thumbnail is drawn). */
  private itemElement(url: string | undefined, tab: TextureKind, name: string, size: string | undefined): HTMLElement {
    const key = this.thumbKey(url ?? "", tab, name);
    let element = this.elements.get(key);
    if (element) return element;
    element = el(
      "li",
      {
        class: "texture-item",
        role: "option",
        id: `texture-option-${nextItemId++}`,
        "data-name": name,
        "aria-selected": "false",
        title: size ? `${name}, ${size}` : name,
      },
      el("span", { class: "texture-thumb" }),
      el("span", { class: "texture-name", text: name }),
      size ? el("small", { class: "texture-size", text: size }) : null,
    );
    this.elements.set(key, element);
    const thumb = url ? this.thumbs.get(key) : null;
    if (thumb) this.draw(element, thumb);
    else if (thumb === undefined) this.observer?.observe(element);
    return element;
  }

  /** Takes the active and current marks off the shared elements. */
  private unmark(open: Open): void {
    open.marked.active?.classList.remove("active");
    open.marked.active?.setAttribute("aria-selected", "false");
    open.marked.current?.classList.remove("current");
    open.marked = {};
  }

  private thumbKey(url: string, kind: TextureKind, name: string): string {
    return `${url}\n${kind}\n${name}`;
  }

  private visible(entries: IntersectionObserverEntry[]): void {
    const open = this.open;
    if (!open) return;
    for (const entry of entries) {
      // Watched until drawn (or known to have none): a name asked for by a tab left meanwhile is asked again when seen again.
      if (!entry.isIntersecting || !open.list.contains(entry.target)) continue;
      open.wanted.add((entry.target as HTMLElement).dataset.name!);
    }
    if (open.wanted.size && !open.flushing) {
      open.flushing = true;
      requestAnimationFrame(() => void this.fetchThumbs(open));
    }
  }

  /** Asks the worker for the wanted thumbnails (one batch), draws them, and asks again if more were wanted meanwhile. */
  private async fetchThumbs(open: Open): Promise<void> {
    const url = this.source(open.options.doc).url;
    const kind = open.tab;
    const names = [...open.wanted];
    open.wanted.clear();
    if (!url || names.length === 0) {
      open.flushing = false;
      return;
    }
    let thumbnails: Thumbnail[] = [];
    try {
      thumbnails = await this.client().thumbnails(url, kind, names, THUMB_BOX);
    } catch (error) {
      if (this.open === open) this.showNote(`No thumbnails: ${(error as Error).message}.`);
    }
    const got = new Map(thumbnails.map((t) => [t.name, t]));
    for (const name of names) {
      const key = this.thumbKey(url, kind, name);
      const thumb = got.get(name) ?? null;
      this.thumbs.set(key, thumb);
      const element = this.elements.get(key);
      if (element) this.observer?.unobserve(element);
      if (thumb && element) this.draw(element, thumb);
    }
    if (this.open === open && open.wanted.size) void this.fetchThumbs(open);
    else open.flushing = false;
  }

  private draw(element: HTMLElement, thumb: Thumbnail): void {
    const box = element.querySelector<HTMLElement>(".texture-thumb");
    if (box) this.drawInto(box, thumb);
  }

  /**
   * A field button's picture: an image of the thumbnail, made once per texture
   * (the panel is drawn again after every edit; a canvas each time cost a
   * 2D context and a pixel upload per button).
   */
  private drawButtonThumb(box: HTMLElement, key: string, thumb: Thumbnail): void {
    if (box.firstChild) return;
    let src = this.buttonPictures.get(key);
    if (!src) {
      const canvas = document.createElement("canvas");
      canvas.width = thumb.width;
      canvas.height = thumb.height;
      canvas.getContext("2d")?.putImageData(new ImageData(new Uint8ClampedArray(thumb.rgba), thumb.width, thumb.height), 0, 0);
      src = canvas.toDataURL();
      this.buttonPictures.set(key, src);
    }
    box.append(el("img", { class: "texture-picture", src, alt: "", "data-thumb": thumb.name }));
  }

  private drawInto(box: HTMLElement, thumb: Thumbnail): void {
    if (box.firstChild) return;
    const canvas = el("canvas", { class: "texture-picture", width: thumb.width, height: thumb.height, "data-thumb": thumb.name });
    canvas.getContext("2d")?.putImageData(new ImageData(new Uint8ClampedArray(thumb.rgba), thumb.width, thumb.height), 0, 0);
    box.append(canvas);
  }

  private markActive(): void {
    const open = this.open!;
    open.marked.active?.classList.remove("active");
    open.marked.active?.setAttribute("aria-selected", "false");
    const active = open.items[open.active]?.element;
    open.marked.active = active;
    active?.classList.add("active");
    active?.setAttribute("aria-selected", "true");
    open.search.setAttribute("aria-activedescendant", active ? active.id : "");
    active?.scrollIntoView({ block: "nearest" });
  }

  /** How many items one row of the grid holds (from their positions). */
  private columns(): number {
    const items = this.open!.items;
    if (items.length < 2) return 1;
    const top = items[0].element.offsetTop;
    let n = 1;
    while (n < items.length && items[n].element.offsetTop === top) n++;
    return n;
  }

  private keyDown(event: KeyboardEvent): void {
    const open = this.open!;
    const last = open.items.length - 1;
    const search = open.search;
    const caretAtEnd = search.selectionStart === search.value.length;
    const columns = this.columns();
    const step: Record<string, number> = { ArrowDown: columns, ArrowUp: -columns, PageDown: columns * 4, PageUp: -columns * 4 };
    if (event.key === "ArrowRight" && caretAtEnd) step.ArrowRight = 1;
    if (event.key === "ArrowLeft" && (search.value === "" || search.selectionEnd === 0)) step.ArrowLeft = -1;
    const action = listKeyAction(event, open.active, last, step);
    if (action === null) return;
    if (action === "pick") this.pick(open.active);
    else if (action === "close") this.close(true);
    else {
      open.active = action.to;
      this.markActive();
    }
    event.preventDefault();
    event.stopPropagation();
  }

  private pick(index: number): void {
    const open = this.open!;
    const item = open.items[index];
    if (!item) return;
    if (open.tab !== open.options.kind) {
      open.active = index;
      this.markActive();
      return;
    }
    writeRecent(open.tab, withRecent(readRecent(open.tab), item.name));
    this.close(false);
    open.options.pick(item.name);
  }
}
