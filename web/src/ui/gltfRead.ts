// The test API's glTF reader (window.wrightwood.readGltf): three.js's own
// GLTFLoader, so a test checks an exported move the way another tool reads it.
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

/** Reads binary glTF given as base64 (what a test can pass into the page). */
export async function readGltf(base64: string): Promise<{ animations: { name: string; samples: number[] }[]; nodes: string[]; extras: unknown }> {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  const gltf = await new GLTFLoader().parseAsync(bytes.buffer, "");
  const nodes: string[] = [];
  gltf.scene.traverse((o) => nodes.push(o.name));
  return {
    animations: gltf.animations.map((clip) => ({ name: clip.name, samples: clip.tracks.map((t) => t.times.length) })),
    nodes,
    extras: gltf.scene.userData,
  };
}
