// Modal dialogs: the WAD map picker and the core crash report (and the modal
// helper the share dialog uses).

import type { CrashReport } from "../engine/protocol";
import { el } from "./dom";
import type { MapSummary } from "../import/importProtocol";

/** Opens a modal and returns a function that closes it. Escape closes it too, calling `onCancel`. */
export function modal(content: HTMLElement, id: string, onCancel: () => void): () => void {
  const backdrop = el("div", { class: "modal-backdrop", id }, content);
  let open = true;
  const close = () => {
    if (!open) return;
    open = false;
    window.removeEventListener("keydown", onKey, true);
    backdrop.remove();
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.key === "Escape") {
      event.stopPropagation();
      close();
      onCancel();
    }
  };
  window.addEventListener("keydown", onKey, true);
  document.body.append(backdrop);
  return close;
}

/** Lets the user choose one map of a WAD. Resolves with its name, or null when cancelled. */
export function pickMap(fileName: string, maps: readonly MapSummary[]): Promise<string | null> {
  return new Promise((resolve) => {
    const list = el("ul", { class: "map-list", role: "listbox", "aria-label": "Maps" });
    const cancel = el("button", { type: "button", text: "Cancel" });
    const dialog = el(
      "div",
      { class: "modal", role: "dialog", "aria-modal": "true", "aria-labelledby": "map-picker-title" },
      el("h2", { id: "map-picker-title", text: `Choose a map from ${fileName}` }),
      el("p", { class: "muted", text: `${maps.length} map${maps.length === 1 ? "" : "s"} in this WAD.` }),
      list,
      el("div", { class: "modal-actions" }, cancel),
    );
    const close = modal(dialog, "map-picker", () => resolve(null));
    for (const map of maps) {
      const button = el(
        "button",
        { type: "button", class: "map-item", role: "option", "data-map": map.name },
        el("span", { class: "map-name", text: map.name }),
        el("span", { class: "map-title", text: mapTitleText(map) }),
        el("span", { class: "map-detail", text: map.sectors !== undefined ? `${map.sectors} sectors` : (map.format ?? "") }),
      );
      button.addEventListener("click", () => {
        close();
        resolve(map.name);
      });
      list.append(el("li", {}, button));
    }
    cancel.addEventListener("click", () => {
      close();
      resolve(null);
    });
    (list.querySelector("button") ?? cancel).focus();
  });
}

/** A map's title without the marker name it repeats ("MAP12: Railroads" → "Railroads"); "" when it has none. */
export function mapTitleText(map: MapSummary): string {
  const title = map.title ?? "";
  if (!title.toUpperCase().startsWith(map.name.toUpperCase())) return title;
  return title.slice(map.name.length).replace(/^\s*[:\-–—]?\s*/, "") || title;
}

/** What a crash report holds, as the dialog tells the user before they send it. */
export const CRASH_REPORT_CONTENTS =
  "The report holds the time, the core build, the trap and its stack, the last messages sent to the core " +
  "(their names and small values; level data only as sizes), the page address without its query and # part, " +
  "and the browser's name. It holds no level content, no private link key and no edit token.";

/**
 * The crash report's text. Nothing secret leaves the browser in it: the page
 * address drops its query and fragment (a private link's "#k=" key, a "#z="
 * level), and every field is scrubbed of link fragments and bearer tokens.
 */
export function crashReportText(report: CrashReport, page: { origin: string; pathname: string; hash: string } = location): string {
  const text = [
    "Wrightwood core crash report",
    `Time: ${report.time}`,
    `Core build: ${report.buildId}`,
    `Trap: ${report.message}`,
    "",
    "Stack:",
    report.stack || "(none)",
    "",
    "Last messages sent to the core worker (oldest first):",
    ...(report.lastMessages.length ? report.lastMessages.map((m) => `  ${m}`) : ["  (none)"]),
    "",
    `Page: ${page.origin}${page.pathname}`,
    `Browser: ${globalThis.navigator?.userAgent ?? "unknown"}`,
  ].join("\n");
  return redactSecrets(text, page.hash);
}

/** Removes link fragments ("#k=", "#z=", and the page's own `hash`) and bearer or edit tokens from `text`. */
export function redactSecrets(text: string, hash = ""): string {
  let out = text;
  // The page's own fragment values (a key, a level), wherever they were copied to.
  for (const value of new URLSearchParams(hash.replace(/^#/, "")).values()) {
    if (value.length >= 8) out = out.split(value).join("<removed>");
  }
  return out.replace(/#[kz]=[A-Za-z0-9_=-]*/g, "#<removed>").replace(/\b(Bearer\s+|edit[-_ ]?token["'=:\s]+)[A-Za-z0-9_.~+/=-]+/gi, "$1<removed>");
}

/** Shows the crash report with Copy and Close buttons. */
export function showCrash(report: CrashReport): void {
  document.getElementById("crash-dialog")?.remove();
  const text = crashReportText(report);
  const area = el("textarea", { class: "crash-report mono", readonly: true, rows: 14, spellcheck: "false", "aria-label": "Crash report" });
  area.value = text;
  const copy = el("button", { type: "button", class: "primary", text: "Copy report" });
  const closeButton = el("button", { type: "button", text: "Close" });
  const copied = el("span", { class: "muted copy-status", role: "status" });
  const dialog = el(
    "div",
    { class: "modal crash", role: "alertdialog", "aria-modal": "true", "aria-labelledby": "crash-title" },
    el("h2", { id: "crash-title", text: "The simulation core crashed" }),
    el(
      "p",
      {},
      "The core was restarted and your level was loaded into it again; nothing in your document was lost. ",
      "Please send this report to the developers.",
    ),
    el("p", { class: "muted", "data-field": "crash-contents", text: CRASH_REPORT_CONTENTS }),
    el(
      "dl",
      { class: "crash-summary" },
      el("dt", { text: "Core build" }),
      el("dd", { class: "mono", "data-field": "crash-build", text: report.buildId }),
      el("dt", { text: "Trap" }),
      el("dd", { class: "mono", "data-field": "crash-message", text: report.message }),
      el("dt", { text: "Time" }),
      el("dd", { class: "mono", text: report.time }),
    ),
    area,
    el("div", { class: "modal-actions" }, copied, copy, closeButton),
  );
  const close = modal(dialog, "crash-dialog", () => {});
  copy.addEventListener("click", async () => {
    try {
      await navigator.clipboard.writeText(text);
      copied.textContent = "Copied to the clipboard.";
    } catch {
      area.focus();
      area.select();
      const ok = document.execCommand("copy");
      copied.textContent = ok ? "Copied to the clipboard." : "Select the text and copy it (Ctrl+C).";
    }
  });
  closeButton.addEventListener("click", close);
  closeButton.focus();
}

/**
 * Asks before something replaces a level with changes. Resolves true when the
 * user goes ahead, false on Cancel or Escape (then nothing changes).
 */
export function confirmReplace(current: string, next: string): Promise<boolean> {
  return new Promise((resolve) => {
    const go = el("button", { type: "button", class: "primary", "data-answer": "replace", text: `Open ${next}` });
    const cancel = el("button", { type: "button", "data-answer": "cancel", text: "Cancel" });
    const dialog = el(
      "div",
      { class: "modal", role: "dialog", "aria-modal": "true", "aria-labelledby": "replace-title" },
      el("h2", { id: "replace-title", text: `"${current}" has changes that are not saved` }),
      el("p", {
        text: `Opening ${next} replaces it. It stays in the Recent list of this browser, where you can open it again; Save (Ctrl+S) downloads it as a file.`,
      }),
      el("div", { class: "modal-actions" }, cancel, go),
    );
    const close = modal(dialog, "replace-dialog", () => resolve(false));
    go.addEventListener("click", () => {
      close();
      resolve(true);
    });
    cancel.addEventListener("click", () => {
      close();
      resolve(false);
    });
    cancel.focus();
  });
}
