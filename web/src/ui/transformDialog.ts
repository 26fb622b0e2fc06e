// The Transform dialog (Ctrl+R): rotate the selection by any angle and scale
// it by any factor about its centre. The editor core does the work (one
// command each, so each is one undo step); this only asks for the numbers.

import { commands, isEmpty, type Editor } from "../editor";
import { modal } from "./dialogs";
import { el } from "./dom";

/** Asks for an angle and a factor and applies them to the editor's selection; resolves with a status line ("" when cancelled). */
export function transformSelectionDialog(editor: Editor): Promise<string> {
  const selection = editor.store.selection;
  if (isEmpty(selection)) return Promise.resolve("Select something to rotate or scale first.");
  return new Promise((resolve) => {
    const angle = el("input", { type: "number", id: "transform-angle", value: "0", step: "any", "aria-label": "Rotate by degrees (counter-clockwise)" });
    const factor = el("input", { type: "number", id: "transform-scale", value: "1", step: "any", "aria-label": "Scale factor" });
    const apply = el("button", { type: "submit", id: "transform-apply", text: "Apply" });
    const cancel = el("button", { type: "button", text: "Cancel" });
    const form = el(
      "form",
      { class: "modal", role: "dialog", "aria-modal": "true", "aria-labelledby": "transform-title" },
      el("h2", { id: "transform-title", text: "Rotate and scale the selection" }),
      el("p", { class: "muted", text: "About the centre of the selection; positions round to whole map units." }),
      el("label", { class: "modal-field" }, "Rotate by (degrees, counter-clockwise)", angle),
      el("label", { class: "modal-field" }, "Scale by (factor; negative mirrors)", factor),
      el("div", { class: "modal-actions" }, cancel, apply),
    );
    const close = modal(form, "transform-dialog", () => resolve(""));
    cancel.addEventListener("click", () => {
      close();
      resolve("");
    });
    form.addEventListener("submit", (event) => {
      event.preventDefault();
      close();
      resolve(applyTransform(editor, Number(angle.value), Number(factor.value)));
    });
    angle.focus();
    angle.select();
  });
}

/** Rotates, then scales, the current selection; returns the status line. */
export function applyTransform(editor: Editor, degrees: number, scale: number): string {
  const store = editor.store;
  const done: string[] = [];
  if (!Number.isFinite(degrees) || !Number.isFinite(scale)) return "Type a number of degrees and a scale factor.";
  if (degrees % 360 !== 0) {
    const result = store.run(commands.rotate(store.selection, degrees));
    if (!result.ok) return result.message;
    done.push(`rotated ${degrees}°`);
  }
  if (scale !== 1) {
    const result = store.run(commands.scale(store.selection, scale));
    if (!result.ok) return done.length ? `Selection ${done.join("")}; not scaled: ${result.message}` : result.message;
    done.push(`scaled ×${scale}`);
  }
  return done.length ? `Selection ${done.join(" and ")}.` : "Nothing to do: rotate by 0° and scale by 1 change nothing.";
}
