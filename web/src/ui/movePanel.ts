// The Moves panel (docs/moves.md): the level's move library, a 3D view of the
// simulated swordsman (views/move/moveScene.ts) and the timeline
// (views/move/timeline.ts). Every edit is a command on the document; the engine
// re-simulates the move from its start after each one and the views show the
// new outcome. The panel holds only what the document does not: which move and
// keys are selected, the playhead, and the last simulation.

import { commands, freshMoveName, moveNameProblem, type Command, type KeyRef } from "../editor";
import { MOVE_EASES, type LevelDocument, type Move, type MoveEase, type MovePointTrackName, type MoveTrackName } from "../level/types";
import type { EngineRequests, RequestMap } from "../engine/protocol";
import type { BodyShape, MoveSimulation } from "../core/moves";
import { fastestTip, flagKeys, strikes, type KeyFlag, type Strike } from "../moves/outcome";
import { DEFAULT_EASE } from "../level/packMove";
import { moveLead } from "../level/validate-moves";
import { MoveScene } from "../views/move/moveScene";
import { Timeline } from "../views/move/timeline";
import { requestFrame } from "../views/frameLoop";
import { scriptClock } from "../views/perf";
import { download, el, fileName } from "./dom";

export interface MovePanelHost {
  document(): LevelDocument | null;
  run(command: Command): boolean;
  editable(): boolean;
  setStatus(message: string): void;
  toggled(open: boolean): void;
  request: EngineRequests["request"];
  /** A drag in progress: preview, commit or cancel through the store's transaction. */
  begin(label: string): void;
  preview(command: Command): boolean;
  commit(): boolean;
}

/** Where the dummy opponent stands, m in front of the swordsman. */
const OPPONENT_DISTANCE = 1.3;
const SPEEDS = [0.25, 0.5, 1, 2, 4];

export interface MovePanelState {
  open: boolean;
  move: string;
  selectedKeys: KeyRef[];
  time: number;
  playing: boolean;
  speed: number;
  /** The range Loop plays, null for the whole move. */
  loopRange: [number, number] | null;
  /** The simulation shown: ticks, hash, hits; null before the first. */
  simulation: { ticks: number; hash: string; hits: number; fastestTip: number; fastestAt: number } | null;
  flags: KeyFlag[];
  /** Milliseconds from an edit to the simulation that answers it being shown (edits made while one is simulated: from the first), the last few. */
  resimMs: number[];
  /** Whether the intent ghost is drawn. */
  ghost: boolean;
  /** Whether the simulation shown is the current move's, with none in flight. */
  settled: boolean;
}

export class MovePanel {
  private readonly head = el("div", { class: "move-head" });
  private readonly sceneCanvas = el("canvas", { class: "move-canvas", id: "move-canvas", "aria-label": "Move view" });
  private readonly timelineCanvas = el("canvas", { class: "move-timeline", id: "move-timeline", "aria-label": "Move timeline" });
  private readonly inspector = el("div", { class: "move-inspector", id: "move-inspector" });
  private readonly flagList = el("ol", { class: "move-flags", id: "move-flags" });
  private readonly info = el("div", { class: "move-info", id: "move-info", role: "status" });
  private scene: MoveScene | null = null;
  private readonly timeline: Timeline;
  private isOpen = false;
  private selected = "";
  private keys: KeyRef[] = [];
  private time = 0;
  private playing = false;
  private speed = 1;
  private loop = true;
  private opponent = true;
  /** Whether the move view draws the intent ghost (the IK's pose). */
  private ghost = true;
  private ripple = false;
  /** The range Loop plays (the whole move when null), s. */
  private range: [number, number] | null = null;
  private sim: MoveSimulation | null = null;
  private simulated: Move | null = null;
  private simulatedOpponent = false;
  /** The `after` chain the simulation shown played first. */
  private simulatedLead: Move[] = [];
  private shapesFor = "";
  private flags: KeyFlag[] = [];
  /** The shown simulation's hits grouped into strikes (once per simulation, not per frame). */
  private strikes: Strike[] = [];
  private inFlight = false;
  /** When the oldest edit not yet sent to be simulated was made (0: none): its outcome shown ends a resimMs figure. */
  private unansweredSince = 0;
  /** What the head's controls show (renderHead). */
  private headShows = "";
  private readonly resimMs: number[] = [];
  private lastFrame = 0;
  private dragLabel = "";
  private lastShapes: BodyShape[] = [];
  private shapesOpponent = false;

  constructor(
    private readonly root: HTMLElement,
    private readonly host: MovePanelHost,
  ) {
    const body = el("div", { class: "move-body" }, this.sceneCanvas);
    root.append(this.head, body, this.timelineCanvas, this.inspector, this.flagList, this.info);
    this.timeline = new Timeline(this.timelineCanvas, {
      scrub: (time) => this.seek(time),
      select: (keys) => this.selectKeys(keys),
      drag: (dt, done) => this.dragKeys(dt, done),
      addKey: (track, time) => this.addKey(track, time),
      loopRange: (range) => {
        this.range = range;
        this.drawViews();
      },
    });
    root.addEventListener("keydown", (e) => this.keydown(e));
    root.tabIndex = -1;
  }

  // ---- showing ----

  toggle(): void {
    this.setOpen(!this.isOpen);
  }

  setOpen(open: boolean): void {
    if (open === this.isOpen) return;
    this.isOpen = open;
    this.root.hidden = !open;
    this.host.toggled(open);
    if (open) {
      this.scene ??= this.makeScene();
      const doc = this.host.document();
      if (doc && !doc.moves.some((m) => m.name === this.selected)) this.selected = doc.moves[0]?.name ?? "";
      this.refresh();
    } else this.playing = false;
  }

  get open(): boolean {
    return this.isOpen;
  }

  /** Every document change (undo included): the views follow, and a changed move is simulated again. */
  documentChanged(): void {
    if (!this.isOpen) return;
    const doc = this.host.document();
    if (doc && !doc.moves.some((m) => m.name === this.selected)) {
      this.selected = doc.moves[0]?.name ?? "";
      this.keys = [];
    }
    this.refresh();
  }

  state(): MovePanelState {
    const fastest = this.sim ? fastestTip(this.sim) : null;
    return {
      open: this.isOpen,
      move: this.selected,
      selectedKeys: this.keys,
      time: this.time,
      playing: this.playing,
      speed: this.speed,
      loopRange: this.range,
      simulation:
        this.sim && fastest
          ? { ticks: this.sim.ticks, hash: this.sim.hash, hits: this.sim.hits.length, fastestTip: fastest.speed, fastestAt: fastest.time }
          : null,
      flags: this.flags,
      resimMs: [...this.resimMs],
      ghost: this.scene?.ghostVisible ?? false,
      settled: !this.inFlight && !this.stale() && this.sim !== null,
    };
  }

  /** Test API: where things are on the page (client px), for a test that uses the mouse. */
  locate(): {
    keyPoint(track: MoveTrackName, key: number): { x: number; y: number } | null;
    rowPoint(track: MoveTrackName, time: number): { x: number; y: number };
    gizmo(): { x: number; y: number } | null;
    project(point: number[]): { x: number; y: number };
    tipAt(time: number): number[] | null;
    /** The ghost's sword tip at `time` (world, m): where the IK asks the tip to be. */
    intentTipAt(time: number): number[] | null;
    targetOf(track: MovePointTrackName, key: number): number[] | null;
  } {
    const offset = (canvas: HTMLCanvasElement, p: { x: number; y: number } | null) => {
      if (!p) return null;
      const r = canvas.getBoundingClientRect();
      return { x: r.left + p.x, y: r.top + p.y };
    };
    return {
      keyPoint: (track, key) => offset(this.timelineCanvas, this.timeline.keyPoint(track, key)),
      rowPoint: (track, time) => offset(this.timelineCanvas, this.timeline.rowPoint(track, time))!,
      gizmo: () => {
        const at = this.scene?.handlePosition();
        return at ? offset(this.sceneCanvas, this.scene!.project(at)) : null;
      },
      project: (point) => offset(this.sceneCanvas, this.scene!.project(point))!,
      tipAt: (time) => this.scene?.actualAt(Math.round(time * 60), "swordTip") ?? null,
      intentTipAt: (time) => this.scene?.intentTipAt(Math.round(time * 60)) ?? null,
      targetOf: (track, key) => {
        const k = this.currentMove()?.tracks[track][key];
        return k ? (this.scene?.targetAt(Math.round(k.t * 60), track) ?? null) : null;
      },
    };
  }

  // ---- the move shown ----

  private currentIndex(): number {
    return this.host.document()?.moves.findIndex((m) => m.name === this.selected) ?? -1;
  }

  private currentMove(): Move | null {
    const doc = this.host.document();
    return doc?.moves.find((m) => m.name === this.selected) ?? null;
  }

  private makeScene(): MoveScene {
    const scene = new MoveScene(this.sceneCanvas);
    scene.setGhostShown(this.ghost);
    scene.onKeyDrag = (at, done) => scriptClock.time(() => this.dragTarget(at, done));
    return scene;
  }

  private refresh(): void {
    this.renderHead();
    this.renderInspector();
    if (this.stale()) void this.simulate();
    this.drawViews();
  }

  /** The moves the current one starts after (its `after` chain), oldest first. */
  private currentLead(): Move[] {
    const doc = this.host.document();
    const move = this.currentMove();
    return doc && move ? moveLead(doc.moves, move) : [];
  }

  /** Whether the simulation shown is not of the current move, chain and opponent. */
  private stale(): boolean {
    const move = this.currentMove();
    if (!move) return false;
    const lead = this.currentLead();
    return (
      move !== this.simulated ||
      this.opponent !== this.simulatedOpponent ||
      lead.length !== this.simulatedLead.length ||
      lead.some((m, i) => m !== this.simulatedLead[i])
    );
  }

  private async simulate(): Promise<void> {
    if (this.inFlight) return; // the answer's arrival sends the latest again
    const move = this.currentMove();
    if (!move) return;
    this.inFlight = true;
    const shapesKey = JSON.stringify(move.character);
    const opponent = this.opponent;
    const lead = this.currentLead();
    const since = this.unansweredSince;
    this.unansweredSince = 0;
    try {
      const answer = await this.host.request("simulateMove", {
        move,
        opponent: opponent ? OPPONENT_DISTANCE : 0,
        shapes: shapesKey !== this.shapesFor,
        lead,
      });
      scriptClock.time(() => this.showSimulation(move, lead, opponent, shapesKey, answer, since));
    } catch (error) {
      this.info.textContent = `The move could not be simulated: ${(error as Error).message}`;
    } finally {
      this.inFlight = false;
    }
    if (this.stale()) void this.simulate();
  }

  /** A simulation's answer: the views, the flags and the strikes follow it. */
  private showSimulation(move: Move, lead: Move[], opponent: boolean, shapesKey: string, answer: RequestMap["simulateMove"]["result"], since: number): void {
    this.sim = answer.simulation;
    this.simulated = move;
    this.simulatedLead = lead;
    this.simulatedOpponent = opponent;
    if (answer.shapes || opponent !== this.shapesOpponent) this.setShapes(answer.shapes ?? this.lastShapes, shapesKey, opponent);
    this.flags = flagKeys(move, answer.simulation);
    this.strikes = strikes(answer.simulation.hits);
    this.scene?.setSimulation(answer.simulation);
    if (since > 0) {
      this.resimMs.push(performance.now() - since);
      if (this.resimMs.length > 50) this.resimMs.shift();
    }
    this.time = Math.min(this.time, move.duration);
    this.drawViews();
    this.renderFlags();
  }

  /** New figures: when the character's shapes or the opponent's presence change (not on every edit). */
  private setShapes(shapes: BodyShape[], key: string, opponent: boolean): void {
    this.lastShapes = shapes;
    this.shapesFor = key;
    this.shapesOpponent = opponent;
    this.scene?.setShapes(shapes, opponent);
  }

  private drawViews(): void {
    const move = this.currentMove();
    const sim = move && this.simulated?.name === move.name ? this.sim : null;
    const tick = Math.round(this.time * 60);
    this.timeline.set(move, this.currentIndex(), sim, sim ? this.strikes : [], sim ? this.flags : [], this.keys, this.time, this.range);
    this.scene?.showTick(sim ? Math.min(tick, sim.ticks) : 0);
    const key = this.keys.length === 1 && this.keys[0].track !== "strength" ? this.keys[0] : null;
    const k = key && move ? move.tracks[key.track][key.key] : undefined;
    this.scene?.setKeyHandle(key && k ? { track: key.track as MovePointTrackName, tick: Math.round(k.t * 60) } : null);
    if (sim) {
      const fastest = fastestTip(sim);
      const struck = this.strikes.filter((s) => s.attacker === 0 && s.victim === 1);
      this.info.textContent = `t = ${this.time.toFixed(2)} s · fastest tip ${fastest.speed.toFixed(1)} m/s at ${fastest.time.toFixed(2)} s · ${struck.length} strike${struck.length === 1 ? "" : "s"} on the opponent${this.flags.length ? ` · ${this.flags.length} key${this.flags.length === 1 ? "" : "s"} missed` : ""}`;
    }
  }

  // ---- the head: library and transport ----

  private renderHead(): void {
    const doc = this.host.document();
    const moves = doc?.moves ?? [];
    // Built again only when what it shows changed: most edits are a key's, and the head's dozen
    // controls made again cost about a millisecond of each.
    const move = this.currentMove();
    const shows = JSON.stringify([
      moves.map((m) => m.name),
      this.selected,
      move?.duration,
      move?.after,
      this.playing,
      this.speed,
      this.loop,
      this.opponent,
      this.ripple,
      this.ghost,
    ]);
    if (shows === this.headShows) return;
    this.headShows = shows;
    const select = el("select", { id: "move-select", "aria-label": "Move" });
    for (const m of moves) select.append(el("option", { value: m.name, text: m.name, selected: m.name === this.selected }));
    select.addEventListener("change", () => {
      this.selected = select.value;
      this.keys = [];
      this.range = null;
      this.time = 0;
      this.refresh();
    });
    const add = el("button", { type: "button", id: "move-new", text: "New move" });
    add.addEventListener("click", () => this.newMove());
    const name = el("input", { id: "move-name", "aria-label": "Move name", value: move?.name ?? "", disabled: !move });
    name.addEventListener("change", () => this.rename(name.value));
    const duration = el("input", {
      id: "move-duration",
      type: "number",
      step: "0.1",
      min: "0.1",
      max: "60",
      "aria-label": "Duration (s)",
      value: move?.duration ?? "",
      disabled: !move,
    });
    duration.addEventListener("change", () => {
      const index = this.currentIndex();
      if (index >= 0) this.runEdit(commands.setMoveDuration(index, Number(duration.value)));
    });
    // Chaining: the move starts from the end pose of the one it comes after.
    const after = el("select", {
      id: "move-after",
      "aria-label": "Starts after",
      title: "The move starts from the end pose of this move (the chain is simulated first)",
      disabled: !move,
    });
    after.append(el("option", { value: "", text: "from its first pose", selected: move?.after === undefined }));
    for (const m of moves) if (m !== move) after.append(el("option", { value: m.name, text: `after ${m.name}`, selected: m.name === move?.after }));
    after.addEventListener("change", () => {
      const index = this.currentIndex();
      if (index >= 0) this.runEdit(commands.setMoveAfter(index, after.value === "" ? undefined : after.value));
      after.blur();
    });
    const remove = el("button", { type: "button", id: "move-delete", text: "Delete", disabled: !move });
    remove.addEventListener("click", () => {
      const index = this.currentIndex();
      if (index >= 0) this.runEdit(commands.deleteMove(index, this.selected));
    });
    const exportButton = el("button", {
      type: "button",
      id: "move-export",
      text: "Export glTF",
      disabled: !move,
      title: "Download the simulated move as binary glTF (.glb: 60 samples a second, hits in extras)",
    });
    exportButton.addEventListener("click", () => void this.exportGltf());
    const play = el("button", { type: "button", id: "move-play", text: this.playing ? "Pause" : "Play", disabled: !move, title: "Play or pause (Space)" });
    play.addEventListener("click", () => this.setPlaying(!this.playing));
    const speed = el("select", { id: "move-speed", "aria-label": "Speed" });
    for (const s of SPEEDS) speed.append(el("option", { value: s, text: `${s}×`, selected: s === this.speed }));
    speed.addEventListener("change", () => (this.speed = Number(speed.value)));
    const check = (id: string, label: string, value: boolean, set: (v: boolean) => void) => {
      const box = el("input", { type: "checkbox", id, checked: value });
      box.addEventListener("change", () => set(box.checked));
      return el("label", { class: "move-check" }, box, label);
    };
    this.head.replaceChildren(
      select,
      add,
      name,
      el("label", { class: "move-check" }, duration, "s"),
      after,
      remove,
      exportButton,
      play,
      speed,
      check("move-loop", "Loop", this.loop, (v) => (this.loop = v)),
      check("move-opponent", "Opponent", this.opponent, (v) => {
        this.opponent = v;
        this.refresh();
      }),
      check("move-ripple", "Ripple", this.ripple, (v) => (this.ripple = v)),
      check("move-ghost", "Ghost", this.ghost, (v) => {
        this.ghost = v;
        this.scene?.setGhostShown(v);
      }),
    );
  }

  /** The move as simulated now, baked to glTF (views/move/gltf.ts, loaded when first used). */
  private async exportGltf(): Promise<void> {
    const move = this.currentMove();
    if (!move || !this.sim || this.simulated !== move) {
      this.host.setStatus("The move is still being simulated; export it in a moment.");
      return;
    }
    const { moveToGlb } = await import("../views/move/gltf");
    const glb = await moveToGlb(move, this.sim, this.lastShapes);
    const name = fileName(move.name, "glb");
    download(new Blob([glb], { type: "model/gltf-binary" }), name);
    this.host.setStatus(`Exported ${name}: ${this.sim.ticks + 1} frames at 60 a second, ${this.sim.hits.length} hits in its extras.`);
  }

  private newMove(): void {
    const doc = this.host.document();
    if (!doc) return;
    const name = freshMoveName(doc);
    if (this.runEdit(commands.addMove(name))) {
      this.selected = name;
      this.keys = [];
      this.time = 0;
      this.refresh();
    }
  }

  private rename(name: string): void {
    const doc = this.host.document();
    const index = this.currentIndex();
    if (!doc || index < 0 || name === this.selected) return;
    const problem = moveNameProblem(doc, name, index);
    if (problem) {
      this.host.setStatus(problem);
      this.renderHead();
      return;
    }
    const old = this.selected;
    this.selected = name;
    if (!this.runEdit(commands.renameMove(index, name))) this.selected = old;
    this.refresh();
  }

  private setPlaying(playing: boolean): void {
    if (playing === this.playing) return;
    this.playing = playing;
    if (playing && this.time >= (this.currentMove()?.duration ?? 0)) this.time = 0;
    this.lastFrame = performance.now();
    this.renderHead();
    if (playing) requestFrame(this, this.advanceFrame);
  }

  private readonly advanceFrame = () => scriptClock.time(() => this.advance(performance.now()));

  private advance(now: number): void {
    if (!this.playing || !this.isOpen) return;
    const move = this.currentMove();
    if (!move) return this.setPlaying(false);
    this.time += ((now - this.lastFrame) / 1000) * this.speed;
    this.lastFrame = now;
    const [from, to] = this.loop && this.range ? this.range : [0, move.duration];
    if (this.time >= to || this.time < from) {
      if (this.loop) this.time = from + ((((this.time - from) % (to - from)) + (to - from)) % (to - from));
      else {
        this.time = move.duration;
        this.setPlaying(false);
      }
    }
    this.drawViews();
    requestFrame(this, this.advanceFrame);
  }

  private seek(time: number): void {
    this.time = time;
    this.drawViews();
  }

  // ---- keys ----

  private selectKeys(keys: KeyRef[]): void {
    this.keys = keys;
    const move = this.currentMove();
    if (keys.length === 1 && move) this.time = move.tracks[keys[0].track][keys[0].key]?.t ?? this.time;
    this.renderInspector();
    this.drawViews();
  }

  private addKey(track: MoveTrackName, time: number): void {
    const index = this.currentIndex();
    const move = this.currentMove();
    if (index < 0 || !move) return;
    // The new key starts where the body is at that time, so adding a key changes nothing until it is dragged.
    const tick = Math.round(time * 60);
    const patch =
      track === "strength"
        ? { t: time, value: 1 }
        : { t: time, at: this.bodyPointInPelvisFrame(track, tick) ?? (move.tracks[track].at(-1)?.at as [number, number, number]) ?? [0.35, -0.25, 0.25] };
    if (!this.runEdit(commands.addKey(index, track, patch))) return;
    const added = this.currentMove()!.tracks[track].findIndex((k) => Math.abs(k.t - time) < 1e-9);
    this.selectKeys([{ move: index, track, key: added }]);
  }

  /** Where the body's point of a track is at a tick, in the pelvis frame (m). */
  private bodyPointInPelvisFrame(track: MoveTrackName, tick: number): [number, number, number] | null {
    if (track === "strength" || !this.sim || !this.scene) return null;
    const actual = this.scene.actualAt(tick, track);
    return actual ? this.scene.toPelvisFrame(actual, tick) : null;
  }

  private dragKeys(dt: number, done: boolean): void {
    if (this.keys.length === 0) return;
    const label = `Move keys`;
    if (this.dragLabel !== label) {
      this.host.begin(label);
      this.dragLabel = label;
    }
    this.edited();
    this.host.preview(commands.shiftKeys(this.keys, dt, this.ripple)); // the store's change refreshes the views
    if (done) {
      this.dragLabel = "";
      if (this.host.commit()) {
        // The playhead follows the dragged keys (they keep their places on their tracks when the drag keeps the order).
        const move = this.currentMove();
        if (move) this.time = Math.min(move.duration, Math.max(0, this.time + dt));
        this.drawViews();
      }
    }
  }

  private dragTarget(at: [number, number, number], done: boolean): void {
    const key = this.keys[0];
    if (!key || key.track === "strength") return;
    const label = `Drag ${key.track} key`;
    if (this.dragLabel !== label) {
      this.host.begin(label);
      this.dragLabel = label;
    }
    this.edited();
    this.host.preview(commands.setKey(key, { at })); // the store's change refreshes the views
    if (done) {
      this.dragLabel = "";
      this.host.commit();
    }
  }

  private renderInspector(): void {
    const move = this.currentMove();
    const key = this.keys.length === 1 ? this.keys[0] : null;
    const k = key && move ? (move.tracks[key.track][key.key] as { t: number; at?: number[]; value?: number; ease?: MoveEase } | undefined) : undefined;
    if (!key || !k) {
      this.inspector.replaceChildren(
        el("span", {
          class: "move-hint",
          text:
            this.keys.length > 1
              ? `${this.keys.length} keys selected: drag to retime, Delete removes them.`
              : "Double-click a track to add a key; click a key to edit it; drag the gizmo to move its target.",
        }),
      );
      return;
    }
    const number = (id: string, label: string, value: number, step: string, apply: (v: number) => void) => {
      const input = el("input", { id, type: "number", step, value: Number(value.toFixed(3)), "aria-label": label });
      input.addEventListener("change", () => apply(Number(input.value)));
      return el("label", { class: "move-field" }, label, input);
    };
    const fields: HTMLElement[] = [
      el("strong", { text: `${key.track} key ${key.key}` }),
      number("move-key-t", "t (s)", k.t, "0.05", (t) => this.runEdit(commands.setKey(key, { t }))),
    ];
    if (k.at) {
      ["x", "y", "z"].forEach((axis, i) =>
        fields.push(
          number(`move-key-${axis}`, `${axis} (m)`, k.at![i], "0.01", (v) => {
            const at = [...k.at!] as [number, number, number];
            at[i] = v;
            this.runEdit(commands.setKey(key, { at }));
          }),
        ),
      );
    } else fields.push(number("move-key-value", "strength ×", k.value ?? 1, "0.1", (value) => this.runEdit(commands.setKey(key, { value }))));
    const ease = el("select", { id: "move-key-ease", "aria-label": "Ease to the next key" });
    for (const e of MOVE_EASES) ease.append(el("option", { value: e, text: e, selected: e === (k.ease ?? DEFAULT_EASE) }));
    ease.addEventListener("change", () => this.runEdit(commands.setKey(key, { ease: ease.value as MoveEase })));
    fields.push(el("label", { class: "move-field" }, "ease", ease));
    this.inspector.replaceChildren(...fields);
  }

  private renderFlags(): void {
    this.flagList.replaceChildren(...this.flags.map((f) => el("li", { class: "move-flag", text: f.message })));
  }

  private keydown(e: KeyboardEvent): void {
    if ((e.target as HTMLElement).tagName === "INPUT" || (e.target as HTMLElement).tagName === "SELECT") return;
    if (e.key === " ") {
      e.preventDefault();
      this.setPlaying(!this.playing);
    } else if ((e.key === "Delete" || e.key === "Backspace") && this.keys.length > 0) {
      e.preventDefault();
      if (this.runEdit(commands.deleteKeys(this.keys))) this.selectKeys([]);
    }
  }

  private runEdit(command: Command): boolean {
    return scriptClock.time(() => this.edit(command));
  }

  /** An edit is being made: its outcome is what the next simulation answers. */
  private edited(): void {
    if (this.unansweredSince === 0) this.unansweredSince = performance.now();
  }

  private edit(command: Command): boolean {
    if (!this.host.editable()) {
      this.host.setStatus("This level is read-only.");
      return false;
    }
    const before = this.unansweredSince;
    this.edited();
    const ok = this.host.run(command);
    if (!ok) {
      this.unansweredSince = before;
      // A refused value (a duration out of range, a key's time past the end) must not stay typed in its field.
      this.headShows = "";
      this.renderHead();
      this.renderInspector();
    }
    return ok;
  }
}
