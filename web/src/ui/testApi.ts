// window.wrightwood: the test API end-to-end tests use to read state and map
// world to page coordinates, while they act on the page with mouse and keyboard.
// Keep these names stable; tests rely on them.

import type { Selection, ToolOverlay } from "../editor";
import type { LevelDocument } from "../level/types";
import type { Point } from "../views/plan/camera";
import type { LiveEditReport } from "../engine/frames";
import type { UnitPose } from "../views/3d/unitPlacement";
import type { CharacterPose } from "../views/plan/characterPose";
import type { TextureState } from "../views/3d/view3dPane";
import type { SurfaceMove } from "../sim/simulation";
import type { ScriptPanelState } from "./scriptPanel";
import type { MovePanel, MovePanelState } from "./movePanel";

export interface PreviewSnapshot {
  tick: number;
  oldest: number;
  latest: number;
  playing: boolean;
  speed: number;
  /** pathCorners: corners left on the unit's path (the paths overlay), null while no overlay is on. */
  units: { thing: number; x: number; y: number; speed: number; heading: number; state: string; sector: number; pathCorners: number | null }[];
  /** The units' characters (a unit that played a move): `unit` its index in `units`; points in map units, z up. */
  characters: (Omit<CharacterPose, "unit"> & { unit: number })[];
  inspected: Record<string, string> | null;
  lastEdit: LiveEditReport | null;
  errors: string[];
}

export interface WrightwoodTestApi {
  /** A plain JSON-compatible deep copy of the current document, or null. */
  document(): LevelDocument | null;
  /**
   * The editor mode: "vertices" | "edges" | "sectors" | "things" | "draw";
   * "read-only" while a shared level is shown read-only, "walk" in walk mode.
   */
  mode(): string;
  /** Whether the level shown is a shared level the editor must not modify. */
  readOnly(): boolean;
  /**
   * Makes a link to the current level as the Share dialog does (uploading it
   * for "public" and "private"; the page then shows that shared level) and
   * copies it; resolves with the URL. Rejects with the dialog's message.
   */
  shareLink(kind: "public" | "private" | "fragment"): Promise<string>;
  /** Page coordinates (as Playwright's page.mouse uses) of a world point. */
  worldToScreen(x: number, y: number): Point;
  /** World coordinates of a page point. */
  screenToWorld(x: number, y: number): Point;
  /** The last sector index the core answered for the mouse position, -1 for none. */
  hoveredSector(): number;
  /** Whether a level is loaded into the core and drawn. */
  ready(): boolean;
  /** Validates and loads a document; rejects when it has errors or the core refuses it. */
  loadDocument(doc: unknown): Promise<void>;
  /** The editor's selection (not part of the document). */
  selection(): Selection;
  /**
   * Starts a sector mover in the running world (the engine's debug command moveSurface:
   * the preview's world, else walk mode's); rejects when none runs or the core refuses.
   */
  moveSurface(move: SurfaceMove): Promise<void>;
  /** The walk-mode player, or null when not walking. */
  walker(): { x: number; y: number; feet: number; sector: number } | null;
  /** The surfaces a mover moved in the walker's world, as the last walk frame had them (empty when not walking). */
  walkSurfaces(): { sector: number; surface: "floor" | "ceiling"; height: number; moving: boolean }[];
  /**
   * The 3D pane: shown, filling the window, how long its last (full or partial)
   * rebuild took, its camera mode ("orbit" | "fly" | "walk"), the camera's
   * position in map coordinates (z is the height; null before the view exists),
   * and the units it draws (map x, y, the floor under their feet, heading in
   * radians, hard radius, height): the preview's while it runs, else the
   * document's unit things; empty before the view exists; and the draw calls
   * of its last frame.
   */
  view3d(): {
    visible: boolean;
    full: boolean;
    lastBuildMs: number;
    /** The sectors the last full or partial rebuild built again. */
    rebuilt: number[];
    cameraMode: string;
    camera: { x: number; y: number; z: number } | null;
    units: UnitPose[];
    /** Units drawn in the last frame as solids (near) and as points (far). */
    unitDraws: { solid: number; points: number };
    drawCalls: number;
    /** The sectors tinted as selected. */
    highlighted: number[];
    /** Sectors shown as outlines while the mesh worker builds them (0 when the 3D view is complete). */
    pending: number;
    /** Triangles in the level's sector meshes. */
    triangles: number;
    /** performance.now() when the mesh worker's last sector arrived, 0 before. */
    meshArrivedAt: number;
    /** The textured look: none (flat colours), loading, ready (atlas tiles, names the WAD lacks) or failed. */
    textures: TextureState;
    /** Each sector's light as drawn: the document's, or what the running world's scripts set. */
    lights: number[];
    /** Characters of units playing moves drawn now. */
    characters: number;
  };
  /** Puts the 3D view's fly camera at `eye` looking at `target` (map coordinates, z the height). */
  view3dLookAt(eye: { x: number; y: number; z: number }, target: { x: number; y: number; z: number }): void;
  /** The surface under a page point in the 3D view: its sector, kind, loop edge (sector on its left) and material; null for none. */
  view3dPick(x: number, y: number): { sector: number; kind: string; edge: { a: number; b: number } | null; material: string } | null;
  /** The copied texture properties (Ctrl+Shift+C), null before a copy. */
  textureClipboard(): unknown;
  /** The hashes of the WADs kept in this browser (IndexedDB), once listed. */
  keptResources(): Promise<string[]>;
  /** The 3D view drawn now and read back: RGB of every `step`-th pixel each way (empty before the view exists). */
  view3dPixels(step: number): number[];
  /** The editor's last message (a refusal or a hint), "" when none. */
  message(): string;
  /** What the current tool draws over the plan: points, the cursor, a dragged shape's outline, measurement labels. */
  toolOverlay(): ToolOverlay;
  /** Whether autosave has written every change so far. */
  autosaveIdle(): boolean;
  /** Whether every edit has been loaded into the core. */
  coreIdle(): boolean;
  /** Whether the plan view's last frame drew the current document. */
  planDrawn(): boolean;
  /** How many times the document has changed since the page opened (cheap, unlike document(): benchmarks poll it every frame). */
  documentRevision(): number;
  /** Milliseconds from each edit to the core having loaded it, since the last call (for benchmarks). */
  coreLatencies(): number[];
  /** Milliseconds the worker spent updating its level for each of those edits (patch or load: its part of the latency). */
  coreLoadTimes(): number[];
  /** Milliseconds from each edit to the worker having applied it (before the page hears back), since the last call. */
  coreReachTimes(): number[];
  /** Measured main-thread script milliseconds per frame, since the last call (for benchmarks). */
  frameTimes(): number[];
  /** Makes the core trap, to prove crash capture. */
  coreCrashTest(): Promise<void>;
  /** How many core crashes were captured. */
  crashCount(): number;
  /**
   * The units preview (web/src/ui/unitPreview.ts): its tick, recorded history,
   * play state, and every unit's state in document order (`thing` is its index
   * in the document); the inspector's rows; the last live edit's report.
   * null when the preview is not running.
   */
  preview(): PreviewSnapshot | null;
  /**
   * The Scripts panel: open, the script shown, the editor's text (typing not
   * yet committed included), the last compile's diagnostics (every script,
   * line and column from 1) and the console's log.
   */
  scriptPanel(): ScriptPanelState;
  /** The Moves panel: the move shown, the selected keys, the playhead, the last simulation and its flags. */
  movePanel(): MovePanelState;
  /** Where the Moves panel's keys, gizmo and points are on the page (client px). */
  moveLocate(): ReturnType<MovePanel["locate"]>;
  /** Reads binary glTF (base64) with three.js's GLTFLoader: its animations' names and sample counts, node names and extras. */
  readGltf(base64: string): Promise<{ animations: { name: string; samples: number[] }[]; nodes: string[]; extras: unknown }>;
  /**
   * Since the last call (for benchmarks): milliseconds from each keystroke in
   * the script editor to its diagnostics shown, and each compile's own time in
   * the script worker.
   */
  scriptTimings(): { diagnostics: number[]; compile: number[] };
  /** Compiles the level's scripts in the page, as the level's pack does when they change (code and bytes too); milliseconds. */
  timeScriptCompile(): number;
}

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
  }
}

export function installTestApi(api: WrightwoodTestApi): void {
  window.wrightwood = api;
}
