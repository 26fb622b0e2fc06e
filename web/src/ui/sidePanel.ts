// The side panel: properties of the sector under the mouse and the level's stats.
// It renders from the document, the derived facts and the core's answers; it keeps nothing.

import type { LevelStats } from "../core/core";
import type { LevelDocument } from "../level/types";
import { el, showContent } from "./dom";
import type { LevelFacts } from "../level/facts";

export interface CoreInfo {
  buildId: string;
  stats?: LevelStats;
  memoryPeak?: number;
}

const numberFormat = new Intl.NumberFormat("en-US");

function row(label: string, field: string, value: Node | string): HTMLElement {
  return el("div", { class: "row" }, el("dt", { text: label }), el("dd", { "data-field": field }, value));
}

function material(name: string): Node {
  if (/^#[0-9a-fA-F]{6}$/.test(name)) {
    const swatch = el("span", { class: "swatch" });
    swatch.style.background = name;
    return el("span", { class: "material" }, swatch, name);
  }
  return el("span", { class: "material mono" }, name || "—");
}

function bytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KiB`;
  return `${(n / 1024 / 1024).toFixed(2)} MiB`;
}

export class SidePanel {
  constructor(private readonly root: HTMLElement) {}

  render(doc: LevelDocument | null, facts: LevelFacts | null, hovered: number, core: CoreInfo): void {
    showContent(this.root, this.sectorSection(doc, facts, hovered), this.levelSection(doc, facts, core));
  }

  private sectorSection(doc: LevelDocument | null, facts: LevelFacts | null, hovered: number): HTMLElement {
    const section = el("section", { id: "sector-panel", class: "panel-section" }, el("h2", { text: "Sector under the mouse" }));
    const sector = doc && hovered >= 0 ? doc.sectors[hovered] : undefined;
    const sectorFacts = facts && hovered >= 0 ? facts.sector(hovered) : undefined;
    if (!sector || !sectorFacts) {
      section.append(
        el("p", { class: "empty" }, "Move the mouse over a sector to see its properties."),
        el("dl", { hidden: true }, row("Index", "sector-index", "-1")),
      );
      return section;
    }
    section.append(
      el(
        "dl",
        {},
        row("Index", "sector-index", String(hovered)),
        row("Name", "sector-name", sector.name ?? "—"),
        row("Floor", "sector-floor", String(sector.floor)),
        row("Ceiling", "sector-ceiling", String(sector.ceiling)),
        row("Light", "sector-light", String(sector.light)),
        row("Floor material", "sector-floor-material", material(sector.floorMaterial)),
        row("Ceiling material", "sector-ceiling-material", material(sector.ceilingMaterial)),
        row("Tag", "sector-tag", String(sector.tag ?? 0)),
        row("Polygons", "sector-polygons", String(sectorFacts.polygons)),
        row("Holes", "sector-holes", String(sectorFacts.holes)),
        row("Area", "sector-area", `${numberFormat.format(sectorFacts.area)} u²`),
      ),
    );
    return section;
  }

  private levelSection(doc: LevelDocument | null, facts: LevelFacts | null, core: CoreInfo): HTMLElement {
    const section = el("section", { id: "level-panel", class: "panel-section" }, el("h2", { text: "Level" }));
    if (!doc || !facts) {
      section.append(el("p", { class: "empty" }, "No level loaded."));
      return section;
    }
    const list = el(
      "dl",
      {},
      row("Name", "level-name", doc.name),
      doc.source ? row("Source", "level-source", doc.source) : null,
      row("Vertices", "level-vertices", numberFormat.format(doc.vertices.length)),
      row("Sectors", "level-sectors", numberFormat.format(doc.sectors.length)),
      row("Walls", "level-walls", numberFormat.format(facts.wallCount)),
      row("Portals", "level-portals", numberFormat.format(facts.portalCount)),
      row("Edge records", "level-edges", numberFormat.format(doc.edges.length)),
      row("Things", "level-things", numberFormat.format(doc.things.length)),
      row("Size", "level-size", `${facts.bounds.maxX - facts.bounds.minX} × ${facts.bounds.maxY - facts.bounds.minY} u`),
    );
    section.append(list, el("h2", { text: "Core" }));
    const stats = core.stats;
    section.append(
      el(
        "dl",
        {},
        row("Build", "core-build", el("span", { class: "mono" }, core.buildId)),
        stats ? row("Grid", "core-grid", `${stats.gridWidth} × ${stats.gridHeight} cells of ${stats.cellSize} u`) : null,
        stats ? row("Level memory", "core-heap", bytes(stats.heapBytes)) : null,
        core.memoryPeak !== undefined ? row("Peak memory", "core-peak", bytes(core.memoryPeak)) : null,
      ),
    );
    return section;
  }
}
