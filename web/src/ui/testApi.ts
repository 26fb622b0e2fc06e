// window.wrightwood: the test API end-to-end tests use to read state and map
// world to page coordinates, while they act on the page with mouse and keyboard.
// Keep these names stable; tests rely on them.

import type { LevelDocument } from "../level/types";
import type { Point } from "./camera";

export interface WrightwoodTestApi {
  /** A plain JSON-compatible deep copy of the current document, or null. */
  document(): LevelDocument | null;
  /** The editor mode: "view", or "read-only" while a shared level is shown read-only. */
  mode(): string;
  /** Whether the level shown is a shared level the editor must not modify. */
  readOnly(): boolean;
  /**
   * Makes a link to the current level as the Share dialog does (uploading it
   * for "public" and "private"; the page then shows that shared level) and
   * copies it; resolves with the URL. Rejects with the dialog's message.
   */
  shareLink(kind: "public" | "private" | "fragment"): Promise<string>;
  /** Page coordinates (as Playwright's page.mouse uses) of a world point. */
  worldToScreen(x: number, y: number): Point;
  /** World coordinates of a page point. */
  screenToWorld(x: number, y: number): Point;
  /** The last sector index the core answered for the mouse position, -1 for none. */
  hoveredSector(): number;
  /** Whether a level is loaded into the core and drawn. */
  ready(): boolean;
  /** Validates and loads a document; rejects when it has errors or the core refuses it. */
  loadDocument(doc: unknown): Promise<void>;
  /** Makes the core trap, to prove crash capture. */
  coreCrashTest(): Promise<void>;
  /** How many core crashes were captured. */
  crashCount(): number;
}

declare global {
  interface Window {
    wrightwood: WrightwoodTestApi;
  }
}

export function installTestApi(api: WrightwoodTestApi): void {
  window.wrightwood = api;
}
