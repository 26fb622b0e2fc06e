// The issue panel: the validator's problems with the current document, live.
// Each shows its sentence; clicking one zooms the plan view to where it is,
// and a quick fix button appears where the repair is obvious.

import type { LevelDocument, Problem } from "../level";
import { el, showContent } from "./dom";
import { quickFix, type QuickFix } from "../editor/quickFixes";

const SHOWN = 200;

export interface IssueHost {
  /** The current document (a quick fix is worked out again from it when clicked). */
  document(): LevelDocument | null;
  zoomTo(point: { x: number; y: number }): void;
  fix(fix: QuickFix): void;
  editable(): boolean;
}

export class IssuePanel {
  constructor(
    private readonly root: HTMLElement,
    private readonly host: IssueHost,
  ) {}

  render(doc: LevelDocument | null, problems: readonly Problem[]): void {
    const errors = problems.filter((p) => p.severity === "error").length;
    const heading = el("h2", { text: problems.length ? `Issues (${problems.length})` : "Issues" });
    const section = el("section", { class: "panel-section", id: "issues", "data-count": problems.length, "data-errors": errors }, heading);
    if (!doc || problems.length === 0) {
      section.append(el("p", { class: "empty" }, doc ? "No problems: the level is valid." : "No level loaded."));
      showContent(this.root, section);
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
          // The panel may be kept across edits that leave the problems as they were: fix the document as it is now.
          const current = this.host.document();
          const now = current && quickFix(current, problem);
          if (now) this.host.fix(now);
        });
        item.append(button);
      }
      list.append(item);
    }
    section.append(list);
    if (problems.length > SHOWN) section.append(el("p", { class: "muted", text: `…and ${problems.length - SHOWN} more.` }));
    // Listeners depend on each problem's place and fix, which the markup shows, and on editability.
    section.dataset.editable = String(this.host.editable());
    showContent(this.root, section);
  }
}
