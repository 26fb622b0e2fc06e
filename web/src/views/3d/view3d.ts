// The 3D view: a three.js renderer over LevelScene with an orbit camera (drag to
// orbit, right/middle drag to pan, wheel to dolly), a free-fly camera (F toggles
// it while the view has focus; see flyCamera.ts) and a first-person walk camera
// driven by a walker state from the core. Clicking a surface reports it to `onPick`;
// the owner's `surfaceHooks` get the keys pressed over a surface, a right-click
// on one, and a Ctrl+drag on a wall (texture alignment, ui/textureEditing.ts).
// Units are one instanced mesh over the level (unitInstances.ts), placed by the owner.

import { changedSectors, movedHeights, withMovedHeights, type MovedHeights } from "./movedSurfaces";
import * as THREE from "three";
import { createRenderer } from "./renderer";
import type { LevelDocument } from "../../level/types";
import { FlyCamera } from "./flyCamera";
import { LevelScene, type Pick } from "./levelScene";
import { MeshWorkerClient } from "./meshClient";
import { UnitInstances, type UnitWriter } from "./unitInstances";
import { UnitCharacters } from "./unitCharacters";
import { cancelFrame, requestFrame } from "../frameLoop";
import { scriptClock } from "../perf";

export type CameraMode = "orbit" | "fly" | "walk";

export interface WalkView {
  x: number;
  y: number;
  /** Eye height above the map's zero, map units. */
  eye: number;
  /** Facing, radians counter-clockwise from +x. */
  yaw: number;
  /** Radians, up positive. */
  pitch: number;
}

/** What the owner does with surfaces under the pointer (texture editing); each returns whether it took the event. */
export interface SurfaceHooks {
  /** A key pressed while the view has focus (before the camera's keys in orbit mode). */
  key(event: KeyboardEvent): boolean;
  /** A right-click that did not pan, at page coordinates. */
  menu(pick: Pick, at: { x: number; y: number }): void;
  /** A Ctrl+left press on a surface: true starts a drag. */
  dragStart(pick: Pick): boolean;
  /** The drag so far, in texels at the surface (x right, y down on screen). */
  dragMove(dx: number, dy: number): void;
  dragEnd(commit: boolean): void;
}

export class View3D {
  readonly scene = new THREE.Scene();
  private readonly meshWorker = new MeshWorkerClient();
  readonly level = new LevelScene((job) => this.meshWorker.build(job));
  readonly units = new UnitInstances();
  readonly characters = new UnitCharacters();
  private readonly renderer: THREE.WebGLRenderer;
  private readonly camera = new THREE.PerspectiveCamera(70, 1, 1, 65536);
  private readonly target = new THREE.Vector3();
  private distance = 1024;
  /** The orbit camera's farthest distance (see setFarthest). */
  private farthest = 60000;
  /** From the south (map y below the target), looking north: the same way up as the plan, west on the left. */
  private azimuth = Math.PI / 2;
  private elevation = 0.9;
  private mode: CameraMode = "orbit";
  private readonly fly = new FlyCamera();
  private lastFrameTime = 0;
  private dirty = true;
  /** Called when the user clicks a surface (sector floor, ceiling or wall). */
  onPick: (pick: Pick | undefined) => void = () => {};
  /** Texture editing on the surface under the pointer; none until the owner sets them. */
  surfaceHooks: SurfaceHooks | null = null;
  /** The pointer over the canvas (client coordinates), null when it is elsewhere. */
  private pointer: { x: number; y: number } | null = null;
  /** Milliseconds the last full or partial rebuild took (for the status line and benchmarks). */
  lastBuildMs = 0;
  /** performance.now() when the mesh worker's last sector arrived (for the benchmark), 0 before. */
  meshArrivedAt = 0;
  /** Draw calls of the last rendered frame (one per sector mesh, one for all units). */
  lastDrawCalls = 0;
  /** The document shown, the moved surfaces of the running world and their heights by sector. */
  private doc: LevelDocument | null = null;
  private drawn: LevelDocument | null = null;
  private surfaces = new Float64Array(0);
  private lights = new Float64Array(0);
  private moved: MovedHeights = new Map();

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.renderer = createRenderer(canvas);
    this.scene.background = new THREE.Color(0x0f1115);
    this.scene.add(this.level.group);
    this.scene.add(this.units.group);
    this.scene.add(this.characters.group);
    this.level.onChange = () => {
      this.meshArrivedAt = performance.now();
      this.invalidate();
    };
    this.installInput();
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  /** Shows `doc`; with `touched`, only those sectors (and their neighbours) are rebuilt. */
  setDocument(doc: LevelDocument, touched?: readonly number[]): void {
    const first = this.level.group.children.length === 0;
    const t0 = performance.now();
    this.doc = doc;
    this.moved = movedHeights(this.surfaces, doc.sectors.length, this.lights);
    this.drawn = withMovedHeights(doc, this.moved);
    this.level.update(this.drawn, touched);
    this.lastBuildMs = performance.now() - t0;
    if (first) this.frameLevel(doc);
    this.invalidate();
  }

  /** Tints the selected sectors (the plan's selection) from the next frame on. */
  highlight(sectors: readonly number[]): void {
    this.level.highlight(sectors);
    this.invalidate();
  }

  /**
   * The surfaces a running world's sector movers have moved and the lights its scripts
   * set (a frame's `surfaces` and `lights`): from now on those sectors are drawn at those
   * heights and lights; the sectors that changed since the last call, and their
   * neighbours (their portal walls), are rebuilt. Cheap when nothing changed (the frames
   * of a world without movers or lights are all empty).
   */
  setMovedSurfaces(surfaces: Float64Array, lights: Float64Array = NO_NUMBERS): void {
    if (sameNumbers(surfaces, this.surfaces) && sameNumbers(lights, this.lights)) return;
    this.surfaces = surfaces.slice();
    this.lights = lights.slice();
    const doc = this.doc;
    if (!doc) return;
    const next = movedHeights(this.surfaces, doc.sectors.length, this.lights);
    const changed = changedSectors(this.moved, next);
    this.moved = next;
    if (changed.length === 0) return;
    this.drawn = withMovedHeights(doc, next);
    this.level.updateHeights(this.drawn, changed);
    this.invalidate();
  }

  /** The document as drawn: its sectors at the heights the running world has moved them to. */
  get drawnDocument(): LevelDocument | null {
    return this.drawn;
  }

  /** Draws the characters of units playing moves (a frame's `characters`) from the next frame on. */
  showCharacters(records: Float64Array): void {
    if (records.length === 0 && this.characters.count === 0) return;
    this.characters.update(records);
    this.invalidate();
  }

  /** Draws up to `count` units written by `write` (see unitPlacement.ts) from the next frame on. */
  showUnits(count: number, write: UnitWriter): void {
    this.units.show(count, write);
    this.invalidate();
  }

  /** Points the orbit camera at the whole level. */
  frameLevel(doc: LevelDocument): void {
    if (doc.vertices.length === 0) return;
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity,
      floor = 0;
    for (const v of doc.vertices) {
      minX = Math.min(minX, v.x);
      maxX = Math.max(maxX, v.x);
      minY = Math.min(minY, v.y);
      maxY = Math.max(maxY, v.y);
    }
    if (doc.sectors.length) floor = doc.sectors[0].floor;
    this.target.set((minX + maxX) / 2, floor, -(minY + maxY) / 2);
    this.distance = Math.max(256, Math.hypot(maxX - minX, maxY - minY) * 0.8);
    this.setFarthest(this.distance);
    this.invalidate();
  }

  /**
   * Sets the orbit camera's farthest distance, and the far plane beyond it: a
   * level can be 2^21 units across, and one framed from farther than the far
   * plane would show nothing.
   */
  private setFarthest(distance: number): void {
    this.farthest = Math.max(60000, distance);
    this.camera.far = Math.max(65536, 2.5 * this.farthest);
    this.camera.updateProjectionMatrix();
  }

  setMode(mode: CameraMode): void {
    if (mode === "fly" && this.mode === "orbit") {
      // Take off from where the orbit camera is, looking where it looked.
      this.updateCamera();
      const p = this.camera.position;
      this.fly.lookFrom({ x: p.x, y: -p.z, z: p.y }, { x: this.target.x, y: -this.target.z, z: this.target.y });
    } else if (mode === "orbit" && this.mode === "fly") {
      // Orbit from where the fly camera is, about a point ahead of it (looking down at least a little).
      const { x, y, z, yaw, pitch } = this.fly.pose;
      this.azimuth = Math.PI - yaw;
      this.elevation = Math.max(0.05, Math.min(1.55, -pitch));
      const e = this.elevation,
        a = this.azimuth;
      this.target.set(x - this.distance * Math.cos(e) * Math.cos(a), z - this.distance * Math.sin(e), -y - this.distance * Math.cos(e) * Math.sin(a));
    }
    if (mode !== "fly") this.fly.release();
    this.mode = mode;
    this.invalidate();
  }

  get cameraMode(): CameraMode {
    return this.mode;
  }

  /** The camera's position in map coordinates (z is the height). */
  cameraPosition(): { x: number; y: number; z: number } {
    this.updateCamera();
    const p = this.camera.position;
    return { x: p.x, y: -p.z, z: p.y };
  }

  /** First-person camera for walk mode. */
  setWalkView(view: WalkView): void {
    this.mode = "walk";
    this.camera.position.set(view.x, view.eye, -view.y);
    const dir = new THREE.Vector3(Math.cos(view.yaw) * Math.cos(view.pitch), Math.sin(view.pitch), -Math.sin(view.yaw) * Math.cos(view.pitch));
    this.camera.lookAt(this.camera.position.clone().add(dir));
    this.invalidate();
  }

  /** The surface under a canvas-relative pixel. */
  pickAt(clientX: number, clientY: number): Pick | undefined {
    const rect = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const raycaster = new THREE.Raycaster();
    this.updateCamera();
    raycaster.setFromCamera(ndc, this.camera);
    return this.level.pick(raycaster);
  }

  /** Puts the fly camera at `eye` looking at `target` (map coordinates, z the height). */
  lookFrom(eye: { x: number; y: number; z: number }, target: { x: number; y: number; z: number }): void {
    if (this.mode === "walk") return;
    this.mode = "fly";
    this.fly.lookFrom(eye, target);
    this.invalidate();
  }

  /** The surface under the pointer, if it is over the view. */
  pickUnderPointer(): Pick | undefined {
    return this.pointer ? this.pickAt(this.pointer.x, this.pointer.y) : undefined;
  }

  /**
   * Map units per screen pixel at a point of the scene (map coordinates), for
   * a drag that moves a texture with the pointer: the view-space depth of the
   * point times the projection's spread.
   */
  unitsPerPixel(point: { x: number; y: number; height: number }): number {
    this.updateCamera();
    const forward = new THREE.Vector3();
    this.camera.getWorldDirection(forward);
    const depth = new THREE.Vector3(point.x, point.height, -point.y).sub(this.camera.position).dot(forward);
    return (2 * Math.max(1, depth) * Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2))) / Math.max(1, this.canvas.clientHeight);
  }

  invalidate(): void {
    this.dirty = true;
    requestFrame(this, this.renderFrame);
  }

  dispose(): void {
    cancelFrame(this);
    this.level.dispose();
    this.meshWorker.dispose();
    this.units.dispose();
    this.renderer.dispose();
  }

  private updateCamera(): void {
    if (this.mode === "fly") {
      const { x, y, z } = this.fly.pose;
      const d = this.fly.direction();
      this.camera.position.set(x, z, -y);
      this.camera.lookAt(x + d.x, z + d.z, -(y + d.y));
      return;
    }
    if (this.mode !== "orbit") return;
    const e = this.elevation,
      a = this.azimuth;
    this.camera.position.set(
      this.target.x + this.distance * Math.cos(e) * Math.cos(a),
      this.target.y + this.distance * Math.sin(e),
      this.target.z + this.distance * Math.cos(e) * Math.sin(a),
    );
    this.camera.lookAt(this.target);
  }

  private readonly renderFrame = () => scriptClock.time(() => this.render());

  private render(): void {
    const now = performance.now();
    if (this.mode === "fly" && this.fly.moving) {
      this.fly.step(this.lastFrameTime ? (now - this.lastFrameTime) / 1000 : 1 / 60);
      this.lastFrameTime = now;
      this.invalidate();
    } else {
      this.lastFrameTime = 0;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.updateCamera();
    this.level.cullFlats(this.camera.position.y);
    this.level.setDistanceLight(this.cameraMode !== "orbit");
    this.units.prepare(this.camera, this.renderer.getContext().drawingBufferHeight);
    this.renderer.render(this.scene, this.camera);
    this.lastDrawCalls = this.renderer.info.render.calls;
  }

  /**
   * Draws a frame now and reads it back: the RGB of every `step`-th pixel in
   * each direction, rows from the bottom (what the user sees, for tests).
   */
  samplePixels(step: number): number[] {
    this.dirty = true;
    this.render();
    const gl = this.renderer.getContext();
    const width = gl.drawingBufferWidth,
      height = gl.drawingBufferHeight;
    const data = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    const out: number[] = [];
    for (let y = 0; y < height; y += step)
      for (let x = 0; x < width; x += step) out.push(data[(y * width + x) * 4], data[(y * width + x) * 4 + 1], data[(y * width + x) * 4 + 2]);
    return out;
  }

  private resize(): void {
    const width = Math.max(1, this.canvas.clientWidth),
      height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  private installInput(): void {
    let drag: { x: number; y: number; button: number; moved: boolean } | undefined;
    /** A texture drag: where it started and texels per pixel there. */
    let align: { x: number; y: number; scale: number } | undefined;
    this.canvas.addEventListener("contextmenu", (event) => event.preventDefault());
    // Keys reach the view when it has focus (a click gives it); the fly keys stop there, so the editor's letter keys do not fire.
    if (!this.canvas.hasAttribute("tabindex")) this.canvas.tabIndex = 0;
    const onKey = (event: KeyboardEvent, down: boolean) => {
      const flying = this.mode === "fly" && FlyCamera.movesWith(event.key) && !event.ctrlKey;
      if (down && !flying && this.mode !== "walk" && this.surfaceHooks?.key(event)) {
        event.preventDefault();
        event.stopPropagation();
        return;
      }
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      if (down && (event.key === "f" || event.key === "F") && this.mode !== "walk") {
        this.setMode(this.mode === "fly" ? "orbit" : "fly");
      } else if (this.mode !== "fly" || !this.fly.key(event.key, down, event.shiftKey)) {
        return;
      }
      event.preventDefault();
      event.stopPropagation();
      this.invalidate();
    };
    this.canvas.addEventListener("keydown", (event) => onKey(event, true));
    this.canvas.addEventListener("keyup", (event) => onKey(event, false));
    this.canvas.addEventListener("blur", () => this.fly.release());
    this.canvas.addEventListener("pointerdown", (event) => {
      this.canvas.setPointerCapture(event.pointerId);
      this.canvas.focus({ preventScroll: true });
      if (event.button === 0 && (event.ctrlKey || event.metaKey) && this.mode !== "walk" && this.surfaceHooks) {
        const pick = this.pickAt(event.clientX, event.clientY);
        if (pick && this.surfaceHooks.dragStart(pick)) {
          align = { x: event.clientX, y: event.clientY, scale: this.unitsPerPixel(pick.point) };
          return;
        }
      }
      drag = { x: event.clientX, y: event.clientY, button: event.button, moved: false };
    });
    this.canvas.addEventListener("pointerleave", (event) => {
      // Left for a dialog opened over the view (the texture browser, a menu): the pointer is still over the same surface.
      const box = this.canvas.getBoundingClientRect();
      const over = event.clientX >= box.left && event.clientX < box.right && event.clientY >= box.top && event.clientY < box.bottom;
      if (!over) this.pointer = null;
    });
    this.canvas.addEventListener("pointercancel", () => {
      if (align) this.surfaceHooks?.dragEnd(false);
      align = undefined;
      drag = undefined;
    });
    this.canvas.addEventListener("pointermove", (event) => {
      this.pointer = { x: event.clientX, y: event.clientY };
      if (align) {
        this.surfaceHooks?.dragMove((event.clientX - align.x) * align.scale, (event.clientY - align.y) * align.scale);
        return;
      }
      if (!drag || this.mode === "walk") return;
      const dx = event.clientX - drag.x,
        dy = event.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      drag.x = event.clientX;
      drag.y = event.clientY;
      if (this.mode === "fly") {
        this.fly.look(dx, dy);
      } else if (drag.button === 0) {
        this.azimuth += dx * 0.008;
        this.elevation = Math.max(0.05, Math.min(1.55, this.elevation + dy * 0.008));
      } else {
        // Pan in the ground plane, scaled so the point under the cursor follows it.
        const scale = this.distance / this.canvas.clientHeight;
        const right = new THREE.Vector3(-Math.sin(this.azimuth), 0, Math.cos(this.azimuth));
        const forward = new THREE.Vector3(-Math.cos(this.azimuth), 0, -Math.sin(this.azimuth));
        this.target.addScaledVector(right, -dx * scale).addScaledVector(forward, dy * scale);
      }
      this.invalidate();
    });
    this.canvas.addEventListener("pointerup", (event) => {
      if (align) {
        align = undefined;
        this.surfaceHooks?.dragEnd(true);
        return;
      }
      if (drag && !drag.moved && drag.button === 0) this.onPick(this.pickAt(event.clientX, event.clientY));
      if (drag && !drag.moved && drag.button === 2 && this.mode !== "walk") {
        const pick = this.pickAt(event.clientX, event.clientY);
        if (pick) this.surfaceHooks?.menu(pick, { x: event.clientX, y: event.clientY });
      }
      drag = undefined;
    });
    this.canvas.addEventListener(
      "wheel",
      (event) => {
        event.preventDefault();
        if (this.mode === "fly") return this.fly.wheel(event.deltaY);
        if (this.mode !== "orbit") return;
        this.distance = Math.max(32, Math.min(this.farthest, this.distance * Math.exp(event.deltaY * 0.0015)));
        this.invalidate();
      },
      { passive: false },
    );
  }
}

const NO_NUMBERS = new Float64Array(0);

function sameNumbers(a: Float64Array, b: Float64Array): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
