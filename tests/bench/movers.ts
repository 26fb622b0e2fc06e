// Sector movers benchmark (npm run bench -- movers): what 64 moving floors and ceilings add
// to a tick of 1,000 units, in build/core.wasm through CoreWorld.
//
// The level is a 9 x 8 grid of 192-unit rooms joined by portals (createGridLevel); 1,000
// default units (radius 16, height 56) cross it between random rooms, re-ordered when they
// arrive. The movers run: 56 rooms' ceilings go up and down between their height and 72
// above the floor (always passable: the pass bits change nothing, so no re-plans), and 8
// rooms' ceilings set off to shut to the floor (Doom doors, REVERSE mode: with units in
// those rooms they turn back on them, REVERSED events, before closing a portal). Each
// mover is sent back the other way on the tick its REACHED event comes, as a script would.
// The repaths column is the world's counter over the timed ticks (cooperation re-plans
// included): equal with and without movers means the movers asked for none.
//
// Measured: milliseconds per tick with the movers against the same world and seed without
// them (the anchor), in the same run, each the best of two timed rounds of 600 ticks after
// 120 untimed ones; also the re-plans the movers caused. This machine is shared: figures
// vary from run to run, the ratio less so.
import { performance } from "node:perf_hooks";
import { loadCoreNode } from "../../web/src/core/node";
import { CoreWorld, MoverEventKind, MoverMode, Surface } from "../../web/src/core/world";
import { createGridLevel, packLevel } from "../../web/src/level";

const COLUMNS = 9;
const ROWS = 8;
const ROOM = 192;
const UNITS = 1000;
const MOVERS = 64;
const DOORS = 8; // of the movers, the ones that shut
const WARM = 120;
const TIMED = 600;

const core = await loadCoreNode();
const doc = createGridLevel(COLUMNS, ROWS, 2);
const level = core.loadLevel(packLevel(doc));

/** A small deterministic random source (the runs with and without movers draw the same numbers). */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = Math.imul(s ^ (s >>> 15), 1 | s);
    t ^= t + Math.imul(t ^ (t >>> 7), 61 | t);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const pointIn = (room: number, next: () => number) => ({
  x: (room % COLUMNS) * ROOM + 24 + next() * (ROOM - 48),
  y: Math.floor(room / COLUMNS) * ROOM + 24 + next() * (ROOM - 48),
});

interface Run {
  msPerTick: number;
  repaths: number;
  reversals: number;
}

function run(withMovers: boolean): Run {
  const world = CoreWorld.create(core, level, { pathBudget: 4096 })!;
  const next = random(12345);
  const rooms = COLUMNS * ROWS;
  const units: number[] = [];
  for (let i = 0; i < UNITS; i++) {
    const at = pointIn(i % rooms, next);
    const unit = world.createUnit({ x: at.x, y: at.y });
    const goal = pointIn(Math.floor(next() * rooms), next);
    world.moveTo(unit, goal.x, goal.y);
    units.push(unit);
  }
  // Where each mover goes next: [sector, open height, closed height].
  const movers: [number, number, number][] = [];
  for (let k = 0; k < MOVERS; k++) {
    const sector = (k * 5) % rooms; // spread over the grid
    const s = doc.sectors[sector];
    movers.push([sector, s.ceiling, k < DOORS ? s.floor : s.floor + 72]);
  }
  const start = (k: number, closing: boolean) => {
    const [sector, open, shut] = movers[k];
    world.moveSurface(sector, Surface.Ceiling, closing ? shut : open, 64, MoverMode.Reverse);
  };
  if (withMovers) for (let k = 0; k < MOVERS; k++) start(k, true);
  const bySector = new Map(movers.map(([sector], k) => [sector, k]));
  let reversals = 0;
  const states = new Float64Array(UNITS * 8);
  const tick = (t: number) => {
    world.step(1);
    if (withMovers) {
      for (const e of world.moverEvents(256)) {
        if (e.kind === MoverEventKind.Reversed) reversals++;
        if (e.kind !== MoverEventKind.Reached) continue;
        const k = bySector.get(e.sector)!;
        start(k, e.height === movers[k][1]); // back the other way
      }
    }
    if (t % 60 === 0) {
      // Units that arrived get a new goal (both runs alike: state 4 is ReachedGoal).
      world.states(states, UNITS);
      for (let i = 0; i < UNITS; i++) {
        if (states[i * 8 + 4] !== 4) continue;
        const goal = pointIn(Math.floor(next() * rooms), next);
        world.moveTo(units[i], goal.x, goal.y);
      }
    }
  };
  let t = 0;
  for (; t < WARM; t++) tick(t);
  const repathsBefore = world.counters().repaths;
  let best = Infinity;
  for (let round = 0; round < 2; round++) {
    let ms = 0;
    for (let i = 0; i < TIMED / 2; i++, t++) {
      const t0 = performance.now();
      tick(t);
      ms += performance.now() - t0;
    }
    best = Math.min(best, ms / (TIMED / 2));
  }
  const repaths = world.counters().repaths - repathsBefore;
  world.destroy();
  return { msPerTick: best, repaths, reversals };
}

// Alternate the two so a slow spell of the machine does not fall on one only.
const without = [run(false), run(false)];
const withMovers = [run(true), run(true)];
without.push(run(false));
withMovers.push(run(true));
const bestOf = (runs: Run[]) => runs.reduce((a, b) => (b.msPerTick < a.msPerTick ? b : a));
const a = bestOf(without),
  b = bestOf(withMovers);

const row = (name: string, r: Run, ratio: string) =>
  `| ${name.padEnd(36)} | ${r.msPerTick.toFixed(3).padStart(8)} | ${ratio.padStart(6)} | ${String(r.repaths).padStart(7)} | ${String(r.reversals).padStart(9)} |`;
console.log(`1,000 units on a ${COLUMNS}x${ROWS} grid of rooms, wasm, best of 3 runs x 2 rounds of ${TIMED / 2} ticks (shared machine: noisy)`);
console.log("| tick                                 | ms/tick  | ratio  | repaths | reversals |");
console.log("|--------------------------------------|----------|--------|---------|-----------|");
console.log(row("without movers (anchor)", a, "1.00"));
console.log(row(`with ${MOVERS} movers (${DOORS} doors that shut)`, b, (b.msPerTick / a.msPerTick).toFixed(2)));
level.destroy();
