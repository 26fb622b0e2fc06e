// Sector light changes (include/ww/light.h): the lights part of a world (WW_PART_LIGHTS).
//
// State: one record per sector whose light was ever set, in the order first set, never
// removed (a finished fade is the sector's set level). A fade steps before the units each
// tick: it moves its remaining difference over its remaining ticks, so it ends exactly on
// its target whatever the rounding on the way.
#include "ww/light.h"

#include "world_part.h"

#include <math.h>
#include <string.h>

// What a snapshot may hold: sector indices below 2^20, the level's own limit (records of sectors a level edit
// removed are kept, unseen, so the current level does not bound them), one record each.
#define WW_LIGHT_MAX_SECTOR (1u << 20)

typedef struct wwLight
{
	double light; // now, 0..WW_MAX_LIGHT
	double target;
	uint32_t sector;
	uint32_t ticksLeft; // of the fade; 0: not fading
} wwLight;

// The part's state (w->parts[WW_PART_LIGHTS]).
typedef struct wwLights
{
	wwLight* lights;
	uint32_t count, capacity;
	// Derived: record index + 1 per sector (0: never set), so setting the lights of a long
	// list of sectors stays linear; rebuilt by ww_IndexLights.
	uint32_t* bySector;
	uint32_t bySectorCount;
} wwLights;

static wwLights* ww_Lights(const wwWorld* w)
{
	return (wwLights*)w->parts[WW_PART_LIGHTS];
}

static void ww_FreeLights(wwContext* c, void* state)
{
	wwLights* l = state;
	if (l == NULL)
		return;
	ww_Free(c, l->lights);
	ww_Free(c, l->bySector);
	ww_Free(c, l);
}

static wwLight* ww_FindLight(const wwLights* l, uint32_t sector)
{
	uint32_t at = l != NULL && sector < l->bySectorCount ? l->bySector[sector] : 0;
	return at ? l->lights + (at - 1) : NULL;
}

// The sector index covering sectors below `sectors` (and every record); false out of memory.
static bool ww_IndexLights(wwContext* context, wwLights* l, uint32_t sectors)
{
	for (uint32_t i = 0; i < l->count; ++i)
		sectors = l->lights[i].sector + 1 > sectors ? l->lights[i].sector + 1 : sectors;
	if (sectors > l->bySectorCount)
	{
		uint32_t* index = ww_Alloc(context, sizeof(uint32_t) * sectors);
		if (index == NULL)
			return false;
		ww_Free(context, l->bySector);
		l->bySector = index;
		l->bySectorCount = sectors;
	}
	memset(l->bySector, 0, sizeof(uint32_t) * l->bySectorCount);
	for (uint32_t i = 0; i < l->count; ++i)
		l->bySector[l->lights[i].sector] = i + 1;
	return true;
}

bool wwWorld_SetSectorLight(wwContext* context, wwWorldId id, uint32_t sector, double light, uint32_t fadeTicks)
{
	wwWorld* w = ww_GetWorld(context, id);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || sector >= level->sectorCount || !(light >= 0.0 && light <= WW_MAX_LIGHT) ||
		fadeTicks > WW_MAX_LIGHT_FADE_TICKS)
		return false;
	wwLights* l = ww_Lights(w);
	if (l == NULL)
	{
		l = ww_Alloc(context, sizeof(wwLights));
		if (l == NULL)
			return false;
		memset(l, 0, sizeof(*l));
		w->parts[WW_PART_LIGHTS] = l;
	}
	if (sector >= l->bySectorCount && !ww_IndexLights(context, l, level->sectorCount))
		return false;
	wwLight* v = ww_FindLight(l, sector);
	if (v == NULL)
	{
		if (!ww_GrowArray(context, (void**)&l->lights, &l->capacity, l->count + 1, sizeof(wwLight)))
			return false;
		v = l->lights + l->count++;
		v->sector = sector;
		v->light = (double)level->sectors[sector].light;
		l->bySector[sector] = l->count;
	}
	v->target = light;
	v->ticksLeft = fadeTicks;
	if (fadeTicks == 0 || v->light == light)
	{
		v->light = light;
		v->ticksLeft = 0;
	}
	return true;
}

double wwWorld_SectorLight(const wwContext* context, wwWorldId id, uint32_t sector)
{
	wwWorld* w = ww_GetWorld(context, id);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || sector >= level->sectorCount)
		return NAN;
	const wwLight* v = ww_FindLight(ww_Lights(w), sector);
	return v != NULL ? v->light : (double)level->sectors[sector].light;
}

uint32_t wwWorld_GetLitSectors(const wwContext* context, wwWorldId id, wwLitSector* out, uint32_t capacity)
{
	wwWorld* w = ww_GetWorld(context, id);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	const wwLights* l = w != NULL ? ww_Lights(w) : NULL;
	uint32_t n = 0;
	for (uint32_t i = 0; level != NULL && l != NULL && i < l->count && n < capacity; ++i)
	{
		const wwLight* v = l->lights + i;
		if (v->sector < level->sectorCount) // a sector an edit removed keeps its record, unseen
			out[n++] = (wwLitSector){ v->sector, v->light, v->ticksLeft > 0 };
	}
	return n;
}

// The part's beforeUnits: fades move one tick.
static void ww_StepLights(wwWorld* w, const wwLevel* level)
{
	(void)level;
	wwLights* l = ww_Lights(w);
	for (uint32_t i = 0; l != NULL && i < l->count; ++i)
	{
		wwLight* v = l->lights + i;
		if (v->ticksLeft == 0)
			continue;
		v->light = v->ticksLeft == 1 ? v->target : v->light + (v->target - v->light) / (double)v->ticksLeft;
		v->ticksLeft--;
	}
}

// ---- the state hash: the records in first-set order, only in a world where one was set ----

static uint64_t ww_HashLights(const wwWorld* w, uint64_t h)
{
	const wwLights* l = ww_Lights(w);
	if (l == NULL || l->count == 0)
		return h;
	h = ww_HI(h, l->count);
	for (uint32_t i = 0; i < l->count; ++i)
	{
		const wwLight* v = l->lights + i;
		h = ww_HI(ww_HI(h, v->sector), v->ticksLeft);
		h = ww_HF(ww_HF(h, v->light), v->target);
	}
	return h;
}

// ---- snapshot section: u32 count, u32 0, then the records (plain data, 24 bytes) ----

_Static_assert(sizeof(wwLight) == 24, "wwLight: the snapshot's record (no hidden padding)");

static size_t ww_LightsSnapshotSize(const wwWorld* w)
{
	const wwLights* l = ww_Lights(w);
	return l == NULL || l->count == 0 ? 0 : 8 + sizeof(wwLight) * l->count;
}

static void ww_LightsSnapshotWrite(const wwWorld* w, uint8_t* out)
{
	const wwLights* l = ww_Lights(w);
	uint32_t head[2] = { l->count, 0 };
	memcpy(out, head, 8);
	memcpy(out + 8, l->lights, sizeof(wwLight) * l->count);
}

static bool ww_LightValid(const wwLight* v)
{
	return v->light >= 0.0 && v->light <= WW_MAX_LIGHT && v->target >= 0.0 && v->target <= WW_MAX_LIGHT &&
		v->ticksLeft <= WW_MAX_LIGHT_FADE_TICKS && v->sector < WW_LIGHT_MAX_SECTOR;
}

static void* ww_LightsSnapshotLoad(
	const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error)
{
	(void)restored;
	*error = WW_RESTORE_OK;
	if (size == 0)
		return NULL;
	*error = WW_RESTORE_BAD_VALUE;
	uint32_t head[2];
	if (size < 8)
		return NULL;
	memcpy(head, bytes, 8);
	if (head[1] != 0 || head[0] == 0 || head[0] > WW_LIGHT_MAX_SECTOR || size != 8 + sizeof(wwLight) * (size_t)head[0])
		return NULL;
	wwLights* l = ww_Alloc(w->context, sizeof(wwLights));
	wwLight* lights = ww_Alloc(w->context, sizeof(wwLight) * head[0]);
	if (l == NULL || lights == NULL)
	{
		ww_Free(w->context, l);
		ww_Free(w->context, lights);
		*error = WW_RESTORE_OUT_OF_MEMORY;
		return NULL;
	}
	memset(l, 0, sizeof(*l));
	memcpy(lights, bytes + 8, sizeof(wwLight) * head[0]);
	l->lights = lights;
	l->count = l->capacity = head[0];
	bool valid = true;
	for (uint32_t i = 0; i < l->count && valid; ++i)
		valid = ww_LightValid(lights + i);
	if (valid && !ww_IndexLights(w->context, l, 0))
	{
		ww_FreeLights(w->context, l);
		*error = WW_RESTORE_OUT_OF_MEMORY;
		return NULL;
	}
	// One record per sector: a second record of a sector would leave the first unindexed.
	for (uint32_t i = 0; i < l->count && valid; ++i)
		valid = l->bySector[lights[i].sector] == i + 1;
	if (!valid)
	{
		ww_FreeLights(w->context, l);
		return NULL;
	}
	*error = WW_RESTORE_OK;
	return l;
}

const wwWorldPart ww_lightPart = {
	.tag = WW_TAG('L', 'I', 'T', 'E'),
	.snapshotSize = ww_LightsSnapshotSize,
	.snapshotWrite = ww_LightsSnapshotWrite,
	.snapshotLoad = ww_LightsSnapshotLoad,
	.hash = ww_HashLights,
	.beforeUnits = ww_StepLights,
	.afterUnits = NULL,
	.free = ww_FreeLights,
};
