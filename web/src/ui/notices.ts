// Messages for the user: the error banner, the problem list of a level that
// failed validation (or loaded with warnings), and the progress bar.

import type { Problem } from "../level/types";
import { el } from "./dom";

export class Banner {
  private readonly text: HTMLElement;

  constructor(private readonly root: HTMLElement) {
    this.text = root.querySelector(".banner-text")!;
    root.querySelector(".banner-close")!.addEventListener("click", () => this.hide());
  }

  /** Shows a message, optionally with one action button (which also dismisses the banner). */
  show(message: string, kind: "error" | "info" = "error", action?: { label: string; run: () => void }): void {
    this.text.textContent = message;
    this.root.dataset.kind = kind;
    this.root.querySelector(".banner-action")?.remove();
    if (action) {
      const button = el("button", { type: "button", class: "banner-action", text: action.label });
      button.addEventListener("click", () => {
        this.hide();
        action.run();
      });
      this.text.after(button);
    }
    this.root.hidden = false;
  }

  hide(): void {
    this.root.hidden = true;
    this.root.querySelector(".banner-action")?.remove();
  }
}

function problemItem(problem: Problem): HTMLElement {
  return el(
    "li",
    { class: `problem ${problem.severity}` },
    el("span", { class: "problem-severity", text: problem.severity }),
    el("span", { class: "problem-message", text: problem.message }),
    el("code", { class: "problem-path", text: problem.path }),
  );
}

/** Shows validation problems: errors listed in full, warnings behind an expandable count. */
export class ProblemList {
  constructor(private readonly root: HTMLElement) {}

  /** Shows problems, and with `notes` what an import changed or left out (each a sentence). */
  show(title: string, problems: readonly Problem[], notes: readonly string[] = []): void {
    const errors = problems.filter((p) => p.severity === "error");
    const warnings = problems.filter((p) => p.severity !== "error");
    if (errors.length === 0 && warnings.length === 0 && notes.length === 0) {
      this.hide();
      return;
    }
    const close = el("button", { type: "button", class: "problems-close", "aria-label": "Dismiss problems", text: "×" });
    close.addEventListener("click", () => this.hide());
    const heading = el("div", { class: "problems-heading" }, el("strong", { text: title }), close);
    const body: HTMLElement[] = [heading];
    if (errors.length > 0) body.push(el("ul", { class: "problem-errors" }, ...errors.map(problemItem)));
    if (warnings.length > 0) {
      body.push(
        el(
          "details",
          { class: "problem-warnings" },
          el("summary", { text: `${warnings.length} warning${warnings.length === 1 ? "" : "s"}` }),
          el("ul", {}, ...warnings.slice(0, 500).map(problemItem)),
        ),
      );
    }
    if (notes.length > 0) {
      body.push(
        el(
          "details",
          { class: "problem-notes", id: "import-notes" },
          el("summary", { text: `${notes.length} import note${notes.length === 1 ? "" : "s"}` }),
          el("ul", {}, ...notes.slice(0, 500).map((note) => el("li", { class: "problem note", text: note }))),
        ),
      );
    }
    this.root.dataset.kind = errors.length > 0 ? "error" : "warning";
    this.root.replaceChildren(...body);
    this.root.hidden = false;
  }

  hide(): void {
    this.root.hidden = true;
    this.root.replaceChildren();
  }
}

export class ProgressBar {
  private readonly label: HTMLElement;
  private readonly bar: HTMLElement;

  constructor(private readonly root: HTMLElement) {
    this.label = root.querySelector(".progress-label")!;
    this.bar = root.querySelector(".progress-bar")!;
  }

  show(label: string, fraction: number): void {
    this.label.textContent = label;
    this.bar.style.width = `${Math.round(Math.min(1, Math.max(0, fraction)) * 100)}%`;
    this.root.hidden = false;
  }

  hide(): void {
    this.root.hidden = true;
  }
}
