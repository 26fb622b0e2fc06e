// Drawing for units in the plan view: the orders stored in the document (as
// lines from each unit through its points), a route being drawn, and the live
// preview (units at positions interpolated between the last two ticks, their
// characters' top-down poses, and the debug overlays). Pure drawing from the data
// it is given; it keeps nothing.

import type { LevelDocument, Thing, UnitOrder } from "../../level/types";
import {
  COLLISION_OVERLAY_STRIDE,
  MOVED_SURFACE_STRIDE,
  MovedSurfaceField,
  STATE_STRIDE,
  StateField,
  UnitState,
  type OverlayData,
  type PreviewFrame,
} from "../../engine/frames";
import { UNIT_DEFAULTS } from "../../level/types";
import type { Camera, Point } from "./camera";
import { packColor, PixelMarks } from "./pixelMarks";
import { characterPoses } from "./characterPose";

/** With more units carrying stored orders than this, only the selected units' routes are drawn. */
const MAX_UNSELECTED_ROUTES = 1000;

/** Units drawn smaller than this radius, in view pixels, are squares without a heading tick. */
const SMALL_UNIT_PIXELS = 4;

export interface OverlayToggles {
  paths: boolean;
  predictions: boolean;
  radii: boolean;
  collisions: boolean;
  slots: boolean;
}

export const OVERLAY_LABELS: Record<keyof OverlayToggles, string> = {
  paths: "Paths",
  predictions: "Predicted",
  radii: "Radii",
  collisions: "Collisions",
  slots: "Slots",
};

const COLORS = {
  order: "rgba(124, 240, 168, 0.55)",
  orderSelected: "#7cf0a8",
  draft: "#ffc440",
  unit: "#8fd3ff",
  unitSelected: "#ffc440",
  unitFailed: "#ff6b6b",
  unitArrived: "#7cf0a8",
  start: "rgba(143, 211, 255, 0.35)",
  path: "rgba(94, 200, 255, 0.9)",
  prediction: "rgba(255, 255, 255, 0.55)",
  hard: "rgba(143, 211, 255, 0.9)",
  soft: "rgba(143, 211, 255, 0.35)",
  slot: "#d79bff",
  /** A group's move order: the line from its members' centre and the goal's flag. */
  groupGoal: "#ff5fd2",
  /** Outline of a sector whose floor or ceiling a mover is moving. */
  mover: "rgba(255, 176, 32, 0.9)",
  /** By wwCollisionState: unresolved, resolving, resolved. */
  collision: ["#ff4d4d", "#ffb020", "#7cf0a8"],
};

function orderPoints(order: UnitOrder): Point[] {
  if (order.kind === "move") return [order.to];
  if (order.kind === "waypoints" || order.kind === "patrol") return order.points;
  return [];
}

/** A unit's order as a polyline from where it stands; a loop patrol closes back to its first point. */
function strokeOrder(ctx: CanvasRenderingContext2D, camera: Camera, from: Point, order: UnitOrder): void {
  const points = orderPoints(order);
  if (!points.length) return;
  const start = camera.worldToView(from.x, from.y);
  ctx.moveTo(start.x, start.y);
  for (const p of points) {
    const v = camera.worldToView(p.x, p.y);
    ctx.lineTo(v.x, v.y);
  }
  if (order.kind === "patrol" && order.mode === "loop") {
    const first = camera.worldToView(points[0].x, points[0].y);
    ctx.lineTo(first.x, first.y);
  }
  for (const p of points) {
    const v = camera.worldToView(p.x, p.y);
    ctx.moveTo(v.x + 3, v.y);
    ctx.arc(v.x, v.y, 3, 0, Math.PI * 2);
  }
}

/** Units with a stored order, per things array (an edit makes a new array): counted once, not every frame. */
const orderCounts = new WeakMap<readonly Thing[], number>();

function unitsWithOrders(things: readonly Thing[]): number {
  let n = orderCounts.get(things);
  if (n === undefined) {
    n = 0;
    for (const thing of things) if (thing.type === "unit" && thing.order) n++;
    orderCounts.set(things, n);
  }
  return n;
}

/** Orders stored in the document, and the route being drawn (in view pixels, after setTransform(dpr)). */
export function drawDocumentOrders(
  ctx: CanvasRenderingContext2D,
  camera: Camera,
  doc: LevelDocument,
  selected: ReadonlySet<number>,
  draft: { from: Point[]; points: readonly Point[]; cursor: Point | null; closed: boolean } | null,
): void {
  ctx.lineWidth = 1.5;
  // A crowd's routes would cover the plan (and cost a dashed stroke each per frame): then only the selection's are drawn.
  const crowd = unitsWithOrders(doc.things) > MAX_UNSELECTED_ROUTES;
  for (const pass of [false, true]) {
    if (!pass && crowd) continue;
    ctx.beginPath();
    if (pass && crowd) {
      for (const index of selected) {
        const thing = doc.things[index];
        if (thing?.type === "unit" && thing.order) strokeOrder(ctx, camera, thing, thing.order);
      }
    } else {
      doc.things.forEach((thing: Thing, index) => {
        if (thing.type !== "unit" || !thing.order || selected.has(index) !== pass) return;
        strokeOrder(ctx, camera, thing, thing.order);
      });
    }
    ctx.setLineDash(pass ? [] : [6, 4]);
    ctx.strokeStyle = pass ? COLORS.orderSelected : COLORS.order;
    ctx.stroke();
  }
  ctx.setLineDash([]);
  drawGroupGoals(ctx, camera, doc);
  if (!draft) return;
  const points = draft.cursor ? [...draft.points, draft.cursor] : draft.points;
  if (!points.length) return;
  ctx.beginPath();
  for (const from of draft.from) {
    const a = camera.worldToView(from.x, from.y);
    ctx.moveTo(a.x, a.y);
    for (const p of points) {
      const v = camera.worldToView(p.x, p.y);
      ctx.lineTo(v.x, v.y);
    }
    if (draft.closed && points.length > 1) {
      const first = camera.worldToView(points[0].x, points[0].y);
      ctx.lineTo(first.x, first.y);
    }
  }
  for (const p of draft.points) {
    const v = camera.worldToView(p.x, p.y);
    ctx.moveTo(v.x + 4, v.y);
    ctx.arc(v.x, v.y, 4, 0, Math.PI * 2);
  }
  ctx.strokeStyle = COLORS.draft;
  ctx.lineWidth = 2;
  ctx.stroke();
}

/**
 * Each group's move order: a dashed line from its members' centre (where they
 * stand in the document) to the goal, and the goal as a filled diamond in a ring.
 */
function drawGroupGoals(ctx: CanvasRenderingContext2D, camera: Camera, doc: LevelDocument): void {
  const goals = new Map<unknown, { to: Point; x: number; y: number; n: number }>();
  for (const group of doc.groups ?? []) if (group.order) goals.set(group.id, { to: group.order.to, x: 0, y: 0, n: 0 });
  if (goals.size === 0) return;
  for (const thing of doc.things) {
    const goal = thing.type === "unit" && thing.unit?.group !== undefined ? goals.get(thing.unit.group) : undefined;
    if (!goal) continue;
    goal.x += thing.x;
    goal.y += thing.y;
    goal.n++;
  }
  const lines = new Path2D(),
    flags = new Path2D(),
    rings = new Path2D();
  for (const { to, x, y, n } of goals.values()) {
    const g = camera.worldToView(to.x, to.y);
    if (n > 0) {
      const c = camera.worldToView(x / n, y / n);
      lines.moveTo(c.x, c.y);
      lines.lineTo(g.x, g.y);
    }
    flags.moveTo(g.x, g.y - 6);
    flags.lineTo(g.x + 6, g.y);
    flags.lineTo(g.x, g.y + 6);
    flags.lineTo(g.x - 6, g.y);
    flags.closePath();
    rings.moveTo(g.x + 10, g.y);
    rings.arc(g.x, g.y, 10, 0, Math.PI * 2);
  }
  ctx.strokeStyle = ctx.fillStyle = COLORS.groupGoal;
  ctx.lineWidth = 1.5;
  ctx.setLineDash([3, 4]);
  ctx.stroke(lines);
  ctx.setLineDash([]);
  ctx.stroke(rings);
  ctx.fill(flags);
}

/** Unit i's position between the previous tick and the current one. */
export function interpolated(frame: PreviewFrame, i: number, alpha: number): Point {
  const s = frame.states,
    p = frame.previous;
  const at = i * STATE_STRIDE;
  if (p.length < s.length) return { x: s[at + StateField.X], y: s[at + StateField.Y] };
  return {
    x: p[at + StateField.X] + (s[at + StateField.X] - p[at + StateField.X]) * alpha,
    y: p[at + StateField.Y] + (s[at + StateField.Y] - p[at + StateField.Y]) * alpha,
  };
}

/** Where the units are drawn (world x, y pairs), reused from frame to frame: a crowd would allocate thousands of points a frame. */
let scratchPositions = new Float64Array(0);

/** Every unit's interpolated position, as x, y pairs. */
function interpolatedAll(frame: PreviewFrame, alpha: number): Float64Array {
  const n = frame.things.length;
  if (scratchPositions.length < 2 * n) scratchPositions = new Float64Array(2 * n);
  const out = scratchPositions,
    s = frame.states,
    p = frame.previous;
  const blend = p.length >= s.length;
  for (let i = 0, at = 0; i < n; i++, at += STATE_STRIDE) {
    const x = s[at + StateField.X],
      y = s[at + StateField.Y];
    out[2 * i] = blend ? p[at + StateField.X] + (x - p[at + StateField.X]) * alpha : x;
    out[2 * i + 1] = blend ? p[at + StateField.Y] + (y - p[at + StateField.Y]) * alpha : y;
  }
  return out;
}

const UNIT_ALPHA = 0.85;
/** By state: moving or idle, path failed, reached its goal. */
const UNIT_FILLS = [COLORS.unit, COLORS.unitFailed, COLORS.unitArrived];
const UNIT_PIXELS = UNIT_FILLS.map(packColor);
let pixelMarks: PixelMarks | null = null;

/** Each preview unit's hard radius, for the document's things and the frame's unit list (copied: each frame brings a new one). */
let radii = { things: null as readonly Thing[] | null, units: new Int32Array(0), values: new Float64Array(0) };

/** The hard radius of every unit of `frame`: read from the document when it or the unit list changes, not 10,000 lookups a frame. */
function hardRadii(doc: LevelDocument, frame: PreviewFrame): Float64Array {
  const units = frame.things;
  let same = radii.things === doc.things && radii.units.length === units.length;
  for (let i = 0; same && i < units.length; i++) same = radii.units[i] === units[i];
  if (!same) {
    const values = new Float64Array(units.length);
    for (let i = 0; i < values.length; i++) values[i] = doc.things[units[i]]?.unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius;
    radii = { things: doc.things, units: units.slice(), values };
  }
  return radii.values;
}

/** The live preview over the level: units, then the overlays switched on. */
export function drawPreview(
  ctx: CanvasRenderingContext2D,
  camera: Camera,
  doc: LevelDocument,
  frame: PreviewFrame,
  alpha: number,
  selected: ReadonlySet<number>,
  toggles: OverlayToggles,
): void {
  const marks = (pixelMarks ??= new PixelMarks());
  const n = frame.things.length;
  const overlays = frame.overlays;
  const positions = interpolatedAll(frame, alpha);
  drawMovingSectors(ctx, camera, doc, frame.surfaces);
  if (overlays) drawOverlays(ctx, camera, doc, frame, overlays, positions, toggles);

  // Small units go to the pixel buffer; the rest are one path per fill colour, one for the heading ticks,
  // one for selection rings: a few draw calls for any crowd.
  const dpr = ctx.getTransform().a;
  const { scale, centerX, centerY, width, height } = camera;
  const halfWidth = width / 2,
    halfHeight = height / 2;
  marks.begin(ctx.canvas.width, ctx.canvas.height);
  const hardRadius = hardRadii(doc, frame);
  const fills = new Map<string, Path2D>();
  const ticks = new Path2D();
  const rings = new Path2D();
  const states = frame.states;
  for (let i = 0; i < n; i++) {
    const r = Math.max(3, hardRadius[i] * scale);
    const vx = (positions[2 * i] - centerX) * scale + halfWidth,
      vy = halfHeight - (positions[2 * i + 1] - centerY) * scale;
    const state = states[i * STATE_STRIDE + StateField.State];
    // Off screen, or a unit a script removed (NaN coordinates fail every comparison).
    if (!(vx >= -r && vy >= -r && vx <= width + r && vy <= height + r)) continue;
    const kind = state === UnitState.PathFailed ? 1 : state === UnitState.ReachedGoal ? 2 : 0;
    if (r < SMALL_UNIT_PIXELS) {
      // A crowd seen from afar: squares without heading ticks, which look the same at this size.
      marks.square(vx * dpr, vy * dpr, r * dpr, UNIT_PIXELS[kind]);
    } else {
      const color = UNIT_FILLS[kind];
      let fill = fills.get(color);
      if (!fill) fills.set(color, (fill = new Path2D()));
      const heading = states[i * STATE_STRIDE + StateField.Heading];
      fill.moveTo(vx + r, vy);
      fill.arc(vx, vy, r, 0, Math.PI * 2);
      ticks.moveTo(vx, vy);
      ticks.lineTo(vx + Math.cos(heading) * r * 1.6, vy - Math.sin(heading) * r * 1.6);
    }
    if (selected.has(i)) {
      rings.moveTo(vx + r + 4, vy);
      rings.arc(vx, vy, r + 4, 0, Math.PI * 2);
    }
  }
  marks.flush(ctx, UNIT_ALPHA);
  ctx.globalAlpha = UNIT_ALPHA;
  for (const [color, path] of fills) {
    ctx.fillStyle = color;
    ctx.fill(path);
  }
  ctx.globalAlpha = 1;
  ctx.strokeStyle = "#0b0d12";
  ctx.lineWidth = 1.5;
  ctx.stroke(ticks);
  ctx.strokeStyle = COLORS.unitSelected;
  ctx.stroke(rings);
  drawCharacters(ctx, camera, frame.characters);
}

/** The sword's colour in the plan view (the 3D view's blade). */
export const PLAN_SWORD = "#dfe6ee";
const PLAN_BODY = "#c9b79c";

/**
 * Each unit character seen from above, over its unit's disc: the body as a line from
 * pelvis to chest and the head as a dot, the sword as a line from hilt to tip, so a
 * swing shows in the plan. Skipped when a unit is drawn too small to see it.
 */
function drawCharacters(ctx: CanvasRenderingContext2D, camera: Camera, records: Float64Array): void {
  if (records.length === 0 || UNIT_DEFAULTS.hardRadius * camera.scale < SMALL_UNIT_PIXELS) return;
  const body = new Path2D();
  const heads = new Path2D();
  const swords = new Path2D();
  const headRadius = Math.max(1.5, 3 * camera.scale);
  for (const pose of characterPoses(records)) {
    const pelvis = camera.worldToView(pose.pelvis[0], pose.pelvis[1]);
    const chest = camera.worldToView(pose.chest[0], pose.chest[1]);
    const head = camera.worldToView(pose.head[0], pose.head[1]);
    const hilt = camera.worldToView(pose.hilt[0], pose.hilt[1]);
    const tip = camera.worldToView(pose.tip[0], pose.tip[1]);
    body.moveTo(pelvis.x, pelvis.y);
    body.lineTo(chest.x, chest.y);
    heads.moveTo(head.x + headRadius, head.y);
    heads.arc(head.x, head.y, headRadius, 0, Math.PI * 2);
    swords.moveTo(hilt.x, hilt.y);
    swords.lineTo(tip.x, tip.y);
  }
  ctx.lineCap = "round";
  ctx.strokeStyle = PLAN_BODY;
  ctx.lineWidth = Math.max(2, 6 * camera.scale);
  ctx.stroke(body);
  ctx.fillStyle = PLAN_BODY;
  ctx.fill(heads);
  ctx.strokeStyle = PLAN_SWORD;
  ctx.lineWidth = Math.max(1.5, 1.5 * camera.scale);
  ctx.stroke(swords);
  ctx.lineCap = "butt";
}

function drawOverlays(
  ctx: CanvasRenderingContext2D,
  camera: Camera,
  doc: LevelDocument,
  frame: PreviewFrame,
  overlays: OverlayData,
  positions: Float64Array,
  toggles: OverlayToggles,
): void {
  const n = frame.things.length;
  const px = (x: number, y: number) => camera.worldToView(x, y);
  if (toggles.radii) {
    const soft = new Path2D(),
      hard = new Path2D();
    for (let i = 0; i < n; i++) {
      const u = { ...UNIT_DEFAULTS, ...doc.things[frame.things[i]]?.unit };
      const v = px(positions[2 * i], positions[2 * i + 1]);
      soft.moveTo(v.x + u.softRadius * camera.scale, v.y);
      soft.arc(v.x, v.y, u.softRadius * camera.scale, 0, Math.PI * 2);
      hard.moveTo(v.x + u.hardRadius * camera.scale, v.y);
      hard.arc(v.x, v.y, u.hardRadius * camera.scale, 0, Math.PI * 2);
    }
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = COLORS.soft;
    ctx.stroke(soft);
    ctx.setLineDash([]);
    ctx.strokeStyle = COLORS.hard;
    ctx.stroke(hard);
  }
  if (toggles.paths) {
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const from = overlays.pathStart[i],
        to = overlays.pathStart[i + 1];
      if (from === to) continue;
      const start = px(positions[2 * i], positions[2 * i + 1]);
      ctx.moveTo(start.x, start.y);
      for (let k = from; k < to; k++) {
        const v = px(overlays.pathPoints[2 * k], overlays.pathPoints[2 * k + 1]);
        ctx.lineTo(v.x, v.y);
      }
    }
    ctx.strokeStyle = COLORS.path;
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }
  if (toggles.predictions) {
    ctx.beginPath();
    for (let k = 0; k < overlays.predictions.length / 2; k++) {
      const x = overlays.predictions[2 * k],
        y = overlays.predictions[2 * k + 1];
      if (Number.isNaN(x)) continue;
      const v = px(x, y);
      ctx.moveTo(v.x + 2, v.y);
      ctx.arc(v.x, v.y, 2, 0, Math.PI * 2);
    }
    ctx.fillStyle = COLORS.prediction;
    ctx.fill();
  }
  if (toggles.slots) {
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const x = overlays.slots[2 * i],
        y = overlays.slots[2 * i + 1];
      if (Number.isNaN(x)) continue;
      const v = px(x, y),
        u = px(positions[2 * i], positions[2 * i + 1]);
      ctx.rect(v.x - 4, v.y - 4, 8, 8);
      ctx.moveTo(u.x, u.y);
      ctx.lineTo(v.x, v.y);
    }
    ctx.strokeStyle = COLORS.slot;
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }
  if (toggles.collisions) {
    // One path per (state, in contact now or predicted).
    const c = overlays.collisions;
    const lines = new Map<number, Path2D>();
    for (let r = 0; r < c.length / COLLISION_OVERLAY_STRIDE; r++) {
      const a = c[r * COLLISION_OVERLAY_STRIDE],
        b = c[r * COLLISION_OVERLAY_STRIDE + 1];
      const state = Math.min(2, Math.max(0, c[r * COLLISION_OVERLAY_STRIDE + 2])),
        immediate = c[r * COLLISION_OVERLAY_STRIDE + 4] ? 1 : 0;
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      const key = state * 2 + immediate;
      let path = lines.get(key);
      if (!path) lines.set(key, (path = new Path2D()));
      const va = px(positions[2 * a], positions[2 * a + 1]),
        vb = px(positions[2 * b], positions[2 * b + 1]);
      path.moveTo(va.x, va.y);
      path.lineTo(vb.x, vb.y);
    }
    for (const [key, path] of lines) {
      const immediate = key % 2 === 1;
      ctx.strokeStyle = COLORS.collision[key >> 1];
      ctx.lineWidth = immediate ? 3 : 1.5;
      ctx.setLineDash(immediate ? [] : [5, 4]);
      ctx.stroke(path);
    }
    ctx.setLineDash([]);
  }
}

/** The preview's RTS selection box. */
export function drawSelectionBox(ctx: CanvasRenderingContext2D, camera: Camera, from: Point, to: Point): void {
  const a = camera.worldToView(from.x, from.y),
    b = camera.worldToView(to.x, to.y);
  ctx.fillStyle = "rgba(255, 196, 64, 0.12)";
  ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
  ctx.strokeStyle = COLORS.unitSelected;
  ctx.lineWidth = 1;
  ctx.strokeRect(Math.min(a.x, b.x) + 0.5, Math.min(a.y, b.y) + 0.5, Math.abs(b.x - a.x), Math.abs(b.y - a.y));
}

/** "Preview" in the view's corner, so simulated units are not taken for the level's things. */
/** A dashed outline round every sector whose floor or ceiling is moving (a frame's `surfaces`). */
export function drawMovingSectors(ctx: CanvasRenderingContext2D, camera: Camera, doc: LevelDocument, surfaces: Float64Array): void {
  const path = new Path2D();
  let any = false;
  for (let at = 0; at + MOVED_SURFACE_STRIDE <= surfaces.length; at += MOVED_SURFACE_STRIDE) {
    const sector = doc.sectors[surfaces[at + MovedSurfaceField.Sector]];
    if (!sector || surfaces[at + MovedSurfaceField.Moving] !== 1) continue;
    any = true;
    for (const polygon of sector.polygons) {
      for (const loop of [polygon.outer, ...polygon.holes]) {
        loop.forEach((v, i) => {
          const p = camera.worldToView(doc.vertices[v].x, doc.vertices[v].y);
          if (i === 0) path.moveTo(p.x, p.y);
          else path.lineTo(p.x, p.y);
        });
        path.closePath();
      }
    }
  }
  if (!any) return;
  ctx.save();
  ctx.setLineDash([6, 4]);
  ctx.lineWidth = 2;
  ctx.strokeStyle = COLORS.mover;
  ctx.stroke(path);
  ctx.restore();
}

export function drawPreviewBadge(ctx: CanvasRenderingContext2D, frame: PreviewFrame): void {
  const text = `Preview · ${frame.playing ? "playing" : "paused"} · tick ${frame.tick} · ${frame.speed}×`;
  ctx.font = "12px system-ui, sans-serif";
  const width = ctx.measureText(text).width + 16;
  ctx.fillStyle = "rgba(11, 13, 18, 0.8)";
  ctx.fillRect(10, 10, width, 22);
  ctx.fillStyle = frame.playing ? COLORS.unitArrived : COLORS.unitSelected;
  ctx.fillText(text, 18, 25);
}
