// The issue panel: the validator's problems with the current document, live.
// Each shows its sentence; clicking one zooms the plan view to where it is,
// and a quick fix button appears where the repair is obvious.

import type { LevelDocument, Problem } from "../level";
import { el } from "./dom";
import { quickFix, type QuickFix } from "./quickFixes";

const SHOWN = 200;

export interface IssueHost {
  zoomTo(point: { x: number; y: number }): void;
  fix(fix: QuickFix): void;
  editable(): boolean;
}

export class IssuePanel {
  constructor(private readonly root: HTMLElement, private readonly host: IssueHost) {}

  render(doc: LevelDocument | null, problems: readonly Problem[]): void {
    const errors = problems.filter((p) => p.severity === "error").length;
    const heading = el("h2", { text: problems.length ? `Issues (${problems.length})` : "Issues" });
    const section = el("section", { class: "panel-section", id: "issues", "data-count": problems.length, "data-errors": errors }, heading);
    if (!doc || problems.length === 0) {
      section.append(el("p", { class: "empty" }, doc ? "No problems: the level is valid." : "No level loaded."));
      this.root.replaceChildren(section);
      return;
    }
    const list = el("ul", { class: "issue-list" });
    for (const problem of problems.slice(0, SHOWN)) {
      const item = el(
        "li",
        { class: `issue ${problem.severity}`, "data-code": problem.code, title: problem.at ? "Show on the map" : problem.path },
        el("span", { class: "issue-message", text: problem.message }),
      );
      if (problem.at) {
        const at = problem.at;
        item.classList.add("locatable");
        item.addEventListener("click", () => this.host.zoomTo(at));
      }
      const fix = this.host.editable() ? quickFix(doc, problem) : undefined;
      if (fix) {
        const button = el("button", { type: "button", class: "issue-fix", text: fix.label });
        button.addEventListener("click", (event) => {
          event.stopPropagation();
          this.host.fix(fix);
        });
        item.append(button);
      }
      list.append(item);
    }
    section.append(list);
    if (problems.length > SHOWN) section.append(el("p", { class: "muted", text: `…and ${problems.length - SHOWN} more.` }));
    this.root.replaceChildren(section);
  }
}
