// What the units panel says about a unit: state and flag names, order
// descriptions, the inspector's rows. Pure formatting.

import type { UnitOrder } from "../level/types";
import { UnitState, type UnitInspection } from "../engine/frames";

export const STATE_NAMES: Record<number, string> = {
  [UnitState.Idle]: "Idle",
  [UnitState.WaitingForPath]: "WaitingForPath",
  [UnitState.Moving]: "Moving",
  [UnitState.IncrementWaypoint]: "IncrementWaypoint",
  [UnitState.ReachedGoal]: "ReachedGoal",
  [UnitState.Holding]: "Holding",
  [UnitState.PathFailed]: "PathFailed",
};
export const COLLISION_STATES = ["unresolved", "resolving", "resolved"];
/** WW_UNIT_FLAG_* (include/ww/world.h): what cooperation is doing to the unit. */
export const FLAG_NAMES: [number, string][] = [
  [1, "moving out of the way"],
  [2, "paused"],
  [4, "slowed"],
  [8, "avoiding"],
  [16, "waiting"],
  [32, "in formation"],
  [64, "returning"],
];

export function inspectionRows(u: UnitInspection): Record<string, string> {
  const collisions = u.collisions.map((c) => `unit ${c.other} ${COLLISION_STATES[c.state] ?? c.state}${c.immediate ? "" : " (predicted)"}`);
  return {
    unit: `${u.unit} (thing ${u.thingIndex})`,
    state: STATE_NAMES[u.state] ?? String(u.state),
    position: `${u.x.toFixed(1)}, ${u.y.toFixed(1)}`,
    speed: u.speed.toFixed(1),
    heading: `${((u.heading * 180) / Math.PI).toFixed(0)}°`,
    sector: String(u.sector),
    cooperation:
      FLAG_NAMES.filter(([bit]) => u.flags & bit)
        .map(([, name]) => name)
        .join(", ") || "none",
    order: u.order ? `${describeOrder(u.order)}${u.previewOrder ? " (preview)" : ""}` : u.info.orderKind === "formation" ? "group order" : "none",
    "corners left": String(u.info.cornersLeft),
    waypoint: u.info.orderCount ? `${u.info.orderIndex + 1} of ${u.info.orderCount}` : "—",
    collisions: collisions.length ? collisions.join(", ") : "none",
    group: u.info.group ? `member ${u.info.groupIndex}${u.info.slot ? ` · slot ${u.info.slot.x.toFixed(0)}, ${u.info.slot.y.toFixed(0)}` : ""}` : "none",
  };
}

export function describeOrder(order: UnitOrder): string {
  switch (order.kind) {
    case "move":
      return `move to (${order.to.x}, ${order.to.y})`;
    case "waypoints":
      return `route of ${order.points.length} points`;
    case "patrol":
      return `patrol ${order.mode === "loop" ? "loop" : "back-and-forth"} of ${order.points.length} points`;
    case "stop":
      return "stop";
    case "hold":
      return "hold";
    case "play":
      return `play move ${JSON.stringify(order.move)}`;
  }
}
