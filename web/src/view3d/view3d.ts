// The 3D view: a three.js renderer over LevelScene with an orbit camera (drag to
// orbit, right/middle drag to pan, wheel to dolly) and a first-person walk camera
// driven by a walker state from the core. Clicking a surface reports it to `onPick`.
// (A free-fly camera is not built yet.)

import * as THREE from "three";
import type { LevelDocument } from "../level/types";
import { LevelScene, type Pick } from "./levelScene";

export type CameraMode = "orbit" | "walk";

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

export class View3D {
  readonly scene = new THREE.Scene();
  readonly level = new LevelScene();
  private readonly renderer: THREE.WebGLRenderer;
  private readonly camera = new THREE.PerspectiveCamera(70, 1, 1, 65536);
  private readonly target = new THREE.Vector3();
  private distance = 1024;
  private azimuth = -Math.PI / 2;
  private elevation = 0.9;
  private mode: CameraMode = "orbit";
  private dirty = true;
  private frame = 0;
  /** Called when the user clicks a surface (sector floor, ceiling or wall). */
  onPick: (pick: Pick | undefined) => void = () => {};
  /** Milliseconds the last full or partial rebuild took (for the status line and benchmarks). */
  lastBuildMs = 0;

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, powerPreference: "high-performance" });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene.background = new THREE.Color(0x0f1115);
    this.scene.add(this.level.group);
    this.installInput();
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  /** Shows `doc`; with `touched`, only those sectors (and their neighbours) are rebuilt. */
  setDocument(doc: LevelDocument, touched?: readonly number[]): void {
    const first = this.level.group.children.length === 0;
    const t0 = performance.now();
    this.level.update(doc, touched);
    this.lastBuildMs = performance.now() - t0;
    if (first) this.frameLevel(doc);
    this.invalidate();
  }

  /** Points the orbit camera at the whole level. */
  frameLevel(doc: LevelDocument): void {
    if (doc.vertices.length === 0) return;
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity, floor = 0;
    for (const v of doc.vertices) {
      minX = Math.min(minX, v.x); maxX = Math.max(maxX, v.x);
      minY = Math.min(minY, v.y); maxY = Math.max(maxY, v.y);
    }
    if (doc.sectors.length) floor = doc.sectors[0].floor;
    this.target.set((minX + maxX) / 2, floor, -(minY + maxY) / 2);
    this.distance = Math.max(256, Math.hypot(maxX - minX, maxY - minY) * 0.8);
    this.invalidate();
  }

  setMode(mode: CameraMode): void {
    this.mode = mode;
    this.invalidate();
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

  invalidate(): void {
    this.dirty = true;
    if (!this.frame) this.frame = requestAnimationFrame(() => this.render());
  }

  dispose(): void {
    cancelAnimationFrame(this.frame);
    this.level.dispose();
    this.renderer.dispose();
  }

  private updateCamera(): void {
    if (this.mode !== "orbit") return;
    const e = this.elevation, a = this.azimuth;
    this.camera.position.set(
      this.target.x + this.distance * Math.cos(e) * Math.cos(a),
      this.target.y + this.distance * Math.sin(e),
      this.target.z + this.distance * Math.cos(e) * Math.sin(a),
    );
    this.camera.lookAt(this.target);
  }

  private render(): void {
    this.frame = 0;
    if (!this.dirty) return;
    this.dirty = false;
    this.updateCamera();
    this.renderer.render(this.scene, this.camera);
  }

  private resize(): void {
    const width = Math.max(1, this.canvas.clientWidth), height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }

  private installInput(): void {
    let drag: { x: number; y: number; button: number; moved: boolean } | undefined;
    this.canvas.addEventListener("contextmenu", (event) => event.preventDefault());
    this.canvas.addEventListener("pointerdown", (event) => {
      drag = { x: event.clientX, y: event.clientY, button: event.button, moved: false };
      this.canvas.setPointerCapture(event.pointerId);
    });
    this.canvas.addEventListener("pointermove", (event) => {
      if (!drag || this.mode !== "orbit") return;
      const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
      drag.x = event.clientX;
      drag.y = event.clientY;
      if (drag.button === 0) {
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
      if (drag && !drag.moved && drag.button === 0) this.onPick(this.pickAt(event.clientX, event.clientY));
      drag = undefined;
    });
    this.canvas.addEventListener(
      "wheel",
      (event) => {
        event.preventDefault();
        if (this.mode !== "orbit") return;
        this.distance = Math.max(32, Math.min(60000, this.distance * Math.exp(event.deltaY * 0.0015)));
        this.invalidate();
      },
      { passive: false },
    );
  }
}
