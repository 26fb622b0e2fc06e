// Many small squares drawn as pixels. A crowd seen from afar is thousands of
// marks a few pixels wide: as a canvas path, building and filling 10,000 of
// them costs more than a frame's whole budget, while writing their pixels into
// a buffer and copying the covered box onto the canvas in one call costs a
// fraction of it. The marks land on whole device pixels (no antialiasing),
// which at this size looks the same.

/** A colour as the buffer stores it: RGBA bytes in memory order, opaque. */
export function packColor(hex: string): number {
  const value = parseInt(hex.slice(1, 7), 16);
  const r = (value >> 16) & 0xff,
    g = (value >> 8) & 0xff,
    b = value & 0xff;
  // Little-endian (every browser's platform): the first byte in memory is the lowest.
  return ((0xff << 24) | (b << 16) | (g << 8) | r) >>> 0;
}

export class PixelMarks {
  private image: ImageData | null = null;
  private pixels = new Uint32Array(0);
  private width = 0;
  private height = 0;
  private readonly scratch = document.createElement("canvas");
  private readonly scratchCtx: CanvasRenderingContext2D;
  /** The box the squares written since the last flush cover, in device pixels (x1, y1 exclusive). */
  private x0 = 0;
  private y0 = 0;
  private x1 = 0;
  private y1 = 0;

  constructor() {
    const ctx = this.scratch.getContext("2d", { willReadFrequently: true });
    if (!ctx) throw new Error("this browser cannot draw a 2D canvas");
    this.scratchCtx = ctx;
  }

  /** Starts a set of squares for a canvas of this size (device pixels). */
  begin(width: number, height: number): void {
    if (!this.image || this.image.width !== width || this.image.height !== height) {
      this.image = new ImageData(width, height);
      this.pixels = new Uint32Array(this.image.data.buffer);
      this.width = width;
      this.height = height;
      this.scratch.width = width;
      this.scratch.height = height;
    }
    this.x0 = width;
    this.y0 = height;
    this.x1 = this.y1 = 0;
  }

  /** A square of side 2·half centred on (x, y), device pixels, clipped to the canvas. */
  square(x: number, y: number, half: number, color: number): void {
    const { width, height, pixels } = this;
    // Rounded to whole pixels; (v + 0.5) | 0 is Math.round for the canvas' non-negative range, and faster.
    const left = Math.max(0, (x - half + 0.5) | 0),
      right = Math.min(width, (x + half + 0.5) | 0);
    const top = Math.max(0, (y - half + 0.5) | 0),
      bottom = Math.min(height, (y + half + 0.5) | 0);
    if (left >= right || top >= bottom) return;
    // A plain loop: TypedArray.fill costs more to call than a few pixels cost to write.
    for (let row = top * width; row < bottom * width; row += width) {
      for (let at = row + left; at < row + right; at++) pixels[at] = color;
    }
    if (left < this.x0) this.x0 = left;
    if (right > this.x1) this.x1 = right;
    if (top < this.y0) this.y0 = top;
    if (bottom > this.y1) this.y1 = bottom;
  }

  /** Draws the squares onto `ctx` (whatever its transform) at `alpha`, and clears the buffer for the next set. */
  flush(ctx: CanvasRenderingContext2D, alpha: number): void {
    const image = this.image;
    const { x0, y0, x1, y1 } = this;
    if (!image || x1 <= x0 || y1 <= y0) return;
    const w = x1 - x0,
      h = y1 - y0;
    this.scratchCtx.putImageData(image, 0, 0, x0, y0, w, h);
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = alpha;
    ctx.drawImage(this.scratch, x0, y0, w, h, x0, y0, w, h);
    ctx.restore();
    for (let row = y0 * this.width; row < y1 * this.width; row += this.width) this.pixels.fill(0, row + x0, row + x1);
  }
}
