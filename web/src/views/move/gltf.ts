// A move as binary glTF (docs/moves.md "Export"): the swordsman's bodies as nodes with
// their shapes, and one animation baked from the re-simulation at the tick rate
// (60 samples a second, a translation and a rotation track per body), the hits
// in the scene's extras. Written by three.js's GLTFExporter; three.js's
// GLTFLoader reads it back with the same number of frames.

import * as THREE from "three";
import { GLTFExporter } from "three/examples/jsm/exporters/GLTFExporter.js";
import type { Move } from "../../level/types";
import { CharacterPart, MOVE_FRAME_STRIDE, MoveFrameField, ShapeType, type BodyShape, type MoveSimulation } from "../../core/moves";

const PART_NAMES = Object.fromEntries(Object.entries(CharacterPart).map(([name, value]) => [value, name])) as Record<number, string>;

function shapeMesh(shape: BodyShape, name: string): THREE.Mesh {
  const geometry =
    shape.type === ShapeType.Capsule
      ? new THREE.CapsuleGeometry(shape.radius, 2 * shape.halfLength, 4, 8).rotateX(Math.PI / 2)
      : new THREE.BoxGeometry(2 * shape.halfExtents[0], 2 * shape.halfExtents[1], 2 * shape.halfExtents[2]);
  geometry.translate(shape.offset[0], shape.offset[1], shape.offset[2]);
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: name.endsWith("Sword") ? 0xdfe6ee : 0xc9b79c }));
  mesh.name = `${name}_shape`;
  return mesh;
}

/** The move as binary glTF (.glb), z up as in the core (a root node turns it to glTF's y up). */
export async function moveToGlb(move: Move, sim: MoveSimulation, shapes: BodyShape[]): Promise<ArrayBuffer> {
  const scene = new THREE.Scene();
  const root = new THREE.Group();
  root.name = `${move.name}_root`;
  root.rotation.x = -Math.PI / 2; // the core's z up to glTF's y up
  scene.add(root);
  const frames = sim.ticks + 1;
  const times = Float32Array.from({ length: frames }, (_, i) => i / 60);
  const tracks: THREE.KeyframeTrack[] = [];
  shapes.forEach((shape, part) => {
    const name = `${move.name}_${PART_NAMES[part]}`;
    const node = new THREE.Group();
    node.name = name;
    node.add(shapeMesh(shape, name));
    root.add(node);
    const positions = new Float32Array(3 * frames);
    const rotations = new Float32Array(4 * frames);
    for (let tick = 0; tick < frames; tick++) {
      const o = tick * MOVE_FRAME_STRIDE + MoveFrameField.Bodies + 7 * part;
      positions.set(sim.frames.subarray(o, o + 3), 3 * tick);
      rotations.set(sim.frames.subarray(o + 3, o + 7), 4 * tick);
    }
    node.position.fromArray(positions, 0);
    node.quaternion.fromArray(rotations, 0);
    tracks.push(new THREE.VectorKeyframeTrack(`${name}.position`, times, positions));
    tracks.push(new THREE.QuaternionKeyframeTrack(`${name}.quaternion`, times, rotations));
  });
  const clip = new THREE.AnimationClip(move.name, sim.ticks / 60, tracks);
  scene.userData = {
    wrightwood: {
      move: move.name,
      sampleRate: 60,
      frames,
      hits: sim.hits.map((h) => ({
        time: (h.tick + 1) / 60,
        victim: h.victim,
        part: PART_NAMES[h.part],
        point: h.point,
        relativeSpeed: h.relativeSpeed,
        impulse: h.impulse,
      })),
    },
  };
  const exporter = new GLTFExporter();
  const result = await exporter.parseAsync(scene, { binary: true, animations: [clip], onlyVisible: false });
  scene.traverse((o) => (o as THREE.Mesh).geometry?.dispose());
  return result as ArrayBuffer;
}
