// The Wrightwood server: the built web app and the level-sharing API
// (docs/api.md), with levels stored in SQLite (default) or PostgreSQL.
//   PORT (8080), HOST (localhost), DATA_DIR (data/ in the checkout), DATABASE_URL, PUBLIC_URL,
//   RATE_LIMIT_WRITES (60), RATE_LIMIT_READS (1200) per client IP per minute,
//   CHECK_WORKERS (cores - 1), CHECK_DEADLINE_MS (3000), CHECK_BUDGET_MS (10000 per client IP per minute).
import Fastify, { type FastifyInstance } from "fastify";
import helmet from "helmet";
import type { IncomingMessage, ServerResponse } from "node:http";
import rateLimit from "@fastify/rate-limit";
import { existsSync } from "node:fs";
import type { AddressInfo, Socket } from "node:net";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { registerLevelApi } from "./api";
import { CheckPool, type CheckPoolOptions } from "./check-pool";
import { ApiError, errorBody, handleError } from "./errors";
import { registerWebApp, checkRequestPath } from "./web";
import { registerResources } from "./resources";
import { openStore, type StoreOptions } from "./store/open";
import type { LevelStore } from "./store/store";

/** The largest body accepted (a level document or an encrypted envelope). */
export const BODY_LIMIT = 8 * 1024 * 1024;

export interface ServerOptions extends StoreOptions {
  webRoot?: string;
  logger?: boolean;
  /** An already open store (tests); otherwise one is opened from databaseUrl / dataDir. */
  store?: LevelStore;
  publicUrl?: string;
  /** Requests per client IP per minute. */
  rateLimits?: { writes?: number; reads?: number };
  /** Trust X-Forwarded-For (behind a reverse proxy) for the client IP. */
  trustProxy?: boolean;
  /** The upload checks' workers, deadline and per-client budget (check-pool.ts). */
  checks?: Omit<CheckPoolOptions, "log">;
  /** Where the built-in Freedoom IWADs are read from (default: Debian's /usr/share/games/doom). */
  iwadDir?: string;
}

/** The app's content-security policy: same-origin everything, WebAssembly allowed, no framing. */
const CSP_DIRECTIVES = {
  defaultSrc: ["'self'"],
  scriptSrc: ["'self'", "'wasm-unsafe-eval'"],
  workerSrc: ["'self'", "blob:"],
  styleSrc: ["'self'", "'unsafe-inline'"],
  imgSrc: ["'self'", "data:", "blob:"],
  connectSrc: ["'self'"],
  objectSrc: ["'none'"],
  baseUri: ["'none'"],
  frameAncestors: ["'none'"],
};

function findRoot(): string {
  let dir = dirname(fileURLToPath(import.meta.url));
  while (!existsSync(join(dir, "web")) || !existsSync(join(dir, "public"))) {
    const parent = resolve(dir, "..");
    if (parent === dir) throw new Error("cannot find the Wrightwood checkout (web/ and public/) above the server");
    dir = parent;
  }
  return dir;
}

/** Runs helmet's middleware once against a recording response and returns the headers it sets. */
function staticSecurityHeaders(): Record<string, string> {
  const headers: Record<string, string> = {};
  const recorder = {
    setHeader(name: string, value: unknown) {
      headers[name.toLowerCase()] = String(value);
    },
    removeHeader(name: string) {
      delete headers[name.toLowerCase()];
    },
  };
  let failure: unknown;
  // Cross-origin isolation (helmet's same-origin opener and resource policies, and
  // require-corp here): the page and the engine's worker share memory (a
  // SharedArrayBuffer: the walk mirror, web/src/engine/frames.ts). The app loads
  // nothing from another origin.
  helmet({ contentSecurityPolicy: { useDefaults: false, directives: CSP_DIRECTIVES }, crossOriginEmbedderPolicy: true })(
    {} as IncomingMessage,
    recorder as unknown as ServerResponse,
    (error?: unknown) => {
      failure = error;
    },
  );
  if (failure) throw failure;
  if (!headers["content-security-policy"]) throw new Error("helmet set no content-security-policy header");
  return headers;
}

export async function createServer(options: ServerOptions = {}): Promise<FastifyInstance> {
  const root = findRoot();
  const webRoot = options.webRoot ?? join(root, "web", "dist");
  if (!existsSync(join(webRoot, "index.html"))) {
    throw new Error(`the web app is not built (${webRoot}/index.html is missing); run "npm run build"`);
  }
  // SQLite's default place is the checkout's data/ (git-ignored), wherever the server is started from.
  const store = options.store ?? (await openStore({ ...options, dataDir: options.dataDir ?? join(root, "data") }));
  const app = Fastify({
    logger: options.logger ?? false,
    bodyLimit: BODY_LIMIT,
    trustProxy: options.trustProxy ?? false,
    // A path that is not valid percent-encoding (/%ZZ, the overlong /%C0%AE) never reaches a route.
    frameworkErrors: (error, request, reply) => {
      const apiError = error.code === "FST_ERR_BAD_URL" ? new ApiError(400, "bad-path", "The request path is not valid percent-encoding.") : error;
      handleError(apiError, request, reply);
    },
    // Requests Node's HTTP parser refuses (headers over 16 KiB, malformed requests) get the API's error shape too.
    clientErrorHandler: answerClientError,
    // Node would answer an HTTP/1.1 request without Host by itself, in no shape of ours; the onRequest hook below does.
    http: { requireHostHeader: false },
  });
  let checks: CheckPool;
  try {
    checks = new CheckPool({ ...options.checks, log: (message) => app.log.error(message) });
  } catch (error) {
    await store.close();
    throw error;
  }
  app.addHook("onClose", async () => {
    await checks.close();
    await store.close();
  });

  app.setErrorHandler(handleError);
  app.setNotFoundHandler((request, reply) => {
    reply
      .code(404)
      .type("application/json; charset=utf-8")
      .send(errorBody(new ApiError(404, "not-found", "There is nothing at this address.")));
  });

  // JSON only; any other content type is answered 415 by Fastify. The raw bytes are kept: they are
  // what is stored. They are parsed later, in a check worker (uploads) or capped (fork requests).
  app.removeAllContentTypeParsers();
  app.addContentTypeParser("application/json", { parseAs: "buffer" }, (_request, body, done) => {
    done(null, { bytes: body as Buffer });
  });

  // Security headers from helmet, computed once: with static directives they are the
  // same for every response, and building them per request cost about 30% of the
  // throughput of a large GET (measured with wrk on a 258 KiB level).
  const securityHeaders = staticSecurityHeaders();
  app.addHook("onRequest", async (_request, reply) => {
    reply.headers(securityHeaders);
  });

  // One bucket for all writes and one for all reads, per client IP.
  await app.register(rateLimit, {
    global: false,
    errorResponseBuilder: (_request, context) =>
      new ApiError(context.statusCode, "rate-limited", `Too many requests from this address; try again in ${context.after}.`),
  });
  const minute = 60_000;
  const writes = app.rateLimit({ max: options.rateLimits?.writes ?? 60, timeWindow: minute });
  const reads = app.rateLimit({ max: options.rateLimits?.reads ?? 1200, timeWindow: minute });
  app.addHook("onRequest", async (request, reply) => {
    await (request.method === "POST" ? writes : reads).call(app, request, reply);
    if (request.raw.httpVersion === "1.1" && request.headers.host === undefined) {
      throw new ApiError(400, "missing-host", "An HTTP/1.1 request needs a Host header.");
    }
    checkRequestPath(request);
  });

  app.get("/api/health", async () => ({ ok: true, backend: store.backend }));
  registerLevelApi(app, { store, checks, publicUrl: options.publicUrl });
  registerResources(app, options.iwadDir);
  await registerWebApp(app, webRoot);
  return app;
}

/** Statuses Node's HTTP parser refuses with, and their sentences. */
const CLIENT_ERRORS: Record<string, [number, string, string]> = {
  HPE_HEADER_OVERFLOW: [431, "headers-too-large", "The request headers are larger than the limit of 16 KiB."],
  HPE_CHUNK_EXTENSIONS_OVERFLOW: [413, "body-too-large", "The chunk extensions are too large."],
  ERR_HTTP_REQUEST_TIMEOUT: [408, "request-timeout", "The request took too long to arrive."],
};

/** Answers a request the HTTP parser refused (it never reaches Fastify's routes) in the API's error shape, then closes. */
function answerClientError(error: Error & { code?: string }, socket: Socket): void {
  if (!socket.writable || error.code === "ECONNRESET") {
    socket.destroy();
    return;
  }
  const [status, code, message] = CLIENT_ERRORS[error.code ?? ""] ?? [400, "bad-request", "The request is not valid HTTP/1.1."];
  const body = JSON.stringify(errorBody(new ApiError(status, code, message)));
  const reason = status === 431 ? "Request Header Fields Too Large" : status === 413 ? "Payload Too Large" : status === 408 ? "Request Timeout" : "Bad Request";
  socket.end(
    `HTTP/1.1 ${status} ${reason}\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: ${Buffer.byteLength(body)}\r\nConnection: close\r\n\r\n${body}`,
  );
}

function envInteger(name: string): number | undefined {
  const text = process.env[name];
  if (text === undefined || text === "") return undefined;
  const value = Number(text);
  if (!Number.isInteger(value) || value < 0) throw new Error(`${name} must be a non-negative integer, not "${text}"`);
  return value;
}

async function main(): Promise<void> {
  const port = envInteger("PORT") ?? 8080;
  const host = process.env.HOST ?? "localhost";
  const synchronous = process.env.SQLITE_SYNCHRONOUS?.toUpperCase();
  const databaseUrl = process.env.DATABASE_URL || undefined;
  const dataDir = resolve(process.env.DATA_DIR || join(findRoot(), "data"));
  const app = await createServer({
    logger: !process.env.CI,
    dataDir,
    databaseUrl,
    sqliteSynchronous: synchronous === "FULL" ? "FULL" : "NORMAL",
    publicUrl: process.env.PUBLIC_URL || undefined,
    rateLimits: { writes: envInteger("RATE_LIMIT_WRITES"), reads: envInteger("RATE_LIMIT_READS") },
    trustProxy: process.env.TRUST_PROXY === "1" || process.env.TRUST_PROXY === "true",
    checks: { workers: envInteger("CHECK_WORKERS"), deadlineMs: envInteger("CHECK_DEADLINE_MS"), budgetMs: envInteger("CHECK_BUDGET_MS") },
    // Another build of the web app (default web/dist), e.g. one per working copy.
    webRoot: process.env.WEB_ROOT ? resolve(process.env.WEB_ROOT) : undefined,
  });
  await app.listen({ port, host });
  const address = app.server.address() as AddressInfo;
  const shown = host === "0.0.0.0" || host === "::" ? "localhost" : host.includes(":") ? `[${host}]` : host;
  process.stdout.write(
    `Wrightwood is running at http://${shown}:${address.port}/ (levels in ${databaseUrl ? "PostgreSQL" : join(dataDir, "wrightwood.sqlite")})\n`,
  );
  for (const signal of ["SIGINT", "SIGTERM"] as const) {
    process.once(signal, () => {
      app.close().then(
        () => process.exit(0),
        () => process.exit(1),
      );
    });
  }
}

const isMain = process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  main().catch((error: unknown) => {
    process.stderr.write(`Wrightwood could not start: ${error instanceof Error ? error.message : String(error)}\n`);
    process.exit(1);
  });
}
