// What tools receive and share. Tools are small state machines driven by
// plain event objects in world coordinates, so tests drive them without a DOM.

import type { Point } from "../doc";
import type { SnapSettings } from "../snap";
import type { EditorStore } from "../store";

export interface ToolPointerEvent {
  /** World position, map units (y up). */
  x: number;
  y: number;
  shift?: boolean;
  /** Alt (Option) held: a drag of the selection rotates it instead of moving it. */
  alt?: boolean;
  /** 0 primary, 2 secondary. */
  button?: number;
}

export interface ToolKeyEvent {
  /** As KeyboardEvent.key: "Enter", "Escape", "Backspace", "Delete", "v", ... */
  key: string;
  shift?: boolean;
  ctrl?: boolean;
  /** Where the pointer is in the plan (world coordinates), for keys that act there (I inserts a vertex). */
  at?: { x: number; y: number };
}

export interface ToolContext {
  store: EditorStore;
  snap: SnapSettings;
  /** Shows a message to the user (a refusal, a hint). */
  notify(message: string): void;
}

/** What the view draws for the tool on top of the document. */
export interface ToolOverlay {
  /** The outline or line being drawn, snapped. */
  points?: Point[];
  /** The snapped pointer position. */
  cursor?: Point;
  /** The selection box being dragged. */
  box?: { from: Point; to: Point };
  /** The closed outline a rectangle or circle drag would make. */
  outline?: Point[];
  /** Measurements to show while drawing (lengths, angles, sizes), in world coordinates. */
  labels?: { at: Point; text: string }[];
}

export interface Tool {
  readonly name: string;
  /** Current state, for tests and the status bar. */
  readonly state: string;
  down(event: ToolPointerEvent): void;
  move(event: ToolPointerEvent): void;
  up(event: ToolPointerEvent): void;
  /**
   * Whether a press at this point would be the tool's own: it picks up something
   * to drag there, or continues a shape in progress. The units preview leaves
   * such presses to the tool and takes the others for its selection box.
   */
  grabs(event: ToolPointerEvent): boolean;
  /** Returns whether the tool handled the key. */
  key(event: ToolKeyEvent): boolean;
  overlay(): ToolOverlay;
  /** Abandons whatever is in progress (switching tools). */
  cancel(): void;
}
