// The level mirror: an edit the engine has applied is answered as soon as the
// worker writes the mirror, or in the page's next animation frame, even while
// the worker's message waits (as Chromium holds it behind the frame an input
// asked for), once, with what the message says; a page with no shared memory
// waits for the message.
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { createRoomLevel, packLevel } from "../level";
import type { LevelDocument } from "../level/types";
import { Engine } from "./engine";
import { LEVEL_MIRROR_BYTES } from "./levelMirror";
import { LevelSync } from "./levelSync";
import type { EngineRequest, EngineRequests, LevelUpdated, RequestType } from "./protocol";

/** The real engine applying each request at once, its patch answers held until `release` (the worker's message, late). */
async function heldEngine() {
  const engine = new Engine(
    await loadCoreNode(),
    () => {},
    () => false,
  );
  const held: (() => void)[] = [];
  const client: EngineRequests = {
    request: <K extends RequestType>(type: K, payload: object) => {
      const result = engine.handle({ id: 0, type, ...payload } as EngineRequest);
      if (type !== "patchLevel") return Promise.resolve(result) as never;
      return new Promise((resolve) => held.push(() => resolve(result))) as never;
    },
  };
  return { client, release: () => held.splice(0).forEach((answer) => answer()) };
}

const raised = (doc: LevelDocument, floor: number): LevelDocument => ({ ...doc, sectors: doc.sectors.map((s, i) => (i === 1 ? { ...s, floor } : s)) });

/** A level sync with a mirror, its animation frames held in `frames` (run them one by one), the room level loaded. */
async function mirroredSync(engine: EngineRequests) {
  const frames: (() => void)[] = [];
  const sync = new LevelSync(engine, { mirror: new SharedArrayBuffer(LEVEL_MIRROR_BYTES), nextFrame: (look) => frames.push(look) });
  const doc = createRoomLevel();
  await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
  const updated: LevelUpdated[] = [];
  sync.onUpdated = (result) => updated.push(result);
  return { frames, sync, doc, updated };
}

describe("the level mirror", () => {
  it("answers an applied edit in the next animation frame, before the worker's message, and only once", async () => {
    const { client, release } = await heldEngine();
    const { frames, sync, doc, updated } = await mirroredSync(client);

    sync.send(raised(doc, 8));
    expect(sync.idle).toBe(false);
    frames.shift()!();
    expect(sync.idle).toBe(true);
    expect(updated).toHaveLength(1);
    expect(updated[0].sectorCount).toBe(doc.sectors.length);
    expect(updated[0].stats.gridWidth).toBeGreaterThan(0);

    // The next edit goes out at once (the first is answered), and is answered in its frame too.
    sync.send(raised(doc, 16));
    expect(sync.idle).toBe(false);
    frames.shift()!();
    expect(updated).toHaveLength(2);
    expect(frames).toHaveLength(0); // nothing in flight: no frame asked for

    // The worker's messages arrive late: they answer nothing again, and say what the mirror said.
    const messages: LevelUpdated[] = [];
    const late = sync as unknown as { answered: (ticket: number, result: LevelUpdated) => void };
    const answered = late.answered.bind(sync);
    late.answered = (ticket, result) => (messages.push(result), answered(ticket, result));
    release();
    await new Promise((resolve) => setTimeout(resolve, 0));
    expect(updated).toHaveLength(2);
    expect(messages).toEqual(updated);
  });

  it("answers as soon as the worker writes the mirror, with no frame and before the worker's message", async () => {
    const { client, release } = await heldEngine();
    // As a worker: the engine applies the update in a later task, and its message waits for `release`.
    const worker: EngineRequests = {
      request: (type, payload, transfer) =>
        new Promise((resolve) => setTimeout(() => resolve(client.request(type, payload, transfer)), 5)).then((answer) => answer) as never,
    };
    const { frames, sync, doc, updated } = await mirroredSync(worker);
    sync.send(raised(doc, 8));
    expect(sync.idle).toBe(false);
    await new Promise((resolve) => setTimeout(resolve, 50));
    expect(sync.idle).toBe(true); // no message came and the frame asked for did not run: the mirror's wake answered
    expect(frames).toHaveLength(1);
    expect(updated).toHaveLength(1);
    expect(updated[0].sectorCount).toBe(doc.sectors.length);
    release();
  });

  it("waits for the worker's message when the page shares no memory with it", async () => {
    const { client, release } = await heldEngine();
    const sync = new LevelSync(client);
    const doc = createRoomLevel();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    sync.send(raised(doc, 8));
    expect(sync.idle).toBe(false);
    release();
    await new Promise((resolve) => setTimeout(resolve, 0));
    expect(sync.idle).toBe(true);
  });
});
