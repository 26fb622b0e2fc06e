// Sector movers (include/ww/mover.h): a floor or ceiling moving to a height at a speed,
// stepped first in each tick so the paths, the units and the player of that tick see the
// surfaces where they now are.
//
// State: one record per surface ever moved, in the order they were first moved, never
// removed (a stopped mover is the surface's moved height). Everything else here is
// derived from it and the level: the heights every reader sees (ww_WorldHeights), the
// surface -> mover index, and per-tick scratch (the tick's events, units by sector).
//
// Paths: a closed door closes its portals (path.c reads these heights), and a unit that
// planned round it, or found no way, plans again when the door opens. That must stay
// cheap, so a moving surface asks for re-plans only on the ticks its move changes which of
// its sector's portals a body can cross (the portals' pass bits, for each distinct body
// size among the units), not on every tick it moves.
#include "ww/mover.h"

#include "world_part.h"

#include <math.h>
#include <string.h>

typedef struct wwMover
{
	double height; // now, map units
	double target; // map units
	double speed; // map units per second
	double origin; // where the current move began: a REVERSE mover goes back here
	uint32_t sector;
	uint8_t surface; // WW_SURFACE_FLOOR or WW_SURFACE_CEILING
	uint8_t mode; // wwMoverMode
	uint8_t moving;
	uint8_t holding; // a WAIT mover is holding for a body
} wwMover;

// Distinct body sizes (height, step) the pass bits are taken for; beyond this many, a
// moving surface asks for re-plans every WW_MOVER_REPLAN_TICKS ticks instead.
#define WW_MOVER_BODY_CLASSES 8
#define WW_MOVER_REPLAN_TICKS 15
#define WW_MOVER_HEIGHT_LIMIT 1048576.0 // 2^20, the level's coordinate limit

// The part's state (w->parts[WW_PART_MOVERS]).
typedef struct wwMovers
{
	wwHeights heights; // first: ww_WorldHeights (world_core.h) reads it; v NULL: the level's
	wwMover* movers;
	uint32_t count, capacity;
	// Derived from the movers and the level (rebuilt by ww_SyncHeights).
	double* values; // floor, ceiling per sector: what heights shows
	uint32_t* bySurface; // mover index + 1 per sector surface, 0: none
	uint32_t valueCapacity; // sectors allocated
	// The last tick's events.
	wwMoverEvent* events;
	uint32_t eventCount, eventCapacity;
	// Per-tick scratch: unit slots by sector (counting sort), built on the first closing move.
	uint32_t* sectorStart; // sectorCount + 1
	uint32_t* sectorUnits;
	uint32_t sectorStartCapacity, sectorUnitCapacity;
	double classHeight[WW_MOVER_BODY_CLASSES], classStep[WW_MOVER_BODY_CLASSES];
	uint32_t classCount;
	bool classOverflow;
} wwMovers;

static wwMovers* ww_Movers(const wwWorld* w)
{
	return (wwMovers*)w->parts[WW_PART_MOVERS];
}

static void ww_FreeMovers(wwContext* c, void* state)
{
	wwMovers* m = state;
	if (m == NULL)
		return;
	ww_Free(c, m->movers);
	ww_Free(c, m->values);
	ww_Free(c, m->bySurface);
	ww_Free(c, m->events);
	ww_Free(c, m->sectorStart);
	ww_Free(c, m->sectorUnits);
	ww_Free(c, m);
}

// Rebuild the heights from the level and the movers; movers of sectors the level no
// longer has are dropped. False (nothing changed) when out of memory.
static bool ww_SyncHeights(wwContext* context, wwMovers* m, const wwLevel* level)
{
	uint32_t n = level->sectorCount;
	m->heights.v = NULL;
	m->heights.count = 0;
	if (n > m->valueCapacity)
	{
		double* values = ww_Alloc(context, sizeof(double) * 2 * n);
		uint32_t* bySurface = ww_Alloc(context, sizeof(uint32_t) * 2 * n);
		if (values == NULL || bySurface == NULL)
		{
			ww_Free(context, values);
			ww_Free(context, bySurface);
			return false; // the level's heights until the next sync (better than stale ones)
		}
		ww_Free(context, m->values);
		ww_Free(context, m->bySurface);
		m->values = values;
		m->bySurface = bySurface;
		m->valueCapacity = n;
	}
	for (uint32_t s = 0; s < n; ++s)
	{
		m->values[2 * s] = (double)level->sectors[s].floor;
		m->values[2 * s + 1] = (double)level->sectors[s].ceiling;
	}
	if (n > 0)
		memset(m->bySurface, 0, sizeof(uint32_t) * 2 * n);
	uint32_t kept = 0;
	for (uint32_t i = 0; i < m->count; ++i)
	{
		const wwMover* v = m->movers + i;
		if (v->sector >= n)
			continue;
		m->movers[kept] = *v;
		m->values[2 * v->sector + v->surface] = v->height;
		m->bySurface[2 * v->sector + v->surface] = ++kept;
	}
	m->count = kept;
	m->heights.v = m->values;
	m->heights.count = n;
	return true;
}

void ww_MoversLevelChanged(wwWorld* w, const wwLevel* level)
{
	if (ww_Movers(w) != NULL)
		ww_SyncHeights(w->context, ww_Movers(w), level);
}

static wwMovers* ww_EnsureMovers(wwWorld* w, const wwLevel* level)
{
	wwMovers* m = ww_Movers(w);
	if (m != NULL)
		return m->heights.v != NULL || ww_SyncHeights(w->context, m, level) ? m : NULL;
	m = ww_Alloc(w->context, sizeof(wwMovers));
	if (m == NULL)
		return NULL;
	memset(m, 0, sizeof(*m));
	if (!ww_SyncHeights(w->context, m, level))
	{
		ww_FreeMovers(w->context, m);
		return NULL;
	}
	w->parts[WW_PART_MOVERS] = m;
	return m;
}

static bool ww_SurfaceArgs(
	const wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface, wwWorld** w, const wwLevel** level)
{
	*w = ww_GetWorld(context, world);
	*level = *w != NULL ? ww_GetLevel(context, (*w)->level) : NULL;
	return *level != NULL && sector < (*level)->sectorCount && surface <= WW_SURFACE_CEILING;
}

static wwMover* ww_MoverOf(const wwWorld* w, uint32_t sector, uint32_t surface)
{
	const wwMovers* m = ww_Movers(w);
	if (m == NULL || m->heights.v == NULL || sector >= m->heights.count)
		return NULL;
	uint32_t k = m->bySurface[2 * sector + surface];
	return k ? m->movers + (k - 1) : NULL;
}

bool wwWorld_MoveSurface(
	wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface, double targetHeight, double speed, wwMoverMode mode)
{
	wwWorld* w;
	const wwLevel* level;
	if (!ww_SurfaceArgs(context, world, sector, surface, &w, &level) || !isfinite(targetHeight) ||
		fabs(targetHeight) > WW_MOVER_HEIGHT_LIMIT || !(speed > 0.0 && speed <= WW_MAX_MOVER_SPEED) ||
		(mode != WW_MOVER_REVERSE && mode != WW_MOVER_WAIT && mode != WW_MOVER_CRUSH))
		return false;
	wwMovers* m = ww_EnsureMovers(w, level);
	if (m == NULL)
		return false;
	wwMover* v = ww_MoverOf(w, sector, surface);
	if (v == NULL)
	{
		if (m->count == m->capacity && !ww_GrowArray(context, (void**)&m->movers, &m->capacity, m->count + 1, sizeof(wwMover)))
			return false;
		v = m->movers + m->count++;
		memset(v, 0, sizeof(*v));
		v->sector = sector;
		v->surface = (uint8_t)surface;
		v->height = m->values[2 * sector + surface];
		m->bySurface[2 * sector + surface] = m->count;
	}
	v->origin = v->height;
	v->target = targetHeight;
	v->speed = speed;
	v->mode = (uint8_t)mode;
	v->moving = 1; // even at its target already: the next step reports it reached
	v->holding = 0;
	return true;
}

static void ww_AddEvent(wwWorld* w, const wwMover* v, wwMoverEventKind kind, uint32_t unit)
{
	wwMovers* m = ww_Movers(w);
	if (m->eventCount == m->eventCapacity &&
		!ww_GrowArray(w->context, (void**)&m->events, &m->eventCapacity, m->eventCount + 1, sizeof(wwMoverEvent)))
		return; // out of memory: the event is lost, the move is not
	wwMoverEvent* e = m->events + m->eventCount++;
	memset(e, 0, sizeof(*e));
	e->sector = v->sector;
	e->surface = v->surface;
	e->kind = kind;
	e->height = v->height;
	if (unit != WW_NO_INDEX)
	{
		e->player = w->units[unit].player != 0;
		e->unit = e->player ? wwNullUnitId : ww_MakeUnitId(w, unit);
	}
	else
		e->unit = wwNullUnitId;
}

bool wwWorld_StopSurface(wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface)
{
	wwWorld* w;
	const wwLevel* level;
	if (!ww_SurfaceArgs(context, world, sector, surface, &w, &level))
		return false;
	wwMover* v = ww_MoverOf(w, sector, surface);
	if (v == NULL || !v->moving)
		return false;
	v->moving = 0;
	v->holding = 0;
	v->target = v->height;
	ww_AddEvent(w, v, WW_MOVER_EVENT_STOPPED, WW_NO_INDEX);
	return true;
}

double wwWorld_SurfaceHeight(const wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface)
{
	wwWorld* w;
	const wwLevel* level;
	if (!ww_SurfaceArgs(context, world, sector, surface, &w, &level))
		return NAN;
	const wwHeights* heights = ww_WorldHeights(w);
	return surface == WW_SURFACE_FLOOR ? ww_FloorOf(level, heights, (int32_t)sector)
									   : ww_CeilingOf(level, heights, (int32_t)sector);
}

bool wwWorld_SurfaceMoving(const wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface)
{
	wwWorld* w;
	const wwLevel* level;
	if (!ww_SurfaceArgs(context, world, sector, surface, &w, &level))
		return false;
	const wwMover* v = ww_MoverOf(w, sector, surface);
	return v != NULL && v->moving;
}

uint32_t wwWorld_GetMoverEvents(const wwContext* context, wwWorldId world, wwMoverEvent* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwMovers* m = w != NULL ? ww_Movers(w) : NULL;
	if (m == NULL || out == NULL)
		return 0;
	uint32_t n = m->eventCount < capacity ? m->eventCount : capacity;
	if (n > 0)
		memcpy(out, m->events, sizeof(wwMoverEvent) * n);
	return n;
}

uint32_t wwWorld_GetMoverEventCount(const wwContext* context, wwWorldId world)
{
	const wwWorld* w = ww_GetWorld(context, world);
	return w != NULL && ww_Movers(w) != NULL ? ww_Movers(w)->eventCount : 0;
}

uint32_t wwWorld_GetMovedSurfaces(const wwContext* context, wwWorldId world, wwMovedSurface* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwMovers* m = w != NULL ? ww_Movers(w) : NULL;
	if (m == NULL || out == NULL)
		return 0;
	uint32_t n = m->count < capacity ? m->count : capacity;
	for (uint32_t i = 0; i < n; ++i)
	{
		const wwMover* v = m->movers + i;
		out[i] = (wwMovedSurface){ v->sector, v->surface, v->height, v->moving != 0 };
	}
	return n;
}

// ---- the step ----

// The distinct body sizes among the live units (the player's proxy is one), for the pass bits.
static void ww_GatherBodyClasses(wwWorld* w)
{
	wwMovers* m = ww_Movers(w);
	m->classCount = 0;
	m->classOverflow = false;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		uint32_t k = 0;
		while (k < m->classCount && (m->classHeight[k] != u->height || m->classStep[k] != u->stepHeight))
			++k;
		if (k < m->classCount)
			continue;
		if (m->classCount == WW_MOVER_BODY_CLASSES)
		{
			m->classOverflow = true;
			return;
		}
		m->classHeight[k] = u->height;
		m->classStep[k] = u->stepHeight;
		m->classCount += 1;
	}
}

// The portals' pass bits of a sector for every body class, folded into one word.
static uint64_t ww_PassBits(const wwWorld* w, const wwLevel* level, uint32_t sector)
{
	const wwMovers* m = ww_Movers(w);
	uint64_t bits = 0;
	for (uint32_t k = 0; k < m->classCount; ++k)
		bits = bits * 0x100000001b3ull ^ ww_SectorPassSignature(w, level, (int32_t)sector, m->classHeight[k], m->classStep[k]);
	return bits;
}

// Unit slots by sector, slot order within a sector (a counting sort of this tick's sectors).
static bool ww_BuildSectorUnits(wwWorld* w, uint32_t sectorCount)
{
	wwMovers* m = ww_Movers(w);
	if (!ww_GrowArray(w->context, (void**)&m->sectorStart, &m->sectorStartCapacity, sectorCount + 1, sizeof(uint32_t)) ||
		!ww_GrowArray(w->context, (void**)&m->sectorUnits, &m->sectorUnitCapacity, w->s.unitCount + 1, sizeof(uint32_t)))
		return false;
	uint32_t* start = m->sectorStart;
	memset(start, 0, sizeof(uint32_t) * (sectorCount + 1));
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->sector >= 0 && (uint32_t)u->sector < sectorCount)
			start[u->sector + 1] += 1;
	}
	for (uint32_t s = 0; s < sectorCount; ++s)
		start[s + 1] += start[s];
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->sector >= 0 && (uint32_t)u->sector < sectorCount)
			m->sectorUnits[start[u->sector]++] = i;
	}
	for (uint32_t s = sectorCount; s > 0; --s)
		start[s] = start[s - 1];
	start[0] = 0;
	return true;
}

// A body's height under a surface: the player's proxy is the player (its height is the walker's).
static double ww_BodyHeight(const wwWorld* w, uint32_t slot)
{
	const wwUnit* u = w->units + slot;
	return u->player ? w->player.height : u->height;
}

// The bodies in the sector that a gap of `gap` would close on: the first (slot order) and
// the tallest height among them; WW_NO_INDEX when none.
static uint32_t ww_BodiesUnder(const wwWorld* w, uint32_t sector, double gap, double* tallest)
{
	const wwMovers* m = ww_Movers(w);
	uint32_t first = WW_NO_INDEX;
	*tallest = 0.0;
	for (uint32_t k = m->sectorStart[sector]; k < m->sectorStart[sector + 1]; ++k)
	{
		uint32_t slot = m->sectorUnits[k];
		double need = ww_BodyHeight(w, slot);
		if (need <= gap)
			continue;
		if (first == WW_NO_INDEX)
			first = slot;
		*tallest = ww_Max(*tallest, need);
	}
	return first;
}

// A crusher closes on every body in the way: a unit's order ends, the player is pressed to
// the floor by its walk (the ceiling it reads is below its head); each is reported.
static void ww_Crush(wwWorld* w, const wwMover* v, double gap)
{
	const wwMovers* m = ww_Movers(w);
	for (uint32_t k = m->sectorStart[v->sector]; k < m->sectorStart[v->sector + 1]; ++k)
	{
		uint32_t slot = m->sectorUnits[k];
		if (ww_BodyHeight(w, slot) <= gap)
			continue;
		wwUnit* u = w->units + slot;
		if (!u->player && u->state != WW_UNIT_HOLDING && ww_UnitIsMoving(u))
			wwUnit_Stop(w->context, ww_MakeUnitId(w, slot));
		ww_AddEvent(w, v, WW_MOVER_EVENT_CRUSHED, slot);
	}
}

// Where the mover goes this tick, given what is under it. `bodies` is built on demand.
static double ww_NextHeight(wwWorld* w, const wwLevel* level, wwMover* v, bool* bodies)
{
	wwMovers* m = ww_Movers(w);
	double step = v->speed * w->dt;
	double next = fabs(v->target - v->height) <= step ? v->target : v->height + (v->target > v->height ? step : -step);
	bool up = next > v->height;
	bool closing = next != v->height && (v->surface == WW_SURFACE_FLOOR) == up;
	if (!closing)
	{
		v->holding = 0;
		return next;
	}
	if (!*bodies)
		*bodies = ww_BuildSectorUnits(w, level->sectorCount);
	if (!*bodies)
		return next; // out of memory: move as if nothing were there
	uint32_t s = v->sector;
	double floor = v->surface == WW_SURFACE_FLOOR ? next : m->values[2 * s];
	double ceiling = v->surface == WW_SURFACE_CEILING ? next : m->values[2 * s + 1];
	double tallest;
	uint32_t first = ww_BodiesUnder(w, s, ceiling - floor, &tallest);
	if (first == WW_NO_INDEX)
	{
		v->holding = 0;
		return next;
	}
	if (v->mode == WW_MOVER_CRUSH)
	{
		ww_Crush(w, v, ceiling - floor);
		return next;
	}
	if (v->mode == WW_MOVER_REVERSE)
	{
		v->target = v->origin;
		v->origin = v->height;
		ww_AddEvent(w, v, WW_MOVER_EVENT_REVERSED, first);
		return v->height;
	}
	// WAIT: up to where the tallest body just fits, never back.
	double limit = v->surface == WW_SURFACE_FLOOR ? m->values[2 * s + 1] - tallest : m->values[2 * s] + tallest;
	next = up ? ww_Max(v->height, ww_Min(next, limit)) : ww_Min(v->height, ww_Max(next, limit));
	if (!v->holding)
		ww_AddEvent(w, v, WW_MOVER_EVENT_BLOCKED, first);
	v->holding = 1;
	return next;
}

// The part's beforeUnits: this tick's paths and moves see the surfaces where they now are.
static void ww_StepMovers(wwWorld* w, const wwLevel* level)
{
	wwMovers* m = ww_Movers(w);
	if (m == NULL)
		return;
	m->eventCount = 0;
	if (m->heights.v == NULL && !ww_SyncHeights(w->context, m, level))
		return; // out of memory since the last level change: the surfaces wait
	bool any = false;
	for (uint32_t i = 0; i < m->count && !any; ++i)
		any = m->movers[i].moving != 0;
	if (!any)
		return;
	ww_GatherBodyClasses(w);
	bool bodies = false;
	uint64_t changed = 0;
	for (uint32_t i = 0; i < m->count; ++i)
	{
		wwMover* v = m->movers + i;
		if (!v->moving)
			continue;
		uint64_t before = ww_PassBits(w, level, v->sector);
		double next = ww_NextHeight(w, level, v, &bodies);
		v->height = next;
		m->values[2 * v->sector + v->surface] = next;
		if (next == v->target)
		{
			v->moving = 0;
			v->holding = 0;
			ww_AddEvent(w, v, WW_MOVER_EVENT_REACHED, WW_NO_INDEX);
		}
		bool periodic = m->classOverflow && (w->s.tick % WW_MOVER_REPLAN_TICKS == 0 || !v->moving);
		if (periodic || ww_PassBits(w, level, v->sector) != before)
			changed |= 1ull << (v->sector & 63);
	}
	if (changed != 0)
		ww_RepathSectors(w, changed);
}

// ---- the state hash ----

// The movers in creation order, only in a world where one ever ran (any other world hashes
// as it did before movers existed). docs/core.md lists the fields.
static uint64_t ww_HashMovers(const wwWorld* w, uint64_t h)
{
	const wwMovers* m = ww_Movers(w);
	if (m == NULL || m->count == 0)
		return h;
	h = ww_HI(h, m->count);
	for (uint32_t i = 0; i < m->count; ++i)
	{
		const wwMover* v = m->movers + i;
		h = ww_HI(ww_HI(h, v->sector), v->surface);
		h = ww_HF(ww_HF(ww_HF(ww_HF(h, v->height), v->target), v->speed), v->origin);
		h = ww_HI(ww_HI(ww_HI(h, v->mode), v->moving), v->holding);
	}
	return h;
}

// ---- snapshot section: u32 count, u32 0, then the mover records (plain data, 40 bytes) ----

_Static_assert(sizeof(wwMover) == 40, "wwMover: the snapshot's record (no hidden padding)");

static size_t ww_MoversSnapshotSize(const wwWorld* w)
{
	const wwMovers* m = ww_Movers(w);
	return m == NULL || m->count == 0 ? 0 : 8 + sizeof(wwMover) * m->count;
}

static void ww_MoversSnapshotWrite(const wwWorld* w, uint8_t* out)
{
	const wwMovers* m = ww_Movers(w);
	uint32_t head[2] = { m->count, 0 };
	memcpy(out, head, 8);
	memcpy(out + 8, m->movers, sizeof(wwMover) * m->count);
}

static bool ww_MoverValid(const wwMover* v, uint32_t sectorCount)
{
	const double heights[] = { v->height, v->target, v->origin };
	for (size_t k = 0; k < 3; ++k)
	{
		if (!isfinite(heights[k]) || fabs(heights[k]) > WW_MOVER_HEIGHT_LIMIT)
			return false;
	}
	return v->speed > 0.0 && v->speed <= WW_MAX_MOVER_SPEED && v->sector < sectorCount && v->surface <= WW_SURFACE_CEILING &&
		v->mode <= WW_MOVER_CRUSH && v->moving <= 1 && v->holding <= 1;
}

static void* ww_MoversSnapshotLoad(
	const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error)
{
	(void)restored;
	*error = WW_RESTORE_OK;
	if (size == 0)
		return NULL;
	*error = WW_RESTORE_BAD_VALUE;
	const wwLevel* level = ww_GetLevel(w->context, w->level);
	uint32_t head[2];
	if (level == NULL || size < 8)
		return NULL;
	memcpy(head, bytes, 8);
	// At most one mover per surface: two per sector.
	if (head[1] != 0 || head[0] == 0 || head[0] > 2u * level->sectorCount || size != 8 + sizeof(wwMover) * (size_t)head[0])
		return NULL;
	wwMovers* m = ww_Alloc(w->context, sizeof(wwMovers));
	wwMover* movers = ww_Alloc(w->context, sizeof(wwMover) * head[0]);
	if (m == NULL || movers == NULL)
	{
		ww_Free(w->context, m);
		ww_Free(w->context, movers);
		*error = WW_RESTORE_OUT_OF_MEMORY;
		return NULL;
	}
	memset(m, 0, sizeof(*m));
	memcpy(movers, bytes + 8, sizeof(wwMover) * head[0]);
	m->movers = movers;
	m->count = m->capacity = head[0];
	bool valid = true;
	for (uint32_t i = 0; i < head[0] && valid; ++i)
		valid = ww_MoverValid(movers + i, level->sectorCount);
	if (valid && ww_SyncHeights(w->context, m, level))
	{
		// A surface listed twice would leave one record behind its index.
		uint32_t indexed = 0;
		for (uint32_t k = 0; k < 2 * level->sectorCount; ++k)
			indexed += m->bySurface[k] != 0;
		if (indexed == head[0] && m->count == head[0])
		{
			*error = WW_RESTORE_OK;
			return m;
		}
	}
	else if (valid)
		*error = WW_RESTORE_OUT_OF_MEMORY;
	ww_FreeMovers(w->context, m);
	return NULL;
}

const wwWorldPart ww_moverPart = {
	.tag = WW_TAG('M', 'O', 'V', 'R'),
	.snapshotSize = ww_MoversSnapshotSize,
	.snapshotWrite = ww_MoversSnapshotWrite,
	.snapshotLoad = ww_MoversSnapshotLoad,
	.hash = ww_HashMovers,
	.beforeUnits = ww_StepMovers,
	.afterUnits = NULL,
	.free = ww_FreeMovers,
};
