// Texture editing in the 3D view and on the selection (Doom Builder's visual
// mode): over a surface, Enter (or the right-click menu) opens the texture
// browser for that wall part or flat; Ctrl+drag on a wall moves its offsets
// with the pointer (one undo step per drag); the arrow keys nudge them by 1
// (Shift: 8); Shift+A auto-aligns the run of walls carrying its texture (in
// x and y; walking, from the wall ahead, at the view's centre);
// Ctrl+Shift+C / Ctrl+Shift+V copy and paste texture properties (a side's
// textures and offsets, a sector's flats) on the surface under the pointer,
// or in the plan on the selection. The edits are editor operations
// (editor/ops/textures.ts); this wires them to the view, the store and the
// browser, and keeps only the copied properties.

import {
  autoAlign,
  commands,
  copySide,
  moveOffsets,
  sideAt,
  sideFacing,
  sidesOfEdges,
  type Command,
  type EditorStore,
  type SideRef,
  type TextureClipboard,
} from "../editor";
import type { Pick } from "../views/3d/levelScene";
import type { SurfaceHooks, View3D } from "../views/3d/view3d";
import { isTextureName } from "../views/3d/textureAtlas";
import { showContextMenu } from "./contextMenu";
import type { TextureBrowser } from "./textureBrowser";

export interface TextureEditingHost {
  store: EditorStore;
  /** Runs an edit (the host says what it did, or why not); false when refused. */
  run(command: Command): boolean;
  editable(): boolean;
  setStatus(message: string): void;
  view(): View3D | null;
  canvas: HTMLCanvasElement;
}

/** A picked surface as an edit target: one side's wall part, or a sector's floor or ceiling. */
type Target =
  | { kind: "side"; ref: SideRef; part: "upper" | "middle" | "lower"; from: number; to: number; material: string }
  | { kind: "flat"; sector: number; surface: "floor" | "ceiling"; material: string };

const NUDGE: Record<string, [number, number]> = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

export class TextureEditing {
  /** The copied texture properties (Ctrl+Shift+C), null before a copy. */
  clipboard: TextureClipboard | null = null;
  private dragging: { ref: SideRef; label: string } | null = null;

  constructor(
    private readonly host: TextureEditingHost,
    private readonly browser: TextureBrowser,
  ) {}

  /** The hooks a View3D calls (set them on each view made). */
  readonly hooks: SurfaceHooks = {
    key: (event) => this.key(event),
    menu: (pick, at) => this.menu(pick, at),
    dragStart: (pick) => this.dragStart(pick),
    dragMove: (dx, dy) => this.dragMove(dx, dy),
    dragEnd: (commit) => this.dragEnd(commit),
  };

  private target(pick: Pick): Target | undefined {
    const { surface } = pick;
    if (surface.kind === "floor" || surface.kind === "ceiling") return { kind: "flat", sector: pick.sector, surface: surface.kind, material: surface.material };
    if (!surface.edge) return undefined;
    const { a, b } = surface.edge;
    const part = surface.kind === "wall" ? "middle" : surface.kind;
    return { kind: "side", ref: sideFacing(this.host.store.doc, a, b), part, from: a, to: b, material: surface.material };
  }

  private describe(target: Target): string {
    if (target.kind === "flat") return `the ${target.surface} of sector ${target.sector}`;
    return `the ${target.part} of edge ${target.ref.pair[0]}–${target.ref.pair[1]}'s ${target.ref.side} side`;
  }

  private key(event: KeyboardEvent): boolean {
    const ctrl = event.ctrlKey || event.metaKey;
    const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
    const wanted = (ctrl && event.shiftKey && (key === "c" || key === "v")) || (!ctrl && (key === "Enter" || key in NUDGE || (event.shiftKey && key === "a")));
    if (!wanted) return false;
    const pick = this.host.view()?.pickUnderPointer();
    const target = pick && this.target(pick);
    // Nothing under the pointer: the page's keys have it (Ctrl+Shift+C/V then act on the plan's selection).
    if (!target) return false;
    if (ctrl && key === "c") this.copy(target);
    else if (ctrl && key === "v") this.pasteOn(target);
    else if (!this.mayEdit()) return true;
    else if (key === "Enter") this.browse(target);
    else if (key === "a") this.align(target);
    else if (target.kind === "side") {
      const [dx, dy] = NUDGE[key];
      const step = event.shiftKey ? 8 : 1;
      this.host.run(commands.moveOffsets(target.ref, dx * step, dy * step));
    } else return false;
    return true;
  }

  private mayEdit(): boolean {
    if (this.host.editable()) return true;
    this.host.setStatus("This shared level is read-only: make a copy to edit it.");
    return false;
  }

  private menu(pick: Pick, at: { x: number; y: number }): void {
    const target = this.target(pick);
    if (!target || !this.host.editable()) return;
    const items = [
      { label: `Choose ${target.kind === "flat" ? "flat" : "texture"}… (Enter)`, run: () => this.browse(target) },
      { label: "Copy texture properties (Ctrl+Shift+C)", run: () => this.copy(target) },
    ];
    if (this.clipboard) items.push({ label: "Paste texture properties (Ctrl+Shift+V)", run: () => this.pasteOn(target) });
    if (target.kind === "side") items.push({ label: "Auto-align the walls from here (Shift+A)", run: () => this.align(target) });
    showContextMenu(at, `${target.material} on ${this.describe(target)}`, items);
  }

  /** Opens the texture browser for a surface; the pick is one undo step, and the 3D view has the keyboard after. */
  private browse(target: Target): void {
    const back = () => this.host.canvas.focus({ preventScroll: true });
    const doc = this.host.store.doc;
    this.browser.show(this.host.canvas, {
      kind: target.kind === "flat" ? "flat" : "wall",
      title: `${target.kind === "flat" ? "Flat" : "Texture"} for ${this.describe(target)}`,
      current: isTextureName(target.material) ? target.material : undefined,
      doc,
      pick: (name) => {
        if (target.kind === "flat") this.host.run(commands.setSectorProperties([target.sector], { [`${target.surface}Material`]: name }));
        else this.host.run(commands.setEdgeSide([target.ref.pair], target.ref.side, target.part, name));
        back();
      },
      cancel: back,
    });
  }

  private copy(target: Target): void {
    const doc = this.host.store.doc;
    if (target.kind === "flat") this.clipboard = { kind: "flats", [`${target.surface}Material`]: target.material };
    else this.clipboard = copySide(sideAt(doc, target.ref));
    this.host.setStatus(`Copied the texture properties of ${this.describe(target)}${this.summary()}.`);
  }

  private summary(): string {
    const clip = this.clipboard;
    if (!clip) return "";
    if (clip.kind === "flats")
      return `: ${[clip.floorMaterial && `floor ${clip.floorMaterial}`, clip.ceilingMaterial && `ceiling ${clip.ceilingMaterial}`].filter(Boolean).join(", ")}`;
    const { upper, middle, lower, offsetX, offsetY } = clip.side;
    return `: ${[upper && `upper ${upper}`, middle && `middle ${middle}`, lower && `lower ${lower}`].filter(Boolean).join(", ") || "no textures"}, offsets ${offsetX ?? 0}, ${offsetY ?? 0}`;
  }

  private pasteOn(target: Target): void {
    if (!this.mayEdit()) return;
    if (!this.clipboard) return this.host.setStatus("Nothing to paste: copy texture properties first (Ctrl+Shift+C).");
    if (target.kind === "flat") this.host.run(commands.pasteFlatsOnSectors([target.sector], this.clipboard, target.surface));
    else this.host.run(commands.pasteTexturesOnSides([target.ref], this.clipboard));
  }

  /** Ctrl+Shift+C in the plan: the first selected side's (front first) or sector's texture properties. */
  copyFromSelection(): void {
    const { doc, selection } = this.host.store;
    if (selection.mode === "edges" && selection.edges.length) {
      const side = sidesOfEdges(doc, selection.edges)[0];
      if (!side) return this.host.setStatus("The selected edge is on no sector's loop.");
      this.clipboard = copySide(sideAt(doc, side));
      this.host.setStatus(`Copied the texture properties of edge ${side.pair[0]}–${side.pair[1]}'s ${side.side} side${this.summary()}.`);
    } else if (selection.mode === "sectors" && selection.sectors.length && doc.sectors[selection.sectors[0]]) {
      const sector = doc.sectors[selection.sectors[0]];
      this.clipboard = { kind: "flats", floorMaterial: sector.floorMaterial, ceilingMaterial: sector.ceilingMaterial };
      this.host.setStatus(`Copied the flats of sector ${selection.sectors[0]}${this.summary()}.`);
    } else this.host.setStatus("Select an edge (L) or a sector (S) to copy its texture properties.");
  }

  /** Ctrl+Shift+V in the plan: onto every side of the selected edges, or the selected sectors (one undo step). */
  pasteOnSelection(): void {
    if (!this.mayEdit()) return;
    if (!this.clipboard) return this.host.setStatus("Nothing to paste: copy texture properties first (Ctrl+Shift+C).");
    const { doc, selection } = this.host.store;
    if (selection.mode === "edges" && selection.edges.length) this.host.run(commands.pasteTexturesOnSides(sidesOfEdges(doc, selection.edges), this.clipboard));
    else if (selection.mode === "sectors" && selection.sectors.length) this.host.run(commands.pasteFlatsOnSectors(selection.sectors, this.clipboard));
    else this.host.setStatus("Select edges (L) or sectors (S) to paste texture properties on.");
  }

  /**
   * Shift+A while walking: auto-align from the wall at the centre of the 3D
   * view, the one the walker looks at (Doom Builder's visual mode aims with
   * its crosshair; walking, the mouse turns the view). True when it was used.
   */
  alignAhead(): boolean {
    const view = this.host.view();
    if (!view) {
      this.host.setStatus("Auto-align works in the 3D view: open it (3) to align the wall ahead.");
      return true;
    }
    const box = this.host.canvas.getBoundingClientRect();
    const pick = view.pickAt(box.left + box.width / 2, box.top + box.height / 2);
    const target = pick && this.target(pick);
    if (!target) this.host.setStatus("No wall ahead to auto-align: face one (it is picked at the centre of the 3D view).");
    else if (this.mayEdit()) this.align(target);
    return true;
  }

  private align(target: Target): void {
    if (target.kind !== "side") return this.host.setStatus("Auto-align works on walls; point at one.");
    if (!isTextureName(target.material)) return this.host.setStatus(`This wall part has no texture (${target.material}); nothing to align.`);
    const tile = this.host.view()?.level.textures?.tiles.get(target.material);
    const [width, height] = [tile?.width ?? 0, tile?.height];
    const probe = autoAlign(this.host.store.doc, target.from, target.to, target.material, width, height, target.part);
    if (!probe.ok) return this.host.setStatus(probe.message);
    if (this.host.run(commands.autoAlign(target.from, target.to, target.material, width, height, target.part)))
      this.host.setStatus(`Aligned ${probe.aligned} wall${probe.aligned === 1 ? "" : "s"} of ${target.material} to this one. Ctrl+Z undoes it.`);
  }

  private dragStart(pick: Pick): boolean {
    const target = this.target(pick);
    if (target?.kind !== "side" || !this.host.editable()) return false;
    const label = `Align ${this.describe(target)}`;
    this.host.store.begin(label);
    this.dragging = { ref: target.ref, label };
    return true;
  }

  /** The texture follows the pointer: right and down on screen lower the x and y offsets. */
  private dragMove(dx: number, dy: number): void {
    const drag = this.dragging;
    const start = this.host.store.transactionStart;
    if (!drag || !start) return;
    this.host.store.preview(moveOffsets(start, drag.ref, -dx, -dy));
  }

  private dragEnd(commit: boolean): void {
    const drag = this.dragging;
    this.dragging = null;
    if (!drag) return;
    if (!commit) return this.host.store.cancel();
    const result = this.host.store.commit();
    const side = result.ok ? sideAt(result.doc, drag.ref) : undefined;
    this.host.setStatus(result.ok ? `${drag.label}: offsets ${side?.offsetX ?? 0}, ${side?.offsetY ?? 0}. Ctrl+Z undoes it.` : result.message);
  }
}
