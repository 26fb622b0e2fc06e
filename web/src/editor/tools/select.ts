// The select tool for the vertices, edges, sectors and things modes: click to
// select (shift adds or removes), drag on empty space for a box (shift adds),
// drag a selected item to move the selection — one transaction, so one undo
// step, snapped to the grid by the grabbed point.
//
// States: idle → pointing (pressed, not yet moved) → dragging | boxing → idle.

import type { LevelDocument } from "../../level";
import type { Point } from "../doc";
import { boxFrom, edgesInBox, pickEdge, pickSector, pickThing, pickVertex, sectorsInBox, thingsInBox, verticesInBox } from "../hit";
import { moveEdges, moveSectors, moveThings, moveVertices } from "../ops/move";
import type { OpResult } from "../result";
import { combine, combineEdges, sameEdge, type EditMode, type EdgePair, type Selection } from "../selection";
import { snapToGrid } from "../snap";
import type { Tool, ToolContext, ToolKeyEvent, ToolOverlay, ToolPointerEvent } from "./tool";

type SelectMode = Exclude<EditMode, "draw">;

type Hit = { kind: "vertex"; index: number } | { kind: "edge"; pair: EdgePair } | { kind: "sector"; index: number } | { kind: "thing"; index: number };

export class SelectTool implements Tool {
  readonly name = "select";
  private phase: "idle" | "pointing" | "dragging" | "boxing" = "idle";
  private pressAt: Point | undefined;
  private grab: Point | undefined;
  private cursor: Point | undefined;
  private pressedOnSelected = false;
  private pressedHit: Hit | undefined;

  constructor(private readonly context: ToolContext, public mode: SelectMode) {}

  get state(): string {
    return this.phase;
  }

  private get store() {
    return this.context.store;
  }

  private hitAt(p: Point): Hit | undefined {
    const doc = this.store.doc, radius = this.context.snap.radius;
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
      case "vertex": return selection.vertices.includes(hit.index);
      case "edge": return selection.edges.some((e) => sameEdge(e, hit.pair));
      case "sector": return selection.sectors.includes(hit.index);
      case "thing": return selection.things.includes(hit.index);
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
      case "vertex": return this.store.setSelection(shift ? { vertices: toggle(selection.vertices, hit.index, eq) } : { ...only, vertices: [hit.index] });
      case "edge": return this.store.setSelection(shift ? { edges: toggle(selection.edges, hit.pair, sameEdge) } : { ...only, edges: [hit.pair] });
      case "sector": return this.store.setSelection(shift ? { sectors: toggle(selection.sectors, hit.index, eq) } : { ...only, sectors: [hit.index] });
      case "thing": return this.store.setSelection(shift ? { things: toggle(selection.things, hit.index, eq) } : { ...only, things: [hit.index] });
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
    this.phase = "pointing";
  }

  move(event: ToolPointerEvent): void {
    this.cursor = { x: event.x, y: event.y };
    if (this.phase === "pointing" && this.pressAt) {
      const moved = Math.hypot(event.x - this.pressAt.x, event.y - this.pressAt.y) > this.context.snap.radius / 2;
      if (!moved) return;
      if (this.grab && this.pressedHit && this.isSelected(this.pressedHit, this.store.selection)) {
        this.phase = "dragging";
        this.store.begin(this.dragLabel());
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
    const grab = this.grab!, press = this.pressAt!;
    const raw = { x: grab.x + event.x - press.x, y: grab.y + event.y - press.y };
    const target = this.context.snap.snapToGrid ? snapToGrid(raw, this.context.snap.grid) : { x: Math.round(raw.x), y: Math.round(raw.y) };
    return { dx: target.x - grab.x, dy: target.y - grab.y };
  }

  private moveOp(doc: LevelDocument, dx: number, dy: number): OpResult {
    const s = this.store.selection;
    switch (this.mode) {
      case "vertices": return moveVertices(doc, s.vertices, dx, dy);
      case "edges": return moveEdges(doc, s.edges, dx, dy);
      case "sectors": return moveSectors(doc, s.sectors, dx, dy);
      case "things": return moveThings(doc, s.things, dx, dy);
    }
  }

  /** Shows the move for this pointer position; a refused move leaves the last good preview. */
  private preview(event: ToolPointerEvent): OpResult | undefined {
    const start = this.store.transactionStart;
    if (!start) return undefined;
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
      const last = this.preview(event);
      if (last && !last.ok) {
        this.store.cancel();
        this.context.notify(last.message);
      } else {
        const result = this.store.commit();
        if (!result.ok) this.context.notify(result.message);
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

  private selectBox(box: ReturnType<typeof boxFrom>, add: boolean): void {
    const doc = this.store.doc, s = this.store.selection;
    switch (this.mode) {
      case "vertices": return this.store.setSelection({ vertices: combine(s.vertices, verticesInBox(doc, box), add) });
      case "edges": return this.store.setSelection({ edges: combineEdges(s.edges, edgesInBox(doc, box), add) });
      case "sectors": return this.store.setSelection({ sectors: combine(s.sectors, sectorsInBox(doc, box), add) });
      case "things": return this.store.setSelection({ things: combine(s.things, thingsInBox(doc, box), add) });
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
