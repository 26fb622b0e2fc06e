import { describe, expect, it } from "vitest";
import { createGridLevel, createRoomLevel } from "./create";
import { PROBLEMS_PER_CODE, PROBLEM_SEVERITY } from "./problems";
import type { LevelDocument, Problem, ProblemCode } from "./types";
import { derivePortals, hasErrors, revalidateProperties, validateGeometry, validateLevel } from "./validate";

/** A fresh copy of the two-room sample as plain JSON (untrusted input). */
function rooms(): LevelDocument {
  return JSON.parse(JSON.stringify(createRoomLevel()));
}

function problemsOf(input: unknown): Problem[] {
  return validateLevel(input).problems;
}

function only(problems: Problem[], code: ProblemCode): Problem[] {
  return problems.filter((problem) => problem.code === code);
}

/** The single problem with `code`; fails when there are none or several. */
function single(input: unknown, code: ProblemCode): Problem {
  const problems = problemsOf(input);
  const matching = only(problems, code);
  expect(matching, JSON.stringify(problems, null, 1)).toHaveLength(1);
  expect(matching[0].severity).toBe(PROBLEM_SEVERITY[code]);
  expect(matching[0].message.length).toBeGreaterThan(20);
  return matching[0];
}

describe("valid levels", () => {
  it("accepts two rooms sharing a wall, and finds the portal both ways", () => {
    const doc = rooms();
    const result = validateLevel(doc);
    expect(result.problems).toEqual([]);
    expect(result.document).toEqual(doc);
    const portals = derivePortals(result.document!);
    // Sector 0 outer [0,1,2,3]: edge 1 (1→2) faces sector 1.
    expect(Array.from(portals.slice(0, 4))).toEqual([-1, 1, -1, -1]);
    // Sector 1 outer [1,4,5,2]: edge 3 (2→1) faces sector 0; the pillar hole is solid.
    expect(Array.from(portals.slice(4, 8))).toEqual([-1, -1, -1, 0]);
    expect(Array.from(portals.slice(8, 12))).toEqual([-1, -1, -1, -1]);
  });

  it("accepts a sector with a hole and another sector filling the hole", () => {
    const doc = rooms();
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [6, 9, 8, 7], holes: [] }], floor: 64 });
    expect(problemsOf(doc)).toEqual([]);
    const portals = derivePortals(doc);
    expect(Array.from(portals.slice(8, 12))).toEqual([2, 2, 2, 2]);
    expect(Array.from(portals.slice(12, 16))).toEqual([1, 1, 1, 1]);
  });

  it("accepts a sector inside a larger hole without touching it", () => {
    const doc = rooms();
    const base = doc.vertices.length;
    doc.vertices.push({ x: 368, y: 112 }, { x: 400, y: 112 }, { x: 400, y: 144 }, { x: 368, y: 144 });
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [base, base + 1, base + 2, base + 3], holes: [] }] });
    expect(problemsOf(doc)).toEqual([]);
  });

  it("accepts a hole touching its outer loop along part of a wall", () => {
    const doc = rooms();
    // The pillar's east side lies on room 1's east wall x = 512, y 96..160.
    doc.vertices[8] = { x: 512, y: 160 };
    doc.vertices[9] = { x: 512, y: 96 };
    expect(problemsOf(doc)).toEqual([]);
  });

  it("accepts floor equal to ceiling (a closed door)", () => {
    const doc = rooms();
    doc.sectors[1].floor = 128;
    expect(problemsOf(doc)).toEqual([]);
  });

  it("accepts a synthetic Doom-sized grid with a surrounding sector", () => {
    const result = validateLevel(JSON.parse(JSON.stringify(createGridLevel(12, 9, 3, true))));
    expect(result.problems).toEqual([]);
    expect(result.document).toBeDefined();
  });
});

describe("structural problems", () => {
  it("not-an-object", () => {
    const problem = single([1, 2], "not-an-object");
    expect(problem.path).toBe("$");
    expect(validateLevel(null).document).toBeUndefined();
  });

  it("wrong-format", () => {
    const doc = rooms() as unknown as Record<string, unknown>;
    doc.format = "doom-wad";
    expect(single(doc, "wrong-format").path).toBe("$.format");
  });

  it("unsupported-version", () => {
    const doc = rooms() as unknown as Record<string, unknown>;
    doc.version = 7;
    const problem = single(doc, "unsupported-version");
    expect(problem.path).toBe("$.version");
    expect(problem.message).toMatch(/newer/);
  });

  it("missing-field", () => {
    const doc = rooms() as unknown as Record<string, unknown>;
    delete doc.name;
    expect(single(doc, "missing-field").path).toBe("$.name");
    const doc2 = rooms();
    delete (doc2.sectors[1] as Partial<LevelDocument["sectors"][0]>).light;
    expect(single(doc2, "missing-field").path).toBe("$.sectors[1].light");
  });

  it("wrong-type", () => {
    const doc = rooms();
    (doc.vertices[1] as unknown as Record<string, unknown>).x = "256";
    const problem = single(doc, "wrong-type");
    expect(problem.path).toBe("$.vertices[1].x");
    expect(problem.message).toContain("Vertex 1");
  });

  it("not-integer", () => {
    const doc = rooms();
    doc.vertices[2].y = 255.5;
    expect(single(doc, "not-integer").path).toBe("$.vertices[2].y");
  });

  it("out-of-range: light, coordinates, heights", () => {
    const doc = rooms();
    doc.sectors[0].light = 256;
    expect(single(doc, "out-of-range").path).toBe("$.sectors[0].light");
    const far = rooms();
    far.vertices[4].x = 2 ** 20 + 1;
    expect(single(far, "out-of-range").path).toBe("$.vertices[4].x");
    const high = rooms();
    high.sectors[1].ceiling = -(2 ** 20) - 1;
    expect(single(high, "out-of-range").path).toBe("$.sectors[1].ceiling");
    const edge = rooms();
    edge.edges[0].flags = -1;
    expect(single(edge, "out-of-range").path).toBe("$.edges[0].flags");
  });

  it("dangling-index in loops and edge records", () => {
    const doc = rooms();
    doc.sectors[1].polygons[0].holes[0][2] = 99;
    const problem = single(doc, "dangling-index");
    expect(problem.path).toBe("$.sectors[1].polygons[0].holes[0][2]");
    expect(problem.message).toContain("vertex 99");
    const edge = rooms();
    edge.edges[0].b = 10;
    expect(single(edge, "dangling-index").path).toBe("$.edges[0].b");
  });

  it("returns no document when there are errors, and warnings alongside one", () => {
    const broken = rooms();
    broken.sectors[0].light = -1;
    expect(validateLevel(broken).document).toBeUndefined();
    const warned = rooms();
    warned.vertices.push({ x: 1000, y: 1000 });
    const result = validateLevel(warned);
    expect(result.document).toBeDefined();
    expect(hasErrors(result.problems)).toBe(false);
    expect(result.problems.map((p) => p.code)).toEqual(["unused-vertex"]);
  });

  it("drops unknown fields from the typed copy", () => {
    const doc = rooms() as unknown as Record<string, unknown>;
    doc.extra = 1;
    expect(validateLevel(doc).document).not.toHaveProperty("extra");
  });
});

describe("geometric problems", () => {
  it("loop-too-short", () => {
    const doc = rooms();
    doc.sectors[1].polygons[0].holes[0] = [6, 7];
    const problem = single(doc, "loop-too-short");
    expect(problem.path).toBe("$.sectors[1].polygons[0].holes[0]");
    expect(problem.at).toEqual({ x: 352, y: 96 });
  });

  it("zero-length-edge from a repeated vertex", () => {
    const doc = rooms();
    doc.sectors[0].polygons[0].outer = [0, 1, 1, 2, 3];
    const problem = single(doc, "zero-length-edge");
    expect(problem.path).toBe("$.sectors[0].polygons[0].outer[2]");
    expect(problem.message).toBe("Sector 0's outer loop repeats vertex 1 at positions 1 and 2, making a zero-length edge; remove one of them.");
    expect(problem.at).toEqual({ x: 256, y: 0 });
  });

  it("zero-length-edge from two vertices at one place", () => {
    const doc = rooms();
    doc.vertices.push({ x: 256, y: 0 }); // vertex 10, a twin of vertex 1
    doc.sectors[0].polygons[0].outer = [0, 10, 1, 2, 3];
    const problems = problemsOf(doc);
    const zero = only(problems, "zero-length-edge");
    expect(zero).toHaveLength(1);
    expect(zero[0].path).toBe("$.sectors[0].polygons[0].outer[1]");
    expect(zero[0].message).toContain("both at (256, 0)");
    expect(only(problems, "duplicate-vertex")).toHaveLength(1);
  });

  it("zero-length-edge in an edge record", () => {
    const doc = rooms();
    doc.edges.push({ a: 3, b: 3, flags: 0, special: 0, tag: 0 });
    expect(single(doc, "zero-length-edge").path).toBe("$.edges[1]");
  });

  it("duplicate-vertex (warning)", () => {
    const doc = rooms();
    doc.vertices.push({ x: 512, y: 256 });
    const problem = single(doc, "duplicate-vertex");
    expect(problem.path).toBe("$.vertices[10]");
    expect(problem.message).toContain("vertex 5");
    expect(problem.at).toEqual({ x: 512, y: 256 });
    expect(hasErrors(problemsOf(doc))).toBe(false);
  });

  it("self-intersecting-loop (a bow tie)", () => {
    const doc = rooms();
    doc.sectors[0].polygons[0].outer = [0, 1, 3, 2];
    const problem = single(doc, "self-intersecting-loop");
    expect(problem.path).toBe("$.sectors[0].polygons[0].outer");
    expect(problem.at).toEqual({ x: 128, y: 128 });
  });

  it("self-intersecting-loop (a loop that pinches at a repeated vertex)", () => {
    const doc = rooms();
    doc.vertices.push({ x: 128, y: 128 }, { x: 0, y: 200 }); // 10, 11
    doc.sectors[0].polygons[0].outer = [0, 1, 10, 2, 3, 11, 10];
    const problem = single(doc, "self-intersecting-loop");
    expect(problem.at).toEqual({ x: 128, y: 128 });
  });

  it("self-intersecting-loop (a spike folding back on itself)", () => {
    const doc = rooms();
    doc.vertices.push({ x: 128, y: 0 }); // 10, on the bottom wall
    doc.sectors[0].polygons[0].outer = [0, 1, 10, 1, 2, 3]; // 1→10→1 folds back
    const problems = problemsOf(doc);
    expect(only(problems, "self-intersecting-loop").length).toBe(1);
  });

  it("unclosed-loop (warning)", () => {
    const doc = rooms();
    doc.edges = [
      { a: 0, b: 1, flags: 1, special: 0, tag: 0 },
      { a: 1, b: 2, flags: 4, special: 0, tag: 0 },
      { a: 2, b: 3, flags: 1, special: 0, tag: 0 },
    ];
    const problem = single(doc, "unclosed-loop");
    expect(problem.path).toBe("$.sectors[0].polygons[0].outer[3]");
    expect(problem.at).toEqual({ x: 0, y: 256 });
    expect(problem.message).toContain("closed implicitly");
  });

  it("edge-overused", () => {
    const doc = rooms();
    doc.vertices.push({ x: 256, y: -256 }); // 10
    // A third sector using the wall 1–2 (and so overlapping too).
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [10, 2, 1], holes: [] }] });
    const problems = problemsOf(doc);
    const overused = only(problems, "edge-overused");
    expect(overused).toHaveLength(1);
    expect(overused[0].severity).toBe("error");
    expect(overused[0].path).toBe("$.sectors[0].polygons[0].outer[1]");
    expect(overused[0].message).toContain("sectors 0, 1, 2");
  });

  it("edge-same-direction", () => {
    const doc = rooms();
    doc.vertices.push({ x: 128, y: 128 }); // 10, inside room 0
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [0, 1, 10], holes: [] }] });
    const problems = problemsOf(doc);
    const same = only(problems, "edge-same-direction");
    expect(same).toHaveLength(1);
    expect(same[0].path).toBe("$.sectors[2].polygons[0].outer[0]");
    expect(same[0].at).toEqual({ x: 0, y: 0 });
  });

  it("edge-same-direction for a sector drawn over another, reversed", () => {
    const doc = rooms();
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [3, 2, 1, 0], holes: [] }] });
    expect(only(problemsOf(doc), "edge-same-direction").length).toBeGreaterThan(0);
  });

  it("edge-same-direction for a sector drawn over another with twin vertices", () => {
    const doc = rooms();
    doc.vertices.push({ x: 0, y: 0 }, { x: 256, y: 0 }, { x: 256, y: 256 }, { x: 0, y: 256 }); // 10..13
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [10, 11, 12, 13], holes: [] }] });
    const problems = problemsOf(doc);
    expect(only(problems, "duplicate-vertex")).toHaveLength(4);
    expect(only(problems, "edge-same-direction").length).toBeGreaterThan(0);
  });

  it("hole-outside-outer (entirely outside)", () => {
    const doc = rooms();
    doc.sectors[1].polygons[0].holes = [];
    doc.sectors[0].polygons[0].holes = [[6, 7, 8, 9]];
    const problem = single(doc, "hole-outside-outer");
    expect(problem.path).toBe("$.sectors[0].polygons[0].holes[0]");
    expect(problem.at).toEqual({ x: 352, y: 96 });
  });

  it("hole-outside-outer (crossing the outer loop)", () => {
    const doc = rooms();
    doc.vertices[8] = { x: 600, y: 160 };
    doc.vertices[9] = { x: 600, y: 96 };
    const problem = single(doc, "hole-outside-outer");
    expect(problem.path).toBe("$.sectors[1].polygons[0].holes[0]");
    // The hole's edges cross the wall x = 512 at y = 96 and y = 160; either is reported.
    expect(problem.at!.x).toBe(512);
    expect([96, 160]).toContain(problem.at!.y);
  });

  it("overlapping-sectors (crossing edges)", () => {
    const doc = rooms();
    const base = doc.vertices.length;
    doc.vertices.push({ x: 200, y: 200 }, { x: 300, y: 200 }, { x: 300, y: 300 }, { x: 200, y: 300 });
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [base, base + 1, base + 2, base + 3], holes: [] }] });
    const problems = only(problemsOf(doc), "overlapping-sectors");
    // Sector 2 overlaps both rooms, once each.
    expect(problems).toHaveLength(2);
    expect(problems.map((p) => p.message).join(" ")).toMatch(/Sectors 0 and 2 overlap/);
    // Sector 2's edges cross room 0's at (256, 200) and (200, 256); either is reported.
    expect([JSON.stringify({ x: 256, y: 200 }), JSON.stringify({ x: 200, y: 256 })]).toContain(JSON.stringify(problems[0].at));
  });

  it("names the sectors the user named in its messages, and numbers the rest", () => {
    const doc = rooms();
    doc.sectors[0].name = "west hall";
    doc.sectors[1].name = "x".repeat(60);
    doc.sectors[1].floor = 200;
    const base = doc.vertices.length;
    doc.vertices.push({ x: 200, y: 200 }, { x: 300, y: 200 }, { x: 300, y: 300 }, { x: 200, y: 300 });
    doc.sectors.push({ ...doc.sectors[0], name: undefined, polygons: [{ outer: [base, base + 1, base + 2, base + 3], holes: [] }] });
    const problems = problemsOf(doc);
    const overlaps = only(problems, "overlapping-sectors").map((p) => p.message);
    expect(overlaps.join(" ")).toMatch(/west hall \(sector 0\) and sector 2 overlap/);
    // A long name is cut, so the message stays readable.
    expect(single(doc, "floor-above-ceiling").message).toMatch(new RegExp(`^${"x".repeat(39)}… \\(sector 1\\)'s floor \\(200\\)`));
    // Reading errors name the sector too, from the raw JSON.
    const raw = JSON.parse(JSON.stringify(rooms()));
    raw.sectors[0].name = "west hall";
    raw.sectors[0].light = "bright";
    expect(
      validateLevel(raw)
        .problems.map((p) => p.message)
        .join(" "),
    ).toMatch(/^west hall \(sector 0\)'s "light" is /);
  });

  it("overlapping-sectors (one inside another, no crossing)", () => {
    const doc = rooms();
    const base = doc.vertices.length;
    doc.vertices.push({ x: 64, y: 64 }, { x: 128, y: 64 }, { x: 128, y: 128 }, { x: 64, y: 128 });
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [base, base + 1, base + 2, base + 3], holes: [] }] });
    const problem = single(doc, "overlapping-sectors");
    expect(problem.path).toBe("$.sectors[2].polygons[0]");
    expect(problem.at).toEqual({ x: 64, y: 64 });
    expect(problem.message).toContain("cut a hole");
  });

  it("overlapping-sectors (sharing vertices, crossing only through them)", () => {
    const doc = rooms();
    // A diamond on room 0's corners 0 and 2: its edge 0→2 is a chord through room 0.
    doc.vertices.push({ x: 300, y: -100 }); // 10
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [0, 10, 2], holes: [] }] });
    const problems = only(problemsOf(doc), "overlapping-sectors");
    expect(problems.some((p) => p.message.includes("Sectors 0 and 2") || p.message.includes("Sectors 2 and 0"))).toBe(true);
  });

  it("overlapping-sectors (touching only at T-junctions, no edge crossing, no shared vertex)", () => {
    // Room 0 is 0..256 square; sector 2 starts on its bottom wall, runs up
    // through it to its top wall and out to the right: they share floor.
    const doc = rooms();
    doc.sectors = [doc.sectors[0]];
    const base = doc.vertices.length;
    doc.vertices.push({ x: 128, y: 0 }, { x: 700, y: -100 }, { x: 700, y: 400 }, { x: 128, y: 256 });
    doc.sectors.push({ ...doc.sectors[0], polygons: [{ outer: [base, base + 1, base + 2, base + 3], holes: [] }] });
    const problems = only(problemsOf(doc), "overlapping-sectors");
    expect(problems.length).toBeGreaterThan(0);
    expect(problems[0].message).toMatch(/Sectors (0 and 1|1 and 0) overlap/);
  });

  it("hole-outside-outer (a hole on the outer loop's vertices, reaching past it)", () => {
    // The outer loop is a notched quadrilateral; the hole is the triangle on
    // three of its vertices, so part of the hole lies outside the outer loop.
    const doc = rooms();
    doc.vertices = [
      { x: 32, y: 256 },
      { x: 192, y: 64 },
      { x: 224, y: 0 },
      { x: 224, y: 128 },
    ];
    doc.edges = [];
    doc.things = [];
    doc.sectors = [{ ...doc.sectors[0], polygons: [{ outer: [0, 1, 2, 3], holes: [[2, 3, 0]] }] }];
    expect(only(problemsOf(doc), "hole-outside-outer")).toHaveLength(1);
  });

  it("floor-above-ceiling (warning)", () => {
    const doc = rooms();
    doc.sectors[1].floor = 200;
    const problem = single(doc, "floor-above-ceiling");
    expect(problem.path).toBe("$.sectors[1].floor");
    expect(problem.at).toEqual({ x: 256, y: 0 });
  });

  it("wrong-winding (warning) for outers and holes", () => {
    const doc = rooms();
    doc.sectors[0].polygons[0].outer = [3, 2, 1, 0];
    doc.edges = [];
    const problems = problemsOf(doc);
    // Only the warning: the other checks, and portals, correct for the winding.
    expect(problems.map((p) => p.code)).toEqual(["wrong-winding"]);
    const winding = only(problems, "wrong-winding");
    expect(Array.from(derivePortals(doc).slice(0, 8))).toEqual([-1, 1, -1, -1, -1, -1, -1, 0]);
    expect(winding[0].path).toBe("$.sectors[0].polygons[0].outer");
    expect(winding[0].at).toEqual({ x: 0, y: 256 });
    const hole = rooms();
    hole.sectors[1].polygons[0].holes[0] = [9, 8, 7, 6];
    expect(single(hole, "wrong-winding").path).toBe("$.sectors[1].polygons[0].holes[0]");
  });

  it("unused-vertex (warning)", () => {
    const doc = rooms();
    doc.vertices.push({ x: -50, y: 70 });
    const problem = single(doc, "unused-vertex");
    expect(problem.path).toBe("$.vertices[10]");
    expect(problem.at).toEqual({ x: -50, y: 70 });
  });

  it("unused-edge-record (warning)", () => {
    const doc = rooms();
    doc.edges.push({ a: 0, b: 2, flags: 0, special: 0, tag: 0 });
    const problem = single(doc, "unused-edge-record");
    expect(problem.path).toBe("$.edges[1]");
    expect(problem.at).toEqual({ x: 0, y: 0 });
  });

  it("duplicate-edge-record", () => {
    const doc = rooms();
    doc.edges.push({ a: 2, b: 1, flags: 0, special: 0, tag: 0 });
    const problem = single(doc, "duplicate-edge-record");
    expect(problem.path).toBe("$.edges[1]");
    expect(problem.message).toContain("Edges 0 and 1");
  });

  it("caps the problems of one code and summarises the rest", () => {
    const doc = rooms();
    for (let i = 0; i < PROBLEMS_PER_CODE + 50; i++) doc.vertices.push({ x: 1000 + i, y: -1000 });
    const problems = only(problemsOf(doc), "unused-vertex");
    expect(problems).toHaveLength(PROBLEMS_PER_CODE + 1);
    expect(problems[PROBLEMS_PER_CODE].path).toBe("$");
    expect(problems[PROBLEMS_PER_CODE].message).toMatch(/^50 more "unused-vertex" problems/);
  });

  it("validateGeometry checks a typed document directly", () => {
    const doc = createRoomLevel();
    expect(validateGeometry(doc)).toEqual([]);
    doc.sectors[0].floor = 999;
    expect(validateGeometry(doc).map((p) => p.code)).toEqual(["floor-above-ceiling"]);
  });
});

describe("coverage of problem codes", () => {
  it("every code has a severity", () => {
    for (const severity of Object.values(PROBLEM_SEVERITY)) expect(["error", "warning"]).toContain(severity);
  });
});

describe("the geometric problems validateLevel hands to the store", () => {
  it("are what validateGeometry finds in the returned document, warnings included", () => {
    const level = createRoomLevel();
    level.vertices.push({ x: 9000, y: 9000 }); // an unused vertex: a geometric warning
    const result = validateLevel(JSON.parse(JSON.stringify(level)));
    expect(result.document).toBeDefined();
    expect(result.geometry).toEqual(validateGeometry(result.document!));
    expect(result.geometry!.some((p) => p.code === "unused-vertex")).toBe(true);
  });
});

describe("revalidateProperties", () => {
  /** Problems as a sorted list of code and path, for comparing regardless of order. */
  const keys = (problems: readonly Problem[]) => problems.map((p) => `${p.code} ${p.path} ${p.message}`).sort();

  it("gives the full validation's problems after property edits, checking only the heights again", () => {
    let doc = createGridLevel(5, 4, 1);
    let problems = validateGeometry(doc);
    let seed = 7;
    const next = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
    for (let step = 0; step < 60; step++) {
      const sectors = doc.sectors.slice();
      const s = Math.floor(next() * sectors.length);
      // Sometimes a floor above the ceiling (an error the fast path must find), sometimes a fix of one.
      sectors[s] = { ...sectors[s], floor: Math.round(next() * 160), ceiling: 64 + Math.round(next() * 96), light: Math.floor(next() * 256), tag: step };
      const edges = doc.edges.slice();
      const e = Math.floor(next() * edges.length);
      edges[e] = { ...edges[e], flags: edges[e].flags ^ 1 };
      // The arrays are copies, as the editor's operations make them; the records in them are shared.
      const after: LevelDocument = {
        ...doc,
        vertices: doc.vertices.slice(),
        sectors,
        edges,
        things: [...doc.things, { x: 16, y: 16, angle: 0, type: "prop" }],
      };
      const fast = revalidateProperties(doc, problems, after);
      expect(fast, `step ${step}`).toBeDefined();
      expect(keys(fast!), `step ${step}`).toEqual(keys(validateGeometry(after)));
      doc = after;
      problems = fast!;
    }
    expect(problems.some((p) => p.code === "floor-above-ceiling")).toBe(true);
  });

  it("declines edits that can change the geometry", () => {
    const doc = createGridLevel(3, 3, 1);
    const problems = validateGeometry(doc);
    const moved: LevelDocument = { ...doc, vertices: doc.vertices.map((v, i) => (i === 0 ? { x: v.x - 8, y: v.y } : v)) };
    expect(revalidateProperties(doc, problems, moved)).toBeUndefined();
    const reshaped: LevelDocument = {
      ...doc,
      sectors: doc.sectors.map((s, i) => (i === 0 ? { ...s, polygons: [{ outer: s.polygons[0].outer.slice(1), holes: [] }] } : s)),
    };
    expect(revalidateProperties(doc, problems, reshaped)).toBeUndefined();
    const rewired: LevelDocument = { ...doc, edges: doc.edges.map((e, i) => (i === 0 ? { ...e, b: e.a } : e)) };
    expect(revalidateProperties(doc, problems, rewired)).toBeUndefined();
    expect(revalidateProperties(doc, problems, { ...doc, sectors: doc.sectors.slice(1) })).toBeUndefined();
  });
});
