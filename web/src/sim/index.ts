// The unit simulation of a level document (docs/units.md, "Units in documents").
export { Simulation, SimulationError, UnitState, STATE_STRIDE, StateField, type SimulationCounters, type SimulationOptions } from "./simulation";
