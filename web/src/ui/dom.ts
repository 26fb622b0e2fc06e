// A small helper for building DOM elements.

type Child = Node | string | null | undefined | false;

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | number | boolean | undefined> = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === undefined || value === false) continue;
    if (name === "class") element.className = String(value);
    else if (name === "text") element.textContent = String(value);
    else element.setAttribute(name, value === true ? "" : String(value));
  }
  for (const child of children) if (child) element.append(child);
  return element;
}

export function byId<T extends HTMLElement>(id: string): T {
  const element = document.getElementById(id);
  if (!element) throw new Error(`the page has no element #${id}`);
  return element as T;
}

/** A file name made of `base` (a level's or a move's name) and `extension`: letters, digits, ".", "-" and "_" only. */
export function fileName(base: string, extension: string): string {
  return `${(base || "level").replace(/[^\w.-]+/g, "_")}.${extension}`;
}

/** Hands `blob` to the browser as a download named `name`. */
export function download(blob: Blob, name: string): void {
  const link = el("a", { href: URL.createObjectURL(blob), download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
}

const VALUE_ATTRIBUTE = / value="[^"]*"/g;

/**
 * Fields typed into since their last commit: an `input` event adds one, its
 * `change` event (which commits it: Enter or leaving it) removes it. Listened to
 * in the capture phase, so the flag is gone before a panel's change handler runs.
 */
const typedFields = new WeakSet<EventTarget>();
let trackingTyping = false;

function trackTyping(): void {
  if (trackingTyping) return;
  trackingTyping = true;
  document.addEventListener("input", (e) => e.target && typedFields.add(e.target), true);
  document.addEventListener("change", (e) => e.target && typedFields.delete(e.target), true);
}

/** The focused field, when the user is typing in it (text not committed yet). */
function fieldBeingTyped(root: HTMLElement): HTMLInputElement | null {
  const active = document.activeElement;
  return active instanceof HTMLInputElement && typedFields.has(active) && root.contains(active) ? active : null;
}

/**
 * Shows `next` as the content of `root`, touching the live page as little as
 * possible, since replacing a panel costs a style and layout pass of the page
 * on the next read (an edit re-renders the panels on every change):
 *  - the same markup: nothing changes (the old nodes stay, with listeners
 *    built from the same inputs, so the panel must put everything its
 *    listeners depend on into its markup, e.g. the selection as a data attribute);
 *  - the same markup but for input values: only those values are set, so the
 *    focus and the caret stay;
 *  - anything else: the content is replaced.
 * A field the user is typing in keeps what they typed either way (a render
 * that lands between two keystrokes, or just after Enter on another field,
 * must not put the document's value back), until its change event commits it.
 * Returns whether the content was replaced.
 */
export function showContent(root: HTMLElement, ...next: HTMLElement[]): boolean {
  trackTyping();
  const typing = fieldBeingTyped(root);
  const old = Array.from(root.children) as HTMLElement[];
  if (old.length === next.length) {
    let same = true;
    let valuesOnly = true;
    for (let i = 0; i < old.length && (same || valuesOnly); i++) {
      const a = old[i].outerHTML,
        b = next[i].outerHTML;
      if (a === b) continue;
      same = false;
      if (a.replace(VALUE_ATTRIBUTE, "") !== b.replace(VALUE_ATTRIBUTE, "")) valuesOnly = false;
    }
    if (same) return false;
    if (valuesOnly) {
      const before = old.flatMap((node) => Array.from(node.querySelectorAll("input")));
      const after = next.flatMap((node) => Array.from(node.querySelectorAll("input")));
      before.forEach((input, i) => {
        if (input === typing) return;
        const value = after[i].getAttribute("value");
        if (value === null) input.removeAttribute("value");
        else input.setAttribute("value", value);
        if (input.value !== after[i].value) input.value = after[i].value;
      });
      return false;
    }
  }
  replaceKeepingTyping(root, typing, next);
  return true;
}

/** What names a field across renders: its id, name and data attributes. */
function fieldKey(input: HTMLInputElement): string {
  const parts = [input.id, input.name];
  for (const [k, v] of Object.entries(input.dataset)) parts.push(`${k}=${v}`);
  return parts.join(" ").trim();
}

/**
 * Replaces root's content with `next`; the field being typed in (if any) hands
 * its text, caret and focus to the same field in the new content (the same id,
 * name and data attributes, or else the same place and markup).
 */
export function replaceKeepingTyping(root: HTMLElement, typing: HTMLInputElement | null, next: readonly HTMLElement[]): void {
  trackTyping();
  typing ??= fieldBeingTyped(root);
  const inputs = typing ? Array.from(root.querySelectorAll("input")) : [];
  root.replaceChildren(...next);
  if (!typing) return;
  const key = fieldKey(typing);
  const fresh = Array.from(root.querySelectorAll("input"));
  const twin = key
    ? fresh.find((input) => fieldKey(input) === key)
    : fresh.find((input, i) => i === inputs.indexOf(typing) && input.outerHTML.replace(VALUE_ATTRIBUTE, "") === typing.outerHTML.replace(VALUE_ATTRIBUTE, ""));
  if (!twin) return;
  twin.value = typing.value;
  typedFields.add(twin);
  twin.focus();
  if (typing.selectionStart !== null) twin.setSelectionRange(typing.selectionStart, typing.selectionEnd);
}

/**
 * Runs `fn` once the next frame has been painted (a task queued from an
 * animation frame runs after that frame's rendering), or after `fallbackMs`
 * when no frame comes (a hidden tab draws none), whichever is first.
 */
export function afterNextPaint(fn: () => void, fallbackMs = 100): void {
  let done = false;
  const once = () => {
    if (done) return;
    done = true;
    clearTimeout(timer);
    fn();
  };
  const timer = setTimeout(once, fallbackMs);
  requestAnimationFrame(() => {
    const channel = new MessageChannel();
    channel.port1.onmessage = once;
    channel.port2.postMessage(null);
  });
}

/** Memory the page can share with its workers, or undefined when it cannot (it is not cross-origin isolated). */
export function sharedMemory(bytes: number): SharedArrayBuffer | undefined {
  return typeof SharedArrayBuffer !== "undefined" && globalThis.crossOriginIsolated ? new SharedArrayBuffer(bytes) : undefined;
}
