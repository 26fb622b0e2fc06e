// The editor preview's worker-free logic over the real wasm core, in Node:
// history scrubbing is exact, live edits (groups included) apply without a restart.
import { describe, expect, it } from "vitest";
import { loadCoreNode } from "../core/node";
import { groupUnits, setGroupFormation, setGroupOrder, ungroupUnits } from "../editor/thingOps";
import { createRoomLevel } from "../level/create";
import type { LevelDocument, Thing } from "../level/types";
import { PreviewSession, SNAPSHOT_INTERVAL } from "./preview";
import { STATE_STRIDE, StateField, UnitCharacterField, UNIT_CHARACTER_STRIDE, UnitState } from "./simulation";
import { guardMove, slashMove } from "../moves/presets";

/** The two-room level (west 0..256, east 256..512 with a pillar) with `units` added. */
function roomsWith(...units: Thing[]): LevelDocument {
  const level = createRoomLevel();
  level.things.push(...units);
  return level;
}

const unit = (x: number, y: number, extra: Partial<Thing> = {}): Thing => ({ x, y, angle: 0, type: "unit", ...extra });

function stateOf(session: PreviewSession, i: number) {
  const s = session.states();
  return {
    x: s[i * STATE_STRIDE + StateField.X],
    y: s[i * STATE_STRIDE + StateField.Y],
    speed: s[i * STATE_STRIDE + StateField.Speed],
    state: s[i * STATE_STRIDE + StateField.State],
  };
}

describe("PreviewSession history", () => {
  it("scrubbing back then forward reaches the same hash at every tick, preview orders included", async () => {
    const level = roomsWith(
      unit(64, 64, { order: { kind: "move", to: { x: 460, y: 200 } } }),
      unit(64, 192, {
        order: {
          kind: "patrol",
          points: [
            { x: 200, y: 192 },
            { x: 200, y: 40 },
          ],
          mode: "pingpong",
        },
      }),
      unit(180, 128),
    );
    const session = new PreviewSession(await loadCoreNode(), level);
    const hashes = new Map<number, string>();
    for (let t = 0; t < 400; t++) {
      if (t === 123) expect(session.order([2], { kind: "move", to: { x: 470, y: 40 } })).toEqual([]);
      session.advance(1);
      hashes.set(session.tick, session.hash());
    }
    expect(session.latestTick).toBe(400);
    // Back to ticks that are not snapshot ticks, before and after the preview order, and forward again.
    for (const target of [7, 122, 124, 301, 60, 399, 400]) {
      expect(session.scrubTo(target)).toBe(target);
      expect(session.tick).toBe(target);
      expect(session.hash()).toBe(hashes.get(target));
    }
    // An order at a snapshot tick after scrubbing back there (that snapshot predates it) replays exactly.
    session.scrubTo(60);
    session.order([0, 1], { kind: "move", to: { x: 128, y: 200 } });
    session.advance(140);
    const branched = session.hash();
    session.scrubTo(61);
    session.scrubTo(59);
    expect(session.scrubTo(200)).toBe(200);
    expect(session.hash()).toBe(branched);
    expect(branched).not.toBe(hashes.get(200));
    session.destroy();
  });

  it("an order before the first step is kept when scrubbing back to tick 0", async () => {
    const session = new PreviewSession(await loadCoreNode(), roomsWith(unit(64, 64)));
    session.order([0], { kind: "move", to: { x: 460, y: 200 } });
    session.advance(100);
    const hash = session.hash();
    session.scrubTo(0);
    expect(session.scrubTo(100)).toBe(100);
    expect(session.hash()).toBe(hash);
    expect(stateOf(session, 0).x).toBeGreaterThan(64);
    session.destroy();
  });

  it("clamps scrub targets to the recorded history", async () => {
    const session = new PreviewSession(await loadCoreNode(), roomsWith(unit(64, 64)));
    session.advance(400);
    // Targets beyond the recorded history are clamped to it.
    expect(session.scrubTo(10_000)).toBe(400);
    expect(session.scrubTo(-5)).toBe(session.oldestTick);
    session.destroy();
  });

  it("playing from a scrubbed-back tick replaces the recorded future; reset returns to tick 0", async () => {
    const level = roomsWith(unit(64, 64, { order: { kind: "move", to: { x: 460, y: 200 } } }));
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(300);
    const original = session.hash();
    session.scrubTo(100);
    session.order([0], { kind: "hold" });
    expect(session.latestTick).toBe(100);
    session.advance(200);
    expect(session.tick).toBe(300);
    expect(session.hash()).not.toBe(original); // it held instead of walking on
    expect(stateOf(session, 0).state).toBe(UnitState.Holding);
    session.reset();
    expect(session.tick).toBe(0);
    session.advance(300);
    expect(session.hash()).toBe(original); // the document order again, the preview order forgotten
    session.destroy();
  });

  it("keeps about a minute of history", async () => {
    const session = new PreviewSession(await loadCoreNode(), roomsWith(unit(64, 64)));
    session.advance(60 * 90);
    expect(session.latestTick - session.oldestTick).toBeGreaterThanOrEqual(60 * 59);
    expect(session.latestTick - session.oldestTick).toBeLessThanOrEqual(60 * 60 + SNAPSHOT_INTERVAL);
    session.destroy();
  });
});

describe("PreviewSession group orders", () => {
  it("a move for a whole group goes to the group (formed) and replays when scrubbing", async () => {
    const level = roomsWith(
      unit(48, 96, { unit: { group: "g" } }),
      unit(48, 144, { unit: { group: "g" } }),
      unit(96, 96, { unit: { group: "g" } }),
      unit(200, 200),
    );
    level.groups = [{ id: "g", formation: { shape: "line", spacing: 40 } }];
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(10);
    expect(session.order([0, 1, 2], { kind: "move", to: { x: 440, y: 200 } })).toEqual([]);
    expect(session.inspect(0)!.info.orderKind).toBe("formation");
    // Part of a group is ordered unit by unit.
    expect(session.order([3], { kind: "move", to: { x: 300, y: 40 } })).toEqual([]);
    expect(session.inspect(3)!.info.orderKind).toBe("move");
    session.advance(300);
    const hash = session.hash();
    session.scrubTo(5);
    session.scrubTo(310);
    expect(session.hash()).toBe(hash);
    session.destroy();
  });
});

describe("PreviewSession live edits", () => {
  it("a unit parameter edit applies in place: the tick and the position are kept, the new speed is used", async () => {
    const level = roomsWith(unit(32, 40, { unit: { maxSpeed: 60 }, order: { kind: "move", to: { x: 490, y: 40 } } }));
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(60);
    const before = stateOf(session, 0);
    expect(before.speed).toBeCloseTo(60, 6);
    const edited = structuredClone(level);
    edited.things[1].unit = { maxSpeed: 150 };
    const report = session.applyDocument(edited);
    expect(report).toMatchObject({ updated: 1, added: 0, removed: 0, restarted: false, geometry: false, errors: [] });
    expect(session.tick).toBe(60);
    expect(stateOf(session, 0).x).toBe(before.x);
    session.advance(45);
    expect(stateOf(session, 0).speed).toBeCloseTo(150, 6);
  });

  it("a geometry edit swaps the level under the running units; added, removed and re-ordered units apply", async () => {
    const level = roomsWith(unit(64, 64, { order: { kind: "move", to: { x: 460, y: 200 } } }), unit(64, 200));
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(90);
    const walker = stateOf(session, 0);

    // Widen the east room (geometry), add a unit, give the idle one an order.
    const edited = structuredClone(level);
    edited.vertices[4] = { x: 600, y: 0 };
    edited.vertices[5] = { x: 600, y: 256 };
    edited.things[2].order = { kind: "move", to: { x: 560, y: 220 } };
    edited.things.push(unit(120, 120, { order: { kind: "move", to: { x: 580, y: 40 } } }));
    const report = session.applyDocument(edited);
    expect(report).toMatchObject({ geometry: true, reordered: 1, added: 1, removed: 0, restarted: false, errors: [] });
    expect(session.tick).toBe(90);
    expect(session.unitCount).toBe(3);
    expect(stateOf(session, 0).x).toBe(walker.x); // kept its place

    session.advance(60 * 12);
    for (const [i, goal] of [
      [0, { x: 460, y: 200 }],
      [1, { x: 560, y: 220 }],
      [2, { x: 580, y: 40 }],
    ] as const) {
      const s = stateOf(session, i);
      expect(s.state).toBe(UnitState.ReachedGoal);
      expect(Math.hypot(s.x - goal.x, s.y - goal.y)).toBeLessThanOrEqual(8 + 1e-9); // arrive distance: hardRadius / 2
    }

    // Delete the first unit: the others keep going, numbered as in the document.
    const fewer = structuredClone(edited);
    fewer.things.splice(1, 1);
    const second = stateOf(session, 1);
    expect(session.applyDocument(fewer)).toMatchObject({ removed: 1, added: 0 });
    expect(session.unitCount).toBe(2);
    expect(stateOf(session, 0).x).toBe(second.x);
    expect(session.thingIndex(0)).toBe(1);
  });

  it("a refused unit edit is reported and the unit keeps its previous values", async () => {
    const level = roomsWith(unit(64, 64, { order: { kind: "move", to: { x: 200, y: 64 } } }));
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(10);
    const edited = structuredClone(level);
    edited.things[1].unit = { hardRadius: 30, softRadius: 10 };
    const report = session.applyDocument(edited);
    expect(report.errors.join(" ")).toMatch(/refused the edited unit at \$\.things\[1\]/);
    expect(session.tick).toBe(10);
    session.advance(400);
    expect(stateOf(session, 0).state).toBe(UnitState.ReachedGoal);
  });

  it("inspect and overlays describe the moving unit", async () => {
    const level = roomsWith(
      unit(64, 64, {
        order: {
          kind: "waypoints",
          points: [
            { x: 460, y: 200 },
            { x: 460, y: 40 },
          ],
        },
      }),
    );
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(30);
    const info = session.inspect(0)!;
    expect(info.state).toBe(UnitState.Moving);
    expect(info.info).toMatchObject({ orderKind: "move", orderIndex: 0, orderCount: 2 });
    expect(info.info.cornersLeft).toBeGreaterThanOrEqual(1);
    const overlays = session.overlays();
    const corners = overlays.pathStart[1] - overlays.pathStart[0];
    expect(corners).toBe(info.info.cornersLeft);
    expect(overlays.pathPoints[2 * (corners - 1)]).toBe(460); // ends at the first waypoint
    expect(Number.isFinite(overlays.predictions[14])).toBe(true);
    expect(Number.isNaN(overlays.slots[0])).toBe(true);
    // Shift+right-click: the waypoint goes after what is left of the route.
    session.order([0], { kind: "move", to: { x: 100, y: 40 } }, true);
    expect(session.inspect(0)!.order).toEqual({
      kind: "waypoints",
      points: [
        { x: 460, y: 200 },
        { x: 460, y: 40 },
        { x: 100, y: 40 },
      ],
    });
    expect(session.inspect(0)!.previewOrder).toBe(true);
  });
});

describe("PreviewSession live group edits", () => {
  /** The slots (x y) of units 0..n-1 from the overlays. */
  const slotsOf = (session: PreviewSession, n: number) => {
    const slots = session.overlays().slots;
    return Array.from({ length: n }, (_, i) => ({ x: slots[2 * i], y: slots[2 * i + 1] }));
  };
  const distance = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);

  it("grouping units while playing keeps the tick and every unit; the group's order then moves them formed", async () => {
    const level = roomsWith(unit(48, 64), unit(48, 128), unit(48, 192), unit(200, 40, { order: { kind: "move", to: { x: 460, y: 40 } } }));
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(60);
    const walker = stateOf(session, 3);
    const grouped = groupUnits(level, [1, 2, 3], { shape: "line", spacing: 32 });
    if (!grouped.ok) throw new Error(grouped.message);
    let report = session.applyDocument(grouped.doc);
    expect(report).toMatchObject({ groups: 1, regrouped: 3, added: 0, removed: 0, restarted: false, errors: [] });
    expect(session.tick).toBe(60);
    expect(stateOf(session, 3).x).toBe(walker.x);
    expect(session.inspect(0)!.info.group).not.toBe(0);

    const ordered = setGroupOrder(grouped.doc, 1, { x: 320, y: 64 });
    if (!ordered.ok) throw new Error(ordered.message);
    report = session.applyDocument(ordered.doc);
    expect(report).toMatchObject({ groups: 1, restarted: false, errors: [] });
    expect(session.tick).toBe(60);
    expect(session.inspect(0)!.info.orderKind).toBe("formation");
    session.advance(60 * 20);
    // A line across the way: the slots 32 apart about the goal, each member on its slot.
    const slots = slotsOf(session, 3);
    expect(distance(slots[0], slots[1])).toBeCloseTo(32, 6);
    expect(distance(slots[1], { x: 320, y: 64 })).toBeLessThan(1e-6);
    // Arrived (the crowded-goal rule lets a member stop near its slot: within its hard radius here).
    for (let i = 0; i < 3; i++) {
      expect(stateOf(session, i).state).toBe(UnitState.ReachedGoal);
      expect(distance(stateOf(session, i), slots[i])).toBeLessThanOrEqual(16);
    }

    // Regrouping the same units as a wedge reuses id 1 without an order: reshaped in place, its order cleared (two changes).
    const tick = session.tick;
    const wedge = groupUnits(ordered.doc, [1, 2, 3], { shape: "wedge", spacing: 32 });
    if (!wedge.ok) throw new Error(wedge.message);
    expect(wedge.doc.groups).toEqual([{ id: 1, formation: { shape: "wedge", spacing: 32 } }]);
    expect(session.applyDocument(wedge.doc)).toMatchObject({ groups: 2, regrouped: 0, restarted: false, errors: [] });
    // Undo back to no groups at all: the group goes, its members stay where they are.
    const here = stateOf(session, 0);
    expect(session.applyDocument(level)).toMatchObject({ groups: 1, regrouped: 3, restarted: false, errors: [] });
    expect(session.tick).toBe(tick);
    expect(stateOf(session, 0).x).toBe(here.x);
    expect(session.inspect(0)!.info.group).toBe(0);
    session.destroy();
  });

  it("a formation edit while the group moves takes effect at once; scrubbing after it is exact", async () => {
    const level = roomsWith(
      unit(48, 64, { unit: { group: "g" } }),
      unit(48, 112, { unit: { group: "g" } }),
      unit(48, 160, { unit: { group: "g" } }),
      unit(48, 208, { unit: { group: "g" } }),
    );
    level.groups = [{ id: "g", formation: { shape: "line", spacing: 32 }, order: { kind: "move", to: { x: 180, y: 100 } } }];
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(60);
    const edited = setGroupFormation(level, "g", { shape: "box", spacing: 40 });
    if (!edited.ok) throw new Error(edited.message);
    const report = session.applyDocument(edited.doc);
    expect(report).toMatchObject({ groups: 1, regrouped: 0, updated: 0, restarted: false, errors: [] });
    expect(session.tick).toBe(60);
    // A box of four: a square of side 40, diagonals 40 * sqrt 2.
    const slots = slotsOf(session, 4);
    expect(distance(slots[0], slots[1])).toBeCloseTo(40, 6);
    expect(distance(slots[0], slots[2])).toBeCloseTo(40, 6);
    expect(distance(slots[0], slots[3])).toBeCloseTo(40 * Math.SQRT2, 6);
    session.advance(60 * 20);
    const arrived = slotsOf(session, 4);
    for (let i = 0; i < 4; i++) {
      expect(stateOf(session, i).state).toBe(UnitState.ReachedGoal);
      expect(distance(stateOf(session, i), arrived[i])).toBeLessThanOrEqual(16);
    }
    const hash = session.hash();
    session.scrubTo(70);
    expect(session.scrubTo(60 + 60 * 20)).toBe(60 + 60 * 20);
    expect(session.hash()).toBe(hash);
    session.destroy();
  });

  it("ungrouping a member of a moving formation stops it in place; the empty group is removed", async () => {
    const level = roomsWith(unit(48, 96, { unit: { group: 1 } }), unit(48, 160, { unit: { group: 1 } }));
    level.groups = [{ id: 1, formation: { shape: "line", spacing: 40 }, order: { kind: "move", to: { x: 320, y: 64 } } }];
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(120);
    const one = ungroupUnits(level, [1]);
    if (!one.ok) throw new Error(one.message);
    expect(session.applyDocument(one.doc)).toMatchObject({ regrouped: 1, groups: 1, restarted: false, errors: [] });
    const leaver = stateOf(session, 0);
    const stayer = stateOf(session, 1);
    session.advance(60);
    expect(stateOf(session, 0).speed).toBe(0);
    expect(stateOf(session, 0).state).toBe(UnitState.Idle);
    expect(distance(stateOf(session, 0), leaver)).toBeLessThan(32); // braked where it was
    expect(distance(stateOf(session, 1), stayer)).toBeGreaterThan(32); // the rest of the group goes on
    const both = ungroupUnits(one.doc, [2]);
    if (!both.ok) throw new Error(both.message);
    expect(both.doc.groups ?? []).toEqual([]);
    expect(session.applyDocument(both.doc)).toMatchObject({ regrouped: 1, groups: 1, restarted: false, errors: [] });
    expect(session.tick).toBe(180);
    expect(session.inspect(1)!.info.group).toBe(0);
    session.destroy();
  });

  it("a play order gives the unit the move's character; scrubbing replays it to the same hash", async () => {
    const level = roomsWith(unit(64, 128), unit(160, 128, { order: { kind: "move", to: { x: 200, y: 60 } } }));
    level.moves = [guardMove("guard"), slashMove()];
    const session = new PreviewSession(await loadCoreNode(), level);
    const hashes = new Map<number, string>();
    for (let t = 0; t < 200; t++) {
      if (t === 20) expect(session.order([0], { kind: "play", move: "slash_lr" })).toEqual([]);
      session.advance(1);
      hashes.set(session.tick, session.hash());
    }
    const characters = session.unitCharacters();
    expect(characters.length).toBe(UNIT_CHARACTER_STRIDE);
    expect(characters[UnitCharacterField.Move]).toBe(-1); // the 1.5 s move ended at tick 111
    expect(session.inspect(0)!.order).toEqual({ kind: "play", move: "slash_lr" });
    for (const target of [19, 21, 47, 150, 200]) {
      session.scrubTo(target);
      expect([target, session.hash()]).toEqual([target, hashes.get(target)]);
    }
    expect(session.order([0], { kind: "play", move: "lunge" })).toEqual(['the order at unit 0 plays move "lunge", which the level\'s library does not have']);
    session.destroy();
  });

  // The character its unit carries while it walks turns with it: the physics snapshot keeps
  // where it faces and stands, so scrubbing back over the walk replays the same hash.
  it("a walking unit that plays a move replays to the same hash", async () => {
    const level = roomsWith(unit(160, 128, { order: { kind: "move", to: { x: 200, y: 60 } } }));
    level.moves = [slashMove()];
    const session = new PreviewSession(await loadCoreNode(), level);
    const hashes = new Map<number, string>();
    for (let t = 0; t < 120; t++) {
      if (t === 20) expect(session.order([0], { kind: "play", move: "slash_lr" })).toEqual([]);
      session.advance(1);
      hashes.set(session.tick, session.hash());
    }
    // The movement order goes on while the character plays.
    expect(Math.hypot(stateOf(session, 0).x - 200, stateOf(session, 0).y - 60)).toBeLessThan(24);
    session.scrubTo(21);
    session.scrubTo(47);
    expect(session.hash()).toBe(hashes.get(47));
    session.destroy();
  });

  it("a document play order plays when the level starts, and again when it is given in a live edit", async () => {
    const level = roomsWith(unit(64, 128, { order: { kind: "play", move: "slash_lr" } }), unit(160, 128));
    level.moves = [slashMove()];
    const session = new PreviewSession(await loadCoreNode(), level);
    session.advance(10);
    let characters = session.unitCharacters();
    expect(characters.length).toBe(UNIT_CHARACTER_STRIDE);
    expect(characters[UnitCharacterField.Move]).toBe(0);
    const next = structuredClone(level);
    next.things[next.things.length - 1].order = { kind: "play", move: "slash_lr" };
    expect(session.applyDocument(next)).toMatchObject({ reordered: 1, errors: [] });
    session.advance(1);
    characters = session.unitCharacters();
    expect(characters.length).toBe(2 * UNIT_CHARACTER_STRIDE);
    session.destroy();
  });

  it("move library edits reach the running world: a unit playing the move follows its new keys", async () => {
    const level = roomsWith(unit(64, 128), unit(200, 128));
    level.moves = [guardMove("guard"), slashMove()];
    const core = await loadCoreNode();
    const run = async (edit: ((doc: LevelDocument) => void) | null) => {
      const session = new PreviewSession(core, level);
      session.order([0], { kind: "play", move: "slash_lr" });
      session.advance(30);
      if (edit) {
        const next = structuredClone(level);
        edit(next);
        expect(session.applyDocument(next)).toMatchObject({ moves: 1, restarted: false, errors: [] });
      }
      session.advance(20);
      const tip = session.unitCharacters().slice(UnitCharacterField.Bodies, UnitCharacterField.Shapes);
      const result = { tick: session.tick, hash: session.hash(), tip, session };
      return result;
    };
    const plain = await run(null);
    const keysMoved = await run((doc) => {
      const tip = doc.moves[1].tracks.swordTip;
      tip[2] = { ...tip[2], at: [1.4, -0.6, 1.2] };
    });
    expect(keysMoved.tick).toBe(plain.tick);
    expect(keysMoved.hash).not.toBe(plain.hash);
    expect(Array.from(keysMoved.tip)).not.toEqual(Array.from(plain.tip));
    // Editing another move changes nothing for it.
    const other = await run((doc) => {
      doc.moves[0].duration = 2;
    });
    expect(other.hash).toBe(plain.hash);
    // After the edit the history starts again and replays exactly.
    const s = keysMoved.session;
    const at = s.hash();
    s.scrubTo(s.tick - 10);
    s.scrubTo(s.tick + 10);
    expect(s.hash()).toBe(at);
    for (const r of [plain, keysMoved, other]) r.session.destroy();
  });

  it("renamed, added and deleted moves: play orders name the new library", async () => {
    const level = roomsWith(unit(64, 128), unit(200, 128));
    level.moves = [guardMove("guard"), slashMove()];
    const session = new PreviewSession(await loadCoreNode(), level);
    session.order([1], { kind: "play", move: "slash_lr" });
    session.advance(10);
    // Renamed in place: the unit playing it goes on playing it.
    const renamed = structuredClone(level);
    renamed.moves[1].name = "cut";
    expect(session.applyDocument(renamed)).toMatchObject({ moves: 1, errors: [] });
    expect(session.unitCharacters()[UnitCharacterField.Move]).toBe(1);
    expect(session.order([0], { kind: "play", move: "slash_lr" })).toHaveLength(1);
    expect(session.order([0], { kind: "play", move: "cut" })).toEqual([]);
    // Added: playable at once.
    const added = structuredClone(renamed);
    added.moves.push(slashMove("slash_again"));
    expect(session.applyDocument(added)).toMatchObject({ moves: 1, errors: [] });
    expect(session.order([0], { kind: "play", move: "slash_again" })).toEqual([]);
    // Deleted before the others: the library is cut there and built again; those playing stop.
    const deleted = structuredClone(added);
    deleted.moves.splice(0, 1);
    expect(session.applyDocument(deleted)).toMatchObject({ moves: 5, errors: [] }); // 3 dropped, 2 added again
    session.advance(1);
    const characters = session.unitCharacters();
    for (let at = 0; at < characters.length; at += UNIT_CHARACTER_STRIDE) expect(characters[at + UnitCharacterField.Move]).toBe(-1);
    expect(session.order([0, 1], { kind: "play", move: "slash_again" })).toEqual([]);
    // Two moves swapped: a replace refused (the name is still taken) cuts there.
    const swapped = structuredClone(deleted);
    swapped.moves.reverse();
    expect(session.applyDocument(swapped)).toMatchObject({ moves: 4, errors: [] }); // 2 dropped, 2 added again
    expect(session.order([0], { kind: "play", move: "cut" })).toEqual([]);
    session.advance(30);
    session.destroy();
  });
});
