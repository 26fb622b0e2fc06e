// A small menu at the pointer (the plan view's right-click on a sector). It
// closes on a choice, Escape, or a press anywhere else, and gives the keyboard
// back to where it was.

import { el } from "./dom";

export interface MenuItem {
  label: string;
  run: () => void;
  /** A heading shown above the item (it starts a group). */
  heading?: string;
}

let open: (() => void) | null = null;

export function showContextMenu(at: { x: number; y: number }, title: string, items: readonly MenuItem[]): void {
  open?.();
  const returnTo = document.activeElement instanceof HTMLElement ? document.activeElement : null;
  const menu = el("div", { class: "context-menu", role: "menu", "aria-label": title }, el("div", { class: "context-menu-title", text: title }));
  const close = () => {
    if (open !== close) return;
    open = null;
    menu.remove();
    window.removeEventListener("pointerdown", outside, true);
    returnTo?.focus({ preventScroll: true });
  };
  const outside = (event: PointerEvent) => {
    if (!(event.target instanceof Node) || !menu.contains(event.target)) close();
  };
  for (const item of items) {
    const button = el("button", { type: "button", role: "menuitem" }, item.label);
    button.addEventListener("click", () => {
      close();
      item.run();
    });
    if (item.heading) menu.append(el("div", { class: "context-menu-title", text: item.heading }));
    menu.append(button);
  }
  menu.addEventListener("keydown", (event) => {
    const buttons = Array.from(menu.querySelectorAll("button"));
    const index = buttons.indexOf(document.activeElement as HTMLButtonElement);
    if (event.key === "Escape") close();
    else if (event.key === "ArrowDown") buttons[(index + 1) % buttons.length]?.focus();
    else if (event.key === "ArrowUp") buttons[(index - 1 + buttons.length) % buttons.length]?.focus();
    else return;
    event.preventDefault();
    event.stopPropagation();
  });
  menu.style.left = `${Math.min(at.x, window.innerWidth - 260)}px`;
  menu.style.top = `${Math.max(8, Math.min(at.y, window.innerHeight - 40 - 30 * items.length - 24 * items.filter((i) => i.heading).length))}px`;
  document.body.append(menu);
  window.addEventListener("pointerdown", outside, true);
  open = close;
  menu.querySelector("button")?.focus({ preventScroll: true });
}
