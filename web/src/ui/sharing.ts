// Level sharing on the page: the Share dialog, opening /l/<id>[/<n>][#k=] and
// #z= links, the read-only bar with Fork / Edit / Publish, the revision list
// and the parent of a fork. The sharing logic itself is in ../share/.

import type { LevelDocument, Problem } from "../level/index";
import { ShareError } from "../share/errors";
import { FRAGMENT_LINK_LIMIT, fragmentLink } from "../share/fragment";
import type { LevelContent } from "../share/levelJson";
import { parseLocation, type ShareLocation } from "../share/links";
import { ShareSession, type ShareKind, type SharedLevel } from "../share/session";
import { byId, el } from "./dom";
import { CheckSuperseded } from "./checkClient";
import type { CheckSource } from "./checkProtocol";
import type { Banner } from "./notices";
import type { PreparedLevel } from "../level/prepare";
import { showShareDialog } from "./shareDialog";

/** What the sharing UI needs from the application shell. */
export interface ShareHost {
  document(): LevelDocument | null;
  /** Decodes and validates a level off the page's thread (with progress); `label` names it. */
  check(source: CheckSource, label: string): Promise<PreparedLevel>;
  /** Loads a checked level; false when it was not loaded (the problem list or a banner says why; the current level stays). */
  load(prepared: PreparedLevel, label: string): Promise<boolean>;
  banner: Banner;
  setStatus(message: string): void;
  /** The level shown was published as it is now (nothing unpublished is left). */
  published(doc: LevelDocument): void;
  /** Read-only mode started or ended (the shell greys or restores its editing controls). */
  readOnlyChanged(readOnly: boolean): void;
}

type Shown = { kind: "none" } | { kind: "server"; level: SharedLevel; latest?: number } | { kind: "fragment" };

export class SharingUi {
  private readonly session = new ShareSession();
  private shown: Shown = { kind: "none" };
  private readOnlyFlag = false;
  /** The address last opened or written by this page, to ignore our own hash changes. */
  private openedHref = "";
  /** The address of the level shown, put back when a link fails and that level stays (null before any). */
  private levelHref: string | null = null;
  /** Why the last link did not open (the banner's text), or null. */
  failure: string | null = null;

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
    this.failure = null;
    const link = parseLocation(location);
    if (link.kind === "none") return false;
    const what = link.kind === "shared" ? `shared level ${link.id}` : "the level in this link";
    try {
      return await this.openLink(link, what);
    } catch (error) {
      if (error instanceof CheckSuperseded) return false;
      const kept = this.host.document() !== null;
      this.failure = `Could not open ${what}: ${describe(error)}`;
      this.host.banner.show(this.failure + (kept ? " The level you had open is still open." : ""));
      this.host.setStatus(`Could not open ${what}.`);
      // The address must not name a level the page does not show: back to the one that stays.
      if (kept) this.setAddress(this.levelHref ?? location.pathname + location.search);
      return false;
    }
  }

  private async openLink(link: Exclude<ShareLocation, { kind: "none" }>, what: string): Promise<boolean> {
    if (link.kind === "invalid") throw new ShareError(link.message);
    if (link.kind === "fragment") {
      this.host.setStatus("Checking the level in this link…");
      const prepared = await this.host.check({ kind: "fragment", data: link.data }, what);
      if (!(await this.loadChecked(prepared, what))) return false;
      this.shown = { kind: "fragment" };
    } else {
      this.host.setStatus(`Fetching shared level ${link.id}…`);
      const opened = await this.session.open(link.id, link.revision, link.key, (content) => this.host.check(checkSource(content), what));
      if (!(await this.loadChecked(opened.result, what))) return false;
      this.shown = { kind: "server", level: opened.level, latest: link.revision === undefined ? opened.level.revision : undefined };
      void this.refreshRevisions();
    }
    this.readOnlyFlag = true;
    this.levelHref = location.href;
    this.host.banner.hide();
    this.render();
    return true;
  }

  /** Loads a checked level; a level with errors (listed by the host's problem list) is a failure to open the link. */
  private async loadChecked(prepared: PreparedLevel, what: string): Promise<boolean> {
    if (await this.host.load(prepared, what)) return true;
    if (!prepared.document) throw new ShareError(invalidSentence(prepared.problems));
    return false; // the core refused it; the host's banner says so
  }

  /** The page opened another level (a sample, a file, the last session): it is no longer a linked one. */
  detach(): void {
    const linked = this.shown.kind !== "none" || parseLocation(location).kind !== "none";
    this.shown = { kind: "none" };
    this.readOnlyFlag = false;
    if (linked) this.setAddress("/");
    else this.levelHref = location.href;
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
      this.host.published(doc);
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
    this.host.readOnlyChanged(this.readOnlyFlag);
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
    this.levelHref = location.href;
  }
}

/** A link's content checked but is not a level: the banner's reason (the problem list shows the problems). */
function invalidSentence(problems: readonly Problem[]): string {
  const errors = problems.filter((p) => p.severity === "error").length;
  return `it is not a valid Wrightwood level (${errors} error${errors === 1 ? "" : "s"}, listed below). Nothing from the link was opened`;
}

function checkSource(content: LevelContent): CheckSource {
  if (content.kind === "value") return content;
  // The plaintext goes to the worker in a buffer of its own.
  const bytes = content.bytes.byteOffset === 0 && content.bytes.byteLength === content.bytes.buffer.byteLength ? content.bytes : content.bytes.slice();
  return { kind: "json-bytes", bytes: bytes.buffer as ArrayBuffer, what: content.what };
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
