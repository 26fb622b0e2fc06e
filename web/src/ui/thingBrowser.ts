// The thing browser: the catalogue's thing types in a CatalogPicker, each with
// its sprite as a thumbnail when the level uses one of the built-in Freedoom
// IWADs or a WAD kept in the browser (the resource its textures come from,
// doom/resources.ts), else with its
// plan colour and a note saying why there are no pictures. The IWAD is
// fetched once per page and its sprites decoded once (readThingSprites).

import { THING_ENTRIES, THING_TYPES, type ThingEntry } from "../doom/catalog";
import { readThingSprites } from "../doom/catalog/sprites";
import type { LevelDocument } from "../level/types";
import { textureSource } from "../doom/resources";
import { readTextureSource } from "../doom/resourceStore";
import { THING_KIND_COLORS, thingKind } from "../views/plan/thingKinds";
import type { PickerOptions } from "./catalogPicker";
import { el } from "./dom";

type SpriteState = { state: "loading" } | { state: "ready"; urls: Map<number, string> } | { state: "failed"; reason: string };

/** Sprite thumbnails (data URLs) by IWAD resource URL, loaded on first use. */
export class ThingSprites {
  private readonly byUrl = new Map<string, SpriteState>();

  constructor(
    /** Told when a resource's sprites have arrived (or failed), so an open browser can show them. */
    private readonly changed: () => void,
    /** The hashes of the WADs kept in this browser. */
    private readonly kept: () => ReadonlySet<string> = () => new Set(),
  ) {}

  /** The resources the sprites of `doc` come from (textureSource's url and name). */
  resourceOf(doc: LevelDocument): { url: string | undefined; name: string | undefined } {
    return textureSource(doc, this.kept());
  }

  /** The state for `url`, starting its load the first time. */
  get(url: string): SpriteState {
    let state = this.byUrl.get(url);
    if (!state) {
      state = { state: "loading" };
      this.byUrl.set(url, state);
      load(url).then(
        (urls) => this.settle(url, { state: "ready", urls }),
        (error: unknown) => this.settle(url, { state: "failed", reason: error instanceof Error ? error.message : String(error) }),
      );
    }
    return state;
  }

  private settle(url: string, state: SpriteState): void {
    this.byUrl.set(url, state);
    this.changed();
  }
}

async function load(url: string): Promise<Map<number, string>> {
  const sprites = readThingSprites(await readTextureSource(url), THING_TYPES);
  const urls = new Map<number, string>();
  const canvas = document.createElement("canvas");
  const context = canvas.getContext("2d")!;
  for (const [number, sprite] of sprites) {
    canvas.width = sprite.width;
    canvas.height = sprite.height;
    context.putImageData(new ImageData(new Uint8ClampedArray(sprite.rgba), sprite.width, sprite.height), 0, 0);
    urls.set(number, canvas.toDataURL());
  }
  return urls;
}

/** The thumbnail of a Doom thing number: its sprite when known, else a dot in its plan colour. */
export function thingThumbnail(sprites: ThingSprites, doc: LevelDocument, number: number): HTMLElement {
  const { url } = sprites.resourceOf(doc);
  const state = url ? sprites.get(url) : undefined;
  const src = state?.state === "ready" ? state.urls.get(number) : undefined;
  if (src) return el("img", { class: "thing-sprite", src, alt: "", "data-sprite": number });
  const dot = el("span", { class: "legend-dot", "data-sprite": "none" });
  dot.style.borderColor = THING_KIND_COLORS[thingKind(`doom:${number}`)];
  return dot;
}

/** The picker options of the thing browser for `doc` (without `pick`, which the panel supplies). */
export function thingBrowserOptions(sprites: ThingSprites, doc: LevelDocument, current: number | undefined): Omit<PickerOptions<ThingEntry>, "pick"> {
  const { url, name } = sprites.resourceOf(doc);
  const note = () => {
    const state = url ? sprites.get(url) : undefined;
    if (!url) return "No sprites: pictures show for levels whose WAD this browser has (Freedoom's IWADs, or a WAD dropped here).";
    if (state?.state === "loading") return `Loading the sprites from ${name}…`;
    if (state?.state === "failed") return `No sprites: ${state.reason}.`;
    return undefined;
  };
  return {
    title: "Thing type",
    entries: THING_ENTRIES,
    current,
    note,
    detail: (entry) => `radius ${entry.thing.radius}, height ${entry.thing.height}${entry.thing.doom2 ? " · Doom II" : ""}`,
    thumbnail: (entry) => thingThumbnail(sprites, doc, entry.number),
  };
}
