// The plan view's camera: maps world coordinates (map units, y up) to view
// coordinates (CSS pixels from the canvas' top-left corner, y down) and back.
// Pure state and arithmetic, no DOM, so it can be reasoned about and tested alone.

import type { Box } from "../../level/geometry";

export interface Point {
  x: number;
  y: number;
}

/** Zoom limits, in CSS pixels per map unit. */
const MIN_SCALE = 1 / 256;
const MAX_SCALE = 64;

export class Camera {
  /** World point at the centre of the view. */
  centerX = 0;
  centerY = 0;
  /** CSS pixels per map unit. */
  scale = 1;
  /** View size in CSS pixels. */
  width = 1;
  height = 1;

  resize(width: number, height: number): void {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
  }

  worldToView(x: number, y: number): Point {
    return {
      x: (x - this.centerX) * this.scale + this.width / 2,
      y: this.height / 2 - (y - this.centerY) * this.scale,
    };
  }

  viewToWorld(x: number, y: number): Point {
    return {
      x: (x - this.width / 2) / this.scale + this.centerX,
      y: (this.height / 2 - y) / this.scale + this.centerY,
    };
  }

  /** Moves the view by a drag of (dx, dy) CSS pixels: the world follows the pointer. */
  panBy(dx: number, dy: number): void {
    this.centerX -= dx / this.scale;
    this.centerY += dy / this.scale;
  }

  /** Multiplies the scale by `factor`, keeping the world point under view point (vx, vy) in place. */
  zoomAt(vx: number, vy: number, factor: number): void {
    const anchor = this.viewToWorld(vx, vy);
    this.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, this.scale * factor));
    // Solve worldToView(anchor) == (vx, vy) for the centre.
    this.centerX = anchor.x - (vx - this.width / 2) / this.scale;
    this.centerY = anchor.y - (this.height / 2 - vy) / this.scale;
  }

  /** Centres `box` in the view with a margin of `margin` CSS pixels on every side. */
  fit(box: Box, margin = 32): void {
    const w = Math.max(1, box.maxX - box.minX);
    const h = Math.max(1, box.maxY - box.minY);
    const sx = Math.max(1, this.width - 2 * margin) / w;
    const sy = Math.max(1, this.height - 2 * margin) / h;
    this.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, Math.min(sx, sy)));
    this.centerX = (box.minX + box.maxX) / 2;
    this.centerY = (box.minY + box.maxY) / 2;
  }

  /** The canvas transform for drawing world-space paths: [a, b, c, d, e, f] for setTransform, times `dpr`. */
  worldTransform(dpr: number): [number, number, number, number, number, number] {
    const s = this.scale * dpr;
    return [s, 0, 0, -s, (this.width / 2 - this.centerX * this.scale) * dpr, (this.height / 2 + this.centerY * this.scale) * dpr];
  }
}
