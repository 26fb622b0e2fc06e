// Scripts name edges and sectors by number (`on use edge 12`, `sector 4`; docs/scripting.md),
// and an edit that splits, removes or reorders edge records or sectors renumbers those after
// it: without this, building stairs next to an imported Doom door would silently point its
// handler at another line. After each command the store rewrites every `edge N` and
// `sector N` of the scripts to the new number:
// - an edge record is found in the new document by where its two ends are (a record split
//   in two keeps its number on the piece from its first end);
// - a sector by identity, else by where its outline's points are.
// A record or sector that is gone keeps its old number, which the compiler then checks
// (S0206), and so does a sector an op replaced (split, merged: it is not the same room).

import { sameRecords, type LevelDocument } from "../level";
import { lex } from "../script/lexer";

type Doc = Pick<LevelDocument, "edges" | "vertices" | "scripts" | "sectors">;

const pointKey = (doc: Pick<Doc, "vertices">, v: number) => {
  const p = doc.vertices[v];
  return p ? `${p.x},${p.y}` : null;
};

/** Old record number -> new, for the records whose number changed (empty when none did). */
export function edgeRenumbering(before: Pick<Doc, "edges" | "vertices">, after: Pick<Doc, "edges" | "vertices">): Map<number, number> {
  const remap = new Map<number, number>();
  if (before.edges === after.edges && before.vertices === after.vertices) return remap;
  // The common case, kept cheap (a property edited: an op's working copy has new arrays of
  // the same vertex records): the same records, in order.
  const sameEnds =
    sameRecords(before.vertices, after.vertices) &&
    before.edges.length === after.edges.length &&
    before.edges.every((e, i) => e.a === after.edges[i].a && e.b === after.edges[i].b);
  if (sameEnds) return remap;
  const whole = new Map<string, number>();
  const fromEnd = new Map<string, number[]>();
  after.edges.forEach((e, i) => {
    const a = pointKey(after, e.a),
      b = pointKey(after, e.b);
    if (a === null || b === null) return;
    if (!whole.has(`${a};${b}`)) whole.set(`${a};${b}`, i);
    const list = fromEnd.get(a) ?? [];
    list.push(i);
    fromEnd.set(a, list);
  });
  before.edges.forEach((e, n) => {
    const a = pointKey(before, e.a),
      b = pointKey(before, e.b);
    if (a === null || b === null) return;
    let m = whole.get(`${a};${b}`);
    // Split: the new record from the same first end along the old one's direction.
    if (m === undefined) m = (fromEnd.get(a) ?? []).find((i) => alongRecord(before, e, after, after.edges[i]));
    if (m !== undefined && m !== n) remap.set(n, m);
  });
  return remap;
}

// Whether record `piece` of `after` lies on record `whole` of `before`, from the same first end.
function alongRecord(before: Pick<Doc, "vertices">, whole: Doc["edges"][number], after: Pick<Doc, "vertices">, piece: Doc["edges"][number]): boolean {
  const a = before.vertices[whole.a],
    b = before.vertices[whole.b],
    c = after.vertices[piece.b];
  if (!a || !b || !c) return false;
  const ux = b.x - a.x,
    uy = b.y - a.y,
    vx = c.x - a.x,
    vy = c.y - a.y;
  const dot = ux * vx + uy * vy;
  return Math.abs(ux * vy - uy * vx) <= 1e-6 * (ux * ux + uy * uy) && dot > 0 && dot < ux * ux + uy * uy;
}

/** Old sector number -> new, for the sectors whose number changed. */
export function sectorRenumbering(before: Pick<Doc, "sectors" | "vertices">, after: Pick<Doc, "sectors" | "vertices">): Map<number, number> {
  const remap = new Map<number, number>();
  if (before.sectors === after.sectors) return remap;
  // The common case, kept cheap (a sector's properties edited): as many sectors, each the
  // same object or an edited one in its place.
  if (before.sectors.length === after.sectors.length) return remap;
  // Else each old sector by identity, then by its outline's points (an op that renumbers
  // vertices gives every sector a new object).
  const byObject = new Map<object, number>();
  const byOutline = new Map<string, number>();
  after.sectors.forEach((s, i) => {
    byObject.set(s, i);
    const key = outlineKey(after, s);
    if (!byOutline.has(key)) byOutline.set(key, i);
  });
  before.sectors.forEach((s, n) => {
    const m = byObject.get(s) ?? byOutline.get(outlineKey(before, s));
    if (m !== undefined && m !== n) remap.set(n, m);
  });
  return remap;
}

function outlineKey(doc: Pick<Doc, "vertices">, sector: Doc["sectors"][number]): string {
  const point = (v: number) => {
    const p = doc.vertices[v];
    return p ? `${p.x},${p.y}` : "?";
  };
  return sector.polygons.map((p) => [p.outer, ...p.holes].map((loop) => loop.map(point).join(" ")).join("|")).join("/");
}

/** `after` with its scripts' `edge N` and `sector N` renumbered as the command moved them; `after` itself when none moved. */
export function keepScriptReferences(before: Doc, after: LevelDocument): LevelDocument {
  if (!after.scripts?.length) return after;
  const edges = edgeRenumbering(before, after),
    sectors = sectorRenumbering(before, after);
  if (edges.size === 0 && sectors.size === 0) return after;
  let changed = false;
  const scripts = after.scripts.map((script) => {
    const source = renumberSource(script.source, { edge: edges, sector: sectors });
    if (source === script.source) return script;
    changed = true;
    return { ...script, source };
  });
  return changed ? { ...after, scripts } : after;
}

/** The source with each `edge N` and `sector N` (not `edge tag N`) renumbered; the rest as written. */
export function renumberSource(source: string, remap: { edge?: ReadonlyMap<number, number>; sector?: ReadonlyMap<number, number> }): string {
  const tokens = lex(source, "", []);
  let out = "",
    at = 0;
  for (let i = 0; i + 1 < tokens.length; i++) {
    const t = tokens[i],
      n = tokens[i + 1];
    const map = t.text === "edge" ? remap.edge : t.text === "sector" ? remap.sector : undefined;
    if (!map || !(t.kind === "keyword" || t.kind === "ident") || n.kind !== "number") continue;
    const next = map.get(n.value ?? -1);
    if (next === undefined) continue;
    out += source.slice(at, n.span.start) + String(next);
    at = n.span.end;
  }
  return at === 0 ? source : out + source.slice(at);
}
