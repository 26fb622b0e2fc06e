// The preview worker: owns one wasm core and one PreviewSession, steps it at a
// fixed 60 Hz (times the speed) on its own clock, independent of the page's
// rendering, and publishes a frame after each batch of ticks.

import wasmUrl from "../../../core-wasm/build/core.wasm?url";
import { Core } from "../core/core";
import { PreviewSession } from "./preview";
import { PREVIEW_SPEEDS, TICK_RATE, type PreviewFrame, type PreviewMessage, type PreviewRequest } from "./previewProtocol";

/** Longest catch-up in one batch (a tab in the background must not freeze the worker when it returns). */
const MAX_TICKS_PER_BATCH = 30;

let corePromise: Promise<Core> | undefined;
let session: PreviewSession | undefined;
let playing = false;
let speed = 1;
let overlays = false;
let inspect = -1;
/** Fractional ticks owed to the clock. */
let owed = 0;
let lastClock = 0;
let timer: ReturnType<typeof setInterval> | undefined;
/** The states of the last frame (the "previous" of the next one). */
let lastPublished: Float64Array | undefined;

function ensureCore(): Promise<Core> {
  corePromise ??= (async () => {
    const response = await fetch(wasmUrl);
    if (!response.ok) throw new Error(`could not fetch the core (${wasmUrl}): HTTP ${response.status}`);
    return Core.create(await WebAssembly.compileStreaming(response));
  })();
  corePromise.catch(() => (corePromise = undefined));
  return corePromise;
}

function post(message: PreviewMessage, transfer: Transferable[] = []): void {
  (self as unknown as Worker).postMessage(message, transfer);
}

function requireSession(): PreviewSession {
  if (!session) throw new Error("the preview is not running; start it first");
  return session;
}

/** Steps what the clock owes (when playing) and publishes a frame; `force` publishes even without ticks. */
function pump(force: boolean): void {
  if (!session) return;
  const now = performance.now();
  let ticks = 0;
  if (playing) {
    owed += ((now - lastClock) / 1000) * TICK_RATE * speed;
    ticks = Math.min(MAX_TICKS_PER_BATCH, Math.floor(owed));
    owed = Math.min(owed - ticks, 1);
  }
  lastClock = now;
  if (ticks === 0 && !force) return;
  const started = performance.now();
  session.advance(ticks);
  publish(ticks, performance.now() - started);
}

/**
 * Publishes the state now with the previously published one (the page draws
 * between the two over the time the stepped ticks take); without ticks
 * (pause, scrub, edit) both are the state now.
 */
function publish(stepped: number, stepMs: number): void {
  const s = session!;
  const states = s.states();
  const previous = stepped > 0 && lastPublished && lastPublished.length === states.length ? lastPublished : states.slice();
  lastPublished = states.slice();
  const things = new Int32Array(s.unitCount);
  for (let i = 0; i < things.length; i++) things[i] = s.thingIndex(i);
  const frame: PreviewFrame = {
    tick: s.tick,
    oldest: s.oldestTick,
    latest: s.latestTick,
    playing,
    speed,
    stepped,
    states,
    previous,
    things,
    overlays: overlays ? s.overlays() : null,
    inspection: inspect >= 0 ? s.inspect(inspect) : null,
    stepMs,
  };
  const transfer: Transferable[] = [states.buffer, previous.buffer, things.buffer];
  if (frame.overlays) {
    const o = frame.overlays;
    transfer.push(o.pathPoints.buffer, o.pathStart.buffer, o.predictions.buffer, o.slots.buffer, o.collisions.buffer);
  }
  post({ type: "frame", frame }, transfer);
}

function setPlaying(next: boolean): void {
  playing = next;
  owed = 0;
  lastClock = performance.now();
  if (playing && timer === undefined) timer = setInterval(() => tick(), 1000 / TICK_RATE);
  if (!playing && timer !== undefined) {
    clearInterval(timer);
    timer = undefined;
  }
}

function tick(): void {
  try {
    pump(false);
  } catch (error) {
    fail(error);
  }
}

function fail(error: unknown): void {
  setPlaying(false);
  post({ type: "failed", message: (error as Error).message ?? String(error) });
}

async function handle(request: PreviewRequest): Promise<unknown> {
  switch (request.type) {
    case "start": {
      const core = await ensureCore();
      const next = new PreviewSession(core, request.document);
      session?.destroy();
      session = next;
      lastPublished = undefined;
      inspect = -1;
      setPlaying(false);
      pump(true);
      return { units: next.unitCount, buildId: core.buildId() };
    }
    case "document": {
      const report = requireSession().applyDocument(request.document);
      if (report.restarted) inspect = -1;
      pump(true);
      return report;
    }
    case "control":
      if (request.speed !== undefined) {
        if (!PREVIEW_SPEEDS.includes(request.speed as (typeof PREVIEW_SPEEDS)[number])) {
          throw new Error(`speed ${request.speed} is not one of ${PREVIEW_SPEEDS.join(", ")}`);
        }
        speed = request.speed;
      }
      if (request.playing !== undefined) setPlaying(request.playing && !!session);
      pump(true);
      return null;
    case "step":
      setPlaying(false);
      requireSession();
      if (request.ticks > 0) {
        const started = performance.now();
        session!.advance(request.ticks);
        publish(request.ticks, performance.now() - started);
      }
      return null;
    case "reset":
      requireSession().reset();
      setPlaying(false);
      pump(true);
      return null;
    case "scrub": {
      setPlaying(false);
      const tick = requireSession().scrubTo(request.tick);
      pump(true);
      return { tick };
    }
    case "order": {
      const errors = requireSession().order(request.units, request.order, request.append);
      pump(true);
      return { errors };
    }
    case "options":
      overlays = request.overlays;
      inspect = request.inspect;
      pump(true);
      return null;
    case "stop":
      setPlaying(false);
      session?.destroy();
      session = undefined;
      return null;
  }
}

async function answer(request: PreviewRequest): Promise<void> {
  try {
    post({ id: request.id, result: await handle(request) });
  } catch (error) {
    post({ id: request.id, error: { message: (error as Error).message ?? String(error) } });
    if (error instanceof WebAssembly.RuntimeError) fail(error);
  }
}

// Requests are handled one after another, in the order sent: "start" waits for the
// core on first use, and a "play" sent right after it must not be handled (and
// dropped, there being no session yet) while it waits.
let queue: Promise<void> = Promise.resolve();
self.onmessage = (event: MessageEvent<PreviewRequest>) => {
  const request = event.data;
  queue = queue.then(() => answer(request));
};
