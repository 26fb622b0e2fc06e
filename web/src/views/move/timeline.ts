// The move timeline (docs/moves.md "Timeline"): a ruler with the playhead and
// the hits, a row of keys per track, and the sword tip's speed under them.
// Click the ruler to scrub, Shift+drag on it to mark the range Loop plays (a
// plain click clears it); click a key to select it (Shift adds), drag keys to
// retime them (snapped to 0.05 s unless Alt is held); double-click a row to add
// a key there. The panel turns what the timeline reports into edits.

import type { Move, MoveTrackName } from "../../level/types";
import type { KeyRef } from "../../editor";
import { MOVE_FRAME_STRIDE, MoveFrameField, type MoveSimulation } from "../../core/moves";
import type { KeyFlag, Strike } from "../../moves/outcome";
import { TRACK_COLOURS } from "./moveScene";
import { scriptClock } from "../perf";

export const TIMELINE_TRACKS: { key: MoveTrackName; label: string; colour: string }[] = [
  { key: "rightHand", label: "Right hand", colour: `#${TRACK_COLOURS.rightHand.toString(16).padStart(6, "0")}` },
  { key: "leftHand", label: "Left hand", colour: `#${TRACK_COLOURS.leftHand.toString(16).padStart(6, "0")}` },
  { key: "swordTip", label: "Sword tip", colour: `#${TRACK_COLOURS.swordTip.toString(16).padStart(6, "0")}` },
  { key: "strength", label: "Strength", colour: "#d9d9d9" },
];

const LABEL_WIDTH = 84;
const RULER = 20;
const ROW = 24;
const GRAPH = 44;
const RIGHT_PAD = 10;
/** Snap step of a drag, s. */
export const SNAP = 0.05;

export interface TimelineEvents {
  scrub(time: number): void;
  select(keys: KeyRef[]): void;
  /** A drag of the selected keys by dt seconds; `done` when released. */
  drag(dt: number, done: boolean): void;
  addKey(track: MoveTrackName, time: number): void;
  /** The loop range was marked (null: cleared). */
  loopRange(range: [number, number] | null): void;
}

export class Timeline {
  private move: Move | null = null;
  private moveIndex = -1;
  private sim: MoveSimulation | null = null;
  private strikes: readonly Strike[] = [];
  private flags: KeyFlag[] = [];
  private selected: KeyRef[] = [];
  private time = 0;
  private drag: { x: number; moved: boolean; alt: boolean } | null = null;
  private scrubbing = false;
  private rangeFrom: number | null = null;
  private range: [number, number] | null = null;
  /**
   * The canvas' width in CSS px, kept from the resize observer: reading the
   * element's width on a redraw after the panel's fields were rebuilt made the
   * page lay itself out at once (about 2 ms an edit).
   */
  private cssWidth = -1;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly events: TimelineEvents,
  ) {
    canvas.height = RULER + ROW * TIMELINE_TRACKS.length + GRAPH;
    canvas.addEventListener("pointerdown", (e) => scriptClock.time(() => this.down(e)));
    canvas.addEventListener("pointermove", (e) => scriptClock.time(() => this.moveTo(e)));
    canvas.addEventListener("pointerup", (e) => scriptClock.time(() => this.up(e)));
    canvas.addEventListener("dblclick", (e) => scriptClock.time(() => this.doubleClick(e)));
    new ResizeObserver(([entry]) => {
      this.cssWidth = entry.contentRect.width;
      this.draw();
    }).observe(canvas);
  }

  /** What to draw; `strikes` are the simulation's hits grouped (moves/outcome.ts strikes), worked out once per simulation. */
  set(
    move: Move | null,
    moveIndex: number,
    sim: MoveSimulation | null,
    strikes: readonly Strike[],
    flags: KeyFlag[],
    selected: KeyRef[],
    time: number,
    range: [number, number] | null,
  ): void {
    this.strikes = strikes;
    this.range = range;
    this.move = move;
    this.moveIndex = moveIndex;
    this.sim = sim;
    this.flags = flags;
    this.selected = selected;
    this.time = time;
    this.draw();
  }

  /** CSS px of a key's diamond in the canvas (tests drag it). */
  keyPoint(track: MoveTrackName, key: number): { x: number; y: number } | null {
    const k = this.move?.tracks[track][key];
    if (!k) return null;
    return { x: this.xOf(k.t), y: this.rowY(track) + ROW / 2 };
  }

  /** CSS px of a time on a track's row. */
  rowPoint(track: MoveTrackName, time: number): { x: number; y: number } {
    return { x: this.xOf(time), y: this.rowY(track) + ROW / 2 };
  }

  /** The canvas' width in CSS px. */
  private get widthPx(): number {
    if (this.cssWidth < 0) this.cssWidth = this.canvas.clientWidth; // before the observer's first report
    return this.cssWidth;
  }

  timeOf(x: number): number {
    const width = this.widthPx - LABEL_WIDTH - RIGHT_PAD;
    const d = this.move?.duration ?? 1;
    return Math.max(0, Math.min(d, ((x - LABEL_WIDTH) / Math.max(1, width)) * d));
  }

  private xOf(t: number): number {
    const width = this.widthPx - LABEL_WIDTH - RIGHT_PAD;
    return LABEL_WIDTH + (t / (this.move?.duration ?? 1)) * width;
  }

  private rowY(track: MoveTrackName): number {
    return RULER + ROW * TIMELINE_TRACKS.findIndex((t) => t.key === track);
  }

  private local(e: MouseEvent): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  private keyAt(x: number, y: number): KeyRef | null {
    if (!this.move) return null;
    for (const { key: track } of TIMELINE_TRACKS) {
      const top = this.rowY(track);
      if (y < top || y >= top + ROW) continue;
      let best: KeyRef | null = null;
      let bestDx = 7;
      this.move.tracks[track].forEach((k: { t: number }, i: number) => {
        const dx = Math.abs(this.xOf(k.t) - x);
        if (dx < bestDx) {
          bestDx = dx;
          best = { move: this.moveIndex, track, key: i };
        }
      });
      return best;
    }
    return null;
  }

  private trackAt(y: number): MoveTrackName | null {
    const row = Math.floor((y - RULER) / ROW);
    return row >= 0 && row < TIMELINE_TRACKS.length ? TIMELINE_TRACKS[row].key : null;
  }

  private down(e: PointerEvent): void {
    if (!this.move) return;
    const p = this.local(e);
    this.canvas.setPointerCapture(e.pointerId);
    const key = p.x >= LABEL_WIDTH ? this.keyAt(p.x, p.y) : null;
    if (key) {
      const isSelected = this.selected.some((s) => s.track === key.track && s.key === key.key);
      if (e.shiftKey) this.events.select(isSelected ? this.selected.filter((s) => !(s.track === key.track && s.key === key.key)) : [...this.selected, key]);
      else if (!isSelected) this.events.select([key]);
      this.drag = { x: p.x, moved: false, alt: e.altKey };
      return;
    }
    if (p.y < RULER && e.shiftKey) {
      this.rangeFrom = this.snapped(this.timeOf(p.x));
    } else if (p.y < RULER || p.y >= RULER + ROW * TIMELINE_TRACKS.length) {
      this.scrubbing = true;
      if (p.y < RULER) this.events.loopRange(null);
      this.events.scrub(this.timeOf(p.x));
    } else if (!e.shiftKey) this.events.select([]);
  }

  /** The drag so far in seconds: snapped to SNAP, or with Alt to a tick. */
  private dragDelta(x: number, alt: boolean): number {
    const raw = ((x - this.drag!.x) / Math.max(1, this.widthPx - LABEL_WIDTH - RIGHT_PAD)) * (this.move?.duration ?? 1);
    return alt ? Math.round(raw * 60) / 60 : Math.round(raw / SNAP) * SNAP;
  }

  private snapped(time: number): number {
    return Math.round(time / SNAP) * SNAP;
  }

  private markedRange(x: number): [number, number] | null {
    const a = this.rangeFrom!;
    const b = this.snapped(this.timeOf(x));
    return Math.abs(b - a) < SNAP / 2 ? null : [Math.min(a, b), Math.max(a, b)];
  }

  private moveTo(e: PointerEvent): void {
    const p = this.local(e);
    if (this.rangeFrom !== null) this.events.loopRange(this.markedRange(p.x));
    else if (this.scrubbing) this.events.scrub(this.timeOf(p.x));
    else if (this.drag && Math.abs(p.x - this.drag.x) > 2) {
      this.drag.moved = true;
      this.events.drag(this.dragDelta(p.x, e.altKey || this.drag.alt), false);
    }
  }

  private up(e: PointerEvent): void {
    const p = this.local(e);
    if (this.drag?.moved) this.events.drag(this.dragDelta(p.x, e.altKey || this.drag.alt), true);
    if (this.rangeFrom !== null) this.events.loopRange(this.markedRange(p.x));
    this.rangeFrom = null;
    this.drag = null;
    this.scrubbing = false;
  }

  private doubleClick(e: MouseEvent): void {
    const p = this.local(e);
    const track = this.trackAt(p.y);
    if (!track || p.x < LABEL_WIDTH || this.keyAt(p.x, p.y)) return;
    this.events.addKey(track, Math.round(this.timeOf(p.x) / SNAP) * SNAP);
  }

  draw(): void {
    const canvas = this.canvas;
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const width = this.widthPx;
    const height = RULER + ROW * TIMELINE_TRACKS.length + GRAPH;
    // Resized only when the size changed: a new backing store every frame of playback is wasted work.
    const pixelWidth = Math.round(width * dpr),
      pixelHeight = Math.round(height * dpr);
    if (canvas.width !== pixelWidth || canvas.height !== pixelHeight) {
      canvas.width = pixelWidth;
      canvas.height = pixelHeight;
      canvas.style.height = `${height}px`;
    }
    const g = canvas.getContext("2d")!;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = "#15181d";
    g.fillRect(0, 0, width, height);
    g.font = "11px system-ui, sans-serif";
    g.textBaseline = "middle";
    const move = this.move;
    if (!move) {
      g.fillStyle = "#8a8f98";
      g.fillText("No move: press New move to start one.", 10, height / 2);
      return;
    }
    // Ruler: a tick every 0.1 s, a label every 0.5 s. Each kind of mark is one path, filled or
    // stroked once: hundreds of keys drawn as a path each made every redraw cost milliseconds.
    g.strokeStyle = "#39404a";
    g.fillStyle = "#8a8f98";
    const ticks = new Path2D();
    for (let n = 0; n * 0.1 <= move.duration + 1e-9; n++) {
      const x = this.xOf(n * 0.1);
      const major = n % 5 === 0;
      ticks.moveTo(x, RULER - (major ? 10 : 5));
      ticks.lineTo(x, RULER);
      if (major) g.fillText(`${(n * 0.1).toFixed(1)}`, x + 2, 6);
    }
    g.stroke(ticks);
    if (this.range) {
      g.fillStyle = "rgba(255, 79, 139, 0.25)";
      g.fillRect(this.xOf(this.range[0]), 0, this.xOf(this.range[1]) - this.xOf(this.range[0]), RULER);
    }
    for (const strike of this.strikes) this.drawStrike(g, strike);
    // Rows and keys.
    const selected = new Set(this.selected.map((s) => `${s.track} ${s.key}`));
    const flagged = new Set(this.flags.map((f) => `${f.track} ${f.key}`));
    const chosen = new Path2D(),
      missed = new Path2D();
    TIMELINE_TRACKS.forEach(({ key: track, label, colour }, row) => {
      const top = RULER + ROW * row;
      const y = top + ROW / 2;
      g.fillStyle = row % 2 ? "#1a1e24" : "#1d2128";
      g.fillRect(0, top, width, ROW);
      g.fillStyle = colour;
      g.fillText(label, 6, y);
      const keys = move.tracks[track] as { t: number; ease?: string }[];
      // Segments between keys: a line, dashed where the value holds.
      const moving = new Path2D(),
        holding = new Path2D();
      for (let i = 0; i + 1 < keys.length; i++) {
        const segment = keys[i].ease === "hold" ? holding : moving;
        segment.moveTo(this.xOf(keys[i].t), y);
        segment.lineTo(this.xOf(keys[i + 1].t), y);
      }
      g.strokeStyle = colour;
      g.stroke(moving);
      g.setLineDash([3, 3]);
      g.stroke(holding);
      g.setLineDash([]);
      const diamonds = new Path2D();
      keys.forEach((k, i) => {
        const x = this.xOf(k.t);
        const id = `${track} ${i}`;
        diamond(selected.has(id) ? chosen : diamonds, x, y);
        if (flagged.has(id)) diamond(missed, x, y);
      });
      g.fillStyle = colour;
      g.fill(diamonds);
    });
    g.fillStyle = "#ffffff";
    g.fill(chosen);
    g.strokeStyle = "#ff3b30";
    g.lineWidth = 2;
    g.stroke(missed);
    g.lineWidth = 1;
    this.drawSpeed(g, RULER + ROW * TIMELINE_TRACKS.length, width);
    // Playhead.
    const x = this.xOf(this.time);
    g.strokeStyle = "#ff4f8b";
    g.beginPath();
    g.moveTo(x, 0);
    g.lineTo(x, height);
    g.stroke();
  }

  /** A strike on the ruler: from its first touch to its last, red for a hit, blue for a block. */
  private drawStrike(g: CanvasRenderingContext2D, strike: Strike): void {
    const x = this.xOf(strike.from / 60);
    g.fillStyle = strike.blocked ? "#7fd4ff" : "#ff3b30";
    g.fillRect(x - 1.5, 0, Math.max(3, this.xOf(strike.to / 60) - x + 1.5), RULER);
  }

  /** The tip's speed over the move, scaled to its fastest, with the fastest labelled. */
  private drawSpeed(g: CanvasRenderingContext2D, top: number, width: number): void {
    const sim = this.sim;
    g.fillStyle = "#111418";
    g.fillRect(0, top, width, GRAPH);
    g.fillStyle = "#8a8f98";
    g.fillText("Tip speed", 6, top + GRAPH / 2);
    if (!sim) return;
    let fastest = 0;
    for (let tick = 0; tick <= sim.ticks; tick++) fastest = Math.max(fastest, sim.frames[tick * MOVE_FRAME_STRIDE + MoveFrameField.TipSpeed]);
    if (fastest <= 0) return;
    g.strokeStyle = TIMELINE_TRACKS[2].colour;
    g.beginPath();
    for (let tick = 0; tick <= sim.ticks; tick++) {
      const speed = sim.frames[tick * MOVE_FRAME_STRIDE + MoveFrameField.TipSpeed];
      const x = this.xOf(tick / 60);
      const y = top + GRAPH - 4 - (speed / fastest) * (GRAPH - 10);
      if (tick === 0) g.moveTo(x, y);
      else g.lineTo(x, y);
    }
    g.stroke();
    g.fillStyle = "#d9d9d9";
    g.fillText(`${fastest.toFixed(1)} m/s`, width - RIGHT_PAD - 56, top + 8);
  }
}

/** A key's mark: a diamond 12 px across centred on (x, y). */
function diamond(path: Path2D, x: number, y: number): void {
  path.moveTo(x, y - 6);
  path.lineTo(x + 6, y);
  path.lineTo(x, y + 6);
  path.lineTo(x - 6, y);
  path.closePath();
}
