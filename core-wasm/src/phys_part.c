// The bodies world part (WW_PART_BODIES, src/world_part.h): a world's characters live
// in one physics world that steps with the world's tick (after the units) and enters
// the world's snapshot and hash. Not in use (no section, no hash words) until the
// first character is created, so every hash pinned before characters existed stays.
#include "phys_core.h"
#include "world_part.h"

#define WW_WORLD_CHARACTERS 64 // characters a world can hold
#define WW_DEF_WORDS 16 // the words of one character definition in the section

typedef struct wwBodiesPart
{
	wwPhysWorld* phys;
	int32_t count;
	wwCharacterDef defs[WW_WORLD_CHARACTERS]; // as created (the state lives in phys)
} wwBodiesPart;

static void ww_BodiesFree(wwContext* context, void* state)
{
	wwBodiesPart* part = state;
	if (!part)
		return;
	wwDestroyPhysWorld(part->phys);
	ww_Free(context, part);
}

static wwBodiesPart* ww_NewBodies(wwContext* context, double dt)
{
	wwBodiesPart* part = ww_Alloc(context, sizeof(wwBodiesPart));
	if (!part)
		return NULL;
	memset(part, 0, sizeof(*part));
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.timeStep = dt;
	def.bodyCapacity = WW_WORLD_CHARACTERS * WW_CHARACTER_BODY_COUNT;
	def.jointCapacity = WW_WORLD_CHARACTERS * (WW_CHARACTER_JOINT_COUNT + 1);
	def.contactCapacity = 64 * WW_WORLD_CHARACTERS;
	part->phys = wwCreatePhysWorld(context, &def);
	if (!part->phys)
	{
		ww_Free(context, part);
		return NULL;
	}
	return part;
}

// The definition's fields as words, in a fixed order (doubles by their bits).
static void ww_DefWords(const wwCharacterDef* d, uint64_t* out)
{
	double f[] = { d->position.x, d->position.y, d->position.z, d->facing, d->height, d->mass, d->strength, d->swordMass,
		d->swordLength, d->floorHeight, d->driveHertz, d->driveDampingRatio, d->friction };
	for (int i = 0; i < 13; ++i)
		memcpy(out + i, f + i, 8);
	out[13] = d->twoHanded ? 1u : 0u;
	out[14] = d->balance ? 1u : 0u;
	out[15] = d->group;
}

static bool ww_DefFromWords(const uint64_t* in, wwCharacterDef* d)
{
	double f[13];
	for (int i = 0; i < 13; ++i)
		memcpy(f + i, in + i, 8);
	if (in[13] > 1 || in[14] > 1 || in[15] > 0xffffffffu)
		return false;
	*d = wwDefaultCharacterDef();
	d->position = (wwVec3){ f[0], f[1], f[2] };
	d->facing = f[3];
	d->height = f[4];
	d->mass = f[5];
	d->strength = f[6];
	d->swordMass = f[7];
	d->swordLength = f[8];
	d->floorHeight = f[9];
	d->driveHertz = f[10];
	d->driveDampingRatio = f[11];
	d->friction = f[12];
	d->twoHanded = in[13] != 0;
	d->balance = in[14] != 0;
	d->group = (uint32_t)in[15];
	return true;
}

static size_t ww_BodiesSnapshotSize(const wwWorld* w)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return 0;
	size_t phys = wwPhysWorld_GetSnapshotSize(part->phys);
	return (8 + (size_t)part->count * WW_DEF_WORDS * 8 + phys + 7) & ~(size_t)7;
}

static void ww_BodiesSnapshotWrite(const wwWorld* w, uint8_t* out)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	size_t size = ww_BodiesSnapshotSize(w);
	memset(out, 0, size);
	uint64_t count = (uint64_t)part->count;
	memcpy(out, &count, 8);
	for (int32_t i = 0; i < part->count; ++i)
	{
		uint64_t words[WW_DEF_WORDS];
		ww_DefWords(part->defs + i, words);
		memcpy(out + 8 + (size_t)i * WW_DEF_WORDS * 8, words, sizeof(words));
	}
	size_t at = 8 + (size_t)part->count * WW_DEF_WORDS * 8;
	wwPhysWorld_Snapshot(part->phys, out + at, size - at);
}

// Rebuild the characters from their definitions, then restore their state.
static void* ww_BodiesSnapshotLoad(
	const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error)
{
	(void)restored;
	*error = WW_RESTORE_OK;
	if (size == 0)
		return NULL;
	*error = WW_RESTORE_BAD_VALUE;
	uint64_t count;
	if (size < 8)
		return NULL;
	memcpy(&count, bytes, 8);
	if (count == 0 || count > WW_WORLD_CHARACTERS || size < 8 + count * WW_DEF_WORDS * 8)
		return NULL;
	wwBodiesPart* part = ww_NewBodies(w->context, w->dt);
	if (!part)
	{
		*error = WW_RESTORE_OUT_OF_MEMORY;
		return NULL;
	}
	for (uint64_t i = 0; i < count; ++i)
	{
		uint64_t words[WW_DEF_WORDS];
		memcpy(words, bytes + 8 + i * WW_DEF_WORDS * 8, sizeof(words));
		if (!ww_DefFromWords(words, part->defs + i) || wwCreateCharacter(part->phys, part->defs + i) < 0)
		{
			ww_BodiesFree(w->context, part);
			return NULL;
		}
		part->count++;
	}
	size_t at = 8 + (size_t)count * WW_DEF_WORDS * 8;
	if (wwPhysWorld_Restore(part->phys, bytes + at, size - at, NULL) != WW_PHYS_RESTORE_OK)
	{
		ww_BodiesFree(w->context, part);
		return NULL;
	}
	*error = WW_RESTORE_OK;
	return part;
}

static uint64_t ww_BodiesHash(const wwWorld* w, uint64_t h)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return h;
	h = ww_HI(h, part->count);
	return ww_H(h, wwPhysWorld_Hash(part->phys));
}

static void ww_BodiesAfterUnits(wwWorld* w, const wwLevel* level)
{
	(void)level;
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (part)
		wwPhysWorld_Step(part->phys);
}

const wwWorldPart ww_bodiesPart = {
	.tag = WW_TAG('B', 'O', 'D', 'Y'),
	.snapshotSize = ww_BodiesSnapshotSize,
	.snapshotWrite = ww_BodiesSnapshotWrite,
	.snapshotLoad = ww_BodiesSnapshotLoad,
	.hash = ww_BodiesHash,
	.beforeUnits = NULL,
	.afterUnits = ww_BodiesAfterUnits,
	.free = ww_BodiesFree,
};

int32_t wwWorld_CreateCharacter(wwContext* context, wwWorldId world, const wwCharacterDef* def)
{
	wwWorld* w = ww_GetWorld(context, world);
	if (!w || !def)
		return -1;
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	bool created = false;
	if (!part)
	{
		part = ww_NewBodies(context, w->dt);
		if (!part)
			return -1;
		created = true;
	}
	int32_t index = part->count < WW_WORLD_CHARACTERS ? wwCreateCharacter(part->phys, def) : -1;
	if (index < 0)
	{
		if (created)
			ww_BodiesFree(context, part);
		return -1;
	}
	part->defs[part->count++] = *def;
	w->parts[WW_PART_BODIES] = part;
	return index;
}

wwPhysWorld* wwWorld_GetPhysics(wwContext* context, wwWorldId world)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwBodiesPart* part = w ? w->parts[WW_PART_BODIES] : NULL;
	return part ? part->phys : NULL;
}
