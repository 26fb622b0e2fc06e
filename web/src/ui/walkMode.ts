// Walk mode: a first-person player dropped into the level. The player is a
// body in the engine's world (docs/units.md, "The player"), stepped on the
// engine's fixed tick with the units (walls at arm's length, sliding, steps up
// to 24, low ceilings, gravity, portals; units avoid it, it cannot walk
// through them). The page sends the held keys as the player's input when they
// change (velocity and yaw, held until the next: a key at once, a turn each
// animation frame) and draws the eye between the last two walk frames the
// engine published. Space is use (`walkUse`): the core looks for the edge the
// player faces, as Doom's use key opens a door. Edits apply at once: the engine's
// level is patched, and the next tick runs in it.

import type { PlayerState } from "../core/world";
import { readWalkMirror, WALK_MIRROR_BYTES, type WalkFrame } from "../engine/frames";
import type { View3D } from "../views/3d/view3d";
import { cancelFrame, requestFrame } from "../views/frameLoop";
import { sharedMemory } from "./dom";

/** Map units per second. */
const SPEED = 320;
/** Radians per second (arrow keys) and per pixel (mouse). */
const TURN_SPEED = 2.6;
const MOUSE_TURN = 0.004;
/** Eye height above the feet, map units. */
export const EYE_HEIGHT = 41;
/** Longest turn applied at once, seconds (after a stall, the view does not spin). */
const MAX_STEP = 0.1;
/** The engine's ticks per second (walk frames arrive after batches of them). */
const TICK_RATE = 60;

export interface WalkHost {
  /** Puts the player at (x, y) facing `yaw` in the engine's world; its first state. `mirror`: see WalkMode.mirror. */
  start(x: number, y: number, yaw: number, mirror: SharedArrayBuffer | undefined): Promise<PlayerState>;
  /** The player's move from the next tick on: map units per second, yaw in radians. */
  input(vx: number, vy: number, yaw: number): Promise<unknown>;
  /** The player presses use (a Doom door or switch), on the next tick. */
  use(): Promise<unknown>;
  /** Takes the player out of the world. */
  stop(): void;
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
  use: [" "],
};

export class WalkMode {
  /** The player in the last walk frame (null when not walking). */
  state: PlayerState | null = null;
  yaw = 0;
  pitch = 0;
  private readonly held = new Set<string>();
  private last = 0;
  private mouseTurn = 0;
  /** The last two walk frames' states and when the newer one arrived (the eye is drawn between them). */
  private walkFrame: Omit<WalkFrame, "surfaces" | "lights"> | null = null;
  private frameAt = 0;
  /**
   * The engine's walk mirror (engine/frames.ts), when the page is cross-origin
   * isolated: read each animation frame, so a key's move is drawn in the next
   * frame although the browser runs the worker's message after it. The message
   * still comes (with the surfaces); a frame already read is not applied twice.
   */
  private readonly mirror = sharedMemory(WALK_MIRROR_BYTES);
  /** The newest walk frame applied (WalkFrame.seq). */
  private seq = 0;
  /** The input last sent (sent again only when it changes). */
  private sent = "";
  /** Bumped by each start and stop: answers of an earlier walk are ignored. */
  private generation = 0;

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

  /** Starts walking at (x, y); resolves once the player stands in the engine's world. */
  async start(at: { x: number; y: number }, yaw = 0): Promise<void> {
    const generation = ++this.generation;
    this.yaw = yaw;
    this.pitch = 0;
    this.held.clear();
    this.sent = "";
    this.walkFrame = null;
    this.seq = 0;
    cancelFrame(this);
    let state: PlayerState;
    try {
      state = await this.host.start(at.x, at.y, yaw, this.mirror);
    } catch (error) {
      if (generation === this.generation) this.host.ended(`Walking stopped: ${(error as Error).message}.`);
      return;
    }
    if (generation !== this.generation) return;
    this.state = state;
    this.last = performance.now();
    this.show();
    requestFrame(this, this.frameTick);
  }

  /** A walk frame from the engine (by message, or read from the mirror first). */
  received(frame: Omit<WalkFrame, "surfaces" | "lights">): void {
    if (!this.state || frame.seq <= this.seq) return;
    this.seq = frame.seq;
    this.walkFrame = frame;
    // The eye glides from the previous state from when the engine stepped, not from when the page
    // heard of it: a frame read at once is drawn part of the way already, not a frame late.
    this.frameAt = Math.min(performance.now(), frame.at - performance.timeOrigin);
    this.state = frame.state;
  }

  stop(): void {
    this.generation++;
    if (this.state) this.host.stop();
    this.state = null;
    this.walkFrame = null;
    this.held.clear();
    cancelFrame(this);
    if (document.pointerLockElement === this.canvas) document.exitPointerLock();
    this.host.view()?.setMode("orbit");
  }

  /**
   * A key went down or up; returns whether walk mode used it. A change of the
   * move keys goes to the engine at once, not at the next animation frame, so
   * the next tick already moves the player.
   */
  key(key: string, down: boolean): boolean {
    const name = key.toLowerCase();
    if (!Object.values(KEYS).some((list) => list.includes(name))) return false;
    // Use once per press (a held key's repeats are not new presses).
    if (down && KEYS.use.includes(name) && !this.held.has(name) && this.state) this.use();
    if (down) this.held.add(name);
    else this.held.delete(name);
    if (this.state) this.sendInput();
    return true;
  }

  private use(): void {
    const generation = this.generation;
    // The move keys' input goes first, so the use looks from where the player is heading now.
    this.sendInput();
    this.host.use().catch((error: Error) => {
      if (generation !== this.generation) return;
      this.stop();
      this.host.ended(`Walking stopped: ${error.message}.`);
    });
  }

  private turnBy(dx: number, dy: number): void {
    this.mouseTurn += dx;
    this.pitch = Math.max(-1.2, Math.min(1.2, this.pitch - dy * MOUSE_TURN));
  }

  private axis(positive: string[], negative: string[]): number {
    return (positive.some((k) => this.held.has(k)) ? 1 : 0) - (negative.some((k) => this.held.has(k)) ? 1 : 0);
  }

  private readonly frameTick = () => this.tick();

  /**
   * Each animation frame: turn, send the input when it changed, move the eye
   * (the 3D view, asked for in the same frame pass, draws it in this frame).
   */
  private tick(): void {
    requestFrame(this, this.frameTick);
    if (!this.state) return;
    const now = performance.now();
    const dt = Math.min(MAX_STEP, (now - this.last) / 1000);
    this.last = now;
    this.yaw += this.axis(KEYS.turnLeft, KEYS.turnRight) * TURN_SPEED * dt - this.mouseTurn * MOUSE_TURN;
    this.mouseTurn = 0;
    this.sendInput();
    const mirrored = this.mirror ? readWalkMirror(this.mirror, this.seq) : null;
    if (mirrored) this.received(mirrored);
    this.show();
  }

  /** Sends the held keys and the yaw as the player's input, when they changed since the last send. */
  private sendInput(): void {
    const forward = this.axis(KEYS.forward, KEYS.back);
    const strafe = this.axis(KEYS.right, KEYS.left);
    const length = Math.hypot(forward, strafe) || 1;
    const cos = Math.cos(this.yaw),
      sin = Math.sin(this.yaw);
    const vx = ((forward * cos + strafe * sin) * SPEED) / length;
    const vy = ((forward * sin - strafe * cos) * SPEED) / length;
    const key = `${vx} ${vy} ${this.yaw}`;
    if (key === this.sent) return;
    this.sent = key;
    const generation = this.generation;
    this.host.input(vx, vy, this.yaw).catch((error: Error) => {
      if (generation !== this.generation) return;
      this.stop();
      this.host.ended(`Walking stopped: ${error.message}.`);
    });
  }

  /** Where between the last two walk frames to draw now (0..1), by wall time. */
  private alpha(): number {
    const frame = this.walkFrame;
    if (!frame || frame.stepped === 0) return 1;
    const span = (frame.stepped * 1000) / (TICK_RATE * frame.speed);
    return Math.min(1, Math.max(0, (performance.now() - this.frameAt) / span));
  }

  private show(): void {
    const state = this.state;
    if (!state) return;
    const frame = this.walkFrame;
    const a = this.alpha();
    const from = frame ? frame.previous : state;
    const mix = (p: number, q: number) => p + (q - p) * a;
    this.host
      .view()
      ?.setWalkView({ x: mix(from.x, state.x), y: mix(from.y, state.y), eye: mix(from.feet, state.feet) + EYE_HEIGHT, yaw: this.yaw, pitch: this.pitch });
  }
}
