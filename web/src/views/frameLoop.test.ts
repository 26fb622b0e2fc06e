import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";

// A hand-driven requestAnimationFrame: `frame()` runs what was asked for since the last one.
let callbacks: FrameRequestCallback[] = [];
function frame(): void {
  const now = callbacks;
  callbacks = [];
  for (const callback of now) callback(0);
}

// The loop keeps module state: each test gets a fresh module.
let requestFrame: typeof import("./frameLoop").requestFrame;
let cancelFrame: typeof import("./frameLoop").cancelFrame;

beforeEach(async () => {
  callbacks = [];
  vi.stubGlobal("requestAnimationFrame", (callback: FrameRequestCallback) => callbacks.push(callback));
  vi.resetModules();
  ({ requestFrame, cancelFrame } = await import("./frameLoop"));
});
afterEach(() => vi.unstubAllGlobals());

describe("the page's frame pass", () => {
  it("draws a view asked for by an earlier owner in the same frame, and asks the browser once a frame", () => {
    const log: string[] = [];
    const walk = {},
      view = {};
    const draw = () => log.push("view");
    const tick = () => {
      log.push("walk");
      requestFrame(walk, tick); // the next frame's tick
      requestFrame(view, draw); // the eye it moved: this frame
    };
    requestFrame(walk, tick);
    expect(callbacks).toHaveLength(1);
    frame();
    expect(log).toEqual(["walk", "view"]);
    expect(callbacks).toHaveLength(1);
    frame();
    frame();
    expect(log).toEqual(["walk", "view", "walk", "view", "walk", "view"]);
  });

  it("runs an owner at most once a frame, however often it asks", () => {
    let runs = 0;
    const fly = {};
    const render = () => {
      runs++;
      requestFrame(fly, render); // a continuous view asks for itself while it draws
    };
    requestFrame(fly, render);
    requestFrame(fly, render);
    frame();
    expect(runs).toBe(1);
    frame();
    expect(runs).toBe(2);
  });

  it("drops a cancelled owner, and one owner's error does not stop the others", async () => {
    const log: string[] = [];
    const a = {},
      b = {},
      c = {};
    requestFrame(a, () => log.push("a"));
    requestFrame(b, () => {
      throw new Error("b failed");
    });
    requestFrame(c, () => log.push("c"));
    cancelFrame(a);
    const reported = new Promise<unknown>((resolve) => {
      const original = globalThis.queueMicrotask;
      vi.stubGlobal("queueMicrotask", (task: () => void) =>
        original(() => {
          try {
            task();
          } catch (error) {
            resolve(error);
          }
        }),
      );
    });
    frame();
    expect(log).toEqual(["c"]);
    expect(((await reported) as Error).message).toBe("b failed");
  });
});
