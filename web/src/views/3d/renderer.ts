// The WebGL renderer of the page's three.js views (the level's 3D view, the move
// view), set for the machine: on a software renderer (SwiftShader, llvmpipe: a
// browser without a GPU) every pixel is drawn on the CPU and the page's thread
// waits for the frame.

import * as THREE from "three";

/**
 * Drawing-buffer pixels per CSS pixel on a software renderer. The page copies
 * each frame back for the compositor: at full size that copy alone took 13-17 ms,
 * so walking lagged by two frames. A quarter of the pixels keeps it to one.
 */
const SOFTWARE_PIXEL_RATIO = 0.5;

let software: boolean | undefined;

/** Whether WebGL is drawn on the CPU (asked once per page). */
function softwareRenderer(): boolean {
  if (software !== undefined) return software;
  const gl = document.createElement("canvas").getContext("webgl2");
  if (!gl) return (software = false);
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension("WEBGL_lose_context")?.loseContext();
  return (software = /swiftshader|llvmpipe|softpipe|software/i.test(name));
}

/**
 * A renderer on `canvas`. On a software renderer: no multisampling (4x made a
 * 400,000-triangle frame about four times as long) and half the resolution.
 */
export function createRenderer(canvas: HTMLCanvasElement): THREE.WebGLRenderer {
  const cpu = softwareRenderer();
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !cpu, powerPreference: "high-performance" });
  renderer.setPixelRatio(cpu ? SOFTWARE_PIXEL_RATIO : Math.min(2, window.devicePixelRatio || 1));
  return renderer;
}
