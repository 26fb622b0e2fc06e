// Level sharing on the page: the Share dialog, opening /l/<id>[/<n>][#k=] and
// #z= links, the read-only bar with Fork / Edit / Publish, the revision list
// and the parent of a fork. The sharing logic itself is in ../share/.

import type { LevelDocument, ValidationResult } from "../level/index";
import { ShareError } from "../share/errors";
import { decodeFragment, FRAGMENT_LINK_LIMIT, fragmentLink } from "../share/fragment";
import { parseLocation, type ShareLocation } from "../share/links";
import { ShareSession, type ShareKind, type SharedLevel } from "../share/session";
import { byId, el } from "./dom";
import type { Banner } from "./notices";
import { showShareDialog } from "./shareDialog";

/** What the sharing UI needs from the application shell. */
export interface ShareHost {
  document(): LevelDocument | null;
  /** Loads a checked level; false when it was not loaded (the current level then stays). */
  load(result: ValidationResult, label: string): Promise<boolean>;
  banner: Banner;
  setStatus(message: string): void;
}

type Shown =
  | { kind: "none" }
  | { kind: "server"; level: SharedLevel; latest?: number }
  | { kind: "fragment" };

export class SharingUi {
  private readonly session = new ShareSession();
  private shown: Shown = { kind: "none" };
  private readOnlyFlag = false;
  /** The address last opened or written by this page, to ignore our own hash changes. */
  private openedHref = "";

  private readonly bar = byId("share-bar");
  private readonly state = byId("share-state");
  private readonly parent = byId("share-parent");
  private readonly revisions = byId<HTMLDetailsElement>("share-revisions");
  private readonly revisionList = byId("share-revision-list");
  private readonly status = byId("share-status");
  private readonly editButton = byId<HTMLButtonElement>("share-edit");
  private readonly publishButton = byId<HTMLButtonElement>("share-publish");
  private readonly forkButton = byId<HTMLButtonElement>("share-fork");

  constructor(private readonly host: ShareHost) {
    byId("share-button").addEventListener("click", () => this.openDialog());
    this.editButton.addEventListener("click", () => this.edit());
    this.publishButton.addEventListener("click", () => void this.publish());
    this.forkButton.addEventListener("click", () => void this.fork());
    this.revisions.addEventListener("toggle", () => {
      if (this.revisions.open) void this.refreshRevisions();
    });
    window.addEventListener("hashchange", () => {
      if (location.href !== this.openedHref) void this.openFromLocation();
    });
  }

  /** Whether the level shown is someone's shared level, not to be modified here. */
  readOnly(): boolean {
    return this.readOnlyFlag;
  }

  /** Whether the address is a level link (the shell then does not open a sample). */
  hasLink(): boolean {
    return parseLocation(location).kind !== "none";
  }

  /**
   * Opens the level the address names. Returns true when it was loaded; on
   * failure a banner says why and the current level (if any) stays.
   */
  async openFromLocation(): Promise<boolean> {
    this.openedHref = location.href;
    const link = parseLocation(location);
    if (link.kind === "none") return false;
    try {
      return await this.openLink(link);
    } catch (error) {
      const kept = this.host.document() ? " The level you had open is still open." : "";
      const what = link.kind === "shared" ? `shared level ${link.id}` : "the level in this link";
      this.host.banner.show(`Could not open ${what}: ${describe(error)}${kept}`);
      this.host.setStatus(`Could not open ${what}.`);
      return false;
    }
  }

  private async openLink(link: Exclude<ShareLocation, { kind: "none" }>): Promise<boolean> {
    if (link.kind === "invalid") throw new ShareError(link.message);
    if (link.kind === "fragment") {
      const result = decodeFragment(link.data);
      if (!(await this.host.load(result, "the level in this link"))) return false;
      this.shown = { kind: "fragment" };
      this.readOnlyFlag = true;
      this.host.banner.hide();
      this.render();
      return true;
    }
    this.host.setStatus(`Fetching shared level ${link.id}…`);
    const opened = await this.session.open(link.id, link.revision, link.key);
    if (!(await this.host.load(opened.result, `shared level ${link.id}`))) return false;
    this.shown = { kind: "server", level: opened.level, latest: link.revision === undefined ? opened.level.revision : undefined };
    this.readOnlyFlag = true;
    this.host.banner.hide();
    this.render();
    void this.refreshRevisions();
    return true;
  }

  /** The page opened another level (a sample, a file): it is no longer the shared one. */
  detach(): void {
    if (this.shown.kind === "none") return;
    this.shown = { kind: "none" };
    this.readOnlyFlag = false;
    this.setAddress("/");
    this.render();
  }

  /** Creates a link of `kind` for the current level; what the Share dialog does. */
  async createLink(kind: ShareKind): Promise<string> {
    const doc = this.host.document();
    if (!doc) throw new ShareError("There is no level to share yet; open one first.");
    if (kind === "fragment") {
      const link = fragmentLink(doc, `${location.origin}/`);
      if (!link.fits) throw new ShareError(tooLargeSentence(link.url.length));
      return link.url;
    }
    const level = await this.session.create(kind, doc);
    // The page now shows that shared level, editable: this browser holds its token.
    this.shown = { kind: "server", level, latest: level.revision };
    this.readOnlyFlag = false;
    this.setAddress(this.session.url("", level));
    this.render();
    void this.refreshRevisions();
    this.host.setStatus(`Shared as ${kind === "private" ? "private" : "public"} level ${level.id}.`);
    return this.session.url(location.origin, level);
  }

  /** Creates a link and copies it; returns the link (the test API's shareLink). */
  async shareLink(kind: ShareKind): Promise<string> {
    const url = await this.createLink(kind);
    await copyText(url);
    return url;
  }

  private openDialog(): void {
    const doc = this.host.document();
    if (!doc) {
      this.host.banner.show("There is no level to share yet; open a sample or a file first.", "info");
      return;
    }
    showShareDialog({
      currentLink: this.shown.kind === "server" ? this.session.url(location.origin, this.shown.level) : null,
      fragmentLength: fragmentLink(doc, `${location.origin}/`).url.length,
      create: (kind) => this.createLink(kind),
      copy: copyText,
    });
  }

  private edit(): void {
    this.readOnlyFlag = false;
    this.render();
    this.host.setStatus("Editing the shared level; Publish makes a new revision.");
  }

  private async publish(): Promise<void> {
    const shown = this.shown;
    const doc = this.host.document();
    if (shown.kind !== "server" || !doc) return;
    this.busy(true, "Publishing…");
    try {
      const revision = await this.session.publish(shown.level, doc);
      shown.level.revision = revision;
      shown.latest = revision;
      this.setAddress(this.session.url("", shown.level));
      this.render();
      this.showStatus(`Published revision ${revision}`, "ok");
      this.host.setStatus(`Published revision ${revision} of level ${shown.level.id}.`);
      await this.refreshRevisions();
    } catch (error) {
      this.showStatus(`Could not publish: ${describe(error)}`, "error");
    } finally {
      this.busy(false);
    }
  }

  private async fork(): Promise<void> {
    const shown = this.shown;
    if (shown.kind !== "server") return;
    this.busy(true, "Forking…");
    try {
      const fork = await this.session.fork(shown.level);
      this.showStatus(`Forked as level ${fork.id}; opening it…`, "ok");
      location.assign(this.session.url(location.origin, fork));
    } catch (error) {
      this.showStatus(`Could not fork: ${describe(error)}`, "error");
      this.busy(false);
    }
  }

  private async refreshRevisions(): Promise<void> {
    const shown = this.shown;
    if (shown.kind !== "server") return;
    const id = shown.level.id;
    try {
      const list = await this.session.revisions(id);
      if (this.shown !== shown) return;
      const latest = list.revisions.reduce((max, r) => Math.max(max, r.revision), 0);
      if (latest > 0) shown.latest = latest;
      this.revisionList.replaceChildren(
        ...[...list.revisions].reverse().map((r) => {
          const current = r.revision === shown.level.revision;
          return el(
            "li",
            { "data-revision": r.revision, class: current ? "current" : undefined },
            el("a", { href: this.session.url("", { id, revision: r.revision, key: shown.level.key }, r.revision), text: `Revision ${r.revision}` }),
            el("span", { class: "muted", text: ` ${formatDate(r.createdAt)}${current ? " · shown" : ""}` }),
          );
        }),
      );
      this.revisions.querySelector("summary")!.textContent = `Revisions (${list.revisions.length})`;
      this.parent.replaceChildren(
        ...(list.parent
          ? [
              "Forked from ",
              el("a", {
                id: "share-parent-link",
                href: this.session.url("", { id: list.parent.id, revision: list.parent.revision, key: shown.level.key }, list.parent.revision),
                "data-parent-id": list.parent.id,
                text: `${list.parent.id}, revision ${list.parent.revision}`,
              }),
            ]
          : []),
      );
      this.parent.hidden = !list.parent;
      this.render();
    } catch (error) {
      if (this.shown === shown) this.showStatus(`Could not list the revisions: ${describe(error)}`, "error");
    }
  }

  // ---- Rendering ------------------------------------------------------------

  private render(): void {
    const shown = this.shown;
    this.bar.hidden = shown.kind === "none";
    this.bar.dataset.readOnly = String(this.readOnlyFlag);
    if (shown.kind === "none") {
      this.status.textContent = "";
      this.parent.replaceChildren();
      this.revisionList.replaceChildren();
      return;
    }
    if (shown.kind === "fragment") {
      this.state.textContent = this.readOnlyFlag ? "Read-only: level from a link without server" : "Editing a copy of the level from a link without server";
      this.editButton.hidden = !this.readOnlyFlag;
      this.publishButton.hidden = true;
      this.forkButton.hidden = true;
      this.revisions.hidden = true;
      this.parent.hidden = true;
      return;
    }
    const { level, latest } = shown;
    const privacy = level.key ? "private " : "";
    const older = latest !== undefined && latest > level.revision ? ` (latest is ${latest})` : "";
    this.state.textContent = this.readOnlyFlag
      ? `Read-only: shared ${privacy}level ${level.id}, revision ${level.revision}${older}`
      : `Editing shared ${privacy}level ${level.id}, revision ${level.revision}${older}`;
    this.state.dataset.levelId = level.id;
    this.state.dataset.revision = String(level.revision);
    const holdsToken = this.session.canPublish(level);
    this.editButton.hidden = !(this.readOnlyFlag && holdsToken);
    this.publishButton.hidden = this.readOnlyFlag || !holdsToken;
    this.forkButton.hidden = false;
    this.revisions.hidden = false;
  }

  private busy(on: boolean, message?: string): void {
    for (const button of [this.editButton, this.publishButton, this.forkButton]) button.disabled = on;
    if (message) this.showStatus(message, "info");
  }

  private showStatus(message: string, kind: "ok" | "info" | "error"): void {
    this.status.textContent = message;
    this.status.dataset.kind = kind;
  }

  /** Rewrites the address without reloading (the hash change is ours, not a new link). */
  private setAddress(path: string): void {
    history.replaceState(null, "", path);
    this.openedHref = location.href;
  }
}

function tooLargeSentence(length: number): string {
  return `This level is too large for a link without server (${Math.ceil(length / 1024)} KiB of link text, over the ${FRAGMENT_LINK_LIMIT / 1024} KiB limit); use a public or private link instead.`;
}

async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

function describe(error: unknown): string {
  const message = error instanceof Error ? error.message : String(error);
  return /[.!?]$/.test(message) ? message : `${message}.`;
}

function formatDate(iso: string): string {
  const date = new Date(iso);
  return Number.isNaN(date.getTime()) ? "" : date.toLocaleString();
}
