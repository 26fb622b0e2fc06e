import { describe, expect, it } from "vitest";
import { FlyCamera } from "./flyCamera";

describe("FlyCamera", () => {
  it("W moves along the view, D to the right, E up; Shift is faster; the wheel changes speed", () => {
    const fly = new FlyCamera();
    fly.lookFrom({ x: 0, y: 0, z: 0 }, { x: 0, y: 100, z: 0 }); // facing +y on the plan
    fly.key("w", true, false);
    fly.step(0.1);
    expect(fly.pose.y).toBeCloseTo(51.2);
    expect(fly.pose.x).toBeCloseTo(0);
    fly.key("w", false, false);
    fly.key("d", true, false);
    fly.step(0.1);
    expect(fly.pose.x).toBeCloseTo(51.2); // facing +y, right is +x
    fly.key("d", false, true);
    fly.key("e", true, true);
    fly.step(0.1);
    expect(fly.pose.z).toBeCloseTo(204.8);
    fly.key("e", false, false);
    expect(fly.moving).toBe(false);
    const before = fly.speed;
    fly.wheel(-100);
    expect(fly.speed).toBeGreaterThan(before);
    expect(fly.key("x", true, false)).toBe(false);
  });

  it("dragging turns the view and clamps the pitch", () => {
    const fly = new FlyCamera();
    fly.look(0, -10000);
    expect(fly.pose.pitch).toBeCloseTo(1.55);
    fly.look(100, 0);
    expect(fly.pose.yaw).toBeCloseTo(-0.4);
  });
});
