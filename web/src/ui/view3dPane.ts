// The 3D pane beside the plan view (split view) and its full-screen toggle.
// The View3D (and its WebGL context) is made the first time the pane is shown;
// while the pane is hidden, changed sectors are remembered and rebuilt when it
// shows again, so edits in either view always show in the other.

import type { ChangeSummary } from "../editor";
import type { LevelDocument } from "../level/types";
import type { Pick } from "../view3d/levelScene";
import { View3D } from "../view3d/view3d";

export class View3DPane {
  view: View3D | null = null;
  /** Sectors changed while hidden; "all" for a full rebuild. */
  private stale: Set<number> | "all" = "all";
  private refit = true;
  onPick: (pick: Pick | undefined) => void = () => {};
  onToggle: () => void = () => {};

  constructor(private readonly pane: HTMLElement, private readonly canvas: HTMLCanvasElement, fullButton: HTMLElement) {
    fullButton.addEventListener("click", () => this.toggleFull());
    document.addEventListener("fullscreenchange", () => {
      if (!document.fullscreenElement) this.pane.classList.remove("full");
    });
  }

  get visible(): boolean {
    return !this.pane.hidden;
  }

  get full(): boolean {
    return this.pane.classList.contains("full");
  }

  /** Shows or hides the pane; returns whether it is visible. Throws when WebGL is unavailable. */
  setVisible(visible: boolean, doc: LevelDocument | null): boolean {
    this.pane.hidden = !visible;
    if (!visible) this.pane.classList.remove("full");
    if (visible) {
      if (!this.view) {
        this.view = new View3D(this.canvas);
        this.view.onPick = (pick) => this.onPick(pick);
      }
      if (doc) this.flush(doc);
    }
    this.onToggle();
    return visible;
  }

  /** Fills the window with the 3D view (the browser's full screen when allowed), or back. */
  toggleFull(): void {
    if (!this.visible) return;
    const full = !this.full;
    this.pane.classList.toggle("full", full);
    if (full) this.pane.requestFullscreen?.().catch(() => {});
    else if (document.fullscreenElement) void document.exitFullscreen().catch(() => {});
    this.view?.invalidate();
  }

  /** A document change: rebuilt now when visible, remembered otherwise. */
  update(doc: LevelDocument, change: ChangeSummary): void {
    if (change.reason === "Load") {
      this.stale = "all";
      this.refit = true;
    } else if (change.all) this.stale = "all";
    else if (this.stale !== "all") for (const s of change.sectors) this.stale.add(s);
    if (this.visible && this.view) this.flush(doc);
  }

  private flush(doc: LevelDocument): void {
    const view = this.view!;
    const stale = this.stale;
    this.stale = new Set();
    view.setDocument(doc, stale === "all" ? undefined : [...stale]);
    if (this.refit) {
      view.frameLevel(doc);
      this.refit = false;
    }
  }
}
