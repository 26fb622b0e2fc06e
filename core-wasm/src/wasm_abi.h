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

#include "ww/character.h"

typedef uint32_t U32;
typedef int32_t I32;
typedef double F64;
typedef uint32_t LEVEL;
typedef uint32_t WORLD;
typedef uint32_t UNIT;
typedef uint32_t GROUP;
typedef uint32_t PLAYER;
typedef uint32_t OUT;
typedef uint32_t BYTES;
typedef uint32_t POINTS;
typedef uint32_t UNITDEF;
typedef uint32_t GROUPDEF;
typedef uint32_t PLAYERDEF;
typedef uint32_t RECORDS;

// The glue's output records: the index of each number in a record, and the record's
// length (scripts/gen_abi.c gives them to TypeScript as StateField, CollisionField,
// CounterField, InfoField and PlayerField).
enum wwAbiStateField // f64 per unit, ww_world_get_states
{
	WW_STATE_X,
	WW_STATE_Y,
	WW_STATE_HEADING,
	WW_STATE_SPEED,
	WW_STATE_STATE,
	WW_STATE_SECTOR,
	WW_STATE_FLAGS,
	WW_STATE_HANDLE,
	WW_STATE_STRIDE
};
enum wwAbiCollisionField // i32 per record, ww_world_get_collisions
{
	WW_COLLISION_A,
	WW_COLLISION_B,
	WW_COLLISION_STATE,
	WW_COLLISION_COOPERATION,
	WW_COLLISION_IMMEDIATE,
	WW_COLLISION_TICKS_AHEAD,
	WW_COLLISION_STRIDE
};
enum wwAbiCounterField // f64, ww_world_counters
{
	WW_COUNTER_TICK,
	WW_COUNTER_UNITS,
	WW_COUNTER_PATHS_SOLVED,
	WW_COUNTER_PATHS_QUEUED,
	WW_COUNTER_COLLISIONS,
	WW_COUNTER_BLOCKED_MOVES,
	WW_COUNTER_REPATHS,
	WW_COUNTER_WORST_OVERLAP,
	WW_COUNTER_STRIDE
};
enum wwAbiInfoField // f64, ww_unit_get_info
{
	WW_INFO_ORDER_KIND,
	WW_INFO_ORDER_INDEX,
	WW_INFO_ORDER_COUNT,
	WW_INFO_CORNERS_LEFT,
	WW_INFO_GROUP,
	WW_INFO_GROUP_INDEX,
	WW_INFO_SLOT_X,
	WW_INFO_SLOT_Y,
	WW_INFO_STRIDE
};

enum wwAbiPlayerField // f64, ww_player_get_state
{
	WW_PLAYER_X,
	WW_PLAYER_Y,
	WW_PLAYER_FEET,
	WW_PLAYER_VERTICAL_SPEED,
	WW_PLAYER_YAW,
	WW_PLAYER_SECTOR,
	WW_PLAYER_ON_GROUND,
	WW_PLAYER_BLOCKED,
	WW_PLAYER_STRIDE
};

enum wwAbiMoverEventField // f64, ww_world_mover_events
{
	WW_MOVER_FIELD_SECTOR,
	WW_MOVER_FIELD_SURFACE,
	WW_MOVER_FIELD_KIND,
	WW_MOVER_FIELD_HEIGHT,
	WW_MOVER_FIELD_UNIT,
	WW_MOVER_FIELD_PLAYER,
	WW_MOVER_FIELD_STRIDE
};

enum wwAbiMovedSurfaceField // f64, ww_world_moved_surfaces
{
	WW_MOVED_SECTOR,
	WW_MOVED_SURFACE,
	WW_MOVED_HEIGHT,
	WW_MOVED_MOVING,
	WW_MOVED_STRIDE
};

enum wwAbiUnitCharacterField // f64, ww_world_unit_characters
{
	WW_UCHAR_UNIT,
	WW_UCHAR_MOVE,
	WW_UCHAR_BODIES, // 7 per wwCharacterPart: x, y, z (map units), qx, qy, qz, qw
	// Per wwCharacterPart its shape, in metres, as ww_move_shapes gives it (WW_BODY_SHAPE_STRIDE each).
	WW_UCHAR_SHAPES = WW_UCHAR_BODIES + 7 * WW_CHARACTER_BODY_COUNT,
	WW_UCHAR_STRIDE = WW_UCHAR_SHAPES + 9 * WW_CHARACTER_BODY_COUNT
};

enum wwAbiLitSectorField // f64, ww_world_lit_sectors
{
	WW_LIT_SECTOR,
	WW_LIT_LIGHT,
	WW_LIT_FADING,
	WW_LIT_STRIDE
};

#ifdef __wasm__
#define WW_PTR(p) ((void*)(uintptr_t)(p))
#define WW_ABI_EXPORT(name) __attribute__((export_name(#name)))
#else
extern uint8_t* wwAbiMemory;
#define WW_PTR(p) ((void*)(wwAbiMemory + (p)))
#define WW_ABI_EXPORT(name)
#endif

// f64 per record of ww_move_simulate's hits and ww_move_shapes (include/ww/move.h).
enum wwAbiMoveStrides
{
	WW_MOVE_HIT_STRIDE = 9,
	WW_BODY_SHAPE_STRIDE = 9
};
