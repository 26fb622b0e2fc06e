// Sectors that a script handler wakes on (on enter sector "gate", on leave tag
// 2), marked in the plan view with a dashed outline in the scripts' colour, so
// a level's scripted places show at a glance.

import type { LevelDocument } from "../../level/types";
import type { Camera } from "./camera";

export const HANDLER_COLOR = "#c792ea";

/** Outlines each of `sectors` (indices into `doc`); the context is in view pixels. */
export function drawHandlerMarks(ctx: CanvasRenderingContext2D, camera: Camera, doc: LevelDocument, sectors: readonly number[]): void {
  if (sectors.length === 0) return;
  ctx.save();
  ctx.strokeStyle = HANDLER_COLOR;
  ctx.lineWidth = 2;
  ctx.setLineDash([6, 4]);
  ctx.beginPath();
  for (const index of sectors) {
    const sector = doc.sectors[index];
    if (!sector) continue;
    for (const polygon of sector.polygons) {
      const loop = polygon.outer;
      loop.forEach((v, i) => {
        const vertex = doc.vertices[v];
        if (!vertex) return;
        const p = camera.worldToView(vertex.x, vertex.y);
        if (i === 0) ctx.moveTo(p.x, p.y);
        else ctx.lineTo(p.x, p.y);
      });
      ctx.closePath();
    }
  }
  ctx.stroke();
  ctx.restore();
}
