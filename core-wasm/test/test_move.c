// Moves: reading the words (every bad word named), sampling keys, and re-simulating a
// swing whose sword tip passes its targets.
#include "test_macros.h"
#include "unit_fixture.h"
#include "ww/character.h"
#include "ww/move.h"

#include <stdlib.h>
#include <string.h>

static wwContext* ww_TestContext(void)
{
	wwContextDef def = wwDefaultContextDef();
	return wwCreateContext(&def);
}

// A move's words: the default character, `keys` rows of (track, time, x, y, z, ease).
static size_t ww_Words(double* w, double duration, const double (*keys)[6], int32_t keyCount)
{
	wwCharacterDef c = wwDefaultCharacterDef();
	double header[WW_MOVE_HEADER_WORDS] = { WW_MOVE_FORMAT, duration, c.height, c.mass, c.strength, c.swordMass, c.swordLength, 0,
		keyCount };
	memcpy(w, header, sizeof(header));
	for (int32_t i = 0; i < keyCount; ++i)
		memcpy(w + WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * i, keys[i], sizeof(keys[i]));
	return WW_MOVE_HEADER_WORDS + (size_t)WW_MOVE_KEY_WORDS * (size_t)keyCount;
}

// A swing: from guard the tip out to the left, then across to the right (each tip a
// sword's length from its grip, along the blade the hand can hold).
static const double ww_swing[][6] = {
	{ WW_MOVE_TRACK_RIGHT_HAND, 0.0, 0.35, -0.25, 0.25, WW_EASE_IN_OUT },
	{ WW_MOVE_TRACK_RIGHT_HAND, 0.4, 0.40, 0.05, 0.35, WW_EASE_IN_OUT },
	{ WW_MOVE_TRACK_RIGHT_HAND, 0.9, 0.40, -0.35, 0.35, WW_EASE_IN_OUT },
	{ WW_MOVE_TRACK_SWORD_TIP, 0.0, 1.10, -0.15, 0.85, WW_EASE_IN_OUT },
	{ WW_MOVE_TRACK_SWORD_TIP, 0.4, 0.95, 0.75, 0.85, WW_EASE_IN_OUT },
	{ WW_MOVE_TRACK_SWORD_TIP, 0.9, 0.95, -1.05, 0.85, WW_EASE_IN_OUT },
};
#define WW_SWING_KEYS ((int32_t)(sizeof(ww_swing) / sizeof(ww_swing[0])))

static int testReadNamesTheBadWord(void)
{
	static wwMove move;
	double w[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * WW_SWING_KEYS];
	size_t n = ww_Words(w, 1.2, ww_swing, WW_SWING_KEYS), bad = 0;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	ENSURE_EQ_INT(move.keyCount, WW_SWING_KEYS);
	ENSURE_EQ_INT(move.trackStart[WW_MOVE_TRACK_RIGHT_HAND], 0);
	ENSURE_EQ_INT(move.trackStart[WW_MOVE_TRACK_LEFT_HAND], 3);
	ENSURE_EQ_INT(move.trackStart[WW_MOVE_TRACK_SWORD_TIP], 3);
	ENSURE_EQ_INT(move.trackStart[WW_MOVE_TRACK_STRENGTH], 6);

	ENSURE_EQ_INT(wwMove_Read(&move, w, n - 1, &bad), WW_MOVE_TRUNCATED);
	ENSURE_EQ_INT(bad, n - 1);
	ENSURE_EQ_INT(wwMove_Read(&move, w, 3, &bad), WW_MOVE_TRUNCATED);
	ENSURE_EQ_INT(wwMove_Read(&move, NULL, 0, &bad), WW_MOVE_TRUNCATED);

	double copy[sizeof(w) / sizeof(w[0])];
	struct
	{
		size_t word;
		double value;
		wwMoveError error;
	} cases[] = {
		{ WW_MOVE_WORD_FORMAT, 2, WW_MOVE_BAD_FORMAT },
		{ WW_MOVE_WORD_DURATION, NAN, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_WORD_DURATION, 61, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_WORD_HEIGHT, 0.1, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_WORD_TWO_HANDED, 0.5, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_WORD_KEY_COUNT, 1e9, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_TRACK, 7, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_TIME, 1.3, WW_MOVE_BAD_VALUE }, // past the duration
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_X, INFINITY, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_Z, -6, WW_MOVE_BAD_VALUE },
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_EASE, 9, WW_MOVE_BAD_VALUE },
		// the second hand key at the first one's time, the fifth key on an earlier track than the fourth
		{ WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS + WW_MOVE_KEY_TIME, 0.0, WW_MOVE_BAD_ORDER },
		{ WW_MOVE_HEADER_WORDS + 4 * WW_MOVE_KEY_WORDS + WW_MOVE_KEY_TRACK, 0, WW_MOVE_BAD_ORDER },
	};
	for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i)
	{
		memcpy(copy, w, sizeof(w));
		copy[cases[i].word] = cases[i].value;
		ENSURE_EQ_INT(wwMove_Read(&move, copy, n, &bad), cases[i].error);
		if (cases[i].error != WW_MOVE_BAD_FORMAT)
			ENSURE_EQ_INT(bad, cases[i].word);
	}
	return 0;
}

static int testSampleEases(void)
{
	static wwMove move;
	const double keys[][6] = {
		{ WW_MOVE_TRACK_LEFT_HAND, 1.0, 0.0, 0.0, 0.0, WW_EASE_LINEAR },
		{ WW_MOVE_TRACK_LEFT_HAND, 2.0, 1.0, 2.0, -1.0, WW_EASE_IN_OUT },
		{ WW_MOVE_TRACK_LEFT_HAND, 3.0, 0.0, 0.0, 0.0, WW_EASE_HOLD },
		{ WW_MOVE_TRACK_LEFT_HAND, 4.0, 1.0, 0.0, 0.0, WW_EASE_IN },
		{ WW_MOVE_TRACK_STRENGTH, 0.0, 0.5, 0.0, 0.0, WW_EASE_LINEAR },
	};
	double w[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * 5];
	size_t n = ww_Words(w, 5.0, keys, 5), bad = 0;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	wwVec3 v = { 9, 9, 9 };
	ENSURE(!wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 0.99, &v)); // before the first key: off
	ENSURE(!wwMove_Sample(&move, WW_MOVE_TRACK_RIGHT_HAND, 1.5, &v)); // no keys: off
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 1.5, &v)); // linear half way
	ENSURE_NEAR(v.x, 0.5, 1e-12);
	ENSURE_NEAR(v.y, 1.0, 1e-12);
	ENSURE_NEAR(v.z, -0.5, 1e-12);
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 2.25, &v)); // smoothstep a quarter in
	ENSURE_NEAR(v.x, 1.0 - 0.15625, 1e-12);
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 3.999, &v)); // hold
	ENSURE_NEAR(v.x, 0.0, 1e-12);
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 4.0, &v)); // the key itself
	ENSURE_NEAR(v.x, 1.0, 1e-12);
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_LEFT_HAND, 4.9, &v)); // after the last key it stays
	ENSURE_NEAR(v.x, 1.0, 1e-12);
	ENSURE(wwMove_Sample(&move, WW_MOVE_TRACK_STRENGTH, 2.0, &v));
	ENSURE_NEAR(v.x, 0.5, 1e-12);
	return 0;
}

// The smallest distance from the recorded tip to its target over the frames within
// `window` seconds of `time` (the target as each frame records it: the pelvis frame applied).
static double ww_ClosestTip(const float* frames, int32_t frameCount, double time, double window)
{
	double best = 1e9;
	for (int32_t f = 0; f < frameCount; ++f)
	{
		double t = f / 60.0;
		if (fabs(t - time) > window)
			continue;
		const float* frame = frames + (size_t)f * WW_MOVE_FRAME_STRIDE;
		const float* tip = frame + WW_MOVE_FRAME_TIP;
		const float* goal = frame + WW_MOVE_FRAME_TARGETS + 4 * WW_MOVE_TRACK_SWORD_TIP;
		double d = sqrt((tip[0] - goal[0]) * (tip[0] - goal[0]) + (tip[1] - goal[1]) * (tip[1] - goal[1]) +
			(tip[2] - goal[2]) * (tip[2] - goal[2]));
		if (d < best)
			best = d;
	}
	return best;
}

static int testSwingPassesItsTargets(void)
{
	static wwMove move;
	double w[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * WW_SWING_KEYS];
	size_t n = ww_Words(w, 1.5, ww_swing, WW_SWING_KEYS), bad = 0;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	wwContext* context = ww_TestContext();
	int32_t ticks = 90;
	float* frames = calloc((size_t)(ticks + 1) * WW_MOVE_FRAME_STRIDE, sizeof(float));
	wwMoveSimDef def = wwDefaultMoveSimDef();
	def.ticks = ticks;
	def.frames = frames;
	wwMoveSimResult r = wwMove_Simulate(context, &move, &def);
	ENSURE_EQ_INT(r.ticks, ticks);
	double left = ww_ClosestTip(frames, ticks + 1, 0.4, 0.2);
	double right = ww_ClosestTip(frames, ticks + 1, 0.9, 0.2);
	printf("  swing: tip within %.3f m of the left target, %.3f m of the right\n", left, right);
	// Near, not on: the drives are springs of finite strength and the blade overshoots.
	ENSURE(left < 0.2);
	ENSURE(right < 0.2);
	// The tip moved fast between them, and the frames hold the swing, not a still figure.
	double fastest = 0;
	for (int32_t f = 0; f <= ticks; ++f)
		fastest = fmax(fastest, frames[(size_t)f * WW_MOVE_FRAME_STRIDE + WW_MOVE_FRAME_TIP_SPEED]);
	printf("  swing: fastest tip %.2f m/s\n", fastest);
	ENSURE(fastest > 2.0);
	// Deterministic: the same move again gives the same hash; a changed key another.
	wwMoveSimResult again = wwMove_Simulate(context, &move, &def);
	ENSURE(again.hash == r.hash);
	w[WW_MOVE_HEADER_WORDS + 5 * WW_MOVE_KEY_WORDS + WW_MOVE_KEY_Y] = -0.6;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	ENSURE(wwMove_Simulate(context, &move, &def).hash != r.hash);
	free(frames);
	wwDestroyContext(context);
	return 0;
}

static int testOutOfReachIsNotMet(void)
{
	static wwMove move;
	const double keys[][6] = { { WW_MOVE_TRACK_RIGHT_HAND, 0.0, 3.0, -0.2, 0.3, WW_EASE_LINEAR } };
	double w[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS];
	size_t n = ww_Words(w, 2.0, keys, 1), bad = 0;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	wwContext* context = ww_TestContext();
	int32_t ticks = 120;
	float* frames = calloc((size_t)(ticks + 1) * WW_MOVE_FRAME_STRIDE, sizeof(float));
	wwMoveSimDef def = wwDefaultMoveSimDef();
	def.ticks = ticks;
	def.frames = frames;
	ENSURE_EQ_INT(wwMove_Simulate(context, &move, &def).ticks, ticks);
	const float* last = frames + (size_t)ticks * WW_MOVE_FRAME_STRIDE;
	const float* grip = last + WW_MOVE_FRAME_GRIP;
	const float* goal = last + WW_MOVE_FRAME_TARGETS + 4 * WW_MOVE_TRACK_RIGHT_HAND;
	double miss = sqrt((grip[0] - goal[0]) * (grip[0] - goal[0]) + (grip[1] - goal[1]) * (grip[1] - goal[1]) +
		(grip[2] - goal[2]) * (grip[2] - goal[2]));
	printf("  out of reach: the grip stops %.2f m short\n", miss);
	ENSURE(miss > 1.5);
	for (size_t i = 0; i < (size_t)(ticks + 1) * WW_MOVE_FRAME_STRIDE; ++i)
		ENSURE(isfinite(frames[i]));
	// No blow-up: reaching out it may lean or fall, but every body stays by the figure.
	for (int32_t part = 0; part < WW_CHARACTER_BODY_COUNT; ++part)
	{
		const float* p = last + WW_MOVE_FRAME_BODIES + 7 * part;
		ENSURE(sqrt(p[0] * p[0] + p[1] * p[1]) < 3.0 && p[2] > -0.1 && p[2] < 2.5);
	}
	free(frames);
	wwDestroyContext(context);
	return 0;
}

static int testSlashHitsTheOpponent(void)
{
	static wwMove move;
	double w[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * WW_SWING_KEYS];
	size_t n = ww_Words(w, 1.5, ww_swing, WW_SWING_KEYS), bad = 0;
	ENSURE_EQ_INT(wwMove_Read(&move, w, n, &bad), WW_MOVE_OK);
	wwContext* context = ww_TestContext();
	wwMoveHit hits[64];
	wwMoveSimDef def = wwDefaultMoveSimDef();
	def.ticks = 90;
	def.opponentDistance = 1.0;
	def.hits = hits;
	def.hitCapacity = 64;
	wwMoveSimResult r = wwMove_Simulate(context, &move, &def);
	ENSURE_EQ_INT(r.ticks, 90);
	int32_t onOpponent = 0;
	for (int32_t i = 0; i < r.hitCount && i < 64; ++i)
	{
		if (hits[i].attacker == 0 && hits[i].victim == 1)
		{
			ENSURE(hits[i].impulse > 0.0);
			ENSURE(hits[i].tick >= 0 && hits[i].tick < 90);
			onOpponent++;
		}
	}
	printf("  slash at an opponent 1.0 m away: %d hits of %d\n", (int)onOpponent, (int)r.hitCount);
	ENSURE(onOpponent > 0);
	// Without the opponent the same move hits nothing.
	def.opponentDistance = 0;
	ENSURE_EQ_INT(wwMove_Simulate(context, &move, &def).hitCount, 0);
	wwDestroyContext(context);
	return 0;
}

// A room with one unit that plays library move 0 (after `edit`, when given) for `ticks`.
static int ww_PlayInRoom(
	const double* words, size_t count, const double* edit, size_t editCount, int ticks, bool truncate, uint64_t* hash)
{
	UnitFixture f = openRoom(512, 512);
	wwUnitDef d = wwDefaultUnitDef();
	d.position = wwMakeVec2(256, 256);
	wwUnitId unit = wwWorld_CreateUnit(f.context, f.world, &d);
	ENSURE_EQ_INT(wwWorld_AddMove(f.context, f.world, words, count, "swing", 5), 0);
	if (edit)
		ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 0, edit, editCount, "swing", 5), 0);
	ENSURE(wwUnit_PlayMove(f.context, unit, 0));
	for (int t = 0; t < ticks; ++t)
		wwWorld_Step(f.context, f.world);
	if (truncate)
	{
		ENSURE(wwWorld_TruncateMoves(f.context, f.world, 0));
		wwUnitCharacter uc;
		ENSURE_EQ_INT(wwWorld_GetUnitCharacters(f.context, f.world, &uc, 1), 1);
		ENSURE_EQ_INT(uc.move, -1); // it stopped playing the dropped move
		ENSURE(!wwUnit_PlayMove(f.context, unit, 0));
		// A snapshot names only moves the library has: it restores.
		size_t size = wwWorld_GetSnapshotSize(f.context, f.world);
		uint8_t* bytes = malloc(size);
		ENSURE(wwWorld_Snapshot(f.context, f.world, bytes, size) == size);
		ENSURE_EQ_INT(wwWorld_Restore(f.context, f.world, bytes, size), WW_RESTORE_OK);
		free(bytes);
	}
	*hash = wwWorld_Hash(f.context, f.world);
	closeFixture(&f);
	return 0;
}

static int testLibraryMovesAreReplaced(void)
{
	double swing[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * WW_SWING_KEYS];
	size_t n = ww_Words(swing, 1.0, ww_swing, WW_SWING_KEYS);
	// The same swing with the tip's last key further right.
	double wider[sizeof(swing) / sizeof(swing[0])];
	memcpy(wider, swing, sizeof(swing));
	wider[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * (WW_SWING_KEYS - 1) + 3] = -1.4;
	uint64_t played, edited, always, ignored;
	ENSURE(ww_PlayInRoom(swing, n, NULL, 0, 40, false, &played) == 0);
	ENSURE(ww_PlayInRoom(swing, n, wider, n, 40, false, &edited) == 0);
	ENSURE(ww_PlayInRoom(wider, n, NULL, 0, 40, false, &always) == 0);
	ENSURE(played != edited);
	ENSURE(edited == always); // as if it had always been so
	ENSURE(ww_PlayInRoom(swing, n, NULL, 0, 20, true, &ignored) == 0);

	UnitFixture f = openRoom(256, 256);
	ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 0, swing, n, "a", 1), -1); // no library yet
	ENSURE_EQ_INT(wwWorld_AddMove(f.context, f.world, swing, n, "a", 1), 0);
	ENSURE_EQ_INT(wwWorld_AddMove(f.context, f.world, swing, n, "b", 1), 1);
	ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 1, swing, n, "a", 1), -1); // a's name
	ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 2, swing, n, "c", 1), -1); // past the end
	ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 1, swing, n - 1, "c", 1), -1); // truncated words
	ENSURE_EQ_INT(wwWorld_SetMove(f.context, f.world, 1, swing, n, "c", 1), 1); // renamed
	ENSURE(!wwWorld_TruncateMoves(f.context, f.world, 3));
	ENSURE(wwWorld_TruncateMoves(f.context, f.world, 1));
	ENSURE_EQ_INT(wwWorld_AddMove(f.context, f.world, swing, n, "c", 1), 1); // the dropped name is free
	closeFixture(&f);
	return 0;
}

int test_move(void)
{
	RUN_TEST(testReadNamesTheBadWord);
	RUN_TEST(testSampleEases);
	RUN_TEST(testSwingPassesItsTargets);
	RUN_TEST(testOutOfReachIsNotMet);
	RUN_TEST(testSlashHitsTheOpponent);
	RUN_TEST(testLibraryMovesAreReplaced);
	return 0;
}
