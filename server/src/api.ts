// The level-sharing API (docs/api.md): create, read, list, publish, fork.
import type { FastifyInstance, FastifyReply, FastifyRequest } from "fastify";
import { ApiError } from "./errors";
import { LEVEL_ID, hashToken, newEditToken, newLevelId, tokenMatches } from "./ids";
import { RevisionCache, type CachedRevision } from "./revision-cache";
import type { CheckPool } from "./check-pool";
import { parseSmallJson, type JsonBody } from "./upload";
import type { LevelKind, LevelRecord, LevelStore, NewLevel, StoredBody } from "./store/store";

export interface ApiOptions {
  store: LevelStore;
  /** Where uploads are parsed and validated, off the event loop. */
  checks: CheckPool;
  /** Origin of the links handed out (PUBLIC_URL); default: the request's protocol and a valid Host (see requestOrigin). */
  publicUrl?: string;
}

type IdParams = { id: string };
type RevisionParams = { id: string; n: string };

const REVISION_NUMBER = /^[1-9][0-9]{0,9}$/;
const MAX_REVISION = 2 ** 31 - 1;
const IMMUTABLE = "public, max-age=31536000, immutable";
/** A fork request is {"revision": n}: anything longer than this is not one. */
const FORK_BODY_LIMIT = 1024;
/** A Host header: a DNS name or IPv4 address, or an IPv6 address in brackets, then an optional port. */
const HOST =
  /^(?:[A-Za-z0-9](?:[A-Za-z0-9-]{0,61}[A-Za-z0-9])?(?:\.[A-Za-z0-9](?:[A-Za-z0-9-]{0,61}[A-Za-z0-9])?)*\.?|\[[0-9A-Fa-f:.]{2,45}\])(?::[0-9]{1,5})?$/;

export function checkLevelId(id: string): string {
  if (!LEVEL_ID.test(id)) throw new ApiError(400, "bad-id", "A level id is 22 characters of A-Z, a-z, 0-9, - and _.");
  return id;
}

export function checkRevisionNumber(text: unknown): number {
  const n = typeof text === "number" ? text : typeof text === "string" && REVISION_NUMBER.test(text) ? Number(text) : NaN;
  if (!Number.isInteger(n) || n < 1 || n > MAX_REVISION) {
    throw new ApiError(400, "bad-revision", "A revision number is a positive integer (1, 2, 3, …).");
  }
  return n;
}

/**
 * The origin of links when PUBLIC_URL is not set: the request's protocol and
 * its Host header if that is hostname[:port] syntax, else the address the
 * request arrived on. A Host header is the client's to choose, so nothing
 * else of it is ever echoed into a link.
 */
export function requestOrigin(request: FastifyRequest): string {
  const protocol = request.protocol === "https" ? "https" : "http";
  const host = request.host;
  if (typeof host === "string" && host.length <= 260 && HOST.test(host)) return `${protocol}://${host}`;
  const { localAddress, localPort } = request.raw.socket;
  const address = localAddress?.replace(/^::ffff:(?=\d+\.)/, "") ?? "localhost";
  return `${protocol}://${address.includes(":") ? `[${address}]` : address}:${localPort ?? 80}`;
}

function notFound(id: string, revision?: number): ApiError {
  return revision === undefined
    ? new ApiError(404, "level-not-found", `There is no shared level ${id}; check the link.`)
    : new ApiError(404, "revision-not-found", `Level ${id} has no revision ${revision}.`);
}

/** The bearer token of the Authorization header; 401 when there is none. */
function bearerToken(request: FastifyRequest): string {
  const header = request.headers.authorization;
  const match = header === undefined ? null : /^Bearer +(\S+) *$/i.exec(header);
  if (!match) {
    throw new ApiError(401, "missing-token", "Publishing needs the edit token: send Authorization: Bearer <editToken>.");
  }
  return match[1];
}

/** True when the Accept-Encoding header admits gzip (q > 0). */
function acceptsGzip(header: string | undefined): boolean {
  if (!header) return false;
  return header.split(",").some((part) => {
    const [name, ...params] = part.trim().toLowerCase().split(";");
    if (name.trim() !== "gzip" && name.trim() !== "*") return false;
    const q = params.map((p) => p.trim()).find((p) => p.startsWith("q="));
    return q === undefined || Number(q.slice(2)) > 0;
  });
}

/** True when If-None-Match lists one of the body's ETags (or *). */
function notModified(header: string | undefined, etags: string[]): boolean {
  if (!header) return false;
  return header.split(",").some((tag) => {
    const bare = tag.trim().replace(/^W\//, "");
    return bare === "*" || etags.includes(bare);
  });
}

/**
 * Sends a stored body exactly as uploaded, gzipped in transit when the client
 * accepts it. The ETag is the SHA-256 of the stored bytes ("…-gzip" for the
 * gzipped representation, as a strong ETag names one sequence of bytes).
 */
async function sendRevision(reply: FastifyReply, cached: CachedRevision, request: FastifyRequest) {
  const { record } = cached;
  const plainTag = `"${record.sha256}"`;
  const gzipTag = `"${record.sha256}-gzip"`;
  reply.header("x-revision", String(record.revision)).header("vary", "accept-encoding");
  const gzipped = acceptsGzip(request.headers["accept-encoding"]) ? await cached.gzip() : undefined;
  reply.header("etag", gzipped ? gzipTag : plainTag);
  if (notModified(request.headers["if-none-match"], [plainTag, gzipTag])) return reply.code(304).send();
  reply.type("application/json; charset=utf-8");
  if (gzipped) return reply.header("content-encoding", "gzip").send(gzipped);
  return reply.send(record.bytes);
}

export function registerLevelApi(app: FastifyInstance, options: ApiOptions): void {
  const { store } = options;
  const revisions = new RevisionCache(store);

  const origin = (request: FastifyRequest) => options.publicUrl?.replace(/\/+$/, "") ?? requestOrigin(request);

  /** Parses, hashes and validates an upload in a check worker; throws the ApiError of any refusal. */
  async function readUpload(request: FastifyRequest<{ Body: JsonBody | undefined }>): Promise<{ kind: LevelKind; body: StoredBody }> {
    const bytes = request.body?.bytes;
    if (bytes === undefined) {
      throw new ApiError(415, "unsupported-media-type", "Send the level as JSON with the header Content-Type: application/json.");
    }
    if (bytes.length === 0) throw new ApiError(400, "empty-body", "The body is empty; send a level document as JSON.");
    // A client that disconnects while its upload waits for a worker does not get it checked.
    const gone = new AbortController();
    const socket = request.raw.socket;
    const onClose = () => gone.abort();
    socket?.once?.("close", onClose);
    let checked;
    try {
      checked = await options.checks.check(request.ip, bytes, gone.signal);
    } finally {
      socket?.off?.("close", onClose);
    }
    return { kind: checked.kind, body: { bytes: bytes.subarray(checked.start), sha256: checked.sha256 } };
  }

  async function level(id: string): Promise<LevelRecord> {
    const record = await store.getLevel(checkLevelId(id));
    if (!record) throw notFound(id);
    return record;
  }

  /** Stores a new level (a create or a fork) and answers 201 with its link and edit token. */
  async function createShare(request: FastifyRequest, reply: FastifyReply, fields: Omit<NewLevel, "id" | "tokenHash">) {
    const id = newLevelId();
    const editToken = newEditToken();
    await store.createLevel({ ...fields, id, tokenHash: hashToken(editToken) });
    const answer = { id, revision: 1, editToken, url: `${origin(request)}/l/${id}` };
    return reply
      .code(201)
      .header("cache-control", "no-store")
      .send(fields.parent ? { ...answer, parent: fields.parent } : answer);
  }

  app.get<{ Params: IdParams }>("/api/levels/:id", async (request, reply) => {
    const record = await level(request.params.id);
    const latest = await revisions.get(record.id, record.latest);
    if (!latest) throw notFound(record.id, record.latest);
    reply.header("cache-control", "no-cache");
    return sendRevision(reply, latest, request);
  });

  app.get<{ Params: IdParams }>("/api/levels/:id/revisions", async (request, reply) => {
    const record = await level(request.params.id);
    const list = (await store.listRevisions(record.id)) ?? [];
    reply.header("cache-control", "no-cache");
    return { id: record.id, kind: record.kind, parent: record.parent, revisions: list };
  });

  app.get<{ Params: RevisionParams }>("/api/levels/:id/revisions/:n", async (request, reply) => {
    const id = checkLevelId(request.params.id);
    const n = checkRevisionNumber(request.params.n);
    const record = await revisions.get(id, n);
    if (!record) throw (await store.getLevel(id)) ? notFound(id, n) : notFound(id);
    reply.header("cache-control", IMMUTABLE);
    return sendRevision(reply, record, request);
  });

  app.post<{ Body: JsonBody | undefined }>("/api/levels", async (request, reply) => {
    const upload = await readUpload(request);
    return createShare(request, reply, { kind: upload.kind, parent: null, body: upload.body });
  });

  app.post<{ Params: IdParams; Body: JsonBody | undefined }>("/api/levels/:id/revisions", async (request, reply) => {
    const record = await level(request.params.id);
    // The token is checked before the document is validated or its kind compared: a stranger learns nothing about the level.
    if (!tokenMatches(bearerToken(request), record.tokenHash)) {
      throw new ApiError(403, "wrong-token", "This edit token does not belong to this level; fork the level to publish your own version.");
    }
    const upload = await readUpload(request);
    if (upload.kind !== record.kind) {
      throw new ApiError(
        400,
        "wrong-kind",
        record.kind === "private"
          ? "This is a private (encrypted) link: publish an encrypted envelope, not a plain level."
          : "This is a public link: publish a plain level document, not an encrypted envelope.",
      );
    }
    const revision = await store.addRevision(record.id, upload.body);
    if (revision === undefined) throw notFound(record.id);
    return reply.code(201).send({ revision, url: `${origin(request)}/l/${record.id}/${revision}` });
  });

  app.post<{ Params: IdParams; Body: JsonBody | undefined }>("/api/levels/:id/fork", async (request, reply) => {
    const parentLevel = await level(request.params.id);
    const badRequest = new ApiError(400, "bad-fork-request", 'A fork request body is optional; if present it is {"revision": n}.');
    const value = parseSmallJson(request.body?.bytes ?? Buffer.alloc(0), FORK_BODY_LIMIT, badRequest);
    if (value !== undefined && (typeof value !== "object" || value === null || Array.isArray(value))) throw badRequest;
    const requested = (value as { revision?: unknown } | undefined)?.revision;
    if (requested !== undefined && typeof requested !== "number") {
      throw new ApiError(
        400,
        "bad-revision",
        `The field "revision" must be an integer (a JSON number such as 2), not ${typeof requested === "string" ? "a string" : JSON.stringify(requested)}.`,
      );
    }
    const n = requested === undefined ? parentLevel.latest : checkRevisionNumber(requested);
    const source = (await revisions.get(parentLevel.id, n))?.record;
    if (!source) throw notFound(parentLevel.id, n);
    return createShare(request, reply, {
      kind: parentLevel.kind,
      parent: { id: parentLevel.id, revision: n },
      body: { bytes: source.bytes, sha256: source.sha256 },
    });
  });
}
