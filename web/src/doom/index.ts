// Saving levels as Doom WADs: the export, the demo writer (for tests and players).

export { exportWad, ExportError, mapNameFor, type ExportOptions, type ExportReport, type ExportResult, type FitProblem, type WadFormat } from "./export";
export { writeDemo, mapNumbers, type DemoOptions } from "./demo";
export { writeWad, type Lump } from "./wadFile";
