// The types of the ABI table (src/wasm_abi.def) and the one way the glue turns an
// ABI pointer into a C pointer. Included by src/wasm_api.c, scripts/gen_abi.c and
// bench/run_scenario.c only.
//
// In wasm a pointer is an offset into linear memory. The native scenario runner
// compiles the same glue with WW_ABI_NATIVE_MEMORY: a pointer is then an offset into
// the runner's own byte array (wwAbiMemory), so a recorded call is replayed through
// exactly the code wasm ran.
#pragma once

#include <stdint.h>

typedef uint32_t U32;
typedef int32_t I32;
typedef double F64;
typedef uint32_t LEVEL;
typedef uint32_t WORLD;
typedef uint32_t UNIT;
typedef uint32_t GROUP;
typedef uint32_t OUT;
typedef uint32_t BYTES;
typedef uint32_t POINTS;
typedef uint32_t UNITDEF;
typedef uint32_t GROUPDEF;
typedef uint32_t RECORDS;

#ifdef __wasm__
#define WW_PTR(p) ((void*)(uintptr_t)(p))
#define WW_ABI_EXPORT(name) __attribute__((export_name(#name)))
#else
extern uint8_t* wwAbiMemory;
#define WW_PTR(p) ((void*)(wwAbiMemory + (p)))
#define WW_ABI_EXPORT(name)
#endif
