// The plan view: a 2D canvas showing the level from above (y up), with pan,
// zoom, a grid, sector fills by light level, walls, portals and things, and
// the editor's decorations on top (selection, vertex handles, the tool's
// preview). Left-button pointer events go to the editor in world coordinates;
// right/middle drag and space+drag pan, the wheel zooms.
// Paths are built per spatial tile of sectors and redrawn under the camera
// transform; an edit that keeps the topology (a vertex drag, a property
// change) rebuilds only the tiles of the sectors it touched. A frame is drawn
// in the page's frame pass (views/frameLoop.ts) only when something changed.
// The level itself (grid, sectors, things, vertex handles) is drawn into a
// layer kept between frames: a frame that changes only what lies over it
// (hover, selection, the tool, the units) copies the layer, and an edit
// redraws only the part of it where sectors or things look different. On a
// software canvas a full MAP12 costs tens of milliseconds to rasterise.

import type { ChangeSummary, Selection, ToolOverlay } from "../../editor";
import { sameLoops } from "../../level/compare";
import { vertexBounds, type Box } from "../../level/geometry";
import type { LevelDocument, Thing } from "../../level/types";
import { Camera, type Point } from "./camera";
import { sectorSegments, type SectorSegments } from "../../level/facts";
import { requestFrame } from "../frameLoop";
import { scriptClock } from "../perf";
import { controlTakesKey } from "./keyTarget";
import { THING_KIND_COLORS, thingKind, type ThingKind } from "./thingKinds";

/** What the editor wants drawn over the level. */
export interface PlanDecorations {
  mode: string;
  selection: Selection;
  overlay: ToolOverlay;
  /** Grid spacing in map units, drawn when it is at least a few pixels wide. */
  grid: number;
  /** The drag being previewed would be refused: the selection is drawn in the warning colour. */
  invalid?: boolean;
}

/** A pointer event for the editor: world position and buttons. */
export interface PlanPointer {
  x: number;
  y: number;
  shift: boolean;
  /** Alt held (the select tool rotates the selection while it is). */
  alt: boolean;
  button: number;
}

/** Sector fills are grouped by light level into this many buckets (one fill call each). */
const LIGHT_BUCKETS = 32;
const ZOOM_PER_WHEEL_PIXEL = 0.0015;
/** A right-button press that moves less than this many CSS pixels is a click, not a pan. */
const PAN_CLICK_SLOP = 4;
/** With more things on screen than this, they are drawn as filled squares (see drawThings). */
const MAX_OUTLINED_THINGS = 2000;

const COLORS = {
  background: "#14161b",
  gridMinor: "#1c2028",
  gridMajor: "#262b35",
  axis: "#323947",
  wall: "#e8ebf1",
  portal: "#5f6a7e",
  hoverFill: "rgba(86, 180, 255, 0.28)",
  hoverOutline: "#5ec8ff",
  selectFill: "rgba(255, 196, 64, 0.25)",
  select: "#ffc440",
  selectInvalid: "#ff4d4d",
  selectInvalidFill: "rgba(255, 77, 77, 0.25)",
  handle: "#b8c4d8",
  draw: "#7cf0a8",
  drawFill: "rgba(124, 240, 168, 0.12)",
  labelBackground: "rgba(16, 18, 23, 0.85)",
  box: "rgba(94, 200, 255, 0.8)",
};

/** About this many sectors share one tile (one set of paths rebuilt together). */
const SECTORS_PER_TILE = 96;
const EMPTY_BOX: Box = { minX: -512, minY: -512, maxX: 512, maxY: 512 };

interface Tile {
  sectors: number[];
  /** One fill path per light bucket present in the tile. */
  fills: Map<number, Path2D>;
  walls: Path2D;
  portals: Path2D;
  /** World bounds of the tile's sectors, for skipping tiles off screen. */
  box: Box;
}

function lightBucket(light: number): number {
  return Math.min(LIGHT_BUCKETS - 1, Math.floor((Math.max(0, light) / 256) * LIGHT_BUCKETS));
}

function lightFill(light: number): string {
  const t = Math.min(255, Math.max(0, light)) / 255;
  return `hsl(222 18% ${10 + t * 20}%)`;
}

const BUCKET_FILLS = Array.from({ length: LIGHT_BUCKETS }, (_, bucket) => lightFill(((bucket + 0.5) * 256) / LIGHT_BUCKETS));

/** The level's paths: sectors grouped into spatial tiles, each tile's fills, walls and portals. */
class LevelPaths {
  private doc: LevelDocument;
  private readonly segments: SectorSegments;
  private readonly tileOf: Int32Array;
  readonly tiles: Tile[] = [];
  /** Per-sector outlines for hover and selection, built on first use. */
  private readonly sectorPaths: (Path2D | undefined)[] = [];

  constructor(doc: LevelDocument) {
    this.doc = doc;
    this.segments = sectorSegments(doc);
    const count = doc.sectors.length;
    this.tileOf = new Int32Array(count);
    // Tiles: a square grid over the sectors' first vertices, sized so a tile holds about SECTORS_PER_TILE.
    const bounds = doc.vertices.length ? vertexBounds(doc.vertices) : EMPTY_BOX;
    const across = Math.max(1, Math.ceil(Math.sqrt(count / SECTORS_PER_TILE)));
    const width = bounds.maxX - bounds.minX + 1,
      height = bounds.maxY - bounds.minY + 1;
    const byCell = new Map<number, number>();
    doc.sectors.forEach((sector, s) => {
      const first = sector.polygons[0]?.outer[0];
      const p = first === undefined ? { x: bounds.minX, y: bounds.minY } : doc.vertices[first];
      const cx = Math.min(across - 1, Math.floor(((p.x - bounds.minX) / width) * across));
      const cy = Math.min(across - 1, Math.floor(((p.y - bounds.minY) / height) * across));
      let tile = byCell.get(cy * across + cx);
      if (tile === undefined) {
        tile = this.tiles.length;
        byCell.set(cy * across + cx, tile);
        this.tiles.push({ sectors: [], fills: new Map(), walls: new Path2D(), portals: new Path2D(), box: EMPTY_BOX });
      }
      this.tileOf[s] = tile;
      this.tiles[tile].sectors.push(s);
    });
    for (let t = 0; t < this.tiles.length; t++) this.buildTile(t);
  }

  /**
   * Takes an edited document; returns false when its loops differ (build new
   * paths instead). Rebuilds only the tiles holding the changed sectors.
   */
  update(doc: LevelDocument, sectors: readonly number[]): boolean {
    if (!sameLoops(this.doc, doc)) return false;
    this.doc = doc;
    const tiles = new Set<number>();
    for (const s of sectors) {
      tiles.add(this.tileOf[s]);
      this.sectorPaths[s] = undefined;
    }
    for (const t of tiles) this.buildTile(t);
    return true;
  }

  sectorPath(s: number): Path2D | undefined {
    if (s < 0 || s >= this.doc.sectors.length) return undefined;
    let path = this.sectorPaths[s];
    if (!path) {
      path = new Path2D();
      this.traceSector(path, s);
      this.sectorPaths[s] = path;
    }
    return path;
  }

  private traceSector(path: Path2D, s: number): void {
    const v = this.doc.vertices;
    for (const polygon of this.doc.sectors[s].polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        if (loop.length === 0) continue;
        path.moveTo(v[loop[0]].x, v[loop[0]].y);
        for (let i = 1; i < loop.length; i++) path.lineTo(v[loop[i]].x, v[loop[i]].y);
        // Back to the start rather than closePath(), which Chromium makes cost more with every
        // subpath already in the path (a sector with 20,000 holes: about a second per trace).
        path.lineTo(v[loop[0]].x, v[loop[0]].y);
      }
    }
  }

  private buildTile(t: number): void {
    const tile = this.tiles[t];
    const v = this.doc.vertices;
    const fills = new Map<number, Path2D>();
    const walls = new Path2D(),
      portals = new Path2D();
    const box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
    const segments = (path: Path2D, pairs: Int32Array) => {
      for (let i = 0; i < pairs.length; i += 2) {
        const a = v[pairs[i]],
          b = v[pairs[i + 1]];
        path.moveTo(a.x, a.y);
        path.lineTo(b.x, b.y);
      }
    };
    for (const s of tile.sectors) {
      const sector = this.doc.sectors[s];
      const bucket = lightBucket(sector.light);
      let fill = fills.get(bucket);
      if (!fill) fills.set(bucket, (fill = new Path2D()));
      this.traceSector(fill, s);
      for (const polygon of sector.polygons) {
        for (const index of polygon.outer) {
          const p = v[index];
          if (p.x < box.minX) box.minX = p.x;
          if (p.x > box.maxX) box.maxX = p.x;
          if (p.y < box.minY) box.minY = p.y;
          if (p.y > box.maxY) box.maxY = p.y;
        }
      }
      segments(walls, this.segments.walls[s]);
      segments(portals, this.segments.portals[s]);
    }
    this.tiles[t] = { sectors: tile.sectors, fills, walls, portals, box };
  }
}

export class PlanView {
  readonly camera = new Camera();
  /** Called with the world point under the pointer, or null when it leaves the view. */
  onHover: (world: Point | null) => void = () => {};
  /** Called after every drawn frame. */
  onDrawn: () => void = () => {};
  private readonly drawFrame = () => {
    scriptClock.time(() => this.draw());
    this.onDrawn();
  };
  private readonly drawLayerFrame = () => scriptClock.time(() => this.drawOverlay());
  /** Whether a left-button drag starting at this world point should pan (only asked when editing is off). */
  isEmptyAt: (world: Point) => boolean = () => true;
  /** Whether left-button events go to the editor (false while read-only). */
  editing: () => boolean = () => false;
  /** Left-button events for the editor, in world coordinates. */
  onEditorPointer: (kind: "down" | "move" | "up", event: PlanPointer) => void = () => {};
  /** The editor's decorations, read on every frame. */
  decorations: () => PlanDecorations | null = () => null;
  /**
   * The units layer (orders, the preview, the walker), in view pixels, on a
   * canvas of its own over the level: a preview frame redraws it alone.
   */
  drawLayer: (ctx: CanvasRenderingContext2D) => void = () => {};
  /** Whether the units preview draws the live units (the document's unit things are then not drawn under them). */
  unitsLive: () => boolean = () => false;
  /**
   * A left-button press, before the editor sees it; true claims the press from
   * the editor (preview unit picks and box selection, route points): its moves
   * and release then go to onClaimedPointer.
   */
  onPrimaryDown: (world: Point, shift: boolean) => boolean = () => false;
  onClaimedPointer: (kind: "move" | "up", world: Point, shift: boolean) => void = () => {};
  /** A right-button click that did not pan (moved under PAN_CLICK_SLOP pixels); true when used. */
  onSecondaryClick: (world: Point, shift: boolean) => boolean = () => false;
  /** A left-button double-click; true when used. */
  onDoubleClick: (world: Point) => boolean = () => false;

  private readonly ctx: CanvasRenderingContext2D;
  /**
   * The canvas over the view that `drawLayer` draws on: a preview frame
   * redraws the units without copying the level again.
   */
  private readonly overlay = document.createElement("canvas");
  private readonly overlayCtx: CanvasRenderingContext2D;
  /** The level as last drawn, for the camera, size, grid and mode of `levelKey`. */
  private readonly level = document.createElement("canvas");
  private readonly levelCtx: CanvasRenderingContext2D;
  private levelKey = "";
  private levelIdle: number | undefined;
  /** The last change was a drag's preview: frames draw the level directly until the drag ends. */
  private dragging = false;
  private readonly rasterProbe: CanvasRenderingContext2D;
  /** World boxes that look different since the layer was drawn ("all": draw it again). */
  private levelDirty: Box[] | "all" = "all";
  private doc: LevelDocument | null = null;
  /** The document the last frame drew (benchmarks: has an edit been drawn yet). */
  drawnDocument: LevelDocument | null = null;
  private paths: LevelPaths | null = null;
  private hovered = -1;
  private dpr = 1;
  private pointer: Point | null = null;
  private drag: { id: number; x: number; y: number; button: number; startX: number; startY: number } | null = null;
  private editorPointer: number | null = null;
  private claimedPointer: number | null = null;
  private spaceHeld = false;
  /** True while the camera shows the fitted level (no pan or zoom since): a resize then refits. */
  private fitted = false;
  /** Set when the split view toggles: the next resize centres the level (see recentre). */
  private recentreOnResize = false;

  constructor(private readonly canvas: HTMLCanvasElement) {
    const ctx = canvas.getContext("2d", { alpha: false });
    const levelCtx = this.level.getContext("2d", { alpha: false });
    const probe = document.createElement("canvas");
    probe.width = probe.height = 1;
    const rasterProbe = probe.getContext("2d");
    this.overlay.className = "plan-overlay";
    this.overlay.setAttribute("aria-hidden", "true");
    canvas.after(this.overlay);
    const overlayCtx = this.overlay.getContext("2d");
    if (!ctx || !levelCtx || !rasterProbe || !overlayCtx) throw new Error("this browser cannot draw a 2D canvas");
    this.ctx = ctx;
    this.overlayCtx = overlayCtx;
    this.levelCtx = levelCtx;
    this.rasterProbe = rasterProbe;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
    this.listen();
  }

  /** Shows a newly opened level, fitted in the view. */
  setLevel(doc: LevelDocument | null): void {
    this.setDocument(doc);
    this.hovered = -1;
    this.fit();
  }

  /**
   * Shows an edited version of the level, keeping the camera. With the
   * store's change summary, an edit that keeps the loops rebuilds only the
   * touched sectors' tiles.
   */
  setDocument(doc: LevelDocument | null, change?: ChangeSummary): void {
    const before = this.doc;
    const kept = doc && this.paths && before && change && !change.all && this.paths.update(doc, change.sectors);
    this.doc = doc;
    if (!kept) this.paths = doc ? new LevelPaths(doc) : null;
    // Vertex handles are on the layer too: added or removed vertices draw it all.
    if (kept && this.levelDirty !== "all" && before.vertices.length === doc.vertices.length) this.levelDirty.push(...changedBoxes(before, doc, change));
    else this.levelDirty = "all";
    // A drag's previews are drawn directly, as before the layer (a big sector dragged zoomed in would
    // make each frame rasterise much of the screen twice); what they changed is redrawn on the layer once
    // the drag ends.
    this.dragging = change?.reason.startsWith("Preview ") ?? false;
    this.invalidate();
  }

  private bounds(): Box {
    return this.doc && this.doc.vertices.length ? vertexBounds(this.doc.vertices) : EMPTY_BOX;
  }

  /** Centres the view on a world point, zooming in so that `span` map units fill about a third of it. */
  zoomTo(point: Point, span = 256): void {
    const scale = Math.min(this.camera.width, this.camera.height) / 3 / Math.max(16, span);
    this.camera.zoomAt(this.camera.width / 2, this.camera.height / 2, scale / this.camera.scale);
    this.camera.centerX = point.x;
    this.camera.centerY = point.y;
    this.fitted = false;
    this.invalidate();
    this.emitHover();
  }

  /**
   * Keeps a moving world point (the walker) in view: when it leaves the
   * middle of the view the camera centres on it, keeping the zoom.
   */
  follow(point: Point): void {
    const view = this.camera.worldToView(point.x, point.y);
    const marginX = this.camera.width * 0.2,
      marginY = this.camera.height * 0.2;
    if (view.x > marginX && view.x < this.camera.width - marginX && view.y > marginY && view.y < this.camera.height - marginY) return;
    this.camera.centerX = point.x;
    this.camera.centerY = point.y;
    this.fitted = false;
    this.invalidate();
  }

  /** The plan is about to change size (the split view opens or closes): centre the level when it has. */
  recentreAfterResize(): void {
    this.recentreOnResize = true;
  }

  /** Centres the view on the level, keeping the zoom when it shows the level whole, else fitting it. */
  recentre(): void {
    if (!this.doc || !this.doc.vertices.length) return;
    const box = this.bounds();
    const a = this.camera.worldToView(box.minX, box.maxY),
      b = this.camera.worldToView(box.maxX, box.minY);
    if (b.x - a.x > this.camera.width || b.y - a.y > this.camera.height) return this.fit();
    this.camera.centerX = (box.minX + box.maxX) / 2;
    this.camera.centerY = (box.minY + box.maxY) / 2;
    this.invalidate();
    this.emitHover();
  }

  /** The world point under the pointer, or null when it is outside the view. */
  pointerWorld(): Point | null {
    return this.pointer ? this.camera.viewToWorld(this.pointer.x, this.pointer.y) : null;
  }

  setHovered(index: number): void {
    if (index === this.hovered) return;
    this.hovered = index;
    requestFrame(this, this.drawFrame);
  }

  fit(): void {
    if (this.doc) this.camera.fit(this.bounds());
    this.fitted = true;
    this.invalidate();
    this.emitHover();
  }

  /** Page coordinates (as MouseEvent.pageX/pageY) of a world point. */
  worldToPage(x: number, y: number): Point {
    const rect = this.canvas.getBoundingClientRect();
    const view = this.camera.worldToView(x, y);
    return { x: view.x + rect.left + window.scrollX, y: view.y + rect.top + window.scrollY };
  }

  pageToWorld(x: number, y: number): Point {
    const rect = this.canvas.getBoundingClientRect();
    return this.camera.viewToWorld(x - rect.left - window.scrollX, y - rect.top - window.scrollY);
  }

  /** Draws the view and its units layer in the next frame. */
  invalidate(): void {
    requestFrame(this, this.drawFrame);
    this.invalidateLayer();
  }

  /** Draws only the units layer in the next frame (a preview frame, the walker moving). */
  invalidateLayer(): void {
    requestFrame(this.overlay, this.drawLayerFrame);
  }

  private resize(): void {
    const rect = this.canvas.getBoundingClientRect();
    this.dpr = window.devicePixelRatio || 1;
    this.canvas.width = this.overlay.width = Math.max(1, Math.round(rect.width * this.dpr));
    this.canvas.height = this.overlay.height = Math.max(1, Math.round(rect.height * this.dpr));
    this.camera.resize(rect.width, rect.height);
    if (this.fitted && this.doc) this.camera.fit(this.bounds());
    else if (this.recentreOnResize) this.recentre();
    this.recentreOnResize = false;
    this.invalidate();
  }

  private viewPoint(event: MouseEvent): Point {
    const rect = this.canvas.getBoundingClientRect();
    return { x: event.clientX - rect.left, y: event.clientY - rect.top };
  }

  private emitHover(): void {
    this.onHover(this.pointer ? this.camera.viewToWorld(this.pointer.x, this.pointer.y) : null);
  }

  private listen(): void {
    const canvas = this.canvas;
    canvas.addEventListener("contextmenu", (event) => event.preventDefault());
    const toEditor = (kind: "down" | "move" | "up", event: PointerEvent) => {
      const at = this.viewPoint(event);
      const world = this.camera.viewToWorld(at.x, at.y);
      scriptClock.time(() => this.onEditorPointer(kind, { x: world.x, y: world.y, shift: event.shiftKey, alt: event.altKey, button: event.button }));
      this.invalidate();
    };
    canvas.addEventListener("pointerdown", (event) => {
      const at = this.viewPoint(event);
      this.pointer = at;
      const editing = this.editing();
      const pan =
        event.button === 1 ||
        event.button === 2 ||
        (event.button === 0 && (this.spaceHeld || (!editing && this.isEmptyAt(this.camera.viewToWorld(at.x, at.y)))));
      if (event.button === 0 && !this.spaceHeld && this.onPrimaryDown(this.camera.viewToWorld(at.x, at.y), event.shiftKey)) {
        this.claimedPointer = event.pointerId;
        canvas.setPointerCapture(event.pointerId);
        this.invalidate();
        return;
      }
      if (!pan) {
        if (event.button !== 0 || !editing) return;
        this.editorPointer = event.pointerId;
        canvas.setPointerCapture(event.pointerId);
        toEditor("down", event);
        return;
      }
      event.preventDefault();
      this.drag = { id: event.pointerId, x: at.x, y: at.y, button: event.button, startX: at.x, startY: at.y };
      canvas.setPointerCapture(event.pointerId);
      canvas.classList.add("panning");
    });
    canvas.addEventListener("pointermove", (event) => {
      const at = this.viewPoint(event);
      this.pointer = at;
      if (this.drag && this.drag.id === event.pointerId) {
        scriptClock.time(() => {
          this.camera.panBy(at.x - this.drag!.x, at.y - this.drag!.y);
          this.fitted = false;
          this.drag!.x = at.x;
          this.drag!.y = at.y;
        });
        this.invalidate();
      } else if (this.claimedPointer === event.pointerId) {
        this.onClaimedPointer("move", this.camera.viewToWorld(at.x, at.y), event.shiftKey);
        this.invalidate();
      } else if (this.editing()) {
        toEditor("move", event);
      }
      this.emitHover();
    });
    const endDrag = (event: PointerEvent) => {
      if (this.claimedPointer === event.pointerId) {
        this.claimedPointer = null;
        if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
        const at = this.viewPoint(event);
        this.onClaimedPointer("up", this.camera.viewToWorld(at.x, at.y), event.shiftKey);
        this.invalidate();
        return;
      }
      if (this.editorPointer === event.pointerId) {
        this.editorPointer = null;
        if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
        toEditor("up", event);
        return;
      }
      if (!this.drag || this.drag.id !== event.pointerId) return;
      const { button, startX, startY } = this.drag;
      this.drag = null;
      const at = this.viewPoint(event);
      if (event.type === "pointerup" && button === 2 && Math.hypot(at.x - startX, at.y - startY) < PAN_CLICK_SLOP) {
        this.onSecondaryClick(this.camera.viewToWorld(at.x, at.y), event.shiftKey);
        this.invalidate();
      }
      canvas.classList.remove("panning");
      if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    };
    canvas.addEventListener("dblclick", (event) => {
      const at = this.viewPoint(event);
      if (this.onDoubleClick(this.camera.viewToWorld(at.x, at.y))) this.invalidate();
    });
    canvas.addEventListener("pointerup", endDrag);
    canvas.addEventListener("pointercancel", endDrag);
    canvas.addEventListener("pointerleave", () => {
      if (this.drag || this.editorPointer !== null || this.claimedPointer !== null) return;
      this.pointer = null;
      this.emitHover();
    });
    canvas.addEventListener(
      "wheel",
      (event) => {
        event.preventDefault();
        const at = this.viewPoint(event);
        const pixels = event.deltaMode === 1 ? event.deltaY * 16 : event.deltaMode === 2 ? event.deltaY * 400 : event.deltaY;
        scriptClock.time(() => this.camera.zoomAt(at.x, at.y, Math.exp(-pixels * ZOOM_PER_WHEEL_PIXEL)));
        this.fitted = false;
        this.pointer = at;
        this.invalidate();
        this.emitHover();
      },
      { passive: false },
    );
    window.addEventListener("keydown", (event) => {
      if (controlTakesKey(event.target, event.key)) return;
      if (event.code === "Space") {
        this.spaceHeld = true;
        canvas.classList.add("grab");
        event.preventDefault();
      } else if ((event.key === "f" || event.key === "F") && !event.ctrlKey && !event.metaKey && !event.altKey) {
        this.fit();
      }
    });
    window.addEventListener("keyup", (event) => {
      if (event.code === "Space") {
        this.spaceHeld = false;
        canvas.classList.remove("grab");
      }
    });
    window.addEventListener("blur", () => {
      this.spaceHeld = false;
      canvas.classList.remove("grab");
    });
  }

  private draw(): void {
    const { ctx, camera, dpr } = this;
    this.drawnDocument = this.doc;
    const mode = this.decorations()?.mode;
    if (!this.dragging && this.levelLayerReady(mode)) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(this.level, 0, 0);
    } else this.drawLevel(ctx, null, mode);
    const paths = this.paths;
    if (!paths || !this.doc) return;
    const hovered = this.hovered >= 0 ? paths.sectorPath(this.hovered) : undefined;
    if (hovered) {
      ctx.setTransform(...camera.worldTransform(dpr));
      ctx.fillStyle = COLORS.hoverFill;
      ctx.fill(hovered, "evenodd");
      ctx.strokeStyle = COLORS.hoverOutline;
      ctx.lineWidth = 2 / camera.scale;
      ctx.stroke(hovered);
    }
    const decorations = this.decorations();
    if (decorations) this.drawDecorations(decorations);
  }

  private drawOverlay(): void {
    const ctx = this.overlayCtx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.overlay.width, this.overlay.height);
    if (!this.paths || !this.doc) return;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    this.drawLayer(ctx);
  }

  /**
   * Whether the level layer can be copied for this frame, brought up to date
   * where edits changed it. After a change of camera, size, grid or mode the
   * frame draws the level itself (the canvas rasterises it after the script,
   * as it always did) and the layer is drawn again when the page is idle:
   * while the view pans or zooms no frame pays for both.
   */
  private levelLayerReady(mode: string | undefined): boolean {
    const { camera, level } = this;
    const key = this.layerKey(mode);
    if (key !== this.levelKey) {
      this.levelKey = key;
      this.levelDirty = "all";
    }
    const dirty = this.levelDirty;
    if (dirty === "all") {
      this.scheduleLevelLayer();
      return false;
    }
    this.levelDirty = [];
    if (dirty.length === 0) return true;
    // The boxes in device pixels, padded for stroke widths and thing marks (at most 11 CSS px from their point).
    const pad = 12 * this.dpr;
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const box of dirty) {
      if (!(box.minX <= box.maxX && box.minY <= box.maxY)) continue; // a sector without vertices
      const a = camera.worldToView(box.minX, box.maxY),
        b = camera.worldToView(box.maxX, box.minY);
      minX = Math.min(minX, a.x * this.dpr);
      minY = Math.min(minY, a.y * this.dpr);
      maxX = Math.max(maxX, b.x * this.dpr);
      maxY = Math.max(maxY, b.y * this.dpr);
    }
    const x0 = Math.max(0, Math.floor(minX - pad)),
      y0 = Math.max(0, Math.floor(minY - pad));
    const x1 = Math.min(level.width, Math.ceil(maxX + pad)),
      y1 = Math.min(level.height, Math.ceil(maxY + pad));
    if (x1 > x0 && y1 > y0) this.drawLevel(this.levelCtx, { x: x0, y: y0, width: x1 - x0, height: y1 - y0 }, mode);
    return true;
  }

  /** What the level layer depends on besides the document: the canvas size, the camera, the grid, the mode and whether units are live. */
  private layerKey(mode: string | undefined): string {
    return [this.canvas.width, this.canvas.height, ...this.camera.worldTransform(this.dpr), this.gridStep(), mode, this.unitsLive()].join(" ");
  }

  /** Draws the whole level layer for the current key when the page is next idle, rasterised there (not in a frame). */
  private scheduleLevelLayer(): void {
    if (this.levelIdle !== undefined) return;
    const run = () => {
      this.levelIdle = undefined;
      const mode = this.decorations()?.mode;
      if (this.layerKey(mode) !== this.levelKey) return; // the view moved on; the next frame schedules it again
      const { level } = this;
      if (level.width !== this.canvas.width || level.height !== this.canvas.height) {
        level.width = this.canvas.width;
        level.height = this.canvas.height;
      }
      this.levelDirty = [];
      this.drawLevel(this.levelCtx, null, mode);
      // Reading one pixel of it into a 1 x 1 canvas makes the browser rasterise it now.
      this.rasterProbe.drawImage(level, 0, 0, 1, 1);
    };
    this.levelIdle = window.requestIdleCallback ? window.requestIdleCallback(run, { timeout: 500 }) : window.setTimeout(run, 50);
  }

  /** Draws the level into its layer: all of it, or only inside `clip` (device pixels), exactly as a full draw would there. */
  private drawLevel(ctx: CanvasRenderingContext2D, clip: { x: number; y: number; width: number; height: number } | null, mode: string | undefined): void {
    const { camera, dpr } = this;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (clip) {
      ctx.beginPath();
      ctx.rect(clip.x, clip.y, clip.width, clip.height);
      ctx.clip();
    }
    ctx.fillStyle = COLORS.background;
    if (clip) ctx.fillRect(clip.x, clip.y, clip.width, clip.height);
    else ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    this.drawGrid(ctx);
    const paths = this.paths;
    if (paths && this.doc) {
      // What the drawing covers, in world units: the view, or the clip.
      const area = clip
        ? { x0: clip.x / dpr, y0: clip.y / dpr, x1: (clip.x + clip.width) / dpr, y1: (clip.y + clip.height) / dpr }
        : { x0: 0, y0: 0, x1: camera.width, y1: camera.height };
      const topLeft = camera.viewToWorld(area.x0, area.y0),
        bottomRight = camera.viewToWorld(area.x1, area.y1);
      const tiles = paths.tiles.filter((t) => t.box.maxX >= topLeft.x && t.box.minX <= bottomRight.x && t.box.maxY >= bottomRight.y && t.box.minY <= topLeft.y);
      ctx.setTransform(...camera.worldTransform(dpr));
      const pixel = 1 / camera.scale;
      for (let bucket = 0; bucket < LIGHT_BUCKETS; bucket++) {
        let styled = false;
        for (const tile of tiles) {
          const fill = tile.fills.get(bucket);
          if (!fill) continue;
          if (!styled) {
            ctx.fillStyle = BUCKET_FILLS[bucket];
            styled = true;
          }
          ctx.fill(fill, "evenodd");
        }
      }
      ctx.strokeStyle = COLORS.portal;
      ctx.lineWidth = pixel;
      for (const tile of tiles) ctx.stroke(tile.portals);
      ctx.strokeStyle = COLORS.wall;
      ctx.lineWidth = 1.5 * pixel;
      for (const tile of tiles) ctx.stroke(tile.walls);
      this.drawThings(ctx);
      if (mode === "vertices") this.drawHandles(ctx);
    }
    ctx.restore();
  }

  /** Selection, vertex handles and the tool's preview, in view pixels. */
  private drawDecorations(decorations: PlanDecorations): void {
    const doc = this.doc;
    const paths = this.paths;
    if (!doc || !paths) return;
    const { ctx, camera, dpr } = this;
    const { selection, overlay, mode } = decorations;
    const selectColor = decorations.invalid ? COLORS.selectInvalid : COLORS.select;
    ctx.setTransform(...camera.worldTransform(dpr));
    const pixel = 1 / camera.scale;
    for (const s of selection.sectors) {
      const path = paths.sectorPath(s);
      if (!path) continue;
      ctx.fillStyle = decorations.invalid ? COLORS.selectInvalidFill : COLORS.selectFill;
      ctx.fill(path, "evenodd");
      ctx.strokeStyle = selectColor;
      ctx.lineWidth = 2 * pixel;
      ctx.stroke(path);
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const view = (p: Point) => camera.worldToView(p.x, p.y);
    if (selection.edges.length) {
      ctx.beginPath();
      for (const [a, b] of selection.edges) {
        const p = doc.vertices[a],
          q = doc.vertices[b];
        if (!p || !q) continue;
        const vp = view(p),
          vq = view(q);
        ctx.moveTo(vp.x, vp.y);
        ctx.lineTo(vq.x, vq.y);
      }
      ctx.strokeStyle = selectColor;
      ctx.lineWidth = 3;
      ctx.stroke();
    }
    if (selection.vertices.length) {
      ctx.beginPath();
      for (const i of selection.vertices) {
        const v = doc.vertices[i];
        if (!v) continue;
        const p = view(v);
        ctx.rect(p.x - 4, p.y - 4, 8, 8);
      }
      ctx.fillStyle = selectColor;
      ctx.fill();
    }
    if (selection.things.length) {
      ctx.beginPath();
      for (const i of selection.things) {
        const t = doc.things[i];
        if (!t) continue;
        const p = view(t);
        ctx.moveTo(p.x + 9, p.y);
        ctx.arc(p.x, p.y, 9, 0, Math.PI * 2);
      }
      ctx.strokeStyle = selectColor;
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    const points = overlay.points ?? [];
    if (points.length) {
      ctx.beginPath();
      const first = view(points[0]);
      ctx.moveTo(first.x, first.y);
      for (const point of points.slice(1)) ctx.lineTo(view(point).x, view(point).y);
      if (overlay.cursor) ctx.lineTo(view(overlay.cursor).x, view(overlay.cursor).y);
      ctx.strokeStyle = COLORS.draw;
      ctx.lineWidth = 1.5;
      ctx.stroke();
      ctx.beginPath();
      for (const point of points) {
        const p = view(point);
        ctx.rect(p.x - 3, p.y - 3, 6, 6);
      }
      ctx.fillStyle = COLORS.draw;
      ctx.fill();
    }
    if (overlay.outline?.length) {
      // A rectangle or circle being dragged: the sector it would make.
      ctx.beginPath();
      overlay.outline.forEach((point, k) => (k === 0 ? ctx.moveTo(view(point).x, view(point).y) : ctx.lineTo(view(point).x, view(point).y)));
      ctx.closePath();
      ctx.fillStyle = COLORS.drawFill;
      ctx.fill();
      ctx.strokeStyle = COLORS.draw;
      ctx.lineWidth = 1.5;
      ctx.stroke();
    }
    if (overlay.labels?.length) {
      ctx.font = "12px ui-monospace, monospace";
      ctx.textBaseline = "bottom";
      for (const label of overlay.labels) {
        const p = view(label.at);
        const width = ctx.measureText(label.text).width;
        ctx.fillStyle = COLORS.labelBackground;
        ctx.fillRect(p.x + 8, p.y - 22, width + 8, 17);
        ctx.fillStyle = COLORS.draw;
        ctx.fillText(label.text, p.x + 12, p.y - 7);
      }
    }
    if (overlay.cursor && mode === "draw") {
      const p = view(overlay.cursor);
      ctx.beginPath();
      ctx.moveTo(p.x - 6, p.y);
      ctx.lineTo(p.x + 6, p.y);
      ctx.moveTo(p.x, p.y - 6);
      ctx.lineTo(p.x, p.y + 6);
      ctx.strokeStyle = COLORS.draw;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    if (overlay.box) {
      const a = view(overlay.box.from),
        b = view(overlay.box.to);
      ctx.strokeStyle = COLORS.box;
      ctx.lineWidth = 1;
      ctx.setLineDash([4, 3]);
      ctx.strokeRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(a.x - b.x), Math.abs(a.y - b.y));
      ctx.setLineDash([]);
    }
  }

  /** The vertex handles of vertex mode (part of the level layer: they move only with the vertices). */
  private drawHandles(ctx: CanvasRenderingContext2D): void {
    const { camera, dpr } = this;
    const doc = this.doc;
    if (!doc || doc.vertices.length >= 50000) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.beginPath();
    // Cull in world units first: only the handles on screen are transformed.
    const margin = 4 / camera.scale;
    const topLeft = camera.viewToWorld(0, 0),
      bottomRight = camera.viewToWorld(camera.width, camera.height);
    const minX = Math.min(topLeft.x, bottomRight.x) - margin,
      maxX = Math.max(topLeft.x, bottomRight.x) + margin;
    const minY = Math.min(topLeft.y, bottomRight.y) - margin,
      maxY = Math.max(topLeft.y, bottomRight.y) + margin;
    for (const v of doc.vertices) {
      if (v.x < minX || v.x > maxX || v.y < minY || v.y > maxY) continue;
      const p = camera.worldToView(v.x, v.y);
      ctx.rect(p.x - 2.5, p.y - 2.5, 5, 5);
    }
    ctx.fillStyle = COLORS.handle;
    ctx.fill();
  }

  /** Grid spacing on screen: the smallest power of two at least 12 px apart, or the editor's snapping grid when it is at least 6 px wide (what snaps is what shows). */
  private gridStep(): number {
    const { camera } = this;
    let step = 1;
    while (step * camera.scale < 12) step *= 2;
    while (step > 1 && (step / 2) * camera.scale >= 12) step /= 2;
    const grid = this.decorations()?.grid;
    return grid && grid * camera.scale >= 6 ? grid : step;
  }

  private drawGrid(ctx: CanvasRenderingContext2D): void {
    const { camera, dpr } = this;
    // Every 8th line is major.
    const step = this.gridStep();
    const topLeft = camera.viewToWorld(0, 0);
    const bottomRight = camera.viewToWorld(camera.width, camera.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.lineWidth = 1;
    const lines = (major: boolean) => {
      ctx.beginPath();
      for (let x = Math.ceil(topLeft.x / step) * step; x <= bottomRight.x; x += step) {
        if ((Math.round(x / step) % 8 === 0) !== major) continue;
        const sx = Math.round(camera.worldToView(x, 0).x) + 0.5;
        ctx.moveTo(sx, 0);
        ctx.lineTo(sx, camera.height);
      }
      for (let y = Math.ceil(bottomRight.y / step) * step; y <= topLeft.y; y += step) {
        if ((Math.round(y / step) % 8 === 0) !== major) continue;
        const sy = Math.round(camera.worldToView(0, y).y) + 0.5;
        ctx.moveTo(0, sy);
        ctx.lineTo(camera.width, sy);
      }
      ctx.strokeStyle = major ? COLORS.gridMajor : COLORS.gridMinor;
      ctx.stroke();
    };
    lines(false);
    lines(true);
    const origin = camera.worldToView(0, 0);
    ctx.beginPath();
    ctx.moveTo(Math.round(origin.x) + 0.5, 0);
    ctx.lineTo(Math.round(origin.x) + 0.5, camera.height);
    ctx.moveTo(0, Math.round(origin.y) + 0.5);
    ctx.lineTo(camera.width, Math.round(origin.y) + 0.5);
    ctx.strokeStyle = COLORS.axis;
    ctx.stroke();
  }

  private drawThings(ctx: CanvasRenderingContext2D): void {
    const doc = this.doc;
    if (!doc || doc.things.length === 0) return;
    const { camera, dpr } = this;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const radius = Math.max(2, Math.min(6, 16 * camera.scale));
    // One path per kind (player starts, monsters, items, decorations, Wrightwood's own), each in its legend colour.
    const paths = new Map<ThingKind, Path2D>();
    const visible: { thing: Thing; x: number; y: number; kind: ThingKind }[] = [];
    const skipUnits = this.unitsLive();
    for (const thing of doc.things) {
      if (skipUnits && thing.type === "unit") continue;
      const p = camera.worldToView(thing.x, thing.y);
      if (p.x < -10 || p.y < -10 || p.x > camera.width + 10 || p.y > camera.height + 10) continue;
      visible.push({ thing, x: p.x, y: p.y, kind: thingKind(thing.type) });
    }
    // Far out or in a crowd, things are filled squares: stroking thousands of small circles is slow to rasterise
    // (10,000 took hundreds of milliseconds a frame on a software canvas), and at this size they look the same.
    const dots = radius < 3 || visible.length > MAX_OUTLINED_THINGS;
    for (const { thing, x, y, kind } of visible) {
      let path = paths.get(kind);
      if (!path) paths.set(kind, (path = new Path2D()));
      if (dots) {
        path.rect(x - radius, y - radius, 2 * radius, 2 * radius);
        continue;
      }
      path.moveTo(x + radius, y);
      path.arc(x, y, radius, 0, Math.PI * 2);
      const angle = (thing.angle * Math.PI) / 180;
      path.moveTo(x, y);
      path.lineTo(x + Math.cos(angle) * radius * 1.8, y - Math.sin(angle) * radius * 1.8);
    }
    ctx.lineWidth = 1.5;
    for (const kind of Object.keys(THING_KIND_COLORS) as ThingKind[]) {
      const path = paths.get(kind);
      if (!path) continue;
      if (dots) {
        ctx.fillStyle = THING_KIND_COLORS[kind];
        ctx.fill(path);
      } else {
        ctx.strokeStyle = THING_KIND_COLORS[kind];
        ctx.stroke(path);
      }
    }
  }
}

/** The world boxes of what an edit changed on the level layer: sectors whose loops, vertices or light bucket changed, and things that moved, came or went. */
function changedBoxes(before: LevelDocument, after: LevelDocument, change: ChangeSummary): Box[] {
  const boxes: Box[] = [];
  for (const s of change.sectors) {
    const a = before.sectors[s],
      b = after.sectors[s];
    if (a === b) continue;
    if (!a || !b) {
      if (a) boxes.push(sectorBox(before, s));
      if (b) boxes.push(sectorBox(after, s));
      continue;
    }
    if (lightBucket(a.light) === lightBucket(b.light) && a.polygons === b.polygons && sameLoopVertices(before, after, s)) continue;
    boxes.push(sectorBox(before, s), sectorBox(after, s));
  }
  if (before.things !== after.things) {
    const n = Math.max(before.things.length, after.things.length);
    for (let i = 0; i < n; i++) {
      const a = before.things[i],
        b = after.things[i];
      if (a === b) continue;
      for (const t of [a, b]) if (t) boxes.push({ minX: t.x, minY: t.y, maxX: t.x, maxY: t.y });
    }
  }
  return boxes;
}

/** Whether every vertex of sector s's loops is the same object in both documents (the sector did not move). */
function sameLoopVertices(before: LevelDocument, after: LevelDocument, s: number): boolean {
  for (const polygon of after.sectors[s].polygons)
    for (const loop of [polygon.outer, ...polygon.holes]) for (const v of loop) if (before.vertices[v] !== after.vertices[v]) return false;
  return true;
}

function sectorBox(doc: LevelDocument, s: number): Box {
  const box = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const polygon of doc.sectors[s].polygons) {
    for (const v of polygon.outer) {
      const p = doc.vertices[v];
      if (!p) continue;
      box.minX = Math.min(box.minX, p.x);
      box.minY = Math.min(box.minY, p.y);
      box.maxX = Math.max(box.maxX, p.x);
      box.maxY = Math.max(box.maxY, p.y);
    }
  }
  return box;
}
