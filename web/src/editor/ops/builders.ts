// Doom Builder's builders: "make door" on selected sectors and the stair
// builder on a sector and one of its edges. Each is one operation, so one
// command and one undo step.
//
// Make door writes what Doom needs (ceiling on the floor, door textures, DR
// special 1 on the door's two-sided edges with their front facing out) and, so
// the door also opens in Wrightwood's walk mode, the same handler the importer
// writes for an imported DR door (doom/specialScripts.ts) into the level's
// door script: Wrightwood runs doors through scripts, and the importer
// translates specials once, on import, so a builder translates its own.
//
// The stair builder cuts the sector into strips parallel to the edge with the
// editor's own split (splitSectorByLine), one line per step, and steps their
// floors.

import { EdgeFlag, edgeKey, sectorLabel, type Edge, type LevelDocument, type Polygon, type Sector, type Side } from "../../level";
import { KINDS, SPECIALS_SCRIPT, specialHandler, specialsPrelude } from "../../doom/specialScripts";
import { loopEdgesByPair, place, splitEdgeAt, vertexAt, workingCopy, type Point } from "../doc";
import { attempt, Refusal, success, type OpResult } from "../result";
import type { EdgePair } from "../selection";
import { freshScriptName } from "./scripts";
import { splitSectorByLine } from "./split";

/** Doom's DR door (open, wait, close; use it from the front): the special make door writes. */
export const DOOR_SPECIAL = 1;

export interface DoorTextures {
  /** The upper texture of the sides facing out of the door (the door's face). */
  door: string;
  /** The middle texture of the door's one-sided walls (its jambs). */
  track: string;
}

/** Doom's names (Freedoom has them all): used when the level's WAD is not at hand. */
export const DEFAULT_DOOR_TEXTURES: DoorTextures = { door: "BIGDOOR2", track: "DOORTRAK" };

/** Door faces in the order make door prefers them (Doom's and Freedoom's names). */
const DOOR_FACES = ["BIGDOOR2", "BIGDOOR1", "BIGDOOR3", "BIGDOOR4", "DOOR1", "DOOR3", "BIGDOOR5", "BIGDOOR6", "BIGDOOR7"];

/**
 * The door textures to use: the preferred names the resource WAD has
 * (`available`, its wall texture names; null when the WAD is not loaded),
 * else any BIGDOOR or DOORn texture it has; without the WAD, a preferred door
 * face the map already uses; else Doom's defaults.
 */
export function chooseDoorTextures(doc: LevelDocument, available: readonly string[] | null): DoorTextures {
  const names = available ?? usedWallTextures(doc);
  const upper = new Map(names.map((n) => [n.toUpperCase(), n]));
  const door =
    DOOR_FACES.map((n) => upper.get(n)).find((n) => n !== undefined) ??
    (available ? available.find((n) => /^(BIGDOOR\d|DOOR\d)$/i.test(n)) : undefined) ??
    DEFAULT_DOOR_TEXTURES.door;
  const track = upper.get("DOORTRAK") ?? (available ? available.find((n) => /TRAK/i.test(n)) : undefined) ?? DEFAULT_DOOR_TEXTURES.track;
  return { door, track };
}

function usedWallTextures(doc: LevelDocument): string[] {
  const names = new Set<string>();
  for (const edge of doc.edges) for (const side of [edge.front, edge.back]) for (const m of [side?.upper, side?.middle, side?.lower]) if (m) names.add(m);
  return [...names];
}

/** The side with only `fields` changed (undefined values removed); undefined when nothing is left. */
function withSide(side: Side | undefined, fields: Partial<Side>): Side | undefined {
  const next: Record<string, unknown> = { ...side, ...fields };
  for (const key of Object.keys(next)) if (next[key] === undefined) delete next[key];
  return Object.keys(next).length ? (next as Side) : undefined;
}

/** The record with its direction reversed: a→b becomes b→a and the sides swap, so each side stays on its sector. */
function flipped(edge: Edge): Edge {
  const { front, back, ...rest } = edge;
  const next: Edge = { ...rest, a: edge.b, b: edge.a };
  if (back) next.front = back;
  if (front) next.back = front;
  return next;
}

function setFlags(flags: number, on: number, off: number): number {
  return (flags | on) & ~off;
}

export interface MadeDoor {
  sector: number;
  /** The edge records given the door special, their front facing out. */
  doorEdges: number[];
  /** The door's one-sided walls (jambs). */
  trackEdges: number[];
  /** Where the door's ceiling opens to: the lowest neighbouring ceiling - 4, as Doom's. */
  top: number;
}

/**
 * Makes each sector a closed Doom door: its ceiling lowered to its floor; each
 * edge it shares with another sector gets special 1 (DR: use it to open, it
 * waits and closes) with its front side facing out of the door (the record is
 * flipped where needed, as Doom Builder does) and the door texture as that
 * side's upper (pegging cleared, so the texture moves with the door); each of
 * its one-sided walls gets the track texture as middle, lower unpegged, so the
 * jambs stand still while the door moves. The door's handlers go into the
 * script that defines `door_raise` (the importer's "doom-specials"), or a new
 * "doom-specials" with the importer's prelude, so walk mode opens it as it
 * opens an imported door. Refused for a sector with no edge shared with
 * another sector, one whose neighbours' ceilings leave no room to open, and
 * two selected sectors that share an edge.
 */
export function makeDoor(doc: LevelDocument, sectors: readonly number[], textures: DoorTextures = DEFAULT_DOOR_TEXTURES): OpResult & { doors?: MadeDoor[] } {
  let made: MadeDoor[] = [];
  const result = attempt(() => {
    const list = [...new Set(sectors)];
    if (list.length === 0) throw new Refusal("Select the sectors to make doors of (S, then click them).");
    for (const s of list) if (!doc.sectors[s]) throw new Refusal(`There is no sector ${s}.`);
    const work = workingCopy(doc);
    const pairs = loopEdgesByPair(doc);
    const recordOf = new Map<number, number>();
    work.edges.forEach((e, i) => recordOf.set(edgeKey(e.a, e.b), i));
    const chosen = new Set(list);
    made = list.map((s) => {
      const door: MadeDoor = { sector: s, doorEdges: [], trackEdges: [], top: 0 };
      const neighbourCeilings: number[] = [];
      for (const [key, refs] of pairs) {
        const mine = refs.filter((r) => r.sector === s);
        if (mine.length !== 1) continue; // not this sector's, or a line with the sector on both sides
        const { from, to } = mine[0];
        const other = refs.find((r) => r.sector !== s && r.from === to && r.to === from);
        if (other && chosen.has(other.sector)) {
          throw new Refusal(
            `${sectorLabel(doc.sectors, s)} and ${sectorLabel(doc.sectors, other.sector, false)} are both selected and share an edge; a door opens from a room, so make them doors one at a time.`,
          );
        }
        let at = recordOf.get(key);
        if (at === undefined) {
          at = work.edges.length;
          recordOf.set(key, at);
          work.edges.push({ a: from, b: to, flags: 0, special: 0, tag: 0 });
        }
        let record = work.edges[at];
        if (other) {
          // The door's loop runs a→b: the door is the back sector, the room it opens from the front.
          if (record.a !== from) record = flipped(record);
          neighbourCeilings.push(doc.sectors[other.sector].ceiling);
          record = {
            ...record,
            special: DOOR_SPECIAL,
            flags: setFlags(record.flags, EdgeFlag.TwoSided, EdgeFlag.UpperUnpegged | EdgeFlag.LowerUnpegged),
            front: withSide(record.front, { upper: textures.door, offsetX: undefined, offsetY: undefined }),
          };
          door.doorEdges.push(at);
        } else {
          // A one-sided wall's side is its front, facing the door: the door's loop runs b→a.
          if (record.a === from) record = flipped(record);
          record = {
            ...record,
            flags: setFlags(record.flags, EdgeFlag.LowerUnpegged, EdgeFlag.UpperUnpegged),
            front: withSide(record.front, { upper: undefined, middle: textures.track, lower: undefined }),
          };
          door.trackEdges.push(at);
        }
        work.edges[at] = record;
      }
      const sector = doc.sectors[s];
      if (door.doorEdges.length === 0) {
        throw new Refusal(
          `${sectorLabel(doc.sectors, s)} cannot be a door: none of its edges is shared with another sector, so there is no side to open it from. Draw the door between two rooms (its two-sided edges get the special).`,
        );
      }
      door.top = Math.min(...neighbourCeilings) - 4;
      if (door.top <= sector.floor) {
        throw new Refusal(
          `${sectorLabel(doc.sectors, s)} cannot be a door: it would open to the lowest neighbouring ceiling minus 4 (${door.top}), which is not above its floor (${sector.floor}). Raise the ceilings of the rooms around it first.`,
        );
      }
      work.sectors[s] = { ...sector, ceiling: sector.floor };
      door.doorEdges.sort((p, q) => p - q);
      door.trackEdges.sort((p, q) => p - q);
      return door;
    });
    work.scripts = withDoorHandlers(work, made);
    return success(work, { sectors: list });
  });
  return result.ok ? { ...result, doors: made } : result;
}

/** The scripts with a handler for each door edge that has none yet, written as the importer writes a DR door's. */
function withDoorHandlers(doc: LevelDocument, doors: readonly MadeDoor[]): LevelDocument["scripts"] {
  const kind = KINDS.get(DOOR_SPECIAL)!;
  const host = doc.scripts.findIndex((s) => /\bfn door_raise\(/.test(s.source));
  const existing = host >= 0 ? doc.scripts[host].source : "";
  const handlers = doors.flatMap((door) =>
    door.doorEdges
      .filter((edge) => !new RegExp(`^on use edge ${edge} \\{`, "m").test(existing))
      .map((edge) =>
        specialHandler(edge, `edge ${edge}, made a door of sector ${door.sector}`, DOOR_SPECIAL, kind, [{ sector: door.sector, height: door.top }]),
      ),
  );
  if (handlers.length === 0) return doc.scripts;
  if (host >= 0) {
    const source = existing.endsWith("\n") ? existing : `${existing}\n`;
    return doc.scripts.map((s, i) => (i === host ? { ...s, source: `${source}\n${handlers.join("\n")}` } : s));
  }
  const prelude = specialsPrelude('The Doom doors made in this level with Make door (docs/editor.md, "Builders"), written as');
  return [...doc.scripts, { name: freshScriptName(doc, SPECIALS_SCRIPT), source: prelude + handlers.join("\n") }];
}

// ---- the stair builder ----

export interface StairOptions {
  /** How many steps (strips) to cut the sector into: 2 or more. */
  steps: number;
  /** Map units between one step's floor and the next (Doom's stair specials use 8 or 16). */
  stepHeight: number;
  /** "up": each strip one step above the last, away from the edge; "down": below it. */
  direction: "up" | "down";
}

/** The thinnest step the builder cuts, in map units (whole-unit crossings need room). */
export const MIN_STEP_DEPTH = 4;

/**
 * Cuts a sector into `steps` strips parallel to one of its edges (the foot of
 * the stairs), each strip's floor one step above (or below) the previous one:
 * the strip along the edge is one step from the sector's floor, the last
 * `steps` steps. The cuts are the editor's split lines (splitSectorByLine),
 * running from wall to wall; where a cut meets a slanted wall off the whole
 * map units it is rounded to the nearest unit there, as a drawn line is.
 * The strips are sectors with its properties (the largest keeps its index,
 * as a split's larger piece does), selected. Refused when the edge is not
 * on the sector's outline, the sector has several pieces, the steps would be
 * thinner than MIN_STEP_DEPTH, a step would rise above the ceiling, or a strip
 * would fall into several pieces (the outline folds back across the stairs'
 * direction, or a pillar stands in it).
 */
export function buildStairs(doc: LevelDocument, sectorIndex: number, edge: EdgePair, options: StairOptions): OpResult {
  return attempt(() => {
    const { steps, stepHeight, direction } = options;
    const sector = doc.sectors[sectorIndex];
    if (!sector) throw new Refusal(`There is no sector ${sectorIndex}.`);
    const label = sectorLabel(doc.sectors, sectorIndex);
    if (!Number.isInteger(steps) || steps < 2) throw new Refusal(`A stair needs a whole number of steps, 2 or more (not ${steps}).`);
    if (!Number.isInteger(stepHeight) || stepHeight <= 0) throw new Refusal(`The step height must be a whole number of map units above 0 (not ${stepHeight}).`);
    if (sector.polygons.length !== 1) throw new Refusal(`${label} has ${sector.polygons.length} separate pieces; build stairs in a sector of one piece.`);
    const outer = sector.polygons[0].outer;
    const k = outer.findIndex((v, i) => edgeKey(v, outer[(i + 1) % outer.length]) === edgeKey(edge[0], edge[1]));
    if (k < 0) throw new Refusal(`The edge ${edge[0]}–${edge[1]} is not on the outline of ${label}; pick one of its outer walls as the foot of the stairs.`);
    const o = doc.vertices[outer[k]],
      e = doc.vertices[outer[(k + 1) % outer.length]];
    const length = Math.hypot(e.x - o.x, e.y - o.y);
    // The loop runs with the interior on its left: the stairs climb along the left normal of the edge.
    const dir = { x: (e.x - o.x) / length, y: (e.y - o.y) / length };
    const normal = { x: -dir.y, y: dir.x };
    const distance = (p: Point) => (p.x - o.x) * normal.x + (p.y - o.y) * normal.y;
    const depth = Math.max(...outer.map((v) => distance(doc.vertices[v])));
    if (depth / steps < MIN_STEP_DEPTH) {
      throw new Refusal(
        `${label} is ${Math.round(depth)} units deep from that edge: ${steps} steps would be ${(depth / steps).toFixed(1)} units each, under the ${MIN_STEP_DEPTH} the builder cuts; use fewer steps.`,
      );
    }
    const rise = direction === "up" ? stepHeight : -stepHeight;
    const top = sector.floor + rise * steps;
    if (top > sector.ceiling) {
      throw new Refusal(
        `The top step of ${label} would be at ${top}, above its ceiling at ${sector.ceiling}; use fewer or lower steps, or raise the ceiling first.`,
      );
    }
    // Axis-aligned edges cut on whole units exactly; a slanted one at the nearest whole unit.
    const axis = dir.x === 0 || dir.y === 0;
    const offsets = Array.from({ length: steps - 1 }, (_, i) => ((i + 1) * depth) / steps).map((t) => (axis ? Math.round(t) : t));
    let work: LevelDocument = doc;
    const pieces = new Set([sectorIndex]);
    for (const t of offsets) {
      for (const stretch of cutStretches(work, pieces, o, dir, normal, t)) {
        const result = splitSectorByLine(bendWalls(work, stretch.bends), [stretch.from, stretch.to]);
        if (!result.ok) throw new Refusal(`The step line at ${Math.round(t)} units from the edge could not be cut: ${result.message}`);
        work = result.doc;
        for (const s of result.select?.sectors ?? []) pieces.add(s);
      }
    }
    // Each piece's strip: from the middle of its extent across the stairs.
    const width = depth / steps;
    const byStrip: number[][] = Array.from({ length: steps }, () => []);
    for (const s of pieces) {
      const ds = work.sectors[s].polygons[0].outer.map((v) => distance(work.vertices[v]));
      const middle = (Math.min(...ds) + Math.max(...ds)) / 2;
      byStrip[Math.min(steps - 1, Math.max(0, Math.floor(middle / width)))].push(s);
    }
    const broken = byStrip.findIndex((list) => list.length !== 1);
    if (broken >= 0) {
      throw new Refusal(
        `${label} cannot be cut into ${steps} steps from that edge: step ${broken + 1} would be ${byStrip[broken].length === 0 ? "missing" : `${byStrip[broken].length} separate pieces`} (the outline folds back across the stairs, or a pillar stands in the way). Pick another edge, or split the sector first.`,
      );
    }
    const next = workingCopy(work);
    next.sectors = work.sectors.map((s, i): Sector => {
      const strip = byStrip.findIndex((list) => list[0] === i);
      return strip < 0 ? s : { ...s, floor: sector.floor + rise * (strip + 1) };
    });
    return success(next, { sectors: byStrip.map((list) => list[0]) });
  });
}

/** A stretch of a step line from wall to wall, with whole-unit ends; `bends` are ends off their wall, to be bent through. */
interface Stretch {
  from: Point;
  to: Point;
  bends: { at: Point; wall: [Point, Point] }[];
}

/**
 * Where the line at distance `t` from the stairs' edge crosses the floor of the
 * pieces cut so far, as stretches from wall to wall. A crossing off whole units
 * is rounded to the nearest, and that wall must be bent through it (split
 * there: moved by under a unit, as a drawn line's crossings are) so the
 * stretch ends on the sector's boundary. Walls are named by their ends'
 * positions: splitting renumbers vertices.
 */
function cutStretches(doc: LevelDocument, pieces: ReadonlySet<number>, o: Point, dir: Point, normal: Point, t: number): Stretch[] {
  const hits: { along: number; at: Point; wall: [Point, Point] }[] = [];
  for (const s of pieces) {
    const polygon: Polygon = doc.sectors[s].polygons[0];
    for (const loop of [polygon.outer, ...polygon.holes]) {
      for (let i = 0; i < loop.length; i++) {
        const p = doc.vertices[loop[i]],
          q = doc.vertices[loop[(i + 1) % loop.length]];
        const dp = (p.x - o.x) * normal.x + (p.y - o.y) * normal.y - t,
          dq = (q.x - o.x) * normal.x + (q.y - o.y) * normal.y - t;
        if (dp < 0 === dq < 0) continue; // half-open: a vertex on the line counts once, on the far side
        const f = dp / (dp - dq);
        const at = { x: p.x + (q.x - p.x) * f, y: p.y + (q.y - p.y) * f };
        hits.push({ along: (at.x - o.x) * dir.x + (at.y - o.y) * dir.y, at, wall: [p, q] });
      }
    }
  }
  hits.sort((a, b) => a.along - b.along);
  const stretches: Stretch[] = [];
  for (let i = 0; i + 1 < hits.length; i += 2) {
    const ends = [hits[i], hits[i + 1]].map((h) => ({ ...h, p: { x: Math.round(h.at.x), y: Math.round(h.at.y) } }));
    const [from, to] = ends.map((h) => h.p);
    if (from.x === to.x && from.y === to.y) continue;
    const bends = ends.filter((h) => Math.abs(h.p.x - h.at.x) > 1e-9 || Math.abs(h.p.y - h.at.y) > 1e-9).map((h) => ({ at: h.p, wall: h.wall }));
    stretches.push({ from, to, bends });
  }
  return stretches;
}

/** `doc` with each bend's wall split at its point (a new vertex there, unless one is there already). */
function bendWalls(doc: LevelDocument, bends: Stretch["bends"]): LevelDocument {
  if (bends.length === 0) return doc;
  const work = workingCopy(doc);
  for (const { at, wall } of bends) {
    if (vertexAt(work, at.x, at.y) >= 0) continue;
    const a = vertexAt(work, wall[0].x, wall[0].y),
      b = vertexAt(work, wall[1].x, wall[1].y);
    if (a < 0 || b < 0) throw new Refusal(`A step line meets a wall at ${place(at)} that the cuts before it moved; pick another edge.`);
    work.vertices.push({ x: at.x, y: at.y });
    splitEdgeAt(work, a, b, work.vertices.length - 1);
  }
  return work;
}
