// The plan's thing legend: each kind of thing the level has, in the colour
// the plan draws it, with how many there are. Hidden when there are none.

import type { LevelDocument } from "../level/types";
import { THING_KIND_COLORS, THING_KIND_LABELS, thingKind, type ThingKind } from "../views/plan/thingKinds";
import { el, showContent } from "./dom";

export function renderThingLegend(root: HTMLElement, doc: LevelDocument | null): void {
  const counts = new Map<ThingKind, number>();
  for (const thing of doc?.things ?? []) counts.set(thingKind(thing.type), (counts.get(thingKind(thing.type)) ?? 0) + 1);
  root.hidden = counts.size === 0;
  const rows = (Object.keys(THING_KIND_LABELS) as ThingKind[])
    .filter((kind) => counts.has(kind))
    .map((kind) =>
      el(
        "li",
        { "data-kind": kind, "data-count": counts.get(kind)! },
        el("span", { class: "legend-dot", style: `border-color: ${THING_KIND_COLORS[kind]}` }),
        `${THING_KIND_LABELS[kind]} ${counts.get(kind)}`,
      ),
    );
  showContent(root, el("ul", { "aria-label": "Things by kind" }, ...rows));
}
