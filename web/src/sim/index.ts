// The unit simulation of a level document (docs/units.md, "Units in documents").
export {
  Simulation,
  SimulationError,
  UnitState,
  STATE_STRIDE,
  StateField,
  type SimulationCounters,
  type SimulationOptions,
  type ScriptLogEntry,
  type ScriptStats,
} from "./simulation";
