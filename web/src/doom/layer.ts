// Resource WADs layered as Doom loads them (`-iwad BASE -file PWAD …`): one
// directory holding every file's lumps in load order, so every reader that
// takes the last lump of a name (PLAYPAL, PNAMES, TEXTURE1, a patch, a flat, a
// sprite frame) gets the PWAD's over the IWAD's, and a PWAD's flats and sprites
// between their markers join the IWAD's. No DOM: the texture worker, the
// thing browser and the tests use it alike.

import { readWad, WadError } from "../import/wad";
import { writeWad, type Lump } from "./wadFile";

/**
 * One WAD whose directory is each file's directory in turn (`files` base
 * first). One file comes back as it is. A lump whose bounds run past its file
 * is kept with the bytes that are there, so the readers still name it in their
 * problems. Throws a WadError naming the file (by its place and `names`) that
 * is not a WAD.
 */
export function layerWads(files: readonly Uint8Array[], names: readonly string[] = []): Uint8Array {
  if (files.length === 1) return files[0];
  const lumps: Lump[] = [];
  files.forEach((bytes, i) => {
    let wad;
    try {
      wad = readWad(bytes);
    } catch (error) {
      if (!(error instanceof WadError)) throw error;
      throw new WadError(`${names[i] ?? `resource ${i + 1}`}: ${error.message}`, error.lump, error.offset);
    }
    for (const lump of wad.lumps) {
      const start = Math.min(Math.max(0, lump.offset), bytes.length);
      const end = Math.min(bytes.length, start + Math.max(0, lump.size));
      lumps.push({ name: lump.name, data: bytes.subarray(start, end) });
    }
  });
  return writeWad(lumps, "PWAD");
}
