// The units panel and the live preview in the plan view: start/stop the
// preview in the engine worker, play, pause, step, speed, reset and scrub; debug overlay
// toggles; the inspector; thing placement (Insert / double-click in things
// mode) and order drawing stored in the document (routes, patrols, stop, hold),
// both by the headless tool in editor/tools/unitOrders.ts; and preview-only
// orders by right-click (RTS style). It reads the document
// and the editor's selection and the engine's frames; the one selection is the
// editor's (units are things), so the properties panel and the preview agree.

import { thingCommands, PLACEABLE_THINGS, wholeGroupOf, type PlaceableThing, type UnitFieldKey } from "../editor/thingOps";
import { ROUTE_LABELS, UnitOrderTool, type Command, type EditMode, type RouteKind, type Selection } from "../editor";
import { UNIT_DEFAULTS, type Formation, type FormationShape, type LevelDocument, type UnitOrder } from "../level/types";
import type { EngineClient } from "../engine/client";
import { PREVIEW_SPEEDS, STATE_STRIDE, StateField, TICK_RATE, UNIT_GONE, type LiveEditReport, type PreviewFrame } from "../engine/frames";
import { requestFrame } from "../views/frameLoop";
import { characterPoses } from "../views/plan/characterPose";
import { scriptClock } from "../views/perf";
import type { Camera, Point } from "../views/plan/camera";
import { afterNextPaint, el, replaceKeepingTyping } from "./dom";
import { controlTakesKey } from "../views/plan/keyTarget";
import { describeOrder, inspectionRows, STATE_NAMES } from "./unitInspect";
import {
  drawDocumentOrders,
  drawPreview,
  drawPreviewBadge,
  drawSelectionBox,
  interpolated,
  OVERLAY_LABELS,
  type OverlayToggles,
} from "../views/plan/unitLayer";

export interface UnitPreviewHost {
  document(): LevelDocument | null;
  selection(): Selection;
  /** Selects these things (switching to things mode). */
  selectThings(things: number[]): void;
  mode(): EditMode;
  /** Whether the mode's tool would take a press here (a handle to drag, a shape being drawn). */
  editorGrabs(world: Point): boolean;
  /** Gives the mode's tool a click (press and release) at this point. */
  editorClick(world: Point, shift: boolean): void;
  run(command: Command): boolean;
  editable(): boolean;
  /** The point snapped to the editor's grid. */
  snap(point: Point): Point;
  pointerWorld(): Point | null;
  camera(): Camera;
  /** Draws the plan view again. */
  invalidate(): void;
  /** Draws only the plan view's units layer again (the preview's units moved). */
  invalidateLayer(): void;
  setStatus(message: string): void;
  showError(message: string): void;
}

const FORMATION_SHAPES: readonly FormationShape[] = ["line", "box", "wedge"];
const UNIT_FIELDS: [UnitFieldKey, string][] = [
  ["maxSpeed", "Max speed"],
  ["hardRadius", "Hard radius"],
  ["softRadius", "Soft radius"],
  ["turnRadius", "Turn radius"],
  ["arriveDistance", "Arrive distance"],
  ["priority", "Priority"],
];

/**
 * What a blank unit field means. An arrive distance of 0 (the default) is
 * half the hard radius (docs/units.md): shown as that distance, not as 0.
 */
function defaultText(doc: LevelDocument, units: readonly number[], key: UnitFieldKey): string {
  if (key !== "arriveDistance") return `default ${UNIT_DEFAULTS[key]}`;
  const halves = new Set(units.map((t) => (doc.things[t].unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius) / 2));
  return halves.size === 1 ? `default ${[...halves][0]} (half the hard radius)` : "default: half the hard radius";
}

export class UnitPreview {
  private active = false;
  private frame: PreviewFrame | null = null;
  /** The last snapshot the engine sent (bytes and tick): after a crash the preview resumes from it. */
  private lastSnapshot: { bytes: Uint8Array; tick: number } | null = null;
  /** The things and groups last sent to the engine (the store replaces an array it changes). */
  private sentUnits: Pick<LevelDocument, "things" | "groups" | "moves"> | null = null;
  private frameAt = 0;
  private pendingDocument: LevelDocument | null = null;
  private sendScheduled = false;
  private lastEdit: LiveEditReport | null = null;
  private errors: string[] = [];
  private inspected = -1;
  private overlays: OverlayToggles = { paths: false, predictions: false, radii: false, collisions: false, slots: false };
  /** The formation the Group button makes (kept between selections). */
  private groupShape: FormationShape | "loose" = "box";
  private groupSpacing = 48;
  /** Degrees; undefined: the default facing (0, along +x). */
  private groupFacing: number | undefined = undefined;
  /** The selected units the panel was last built for (see selectionChanged). */
  private renderedUnits = "";
  /** Placing things and drawing the orders stored in the document. */
  private readonly orders = new UnitOrderTool({
    document: () => this.host.document(),
    run: (command) => this.host.run(command),
    notify: (message) => this.host.setStatus(message),
    changed: (what) => {
      if (what === "points") this.renderDraftHint();
      else this.render();
      this.host.invalidate();
    },
  });
  /** The preview's selection box being dragged (world points). */
  private box: { from: Point; to: Point; shift: boolean } | null = null;
  private animating = false;
  /** The panel's per-frame elements (while the preview runs). */
  private live: { tick: HTMLElement; timeline: HTMLInputElement; play: HTMLButtonElement; inspect: HTMLElement } | null = null;

  constructor(
    private readonly root: HTMLElement,
    private readonly client: EngineClient,
    private readonly host: UnitPreviewHost,
  ) {
    client.onFrame = (frame) => scriptClock.time(() => this.received(frame));
    client.onPreviewFailed = (message) => {
      this.host.showError(`The preview stopped: ${message}. Your level is unchanged; press Reset or start the preview again.`);
      this.errors.push(message);
      this.render();
    };
    window.addEventListener("keydown", (event) => this.keyDown(event), { capture: true });
    this.render();
  }

  get running(): boolean {
    return this.active;
  }

  // ---- page events ----

  /** Every document change: a new level restarts the preview, an edit is applied live (one per frame). */
  documentChanged(doc: LevelDocument, reason: string): void {
    // Drag previews update the simulation but not the panel (it catches up when the drag ends).
    // The panel is rebuilt after the frame that shows the edit: the edit is seen first.
    if (!reason.startsWith("Preview ") && !this.renderPending) {
      this.renderPending = true;
      afterNextPaint(() => {
        this.renderPending = false;
        this.render();
      });
    }
    if (!this.active) return;
    if (reason === "Load") {
      void this.start();
      return;
    }
    this.pendingDocument = doc;
    if (!this.sendScheduled) {
      this.sendScheduled = true;
      requestAnimationFrame(() => this.sendDocument());
    }
  }

  selectionChanged(): void {
    if (this.active) this.syncOptions();
    // Outside the preview the panel shows the selection only through its selected units:
    // a vertex or sector selection (say the start of a drag) does not rebuild it.
    else if (this.selectedUnitThings().join(",") === this.renderedUnits) return;
    this.render();
  }

  /** Left button down in the plan view; true when the preview used it (the editor then does not see it). */
  primaryDown(world: Point, shift: boolean): boolean {
    if (this.orders.draft) {
      this.orders.addPoint(this.host.snap(world));
      return true;
    }
    if (!this.active || !this.frame) return false;
    const hit = this.unitAt(world);
    if (hit < 0) {
      // In any mode, a press off the units starts an RTS box around them where they are now,
      // unless the mode's tool would take it (a thing marker, vertex or edge, a selected sector
      // to drag, an outline being drawn). A press that does not drag goes to the tool as a click.
      if (this.host.editorGrabs(world)) return false;
      this.box = { from: world, to: world, shift };
      return true;
    }
    const thing = this.frame.things[hit];
    if (thing < 0) {
      this.host.setStatus(`Unit ${hit} was spawned by a script: it is not in the level, so it cannot be selected or ordered.`);
      return true;
    }
    const current = this.host.mode() === "things" ? this.host.selection().things : [];
    const things = shift ? (current.includes(thing) ? current.filter((t) => t !== thing) : [...current, thing]) : [thing];
    this.inspected = hit;
    this.host.selectThings(things);
    this.host.setStatus(`Unit ${hit} (thing ${thing}) selected: right-click to order it in the preview.`);
    return true;
  }

  /** Moves and the release of a press primaryDown claimed (the selection box). */
  claimedPointer(kind: "move" | "up", world: Point): void {
    const box = this.box;
    if (!box) return;
    box.to = world;
    if (kind === "move") return;
    this.box = null;
    const frame = this.frame;
    if (!frame) return;
    const camera = this.host.camera();
    const tiny = Math.hypot(box.to.x - box.from.x, box.to.y - box.from.y) * camera.scale < 3;
    const current = this.host.mode() === "things" ? this.host.selection().things : [];
    if (tiny) {
      // Not a box: the mode's own click (selects a sector, starts an outline; on empty ground
      // it deselects, shift keeps the selection).
      this.host.editorClick(box.from, box.shift);
      return;
    }
    const minX = Math.min(box.from.x, box.to.x),
      maxX = Math.max(box.from.x, box.to.x);
    const minY = Math.min(box.from.y, box.to.y),
      maxY = Math.max(box.from.y, box.to.y);
    const alpha = this.alpha();
    const inside: number[] = [];
    for (let i = 0; i < frame.things.length; i++) {
      const p = interpolated(frame, i, alpha);
      if (frame.things[i] >= 0 && p.x >= minX && p.x <= maxX && p.y >= minY && p.y <= maxY) inside.push(frame.things[i]);
    }
    const things = box.shift ? [...new Set([...current, ...inside])] : inside;
    this.host.selectThings(things);
    this.host.setStatus(`${inside.length} unit${inside.length === 1 ? "" : "s"} selected in the preview: right-click to order them.`);
  }

  /** A right-button click (not a pan drag); true when used. */
  secondaryClick(world: Point, shift: boolean): boolean {
    if (this.orders.draft) return (this.orders.finish(), true);
    if (!this.active || !this.frame) return false;
    const units = this.selectedUnits();
    if (units.length === 0) {
      this.host.setStatus("Select units first (click them in the preview), then right-click where they should go.");
      return true;
    }
    const to = { x: Math.round(world.x), y: Math.round(world.y) };
    void this.client.request("previewOrder", { units, order: { kind: "move", to }, append: shift }).then(({ errors }) => {
      if (errors.length) this.host.showError(`The preview refused the order: ${errors.join("; ")}.`);
    });
    this.host.setStatus(
      `Preview order: ${units.length} unit${units.length === 1 ? "" : "s"} ${shift ? "add a waypoint at" : "move to"} (${to.x}, ${to.y}). Preview orders go to the simulation only; the level is not changed.`,
    );
    return true;
  }

  /** Double-click: finishes a route being drawn, else in things mode places a thing on empty ground. */
  doubleClick(world: Point): boolean {
    if (this.orders.draft) {
      // The double-click's two presses each added the same point.
      this.orders.finish(true);
      return true;
    }
    if (this.host.mode() !== "things" || !this.host.editable()) return false;
    if (this.docThingAt(world) >= 0) return false;
    this.place(world);
    return true;
  }

  /** Draws the units layer over the level (view pixels: the context is at setTransform(dpr)). */
  draw(ctx: CanvasRenderingContext2D): void {
    const doc = this.host.document();
    if (!doc) return;
    const camera = this.host.camera();
    const selectedThings = new Set(this.host.mode() === "things" ? this.host.selection().things : []);
    const drawing = this.orders.draft;
    const draft = drawing
      ? {
          from: drawing.units.map((t) => doc.things[t]).filter(Boolean),
          points: drawing.points,
          cursor: this.host.pointerWorld() ? this.host.snap(this.host.pointerWorld()!) : null,
          closed: drawing.kind === "loop",
        }
      : null;
    drawDocumentOrders(ctx, camera, doc, selectedThings, draft);
    if (this.active && this.frame) {
      const selected = new Set(this.selectedUnits());
      drawPreview(ctx, camera, doc, this.frame, this.alpha(), selected, this.overlays);
    }
    if (this.box) drawSelectionBox(ctx, camera, this.box.from, this.box.to);
    if (this.active && this.frame) drawPreviewBadge(ctx, this.frame);
  }

  /** For the test API: the preview's tick and unit states, or null when it is not running. */
  snapshot() {
    const frame = this.frame;
    if (!this.active || !frame) return null;
    const units = [];
    for (let i = 0; i < frame.things.length; i++) {
      const s = frame.states.subarray(i * STATE_STRIDE, (i + 1) * STATE_STRIDE);
      units.push({
        thing: frame.things[i],
        x: s[StateField.X],
        y: s[StateField.Y],
        speed: s[StateField.Speed],
        heading: s[StateField.Heading],
        state: s[StateField.State] === UNIT_GONE ? "gone" : (STATE_NAMES[s[StateField.State]] ?? String(s[StateField.State])),
        sector: s[StateField.Sector],
        pathCorners: frame.overlays ? frame.overlays.pathStart[i + 1] - frame.overlays.pathStart[i] : null,
      });
    }
    const unitOfHandle = new Map<number, number>();
    for (let i = 0; i < frame.things.length; i++) unitOfHandle.set(frame.states[i * STATE_STRIDE + StateField.Handle], i);
    const characters = characterPoses(frame.characters).map((pose) => ({ ...pose, unit: unitOfHandle.get(pose.unit) ?? -1 }));
    return {
      tick: frame.tick,
      oldest: frame.oldest,
      latest: frame.latest,
      playing: frame.playing,
      speed: frame.speed,
      units,
      characters,
      inspected: frame.inspection ? inspectionRows(frame.inspection) : null,
      lastEdit: this.lastEdit,
      errors: this.errors.slice(),
    };
  }

  // ---- preview control ----

  async start(): Promise<void> {
    const doc = this.host.document();
    if (!doc) return this.host.setStatus("Open a level first.");
    this.active = true;
    this.frame = null;
    this.lastSnapshot = null;
    this.sentUnits = doc;
    this.errors = [];
    this.lastEdit = null;
    this.inspected = -1;
    this.render();
    try {
      const { units } = await this.client.request("previewStart", { document: doc });
      this.syncOptions();
      this.host.setStatus(`Preview ready: ${units} unit${units === 1 ? "" : "s"}, paused at tick 0. Press Play (K).`);
    } catch (error) {
      this.active = false;
      this.host.showError(`The preview could not start: ${(error as Error).message}. Fix the units (see the issues panel) and try again.`);
    }
    this.render();
  }

  /**
   * The engine crashed and restarted empty (its level is being reloaded): the
   * preview starts again, resumed from the last snapshot when there is one, paused.
   */
  engineRestarted(): void {
    const doc = this.host.document();
    if (!this.active || !doc) return;
    const snapshot = this.lastSnapshot;
    this.frame = null;
    this.sentUnits = doc;
    this.client.request("previewStart", { document: doc, snapshot: snapshot?.bytes.slice() }).then(
      ({ restoredTick }) => {
        this.syncOptions();
        this.host.setStatus(
          restoredTick === null
            ? "The core crashed and was restarted; the preview started again at tick 0."
            : `The core crashed and was restarted; the preview resumed at tick ${restoredTick}, paused.`,
        );
      },
      (error: Error) => {
        this.active = false;
        this.host.showError(`The preview could not start again after the crash: ${error.message}.`);
        this.render();
      },
    );
  }

  stop(): void {
    if (!this.active) return;
    void this.client.request("previewStop", {});
    this.active = false;
    this.frame = null;
    this.host.setStatus("Preview stopped; the level is as you left it.");
    this.render();
    this.host.invalidate();
  }

  private control(playing: boolean): void {
    void this.client.request("previewControl", { playing });
    this.host.setStatus(playing ? `Playing at ${this.frame?.speed ?? 1}×. K pauses, "." steps, Home resets.` : "Paused. Drag the timeline to scrub back.");
  }

  private received(frame: PreviewFrame): void {
    if (!this.active) return;
    if (frame.snapshot) this.lastSnapshot = { bytes: frame.snapshot, tick: frame.tick };
    const wasPlaying = this.frame?.playing;
    const units = this.frame?.things.length;
    this.frame = frame;
    this.frameAt = performance.now();
    if (wasPlaying !== frame.playing || units !== frame.things.length) this.render();
    this.updateLive();
    // The first frame makes the units live: the level stops drawing the document's units under them.
    if (units === undefined) this.host.invalidate();
    else this.host.invalidateLayer();
    if (frame.playing && !this.animating) this.animate();
  }

  /** Redraw every animation frame while playing, so positions glide between ticks. */
  private animate(): void {
    this.animating = true;
    // In the page's frame pass: the plan view asked for here draws in the same frame.
    requestFrame(this, () => {
      this.animating = false;
      if (!this.active || !this.frame?.playing) return;
      this.host.invalidateLayer();
      this.animate();
    });
  }

  /** The latest frame and where between its ticks to draw now, while the preview runs (the 3D view's units). */
  liveUnits(): { frame: PreviewFrame; alpha: number } | null {
    return this.active && this.frame ? { frame: this.frame, alpha: this.alpha() } : null;
  }

  /** How far between the previous frame and this one to draw (0..1), by wall time. */
  private alpha(): number {
    const frame = this.frame;
    if (!frame || !frame.playing || frame.stepped === 0) return 1;
    const span = (frame.stepped * 1000) / (TICK_RATE * frame.speed);
    return Math.min(1, Math.max(0, (performance.now() - this.frameAt) / span));
  }

  private sendDocument(): void {
    this.sendScheduled = false;
    const doc = this.pendingDocument;
    this.pendingDocument = null;
    if (!doc || !this.active) return;
    // Geometry reaches the engine's level by the level sync; the preview needs the units, groups and moves only.
    const sent = this.sentUnits;
    if (sent && doc.things === sent.things && doc.groups === sent.groups && doc.moves === sent.moves) return;
    this.sentUnits = doc;
    this.client.request("previewUnits", { units: { things: doc.things, groups: doc.groups, moves: doc.moves } }).then(
      (report) => {
        this.lastEdit = report;
        if (report.errors.length) {
          this.errors.push(...report.errors);
          this.host.showError(`Preview: ${report.errors.join("; ")}.`);
        } else if (report.moves > 0) {
          this.host.setStatus(
            `Preview: the move library edit reached the running world at tick ${this.frame?.tick ?? 0}; units playing an edited move follow its new keys.`,
          );
        } else if (report.groups + report.regrouped > 0) {
          this.host.setStatus(
            `Preview: the group edit applied at tick ${this.frame?.tick ?? 0} (${report.groups} group change${report.groups === 1 ? "" : "s"}, ${report.regrouped} unit${report.regrouped === 1 ? "" : "s"} regrouped).`,
          );
        }
        this.syncOptions();
      },
      (error: Error) => this.host.showError(`The preview could not apply the edit: ${error.message}.`),
    );
  }

  private syncOptions(): void {
    const inspect = this.inspectTarget();
    void this.client.request("previewOptions", { overlays: Object.values(this.overlays).some(Boolean), inspect });
  }

  /** The unit the inspector follows: the last one clicked, else the first selected. */
  private inspectTarget(): number {
    const selected = this.selectedUnits();
    if (selected.includes(this.inspected)) return this.inspected;
    return selected[0] ?? -1;
  }

  /** Preview unit indices of the selected unit things. */
  private selectedUnits(): number[] {
    if (!this.frame || this.host.mode() !== "things") return [];
    const things = new Set(this.host.selection().things);
    const units: number[] = [];
    this.frame.things.forEach((thing, i) => things.has(thing) && units.push(i));
    return units;
  }

  /** The document thing drawn under a world point (within a few pixels), or -1. */
  private docThingAt(world: Point): number {
    const reach = 10 / this.host.camera().scale;
    return this.host.document()?.things.findIndex((t) => Math.hypot(t.x - world.x, t.y - world.y) <= reach) ?? -1;
  }

  private unitAt(world: Point): number {
    const frame = this.frame!;
    const doc = this.host.document();
    const alpha = this.alpha();
    let best = -1;
    let bestDistance = Infinity;
    for (let i = 0; i < frame.things.length; i++) {
      const p = interpolated(frame, i, alpha);
      const hard = doc?.things[frame.things[i]]?.unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius;
      const reach = Math.max(hard, 8 / this.host.camera().scale);
      const d = Math.hypot(p.x - world.x, p.y - world.y);
      if (d <= reach && d < bestDistance) {
        best = i;
        bestDistance = d;
      }
    }
    return best;
  }

  // ---- placing things and drawing orders (stored in the document) ----

  private place(world: Point): void {
    this.orders.place(this.host.snap(world));
  }

  private selectedUnitThings(): number[] {
    const doc = this.host.document();
    if (!doc || this.host.mode() !== "things") return [];
    return this.host.selection().things.filter((t) => doc.things[t]?.type === "unit");
  }

  private setOrder(order: UnitOrder | undefined): void {
    this.orders.setOrder(this.selectedUnitThings(), order);
  }

  // ---- keys ----

  private keyDown(event: KeyboardEvent): void {
    if (controlTakesKey(event.target, event.key)) return;
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const used = this.key(event.key);
    if (used) {
      event.preventDefault();
      event.stopImmediatePropagation();
    }
  }

  private key(key: string): boolean {
    if (this.orders.draft) return this.orders.key(key);
    if (key === "Insert" && this.host.mode() === "things" && this.host.editable()) {
      const at = this.host.pointerWorld();
      if (!at) return (this.host.setStatus("Point at the plan view, then press Insert to place a thing there."), true);
      this.place(at);
      return true;
    }
    if (!this.active || !this.frame) return false;
    if (key === "k" || key === "K") return (this.control(!this.frame.playing), true);
    if (key === ".") return (void this.client.request("previewStep", { ticks: 1 }), true);
    if (key === ",") return (void this.client.request("previewScrub", { tick: this.frame.tick - 1 }), true);
    if (key === "Home") return (void this.client.request("previewReset", {}), true);
    return false;
  }

  // ---- panel ----

  private renderPending = false;

  private render(): void {
    const active = document.activeElement;
    const focused = active instanceof HTMLElement && this.root.contains(active) ? active.dataset.unitField : undefined;
    this.build();
    if (focused) this.root.querySelector<HTMLElement>(`[data-unit-field="${focused}"]`)?.focus();
  }

  private build(): void {
    const doc = this.host.document();
    this.renderedUnits = this.selectedUnitThings().join(",");
    const section = el("section", { class: "panel-section units-panel", id: "units" }, el("h2", { text: "Units" }));
    this.live = null;
    if (!doc) {
      section.append(el("p", { class: "empty", text: "Open a level to place and preview units." }));
      this.root.replaceChildren(section);
      return;
    }
    section.append(this.previewControls(), this.placeControls(), this.orderControls(doc), this.groupControls(doc));
    const fields = this.unitFields(doc);
    if (fields) section.append(fields);
    if (this.active) section.append(el("h3", { text: "Inspect" }), this.inspectBox());
    replaceKeepingTyping(this.root, null, [section]);
    this.updateLive();
  }

  private button(label: string, title: string, action: () => void, attributes: Record<string, string | boolean> = {}): HTMLButtonElement {
    const button = el("button", { type: "button", title, ...attributes }, label);
    button.addEventListener("click", () => {
      action();
      button.blur();
    });
    return button;
  }

  private previewControls(): HTMLElement {
    const box = el("div", { class: "units-preview" });
    if (!this.active) {
      box.append(
        this.button("Start preview", "Run the level's units in the plan view (edits apply live)", () => void this.start(), {
          id: "preview-start",
          class: "primary",
        }),
      );
      return box;
    }
    const playing = this.frame?.playing ?? false;
    const play = this.button(playing ? "Pause" : "Play", "Play or pause (K)", () => this.control(!(this.frame?.playing ?? false)), { id: "preview-play" });
    const speed = el("select", { id: "preview-speed", "aria-label": "Preview speed", title: "Simulation speed" });
    for (const s of PREVIEW_SPEEDS) speed.append(el("option", { value: String(s), text: `${s}×`, selected: s === (this.frame?.speed ?? 1) }));
    speed.addEventListener("change", () => {
      void this.client.request("previewControl", { speed: Number(speed.value) });
      speed.blur();
    });
    const timeline = el("input", {
      id: "preview-timeline",
      type: "range",
      min: 0,
      max: 0,
      step: 1,
      "aria-label": "Preview timeline",
      title: "Scrub back through the last minute",
    });
    timeline.addEventListener("input", () => void this.client.request("previewScrub", { tick: Number(timeline.value) }));
    const tick = el("span", { id: "preview-tick", class: "units-tick" });
    const toggles = el("div", { class: "units-toggles", role: "group", "aria-label": "Debug overlays" });
    for (const key of Object.keys(this.overlays) as (keyof OverlayToggles)[]) {
      const toggle = this.button(
        OVERLAY_LABELS[key],
        `Show ${OVERLAY_LABELS[key].toLowerCase()}`,
        () => {
          this.overlays[key] = !this.overlays[key];
          toggle.setAttribute("aria-pressed", String(this.overlays[key]));
          this.syncOptions();
          this.host.invalidate();
        },
        { "data-overlay": key, "aria-pressed": String(this.overlays[key]) },
      );
      toggles.append(toggle);
    }
    box.append(
      el(
        "div",
        { class: "units-row units-wrap" },
        play,
        this.button("Step", "One tick (.)", () => void this.client.request("previewStep", { ticks: 1 }), { id: "preview-step" }),
        this.button("Reset", "Back to the level's start (Home)", () => void this.client.request("previewReset", {}), { id: "preview-reset" }),
        speed,
        this.button("Stop", "Leave the preview", () => this.stop(), { id: "preview-stop" }),
      ),
      el("div", { class: "units-row" }, timeline, tick),
      el(
        "div",
        { class: "units-row" },
        this.movePicker(
          "preview-play-move",
          "Preview order: the selected units play a move now (the level is not changed)",
          this.host.document(),
          false,
          (move) => this.previewPlay(move),
        ),
      ),
      toggles,
      el("p", {
        class: "units-note",
        text: "Click units to select them; right-click moves them, Shift+right-click adds a waypoint. Preview orders go to the simulation only: the level is not changed.",
      }),
    );
    this.live = { tick, timeline, play, inspect: el("div") };
    return box;
  }

  /** A "Play move" picker over the document's move library; picking one calls `pick` and resets the picker. */
  private movePicker(id: string, title: string, doc: LevelDocument | null, disabled: boolean, pick: (move: string) => void): HTMLSelectElement {
    const moves = doc?.moves ?? [];
    const picker = el("select", { id, "aria-label": "Play move", title, disabled: disabled || moves.length === 0 });
    picker.append(el("option", { value: "", text: moves.length ? "Play move…" : "Play move (no moves)", selected: true }));
    for (const move of moves) picker.append(el("option", { value: move.name, text: move.name }));
    picker.addEventListener("change", () => {
      const move = picker.value;
      picker.value = "";
      picker.blur();
      if (move) pick(move);
    });
    return picker;
  }

  /** Preview order: the selected units' characters play `move` from the next tick (logged like every preview order). */
  private previewPlay(move: string): void {
    const units = this.selectedUnits();
    if (units.length === 0) {
      this.host.setStatus("Select units first (click them in the preview), then pick the move they should play.");
      return;
    }
    void this.client.request("previewOrder", { units, order: { kind: "play", move }, append: false }).then(({ errors }) => {
      if (errors.length) this.host.showError(`The preview refused the order: ${errors.join("; ")}.`);
    });
    this.host.setStatus(
      `Preview order: ${units.length} unit${units.length === 1 ? "" : "s"} play${units.length === 1 ? "s" : ""} ${JSON.stringify(move)}. Preview orders go to the simulation only; the level is not changed.`,
    );
  }

  private placeControls(): HTMLElement {
    const type = el("select", { id: "place-type", "aria-label": "Thing to place" });
    for (const t of PLACEABLE_THINGS) type.append(el("option", { value: t, text: t, selected: t === this.orders.placeType }));
    type.addEventListener("change", () => {
      this.orders.placeType = type.value as PlaceableThing;
      type.blur();
    });
    return el(
      "div",
      { class: "units-place" },
      el("div", { class: "units-row" }, el("span", { class: "muted", text: "Place" }), type),
      el("p", { class: "units-hint", text: "Insert, or double-click empty ground, in things mode (T)." }),
    );
  }

  private orderControls(doc: LevelDocument): HTMLElement {
    const units = this.selectedUnitThings();
    const box = el(
      "div",
      { class: "units-orders" },
      el("h3", {
        text: units.length ? `Orders for ${units.length} unit${units.length === 1 ? "" : "s"} (stored in the level)` : "Orders (select units in things mode)",
      }),
    );
    const disabled = !units.length || !this.host.editable();
    const row = el("div", { class: "units-row units-wrap" });
    for (const kind of ["route", "loop", "pingpong"] as RouteKind[]) {
      row.append(
        this.button(
          ROUTE_LABELS[kind],
          `Draw a ${ROUTE_LABELS[kind].toLowerCase()} by clicking points`,
          () => void this.orders.begin(kind, this.selectedUnitThings()),
          {
            "data-order": kind,
            disabled,
            "aria-pressed": String(this.orders.draft?.kind === kind),
          },
        ),
      );
    }
    row.append(
      this.button("Stop", "Order: stop (may still step aside)", () => this.setOrder({ kind: "stop" }), { "data-order": "stop", disabled }),
      this.button("Hold", "Order: hold (never moves)", () => this.setOrder({ kind: "hold" }), { "data-order": "hold", disabled }),
      this.button("Clear", "Remove the order", () => this.setOrder(undefined), { "data-order": "clear", disabled }),
      this.movePicker("order-play", "Order: play a move of the level's library when the level starts", doc, disabled, (move) =>
        this.setOrder({ kind: "play", move }),
      ),
    );
    box.append(row);
    if (this.orders.draft) box.append(el("p", { class: "units-note", id: "route-hint" }));
    if (units.length === 1) {
      const order = doc.things[units[0]].order;
      box.append(el("p", { class: "muted", text: `Order: ${order ? describeOrder(order) : "none"}` }));
    }
    return box;
  }

  /** Grouping the selected units, and the formation of a selected whole group. */
  private groupControls(doc: LevelDocument): HTMLElement {
    const units = this.selectedUnitThings();
    const box = el("div", { class: "units-groups" }, el("h3", { text: "Group and formation" }));
    const disabled = !units.length || !this.host.editable();
    const group = wholeGroupOf(doc, units);
    const current = group === undefined ? undefined : doc.groups?.find((g) => g.id === group);
    const shape = el("select", { id: "group-shape", "aria-label": "Formation", disabled });
    for (const option of ["loose", ...FORMATION_SHAPES]) {
      shape.append(el("option", { value: option, text: option, selected: option === (current?.formation?.shape ?? this.groupShape) }));
    }
    const spacing = el("input", {
      type: "number",
      id: "group-spacing",
      "aria-label": "Formation spacing",
      min: 1,
      step: 1,
      disabled,
      value: String(current?.formation?.spacing ?? this.groupSpacing),
    });
    const shownFacing = current ? current.formation?.facing : this.groupFacing;
    const facing = el("input", {
      type: "number",
      id: "group-facing",
      "aria-label": "Formation facing",
      title: "The way the formation faces at the start, degrees counter-clockwise from +x (blank: 0)",
      placeholder: "facing 0°",
      step: 1,
      disabled,
      value: shownFacing === undefined ? "" : String(shownFacing),
    });
    const facingValue = (): number | undefined => (facing.value.trim() === "" ? undefined : Number(facing.value));
    const formation = (): Formation | undefined | string => {
      const value = Number(spacing.value);
      if (!(Number.isFinite(value) && value > 0)) return "The spacing must be a number of map units above 0.";
      const degrees = facingValue();
      if (degrees !== undefined && !Number.isFinite(degrees)) return "The facing must be a number of degrees.";
      return shape.value === "loose"
        ? undefined
        : { shape: shape.value as FormationShape, spacing: value, ...(degrees !== undefined ? { facing: degrees } : {}) };
    };
    const remember = () => {
      this.groupShape = shape.value as FormationShape | "loose";
      if (Number(spacing.value) > 0) this.groupSpacing = Number(spacing.value);
      const degrees = facingValue();
      if (degrees === undefined || Number.isFinite(degrees)) this.groupFacing = degrees;
    };
    const apply = () => {
      remember();
      if (current === undefined) return;
      const f = formation();
      if (typeof f === "string") return this.host.setStatus(f);
      this.host.run(thingCommands.setGroupFormation(current.id, f));
    };
    shape.addEventListener("change", apply);
    spacing.addEventListener("change", apply);
    facing.addEventListener("change", apply);
    const row = el("div", { class: "units-row units-wrap" }, shape, spacing, facing);
    row.append(
      this.button(
        current ? "Regroup" : "Group",
        "Make the selected units one group with this formation",
        () => {
          remember();
          const f = formation();
          if (typeof f === "string") return this.host.setStatus(f);
          if (this.host.run(thingCommands.groupUnits(units, f)))
            this.host.setStatus(
              `${units.length} unit${units.length === 1 ? "" : "s"} grouped${f ? ` in a ${f.shape}` : ""}. A one-point route now moves the group.`,
            );
        },
        { "data-group": "make", disabled },
      ),
      this.button("Ungroup", "Take the selected units out of their groups", () => this.host.run(thingCommands.ungroupUnits(units)), {
        "data-group": "ungroup",
        disabled: disabled || !units.some((t) => doc.things[t].unit?.group !== undefined),
      }),
    );
    box.append(row);
    if (current) {
      const order = current.order ? `moves to (${current.order.to.x}, ${current.order.to.y})` : "no group order (draw a one-point route)";
      box.append(
        el("p", {
          class: "muted",
          text: `Group ${JSON.stringify(current.id)}: ${current.formation ? `${current.formation.shape}, spacing ${current.formation.spacing}, facing ${current.formation.facing ?? 0}°` : "loose"}; ${order}.`,
        }),
      );
    }
    return box;
  }

  private renderDraftHint(): void {
    const hint = this.root.querySelector("#route-hint");
    const draft = this.orders.draft;
    if (hint && draft)
      hint.textContent = `${draft.points.length} point${draft.points.length === 1 ? "" : "s"}: Enter or double-click finishes, Backspace removes the last, Esc cancels.`;
  }

  private unitFields(doc: LevelDocument): HTMLElement | null {
    const units = this.selectedUnitThings();
    if (!units.length) return null;
    const form = el("div", { class: "prop-form" });
    for (const [key, label] of UNIT_FIELDS) {
      const values = units.map((t) => doc.things[t].unit?.[key]);
      const same = values.every((v) => v === values[0]) ? values[0] : undefined;
      const input = el("input", {
        type: "number",
        "data-unit-field": key,
        "aria-label": label,
        placeholder: values.length > 1 && same === undefined && !values.every((v) => v === undefined) ? "mixed" : defaultText(doc, units, key),
        disabled: !this.host.editable(),
        // As an attribute, so Escape (ui/focus.ts) can put the shown value back.
        value: same === undefined ? "" : String(same),
      });
      input.addEventListener("change", () => {
        const text = input.value.trim();
        const value = text === "" ? undefined : Number(text);
        if (value !== undefined && !Number.isFinite(value)) return this.host.setStatus(`${label} must be a number.`);
        // Refused (the status says why): the field shows the level's value again, so it never
        // shows a value the level does not have, and typing the same value later is a change.
        if (!this.host.run(thingCommands.setUnitField(units, key, value))) input.value = input.getAttribute("value") ?? "";
      });
      form.append(el("label", { class: "prop-row" }, label, input));
    }
    return el("div", {}, el("h3", { text: this.active ? "Unit parameters (apply live)" : "Unit parameters" }), form);
  }

  private inspectBox(): HTMLElement {
    const box = el("dl", { id: "preview-inspect", class: "units-inspect" });
    if (this.live) this.live.inspect = box;
    return box;
  }

  /** The per-frame parts of the panel: tick, timeline, play button, inspector. */
  /**
   * The panel's per-frame elements. Each is written only when it changed: a
   * write the page would show the same still makes the browser restyle and lay
   * the panel out again, every frame while the preview plays.
   */
  private updateLive(): void {
    const live = this.live;
    const frame = this.frame;
    if (!live || !frame) return;
    setText(live.tick, `tick ${frame.tick} · ${(frame.tick / TICK_RATE).toFixed(2)} s`);
    for (const [key, value] of [
      ["min", frame.oldest],
      ["max", frame.latest],
      ["value", frame.tick],
    ] as const) {
      if (live.timeline[key] !== String(value)) live.timeline[key] = String(value);
    }
    setText(live.play, frame.playing ? "Pause" : "Play");
    const rows = frame.inspection ? inspectionRows(frame.inspection) : null;
    const shown = JSON.stringify(rows);
    if (live.inspect.dataset.shown === shown) return;
    live.inspect.dataset.shown = shown;
    live.inspect.replaceChildren(
      ...(rows
        ? Object.entries(rows).map(([name, value]) => el("div", { class: "row" }, el("dt", { text: name }), el("dd", { text: value, "data-inspect": name })))
        : [el("p", { class: "empty", text: "Click a unit to inspect it." })]),
    );
  }
}

function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}
