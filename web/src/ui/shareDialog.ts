// The Share dialog: choose a public link, a private (encrypted) link or a link
// without server; the link is shown in a field and copied to the clipboard.

import { FRAGMENT_LINK_LIMIT } from "../share/fragment";
import type { ShareKind } from "../share/session";
import { modal } from "./dialogs";
import { el } from "./dom";

export interface ShareDialogOptions {
  /** The link of the shared level the page shows, if any. */
  currentLink: string | null;
  /** Characters of the fragment link of the current level (to say when it is too long). */
  fragmentLength: number;
  /** Creates a link of this kind (uploading when needed) and returns it. */
  create(kind: ShareKind): Promise<string>;
  /** Copies text; resolves false when the browser refused. */
  copy(text: string): Promise<boolean>;
}

const CHOICES: { kind: ShareKind; title: string; detail: string }[] = [
  { kind: "public", title: "Public link", detail: "Stored on this server; anyone with the link can open, play and fork it." },
  {
    kind: "private",
    title: "Private link",
    detail:
      "Encrypted in this browser before upload. The key stays in the link (after the #), which never reaches the server; the server stores only ciphertext.",
  },
  { kind: "fragment", title: "Link without server", detail: "The whole level travels inside the link; nothing is uploaded." },
];

export function showShareDialog(options: ShareDialogOptions): void {
  document.getElementById("share-dialog")?.remove();
  const tooLarge = options.fragmentLength > FRAGMENT_LINK_LIMIT;
  const radios = new Map<ShareKind, HTMLInputElement>();
  const choices = el("div", { class: "share-choices", role: "radiogroup", "aria-label": "Kind of link" });
  for (const choice of CHOICES) {
    const disabled = choice.kind === "fragment" && tooLarge;
    const radio = el("input", { type: "radio", name: "share-kind", value: choice.kind, disabled, "data-kind": choice.kind });
    radios.set(choice.kind, radio);
    const note = disabled
      ? el("span", {
          class: "share-choice-note",
          "data-field": "fragment-too-large",
          text: `This level is too large for a link without server: its link would be ${kib(options.fragmentLength)} KiB, over the ${kib(FRAGMENT_LINK_LIMIT)} KiB limit. Use a public or private link; they store the level on the server.`,
        })
      : null;
    choices.append(
      el(
        "label",
        { class: `share-choice${disabled ? " disabled" : ""}` },
        radio,
        el("span", { class: "share-choice-text" }, el("strong", { text: choice.title }), el("span", { class: "muted", text: choice.detail }), note),
      ),
    );
  }
  radios.get("public")!.checked = true;

  const urlField = el("input", { type: "text", id: "share-url", class: "mono", readonly: true, "aria-label": "Link", placeholder: "The link appears here" });
  const status = el("span", { class: "share-dialog-status", role: "status", "aria-live": "polite" });
  const create = el("button", { type: "button", class: "primary", id: "share-create", text: "Create link" });
  const copyButton = el("button", { type: "button", id: "share-copy", text: "Copy", disabled: true });
  const closeButton = el("button", { type: "button", text: "Close" });
  const current = options.currentLink
    ? el(
        "p",
        { class: "muted share-current" },
        "This level is already shared at ",
        el("a", { href: options.currentLink, class: "mono", text: options.currentLink }),
        ". A new link makes a separate copy.",
      )
    : null;
  const dialog = el(
    "div",
    { class: "modal share", role: "dialog", "aria-modal": "true", "aria-labelledby": "share-title" },
    el("h2", { id: "share-title", text: "Share this level" }),
    current,
    choices,
    el("div", { class: "share-url-row" }, urlField, copyButton),
    el("div", { class: "modal-actions" }, status, closeButton, create),
  );
  const close = modal(dialog, "share-dialog", () => {});

  const copy = async () => {
    const copied = await options.copy(urlField.value);
    status.dataset.kind = copied ? "ok" : "info";
    status.textContent = copied ? "Link copied" : "Select the link and copy it (Ctrl+C); the browser did not allow copying.";
    if (!copied) urlField.select();
  };
  create.addEventListener("click", async () => {
    const kind = [...radios].find(([, radio]) => radio.checked)?.[0] ?? "public";
    create.disabled = true;
    status.dataset.kind = "info";
    status.textContent = kind === "fragment" ? "Making the link…" : kind === "private" ? "Encrypting and uploading…" : "Uploading…";
    try {
      urlField.value = await options.create(kind);
      copyButton.disabled = false;
      await copy();
    } catch (error) {
      status.dataset.kind = "error";
      status.textContent = (error as Error).message;
    } finally {
      create.disabled = false;
    }
  });
  copyButton.addEventListener("click", () => void copy());
  closeButton.addEventListener("click", close);
  create.focus();
}

function kib(chars: number): string {
  return (chars / 1024).toFixed(chars < 10 * 1024 ? 1 : 0);
}
