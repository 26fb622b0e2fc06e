// The free-fly camera of the 3D view (as TrenchBroom's): a position and a
// view direction (yaw, pitch), moved by held keys — W/S along the view,
// A/D sideways, Q/E down and up — at a speed the wheel changes and Shift
// quadruples, and turned by dragging the mouse. No DOM and no three.js here:
// the view feeds it keys, drags and frame times and reads the pose.

/** Map coordinates: x, y on the plan, z the height. */
export interface FlyPose {
  x: number;
  y: number;
  z: number;
  /** Radians counter-clockwise from +x on the plan. */
  yaw: number;
  /** Radians, up positive, within ±MAX_PITCH. */
  pitch: number;
}

const MAX_PITCH = 1.55;
const MOVE_KEYS = new Set(["w", "a", "s", "d", "q", "e"]);

export class FlyCamera {
  pose: FlyPose = { x: 0, y: 0, z: 0, yaw: 0, pitch: 0 };
  /** Map units per second before Shift. */
  speed = 512;
  private readonly held = new Set<string>();
  private fast = false;

  /** Whether a movement key is held (the view keeps animating while one is). */
  get moving(): boolean {
    return this.held.size > 0;
  }

  /** A key went down or up; returns whether it is one of the camera's. */
  /** Whether the fly camera moves with `key` (W A S D Q E, any case). */
  static movesWith(key: string): boolean {
    return MOVE_KEYS.has(key.length === 1 ? key.toLowerCase() : key);
  }

  key(key: string, down: boolean, shift: boolean): boolean {
    this.fast = shift;
    const k = key.length === 1 ? key.toLowerCase() : key;
    if (k === "Shift") return true;
    if (!MOVE_KEYS.has(k)) return false;
    if (down) this.held.add(k);
    else this.held.delete(k);
    return true;
  }

  /** Forgets held keys (focus left the view). */
  release(): void {
    this.held.clear();
  }

  /** Turns the view by a mouse drag of (dx, dy) pixels. */
  look(dx: number, dy: number): void {
    this.pose.yaw -= dx * 0.004;
    this.pose.pitch = Math.max(-MAX_PITCH, Math.min(MAX_PITCH, this.pose.pitch - dy * 0.004));
  }

  /** The wheel: faster forwards (negative deltaY), slower backwards. */
  wheel(deltaY: number): void {
    this.speed = Math.max(16, Math.min(16384, this.speed * Math.exp(-deltaY * 0.0015)));
  }

  /** Advances by `seconds` with the keys held now. */
  step(seconds: number): void {
    const p = this.pose;
    const along = (this.held.has("w") ? 1 : 0) - (this.held.has("s") ? 1 : 0);
    const side = (this.held.has("d") ? 1 : 0) - (this.held.has("a") ? 1 : 0);
    const rise = (this.held.has("e") ? 1 : 0) - (this.held.has("q") ? 1 : 0);
    const distance = this.speed * (this.fast ? 4 : 1) * Math.min(seconds, 0.1);
    const cosPitch = Math.cos(p.pitch);
    p.x += distance * (along * Math.cos(p.yaw) * cosPitch + side * Math.sin(p.yaw));
    p.y += distance * (along * Math.sin(p.yaw) * cosPitch - side * Math.cos(p.yaw));
    p.z += distance * (along * Math.sin(p.pitch) + rise);
  }

  /** The unit view direction in map coordinates. */
  direction(): { x: number; y: number; z: number } {
    const { yaw, pitch } = this.pose;
    return { x: Math.cos(yaw) * Math.cos(pitch), y: Math.sin(yaw) * Math.cos(pitch), z: Math.sin(pitch) };
  }

  /** Places the camera at `eye` looking at `target` (map coordinates). */
  lookFrom(eye: { x: number; y: number; z: number }, target: { x: number; y: number; z: number }): void {
    const dx = target.x - eye.x,
      dy = target.y - eye.y,
      dz = target.z - eye.z;
    this.pose = { ...eye, yaw: Math.atan2(dy, dx), pitch: Math.max(-MAX_PITCH, Math.min(MAX_PITCH, Math.atan2(dz, Math.hypot(dx, dy)))) };
  }
}
