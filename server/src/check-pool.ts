// The check pool: uploads are parsed, hashed and validated in worker threads
// (check-worker.ts), never on the server's event loop, so one hostile level
// cannot stall /api/health or anyone else's request. Three bounds make the
// cost of a document something the server decides, not the uploader:
//   - a deadline per check: a worker still busy after it is terminated and
//     replaced, and the upload is refused (422 too-complex);
//   - a budget of worker time per client per minute (fixed windows, like the
//     request rate limits): beyond it, 429 check-budget until the window ends;
//   - a cap on the bytes waiting for a worker, overall (503 busy) and per
//     client (429), and a longest wait (503 busy).
// Waiting checks are served round-robin by client, so a client with many
// uploads queued does not delay another client's one by more than one check.
import { existsSync } from "node:fs";
import { createRequire } from "node:module";
import { performance } from "node:perf_hooks";
import { fileURLToPath, pathToFileURL } from "node:url";
import { Worker } from "node:worker_threads";
import { availableParallelism } from "node:os";
import type { CheckAnswer, CheckFailure, CheckRequest } from "./check-worker";
import { ApiError } from "./errors";
import type { CheckedUpload } from "./upload";

export interface CheckPoolOptions {
  /** Worker threads; default one less than the cores (at least 1), leaving a core to the event loop. */
  workers?: number;
  /** Longest a check may run, in ms (default 3000). */
  deadlineMs?: number;
  /** Worker time per client per minute, in ms (default 10,000). */
  budgetMs?: number;
  /** Longest a check may wait for a worker, in ms (default 20,000). */
  maxWaitMs?: number;
  /** Bytes waiting for a worker, overall (default 64 MiB) and per client (default 16 MiB). */
  maxQueuedBytes?: number;
  maxClientQueuedBytes?: number;
  /** Where a worker's failure is reported (the server's logger). */
  log?: (message: string) => void;
}

interface Job {
  id: number;
  client: Client;
  bytes: Uint8Array;
  enqueued: number;
  resolve(upload: CheckedUpload): void;
  reject(error: ApiError): void;
}

interface Client {
  key: string;
  queue: Job[];
  queuedBytes: number;
  windowStart: number;
  spentMs: number;
}

interface Slot {
  worker: Worker;
  ready: boolean;
  /** Terminated or failed: replaced (or about to be) in slots. */
  dead: boolean;
  job?: Job;
  started: number;
  timer?: NodeJS.Timeout;
}

const WINDOW_MS = 60_000;
/** A worker's heap cap: a document that needs more is refused like one that needs too long. */
const WORKER_HEAP_MB = 1024;

export function defaultCheckWorkers(): number {
  return Math.max(1, availableParallelism() - 1);
}

/** How to start a worker: the bundled check-worker.mjs beside server.mjs, or (tests, tsx) the TypeScript source through tsx. */
function workerSource(): { entry: string; start: () => Worker } {
  const here = import.meta.url;
  const options = { resourceLimits: { maxOldGenerationSizeMb: WORKER_HEAP_MB } };
  if (here.endsWith(".ts")) {
    const entry = new URL("./check-worker.ts", here);
    const tsx = pathToFileURL(createRequire(here).resolve("tsx/esm/api")).href.replace(/\.cjs$/, ".mjs");
    const code = `import(${JSON.stringify(tsx)}).then((api) => { api.register(); return import(${JSON.stringify(entry.href)}); });`;
    return { entry: fileURLToPath(entry), start: () => new Worker(code, { ...options, eval: true }) };
  }
  const entry = new URL("./check-worker.mjs", here);
  return { entry: fileURLToPath(entry), start: () => new Worker(entry, options) };
}

export class CheckPool {
  readonly workers: number;
  readonly deadlineMs: number;
  readonly budgetMs: number;
  private readonly maxWaitMs: number;
  private readonly maxQueuedBytes: number;
  private readonly maxClientQueuedBytes: number;
  private readonly log: (message: string) => void;
  private readonly source = workerSource();
  private readonly slots: Slot[] = [];
  private readonly clients = new Map<string, Client>();
  /** Clients with checks waiting, in round-robin order. */
  private readonly turns: Client[] = [];
  private queuedBytes = 0;
  private nextId = 1;
  private closed = false;
  private readonly sweeper: NodeJS.Timeout;

  constructor(options: CheckPoolOptions = {}) {
    this.workers = options.workers ?? defaultCheckWorkers();
    this.deadlineMs = options.deadlineMs ?? 3000;
    this.budgetMs = options.budgetMs ?? 10_000;
    this.maxWaitMs = options.maxWaitMs ?? 20_000;
    this.maxQueuedBytes = options.maxQueuedBytes ?? 64 * 1024 * 1024;
    this.maxClientQueuedBytes = options.maxClientQueuedBytes ?? 16 * 1024 * 1024;
    this.log = options.log ?? ((message) => process.stderr.write(`${message}\n`));
    if (!(this.workers >= 1 && this.deadlineMs >= 1)) throw new Error("the check pool needs at least one worker and a deadline of at least 1 ms");
    if (!existsSync(this.source.entry)) {
      throw new Error(`the check worker is missing (${this.source.entry}); run "npm run build"`);
    }
    for (let i = 0; i < this.workers; i++) this.slots.push(this.spawn());
    this.sweeper = setInterval(() => this.sweep(), WINDOW_MS).unref();
  }

  /**
   * Checks an upload (non-empty bytes) for `client` (its IP); throws an ApiError for any refusal.
   * `gone` aborts when the client has disconnected: a check still waiting is then dropped unrun.
   */
  check(clientKey: string, bytes: Uint8Array, gone?: AbortSignal): Promise<CheckedUpload> {
    if (this.closed) return Promise.reject(busy("The server is shutting down; try again in a moment.", 5));
    const client = this.account(clientKey);
    const overBudget = this.budgetError(client);
    if (overBudget) return Promise.reject(overBudget);
    if (client.queuedBytes + bytes.length > this.maxClientQueuedBytes) {
      return Promise.reject(
        new ApiError(429, "check-budget", "Too many uploads from this address are waiting to be checked; wait for their answers first.", undefined, 5),
      );
    }
    if (this.queuedBytes + bytes.length > this.maxQueuedBytes) {
      return Promise.reject(busy("The server is busy checking other levels; try again in a few seconds.", 5));
    }
    return new Promise<CheckedUpload>((resolve, reject) => {
      const job: Job = { id: this.nextId++, client, bytes, enqueued: performance.now(), resolve, reject };
      if (client.queue.length === 0) this.turns.push(client);
      client.queue.push(job);
      client.queuedBytes += bytes.length;
      this.queuedBytes += bytes.length;
      gone?.addEventListener("abort", () => this.drop(job), { once: true });
      this.dispatch();
    });
  }

  /** Removes a check that is still waiting (its client left); a running one runs on, as stopping it would cost a new worker. */
  private drop(job: Job): void {
    const { client } = job;
    const index = client.queue.indexOf(job);
    if (index < 0) return;
    client.queue.splice(index, 1);
    client.queuedBytes -= job.bytes.length;
    this.queuedBytes -= job.bytes.length;
    const turn = this.turns.indexOf(client);
    if (client.queue.length === 0 && turn >= 0) this.turns.splice(turn, 1);
    job.reject(new ApiError(400, "client-gone", "The client disconnected before its upload was checked."));
  }

  async close(): Promise<void> {
    this.closed = true;
    clearInterval(this.sweeper);
    for (const client of this.turns.splice(0)) {
      for (const job of client.queue.splice(0)) job.reject(busy("The server is shutting down; try again in a moment.", 5));
    }
    await Promise.all(
      this.slots.map((slot) => {
        if (slot.timer) clearTimeout(slot.timer);
        slot.job?.reject(busy("The server is shutting down; try again in a moment.", 5));
        slot.job = undefined;
        return slot.worker.terminate();
      }),
    );
  }

  private spawn(): Slot {
    const slot: Slot = { worker: this.source.start(), ready: false, dead: false, started: 0 };
    // The HTTP server keeps the process alive; idle workers alone must not.
    slot.worker.unref();
    slot.worker.on("message", (answer: CheckAnswer) => {
      if ("type" in answer) {
        slot.ready = true;
        this.dispatch();
      } else if (slot.job?.id === answer.id) {
        const job = this.finish(slot);
        if ("result" in answer) job.resolve(answer.result);
        else job.reject(this.refusal(answer.error));
        this.dispatch();
      }
    });
    slot.worker.on("error", (error) => this.lost(slot, error));
    slot.worker.on("exit", (code) => this.lost(slot, new Error(`the check worker exited with code ${code}`)));
    return slot;
  }

  /** A worker died (an uncaught error, out of memory, terminated): its check is refused and the worker replaced. */
  private lost(slot: Slot, error: Error & { code?: string }): void {
    if (slot.dead || this.closed) return;
    slot.dead = true;
    const index = this.slots.indexOf(slot);
    const job = slot.job ? this.finish(slot) : undefined;
    if (job) {
      const outOfMemory = error.code === "ERR_WORKER_OUT_OF_MEMORY";
      if (!outOfMemory) this.log(`check worker failed on an upload from ${job.client.key}: ${error.stack ?? error.message}`);
      job.reject(
        outOfMemory
          ? new ApiError(422, "too-complex", `The level needs more than ${WORKER_HEAP_MB} MiB to be checked; it has not been stored. Simplify or split it.`)
          : new ApiError(422, "check-failed", "The server could not check this level (its checker failed); it has not been stored. Report it with the file."),
      );
    } else if (!slot.ready) {
      this.log(`a check worker could not start: ${error.stack ?? error.message}`);
    }
    void slot.worker.terminate();
    // A worker that never started is retried after a pause, so a broken build does not spin.
    const replace = () => {
      if (!this.closed && this.slots[index] === slot) this.slots[index] = this.spawn();
    };
    if (slot.ready) replace();
    else setTimeout(replace, 1000).unref();
  }

  /** Ends the slot's current check: stops its deadline and charges its worker time to its client. */
  private finish(slot: Slot): Job {
    const job = slot.job!;
    slot.job = undefined;
    if (slot.timer) clearTimeout(slot.timer);
    slot.timer = undefined;
    this.account(job.client.key).spentMs += performance.now() - slot.started;
    return job;
  }

  private dispatch(): void {
    for (const slot of this.slots) {
      if (!slot.ready || slot.dead || slot.job) continue;
      const job = this.nextJob();
      if (!job) return;
      slot.job = job;
      slot.started = performance.now();
      slot.timer = setTimeout(() => this.expire(slot), this.deadlineMs);
      slot.worker.postMessage({ id: job.id, type: "check", bytes: job.bytes } satisfies CheckRequest);
    }
  }

  /** The next waiting check, round-robin by client; checks that waited too long or whose client ran out of budget are refused. */
  private nextJob(): Job | undefined {
    for (;;) {
      const client = this.turns.shift();
      if (!client) return undefined;
      const job = client.queue.shift()!;
      client.queuedBytes -= job.bytes.length;
      this.queuedBytes -= job.bytes.length;
      if (client.queue.length > 0) this.turns.push(client);
      const refusal =
        this.budgetError(client) ??
        (performance.now() - job.enqueued > this.maxWaitMs ? busy("The server is busy checking other levels; try again in a few seconds.", 5) : undefined);
      if (!refusal) return job;
      job.reject(refusal);
    }
  }

  private expire(slot: Slot): void {
    if (!slot.job) return;
    const job = this.finish(slot);
    job.reject(
      new ApiError(
        422,
        "too-complex",
        `The level is too complex to check within ${seconds(this.deadlineMs)}; it has not been stored. Simplify or split it (fewer overlapping sectors or vertices).`,
      ),
    );
    slot.dead = true;
    void slot.worker.terminate();
    this.slots[this.slots.indexOf(slot)] = this.spawn();
  }

  private refusal(failure: CheckFailure): ApiError {
    if (failure.internal) this.log(`the level validator failed on an upload: ${failure.internal}`);
    return new ApiError(failure.statusCode, failure.code, failure.message, failure.problems);
  }

  /** The client's account for the current one-minute window. */
  private account(key: string): Client {
    const now = performance.now();
    let client = this.clients.get(key);
    if (!client) {
      client = { key, queue: [], queuedBytes: 0, windowStart: now, spentMs: 0 };
      this.clients.set(key, client);
    } else if (now - client.windowStart >= WINDOW_MS) {
      client.windowStart = now;
      client.spentMs = 0;
    }
    return client;
  }

  private budgetError(client: Client): ApiError | undefined {
    const current = this.account(client.key);
    if (current.spentMs < this.budgetMs) return undefined;
    const retry = Math.max(1, Math.ceil((current.windowStart + WINDOW_MS - performance.now()) / 1000));
    return new ApiError(
      429,
      "check-budget",
      `Levels from this address have used their ${seconds(this.budgetMs)} of checking time for this minute; try again in ${retry} s.`,
      undefined,
      retry,
    );
  }

  /** Forgets clients with nothing waiting whose window has ended. */
  private sweep(): void {
    const now = performance.now();
    for (const [key, client] of this.clients) {
      if (client.queue.length === 0 && now - client.windowStart >= WINDOW_MS && !this.slots.some((slot) => slot.job?.client === client)) {
        this.clients.delete(key);
      }
    }
  }
}

/** "50 ms", "3 s", "2.5 s". */
function seconds(ms: number): string {
  return ms < 1000 ? `${ms} ms` : `${Number((ms / 1000).toFixed(1))} s`;
}

function busy(message: string, retryAfter: number): ApiError {
  return new ApiError(503, "busy", message, undefined, retryAfter);
}
