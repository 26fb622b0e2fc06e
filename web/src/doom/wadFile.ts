// Writing a WAD file: the 12-byte header, the lumps, then the directory.

export interface Lump {
  /** At most 8 characters (upper case in WADs). */
  name: string;
  data: Uint8Array;
}

/** A PWAD (or IWAD) holding `lumps` in order. */
export function writeWad(lumps: Lump[], kind: "PWAD" | "IWAD" = "PWAD"): Uint8Array {
  const dataBytes = lumps.reduce((sum, lump) => sum + lump.data.length, 0);
  const directoryOffset = 12 + dataBytes;
  const out = new Uint8Array(directoryOffset + 16 * lumps.length);
  const view = new DataView(out.buffer);
  for (let i = 0; i < 4; i++) out[i] = kind.charCodeAt(i);
  view.setInt32(4, lumps.length, true);
  view.setInt32(8, directoryOffset, true);
  let offset = 12;
  lumps.forEach((lump, i) => {
    out.set(lump.data, offset);
    const entry = directoryOffset + 16 * i;
    view.setInt32(entry, lump.data.length === 0 ? 0 : offset, true);
    view.setInt32(entry + 4, lump.data.length, true);
    writeName(out, entry + 8, lump.name);
    offset += lump.data.length;
  });
  return out;
}

/** An 8-byte NUL-padded name (upper-cased, as Doom compares names). */
export function writeName(out: Uint8Array, at: number, name: string): void {
  const upper = name.toUpperCase();
  for (let i = 0; i < 8; i++) out[at + i] = i < upper.length ? upper.charCodeAt(i) & 0xff : 0;
}
