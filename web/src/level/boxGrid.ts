// A uniform grid over axis-aligned boxes (loop edges' bounding boxes, polygon
// boxes), stored flat (counting sort into cellStart / cellItems, no maps).
// The editor's EdgeIndex queries it for the edges near a dragged vertex. One
// layout (the cell size and extent) can serve several grids, so boxes of
// different kinds share cells. (The validator does not use it: a grid's pair
// walk is quadratic when many boxes share cells; see validate-planarity.ts.)

import type { Box } from "./geometry";

/** Where the cells are: origin, cell size and how many columns and rows. */
export class GridLayout {
  /** Cells per map unit along x and y. */
  private readonly scaleX: number;
  private readonly scaleY: number;

  constructor(
    readonly minX: number,
    readonly minY: number,
    readonly width: number,
    readonly height: number,
    readonly columns: number,
    readonly rows: number,
  ) {
    this.scaleX = columns / width;
    this.scaleY = rows / height;
  }

  /**
   * A layout over the extent of `count` segments (a→b), with cells
   * `cellScale` times the larger of their mean length (|dx| + |dy|) and the
   * side of the extent's area per segment, at most `maxCellsPerAxis` a side.
   */
  static forSegments(
    ax: ArrayLike<number>,
    ay: ArrayLike<number>,
    bx: ArrayLike<number>,
    by: ArrayLike<number>,
    count: number,
    cellScale: number,
    maxCellsPerAxis: number,
  ): GridLayout {
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity,
      length = 0;
    for (let i = 0; i < count; i++) {
      const x0 = ax[i],
        y0 = ay[i],
        x1 = bx[i],
        y1 = by[i];
      if (x0 < minX) minX = x0;
      if (x0 > maxX) maxX = x0;
      if (y0 < minY) minY = y0;
      if (y0 > maxY) maxY = y0;
      if (x1 < minX) minX = x1;
      if (x1 > maxX) maxX = x1;
      if (y1 < minY) minY = y1;
      if (y1 > maxY) maxY = y1;
      length += Math.abs(x1 - x0) + Math.abs(y1 - y0);
    }
    if (count === 0) {
      minX = minY = 0;
      maxX = maxY = 1;
    }
    const width = maxX - minX + 1,
      height = maxY - minY + 1;
    const n = Math.max(1, count);
    const cell = Math.max(1, cellScale * Math.max(length / n, Math.sqrt((width * height) / n)));
    return new GridLayout(minX, minY, width, height, Math.min(maxCellsPerAxis, Math.ceil(width / cell)), Math.min(maxCellsPerAxis, Math.ceil(height / cell)));
  }

  /** The column of x, clamped to the grid. */
  column(x: number): number {
    const c = Math.floor((x - this.minX) * this.scaleX);
    return c < 0 ? 0 : c >= this.columns ? this.columns - 1 : c;
  }

  /** The row of y, clamped to the grid. */
  row(y: number): number {
    const r = Math.floor((y - this.minY) * this.scaleY);
    return r < 0 ? 0 : r >= this.rows ? this.rows - 1 : r;
  }

  /** About how many map units a cell spans (the larger side). */
  get cellSize(): number {
    return Math.max(this.width / this.columns, this.height / this.rows);
  }
}

/** Boxes bucketed by the cells they cover. Box i covers cells x0[i]..x1[i] × y0[i]..y1[i]. */
export class BoxGrid {
  /** How many boxes. */
  readonly count: number;
  /** The boxes themselves (box i: minX[i]..maxX[i] × minY[i]..maxY[i]). */
  readonly minX: Float64Array;
  readonly minY: Float64Array;
  readonly maxX: Float64Array;
  readonly maxY: Float64Array;
  readonly x0: Int32Array;
  readonly y0: Int32Array;
  readonly x1: Int32Array;
  readonly y1: Int32Array;
  /** The boxes in cell c: cellItems[cellStart[c] .. cellStart[c + 1]). */
  readonly cellStart: Int32Array;
  readonly cellItems: Int32Array;
  /** Query stamps, so a box in several cells is visited once per query. */
  private readonly seen: Uint32Array;
  private stamp = 0;

  /** Buckets boxes by their cell ranges (x1 < x0 for a box in no cell). */
  private constructor(
    readonly layout: GridLayout,
    boxes: [Float64Array, Float64Array, Float64Array, Float64Array],
    x0: Int32Array,
    y0: Int32Array,
    x1: Int32Array,
    y1: Int32Array,
  ) {
    const { columns, rows } = layout;
    const count = (this.count = x0.length);
    [this.minX, this.minY, this.maxX, this.maxY] = boxes;
    this.x0 = x0;
    this.y0 = y0;
    this.x1 = x1;
    this.y1 = y1;
    const cells = columns * rows;
    const cellStart = (this.cellStart = new Int32Array(cells + 1));
    for (let i = 0; i < count; i++) {
      for (let y = y0[i]; y <= y1[i]; y++) for (let x = x0[i]; x <= x1[i]; x++) cellStart[y * columns + x + 1]++;
    }
    for (let c = 0; c < cells; c++) cellStart[c + 1] += cellStart[c];
    const fill = cellStart.slice(0, cells);
    const cellItems = (this.cellItems = new Int32Array(cellStart[cells]));
    for (let i = 0; i < count; i++) {
      for (let y = y0[i]; y <= y1[i]; y++) for (let x = x0[i]; x <= x1[i]; x++) cellItems[fill[y * columns + x]++] = i;
    }
    this.seen = new Uint32Array(count);
  }

  /** A grid over `count` boxes; box i spans minX[i]..maxX[i] × minY[i]..maxY[i] (none when minX > maxX). */
  static ofBoxes(
    layout: GridLayout,
    minX: ArrayLike<number>,
    minY: ArrayLike<number>,
    maxX: ArrayLike<number>,
    maxY: ArrayLike<number>,
    count: number,
  ): BoxGrid {
    const x0 = new Int32Array(count),
      y0 = new Int32Array(count),
      x1 = new Int32Array(count),
      y1 = new Int32Array(count);
    for (let i = 0; i < count; i++) {
      if (minX[i] > maxX[i]) {
        x1[i] = -1;
        continue;
      }
      x0[i] = layout.column(minX[i]);
      x1[i] = layout.column(maxX[i]);
      y0[i] = layout.row(minY[i]);
      y1[i] = layout.row(maxY[i]);
    }
    const copy = (values: ArrayLike<number>) => Float64Array.from({ length: count }, (_, i) => values[i]);
    return new BoxGrid(layout, [copy(minX), copy(minY), copy(maxX), copy(maxY)], x0, y0, x1, y1);
  }

  /** A grid over the bounding boxes of `count` segments a→b. */
  static ofSegments(layout: GridLayout, ax: ArrayLike<number>, ay: ArrayLike<number>, bx: ArrayLike<number>, by: ArrayLike<number>, count: number): BoxGrid {
    const x0 = new Int32Array(count),
      y0 = new Int32Array(count),
      x1 = new Int32Array(count),
      y1 = new Int32Array(count);
    const minX = new Float64Array(count),
      minY = new Float64Array(count),
      maxX = new Float64Array(count),
      maxY = new Float64Array(count);
    // As layout.column / layout.row, inlined: this loop runs once per edge of the level.
    const ox = layout.minX,
      oy = layout.minY,
      sx = layout.columns / layout.width,
      sy = layout.rows / layout.height;
    const lastColumn = layout.columns - 1,
      lastRow = layout.rows - 1;
    for (let i = 0; i < count; i++) {
      const xa = ax[i],
        xb = bx[i],
        ya = ay[i],
        yb = by[i];
      const left = (minX[i] = xa < xb ? xa : xb),
        right = (maxX[i] = xa < xb ? xb : xa);
      const bottom = (minY[i] = ya < yb ? ya : yb),
        top = (maxY[i] = ya < yb ? yb : ya);
      const c0 = Math.floor((left - ox) * sx),
        c1 = Math.floor((right - ox) * sx);
      const r0 = Math.floor((bottom - oy) * sy),
        r1 = Math.floor((top - oy) * sy);
      x0[i] = c0 < 0 ? 0 : c0 > lastColumn ? lastColumn : c0;
      x1[i] = c1 < 0 ? 0 : c1 > lastColumn ? lastColumn : c1;
      y0[i] = r0 < 0 ? 0 : r0 > lastRow ? lastRow : r0;
      y1[i] = r1 < 0 ? 0 : r1 > lastRow ? lastRow : r1;
    }
    return new BoxGrid(layout, [minX, minY, maxX, maxY], x0, y0, x1, y1);
  }

  /** Calls `visit` once for each box that meets `box` (closed: touching counts). */
  query(box: Box, visit: (item: number) => void): void {
    if (++this.stamp === 0xffffffff) {
      this.seen.fill(0);
      this.stamp = 1;
    }
    const stamp = this.stamp,
      seen = this.seen,
      layout = this.layout,
      columns = layout.columns;
    const { minX, minY, maxX, maxY } = this;
    const xa = layout.column(box.minX),
      xb = layout.column(box.maxX),
      ya = layout.row(box.minY),
      yb = layout.row(box.maxY);
    for (let y = ya; y <= yb; y++) {
      for (let x = xa; x <= xb; x++) {
        const c = y * columns + x;
        for (let m = this.cellStart[c], end = this.cellStart[c + 1]; m < end; m++) {
          const i = this.cellItems[m];
          if (seen[i] === stamp) continue;
          seen[i] = stamp;
          if (maxX[i] < box.minX || minX[i] > box.maxX || maxY[i] < box.minY || minY[i] > box.maxY) continue;
          visit(i);
        }
      }
    }
  }
}
