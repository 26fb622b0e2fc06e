// Commands: each operation wrapped with a history label, ready for
// `store.run(...)`. The ops themselves are pure functions of the document.

import type { LevelDocument, Side, Thing } from "../level";
import type { Point } from "./doc";
import { copySelection, cutSelection, duplicateSelection, paste } from "./ops/clipboard";
import { deleteSectors, deleteThings, deleteVertices, joinSectors, mergeSectors } from "./ops/delete";
import { drawCircle, drawRectangle, drawSector, type SectorProperties } from "./ops/draw";
import { moveEdges, moveSectors, moveThings, moveVertices } from "./ops/move";
import {
  addThing,
  setEdgeFlag,
  setEdgeSideField,
  setEdgeProperties,
  setLevelName,
  setSectorProperties,
  setThingFlag,
  setThingProperties,
  type EdgePatch,
  type SectorPatch,
  type ThingPatch,
} from "./ops/properties";
import { splitEdge, splitSectorByLine } from "./ops/split";
import { autoAlign, moveOffsets, pasteOnSectors, pasteOnSides, type SideRef, type TextureClipboard, type WallPart } from "./ops/textures";
import { mergeVertices, moveAndMerge } from "./ops/merge";
import { buildStairs, makeDoor, type DoorTextures, type StairOptions } from "./ops/builders";
import { flipSelection, rotateSelection, scaleSelection } from "./ops/transform";
import { replaceValues, type FindField } from "./ops/findReplace";
import { addScript, addSectorHandler, deleteScript, renameScript, setScriptSource, type SectorHandlerEvent } from "./ops/scripts";
import { addKey, addMove, deleteKeys, deleteMove, renameMove, setKey, setMoveAfter, setMoveDuration, shiftKeys, type KeyPatch, type KeyRef } from "./ops/moves";
import type { Move, MoveTrackName } from "../level/types";
import type { OpResult } from "./result";
import type { EdgePair, Selection } from "./selection";
import type { Command } from "./store";

const command = (label: string, apply: (doc: LevelDocument) => OpResult): Command => ({ label, apply });
const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? "" : "s"}`;

export const commands = {
  drawSector: (points: readonly Point[], properties?: Partial<SectorProperties>) => command("Draw sector", (d) => drawSector(d, points, properties)),
  drawRectangle: (corner: Point, opposite: Point, properties?: Partial<SectorProperties>) =>
    command("Draw rectangle", (d) => drawRectangle(d, corner, opposite, properties)),
  drawCircle: (center: Point, radius: number, segments?: number, properties?: Partial<SectorProperties>) =>
    command("Draw circle", (d) => drawCircle(d, center, radius, segments, properties)),
  splitSectorByLine: (points: readonly Point[]) => command("Split sector", (d) => splitSectorByLine(d, points)),
  splitEdge: (a: number, b: number, point: Point) => command("Split edge", (d) => splitEdge(d, a, b, point)),
  moveVertices: (vertices: readonly number[], dx: number, dy: number) =>
    command(`Move ${plural(vertices.length, "vertex")}`, (d) => moveVertices(d, vertices, dx, dy)),
  /** A move that merges every moved vertex landing on another vertex into it (a drag dropped on a vertex). */
  moveAndMerge: (vertices: readonly number[], dx: number, dy: number) =>
    command(`Move ${plural(vertices.length, "vertex")}`, (d) => moveAndMerge(d, vertices, dx, dy)),
  mergeVertices: (merges: ReadonlyMap<number, number>) => command("Merge vertices", (d) => mergeVertices(d, merges)),
  moveEdges: (edges: readonly EdgePair[], dx: number, dy: number) => command(`Move ${plural(edges.length, "edge")}`, (d) => moveEdges(d, edges, dx, dy)),
  moveSectors: (sectors: readonly number[], dx: number, dy: number) =>
    command(`Move ${plural(sectors.length, "sector")}`, (d) => moveSectors(d, sectors, dx, dy)),
  moveThings: (things: readonly number[], dx: number, dy: number) => command(`Move ${plural(things.length, "thing")}`, (d) => moveThings(d, things, dx, dy)),
  deleteSectors: (sectors: readonly number[]) => command(`Delete ${plural(sectors.length, "sector")}`, (d) => deleteSectors(d, sectors)),
  deleteVertices: (vertices: readonly number[]) => command(`Delete ${plural(vertices.length, "vertex")}`, (d) => deleteVertices(d, vertices)),
  deleteThings: (things: readonly number[]) => command(`Delete ${plural(things.length, "thing")}`, (d) => deleteThings(d, things)),
  mergeSectors: (sectors: readonly number[]) => command("Merge sectors", (d) => mergeSectors(d, sectors)),
  joinSectors: (sectors: readonly number[]) => command("Join sectors", (d) => joinSectors(d, sectors)),
  flip: (selection: Selection, direction: "horizontal" | "vertical") => command(`Flip ${direction}ly`, (d) => flipSelection(d, selection, direction)),
  rotate: (selection: Selection, degrees: number) => command(`Rotate ${degrees}°`, (d) => rotateSelection(d, selection, degrees)),
  scale: (selection: Selection, sx: number, sy = sx) =>
    command(sx === sy ? `Scale ×${sx}` : `Scale ×${sx} × ${sy}`, (d) => scaleSelection(d, selection, sx, sy)),
  setSectorProperties: (sectors: readonly number[], patch: SectorPatch) =>
    command(`Edit ${plural(sectors.length, "sector")}`, (d) => setSectorProperties(d, sectors, patch)),
  setEdgeProperties: (edges: readonly EdgePair[], patch: EdgePatch) =>
    command(`Edit ${plural(edges.length, "edge")}`, (d) => setEdgeProperties(d, edges, patch)),
  setEdgeFlag: (edges: readonly EdgePair[], flag: number, on: boolean) => command(`${on ? "Set" : "Clear"} edge flag`, (d) => setEdgeFlag(d, edges, flag, on)),
  setEdgeSide: (edges: readonly EdgePair[], side: "front" | "back", field: keyof Side, value: string | number | undefined) =>
    command(`Edit ${side} ${field} of ${plural(edges.length, "edge")}`, (d) => setEdgeSideField(d, edges, side, field, value)),
  pasteTexturesOnSides: (sides: readonly SideRef[], clip: TextureClipboard) =>
    command(`Paste texture properties on ${plural(sides.length, "side")}`, (d) => pasteOnSides(d, sides, clip)),
  pasteFlatsOnSectors: (sectors: readonly number[], clip: TextureClipboard, surface?: "floor" | "ceiling") =>
    command(`Paste ${surface ?? "flats"} on ${plural(sectors.length, "sector")}`, (d) => pasteOnSectors(d, sectors, clip, surface)),
  /** A nudge (arrow keys in 3D); a drag previews moveOffsets in a transaction instead. */
  moveOffsets: (side: SideRef, dx: number, dy: number) => command("Move texture offsets", (d) => moveOffsets(d, side, dx, dy)),
  autoAlign: (from: number, to: number, texture: string, width: number, height?: number, part?: WallPart) =>
    command(`Auto-align ${texture}`, (d) => autoAlign(d, from, to, texture, width, height, part)),
  setThingProperties: (things: readonly number[], patch: ThingPatch) =>
    command(`Edit ${plural(things.length, "thing")}`, (d) => setThingProperties(d, things, patch)),
  setThingFlag: (things: readonly number[], flag: number, on: boolean) =>
    command(`${on ? "Set" : "Clear"} thing flag`, (d) => setThingFlag(d, things, flag, on)),
  addThing: (thing: Thing) => command("Add thing", (d) => addThing(d, thing)),
  setLevelName: (name: string) => command("Rename level", (d) => setLevelName(d, name)),
  paste: (text: string, at: Point) => command("Paste", (d) => paste(d, text, at)),
  replaceValues: (field: FindField, find: string, replace: string) =>
    command(`Replace ${field} "${find}" with "${replace}"`, (d) => replaceValues(d, field, find, replace)),
  addScript: (name: string, source?: string) => command(`Add script ${name}`, (d) => addScript(d, name, source)),
  renameScript: (index: number, name: string) => command(`Rename script to ${name}`, (d) => renameScript(d, index, name)),
  deleteScript: (index: number, name: string) => command(`Delete script ${name}`, (d) => deleteScript(d, index)),
  /** A script's text: the script panel commits typing as one of these after a pause. */
  setScriptSource: (index: number, name: string, source: string) => command(`Edit script ${name}`, (d) => setScriptSource(d, index, source)),
  addMove: (name: string, move?: Move) => command(`Add move ${name}`, (d) => addMove(d, name, move)),
  deleteMove: (index: number, name: string) => command(`Delete move ${name}`, (d) => deleteMove(d, index)),
  renameMove: (index: number, name: string) => command(`Rename move to ${name}`, (d) => renameMove(d, index, name)),
  setMoveDuration: (index: number, duration: number) => command(`Set move duration to ${duration} s`, (d) => setMoveDuration(d, index, duration)),
  setMoveAfter: (index: number, after: string | undefined) =>
    command(after === undefined ? "Start move from its first pose" : `Start move after ${after}`, (d) => setMoveAfter(d, index, after)),
  addKey: (move: number, track: MoveTrackName, key: KeyPatch & { t: number }) => command(`Add ${track} key`, (d) => addKey(d, move, track, key)),
  setKey: (ref: KeyRef, patch: KeyPatch) => command(`Edit ${ref.track} key`, (d) => setKey(d, ref, patch)),
  shiftKeys: (refs: readonly KeyRef[], dt: number, ripple = false) =>
    command(`Move ${plural(refs.length, "key")}${ripple ? " and later keys" : ""}`, (d) => shiftKeys(d, refs, dt, ripple)),
  deleteKeys: (refs: readonly KeyRef[]) => command(`Delete ${plural(refs.length, "key")}`, (d) => deleteKeys(d, refs)),
  addSectorHandler: (sector: number, event: SectorHandlerEvent, script: string) =>
    command(`Add handler on ${event} sector ${sector}`, (d) => addSectorHandler(d, sector, event, script)),
  makeDoor: (sectors: readonly number[], textures?: DoorTextures) =>
    command(`Make ${sectors.length === 1 ? "a door" : `${sectors.length} doors`}`, (d) => makeDoor(d, sectors, textures)),
  buildStairs: (sector: number, edge: EdgePair, options: StairOptions) =>
    command(`Build ${options.steps} stairs`, (d) => buildStairs(d, sector, edge, options)),
  duplicate: (selection: Selection, dx: number, dy: number) => command("Duplicate", (d) => duplicateSelection(d, selection, dx, dy)),
  /** Cut: the text goes to the caller's clipboard when the command runs. */
  cut: (selection: Selection, onText: (text: string) => void) =>
    command("Cut", (d) => {
      const { text, result } = cutSelection(d, selection);
      if (result.ok) onText(text);
      return result;
    }),
};

export { copySelection };
