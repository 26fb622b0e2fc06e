// Quick fixes for validation problems whose repair is obvious: merge a
// duplicate vertex into the earlier one, remove a zero-length edge, close a
// loop with an edge record, drop unused vertices and stray edge records.
// Each fix is a command, so it runs through the store (validated, undoable).

import { mergeVertices } from "./ops/merge";
import type { Command } from "./store";
import { compact, usedVertices, workingCopy } from "./doc";
import type { Loop, LevelDocument, Polygon, Problem } from "../level";

export interface QuickFix {
  label: string;
  command: Command;
}

const LOOP_PATH = /^\$\.sectors\[(\d+)\]\.polygons\[(\d+)\]\.(?:outer|holes\[(\d+)\])\[(\d+)\]$/;
const INDEX_PATH = /^\$\.(vertices|edges)\[(\d+)\]$/;

function success(doc: LevelDocument) {
  return { ok: true as const, doc };
}

function refuse(message: string) {
  return { ok: false as const, message };
}

/** Applies `change` to every loop of every sector. */
function mapLoops(doc: LevelDocument, change: (loop: Loop) => Loop): LevelDocument {
  const work = workingCopy(doc);
  work.sectors = work.sectors.map((sector) => ({
    ...sector,
    polygons: sector.polygons.map((p: Polygon) => ({ outer: change(p.outer), holes: p.holes.map(change) })),
  }));
  return work;
}

/** Drops loop vertices at the same place as the vertex before them (cyclically). */
function withoutRepeats(doc: LevelDocument, loop: Loop): Loop {
  const v = doc.vertices;
  const out = loop.filter((index, k) => {
    const previous = loop[(k + loop.length - 1) % loop.length];
    return !(v[index].x === v[previous].x && v[index].y === v[previous].y) || loop.length === 1;
  });
  return out.length >= 3 ? out : loop;
}

function mergeVertex(doc: LevelDocument, duplicate: number): ReturnType<Command["apply"]> {
  const vertex = doc.vertices[duplicate];
  if (!vertex) return refuse(`There is no vertex ${duplicate}.`);
  const keep = doc.vertices.findIndex((v) => v.x === vertex.x && v.y === vertex.y);
  if (keep === duplicate) return refuse(`Vertex ${duplicate} has no earlier vertex at the same place.`);
  // The editor's merge: collapsed edges and loops go, records for one pair become one.
  return mergeVertices(doc, new Map([[duplicate, keep]]));
}

/** The fix for a problem, when there is an obvious one. */
export function quickFix(doc: LevelDocument, problem: Problem): QuickFix | undefined {
  const loop = LOOP_PATH.exec(problem.path);
  const index = INDEX_PATH.exec(problem.path);
  switch (problem.code) {
    case "duplicate-vertex": {
      if (!index || index[1] !== "vertices") return undefined;
      const duplicate = Number(index[2]);
      return { label: "Merge vertices", command: { label: "Merge duplicate vertices", apply: (d) => mergeVertex(d, duplicate) } };
    }
    case "zero-length-edge": {
      if (loop) {
        return {
          label: "Remove zero-length edge",
          command: { label: "Remove zero-length edge", apply: (d) => success(compact(mapLoops(d, (l) => withoutRepeats(d, l)))) },
        };
      }
      if (index && index[1] === "edges") {
        const at = Number(index[2]);
        return {
          label: "Delete record",
          command: { label: "Delete zero-length edge record", apply: (d) => success({ ...d, edges: d.edges.filter((_, i) => i !== at) }) },
        };
      }
      return undefined;
    }
    case "unclosed-loop": {
      if (!loop) return undefined;
      const [, s, p, h] = loop;
      const polygon = doc.sectors[Number(s)]?.polygons[Number(p)];
      const ring = polygon ? (h === undefined ? polygon.outer : polygon.holes[Number(h)]) : undefined;
      if (!ring || ring.length < 3) return undefined;
      const a = ring[ring.length - 1],
        b = ring[0];
      return {
        label: "Close the loop",
        command: { label: "Close loop", apply: (d) => success({ ...d, edges: [...d.edges, { a, b, flags: 0, special: 0, tag: 0 }] }) },
      };
    }
    case "unused-vertex":
      return { label: "Delete unused vertices", command: { label: "Delete unused vertices", apply: (d) => success(compact(workingCopy(d))) } };
    case "unused-edge-record":
    case "duplicate-edge-record": {
      if (!index || index[1] !== "edges") return undefined;
      const at = Number(index[2]);
      return { label: "Delete record", command: { label: "Delete edge record", apply: (d) => success({ ...d, edges: d.edges.filter((_, i) => i !== at) }) } };
    }
    default:
      return undefined;
  }
}

/**
 * The problem list as a user reads it: the "vertex on no sector loop"
 * warnings, one per vertex (a WAD's node builder leaves dozens), become one
 * warning that counts them and names the fix; the others stay as they are.
 */
export function summariseProblems(doc: LevelDocument, problems: readonly Problem[]): Problem[] {
  const unused = problems.filter((p) => p.code === "unused-vertex");
  if (unused.length < 2) return problems.slice();
  const used = usedVertices(doc);
  let count = 0;
  for (const flag of used) if (!flag) count++;
  const summary: Problem = {
    code: "unused-vertex",
    severity: unused[0].severity,
    path: "$.vertices",
    message: `${count} vertices are on no sector loop (a WAD's node builder leaves such vertices; they change nothing in the map). "Delete unused vertices" removes them all.`,
    ...(unused[0].at ? { at: unused[0].at } : {}),
  };
  const first = problems.indexOf(unused[0]);
  const rest = problems.filter((p) => p.code !== "unused-vertex");
  rest.splice(Math.min(first, rest.length), 0, summary);
  return rest;
}
