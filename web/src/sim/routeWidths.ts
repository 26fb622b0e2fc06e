// Width warnings (docs/units.md, "Width warnings"): before the preview runs,
// the core is asked, for every ordered unit and formation, for the narrowest
// portal on the widest route to each of its goals (wwWorld_GetRouteNarrowest).
// A unit wider than that portal would stop with "path failed"; a formation
// wider than it breaks there and re-forms beyond; a goal with no route at all
// is said too. The route is the core's own portal graph and passability, so
// the warning and the simulation never disagree about what fits.

import { ProblemReport, sectorsLabel } from "../level/problems";
import { UNIT_DEFAULTS, type LevelDocument, type OrderPoint, type Problem, type Thing } from "../level/types";
import { groupKey, type Simulation } from "./simulation";

/** Most unit routes checked in one pass (a crowd of thousands shares a few routes: the first ones say enough). */
export const MAX_CHECKED_UNITS = 2000;

const round = (n: number) => String(Math.round(n * 10) / 10);
const point = (p: OrderPoint) => `(${round(p.x)}, ${round(p.y)})`;

/** The legs a unit's own order walks: from where it stands through each point (a patrol loop back to its first). */
function orderLegs(thing: Thing): [OrderPoint, OrderPoint][] {
  const order = thing.order;
  const points = order?.kind === "move" ? [order.to] : order?.kind === "waypoints" || order?.kind === "patrol" ? order.points : ([] as OrderPoint[]);
  const legs: [OrderPoint, OrderPoint][] = [];
  let from: OrderPoint = thing;
  for (const to of points) {
    legs.push([from, to]);
    from = to;
  }
  if (order?.kind === "patrol" && order.mode === "loop" && points.length > 1) legs.push([from, points[0]]);
  return legs;
}

/**
 * The width problems of `doc`'s units and groups, from `sim`: a Simulation
 * created from `doc` (so each group has laid out its formation for its
 * order). Warnings; each names the portal and, through `at`, shows where it is.
 */
export function routeWidthProblems(sim: Simulation, doc: LevelDocument): Problem[] {
  const report = new ProblemReport();
  const between = (sectors: [number, number]) => sectorsLabel(doc.sectors, sectors, false, " and ");
  const groups = new Map((doc.groups ?? []).map((g, index) => [groupKey(g.id), { group: g, index, members: [] as Thing[] }]));
  let checked = 0;
  doc.things.forEach((thing, index) => {
    if (thing.type !== "unit") return;
    const member = thing.unit?.group === undefined ? undefined : groups.get(groupKey(thing.unit.group));
    if (member) member.members.push(thing);
    if (checked >= MAX_CHECKED_UNITS) return;
    const groupGoal = member?.group.order?.to;
    const legs = groupGoal ? ([[thing, groupGoal]] as [OrderPoint, OrderPoint][]) : orderLegs(thing);
    if (legs.length === 0) return;
    checked += 1;
    const u = { ...UNIT_DEFAULTS, ...thing.unit };
    const who = `Unit (thing ${index})`;
    const path = groupGoal ? `$.groups[${member!.index}].order` : `$.things[${index}].order`;
    for (const [from, to] of legs) {
      if (sim.sectorAt(to.x, to.y) < 0) {
        report.add(
          "goal-unreachable",
          path,
          `${who} is ordered to ${point(to)}, outside every sector: it will stop with "path failed". Move the point onto the map.`,
          to,
        );
        return;
      }
      const route = sim.routeNarrowest(from, to, u.height, u.stepHeight);
      if (!route) {
        report.add(
          "goal-unreachable",
          path,
          `${who} has no way to ${point(to)} at any width: steps higher than its step height (${round(u.stepHeight)}), ceilings lower than its height (${round(u.height)}) or walls close every route. It will stop with "path failed".`,
          to,
        );
        return;
      }
      const wide = 2 * u.hardRadius;
      if (route.width < wide) {
        report.add(
          "unit-too-wide",
          path,
          `${who} is ${round(wide)} wide (hard radius ${round(u.hardRadius)}), but every route to ${point(to)} has a narrower portal: the widest route passes one ${round(route.width)} wide, between ${between(route.sectors)}. It will stop with "path failed"; widen that opening or give the unit a smaller hard radius.`,
          route,
        );
        return;
      }
    }
  });
  for (const { group, index, members } of groups.values()) {
    const to = group.order?.to;
    if (!group.formation || !to || members.length < 2 || sim.sectorAt(to.x, to.y) < 0) continue;
    const width = sim.groupWidth(group.id);
    const centre = { x: members.reduce((s, m) => s + m.x, 0) / members.length, y: members.reduce((s, m) => s + m.y, 0) / members.length };
    const height = Math.max(...members.map((m) => m.unit?.height ?? UNIT_DEFAULTS.height));
    const step = Math.min(...members.map((m) => m.unit?.stepHeight ?? UNIT_DEFAULTS.stepHeight));
    const route = sim.sectorAt(centre.x, centre.y) < 0 ? undefined : sim.routeNarrowest(centre, to, height, step);
    if (route && route.width < width) {
      report.add(
        "formation-too-wide",
        `$.groups[${index}].formation`,
        `Group ${JSON.stringify(group.id)}'s ${group.formation.shape} of ${members.length} is ${round(width)} wide, but its route to ${point(to)} passes a portal ${round(route.width)} wide, between ${between(route.sectors)}: it will break formation there and re-form beyond. Widen the opening to ${round(width)}, or use a narrower formation.`,
        route,
      );
    }
  }
  return report.finish();
}
