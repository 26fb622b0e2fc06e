// The move view (docs/moves.md): the simulated swordsman and a dummy opponent on
// a floor, drawn from one frame of a move's re-simulation; the targets of the
// tracks, their paths, the sword tip's trail coloured by speed, and a heat map
// of the joints' effort on the bodies, and the intent: the pose the IK asks for,
// as a translucent ghost over the simulated body. A gizmo (three.js TransformControls) on
// the selected key drags its target; the panel turns the drag into an edit.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";
import type { MovePointTrackName } from "../../level/types";
import { CharacterJoint, CharacterPart, MOVE_FRAME_STRIDE, MoveFrameField, type BodyShape, type MoveSimulation } from "../../core/moves";
import { actualPoint, targetPoint } from "../../moves/outcome";
import { cancelFrame, requestFrame } from "../frameLoop";
import { scriptClock } from "../perf";
import { createRenderer } from "../3d/renderer";
import { partMesh } from "../3d/characterParts";

export const TRACK_COLOURS: Record<MovePointTrackName, number> = { rightHand: 0x4aa3ff, leftHand: 0x52d17c, swordTip: 0xffa53d };
const POINT_TRACKS: MovePointTrackName[] = ["rightHand", "leftHand", "swordTip"];

/** The joint whose drive moves each part (its effort tints the part), -1 for none. */
const DRIVING_JOINT: number[] = (() => {
  const j = new Array<number>(CharacterPart.Count).fill(-1);
  const pairs: [number, number][] = [
    [CharacterPart.Spine, CharacterJoint.Spine],
    [CharacterPart.Chest, CharacterJoint.Chest],
    [CharacterPart.Head, CharacterJoint.Neck],
    [CharacterPart.UpperArmR, CharacterJoint.ShoulderR],
    [CharacterPart.ForearmR, CharacterJoint.ElbowR],
    [CharacterPart.HandR, CharacterJoint.WristR],
    [CharacterPart.UpperArmL, CharacterJoint.ShoulderL],
    [CharacterPart.ForearmL, CharacterJoint.ElbowL],
    [CharacterPart.HandL, CharacterJoint.WristL],
    [CharacterPart.ThighR, CharacterJoint.HipR],
    [CharacterPart.ShinR, CharacterJoint.KneeR],
    [CharacterPart.FootR, CharacterJoint.AnkleR],
    [CharacterPart.ThighL, CharacterJoint.HipL],
    [CharacterPart.ShinL, CharacterJoint.KneeL],
    [CharacterPart.FootL, CharacterJoint.AnkleL],
  ];
  for (const [part, joint] of pairs) j[part] = joint;
  return j;
})();

const BODY = new THREE.Color(0xc9b79c);
const SWORD = new THREE.Color(0xdfe6ee);
const STRAINED = new THREE.Color(0xff3b30);
const OPPONENT = new THREE.Color(0x8a8f98);
const GHOST = new THREE.Color(0x9fd8ff);

/** A figure: one mesh per part, placed from a frame's body records. */
class Figure {
  readonly group = new THREE.Group();
  readonly meshes: THREE.Mesh[];

  constructor(
    shapes: BodyShape[],
    private readonly base: (part: number) => THREE.Color,
  ) {
    this.meshes = shapes.map((s, part) => partMesh(s, base(part)));
    for (const m of this.meshes) this.group.add(m);
  }

  place(frame: Float32Array, at: number, effort: Float32Array | null): void {
    this.meshes.forEach((mesh, part) => {
      const o = at + 7 * part;
      mesh.position.set(frame[o], frame[o + 1], frame[o + 2]);
      mesh.quaternion.set(frame[o + 3], frame[o + 4], frame[o + 5], frame[o + 6]);
      const material = mesh.material as THREE.MeshStandardMaterial;
      const joint = DRIVING_JOINT[part];
      const strain = effort && joint >= 0 ? effort[joint] : 0;
      material.color.copy(this.base(part)).lerp(STRAINED, Math.min(1, strain));
    });
  }

  dispose(): void {
    for (const m of this.meshes) {
      m.geometry.dispose();
      (m.material as THREE.Material).dispose();
    }
  }
}

/** A selected key's gizmo: where it is and the pelvis frame that turns world points into key points. */
export interface KeyHandle {
  track: MovePointTrackName;
  /** The key's frame (the tick nearest its time). */
  tick: number;
}

export class MoveScene {
  private readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
  private readonly orbit: OrbitControls;
  private readonly gizmo: TransformControls;
  private readonly handle = new THREE.Object3D();
  private hero: Figure | null = null;
  /** The intent: the pose the drives ask for (the IK's), translucent beside the simulated body. */
  private ghost: Figure | null = null;
  private ghostShown = true;
  private shapes: BodyShape[] | null = null;
  private opponent: Figure | null = null;
  private readonly targets = new Map<MovePointTrackName, THREE.Mesh>();
  private readonly paths = new THREE.Group();
  /**
   * The paths' materials, made once: each edit draws new paths, and a material
   * made and disposed with them had its shader program compiled again every
   * time (about 7 ms a simulation shown, with SwiftShader).
   */
  private readonly pathMaterials = new Map(
    POINT_TRACKS.map((track) => [track, new THREE.LineDashedMaterial({ color: TRACK_COLOURS[track], dashSize: 0.04, gapSize: 0.03 })]),
  );
  private readonly trailMaterial = new THREE.LineBasicMaterial({ vertexColors: true });
  private sim: MoveSimulation | null = null;
  private tick = 0;
  private keyHandle: KeyHandle | null = null;
  /** The simulation and tick the figures were last placed for, and the simulation the key handle was placed on. */
  private shown: { sim: MoveSimulation; tick: number } | null = null;
  private handleFor: MoveSimulation | null = null;
  private dragging = false;
  /** A drag of the gizmo moved the key's target to `at` (pelvis frame, m); `done` at release. */
  onKeyDrag: (at: [number, number, number], done: boolean) => void = () => {};

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.renderer = createRenderer(canvas);
    this.scene.background = new THREE.Color(0x14171c);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.2, -4.8, 2.0);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(6, 12, 0x3a4250, 0x262b33);
    grid.rotateX(Math.PI / 2);
    this.scene.add(grid);
    for (const track of POINT_TRACKS) {
      const sphere = new THREE.Mesh(new THREE.SphereGeometry(0.035, 12, 8), new THREE.MeshBasicMaterial({ color: TRACK_COLOURS[track] }));
      sphere.visible = false;
      this.targets.set(track, sphere);
      this.scene.add(sphere);
    }
    this.scene.add(this.paths);
    this.scene.add(this.handle);
    this.orbit = new OrbitControls(this.camera, canvas);
    this.orbit.target.set(0.65, 0, 1.1);
    this.orbit.addEventListener("change", () => this.invalidate());
    this.gizmo = new TransformControls(this.camera, canvas);
    this.gizmo.setSize(0.8);
    this.gizmo.attach(this.handle);
    this.gizmo.enabled = false;
    this.gizmo.getHelper().visible = false;
    this.scene.add(this.gizmo.getHelper());
    this.gizmo.addEventListener("dragging-changed", (event) => {
      this.dragging = Boolean(event.value);
      this.orbit.enabled = !this.dragging;
      if (!this.dragging) this.emitDrag(true);
    });
    this.gizmo.addEventListener("objectChange", () => {
      if (this.dragging) this.emitDrag(false);
    });
    this.gizmo.addEventListener("change", () => this.invalidate());
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  /** The character's (and the opponent's) shapes: called when the character changes. */
  setShapes(shapes: BodyShape[], opponent: boolean): void {
    this.shapes = shapes;
    for (const f of [this.hero, this.ghost, this.opponent]) {
      if (f) {
        this.scene.remove(f.group);
        f.dispose();
      }
    }
    this.hero = new Figure(shapes, (part) => (part === CharacterPart.Sword ? SWORD : BODY));
    this.scene.add(this.hero.group);
    this.ghost = new Figure(shapes, () => GHOST);
    for (const mesh of this.ghost.meshes) {
      const material = mesh.material as THREE.MeshStandardMaterial;
      material.transparent = true;
      material.opacity = 0.28;
      material.depthWrite = false;
    }
    this.ghost.group.visible = this.ghostShown;
    this.scene.add(this.ghost.group);
    this.opponent = opponent ? new Figure(shapes, (part) => (part === CharacterPart.Sword ? SWORD : OPPONENT)) : null;
    if (this.opponent) this.scene.add(this.opponent.group);
    this.shown = null; // new figures: placed and drawn whatever the tick
    this.showTick(this.tick);
  }

  /** A new re-simulation: its paths, and the frame at the current tick. */
  setSimulation(sim: MoveSimulation): void {
    this.sim = sim;
    this.rebuildPaths();
    this.showTick(Math.min(this.tick, sim.ticks));
  }

  /** Shows the frame of `tick`. */
  showTick(tick: number): void {
    this.tick = tick;
    const sim = this.sim;
    if (!sim || !this.hero) return this.invalidate();
    // Already shown: an edit redraws the panel's views before its outcome comes, and a frame of
    // this view costs the page about 10 ms on a software renderer (it is copied back each time).
    if (this.shown?.sim === sim && this.shown.tick === tick) return;
    this.shown = { sim, tick };
    const f = this.frame(tick);
    this.hero.place(f, MoveFrameField.Bodies, f.subarray(MoveFrameField.Effort));
    this.ghost?.place(f, MoveFrameField.Intent, null);
    this.opponent?.place(f, MoveFrameField.Opponent, null);
    for (const track of POINT_TRACKS) {
      const sphere = this.targets.get(track)!;
      const target = targetPoint(f, track);
      sphere.visible = target !== null;
      if (target) sphere.position.set(...target);
    }
    this.placeHandle();
    this.invalidate();
  }

  /** Shows or hides the intent ghost. */
  setGhostShown(shown: boolean): void {
    this.ghostShown = shown;
    if (this.ghost) this.ghost.group.visible = shown;
    this.invalidate();
  }

  /** Whether the ghost is drawn now (the test API). */
  get ghostVisible(): boolean {
    return this.ghost?.group.visible ?? false;
  }

  /** Puts the gizmo on a key (null: none). */
  setKeyHandle(handle: KeyHandle | null): void {
    const same = handle?.track === this.keyHandle?.track && handle?.tick === this.keyHandle?.tick && this.handleFor === this.sim;
    if (same) return; // it stands where it stood (see showTick)
    this.handleFor = this.sim;
    this.keyHandle = handle;
    this.gizmo.enabled = handle !== null;
    this.gizmo.getHelper().visible = handle !== null;
    this.placeHandle();
    this.invalidate();
  }

  /** Screen position (CSS px in the canvas) of a world point, for tests and hit markers. */
  project(point: readonly number[]): { x: number; y: number } {
    const v = new THREE.Vector3(point[0], point[1], point[2]).project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: ((v.x + 1) / 2) * r.width, y: ((1 - v.y) / 2) * r.height };
  }

  /** The gizmo's world position (the selected key's target), or null. */
  handlePosition(): [number, number, number] | null {
    return this.keyHandle ? [this.handle.position.x, this.handle.position.y, this.handle.position.z] : null;
  }

  /** The actual point of a track at `tick` (world, m). */
  actualAt(tick: number, track: MovePointTrackName): [number, number, number] | null {
    return this.sim ? actualPoint(this.frame(Math.min(tick, this.sim.ticks)), track) : null;
  }

  /** The ghost's sword tip at `tick` (world, m): the end of the sword capsule (its local z) in the intent pose. */
  intentTipAt(tick: number): [number, number, number] | null {
    const shape = this.shapes?.[CharacterPart.Sword];
    if (!this.sim || !shape) return null;
    const f = this.frame(Math.min(tick, this.sim.ticks));
    const o = MoveFrameField.Intent + 7 * CharacterPart.Sword;
    const end = new THREE.Vector3(shape.offset[0], shape.offset[1], shape.offset[2] + shape.halfLength).applyQuaternion(
      new THREE.Quaternion(f[o + 3], f[o + 4], f[o + 5], f[o + 6]),
    );
    return [f[o] + end.x, f[o + 1] + end.y, f[o + 2] + end.z];
  }

  /** A track's target at `tick` (world, m), null when off then. */
  targetAt(tick: number, track: MovePointTrackName): [number, number, number] | null {
    return this.sim ? targetPoint(this.frame(Math.min(tick, this.sim.ticks)), track) : null;
  }

  /** A world point in the pelvis frame of `tick` (m, rounded to a millimetre): what a key stores. */
  toPelvisFrame(point: readonly number[], tick: number): [number, number, number] {
    const f = this.frame(Math.min(tick, this.sim!.ticks));
    const o = MoveFrameField.Bodies + 7 * CharacterPart.Pelvis;
    const rotation = new THREE.Quaternion(f[o + 3], f[o + 4], f[o + 5], f[o + 6]).invert();
    const local = new THREE.Vector3(point[0] - f[o], point[1] - f[o + 1], point[2] - f[o + 2]).applyQuaternion(rotation);
    const round = (v: number) => Math.round(v * 1000) / 1000;
    return [round(local.x), round(local.y), round(local.z)];
  }

  /** Draws in the page's next frame pass (views/frameLoop.ts). */
  invalidate(): void {
    requestFrame(this, this.renderNow);
  }

  private readonly renderNow = () => scriptClock.time(() => this.render());

  /** Draws now (tests read pixels after). */
  render(): void {
    cancelFrame(this);
    this.renderer.render(this.scene, this.camera);
  }

  private frame(tick: number): Float32Array {
    return this.sim!.frames.subarray(tick * MOVE_FRAME_STRIDE, (tick + 1) * MOVE_FRAME_STRIDE);
  }

  private placeHandle(): void {
    if (!this.keyHandle || this.dragging) return;
    const target = this.targetAt(this.keyHandle.tick, this.keyHandle.track);
    if (target) this.handle.position.set(...target);
  }

  /** The gizmo's position in the pelvis frame of the key's tick. */
  private emitDrag(done: boolean): void {
    if (!this.keyHandle || !this.sim) return;
    const p = this.handle.position;
    this.onKeyDrag(this.toPelvisFrame([p.x, p.y, p.z], this.keyHandle.tick), done);
  }

  private rebuildPaths(): void {
    for (const child of [...this.paths.children]) {
      this.paths.remove(child);
      (child as THREE.Line).geometry.dispose();
    }
    const sim = this.sim!;
    for (const track of POINT_TRACKS) {
      const points: number[] = [];
      for (let tick = 0; tick <= sim.ticks; tick++) {
        const target = targetPoint(this.frame(tick), track);
        if (target) points.push(...target);
      }
      if (points.length < 6) continue;
      const geometry = new THREE.BufferGeometry().setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
      const line = new THREE.Line(geometry, this.pathMaterials.get(track));
      line.computeLineDistances();
      this.paths.add(line);
    }
    // The tip's trail: blue when slow, white-hot at the fastest.
    const positions: number[] = [];
    const colours: number[] = [];
    let fastest = 1e-6;
    for (let tick = 0; tick <= sim.ticks; tick++) fastest = Math.max(fastest, this.frame(tick)[MoveFrameField.TipSpeed]);
    const slow = new THREE.Color(0x2b6cff);
    const fast = new THREE.Color(0xfff2c0);
    const c = new THREE.Color();
    for (let tick = 0; tick <= sim.ticks; tick++) {
      const f = this.frame(tick);
      positions.push(f[MoveFrameField.Tip], f[MoveFrameField.Tip + 1], f[MoveFrameField.Tip + 2]);
      c.copy(slow).lerp(fast, f[MoveFrameField.TipSpeed] / fastest);
      colours.push(c.r, c.g, c.b);
    }
    const trail = new THREE.BufferGeometry()
      .setAttribute("position", new THREE.Float32BufferAttribute(positions, 3))
      .setAttribute("color", new THREE.Float32BufferAttribute(colours, 3));
    this.paths.add(new THREE.Line(trail, this.trailMaterial));
  }

  private resize(): void {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.invalidate();
  }
}
