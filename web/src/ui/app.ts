// The application shell: wires the engine worker, the editor, the plan and 3D
// views, the side panels, file opening (samples, JSON, WAD import), autosave,
// walk mode and crash capture together. The current level document lives in
// the editor's store and only there; views render from it, and every change is
// sent to the engine (engine/levelSync.ts) so hover, walking and the units
// preview use the edited level.

import { EngineClient } from "../engine/client";
import { LevelSync, type SharedAnswers } from "../engine/levelSync";
import { LEVEL_MIRROR_BYTES } from "../engine/levelMirror";
import { requestFrame } from "../views/frameLoop";
import type { CrashReport } from "../engine/protocol";
import { MOVED_SURFACE_STRIDE, MovedSurfaceField } from "../engine/frames";
import { summariseProblems } from "../editor/quickFixes";
import {
  chooseDoorTextures,
  commands,
  describeSelection,
  Editor,
  freshSectorName,
  History,
  pastTense,
  sectorLabel,
  snapToGrid,
  type ChangeSummary,
  type Command,
  type EditMode,
  type HistoryJSON,
} from "../editor";
import { createEmptyLevel } from "../level";
import type { LevelDocument, LevelResource, Problem } from "../level/types";
import { Autosave } from "./autosave";
import type { Point } from "../views/plan/camera";
import { confirmReplace, pickMap, showCrash } from "./dialogs";
import { RecentLevels, type RecentLevel } from "./recent";
import { showAnalysis, showFindReplace, showKeyReference } from "./toolDialogs";
import { afterNextPaint, byId, download, el, fileName, sharedMemory } from "./dom";
import { HoverQuery } from "./hoverQuery";
import { ImportSession } from "../import/importSession";
import { ExportError, type WadFormat } from "../doom/index";
import { WadExporter } from "../doom/exportClient";
import { LevelFacts } from "../level/facts";
import { Banner, ProblemList, ProgressBar } from "./notices";
import { PlanView } from "../views/plan/planView";
import type { PreparedLevel } from "../level/prepare";
import { CheckSuperseded, LevelChecker } from "./checkClient";
import type { CheckSource } from "./checkProtocol";
import { SharingUi } from "./sharing";
import { SidePanel, type CoreInfo } from "./sidePanel";
import { IssuePanel } from "./issuePanel";
import { RouteWarnings } from "./routeWarnings";
import { scriptClock } from "../views/perf";
import { compileLevelScripts } from "../script";
import { PropertiesPanel } from "./propertiesPanel";
import { stairsDialog, type StairStart } from "./builderDialogs";
import { ScriptPanel } from "./scriptPanel";
import { MovePanel } from "./movePanel";
import { installTestApi } from "./testApi";
import { UnitPreview } from "./unitPreview";
import { transformSelectionDialog } from "./transformDialog";
import { View3DPane } from "../views/3d/view3dPane";
import { WalkMode } from "./walkMode";
import { drawWalker } from "../views/plan/walkerLayer";
import { drawHandlerMarks } from "../views/plan/handlerLayer";
import { renderThingLegend } from "./thingLegend";
import { FocusReturn } from "./focus";
import { showContextMenu } from "./contextMenu";
import { controlTakesKey } from "../views/plan/keyTarget";
import { ResourceLibrary } from "../doom/resourceStore";
import { showKeptWads } from "./keptWads";
import { baseIwadFor, describeMissing, textureSource } from "../doom/resources";
import { TextureBrowser } from "./textureBrowser";
import { TextureEditing } from "./textureEditing";

interface SampleEntry {
  file: string;
  name: string;
}

const WAD_MAGIC = ["IWAD", "PWAD"];
/** Picking and geometry snapping reach this many CSS pixels from the pointer. */
const PICK_PIXELS = 8;
const MODE_NAMES: EditMode[] = ["vertices", "edges", "sectors", "things", "draw"];
/** What an editing key or control says on a read-only shared level. */
const READ_ONLY_HINT = "This shared level is read-only: Fork or Edit to change this level.";
/** Keys the editor uses (with Ctrl: z y x d a r): on a read-only level they say why nothing happens. */
const EDITOR_KEYS = new Set(["v", "l", "s", "t", "d", "g", "h", "r", "m", "j", "i", "[", "]", "Delete", "Backspace", "Insert"]);
const EDITOR_CTRL_KEYS = new Set(["z", "y", "x", "d", "a", "r"]);

/** A check that takes longer than this shows the progress bar (quicker ones would only flicker it). */
const CHECK_PROGRESS_DELAY_MS = 150;

export class App {
  private readonly client: EngineClient;
  /** Sends each edit to the engine's level (patch or whole load). */
  private readonly sync: LevelSync;
  private readonly view: PlanView;
  private readonly panel: SidePanel;
  private readonly hover: HoverQuery;
  private readonly sharing: SharingUi;
  private readonly banner = new Banner(byId("banner"));
  private readonly problems = new ProblemList(byId("problems"));
  private readonly progress = new ProgressBar(byId("progress"));
  /** Validates and packs every document from outside in a worker. */
  private readonly checker = new LevelChecker();
  private readonly sampleSelect = byId<HTMLSelectElement>("sample-select");
  private readonly statusMessage = byId("status-message");
  private readonly statusCursor = byId("status-cursor");

  private readonly editor = new Editor(createEmptyLevel("Untitled"));
  private readonly autosave = new Autosave();
  private readonly properties: PropertiesPanel;
  /** WADs kept in this browser as resources (IndexedDB), by hash. */
  private readonly resources = new ResourceLibrary();
  private readonly textureBrowser = new TextureBrowser(
    () => this.pane3d.textureLoader,
    (doc) => textureSource(doc, this.resources.stored),
  );
  private readonly textureEditing: TextureEditing;
  private readonly issues: IssuePanel;
  /** Units and formations too wide for their routes (the engine's check, after the validator's). */
  private readonly routes: RouteWarnings;
  /** The Scripts panel: the level's scripts, their diagnostics as you type, the running world's log. */
  private readonly scripts: ScriptPanel;
  private readonly moves: MovePanel;
  private readonly pane3d: View3DPane;
  private readonly walk: WalkMode;
  /** The units panel: placing units, drawing their orders, and the live preview. */
  private readonly units: UnitPreview;
  private readonly statusEditor = byId("status-editor");
  /** Whether a level has been opened (the store starts with an empty placeholder). */
  private hasLevel = false;
  private readonly wadExporter = new WadExporter();
  private facts: LevelFacts | null = null;
  /** The panels' render after an edit waits for the next paint (see changed). */
  private documentRevision = 0;
  private afterEditPending = false;
  /** A pending idle render of the issue panel (see renderIssues). */
  private issuesIdle: number | undefined;
  private readonly core: CoreInfo = { buildId: "…" };
  private loadToken = 0;
  /** The load token whose level has been drawn at least once. */
  private drawnToken = -1;
  private crashes = 0;
  /** The sector the walker was last reported in (the status line names each new one). */
  private walkSector = -1;
  private samples: SampleEntry[] = [];
  /** Levels this page replaced, kept in the browser (the Recent list). */
  private readonly recent = new RecentLevels();
  private readonly recentSelect = byId<HTMLSelectElement>("recent-select");
  /** The document as last opened or saved: anything else is a change that would be lost. */
  private savedDoc: LevelDocument | null = null;
  /** The sample file shown in the sample list ("" when the level is not a sample). */
  private openedSample = "";
  /** Gives the keyboard back to the plan after a field, slider or button is done with it. */
  private readonly focus = new FocusReturn(() => byId("plan-canvas"));

  constructor() {
    this.client = new EngineClient(() => new Worker(new URL("../engine/worker.ts", import.meta.url), { type: "module" }));
    this.client.onCrash = (report) => this.crashed(report);
    const mirror = sharedMemory(LEVEL_MIRROR_BYTES);
    const answers: SharedAnswers | undefined = mirror && { mirror, nextFrame: (look) => requestFrame(answers!, look) };
    this.sync = new LevelSync(this.client, answers);
    this.sync.onUpdated = (result) => {
      this.core.stats = result.stats;
      this.core.memoryPeak = result.memoryPeak;
      // The hovered sector stays lit until the engine answers for the edited level, unless it is gone.
      if (this.hasLevel && this.hover.sector < this.store.doc.sectors.length) this.hover.refresh();
      else this.hover.reset();
    };
    this.sync.onRefused = (message) => this.banner.show(`The core refused the edited level: ${message}. Undo the last change (Ctrl+Z).`);
    this.view = new PlanView(byId<HTMLCanvasElement>("plan-canvas"));
    this.routes = new RouteWarnings(
      (doc) => this.client.request("routeWidths", { document: doc }),
      () => {
        this.renderIssues();
        this.view.invalidate();
      },
    );
    this.panel = new SidePanel(byId("info-panel"));
    const editable = () => this.editable();
    this.properties = new PropertiesPanel(byId("properties-panel"), {
      run: (command) => this.run(command),
      editable,
      focusMap: () => this.focus.focusMap(),
      textureBrowser: this.textureBrowser,
      keptResources: () => this.resources.stored,
      makeDoor: (sectors) => void this.makeDoor(sectors),
      buildStairs: (sector, edge) => void this.buildStairs(sector, edge ?? null),
    });
    this.issues = new IssuePanel(byId("issues-panel"), {
      document: () => (this.hasLevel ? this.store.doc : null),
      zoomTo: (point) => this.view.zoomTo(point),
      fix: (fix) => this.run(fix.command),
      editable,
    });
    this.scripts = new ScriptPanel(byId("script-pane"), {
      document: () => (this.hasLevel ? this.store.doc : null),
      run: (command) => this.run(command),
      editable,
      undo: () => this.undoRedo("undo"),
      redo: () => this.undoRedo("redo"),
      focusMap: () => this.focus.focusMap(),
      setStatus: (message) => this.setStatus(message),
      showSector: (index) => this.view.setHovered(index >= 0 ? index : this.hover.sector),
      request: (type, payload) => this.client.request(type, payload),
      toggled: (open) => {
        byId("scripts-button").setAttribute("aria-pressed", String(open));
        this.view.recentreAfterResize();
        this.view.invalidate();
      },
    });
    this.store.subscribe((doc, change) => this.scripts.documentChanged(doc, change.reason));
    this.moves = new MovePanel(byId("move-pane"), {
      document: () => (this.hasLevel ? this.store.doc : null),
      run: (command) => this.run(command),
      editable,
      setStatus: (message) => this.setStatus(message),
      request: (type, payload) => this.client.request(type, payload),
      toggled: (open) => {
        byId("moves-button").setAttribute("aria-pressed", String(open));
        this.view.recentreAfterResize();
        this.view.invalidate();
      },
      begin: (label) => this.store.begin(label),
      preview: (command) => {
        const start = this.store.transactionStart;
        return start !== undefined && this.store.preview(command.apply(start)).ok;
      },
      commit: () => {
        const result = this.store.commit();
        this.setStatus(result.ok ? "Moved. Ctrl+Z undoes it." : result.message);
        return result.ok;
      },
    });
    this.store.subscribe(() => this.moves.documentChanged());
    this.client.onScriptLog = (entries) => this.scripts.appendLog(entries);
    this.client.onScriptPaused = (inspection) => this.scripts.debugPaused(inspection);
    this.pane3d = new View3DPane(byId("view3d"), byId<HTMLCanvasElement>("view3d-canvas"), byId("view3d-full"), () => this.resources.stored);
    this.textureEditing = new TextureEditing(
      {
        store: this.store,
        run: (command) => this.run(command),
        editable,
        setStatus: (message) => this.setStatus(message),
        view: () => this.pane3d.view,
        canvas: byId<HTMLCanvasElement>("view3d-canvas"),
      },
      this.textureBrowser,
    );
    this.pane3d.surfaceHooks = this.textureEditing.hooks;
    this.resources.onChange = () => {
      this.pane3d.resourcesChanged(this.hasLevel ? this.store.doc : null);
      this.renderProperties();
    };
    // A level restored before the kept WADs were listed gets their textures now.
    void this.resources.ready.then(() => this.resources.onChange());
    this.pane3d.onPick = (pick) => {
      if (!pick || !this.editable()) return;
      const edge = pick.surface.edge;
      if (edge && pick.surface.kind !== "floor" && pick.surface.kind !== "ceiling") {
        this.setMode("edges");
        this.store.setSelection({ vertices: [], sectors: [], things: [], edges: [[edge.a, edge.b]] });
      } else {
        if (this.editor.mode !== "sectors") this.setMode("sectors");
        this.store.setSelection({ vertices: [], edges: [], things: [], sectors: [pick.sector] });
      }
      this.setStatus(
        `Selected ${edge && pick.surface.kind !== "floor" && pick.surface.kind !== "ceiling" ? `the edge ${edge.a}–${edge.b}` : sectorLabel(this.store.doc, pick.sector)} in the 3D view.`,
      );
    };
    this.pane3d.onTextureProblem = (message) => this.setStatus(message);
    this.pane3d.onToggle = () => {
      byId("split-button").setAttribute("aria-pressed", String(this.pane3d.visible));
      this.view.invalidate();
    };
    this.walk = new WalkMode(
      {
        start: (x, y, yaw, mirror) => this.client.request("walkStart", { x, y, yaw, mirror }),
        input: (vx, vy, yaw) => this.client.request("walkInput", { vx, vy, yaw }),
        use: () => this.client.request("walkUse", {}),
        stop: () => void this.client.request("walkStop", {}).catch(() => {}),
        view: () => this.pane3d.view,
        ended: (reason) => this.stopWalk(reason),
      },
      byId<HTMLCanvasElement>("view3d-canvas"),
    );
    this.client.onWalkFrame = (frame) =>
      scriptClock.time(() => {
        this.walk.received(frame);
        this.walkMoved();
        // Doors and lifts of the walker's world move in the 3D view.
        this.pane3d.walkSurfaces = frame.surfaces;
        this.pane3d.walkLights = frame.lights;
        this.pane3d.showUnits(this.hasLevel ? this.store.doc : null, this.units.liveUnits());
      });
    this.autosave.onError = (error) => this.banner.show(`Autosave failed: ${error.message}. Save the level to a file (Ctrl+S) to keep your work.`);
    this.store.subscribe((doc, change) => scriptClock.time(() => this.changed(doc, change)));
    this.store.subscribeSelection(() => {
      this.renderProperties();
      this.view.invalidate();
      const selection = this.store.selection;
      this.pane3d.showSelection(selection.mode === "sectors" ? selection.sectors : []);
    });
    this.view.editing = () => this.editable() && this.hasLevel;
    this.view.onEditorPointer = (kind, event) => this.editorPointer(kind, event);
    this.view.decorations = () =>
      this.hasLevel
        ? {
            mode: this.editor.mode,
            selection: this.store.selection,
            overlay: this.editor.tool.overlay(),
            grid: this.editor.snap.grid,
            invalid: this.store.previewProblems.length > 0,
          }
        : null;
    this.units = new UnitPreview(byId("units-panel"), this.client, {
      document: () => (this.hasLevel ? this.store.doc : null),
      selection: () => this.store.selection,
      selectThings: (things) => {
        if (this.editor.mode !== "things") this.setMode("things");
        this.store.setSelection({ vertices: [], edges: [], sectors: [], things });
      },
      mode: () => this.editor.mode,
      editorGrabs: (world) => {
        this.editor.snap.radius = PICK_PIXELS / this.view.camera.scale;
        return this.editable() && this.editor.grabsAt(world);
      },
      editorClick: (world, shift) => {
        if (!this.editable()) return;
        const event = { x: world.x, y: world.y, shift, alt: false, button: 0 };
        this.editorPointer("down", event);
        this.editorPointer("up", event);
        this.view.invalidate();
      },
      run: (command) => this.run(command),
      editable: () => this.editable(),
      snap: (point) => snapToGrid(point, this.editor.snap.grid),
      pointerWorld: () => this.view.pointerWorld(),
      camera: () => this.view.camera,
      invalidate: () => this.view.invalidate(),
      invalidateLayer: () => this.view.invalidateLayer(),
      setStatus: (message) => this.setStatus(message),
      showError: (message) => this.banner.show(message),
    });
    this.store.subscribe((doc, change) => this.units.documentChanged(doc, change.reason));
    this.store.subscribeSelection(() => this.units.selectionChanged());
    this.view.drawLayer = (ctx) => {
      if (this.hasLevel) drawHandlerMarks(ctx, this.view.camera, this.store.doc, this.scripts.markedSectors());
      if (this.hasLevel) this.routes.draw(ctx, this.view.camera);
      this.units.draw(ctx);
      const walker = this.walk.state;
      if (walker) drawWalker(ctx, this.view.camera, { x: walker.x, y: walker.y, yaw: this.walk.yaw });
      // The plan view draws every animation frame while the preview plays: the 3D view's units follow.
      this.pane3d.showUnits(this.hasLevel ? this.store.doc : null, this.units.liveUnits());
    };
    this.view.unitsLive = () => this.units.liveUnits() !== null;
    this.view.onPrimaryDown = (world, shift) => this.hasLevel && this.units.primaryDown(world, shift);
    this.view.onClaimedPointer = (kind, world) => this.units.claimedPointer(kind, world);
    this.view.onSecondaryClick = (world, shift) => this.hasLevel && (this.units.secondaryClick(world, shift) || this.sectorMenu(world));
    this.view.onDoubleClick = (world) => this.hasLevel && (this.units.doubleClick(world) || this.doubleClickEdge(world));
    this.hover = new HoverQuery((point) => this.client.request("sectorAt", point));
    this.hover.onChange = (sector) => {
      this.view.setHovered(sector);
      // During a drag the panel would be rebuilt every frame (each preview changes the hovered sector's area); the commit renders it.
      if (!this.store.inTransaction) this.renderPanel();
    };
    this.view.onHover = (world) => {
      this.hover.update(world);
      this.showCursor(world);
    };
    this.view.isEmptyAt = () => this.hover.sector < 0;
    this.view.onDrawn = () => {
      if (this.hasLevel) this.drawnToken = this.loadToken;
    };
    this.sharing = new SharingUi({
      document: () => (this.hasLevel ? this.store.doc : null),
      check: (source, label) => this.checkLevel(source, label),
      load: (prepared, label) => this.load(prepared, label),
      banner: this.banner,
      setStatus: (message) => this.setStatus(message),
      published: (doc) => (this.savedDoc = doc),
      readOnlyChanged: (readOnly) => {
        byId("app").classList.toggle("read-only", readOnly);
        for (const control of document.querySelectorAll("#mode-buttons button, #draw-shape, #snap-toggle"))
          control.setAttribute("aria-disabled", String(readOnly));
        this.showEditorState();
      },
    });
    this.listen();
    this.renderPanel();
    installTestApi({
      document: () => (this.hasLevel ? (JSON.parse(JSON.stringify(this.store.doc)) as LevelDocument) : null),
      mode: () => (this.sharing.readOnly() ? "read-only" : this.walk.active ? "walk" : this.editor.mode),
      readOnly: () => this.sharing.readOnly(),
      shareLink: (kind) => this.sharing.shareLink(kind),
      worldToScreen: (x, y) => this.view.worldToPage(x, y),
      screenToWorld: (x, y) => this.view.pageToWorld(x, y),
      hoveredSector: () => this.hover.sector,
      ready: () => this.hasLevel && this.drawnToken === this.loadToken,
      selection: () => JSON.parse(JSON.stringify(this.store.selection)),
      walker: () => {
        const state = this.walk.state;
        return state ? { x: state.x, y: state.y, feet: state.feet, sector: state.sector } : null;
      },
      walkSurfaces: () => {
        const s = this.pane3d.walkSurfaces ?? new Float64Array(0);
        const F = MovedSurfaceField;
        const out = [];
        for (let i = 0; i + MOVED_SURFACE_STRIDE <= s.length; i += MOVED_SURFACE_STRIDE)
          out.push({
            sector: s[i + F.Sector],
            surface: s[i + F.Surface] === 0 ? ("floor" as const) : ("ceiling" as const),
            height: s[i + F.Height],
            moving: s[i + F.Moving] !== 0,
          });
        return out;
      },
      view3d: () => ({
        visible: this.pane3d.visible,
        full: this.pane3d.full,
        lastBuildMs: this.pane3d.view?.lastBuildMs ?? -1,
        rebuilt: [...(this.pane3d.view?.level.lastRebuilt ?? [])],
        cameraMode: this.pane3d.view?.cameraMode ?? "orbit",
        camera: this.pane3d.view?.cameraPosition() ?? null,
        units: this.pane3d.view?.units.poses() ?? [],
        unitDraws: { solid: this.pane3d.view?.units.solid ?? 0, points: this.pane3d.view?.units.far ?? 0 },
        drawCalls: this.pane3d.view?.lastDrawCalls ?? 0,
        highlighted: this.pane3d.view?.level.highlighted ?? [],
        pending: this.pane3d.view?.level.pending ?? 0,
        triangles: this.pane3d.view?.level.triangleCount ?? 0,
        meshArrivedAt: this.pane3d.view?.meshArrivedAt ?? 0,
        textures: this.pane3d.textures,
        lights: this.pane3d.view?.drawnDocument?.sectors.map((s) => s.light) ?? [],
        characters: this.pane3d.view?.characters.count ?? 0,
      }),
      view3dPixels: (step) => this.pane3d.view?.samplePixels(step) ?? [],
      view3dLookAt: (eye, target) => this.pane3d.view?.lookFrom(eye, target),
      view3dPick: (x, y) => {
        const pick = this.pane3d.view?.pickAt(x, y);
        return pick ? { sector: pick.sector, kind: pick.surface.kind, edge: pick.surface.edge ?? null, material: pick.surface.material } : null;
      },
      textureClipboard: () => this.textureEditing.clipboard,
      keptResources: async () => (await this.resources.ready, [...this.resources.stored]),
      message: () => this.editor.message,
      toolOverlay: () => JSON.parse(JSON.stringify(this.editor.tool.overlay())) as ReturnType<typeof this.editor.tool.overlay>,
      autosaveIdle: () => this.autosave.idle(),
      coreIdle: () => this.sync.idle,
      planDrawn: () => this.hasLevel && this.view.drawnDocument === this.store.doc,
      documentRevision: () => this.documentRevision,
      coreLatencies: () => this.sync.latencies.splice(0),
      coreLoadTimes: () => this.sync.loadTimes.splice(0),
      coreReachTimes: () => this.sync.reachTimes.splice(0),
      frameTimes: () => scriptClock.take(),
      timeScriptCompile: () => {
        // The compile the level's pack runs when the scripts change: lex, parse, resolve, code, bytes.
        const start = performance.now();
        if (!compileLevelScripts(this.store.doc).bytes) throw new Error("the level's scripts do not compile");
        return performance.now() - start;
      },
      loadDocument: async (doc) => {
        const loaded = await this.load(await this.checkLevel({ kind: "value", value: doc }, "the document"), "the document");
        if (!loaded) throw new Error("the document was not loaded (see the problem list on the page)");
      },
      coreCrashTest: async () => {
        await this.client.request("debugTrap", {}).catch(() => {});
      },
      crashCount: () => this.crashes,
      preview: () => this.units.snapshot(),
      scriptPanel: () => JSON.parse(JSON.stringify(this.scripts.state())),
      movePanel: () => JSON.parse(JSON.stringify(this.moves.state())),
      moveLocate: () => this.moves.locate(),
      readGltf: async (json) => (await import("./gltfRead")).readGltf(json),
      scriptTimings: () => ({ diagnostics: this.scripts.timings.diagnostics.splice(0), compile: this.scripts.timings.compile.splice(0) }),
      moveSurface: async (move) => {
        await this.client.request("moveSurface", move);
      },
    });
  }

  async start(): Promise<void> {
    this.setStatus("Starting the core…");
    const init = this.client.request("init", {}).then(
      (result) => {
        this.core.buildId = result.buildId;
        this.renderPanel();
      },
      (error: Error) => this.banner.show(`The simulation core could not start: ${error.message}. Try reloading the page.`),
    );
    await Promise.all([init, this.loadSampleList()]);
    if (this.sharing.hasLink()) {
      this.sampleSelect.value = "";
      if (await this.sharing.openFromLocation()) return;
      // Nothing opens in the link's place, so nothing passes for it: the banner and problem list say why.
      const first = this.samples[0];
      const failure = this.sharing.failure;
      if (failure !== null) {
        this.banner.show(`${failure} No level is open.`, "error", first ? { label: "Open a sample", run: () => void this.openSample(first) } : undefined);
      }
      this.setStatus("No level is open: the link did not open. Pick a sample or open a file.");
      return;
    }
    const wanted = new URLSearchParams(location.search).get("level");
    if (!wanted && (await this.restoreSession())) return;
    const sample = wanted ? this.samples.find((s) => s.file === wanted || s.file === `${wanted}.json` || s.name === wanted) : this.samples[0];
    if (wanted && !sample) this.banner.show(`There is no sample level "${wanted}"; opening the first sample instead.`, "info");
    const first = sample ?? this.samples[0];
    if (first) await this.openSample(first);
    else this.setStatus("No sample levels; open a file.");
  }

  /** Restores the autosaved document and undo history, if there is one; returns whether it did. */
  private async restoreSession(): Promise<boolean> {
    const saved = await this.autosave.load();
    if (!saved) return false;
    let prepared: PreparedLevel;
    try {
      prepared = await this.checkLevel({ kind: "value", value: saved.document }, "your last session");
    } catch (error) {
      if (!(error instanceof CheckSuperseded)) this.banner.show(`Your last session could not be checked: ${(error as Error).message}.`);
      return false;
    }
    if (!(await this.load(prepared, "your last session", saved.history))) {
      this.banner.show("Your last session could not be restored (see the problem list); a sample is open instead.");
      return false;
    }
    const when = new Date(saved.savedAt).toLocaleString();
    this.banner.show(`Restored your last session (saved ${when}).`, "info", {
      label: "Open a sample instead",
      run: () => {
        const first = this.samples[0];
        if (first) void this.openSample(first);
      },
    });
    return true;
  }

  // ---- Opening levels -------------------------------------------------------

  private async loadSampleList(): Promise<void> {
    try {
      const response = await fetch("/levels/index.json");
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const list = (await response.json()) as unknown;
      if (!Array.isArray(list)) throw new Error("it is not a list");
      this.samples = list.filter((entry): entry is SampleEntry => typeof entry?.file === "string" && typeof entry?.name === "string");
    } catch (error) {
      this.banner.show(`Could not read the list of sample levels (/levels/index.json): ${(error as Error).message}.`);
    }
    this.sampleSelect.replaceChildren(
      el("option", { value: "", disabled: true, text: "—" }),
      ...this.samples.map((sample) => el("option", { value: sample.file, text: sample.name })),
    );
  }

  private async openSample(sample: SampleEntry): Promise<void> {
    if (!(await this.mayReplace(`the sample "${sample.name}"`))) {
      this.sampleSelect.value = this.openedSample;
      return;
    }
    this.sampleSelect.value = sample.file;
    this.setStatus(`Opening ${sample.name}…`);
    const label = `the sample "${sample.name}"`;
    try {
      const response = await fetch(`/levels/${encodeURIComponent(sample.file)}`);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const prepared = await this.checkLevel({ kind: "file", bytes: await response.arrayBuffer() }, label);
      if (await this.load(prepared, label)) {
        this.sharing.detach();
        this.openedSample = sample.file;
        this.sampleSelect.value = sample.file;
      } else this.sampleSelect.value = this.openedSample;
    } catch (error) {
      if (error instanceof CheckSuperseded) return;
      this.banner.show(`Could not open the sample "${sample.name}": ${(error as Error).message}.`);
    }
  }

  /**
   * Decodes, validates and packs a document in the check worker; the page stays
   * responsive meanwhile, and a check that takes a while shows its progress.
   * Rejects with CheckSuperseded when something else was opened meanwhile.
   */
  private async checkLevel(source: CheckSource, label: string): Promise<PreparedLevel> {
    let stage = "reading";
    let fraction = 0;
    let shown = false;
    const show = () => {
      shown = true;
      this.progress.show(`Checking ${label}: ${stage}`, fraction);
    };
    const timer = setTimeout(show, CHECK_PROGRESS_DELAY_MS);
    try {
      return await this.checker.check(source, (nextStage, nextFraction) => {
        stage = nextStage;
        fraction = nextFraction;
        if (shown) show();
      });
    } finally {
      clearTimeout(timer);
      if (shown) this.progress.hide();
    }
  }

  /** A WAD the open level names as a resource and this browser lacks: it is kept for the level's textures, not imported. */
  private async provideResource(file: File): Promise<boolean> {
    const needed = this.hasLevel ? textureSource(this.store.doc, this.resources.stored).missing : [];
    if (!needed.some((r) => r.name.toLowerCase() === file.name.toLowerCase() && r.size === file.size)) return false;
    const resource = await this.keepWad(await file.arrayBuffer(), file.name);
    if (!resource || !needed.some((r) => r.sha256 === resource.sha256)) return false;
    this.banner.hide();
    this.setStatus(`Kept ${file.name} in this browser: this level's textures come from it now. To import one of its maps, open it again.`);
    return true;
  }

  private async openFile(file: File): Promise<void> {
    if (await this.provideResource(file)) return;
    if (!(await this.mayReplace(file.name))) return this.setStatus(`Did not open ${file.name}; the current level is unchanged.`);
    this.banner.hide();
    let buffer: ArrayBuffer;
    try {
      buffer = await this.readFile(file);
    } catch (error) {
      this.progress.hide();
      this.banner.show(`Could not read ${file.name}: ${(error as Error).message}.`);
      return;
    }
    const head = String.fromCharCode(...new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength)));
    const isWad = /\.wad$/i.test(file.name) || WAD_MAGIC.includes(head);
    if (isWad) {
      await this.openWad(buffer, file.name);
      return;
    }
    this.progress.hide();
    let prepared: PreparedLevel;
    try {
      prepared = await this.checkLevel({ kind: "file", bytes: buffer }, file.name);
    } catch (error) {
      if (!(error instanceof CheckSuperseded)) this.banner.show(`Could not check ${file.name}: ${(error as Error).message}.`);
      return;
    }
    if (await this.load(prepared, file.name)) this.sharing.detach();
  }

  /** Reads a file with a progress bar. */
  private readFile(file: File): Promise<ArrayBuffer> {
    return new Promise((resolve, reject) => {
      const reader = new FileReader();
      reader.onprogress = (event) => {
        if (event.lengthComputable) this.progress.show(`Reading ${file.name}`, (0.3 * event.loaded) / event.total);
      };
      reader.onload = () => resolve(reader.result as ArrayBuffer);
      reader.onerror = () => reject(reader.error ?? new Error("the file could not be read"));
      this.progress.show(`Reading ${file.name}`, 0);
      reader.readAsArrayBuffer(file);
    });
  }

  /**
   * Keeps a dropped WAD in the browser as a resource (doom/resourceStore.ts),
   * from a copy (the import worker takes the buffer). Resolves with the
   * resource, or undefined when it could not be kept (the status line says why).
   */
  private keepWad(buffer: ArrayBuffer, fileName: string): Promise<LevelResource | undefined> {
    return this.resources.keep(fileName, buffer.slice(0)).catch((error: Error) => {
      this.setStatus(`Could not keep ${fileName} in this browser (${error.message}); its textures show until the page is closed only if it is built in.`);
      return undefined;
    });
  }

  /**
   * The built-in IWAD a PWAD's map is layered over (doom/resources.ts
   * baseIwadFor), as the server lists it; none when the server lacks it or
   * the map's name says nothing (the PWAD's own lumps are then all there is).
   */
  private async baseResource(map: string): Promise<LevelResource[]> {
    const name = baseIwadFor(map);
    if (!name) return [];
    try {
      const response = await fetch("/resources");
      if (!response.ok) return [];
      const list = (await response.json()) as { resources: LevelResource[] };
      return list.resources.filter((r) => r.name === name);
    } catch {
      return [];
    }
  }

  private async openWad(buffer: ArrayBuffer, fileName: string): Promise<void> {
    const isPwad = String.fromCharCode(...new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength))) === "PWAD";
    const kept = this.keepWad(buffer, fileName);
    const session = new ImportSession();
    try {
      this.progress.show(`Reading the directory of ${fileName}`, 0.3);
      const maps = await session.open(buffer, fileName);
      this.progress.hide();
      if (maps.length === 0) {
        this.banner.show(`${fileName} contains no maps (no map marker such as MAP01 or E1M1 followed by map lumps).`);
        return;
      }
      const map = await pickMap(fileName, maps);
      if (!map) {
        this.setStatus("Import cancelled.");
        return;
      }
      this.progress.show(`Importing ${map}`, 0);
      const result = await session.importMap(map, (fraction, stage) => this.progress.show(`${map}: ${stage}`, fraction));
      this.progress.show(`${map}: loading into the core`, 0.95);
      const label = `${fileName} ${map}`;
      const resource = await kept;
      // The level names the WADs its textures are in (docs/level-format.md "resources"): a PWAD over the IWAD its map is for.
      const resources = resource ? [...(isPwad ? await this.baseResource(map) : []), resource] : [];
      const document = result.document && resources.length ? { ...result.document, resources } : result.document;
      const loaded = await this.load({ document, problems: result.problems, geometry: result.geometry, blob: result.blob }, label);
      if (loaded) {
        this.sharing.detach();
        const notes = result.warnings.length;
        // The notes were only counted in the status line before: they are listed with the warnings.
        if (notes) {
          const warnings = summariseProblems(this.store.doc, result.problems);
          this.problems.show(
            `${map} from ${fileName}: what the import changed or left out.`,
            warnings,
            result.warnings.map((w) => w.message),
          );
        }
        this.setStatus(
          `Imported ${map} from ${fileName}: ${result.sectorCount} sectors` + (notes ? `, ${notes} import note${notes === 1 ? "" : "s"}` : "") + ".",
        );
        this.statusMessage.dataset.importSectors = String(result.sectorCount);
      }
    } catch (error) {
      const err = error as Error;
      const what = err.name === "WadError" ? "it is not a readable WAD" : "the import failed";
      const kept = this.hasLevel ? " The current level is still open." : "";
      this.banner.show(`Could not open ${fileName}: ${what}. ${err.message}${kept}`);
      this.setStatus(`Could not open ${fileName}.`);
    } finally {
      session.close();
      this.progress.hide();
    }
  }

  /**
   * Loads a validated, packed level into the core and, once the core accepted
   * it, makes it the current document. Returns false when it was not loaded;
   * the current level then stays.
   */
  private async load(prepared: PreparedLevel, label: string, history?: HistoryJSON): Promise<boolean> {
    const { document, problems, blob } = prepared;
    if (!document || !blob) {
      const errors = problems.filter((p) => p.severity === "error").length;
      this.problems.show(`${capitalise(label)} was not loaded: ${errors} error${errors === 1 ? "" : "s"}. Fix them and open it again.`, problems);
      this.setStatus(`${capitalise(label)} has errors; the current level is still open.`);
      return false;
    }
    const token = ++this.loadToken;
    this.setStatus(`Loading ${label} into the core…`);
    let result;
    try {
      result = await this.sync.load(document, blob, () => token === this.loadToken);
    } catch (error) {
      if (token !== this.loadToken) return false;
      this.loadToken++;
      this.drawnToken = this.loadToken;
      const kept = this.hasLevel ? " The current level is still open." : "";
      this.banner.show(`The core refused ${label}: ${(error as Error).message}.${kept}`);
      this.setStatus(`The core refused ${label}.`);
      return false;
    }
    if (token !== this.loadToken) return false;
    if (this.walk.active) this.stopWalk("");
    if (this.hasLevel) this.keepInRecent(this.store.doc);
    this.hasLevel = true;
    this.openedSample = "";
    this.sampleSelect.value = "";
    this.store.load(document, prepared.geometry);
    this.savedDoc = this.store.doc;
    if (history) {
      try {
        this.store.history = History.fromJSON(history);
      } catch (error) {
        this.banner.show(`The undo history of ${label} could not be restored: ${(error as Error).message} The level itself is open.`);
      }
    }
    this.core.stats = result.stats;
    this.core.memoryPeak = result.memoryPeak;
    if (problems.length > 0) this.problems.show(`${capitalise(label)} loaded with warnings.`, summariseProblems(this.store.doc, problems));
    else this.problems.hide();
    this.view.setLevel(this.store.doc);
    this.hover.reset();
    this.renderPanel();
    this.setStatus(`Opened ${document.name || label}: ${document.sectors.length} sectors.`);
    delete this.statusMessage.dataset.importSectors;
    void this.resources.ready.then(() => this.sayMissingResources(token));
    return true;
  }

  /** A level naming WADs this browser lacks still opens; the banner says which files, and how to add them. */
  private sayMissingResources(token: number): void {
    if (token !== this.loadToken) return;
    const source = textureSource(this.store.doc, this.resources.stored);
    if (source.missing.length) this.banner.show(describeMissing(source.missing, source.name), "info");
  }

  // ---- Never losing a level -------------------------------------------------

  /** Whether the level has changes since it was opened or saved. */
  private unsaved(): boolean {
    if (!this.hasLevel || this.sharing.readOnly() || this.store.doc === this.savedDoc) return false;
    // Undoing back to the opened level gives an equal document, not the same object.
    return JSON.stringify(this.store.doc) !== JSON.stringify(this.savedDoc);
  }

  /** Asks before `next` replaces a level with changes; true when it may go ahead. */
  private async mayReplace(next: string): Promise<boolean> {
    if (!this.unsaved()) return true;
    return confirmReplace(this.store.doc.name || "Untitled", next);
  }

  /** Keeps a level the page is about to replace in the Recent list. */
  private keepInRecent(doc: LevelDocument): void {
    const entry = { name: doc.name || "Untitled", sectors: doc.sectors.length, json: JSON.stringify(doc) };
    void this.recent.add(entry).then(
      () => this.renderRecent(),
      (error: Error) => this.banner.show(`The level you replaced could not be kept in the Recent list: ${error.message}.`),
    );
  }

  private async renderRecent(): Promise<void> {
    const entries = await this.recent.list();
    this.recentSelect.replaceChildren(
      el("option", { value: "", text: entries.length ? "Recent…" : "Recent (none yet)" }),
      ...entries.map((entry) =>
        el("option", {
          value: String(entry.id),
          text: `${entry.name} · ${entry.sectors} sector${entry.sectors === 1 ? "" : "s"} · ${new Date(entry.savedAt).toLocaleTimeString()}`,
        }),
      ),
    );
    this.recentSelect.value = "";
  }

  /** Opens a level from the Recent list (the current one goes into the list in its place). */
  private async openRecent(id: number): Promise<void> {
    const entry: RecentLevel | undefined = (await this.recent.list()).find((e) => e.id === id);
    this.recentSelect.value = "";
    if (!entry) return this.setStatus("That recent level is no longer kept.");
    const label = `the recent level "${entry.name}"`;
    if (!(await this.mayReplace(label))) return;
    try {
      const prepared = await this.checkLevel({ kind: "value", value: JSON.parse(entry.json) as unknown }, label);
      if (await this.load(prepared, label)) {
        this.sharing.detach();
        this.setStatus(`Opened ${entry.name} from the Recent list: ${prepared.document?.sectors.length ?? 0} sectors.`);
      }
    } catch (error) {
      if (!(error instanceof CheckSuperseded)) this.banner.show(`Could not open ${label}: ${(error as Error).message}.`);
    }
  }

  /** New level: an empty document (the current one stays in Recent). */
  private async newLevel(): Promise<void> {
    if (!(await this.mayReplace("a new level"))) return;
    const label = "the new level";
    try {
      const prepared = await this.checkLevel({ kind: "value", value: createEmptyLevel("Untitled") }, label);
      if (await this.load(prepared, label)) {
        this.sharing.detach();
        this.setMode("draw");
        this.setStatus("New level. Draw its first sector: click its corners (D), or drag a rectangle after choosing it in the shape list.");
      }
    } catch (error) {
      if (!(error instanceof CheckSuperseded)) this.banner.show(`Could not make a new level: ${(error as Error).message}.`);
    }
  }

  // ---- Editing --------------------------------------------------------------

  private get store() {
    return this.editor.store;
  }

  /** Whether the user may edit now (a level is open and it is not a read-only shared level). */
  private editable(): boolean {
    return this.hasLevel && !this.sharing.readOnly();
  }

  /** Runs an edit through the store; a refusal shows its message. */
  private run(command: Command): boolean {
    if (!this.editable()) {
      this.setStatus(READ_ONLY_HINT);
      return false;
    }
    const result = this.store.run(command);
    this.setStatus(result.ok ? `${pastTense(command.label)}. Ctrl+Z undoes it.` : result.message);
    return result.ok;
  }

  /**
   * Every document change: the core first (so the worker loads while the page
   * draws), then the views; the editor state for changes that are not drag
   * previews (they catch up when the drag ends). The properties, info and
   * issue panels and autosave wait until the frame that draws the edit has
   * been painted: the edit is seen a frame sooner (a field typed in already
   * shows its value), and the engine's answer is not queued behind them.
   */
  private changed(doc: LevelDocument, change: ChangeSummary): void {
    this.documentRevision++;
    // A load fits the plan view itself and is already in the core; an edit keeps the camera.
    if (change.reason !== "Load") {
      this.sync.send(doc);
      this.view.setDocument(doc, change);
    }
    this.pane3d.update(doc, change);
    if (change.reason.startsWith("Preview ")) return;
    this.facts = LevelFacts.of(doc, this.facts);
    if (change.things || change.reason === "Load") renderThingLegend(byId("thing-legend"), doc);
    this.showEditorState();
    if (change.reason === "Load") this.renderAfterEdit();
    else if (!this.afterEditPending) {
      this.afterEditPending = true;
      afterNextPaint(() => this.renderAfterEdit());
    }
  }

  private renderAfterEdit(): void {
    this.afterEditPending = false;
    this.renderProperties();
    this.renderPanel();
    this.renderIssues();
    this.routes.documentChanged(this.hasLevel ? this.store.doc : null);
    this.scheduleAutosave();
    this.prepareForDrag();
  }

  /**
   * The issue panel. After a drag decided by the local check the full problem
   * list is not known yet: the validator runs when the page is idle, not in
   * the frame that drops the vertex.
   */
  private renderIssues(): void {
    if (this.issuesIdle !== undefined) window.cancelIdleCallback?.(this.issuesIdle);
    this.issuesIdle = undefined;
    if (!this.hasLevel || this.store.problemsKnown) {
      this.issues.render(this.hasLevel ? this.store.doc : null, this.hasLevel ? this.issueList(this.store.doc) : []);
      return;
    }
    const doc = this.store.doc;
    const run = () => {
      this.issuesIdle = undefined;
      if (this.store.doc === doc) this.issues.render(doc, this.issueList(doc));
    };
    if (window.requestIdleCallback) this.issuesIdle = window.requestIdleCallback(run, { timeout: 200 });
    else setTimeout(run, 30);
  }

  /** The validator's problems (summarised) and then the engine's width warnings. */
  private issueList(doc: LevelDocument): Problem[] {
    return summariseProblems(doc, this.store.problems).concat(this.routes.problems);
  }

  /** When the page is idle, index the document for the next drag's previews. */
  private prepareForDrag(): void {
    const doc = this.store.doc;
    const run = () => {
      if (this.store.doc === doc && !this.store.inTransaction) this.store.prepareForDrag();
    };
    if (window.requestIdleCallback) window.requestIdleCallback(run, { timeout: 300 });
    else setTimeout(run, 50);
  }

  private scheduleAutosave(): void {
    if (!this.hasLevel || this.sharing.readOnly()) return;
    this.autosave.schedule(() => (this.hasLevel ? { document: this.store.doc, history: this.store.history.toJSON(), savedAt: Date.now() } : null));
  }

  private editorPointer(kind: "down" | "move" | "up", event: { x: number; y: number; shift: boolean; alt: boolean; button: number }): void {
    this.editor.snap.radius = PICK_PIXELS / this.view.camera.scale;
    if (kind === "down") this.editor.pointerDown(event);
    else if (kind === "move") this.editor.pointerMove(event);
    else {
      const entries = this.store.history.undoLabels;
      this.editor.pointerUp(event);
      const after = this.store.history.undoLabels;
      // The status line says what the click or drag did: a refusal, the edit made, or what is selected now.
      if (this.editor.message) this.setStatus(this.editor.message);
      else if (after.length > entries.length) this.setStatus(`${pastTense(after[after.length - 1])}. Ctrl+Z undoes it.`);
      else if (this.editor.mode !== "draw") this.setStatus(describeSelection(this.store.doc, this.store.selection));
    }
  }

  private setMode(mode: EditMode): void {
    this.editor.setMode(mode);
    this.showEditorState();
    this.renderProperties();
    this.view.invalidate();
  }

  private showEditorState(): void {
    const snap = this.editor.snap;
    const mode = this.sharing.readOnly() ? "read-only" : this.walk.active ? "walk" : this.editor.mode;
    this.statusEditor.textContent = `${mode} · grid ${snap.grid} · snap ${snap.snapToGeometry ? "geometry+grid" : "grid"}`;
    this.statusEditor.dataset.mode = mode;
    this.statusEditor.dataset.grid = String(snap.grid);
    for (const button of document.querySelectorAll<HTMLButtonElement>("#mode-buttons button")) {
      button.setAttribute("aria-pressed", String(button.dataset.mode === this.editor.mode));
    }
    const snapButton = byId("snap-toggle");
    snapButton.textContent = snap.snapToGeometry ? "Snap: geometry" : "Snap: grid only";
    snapButton.setAttribute("aria-pressed", String(snap.snapToGeometry));
  }

  private renderProperties(): void {
    this.properties.render(this.hasLevel ? this.store.doc : null, this.store.selection);
  }

  /** Where a paste goes: the grid point under the mouse, else the middle of the view. */
  private pastePoint(): Point {
    const camera = this.view.camera;
    const at = this.view.pointerWorld() ?? camera.viewToWorld(camera.width / 2, camera.height / 2);
    return snapToGrid(at, this.editor.snap.grid);
  }

  private copy(cut: boolean): void {
    if (cut) {
      if (!this.editable()) return;
      this.editor.key({ key: "x", ctrl: true });
      if (this.editor.message) return this.setStatus(this.editor.message);
    } else {
      this.editor.copy();
    }
    const text = this.editor.clipboard;
    void navigator.clipboard?.writeText(text).catch(() => {});
    const data = JSON.parse(text) as { sectors: unknown[]; things: unknown[] };
    this.setStatus(
      `${cut ? "Cut" : "Copied"} ${data.sectors.length} sector${data.sectors.length === 1 ? "" : "s"} and ${data.things.length} thing${data.things.length === 1 ? "" : "s"}.`,
    );
  }

  /** A right-click on a sector (outside a preview's orders): the handlers a script can have on it. */
  private sectorMenu(world: Point): boolean {
    if (!this.editable()) return false;
    const at = this.view.worldToPage(world.x, world.y);
    void this.client.request("sectorAt", world).then((sector) => {
      const target = this.store.doc.sectors[sector];
      if (!target) return;
      const label = target.name ? `sector "${target.name}"` : `sector ${sector} (names it ${freshSectorName(this.store.doc, sector)})`;
      const events = ["enter", "leave", "player enter", "unit enter"] as const;
      const selected = this.store.selection.sectors;
      const doors = selected.includes(sector) ? [...selected] : [sector];
      showContextMenu(at, `Sector ${sector}${target.name ? ` "${target.name}"` : ""}`, [
        // Doom Builder's builders are context commands on the selected sectors: the selection when it has the sector clicked.
        { label: doors.length > 1 ? `Make doors (${doors.length} selected sectors)` : "Make door", run: () => void this.makeDoor(doors) },
        { label: "Build stairs…", run: () => void this.buildStairs(sector, world) },
        ...events.map((event, i) => ({
          label: `on ${event} sector …`,
          heading: i === 0 ? `Add a handler on ${label}` : undefined,
          run: () => void this.scripts.addHandler(sector, event),
        })),
      ]);
    });
    return true;
  }

  /** Undo or redo asked for outside the map (the script editor's Ctrl+Z): the same as the map's. */
  private undoRedo(which: "undo" | "redo"): void {
    if (!this.editable()) return this.setStatus(READ_ONLY_HINT);
    if (which === "undo") this.editor.undo();
    else this.editor.redo();
    this.setStatus(this.editor.message);
    this.showEditorState();
    this.renderProperties();
    this.view.invalidate();
  }

  /**
   * Make door on sectors (docs/editor.md, "Builders"): the door textures are
   * the level's WAD's when this browser has it (its catalogue, as the texture
   * browser reads it), else the names the map uses, else Doom's.
   */
  private async makeDoor(sectors: readonly number[]): Promise<void> {
    if (!this.editable()) return this.setStatus(READ_ONLY_HINT);
    const doc = this.store.doc;
    const textures = chooseDoorTextures(doc, await this.textureBrowser.wallTextures(doc));
    if (this.store.doc !== doc) return this.setStatus("The level changed while the door textures were read; make the door again.");
    const result = this.store.run(commands.makeDoor(sectors, textures));
    if (!result.ok) return this.setStatus(result.message);
    const which = sectors.length === 1 ? `sector ${sectors[0]}` : `${sectors.length} sectors`;
    this.setStatus(
      `Made a door of ${which}: ${textures.door} on its face, ${textures.track} on its jambs, special 1 (DR) on its two-sided edges; walking, press Space in front of it. Ctrl+Z undoes it.`,
    );
    this.showEditorState();
    this.renderProperties();
  }

  /** The stair builder on a sector: the dialog asks for the wall, the steps and their height. */
  private async buildStairs(sector: number, start: StairStart): Promise<void> {
    if (!this.editable()) return this.setStatus(READ_ONLY_HINT);
    const doc = this.store.doc;
    const answer = await stairsDialog(doc, sector, start);
    this.focus.focusMap();
    if (!answer) return this.setStatus("No stairs built.");
    if (this.store.doc !== doc) return this.setStatus("The level changed while the stairs dialog was open; build them again.");
    if (this.run(commands.buildStairs(sector, answer.edge, answer.options))) {
      const { steps, stepHeight, direction } = answer.options;
      this.setStatus(`Built ${steps} steps of ${stepHeight} ${direction} in sector ${sector}. Ctrl+Z undoes it.`);
    }
    this.showEditorState();
    this.renderProperties();
    this.view.invalidate();
  }

  /** Ctrl+R: rotate and scale the selection by typed amounts. */
  private async transformSelection(): Promise<void> {
    const status = await transformSelectionDialog(this.editor);
    if (status) this.setStatus(status);
    this.showEditorState();
    this.renderProperties();
    this.view.invalidate();
  }

  private async paste(): Promise<void> {
    if (!this.editable()) return;
    const at = this.pastePoint();
    let text = this.editor.clipboard;
    try {
      const system = await navigator.clipboard.readText();
      if (system.includes("wrightwood-clipboard")) text = system;
    } catch {
      // No permission or no clipboard: the in-page copy is used.
    }
    if (!text) return this.setStatus("Nothing to paste: copy a selection first (Ctrl+C).");
    const result = this.editor.paste(at, text);
    this.setStatus(result.ok ? `Pasted at (${at.x}, ${at.y}).` : result.message);
  }

  private save(): void {
    if (!this.hasLevel) return;
    const doc = this.store.doc;
    const name = fileName(doc.name, "json");
    download(new Blob([JSON.stringify(doc, null, 1)], { type: "application/json" }), name);
    this.savedDoc = doc;
    this.setStatus(`Saved ${name}.`);
  }

  /** A double-click on an edge in vertices or edges mode inserts a vertex there (as I does). */
  private doubleClickEdge(world: Point): boolean {
    if (!this.editable() || (this.editor.mode !== "vertices" && this.editor.mode !== "edges")) return false;
    this.editor.snap.radius = PICK_PIXELS / this.view.camera.scale;
    this.editor.insertVertex(world);
    this.setStatus(this.editor.message);
    this.showEditorState();
    this.renderProperties();
    return true;
  }

  /** F4: the map analysis dialog (the issue panel's problems, complete). */
  private showAnalysis(): void {
    const host = {
      document: () => this.store.doc,
      zoomTo: (point: Point) => this.view.zoomTo(point),
      fix: (fix: { command: Command }) => void this.run(fix.command),
      editable: () => this.editable(),
    };
    const problems = this.store.problems.concat(this.routes.problems);
    showAnalysis(this.store.doc, problems, host, () => this.focus.focusMap());
    this.setStatus(problems.length ? `Map analysis: ${problems.length} problem${problems.length === 1 ? "" : "s"}.` : "Map analysis: no problems found.");
  }

  /** Ctrl+F / F3: find and replace. */
  private findReplace(): void {
    showFindReplace(
      {
        document: () => this.store.doc,
        select: (found) => {
          if (this.editor.mode === "sectors" && found.sectors.length) this.store.setSelection({ vertices: [], edges: [], things: [], sectors: found.sectors });
          else if (found.edges.length) {
            this.setMode("edges");
            this.store.setSelection({ vertices: [], sectors: [], things: [], edges: found.edges });
          } else {
            this.setMode("sectors");
            this.store.setSelection({ vertices: [], edges: [], things: [], sectors: found.sectors });
          }
          this.view.invalidate();
        },
        run: (command) => this.run(command),
        editable: () => this.editable(),
      },
      () => this.focus.focusMap(),
    );
  }

  /** Builds the WAD in the export worker (nodes by the core) and downloads it. */
  private async saveWad(format: WadFormat = "doom"): Promise<void> {
    if (!this.hasLevel) return;
    const doc = this.store.doc;
    this.setStatus(`Building the ${format === "udmf" ? "UDMF" : "Doom-format"} WAD…`);
    try {
      const { bytes, report } = await this.wadExporter.export(doc, { format });
      const name = fileName(doc.name, "wad");
      download(new Blob([bytes as BlobPart], { type: "application/x-doom" }), name);
      const nodes = report.nodes ? `, ${report.nodes.nodes} nodes` : "";
      this.setStatus(`Saved ${name}: ${report.map} (${format}), ${report.counts.linedefs} linedefs${nodes}.`);
      const notes = [...report.notExported.map((line) => `Not in the WAD: ${line}`), ...report.changed];
      if (notes.length > 0) this.banner.show(`Saved ${name}. ${notes.join(" ")}`, "info");
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      this.setStatus("The WAD was not saved.");
      if (error instanceof ExportError && format === "doom") {
        this.banner.show(`Cannot save as a Doom-format WAD: ${message}`, "error", { label: "Save as UDMF", run: () => void this.saveWad("udmf") });
      } else this.banner.show(`Cannot save as WAD: ${message}`);
    }
  }

  private toggleSplit(): void {
    // The plan gets narrower or wider: the level is centred in it again, so it does not slide off-screen.
    this.view.recentreAfterResize();
    try {
      this.pane3d.setVisible(!this.pane3d.visible, this.hasLevel ? this.store.doc : null);
    } catch (error) {
      this.pane3d.setVisible(false, null);
      this.banner.show(`The 3D view could not start: ${(error as Error).message}. This browser may not support WebGL.`);
    }
  }

  /** Drops a walker at the mouse (feet on that sector's floor) and walks in the 3D view. */
  private async startWalk(): Promise<void> {
    const at = this.view.pointerWorld();
    if (!at) return this.setStatus("Point at a sector in the plan view, then press P to walk there.");
    const sector = await this.client.request("sectorAt", at);
    if (sector < 0 || !this.store.doc.sectors[sector]) return this.setStatus("There is no sector under the mouse to walk in.");
    if (!this.pane3d.visible) this.toggleSplit();
    if (!this.pane3d.visible) return;
    byId("workspace").classList.add("walking");
    byId("walk-hint").hidden = false;
    void this.walk.start(at, 0);
    this.showEditorState();
    this.walkSector = sector;
    this.setStatus(`Walking in ${sectorLabel(this.store.doc, sector)}. Esc stops.`);
  }

  /** A walk frame: the plan draws the walker and follows it; the status line names a new sector. */
  private walkMoved(): void {
    const state = this.walk.state;
    if (!state) return;
    this.view.follow(state);
    this.view.invalidateLayer();
    if (state.sector !== this.walkSector) {
      this.walkSector = state.sector;
      this.setStatus(state.sector >= 0 ? `Walking in ${sectorLabel(this.store.doc, state.sector)}. Esc stops.` : "Walking outside every sector. Esc stops.");
    }
  }

  private stopWalk(reason: string): void {
    this.walk.stop();
    this.pane3d.walkSurfaces = null;
    this.pane3d.walkLights = null;
    byId("workspace").classList.remove("walking");
    byId("walk-hint").hidden = true;
    this.showEditorState();
    if (reason) this.setStatus(reason);
  }

  private keyDown(event: KeyboardEvent): void {
    if (controlTakesKey(event.target, event.key)) return;
    const ctrl = event.ctrlKey || event.metaKey;
    const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
    if (this.walk.active) {
      if (key === "Escape") {
        event.preventDefault();
        return this.stopWalk("Stopped walking.");
      }
      // Shift+A: auto-align from the wall ahead (A alone strafes).
      if (!ctrl && event.shiftKey && key === "a" && this.textureEditing.alignAhead()) return event.preventDefault();
      if (!ctrl && this.walk.key(event.key, true)) return event.preventDefault();
    }
    if (ctrl && key === "s") return (event.preventDefault(), this.save());
    if (ctrl && key === "o") return (event.preventDefault(), byId<HTMLInputElement>("file-input").click());
    if (ctrl && event.shiftKey && key === "c" && this.hasLevel) return (event.preventDefault(), this.textureEditing.copyFromSelection());
    if (ctrl && event.shiftKey && key === "v" && this.hasLevel) return (event.preventDefault(), this.textureEditing.pasteOnSelection());
    if (ctrl && key === "c") return (event.preventDefault(), this.copy(false));
    if (ctrl && key === "x") return (event.preventDefault(), this.copy(true));
    if (ctrl && key === "v") return (event.preventDefault(), void this.paste());
    if (this.hasLevel && !event.altKey) {
      if (key === "F4") return (event.preventDefault(), this.showAnalysis());
      if (key === "?") return (event.preventDefault(), showKeyReference(() => this.focus.focusMap()));
      if ((ctrl && key === "f") || key === "F3") return (event.preventDefault(), this.findReplace());
    }
    if (!ctrl && !event.altKey) {
      if (key === "p") return (event.preventDefault(), void this.startWalk());
      if (key === "3") return (event.preventDefault(), this.toggleSplit());
      if (key === "#") return (event.preventDefault(), this.pane3d.toggleFull());
    }
    if (event.altKey || !this.hasLevel) return;
    if (!this.editable()) {
      if (ctrl ? EDITOR_CTRL_KEYS.has(key) : EDITOR_KEYS.has(key)) {
        event.preventDefault();
        this.setStatus(READ_ONLY_HINT);
      }
      return;
    }
    if (ctrl && key === "r") return (event.preventDefault(), void this.transformSelection());
    this.editor.snap.radius = PICK_PIXELS / this.view.camera.scale;
    const at = this.view.pointerWorld() ?? undefined;
    const handled = scriptClock.time(() => this.editor.key({ key: event.key, shift: event.shiftKey, ctrl, at }));
    if (!handled) return;
    event.preventDefault();
    // Every key the editor used says what it did, so the status line never keeps a stale message.
    this.setStatus(this.editor.message);
    this.showEditorState();
    this.renderProperties();
    this.view.invalidate();
  }

  // ---- Events ---------------------------------------------------------------

  private listen(): void {
    const fileInput = byId<HTMLInputElement>("file-input");
    byId("open-file").addEventListener("click", () => fileInput.click());
    fileInput.addEventListener("change", () => {
      const file = fileInput.files?.[0];
      fileInput.value = "";
      if (file) void this.openFile(file);
    });
    byId("fit-button").addEventListener("click", () => this.view.fit());
    byId("new-level").addEventListener("click", () => void this.newLevel());
    this.recentSelect.addEventListener("change", () => {
      const id = Number(this.recentSelect.value);
      if (id > 0) void this.openRecent(id);
    });
    void this.renderRecent();
    byId("save-file").addEventListener("click", () => this.save());
    byId("save-wad").addEventListener("click", () => void this.saveWad());
    byId("kept-wads").addEventListener("click", () => {
      const used = this.hasLevel ? (this.store.doc.resources ?? []) : [];
      void showKeptWads(this.resources, used, (wad) => {
        this.setStatus(`Removed ${wad.name} from this browser; levels naming it show its textures again when it is dropped on the page.`);
        this.sayMissingResources(this.loadToken);
      });
    });
    byId("split-button").addEventListener("click", () => this.toggleSplit());
    byId("scripts-button").addEventListener("click", () => this.scripts.toggle());
    byId("moves-button").addEventListener("click", () => this.moves.toggle());
    byId("snap-toggle").addEventListener("click", () => {
      this.editor.snap.snapToGeometry = !this.editor.snap.snapToGeometry;
      this.showEditorState();
    });
    for (const button of document.querySelectorAll<HTMLButtonElement>("#mode-buttons button")) {
      button.addEventListener("click", () => {
        const mode = button.dataset.mode as EditMode;
        if (!this.editable()) this.setStatus(READ_ONLY_HINT);
        else if (MODE_NAMES.includes(mode)) this.setMode(mode);
        this.focus.focusMap();
      });
    }
    const shape = byId<HTMLSelectElement>("draw-shape");
    shape.addEventListener("change", () => {
      // Choosing a shape only chooses it: the mode changes with D, so the next click never becomes a stray point.
      this.editor.draw.shape = shape.value as typeof this.editor.draw.shape;
      this.setStatus(
        this.editor.mode === "draw"
          ? `Drawing ${shape.value === "polygon" ? "polygons: click corners" : `${shape.value}s: drag them out`}.`
          : `The draw tool makes ${shape.value}s now; press D (or the D button) to draw.`,
      );
      this.focus.focusMap();
    });
    window.addEventListener("keydown", (event) => this.keyDown(event));
    window.addEventListener("keyup", (event) => {
      if (this.walk.active) this.walk.key(event.key, false);
    });
    this.sampleSelect.addEventListener("change", () => {
      const sample = this.samples.find((s) => s.file === this.sampleSelect.value);
      if (sample) void this.openSample(sample);
    });

    const overlay = byId("drop-overlay");
    let depth = 0;
    const hasFiles = (event: DragEvent) => event.dataTransfer?.types.includes("Files") ?? false;
    window.addEventListener("dragenter", (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      depth++;
      overlay.hidden = false;
    });
    window.addEventListener("dragover", (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
    });
    window.addEventListener("dragleave", () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) overlay.hidden = true;
    });
    window.addEventListener("drop", (event) => {
      event.preventDefault();
      depth = 0;
      overlay.hidden = true;
      const file = event.dataTransfer?.files[0];
      if (file) void this.openFile(file);
    });
  }

  private crashed(report: CrashReport): void {
    this.crashes++;
    // The player was in the crashed engine's world.
    if (this.walk.active) this.stopWalk("");
    // The restarted core is empty: load the document, the one source of truth, into it.
    this.sync.restarted(this.hasLevel ? this.store.doc : null);
    // Sent after the level, so the preview resumes on it.
    this.units.engineRestarted();
    showCrash(report);
    this.setStatus("The core crashed and was restarted; your level was reloaded into it.");
  }

  // ---- Rendering ------------------------------------------------------------

  private renderPanel(): void {
    this.panel.render(this.hasLevel ? this.store.doc : null, this.facts, this.hover.sector, this.core);
  }

  private setStatus(message: string): void {
    this.statusMessage.textContent = message;
  }

  private showCursor(world: Point | null): void {
    const zoom = `${Math.round(this.view.camera.scale * 100)}%`;
    this.statusCursor.textContent = world ? `x ${Math.round(world.x)}  y ${Math.round(world.y)}  ·  ${zoom}` : zoom;
  }
}

function capitalise(text: string): string {
  return text.charAt(0).toUpperCase() + text.slice(1);
}
