// A small typed client for the level sharing API (/api/levels). Network
// answers are checked at this edge; errors become ApiError with the server's
// message and the HTTP status.

import type { LevelDocument } from "../level/index";
import type { EncryptedEnvelope } from "./crypto";

/** What a level revision stores: a level document, or the envelope of a private level. */
export type LevelBody = LevelDocument | EncryptedEnvelope;

export interface RevisionRef {
  id: string;
  revision: number;
}

export interface CreatedLevel {
  id: string;
  revision: number;
  editToken: string;
  url: string;
}

export interface ForkedLevel extends CreatedLevel {
  parent: RevisionRef;
}

export interface PublishedRevision {
  revision: number;
  url: string;
}

export interface RevisionInfo {
  revision: number;
  createdAt: string;
  size: number;
  sha256: string;
}

export interface RevisionList {
  id: string;
  kind: "public" | "private";
  parent: RevisionRef | null;
  revisions: RevisionInfo[];
}

export interface FetchedLevel {
  /** The body exactly as uploaded (parsed JSON, not yet checked). */
  body: unknown;
  revision: number;
}

export interface ServerProblem {
  code: string;
  path: string;
  message: string;
}

export class ApiError extends Error {
  constructor(
    message: string,
    readonly status: number,
    readonly code: string,
    readonly problems: ServerProblem[] = [],
  ) {
    super(message);
    this.name = "ApiError";
  }
}

type Fetch = (input: string, init?: RequestInit) => Promise<Response>;

export class LevelApi {
  constructor(
    private readonly base = "",
    private readonly fetcher: Fetch = (input, init) => globalThis.fetch(input, init),
  ) {}

  create(body: LevelBody): Promise<CreatedLevel> {
    return this.json("POST", "/api/levels", { body }).then((r) => created(r.value));
  }

  /** The latest revision, or revision `revision`. */
  async get(id: string, revision?: number): Promise<FetchedLevel> {
    const path = revision === undefined ? levelUrl(id) : `${levelUrl(id)}/revisions/${revision}`;
    const { value, response } = await this.json("GET", path, {});
    const header = Number(response.headers.get("X-Revision"));
    return { body: value, revision: revision ?? (Number.isInteger(header) && header > 0 ? header : 1) };
  }

  async revisions(id: string): Promise<RevisionList> {
    const { value } = await this.json("GET", `${levelUrl(id)}/revisions`, {});
    return revisionList(value);
  }

  async publish(id: string, editToken: string, body: LevelBody): Promise<PublishedRevision> {
    const { value } = await this.json("POST", `${levelUrl(id)}/revisions`, { body, token: editToken });
    const v = record(value);
    return { revision: positive(v.revision, "revision"), url: text(v.url, "url") };
  }

  async fork(id: string, revision?: number): Promise<ForkedLevel> {
    const { value } = await this.json("POST", `${levelUrl(id)}/fork`, { body: revision === undefined ? {} : { revision } });
    return { ...created(value), parent: ref(record(value).parent, "parent") };
  }

  private async json(method: string, path: string, options: { body?: unknown; token?: string }): Promise<{ value: unknown; response: Response }> {
    const headers: Record<string, string> = { Accept: "application/json" };
    if (options.body !== undefined) headers["Content-Type"] = "application/json";
    if (options.token) headers.Authorization = `Bearer ${options.token}`;
    let response: Response;
    try {
      response = await this.fetcher(this.base + path, {
        method,
        headers,
        body: options.body === undefined ? undefined : JSON.stringify(options.body),
      });
    } catch (error) {
      throw new ApiError(`The server could not be reached (${(error as Error).message}). Check the connection and try again.`, 0, "network");
    }
    const textBody = await response.text();
    let value: unknown = undefined;
    try {
      value = textBody ? JSON.parse(textBody) : undefined;
    } catch {
      if (response.ok) throw new ApiError(`The server answered ${method} ${path} with something that is not JSON.`, response.status, "bad-response");
    }
    if (!response.ok) throw apiError(response.status, value, method, path);
    return { value, response };
  }
}

function levelUrl(id: string): string {
  return `/api/levels/${encodeURIComponent(id)}`;
}

function apiError(status: number, value: unknown, method: string, path: string): ApiError {
  const error = (value as { error?: { code?: unknown; message?: unknown; problems?: unknown } } | undefined)?.error;
  const code = typeof error?.code === "string" ? error.code : `http-${status}`;
  const problems = Array.isArray(error?.problems)
    ? error.problems
        .filter((p): p is ServerProblem => typeof p?.message === "string")
        .map((p) => ({ code: String(p.code), path: String(p.path), message: p.message }))
    : [];
  const message = typeof error?.message === "string" && error.message ? error.message : `The server answered ${method} ${path} with HTTP ${status}.`;
  return new ApiError(message, status, code, problems);
}

// ---- Checking answers -------------------------------------------------------

function bad(what: string): never {
  throw new ApiError(`The server's answer has no valid "${what}".`, 200, "bad-response");
}

function record(value: unknown): Record<string, unknown> {
  if (typeof value !== "object" || value === null || Array.isArray(value)) bad("object");
  return value as Record<string, unknown>;
}

function text(value: unknown, what: string): string {
  return typeof value === "string" && value !== "" ? value : bad(what);
}

function positive(value: unknown, what: string): number {
  return typeof value === "number" && Number.isInteger(value) && value > 0 ? value : bad(what);
}

function ref(value: unknown, what: string): RevisionRef {
  const v = record(value);
  return { id: text(v.id, `${what}.id`), revision: positive(v.revision, `${what}.revision`) };
}

function created(value: unknown): CreatedLevel {
  const v = record(value);
  return { id: text(v.id, "id"), revision: positive(v.revision, "revision"), editToken: text(v.editToken, "editToken"), url: text(v.url, "url") };
}

function revisionList(value: unknown): RevisionList {
  const v = record(value);
  if (!Array.isArray(v.revisions)) bad("revisions");
  return {
    id: text(v.id, "id"),
    kind: v.kind === "private" ? "private" : "public",
    parent: v.parent == null ? null : ref(v.parent, "parent"),
    revisions: (v.revisions as unknown[]).map((entry) => {
      const r = record(entry);
      return {
        revision: positive(r.revision, "revisions[].revision"),
        createdAt: typeof r.createdAt === "string" ? r.createdAt : "",
        size: typeof r.size === "number" ? r.size : 0,
        sha256: typeof r.sha256 === "string" ? r.sha256 : "",
      };
    }),
  };
}
