// Typed wrapper over the wasm core. The same code runs in a browser Web Worker
// and in Node (CLI, tests, bench): the caller supplies the module bytes.
// The exports, their signatures and the shared constants are generated from the
// table core-wasm/src/wasm_abi.def (abi.generated.ts); only web/src/core/ uses them
// raw: the rest of the code goes through Core, CoreLevel and CoreWorld (world.ts).

import type { LevelPatch } from "../level/pack";
import { ABI, GroupDefLayout, LocateMethod, PlayerDefLayout, UnitDefLayout, type AbiType, type RawExports } from "./abi.generated";

export { LocateMethod };

/** One call of an export that changes state (kind STATE in the table), as `Core.recording` reports it. */
export interface RecordedCall {
  /** Index in the ABI table (core-wasm/src/wasm_abi.def). */
  id: number;
  name: string;
  result: number;
  /** Numbers, or for an input pointer the bytes it pointed at (null pointers stay 0). */
  args: (number | Uint8Array)[];
}

/** Bytes an input pointer of `type` points at, given the argument after it; undefined for other types. */
function pointeeSize(type: AbiType, next: number | undefined): number | undefined {
  if (type === "BYTES") return next;
  if (type === "POINTS") return 16 * (next ?? 0);
  if (type === "UNITDEF") return UnitDefLayout.size;
  if (type === "GROUPDEF") return GroupDefLayout.size;
  if (type === "PLAYERDEF") return PlayerDefLayout.size;
  return undefined;
}

/** The core refused a blob; `code` is a wwLoadError (docs/compiled-level.md). */
export class CoreLoadError extends Error {
  constructor(
    readonly code: number,
    message: string,
  ) {
    super(message);
    this.name = "CoreLoadError";
  }
}

/** The core called its abort hook: a bug in the core, reported with its message. */
export class CoreAbortError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "CoreAbortError";
  }
}

export interface NearestWall {
  distance: number;
  x: number;
  y: number;
  edge: number;
}

/** A first-person walker's size and gravity (walk mode). */
export interface WalkerDef {
  /** Kept this far from walls, map units. */
  radius: number;
  /** Cannot enter a space lower than this, map units. */
  height: number;
  /** Highest step it climbs, map units. */
  stepHeight: number;
  /** Map units per second squared. */
  gravity: number;
}

export const DEFAULT_WALKER: WalkerDef = { radius: 16, height: 56, stepHeight: 24, gravity: 1225 };

/** The walker's state, kept by the caller between steps so level edits apply at once. */
export interface WalkerState {
  x: number;
  y: number;
  /** Height of the feet, map units. */
  feet: number;
  /** Map units per second, up positive. */
  verticalSpeed: number;
  /** Sector under the walker after the step, -1 outside every sector. */
  sector: number;
  onGround: boolean;
}

export interface LevelStats {
  gridWidth: number;
  gridHeight: number;
  cellSize: number;
  mixedCells: number;
  cellEdgeEntries: number;
  heapBytes: number;
  /** Grid rows the last patch rebuilt (gridHeight when it rebuilt the whole grid). */
  patchRows: number;
  /** Patches since the load that rebuilt the whole grid. */
  patchFullRebuilds: number;
}

const decoder = new TextDecoder();

export class Core {
  private scratchPtr = 0;
  private scratchSize = 0;
  /** Host log lines from the core, newest last (bounded). */
  readonly log: string[] = [];

  private constructor(private readonly exports: RawExports) {}

  /** Instantiates the core once from wasm bytes or a compiled module. */
  static async create(source: BufferSource | WebAssembly.Module): Promise<Core> {
    let core: Core | undefined;
    const readString = (ptr: number, len: number) => decoder.decode(new Uint8Array(core!.exports.memory.buffer, ptr, len));
    const imports = {
      env: {
        ww_host_log(ptr: number, len: number) {
          const line = readString(ptr, len);
          core!.log.push(line);
          if (core!.log.length > 200) core!.log.shift();
        },
        ww_host_abort(ptr: number, len: number) {
          throw new CoreAbortError(readString(ptr, len));
        },
      },
    };
    const instance =
      source instanceof WebAssembly.Module ? await WebAssembly.instantiate(source, imports) : (await WebAssembly.instantiate(source, imports)).instance;
    core = new Core(instance.exports as unknown as RawExports);
    return core;
  }

  /**
   * This core's instance seen through a recorder: every STATE export it calls is
   * reported to `onCall` after it returns, input pointers as the bytes they held
   * (so the native runner can replay the calls by table id). The other exports pass
   * through unrecorded.
   */
  recording(onCall: (call: RecordedCall) => void): Core {
    const real = this.exports;
    const target = real as unknown as Record<string, (...args: number[]) => number>;
    const wrapped: Record<string, unknown> = {};
    Object.defineProperty(wrapped, "memory", { get: () => real.memory, enumerable: true });
    ABI.forEach((entry, id) => {
      const fn = target[entry.name];
      if (entry.kind !== "STATE") {
        wrapped[entry.name] = fn;
        return;
      }
      wrapped[entry.name] = (...args: number[]) => {
        const shown = args.map((arg, i): number | Uint8Array => {
          const type = entry.params[i].type;
          if (type === "RECORDS") throw new CoreAbortError(`${entry.name} cannot be recorded (its records have no size in the ABI table)`);
          const size = pointeeSize(type, args[i + 1]);
          if (size === undefined || arg === 0) return arg;
          return new Uint8Array(real.memory.buffer, arg, size).slice();
        });
        const result = fn(...args);
        onCall({ id, name: entry.name, result: result ?? 0, args: shown });
        return result;
      };
    });
    const core = new Core(wrapped as unknown as RawExports);
    return core;
  }

  buildId(): string {
    return this.cString(this.exports.ww_build_id());
  }

  /**
   * Loads a compiled level blob (from packLevel). Throws CoreLoadError on a bad blob.
   * `cellsPerEdge` sizes the point-location grid (default 12): fewer cells build
   * faster and answer slower, which suits a level reloaded on every edit.
   */
  loadLevel(blob: Uint8Array, options: { cellsPerEdge?: number } = {}): CoreLevel {
    const e = this.exports;
    const ptr = e.ww_alloc(Math.max(1, blob.byteLength));
    if (ptr === 0) throw new CoreLoadError(13, `out of memory copying a ${blob.byteLength}-byte level into the core`);
    new Uint8Array(e.memory.buffer, ptr, blob.byteLength).set(blob);
    const handle = e.ww_level_load(ptr, blob.byteLength, options.cellsPerEdge ?? 0);
    e.ww_free(ptr);
    if (handle === 0) {
      throw new CoreLoadError(e.ww_last_error_code(), this.cString(e.ww_last_error_message()));
    }
    return new CoreLevel(this, handle);
  }

  /** A reusable batch of points living in wasm memory, so large queries copy nothing. */
  createPointBatch(capacity: number): PointBatch {
    return new PointBatch(this, capacity);
  }

  /** Highest number of heap bytes the core has held at once. */
  memoryPeak(): number {
    return this.exports.ww_memory_peak() >>> 0;
  }

  memoryInUse(): number {
    return this.exports.ww_memory_in_use() >>> 0;
  }

  /** Size of the core's whole linear memory (heap, stack and data), bytes. */
  linearMemoryBytes(): number {
    return this.exports.memory.buffer.byteLength;
  }

  /** Executes a trap inside the core; only for testing crash capture. */
  debugTrap(): void {
    this.exports.ww_debug_trap();
  }

  /** The raw exports, for web/src/core/ only (a test keeps every other folder off them). */
  raw(): RawExports {
    return this.exports;
  }

  /** @internal A scratch area in wasm memory of at least `bytes` bytes (8-aligned). */
  scratch(bytes: number): number {
    if (bytes > this.scratchSize) {
      if (this.scratchPtr) this.exports.ww_free(this.scratchPtr);
      const size = Math.max(bytes, 4096);
      this.scratchPtr = this.exports.ww_alloc(size);
      if (this.scratchPtr === 0) {
        this.scratchSize = 0;
        throw new CoreAbortError(`the core could not allocate ${size} bytes of scratch memory`);
      }
      this.scratchSize = size;
    }
    return this.scratchPtr;
  }

  /** @internal The message of the last refused load or patch. */
  lastErrorMessage(): string {
    return this.cString(this.exports.ww_last_error_message());
  }

  private cString(ptr: number): string {
    const bytes = new Uint8Array(this.exports.memory.buffer);
    let end = ptr;
    while (end < bytes.length && bytes[end] !== 0) end++;
    return decoder.decode(bytes.subarray(ptr, end));
  }
}

/**
 * Points and answers in wasm memory: fill `points()` (x0, y0, x1, y1, ...), call
 * `locate`, read `results()`. The views are re-created when wasm memory grows.
 */
export class PointBatch {
  private readonly ptr: number;
  private buffer: ArrayBuffer | undefined;
  private pointsView!: Float64Array;
  private resultsView!: Int32Array;

  constructor(
    private readonly core: Core,
    readonly capacity: number,
  ) {
    this.ptr = core.raw().ww_alloc(capacity * 20);
    if (this.ptr === 0) throw new CoreAbortError(`the core could not allocate a batch of ${capacity} points`);
  }

  private views(): void {
    const buffer = this.core.raw().memory.buffer;
    if (buffer === this.buffer) return;
    this.buffer = buffer;
    this.pointsView = new Float64Array(buffer, this.ptr, this.capacity * 2);
    this.resultsView = new Int32Array(buffer, this.ptr + this.capacity * 16, this.capacity);
  }

  points(): Float64Array {
    this.views();
    return this.pointsView;
  }

  results(): Int32Array {
    this.views();
    return this.resultsView;
  }

  /** Locates the first `count` points in `level`; answers land in `results()`. */
  locate(level: CoreLevel, count = this.capacity): void {
    const n = Math.min(count, this.capacity);
    this.core.raw().ww_level_sector_at_batch(level.handle, this.ptr, n, this.ptr + this.capacity * 16);
  }

  free(): void {
    this.core.raw().ww_free(this.ptr);
  }
}

/** A level loaded into the core. Views over wasm memory are re-created per call, since memory may grow. */
export class CoreLevel {
  private destroyed = false;

  constructor(
    private readonly core: Core,
    readonly handle: number,
  ) {}

  get sectorCount(): number {
    return this.core.raw().ww_level_sector_count(this.handle);
  }

  /** Index of the sector containing (x, y), or -1. */
  sectorAt(x: number, y: number): number {
    return this.core.raw().ww_level_sector_at(this.handle, x, y);
  }

  sectorAtMethod(x: number, y: number, method: LocateMethod): number {
    return this.core.raw().ww_level_sector_at_method(this.handle, x, y, method);
  }

  /**
   * Locates many points at once: `xy` holds x0, y0, x1, y1, ... Answers go to
   * `out` (allocated if absent). Points are copied in chunks through scratch memory.
   */
  sectorAtBatch(xy: Float64Array, out: Int32Array = new Int32Array(xy.length >> 1)): Int32Array {
    const e = this.core.raw();
    const count = xy.length >> 1;
    const chunk = 1 << 16;
    const ptr = this.core.scratch(chunk * 16 + chunk * 4);
    for (let start = 0; start < count; start += chunk) {
      const n = Math.min(chunk, count - start);
      new Float64Array(e.memory.buffer, ptr, n * 2).set(xy.subarray(start * 2, start * 2 + n * 2));
      const outPtr = ptr + chunk * 16;
      e.ww_level_sector_at_batch(this.handle, ptr, n, outPtr);
      out.set(new Int32Array(e.memory.buffer, outPtr, n), start);
    }
    return out;
  }

  /** Nearest wall of `sector` to (x, y), or undefined when the sector has no walls. */
  nearestWall(x: number, y: number, sector: number): NearestWall | undefined {
    const e = this.core.raw();
    const ptr = this.core.scratch(32);
    if (!e.ww_level_nearest_wall(this.handle, x, y, sector, ptr)) return undefined;
    const v = new Float64Array(e.memory.buffer, ptr, 4);
    return { distance: v[0], x: v[1], y: v[2], edge: v[3] };
  }

  /** Moves a circle of `radius` from (x, y) by (dx, dy), kept at arm's length from walls, sliding along them. */
  slide(x: number, y: number, dx: number, dy: number, radius: number): { x: number; y: number; sector: number } {
    const e = this.core.raw();
    const ptr = this.core.scratch(24);
    e.ww_level_slide(this.handle, x, y, dx, dy, radius, ptr);
    const v = new Float64Array(e.memory.buffer, ptr, 3);
    return { x: v[0], y: v[1], sector: v[2] };
  }

  /** Moves a walker by (dx, dy) map units over dt seconds; the core decides walls, steps, falls. */
  walk(state: WalkerState, dx: number, dy: number, dt: number, def: WalkerDef = DEFAULT_WALKER): WalkerState {
    const e = this.core.raw();
    const ptr = this.core.scratch(80);
    const io = new Float64Array(e.memory.buffer, ptr, 10);
    io.set([state.x, state.y, state.feet, state.verticalSpeed, state.sector, state.onGround ? 1 : 0, def.radius, def.height, def.stepHeight, def.gravity]);
    if (!e.ww_level_walk(this.handle, ptr, ptr + 48, dx, dy, dt)) throw new RangeError("walk: invalid walker, move or time step");
    const v = new Float64Array(e.memory.buffer, ptr, 6);
    return { x: v[0], y: v[1], feet: v[2], verticalSpeed: v[3], sector: v[4], onGround: v[5] !== 0 };
  }

  stats(): LevelStats {
    const e = this.core.raw();
    const ptr = this.core.scratch(32);
    e.ww_level_stats(this.handle, ptr);
    const v = new Uint32Array(e.memory.buffer, ptr, 8);
    return {
      gridWidth: v[0],
      gridHeight: v[1],
      cellSize: v[2],
      mixedCells: v[3],
      cellEdgeEntries: v[4],
      heapBytes: v[5],
      patchRows: v[6],
      patchFullRebuilds: v[7],
    };
  }

  /**
   * Applies a patch from LevelPacker in place (wwLevel_Patch): afterwards the level
   * answers exactly as a fresh load of the patched blob at the same cellsPerEdge.
   * Throws CoreLoadError (the loader's codes and messages) and leaves the level
   * unchanged when a record is bad.
   */
  patch(patch: LevelPatch): void {
    if (patch.sectors.length % 4 || patch.edges.length % 2 || patch.vertices.length % 3) {
      throw new RangeError("a level patch holds whole records: 4 numbers per sector, 2 per edge, 3 per vertex");
    }
    const e = this.core.raw();
    const bytes = 4 * (patch.sectors.length + patch.edges.length + patch.vertices.length);
    const ptr = this.core.scratch(bytes + 8);
    const sectorsPtr = ptr;
    const edgesPtr = sectorsPtr + 4 * patch.sectors.length;
    const verticesPtr = edgesPtr + 4 * patch.edges.length;
    new Int32Array(e.memory.buffer, sectorsPtr, patch.sectors.length).set(patch.sectors);
    new Uint32Array(e.memory.buffer, edgesPtr, patch.edges.length).set(patch.edges);
    new Int32Array(e.memory.buffer, verticesPtr, patch.vertices.length).set(patch.vertices);
    const code = e.ww_level_patch(this.handle, sectorsPtr, patch.sectors.length / 4, edgesPtr, patch.edges.length / 2, verticesPtr, patch.vertices.length / 3);
    if (code !== 0) throw new CoreLoadError(code, this.core.lastErrorMessage());
  }

  /** wwLevel_Hash as 16 hex digits: equal for a patched level and a fresh load of the same blob. */
  hash(): string {
    const e = this.core.raw();
    const hex = (n: number) => (n >>> 0).toString(16).padStart(8, "0");
    return hex(e.ww_level_hash_hi(this.handle)) + hex(e.ww_level_hash_lo(this.handle));
  }

  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.core.raw().ww_level_destroy(this.handle);
  }
}
