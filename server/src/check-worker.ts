// A check worker: one worker thread of the CheckPool (check-pool.ts). It
// parses, hashes and validates uploads (upload.ts: checkUpload) off the
// server's event loop. Messages: {id, type: "check", bytes} answered by
// {id, result: CheckedUpload} or {id, error: CheckFailure}; {type: "ready"} is
// sent once, when the validator is loaded. The pool terminates a worker that
// passes its deadline, so nothing here needs to be interruptible.
import { readlinkSync } from "node:fs";
import { setPriority } from "node:os";
import { parentPort } from "node:worker_threads";
import { ApiError } from "./errors";
import { checkUpload, type CheckedUpload } from "./upload";

export interface CheckRequest {
  id: number;
  type: "check";
  bytes: Uint8Array;
}

/** An upload refused by the checks (an ApiError), or the validator's own failure (`internal`: its stack, for the log). */
export interface CheckFailure {
  statusCode: number;
  code: string;
  message: string;
  problems?: ApiError["problems"];
  internal?: string;
}

export type CheckAnswer = { id: number; result: CheckedUpload } | { id: number; error: CheckFailure } | { type: "ready" };

function failure(error: unknown): CheckFailure {
  if (error instanceof ApiError) {
    return { statusCode: error.statusCode, code: error.code, message: error.message, ...(error.problems ? { problems: error.problems } : {}) };
  }
  const reason = error instanceof Error ? `${error.name}: ${error.message}` : String(error);
  return {
    statusCode: 422,
    code: "check-failed",
    message: `The server could not check this level (the validator failed: ${reason}); it has not been stored. Simplify the level, or report it with the file.`,
    internal: error instanceof Error && error.stack ? error.stack : reason,
  };
}

/** Checks yield the CPU to the event loop: this thread's nice value is raised (Linux; nice is per thread there). */
const CHECK_NICENESS = 10;

function lowerThisThreadsPriority(): void {
  try {
    const threadId = Number(readlinkSync("/proc/thread-self").split("/").pop());
    if (Number.isInteger(threadId) && threadId > 0) setPriority(threadId, CHECK_NICENESS);
  } catch {
    // Not Linux, or not allowed: the checks then share the CPU with the event loop as equals.
  }
}

const port = parentPort;
if (!port) throw new Error("check-worker.ts runs as a worker thread of the CheckPool");
port.on("message", (request: CheckRequest) => {
  let answer: CheckAnswer;
  try {
    answer = { id: request.id, result: checkUpload(request.bytes) };
  } catch (error) {
    answer = { id: request.id, error: failure(error) };
  }
  port.postMessage(answer);
});
lowerThisThreadsPriority();
port.postMessage({ type: "ready" } satisfies CheckAnswer);
