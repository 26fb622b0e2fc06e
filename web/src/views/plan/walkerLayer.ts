// The walker in the plan view: where the walk-mode player stands and which
// way it faces, drawn over the level while walking (the plan follows it).

import type { Camera } from "./camera";

export const WALKER_COLOR = "#ffd84d";

/** Draws the walker at world (x, y) facing `yaw` (radians, counter-clockwise from +x); the context is in view pixels. */
export function drawWalker(ctx: CanvasRenderingContext2D, camera: Camera, walker: { x: number; y: number; yaw: number }): void {
  const p = camera.worldToView(walker.x, walker.y);
  const radius = 7;
  // The view's y grows downwards: a facing of +y (north) points up the screen.
  const dx = Math.cos(walker.yaw),
    dy = -Math.sin(walker.yaw);
  ctx.beginPath();
  ctx.arc(p.x, p.y, radius, 0, Math.PI * 2);
  ctx.fillStyle = WALKER_COLOR;
  ctx.fill();
  ctx.beginPath();
  ctx.moveTo(p.x + dx * radius * 2.6, p.y + dy * radius * 2.6);
  ctx.lineTo(p.x - dy * radius * 0.9, p.y + dx * radius * 0.9);
  ctx.lineTo(p.x + dy * radius * 0.9, p.y - dx * radius * 0.9);
  ctx.closePath();
  ctx.fill();
  ctx.strokeStyle = "#101217";
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(p.x, p.y, radius, 0, Math.PI * 2);
  ctx.stroke();
}
