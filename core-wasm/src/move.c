// Moves: keys to targets, and the move editor's re-simulation (include/ww/move.h).
#include "ww/move.h"
#include "phys_core.h" // the joints' drive targets, for the intent pose (read only)

#include <math.h>
#include <string.h>

// ---- reading the words ----

static bool ww_InRange(double v, double lo, double hi)
{
	return isfinite(v) && v >= lo && v <= hi;
}

static bool ww_IsInt(double v, double lo, double hi)
{
	return ww_InRange(v, lo, hi) && v == (double)(int32_t)v;
}

static wwMoveError ww_Bad(size_t word, size_t* badWord)
{
	*badWord = word;
	return WW_MOVE_BAD_VALUE;
}

static wwMoveError ww_ReadHeader(wwMove* move, const double* w, size_t* badWord)
{
	static const double range[WW_MOVE_HEADER_WORDS][2] = {
		[WW_MOVE_WORD_DURATION] = { 1e-3, WW_MOVE_MAX_DURATION },
		[WW_MOVE_WORD_HEIGHT] = { 0.5, 3.0 },
		[WW_MOVE_WORD_MASS] = { 10.0, 500.0 },
		[WW_MOVE_WORD_STRENGTH] = { 0.05, WW_MOVE_MAX_STRENGTH },
		[WW_MOVE_WORD_SWORD_MASS] = { 0.0, 50.0 },
		[WW_MOVE_WORD_SWORD_LENGTH] = { 0.2, 3.0 },
	};
	for (size_t i = WW_MOVE_WORD_DURATION; i <= WW_MOVE_WORD_SWORD_LENGTH; ++i)
	{
		if (!ww_InRange(w[i], range[i][0], range[i][1]))
			return ww_Bad(i, badWord);
	}
	if (!ww_IsInt(w[WW_MOVE_WORD_TWO_HANDED], 0, 1))
		return ww_Bad(WW_MOVE_WORD_TWO_HANDED, badWord);
	if (!ww_IsInt(w[WW_MOVE_WORD_KEY_COUNT], 0, WW_MOVE_MAX_KEYS))
		return ww_Bad(WW_MOVE_WORD_KEY_COUNT, badWord);
	move->duration = w[WW_MOVE_WORD_DURATION];
	move->character = wwDefaultCharacterDef();
	move->character.height = w[WW_MOVE_WORD_HEIGHT];
	move->character.mass = w[WW_MOVE_WORD_MASS];
	move->character.strength = w[WW_MOVE_WORD_STRENGTH];
	move->character.swordMass = w[WW_MOVE_WORD_SWORD_MASS];
	move->character.swordLength = w[WW_MOVE_WORD_SWORD_LENGTH];
	move->character.twoHanded = w[WW_MOVE_WORD_TWO_HANDED] != 0.0;
	move->keyCount = (int32_t)w[WW_MOVE_WORD_KEY_COUNT];
	return WW_MOVE_OK;
}

static wwMoveError ww_ReadKey(
	const wwMove* move, const double* k, size_t at, const wwMoveKey* previous, wwMoveKey* key, size_t* badWord)
{
	if (!ww_IsInt(k[WW_MOVE_KEY_TRACK], 0, WW_MOVE_TRACK_COUNT - 1))
		return ww_Bad(at + WW_MOVE_KEY_TRACK, badWord);
	key->track = (wwMoveTrack)(int32_t)k[WW_MOVE_KEY_TRACK];
	if (previous && key->track < previous->track)
	{
		*badWord = at + WW_MOVE_KEY_TRACK;
		return WW_MOVE_BAD_ORDER;
	}
	key->time = k[WW_MOVE_KEY_TIME];
	if (!ww_InRange(key->time, 0.0, move->duration))
		return ww_Bad(at + WW_MOVE_KEY_TIME, badWord);
	if (previous && key->track == previous->track && !(key->time > previous->time))
	{
		*badWord = at + WW_MOVE_KEY_TIME;
		return WW_MOVE_BAD_ORDER;
	}
	bool strength = key->track == WW_MOVE_TRACK_STRENGTH;
	double lo = strength ? 0.0 : -WW_MOVE_MAX_REACH;
	double hi = strength ? WW_MOVE_MAX_STRENGTH : WW_MOVE_MAX_REACH;
	for (size_t c = WW_MOVE_KEY_X; c <= WW_MOVE_KEY_Z; ++c)
	{
		// A strength key's y and z are unused but must still be numbers (0).
		if (!(strength && c != WW_MOVE_KEY_X ? k[c] == 0.0 : ww_InRange(k[c], lo, hi)))
			return ww_Bad(at + c, badWord);
	}
	key->value = (wwVec3){ k[WW_MOVE_KEY_X], k[WW_MOVE_KEY_Y], k[WW_MOVE_KEY_Z] };
	if (!ww_IsInt(k[WW_MOVE_KEY_EASE], 0, WW_EASE_COUNT - 1))
		return ww_Bad(at + WW_MOVE_KEY_EASE, badWord);
	key->ease = (wwEase)(int32_t)k[WW_MOVE_KEY_EASE];
	return WW_MOVE_OK;
}

wwMoveError wwMove_Read(wwMove* move, const double* words, size_t count, size_t* badWord)
{
	*badWord = 0;
	if (words == NULL || count < WW_MOVE_HEADER_WORDS)
	{
		*badWord = count;
		return WW_MOVE_TRUNCATED;
	}
	if (words[WW_MOVE_WORD_FORMAT] != WW_MOVE_FORMAT)
		return WW_MOVE_BAD_FORMAT;
	wwMoveError e = ww_ReadHeader(move, words, badWord);
	if (e != WW_MOVE_OK)
		return e;
	size_t need = WW_MOVE_HEADER_WORDS + (size_t)move->keyCount * WW_MOVE_KEY_WORDS;
	if (count != need)
	{
		*badWord = count < need ? count : need;
		return WW_MOVE_TRUNCATED;
	}
	for (int32_t i = 0; i < move->keyCount; ++i)
	{
		size_t at = WW_MOVE_HEADER_WORDS + (size_t)i * WW_MOVE_KEY_WORDS;
		e = ww_ReadKey(move, words + at, at, i > 0 ? move->keys + i - 1 : NULL, move->keys + i, badWord);
		if (e != WW_MOVE_OK)
			return e;
	}
	int32_t k = 0;
	for (int32_t t = 0; t <= WW_MOVE_TRACK_COUNT; ++t)
	{
		while (k < move->keyCount && (int32_t)move->keys[k].track < t)
			k++;
		move->trackStart[t] = k;
	}
	return WW_MOVE_OK;
}

// ---- sampling ----

static double ww_Ease(wwEase ease, double s)
{
	switch (ease)
	{
		case WW_EASE_IN:
			return s * s;
		case WW_EASE_OUT:
			return 1.0 - (1.0 - s) * (1.0 - s);
		case WW_EASE_IN_OUT:
			return s * s * (3.0 - 2.0 * s);
		case WW_EASE_HOLD:
			return 0.0;
		default:
			return s;
	}
}

bool wwMove_Sample(const wwMove* move, wwMoveTrack track, double t, wwVec3* value)
{
	if ((int32_t)track < 0 || track >= WW_MOVE_TRACK_COUNT)
		return false;
	int32_t first = move->trackStart[track];
	int32_t end = move->trackStart[track + 1];
	if (first == end || t < move->keys[first].time)
		return false;
	// The last key at or before t (binary search: hundreds of keys per track).
	int32_t lo = first, hi = end - 1;
	while (lo < hi)
	{
		int32_t mid = lo + (hi - lo + 1) / 2;
		if (move->keys[mid].time <= t)
			lo = mid;
		else
			hi = mid - 1;
	}
	const wwMoveKey* a = move->keys + lo;
	if (lo + 1 == end)
	{
		*value = a->value;
		return true;
	}
	const wwMoveKey* b = a + 1;
	double s = ww_Ease(a->ease, (t - a->time) / (b->time - a->time));
	*value = (wwVec3){ a->value.x + s * (b->value.x - a->value.x), a->value.y + s * (b->value.y - a->value.y),
		a->value.z + s * (b->value.z - a->value.z) };
	return true;
}

// The strength track's scale at t (1 where it has no key).
static double ww_StrengthScale(const wwMove* move, double t)
{
	wwVec3 s;
	return wwMove_Sample(move, WW_MOVE_TRACK_STRENGTH, t, &s) ? s.x : 1.0;
}

void wwMove_Apply(const wwMove* move, wwPhysWorld* world, int32_t character, double baseStrength, double t)
{
	static const wwCharacterTarget targets[WW_MOVE_TRACK_STRENGTH] = {
		[WW_MOVE_TRACK_RIGHT_HAND] = WW_TARGET_RIGHT_HAND,
		[WW_MOVE_TRACK_LEFT_HAND] = WW_TARGET_LEFT_HAND,
		[WW_MOVE_TRACK_SWORD_TIP] = WW_TARGET_SWORD_TIP,
	};
	for (int32_t track = 0; track < WW_MOVE_TRACK_STRENGTH; ++track)
	{
		wwVec3 p = { 0.0, 0.0, 0.0 };
		bool on = wwMove_Sample(move, (wwMoveTrack)track, t, &p);
		wwCharacter_SetTarget(world, character, targets[track], p, on);
	}
	wwCharacter_SetStrength(world, character, baseStrength * ww_StrengthScale(move, t));
}

// ---- re-simulation ----

wwMoveSimDef wwDefaultMoveSimDef(void)
{
	wwMoveSimDef def;
	memset(&def, 0, sizeof(def));
	def.ticks = 60;
	return def;
}

static void ww_Put3(float* out, wwVec3 v)
{
	out[0] = (float)v.x;
	out[1] = (float)v.y;
	out[2] = (float)v.z;
}

static void ww_PutBodies(float* out, const wwPhysWorld* world, int32_t character)
{
	for (int32_t part = 0; part < WW_CHARACTER_BODY_COUNT; ++part)
	{
		wwBodyState b = wwPhysWorld_GetBody(world, wwCharacter_GetBody(world, character, (wwCharacterPart)part));
		float* o = out + 7 * part;
		ww_Put3(o, b.position);
		o[3] = (float)b.rotation.x;
		o[4] = (float)b.rotation.y;
		o[5] = (float)b.rotation.z;
		o[6] = (float)b.rotation.w;
	}
}

// The pose the character's drives ask for: from the simulated pelvis out along the joints
// (created parent first), each child turned so that its joint sits at its drive's target
// (fb = fa * target, as ww_JointRelative measures it) and anchored where the joint is;
// bodies attached to another (the sword in its hand) follow their parent.
static void ww_PutIntent(float* out, const wwPhysWorld* world, int32_t character)
{
	const wwPhysCharacter* c = world->characters + character;
	wwVec3 p[WW_CHARACTER_BODY_COUNT];
	wwQuat q[WW_CHARACTER_BODY_COUNT];
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		p[i] = world->bodies[c->firstBody + i].p;
		q[i] = world->bodies[c->firstBody + i].q;
	}
	for (int32_t k = 0; k < WW_CHARACTER_JOINT_COUNT; ++k)
	{
		const wwPhysJoint* j = world->joints + c->firstJoint + k;
		int32_t a = j->a - c->firstBody, b = j->b - c->firstBody;
		if (a < 0 || b < 0 || a >= WW_CHARACTER_BODY_COUNT || b >= WW_CHARACTER_BODY_COUNT)
			continue;
		q[b] = wwQuatNormalize(wwQuatMul(wwQuatMul(q[a], j->frameA), wwQuatMul(j->target, wwQuatConj(j->frameB))));
		wwVec3 anchor = wwQuatRotate(q[a], j->localA), arm = wwQuatRotate(q[b], j->localB);
		p[b] = (wwVec3){ p[a].x + anchor.x - arm.x, p[a].y + anchor.y - arm.y, p[a].z + anchor.z - arm.z };
	}
	for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
	{
		const wwPhysBody* body = world->bodies + c->firstBody + i;
		int32_t parent = body->parent - c->firstBody;
		if (body->parent >= 0 && parent >= 0 && parent < WW_CHARACTER_BODY_COUNT)
		{
			wwVec3 r = wwQuatRotate(q[parent], body->attachP);
			p[i] = (wwVec3){ p[parent].x + r.x, p[parent].y + r.y, p[parent].z + r.z };
			q[i] = wwQuatNormalize(wwQuatMul(q[parent], body->attachQ));
		}
		float* o = out + 7 * i;
		ww_Put3(o, p[i]);
		o[3] = (float)q[i].x;
		o[4] = (float)q[i].y;
		o[5] = (float)q[i].z;
		o[6] = (float)q[i].w;
	}
}

// One frame at move time t; the tip's speed over the tick of dt seconds before, from lastTip.
static void ww_PutFrame(
	float* out, const wwMove* move, const wwPhysWorld* world, bool opponent, double t, double dt, wwVec3 lastTip, double strength)
{
	ww_PutBodies(out + WW_MOVE_FRAME_BODIES, world, 0);
	if (opponent)
		ww_PutBodies(out + WW_MOVE_FRAME_OPPONENT, world, 1);
	else
		memset(out + WW_MOVE_FRAME_OPPONENT, 0, sizeof(float) * 7 * WW_CHARACTER_BODY_COUNT);
	wwVec3 tip = wwCharacter_GetSwordTip(world, 0);
	ww_Put3(out + WW_MOVE_FRAME_TIP, tip);
	out[WW_MOVE_FRAME_TIP_SPEED] = t > 0.0
		? (float)(sqrt((tip.x - lastTip.x) * (tip.x - lastTip.x) + (tip.y - lastTip.y) * (tip.y - lastTip.y) +
					  (tip.z - lastTip.z) * (tip.z - lastTip.z)) /
			  dt)
		: 0.0f;
	ww_Put3(out + WW_MOVE_FRAME_GRIP, wwCharacter_GetSwordGrip(world, 0));
	wwBodyState pelvis = wwCharacter_GetPelvis(world, 0);
	for (int32_t track = 0; track < WW_MOVE_TRACK_STRENGTH; ++track)
	{
		wwVec3 p = { 0.0, 0.0, 0.0 };
		bool on = wwMove_Sample(move, (wwMoveTrack)track, t, &p);
		wwVec3 r = wwQuatRotate(pelvis.rotation, p);
		float* o = out + WW_MOVE_FRAME_TARGETS + 4 * track;
		ww_Put3(o, (wwVec3){ pelvis.position.x + r.x, pelvis.position.y + r.y, pelvis.position.z + r.z });
		o[3] = on ? 1.0f : 0.0f;
	}
	for (int32_t j = 0; j < WW_CHARACTER_JOINT_COUNT; ++j)
		out[WW_MOVE_FRAME_EFFORT + j] = (float)wwCharacter_GetJointEffort(world, 0, (wwCharacterJoint)j);
	out[WW_MOVE_FRAME_STRENGTH] = (float)strength;
	ww_Put3(out + WW_MOVE_FRAME_COM, wwCharacter_GetCenterOfMass(world, 0));
	ww_PutIntent(out + WW_MOVE_FRAME_INTENT, world, 0);
	for (int32_t j = 0; j < WW_CHARACTER_JOINT_COUNT; ++j)
		out[WW_MOVE_FRAME_PAST_LIMIT + j] = (float)wwCharacter_GetJointTargetExcess(world, 0, (wwCharacterJoint)j);
}

static bool ww_AddOpponent(wwPhysWorld* world, double distance)
{
	wwCharacterDef dummy = wwDefaultCharacterDef();
	dummy.position.x = distance;
	dummy.facing = 3.14159265358979323846;
	return wwCreateCharacter(world, &dummy) == 1;
}

// The move's character alone, settled for WW_MOVE_SETTLE_TICKS in the first pose of the
// chain (the first lead move, else the move), the lead moves played through, then the
// opponent (if any) placed in front of it.
static wwPhysWorld* ww_MoveWorld(wwContext* context, const wwMove* move, const wwMoveSimDef* sim, double opponentDistance)
{
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.bodyCapacity = 2 * WW_CHARACTER_BODY_COUNT;
	def.jointCapacity = 2 * (WW_CHARACTER_JOINT_COUNT + 1);
	wwPhysWorld* world = wwCreatePhysWorld(context, &def);
	if (world == NULL)
		return NULL;
	wwCharacterDef hero = move->character;
	if (wwCreateCharacter(world, &hero) != 0)
	{
		wwDestroyPhysWorld(world);
		return NULL;
	}
	const wwMove* first = sim->leadCount > 0 ? sim->lead : move;
	for (int32_t tick = 0; tick < WW_MOVE_SETTLE_TICKS; ++tick)
	{
		wwMove_Apply(first, world, 0, move->character.strength, 0.0);
		wwPhysWorld_Step(world);
	}
	const double dt = wwDefaultPhysWorldDef().timeStep;
	for (int32_t i = 0; i < sim->leadCount; ++i)
	{
		const int32_t ticks = (int32_t)floor(sim->lead[i].duration / dt + 0.5);
		for (int32_t tick = 0; tick < ticks; ++tick)
		{
			wwMove_Apply(sim->lead + i, world, 0, move->character.strength, dt * (double)tick);
			wwPhysWorld_Step(world);
		}
	}
	if (opponentDistance > 0.0 && !ww_AddOpponent(world, opponentDistance))
	{
		wwDestroyPhysWorld(world);
		return NULL;
	}
	return world;
}

static void ww_CollectHits(const wwPhysWorld* world, int32_t tick, const wwMoveSimDef* def, wwMoveSimResult* result)
{
	int32_t count = 0;
	const wwCharacterHit* hits = wwPhysWorld_GetHits(world, &count);
	for (int32_t i = 0; i < count; ++i, ++result->hitCount)
	{
		if (def->hits == NULL || result->hitCount >= def->hitCapacity)
			continue;
		const wwCharacterHit* h = hits + i;
		wwMoveHit* out = def->hits + result->hitCount;
		out->tick = tick;
		out->attacker = h->attacker;
		out->victim = h->victim;
		out->part = h->part;
		out->point = h->point;
		out->relativeSpeed = h->relativeSpeed;
		out->impulse = sqrt(h->impulse.x * h->impulse.x + h->impulse.y * h->impulse.y + h->impulse.z * h->impulse.z);
	}
}

wwMoveSimResult wwMove_Simulate(wwContext* context, const wwMove* move, const wwMoveSimDef* def)
{
	wwMoveSimResult result = { 0, 0, 0 };
	bool opponent = def->opponentDistance > 0.0 && isfinite(def->opponentDistance);
	if (def->ticks < 0)
		return result;
	if (def->leadCount < 0 || (def->leadCount > 0 && def->lead == NULL))
		return result;
	wwPhysWorld* world = ww_MoveWorld(context, move, def, opponent ? def->opponentDistance : 0.0);
	if (world == NULL)
		return result;
	double dt = wwDefaultPhysWorldDef().timeStep;
	double base = move->character.strength;
	wwMove_Apply(move, world, 0, base, 0.0);
	wwVec3 tip = wwCharacter_GetSwordTip(world, 0);
	if (def->frames)
		ww_PutFrame(def->frames, move, world, opponent, 0.0, dt, tip, base);
	for (int32_t tick = 0; tick < def->ticks; ++tick)
	{
		double t = dt * (double)tick;
		wwMove_Apply(move, world, 0, base, t);
		wwPhysWorld_Step(world);
		ww_CollectHits(world, tick, def, &result);
		if (def->frames)
			ww_PutFrame(def->frames + (size_t)(tick + 1) * WW_MOVE_FRAME_STRIDE, move, world, opponent, t + dt, dt, tip,
				base * ww_StrengthScale(move, t));
		tip = wwCharacter_GetSwordTip(world, 0);
		result.ticks = tick + 1;
	}
	result.hash = wwPhysWorld_Hash(world);
	wwDestroyPhysWorld(world);
	return result;
}
