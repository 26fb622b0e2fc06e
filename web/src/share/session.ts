// Sharing, DOM-free: create a public or private level on the server, open a
// shared level (decrypting a private one), publish a revision, fork. The page
// (ui/sharing.ts) drives this and shows the results.

import type { LevelDocument, ValidationResult } from "../level/index";
import { ApiError, LevelApi, type LevelBody, type RevisionList } from "./api";
import { decryptEnvelope, encryptLevel, exportLinkKey, generateLinkKey, importLinkKey, isEnvelope, readEnvelope } from "./crypto";
import { ShareError } from "./errors";
import { checkContent, type LevelContent } from "./levelJson";
import { sharedUrl } from "./links";
import { EditTokens } from "./tokens";

export type ShareKind = "public" | "private" | "fragment";

/** A level on the server that the page shows. */
export interface SharedLevel {
  id: string;
  /** The revision shown. */
  revision: number;
  /** Private levels only: the key, as in the link and imported. */
  key?: { text: string; crypto: CryptoKey };
}

export interface OpenedLevel<R = ValidationResult> {
  level: SharedLevel;
  /** What `check` made of the level's content. */
  result: R;
}

export class ShareSession {
  constructor(
    readonly api: LevelApi = new LevelApi(),
    readonly tokens: EditTokens = new EditTokens(),
  ) {}

  /** Uploads `doc` as a new level (encrypted when private) and keeps its edit token. */
  async create(kind: "public" | "private", doc: LevelDocument): Promise<SharedLevel> {
    const key = kind === "private" ? await newKey() : undefined;
    const created = await this.api.create(await body(doc, key?.crypto));
    this.tokens.set(created.id, created.editToken);
    return { id: created.id, revision: created.revision, key };
  }

  /**
   * Fetches a shared level (latest, or one revision), decrypts it when private
   * (`keyText` is the link's "#k="), and hands its content to `check` (by
   * default validated here; the page validates in a worker).
   */
  async open<R = ValidationResult>(
    id: string,
    revision: number | undefined,
    keyText: string | undefined,
    check: (content: LevelContent) => R | Promise<R> = checkContent as (content: LevelContent) => R,
  ): Promise<OpenedLevel<R>> {
    const fetched = await this.api.get(id, revision).catch((error: unknown) => {
      if (error instanceof ApiError && error.status === 404) {
        const which = revision === undefined ? `level ${id}` : `revision ${revision} of level ${id}`;
        throw new ShareError(`This server has no ${which} (${error.message}). Check that the link was copied in full.`);
      }
      throw error;
    });
    if (!isEnvelope(fetched.body)) {
      // A public level; a "#k=" on its link has nothing to open and is dropped.
      return { level: { id, revision: fetched.revision }, result: await check({ kind: "value", value: fetched.body }) };
    }
    if (keyText === undefined || keyText === "") {
      throw new ShareError(
        `Level ${id} is private: only its full link, which ends in "#k=" and the key, opens it. Ask whoever shared it for the complete link.`,
      );
    }
    const envelope = readEnvelope(fetched.body);
    const crypto = await importLinkKey(keyText);
    const plaintext = await decryptEnvelope(envelope, crypto);
    const result = await check({ kind: "json-bytes", bytes: plaintext, what: `Private level ${id}` });
    return { level: { id, revision: fetched.revision, key: { text: keyText, crypto } }, result };
  }

  canPublish(level: SharedLevel): boolean {
    return this.tokens.has(level.id);
  }

  /** Publishes `doc` as the next revision; returns the revision number. Throws when this browser has no token. */
  async publish(level: SharedLevel, doc: LevelDocument): Promise<number> {
    const token = this.tokens.get(level.id);
    if (!token) throw new ShareError(`This browser holds no edit token for level ${level.id}, so it cannot publish to it; fork it to get your own copy.`);
    const published = await this.api.publish(level.id, token, await body(doc, level.key?.crypto));
    return published.revision;
  }

  /** Forks the shown revision into a new level (a private fork keeps the key) and keeps the new token. */
  async fork(level: SharedLevel): Promise<SharedLevel> {
    const forked = await this.api.fork(level.id, level.revision);
    this.tokens.set(forked.id, forked.editToken);
    return { id: forked.id, revision: forked.revision, key: level.key };
  }

  revisions(id: string): Promise<RevisionList> {
    return this.api.revisions(id);
  }

  /** The link of a level (of one revision when given); private links carry the key. */
  url(origin: string, level: SharedLevel, revision?: number): string {
    return sharedUrl(origin, level.id, revision, level.key?.text);
  }
}

async function newKey(): Promise<{ text: string; crypto: CryptoKey }> {
  const crypto = await generateLinkKey();
  return { text: await exportLinkKey(crypto), crypto };
}

function body(doc: LevelDocument, key: CryptoKey | undefined): Promise<LevelBody> {
  return key ? encryptLevel(doc, key) : Promise.resolve(doc);
}
