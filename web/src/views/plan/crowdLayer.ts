// The preview's crowd seen from afar, drawn by WebGL on a canvas of its own
// under the plan's units layer. A unit drawn smaller than a few pixels is a
// square without a heading tick; 10,000 of them written as pixels by script
// cost the page 2-3 ms every animation frame. Here each engine frame's
// positions go to the GPU once (the previous and the current tick's), and an
// animation frame only sets where between the two ticks to draw and the
// camera: the interpolation runs in the vertex shader. Larger units, their
// heading ticks and selection rings stay on the 2D units layer, which draws
// over this one.

import { STATE_STRIDE, StateField, UnitState, type PreviewFrame } from "../../engine/frames";
import type { Thing } from "../../level/types";
import { UNIT_DEFAULTS } from "../../level/types";
import type { Camera } from "./camera";

/** Floats per unit in the vertex buffer: previous x, y; current x, y; hard radius; colour (-1: not drawn). */
const FLOATS = 6;

const VERTEX = `
attribute vec2 previous;
attribute vec2 current;
attribute vec2 look;
uniform float alpha;
uniform vec2 center;
uniform vec2 halfView;
uniform float scale;
uniform float dpr;
uniform float smallPixels;
uniform vec4 colours[3];
varying vec4 colour;
void main() {
  float r = max(3.0, look.x * scale);
  if (look.y < 0.0 || r >= smallPixels) {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0);
    gl_PointSize = 1.0;
    colour = vec4(0.0);
    return;
  }
  vec2 view = (mix(previous, current, alpha) - center) * scale;
  gl_Position = vec4(view / halfView, 0.0, 1.0);
  gl_PointSize = 2.0 * r * dpr;
  colour = look.y < 0.5 ? colours[0] : look.y < 1.5 ? colours[1] : colours[2];
}`;

const FRAGMENT = `
precision mediump float;
varying vec4 colour;
void main() {
  gl_FragColor = colour;
}`;

/** What the packed positions depend on: the frame's arrays and the document's things (their radii). */
interface Packed {
  frame: PreviewFrame;
  things: readonly Thing[];
}

function compile(gl: WebGLRenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(`crowd layer shader: ${gl.getShaderInfoLog(shader)}`);
  return shader;
}

/** "#rrggbb" as premultiplied RGBA at `alpha`. */
function premultiplied(hex: string, alpha: number): number[] {
  const value = parseInt(hex.slice(1, 7), 16);
  return [(((value >> 16) & 0xff) / 255) * alpha, (((value >> 8) & 0xff) / 255) * alpha, ((value & 0xff) / 255) * alpha, alpha];
}

/** The GPU side, made on the first crowd drawn (a page that never shows one composites no extra layer). */
interface Gpu {
  gl: WebGLRenderingContext;
  program: WebGLProgram;
  buffer: WebGLBuffer;
  uniforms: Record<"alpha" | "center" | "halfView" | "scale" | "dpr" | "smallPixels", WebGLUniformLocation | null>;
}

export class CrowdLayer {
  private gpu: Gpu | null = null;
  /** WebGL is missing, or its context was lost: the 2D layer draws every unit. */
  private failed = false;
  private data = new Float32Array(0);
  private count = 0;
  /** What `data` holds, and what the GPU's buffer holds (null: nothing yet). */
  private packed: Packed | null = null;
  private sent: Packed | null = null;
  /** The smallest and largest hard radius among the packed units (world units). */
  private minRadius = 0;
  private maxRadius = 0;
  /** Whether the canvas shows units now (it is hidden otherwise), and whether this animation frame drew them. */
  private showing = false;
  private drawnThisFrame = false;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly fills: readonly string[],
    private readonly alpha: number,
  ) {
    canvas.style.display = "none";
    canvas.addEventListener("webglcontextlost", (event) => {
      event.preventDefault();
      this.failed = true;
      this.hide();
    });
  }

  /** Called before the units layer is drawn each animation frame. */
  frameStart(): void {
    this.drawnThisFrame = false;
  }

  /** Called after it: a frame that drew no crowd hides what the last one left. */
  frameEnd(): void {
    if (!this.drawnThisFrame && this.showing) this.hide();
  }

  /**
   * Draws the frame's units smaller than `smallPixels` view pixels at `alpha`
   * between its two ticks. Returns the largest unit's radius in view pixels
   * (the caller draws those at or over `smallPixels` itself), or null when
   * this layer draws none (no WebGL, or every unit is drawn larger: the caller
   * then draws every unit).
   */
  draw(frame: PreviewFrame, things: readonly Thing[], alpha: number, camera: Camera, dpr: number, smallPixels: number): number | null {
    if (this.failed) return null;
    this.pack(frame, things);
    if (this.count === 0 || Math.max(3, this.minRadius * camera.scale) >= smallPixels) return null;
    const gpu = this.ready();
    if (!gpu) return null;
    const { gl, uniforms: u } = gpu;
    if (this.sent !== this.packed) {
      gl.bindBuffer(gl.ARRAY_BUFFER, gpu.buffer);
      gl.bufferData(gl.ARRAY_BUFFER, this.data.subarray(0, this.count * FLOATS), gl.DYNAMIC_DRAW);
      this.sent = this.packed;
    }
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.useProgram(gpu.program);
    gl.uniform1f(u.alpha, alpha);
    gl.uniform2f(u.center, camera.centerX, camera.centerY);
    gl.uniform2f(u.halfView, camera.width / 2, camera.height / 2);
    gl.uniform1f(u.scale, camera.scale);
    gl.uniform1f(u.dpr, dpr);
    gl.uniform1f(u.smallPixels, smallPixels);
    gl.bindBuffer(gl.ARRAY_BUFFER, gpu.buffer);
    const stride = FLOATS * 4;
    for (let a = 0; a < 3; a++) gl.enableVertexAttribArray(a);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, stride, 0);
    gl.vertexAttribPointer(1, 2, gl.FLOAT, false, stride, 8);
    gl.vertexAttribPointer(2, 2, gl.FLOAT, false, stride, 16);
    gl.drawArrays(gl.POINTS, 0, this.count);
    this.drawnThisFrame = true;
    if (!this.showing) {
      this.showing = true;
      this.canvas.style.display = "";
    }
    return Math.max(3, this.maxRadius * camera.scale);
  }

  private hide(): void {
    this.showing = false;
    this.canvas.style.display = "none";
  }

  private ready(): Gpu | null {
    if (this.failed) return null;
    if (this.gpu && !this.gpu.gl.isContextLost()) return this.gpu;
    try {
      this.gpu = this.makeGpu();
    } catch {
      this.gpu = null;
    }
    if (!this.gpu) this.failed = true;
    this.sent = null;
    return this.gpu;
  }

  private makeGpu(): Gpu | null {
    const gl = this.canvas.getContext("webgl", { alpha: true, premultipliedAlpha: true, antialias: false, depth: false, stencil: false });
    if (!gl || gl.isContextLost()) return null;
    const program = gl.createProgram()!;
    gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, VERTEX));
    gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, FRAGMENT));
    gl.bindAttribLocation(program, 0, "previous");
    gl.bindAttribLocation(program, 1, "current");
    gl.bindAttribLocation(program, 2, "look");
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`crowd layer program: ${gl.getProgramInfoLog(program)}`);
    const at = (name: string) => gl.getUniformLocation(program, name);
    gl.useProgram(program);
    gl.uniform4fv(
      at("colours"),
      this.fills.flatMap((fill) => premultiplied(fill, this.alpha)),
    );
    gl.disable(gl.BLEND); // a later square replaces an earlier one, as pixels written by script did
    const uniforms = { alpha: at("alpha"), center: at("center"), halfView: at("halfView"), scale: at("scale"), dpr: at("dpr"), smallPixels: at("smallPixels") };
    return { gl, program, buffer: gl.createBuffer()!, uniforms };
  }

  /** The frame's positions, radii and colours as the GPU takes them, once per engine frame (or document edit). */
  private pack(frame: PreviewFrame, things: readonly Thing[]): void {
    const last = this.packed;
    if (last && last.frame === frame && last.things === things) return;
    const n = frame.things.length;
    if (this.data.length < n * FLOATS) this.data = new Float32Array(n * FLOATS);
    const data = this.data,
      s = frame.states,
      p = frame.previous.length >= s.length ? frame.previous : s;
    let minRadius = Infinity,
      maxRadius = 0;
    for (let i = 0, at = 0, o = 0; i < n; i++, at += STATE_STRIDE, o += FLOATS) {
      const x = s[at + StateField.X],
        y = s[at + StateField.Y];
      const radius = things[frame.things[i]]?.unit?.hardRadius ?? UNIT_DEFAULTS.hardRadius;
      const state = s[at + StateField.State];
      const px = p[at + StateField.X],
        py = p[at + StateField.Y];
      // A unit a script spawned since the previous tick has no previous position.
      const fresh = Number.isNaN(px + py);
      data[o] = fresh ? x : px;
      data[o + 1] = fresh ? y : py;
      data[o + 2] = x;
      data[o + 3] = y;
      data[o + 4] = radius;
      // A unit a script removed has NaN coordinates: not drawn.
      data[o + 5] = Number.isNaN(x + y) ? -1 : state === UnitState.PathFailed ? 1 : state === UnitState.ReachedGoal ? 2 : 0;
      if (radius > maxRadius) maxRadius = radius;
      if (radius < minRadius) minRadius = radius;
    }
    this.count = n;
    this.minRadius = minRadius;
    this.maxRadius = maxRadius;
    this.packed = { frame, things };
  }
}
