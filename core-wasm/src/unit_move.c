// Unit movement: the integrator (shared by the move and the predictions), the state
// loop of Listing 1, sub-stepped moves that never let hard radii overlap, walls at
// arm's length, the grid broad phase, collision determination from predicted
// positions and the cooperation rules (cases 1-4) with remembered resolutions; for
// crowds: gap steering (sampled headings against the neighbours' velocities, keep
// right), and deadlock escapes drawn from the world's random source.
#include "world_core.h"

#include <math.h>

// A unit that saw WW_CROWD or more others within its gap-steering sight is in a crowd.
// There the rules that stop or slow one unit for another (3.1 wait, 4.2 pause, 4.3
// slow) are not applied: in a dense crowd nearly every unit is somebody's
// lower-priority unit, and stopping them all stalls the crowd (measured: the circle
// swap and crossing crowds jam). Gap steering, which shares the avoidance between
// movers, resolves those collisions instead; the records keep their case.
#define WW_CROWD 2
// A unit on the last leg to its goal that saw this many others at its last sampling is
// arriving in a dense crowd: it steers round the units standing on their goals instead of
// going straight at them and asking each to make way (case 3.1). Where many arrive at once
// (two crowds of 500 crossing an open field into each other's places), the straight way
// through the ones that arrived first asked one after another off its goal: about 30 stood
// off their goals at any moment, and the askers lost time behind them. Not in a thinner
// crowd (the 250-unit crowds arrived later with it: the detours cost more than the asking),
// nor on the way (MAP12's crossing: units passing busy doors have to ask the arrived ones
// standing in them), nor for group members (arrived members make way for the ones still
// walking to their slots by being asked: the storm's door groups got through less).
#define WW_DENSE_CROWD 5
// How often (ticks, staggered by slot) a unit that arrived off its goal looks whether the
// goal is free to walk back to.
#define WW_BACK_TO_GOAL_TICKS 30

// ---- the integrator ----

typedef struct wwKin
{
	double x, y, dx, dy, speed;
} wwKin;

// Where the unit steers this tick. `corner` is the path corner to use (the real
// cornerIndex for the move, the frontier's for predictions).
typedef struct wwSteer
{
	double tx, ty;
	double speed; // wanted speed, map units per second
	bool active; // false: no target, decelerate
	bool arrive; // decelerate to stop at the target
} wwSteer;

// One tick of motion toward a target: turn limited by the turn rate (or the turn
// radius at speed), slow for sharp turns, brake to arrive, accelerate/decelerate.
static void ww_Integrate(const wwUnit* u, wwKin* k, const wwSteer* st, double dt, wwTurnMemo* memo)
{
	double desired = 0.0;
	if (st->active)
	{
		double ex = st->tx - k->x, ey = st->ty - k->y;
		double dist = sqrt(ex * ex + ey * ey);
		if (dist > 1e-9)
		{
			ex /= dist;
			ey /= dist;
			double rate = u->turnRate;
			if (u->turnRadius > 0.0 && k->speed > 0.0 && k->speed / u->turnRadius < rate)
				rate = k->speed / u->turnRadius;
			double maxTurn = rate * dt;
			double c = k->dx * ex + k->dy * ey;
			double s = k->dx * ey - k->dy * ex;
			if (memo->cosAngle != maxTurn)
			{
				memo->cosAngle = maxTurn;
				memo->cos = wwCos(maxTurn);
			}
			double cm = memo->cos;
			if (c >= cm)
			{
				k->dx = ex;
				k->dy = ey;
			}
			else
			{
				if (memo->sinAngle != maxTurn)
				{
					memo->sinAngle = maxTurn;
					memo->sin = wwSin(maxTurn);
				}
				double sm = s >= 0.0 ? memo->sin : -memo->sin;
				double nx = k->dx * cm - k->dy * sm, ny = k->dx * sm + k->dy * cm;
				double len = sqrt(nx * nx + ny * ny);
				k->dx = nx / len;
				k->dy = ny / len;
			}
			double align = k->dx * ex + k->dy * ey;
			desired = st->speed * (align > 0.0 ? align : 0.0);
			if (st->arrive)
			{
				double brake = sqrt(2.0 * u->decel * dist);
				if (brake < desired)
					desired = brake;
				if (dist / dt < desired)
					desired = dist / dt;
			}
		}
	}
	double dv = desired - k->speed;
	if (dv > 0.0)
		k->speed += dv < u->accel * dt ? dv : u->accel * dt;
	else
		k->speed += dv > -u->decel * dt ? dv : -u->decel * dt;
	k->x += k->dx * k->speed * dt;
	k->y += k->dy * k->speed * dt;
}

// Path-following target for a corner index; advances *corner past reached corners
// (within arrive distance, or to be jumped over by this tick's move).
static void ww_PathSteer(
	const wwUnit* u, const wwUnitPath* p, double x, double y, double speed, double dt, uint32_t* corner, wwSteer* st)
{
	while (*corner < p->cornerCount)
	{
		double ex = p->corners[*corner].x - x, ey = p->corners[*corner].y - y;
		bool last = *corner + 1 == p->cornerCount;
		double reach = u->arrive;
		if (!(last && u->finalPoint) && speed * dt > reach)
			reach = speed * dt; // would jump over it this tick
		if (ex * ex + ey * ey > reach * reach)
		{
			// Carried past a corner (a crowd at a door pushes units through it beside the
			// corner): within 4 hard radii of it and already beyond it along the next leg, it is
			// passed, not walked back to against the crowd.
			if (last || ex * ex + ey * ey > 16.0 * u->hard * u->hard)
				break;
			double nx = p->corners[*corner + 1].x - p->corners[*corner].x, ny = p->corners[*corner + 1].y - p->corners[*corner].y;
			if (-ex * nx - ey * ny <= 0.0)
				break;
		}
		if (last && u->finalPoint && speed > 2.0 * u->decel * dt)
			break; // the goal: brake to a stop on it first
		*corner += 1;
	}
	if (*corner >= p->cornerCount)
	{
		st->active = false;
		return;
	}
	st->active = true;
	st->tx = p->corners[*corner].x;
	st->ty = p->corners[*corner].y;
	st->speed = u->maxSpeed * u->speedScale;
	st->arrive = u->finalPoint && *corner + 1 == p->cornerCount && !u->pathPartial;
}

// The target that does not depend on the path: move-out, avoidance, formation slot.
static bool ww_FixedSteer(const wwUnit* u, double x, double y, wwSteer* st)
{
	if (u->state == WW_UNIT_HOLDING)
	{
		st->active = false;
		return true;
	}
	if (u->moveOut)
	{
		st->active = true;
		st->tx = u->moveOut == 2 ? u->homeX : u->outX;
		st->ty = u->moveOut == 2 ? u->homeY : u->outY;
		st->speed = u->maxSpeed;
		st->arrive = true;
		return true;
	}
	if (u->escapeTicks > 0)
	{
		st->active = true;
		st->tx = u->escapeX;
		st->ty = u->escapeY;
		st->speed = u->maxSpeed * u->speedScale;
		st->arrive = false;
		return true;
	}
	if (u->avoiding)
	{
		st->active = true;
		st->tx = u->avoidX;
		st->ty = u->avoidY;
		st->speed = u->maxSpeed * u->speedScale;
		st->arrive = false;
		return true;
	}
	if (u->order == WW_ORDER_FORMATION && u->state == WW_UNIT_MOVING)
	{
		double ex = u->slotX - x, ey = u->slotY - y;
		double dist = sqrt(ex * ex + ey * ey);
		st->active = true;
		st->tx = u->slotX;
		st->ty = u->slotY;
		double want = u->slotSpeed + 2.0 * dist; // catch up with a moving slot
		st->speed = (want < u->maxSpeed ? want : u->maxSpeed) * u->speedScale;
		st->arrive = u->slotSpeed < 1e-9;
		return true;
	}
	return false;
}

// ---- predicted positions: a rolling list computed by the same integrator ----

static void ww_PredictTick(wwWorld* w, uint32_t slot, wwKin* k, uint32_t* corner)
{
	const wwUnit* u = w->units + slot;
	wwSteer st;
	if (!ww_FixedSteer(u, k->x, k->y, &st))
	{
		if (u->state == WW_UNIT_MOVING)
			ww_PathSteer(u, w->paths + slot, k->x, k->y, k->speed, w->dt, corner, &st);
		else
			st.active = false;
	}
	if (!st.active && k->speed == 0.0)
		return;
	ww_Integrate(u, k, &st, w->dt, &w->turnMemo);
}

static void ww_PredictionBounds(wwUnit* u)
{
	double x0 = u->x, y0 = u->y, x1 = u->x, y1 = u->y;
	for (int k = 0; k < WW_PREDICTION_COUNT; ++k)
	{
		x0 = ww_Min(x0, u->predX[k]);
		y0 = ww_Min(y0, u->predY[k]);
		x1 = ww_Max(x1, u->predX[k]);
		y1 = ww_Max(y1, u->predY[k]);
	}
	u->predMinX = x0;
	u->predMinY = y0;
	u->predMaxX = x1;
	u->predMaxY = y1;
}

static void ww_AdvanceFrontier(wwWorld* w, uint32_t slot, uint32_t ticks)
{
	wwUnit* u = w->units + slot;
	wwKin k = { u->fx, u->fy, u->fdirX, u->fdirY, u->fspeed };
	for (uint32_t t = 0; t < ticks; ++t)
		ww_PredictTick(w, slot, &k, &u->fcorner);
	u->fx = k.x;
	u->fy = k.y;
	u->fdirX = k.dx;
	u->fdirY = k.dy;
	u->fspeed = k.speed;
}

void ww_ResetPredictions(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	uint64_t now = w->s.tick;
	u->predTick = (now / WW_PREDICTION_INTERVAL + 1) * WW_PREDICTION_INTERVAL;
	u->predHead = 0;
	u->predAdjusts = 0;
	u->predDirty = 0;
	u->fx = u->x;
	u->fy = u->y;
	u->fdirX = u->dirX;
	u->fdirY = u->dirY;
	u->fspeed = u->speed;
	u->fcorner = w->paths[slot].cornerIndex;
	bool still = u->speed == 0.0 && !ww_UnitIsMoving(u);
	uint32_t ticks = (uint32_t)(u->predTick - now);
	for (int k = 0; k < WW_PREDICTION_COUNT; ++k)
	{
		if (!still)
			ww_AdvanceFrontier(w, slot, ticks);
		u->predX[k] = u->fx;
		u->predY[k] = u->fy;
		ticks = WW_PREDICTION_INTERVAL;
	}
	ww_PredictionBounds(u);
}

// Roll off samples now in the past; a small error shifts the list (cheap), a large
// one or too many corrections in a row recompute it.
static void ww_RollPredictions(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	if (u->predDirty)
	{
		ww_ResetPredictions(w, slot);
		return;
	}
	uint64_t now = w->s.tick;
	bool rolled = false;
	while (u->predTick <= now)
	{
		uint32_t h = u->predHead;
		if (u->predTick == now)
		{
			double ex = u->x - u->predX[h], ey = u->y - u->predY[h];
			double e2 = ex * ex + ey * ey;
			double tolerance = 0.5 * u->hard;
			if (e2 > tolerance * tolerance || (e2 > 1e-12 && ++u->predAdjusts > 8))
			{
				ww_ResetPredictions(w, slot);
				return;
			}
			if (e2 > 1e-12)
			{
				for (int k = 0; k < WW_PREDICTION_COUNT; ++k)
				{
					u->predX[k] += ex;
					u->predY[k] += ey;
				}
				u->fx += ex;
				u->fy += ey;
			}
			else
				u->predAdjusts = 0;
		}
		ww_AdvanceFrontier(w, slot, WW_PREDICTION_INTERVAL);
		u->predX[h] = u->fx;
		u->predY[h] = u->fy;
		u->predHead = (h + 1) % WW_PREDICTION_COUNT;
		u->predTick += WW_PREDICTION_INTERVAL;
		rolled = true;
	}
	if (rolled)
		ww_PredictionBounds(u);
}

// ---- broad phase: a uniform grid, rebuilt every tick by counting sort (slot order) ----

void ww_BuildBroadPhase(wwWorld* w)
{
	double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY, maxSoft = 0.0, maxMove = 0.0;
	uint32_t alive = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		alive++;
		minX = ww_Min(minX, u->x);
		minY = ww_Min(minY, u->y);
		maxX = ww_Max(maxX, u->x);
		maxY = ww_Max(maxY, u->y);
		maxSoft = ww_Max(maxSoft, u->soft);
		maxMove = ww_Max(maxMove, u->maxSpeed * w->dt);
	}
	if (alive == 0)
	{
		w->gridW = w->gridH = 0;
		return;
	}
	double cell = w->gridCellFixed > 0.0 ? w->gridCellFixed : 2.0 * maxSoft + 2.0 * maxMove;
	double extentX = maxX - minX, extentY = maxY - minY;
	// Keep the cell count near the unit count (memory and clearing time).
	while ((extentX / cell + 1.0) * (extentY / cell + 1.0) > 4.0 * alive + 64.0)
		cell *= 1.5;
	w->gridCell = cell;
	w->gridInv = 1.0 / cell;
	w->gridMaxMove = maxMove;
	w->gridOriginX = minX;
	w->gridOriginY = minY;
	w->gridW = (int32_t)(extentX * w->gridInv) + 1;
	w->gridH = (int32_t)(extentY * w->gridInv) + 1;
	uint32_t cells = (uint32_t)w->gridW * (uint32_t)w->gridH;
	if (cells + 1 > w->cellCapacity || w->s.unitCount > w->cellCapacity)
	{
		uint32_t c = cells + 1 > w->s.unitCount ? cells + 1 : w->s.unitCount;
		c = c * 2;
		ww_Free(w->context, w->cellStart);
		ww_Free(w->context, w->cellUnits);
		w->cellStart = ww_Alloc(w->context, sizeof(uint32_t) * c);
		w->cellUnits = ww_Alloc(w->context, sizeof(wwCellEntry) * c);
		w->cellCapacity = w->cellStart && w->cellUnits ? c : 0;
		if (w->cellCapacity == 0)
		{
			w->gridW = w->gridH = 0;
			return;
		}
	}
	memset(w->cellStart, 0, sizeof(uint32_t) * (cells + 1));
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		int32_t cx = (int32_t)((u->x - minX) * w->gridInv), cy = (int32_t)((u->y - minY) * w->gridInv);
		w->cellStart[(uint32_t)cy * (uint32_t)w->gridW + (uint32_t)cx + 1] += 1;
	}
	for (uint32_t c = 0; c < cells; ++c)
		w->cellStart[c + 1] += w->cellStart[c];
	// Fill using a running cursor per cell: reuse cellStart shifted by one.
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive)
			continue;
		int32_t cx = (int32_t)((u->x - minX) * w->gridInv), cy = (int32_t)((u->y - minY) * w->gridInv);
		uint32_t c = (uint32_t)cy * (uint32_t)w->gridW + (uint32_t)cx;
		wwCellEntry* e = w->cellUnits + w->cellStart[c]++;
		e->x = u->x;
		e->y = u->y;
		e->vx = u->dirX * u->speed;
		e->vy = u->dirY * u->speed;
		e->hard = u->hard;
		e->soft = u->soft;
		e->unit = i;
		e->shared = ww_UnitIsMoving(u) && u->state != WW_UNIT_HOLDING;
		e->yields =
			u->moveOut != 0 ? 2 : (u->state == WW_UNIT_HOLDING || e->shared ? 0 : (u->state == WW_UNIT_REACHED_GOAL ? 3 : 1));
		e->moving = ww_UnitIsMoving(u) || u->speed > 0.0;
		e->due = (i + w->s.tick) % WW_PREDICTION_INTERVAL == 0;
		e->predMinX = u->predMinX;
		e->predMinY = u->predMinY;
		e->predMaxX = u->predMaxX;
		e->predMaxY = u->predMaxY;
	}
	// cellStart[c] now holds the end of cell c = the start of cell c + 1: shift back.
	for (uint32_t c = cells; c > 0; --c)
		w->cellStart[c] = w->cellStart[c - 1];
	w->cellStart[0] = 0;
}

// The unit's body where it stands: the portals it cannot cross from there are walls.
static wwBody ww_UnitBody(const wwWorld* w, const wwLevel* level, const wwUnit* u)
{
	wwBody body = { ww_FloorOf(level, ww_WorldHeights(w), u->sector), u->height, u->stepHeight, ww_WorldHeights(w) };
	return body;
}

// True when the unit can walk straight from where it stands to (x, y): samples every half
// hard radius along the way keep half the hard radius from every wall for its body (a wall
// or a step it cannot climb across the way comes within a quarter radius of a sample).
// The unit's own spot may touch a wall (walls push it to arm's length, not beyond).
static bool ww_WayIsClear(const wwWorld* w, const wwLevel* level, const wwUnit* u, double x, double y)
{
	if (u->sector < 0)
		return true; // outside every sector (created there): nothing to judge by
	wwBody body = ww_UnitBody(w, level, u);
	double ex = x - u->x, ey = y - u->y, len = sqrt(ex * ex + ey * ey), gap = 0.5 * u->hard;
	uint32_t steps = (uint32_t)ceil(len / gap);
	if (steps > 256)
		steps = 256;
	for (uint32_t k = 1; k <= steps; ++k)
	{
		double t = (double)k / steps;
		wwWallHit hit;
		if (ww_NearestWallWithin(level, wwMakeVec2(u->x + ex * t, u->y + ey * t), gap, &body, &hit))
			return false;
	}
	return true;
}

// A spot is free for unit `self` (of `radius`) when it lies in a sector, at arm's length
// from every wall for its body, clear of every other unit's hard radius, and reachable in
// a straight line from where it stands (a spot beyond a thin wall or on a raised floor
// beside it was "free", and a unit sent there pressed against the wall for good).
bool ww_SpotIsFree(const wwWorld* w, const wwLevel* level, uint32_t self, double x, double y, double radius)
{
	if (ww_LocateIndexed(level, x, y) < 0)
		return false;
	const wwUnit* me = self < w->s.unitCount && w->units[self].sector >= 0 ? w->units + self : NULL;
	wwBody body = me != NULL ? ww_UnitBody(w, level, me) : (wwBody){ 0 };
	wwWallHit hit;
	if (ww_NearestWallWithin(level, wwMakeVec2(x, y), radius, me != NULL ? &body : NULL, &hit))
		return false;
	if (w->gridW == 0)
		return me == NULL || ww_WayIsClear(w, level, me, x, y);
	double reach = radius + w->gridCell;
	wwCellWalk walk = ww_WalkCells(w, x - reach, y - reach, x + reach, y + reach);
	for (const wwCellEntry* e; (e = ww_NextEntry(&walk)) != NULL;)
	{
		if (e->unit == self)
			continue;
		const wwUnit* v = w->units + e->unit;
		double dx = v->x - x, dy = v->y - y, m = v->hard + radius;
		if (dx * dx + dy * dy < m * m)
			return false;
	}
	return me == NULL || ww_WayIsClear(w, level, me, x, y); // last: the dearest test
}

// ---- collision records: a dense array in first-seen order plus a pair index ----

static uint32_t ww_PairHash(uint32_t a, uint32_t b)
{
	uint32_t h = a * 0x9e3779b1u ^ (b + 0x7f4a7c15u) * 0x85ebca77u;
	return h ^ (h >> 15);
}

static void ww_RebuildIndex(wwWorld* w)
{
	uint32_t need = 64;
	while (need < 2 * w->s.collisionCount + 2)
		need *= 2;
	if (need != w->collisionIndexCapacity)
	{
		ww_Free(w->context, w->collisionIndex);
		w->collisionIndex = ww_Alloc(w->context, sizeof(uint32_t) * need);
		w->collisionIndexCapacity = w->collisionIndex ? need : 0;
	}
	if (w->collisionIndex == NULL)
		return;
	memset(w->collisionIndex, 0, sizeof(uint32_t) * need);
	uint32_t mask = need - 1;
	for (uint32_t i = 0; i < w->s.collisionCount; ++i)
	{
		uint32_t at = ww_PairHash(w->collisions[i].a, w->collisions[i].b) & mask;
		while (w->collisionIndex[at] != 0)
			at = (at + 1) & mask;
		w->collisionIndex[at] = i + 1;
	}
}

wwCollision* ww_FindCollision(wwWorld* w, uint32_t a, uint32_t b)
{
	if (w->collisionIndexCapacity == 0)
		return NULL;
	uint32_t mask = w->collisionIndexCapacity - 1;
	uint32_t at = ww_PairHash(a, b) & mask;
	while (w->collisionIndex[at] != 0)
	{
		wwCollision* c = w->collisions + (w->collisionIndex[at] - 1);
		if (c->a == a && c->b == b)
			return c;
		at = (at + 1) & mask;
	}
	return NULL;
}

// Removes records marked 0xff (stable) and rebuilds the pair index.
void ww_CompactCollisions(wwWorld* w)
{
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.collisionCount; ++i)
	{
		if (w->collisions[i].state != 0xff)
			w->collisions[n++] = w->collisions[i];
	}
	w->s.collisionCount = n;
	ww_RebuildIndex(w);
}

static wwCollision* ww_AddCollision(wwWorld* w, uint32_t a, uint32_t b)
{
	if (w->s.collisionCount + 1 > w->collisionCapacity)
	{
		uint32_t c = w->collisionCapacity ? w->collisionCapacity * 2 : 256;
		wwCollision* p = ww_Alloc(w->context, sizeof(wwCollision) * c);
		if (p == NULL)
			return NULL;
		if (w->collisions)
		{
			memcpy(p, w->collisions, sizeof(wwCollision) * w->s.collisionCount);
			ww_Free(w->context, w->collisions);
		}
		w->collisions = p;
		w->collisionCapacity = c;
	}
	if (2 * (w->s.collisionCount + 1) + 2 > w->collisionIndexCapacity)
	{
		ww_RebuildIndex(w); // sized for the current count; grow ahead
		uint32_t need = w->collisionIndexCapacity * 2;
		ww_Free(w->context, w->collisionIndex);
		w->collisionIndex = NULL;
		w->collisionIndexCapacity = 0;
		w->collisionIndex = ww_Alloc(w->context, sizeof(uint32_t) * need);
		if (w->collisionIndex == NULL)
			return NULL;
		w->collisionIndexCapacity = need;
		memset(w->collisionIndex, 0, sizeof(uint32_t) * need);
		uint32_t mask = need - 1;
		for (uint32_t i = 0; i < w->s.collisionCount; ++i)
		{
			uint32_t at = ww_PairHash(w->collisions[i].a, w->collisions[i].b) & mask;
			while (w->collisionIndex[at] != 0)
				at = (at + 1) & mask;
			w->collisionIndex[at] = i + 1;
		}
	}
	uint32_t i = w->s.collisionCount++;
	wwCollision* c = w->collisions + i;
	memset(c, 0, sizeof(*c));
	c->a = a;
	c->b = b;
	c->orderA = w->units[a].orderSerial;
	c->orderB = w->units[b].orderSerial;
	uint32_t mask = w->collisionIndexCapacity - 1;
	uint32_t at = ww_PairHash(a, b) & mask;
	while (w->collisionIndex[at] != 0)
		at = (at + 1) & mask;
	w->collisionIndex[at] = i + 1;
	return c;
}

// Record (or refresh) a collision between slots a < b. A resolved record that is still
// remembered and whose orders have not changed is left alone: the plan stands.
static void ww_NoteCollision(wwWorld* w, uint32_t a, uint32_t b, bool immediate, int32_t ticksAhead, bool hard)
{
	wwCollision* c = ww_FindCollision(w, a, b);
	if (c != NULL)
	{
		bool sameOrders = c->orderA == w->units[a].orderSerial && c->orderB == w->units[b].orderSerial;
		if (c->state == WW_COLLISION_RESOLVED && sameOrders)
			return;
		if (!sameOrders && c->state != WW_COLLISION_RESOLVING)
		{
			c->state = WW_COLLISION_UNRESOLVED;
			c->coop = WW_COOP_NONE;
			c->orderA = w->units[a].orderSerial;
			c->orderB = w->units[b].orderSerial;
		}
	}
	else
	{
		c = ww_AddCollision(w, a, b);
		if (c == NULL)
			return;
	}
	c->seen = 1;
	// Immediate collisions outrank future ones.
	if (immediate || !c->immediate)
	{
		c->immediate = immediate;
		c->ticksAhead = ticksAhead;
	}
	c->hardInevitable = (uint8_t)(c->hardInevitable | hard);
}

static bool ww_SameFormation(const wwWorld* w, const wwUnit* a, const wwUnit* b)
{
	return a->group != WW_NO_INDEX && a->group == b->group && a->order == WW_ORDER_FORMATION && b->order == WW_ORDER_FORMATION &&
		w->groups[a->group].mode == WW_GROUP_FORMED;
}

// Future collision of two prediction lists: the first sample closer than the soft
// radii while approaching. The lists share sample times (aligned to the interval).
// (The caller has checked that the lists' bounds come within the soft radii.)
static void ww_ComparePredictions(wwWorld* w, uint32_t a, uint32_t b)
{
	const wwUnit* u = w->units + a;
	const wwUnit* v = w->units + b;
	double soft = u->soft + v->soft, hard = u->hard + v->hard;
	if (u->predTick != v->predTick)
		return;
	double nx = u->x - v->x, ny = u->y - v->y;
	double now2 = nx * nx + ny * ny;
	int32_t first = -1;
	bool hardHit = false;
	for (int k = 0; k < WW_PREDICTION_COUNT; ++k)
	{
		uint32_t ra = (u->predHead + k) % WW_PREDICTION_COUNT, rb = (v->predHead + k) % WW_PREDICTION_COUNT;
		double dx = u->predX[ra] - v->predX[rb], dy = u->predY[ra] - v->predY[rb];
		double d2 = dx * dx + dy * dy;
		if (d2 < soft * soft && d2 < now2 - 1e-9)
		{
			if (first < 0)
				first = k;
			if (d2 < hard * hard)
			{
				hardHit = true;
				break;
			}
		}
	}
	if (first < 0)
		return;
	int32_t ahead = (int32_t)(u->predTick - w->s.tick) + first * WW_PREDICTION_INTERVAL;
	ww_NoteCollision(w, a, b, false, ahead, hardHit);
}

// One entry the walk listed for unit a (due this tick), checked as a pair.
static void ww_CheckPair(wwWorld* w, uint32_t a, const wwUnit* u, bool moving, const wwCellEntry* e)
{
	uint32_t b = e->unit;
	if (!moving && !e->moving)
	{
		// Case 1 needs a hard overlap now (spawned or pushed together).
		double dx = u->x - e->x, dy = u->y - e->y, m = u->hard + e->hard - 1e-9;
		if (b > a && dx * dx + dy * dy < m * m)
			ww_NoteCollision(w, a, b, true, 0, true);
		return;
	}
	if (ww_SameFormation(w, u, w->units + b))
		return;
	if (a < b)
		ww_ComparePredictions(w, a, b);
	else
		ww_ComparePredictions(w, b, a);
}

#define WW_PAIR_BATCH 64 // entries listed by the walk before they are checked

void ww_DetectCollisions(wwWorld* w, const wwLevel* level)
{
	(void)level;
	for (uint32_t i = 0; i < w->s.collisionCount; ++i)
		w->collisions[i].seen = 0;
	if (w->gridW == 0)
		return;
	double maxSoft = 0.0, maxTravel = 0.0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive)
		{
			maxSoft = ww_Max(maxSoft, u->soft);
			maxTravel = ww_Max(maxTravel, ww_Max(fabs(u->predMaxX - u->predMinX), fabs(u->predMaxY - u->predMinY)));
		}
	}
	for (uint32_t a = 0; a < w->s.unitCount; ++a)
	{
		wwUnit* u = w->units + a;
		if (!u->alive)
			continue;
		if (u->blockedBy != WW_NO_INDEX && w->units[u->blockedBy].alive)
		{
			uint32_t b = u->blockedBy;
			if (!ww_SameFormation(w, u, w->units + b))
				ww_NoteCollision(w, a < b ? a : b, a < b ? b : a, true, 0, true);
		}
		// Future collisions: each unit checks its pairs every WW_PREDICTION_INTERVAL ticks, staggered.
		if ((a + w->s.tick) % WW_PREDICTION_INTERVAL != 0)
			continue;
		bool moving = ww_UnitIsMoving(u) || u->speed > 0.0;
		double reach = u->soft + maxSoft + maxTravel;
		wwCellWalk walk = ww_WalkCells(w, u->predMinX - reach, u->predMinY - reach, u->predMaxX + reach, u->predMaxY + reach);
		// The walk lists the entries that may make a pair, without branches (which pass is
		// what the predictor could not learn); ww_CheckPair takes them in walk order (the
		// records are added in first-seen order).
		const wwCellEntry* listed[WW_PAIR_BATCH];
		uint32_t count = 0;
		while (ww_NextRow(&walk))
		{
			for (const wwCellEntry* e = walk.first; e < walk.last; ++e)
			{
				uint32_t b = e->unit;
				// Two units at rest: the case-1 test (ww_CheckPair). Else each pair once: the lower
				// slot checks, unless only the higher slot is due this tick; and the lists' bounds
				// must come within the soft radii (the entry's copy: no read of the other record).
				double soft = u->soft + e->soft;
				bool apart = (u->predMinX - soft > e->predMaxX) | (e->predMinX - soft > u->predMaxX) |
					(u->predMinY - soft > e->predMaxY) | (e->predMinY - soft > u->predMaxY);
				bool theirs = (b < a) & (e->due != 0);
				bool still = !moving & !e->moving;
				listed[count] = e;
				count += (uint32_t)((b != a) & (still | !(apart | theirs)));
				if (count == WW_PAIR_BATCH)
				{
					for (uint32_t q = 0; q < count; ++q)
						ww_CheckPair(w, a, u, moving, listed[q]);
					count = 0;
				}
			}
		}
		for (uint32_t q = 0; q < count; ++q)
			ww_CheckPair(w, a, u, moving, listed[q]);
	}
}

// ---- cooperation (Pottinger's cases, from the acting unit's frame) ----

typedef struct wwMoverFrame
{
	double dx, dy; // mover's direction
	double along, side; // other unit relative to the mover: ahead, left (+) / right (-)
} wwMoverFrame;

static wwMoverFrame ww_Frame(const wwUnit* m, const wwUnit* o)
{
	wwMoverFrame f;
	f.dx = m->dirX;
	f.dy = m->dirY;
	double rx = o->x - m->x, ry = o->y - m->y;
	f.along = rx * f.dx + ry * f.dy;
	f.side = f.dx * ry - f.dy * rx;
	return f;
}

static void ww_SetGetTo(wwCollision* c, const wwUnit* m, const wwUnit* o, const wwMoverFrame* f)
{
	double past = f->along + m->hard + o->hard + m->soft;
	c->getToX = m->x + f->dx * past;
	c->getToY = m->y + f->dy * past;
	c->dirX = f->dx;
	c->dirY = f->dy;
}

static bool ww_PassedGetTo(const wwCollision* c, const wwUnit* m)
{
	return (m->x - c->getToX) * c->dirX + (m->y - c->getToY) * c->dirY >= 0.0 || !ww_UnitIsMoving(m);
}

// Case 3.1: a point beside the mover's line where `o` is out of the way.
static bool ww_GetOutOfWay(
	const wwWorld* w, const wwLevel* level, uint32_t oSlot, const wwUnit* m, const wwMoverFrame* f, double* tx, double* ty)
{
	const wwUnit* o = w->units + oSlot;
	double need = m->hard + o->hard + (m->soft - m->hard) + 0.25 * o->hard;
	double lx = -f->dy, ly = f->dx;
	double sideSign = f->side >= 0.0 ? 1.0 : -1.0;
	double options[2][2] = { { sideSign, need - fabs(f->side) }, { -sideSign, need + fabs(f->side) } };
	for (int k = 0; k < 2; ++k)
	{
		double shift = options[k][1] > 0.0 ? options[k][1] : 0.0;
		double x = o->x + lx * options[k][0] * shift, y = o->y + ly * options[k][0] * shift;
		if (ww_SpotIsFree(w, level, oSlot, x, y, o->hard))
		{
			*tx = x;
			*ty = y;
			return true;
		}
	}
	return false;
}

// Case 3.2: a detour point beside `o` on the mover's side.
static bool ww_AvoidPoint(
	const wwWorld* w, const wwLevel* level, uint32_t mSlot, const wwUnit* o, const wwMoverFrame* f, double* tx, double* ty)
{
	const wwUnit* m = w->units + mSlot;
	double need = m->hard + o->hard + 0.5 * (m->soft - m->hard) + 0.1 * m->hard;
	double lx = -f->dy, ly = f->dx;
	double pass = f->side >= 0.0 ? -1.0 : 1.0; // pass on the side away from it
	for (int k = 0; k < 2; ++k, pass = -pass)
	{
		double x = o->x + lx * pass * need, y = o->y + ly * pass * need;
		if (ww_SpotIsFree(w, level, mSlot, x, y, m->hard))
		{
			*tx = x;
			*ty = y;
			return true;
		}
	}
	return false;
}

static void ww_Resolved(const wwWorld* w, wwCollision* c)
{
	c->state = WW_COLLISION_RESOLVED;
	c->expireTick = w->s.tick + (uint64_t)(w->rememberTime / w->dt + 0.5);
}

static void ww_StartResolving(const wwWorld* w, wwCollision* c, wwCooperation coop)
{
	c->state = WW_COLLISION_RESOLVING;
	c->coop = (uint8_t)coop;
	c->expireTick = w->s.tick + (uint64_t)(6.0 / w->dt); // give up after 6 s
}

static void ww_MoveOut(wwUnit* o, double x, double y)
{
	if (o->moveOut == 0)
	{
		o->homeX = o->x;
		o->homeY = o->y;
	}
	o->moveOut = 1;
	o->outX = x;
	o->outY = y;
	o->predDirty = 1;
}

// A member of an arrived formation standing on its slot makes way for a member still
// walking to its own, whatever their priorities: it has nowhere else to be and comes back
// after (case 3.1), while the other's slot may lie beyond it, between it and a wall or among
// the others (the formation sweep's last members, boxed in by the ones that arrived first).
// So does a member of a broken formation on its re-form spot for one walking to its own
// (both on their own move orders). (That once made members report ReachedGoal away from
// their spots: a unit held off its way back home stayed there as arrived; it now walks back,
// see ww_StateLoop.)
static bool ww_MakesWayForMember(const wwWorld* w, const wwUnit* m, const wwUnit* s)
{
	if (s->group == WW_NO_INDEX || s->group != m->group || s->state != WW_UNIT_REACHED_GOAL || m->state != WW_UNIT_MOVING)
		return false;
	uint8_t mode = w->groups[s->group].mode;
	return (mode == WW_GROUP_ARRIVED && s->order == WW_ORDER_FORMATION && m->order == WW_ORDER_FORMATION) ||
		(mode == WW_GROUP_BROKEN && s->order == WW_ORDER_MOVE && m->order == WW_ORDER_MOVE);
}

// Case 3 from the mover's frame: ask, avoid, push, else repath.
static void ww_CaseMovingVsStopped(wwWorld* w, const wwLevel* level, wwCollision* c, uint32_t ms, uint32_t ss)
{
	wwUnit* m = w->units + ms;
	wwUnit* s = w->units + ss;
	wwMoverFrame f = ww_Frame(m, s);
	c->actorIsB = (uint8_t)(ms == c->b);
	ww_SetGetTo(c, m, s, &f);
	bool higher = ww_UnitIsHigher(w, ms, ss) || ww_MakesWayForMember(w, m, s);
	bool canYield = s->state != WW_UNIT_HOLDING && s->moveOut == 0;
	double tx, ty;
	if (higher && canYield && ww_GetOutOfWay(w, level, ss, m, &f, &tx, &ty))
	{
		ww_MoveOut(s, tx, ty);
		ww_StartResolving(w, c, WW_COOP_ASK_MOVE);
		return;
	}
	if (!m->avoiding && ww_AvoidPoint(w, level, ms, s, &f, &tx, &ty))
	{
		m->avoiding = 1;
		m->avoidX = tx;
		m->avoidY = ty;
		m->predDirty = 1;
		c->coop = WW_COOP_AVOID;
		ww_Resolved(w, c);
		return;
	}
	if (higher && s->state != WW_UNIT_HOLDING)
	{
		double push = m->hard + s->hard + m->soft;
		double px = s->x + f.dx * push, py = s->y + f.dy * push;
		if (ww_SpotIsFree(w, level, ss, px, py, s->hard))
		{
			ww_MoveOut(s, px, py);
			ww_StartResolving(w, c, WW_COOP_PUSH);
			return;
		}
	}
	c->coop = WW_COOP_REPATH;
	ww_Resolved(w, c);
	m->speed = 0.0; // stop, then repath
	if (m->order == WW_ORDER_MOVE || m->order == WW_ORDER_PATROL)
	{
		ww_SetUnitPathToPoint(w, ms);
		w->s.repaths += 1;
	}
}

static void ww_HandleUnresolved(wwWorld* w, const wwLevel* level, wwCollision* c)
{
	uint32_t a = c->a, b = c->b;
	wwUnit* ua = w->units + a;
	wwUnit* ub = w->units + b;
	bool ma = ww_UnitIsMoving(ua), mb = ww_UnitIsMoving(ub);
	uint32_t hi = ww_UnitIsHigher(w, a, b) ? a : b, lo = hi == a ? b : a;
	wwUnit* uh = w->units + hi;
	wwUnit* ul = w->units + lo;
	if (!ma && !mb)
	{
		// Case 1: the higher-priority unit decides; the lower one makes the shortest move out.
		double dx = ua->x - ub->x, dy = ua->y - ub->y;
		double d = sqrt(dx * dx + dy * dy), overlap = ua->hard + ub->hard - d;
		if (overlap <= 0.0)
		{
			c->state = 0xff;
			return;
		}
		uint32_t mover = ul->state != WW_UNIT_HOLDING ? lo : (uh->state != WW_UNIT_HOLDING ? hi : WW_NO_INDEX);
		if (mover == WW_NO_INDEX)
		{
			c->coop = WW_COOP_BOTH_STOPPED;
			ww_Resolved(w, c);
			return;
		}
		wwUnit* mu = w->units + mover;
		const wwUnit* other = mover == a ? ub : ua;
		double ax = mu->x - other->x, ay = mu->y - other->y;
		if (d < 1e-9)
		{
			ax = 1.0; // coincident: a fixed direction keeps it deterministic
			ay = 0.0;
			d = 1.0;
		}
		else
			d = sqrt(ax * ax + ay * ay);
		double shift = overlap + 0.05 * mu->hard;
		mu->moveOut = 3;
		mu->homeX = mu->x;
		mu->homeY = mu->y;
		mu->outX = mu->x + ax / d * shift;
		mu->outY = mu->y + ay / d * shift;
		mu->predDirty = 1;
		c->actorIsB = (uint8_t)(hi == b);
		ww_StartResolving(w, c, WW_COOP_BOTH_STOPPED);
		return;
	}
	if (ma != mb)
	{
		// Case 2 (we are stopped, the other moves: nothing) seen from the mover is case 3.
		ww_CaseMovingVsStopped(w, level, c, ma ? a : b, ma ? b : a);
		return;
	}
	// Case 4: both moving; the lower-priority unit does nothing of its own volition.
	wwMoverFrame f = ww_Frame(uh, ul);
	c->actorIsB = (uint8_t)(hi == b);
	ww_SetGetTo(c, uh, ul, &f);
	double stopTicks = ul->speed / ul->decel / w->dt + 1.0;
	double tx, ty;
	bool inLine = fabs(f.side) < uh->hard + ul->hard && f.along > 0.0;
	if (inLine && !uh->avoiding && uh->crowd < WW_CROWD && ww_AvoidPoint(w, level, hi, ul, &f, &tx, &ty))
	{
		// Head-on: the higher-priority unit also steers around (case 3.2 applied to a mover).
		uh->avoiding = 1;
		uh->avoidX = tx;
		uh->avoidY = ty;
		uh->predDirty = 1;
	}
	double facing = uh->dirX * ul->dirX + uh->dirY * ul->dirY;
	if (f.along > 0.0 && facing < 0.3)
	{
		// Coming at each other: both keep to the right, which untangles crossings and swaps.
		uh->veerTicks = 24;
		ul->veerTicks = 24;
	}
	bool actorFree = (uh->flags & (WW_UNIT_FLAG_PAUSED | WW_UNIT_FLAG_WAITING)) == 0;
	if (c->hardInevitable && actorFree && (double)c->ticksAhead <= stopTicks + WW_PREDICTION_INTERVAL &&
		ul->state != WW_UNIT_HOLDING)
	{
		// 4.2: pause it, then treat it as stopped (case 3): ask it out of our line if it is in it.
		ww_StartResolving(w, c, WW_COOP_PAUSE);
		c->expireTick = w->s.tick + (uint64_t)(1.0 / w->dt); // a pause is short: never a gridlock
		if (fabs(f.side) < uh->hard + ul->hard && f.along > 0.0 && ul->moveOut == 0 &&
			ww_GetOutOfWay(w, level, lo, uh, &f, &tx, &ty))
			ww_MoveOut(ul, tx, ty);
		return;
	}
	ww_StartResolving(w, c, WW_COOP_SLOW); // 4.3
	c->expireTick = w->s.tick + (uint64_t)(1.5 / w->dt);
}

static void ww_ApplyPause(wwUnit* u, double scale, uint32_t flag)
{
	if (u->crowd >= WW_CROWD)
		return;
	if (scale < u->speedScale)
		u->speedScale = scale;
	u->flags |= flag;
	u->predDirty = 1;
}

static void ww_HandleResolving(wwWorld* w, const wwLevel* level, wwCollision* c)
{
	uint32_t actor = c->actorIsB ? c->b : c->a, other = c->actorIsB ? c->a : c->b;
	wwUnit* m = w->units + actor;
	wwUnit* o = w->units + other;
	switch (c->coop)
	{
		case WW_COOP_BOTH_STOPPED:
		{
			wwUnit* mover = o->moveOut ? o : m;
			if (mover->moveOut == 0)
				ww_Resolved(w, c);
			break;
		}
		case WW_COOP_ASK_MOVE:
		case WW_COOP_PUSH:
		{
			if (ww_PassedGetTo(c, m))
			{
				if (o->moveOut == 1)
				{
					o->moveOut = c->coop == WW_COOP_ASK_MOVE ? 2 : 0; // 3.1: return to where it was
					o->predDirty = 1;
				}
				ww_Resolved(w, c);
				break;
			}
			wwMoverFrame f = ww_Frame(m, o);
			bool inTheWay = f.along > -(m->hard + o->hard) && fabs(f.side) < m->hard + o->hard;
			if (c->coop == WW_COOP_PUSH)
			{
				double tx, ty;
				o->moveOut = 0;
				if (ww_GetOutOfWay(w, level, other, m, &f, &tx, &ty))
				{
					ww_MoveOut(o, tx, ty); // 3.3 -> 3.1: it can get out of the way now
					c->coop = WW_COOP_ASK_MOVE;
				}
				else
				{
					double push = m->hard + o->hard + m->soft;
					ww_MoveOut(o, o->x + f.dx * push, o->y + f.dy * push);
				}
			}
			else if (inTheWay)
				ww_ApplyPause(m, 0.0, WW_UNIT_FLAG_WAITING); // 3.1: wait until it is out of the way
			break;
		}
		case WW_COOP_PAUSE:
		case WW_COOP_SLOW:
			if (ww_PassedGetTo(c, m) || (m->flags & (WW_UNIT_FLAG_PAUSED | WW_UNIT_FLAG_WAITING)) != 0 ||
				(m->x - o->x) * m->dirX + (m->y - o->y) * m->dirY > 0.0)
			{
				if (o->moveOut == 1 && c->coop == WW_COOP_PAUSE)
				{
					o->moveOut = 0;
					o->predDirty = 1;
				}
				ww_Resolved(w, c);
			}
			else if (c->coop == WW_COOP_PAUSE)
				ww_ApplyPause(o, 0.0, WW_UNIT_FLAG_PAUSED);
			else
				ww_ApplyPause(o, 0.35, WW_UNIT_FLAG_SLOWED);
			break;
		default:
			ww_Resolved(w, c);
	}
}

void ww_ResolveCollisions(wwWorld* w, const wwLevel* level)
{
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		u->speedScale = 1.0;
		u->flags &= ~(WW_UNIT_FLAG_PAUSED | WW_UNIT_FLAG_SLOWED | WW_UNIT_FLAG_WAITING);
	}
	for (uint32_t i = 0; i < w->s.collisionCount; ++i)
	{
		wwCollision* c = w->collisions + i;
		if (!w->units[c->a].alive || !w->units[c->b].alive)
		{
			c->state = 0xff;
			continue;
		}
		if (c->state == WW_COLLISION_RESOLVED)
		{
			if (w->s.tick >= c->expireTick)
				c->state = 0xff;
			continue;
		}
		if (c->state == WW_COLLISION_RESOLVING && w->s.tick >= c->expireTick)
		{
			wwUnit* o = w->units[c->actorIsB ? c->a : c->b].moveOut ? w->units + (c->actorIsB ? c->a : c->b) : NULL;
			if (o != NULL)
				o->moveOut = 2; // gave up: go back
			ww_Resolved(w, c);
			continue;
		}
		if (c->state == WW_COLLISION_UNRESOLVED)
		{
			if (!c->seen)
			{
				c->state = 0xff; // the predicted collision went away on its own
				continue;
			}
			ww_HandleUnresolved(w, level, c);
		}
		else
			ww_HandleResolving(w, level, c);
	}
	ww_CompactCollisions(w);
}

// ---- moving ----

// Push a circle out of walls closer than its radius (nearest first, a few rounds).
static void ww_PushFromWalls(
	const wwLevel* level, const wwBody* body, double* px, double* py, double prevX, double prevY, double radius)
{
	for (int iter = 0; iter < 4; ++iter)
	{
		wwWallHit hit;
		if (!ww_NearestWallWithin(level, wwMakeVec2(*px, *py), radius, body, &hit))
			return;
		double ax = *px - hit.point.x, ay = *py - hit.point.y;
		double len = sqrt(ax * ax + ay * ay);
		if (len == 0.0)
		{
			ax = prevX - hit.point.x;
			ay = prevY - hit.point.y;
			len = sqrt(ax * ax + ay * ay);
			if (len == 0.0)
				return;
		}
		*px = hit.point.x + ax / len * radius;
		*py = hit.point.y + ay / len * radius;
	}
}

#define WW_MAX_NEAR 96

// True when a stopped unit (arrived, idle or holding) keeps `self` from getting within its
// arrive distance of the point: it stands nearer to it than the two hard radii less that.
// (Nearer than the two radii alone was too loose: a neighbour at its own slot next to
// ours "took" it, and a member jammed in a doorway counted as arrived.)
bool ww_GoalTaken(const wwWorld* w, uint32_t self, double x, double y)
{
	if (w->gridW == 0)
		return false;
	const wwUnit* u = w->units + self;
	double reach = u->hard + w->gridCell;
	wwCellWalk walk = ww_WalkCells(w, x - reach, y - reach, x + reach, y + reach);
	for (const wwCellEntry* e; (e = ww_NextEntry(&walk)) != NULL;)
	{
		const wwUnit* v = w->units + e->unit;
		double dx = v->x - x, dy = v->y - y, m = u->hard + v->hard - u->arrive;
		if (e->unit != self && m > 0.0 && dx * dx + dy * dy < m * m && !ww_UnitIsMoving(v))
			return true;
	}
	return false;
}

// A unit following a path takes a new one from where it stands to its order point, if there
// is one (else it keeps the path it has).
static void ww_RepathFromHere(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	wwUnitPath* p = w->paths + slot;
	wwVec2 goal = wwMakeVec2(p->orderX[p->orderIndex], p->orderY[p->orderIndex]);
	double cx[WW_MAX_PATH_POINTS], cy[WW_MAX_PATH_POINTS];
	uint32_t count = 0, expanded = 0;
	bool partial;
	uint64_t mask;
	if (!ww_FindPath(w, w->stuckLevel, wwMakeVec2(u->x, u->y), goal, u->hard, u->height, u->stepHeight, cx, cy, &count, &partial,
			&mask, &expanded, 0.0, NULL) ||
		count == 0)
		return;
	for (uint32_t k = 0; k < count; ++k)
		p->corners[k] = wwMakeVec2(cx[k], cy[k]);
	p->cornerCount = count;
	p->cornerIndex = 0;
	p->sectorMask = mask;
	u->pathPartial = (uint8_t)partial;
	w->s.repaths += 1;
	w->counters.pathsSolved += 1;
	w->counters.nodesExpanded += expanded;
}

// The state loop of Listing 1 (IncrementWaypoint, ReachedGoal, WaitingForPath) and
// the steering target for this tick.
static void ww_StateLoop(wwWorld* w, uint32_t slot, wwSteer* st)
{
	wwUnit* u = w->units + slot;
	wwUnitPath* p = w->paths + slot;
	st->active = false;
	if (u->moveOut)
	{
		double tx = u->moveOut == 2 ? u->homeX : u->outX, ty = u->moveOut == 2 ? u->homeY : u->outY;
		double ex = tx - u->x, ey = ty - u->y;
		// Returning home (2) and the case-1 shortest move (3) end on arrival; a unit that
		// stepped aside (1) waits there until its collision record sends it back.
		if (ex * ex + ey * ey <= u->arrive * u->arrive * 0.25 && u->moveOut != 1)
		{
			u->moveOut = 0;
			u->predDirty = 1;
		}
	}
	if (u->avoiding)
	{
		double ex = u->avoidX - u->x, ey = u->avoidY - u->y;
		double ahead = ex * u->dirX + ey * u->dirY;
		if (ex * ex + ey * ey <= u->arrive * u->arrive * 4.0 || ahead < 0.0)
		{
			u->avoiding = 0;
			u->predDirty = 1;
		}
	}
	if (u->escapeTicks > 0)
	{
		double ex = u->escapeX - u->x, ey = u->escapeY - u->y;
		u->escapeTicks -= 1;
		if (ex * ex + ey * ey <= u->hard * u->hard)
			u->escapeTicks = 0;
		if (u->escapeTicks == 0)
		{
			u->predDirty = 1;
			// The escape (or the crowd) may have carried it where its next corners are no
			// longer in reach (behind a gap narrower than it, between raised floors): a path
			// from where it stands, found at once (so it never stops for it), kept only when
			// there is one. (Only the goal left: the straight way needs none.)
			if ((u->order == WW_ORDER_MOVE || u->order == WW_ORDER_PATROL) && u->group == WW_NO_INDEX &&
				u->state == WW_UNIT_MOVING && p->cornerIndex + 1 < p->cornerCount)
				ww_RepathFromHere(w, slot);
		}
	}
	if (u->moveOut == 2 && u->blockedTicks > 60)
	{
		// Home is taken: stay here, but not as arrived (a unit that made way after arriving,
		// held off its way back, reported ReachedGoal away from its goal or slot): it walks
		// back to it as to any goal (a formation member to its slot).
		u->moveOut = 0;
		if (u->state == WW_UNIT_REACHED_GOAL && u->order == WW_ORDER_FORMATION)
			u->state = WW_UNIT_MOVING;
		else if (u->state == WW_UNIT_REACHED_GOAL && (u->order == WW_ORDER_MOVE || u->order == WW_ORDER_PATROL))
			ww_SetUnitPathToPoint(w, slot);
	}
	if (u->state == WW_UNIT_REACHED_GOAL && u->moveOut == 0 && u->order == WW_ORDER_MOVE && u->group == WW_NO_INDEX &&
		p->orderCount > 0 && (slot + (uint32_t)w->s.tick) % WW_BACK_TO_GOAL_TICKS == 0)
	{
		// Off its goal after arriving (it made way, was pushed, or claimed a crowded goal) and
		// the goal free again: it walks back, as a formation member does to its slot.
		double x = p->orderX[p->orderCount - 1], y = p->orderY[p->orderCount - 1], dx = x - u->x, dy = y - u->y;
		if (dx * dx + dy * dy > u->soft * u->soft && !ww_GoalTaken(w, slot, x, y))
			ww_SetUnitPathToPoint(w, slot);
	}
	if (!u->avoiding && !u->moveOut && u->blockedTicks > 15 && u->blockedBy != WW_NO_INDEX && ww_UnitIsMoving(u) &&
		u->crowd < WW_CROWD)
	{
		// Stuck behind a unit (no rule freed us): steer around it (in a crowd the deadlock escape does).
		const wwUnit* b = w->units + u->blockedBy;
		wwMoverFrame f = ww_Frame(u, b);
		double tx, ty;
		if (ww_AvoidPoint(w, w->stuckLevel, slot, b, &f, &tx, &ty))
		{
			u->avoiding = 1;
			u->avoidX = tx;
			u->avoidY = ty;
			u->predDirty = 1;
			u->blockedTicks = 0;
		}
	}
	if (ww_FixedSteer(u, u->x, u->y, st))
		return;
	for (int loop = 0; loop < 4; ++loop)
	{
		if (u->state == WW_UNIT_INCREMENT_WAYPOINT)
		{
			if (u->order == WW_ORDER_PATROL && p->orderCount > 1)
			{
				if (u->patrolMode == WW_PATROL_LOOP)
					p->orderIndex = (p->orderIndex + 1) % p->orderCount;
				else
				{
					int32_t next = (int32_t)p->orderIndex + u->patrolStep;
					if (next < 0 || next >= (int32_t)p->orderCount)
					{
						u->patrolStep = (int8_t)-u->patrolStep;
						next = (int32_t)p->orderIndex + u->patrolStep;
					}
					p->orderIndex = (uint32_t)next;
				}
				ww_SetUnitPathToPoint(w, slot);
			}
			else if (p->orderIndex + 1 >= p->orderCount)
				u->state = WW_UNIT_REACHED_GOAL;
			else
			{
				p->orderIndex += 1;
				ww_SetUnitPathToPoint(w, slot);
			}
		}
		if (u->state != WW_UNIT_MOVING)
			return; // ReachedGoal / WaitingForPath / idle: no target, decelerate
		ww_PathSteer(u, p, u->x, u->y, u->speed, w->dt, &p->cornerIndex, st);
		if (st->active)
		{
			// A crowded goal: close to the final point, blocked for a while, and the point
			// itself taken by a unit that has stopped there: counts as arrived (near it).
			if (u->finalPoint && p->cornerIndex + 1 == p->cornerCount && u->blockedTicks > 20)
			{
				double ex = st->tx - u->x, ey = st->ty - u->y, near = 3.0 * u->soft;
				if (ex * ex + ey * ey < near * near && ww_GoalTaken(w, slot, st->tx, st->ty))
				{
					u->state = WW_UNIT_REACHED_GOAL;
					st->active = false;
				}
			}
			return;
		}
		if (u->pathPartial)
		{
			ww_SetUnitPathToPoint(w, slot); // the stored path was a piece of a longer one
			return;
		}
		u->state = WW_UNIT_INCREMENT_WAYPOINT;
	}
}

// ---- gap steering: pick the velocity that keeps clear of the neighbours ----
//
// Before it moves, a unit with a target samples a fan of headings and two speeds
// around the way it wants to go and takes the cheapest: far from the wanted velocity
// is dear, a contact soon (with a neighbour going on at its present velocity, the
// first stretch of its prediction) is dearer, turning left costs a little more than
// turning right. So two units meeting head-on both veer right, a crowd flows round a
// crossing instead of pressing into it, and a unit heads for the gap between two
// others rather than into either. Movers share the avoidance (each takes half, the
// reciprocal velocity obstacle); a unit that is not moving is avoided in full. The
// sub-stepped move below still refuses any hard overlap: this only picks directions.

#define WW_AVOID_MAX 10 // nearest neighbours considered
#define WW_AVOID_HORIZON 1.5 // seconds looked ahead
#define WW_AVOID_SIGHT 0.75 // neighbours gathered within 2 hard radii + this many seconds at top speed
#define WW_AVOID_CANDIDATES 11 // headings: straight, then right/left pairs, widening

// cos/sin of 0, -0.3, 0.3, -0.65, 0.65, -1.0, 1.0, -1.4, 1.4, -1.85, 1.85 rad (right first),
// and a 12th heading (straight again) so that the costs are worked out two at a time.
static const double g_avoidCos[WW_AVOID_CANDIDATES + 1] = { 1, 0.95533648912560598, 0.95533648912560598, 0.79608379854905587,
	0.79608379854905587, 0.54030230586813977, 0.54030230586813977, 0.16996714290024104, 0.16996714290024104, -0.27559024682451294,
	-0.27559024682451294, 1 };
static const double g_avoidSin[WW_AVOID_CANDIDATES + 1] = { 0, -0.29552020666133955, 0.29552020666133955, -0.60518640573603955,
	0.60518640573603955, -0.8414709848078965, 0.8414709848078965, -0.98544972998846014, 0.98544972998846014, -0.96127520297529989,
	0.96127520297529989, 0 };

// The neighbours gap steering looks at, one array per field: the candidate scan, up to
// 12 passes over them per unit, reads them two at a time (wwF64x2). It reads the ones
// outside the contact distance (gap > 0) and those inside it apart (an inside one only
// asks whether it closes). An odd count is padded with a neighbour that never counts (at
// the unit's own place: b = 0, never closing).
typedef struct wwAvoidSet
{
	_Alignas(16) double px[WW_AVOID_MAX]; // position relative to the unit
	_Alignas(16) double py[WW_AVOID_MAX];
	_Alignas(16) double bx[WW_AVOID_MAX]; // relative velocity = scale * candidate - (bx, by)
	_Alignas(16) double by[WW_AVOID_MAX];
	// 2: a mover, the avoidance is shared (each takes half, 2c - v - vo); 1: avoided in full (c - vo)
	_Alignas(16) double scale[WW_AVOID_MAX];
	_Alignas(16) double gap[WW_AVOID_MAX]; // squared distance minus squared contact distance (<= 0: inside it)
	uint32_t n;
} wwAvoidSet;
_Static_assert(WW_AVOID_MAX % 2 == 0, "the scan reads the neighbours in pairs");

// The kept neighbours as the scan reads them: outside the contact distance, and inside.
typedef struct wwAvoidScan
{
	wwAvoidSet out, in;
} wwAvoidScan;

// Two doubles side by side (SSE2 natively, simd128 in wasm; scalar code where neither):
// each lane gets the very IEEE operations the scalar code did (no fused multiply-add:
// -ffp-contract=off), so the scan's results are bit for bit those of one lane at a time.
typedef double wwF64x2 __attribute__((vector_size(16)));
typedef int64_t wwI64x2 __attribute__((vector_size(16)));

static inline wwF64x2 ww_Load2(const double* p)
{
	wwF64x2 v;
	memcpy(&v, p, sizeof(v));
	return v;
}

static inline wwF64x2 ww_Sqrt2(wwF64x2 v)
{
#if defined(__clang__)
	return __builtin_elementwise_sqrt(v);
#else
	wwF64x2 r = { sqrt(v[0]), sqrt(v[1]) };
	return r;
#endif
}

// Lane by lane: m (all ones or zero) ? a : b.
static inline wwF64x2 ww_Select2(wwI64x2 m, wwF64x2 a, wwF64x2 b)
{
	return (wwF64x2)(((wwI64x2)a & m) | ((wwI64x2)b & ~m));
}

// While gathering: the max-heap on d2 of the nearest WW_AVOID_MAX, each entry naming the
// cell entry it is (the scan's fields are worked out for the ones kept, at the end).
typedef struct wwAvoidHeap
{
	double d2; // squared distance (the nearest are kept)
	const wwCellEntry* e;
} wwAvoidHeap;

// Heap entries past WW_AVOID_MAX: children that never win (d2 -INFINITY), so a sift
// compares without bounds tests and picks with selects, not branches.
#define WW_AVOID_HEAP_SLOTS (2 * WW_AVOID_MAX + 2)

// The max-heap on d2 of a full neighbour list: moves entry i down to its place. The entry
// is held aside while the larger children move up into the hole (the same comparisons, so
// the same heap, as swapping it down level by level).
static void ww_SiftDown(wwAvoidHeap* nb, uint32_t i)
{
	const wwAvoidHeap x = nb[i];
	for (;;)
	{
		uint32_t l = 2 * i + 1, r = l + 1, top = i;
		double topD2 = x.d2, ld2 = nb[l].d2, rd2 = nb[r].d2;
		bool left = ld2 > topD2;
		top = left ? l : top;
		topD2 = left ? ld2 : topD2;
		top = rd2 > topD2 ? r : top;
		if (top == i)
			break;
		nb[i] = nb[top];
		i = top;
	}
	nb[i] = x;
}

// Earliest contact (seconds, at most the horizon) for a candidate velocity (cx, cy):
// for each neighbour the first time t with |p - r t| = contact distance, r being the
// relative velocity; already inside the contact distance and closing: 0. Two neighbours
// at a time and without branches (which neighbour closes, which passes clear, which is
// first: the predictor could not learn them): the minimum does not depend on the order.
static double ww_EarliestContact(const wwAvoidScan* nb, double cx, double cy, double horizon)
{
	const wwF64x2 zero = { 0.0, 0.0 }, vcx = { cx, cx }, vcy = { cy, cy };
	wwI64x2 closing = { 0, 0 };
	for (uint32_t i = 0; i < nb->in.n; i += 2)
	{
		wwF64x2 scale = ww_Load2(nb->in.scale + i);
		wwF64x2 rx = scale * vcx - ww_Load2(nb->in.bx + i), ry = scale * vcy - ww_Load2(nb->in.by + i);
		closing |= ww_Load2(nb->in.px + i) * rx + ww_Load2(nb->in.py + i) * ry > zero;
	}
	if ((closing[0] | closing[1]) != 0)
		return 0.0;
	wwF64x2 t = { horizon, horizon };
	for (uint32_t i = 0; i < nb->out.n; i += 2)
	{
		wwF64x2 scale = ww_Load2(nb->out.scale + i);
		wwF64x2 rx = scale * vcx - ww_Load2(nb->out.bx + i), ry = scale * vcy - ww_Load2(nb->out.by + i);
		wwF64x2 b = ww_Load2(nb->out.px + i) * rx + ww_Load2(nb->out.py + i) * ry;
		wwF64x2 a = rx * rx + ry * ry;
		wwF64x2 disc = b * b - a * ww_Load2(nb->out.gap + i);
		// Closing (b > 0, else opening) and not passing clear (disc > 0).
		wwF64x2 tc = (b - ww_Sqrt2(disc)) / a;
		wwI64x2 first = (b > zero) & (disc > zero) & (tc < t);
		t = ww_Select2(first, tc, t);
	}
	double m = t[1] < t[0] ? t[1] : t[0];
	return m < horizon ? m : WW_AVOID_HORIZON;
}

// Turns the steering target to candidate `pick` (1 + speed * WW_AVOID_CANDIDATES + heading).
static void ww_ApplyPick(const wwUnit* u, wwSteer* st, double ex, double ey, double dist, double pref, uint32_t pick)
{
	static const double speeds[2] = { 1.0, 0.5 };
	uint32_t k = (pick - 1) % WW_AVOID_CANDIDATES, s = (pick - 1) / WW_AVOID_CANDIDATES;
	double dx = ex * g_avoidCos[k] - ey * g_avoidSin[k], dy = ex * g_avoidSin[k] + ey * g_avoidCos[k];
	double look = dist > 2.0 * u->hard ? dist : 2.0 * u->hard;
	st->tx = u->x + dx * look;
	st->ty = u->y + dy * look;
	st->speed = pref * speeds[s];
	st->arrive = false;
}

// Rewrites the steering target when the straight way runs into a neighbour soon.
// Samples on every other tick (staggered by slot); between, the last choice stands.
static void ww_AvoidSteer(wwUnit* u, const wwAvoidScan* nb, wwSteer* st, bool sample)
{
	double ex = st->tx - u->x, ey = st->ty - u->y;
	double dist = sqrt(ex * ex + ey * ey);
	if (dist < 1e-9)
		return;
	ex /= dist;
	ey /= dist;
	double pref = st->speed;
	if (st->arrive && sqrt(2.0 * u->decel * dist) < pref)
		pref = sqrt(2.0 * u->decel * dist);
	if (pref <= 1e-9)
		return;
	// Arriving: a contact after the unit has stopped on its target is none (the straight
	// way to a slot beside a standing unit must not turn it away and on past the slot).
	double horizon = st->arrive && dist / pref < WW_AVOID_HORIZON ? dist / pref : WW_AVOID_HORIZON;
	if (u->veerTicks > 0)
	{
		// Keeping right: the wanted way itself turns a little clockwise.
		const double c = 0.95533648912560598, s = -0.29552020666133955; // -0.3 rad
		double rx = ex * c - ey * s, ry = ex * s + ey * c;
		ex = rx;
		ey = ry;
	}
	if (!sample)
	{
		if (u->avoidPick > 0)
			ww_ApplyPick(u, st, ex, ey, dist, pref, u->avoidPick);
		return;
	}
	u->avoidPick = 0;
	double straight = nb->in.n + nb->out.n == 0 ? WW_AVOID_HORIZON : ww_EarliestContact(nb, ex * pref, ey * pref, horizon);
	if (straight >= WW_AVOID_HORIZON)
		return; // the straight way is clear
	const double contactWeight = 2.5;
	// Each heading's velocity and its cost without the contact (far from the wanted velocity,
	// far from the present one, turning left), two headings at a time: the headings do not
	// depend on each other, only the contact scans below on the best so far.
	const wwF64x2 wantWeight = { 2.0, 2.0 }, keepWeight = { 0.5, 0.5 }, zero = { 0.0, 0.0 };
	const double leftWeight = u->veerTicks > 0 ? 0.6 : 0.15, inv = 1.0 / u->maxSpeed;
	const double vx = u->dirX * u->speed, vy = u->dirY * u->speed;
	const wwF64x2 vex = { ex, ex }, vey = { ey, ey }, vpref = { pref, pref }, vinv = { inv, inv };
	const wwF64x2 vleft = { leftWeight, leftWeight }, vvx = { vx, vx }, vvy = { vy, vy };
	const wwF64x2 wx = vex * vpref, wy = vey * vpref; // the wanted velocity
	_Alignas(16) double candX[WW_AVOID_CANDIDATES + 1], candY[WW_AVOID_CANDIDATES + 1], candCost[WW_AVOID_CANDIDATES + 1];
	for (uint32_t k = 0; k < WW_AVOID_CANDIDATES; k += 2)
	{
		wwF64x2 c = ww_Load2(g_avoidCos + k), sn = ww_Load2(g_avoidSin + k);
		wwF64x2 cx = (vex * c - vey * sn) * vpref, cy = (vex * sn + vey * c) * vpref;
		wwF64x2 want = ww_Sqrt2((cx - wx) * (cx - wx) + (cy - wy) * (cy - wy)) * vinv;
		wwF64x2 keep = ww_Sqrt2((cx - vvx) * (cx - vvx) + (cy - vvy) * (cy - vvy)) * vinv;
		wwF64x2 cost = wantWeight * want + keepWeight * keep + ww_Select2(sn > zero, vleft * sn, zero);
		memcpy(candX + k, &cx, sizeof(cx));
		memcpy(candY + k, &cy, sizeof(cy));
		memcpy(candCost + k, &cost, sizeof(cost));
	}
	double best = INFINITY;
	uint32_t bestPick = 0;
	for (uint32_t pick = 1; pick <= WW_AVOID_CANDIDATES; ++pick)
	{
		double cost = candCost[pick - 1];
		if (cost + contactWeight / 1.1 >= best)
			continue; // cannot win even without a contact
		// Candidate 1 is the straight way (cos 1, sin 0: the same velocity, checked above).
		double t = pick == 1 ? straight : ww_EarliestContact(nb, candX[pick - 1], candY[pick - 1], horizon);
		cost += contactWeight / (0.1 + t / WW_AVOID_HORIZON);
		if (cost < best)
		{
			best = cost;
			bestPick = pick;
		}
	}
	u->avoidPick = (uint8_t)(bestPick == 1 ? 0 : bestPick); // 1: straight at full speed
	if (u->avoidPick > 0)
		ww_ApplyPick(u, st, ex, ey, dist, pref, u->avoidPick);
	else if (u->veerTicks > 0)
		ww_ApplyPick(u, st, ex, ey, dist, pref, 1);
}

// Deadlock detection and escape. A unit in a crowd that has a target but has made
// (almost) no progress for WW_STUCK_TICKS ticks, not because it was told to wait, is in a jam
// that steering alone does not untie (a crowd pressing into one spot from all sides).
// It heads for a free escape point beside its way for a moment: to the right mostly, to
// the left sometimes, at an angle and distance drawn from the world's random source,
// so neighbours stuck together do not all make the same move. (Outside a crowd the
// cooperation rules handle a blocked unit: ask, avoid, push, repath.)
#define WW_STUCK_TICKS 30

// A unit stuck with a wall for its body between it and where it steers (avoidance, an
// escape or the crowd carried it off its path, beside a pillar, a thin wall or a raised
// floor, where sliding and wall following get it nowhere: MAP12's halls) drops the
// detour or escape that led it there, and a unit on its own order takes a new path from
// where it stands. (Checked every WW_STUCK_TICKS stuck ticks, in or out of a crowd; not for
// group members, whose slots and re-form spots may lie beyond a wall by design: past a door.)
static void ww_LostWay(wwWorld* w, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	u->stuckTicks = 0;
	u->avoiding = 0;
	u->escapeTicks = 0;
	u->predDirty = 1;
	if ((u->order == WW_ORDER_MOVE || u->order == WW_ORDER_PATROL) && u->group == WW_NO_INDEX && u->state == WW_UNIT_MOVING)
		ww_RepathFromHere(w, slot);
}

static void ww_NoteProgress(wwWorld* w, uint32_t slot, const wwSteer* wanted, double moved)
{
	wwUnit* u = w->units + slot;
	bool told = u->speedScale < 0.5 || u->moveOut != 0 || u->state == WW_UNIT_HOLDING;
	if (!wanted->active || told || moved >= 0.2 * u->maxSpeed * w->dt)
	{
		u->stuckTicks = 0;
		return;
	}
	if (++u->stuckTicks < WW_STUCK_TICKS)
		return;
	if (u->stuckTicks % WW_STUCK_TICKS == 0 && u->group == WW_NO_INDEX &&
		!ww_WayIsClear(w, w->stuckLevel, u, wanted->tx, wanted->ty))
	{
		ww_LostWay(w, slot);
		return;
	}
	if (u->crowd < WW_CROWD)
	{
		u->stuckTicks = 0; // outside a crowd the cooperation rules free a unit blocked by others
		return;
	}
	if (u->escapeTicks > 0)
		return;
	if (u->order == WW_ORDER_FORMATION && u->group != WW_NO_INDEX && w->groups[u->group].mode == WW_GROUP_FORMED)
		return; // a formed member keeps its slot; the formation itself breaks or waits
	double ex = wanted->tx - u->x, ey = wanted->ty - u->y;
	double len = sqrt(ex * ex + ey * ey);
	if (len < 1e-9)
		return;
	ex /= len;
	ey /= len;
	// Right (clockwise) three times in four; 60..120 degrees off the way; 2..4 hard radii out.
	double side = ww_Random(w) % 4u == 3u ? 1.0 : -1.0;
	double angle = side * (1.0471975511965976 + 1.0471975511965976 * ww_RandomUnit(w));
	double dist = u->hard * (2.0 + 2.0 * ww_RandomUnit(w));
	double c = wwCos(angle), s = wwSin(angle);
	double x = u->x + (ex * c - ey * s) * dist, y = u->y + (ex * s + ey * c) * dist;
	if (!ww_SpotIsFree(w, w->stuckLevel, slot, x, y, u->hard))
	{
		x = u->x + (ex * c + ey * s) * dist; // the mirror side
		y = u->y + (-ex * s + ey * c) * dist;
		if (!ww_SpotIsFree(w, w->stuckLevel, slot, x, y, u->hard))
		{
			// No room beside the way (a door, a gap one unit wide, a packed crowd). A unit on
			// its own order met head-on there by a unit of higher priority backs off the way it
			// came, so the other gets through (a queue behind it meets it head-on in turn and
			// backs off too); else it tries again later. (Not formation members: the doorway
			// storm's groups jammed worse, 0.54 of them on their slots at the end for 0.62.)
			const wwUnit* b = u->blockedBy != WW_NO_INDEX ? w->units + u->blockedBy : NULL;
			x = u->x - ex * dist;
			y = u->y - ey * dist;
			if (u->group != WW_NO_INDEX || b == NULL || b->dirX * u->dirX + b->dirY * u->dirY > -0.5 || !ww_UnitIsMoving(b) ||
				!ww_UnitIsHigher(w, u->blockedBy, slot) || !ww_SpotIsFree(w, w->stuckLevel, slot, x, y, u->hard))
			{
				u->stuckTicks = WW_STUCK_TICKS / 2;
				return;
			}
		}
	}
	u->escapeX = x;
	u->escapeY = y;
	u->escapeTicks = (uint16_t)(40 + ww_Random(w) % 40u);
	u->stuckTicks = 0;
	u->predDirty = 1;
}

// ---- wall following: round an obstacle the path does not know about ----
//
// Paths run from portal to portal and are straight inside a sector, so a pillar (a
// hole in the sector) or a jutting wall between a unit and its target stops it at the
// wall, where sliding gives nothing (the way points straight into it). Such a unit
// follows the wall for a while, keeping it on the side away from its way (the right on
// a tie, and the same side again if it gets stuck again soon), then heads for its
// target again; round a pillar it goes corner by corner.
#define WW_WALL_FOLLOW_TICKS 40 // also the bound restore checks
#define WW_WALL_MEMORY_TICKS 120

// Called for a slow unit or one following a wall (a unit moving freely has nothing to
// round); kept out of line, as it runs for few units and ww_MoveUnit is hot.
// The walls are those of the unit's body: the edge of a raised floor stops it as a wall does.
__attribute__((noinline)) static void ww_FollowWall(const wwLevel* level, const wwBody* body, wwUnit* u, wwSteer* st)
{
	double ex = st->tx - u->x, ey = st->ty - u->y, dist = sqrt(ex * ex + ey * ey);
	wwWallHit hit;
	if (dist < u->hard || !ww_NearestWallWithin(level, wwMakeVec2(u->x, u->y), 1.25 * u->hard, body, &hit) || hit.distance <= 0.0)
	{
		u->wallTicks = 0;
		return;
	}
	double nx = (u->x - hit.point.x) / hit.distance, ny = (u->y - hit.point.y) / hit.distance; // away from the wall
	double into = -(ex * nx + ey * ny) / dist;
	if (u->wallTicks == 0)
	{
		if (into < 0.7)
			return; // the way runs along the wall or away from it: sliding does it
		// The side nearer the way (the tangent with the larger share of it), unless we just followed one.
		double right = ex * ny - ey * nx; // along (ny, -nx): the wall on the left
		int8_t side = right > 0.05 * dist ? -1 : (right < -0.05 * dist ? 1 : -1);
		u->wallSide = u->wallMemory > 0 && u->wallSide != 0 ? u->wallSide : side;
		u->wallTicks = WW_WALL_FOLLOW_TICKS;
	}
	else if (into < 0.0)
	{
		u->wallTicks = 0; // the way leads off the wall now
		u->wallMemory = WW_WALL_MEMORY_TICKS;
		return;
	}
	u->wallTicks -= 1;
	if (u->wallTicks == 0)
		u->wallMemory = WW_WALL_MEMORY_TICKS;
	// wallSide -1: the wall on our left, walk along (ny, -nx); +1: along (-ny, nx).
	double tx = u->wallSide < 0 ? ny : -ny, ty = u->wallSide < 0 ? -nx : nx;
	double look = dist > 2.0 * u->hard ? dist : 2.0 * u->hard;
	st->tx = u->x + tx * look;
	st->ty = u->y + ty * look;
	st->arrive = false;
}

// An entry the walk found in sight, with its squared distance.
typedef struct wwSighted
{
	double d2;
	const wwCellEntry* e;
} wwSighted;

#define WW_SIGHTED_BATCH 64 // entries in sight listed before they are taken into the heap

// The nearest WW_AVOID_MAX in sight, as the walk found them: a max-heap on d2 from when it
// is full.
typedef struct wwAvoidGather
{
	wwAvoidHeap heap[WW_AVOID_HEAP_SLOTS];
	uint32_t avoidCount;
	bool oncoming; // one of those taken comes at the unit
} wwAvoidGather;

// Takes the entries in sight into the heap, in walk order.
static void ww_GatherAvoid(const wwWorld* w, uint32_t slot, wwAvoidGather* g, const wwSighted* sighted, uint32_t count)
{
	const wwUnit* u = w->units + slot;
	bool formed = u->group != WW_NO_INDEX && u->order == WW_ORDER_FORMATION;
	const wwUnitPath* path = w->paths + slot;
	bool dense =
		u->crowd >= WW_DENSE_CROWD && u->group == WW_NO_INDEX && u->finalPoint && path->cornerIndex + 1 >= path->cornerCount;
	// The unit's fields in locals: the stores into the heap could alias its record.
	const double oncomingSpeed = -0.3 * u->maxSpeed, ux = u->x, uy = u->y, dirX = u->dirX, dirY = u->dirY;
	uint32_t avoidCount = g->avoidCount;
	bool oncoming = g->oncoming;
	for (uint32_t i = 0; i < count; ++i)
	{
		const wwCellEntry* e = sighted[i].e;
		double d2 = sighted[i].d2;
		// Not avoided: members of our formed formation, and lower-priority units that are
		// stopped or making way (cases 3.1 and 3.3: we ask or push them instead), but for
		// units standing on their goals when we arrive in a dense crowd (WW_DENSE_CROWD).
		bool asked = e->yields && ww_UnitIsHigher(w, slot, e->unit) && !(dense && e->yields == 3);
		if ((formed && ww_SameFormation(w, u, w->units + e->unit)) || asked)
			continue;
		// Up to WW_AVOID_MAX: when full (a max-heap on d2 from then on), the new one
		// replaces the farthest if nearer. The choice of velocity does not depend on
		// the neighbours' order (ww_EarliestContact: a minimum).
		uint32_t h = avoidCount;
		if (h == WW_AVOID_MAX)
		{
			if (d2 >= g->heap[0].d2)
				continue;
			h = 0;
		}
		else
			avoidCount++;
		g->heap[h].d2 = d2;
		g->heap[h].e = e;
		double dx = e->x - ux, dy = e->y - uy;
		oncoming |= (dx * dirX + dy * dirY > 0.0) & (e->vx * dirX + e->vy * dirY < oncomingSpeed);
		if (avoidCount == WW_AVOID_MAX)
		{
			if (h == WW_AVOID_MAX - 1) // just filled: make the heap
				for (uint32_t z = WW_AVOID_MAX / 2; z-- > 0;)
					ww_SiftDown(g->heap, z);
			else
				ww_SiftDown(g->heap, 0); // the root was replaced
		}
	}
	g->avoidCount = avoidCount;
	g->oncoming = oncoming;
}

// The scan's fields of a kept neighbour, on its side of the contact distance (written to
// both sets' next places, counted in one: which side is what the predictor could not learn).
// (vx, vy): the unit's velocity.
static void ww_AddAvoided(const wwUnit* u, double vx, double vy, wwAvoidScan* nb, const wwCellEntry* e, double d2)
{
	double contact = 1.1 * (u->hard + e->hard);
	double gap = d2 - contact * contact;
	double px = e->x - u->x, py = e->y - u->y, scale = e->shared ? 2.0 : 1.0;
	double bx = e->shared ? vx + e->vx : e->vx, by = e->shared ? vy + e->vy : e->vy;
	wwAvoidSet* sets[2] = { &nb->out, &nb->in };
	for (int side = 0; side < 2; ++side)
	{
		wwAvoidSet* to = sets[side];
		to->px[to->n] = px;
		to->py[to->n] = py;
		to->scale[to->n] = scale;
		to->bx[to->n] = bx;
		to->by[to->n] = by;
		to->gap[to->n] = gap;
	}
	uint32_t out = (uint32_t)(gap > 0.0);
	nb->out.n += out;
	nb->in.n += 1u - out;
}

// ---- taking turns at a gate one unit wide ----
//
// A gate is a cut of the navigation mesh between two blocking corners with room for one
// body but not two abreast (a door between two pillars, the gap between two raised
// floors). Two crowds meeting there head-on jam it: each unit in it faces one coming the
// other way and neither can step aside (MAP12's halls, where most of the crossing's late
// units stood). So a unit whose way crosses a gate within WW_GATE_LOOK hard radii, not yet
// within WW_GATE_COMMIT of it, gives way to a unit coming through it the other way that is
// nearer to it (or already through and coming on): it stops where it is, out of the gate's
// mouth, and goes when none is. The nearer side goes first, so the two sides take turns,
// a close-packed file going on as one. (Units that stopped are not waited for.)
#define WW_GATE_LOOK 10.0
#define WW_GATE_COMMIT 3.0

static bool ww_GiveWayAtGate(wwWorld* w, const wwLevel* level, uint32_t slot, const wwSteer* st)
{
	wwUnit* u = w->units + slot;
	const double* gates = NULL;
	uint32_t n = ww_NavGates(w, level, u->hard, u->height, u->stepHeight, &gates);
	double ex = st->tx - u->x, ey = st->ty - u->y, len = sqrt(ex * ex + ey * ey);
	if (n == 0 || len < 1e-9)
		return false;
	ex /= len;
	ey /= len;
	double look = WW_GATE_LOOK * u->hard, reach = len < look ? len : look;
	double best = INFINITY;
	const double* gate = NULL;
	for (uint32_t i = 0; i < n; ++i)
	{
		const double* g = gates + 4 * i;
		double gx = g[2] - g[0], gy = g[3] - g[1];
		double mx = 0.5 * (g[0] + g[2]) - u->x, my = 0.5 * (g[1] + g[3]) - u->y;
		if (mx * mx + my * my > (reach + 0.5 * fabs(gx) + 0.5 * fabs(gy)) * (reach + 0.5 * fabs(gx) + 0.5 * fabs(gy)))
			continue;
		// The way u + e s (0 <= s <= reach) against the gate g0 + g q (0 <= q <= 1).
		double den = ex * gy - ey * gx;
		if (fabs(den) < 1e-9)
			continue;
		double ox = g[0] - u->x, oy = g[1] - u->y;
		double sAt = (ox * gy - oy * gx) / den, q = (ox * ey - oy * ex) / den;
		if (sAt >= 0.0 && sAt <= reach && q >= 0.0 && q <= 1.0 && sAt < best)
		{
			best = sAt;
			gate = g;
		}
	}
	if (gate == NULL || best < WW_GATE_COMMIT * u->hard)
		return false;
	double gx = gate[2] - gate[0], gy = gate[3] - gate[1], glen = sqrt(gx * gx + gy * gy);
	double nx = gy / glen, ny = -gx / glen; // the gate's normal, turned to our way
	if (nx * ex + ny * ey < 0.0)
	{
		nx = -nx;
		ny = -ny;
	}
	double cx = 0.5 * (gate[0] + gate[2]), cy = 0.5 * (gate[1] + gate[3]);
	double side = 0.5 * glen + 2.0 * u->hard;
	wwCellWalk walk = ww_WalkCells(w, cx - look, cy - look, cx + look, cy + look);
	for (const wwCellEntry* e; (e = ww_NextEntry(&walk)) != NULL;)
	{
		if (e->unit == slot)
			continue;
		const wwUnit* v = w->units + e->unit;
		if (!ww_UnitIsMoving(v) || v->speed < 0.1 * v->maxSpeed || v->dirX * nx + v->dirY * ny > -0.3)
			continue; // stopped, or not coming through the other way
		double rx = v->x - cx, ry = v->y - cy;
		double before = rx * nx + ry * ny; // > 0: still beyond the gate, coming to it
		double across = rx * ny - ry * nx;
		if (fabs(across) > side || before > look || before < -best)
			continue; // beside the gate, far beyond it, or behind us
		double claim = before > 0.0 ? before : 0.0;
		if (claim < best || (claim == best && e->unit < slot))
			return true;
	}
	return false;
}

static void ww_MoveUnit(wwWorld* w, const wwLevel* level, uint32_t slot)
{
	wwUnit* u = w->units + slot;
	wwSteer st;
	uint8_t before = u->state;
	ww_StateLoop(w, slot, &st);
	if (u->state != before && u->state != WW_UNIT_INCREMENT_WAYPOINT)
		u->predDirty = 1;
	if (!st.active && u->speed == 0.0)
	{
		u->blockedBy = WW_NO_INDEX;
		u->blockedTicks = 0;
		u->stuckTicks = 0;
		return;
	}
	if (u->veerTicks > 0)
		u->veerTicks -= 1;
	if (st.active && u->moveOut == 0 && ww_GiveWayAtGate(w, level, slot, &st))
	{
		st.speed = 0.0; // wait out of the gate's mouth (told to: no deadlock escape)
		u->speedScale = 0.0;
		u->flags |= WW_UNIT_FLAG_WAITING;
	}
	// Neighbours: those reachable this tick (`near`, for the sub-steps) and the nearest
	// within the avoidance horizon (gap steering). The walk tests distances only, without
	// branches (which entry is near or in sight is what the predictor could not learn): it
	// lists the entries in sight, in walk order, and ww_GatherAvoid takes them from there.
	uint32_t near[WW_MAX_NEAR + 1]; // + 1: the branchless append writes one past a full list
	uint32_t nearCount = 0;
	wwAvoidGather g;
	g.avoidCount = 0;
	g.oncoming = false;
	for (uint32_t i = WW_AVOID_MAX; i < WW_AVOID_HEAP_SLOTS; ++i)
		g.heap[i].d2 = -INFINITY;
	wwSighted sighted[WW_SIGHTED_BATCH];
	uint32_t sightedCount = 0;
	// >= this tick's move, plus a wall push (up to the hard radius), plus contact.
	double reach = (u->speed + u->accel * w->dt) * w->dt + 3.0 * u->hard;
	bool sample = ((slot + (uint32_t)w->s.tick) & 1u) == 0;
	double sight = st.active && sample ? 2.0 * u->hard + u->maxSpeed * WW_AVOID_SIGHT : 0.0;
	double range = reach > sight ? reach : sight;
	wwCellWalk walk = ww_WalkCells(w, u->x - range, u->y - range, u->x + range, u->y + range);
	double nearReach = reach + w->gridMaxMove; // the entry may have moved this tick already
	while (ww_NextRow(&walk))
	{
		for (const wwCellEntry* e = walk.first; e < walk.last; ++e)
		{
			if (e->unit == slot)
				continue;
			double dx = e->x - u->x, dy = e->y - u->y, d2 = dx * dx + dy * dy;
			double m = nearReach + e->hard, ms = sight + e->hard;
			near[nearCount] = e->unit;
			nearCount += (uint32_t)(d2 < m * m) & (uint32_t)(nearCount < WW_MAX_NEAR);
			sighted[sightedCount].d2 = d2;
			sighted[sightedCount].e = e;
			sightedCount += (uint32_t)(d2 < ms * ms);
			if (sightedCount == WW_SIGHTED_BATCH)
			{
				ww_GatherAvoid(w, slot, &g, sighted, sightedCount);
				sightedCount = 0;
			}
		}
	}
	ww_GatherAvoid(w, slot, &g, sighted, sightedCount);
	uint32_t avoidCount = g.avoidCount;
	bool oncoming = g.oncoming;
	if (sample)
		u->crowd = (uint8_t)avoidCount;
	if (oncoming && u->veerTicks < 12)
		u->veerTicks = 12; // oncoming traffic in sight: keep right
	wwSteer wanted = st;
	if (st.active && u->moveOut == 0) // a unit making way goes to its chosen free spot as planned
	{
		if (u->wallMemory > 0)
			u->wallMemory -= 1;
		if (u->wallTicks > 0 || u->speed < 0.3 * u->maxSpeed)
		{
			wwBody body = u->sector >= 0 ? ww_UnitBody(w, level, u) : (wwBody){ 0 };
			ww_FollowWall(level, u->sector >= 0 ? &body : NULL, u, &st);
		}
		// The kept ones in heap order (the scan's minimum does not depend on it).
		wwAvoidScan nb;
		nb.out.n = nb.in.n = 0;
		double vx = u->dirX * u->speed, vy = u->dirY * u->speed;
		for (uint32_t i = 0; sample && i < avoidCount; ++i)
			ww_AddAvoided(u, vx, vy, &nb, g.heap[i].e, g.heap[i].d2);
		for (wwAvoidSet* set = &nb.out; set != NULL; set = set == &nb.out ? &nb.in : NULL)
		{
			if (set->n % 2 != 0)
			{
				uint32_t pad = set->n++;
				set->px[pad] = set->py[pad] = set->bx[pad] = set->by[pad] = set->scale[pad] = 0.0;
				set->gap[pad] = 1.0;
			}
		}
		ww_AvoidSteer(u, &nb, &st, sample);
	}
	wwKin k = { u->x, u->y, u->dirX, u->dirY, u->speed };
	ww_Integrate(u, &k, &st, w->dt, &w->turnMemo);
	double mx = k.x - u->x, my = k.y - u->y;
	double length = sqrt(mx * mx + my * my);
	u->dirX = k.dx;
	u->dirY = k.dy;
	u->speed = k.speed;
	u->blockedBy = WW_NO_INDEX;
	if (length == 0.0)
	{
		ww_NoteProgress(w, slot, &wanted, 0.0);
		return;
	}
	bool inside = u->sector >= 0;
	wwBody body = { inside ? ww_FloorOf(level, ww_WorldHeights(w), u->sector) : 0.0, u->height, u->stepHeight,
		ww_WorldHeights(w) };
	const wwBody* bodyPtr = inside ? &body : NULL;
	// Sub-steps no longer than half the hard radius: no unit or wall fits between two samples.
	double stepMax = 0.5 * u->hard;
	uint32_t steps = length <= stepMax ? 1u : (uint32_t)ceil(length / stepMax);
	if (steps > 64)
		steps = 64;
	double sx = mx / steps, sy = my / steps;
	double px = u->x, py = u->y;
	double startX = u->x, startY = u->y;
	for (uint32_t s = 0; s < steps; ++s)
	{
		double tryX[2] = { px + sx, 0.0 }, tryY[2] = { py + sy, 0.0 };
		int attempts = 1;
		bool moved = false;
		for (int t = 0; t < attempts && !moved; ++t)
		{
			double nx = tryX[t], ny = tryY[t];
			ww_PushFromWalls(level, bodyPtr, &nx, &ny, px, py, u->hard);
			uint32_t blocker = WW_NO_INDEX;
			for (uint32_t q = 0; q < nearCount; ++q)
			{
				const wwUnit* v = w->units + near[q];
				double dx = nx - v->x, dy = ny - v->y, m = u->hard + v->hard;
				double d2 = dx * dx + dy * dy;
				if (d2 < m * m)
				{
					double ox = px - v->x, oy = py - v->y;
					if (d2 < ox * ox + oy * oy) // closer than before: refused (a pre-existing overlap may only grow apart)
					{
						blocker = near[q];
						break;
					}
				}
			}
			if (blocker == WW_NO_INDEX)
			{
				px = nx;
				py = ny;
				moved = true;
				break;
			}
			u->blockedBy = blocker;
			if (t == 0)
			{
				// Slide along the blocker: keep only the tangential part of the step.
				const wwUnit* v = w->units + blocker;
				double cx = v->x - px, cy = v->y - py;
				double cl = sqrt(cx * cx + cy * cy);
				if (cl > 0.0)
				{
					cx /= cl;
					cy /= cl;
					double into = sx * cx + sy * cy;
					tryX[1] = px + sx - cx * into;
					tryY[1] = py + sy - cy * into;
					attempts = 2;
				}
			}
		}
		if (!moved)
		{
			w->counters.blockedMoves += 1;
			if (u->veerTicks < 12)
				u->veerTicks = 12; // blocked: keep right harder for a while
			break;
		}
	}
	int32_t sector = ww_LocateIndexed(level, px, py);
	if (sector < 0)
	{
		px = startX; // never step into the void
		py = startY;
		sector = u->sector;
	}
	double moved = sqrt((px - startX) * (px - startX) + (py - startY) * (py - startY));
	if (moved < length * 0.999)
	{
		double actual = moved / w->dt;
		if (actual < u->speed)
			u->speed = actual;
	}
	u->blockedTicks = u->blockedBy != WW_NO_INDEX ? u->blockedTicks + 1 : 0;
	u->x = px;
	u->y = py;
	u->sector = sector;
	ww_NoteProgress(w, slot, &wanted, moved);
	// Worst hard overlap after this move (a quality figure: overlaps can only come from
	// moves, or from units created overlapping, which case 1 separates).
	for (uint32_t q = 0; q < nearCount; ++q)
	{
		const wwUnit* v = w->units + near[q];
		double dx = px - v->x, dy = py - v->y, m = u->hard + v->hard;
		double d2 = dx * dx + dy * dy;
		if (d2 < m * m && m - sqrt(d2) > w->counters.worstOverlap)
			w->counters.worstOverlap = m - sqrt(d2);
	}
}

void ww_MoveUnits(wwWorld* w, const wwLevel* level)
{
	w->stuckLevel = level;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		if (!w->units[i].alive)
			continue;
		if (w->gridW > 0)
			ww_MoveUnit(w, level, i);
		wwUnit* u = w->units + i;
		uint32_t keep = u->flags & (WW_UNIT_FLAG_PAUSED | WW_UNIT_FLAG_SLOWED | WW_UNIT_FLAG_WAITING);
		u->flags = keep | (u->moveOut == 1 || u->moveOut == 3 ? WW_UNIT_FLAG_MOVING_OUT : 0) |
			(u->moveOut == 2 ? WW_UNIT_FLAG_RETURNING : 0) | (u->avoiding ? WW_UNIT_FLAG_AVOIDING : 0) |
			(u->escapeTicks > 0 ? WW_UNIT_FLAG_ESCAPING : 0) |
			(u->order == WW_ORDER_FORMATION && u->state == WW_UNIT_MOVING ? WW_UNIT_FLAG_IN_FORMATION : 0);
		ww_RollPredictions(w, i);
	}
}
