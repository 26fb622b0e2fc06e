// Walk mode: a first-person player dropped into the level. The page keeps the
// walker's state and, about 60 times a second, asks the core in the worker to
// move it (the `walk` request: walls at arm's length, sliding, steps up to 24,
// low ceilings, gravity, portals) — one request in flight at a time, moving by
// the keys held over the time since the last answer. The 3D view shows what
// the walker sees. Edits apply at once: each edit reloads the core's level,
// and the next step runs in it.

import type { WalkerState } from "../core/core";
import type { View3D } from "../views/3d/view3d";

/** Map units per second. */
const SPEED = 320;
/** Radians per second (arrow keys) and per pixel (mouse). */
const TURN_SPEED = 2.6;
const MOUSE_TURN = 0.004;
/** Eye height above the feet, map units. */
export const EYE_HEIGHT = 41;
/** Longest step sent at once, seconds (after a stall, the walker does not jump). */
const MAX_STEP = 0.1;

export interface WalkHost {
  walk(state: WalkerState, dx: number, dy: number, dt: number): Promise<WalkerState>;
  view(): View3D | null;
  /** Called when the walk ends (Escape) or fails. */
  ended(reason: string): void;
}

const KEYS = {
  forward: ["w", "arrowup"],
  back: ["s", "arrowdown"],
  left: ["a"],
  right: ["d"],
  turnLeft: ["arrowleft", "q"],
  turnRight: ["arrowright", "e"],
};

export class WalkMode {
  state: WalkerState | null = null;
  yaw = 0;
  pitch = 0;
  private readonly held = new Set<string>();
  private frame = 0;
  private inFlight = false;
  private last = 0;
  private mouseTurn = 0;

  constructor(
    private readonly host: WalkHost,
    private readonly canvas: HTMLCanvasElement,
  ) {
    let drag: { x: number; y: number } | undefined;
    canvas.addEventListener("pointerdown", (event) => {
      if (!this.state) return;
      drag = { x: event.clientX, y: event.clientY };
      if (canvas.requestPointerLock && document.pointerLockElement !== canvas) {
        try {
          const lock = canvas.requestPointerLock() as unknown;
          if (lock instanceof Promise) lock.catch(() => {});
        } catch {
          // Pointer lock is optional; dragging turns as well.
        }
      }
    });
    canvas.addEventListener("pointermove", (event) => {
      if (!this.state) return;
      if (document.pointerLockElement === canvas) this.turnBy(event.movementX, event.movementY);
      else if (drag && event.buttons) {
        this.turnBy(event.clientX - drag.x, event.clientY - drag.y);
        drag = { x: event.clientX, y: event.clientY };
      }
    });
    canvas.addEventListener("pointerup", () => (drag = undefined));
    window.addEventListener("blur", () => this.held.clear());
  }

  get active(): boolean {
    return this.state !== null;
  }

  start(state: WalkerState, yaw = 0): void {
    this.state = state;
    this.yaw = yaw;
    this.pitch = 0;
    this.held.clear();
    this.last = performance.now();
    this.show();
    cancelAnimationFrame(this.frame);
    this.frame = requestAnimationFrame(() => this.tick());
  }

  stop(): void {
    this.state = null;
    this.held.clear();
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    if (document.pointerLockElement === this.canvas) document.exitPointerLock();
    this.host.view()?.setMode("orbit");
  }

  /** A key went down or up; returns whether walk mode used it. */
  key(key: string, down: boolean): boolean {
    const name = key.toLowerCase();
    if (!Object.values(KEYS).some((list) => list.includes(name))) return false;
    if (down) this.held.add(name);
    else this.held.delete(name);
    return true;
  }

  private turnBy(dx: number, dy: number): void {
    this.mouseTurn += dx;
    this.pitch = Math.max(-1.2, Math.min(1.2, this.pitch - dy * MOUSE_TURN));
  }

  private axis(positive: string[], negative: string[]): number {
    return (positive.some((k) => this.held.has(k)) ? 1 : 0) - (negative.some((k) => this.held.has(k)) ? 1 : 0);
  }

  private tick(): void {
    this.frame = requestAnimationFrame(() => this.tick());
    const state = this.state;
    if (!state || this.inFlight) return;
    const now = performance.now();
    const dt = Math.min(MAX_STEP, (now - this.last) / 1000);
    this.last = now;
    if (dt <= 0) return;
    this.yaw += this.axis(KEYS.turnLeft, KEYS.turnRight) * TURN_SPEED * dt - this.mouseTurn * MOUSE_TURN;
    this.mouseTurn = 0;
    const forward = this.axis(KEYS.forward, KEYS.back);
    const strafe = this.axis(KEYS.right, KEYS.left);
    const length = Math.hypot(forward, strafe) || 1;
    const step = (SPEED * dt) / length;
    const cos = Math.cos(this.yaw),
      sin = Math.sin(this.yaw);
    const dx = (forward * cos + strafe * sin) * step;
    const dy = (forward * sin - strafe * cos) * step;
    this.inFlight = true;
    this.host.walk(state, dx, dy, dt).then(
      (next) => {
        this.inFlight = false;
        if (this.state !== state) return;
        this.state = next;
        this.show();
      },
      (error: Error) => {
        this.inFlight = false;
        if (this.state !== state) return;
        this.stop();
        this.host.ended(`Walking stopped: ${error.message}.`);
      },
    );
  }

  private show(): void {
    const state = this.state;
    if (!state) return;
    this.host.view()?.setWalkView({ x: state.x, y: state.y, eye: state.feet + EYE_HEIGHT, yaw: this.yaw, pitch: this.pitch });
  }
}
