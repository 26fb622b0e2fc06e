// The core's Doom node builder (core-wasm/include/ww/nodes.h, ABI ww_nodes_build):
// from a map's vertices and linedefs, the lumps a vanilla engine needs to play it.

import type { Core } from "./core";

/** A linedef for the node builder: sectors of its sides, -1 for no side. */
export interface NodeLine {
  v1: number;
  v2: number;
  frontSector: number;
  backSector: number;
}

export interface NodeInput {
  /** Whole map units, -32768..32767 (VERTEXES). */
  vertices: { x: number; y: number }[];
  lines: NodeLine[];
  sectorCount: number;
  /** Candidate partition lines tried per node; 0 or absent: the core's default (32). */
  candidates?: number;
  /** Cost of one split in units of seg imbalance; 0 or absent: the core's default (8). */
  splitCost?: number;
}

/** The built lumps, in WAD layout, and what the build did. */
export interface NodeLumps {
  /** The input vertices, then the split ones. */
  VERTEXES: Uint8Array;
  SEGS: Uint8Array;
  SSECTORS: Uint8Array;
  NODES: Uint8Array;
  BLOCKMAP: Uint8Array;
  /** All zero (no sector is hidden from another). */
  REJECT: Uint8Array;
  vertexCount: number;
  splitVertexCount: number;
  segCount: number;
  subsectorCount: number;
  nodeCount: number;
  splits: number;
  /** Seg classifications the build did (its work measure, capped at 2^32 - 1). */
  work: number;
}

/** The core could not build nodes for the map; the message says what and where. */
export class NodeBuildError extends Error {
  constructor(
    readonly code: number,
    message: string,
  ) {
    super(message);
    this.name = "NodeBuildError";
  }
}

const decoder = new TextDecoder();

/** Builds SEGS, SSECTORS, NODES, BLOCKMAP and REJECT in the core. Throws NodeBuildError. */
export function buildNodes(core: Core, input: NodeInput): NodeLumps {
  const e = core.raw();
  const size = 20 + input.vertices.length * 8 + input.lines.length * 16;
  const ptr = core.scratch(size);
  const words = new Int32Array(e.memory.buffer, ptr, size / 4);
  words[0] = input.vertices.length;
  words[1] = input.lines.length;
  words[2] = input.sectorCount;
  words[3] = input.candidates ?? 0;
  words[4] = input.splitCost ?? 0;
  let at = 5;
  for (const v of input.vertices) {
    words[at++] = v.x;
    words[at++] = v.y;
  }
  for (const line of input.lines) {
    words[at++] = line.v1;
    words[at++] = line.v2;
    words[at++] = line.frontSector;
    words[at++] = line.backSector;
  }
  const answer = e.ww_nodes_build(ptr, size);
  if (answer === 0) throw new NodeBuildError(4, "the core ran out of memory building nodes");
  try {
    const head = new DataView(e.memory.buffer, answer, 8);
    const code = head.getUint32(0, true);
    const total = head.getUint32(4, true);
    const bytes = new Uint8Array(e.memory.buffer, answer, total).slice();
    if (code !== 0) {
      let end = 8;
      while (end < bytes.length && bytes[end] !== 0) end++;
      throw new NodeBuildError(code, decoder.decode(bytes.subarray(8, end)));
    }
    const view = new DataView(bytes.buffer);
    const field = (i: number) => view.getUint32(8 + 4 * i, true);
    const [vertexCount, inputVertexCount, segCount, subsectorCount, nodeCount, blockmapWords, rejectBytes, splits, work] = [0, 1, 2, 3, 4, 5, 6, 7, 8].map(
      field,
    );
    const sizes = [vertexCount * 4, segCount * 12, subsectorCount * 4, nodeCount * 28, blockmapWords * 2];
    let offset = 8 + 9 * 4;
    const lumps = sizes.map((n) => {
      const lump = bytes.subarray(offset, offset + n);
      offset += n;
      return lump;
    });
    return {
      VERTEXES: lumps[0],
      SEGS: lumps[1],
      SSECTORS: lumps[2],
      NODES: lumps[3],
      BLOCKMAP: lumps[4],
      REJECT: new Uint8Array(rejectBytes),
      vertexCount,
      splitVertexCount: vertexCount - inputVertexCount,
      segCount,
      subsectorCount,
      nodeCount,
      splits,
      work,
    };
  } finally {
    e.ww_free(answer);
  }
}
