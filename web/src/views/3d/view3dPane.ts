// The 3D pane beside the plan view (split view) and its full-screen toggle.
// The View3D (and its WebGL context) is made the first time the pane is shown;
// while the pane is hidden, changed sectors are remembered and rebuilt when it
// shows again, so edits in either view always show in the other. Units are drawn
// at the preview's interpolated positions while it runs, else where the
// document's unit things start.

import type { ChangeSummary } from "../../editor";
import type { LevelDocument } from "../../level/types";
import type { PreviewFrame } from "../../engine/frames";
import type { Pick } from "./levelScene";
import { documentUnitCount, placeDocumentUnits, placePreviewUnits } from "./unitPlacement";
import { View3D, type SurfaceHooks } from "./view3d";
import { materialNames, skyTexture, TextureClient } from "./textureClient";
import type { TextureAtlas } from "./textureAtlas";
import { textureSource } from "../../doom/resources";
import { parseSpriteRequest } from "../../doom/catalog/sprites";

/** Where the textured look stands: none (flat colours), loading, ready (tiles, names missing), failed. */
export type TextureState =
  | { state: "none" }
  | { state: "loading"; url: string }
  | {
      state: "ready";
      url: string;
      tiles: number;
      missing: string[];
      /** The resources' graphics problems, each naming its lump (textureAtlas.ts). */
      problems: string[];
      /** From asking the worker to the atlas arriving (fetch on first use, decode, pack), ms. */
      loadMs: number;
      /** Putting the atlas on the sectors, on the page's thread, ms. */
      applyMs: number;
      /** From the last full build's start (or the atlas asked for, if later) to the textures applied: the textured view's wait, ms. */
      sinceBuildMs: number;
    }
  | { state: "failed"; url: string; message: string };

/**
 * What the user is told when a level's resources lack some of its textures
 * or sprites, or have damaged graphics lumps: which names (the first few) and
 * which lump; undefined when nothing is amiss.
 */
export function describeAtlasGaps(atlas: { missing: readonly string[]; problems: readonly string[] }, from: string): string | undefined {
  const list = (names: readonly string[]) => names.slice(0, 6).join(", ") + (names.length > 6 ? ` and ${names.length - 6} more` : "");
  const sprites = atlas.missing.filter((n) => parseSpriteRequest(n)).map((n) => n.slice(0, 4));
  const textures = atlas.missing.filter((n) => !parseSpriteRequest(n));
  const parts: string[] = [];
  if (textures.length)
    parts.push(
      `${textures.length} texture${textures.length === 1 ? "" : "s"} this level names ${textures.length === 1 ? "is" : "are"} not in ${from} (drawn as a magenta checker): ${list(textures)}`,
    );
  if (sprites.length)
    parts.push(`${sprites.length} thing sprite${sprites.length === 1 ? " is" : "s are"} missing (those things are left out of the 3D view): ${list(sprites)}`);
  if (atlas.problems.length)
    parts.push(`${from} has ${atlas.problems.length} damaged graphics lump${atlas.problems.length === 1 ? "" : "s"}: ${atlas.problems[0]}`);
  return parts.length ? parts.join("; ") + "." : undefined;
}

/** The preview's latest frame and how far between its two ticks to draw (0..1). */
export interface LiveUnits {
  frame: PreviewFrame;
  alpha: number;
}

/** An atlas asked for ahead of the view (prefetchTextures); `atlas` once it arrived. */
interface Prefetched {
  key: string;
  asked: number;
  promise: Promise<TextureAtlas>;
  atlas?: TextureAtlas;
  loadMs?: number;
}

const NO_CHARACTERS = new Float64Array(0);
const NO_SURFACES = new Float64Array(0);

export class View3DPane {
  view: View3D | null = null;
  /** The moved surfaces of walk mode's own world (no preview running), null when not walking there. */
  walkSurfaces: Float64Array | null = null;
  /** The walker's world's changed sector lights (a walk frame's `lights`), beside walkSurfaces. */
  walkLights: Float64Array | null = null;
  /** Sectors changed while hidden; "all" for a full rebuild. */
  private stale: Set<number> | "all" = "all";
  private refit = true;
  /** What the units were last placed from (placing again is skipped when nothing changed). */
  private unitsShown: { doc: LevelDocument | null; frame: PreviewFrame | null; alpha: number } = { doc: null, frame: null, alpha: -1 };
  /** The plan's selected sectors, tinted in 3D (kept while the view does not exist yet). */
  private selectedSectors: readonly number[] = [];
  onPick: (pick: Pick | undefined) => void = () => {};
  /** Texture editing on surfaces (given to the view when it is made). */
  surfaceHooks: SurfaceHooks | null = null;
  /** Called when the textures cannot be loaded (the view keeps its flat colours). */
  onTextureProblem: (message: string) => void = () => {};
  /** The last gaps told (describeAtlasGaps), so a new atlas for the same level does not say them again. */
  private lastGaps: string | undefined;
  /** When the last full build of the meshes started (performance.now()). */
  private fullBuildAt = 0;
  textures: TextureState = { state: "none" };
  /** The texture worker, shared with the texture browser (one copy of the resource WAD). */
  readonly textureLoader = new TextureClient();
  /** The resource and material names the atlas shown (or coming) was asked for. */
  private textureKey = "";
  /** The atlas asked for when the level was opened with the view hidden (prefetchTextures). */
  private prefetched: Prefetched | undefined;
  onToggle: () => void = () => {};

  constructor(
    private readonly pane: HTMLElement,
    private readonly canvas: HTMLCanvasElement,
    fullButton: HTMLElement,
    /** The hashes of the WADs kept in this browser (doom/resourceStore.ts). */
    private readonly keptResources: () => ReadonlySet<string> = () => new Set(),
  ) {
    fullButton.addEventListener("click", () => this.toggleFull());
    document.addEventListener("fullscreenchange", () => {
      if (!document.fullscreenElement) this.pane.classList.remove("full");
    });
  }

  get visible(): boolean {
    return !this.pane.hidden;
  }

  get full(): boolean {
    return this.pane.classList.contains("full");
  }

  /** Shows or hides the pane; returns whether it is visible. Throws when WebGL is unavailable. */
  setVisible(visible: boolean, doc: LevelDocument | null): boolean {
    this.pane.hidden = !visible;
    if (!visible) this.pane.classList.remove("full");
    if (visible) {
      if (!this.view) {
        this.view = new View3D(this.canvas);
        this.view.onPick = (pick) => this.onPick(pick);
        this.view.surfaceHooks = this.surfaceHooks;
        this.view.highlight(this.selectedSectors);
      }
      if (doc) this.flush(doc);
    }
    this.onToggle();
    return visible;
  }

  /** Highlights the selected sectors in 3D, as the plan does. */
  showSelection(sectors: readonly number[]): void {
    this.selectedSectors = sectors;
    this.view?.highlight(sectors);
  }

  /** Fills the window with the 3D view (the browser's full screen when allowed), or back. */
  toggleFull(): void {
    if (!this.visible) return;
    const full = !this.full;
    this.pane.classList.toggle("full", full);
    // The whole workspace goes full screen, so the properties panel stays beside the 3D view.
    const screen = this.pane.parentElement ?? this.pane;
    if (full) screen.requestFullscreen?.().catch(() => {});
    else if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
    this.view?.invalidate();
  }

  /** A document change: rebuilt now when visible, remembered otherwise. */
  update(doc: LevelDocument, change: ChangeSummary): void {
    if (change.reason === "Load") {
      this.stale = "all";
      this.refit = true;
      if (!this.visible) this.prefetchTextures(doc);
    } else if (change.all) this.stale = "all";
    else if (this.stale !== "all") for (const s of change.sectors) this.stale.add(s);
    if (this.visible && this.view) this.flush(doc);
  }

  /**
   * Places the units: the preview's (`live`) or the document's. Called on every
   * plan-view frame; cheap when nothing moved, and one pass over the units when
   * it did (no allocation per unit).
   */
  showUnits(doc: LevelDocument | null, live: LiveUnits | null): void {
    const view = this.view;
    if (!view || !this.visible) return;
    const shown = this.unitsShown;
    const frame = live?.frame ?? null,
      alpha = live?.alpha ?? 0;
    // The preview's moved floors and ceilings (doors, lifts) while it runs, else the walker's world's.
    view.showCharacters(frame?.characters ?? NO_CHARACTERS);
    if (frame) view.setMovedSurfaces(frame.surfaces, frame.lights);
    else if (this.walkSurfaces) view.setMovedSurfaces(this.walkSurfaces, this.walkLights ?? undefined);
    else view.setMovedSurfaces(NO_SURFACES);
    if (doc && view.drawnDocument && view.drawnDocument.sectors !== doc.sectors) doc = view.drawnDocument; // units stand on moved floors
    if (shown.frame === frame && shown.alpha === alpha && (shown.doc === doc || (!frame && sameUnitsAndFloors(shown.doc, doc)))) return;
    this.unitsShown = { doc, frame, alpha };
    if (!doc) view.showUnits(0, () => 0);
    else if (frame) view.showUnits(frame.things.length, (m, c) => placePreviewUnits(doc, frame, alpha, m, c));
    else view.showUnits(documentUnitCount(doc), (m, c) => placeDocumentUnits(doc, m, c));
  }

  /** A WAD was kept in the browser: the level's textures may come from it now. */
  resourcesChanged(doc: LevelDocument | null): void {
    this.textureKey = "\u0000";
    if (!doc) return;
    if (this.visible && this.view) this.loadTextures(doc);
    else this.prefetchTextures(doc);
  }

  /** The resource and material names of `doc`'s atlas (doom/resources.ts), and its key. */
  private atlasRequest(doc: LevelDocument): { url: string | undefined; names: string[]; key: string } {
    const url = textureSource(doc, this.keptResources()).url;
    const names = url ? materialNames(doc) : [];
    return { url, names, key: url ? `${url}\n${names.join("\n")}` : "" };
  }

  /**
   * Asks the texture worker for a level's atlas before the 3D view is shown
   * (a level was opened), so that opening the view builds every sector
   * textured in one pass instead of building, then waiting, then building again.
   */
  private prefetchTextures(doc: LevelDocument): void {
    const { url, names, key } = this.atlasRequest(doc);
    if (!url || this.prefetched?.key === key) return;
    const prefetched: Prefetched = { key, asked: performance.now(), promise: this.textureLoader.load(url, names) };
    prefetched.promise.then(
      (atlas) => {
        prefetched.atlas = atlas;
        prefetched.loadMs = performance.now() - prefetched.asked;
      },
      () => {}, // asked again, and told, when the view opens
    );
    this.prefetched = prefetched;
  }

  /**
   * Textures for a level whose resource this viewer has (doom/resources.ts: a
   * WAD kept in the browser, or a built-in Freedoom IWAD): the atlas of the
   * materials it names, built in the texture worker, asked again when a
   * material is added or the level changes; other levels keep flat colours.
   * Called before the meshes are built: an atlas already here (prefetched) is
   * put on the scene at once, so the build that follows is textured, and the
   * returned function, called after the build, records the wait.
   */
  private loadTextures(doc: LevelDocument): (() => void) | undefined {
    const view = this.view!;
    const { url, names, key } = this.atlasRequest(doc);
    if (key === this.textureKey) return undefined;
    this.textureKey = key;
    if (!url) {
      if (view.level.textures) view.level.setTextures(undefined);
      this.textures = { state: "none" };
      view.invalidate();
      return undefined;
    }
    const prefetched = this.prefetched?.key === key ? this.prefetched : undefined;
    const asked = prefetched?.asked ?? performance.now();
    const shown = (atlas: TextureAtlas, loadMs: number, applyMs: number) => {
      const sinceBuildMs = performance.now() - Math.max(this.fullBuildAt, asked);
      this.textures = { state: "ready", url, tiles: atlas.tiles.size, missing: atlas.missing, problems: atlas.problems, loadMs, applyMs, sinceBuildMs };
      view.invalidate();
      const gaps = describeAtlasGaps(atlas, textureSource(doc, this.keptResources()).name ?? "the level's WAD");
      if (gaps && gaps !== this.lastGaps) this.onTextureProblem(gaps);
      this.lastGaps = gaps;
    };
    const ready = prefetched?.atlas;
    if (ready) {
      const start = performance.now();
      view.level.setTextures(ready, skyTexture(doc));
      const applyMs = performance.now() - start;
      return () => shown(ready, prefetched.loadMs ?? 0, applyMs);
    }
    this.textures = { state: "loading", url };
    (prefetched?.promise ?? this.textureLoader.load(url, names)).then(
      (atlas) => {
        if (this.textureKey !== key) return;
        const arrived = performance.now();
        view.level.setTextures(atlas, skyTexture(doc));
        shown(atlas, arrived - asked, performance.now() - arrived);
      },
      (error: Error) => {
        if (this.textureKey !== key) return;
        if (this.prefetched === prefetched) this.prefetched = undefined; // a failed read is tried again next time
        this.textures = { state: "failed", url, message: error.message };
        this.onTextureProblem(`${error.message}; the 3D view shows flat colours.`);
      },
    );
    return undefined;
  }

  private flush(doc: LevelDocument): void {
    const view = this.view!;
    const stale = this.stale;
    this.stale = new Set();
    // The atlas first: when it is here already the build is textured, else the worker makes it meanwhile.
    if (stale === "all") this.fullBuildAt = performance.now();
    const built = this.loadTextures(doc);
    view.setDocument(doc, stale === "all" ? undefined : [...stale]);
    built?.();
    // Units stand on floors that may have moved: place them again.
    this.showUnits(doc, this.unitsShown.frame ? { frame: this.unitsShown.frame, alpha: this.unitsShown.alpha } : null);
    if (this.refit) {
      view.frameLevel(doc);
      this.refit = false;
    }
  }
}

/** Whether two documents place their unit things alike (the store replaces only the arrays an edit changes). */
function sameUnitsAndFloors(a: LevelDocument | null, b: LevelDocument | null): boolean {
  return !!a && !!b && a.things === b.things && a.vertices === b.vertices && a.sectors === b.sectors;
}
