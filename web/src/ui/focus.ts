// Keyboard focus goes back to the map when a control is done with it: Enter
// or Escape in a field (Enter commits, Escape puts the shown value back), the
// end of a slider drag, a choice in a list, a mouse click on a button or a
// checkbox. Then the next V, K or Delete reaches the editor, as in Doom
// Builder, where the map has the keyboard unless you are typing.

import { isTextField } from "../views/plan/keyTarget";

export class FocusReturn {
  constructor(private readonly map: () => HTMLElement) {
    window.addEventListener("keydown", (event) => this.keyDown(event), { capture: true });
    // After the control's own listeners, so a click that opens a dialog has moved focus into it first.
    window.addEventListener("click", (event) => this.afterClick(event));
    window.addEventListener("change", (event) => {
      if (event.target instanceof HTMLSelectElement && !inDialog(event.target)) this.toMap(event.target);
    });
    window.addEventListener("pointerup", (event) => {
      const target = event.target;
      // A slider keeps its arrow keys while you use them; a drag with the mouse ends its turn.
      if (target instanceof HTMLInputElement && target.type === "range") setTimeout(() => this.toMap(target));
    });
  }

  /** Gives the keyboard to the map (without scrolling the page). */
  focusMap(): void {
    this.map().focus({ preventScroll: true });
  }

  private keyDown(event: KeyboardEvent): void {
    const target = event.target;
    if (!isTextField(target) || inDialog(target) || event.isComposing) return;
    if (event.key !== "Enter" && event.key !== "Escape") return;
    if (target instanceof HTMLTextAreaElement && event.key === "Enter") return;
    event.preventDefault();
    event.stopPropagation();
    // Escape abandons the typing: the field shows the document's value again, so leaving it commits nothing.
    if (event.key === "Escape") target.value = target.defaultValue;
    // Leaving the field for the map fires its change event (the commit): one move of the focus,
    // not a blur and then a focus, each of which has the page's style brought up to date.
    this.focusMap();
    if (document.activeElement === target) target.blur();
  }

  private afterClick(event: MouseEvent): void {
    const target = event.target instanceof Element ? event.target.closest("button, input[type=checkbox], input[type=radio], summary") : null;
    // Keyboard activation (detail 0) keeps focus where the keyboard user put it.
    if (!(target instanceof HTMLElement) || event.detail === 0 || inDialog(target)) return;
    if (document.activeElement === target || document.activeElement === document.body) this.toMap(target);
  }

  private toMap(control: HTMLElement): void {
    if (document.activeElement === control || document.activeElement === document.body) this.focusMap();
  }
}

function inDialog(element: Element): boolean {
  return element.closest("[role=dialog], .modal-backdrop") !== null;
}
