// The select tool for the vertices, edges, sectors and things modes: click to
// select (shift adds or removes), drag on empty space for a box (shift adds),
// drag a selected item to move the selection — one transaction, so one undo
// step, snapped to the grid by the grabbed point. When a dragged vertex comes
// within the snap radius of a vertex the drag does not move, the drag snaps
// it onto that vertex instead, and every moved vertex that lands on another
// vertex is merged into it on release (Doom Builder style).
// Alt+drag on a selected item rotates the selection about its centre
// instead, in 15° steps (shift: 1°).
//
// States: idle → pointing (pressed, not yet moved) → dragging | boxing → idle.

import type { LevelDocument } from "../../level";
import type { Point } from "../doc";
import { boxFrom, edgesInBox, pickEdge, pickSector, pickThing, pickVertex, sectorsInBox, thingsInBox, verticesInBox } from "../hit";
import { edgeIndexOf } from "../edgeIndex";
import { moveAndMerge } from "../ops/merge";
import { moveThings } from "../ops/move";
import { rotateSelection, selectionCentre, selectionVertices } from "../ops/transform";
import type { OpResult } from "../result";
import { combine, combineEdges, sameEdge, type EditMode, type EdgePair, type Selection } from "../selection";
import { snapToGrid } from "../snap";
import type { Tool, ToolContext, ToolKeyEvent, ToolOverlay, ToolPointerEvent } from "./tool";

type SelectMode = Exclude<EditMode, "draw">;

/** A drag snaps onto nearby vertices by looking at this many of its vertices at most (a huge selection snaps to the grid only). */
const VERTEX_SNAP_LIMIT = 1024;

type Hit = { kind: "vertex"; index: number } | { kind: "edge"; pair: EdgePair } | { kind: "sector"; index: number } | { kind: "thing"; index: number };

export class SelectTool implements Tool {
  readonly name = "select";
  private phase: "idle" | "pointing" | "dragging" | "boxing" = "idle";
  private pressAt: Point | undefined;
  private grab: Point | undefined;
  private cursor: Point | undefined;
  private pressedOnSelected = false;
  private pressedHit: Hit | undefined;
  /** Whether the drag rotates (Alt held at the press) rather than moves. */
  private rotating = false;

  constructor(
    private readonly context: ToolContext,
    public mode: SelectMode,
  ) {}

  get state(): string {
    return this.phase;
  }

  private get store() {
    return this.context.store;
  }

  /** A vertex, edge or thing under the point, or a selected sector (a press there drags it). */
  grabs(event: ToolPointerEvent): boolean {
    const hit = this.hitAt(event);
    return hit !== undefined && (hit.kind !== "sector" || this.isSelected(hit, this.store.selection));
  }

  private hitAt(p: Point): Hit | undefined {
    const doc = this.store.doc,
      radius = this.context.snap.radius;
    switch (this.mode) {
      case "vertices": {
        const v = pickVertex(doc, p, radius);
        return v >= 0 ? { kind: "vertex", index: v } : undefined;
      }
      case "edges": {
        const e = pickEdge(doc, p, radius);
        return e ? { kind: "edge", pair: e } : undefined;
      }
      case "sectors": {
        const s = pickSector(doc, p);
        return s >= 0 ? { kind: "sector", index: s } : undefined;
      }
      case "things": {
        const t = pickThing(doc, p, radius);
        return t >= 0 ? { kind: "thing", index: t } : undefined;
      }
    }
  }

  private isSelected(hit: Hit, selection: Selection): boolean {
    switch (hit.kind) {
      case "vertex":
        return selection.vertices.includes(hit.index);
      case "edge":
        return selection.edges.some((e) => sameEdge(e, hit.pair));
      case "sector":
        return selection.sectors.includes(hit.index);
      case "thing":
        return selection.things.includes(hit.index);
    }
  }

  /** Selects the hit (replacing the selection, or toggling it in with shift). */
  private select(hit: Hit | undefined, shift: boolean): void {
    const selection = this.store.selection;
    if (!hit) {
      if (!shift) this.store.setSelection({ vertices: [], edges: [], sectors: [], things: [] });
      return;
    }
    const toggle = <T>(list: readonly T[], item: T, same: (p: T, q: T) => boolean) =>
      list.some((x) => same(x, item)) ? list.filter((x) => !same(x, item)) : [...list, item];
    const eq = (p: number, q: number) => p === q;
    const only = { vertices: [], edges: [], sectors: [], things: [] };
    switch (hit.kind) {
      case "vertex":
        return this.store.setSelection(shift ? { vertices: toggle(selection.vertices, hit.index, eq) } : { ...only, vertices: [hit.index] });
      case "edge":
        return this.store.setSelection(shift ? { edges: toggle(selection.edges, hit.pair, sameEdge) } : { ...only, edges: [hit.pair] });
      case "sector":
        return this.store.setSelection(shift ? { sectors: toggle(selection.sectors, hit.index, eq) } : { ...only, sectors: [hit.index] });
      case "thing":
        return this.store.setSelection(shift ? { things: toggle(selection.things, hit.index, eq) } : { ...only, things: [hit.index] });
    }
  }

  /** The point that snaps to the grid while dragging: the grabbed vertex or thing, else the press point. */
  private grabPoint(hit: Hit, p: Point): Point {
    const doc = this.store.doc;
    if (hit.kind === "vertex") return doc.vertices[hit.index];
    if (hit.kind === "thing") return doc.things[hit.index];
    if (hit.kind === "edge") return doc.vertices[hit.pair[0]];
    return snapToGrid(p, this.context.snap.grid);
  }

  down(event: ToolPointerEvent): void {
    if (event.button === 2) return;
    const hit = this.hitAt(event);
    this.pressAt = { x: event.x, y: event.y };
    this.pressedHit = hit;
    this.pressedOnSelected = hit ? this.isSelected(hit, this.store.selection) : false;
    if (hit && !this.pressedOnSelected) this.select(hit, !!event.shift);
    this.grab = hit ? this.grabPoint(hit, event) : undefined;
    this.rotating = !!event.alt;
    this.phase = "pointing";
  }

  move(event: ToolPointerEvent): void {
    this.cursor = { x: event.x, y: event.y };
    if (this.phase === "pointing" && this.pressAt) {
      const moved = Math.hypot(event.x - this.pressAt.x, event.y - this.pressAt.y) > this.context.snap.radius / 2;
      if (!moved) return;
      if (this.grab && this.pressedHit && this.isSelected(this.pressedHit, this.store.selection)) {
        this.phase = "dragging";
        this.store.begin(this.rotating ? "Rotate selection" : this.dragLabel());
      } else {
        this.phase = "boxing";
      }
    }
    if (this.phase === "dragging") this.preview(event);
  }

  private dragLabel(): string {
    const s = this.store.selection;
    const count = { vertices: s.vertices.length, edges: s.edges.length, sectors: s.sectors.length, things: s.things.length }[this.mode];
    return `Move ${count} ${this.mode === "vertices" && count === 1 ? "vertex" : count === 1 ? this.mode.slice(0, -1) : this.mode}`;
  }

  private offset(event: ToolPointerEvent): { dx: number; dy: number } {
    const grab = this.grab!,
      press = this.pressAt!;
    const raw = { x: grab.x + event.x - press.x, y: grab.y + event.y - press.y };
    if (this.mode !== "things" && this.context.snap.snapToGeometry) {
      const onto = this.vertexSnap(raw.x - grab.x, raw.y - grab.y);
      if (onto) return onto;
    }
    const target = this.context.snap.snapToGrid ? snapToGrid(raw, this.context.snap.grid) : { x: Math.round(raw.x), y: Math.round(raw.y) };
    return { dx: target.x - grab.x, dy: target.y - grab.y };
  }

  /**
   * The offset that puts a dragged vertex exactly on a vertex the drag does
   * not move, when one comes within the snap radius at the unsnapped offset
   * (dx, dy) — the closest such pair wins; undefined when none does. Looks at
   * up to VERTEX_SNAP_LIMIT dragged vertices (the grabbed one first).
   */
  private vertexSnap(dx: number, dy: number): { dx: number; dy: number } | undefined {
    const start = this.store.transactionStart ?? this.store.doc;
    const radius = this.context.snap.radius;
    const index = edgeIndexOf(start);
    const moving = this.draggedVertices(start);
    const grabbed = this.pressedHit?.kind === "vertex" ? this.pressedHit.index : -1;
    let best: { dx: number; dy: number } | undefined,
      bestDistance = radius;
    const tryVertex = (v: number) => {
      const p = start.vertices[v],
        x = p.x + dx,
        y = p.y + dy;
      index.query({ minX: x - radius, minY: y - radius, maxX: x + radius, maxY: y + radius }, (e) => {
        for (const w of [index.from[e], index.to[e]]) {
          if (moving.has(w)) continue;
          const q = start.vertices[w];
          const d = Math.hypot(q.x - x, q.y - y);
          if (d < bestDistance || (d === bestDistance && !best)) {
            bestDistance = d;
            best = { dx: q.x - p.x, dy: q.y - p.y };
          }
        }
      });
    };
    if (grabbed >= 0) tryVertex(grabbed);
    let looked = 0;
    for (const v of moving) {
      if (v === grabbed || !index.incident(v).length) continue;
      if (++looked > VERTEX_SNAP_LIMIT) break;
      tryVertex(v);
    }
    return best;
  }

  private draggedCache: { doc: LevelDocument; selection: Selection; vertices: Set<number> } | undefined;

  /** The vertices the drag moves (cached per start document and selection). */
  private draggedVertices(doc: LevelDocument): Set<number> {
    const s = this.store.selection;
    if (this.draggedCache?.doc === doc && this.draggedCache.selection === s) return this.draggedCache.vertices;
    const vertices =
      this.mode === "things"
        ? new Set<number>()
        : selectionVertices(doc, {
            vertices: this.mode === "vertices" ? s.vertices : [],
            edges: this.mode === "edges" ? s.edges : [],
            sectors: this.mode === "sectors" ? s.sectors : [],
          });
    this.draggedCache = { doc, selection: s, vertices };
    return vertices;
  }

  /** The selection of the current mode only (what a drag carries). */
  private modeSelection(): Selection {
    const s = this.store.selection;
    const only = (kind: SelectMode) => this.mode === kind;
    return {
      mode: s.mode,
      vertices: only("vertices") ? s.vertices : [],
      edges: only("edges") ? s.edges : [],
      sectors: only("sectors") ? s.sectors : [],
      things: only("things") ? s.things : [],
    };
  }

  /** The rotation a drag from the press point to `event` makes about the selection's centre, in whole steps (15°, or 1° with shift), within ±180°. */
  private dragAngle(start: LevelDocument, event: ToolPointerEvent): number {
    const selection = this.modeSelection();
    const c = selectionCentre(start, selectionVertices(start, selection), selection.things);
    const press = this.pressAt!;
    const turn = Math.atan2(event.y - c.y, event.x - c.x) - Math.atan2(press.y - c.y, press.x - c.x);
    const step = event.shift ? 1 : 15;
    const degrees = Math.round((turn * 180) / Math.PI / step) * step;
    return (((degrees % 360) + 540) % 360) - 180 + 0;
  }

  private moveOp(doc: LevelDocument, dx: number, dy: number): OpResult {
    if (this.mode === "things") return moveThings(doc, this.store.selection.things, dx, dy);
    return moveAndMerge(doc, this.draggedVertices(doc), dx, dy);
  }

  /** Shows the move for this pointer position; a refused move leaves the last good preview. */
  private preview(event: ToolPointerEvent): OpResult | undefined {
    const start = this.store.transactionStart;
    if (!start) return undefined;
    if (this.rotating) {
      const result = rotateSelection(start, this.modeSelection(), this.dragAngle(start, event));
      this.store.preview(result);
      return result;
    }
    const { dx, dy } = this.offset(event);
    const result = this.moveOp(start, dx, dy);
    this.store.preview(result);
    return result;
  }

  up(event: ToolPointerEvent): void {
    const phase = this.phase;
    this.phase = "idle";
    if (phase === "dragging") {
      // Released where the move is refused: nothing moves (not the last good preview).
      const start = this.store.transactionStart;
      const offset = this.offset(event);
      const last = this.preview(event);
      if (last && !last.ok) {
        this.store.cancel();
        this.context.notify(last.message);
      } else {
        const result = this.store.commit();
        if (!result.ok) this.context.notify(result.message);
        else if (start && !this.rotating && result.doc.vertices.length !== start.vertices.length) this.reselectAfterMerge(start, result.doc, offset);
      }
    } else if (phase === "boxing" && this.pressAt) {
      this.selectBox(boxFrom(this.pressAt, event), !!event.shift);
    } else if (phase === "pointing") {
      // A click without a drag: on empty space clears; on a selected item, shift removes it, a plain click selects only it.
      if (!this.pressedHit) this.select(undefined, !!event.shift);
      else if (this.pressedOnSelected) this.select(this.pressedHit, !!event.shift);
    }
    this.pressAt = undefined;
    this.pressedHit = undefined;
  }

  /**
   * A merge renumbered the vertices (and may have removed sectors): the
   * selection follows its vertices by where they ended up.
   */
  private reselectAfterMerge(start: LevelDocument, doc: LevelDocument, offset: { dx: number; dy: number }): void {
    const moving = this.draggedVertices(start);
    const at = new Map<string, number>();
    doc.vertices.forEach((p, v) => at.set(`${p.x},${p.y}`, v));
    const follow = (v: number) => {
      const p = start.vertices[v];
      return moving.has(v) ? at.get(`${p.x + offset.dx},${p.y + offset.dy}`) : at.get(`${p.x},${p.y}`);
    };
    const s = this.store.selection;
    const vertices = [...new Set(s.vertices.map(follow).filter((v): v is number => v !== undefined))];
    const edges = s.edges
      .map(([a, b]) => [follow(a), follow(b)] as const)
      .filter((e): e is readonly [number, number] => e[0] !== undefined && e[1] !== undefined && e[0] !== e[1]);
    const sectors = doc.sectors.length === start.sectors.length ? s.sectors : [];
    this.store.setSelection({ vertices, edges, sectors });
  }

  private selectBox(box: ReturnType<typeof boxFrom>, add: boolean): void {
    const doc = this.store.doc,
      s = this.store.selection;
    switch (this.mode) {
      case "vertices":
        return this.store.setSelection({ vertices: combine(s.vertices, verticesInBox(doc, box), add) });
      case "edges":
        return this.store.setSelection({ edges: combineEdges(s.edges, edgesInBox(doc, box), add) });
      case "sectors":
        return this.store.setSelection({ sectors: combine(s.sectors, sectorsInBox(doc, box), add) });
      case "things":
        return this.store.setSelection({ things: combine(s.things, thingsInBox(doc, box), add) });
    }
  }

  key(event: ToolKeyEvent): boolean {
    if (event.key !== "Escape") return false;
    if (this.phase === "dragging") this.cancel();
    else this.store.setSelection({ vertices: [], edges: [], sectors: [], things: [] });
    return true;
  }

  overlay(): ToolOverlay {
    if (this.phase === "boxing" && this.pressAt && this.cursor) return { box: { from: this.pressAt, to: this.cursor } };
    return { cursor: this.cursor };
  }

  cancel(): void {
    if (this.phase === "dragging") this.store.cancel();
    this.phase = "idle";
    this.pressAt = undefined;
  }
}
