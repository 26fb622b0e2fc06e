// The headless editor: a store, snapping settings, the current mode and its
// tool, and the keyboard commands shared by all modes. The UI forwards
// pointer events (in world coordinates) and keys; tests do the same.

import { derivePortals, edgeKey, sectorLoops, type LevelDocument } from "../level";
import { commands, copySelection } from "./commands";
import type { RunResult } from "./store";
import { EditorStore } from "./store";
import { isEmpty, type EditMode } from "./selection";
import { defaultSnapSettings, stepGrid, type SnapSettings } from "./snap";
import { pickEdge } from "./hit";
import type { Point } from "./doc";
import { DrawTool } from "./tools/draw";
import { SelectTool } from "./tools/select";
import type { Tool, ToolKeyEvent, ToolPointerEvent } from "./tools/tool";

const MODE_KEYS: Record<string, EditMode> = { v: "vertices", l: "edges", s: "sectors", t: "things", d: "draw" };

/** What the status line says when a mode key is pressed. */
const MODE_HINTS: Record<EditMode, string> = {
  vertices: "Vertices mode: click or drag a box to select, drag to move; I inserts a vertex on the edge under the mouse.",
  edges: "Edges mode: click or drag a box to select edges, drag to move them.",
  sectors: "Sectors mode: click or drag a box to select sectors; J joins, Shift+J merges the selected ones.",
  things: "Things mode: click to select, drag to move; Insert or a double-click places a thing.",
  draw: "Draw mode: click corners, close on the first point (Enter ends a split line, Esc abandons).",
};

const KEY_NAMES: Record<string, string> = { h: "flipping (H)", r: "rotating (R)", m: "merging (M)" };

/** A history label ("Delete 2 sectors") as something done ("Deleted 2 sectors"). */
export function pastTense(label: string): string {
  const [verb, ...rest] = label.split(" ");
  const done: Record<string, string> = {
    Draw: "Drew",
    Split: "Split",
    Cut: "Cut",
    Set: "Set",
    Paste: "Pasted",
    Flip: "Flipped",
    Scale: "Scaled",
    Duplicate: "Duplicated",
    Rotate: "Rotated",
    Move: "Moved",
    Rename: "Renamed",
    Make: "Made",
    Build: "Built",
  };
  const past = done[verb] ?? (verb.endsWith("e") ? `${verb}d` : `${verb}ed`);
  return [past, ...rest].join(" ");
}

export class Editor {
  readonly store: EditorStore;
  readonly snap: SnapSettings = defaultSnapSettings();
  /** The last message for the user (a refusal or a hint). */
  message = "";
  /** The in-editor clipboard; the UI mirrors it to the system clipboard (plain JSON text). */
  clipboard = "";
  readonly draw: DrawTool;
  private readonly select: SelectTool;
  private modeValue: EditMode = "sectors";

  constructor(doc: LevelDocument) {
    this.store = new EditorStore(doc);
    const context = { store: this.store, snap: this.snap, notify: (message: string) => (this.message = message) };
    this.draw = new DrawTool(context);
    this.select = new SelectTool(context, "sectors");
  }

  get mode(): EditMode {
    return this.modeValue;
  }

  get tool(): Tool {
    return this.modeValue === "draw" ? this.draw : this.select;
  }

  setMode(mode: EditMode): void {
    if (mode === this.modeValue) return;
    this.tool.cancel();
    this.modeValue = mode;
    if (mode !== "draw") this.select.mode = mode;
    this.store.setSelection({ mode });
  }

  pointerDown(event: ToolPointerEvent): void {
    this.message = "";
    this.tool.down(event);
  }

  /** Whether a press at this point is the current tool's (see Tool.grabs). */
  grabsAt(event: ToolPointerEvent): boolean {
    return this.tool.grabs(event);
  }

  pointerMove(event: ToolPointerEvent): void {
    this.tool.move(event);
  }

  pointerUp(event: ToolPointerEvent): void {
    this.tool.up(event);
  }

  /**
   * Handles a key; returns whether it was used. Every key it uses leaves a
   * `message` saying what it did or why it did nothing, so the status line
   * never keeps a stale one.
   */
  key(event: ToolKeyEvent): boolean {
    this.message = "";
    if (this.tool.key(event)) return true;
    const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
    const selection = this.store.selection;
    if (event.ctrl) {
      if (key === "z" && !event.shift) return (this.undo(), true);
      if (key === "y" || (key === "z" && event.shift)) return (this.redo(), true);
      if (key === "c") return (this.copy(), true);
      if (key === "x") return (this.report(this.store.run(commands.cut(selection, (text) => (this.clipboard = text)))), true);
      if (key === "d") return (this.report(this.store.run(commands.duplicate(selection, this.snap.grid, this.snap.grid))), true);
      if (key === "a") return (this.selectAll(), true);
      return false;
    }
    if (MODE_KEYS[key]) {
      this.setMode(MODE_KEYS[key]);
      this.message = MODE_HINTS[MODE_KEYS[key]];
      return true;
    }
    if (key === "[" || key === "]") {
      this.snap.grid = stepGrid(this.snap.grid, key === "]" ? 1 : -1);
      this.message = `Grid ${this.snap.grid}.`;
      return true;
    }
    if (key === "g") {
      this.snap.snapToGeometry = !this.snap.snapToGeometry;
      this.message = this.snap.snapToGeometry ? "Snapping to vertices and edges, then the grid." : "Snapping to the grid only.";
      return true;
    }
    if (key === "Delete" || key === "Backspace") return (this.deleteSelection(), true);
    if (key === "j") return (this.joinOrMerge(event.shift ?? false), true);
    if ((key === "i" || key === "Insert") && this.modeValue !== "things") return (this.insertVertex(event.at), true);
    if (key === "h" || key === "r" || key === "m") {
      if (isEmpty(selection)) return ((this.message = `Nothing is selected for ${KEY_NAMES[key]}: select something first (click, or Ctrl+A).`), true);
      if (key === "h") this.report(this.store.run(commands.flip(selection, event.shift ? "vertical" : "horizontal")));
      else if (key === "r") this.report(this.store.run(commands.rotate(selection, event.shift ? -90 : 90)));
      else this.report(this.store.run(commands.mergeSectors(selection.sectors)));
      return true;
    }
    return false;
  }

  /** J joins the selected sectors into one (their walls stay); Shift+J merges them (the walls between them go). */
  joinOrMerge(merge: boolean): void {
    const sectors = this.store.selection.sectors;
    const what = merge ? "Shift+J merges" : "J joins";
    if (this.modeValue !== "sectors") this.message = `${what} sectors: press S, select two or more sectors, then ${merge ? "Shift+J" : "J"}.`;
    else if (sectors.length < 2) this.message = `${what} two or more sectors: shift-click to select more (${sectors.length} selected).`;
    else this.report(this.store.run(merge ? commands.mergeSectors(sectors) : commands.joinSectors(sectors)));
  }

  /**
   * I or Insert (or a double-click on an edge): a vertex on the edge under
   * the pointer, at the whole-unit point of the edge nearest to it (on the
   * grid when the edge runs along an axis). It is selected afterwards.
   */
  insertVertex(at: { x: number; y: number } | undefined): void {
    if (!at) return void (this.message = "Point at an edge in the plan view, then press I (or Insert) to put a vertex on it.");
    const doc = this.store.doc;
    const edge = pickEdge(doc, at, this.snap.radius);
    if (!edge) return void (this.message = "There is no edge under the mouse: point at an edge (or double-click it) to insert a vertex there.");
    const [a, b] = edge;
    const point = latticePointNear(doc.vertices[a], doc.vertices[b], at, this.snap.grid);
    if (!point) {
      this.message = `The edge ${a}–${b} has no whole-unit point between its ends to put a vertex on; move one of its vertices first.`;
      return;
    }
    const result = this.report(this.store.run(commands.splitEdge(a, b, point)));
    if (result.ok) {
      if (this.modeValue !== "vertices") this.setMode("vertices");
      this.store.setSelection({ vertices: [result.doc.vertices.length - 1], edges: [], sectors: [], things: [] });
      this.message = `Inserted vertex ${result.doc.vertices.length - 1} at (${point.x}, ${point.y}) on the edge ${a}–${b}. Ctrl+Z undoes it.`;
    }
  }

  undo(): void {
    const label = this.store.history.undoLabels.at(-1);
    if (!this.store.undo() || label === undefined) this.message = "Nothing to undo.";
    else this.message = `Undid "${label}". Ctrl+Shift+Z redoes it.`;
  }

  redo(): void {
    const label = this.store.history.redoLabels[0];
    if (!this.store.redo() || label === undefined) this.message = "Nothing to redo.";
    else this.message = `Redid "${label}".`;
  }

  /** Ctrl+A: every element of the current mode's kind (the message says how many). */
  selectAll(): void {
    const doc = this.store.doc;
    const all = (n: number) => Array.from({ length: n }, (_, i) => i);
    const none = { vertices: [], edges: [], sectors: [], things: [] };
    let count: number;
    let noun: string;
    switch (this.modeValue) {
      case "vertices":
        this.store.setSelection({ ...none, vertices: all(doc.vertices.length) });
        [count, noun] = [doc.vertices.length, "vertex"];
        break;
      case "edges": {
        const edges = allEdges(doc);
        this.store.setSelection({ ...none, edges });
        [count, noun] = [edges.length, "edge"];
        break;
      }
      case "things":
        this.store.setSelection({ ...none, things: all(doc.things.length) });
        [count, noun] = [doc.things.length, "thing"];
        break;
      case "sectors":
        this.store.setSelection({ ...none, sectors: all(doc.sectors.length) });
        [count, noun] = [doc.sectors.length, "sector"];
        break;
      default:
        this.message = "Ctrl+A selects everything of one kind: choose vertices (V), edges (L), sectors (S) or things (T) first.";
        return;
    }
    const plural = noun === "vertex" ? "vertices" : `${noun}s`;
    this.message = `Selected all ${count} ${count === 1 ? noun : plural}.`;
  }

  copy(): string {
    this.clipboard = copySelection(this.store.doc, this.store.selection);
    return this.clipboard;
  }

  paste(at: { x: number; y: number }, text = this.clipboard): RunResult {
    return this.report(this.store.run(commands.paste(text, at)));
  }

  /** Deletes what the current mode selects; in edges mode, deleting a portal merges the sectors on either side. */
  deleteSelection(): RunResult {
    const s = this.store.selection;
    const kind = this.modeValue === "draw" ? "sectors" : this.modeValue;
    if (!s[kind].length) {
      const key = { vertices: "V", edges: "L", sectors: "S", things: "T" }[kind];
      return this.report({ ok: false, message: `Nothing to delete: no ${kind} are selected (${key} mode, then click or Ctrl+A).` });
    }
    switch (this.modeValue) {
      case "vertices":
        return this.report(this.store.run(commands.deleteVertices(s.vertices)));
      case "things":
        return this.report(this.store.run(commands.deleteThings(s.things)));
      case "edges": {
        const sides = portalSides(this.store.doc, s.edges);
        if (!sides.length)
          return this.report({
            ok: false,
            message: "Only portals (edges between two sectors) can be deleted, which merges the sectors; delete walls by deleting their sector or vertices.",
          });
        return this.report(this.store.run(commands.mergeSectors(sides)));
      }
      default:
        return this.report(this.store.run(commands.deleteSectors(s.sectors)));
    }
  }

  /** Says what a command did (from its history label) or why it was refused. */
  private report(result: RunResult): RunResult {
    const label = this.store.history.undoLabels.at(-1);
    this.message = result.ok ? `${pastTense(label ?? "Done")}. Ctrl+Z undoes it.` : result.message;
    return result;
  }
}

/**
 * The point strictly between a and b on whole units nearest to p: the edge's
 * lattice points are a + k·(dx, dy)/gcd. On an edge along an axis the grid
 * point nearest to p is preferred when it lies between the ends.
 */
export function latticePointNear(a: Point, b: Point, p: Point, grid: number): Point | null {
  const dx = b.x - a.x,
    dy = b.y - a.y;
  const steps = gcd(Math.abs(dx), Math.abs(dy));
  if (steps < 2) return null;
  const length2 = dx * dx + dy * dy;
  const t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2;
  if (dx === 0 || dy === 0) {
    const along = dx === 0 ? a.y + t * dy : a.x + t * dx;
    const snapped = Math.round(along / grid) * grid;
    const [low, high] = dx === 0 ? [Math.min(a.y, b.y), Math.max(a.y, b.y)] : [Math.min(a.x, b.x), Math.max(a.x, b.x)];
    if (snapped > low && snapped < high) return dx === 0 ? { x: a.x, y: snapped } : { x: snapped, y: a.y };
  }
  const k = Math.min(steps - 1, Math.max(1, Math.round(t * steps)));
  return { x: a.x + (k * dx) / steps, y: a.y + (k * dy) / steps };
}

function gcd(a: number, b: number): number {
  while (b) [a, b] = [b, a % b];
  return a;
}

/** Every loop edge of the document once, as vertex pairs in loop order. */
function allEdges(doc: LevelDocument): [number, number][] {
  const seen = new Set<number>();
  const edges: [number, number][] = [];
  for (const ref of sectorLoops(doc)) {
    ref.loop.forEach((v, k) => {
      const w = ref.loop[(k + 1) % ref.loop.length];
      const key = edgeKey(v, w);
      if (seen.has(key)) return;
      seen.add(key);
      edges.push([v, w]);
    });
  }
  return edges;
}

/** The sectors either side of the given portal edges. */
function portalSides(doc: LevelDocument, edges: readonly (readonly [number, number])[]): number[] {
  const neighbor = derivePortals(doc);
  const sectors = new Set<number>();
  for (const ref of sectorLoops(doc)) {
    ref.loop.forEach((v, k) => {
      const w = ref.loop[(k + 1) % ref.loop.length];
      const other = neighbor[ref.firstEdge + k];
      if (other >= 0 && edges.some(([a, b]) => (a === v && b === w) || (a === w && b === v))) {
        sectors.add(ref.sector);
        sectors.add(other);
      }
    });
  }
  return [...sectors];
}
