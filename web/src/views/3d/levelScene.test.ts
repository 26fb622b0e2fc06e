import * as THREE from "three";
import { describe, expect, it } from "vitest";
import { createRoomLevel } from "../../level/create";
import type { LevelDocument } from "../../level/types";
import { LevelScene } from "./levelScene";

function twoRooms(): LevelDocument {
  return {
    format: "wrightwood-level",
    version: 1,
    name: "two rooms",
    vertices: [
      { x: 0, y: 0 },
      { x: 128, y: 0 },
      { x: 128, y: 128 },
      { x: 0, y: 128 },
      { x: 256, y: 0 },
      { x: 256, y: 128 },
    ],
    edges: [],
    sectors: [
      { polygons: [{ outer: [0, 1, 2, 3], holes: [] }], floor: 0, ceiling: 128, light: 200, floorMaterial: "#808080", ceilingMaterial: "#404040" },
      { polygons: [{ outer: [1, 4, 5, 2], holes: [] }], floor: 32, ceiling: 128, light: 200, floorMaterial: "#808080", ceilingMaterial: "#404040" },
    ],
    things: [],
    scripts: [],
    moves: [],
  };
}

/** A ray straight down from high above map point (x, y). */
function down(x: number, y: number): THREE.Raycaster {
  return new THREE.Raycaster(new THREE.Vector3(x, 64, -y), new THREE.Vector3(0, -1, 0));
}

describe("3D level scene", () => {
  it("leaves out the ceilings below the eye and the floors above it, and draws both between", () => {
    const scene = new LevelScene();
    scene.update(twoRooms());
    const room0 = scene.group.children.find((o) => o.userData.sector === 0) as THREE.Mesh;
    const indices = room0.geometry.index!.count;
    const drawn = () => Math.min(room0.geometry.drawRange.count, indices - room0.geometry.drawRange.start);
    // Room 0: floor 0 and ceiling 128, two triangles each.
    scene.cullFlats(64);
    expect(drawn()).toBe(indices);
    scene.cullFlats(500);
    expect(drawn()).toBe(indices - 6);
    expect(scene.pick(down(64, 64))?.surface.kind).toBe("floor");
    scene.cullFlats(-500);
    expect(drawn()).toBe(indices - 6);
    expect(room0.geometry.drawRange.start).toBe(6);
  });

  it("picks the floor of the sector under a ray, at its height", () => {
    const scene = new LevelScene();
    scene.update(twoRooms());
    const a = scene.pick(down(64, 64));
    expect(a?.sector).toBe(0);
    expect(a?.surface.kind).toBe("floor");
    expect(a?.point.height).toBeCloseTo(0, 6);
    const b = scene.pick(down(200, 64));
    expect(b?.sector).toBe(1);
    expect(b?.point.height).toBeCloseTo(32, 6);
    expect(scene.pick(down(400, 64))).toBeUndefined();
  });

  it("picks the step between two rooms as room 0's lower wall, naming the edge", () => {
    const scene = new LevelScene();
    scene.update(twoRooms());
    // From inside room 0 at knee height, looking east at the 32-unit step.
    const ray = new THREE.Raycaster(new THREE.Vector3(64, 16, -64), new THREE.Vector3(1, 0, 0));
    const hit = scene.pick(ray);
    expect(hit?.sector).toBe(0);
    expect(hit?.surface.kind).toBe("lower");
    expect(hit?.surface.edge).toEqual({ a: 1, b: 2 });
  });

  it("an edit shows at once: raising a floor moves the picked height, rebuilding only what it touches", () => {
    const scene = new LevelScene();
    const doc = twoRooms();
    scene.update(doc);
    const raised = { ...doc, sectors: doc.sectors.map((s, i) => (i === 0 ? { ...s, floor: 24 } : s)) };
    expect(scene.update(raised, [0]).sort()).toEqual([0, 1]);
    expect(scene.pick(down(64, 64))?.point.height).toBeCloseTo(24, 6);
    expect(scene.group.children.length).toBe(2);
  });

  it("follows a change in the number of sectors", () => {
    const scene = new LevelScene();
    scene.update(twoRooms());
    scene.update(createRoomLevel());
    expect(scene.group.children.length).toBe(createRoomLevel().sectors.length);
  });
});
