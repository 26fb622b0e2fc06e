// Parsing UDMF maps (TEXTMAP lump): a small scanner and parser for the UDMF 1.1
// grammar (global assignments and blocks of `key = value;`, // and /* */ comments),
// turned into the same RawMap records as the binary formats.

import {
  WadError,
  mapLumpBytes,
  type ImportWarning,
  type MapEntry,
  type RawLinedef,
  type RawMap,
  type RawSector,
  type RawSidedef,
  type RawThing,
  type RecordKind,
} from "./wad";

export type UdmfValue = number | string | boolean;

export interface UdmfBlock {
  type: string;
  /** 1-based line of the block's name in the TEXTMAP. */
  line: number;
  /** Character (= byte) offset of the block's name in the TEXTMAP. */
  offset: number;
  fields: Map<string, UdmfValue>;
}

export interface UdmfDocument {
  globals: Map<string, UdmfValue>;
  blocks: UdmfBlock[];
}

const enum Char {
  Tab = 9,
  Newline = 10,
  Return = 13,
  Space = 32,
  Quote = 34,
  Plus = 43,
  Minus = 45,
  Dot = 46,
  Slash = 47,
  Star = 42,
  Zero = 48,
  Nine = 57,
  Semicolon = 59,
  Equals = 61,
  Backslash = 92,
  Underscore = 95,
  OpenBrace = 123,
  CloseBrace = 125,
}

function isIdentifierStart(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === Char.Underscore;
}

function isIdentifierPart(c: number): boolean {
  return isIdentifierStart(c) || (c >= Char.Zero && c <= Char.Nine);
}

/**
 * Parses TEXTMAP text. `describe` names the lump for error messages, e.g. "TEXTMAP (map MAP01)";
 * `baseOffset` is the lump's byte offset in the file. Throws WadError on a syntax error.
 */
export function parseUdmf(text: string, describe = "TEXTMAP", baseOffset = 0): UdmfDocument {
  let pos = 0;
  let line = 1;
  const length = text.length;

  const fail = (what: string, at = pos): never => {
    let errorLine = 1;
    for (let i = 0; i < at && i < length; i++) if (text.charCodeAt(i) === Char.Newline) errorLine++;
    const found = at >= length ? "the end of the text" : JSON.stringify(text.slice(at, at + 12));
    throw new WadError(`${describe} line ${errorLine} (byte offset ${baseOffset + at}): expected ${what}, found ${found}.`, "TEXTMAP", baseOffset + at);
  };

  /** Skips whitespace and comments, counting lines. */
  const skip = (): void => {
    while (pos < length) {
      const c = text.charCodeAt(pos);
      if (c === Char.Newline) {
        line++;
        pos++;
      } else if (c === Char.Space || c === Char.Tab || c === Char.Return) {
        pos++;
      } else if (c === Char.Slash && text.charCodeAt(pos + 1) === Char.Slash) {
        while (pos < length && text.charCodeAt(pos) !== Char.Newline) pos++;
      } else if (c === Char.Slash && text.charCodeAt(pos + 1) === Char.Star) {
        const start = pos;
        pos += 2;
        while (pos < length && !(text.charCodeAt(pos) === Char.Star && text.charCodeAt(pos + 1) === Char.Slash)) {
          if (text.charCodeAt(pos) === Char.Newline) line++;
          pos++;
        }
        if (pos >= length) fail("the end */ of the comment that starts here", start);
        pos += 2;
      } else {
        return;
      }
    }
  };

  const identifier = (): string => {
    const start = pos;
    if (!isIdentifierStart(text.charCodeAt(pos))) fail("a name");
    while (pos < length && isIdentifierPart(text.charCodeAt(pos))) pos++;
    return text.slice(start, pos).toLowerCase();
  };

  const value = (): UdmfValue => {
    const c = text.charCodeAt(pos);
    if (c === Char.Quote) {
      pos++;
      let result = "";
      let chunkStart = pos;
      while (pos < length) {
        const d = text.charCodeAt(pos);
        if (d === Char.Quote) break;
        if (d === Char.Newline) line++;
        if (d === Char.Backslash) {
          result += text.slice(chunkStart, pos) + text.charAt(pos + 1);
          pos += 2;
          chunkStart = pos;
          continue;
        }
        pos++;
      }
      if (pos >= length) fail("a closing quote");
      result += text.slice(chunkStart, pos);
      pos++;
      return result;
    }
    if (c === Char.Plus || c === Char.Minus || c === Char.Dot || (c >= Char.Zero && c <= Char.Nine)) {
      const start = pos;
      pos++;
      while (pos < length) {
        const d = text.charCodeAt(pos);
        if (isIdentifierPart(d) || d === Char.Dot || ((d === Char.Plus || d === Char.Minus) && (text.charCodeAt(pos - 1) | 32) === 101) /* e */) pos++;
        else break;
      }
      const token = text.slice(start, pos);
      const parsed = /^[+-]?0x/i.test(token) ? parseInt(token, 16) : Number(token);
      if (!Number.isFinite(parsed)) fail("a number", start);
      return parsed;
    }
    if (isIdentifierStart(c)) {
      const start = pos;
      const word = identifier();
      if (word === "true") return true;
      if (word === "false") return false;
      fail('a value (number, "string", true or false)', start);
    }
    return fail('a value (number, "string", true or false)');
  };

  const expect = (code: number, what: string): void => {
    skip();
    if (text.charCodeAt(pos) !== code) fail(what);
    pos++;
  };

  const globals = new Map<string, UdmfValue>();
  const blocks: UdmfBlock[] = [];
  for (;;) {
    skip();
    if (pos >= length) break;
    const nameLine = line;
    const nameOffset = pos;
    const name = identifier();
    skip();
    const c = text.charCodeAt(pos);
    if (c === Char.Equals) {
      pos++;
      skip();
      globals.set(name, value());
      expect(Char.Semicolon, "';' after the value");
    } else if (c === Char.OpenBrace) {
      pos++;
      const fields = new Map<string, UdmfValue>();
      for (;;) {
        skip();
        if (pos >= length) fail(`'}' closing the ${name} block that starts on line ${nameLine}`);
        if (text.charCodeAt(pos) === Char.CloseBrace) {
          pos++;
          break;
        }
        const key = identifier();
        expect(Char.Equals, `'=' after ${key}`);
        skip();
        fields.set(key, value());
        expect(Char.Semicolon, "';' after the value");
      }
      blocks.push({ type: name, line: nameLine, offset: baseOffset + nameOffset, fields });
    } else {
      fail(`'=' or '{' after ${name}`);
    }
  }
  return { globals, blocks };
}

/** Namespaces whose linedefs use Doom-style specials, with the tag in arg0 (as ZDoom translates them). */
const TRANSLATED_NAMESPACES = new Set(["doom", "heretic", "strife"]);

const LINE_FLAG_FIELDS: Array<[string, number]> = [
  ["blocking", 1],
  ["blockmonsters", 2],
  ["twosided", 4],
  ["dontpegtop", 8],
  ["dontpegbottom", 16],
  ["secret", 32],
  ["blocksound", 64],
  ["dontdraw", 128],
  ["mapped", 256],
  ["passuse", 512],
  ["repeatspecial", 512],
];

/** Hexen activation types (flag bits 10-12), from the UDMF booleans. */
const LINE_ACTIVATION_FIELDS: Array<[string, number]> = [
  ["playeruse", 1],
  ["monstercross", 2],
  ["impact", 3],
  ["playerpush", 4],
  ["missilecross", 5],
];

/** Rebuilds Doom thing flag bits from the UDMF booleans. */
function thingFlags(fields: Map<string, UdmfValue>): number {
  let flags = 0;
  if (fields.get("skill1") === true || fields.get("skill2") === true) flags |= 1;
  if (fields.get("skill3") === true) flags |= 2;
  if (fields.get("skill4") === true || fields.get("skill5") === true) flags |= 4;
  if (fields.get("ambush") === true) flags |= 8;
  if (fields.get("single") !== true) flags |= 16;
  if (fields.get("dm") !== true) flags |= 32;
  if (fields.get("coop") !== true) flags |= 64;
  if (fields.get("friend") === true) flags |= 128;
  return flags;
}

/** Parses a UDMF map's TEXTMAP into RawMap records. */
export function parseUdmfMap(bytes: Uint8Array, map: MapEntry): RawMap {
  const data = mapLumpBytes(bytes, map, "TEXTMAP");
  const lump = map.lumps.get("TEXTMAP")!;
  // latin1 keeps one character per byte, so character offsets are byte offsets.
  const text = new TextDecoder("latin1").decode(data);
  const parsed = parseUdmf(text, `TEXTMAP (map ${map.name})`, lump.offset);
  const warnings: ImportWarning[] = [];
  const namespace = String(parsed.globals.get("namespace") ?? "").toLowerCase();
  const translated = TRANSLATED_NAMESPACES.has(namespace);

  const vertexBlocks: UdmfBlock[] = [];
  const lineBlocks: UdmfBlock[] = [];
  const sideBlocks: UdmfBlock[] = [];
  const sectorBlocks: UdmfBlock[] = [];
  const thingBlocks: UdmfBlock[] = [];
  const unknown = new Map<string, UdmfBlock>();
  for (const block of parsed.blocks) {
    switch (block.type) {
      case "vertex":
        vertexBlocks.push(block);
        break;
      case "linedef":
        lineBlocks.push(block);
        break;
      case "sidedef":
        sideBlocks.push(block);
        break;
      case "sector":
        sectorBlocks.push(block);
        break;
      case "thing":
        thingBlocks.push(block);
        break;
      default:
        if (!unknown.has(block.type)) unknown.set(block.type, block);
    }
  }
  for (const block of unknown.values()) {
    warnings.push({
      code: "unknown-udmf-block",
      severity: "info",
      lump: "TEXTMAP",
      line: block.line,
      offset: block.offset,
      message: `TEXTMAP (map ${map.name}) line ${block.line}: blocks of type "${block.type}" are not imported.`,
    });
  }

  let nonIntegral = 0;
  let firstNonIntegral: UdmfBlock | undefined;
  const number = (block: UdmfBlock, key: string, fallback: number): number => {
    const v = block.fields.get(key);
    if (v === undefined) return fallback;
    if (typeof v !== "number") {
      warnings.push({
        code: "bad-udmf-value",
        severity: "warning",
        lump: "TEXTMAP",
        line: block.line,
        offset: block.offset,
        message: `TEXTMAP (map ${map.name}) line ${block.line}: ${block.type}.${key} should be a number, ` + `found ${JSON.stringify(v)}; using ${fallback}.`,
      });
      return fallback;
    }
    return v;
  };
  const integer = (block: UdmfBlock, key: string, fallback: number): number => {
    const v = number(block, key, fallback);
    if (Number.isInteger(v)) return v;
    nonIntegral++;
    firstNonIntegral ??= block;
    return Math.round(v);
  };
  const text8 = (block: UdmfBlock, key: string, fallback: string): string => {
    const v = block.fields.get(key);
    return typeof v === "string" ? v.toUpperCase() : fallback;
  };

  const vertexX = new Float64Array(vertexBlocks.length);
  const vertexY = new Float64Array(vertexBlocks.length);
  vertexBlocks.forEach((b, i) => {
    vertexX[i] = integer(b, "x", 0);
    vertexY[i] = integer(b, "y", 0);
  });

  const linedefs: RawLinedef[] = lineBlocks.map((b) => {
    let flags = 0;
    for (const [key, bit] of LINE_FLAG_FIELDS) if (b.fields.get(key) === true) flags |= bit;
    if (!translated) {
      for (const [key, activation] of LINE_ACTIVATION_FIELDS) {
        if (b.fields.get(key) === true) {
          flags |= activation << 10;
          break;
        }
      }
    }
    const args = [0, 1, 2, 3, 4].map((k) => integer(b, `arg${k}`, 0));
    const record: RawLinedef = {
      v1: integer(b, "v1", -1),
      v2: integer(b, "v2", -1),
      flags,
      special: integer(b, "special", 0),
      tag: translated ? args[0] : 0,
      front: integer(b, "sidefront", -1),
      back: integer(b, "sideback", -1),
    };
    if (!translated) record.args = args;
    return record;
  });

  const sidedefs: RawSidedef[] = sideBlocks.map((b) => ({
    offsetX: integer(b, "offsetx", 0),
    offsetY: integer(b, "offsety", 0),
    upper: text8(b, "texturetop", "-"),
    lower: text8(b, "texturebottom", "-"),
    middle: text8(b, "texturemiddle", "-"),
    sector: integer(b, "sector", -1),
  }));

  const sectors: RawSector[] = sectorBlocks.map((b) => ({
    floor: integer(b, "heightfloor", 0),
    ceiling: integer(b, "heightceiling", 0),
    floorFlat: text8(b, "texturefloor", "-"),
    ceilingFlat: text8(b, "textureceiling", "-"),
    light: integer(b, "lightlevel", 160),
    special: integer(b, "special", 0),
    tag: Math.max(0, integer(b, "id", 0)),
  }));

  const things: RawThing[] = thingBlocks.map((b) => ({
    x: integer(b, "x", 0),
    y: integer(b, "y", 0),
    angle: integer(b, "angle", 0),
    type: integer(b, "type", 0),
    flags: thingFlags(b.fields),
  }));

  if (nonIntegral > 0 && firstNonIntegral) {
    warnings.push({
      code: "non-integer-coordinate",
      severity: "warning",
      lump: "TEXTMAP",
      line: firstNonIntegral.line,
      offset: firstNonIntegral.offset,
      message:
        `TEXTMAP (map ${map.name}): ${nonIntegral} value(s) were not whole numbers and were rounded ` +
        `to the nearest map unit (the first is in the ${firstNonIntegral.type} on line ${firstNonIntegral.line}).`,
    });
  }

  const byKind: Record<RecordKind, UdmfBlock[]> = {
    vertex: vertexBlocks,
    linedef: lineBlocks,
    sidedef: sideBlocks,
    sector: sectorBlocks,
    thing: thingBlocks,
  };
  return {
    name: map.name,
    format: "udmf",
    vertexX,
    vertexY,
    linedefs,
    sidedefs,
    sectors,
    things,
    place(kind, index) {
      const block = byKind[kind][index];
      return block ? { lump: "TEXTMAP", offset: block.offset, line: block.line } : { lump: "TEXTMAP" };
    },
    warnings,
  };
}
