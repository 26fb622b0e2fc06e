// The headless editor: a store, snapping settings, the current mode and its
// tool, and the keyboard commands shared by all modes. The UI forwards
// pointer events (in world coordinates) and keys; tests do the same.

import { derivePortals, sectorLoops, type LevelDocument } from "../level";
import { commands, copySelection } from "./commands";
import type { RunResult } from "./store";
import { EditorStore } from "./store";
import type { EditMode } from "./selection";
import { defaultSnapSettings, stepGrid, type SnapSettings } from "./snap";
import { DrawTool } from "./tools/draw";
import { SelectTool } from "./tools/select";
import type { Tool, ToolKeyEvent, ToolPointerEvent } from "./tools/tool";

const MODE_KEYS: Record<string, EditMode> = { v: "vertices", l: "edges", s: "sectors", t: "things", d: "draw" };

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

  /** Handles a key; returns whether it was used. */
  key(event: ToolKeyEvent): boolean {
    if (this.tool.key(event)) return true;
    const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
    if (event.ctrl) {
      if (key === "z") return event.shift ? this.store.redo() || true : this.store.undo() || true;
      if (key === "y") return this.store.redo() || true;
      if (key === "c") return (this.copy(), true);
      if (key === "x") return (this.report(this.store.run(commands.cut(this.store.selection, (text) => (this.clipboard = text)))), true);
      if (key === "d") return (this.report(this.store.run(commands.duplicate(this.store.selection, this.snap.grid, this.snap.grid))), true);
      return false;
    }
    if (MODE_KEYS[key]) return (this.setMode(MODE_KEYS[key]), true);
    if (key === "[" || key === "]") return ((this.snap.grid = stepGrid(this.snap.grid, key === "]" ? 1 : -1)), true);
    if (key === "g") return ((this.snap.snapToGeometry = !this.snap.snapToGeometry), true);
    if (key === "Delete" || key === "Backspace") return (this.deleteSelection(), true);
    if (key === "h") return (this.report(this.store.run(commands.flip(this.store.selection, event.shift ? "vertical" : "horizontal"))), true);
    if (key === "r") return (this.report(this.store.run(commands.rotate(this.store.selection, event.shift ? -90 : 90))), true);
    if (key === "m") return (this.report(this.store.run(commands.mergeSectors(this.store.selection.sectors))), true);
    return false;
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

  private report(result: RunResult): RunResult {
    this.message = result.ok ? "" : result.message;
    return result;
  }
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
