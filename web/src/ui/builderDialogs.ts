// The stair builder's dialog (the sector's right-click menu, or Stairs… in its
// properties): how many steps, how high each, up or down, and the wall the
// stairs start from. The editor core cuts and steps the sector
// (editor/ops/builders.ts, one command, so one undo step); this only asks.

import type { EdgePair, Point, StairOptions } from "../editor";
import type { LevelDocument } from "../level";
import { modal } from "./dialogs";
import { el } from "./dom";

/** Doom's usual step: stair-building specials raise each step 8 (or 16, the turbo ones). */
export const DEFAULT_STAIRS: StairOptions = { steps: 4, stepHeight: 16, direction: "up" };

export interface StairWall {
  edge: EdgePair;
  /** "south wall, 256 long (vertices 0–1)". */
  label: string;
}

const COMPASS = ["east", "north-east", "north", "north-west", "west", "south-west", "south", "south-east"];

/** The walls of the sector's outline, named by the side of the sector they are on. */
export function stairWalls(doc: LevelDocument, sector: number): StairWall[] {
  const outer = doc.sectors[sector]?.polygons[0]?.outer ?? [];
  return outer.map((from, k) => {
    const to = outer[(k + 1) % outer.length];
    const a = doc.vertices[from],
      b = doc.vertices[to];
    // The interior is on the loop's left: the wall faces out to its right.
    const angle = Math.atan2(-(b.x - a.x), b.y - a.y);
    const side = COMPASS[(Math.round(angle / (Math.PI / 4)) + 8) % 8];
    return { edge: [from, to] as const, label: `${side} wall, ${Math.round(Math.hypot(b.x - a.x, b.y - a.y))} long (vertices ${from}–${to})` };
  });
}

/** Where the stairs start by default: a wall (a selected edge), a point (the menu's click: the wall nearest it), or neither (the longest wall). */
export type StairStart = EdgePair | Point | null;

/** The wall `start` names, the one nearest it, or the longest. */
function preferredWall(doc: LevelDocument, walls: readonly StairWall[], start: StairStart): number {
  if (Array.isArray(start)) {
    const [a, b] = start as EdgePair;
    const at = walls.findIndex((w) => (w.edge[0] === a && w.edge[1] === b) || (w.edge[0] === b && w.edge[1] === a));
    if (at >= 0) return at;
  }
  const point = Array.isArray(start) ? null : (start as Point | null);
  const measure = (w: StairWall) => {
    const a = doc.vertices[w.edge[0]],
      b = doc.vertices[w.edge[1]];
    if (!point) return -Math.hypot(b.x - a.x, b.y - a.y);
    const dx = b.x - a.x,
      dy = b.y - a.y;
    const t = Math.max(0, Math.min(1, ((point.x - a.x) * dx + (point.y - a.y) * dy) / (dx * dx + dy * dy || 1)));
    return Math.hypot(point.x - (a.x + t * dx), point.y - (a.y + t * dy));
  };
  let best = 0;
  walls.forEach((w, i) => {
    if (measure(w) < measure(walls[best])) best = i;
  });
  return best;
}

/** Asks for the stairs of `sector`; resolves with the wall and options, or null when cancelled. */
export function stairsDialog(doc: LevelDocument, sector: number, start: StairStart): Promise<{ edge: EdgePair; options: StairOptions } | null> {
  const walls = stairWalls(doc, sector);
  return new Promise((resolve) => {
    const wall = el("select", { id: "stairs-edge", "aria-label": "The wall the stairs start from" });
    walls.forEach((w, i) => wall.append(el("option", { value: String(i), text: w.label })));
    wall.value = String(preferredWall(doc, walls, start));
    const steps = el("input", {
      type: "number",
      id: "stairs-steps",
      min: "2",
      step: "1",
      value: String(DEFAULT_STAIRS.steps),
      "aria-label": "Number of steps",
    });
    const height = el("input", {
      type: "number",
      id: "stairs-height",
      min: "1",
      step: "1",
      value: String(DEFAULT_STAIRS.stepHeight),
      "aria-label": "Step height",
    });
    const direction = el("select", { id: "stairs-direction", "aria-label": "Up or down from the wall" });
    direction.append(el("option", { value: "up", text: "up, away from the wall" }), el("option", { value: "down", text: "down, away from the wall" }));
    const apply = el("button", { type: "submit", id: "stairs-apply", text: "Build" });
    const cancel = el("button", { type: "button", text: "Cancel" });
    const form = el(
      "form",
      { class: "modal", role: "dialog", "aria-modal": "true", "aria-labelledby": "stairs-title" },
      el("h2", { id: "stairs-title", text: `Build stairs in sector ${sector}` }),
      el("p", {
        class: "muted",
        text: "Cuts the sector into strips parallel to the wall; each strip's floor is one step from the last, the first one step from the sector's floor.",
      }),
      el("label", { class: "modal-field" }, "Start from", wall),
      el("label", { class: "modal-field" }, "Steps", steps),
      el("label", { class: "modal-field" }, "Step height (map units; Doom's are 8 or 16)", height),
      el("label", { class: "modal-field" }, "Direction", direction),
      el("div", { class: "modal-actions" }, cancel, apply),
    );
    const close = modal(form, "stairs-dialog", () => resolve(null));
    cancel.addEventListener("click", () => {
      close();
      resolve(null);
    });
    form.addEventListener("submit", (event) => {
      event.preventDefault();
      close();
      resolve({
        edge: walls[Number(wall.value)].edge,
        options: { steps: Number(steps.value), stepHeight: Number(height.value), direction: direction.value === "down" ? "down" : "up" },
      });
    });
    steps.focus();
    steps.select();
  });
}
