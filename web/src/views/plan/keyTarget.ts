// Which keys a focused control needs for itself. A shortcut goes to the map
// unless the control under focus uses that key: a text field takes every key,
// a slider its arrows, a button or checkbox Space and Enter. So a button left
// focused by a click, or a slider after a drag, never swallows V, K or S.

const TEXT_INPUT_TYPES = new Set(["text", "number", "search", "email", "url", "password", "tel", ""]);
const SLIDER_KEYS = new Set(["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Home", "End", "PageUp", "PageDown"]);
const LIST_KEYS = new Set(["ArrowUp", "ArrowDown", "Home", "End", "PageUp", "PageDown", "Enter", " "]);
const PRESS_KEYS = new Set([" ", "Enter"]);

/** Whether the element takes text (every key is typing there). */
export function isTextField(target: EventTarget | null): target is HTMLInputElement | HTMLTextAreaElement {
  if (target instanceof HTMLTextAreaElement) return true;
  return target instanceof HTMLInputElement && TEXT_INPUT_TYPES.has(target.type);
}

/** Whether the focused control `target` uses the key itself (then no shortcut may take it). */
export function controlTakesKey(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (isTextField(target) || target.isContentEditable) return true;
  // A modal dialog owns the keyboard while it is open.
  if (target.closest("[role=dialog]")) return true;
  if (target instanceof HTMLSelectElement) return LIST_KEYS.has(key);
  if (target instanceof HTMLInputElement) return target.type === "range" ? SLIDER_KEYS.has(key) : PRESS_KEYS.has(key);
  if (target instanceof HTMLButtonElement || target instanceof HTMLAnchorElement || target.tagName === "SUMMARY") return PRESS_KEYS.has(key);
  return false;
}
