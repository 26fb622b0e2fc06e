// The engine over the real wasm core, in Node, with the page's level sync in
// front of it (the worker only adds postMessage): the preview runs on the
// engine's one level, so an edit patched into that level changes where the
// units can go; and a crash restore resumes the preview from a snapshot.
import { describe, expect, it } from "vitest";
import type { Core } from "../core/core";
import { loadCoreNode } from "../core/node";
import { createRoomLevel, packLevel } from "../level";
import type { LevelDocument, Thing } from "../level/types";
import { Engine } from "./engine";
import { MOVED_SURFACE_STRIDE, MovedSurfaceField, readWalkMirror, STATE_STRIDE, StateField, WALK_MIRROR_BYTES, type PreviewFrame } from "./frames";
import { LevelSync } from "./levelSync";
import type { EngineMessage, EngineRequest, EngineRequests, RequestType } from "./protocol";

/** The engine behind the requests interface the page's client has: answered in order, asynchronously. */
function engineWithSync(core: Core) {
  const frames: PreviewFrame[] = [];
  const pushed: EngineMessage[] = [];
  const engine = new Engine(
    core,
    (message) => {
      pushed.push(message);
      if ("type" in message && message.type === "frame") frames.push(message.frame);
    },
    // Nothing here traps (crash capture is the worker's: tests/e2e/crash.spec.ts).
    () => false,
  );
  const requests: string[] = [];
  let queue = Promise.resolve<unknown>(undefined);
  const client: EngineRequests = {
    request: <K extends RequestType>(type: K, payload: object) => {
      requests.push(type);
      const answer = queue.then(() => engine.handle({ id: 0, type, ...payload } as EngineRequest));
      queue = answer.catch(() => undefined);
      return answer as never;
    },
  };
  return { engine, client, sync: new LevelSync(client), frames, pushed, requests };
}

async function settled(sync: LevelSync): Promise<void> {
  for (let i = 0; i < 100 && !sync.idle; i++) await new Promise((resolve) => setTimeout(resolve, 1));
  expect(sync.idle).toBe(true);
}

const mover: Thing = { x: 64, y: 128, angle: 0, type: "unit", order: { kind: "move", to: { x: 460, y: 200 } } };

function withMover(): LevelDocument {
  const level = createRoomLevel();
  level.things.push(mover);
  return level;
}

function x(frame: PreviewFrame): number {
  return frame.states[StateField.X];
}

describe("the engine's one level", () => {
  it("runs the preview on the level the sync patched: a raised east floor keeps the unit in the west room", async () => {
    const reached: Record<string, number> = {};
    for (const raise of [false, true]) {
      const { client, sync, frames, requests } = engineWithSync(await loadCoreNode());
      const doc = withMover();
      await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
      await client.request("previewStart", { document: doc });
      if (raise) {
        // 84 units up (under a ceiling at 128): far above the unit's step height, same topology: an in-place patch.
        const edited: LevelDocument = { ...doc, sectors: doc.sectors.map((s, i) => (i === 1 ? { ...s, floor: 100 } : s)) };
        sync.send(edited);
        await settled(sync);
        expect(requests).toContain("patchLevel");
      }
      await client.request("previewStep", { ticks: 600 });
      reached[String(raise)] = x(frames[frames.length - 1]);
    }
    expect(reached.false).toBeGreaterThan(400);
    expect(reached.true).toBeLessThan(256);
  });

  it("answers queries while the preview runs, on the same level", async () => {
    const { client, sync } = engineWithSync(await loadCoreNode());
    const doc = withMover();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await client.request("previewStart", { document: doc });
    await client.request("previewStep", { ticks: 10 });
    expect(await client.request("sectorAt", { x: 400, y: 40 })).toBe(1);
    expect(await client.request("sectorAt", { x: 600, y: 40 })).toBe(-1);
  });
});

describe("the preview after a crash", () => {
  it("resumes from the last snapshot in a fresh engine: same tick, same hash, same run after it", async () => {
    const doc = withMover();
    const first = engineWithSync(await loadCoreNode());
    await first.sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await first.client.request("previewStart", { document: doc });
    // The first frame carries a snapshot (tick 0); take a later one from the session itself.
    expect(first.frames[0].snapshot).not.toBeNull();
    await first.client.request("previewStep", { ticks: 90 });
    const snapshot = first.engine.preview!.snapshot();
    const hashAt90 = first.engine.preview!.hash();
    await first.client.request("previewStep", { ticks: 60 });
    const after = first.frames[first.frames.length - 1].states.slice(0, STATE_STRIDE);

    const second = engineWithSync(await loadCoreNode());
    await second.sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    const { restoredTick } = await second.client.request("previewStart", { document: doc, snapshot });
    expect(restoredTick).toBe(90);
    expect(second.engine.preview!.hash()).toBe(hashAt90);
    await second.client.request("previewStep", { ticks: 60 });
    expect(second.frames[second.frames.length - 1].states.slice(0, STATE_STRIDE)).toEqual(after);
  });

  it("starts at tick 0 when the snapshot does not fit the document's units", async () => {
    const doc = withMover();
    const first = engineWithSync(await loadCoreNode());
    await first.client.request("previewStart", { document: doc });
    await first.client.request("previewStep", { ticks: 30 });
    const snapshot = first.engine.preview!.snapshot();
    const other = { ...doc, things: [...doc.things, { ...mover, y: 200 }] };
    const second = engineWithSync(await loadCoreNode());
    const { restoredTick, units } = await second.client.request("previewStart", { document: other, snapshot });
    expect(restoredTick).toBeNull();
    expect(units).toBe(2);
  });
});

describe("walk mode in the engine", () => {
  it("steps the player on the clock in a world of its own, on the engine's level", async () => {
    const { client, sync, pushed } = engineWithSync(await loadCoreNode());
    const doc = createRoomLevel();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    const start = await client.request("walkStart", { x: 64, y: 128, yaw: 0 });
    expect(start.sector).toBe(0);
    await client.request("walkInput", { vx: 320, vy: 0, yaw: 0 });
    // The engine's own clock: at 320 map units per second the player passes the portal at x = 256
    // (the east floor is 16 up, a step) within a second and stops at the pillar's west face (x = 352).
    const frames = () => pushed.flatMap((m) => ("type" in m && m.type === "walkFrame" ? [m.frame] : []));
    for (let waited = 0; waited < 10_000 && (frames().at(-1)?.state.x ?? 0) < 330; waited += 20) await new Promise((resolve) => setTimeout(resolve, 20));
    await new Promise((resolve) => setTimeout(resolve, 200));
    await client.request("walkStop", {});
    expect(frames().length).toBeGreaterThan(5);
    const last = frames().at(-1)!.state;
    expect(last.sector).toBe(1);
    expect(last.feet).toBe(16);
    expect(last.x).toBeGreaterThan(256);
    expect(last.x).toBeLessThanOrEqual(352 - 16 + 0.01);
  });

  it("a key moves the player in a tick stepped when the input arrives, not at the clock's next beat; the rate stays 60", async () => {
    const { client, sync, pushed } = engineWithSync(await loadCoreNode());
    const doc = createRoomLevel();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await client.request("walkStart", { x: 64, y: 128, yaw: 0 });
    const walkFrames = () => pushed.flatMap((m) => ("type" in m && m.type === "walkFrame" ? [m.frame] : []));
    await new Promise((resolve) => setTimeout(resolve, 300));
    // Part of a tick is due at any moment; the input's answer comes after the tick it moved in.
    const before = walkFrames().length;
    await client.request("walkInput", { vx: 320, vy: 0, yaw: 0 });
    const answered = walkFrames().slice(before);
    expect(answered).toHaveLength(1);
    expect(answered[0].stepped).toBe(1);
    expect(answered[0].state.x).toBeCloseTo(64 + 320 / 60, 6);
    // Stepping early only moves a tick forward: over a second the clock still steps about 60.
    const ticksBefore = walkFrames().reduce((n, f) => n + f.stepped, 0);
    const started = performance.now();
    for (let i = 0; i < 20; i++) {
      await new Promise((resolve) => setTimeout(resolve, 50));
      await client.request("walkInput", { vx: 320, vy: i % 2 ? 10 : 0, yaw: 0 });
    }
    const seconds = (performance.now() - started) / 1000;
    const ticks = walkFrames().reduce((n, f) => n + f.stepped, 0) - ticksBefore;
    await client.request("walkStop", {});
    expect(ticks).toBeLessThanOrEqual(Math.ceil(seconds * 60) + 2); // at most one tick ahead at either end
    expect(ticks).toBeGreaterThanOrEqual(Math.floor(seconds * 60 * 0.8));
  });

  it("writes each walk frame into the page's walk mirror too, with the message's count", async () => {
    const { client, sync, pushed } = engineWithSync(await loadCoreNode());
    const doc = createRoomLevel();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    const mirror = new SharedArrayBuffer(WALK_MIRROR_BYTES);
    expect(readWalkMirror(mirror, 0)).toBeNull(); // nothing written yet
    await client.request("walkStart", { x: 64, y: 128, yaw: 0, mirror });
    await new Promise((resolve) => setTimeout(resolve, 50));
    await client.request("walkInput", { vx: 320, vy: 0, yaw: 0.5 });
    const last = pushed.flatMap((m) => ("type" in m && m.type === "walkFrame" ? [m.frame] : [])).at(-1)!;
    const mirrored = readWalkMirror(mirror, 0)!;
    await client.request("walkStop", {});
    expect(mirrored).toEqual({ seq: last.seq, stepped: last.stepped, speed: last.speed, at: last.at, state: last.state, previous: last.previous });
    expect(mirrored.state.x).toBeGreaterThan(64);
    // A reader that has it already gets nothing new.
    expect(readWalkMirror(mirror, last.seq)).toBeNull();
  });

  it("puts the player in the preview's world: scrubbing back and forth replays the walk to the same hash", async () => {
    const { engine, client, sync } = engineWithSync(await loadCoreNode());
    const doc = withMover();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await client.request("previewStart", { document: doc });
    await client.request("walkStart", { x: 200, y: 60, yaw: 0 });
    await client.request("previewControl", { playing: false });
    const hashes = new Map<number, string>();
    const session = engine.preview!;
    for (let t = 0; t < 120; t++) {
      if (t === 10) await client.request("walkInput", { vx: 200, vy: 0, yaw: 0 });
      if (t === 50) await client.request("walkInput", { vx: 0, vy: 150, yaw: 1.5 });
      await client.request("previewStep", { ticks: 1 });
      hashes.set(session.tick, session.hash());
    }
    const walked = session.playerState()!;
    expect(walked.x).toBeGreaterThan(300);
    for (const target of [5, 30, 70, session.latestTick]) {
      expect((await client.request("previewScrub", { tick: target })).tick).toBe(target);
      expect(session.hash()).toBe(hashes.get(target));
    }
    expect(session.playerState()).toEqual(walked);
  });
});

describe("level scripts in the engine", () => {
  it("the player walking into a sector wakes its handler; the print comes out as a scriptLog message", async () => {
    const { client, sync, pushed } = engineWithSync(await loadCoreNode());
    const room = createRoomLevel();
    const doc: LevelDocument = {
      ...room,
      sectors: room.sectors.map((s, i) => (i === 1 ? { ...s, name: "east" } : s)),
      scripts: [{ name: "doors", source: 'on player enter sector "east" (who) {\n  print("entered east at", tick(), is_player(who))\n}\n' }],
    };
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await client.request("walkStart", { x: 64, y: 128, yaw: 0 });
    await client.request("walkInput", { vx: 320, vy: 0, yaw: 0 });
    const logs = () => pushed.flatMap((m) => ("type" in m && m.type === "scriptLog" ? m.entries : []));
    for (let waited = 0; waited < 10_000 && logs().length === 0; waited += 20) await new Promise((resolve) => setTimeout(resolve, 20));
    await client.request("walkStop", {});
    const entries = logs();
    expect(entries).toHaveLength(1);
    expect(entries[0].kind).toBe("print");
    expect(entries[0].text).toMatch(/^entered east at \d+ true$/);
    expect(entries[0].tick).toBeGreaterThan(10);
  });
  it("the use key reaches the core: the edge the player faces wakes its `on use` handler", async () => {
    const { client, sync, pushed } = engineWithSync(await loadCoreNode());
    const room = createRoomLevel();
    const doc: LevelDocument = { ...room, scripts: [{ name: "switch", source: 'on use edge 0 (who) {\n  print("switch pressed", is_player(who))\n}\n' }] };
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    // Stand 32 units in front of edge 0 (a wall: a switch on it), on the side inside the room, facing it.
    const a = doc.vertices[doc.edges[0].a],
      b = doc.vertices[doc.edges[0].b];
    const length = Math.hypot(b.x - a.x, b.y - a.y);
    let started = false;
    for (const side of [32, -32]) {
      const nx = ((b.y - a.y) / length) * side,
        ny = (-(b.x - a.x) / length) * side;
      const state = await client.request("walkStart", { x: (a.x + b.x) / 2 + nx, y: (a.y + b.y) / 2 + ny, yaw: Math.atan2(-ny, -nx) });
      if (state.sector >= 0) {
        started = true;
        break;
      }
    }
    expect(started).toBe(true);
    await client.request("walkUse", {});
    const logs = () => pushed.flatMap((m) => ("type" in m && m.type === "scriptLog" ? m.entries : []));
    for (let waited = 0; waited < 10_000 && logs().length === 0; waited += 20) await new Promise((resolve) => setTimeout(resolve, 20));
    await client.request("walkStop", {});
    expect(logs().map((e) => e.text)).toEqual(["switch pressed true"]);
    await expect(client.request("walkUse", {})).rejects.toThrow(/not walking/);
  });
});

describe("sector movers in the engine", () => {
  it("moves a surface in the preview's world: frames carry the moved height, scrubbing replays the move", async () => {
    const { engine, client, sync, frames } = engineWithSync(await loadCoreNode());
    const doc = withMover();
    await sync.load(doc, packLevel(doc).buffer as ArrayBuffer, () => true);
    await expect(client.request("moveSurface", { sector: 1, surface: "floor", height: 64, speed: 120 })).rejects.toThrow(/no world is running/);
    await client.request("previewStart", { document: doc });
    const session = engine.preview!;
    const hashes = new Map<number, string>();
    for (let t = 0; t < 60; t++) {
      if (t === 10) await client.request("moveSurface", { sector: 1, surface: "floor", height: 64, speed: 120 });
      await client.request("previewStep", { ticks: 1 });
      hashes.set(session.tick, session.hash());
    }
    // The east floor (16) rose 2 a tick from tick 10 and stopped at 64 after 24 ticks.
    const surfaces = frames.at(-1)!.surfaces;
    expect(surfaces.length).toBe(MOVED_SURFACE_STRIDE);
    expect(surfaces[MovedSurfaceField.Sector]).toBe(1);
    expect(surfaces[MovedSurfaceField.Surface]).toBe(0);
    expect(surfaces[MovedSurfaceField.Height]).toBe(64);
    expect(surfaces[MovedSurfaceField.Moving]).toBe(0);
    const moving = frames.find((f) => f.tick === 20 && f.stepped === 1)!;
    expect(moving.surfaces[MovedSurfaceField.Moving]).toBe(1);
    expect(moving.surfaces[MovedSurfaceField.Height]).toBe(16 + 2 * 10);
    await client.request("previewScrub", { tick: 5 });
    expect(frames.at(-1)!.surfaces.length).toBe(0); // before the move: the document's heights
    for (const target of [20, 59]) {
      await client.request("previewScrub", { tick: target });
      expect(session.hash()).toBe(hashes.get(target));
    }
    await expect(client.request("moveSurface", { sector: 99, surface: "floor", height: 0, speed: 10 })).rejects.toThrow(/sector 99/);
  });
});
