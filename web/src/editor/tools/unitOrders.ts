// The unit order and placement tool: places things, and draws an order for
// the selected units point by point (a route, a patrol loop or a back-and-forth
// patrol) that is stored in the document as one command when it is finished.
// A one-point route for exactly a group's members becomes the group's move, so
// the group keeps its formation. The units panel (ui/unitPreview.ts) gives it
// snapped world points and keys; it shows the tool's messages and redraws when
// told to.
//
// States: idle → drawing (points) → idle (finished or cancelled).

import { MAX_ORDER_POINTS, type LevelDocument, type OrderPoint, type UnitOrder } from "../../level/types";
import type { Point } from "../doc";
import type { Command } from "../store";
import { routeOrder, thingCommands, wholeGroupOf, type PlaceableThing } from "../thingOps";

export type RouteKind = "route" | "loop" | "pingpong";

export const ROUTE_LABELS: Record<RouteKind, string> = { route: "Route", loop: "Patrol loop", pingpong: "Patrol back-and-forth" };

/** An order being drawn: its kind, the points so far (snapped) and the units it is for. */
export interface RouteDraft {
  readonly kind: RouteKind;
  readonly points: readonly OrderPoint[];
  readonly units: readonly number[];
}

export interface UnitOrderContext {
  document(): LevelDocument | null;
  /** Runs a command on the document; false when it was refused (the host says why). */
  run(command: Command): boolean;
  /** Shows a message to the user (a hint, a refusal, what was stored). */
  notify(message: string): void;
  /**
   * The drawing changed: "points" when a point was added or removed, "draft"
   * when drawing began or ended (the panel's buttons change too).
   */
  changed(what: "points" | "draft"): void;
}

export class UnitOrderTool {
  readonly name = "unit-orders";
  /** The thing type `place` puts down. */
  placeType: PlaceableThing = "unit";
  private current: { kind: RouteKind; points: OrderPoint[]; units: number[] } | null = null;

  constructor(private readonly context: UnitOrderContext) {}

  get state(): "idle" | "drawing" {
    return this.current ? "drawing" : "idle";
  }

  /** The order being drawn, or null. */
  get draft(): RouteDraft | null {
    return this.current;
  }

  /** Places a thing of `placeType` at a (snapped) point, rounded to whole map units. */
  place(at: Point): boolean {
    const x = Math.round(at.x),
      y = Math.round(at.y);
    if (!this.context.run(thingCommands.placeThing(this.placeType, { x, y }))) return false;
    this.context.notify(`Placed a ${this.placeType} at (${x}, ${y}). Ctrl+Z undoes it.`);
    return true;
  }

  /** Stores an order (or clears it, undefined) on the given units at once. */
  setOrder(units: readonly number[], order: UnitOrder | undefined): void {
    if (!units.length) return this.context.notify("Select units first (things mode, T).");
    this.context.run(thingCommands.setUnitOrders(units, order));
  }

  /** Starts drawing an order for these units; refused when there are none. */
  begin(kind: RouteKind, units: readonly number[]): boolean {
    if (!units.length) {
      this.context.notify("Select units first (things mode, T), then draw their route.");
      return false;
    }
    this.current = { kind, points: [], units: units.slice() };
    this.context.notify(`${ROUTE_LABELS[kind]}: click points in the plan view; Enter or double-click finishes, Backspace removes the last point, Esc cancels.`);
    this.context.changed("draft");
    return true;
  }

  /** Adds a (snapped) point to the order being drawn; refused when it is full. */
  addPoint(point: Point): boolean {
    const draft = this.current;
    if (!draft) return false;
    if (draft.points.length >= MAX_ORDER_POINTS) {
      this.context.notify(`A route holds at most ${MAX_ORDER_POINTS} points; press Enter to finish it.`);
      return false;
    }
    draft.points.push({ x: point.x, y: point.y });
    this.context.changed("points");
    return true;
  }

  removeLastPoint(): void {
    if (!this.current) return;
    this.current.points.pop();
    this.context.changed("points");
  }

  /**
   * Stores the order drawn so far and ends drawing; an order that cannot be
   * stored (no point, a patrol of one) is refused with a message and drawing
   * goes on. `repeatedLast`: drop trailing repeats of the last point first (a
   * double-click's two presses each added it).
   */
  finish(repeatedLast = false): boolean {
    const draft = this.current;
    if (!draft) return false;
    const p = draft.points;
    if (repeatedLast) while (p.length >= 2 && p[p.length - 1].x === p[p.length - 2].x && p[p.length - 1].y === p[p.length - 2].y) p.pop();
    const order = routeOrder(p, draft.kind);
    if (typeof order === "string") {
      this.context.notify(order);
      return false;
    }
    this.current = null;
    const doc = this.context.document();
    const group = doc && order.kind === "move" ? wholeGroupOf(doc, draft.units) : undefined;
    if (group !== undefined && order.kind === "move") {
      if (this.context.run(thingCommands.setGroupOrder(group, order.to)))
        this.context.notify(`Group ${JSON.stringify(group)} moves to (${order.to.x}, ${order.to.y}) in formation when the level starts.`);
    } else if (this.context.run(thingCommands.setUnitOrders(draft.units, order))) {
      this.context.notify(
        `${ROUTE_LABELS[draft.kind]} of ${p.length} point${p.length === 1 ? "" : "s"} stored for ${draft.units.length} unit${draft.units.length === 1 ? "" : "s"}.`,
      );
    }
    this.context.changed("draft");
    return true;
  }

  cancel(): void {
    if (!this.current) return;
    this.current = null;
    this.context.notify("Route cancelled.");
    this.context.changed("draft");
  }

  /** Keys while drawing: Enter finishes, Escape cancels, Backspace or Delete removes the last point. Returns whether the key was used. */
  key(key: string): boolean {
    if (!this.current) return false;
    if (key === "Enter") return (this.finish(), true);
    if (key === "Escape") return (this.cancel(), true);
    if (key === "Backspace" || key === "Delete") return (this.removeLastPoint(), true);
    return false;
  }
}
