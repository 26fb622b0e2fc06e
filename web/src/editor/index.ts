// The headless editor core: document store, commands, history, selection,
// snapping, hit testing, geometry operations and tools. No DOM, no three.js.

export { Editor, pastTense } from "./editor";
export { describeSelection, sectorLabel } from "./names";
export { EditorStore, newProblems, summarize, type ChangeSummary, type Command, type Listener, type RunResult } from "./store";
export { History, applyPatch, diffDocuments, type DocPatch, type HistoryEntry, type HistoryJSON } from "./history";
export { commands, copySelection } from "./commands";
export * from "./selection";
export * from "./snap";
export * from "./hit";
export { type OpResult, type OpRefusal, type OpSuccess } from "./result";
export { DEFAULT_SECTOR, type Point } from "./doc";
export { drawSector, drawRectangle, drawCircle, rectanglePoints, circlePoints, type SectorProperties } from "./ops/draw";
export { splitEdge, splitSectorByLine } from "./ops/split";
export { checkFindValue, findValues, FIND_FIELDS, replaceValues, type FindField, type FindResult } from "./ops/findReplace";
export { moveVertices, moveEdges, moveSectors, moveThings } from "./ops/move";
export { mergeVertices, moveAndMerge, coincidentVertices } from "./ops/merge";
export { deleteSectors, deleteVertices, deleteThings, mergeSectors, joinSectors } from "./ops/delete";
export { flipSelection, rotateSelection, scaleSelection, selectionVertices, mapOrder } from "./ops/transform";
export {
  setSectorProperties,
  setEdgeProperties,
  setEdgeFlag,
  setEdgeSideField,
  setThingFlag,
  setThingProperties,
  setLevelName,
  addThing,
  type SectorPatch,
  type EdgePatch,
  type ThingPatch,
} from "./ops/properties";
export {
  addScript,
  addSectorHandler,
  deleteScript,
  freshScriptName,
  freshSectorName,
  renameScript,
  scriptNameProblem,
  setScriptSource,
  type SectorHandlerEvent,
} from "./ops/scripts";
export { CLIPBOARD_FORMAT, paste, readClipboard, cutSelection, duplicateSelection, type ClipboardData } from "./ops/clipboard";
export {
  autoAlign,
  changeSides,
  copySide,
  moveOffsets,
  pasteOnSectors,
  pasteOnSides,
  sideAt,
  sideFacing,
  sidesOfEdges,
  type SideRef,
  type TextureClipboard,
  type WallPart,
} from "./ops/textures";
export {
  buildStairs,
  chooseDoorTextures,
  DEFAULT_DOOR_TEXTURES,
  DOOR_SPECIAL,
  makeDoor,
  MIN_STEP_DEPTH,
  type DoorTextures,
  type MadeDoor,
  type StairOptions,
} from "./ops/builders";
export { DrawTool, type DrawShape } from "./tools/draw";
export { SelectTool } from "./tools/select";
export { UnitOrderTool, ROUTE_LABELS, type RouteDraft, type RouteKind, type UnitOrderContext } from "./tools/unitOrders";
export type { Tool, ToolContext, ToolKeyEvent, ToolOverlay, ToolPointerEvent } from "./tools/tool";
export { freshMoveName, moveNameProblem, KEY_TIME_EPSILON, type KeyRef, type KeyPatch } from "./ops/moves";
