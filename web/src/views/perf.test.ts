import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";

// A hand-driven page: `frame()` runs the animation-frame callbacks asked for since
// the last one, then the tasks they queued (the browser runs those once it has drawn).
let callbacks: FrameRequestCallback[] = [];
function frame(): void {
  const now = callbacks;
  callbacks = [];
  for (const callback of now) callback(0);
  vi.runOnlyPendingTimers();
}

let clock = 0;
/** Work that takes `ms` of script. */
const spend = (ms: number) => () => {
  clock += ms;
};

let scriptClock: typeof import("./perf").scriptClock;
let requestFrame: typeof import("./frameLoop").requestFrame;

beforeEach(async () => {
  callbacks = [];
  clock = 0;
  vi.useFakeTimers({ toFake: ["setTimeout"] });
  vi.stubGlobal("requestAnimationFrame", (callback: FrameRequestCallback) => callbacks.push(callback));
  vi.spyOn(performance, "now").mockImplementation(() => clock);
  vi.resetModules();
  ({ scriptClock } = await import("./perf"));
  ({ requestFrame } = await import("./frameLoop"));
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

describe("the script clock", () => {
  it("keeps each frame's script apart while a view draws every frame", () => {
    const view = {};
    const draw = () => {
      scriptClock.time(spend(2));
      requestFrame(view, draw); // animating: the next frame draws again
    };
    requestFrame(view, draw);
    for (let i = 0; i < 4; i++) frame();
    expect(scriptClock.take()).toEqual([2, 2, 2, 2]);
  });

  it("counts a message handled between two frames in the frame drawn after it", () => {
    const view = {};
    scriptClock.time(spend(1)); // a worker's message: the view draws what it brought
    requestFrame(view, () => scriptClock.time(spend(2)));
    frame();
    scriptClock.time(spend(0.5)); // a key press that draws nothing
    frame();
    frame(); // nothing ran: no frame is kept
    expect(scriptClock.take()).toEqual([3, 0.5]);
    expect(scriptClock.take()).toEqual([]);
  });

  it("counts work timed inside timed work once", () => {
    scriptClock.time(() => {
      spend(1)();
      scriptClock.time(spend(2)); // a handler that draws a view which times itself
    });
    frame();
    expect(scriptClock.take()).toEqual([3]);
  });
});
