// Wrightwood core: moves, the motion targets of a swordsman over time (docs/moves.md).
//
// A move is a duration, the character it was made for, and keys on four tracks: the
// right hand's grip, the left hand, the sword tip (points in the pelvis frame: x
// forward, y left, z up, metres) and strength (a multiplier of every torque budget).
// Between two keys of a track the target eases from one to the next; before a track's
// first key it is off (the limb holds its rest pose), after its last key it stays.
// Playing a move sets the character's targets every tick and the physics does the
// rest, so the same move plays alike in the move editor, in a level and in the CLI.
//
// The host passes a move as f64 words (the layout below); the core checks every word
// before it uses one and names the first bad word, never trapping.
#pragma once

#include "ww/character.h"

#include <stddef.h>

/// Tracks of a move.
typedef enum wwMoveTrack
{
	WW_MOVE_TRACK_RIGHT_HAND = 0, ///< grip point, pelvis frame, m
	WW_MOVE_TRACK_LEFT_HAND, ///< pelvis frame, m (ignored when two-handed)
	WW_MOVE_TRACK_SWORD_TIP, ///< pelvis frame, m
	WW_MOVE_TRACK_STRENGTH, ///< value.x: multiplier of the character's strength (0..10)
	WW_MOVE_TRACK_COUNT
} wwMoveTrack;

/// How a key's value goes to the next key's.
typedef enum wwEase
{
	WW_EASE_LINEAR = 0,
	WW_EASE_IN, ///< starts slow (quadratic)
	WW_EASE_OUT, ///< ends slow
	WW_EASE_IN_OUT, ///< smoothstep
	WW_EASE_HOLD, ///< keeps this key's value until the next key, then jumps
	WW_EASE_COUNT
} wwEase;

#define WW_MOVE_FORMAT 1
#define WW_MOVE_MAX_KEYS 2048
#define WW_MOVE_MAX_DURATION 60.0 ///< s
#define WW_MOVE_MAX_REACH 5.0 ///< largest |coordinate| of a point key, m
#define WW_MOVE_MAX_STRENGTH 10.0
#define WW_MOVE_MAX_LEAD 16 ///< most moves an `after` chain plays before a move (ww_move_simulate)

/// Word indices of a move's header (f64 each); the keys follow, WW_MOVE_KEY_WORDS each.
enum wwMoveWord
{
	WW_MOVE_WORD_FORMAT, ///< WW_MOVE_FORMAT
	WW_MOVE_WORD_DURATION, ///< s, (0, 60]
	WW_MOVE_WORD_HEIGHT, ///< the character's height, m [0.5, 3]
	WW_MOVE_WORD_MASS, ///< kg [10, 500]
	WW_MOVE_WORD_STRENGTH, ///< [0.05, 10]
	WW_MOVE_WORD_SWORD_MASS, ///< kg [0, 50]
	WW_MOVE_WORD_SWORD_LENGTH, ///< m [0.2, 3]
	WW_MOVE_WORD_TWO_HANDED, ///< 0 or 1
	WW_MOVE_WORD_KEY_COUNT, ///< 0..WW_MOVE_MAX_KEYS
	WW_MOVE_HEADER_WORDS
};

/// Word offsets inside one key.
enum wwMoveKeyWord
{
	WW_MOVE_KEY_TRACK, ///< wwMoveTrack
	WW_MOVE_KEY_TIME, ///< s from the move's start, [0, duration], increasing along a track
	WW_MOVE_KEY_X,
	WW_MOVE_KEY_Y,
	WW_MOVE_KEY_Z,
	WW_MOVE_KEY_EASE, ///< wwEase of the segment to the track's next key
	WW_MOVE_KEY_WORDS
};

typedef struct wwMoveKey
{
	wwMoveTrack track;
	double time; ///< s
	wwVec3 value; ///< a point (m, pelvis frame), or strength in x
	wwEase ease;
} wwMoveKey;

typedef struct wwMove
{
	double duration; ///< s
	/// The character the move was made for (the default one with the header's fields).
	wwCharacterDef character;
	int32_t keyCount;
	/// Sorted by track, then time (the order the words must be in).
	wwMoveKey keys[WW_MOVE_MAX_KEYS];
	/// keys[trackStart[t] .. trackStart[t + 1]) are track t's.
	int32_t trackStart[WW_MOVE_TRACK_COUNT + 1];
} wwMove;

typedef enum wwMoveError
{
	WW_MOVE_OK = 0,
	WW_MOVE_TRUNCATED, ///< fewer words than the header or the key count needs, or more
	WW_MOVE_BAD_FORMAT, ///< word 0 is not WW_MOVE_FORMAT
	WW_MOVE_BAD_VALUE, ///< a word out of its range (see the word's comment)
	WW_MOVE_BAD_ORDER, ///< a key before the previous key of its track, or tracks out of order
} wwMoveError;

/// Reads a move from `count` words. On error returns its code and sets *badWord to the
/// index of the first bad word; `move` is then unspecified.
wwMoveError wwMove_Read(wwMove* move, const double* words, size_t count, size_t* badWord);

/// A track's value at time t (s): false when the track is off then (no key yet, or none).
bool wwMove_Sample(const wwMove* move, wwMoveTrack track, double t, wwVec3* value);

/// Sets a character's targets and strength to the move's at time t (s). `baseStrength`
/// is the character's own strength, which the strength track multiplies.
void wwMove_Apply(const wwMove* move, wwPhysWorld* world, int32_t character, double baseStrength, double t);

// ---- re-simulation for the move editor: a fresh physics world, the move from its start ----

/// Per-tick record of wwMove_Simulate, f32 each, world frame (m, z up; the character
/// starts at the origin facing +x; the opponent faces it from +x).
enum wwMoveFrameField
{
	WW_MOVE_FRAME_BODIES = 0, ///< per body (wwCharacterPart order): x, y, z, qx, qy, qz, qw
	WW_MOVE_FRAME_OPPONENT = WW_MOVE_FRAME_BODIES + 7 * WW_CHARACTER_BODY_COUNT, ///< the same for the opponent
	WW_MOVE_FRAME_TIP = WW_MOVE_FRAME_OPPONENT + 7 * WW_CHARACTER_BODY_COUNT, ///< sword tip x, y, z
	WW_MOVE_FRAME_TIP_SPEED = WW_MOVE_FRAME_TIP + 3, ///< m/s over the tick before (0 at tick 0)
	WW_MOVE_FRAME_GRIP = WW_MOVE_FRAME_TIP_SPEED + 1, ///< the sword hand's grip x, y, z
	/// Targets in the world (the pelvis frame applied): per wwMoveTrack point track x, y, z, on (0/1).
	WW_MOVE_FRAME_TARGETS = WW_MOVE_FRAME_GRIP + 3,
	WW_MOVE_FRAME_EFFORT = WW_MOVE_FRAME_TARGETS + 4 * WW_MOVE_TRACK_STRENGTH, ///< per wwCharacterJoint, 0..1
	WW_MOVE_FRAME_STRENGTH = WW_MOVE_FRAME_EFFORT + WW_CHARACTER_JOINT_COUNT, ///< strength applied
	WW_MOVE_FRAME_COM = WW_MOVE_FRAME_STRENGTH + 1, ///< centre of mass x, y, z
	/// The intent: per body the pose its joints' drives asked for in the tick (the IK's
	/// pose), laid out as WW_MOVE_FRAME_BODIES, rooted at the simulated pelvis.
	WW_MOVE_FRAME_INTENT = WW_MOVE_FRAME_COM + 3,
	/// Per wwCharacterJoint: how far the intended pose lies past the joint's limits, rad
	/// (0 within them; wwCharacter_GetJointTargetExcess). A key missed with this above
	/// zero was asked of a joint that cannot bend so far, whatever its strength.
	WW_MOVE_FRAME_PAST_LIMIT = WW_MOVE_FRAME_INTENT + 7 * WW_CHARACTER_BODY_COUNT,
	WW_MOVE_FRAME_STRIDE = WW_MOVE_FRAME_PAST_LIMIT + WW_CHARACTER_JOINT_COUNT
};

/// One hit of a re-simulation (the move's character is 0, the opponent 1).
typedef struct wwMoveHit
{
	int32_t tick; ///< the tick stepped (frame tick + 1 shows its result)
	int32_t attacker, victim;
	wwCharacterPart part; ///< the touched part (WW_CHAR_SWORD: a block)
	wwVec3 point;
	double relativeSpeed; ///< m/s
	double impulse; ///< |impulse| on the victim, N s
} wwMoveHit;

typedef struct wwMoveSimDef
{
	int32_t ticks; ///< ticks to step; frames ticks + 1 (frame 0 the settled start)
	/// An opponent standing this far in front (m), facing the character; 0 = none.
	double opponentDistance;
	float* frames; ///< (ticks + 1) * WW_MOVE_FRAME_STRIDE floats, or NULL
	wwMoveHit* hits; ///< up to hitCapacity records, or NULL
	int32_t hitCapacity;
	/// Moves played before this one, in order, unrecorded (a move's `after` chain, oldest
	/// first): the character settles in the first one's first pose, plays each for its
	/// duration, and this move starts from where they left it. NULL / 0: none.
	const wwMove* lead;
	int32_t leadCount;
} wwMoveSimDef;

wwMoveSimDef wwDefaultMoveSimDef(void);

typedef struct wwMoveSimResult
{
	int32_t ticks; ///< ticks stepped (0: the world could not be made)
	int32_t hitCount; ///< hits found (those past hitCapacity are counted, not written)
	uint64_t hash; ///< wwPhysWorld_Hash after the last tick
} wwMoveSimResult;

/// Ticks the character holds the move's first pose (its targets at time 0) before the move
/// starts, alone: it starts from its bind pose (arms hanging), and a move shown from there
/// would begin with the snap into its first pose. Not recorded; the opponent is placed after.
#define WW_MOVE_SETTLE_TICKS 60

/// Simulates the move on its character (and the opponent, if any), from its first pose
/// (after WW_MOVE_SETTLE_TICKS of settling).
wwMoveSimResult wwMove_Simulate(wwContext* context, const wwMove* move, const wwMoveSimDef* def);
