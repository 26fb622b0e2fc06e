// A scenario: the exact sequence of core calls a Simulation made, as a text file the
// native runner (core-wasm/bench/run_scenario.c) replays through the same C glue, so
// "same document and seed, same state hash natively and in wasm" is checked for real
// documents. The calls are not rebuilt from the document here: the recorder is a
// Core (Core.recording) that reports every call of an export that changes state, so
// the construction logic exists once (web/src/sim/simulation.ts) and the calls are
// named by the ABI table (core-wasm/src/wasm_abi.def).
//
// Format (one record per line, numbers in JavaScript's shortest round-trip form,
// "-0" kept; an input pointer is written as the bytes it pointed at, "#hex"):
//   wrightwood-scenario 2
//   call TABLE_ID NAME RESULT ARG ARG ...
// Record from a fresh core: the runner compares handles as numbers.
import type { Core, RecordedCall } from "../../web/src/core/core";

function number(n: number): string {
  return Object.is(n, -0) ? "-0" : String(n);
}

function argument(arg: number | Uint8Array): string {
  return typeof arg === "number" ? number(arg) : `#${Buffer.from(arg.buffer, arg.byteOffset, arg.byteLength).toString("hex")}`;
}

export class ScenarioRecorder {
  private readonly lines: string[] = ["wrightwood-scenario 2"];
  /** Pass this Core to Simulation.create: every call it makes that changes state is written down. */
  readonly core: Core;

  constructor(real: Core) {
    this.core = real.recording((call: RecordedCall) => {
      this.lines.push(`call ${call.id} ${call.name} ${number(call.result)} ${call.args.map(argument).join(" ")}`.trimEnd());
    });
  }

  /** The scenario so far. */
  text(): string {
    return this.lines.join("\n") + "\n";
  }
}
