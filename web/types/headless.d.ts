// Globals the headless layers may use beyond lib ES2022 and @types/node.
//
// level/, editor/ and sim/ (and the core wrapper they load) are checked with
// no DOM lib (their tsconfig.json extends ../../tsconfig.headless.json), so a
// file there that touches `document`, `window`, `Worker` or `HTMLElement`
// fails `npm run typecheck`. What they legitimately use and neither lib
// declares is the WebAssembly JavaScript API (Node and every browser thread
// have it), declared here: only the parts the code uses. Add a member here
// when headless code needs it; never add DOM types.

declare namespace WebAssembly {
  type ImportValue = ((...args: never[]) => unknown) | Memory | number;
  type Imports = Record<string, Record<string, ImportValue>>;
  type Exports = Record<string, unknown>;

  class Module {
    constructor(bytes: BufferSource);
  }

  class Memory {
    readonly buffer: ArrayBuffer;
    /** Grows by `delta` 64 KiB pages; returns the previous size in pages. */
    grow(delta: number): number;
  }

  class Instance {
    constructor(module: Module, imports?: Imports);
    readonly exports: Exports;
  }

  interface WebAssemblyInstantiatedSource {
    instance: Instance;
    module: Module;
  }

  function compile(bytes: BufferSource): Promise<Module>;
  function instantiate(bytes: BufferSource, imports?: Imports): Promise<WebAssemblyInstantiatedSource>;
  function instantiate(module: Module, imports?: Imports): Promise<Instance>;
}

/** Bytes as the WebAssembly API takes them. */
type BufferSource = ArrayBufferView | ArrayBuffer;
