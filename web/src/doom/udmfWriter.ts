// TEXTMAP (UDMF 1.1) for an exported map. Namespace "doom" (the tag in arg0, as
// ZDoom translates it) unless an edge has Hexen-style arguments: then "zdoom".
// No ZNODES: UDMF engines (GZDoom, dsda-doom) build their own nodes.

import type { LevelDocument } from "../level/types";
import type { DoomMap } from "./export";

const LINE_FLAGS: Array<[number, string]> = [
  [1, "blocking"],
  [2, "blockmonsters"],
  [4, "twosided"],
  [8, "dontpegtop"],
  [16, "dontpegbottom"],
  [32, "secret"],
  [64, "blocksound"],
  [128, "dontdraw"],
  [256, "mapped"],
];
const ACTIVATIONS = ["", "playeruse", "monstercross", "impact", "playerpush", "missilecross"];

function quote(text: string): string {
  return `"${text.replace(/\\/g, "\\\\").replace(/"/g, '\\"')}"`;
}

export function writeTextmap(doc: LevelDocument, map: DoomMap): Uint8Array {
  const hexen = map.lines.some((l) => l.args !== undefined);
  const out: string[] = [`namespace = ${quote(hexen ? "zdoom" : "doom")};`, ""];
  const block = (type: string, index: number, fields: Array<[string, string | number | boolean | undefined]>) => {
    out.push(`${type} // ${index}`, "{");
    for (const [key, value] of fields) {
      if (value === undefined || value === false) continue;
      out.push(`${key} = ${typeof value === "string" ? quote(value) : String(value)};`);
    }
    out.push("}", "");
  };
  map.things.forEach((t, i) => {
    const f = t.flags;
    block("thing", i, [
      ["x", t.x],
      ["y", t.y],
      ["angle", t.angle],
      ["type", t.type],
      ["skill1", (f & 1) !== 0],
      ["skill2", (f & 1) !== 0],
      ["skill3", (f & 2) !== 0],
      ["skill4", (f & 4) !== 0],
      ["skill5", (f & 4) !== 0],
      ["ambush", (f & 8) !== 0],
      ["single", (f & 16) === 0],
      ["dm", (f & 32) === 0],
      ["coop", (f & 64) === 0],
      ["friend", (f & 128) !== 0],
    ]);
  });
  doc.vertices.forEach((v, i) =>
    block("vertex", i, [
      ["x", v.x],
      ["y", v.y],
    ]),
  );
  map.lines.forEach((line, i) => {
    const fields: Array<[string, string | number | boolean | undefined]> = [
      ["v1", line.v1],
      ["v2", line.v2],
      ["sidefront", map.sideOf[i * 2]],
      ["sideback", map.sideOf[i * 2 + 1] >= 0 ? map.sideOf[i * 2 + 1] : undefined],
      ["special", line.special || undefined],
    ];
    for (const [bit, name] of LINE_FLAGS) fields.push([name, (line.flags & bit) !== 0]);
    fields.push([hexen ? "repeatspecial" : "passuse", (line.flags & 512) !== 0]);
    if (hexen) {
      const activation = (line.flags >> 10) & 7;
      if (activation > 0 && activation < ACTIVATIONS.length) fields.push([ACTIVATIONS[activation], true]);
      (line.args ?? [0, 0, 0, 0, 0]).forEach((a, k) => fields.push([`arg${k}`, a || undefined]));
    } else {
      fields.push(["arg0", line.tag || undefined]);
    }
    block("linedef", i, fields);
  });
  map.sides.forEach((s, i) => {
    const t = map.textures[i];
    block("sidedef", i, [
      ["sector", s.sector],
      ["offsetx", s.side?.offsetX || undefined],
      ["offsety", s.side?.offsetY || undefined],
      ["texturetop", t.upper !== "-" ? t.upper : undefined],
      ["texturemiddle", t.middle !== "-" ? t.middle : undefined],
      ["texturebottom", t.lower !== "-" ? t.lower : undefined],
    ]);
  });
  doc.sectors.forEach((s, i) =>
    block("sector", i, [
      ["heightfloor", s.floor],
      ["heightceiling", s.ceiling],
      ["texturefloor", map.floorFlats[i]],
      ["textureceiling", map.ceilingFlats[i]],
      ["lightlevel", s.light],
      ["special", s.special || undefined],
      ["id", s.tag || undefined],
    ]),
  );
  return new TextEncoder().encode(out.join("\n"));
}
