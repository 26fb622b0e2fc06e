// Physics scenes shared by the tests and the bench.
#include "phys_scenes.h"

#include <stddef.h>

static const wwSwingKey ww_swing[] = {
	{ 0.00, { 0.35, -0.25, 0.25 }, { 1.10, -0.15, 0.85 } }, // guard: hands at the belly, tip up forward
	{ 0.50, { 0.10, -0.40, 0.75 }, { -0.45, -0.65, 1.30 } }, // wind up: by the right shoulder, blade back
	{ 0.80, { 0.45, 0.10, 0.10 }, { 1.10, 0.55, -0.40 } }, // slash: down across to the low left
	{ 1.30, { 0.35, -0.25, 0.25 }, { 1.10, -0.15, 0.85 } }, // recover to guard
};

#define WW_SWING_KEYS (sizeof(ww_swing) / sizeof(ww_swing[0]))

double wwPhysScene_SwingPeriod(void)
{
	return ww_swing[WW_SWING_KEYS - 1].time;
}

void wwPhysScene_SetSwing(wwPhysWorld* world, int32_t character, double t, double speed)
{
	double period = wwPhysScene_SwingPeriod();
	double u = t * speed;
	u -= period * (double)(int64_t)(u / period);
	size_t k = 0;
	while (k + 2 < WW_SWING_KEYS && u >= ww_swing[k + 1].time)
		k++;
	const wwSwingKey* a = ww_swing + k;
	const wwSwingKey* b = ww_swing + k + 1;
	double s = (u - a->time) / (b->time - a->time);
	s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
	s = s * s * (3.0 - 2.0 * s); // ease in and out
	wwVec3 tip = { a->tip.x + s * (b->tip.x - a->tip.x), a->tip.y + s * (b->tip.y - a->tip.y),
		a->tip.z + s * (b->tip.z - a->tip.z) };
	wwVec3 hand = { a->hand.x + s * (b->hand.x - a->hand.x), a->hand.y + s * (b->hand.y - a->hand.y),
		a->hand.z + s * (b->hand.z - a->hand.z) };
	wwCharacter_SetTarget(world, character, WW_TARGET_RIGHT_HAND, hand, true);
	wwCharacter_SetTarget(world, character, WW_TARGET_SWORD_TIP, tip, true);
}

wwPhysWorld* wwPhysScene_Crowd(wwContext* context, int32_t count, const wwCharacterDef* base)
{
	return wwPhysScene_CrowdSubsteps(context, count, base, 4);
}

wwPhysWorld* wwPhysScene_CrowdSubsteps(wwContext* context, int32_t count, const wwCharacterDef* base, int32_t substeps)
{
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.substeps = substeps;
	def.bodyCapacity = count * WW_CHARACTER_BODY_COUNT;
	def.jointCapacity = count * (WW_CHARACTER_JOINT_COUNT + 1);
	def.contactCapacity = 64 * count;
	wwPhysWorld* world = wwCreatePhysWorld(context, &def);
	if (!world)
		return NULL;
	int32_t side = 1;
	while (side * side < count)
		side++;
	for (int32_t i = 0; i < count; ++i)
	{
		wwCharacterDef cd = base ? *base : wwDefaultCharacterDef();
		cd.position.x = 3.0 * (i % side);
		cd.position.y = 3.0 * (i / side);
		if (wwCreateCharacter(world, &cd) < 0)
		{
			wwDestroyPhysWorld(world);
			return NULL;
		}
	}
	return world;
}

wwPhysWorld* wwPhysScene_Duel(wwContext* context, bool gravity)
{
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	if (!gravity)
		def.gravity = (wwVec3){ 0.0, 0.0, 0.0 };
	wwPhysWorld* world = wwCreatePhysWorld(context, &def);
	if (!world)
		return NULL;
	wwCharacterDef a = wwDefaultCharacterDef();
	wwCharacterDef b = a;
	b.position.x = 1.5;
	b.facing = 3.14159265358979323846;
	if (!gravity)
	{
		a.balance = b.balance = false;
		a.floorHeight = b.floorHeight = -100.0;
	}
	if (wwCreateCharacter(world, &a) < 0 || wwCreateCharacter(world, &b) < 0)
	{
		wwDestroyPhysWorld(world);
		return NULL;
	}
	if (!gravity)
		for (int32_t c = 0; c < 2; ++c)
			wwCharacter_SetFloorHeight(world, c, -200.0);
	return world;
}

uint64_t wwPhysScene_DeterminismHash(wwContext* context, int32_t count, int32_t ticks)
{
	wwPhysWorld* world = wwPhysScene_Crowd(context, count, NULL);
	if (!world)
		return 0;
	for (int32_t t = 0; t < ticks; ++t)
	{
		for (int32_t c = 0; c < count; ++c)
			wwPhysScene_SetSwing(world, c, t / 60.0, 1.0 + 0.1 * c);
		wwPhysWorld_Step(world);
	}
	uint64_t h = wwPhysWorld_Hash(world);
	wwDestroyPhysWorld(world);
	return h;
}
