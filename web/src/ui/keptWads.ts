// The "Kept WADs" dialog: the WADs this browser keeps as resources
// (doom/resourceStore.ts), which of them the open level uses, and a Remove
// button for each. A removed WAD is gone from the browser only; the levels
// naming it still open, and say which file to drop to get its textures back.

import type { KeptWad, ResourceLibrary } from "../doom/resourceStore";
import { describeSize } from "../doom/resources";
import type { LevelResource } from "../level/types";
import { modal } from "./dialogs";
import { el } from "./dom";

/** Shows the dialog; `used` are the open level's resources; `removed` is told each WAD removed. */
export async function showKeptWads(library: ResourceLibrary, used: readonly LevelResource[], removed: (wad: KeptWad) => void): Promise<void> {
  let wads: KeptWad[] = [];
  let failure: string | undefined;
  try {
    wads = await library.list();
  } catch (error) {
    failure = `The kept WADs could not be read: ${(error as Error).message}.`;
  }
  const list = el("ul", { class: "kept-wads", "aria-label": "WADs kept in this browser" });
  const summary = el("p", { class: "muted" });
  const close = el("button", { type: "button", text: "Close" });
  const render = () => {
    const total = wads.reduce((sum, w) => sum + w.size, 0);
    summary.textContent = failure
      ? failure
      : wads.length
        ? `${wads.length} WAD${wads.length === 1 ? "" : "s"} (${describeSize(total)}) kept in this browser for the levels that name them. Removing one frees its space; a level naming it then shows flat colours until it is dropped on the page again.`
        : "No WAD is kept in this browser. A WAD you drop on the page is kept here, so the levels made from it show their textures next time.";
    list.replaceChildren(
      ...wads.map((wad) => {
        const inUse = used.some((r) => r.sha256 === wad.sha256);
        const remove = el("button", { type: "button", class: "kept-wad-remove", "data-sha256": wad.sha256, text: "Remove" });
        remove.addEventListener("click", () => {
          remove.disabled = true;
          library.remove(wad.sha256).then(
            () => {
              wads = wads.filter((w) => w.sha256 !== wad.sha256);
              removed(wad);
              render();
            },
            (error: Error) => {
              remove.disabled = false;
              summary.textContent = `Could not remove ${wad.name}: ${error.message}.`;
            },
          );
        });
        return el(
          "li",
          { class: "kept-wad", "data-sha256": wad.sha256 },
          el("span", { class: "kept-wad-name", text: wad.name }),
          el("span", {
            class: "muted",
            text: `${describeSize(wad.size)} · kept ${new Date(wad.storedAt).toLocaleDateString()} · SHA-256 ${wad.sha256.slice(0, 12)}…${inUse ? " · used by this level" : ""}`,
          }),
          remove,
        );
      }),
    );
  };
  render();
  const dialog = el(
    "div",
    { class: "modal", role: "dialog", "aria-modal": "true", "aria-labelledby": "kept-wads-title" },
    el("h2", { id: "kept-wads-title", text: "Kept WADs" }),
    summary,
    list,
    el("div", { class: "modal-actions" }, close),
  );
  const shut = modal(dialog, "kept-wads-dialog", () => {});
  close.addEventListener("click", shut);
  close.focus();
}
