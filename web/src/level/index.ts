// The level document module: types, validation, migration, loading, packing.

export * from "./types";
export { sameLoops, sameRecords, sameVertices } from "./compare";
export { revalidateProperties, validateLevel, validateGeometry, VALIDATION_WORK_BUDGET, type ValidationOptions, type ValidationResult } from "./validate";
export { hasErrors, PROBLEM_SEVERITY, PROBLEMS_PER_CODE, sectorLabel, sectorsLabel } from "./problems";
export { derivePortals, sectorLoops, loopPath, loopEdges, edgeKey, edgeRecordIndex, PairIndex, type LoopRef, type LoopEdges } from "./topology";
export { migrateLevel, MIGRATIONS, LevelMigrationError, type MigrationStep } from "./migrate";
export { loadLevel, lineColumn } from "./load";
export { packLevel, packedSize, packedCounts, patchBuffers, LevelPacker, type LevelPatch, type PackedCounts, type PackedLevel } from "./pack";
export * from "./geometry";
export { createEmptyLevel, createRoomLevel, createGridLevel } from "./create";
