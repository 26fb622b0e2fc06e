// A vanilla Doom demo (.lmp, version 1.9): a 13-byte header, one 4-byte ticcmd per
// tic for player 1, and the 0x80 end marker. Engines replay it with -playdemo or
// time it with -timedemo.

export interface DemoOptions {
  /** The map, "MAPxx" (Doom II) or "ExMy" (Doom). */
  map: string;
  /** Tics of input (35 per second). */
  tics: number;
  /** 0 (I'm too young to die) to 4 (Nightmare!); default 2. */
  skill?: number;
  /** Forward move per tic, -127..127; 25 walks, 50 runs (default 25). */
  forward?: number;
  /** Turn per tic in the high byte of the angle (signed); default 0. */
  turn?: number;
  /** Start without monsters; default false. */
  noMonsters?: boolean;
}

const DEMO_VERSION_1_9 = 109;
const DEMO_END = 0x80;

/** Episode and map numbers of a map name; throws for a name that is neither form. */
export function mapNumbers(map: string): { episode: number; map: number } {
  const upper = map.toUpperCase();
  const doom2 = /^MAP(\d\d)$/.exec(upper);
  if (doom2) return { episode: 1, map: Number(doom2[1]) };
  const doom1 = /^E(\d)M(\d)$/.exec(upper);
  if (doom1) return { episode: Number(doom1[1]), map: Number(doom1[2]) };
  throw new RangeError(`a demo needs a map named MAPxx or ExMy, not "${map}"`);
}

export function writeDemo(options: DemoOptions): Uint8Array {
  const { episode, map } = mapNumbers(options.map);
  if (!Number.isInteger(options.tics) || options.tics < 1) throw new RangeError(`a demo needs at least one tic, not ${options.tics}`);
  const forward = options.forward ?? 25;
  const out = new Uint8Array(13 + 4 * options.tics + 1);
  out.set([DEMO_VERSION_1_9, options.skill ?? 2, episode, map, 0, 0, 0, options.noMonsters ? 1 : 0, 0, 1, 0, 0, 0]);
  for (let tic = 0; tic < options.tics; tic++) {
    const at = 13 + 4 * tic;
    out[at] = forward & 0xff; // forwardmove (signed char)
    out[at + 1] = 0; // sidemove
    out[at + 2] = (options.turn ?? 0) & 0xff; // angleturn >> 8
    out[at + 3] = 0; // buttons
  }
  out[out.length - 1] = DEMO_END;
  return out;
}
