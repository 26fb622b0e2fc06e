// The walk-mode player: a first-person body in the world, stepped on the world's tick.
//
// It moves with wwLevel_Walk's code (ww_Walk: walls at arm's length, sliding, steps, low
// ceilings, gravity, portals) and slides round the hard radii of the units near it, so it
// never walks into one. The units meet it in their broad phase (unit_move.c) as a holding
// unit of the player's radius: avoidance, waiting and hard-radius blocking treat it as
// they treat any unit that never yields.
//
// Order within a tick: the units move first, against the player where it stood; then the
// player moves, against the units where they now stand. Neither can end inside the other.
#include "world_core.h"

#include <string.h>

wwPlayerDef wwDefaultPlayerDef(void)
{
	wwPlayerDef def;
	memset(&def, 0, sizeof(def));
	def.feet = -1e9; // below any floor: stands on its sector's floor
	def.yaw = 0.0;
	def.maxSpeed = 320.0;
	def.walker = wwDefaultWalkerDef();
	return def;
}

static bool ww_Finite(double v)
{
	return isfinite(v) && fabs(v) <= 1e12;
}

// A player record from a snapshot, with the units it restores beside: its proxy must be
// the one unit flagged as the player's.
bool ww_PlayerValid(const wwPlayer* p, const wwUnit* units, uint32_t unitCount)
{
	uint32_t proxies = 0;
	for (uint32_t i = 0; i < unitCount; ++i)
		proxies += units[i].alive && units[i].player;
	if (p->alive == 0)
		return p->generation <= 0x7fff && proxies == 0; // no player: only its generation is state
	return ww_Finite(p->x) && ww_Finite(p->y) && ww_Finite(p->feet) && ww_Finite(p->verticalSpeed) && ww_Finite(p->yaw) &&
		ww_Finite(p->vx) && ww_Finite(p->vy) && ww_Finite(p->maxSpeed) && p->maxSpeed >= 0.0 && ww_Finite(p->radius) &&
		p->radius > 0.0 && ww_Finite(p->height) && p->height > 0.0 && ww_Finite(p->stepHeight) && p->stepHeight >= 0.0 &&
		ww_Finite(p->gravity) && p->gravity >= 0.0 && p->onGround <= 1 && p->blocked <= 1 && p->use <= 1 && p->alive == 1 &&
		p->generation <= 0x7fff && p->generation != 0 && p->sector >= -1 && proxies == 1 && p->unit < unitCount &&
		units[p->unit].alive && units[p->unit].player;
}

// The proxy stands where the player stands, still (a holding unit's predictions are its
// position), so the next tick's broad phase and cooperation see the player there.
static void ww_SyncProxy(wwWorld* w)
{
	const wwPlayer* p = &w->player;
	wwUnit* u = w->units + p->unit;
	u->x = p->x;
	u->y = p->y;
	u->sector = p->sector;
	u->speed = 0.0;
	ww_ResetPredictions(w, p->unit);
}

// A holding unit of the player's radius in an ordinary slot, flagged so the API skips it.
static bool ww_CreateProxy(wwContext* context, wwWorldId world, wwWorld* w, const wwPlayer* p)
{
	wwUnitDef def = wwDefaultUnitDef();
	def.position = wwMakeVec2(p->x, p->y);
	def.hardRadius = p->radius;
	def.softRadius = p->radius * 1.5; // the default unit's soft-to-hard ratio: units keep the same berth
	def.height = p->height;
	def.stepHeight = p->stepHeight;
	wwUnitId id = wwWorld_CreateUnit(context, world, &def);
	if (id.index1 == 0)
		return false;
	wwUnit* u = ww_GetUnit(context, id, NULL);
	u->state = WW_UNIT_HOLDING; // never moves, never yields: the others go round or wait
	u->player = 1;
	w->player.unit = id.index1 - 1u;
	return true;
}

static wwWorld* ww_PlayerWorld(const wwContext* context, wwPlayerId id)
{
	if (context == NULL || id.index1 != 1 || id.world1 == 0 || id.world1 > WW_MAX_WORLDS)
		return NULL;
	wwWorld* w = context->worlds[id.world1 - 1];
	if (w == NULL || !w->player.alive || w->player.generation != id.generation)
		return NULL;
	return w;
}

wwPlayerId wwWorld_CreatePlayer(wwContext* context, wwWorldId world, const wwPlayerDef* def)
{
	wwWorld* w = ww_GetWorld(context, world);
	if (w == NULL || def == NULL || !ww_Finite(def->position.x) || !ww_Finite(def->position.y) || !ww_Finite(def->feet) ||
		!ww_Finite(def->yaw) || !ww_Finite(def->maxSpeed) || def->maxSpeed < 0.0)
		return wwNullPlayerId;
	wwPlayer p;
	memset(&p, 0, sizeof(p));
	p.x = def->position.x;
	p.y = def->position.y;
	p.feet = def->feet;
	p.yaw = def->yaw;
	p.maxSpeed = def->maxSpeed;
	p.radius = def->walker.radius;
	p.height = def->walker.height;
	p.stepHeight = def->walker.stepHeight;
	p.gravity = def->walker.gravity;
	p.sector = -1;
	p.unit = WW_NO_INDEX;
	uint16_t generation = (uint16_t)(w->player.generation + 1);
	p.generation = generation > 0x7fff ? 1 : generation;
	p.alive = 1;
	if (!ww_Finite(p.radius) || p.radius <= 0.0 || !ww_Finite(p.height) || p.height <= 0.0 || !ww_Finite(p.stepHeight) ||
		p.stepHeight < 0.0 || !ww_Finite(p.gravity) || p.gravity < 0.0)
		return wwNullPlayerId;
	const wwLevel* level = ww_GetLevel(context, w->level);
	if (level != NULL)
	{
		p.sector = ww_LocateIndexed(level, p.x, p.y);
		if (p.sector >= 0 && p.feet <= ww_FloorOf(level, ww_WorldHeights(w), p.sector))
		{
			p.feet = ww_FloorOf(level, ww_WorldHeights(w), p.sector); // a moved floor: where the world has it
			p.onGround = 1;
		}
	}
	if (w->player.alive)
		ww_DestroyUnitSlot(w, w->player.unit); // replaced: the old proxy goes
	w->player = p;
	if (!ww_CreateProxy(context, world, w, &p))
	{
		memset(&w->player, 0, sizeof(w->player));
		w->player.generation = p.generation;
		w->player.sector = -1;
		w->player.unit = WW_NO_INDEX;
		return wwNullPlayerId;
	}
	ww_SyncProxy(w);
	wwPlayerId id = { 1, ww_WorldIndex1(w), p.generation };
	return id;
}

void wwWorld_DestroyPlayer(wwContext* context, wwPlayerId player)
{
	wwWorld* w = ww_PlayerWorld(context, player);
	if (w == NULL)
		return;
	uint16_t generation = w->player.generation;
	ww_DestroyUnitSlot(w, w->player.unit);
	memset(&w->player, 0, sizeof(w->player));
	w->player.generation = generation; // the next player gets a new id
	w->player.sector = -1;
	w->player.unit = WW_NO_INDEX;
}

bool wwPlayer_IsValid(const wwContext* context, wwPlayerId player)
{
	return ww_PlayerWorld(context, player) != NULL;
}

bool wwPlayer_SetInput(wwContext* context, wwPlayerId player, wwPlayerInput input)
{
	wwWorld* w = ww_PlayerWorld(context, player);
	if (w == NULL || !ww_Finite(input.velocity.x) || !ww_Finite(input.velocity.y) || !ww_Finite(input.yaw))
		return false;
	wwPlayer* p = &w->player;
	double speed = sqrt(input.velocity.x * input.velocity.x + input.velocity.y * input.velocity.y);
	double scale = speed > p->maxSpeed ? p->maxSpeed / speed : 1.0;
	p->vx = input.velocity.x * scale;
	p->vy = input.velocity.y * scale;
	p->yaw = input.yaw;
	return true;
}

bool wwPlayer_Use(wwContext* context, wwPlayerId player)
{
	wwWorld* w = ww_PlayerWorld(context, player);
	if (w == NULL)
		return false;
	w->player.use = 1;
	return true;
}

bool wwPlayer_GetState(const wwContext* context, wwPlayerId player, wwPlayerState* out)
{
	const wwWorld* w = ww_PlayerWorld(context, player);
	if (w == NULL || out == NULL)
		return false;
	const wwPlayer* p = &w->player;
	out->position = wwMakeVec2(p->x, p->y);
	out->feet = p->feet;
	out->verticalSpeed = p->verticalSpeed;
	out->yaw = p->yaw;
	out->sector = p->sector;
	out->onGround = p->onGround != 0;
	out->blocked = p->blocked != 0;
	out->id = player;
	return true;
}

// The hard radii of the units the player could touch this tick (slot order).
static uint32_t ww_GatherUnitDiscs(wwWorld* w, double move)
{
	const wwPlayer* p = &w->player;
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive || u->player)
			continue;
		double reach = p->radius + u->hard + move;
		double dx = u->x - p->x, dy = u->y - p->y;
		if (dx * dx + dy * dy >= reach * reach)
			continue;
		if (n == w->playerDiscCapacity &&
			!ww_GrowArray(w->context, (void**)&w->playerDiscs, &w->playerDiscCapacity, n + 1, sizeof(wwDisc)))
			break; // out of memory: the nearest of these may be missed this tick
		w->playerDiscs[n++] = (wwDisc){ u->x, u->y, u->hard };
	}
	return n;
}

void ww_StepPlayer(wwWorld* w, const wwLevel* level)
{
	wwPlayer* p = &w->player;
	wwVec2 move = wwMakeVec2(p->vx * w->dt, p->vy * w->dt);
	uint32_t n = ww_GatherUnitDiscs(w, sqrt(move.x * move.x + move.y * move.y));
	wwWalkerDef def = { p->radius, p->height, p->stepHeight, p->gravity };
	wwWalkerState state = { { p->x, p->y }, p->feet, p->verticalSpeed, p->sector, p->onGround != 0, 0 };
	bool blocked = false;
	ww_Walk(level, ww_WorldHeights(w), &def, &state, move, w->dt, w->playerDiscs, n, &blocked);
	p->x = state.position.x;
	p->y = state.position.y;
	p->feet = state.feet;
	p->verticalSpeed = state.verticalSpeed;
	p->sector = state.sector;
	p->onGround = state.onGround ? 1 : 0;
	p->blocked = blocked ? 1 : 0;
	ww_SyncProxy(w);
}

// The player's fields, in this order (docs/core.md). A world that never had a player
// hashes nothing here, so its hash is the one it had before players existed.
uint64_t ww_HashPlayer(uint64_t h, const wwPlayer* p, uint64_t (*word)(uint64_t, uint64_t))
{
	if (p->generation == 0)
		return h;
	h = word(word(h, p->alive), p->generation);
	if (!p->alive)
		return h;
	const double fields[] = { p->x, p->y, p->feet, p->verticalSpeed, p->yaw, p->vx, p->vy, p->maxSpeed, p->radius, p->height,
		p->stepHeight, p->gravity };
	for (size_t i = 0; i < sizeof(fields) / sizeof(fields[0]); ++i)
	{
		uint64_t bits;
		memcpy(&bits, fields + i, 8);
		h = word(h, bits);
	}
	h = word(word(h, (uint64_t)(int64_t)p->sector), p->unit);
	return word(word(h, p->onGround), p->blocked);
}
