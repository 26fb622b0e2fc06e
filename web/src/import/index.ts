// The Doom map importer: WAD (vanilla Doom, Hexen, UDMF) → level document.

export { importAllMaps, importMap, listMaps, thingTypeName, type ImportResult, type MapImport } from "./build";
export { parseUdmf, type UdmfDocument } from "./udmf";
export { isDoorOrLiftSpecial, type SpecialCount, type SpecialsReport } from "./specials";
export { WadError, type ImportWarning, type ImportWarningCode, type MapEntry, type MapFormat, type WadLump } from "./wad";
