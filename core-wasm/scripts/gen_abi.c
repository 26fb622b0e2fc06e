// Prints the ABI as JSON for scripts/gen-abi.mjs: the export table (src/wasm_abi.def),
// the constants and enums of the public headers, and the layouts and defaults of the
// definition structs that cross the ABI. Compiled for wasm32-wasi, the target of
// core.wasm, so offsetof and sizeof give the layout the core reads; the defaults are
// the core's own wwDefault...Def() values.
#include "ww/level.h"
#include "ww/light.h"
#include "ww/move.h"
#include "ww/mover.h"
#include "ww/script.h"
#include "ww/world.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "script_core.h"
#include "wasm_abi.h"

typedef struct Export
{
	const char *name, *kind, *result, *params, *doc;
} Export;

static const Export g_exports[] = {
#define WW_ABI(name, kind, result, params, doc) { #name, #kind, #result, #params, doc },
#include "wasm_abi.def"
#undef WW_ABI
};

typedef struct Named
{
	const char* group; // enum or constant set, as TypeScript names it
	const char* name;
	double value;
} Named;

static const Named g_named[] = {
	{ "Limits", "maxWorlds", WW_MAX_WORLDS },
	{ "Limits", "maxUnits", WW_MAX_UNITS },
	{ "Limits", "maxGroups", WW_MAX_GROUPS },
	{ "Limits", "maxOrderPoints", WW_MAX_ORDER_POINTS },
	{ "Limits", "maxPathPoints", WW_MAX_PATH_POINTS },
	{ "Limits", "maxFormationSlots", WW_MAX_FORMATION_SLOTS },
	{ "Limits", "predictionCount", WW_PREDICTION_COUNT },
	{ "Limits", "predictionInterval", WW_PREDICTION_INTERVAL },
	{ "UnitState", "Idle", WW_UNIT_IDLE },
	{ "UnitState", "WaitingForPath", WW_UNIT_WAITING_FOR_PATH },
	{ "UnitState", "Moving", WW_UNIT_MOVING },
	{ "UnitState", "IncrementWaypoint", WW_UNIT_INCREMENT_WAYPOINT },
	{ "UnitState", "ReachedGoal", WW_UNIT_REACHED_GOAL },
	{ "UnitState", "Holding", WW_UNIT_HOLDING },
	{ "UnitState", "PathFailed", WW_UNIT_PATH_FAILED },
	{ "UnitFlag", "MovingOut", WW_UNIT_FLAG_MOVING_OUT },
	{ "UnitFlag", "Paused", WW_UNIT_FLAG_PAUSED },
	{ "UnitFlag", "Slowed", WW_UNIT_FLAG_SLOWED },
	{ "UnitFlag", "Avoiding", WW_UNIT_FLAG_AVOIDING },
	{ "UnitFlag", "Waiting", WW_UNIT_FLAG_WAITING },
	{ "UnitFlag", "InFormation", WW_UNIT_FLAG_IN_FORMATION },
	{ "UnitFlag", "Returning", WW_UNIT_FLAG_RETURNING },
	{ "UnitFlag", "Escaping", WW_UNIT_FLAG_ESCAPING },
	{ "PatrolMode", "Loop", WW_PATROL_LOOP },
	{ "PatrolMode", "PingPong", WW_PATROL_PING_PONG },
	{ "CollisionState", "Unresolved", WW_COLLISION_UNRESOLVED },
	{ "CollisionState", "Resolving", WW_COLLISION_RESOLVING },
	{ "CollisionState", "Resolved", WW_COLLISION_RESOLVED },
	{ "Cooperation", "None", WW_COOP_NONE },
	{ "Cooperation", "BothStopped", WW_COOP_BOTH_STOPPED },
	{ "Cooperation", "AskMove", WW_COOP_ASK_MOVE },
	{ "Cooperation", "Avoid", WW_COOP_AVOID },
	{ "Cooperation", "Push", WW_COOP_PUSH },
	{ "Cooperation", "Repath", WW_COOP_REPATH },
	{ "Cooperation", "Pause", WW_COOP_PAUSE },
	{ "Cooperation", "Slow", WW_COOP_SLOW },
	{ "FormationShape", "None", WW_FORMATION_NONE },
	{ "FormationShape", "Line", WW_FORMATION_LINE },
	{ "FormationShape", "Box", WW_FORMATION_BOX },
	{ "FormationShape", "Wedge", WW_FORMATION_WEDGE },
	{ "FormationShape", "Custom", WW_FORMATION_CUSTOM },
	{ "GroupMode", "Idle", WW_GROUP_IDLE },
	{ "GroupMode", "WaitingForPath", WW_GROUP_WAITING_FOR_PATH },
	{ "GroupMode", "Formed", WW_GROUP_FORMED },
	{ "GroupMode", "Broken", WW_GROUP_BROKEN },
	{ "GroupMode", "Arrived", WW_GROUP_ARRIVED },
	{ "GroupMode", "Failed", WW_GROUP_FAILED },
	{ "RestoreError", "Ok", WW_RESTORE_OK },
	{ "RestoreError", "Truncated", WW_RESTORE_TRUNCATED },
	{ "RestoreError", "BadMagic", WW_RESTORE_BAD_MAGIC },
	{ "RestoreError", "BadVersion", WW_RESTORE_BAD_VERSION },
	{ "RestoreError", "BadValue", WW_RESTORE_BAD_VALUE },
	{ "RestoreError", "OutOfMemory", WW_RESTORE_OUT_OF_MEMORY },
	{ "RestoreError", "BadWorld", WW_RESTORE_BAD_WORLD },
	{ "LocateMethod", "Indexed", WW_LOCATE_INDEXED },
	{ "LocateMethod", "BruteCrossing", WW_LOCATE_BRUTE_CROSSING },
	{ "LocateMethod", "BruteQuadrant", WW_LOCATE_BRUTE_QUADRANT },
	{ "LoadError", "OutOfMemory", WW_LOAD_OUT_OF_MEMORY },
	{ "StateField", "X", WW_STATE_X },
	{ "StateField", "Y", WW_STATE_Y },
	{ "StateField", "Heading", WW_STATE_HEADING },
	{ "StateField", "Speed", WW_STATE_SPEED },
	{ "StateField", "State", WW_STATE_STATE },
	{ "StateField", "Sector", WW_STATE_SECTOR },
	{ "StateField", "Flags", WW_STATE_FLAGS },
	{ "StateField", "Handle", WW_STATE_HANDLE },
	{ "CollisionField", "A", WW_COLLISION_A },
	{ "CollisionField", "B", WW_COLLISION_B },
	{ "CollisionField", "State", WW_COLLISION_STATE },
	{ "CollisionField", "Cooperation", WW_COLLISION_COOPERATION },
	{ "CollisionField", "Immediate", WW_COLLISION_IMMEDIATE },
	{ "CollisionField", "TicksAhead", WW_COLLISION_TICKS_AHEAD },
	{ "CounterField", "Tick", WW_COUNTER_TICK },
	{ "CounterField", "Units", WW_COUNTER_UNITS },
	{ "CounterField", "PathsSolved", WW_COUNTER_PATHS_SOLVED },
	{ "CounterField", "PathsQueued", WW_COUNTER_PATHS_QUEUED },
	{ "CounterField", "Collisions", WW_COUNTER_COLLISIONS },
	{ "CounterField", "BlockedMoves", WW_COUNTER_BLOCKED_MOVES },
	{ "CounterField", "Repaths", WW_COUNTER_REPATHS },
	{ "CounterField", "WorstOverlap", WW_COUNTER_WORST_OVERLAP },
	{ "InfoField", "OrderKind", WW_INFO_ORDER_KIND },
	{ "InfoField", "OrderIndex", WW_INFO_ORDER_INDEX },
	{ "InfoField", "OrderCount", WW_INFO_ORDER_COUNT },
	{ "InfoField", "CornersLeft", WW_INFO_CORNERS_LEFT },
	{ "InfoField", "Group", WW_INFO_GROUP },
	{ "InfoField", "GroupIndex", WW_INFO_GROUP_INDEX },
	{ "InfoField", "SlotX", WW_INFO_SLOT_X },
	{ "InfoField", "SlotY", WW_INFO_SLOT_Y },
	{ "Strides", "state", WW_STATE_STRIDE },
	{ "Strides", "collision", WW_COLLISION_STRIDE },
	{ "Strides", "counter", WW_COUNTER_STRIDE },
	{ "PlayerField", "X", WW_PLAYER_X },
	{ "PlayerField", "Y", WW_PLAYER_Y },
	{ "PlayerField", "Feet", WW_PLAYER_FEET },
	{ "PlayerField", "VerticalSpeed", WW_PLAYER_VERTICAL_SPEED },
	{ "PlayerField", "Yaw", WW_PLAYER_YAW },
	{ "PlayerField", "Sector", WW_PLAYER_SECTOR },
	{ "PlayerField", "OnGround", WW_PLAYER_ON_GROUND },
	{ "PlayerField", "Blocked", WW_PLAYER_BLOCKED },
	{ "Strides", "info", WW_INFO_STRIDE },
	{ "Strides", "player", WW_PLAYER_STRIDE },
	{ "MoverMode", "Reverse", WW_MOVER_REVERSE },
	{ "MoverMode", "Wait", WW_MOVER_WAIT },
	{ "MoverMode", "Crush", WW_MOVER_CRUSH },
	{ "Surface", "Floor", WW_SURFACE_FLOOR },
	{ "Surface", "Ceiling", WW_SURFACE_CEILING },
	{ "MoverEventKind", "Reached", WW_MOVER_EVENT_REACHED },
	{ "MoverEventKind", "Stopped", WW_MOVER_EVENT_STOPPED },
	{ "MoverEventKind", "Reversed", WW_MOVER_EVENT_REVERSED },
	{ "MoverEventKind", "Blocked", WW_MOVER_EVENT_BLOCKED },
	{ "MoverEventKind", "Crushed", WW_MOVER_EVENT_CRUSHED },
	{ "MoverEventField", "Sector", WW_MOVER_FIELD_SECTOR },
	{ "MoverEventField", "Surface", WW_MOVER_FIELD_SURFACE },
	{ "MoverEventField", "Kind", WW_MOVER_FIELD_KIND },
	{ "MoverEventField", "Height", WW_MOVER_FIELD_HEIGHT },
	{ "MoverEventField", "Unit", WW_MOVER_FIELD_UNIT },
	{ "MoverEventField", "Player", WW_MOVER_FIELD_PLAYER },
	{ "MovedSurfaceField", "Sector", WW_MOVED_SECTOR },
	{ "MovedSurfaceField", "Surface", WW_MOVED_SURFACE },
	{ "MovedSurfaceField", "Height", WW_MOVED_HEIGHT },
	{ "MovedSurfaceField", "Moving", WW_MOVED_MOVING },
	{ "Strides", "moverEvent", WW_MOVER_FIELD_STRIDE },
	{ "Strides", "movedSurface", WW_MOVED_STRIDE },
	{ "LitSectorField", "Sector", WW_LIT_SECTOR },
	{ "LitSectorField", "Light", WW_LIT_LIGHT },
	{ "LitSectorField", "Fading", WW_LIT_FADING },
	{ "Strides", "litSector", WW_LIT_STRIDE },
	{ "UnitCharacterField", "Unit", WW_UCHAR_UNIT },
	{ "UnitCharacterField", "Move", WW_UCHAR_MOVE },
	{ "UnitCharacterField", "Bodies", WW_UCHAR_BODIES },
	{ "UnitCharacterField", "Shapes", WW_UCHAR_SHAPES },
	{ "Strides", "unitCharacter", WW_UCHAR_STRIDE },
	{ "Limits", "mapUnitsPerMetre", WW_MAP_UNITS_PER_METRE },
	{ "Limits", "worldMoves", WW_WORLD_MOVES },
	{ "Limits", "moveNameMax", WW_MOVE_NAME_MAX },
	{ "Limits", "maxLight", WW_MAX_LIGHT },
	{ "Limits", "maxLightFadeTicks", WW_MAX_LIGHT_FADE_TICKS },
	{ "Limits", "scriptSpawnedTag", WW_SCRIPT_SPAWNED_TAG },
	{ "Limits", "maxScriptSpawned", WW_SCRIPT_MAX_SPAWNED },
	{ "HandlerKind", "Start", WW_HANDLER_START },
	{ "HandlerKind", "Enter", WW_HANDLER_ENTER },
	{ "HandlerKind", "Leave", WW_HANDLER_LEAVE },
	{ "HandlerKind", "Timer", WW_HANDLER_TIMER },
	{ "HandlerKind", "Event", WW_HANDLER_EVENT },
	{ "HandlerKind", "Use", WW_HANDLER_USE },
	{ "HandlerKind", "Cross", WW_HANDLER_CROSS },
	{ "HandlerKind", "Arrive", WW_HANDLER_ARRIVE },
	{ "HandlerKind", "Fail", WW_HANDLER_FAIL },
	{ "HandlerKind", "Hit", WW_HANDLER_HIT },
	{ "Limits", "maxMoverSpeed", WW_MAX_MOVER_SPEED },
	{ "Strides", "moveFrame", WW_MOVE_FRAME_STRIDE },
	{ "Strides", "moveHit", WW_MOVE_HIT_STRIDE },
	{ "Strides", "bodyShape", WW_BODY_SHAPE_STRIDE },
	{ "MoveFrameField", "Bodies", WW_MOVE_FRAME_BODIES },
	{ "MoveFrameField", "Opponent", WW_MOVE_FRAME_OPPONENT },
	{ "MoveFrameField", "Tip", WW_MOVE_FRAME_TIP },
	{ "MoveFrameField", "TipSpeed", WW_MOVE_FRAME_TIP_SPEED },
	{ "MoveFrameField", "Grip", WW_MOVE_FRAME_GRIP },
	{ "MoveFrameField", "Targets", WW_MOVE_FRAME_TARGETS },
	{ "MoveFrameField", "Effort", WW_MOVE_FRAME_EFFORT },
	{ "MoveFrameField", "Strength", WW_MOVE_FRAME_STRENGTH },
	{ "MoveFrameField", "CenterOfMass", WW_MOVE_FRAME_COM },
	{ "MoveFrameField", "Intent", WW_MOVE_FRAME_INTENT },
	{ "MoveFrameField", "PastLimit", WW_MOVE_FRAME_PAST_LIMIT },
	{ "MoveTrack", "RightHand", WW_MOVE_TRACK_RIGHT_HAND },
	{ "MoveTrack", "LeftHand", WW_MOVE_TRACK_LEFT_HAND },
	{ "MoveTrack", "SwordTip", WW_MOVE_TRACK_SWORD_TIP },
	{ "MoveTrack", "Strength", WW_MOVE_TRACK_STRENGTH },
	{ "Ease", "Linear", WW_EASE_LINEAR },
	{ "Ease", "In", WW_EASE_IN },
	{ "Ease", "Out", WW_EASE_OUT },
	{ "Ease", "InOut", WW_EASE_IN_OUT },
	{ "Ease", "Hold", WW_EASE_HOLD },
	{ "MoveError", "Ok", WW_MOVE_OK },
	{ "MoveError", "Truncated", WW_MOVE_TRUNCATED },
	{ "MoveError", "BadFormat", WW_MOVE_BAD_FORMAT },
	{ "MoveError", "BadValue", WW_MOVE_BAD_VALUE },
	{ "MoveError", "BadOrder", WW_MOVE_BAD_ORDER },
	{ "MoveWord", "Format", WW_MOVE_WORD_FORMAT },
	{ "MoveWord", "Duration", WW_MOVE_WORD_DURATION },
	{ "MoveWord", "Height", WW_MOVE_WORD_HEIGHT },
	{ "MoveWord", "Mass", WW_MOVE_WORD_MASS },
	{ "MoveWord", "Strength", WW_MOVE_WORD_STRENGTH },
	{ "MoveWord", "SwordMass", WW_MOVE_WORD_SWORD_MASS },
	{ "MoveWord", "SwordLength", WW_MOVE_WORD_SWORD_LENGTH },
	{ "MoveWord", "TwoHanded", WW_MOVE_WORD_TWO_HANDED },
	{ "MoveWord", "KeyCount", WW_MOVE_WORD_KEY_COUNT },
	{ "MoveWord", "HeaderWords", WW_MOVE_HEADER_WORDS },
	{ "MoveKeyWord", "Track", WW_MOVE_KEY_TRACK },
	{ "MoveKeyWord", "Time", WW_MOVE_KEY_TIME },
	{ "MoveKeyWord", "X", WW_MOVE_KEY_X },
	{ "MoveKeyWord", "Y", WW_MOVE_KEY_Y },
	{ "MoveKeyWord", "Z", WW_MOVE_KEY_Z },
	{ "MoveKeyWord", "Ease", WW_MOVE_KEY_EASE },
	{ "MoveKeyWord", "Words", WW_MOVE_KEY_WORDS },
	{ "MoveLimits", "format", WW_MOVE_FORMAT },
	{ "MoveLimits", "maxKeys", WW_MOVE_MAX_KEYS },
	{ "MoveLimits", "maxDuration", WW_MOVE_MAX_DURATION },
	{ "MoveLimits", "maxReach", WW_MOVE_MAX_REACH },
	{ "MoveLimits", "maxStrength", WW_MOVE_MAX_STRENGTH },
	{ "MoveLimits", "maxLead", WW_MOVE_MAX_LEAD },
	{ "CharacterPart", "Pelvis", WW_CHAR_PELVIS },
	{ "CharacterPart", "Spine", WW_CHAR_SPINE },
	{ "CharacterPart", "Chest", WW_CHAR_CHEST },
	{ "CharacterPart", "Head", WW_CHAR_HEAD },
	{ "CharacterPart", "UpperArmR", WW_CHAR_UPPER_ARM_R },
	{ "CharacterPart", "ForearmR", WW_CHAR_FOREARM_R },
	{ "CharacterPart", "HandR", WW_CHAR_HAND_R },
	{ "CharacterPart", "UpperArmL", WW_CHAR_UPPER_ARM_L },
	{ "CharacterPart", "ForearmL", WW_CHAR_FOREARM_L },
	{ "CharacterPart", "HandL", WW_CHAR_HAND_L },
	{ "CharacterPart", "ThighR", WW_CHAR_THIGH_R },
	{ "CharacterPart", "ShinR", WW_CHAR_SHIN_R },
	{ "CharacterPart", "FootR", WW_CHAR_FOOT_R },
	{ "CharacterPart", "ThighL", WW_CHAR_THIGH_L },
	{ "CharacterPart", "ShinL", WW_CHAR_SHIN_L },
	{ "CharacterPart", "FootL", WW_CHAR_FOOT_L },
	{ "CharacterPart", "Sword", WW_CHAR_SWORD },
	{ "CharacterPart", "Count", WW_CHARACTER_BODY_COUNT },
	{ "CharacterJoint", "Spine", WW_CHARJ_SPINE },
	{ "CharacterJoint", "Chest", WW_CHARJ_CHEST },
	{ "CharacterJoint", "Neck", WW_CHARJ_NECK },
	{ "CharacterJoint", "ShoulderR", WW_CHARJ_SHOULDER_R },
	{ "CharacterJoint", "ElbowR", WW_CHARJ_ELBOW_R },
	{ "CharacterJoint", "WristR", WW_CHARJ_WRIST_R },
	{ "CharacterJoint", "ShoulderL", WW_CHARJ_SHOULDER_L },
	{ "CharacterJoint", "ElbowL", WW_CHARJ_ELBOW_L },
	{ "CharacterJoint", "WristL", WW_CHARJ_WRIST_L },
	{ "CharacterJoint", "HipR", WW_CHARJ_HIP_R },
	{ "CharacterJoint", "KneeR", WW_CHARJ_KNEE_R },
	{ "CharacterJoint", "AnkleR", WW_CHARJ_ANKLE_R },
	{ "CharacterJoint", "HipL", WW_CHARJ_HIP_L },
	{ "CharacterJoint", "KneeL", WW_CHARJ_KNEE_L },
	{ "CharacterJoint", "AnkleL", WW_CHARJ_ANKLE_L },
	{ "CharacterJoint", "Count", WW_CHARACTER_JOINT_COUNT },
	{ "ShapeType", "Capsule", WW_SHAPE_CAPSULE },
	{ "ShapeType", "Box", WW_SHAPE_BOX },
};

typedef struct Field
{
	const char* structName; // as TypeScript names it
	const char* name;
	size_t offset, size;
	const char* type; // f64, i32, u32, u16
} Field;

#define FIELD(S, tsStruct, tsName, member, type) { tsStruct, tsName, offsetof(S, member), sizeof(((S*)0)->member), type }

static const Field g_fields[] = {
	FIELD(wwUnitDef, "UnitDef", "x", position.x, "f64"),
	FIELD(wwUnitDef, "UnitDef", "y", position.y, "f64"),
	FIELD(wwUnitDef, "UnitDef", "heading", heading, "f64"),
	FIELD(wwUnitDef, "UnitDef", "hardRadius", hardRadius, "f64"),
	FIELD(wwUnitDef, "UnitDef", "softRadius", softRadius, "f64"),
	FIELD(wwUnitDef, "UnitDef", "height", height, "f64"),
	FIELD(wwUnitDef, "UnitDef", "stepHeight", stepHeight, "f64"),
	FIELD(wwUnitDef, "UnitDef", "maxSpeed", maxSpeed, "f64"),
	FIELD(wwUnitDef, "UnitDef", "acceleration", acceleration, "f64"),
	FIELD(wwUnitDef, "UnitDef", "deceleration", deceleration, "f64"),
	FIELD(wwUnitDef, "UnitDef", "turnRate", turnRate, "f64"),
	FIELD(wwUnitDef, "UnitDef", "turnRadius", turnRadius, "f64"),
	FIELD(wwUnitDef, "UnitDef", "arriveDistance", arriveDistance, "f64"),
	FIELD(wwUnitDef, "UnitDef", "priority", priority, "i32"),
	FIELD(wwUnitDef, "UnitDef", "groupIndex1", group.index1, "u16"),
	FIELD(wwUnitDef, "UnitDef", "groupGeneration", group.generation, "u16"),
	FIELD(wwUnitDef, "UnitDef", "userTag", userTag, "u32"),
	FIELD(wwGroupDef, "GroupDef", "shape", shape, "u32"),
	FIELD(wwGroupDef, "GroupDef", "spacing", spacing, "f64"),
	FIELD(wwGroupDef, "GroupDef", "turnRate", turnRate, "f64"),
	FIELD(wwGroupDef, "GroupDef", "facing", facing, "f64"),
	FIELD(wwGroupDef, "GroupDef", "slotCount", slotCount, "u32"),
	FIELD(wwPlayerDef, "PlayerDef", "x", position.x, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "y", position.y, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "feet", feet, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "yaw", yaw, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "maxSpeed", maxSpeed, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "radius", walker.radius, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "height", walker.height, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "stepHeight", walker.stepHeight, "f64"),
	FIELD(wwPlayerDef, "PlayerDef", "gravity", walker.gravity, "f64"),
	// Not passed as a struct (a move's header carries these words); here for the defaults.
	FIELD(wwCharacterDef, "CharacterDef", "height", height, "f64"),
	FIELD(wwCharacterDef, "CharacterDef", "mass", mass, "f64"),
	FIELD(wwCharacterDef, "CharacterDef", "strength", strength, "f64"),
	FIELD(wwCharacterDef, "CharacterDef", "swordMass", swordMass, "f64"),
	FIELD(wwCharacterDef, "CharacterDef", "swordLength", swordLength, "f64"),
};

static void ww_String(const char* s)
{
	putchar('"');
	for (; *s; ++s)
	{
		if (*s == '"' || *s == '\\')
			printf("\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			printf("\\u%04x", *s);
		else
			putchar(*s);
	}
	putchar('"');
}

// A field's value in a default struct, as a JSON number.
static void ww_Value(const uint8_t* record, const Field* f)
{
	const uint8_t* p = record + f->offset;
	if (strcmp(f->type, "f64") == 0)
	{
		double v;
		memcpy(&v, p, 8);
		printf("%.17g", v);
	}
	else if (strcmp(f->type, "i32") == 0)
	{
		int32_t v;
		memcpy(&v, p, 4);
		printf("%d", (int)v);
	}
	else if (strcmp(f->type, "u32") == 0)
	{
		uint32_t v;
		memcpy(&v, p, 4);
		printf("%u", (unsigned)v);
	}
	else
	{
		uint16_t v;
		memcpy(&v, p, 2);
		printf("%u", (unsigned)v);
	}
}

static void ww_Struct(const char* name, size_t size, const void* defaults)
{
	printf("\"%s\":{\"size\":%zu,\"fields\":[", name, size);
	const char* sep = "";
	for (size_t i = 0; i < sizeof(g_fields) / sizeof(g_fields[0]); ++i)
	{
		const Field* f = g_fields + i;
		if (strcmp(f->structName, name) != 0)
			continue;
		printf("%s{\"name\":\"%s\",\"offset\":%zu,\"size\":%zu,\"type\":\"%s\",\"default\":", sep, f->name, f->offset, f->size, f->type);
		ww_Value(defaults, f);
		putchar('}');
		sep = ",";
	}
	printf("]}");
}

// The bytecode's table (include/ww/script.h) for web/src/script/opcodes.generated.ts.
static void ww_ScriptOps(void)
{
	const char* sep = "";
#define WW_X(name, operand, pops, pushes, doc)                                                                            \
	printf("%s{\"name\":\"%s\",\"value\":%d,\"operand\":\"%s\",\"pops\":%d,\"pushes\":%d}", sep, #name, WW_OP_##name, #operand, pops,   \
		   pushes);                                                                                                      \
	sep = ",";
	WW_SCRIPT_OPS(WW_X)
#undef WW_X
}

// The sequences the loader fuses (src/script_core.h): not bytecode; tests cover each.
static void ww_ScriptFused(void)
{
	const char* sep = "";
#define WW_X(name, length, first, second, third)                                                                          \
	printf("%s{\"name\":\"%s\",\"ops\":[\"%s\",\"%s\",\"%s\"],\"length\":%d}", sep, #name, #first, #second, #third, length); \
	sep = ",";
	WW_SCRIPT_FUSED_OPS(WW_X)
#undef WW_X
}

static void ww_ScriptBuiltins(void)
{
	const char* sep = "";
#define WW_X(name, id, minArgs, maxArgs, doc)                                                                             \
	printf("%s{\"name\":\"%s\",\"id\":%d,\"minArgs\":%d,\"maxArgs\":%d,\"doc\":", sep, #name, id, minArgs, maxArgs);        \
	ww_String(doc);                                                                                                       \
	putchar('}');                                                                                                         \
	sep = ",";
	WW_SCRIPT_BUILTINS(WW_X)
#undef WW_X
}

int main(void)
{
	printf("{\"exports\":[");
	for (size_t i = 0; i < sizeof(g_exports) / sizeof(g_exports[0]); ++i)
	{
		const Export* e = g_exports + i;
		printf("%s{\"name\":\"%s\",\"kind\":\"%s\",\"result\":\"%s\",\"params\":", i ? "," : "", e->name, e->kind, e->result);
		ww_String(e->params);
		printf(",\"doc\":");
		ww_String(e->doc);
		putchar('}');
	}
	printf("],\"named\":[");
	for (size_t i = 0; i < sizeof(g_named) / sizeof(g_named[0]); ++i)
		printf("%s{\"group\":\"%s\",\"name\":\"%s\",\"value\":%.17g}", i ? "," : "", g_named[i].group, g_named[i].name, g_named[i].value);
	printf("],\"script\":{\"ops\":[");
	ww_ScriptOps();
	printf("],\"fused\":[");
	ww_ScriptFused();
	printf("],\"builtins\":[");
	ww_ScriptBuiltins();
	printf("],\"limits\":{\"maxLocals\":%d,\"maxFunctionCode\":%d,\"maxArgs\":%d,\"maxConstants\":%d,\"version\":%d,"
		   "\"versionEdges\":%d,\"versionGlobals\":%d,\"maxEdges\":%d}}",
		   WW_SCRIPT_MAX_LOCALS, WW_SCRIPT_MAX_FUNCTION_CODE, WW_SCRIPT_MAX_ARGS, WW_SCRIPT_MAX_CONSTANTS, WW_SCRIPT_VERSION,
		   WW_SCRIPT_VERSION_EDGES, WW_SCRIPT_VERSION_GLOBALS, WW_SCRIPT_MAX_EDGES);
	printf(",\"structs\":{");
	wwUnitDef unit = wwDefaultUnitDef();
	wwGroupDef group = wwDefaultGroupDef();
	ww_Struct("UnitDef", sizeof(unit), &unit);
	putchar(',');
	ww_Struct("GroupDef", sizeof(group), &group);
	putchar(',');
	wwPlayerDef player = wwDefaultPlayerDef();
	ww_Struct("PlayerDef", sizeof(player), &player);
	putchar(',');
	wwCharacterDef character = wwDefaultCharacterDef();
	ww_Struct("CharacterDef", sizeof(character), &character);
	printf("}}\n");
	return 0;
}
