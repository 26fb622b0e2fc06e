// Worlds and units: pools and handles, orders, the fixed tick, results, the state
// hash and snapshots. Movement and collision are in unit_move.c, paths in path.c,
// groups and formations in group.c.
#include "world_core.h"
#include "world_part.h"

#include <math.h>
#include <stddef.h>

// ---- own trigonometry (only + - * / and floor: identical on every IEEE target) ----

#define WW_PI 3.14159265358979323846
#define WW_TWO_PI 6.28318530717958647693

double wwSin(double x)
{
	if (!isfinite(x))
		return 0.0;
	x -= WW_TWO_PI * floor(x * (1.0 / WW_TWO_PI) + 0.5); // [-pi, pi]
	if (x > 0.5 * WW_PI)
		x = WW_PI - x;
	else if (x < -0.5 * WW_PI)
		x = -WW_PI - x;
	// Taylor series to x^17 on [-pi/2, pi/2]: error below 1e-13.
	double x2 = x * x;
	double t = 1.0 / 355687428096000.0;
	t = -1.0 / 1307674368000.0 + x2 * t;
	t = 1.0 / 6227020800.0 + x2 * t;
	t = -1.0 / 39916800.0 + x2 * t;
	t = 1.0 / 362880.0 + x2 * t;
	t = -1.0 / 5040.0 + x2 * t;
	t = 1.0 / 120.0 + x2 * t;
	t = -1.0 / 6.0 + x2 * t;
	return x + x * x2 * t;
}

double wwCos(double x)
{
	return wwSin(x + 0.5 * WW_PI);
}

// atan on [0, 1] by argument reduction to |z| <= tan(pi/12), then the series.
static double ww_AtanUnit(double t)
{
	const double sqrt3 = 1.73205080756887729353;
	double offset = 0.0;
	if (t > 0.26794919243112270647)
	{
		t = (t * sqrt3 - 1.0) / (t + sqrt3);
		offset = WW_PI / 6.0;
	}
	double z2 = t * t;
	double s = 1.0 / 17.0;
	s = -1.0 / 15.0 + z2 * s;
	s = 1.0 / 13.0 + z2 * s;
	s = -1.0 / 11.0 + z2 * s;
	s = 1.0 / 9.0 + z2 * s;
	s = -1.0 / 7.0 + z2 * s;
	s = 1.0 / 5.0 + z2 * s;
	s = -1.0 / 3.0 + z2 * s;
	return offset + t + t * z2 * s;
}

double wwAtan2(double y, double x)
{
	if (!isfinite(x) || !isfinite(y) || (x == 0.0 && y == 0.0))
		return 0.0;
	double ax = fabs(x), ay = fabs(y);
	double a = ay <= ax ? ww_AtanUnit(ay / ax) : 0.5 * WW_PI - ww_AtanUnit(ax / ay);
	if (x < 0.0)
		a = WW_PI - a;
	return y < 0.0 ? -a : a;
}

// ---- defaults ----

wwWorldDef wwDefaultWorldDef(void)
{
	wwWorldDef def;
	memset(&def, 0, sizeof(def));
	def.level = wwNullLevelId;
	def.timeStep = 1.0 / 60.0;
	def.pathBudget = 4096;
	def.unitCapacity = 256;
	def.rememberTime = 1.5;
	def.gridCellSize = 0.0;
	return def;
}

wwUnitDef wwDefaultUnitDef(void)
{
	wwUnitDef def;
	memset(&def, 0, sizeof(def));
	def.hardRadius = 16.0;
	def.softRadius = 24.0;
	def.height = 56.0;
	def.stepHeight = 24.0;
	def.maxSpeed = 160.0;
	def.acceleration = 640.0;
	def.deceleration = 960.0;
	def.turnRate = WW_TWO_PI;
	def.turnRadius = 0.0;
	def.arriveDistance = 0.0; // 0: hardRadius / 2
	def.priority = 0;
	def.group = wwNullGroupId;
	return def;
}

wwGroupDef wwDefaultGroupDef(void)
{
	wwGroupDef def;
	memset(&def, 0, sizeof(def));
	def.shape = WW_FORMATION_BOX;
	def.spacing = 48.0;
	def.turnRate = 0.5 * WW_PI;
	return def;
}

// ---- pools ----

wwWorld* ww_GetWorld(const wwContext* context, wwWorldId id)
{
	if (context == NULL || id.index1 == 0 || id.index1 > WW_MAX_WORLDS)
		return NULL;
	wwWorld* w = context->worlds[id.index1 - 1];
	if (w == NULL || context->worldGenerations[id.index1 - 1] != id.generation)
		return NULL;
	return w;
}

static wwWorld* ww_WorldOfIndex(const wwContext* context, uint16_t world1)
{
	if (context == NULL || world1 == 0 || world1 > WW_MAX_WORLDS)
		return NULL;
	return context->worlds[world1 - 1];
}

wwUnit* ww_GetUnit(const wwContext* context, wwUnitId id, wwWorld** world)
{
	wwWorld* w = ww_WorldOfIndex(context, id.world1);
	if (w == NULL || id.index1 == 0 || id.index1 > w->s.unitCount)
		return NULL;
	wwUnit* u = w->units + (id.index1 - 1);
	if (!u->alive || u->generation != id.generation || u->player)
		return NULL; // dead, stale, or the player's proxy (not a unit to the API)
	if (world)
		*world = w;
	return u;
}

wwGroup* ww_GetGroup(const wwContext* context, wwGroupId id, wwWorld** world)
{
	wwWorld* w = ww_WorldOfIndex(context, id.world1);
	if (w == NULL || id.index1 == 0 || id.index1 > w->s.groupCount)
		return NULL;
	wwGroup* g = w->groups + (id.index1 - 1);
	if (!g->alive || g->generation != id.generation)
		return NULL;
	if (world)
		*world = w;
	return g;
}

uint16_t ww_WorldIndex1(const wwWorld* w)
{
	for (int i = 0; i < WW_MAX_WORLDS; ++i)
	{
		if (w->context->worlds[i] == w)
			return (uint16_t)(i + 1);
	}
	return 0;
}

wwUnitId ww_MakeUnitId(const wwWorld* w, uint32_t slot)
{
	wwUnitId id = { (uint16_t)(slot + 1), ww_WorldIndex1(w), w->units[slot].generation };
	return id;
}

// Grow an array of `count` items of `size` bytes to hold `needed`; new bytes are zero.
bool ww_GrowArray(wwContext* context, void** array, uint32_t* capacity, uint32_t needed, size_t size)
{
	if (needed <= *capacity)
		return true;
	uint32_t c = *capacity ? *capacity : 16;
	while (c < needed)
		c = c > 0x7fffffffu / 2 ? needed : c * 2;
	void* p = ww_Alloc(context, (size_t)c * size);
	if (p == NULL)
		return false;
	memset(p, 0, (size_t)c * size);
	if (*array != NULL)
	{
		memcpy(p, *array, (size_t)*capacity * size);
		ww_Free(context, *array);
	}
	*array = p;
	*capacity = c;
	return true;
}

static bool ww_ReserveUnits(wwWorld* w, uint32_t needed)
{
	if (needed <= w->unitCapacity)
		return true;
	uint32_t c1 = w->unitCapacity, c2 = w->unitCapacity, c3 = w->unitCapacity;
	if (!ww_GrowArray(w->context, (void**)&w->units, &c1, needed, sizeof(wwUnit)) ||
		!ww_GrowArray(w->context, (void**)&w->paths, &c2, needed, sizeof(wwUnitPath)) ||
		!ww_GrowArray(w->context, (void**)&w->nextFree, &c3, needed, sizeof(uint32_t)))
		return false;
	// The three grow in step from the same capacity, so they agree.
	w->unitCapacity = c1 < c2 ? (c1 < c3 ? c1 : c3) : (c2 < c3 ? c2 : c3);
	return true;
}

extern const wwWorldPart ww_bodiesPart; // phys_part.c
extern const wwWorldPart ww_scriptsPart; // script_state.c
extern const wwWorldPart ww_lightPart; // light.c

// The parts, in tick order (world_part.h); NULL: not built yet.
const wwWorldPart* const ww_worldParts[WW_PART_COUNT] = {
	[WW_PART_MOVERS] = &ww_moverPart,
	[WW_PART_BODIES] = &ww_bodiesPart,
	[WW_PART_SCRIPTS] = &ww_scriptsPart,
	[WW_PART_LIGHTS] = &ww_lightPart,
};

static void ww_FreeWorld(wwWorld* w)
{
	wwContext* c = w->context;
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		if (ww_worldParts[i] != NULL)
			ww_worldParts[i]->free(c, w->parts[i]);
	}
	ww_ScriptDebugFree(c, w->scriptDebug);
	ww_MoveLibraryFree(c, w->moveLibrary);
	ww_DestroyNavGraph(w);
	ww_Free(c, w->units);
	ww_Free(c, w->paths);
	ww_Free(c, w->nextFree);
	ww_Free(c, w->groups);
	ww_Free(c, w->slotOffsets);
	ww_Free(c, w->collisions);
	ww_Free(c, w->collisionIndex);
	ww_Free(c, w->requests);
	ww_Free(c, w->cellStart);
	ww_Free(c, w->cellUnits);
	ww_Free(c, w->playerDiscs);
	ww_Free(c, w);
}

wwWorldId wwCreateWorld(wwContext* context, const wwWorldDef* def)
{
	if (context == NULL || def == NULL || !(def->timeStep > 0.0 && def->timeStep <= 1.0) || !isfinite(def->rememberTime) ||
		def->rememberTime < 0.0 || !(def->gridCellSize >= 0.0 && isfinite(def->gridCellSize)))
		return wwNullWorldId;
	const wwLevel* level = ww_GetLevel(context, def->level);
	if (level == NULL)
		return wwNullWorldId;
	int slot = -1;
	for (int i = 0; i < WW_MAX_WORLDS && slot < 0; ++i)
	{
		if (context->worlds[i] == NULL)
			slot = i;
	}
	if (slot < 0)
		return wwNullWorldId;
	wwWorld* w = ww_Alloc(context, sizeof(wwWorld));
	if (w == NULL)
		return wwNullWorldId;
	memset(w, 0, sizeof(*w));
	w->context = context;
	w->level = def->level;
	w->dt = def->timeStep;
	w->pathBudget = def->pathBudget ? def->pathBudget : 1;
	w->rememberTime = def->rememberTime;
	w->gridCellFixed = def->gridCellSize;
	w->turnMemo.cosAngle = w->turnMemo.sinAngle = NAN;
	w->s.freeUnit = WW_NO_INDEX;
	w->s.random = ww_SeedRandom(def->seed);
	w->player.sector = -1;
	w->player.unit = WW_NO_INDEX; // no player
	uint32_t capacity = def->unitCapacity ? def->unitCapacity : 16;
	if (capacity > WW_MAX_UNITS)
		capacity = WW_MAX_UNITS;
	uint32_t rc = 0;
	if (!ww_ReserveUnits(w, capacity) || !ww_BuildNavGraph(w, level) ||
		!ww_GrowArray(context, (void**)&w->requests, &rc, 64, sizeof(wwPathRequest)))
	{
		ww_FreeWorld(w);
		return wwNullWorldId;
	}
	w->requestCapacity = rc;
	context->worlds[slot] = w;
	wwWorldId id = { (uint16_t)(slot + 1), context->worldGenerations[slot] };
	return id;
}

void wwDestroyWorld(wwContext* context, wwWorldId id)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return;
	int slot = id.index1 - 1;
	context->worlds[slot] = NULL;
	uint16_t g = (uint16_t)(context->worldGenerations[slot] + 1);
	context->worldGenerations[slot] = g > 0x7fff || g == 0 ? 1 : g;
	ww_FreeWorld(w);
}

void ww_DestroyAllWorlds(wwContext* context)
{
	for (int i = 0; i < WW_MAX_WORLDS; ++i)
	{
		if (context->worlds[i] != NULL)
		{
			ww_FreeWorld(context->worlds[i]);
			context->worlds[i] = NULL;
		}
	}
}

bool wwWorld_IsValid(const wwContext* context, wwWorldId world)
{
	return ww_GetWorld(context, world) != NULL;
}

// ---- geometry edits ----

// A 64-bit mask with bit (s & 63) for every sector whose data differs between the levels.
static uint64_t ww_ChangedSectors(const wwLevel* a, const wwLevel* b)
{
	uint64_t mask = 0;
	uint32_t n = a->sectorCount > b->sectorCount ? a->sectorCount : b->sectorCount;
	for (uint32_t s = 0; s < n; ++s)
	{
		bool changed = s >= a->sectorCount || s >= b->sectorCount;
		if (!changed)
		{
			const wwSector* x = a->sectors + s;
			const wwSector* y = b->sectors + s;
			changed = x->floor != y->floor || x->ceiling != y->ceiling || x->edgeCount != y->edgeCount;
			for (uint32_t k = 0; !changed && k < x->edgeCount; ++k)
			{
				const wwEdge* e = a->edges + x->firstEdge + k;
				const wwEdge* f = b->edges + y->firstEdge + k;
				changed = e->ax != f->ax || e->ay != f->ay || e->bx != f->bx || e->by != f->by || e->neighbor != f->neighbor ||
					e->isWall != f->isWall;
			}
		}
		if (changed)
			mask |= 1ull << (s & 63);
	}
	return mask;
}

// Units with a path through a changed sector (or none found, or with `partial` a partial
// one) plan again; so do groups in `groupMode` and failed ones.
static void ww_Repath(wwWorld* w, uint64_t changed, bool partial, uint8_t groupMode)
{
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		bool pathing = u->state == WW_UNIT_MOVING || u->state == WW_UNIT_PATH_FAILED;
		if (u->order != WW_ORDER_NONE && u->order != WW_ORDER_FORMATION && pathing &&
			((w->paths[i].sectorMask & changed) != 0 || u->state == WW_UNIT_PATH_FAILED || (partial && u->pathPartial)))
		{
			u->state = WW_UNIT_WAITING_FOR_PATH;
			w->paths[i].cornerCount = 0;
			w->s.repaths += 1;
			ww_RequestPath(w, i);
		}
	}
	for (uint32_t g = 0; g < w->s.groupCount; ++g)
	{
		wwGroup* gr = w->groups + g;
		if (gr->alive && (gr->mode == groupMode || gr->mode == WW_GROUP_FAILED))
		{
			gr->mode = WW_GROUP_WAITING_FOR_PATH;
			gr->pathPending = 1;
			ww_RequestPath(w, g | 0x80000000u);
		}
	}
}

bool wwWorld_SetLevel(wwContext* context, wwWorldId id, wwLevelId levelId)
{
	wwWorld* w = ww_GetWorld(context, id);
	const wwLevel* next = ww_GetLevel(context, levelId);
	if (w == NULL || next == NULL)
		return false;
	const wwLevel* previous = ww_GetLevel(context, w->level);
	// The same level again means it was patched in place (wwLevel_Patch): nothing is
	// left to compare with, so every moving unit repaths.
	uint64_t changed = previous != NULL && previous != next ? ww_ChangedSectors(previous, next) : ~0ull;
	w->level = levelId; // the graph is rebuilt in place: the mesh keeps the triangles of unchanged sectors
	if (!ww_BuildNavGraph(w, next))
		return false;
	ww_MoversLevelChanged(w, next);
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (u->alive)
			u->sector = ww_LocateIndexed(next, u->x, u->y);
	}
	ww_Repath(w, changed, false, WW_GROUP_FORMED);
	return true;
}

void ww_RepathSectors(wwWorld* w, uint64_t changed)
{
	// A partial path may end before the sector that changed (its mask has only the sectors
	// it crosses): it plans again too. Formed groups keep going; failed ones try again.
	ww_Repath(w, changed, true, WW_GROUP_FAILED);
}

// ---- units ----

static bool ww_UnitDefValid(const wwUnitDef* d)
{
	const double v[] = { d->position.x, d->position.y, d->heading, d->hardRadius, d->softRadius, d->height, d->stepHeight,
		d->maxSpeed, d->acceleration, d->deceleration, d->turnRate, d->turnRadius, d->arriveDistance };
	for (size_t i = 0; i < sizeof(v) / sizeof(v[0]); ++i)
	{
		if (!isfinite(v[i]))
			return false;
	}
	return d->hardRadius > 0.0 && d->softRadius >= d->hardRadius && d->height > 0.0 && d->stepHeight >= 0.0 &&
		d->maxSpeed > 0.0 && d->acceleration > 0.0 && d->deceleration > 0.0 && d->turnRate > 0.0 && d->turnRadius >= 0.0 &&
		d->arriveDistance >= 0.0 && fabs(d->position.x) < 1e7 && fabs(d->position.y) < 1e7;
}

// The movement fields a definition sets (creation and wwUnit_SetDef share them).
static void ww_ApplyUnitDef(wwUnit* u, const wwUnitDef* def)
{
	u->hard = def->hardRadius;
	u->soft = def->softRadius;
	u->height = def->height;
	u->stepHeight = def->stepHeight;
	u->maxSpeed = def->maxSpeed;
	u->accel = def->acceleration;
	u->decel = def->deceleration;
	u->turnRate = def->turnRate;
	u->turnRadius = def->turnRadius;
	u->arrive = def->arriveDistance > 0.0 ? def->arriveDistance : 0.5 * def->hardRadius;
}

wwUnitDef ww_UnitDefOf(const wwUnit* u)
{
	wwUnitDef def = wwDefaultUnitDef();
	def.hardRadius = u->hard;
	def.softRadius = u->soft;
	def.height = u->height;
	def.stepHeight = u->stepHeight;
	def.maxSpeed = u->maxSpeed;
	def.acceleration = u->accel;
	def.deceleration = u->decel;
	def.turnRate = u->turnRate;
	def.turnRadius = u->turnRadius;
	def.arriveDistance = u->arrive;
	def.priority = u->priority;
	return def;
}

wwUnitId wwWorld_CreateUnit(wwContext* context, wwWorldId id, const wwUnitDef* def)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL || def == NULL || !ww_UnitDefValid(def))
		return wwNullUnitId;
	uint32_t slot;
	if (w->s.freeUnit != WW_NO_INDEX)
	{
		slot = w->s.freeUnit;
		w->s.freeUnit = w->nextFree[slot];
	}
	else
	{
		if (w->s.unitCount >= WW_MAX_UNITS || !ww_ReserveUnits(w, w->s.unitCount + 1))
			return wwNullUnitId;
		slot = w->s.unitCount++;
		w->units[slot].generation = 1;
	}
	wwUnit* u = w->units + slot;
	uint16_t generation = u->generation;
	memset(u, 0, sizeof(*u));
	memset(w->paths + slot, 0, sizeof(wwUnitPath));
	w->nextFree[slot] = WW_NO_INDEX;
	u->generation = generation;
	u->alive = 1;
	u->x = def->position.x;
	u->y = def->position.y;
	u->dirX = wwCos(def->heading);
	u->dirY = wwSin(def->heading);
	ww_ApplyUnitDef(u, def);
	u->speedScale = 1.0;
	u->priority = def->priority;
	u->userTag = def->userTag;
	u->group = WW_NO_INDEX;
	u->blockedBy = WW_NO_INDEX;
	u->patrolStep = 1;
	u->state = WW_UNIT_IDLE;
	const wwLevel* level = ww_GetLevel(context, w->level);
	u->sector = level ? ww_LocateIndexed(level, u->x, u->y) : -1;
	ww_ResetPredictions(w, slot);
	wwUnitId uid = ww_MakeUnitId(w, slot);
	if (def->group.index1 != 0)
		wwGroup_AddUnit(context, def->group, uid);
	return uid;
}

// Drop every collision record that names a slot (before the slot can be reused).
static void ww_ForgetCollisionsOf(wwWorld* w, uint32_t slot)
{
	for (uint32_t i = 0; i < w->s.collisionCount; ++i)
	{
		wwCollision* c = w->collisions + i;
		if (c->a == slot || c->b == slot)
			c->state = 0xff; // removed by the next compaction
	}
	ww_CompactCollisions(w);
}

void wwWorld_DestroyUnit(wwContext* context, wwUnitId id)
{
	wwWorld* w;
	if (ww_GetUnit(context, id, &w) != NULL)
		ww_DestroyUnitSlot(w, id.index1 - 1);
}

void ww_DestroyUnitSlot(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	ww_ForgetCollisionsOf(w, slot);
	if (u->group != WW_NO_INDEX && w->groups[u->group].alive)
		w->groups[u->group].memberCount += 0; // indices stay; the group skips dead members
	uint16_t generation = (uint16_t)(u->generation + 1);
	memset(u, 0, sizeof(*u));
	memset(w->paths + slot, 0, sizeof(wwUnitPath));
	u->generation = generation > 0x7fff ? 1 : generation;
	w->nextFree[slot] = w->s.freeUnit;
	w->s.freeUnit = slot;
}

bool wwUnit_IsValid(const wwContext* context, wwUnitId unit)
{
	return ww_GetUnit(context, unit, NULL) != NULL;
}

// ---- live edits and inspection (the editor's preview) ----

bool wwUnit_SetDef(wwContext* context, wwUnitId id, const wwUnitDef* def)
{
	wwWorld* w;
	wwUnit* u = ww_GetUnit(context, id, &w);
	if (u == NULL || def == NULL)
		return false;
	// Validate against the unit's own position: the def's position is ignored.
	wwUnitDef check = *def;
	check.position = wwMakeVec2(u->x, u->y);
	check.heading = 0.0;
	if (!ww_UnitDefValid(&check))
		return false;
	bool resized = u->hard != def->hardRadius || u->height != def->height || u->stepHeight != def->stepHeight;
	ww_ApplyUnitDef(u, def);
	u->priority = def->priority;
	if (u->speed > u->maxSpeed)
		u->speed = u->maxSpeed;
	u->predDirty = 1; // predictions were made with the old speed and size
	uint32_t slot = id.index1 - 1;
	bool pathing = u->state == WW_UNIT_MOVING || u->state == WW_UNIT_PATH_FAILED;
	if (resized && pathing && (u->order == WW_ORDER_MOVE || u->order == WW_ORDER_PATROL))
	{
		w->s.repaths += 1;
		ww_SetUnitPathToPoint(w, slot);
	}
	return true;
}

uint32_t wwUnit_GetPath(const wwContext* context, wwUnitId id, wwVec2* out, uint32_t capacity)
{
	wwWorld* w;
	const wwUnit* u = ww_GetUnit(context, id, &w);
	// A formation member steers to its slot: a path left from an earlier order is not followed.
	if (out == NULL || u == NULL || (u->order != WW_ORDER_MOVE && u->order != WW_ORDER_PATROL))
		return 0;
	const wwUnitPath* p = w->paths + (id.index1 - 1);
	uint32_t n = 0;
	for (uint32_t k = p->cornerIndex; k < p->cornerCount && n < capacity; ++k)
		out[n++] = p->corners[k];
	return n;
}

bool wwUnit_GetInfo(const wwContext* context, wwUnitId id, wwUnitInfo* out)
{
	wwWorld* w;
	const wwUnit* u = ww_GetUnit(context, id, &w);
	if (u == NULL || out == NULL)
		return false;
	const wwUnitPath* p = w->paths + (id.index1 - 1);
	memset(out, 0, sizeof(*out));
	out->orderKind = u->order;
	out->orderIndex = p->orderIndex;
	out->orderCount = p->orderCount;
	bool following = u->order == WW_ORDER_MOVE || u->order == WW_ORDER_PATROL;
	out->cornersLeft = following && p->cornerCount > p->cornerIndex ? p->cornerCount - p->cornerIndex : 0;
	out->group = wwNullGroupId;
	if (u->group != WW_NO_INDEX && w->groups[u->group].alive)
	{
		wwGroupId g = { (uint16_t)(u->group + 1), ww_WorldIndex1(w), w->groups[u->group].generation };
		out->group = g;
		out->groupIndex = u->groupIndex;
		out->hasSlot = wwGroup_GetSlot(context, g, u->groupIndex, &out->slot);
	}
	return true;
}

void ww_RequestPath(wwWorld* w, uint32_t who)
{
	if (w->s.requestCount == w->requestCapacity)
	{
		// Grow the ring: unroll it into a fresh array.
		uint32_t c = w->requestCapacity * 2;
		wwPathRequest* p = ww_Alloc(w->context, sizeof(wwPathRequest) * c);
		if (p == NULL)
			return; // out of memory: the unit stays WaitingForPath until a later order
		for (uint32_t i = 0; i < w->s.requestCount; ++i)
			p[i] = w->requests[(w->s.requestHead + i) % w->requestCapacity];
		ww_Free(w->context, w->requests);
		w->requests = p;
		w->requestCapacity = c;
		w->s.requestHead = 0;
	}
	uint32_t serial = (who & 0x80000000u) ? 0 : w->units[who].orderSerial;
	wwPathRequest r = { who, serial };
	w->requests[(w->s.requestHead + w->s.requestCount) % w->requestCapacity] = r;
	w->s.requestCount += 1;
}

// The unit heads for order point orderIndex: queue a path request.
void ww_SetUnitPathToPoint(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	wwUnitPath* p = w->paths + slot;
	u->state = WW_UNIT_WAITING_FOR_PATH;
	p->cornerCount = 0;
	p->cornerIndex = 0;
	u->finalPoint = (uint8_t)(u->order == WW_ORDER_MOVE && p->orderIndex + 1 >= p->orderCount);
	u->predDirty = 1;
	ww_RequestPath(w, slot);
}

static bool ww_PointsValid(const wwVec2* points, uint32_t count)
{
	if (points == NULL || count == 0 || count > WW_MAX_ORDER_POINTS)
		return false;
	for (uint32_t i = 0; i < count; ++i)
	{
		if (!isfinite(points[i].x) || !isfinite(points[i].y) || fabs(points[i].x) > 1e7 || fabs(points[i].y) > 1e7)
			return false;
	}
	return true;
}

// A new order cancels cooperation in progress and forgets remembered collisions (serial).
static void ww_BeginOrder(wwUnit* u, wwOrderKind kind)
{
	u->order = (uint8_t)kind;
	u->orderSerial += 1;
	u->moveOut = 0;
	u->avoiding = 0;
	u->flags = 0;
	u->patrolStep = 1;
	u->blockedTicks = 0;
	u->stuckTicks = 0;
	u->escapeTicks = 0;
	u->predDirty = 1;
}

static bool ww_GiveOrder(
	wwContext* context, wwUnitId id, const wwVec2* points, uint32_t count, wwOrderKind kind, wwPatrolMode mode)
{
	wwWorld* w;
	wwUnit* u = ww_GetUnit(context, id, &w);
	if (u == NULL || !ww_PointsValid(points, count))
		return false;
	uint32_t slot = id.index1 - 1;
	ww_BeginOrder(u, kind);
	u->patrolMode = (uint8_t)mode;
	wwUnitPath* p = w->paths + slot;
	for (uint32_t i = 0; i < count; ++i)
	{
		p->orderX[i] = points[i].x;
		p->orderY[i] = points[i].y;
	}
	p->orderCount = count;
	p->orderIndex = 0;
	ww_SetUnitPathToPoint(w, slot);
	return true;
}

bool wwUnit_MoveTo(wwContext* context, wwUnitId unit, wwVec2 goal)
{
	return ww_GiveOrder(context, unit, &goal, 1, WW_ORDER_MOVE, WW_PATROL_LOOP);
}

bool wwUnit_FollowWaypoints(wwContext* context, wwUnitId unit, const wwVec2* points, uint32_t count)
{
	return ww_GiveOrder(context, unit, points, count, WW_ORDER_MOVE, WW_PATROL_LOOP);
}

bool wwUnit_Patrol(wwContext* context, wwUnitId unit, const wwVec2* points, uint32_t count, wwPatrolMode mode)
{
	if (mode != WW_PATROL_LOOP && mode != WW_PATROL_PING_PONG)
		return false;
	if (count < 2)
		return ww_GiveOrder(context, unit, points, count, WW_ORDER_MOVE, WW_PATROL_LOOP);
	return ww_GiveOrder(context, unit, points, count, WW_ORDER_PATROL, mode);
}

static bool ww_Halt(wwContext* context, wwUnitId id, wwUnitState state)
{
	wwWorld* w;
	wwUnit* u = ww_GetUnit(context, id, &w);
	if (u == NULL)
		return false;
	ww_BeginOrder(u, WW_ORDER_NONE);
	u->state = (uint8_t)state;
	w->paths[id.index1 - 1].orderCount = 0;
	w->paths[id.index1 - 1].cornerCount = 0;
	return true;
}

bool wwUnit_Stop(wwContext* context, wwUnitId unit)
{
	return ww_Halt(context, unit, WW_UNIT_IDLE);
}

bool wwUnit_Hold(wwContext* context, wwUnitId unit)
{
	return ww_Halt(context, unit, WW_UNIT_HOLDING);
}

bool ww_UnitIsHigher(const wwWorld* w, uint32_t a, uint32_t b)
{
	int32_t pa = w->units[a].priority, pb = w->units[b].priority;
	return pa > pb || (pa == pb && a < b);
}

static void ww_FillState(const wwWorld* w, uint32_t slot, wwUnitStateRecord* r)
{
	const wwUnit* u = w->units + slot;
	r->position = wwMakeVec2(u->x, u->y);
	r->heading = wwAtan2(u->dirY, u->dirX);
	r->speed = u->speed;
	r->state = (wwUnitState)u->state;
	r->sector = u->sector;
	r->flags = u->flags;
	r->id = ww_MakeUnitId(w, slot);
}

bool wwUnit_GetState(const wwContext* context, wwUnitId unit, wwUnitStateRecord* out)
{
	wwWorld* w;
	if (out == NULL || ww_GetUnit(context, unit, &w) == NULL)
		return false;
	ww_FillState(w, unit.index1 - 1, out);
	return true;
}

uint32_t wwUnit_GetPredictions(const wwContext* context, wwUnitId unit, wwVec2* out, uint32_t capacity)
{
	wwWorld* w;
	const wwUnit* u = ww_GetUnit(context, unit, &w);
	if (u == NULL || out == NULL)
		return 0;
	uint32_t n = capacity < WW_PREDICTION_COUNT ? capacity : WW_PREDICTION_COUNT;
	for (uint32_t k = 0; k < n; ++k)
	{
		uint32_t r = (u->predHead + k) % WW_PREDICTION_COUNT;
		out[k] = wwMakeVec2(u->predX[r], u->predY[r]);
	}
	return n;
}

uint32_t wwWorld_GetUnitStates(const wwContext* context, wwWorldId id, wwUnitStateRecord* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL || out == NULL)
		return 0;
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.unitCount && n < capacity; ++i)
	{
		if (w->units[i].alive && !w->units[i].player)
			ww_FillState(w, i, out + n++);
	}
	return n;
}

uint32_t wwWorld_GetCollisions(const wwContext* context, wwWorldId id, wwCollisionRecord* out, uint32_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL || out == NULL)
		return 0;
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.collisionCount && n < capacity; ++i)
	{
		const wwCollision* c = w->collisions + i;
		if (w->units[c->a].player || w->units[c->b].player)
			continue; // with the player's proxy: not a pair of units
		wwCollisionRecord* r = out + n++;
		r->a = ww_MakeUnitId(w, c->a);
		r->b = ww_MakeUnitId(w, c->b);
		r->state = (wwCollisionState)c->state;
		r->cooperation = (wwCooperation)c->coop;
		r->immediate = c->immediate != 0;
		r->ticksAhead = c->ticksAhead;
	}
	return n;
}

uint32_t wwWorld_GetUnitCount(const wwContext* context, wwWorldId id)
{
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return 0;
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
		n += w->units[i].alive && !w->units[i].player;
	return n;
}

wwWorldCounters wwWorld_GetCounters(const wwContext* context, wwWorldId id)
{
	wwWorldCounters c;
	memset(&c, 0, sizeof(c));
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return c;
	c = w->counters;
	c.tick = w->s.tick;
	c.unitCount = wwWorld_GetUnitCount(context, id);
	c.collisionCount = w->s.collisionCount;
	c.pathsQueued = w->s.requestCount;
	c.repaths = w->s.repaths;
	return c;
}

// ---- the tick ----

bool wwWorld_SetSeed(wwContext* context, wwWorldId id, uint32_t seed)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return false;
	w->s.random = ww_SeedRandom(seed);
	return true;
}

void wwWorld_Step(wwContext* context, wwWorldId id)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return;
	const wwLevel* level = ww_GetLevel(context, w->level);
	w->s.tick += 1;
	memset(&w->counters, 0, sizeof(w->counters));
	if (level == NULL)
		return; // the level was destroyed: nothing can move until wwWorld_SetLevel
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		if (ww_worldParts[i] != NULL && ww_worldParts[i]->beforeUnits != NULL)
			ww_worldParts[i]->beforeUnits(w, level);
	}
	ww_ServicePaths(w, level);
	ww_UpdateGroups(w, level);
	ww_BuildBroadPhase(w);
	ww_DetectCollisions(w, level);
	ww_ResolveCollisions(w, level);
	ww_MoveUnits(w, level); // marks no collision record: ResolveCollisions' compaction stands
	if (w->player.alive)
		ww_StepPlayer(w, level);
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		if (ww_worldParts[i] != NULL && ww_worldParts[i]->afterUnits != NULL)
			ww_worldParts[i]->afterUnits(w, level);
	}
}

// ---- hash and snapshot ----

// The snapshot's checksum: FNV-1a's step over little-endian 64-bit words (the bytes
// that do not fill a last word one by one). It catches damaged bytes before the
// field checks run; a word a step keeps it cheap for a crowd (10,000 units: a 12 MB
// snapshot, 8 times fewer steps than byte by byte).
static uint64_t ww_Checksum(uint64_t h, const void* data, size_t size)
{
	const uint8_t* p = data;
	size_t i = 0;
	for (; i + 8 <= size; i += 8)
	{
		uint64_t word = 0;
		for (int k = 0; k < 8; ++k)
			word |= (uint64_t)p[i + k] << (8 * k);
		h = (h ^ word) * WW_FNV_PRIME;
	}
	for (; i < size; ++i)
		h = (h ^ p[i]) * WW_FNV_PRIME;
	return h;
}

// The snapshot sections, in order.
typedef struct wwSection
{
	const void* data;
	size_t size;
} wwSection;

// `scalars` is the world's scalars with the ring position removed (requests are
// written in queue order, so the head is not state).
static uint32_t ww_Sections(const wwWorld* w, wwWorldScalars* scalars, wwSection* out)
{
	uint32_t n = 0;
	*scalars = w->s;
	scalars->requestHead = 0;
	out[n++] = (wwSection){ scalars, sizeof(*scalars) };
	out[n++] = (wwSection){ w->units, sizeof(wwUnit) * w->s.unitCount };
	out[n++] = (wwSection){ w->paths, sizeof(wwUnitPath) * w->s.unitCount };
	out[n++] = (wwSection){ w->nextFree, sizeof(uint32_t) * w->s.unitCount };
	out[n++] = (wwSection){ w->groups, sizeof(wwGroup) * w->s.groupCount };
	out[n++] = (wwSection){ w->slotOffsets, sizeof(wwVec2) * w->s.slotOffsetCount };
	out[n++] = (wwSection){ w->collisions, sizeof(wwCollision) * w->s.collisionCount };
	return n;
}

// Requests are a ring; the snapshot writes them in queue order.
static void ww_WriteRequests(const wwWorld* w, uint8_t* out)
{
	for (uint32_t i = 0; i < w->s.requestCount; ++i)
	{
		const wwPathRequest* r = w->requests + (w->s.requestHead + i) % w->requestCapacity;
		memcpy(out + sizeof(*r) * i, r, sizeof(*r));
	}
}

// ---- the state hash: field by field, not record bytes ----
// Every value is fed as a little-endian 64-bit word (integers by value, sign-extended;
// doubles by their bits), in the fixed order below, so reordering, widening or padding a
// record keeps the hash. docs/core.md lists the fields. Each record's live part only:
// a dead unit slot is its generation and free-list link, a path its used corners.

static uint64_t ww_HashUnit(uint64_t h, const wwUnit* u, const wwUnitPath* p)
{
	const double kinematics[] = {
		u->x,
		u->y,
		u->dirX,
		u->dirY,
		u->speed,
		u->hard,
		u->soft,
		u->maxSpeed,
		u->accel,
		u->decel,
		u->turnRate,
		u->turnRadius,
		u->arrive,
		u->speedScale,
		u->height,
		u->stepHeight,
		u->predMinX,
		u->predMinY,
		u->predMaxX,
		u->predMaxY,
		u->fx,
		u->fy,
		u->fdirX,
		u->fdirY,
		u->fspeed,
		u->outX,
		u->outY,
		u->homeX,
		u->homeY,
		u->avoidX,
		u->avoidY,
		u->slotX,
		u->slotY,
		u->slotSpeed,
		u->offX,
		u->offY,
		u->escapeX,
		u->escapeY,
	};
	for (size_t i = 0; i < sizeof(kinematics) / sizeof(kinematics[0]); ++i)
		h = ww_HF(h, kinematics[i]);
	for (int k = 0; k < WW_PREDICTION_COUNT; ++k)
		h = ww_HF(ww_HF(h, u->predX[k]), u->predY[k]);
	const int64_t scalars[] = {
		(int64_t)u->predTick,
		u->predHead,
		u->fcorner,
		u->priority,
		u->sector,
		u->group,
		u->groupIndex,
		u->userTag,
		u->orderSerial,
		u->blockedBy,
		u->blockedTicks,
		u->flags,
		u->stuckTicks,
		u->state,
		u->order,
		u->moveOut,
		u->avoiding,
		u->predDirty,
		u->pathPartial,
		u->finalPoint,
		u->escapeTicks,
		u->predAdjusts,
		u->veerTicks,
		u->crowd,
		u->avoidPick,
		u->patrolMode,
		u->patrolStep,
		u->wallTicks,
		u->wallMemory,
		u->wallSide,
	};
	for (size_t i = 0; i < sizeof(scalars) / sizeof(scalars[0]); ++i)
		h = ww_HI(h, scalars[i]);
	// Its path and order points.
	h = ww_HI(ww_HI(ww_HI(ww_HI(ww_H(h, p->sectorMask), p->cornerCount), p->cornerIndex), p->orderCount), p->orderIndex);
	for (uint32_t k = 0; k < p->cornerCount && k < WW_MAX_PATH_POINTS; ++k)
		h = ww_HF(ww_HF(h, p->corners[k].x), p->corners[k].y);
	for (uint32_t k = 0; k < p->orderCount && k < WW_MAX_ORDER_POINTS; ++k)
		h = ww_HF(ww_HF(h, p->orderX[k]), p->orderY[k]);
	return h;
}

static uint64_t ww_HashGroup(uint64_t h, const wwGroup* g)
{
	const double values[] = {
		g->anchorX,
		g->anchorY,
		g->facing,
		g->targetFacing,
		g->goalX,
		g->goalY,
		g->speed,
		g->spacing,
		g->turnRate,
		g->reformX,
		g->reformY,
		g->reformFacing,
		g->width,
	};
	for (size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i)
		h = ww_HF(h, values[i]);
	const int64_t scalars[] = {
		(int64_t)g->brokenTick,
		g->cornerCount,
		g->cornerIndex,
		g->narrowCorner,
		g->memberCount,
		g->firstSlot,
		g->slotCount,
		g->breakCount,
		g->shape,
		g->jamTicks,
		g->settled,
		g->mode,
		g->pathPending,
	};
	for (size_t i = 0; i < sizeof(scalars) / sizeof(scalars[0]); ++i)
		h = ww_HI(h, scalars[i]);
	for (uint32_t k = 0; k < g->cornerCount && k < WW_MAX_PATH_POINTS; ++k)
		h = ww_HF(ww_HF(h, g->cornerX[k]), g->cornerY[k]);
	return h;
}

static uint64_t ww_HashCollision(uint64_t h, const wwCollision* c)
{
	h = ww_HF(ww_HF(ww_HF(ww_HF(h, c->getToX), c->getToY), c->dirX), c->dirY);
	const int64_t scalars[] = {
		(int64_t)c->expireTick,
		c->a,
		c->b,
		c->orderA,
		c->orderB,
		c->ticksAhead,
		c->state,
		c->coop,
		c->immediate,
		c->actorIsB,
		c->hardInevitable,
		c->seen,
	};
	for (size_t i = 0; i < sizeof(scalars) / sizeof(scalars[0]); ++i)
		h = ww_HI(h, scalars[i]);
	return h;
}

uint64_t wwWorld_Hash(const wwContext* context, wwWorldId id)
{
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return 0;
	const wwWorldScalars* s = &w->s;
	uint64_t h = WW_FNV_OFFSET;
	h = ww_H(ww_H(ww_H(h, s->tick), s->repaths), s->random);
	h = ww_HI(
		ww_HI(ww_HI(ww_HI(ww_HI(ww_HI(h, s->unitCount), s->groupCount), s->collisionCount), s->requestCount), s->slotOffsetCount),
		s->freeUnit);
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		h = ww_HI(ww_HI(h, u->alive), u->generation);
		h = u->alive ? ww_HashUnit(h, u, w->paths + i) : ww_HI(h, w->nextFree[i]);
	}
	for (uint32_t i = 0; i < s->groupCount; ++i)
	{
		const wwGroup* g = w->groups + i;
		h = ww_HI(ww_HI(h, g->alive), g->generation);
		if (g->alive)
			h = ww_HashGroup(h, g);
	}
	for (uint32_t i = 0; i < s->slotOffsetCount; ++i)
		h = ww_HF(ww_HF(h, w->slotOffsets[i].x), w->slotOffsets[i].y);
	for (uint32_t i = 0; i < s->collisionCount; ++i)
		h = ww_HashCollision(h, w->collisions + i);
	// Requests are a ring: in queue order.
	for (uint32_t i = 0; i < s->requestCount; ++i)
	{
		const wwPathRequest* r = w->requests + (s->requestHead + i) % w->requestCapacity;
		h = ww_HI(ww_HI(h, r->unit), r->serial);
	}
	h = ww_HashPlayer(h, &w->player, ww_H);
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		if (ww_worldParts[i] != NULL)
			h = ww_worldParts[i]->hash(w, h);
	}
	return h;
}

_Static_assert(sizeof(wwUnit) == 512, "wwUnit: keep the record a whole number of cache lines");

#define WW_SNAPSHOT_VERSION 4u // 2: unit and path records reordered, path corners as (x, y) pairs; 3: the player; 4: parts
#define WW_SNAPSHOT_HEADER 40u // a multiple of 8: the records after it stay aligned

static size_t ww_Align8(size_t n)
{
	return (n + 7) & ~(size_t)7;
}

// The parts' sections after the core records (from an 8-byte boundary): each a u32 tag, a
// u32 size and the part's bytes padded to 8; parts with nothing to save write none.
static size_t ww_PartsSize(const wwWorld* w)
{
	size_t size = 0;
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		size_t part = ww_worldParts[i] != NULL ? ww_worldParts[i]->snapshotSize(w) : 0;
		if (part > 0)
			size += 8 + ww_Align8(part);
	}
	return size;
}

static size_t ww_WriteParts(const wwWorld* w, uint8_t* p, size_t at)
{
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		size_t part = ww_worldParts[i] != NULL ? ww_worldParts[i]->snapshotSize(w) : 0;
		if (part == 0)
			continue;
		memcpy(p + at, &ww_worldParts[i]->tag, 4);
		uint32_t size32 = (uint32_t)part;
		memcpy(p + at + 4, &size32, 4);
		ww_worldParts[i]->snapshotWrite(w, p + at + 8);
		memset(p + at + 8 + part, 0, ww_Align8(part) - part);
		at += 8 + ww_Align8(part);
	}
	return at;
}

size_t wwWorld_GetSnapshotSize(const wwContext* context, wwWorldId id)
{
	const wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return 0;
	wwSection sections[8];
	wwWorldScalars scalars;
	uint32_t n = ww_Sections(w, &scalars, sections);
	size_t size = WW_SNAPSHOT_HEADER; // + the trailing hash, added below
	for (uint32_t i = 0; i < n; ++i)
		size += sections[i].size;
	size += sizeof(wwPathRequest) * w->s.requestCount + sizeof(wwPlayer);
	return ww_Align8(size) + ww_PartsSize(w) + 8;
}

static void ww_Put32(uint8_t* p, uint32_t v)
{
	for (int i = 0; i < 4; ++i)
		p[i] = (uint8_t)(v >> (8 * i));
}

// Header: "WWSN", version, then the record sizes so a build with another layout is refused.
static void ww_SnapshotHeader(uint8_t* p)
{
	memcpy(p, "WWSN", 4);
	ww_Put32(p + 4, WW_SNAPSHOT_VERSION);
	ww_Put32(p + 8, (uint32_t)sizeof(wwWorldScalars));
	ww_Put32(p + 12, (uint32_t)sizeof(wwUnit));
	ww_Put32(p + 16, (uint32_t)sizeof(wwUnitPath));
	ww_Put32(p + 20, (uint32_t)sizeof(wwGroup));
	ww_Put32(p + 24, (uint32_t)sizeof(wwCollision));
	ww_Put32(p + 28, (uint32_t)sizeof(wwPathRequest));
	ww_Put32(p + 32, (uint32_t)sizeof(wwPlayer));
	ww_Put32(p + 36, 0);
}

size_t wwWorld_Snapshot(const wwContext* context, wwWorldId id, void* bytes, size_t capacity)
{
	const wwWorld* w = ww_GetWorld(context, id);
	size_t size = wwWorld_GetSnapshotSize(context, id);
	if (w == NULL || bytes == NULL || capacity < size)
		return 0;
	uint8_t* p = bytes;
	ww_SnapshotHeader(p);
	size_t at = WW_SNAPSHOT_HEADER;
	wwSection sections[8];
	wwWorldScalars scalars;
	uint32_t n = ww_Sections(w, &scalars, sections);
	for (uint32_t i = 0; i < n; ++i)
	{
		if (sections[i].size)
			memcpy(p + at, sections[i].data, sections[i].size);
		at += sections[i].size;
	}
	ww_WriteRequests(w, p + at);
	at += sizeof(wwPathRequest) * w->s.requestCount;
	memcpy(p + at, &w->player, sizeof(wwPlayer)); // after the requests: the one record of fixed size
	at += sizeof(wwPlayer);
	memset(p + at, 0, ww_Align8(at) - at);
	at = ww_WriteParts(w, p, ww_Align8(at));
	uint64_t h = ww_Checksum(WW_FNV_OFFSET, p, at);
	memcpy(p + at, &h, 8);
	return at + 8;
}

static bool ww_AllFinite(const void* record, size_t doubleBytes)
{
	const uint8_t* p = record;
	for (size_t i = 0; i < doubleBytes; i += 8)
	{
		double v;
		memcpy(&v, p + i, 8);
		if (!isfinite(v) || fabs(v) > 1e12)
			return false;
	}
	return true;
}

static bool ww_CheckUnits(
	const wwWorldScalars* s, const wwUnit* units, const wwUnitPath* paths, const uint32_t* nextFree, const wwGroup* groups)
{
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		wwUnit u;
		wwUnitPath p;
		memcpy(&u, units + i, sizeof(u));
		memcpy(&p, paths + i, sizeof(p));
		if (u.alive > 1 || u.player > 1 || u.generation == 0 || u.generation > 0x7fff)
			return false;
		if (!u.alive)
			continue;
		if (!ww_AllFinite(&u, offsetof(wwUnit, predTick)) || !ww_AllFinite(p.corners, sizeof(p) - offsetof(wwUnitPath, corners)))
			return false;
		if (!(u.hard > 0.0 && u.soft >= u.hard && u.maxSpeed > 0.0 && u.accel > 0.0 && u.decel > 0.0 && u.turnRate > 0.0 &&
				u.height > 0.0 && u.speed >= 0.0 && u.speedScale >= 0.0 && u.speedScale <= 1.0))
			return false;
		if (u.state > WW_UNIT_PATH_FAILED || u.order > WW_ORDER_FORMATION || u.patrolMode > 1 ||
			(u.patrolStep != 1 && u.patrolStep != -1) || u.moveOut > 3 || u.avoiding > 1 || u.escapeTicks > 600 ||
			u.wallTicks > 40 || u.wallSide < -1 || u.wallSide > 1 || u.predHead >= WW_PREDICTION_COUNT ||
			u.fcorner > WW_MAX_PATH_POINTS)
			return false;
		if (u.group != WW_NO_INDEX && (u.group >= s->groupCount || !groups[u.group].alive))
			return false;
		if (u.blockedBy != WW_NO_INDEX && u.blockedBy >= s->unitCount)
			return false;
		if (p.orderCount > WW_MAX_ORDER_POINTS || (p.orderCount > 0 && p.orderIndex >= p.orderCount) ||
			p.cornerCount > WW_MAX_PATH_POINTS || p.cornerIndex > p.cornerCount)
			return false;
	}
	// The free list: dead slots only, no cycles.
	uint32_t at = s->freeUnit, steps = 0;
	while (at != WW_NO_INDEX)
	{
		if (at >= s->unitCount || units[at].alive || ++steps > s->unitCount)
			return false;
		at = nextFree[at];
	}
	return true;
}

static bool ww_CheckRest(const wwWorldScalars* s, const wwUnit* units, const wwGroup* groups, const wwCollision* collisions,
	const wwPathRequest* requests)
{
	for (uint32_t i = 0; i < s->groupCount; ++i)
	{
		wwGroup g;
		memcpy(&g, groups + i, sizeof(g));
		if (g.alive > 1 || g.generation == 0 || g.generation > 0x7fff)
			return false;
		if (!g.alive)
			continue;
		if (!ww_AllFinite(&g, offsetof(wwGroup, brokenTick)) || g.mode > WW_GROUP_FAILED || g.cornerCount > WW_MAX_PATH_POINTS ||
			g.cornerIndex > g.cornerCount || g.shape > WW_FORMATION_CUSTOM || g.slotCount > WW_MAX_FORMATION_SLOTS ||
			(uint64_t)g.firstSlot + g.slotCount > s->slotOffsetCount ||
			(g.narrowCorner != WW_NO_INDEX && g.narrowCorner > g.cornerCount) || g.pathPending > 1 || g.settled > 1 ||
			!(g.spacing > 0.0))
			return false;
	}
	for (uint32_t i = 0; i < s->collisionCount; ++i)
	{
		wwCollision c;
		memcpy(&c, collisions + i, sizeof(c));
		if (!ww_AllFinite(&c, offsetof(wwCollision, expireTick)) || c.a >= c.b || c.b >= s->unitCount || !units[c.a].alive ||
			!units[c.b].alive || c.state > WW_COLLISION_RESOLVED || c.immediate > 1 || c.actorIsB > 1)
			return false;
		static const uint8_t coops[] = { 0, 10, 31, 32, 33, 34, 42, 43 };
		bool known = false;
		for (size_t k = 0; k < sizeof(coops); ++k)
			known = known || c.coop == coops[k];
		if (!known)
			return false;
	}
	for (uint32_t i = 0; i < s->requestCount; ++i)
	{
		wwPathRequest r;
		memcpy(&r, requests + i, sizeof(r));
		bool group = (r.unit & 0x80000000u) != 0;
		uint32_t index = r.unit & 0x7fffffffu;
		if (group ? index >= s->groupCount : index >= s->unitCount)
			return false;
	}
	return true;
}

wwRestoreError wwWorld_Restore(wwContext* context, wwWorldId id, const void* bytes, size_t size)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL)
		return WW_RESTORE_BAD_WORLD;
	const uint8_t* p = bytes;
	if (p == NULL || size < WW_SNAPSHOT_HEADER + sizeof(wwWorldScalars) + 8)
		return WW_RESTORE_TRUNCATED;
	if (memcmp(p, "WWSN", 4) != 0)
		return WW_RESTORE_BAD_MAGIC;
	uint8_t header[WW_SNAPSHOT_HEADER];
	ww_SnapshotHeader(header);
	if (memcmp(p, header, WW_SNAPSHOT_HEADER) != 0)
		return WW_RESTORE_BAD_VERSION;
	wwWorldScalars s;
	memcpy(&s, p + WW_SNAPSHOT_HEADER, sizeof(s));
	if (s.unitCount > WW_MAX_UNITS || s.groupCount > WW_MAX_GROUPS || s.collisionCount > 0x1000000u ||
		s.requestCount > 0x1000000u || s.slotOffsetCount > WW_MAX_GROUPS * WW_MAX_FORMATION_SLOTS ||
		(s.freeUnit != WW_NO_INDEX && s.freeUnit >= s.unitCount))
		return WW_RESTORE_BAD_VALUE;
	uint64_t need = WW_SNAPSHOT_HEADER + sizeof(s) + (uint64_t)s.unitCount * (sizeof(wwUnit) + sizeof(wwUnitPath) + 4) +
		(uint64_t)s.groupCount * sizeof(wwGroup) + (uint64_t)s.slotOffsetCount * sizeof(wwVec2) +
		(uint64_t)s.collisionCount * sizeof(wwCollision) + (uint64_t)s.requestCount * sizeof(wwPathRequest) + sizeof(wwPlayer);
	if (ww_Align8((size_t)need) + 8 > size || need > size)
		return WW_RESTORE_TRUNCATED;
	uint64_t stored;
	memcpy(&stored, p + size - 8, 8);
	if (stored != ww_Checksum(WW_FNV_OFFSET, p, size - 8))
		return WW_RESTORE_BAD_VALUE;
	// The parts' sections, between the core records and the hash.
	const uint8_t* partAt[WW_PART_COUNT] = { 0 };
	size_t partSize[WW_PART_COUNT] = { 0 };
	for (size_t at = ww_Align8((size_t)need); at < size - 8;)
	{
		if (size - 8 - at < 8)
			return WW_RESTORE_TRUNCATED;
		uint32_t tag, length;
		memcpy(&tag, p + at, 4);
		memcpy(&length, p + at + 4, 4);
		int part = -1;
		for (int i = 0; i < WW_PART_COUNT && part < 0; ++i)
		{
			if (ww_worldParts[i] != NULL && ww_worldParts[i]->tag == tag)
				part = i;
		}
		if (part < 0 || partAt[part] != NULL || length == 0)
			return WW_RESTORE_BAD_VALUE; // an unknown or repeated part
		if (ww_Align8(length) > size - 8 - at - 8)
			return WW_RESTORE_TRUNCATED;
		partAt[part] = p + at + 8;
		partSize[part] = length;
		at += 8 + ww_Align8(length);
	}
	const uint8_t* at = p + WW_SNAPSHOT_HEADER + sizeof(s);
	const wwUnit* units = (const wwUnit*)at; // read through memcpy below (alignment)
	const uint8_t* pathsAt = at + (size_t)s.unitCount * sizeof(wwUnit);
	const uint8_t* freeAt = pathsAt + (size_t)s.unitCount * sizeof(wwUnitPath);
	const uint8_t* groupsAt = freeAt + (size_t)s.unitCount * 4;
	const uint8_t* slotsAt = groupsAt + (size_t)s.groupCount * sizeof(wwGroup);
	const uint8_t* collAt = slotsAt + (size_t)s.slotOffsetCount * sizeof(wwVec2);
	const uint8_t* reqAt = collAt + (size_t)s.collisionCount * sizeof(wwCollision);
	wwPlayer player;
	memcpy(&player, reqAt + (size_t)s.requestCount * sizeof(wwPathRequest), sizeof(player));
	// Validate from aligned copies, then install them.
	wwUnit* nu = ww_Alloc(context, sizeof(wwUnit) * (s.unitCount + 1));
	wwUnitPath* np = ww_Alloc(context, sizeof(wwUnitPath) * (s.unitCount + 1));
	uint32_t* nf = ww_Alloc(context, 4 * (s.unitCount + 1));
	wwGroup* ng = ww_Alloc(context, sizeof(wwGroup) * (s.groupCount + 1));
	wwVec2* ns = ww_Alloc(context, sizeof(wwVec2) * (s.slotOffsetCount + 1));
	wwCollision* nc = ww_Alloc(context, sizeof(wwCollision) * (s.collisionCount + 1));
	uint32_t rcap = 64;
	while (rcap < s.requestCount + 1)
		rcap *= 2;
	wwPathRequest* nr = ww_Alloc(context, sizeof(wwPathRequest) * rcap);
	wwRestoreError result = WW_RESTORE_OK;
	if (!nu || !np || !nf || !ng || !ns || !nc || !nr)
		result = WW_RESTORE_OUT_OF_MEMORY;
	else
	{
		memcpy(nu, units, sizeof(wwUnit) * s.unitCount);
		memcpy(np, pathsAt, sizeof(wwUnitPath) * s.unitCount);
		memcpy(nf, freeAt, 4 * (size_t)s.unitCount);
		memcpy(ng, groupsAt, sizeof(wwGroup) * s.groupCount);
		memcpy(ns, slotsAt, sizeof(wwVec2) * s.slotOffsetCount);
		memcpy(nc, collAt, sizeof(wwCollision) * s.collisionCount);
		memcpy(nr, reqAt, sizeof(wwPathRequest) * s.requestCount);
		if (!ww_CheckUnits(&s, nu, np, nf, ng) || !ww_CheckRest(&s, nu, ng, nc, nr) ||
			!ww_AllFinite(ns, sizeof(wwVec2) * s.slotOffsetCount) || !ww_PlayerValid(&player, nu, s.unitCount))
			result = WW_RESTORE_BAD_VALUE;
	}
	void* parts[WW_PART_COUNT] = { 0 };
	for (int i = 0; i < WW_PART_COUNT && result == WW_RESTORE_OK; ++i)
	{
		if (ww_worldParts[i] != NULL)
			parts[i] = ww_worldParts[i]->snapshotLoad(w, &s, partAt[i], partSize[i], &result);
	}
	if (result != WW_RESTORE_OK)
	{
		for (int i = 0; i < WW_PART_COUNT; ++i)
		{
			if (ww_worldParts[i] != NULL)
				ww_worldParts[i]->free(context, parts[i]);
		}
		ww_Free(context, nu);
		ww_Free(context, np);
		ww_Free(context, nf);
		ww_Free(context, ng);
		ww_Free(context, ns);
		ww_Free(context, nc);
		ww_Free(context, nr);
		return result;
	}
	ww_Free(context, w->units);
	ww_Free(context, w->paths);
	ww_Free(context, w->nextFree);
	ww_Free(context, w->groups);
	ww_Free(context, w->slotOffsets);
	ww_Free(context, w->collisions);
	ww_Free(context, w->requests);
	w->units = nu;
	w->paths = np;
	w->nextFree = nf;
	w->unitCapacity = s.unitCount + 1;
	w->groups = ng;
	w->groupCapacity = s.groupCount + 1;
	w->slotOffsets = ns;
	w->slotOffsetCapacity = s.slotOffsetCount + 1;
	w->collisions = nc;
	w->collisionCapacity = s.collisionCount + 1;
	w->requests = nr;
	w->requestCapacity = rcap;
	s.requestHead = 0;
	w->s = s;
	w->player = player;
	for (int i = 0; i < WW_PART_COUNT; ++i)
	{
		if (ww_worldParts[i] != NULL)
		{
			ww_worldParts[i]->free(context, w->parts[i]);
			w->parts[i] = parts[i];
		}
	}
	ww_CompactCollisions(w); // rebuilds the pair index
	return WW_RESTORE_OK;
}
