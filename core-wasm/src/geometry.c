// Arm's length: nearest point on a segment, nearest wall through the grid, and a
// circle that slides along walls.
#include "core.h"

#include <math.h>

wwVec2 wwNearestPointOnSegment(wwVec2 a, wwVec2 b, wwVec2 point)
{
	// Dot of (point - a) with the segment: <= 0 means the angle at a is obtuse, so a
	// is nearest; likewise at b. Otherwise the two dots split the segment in the ratio
	// of the projections (no square root, one divide).
	double dotA = (point.x - a.x) * (b.x - a.x) + (point.y - a.y) * (b.y - a.y);
	if (dotA <= 0.0)
		return a;
	double dotB = (point.x - b.x) * (a.x - b.x) + (point.y - b.y) * (a.y - b.y);
	if (dotB <= 0.0)
		return b;
	double t = dotA / (dotA + dotB);
	return wwMakeVec2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
}

// A portal is a wall for a body that cannot stand in the neighbour: its floor is
// above the step, or the space from the body's feet (or that floor) to its
// ceiling is lower than the body.
bool ww_BlocksBody(const wwLevel* level, const wwEdge* e, const wwBody* body)
{
	if (e->isWall)
		return true;
	if (body == NULL)
		return false;
	double floor = ww_FloorOf(level, body->heights, e->neighbor), ceiling = ww_CeilingOf(level, body->heights, e->neighbor);
	double standOn = floor > body->feet ? floor : body->feet; // not fmax: a libc call in wasm, here per portal
	return floor > body->feet + body->stepHeight || ceiling - standOn < body->height;
}

typedef struct wwWallSearch
{
	double bestD2;
	int32_t bestEdge;
	wwVec2 bestPoint;
} wwWallSearch;

static void ww_ScanCell(const wwLevel* level, uint32_t word, wwVec2 p, int32_t sector, const wwBody* body, wwWallSearch* ws)
{
	if ((word & WW_CELL_MIXED) == 0)
		return; // uniform cells hold no edges
	const wwGrid* g = &level->grid;
	const uint32_t* h = g->stream + (word & ~WW_CELL_MIXED);
	uint32_t count = h[3] & 0xffff;
	const uint32_t* c = h + WW_MIXED_HEADER_WORDS;
	for (uint32_t k = 0; k < count; ++k)
	{
		uint32_t segCount = c[1] & 0xffff;
		if (sector < 0 || (int32_t)c[0] == sector)
		{
			for (uint32_t q = 0; q < segCount; ++q)
			{
				uint32_t ei = g->segEdge[c[2] + q];
				const wwEdge* e = level->edges + ei;
				if (!ww_BlocksBody(level, e, body))
					continue;
				wwVec2 n = wwNearestPointOnSegment(wwMakeVec2(e->ax, e->ay), wwMakeVec2(e->bx, e->by), p);
				double d2 = (n.x - p.x) * (n.x - p.x) + (n.y - p.y) * (n.y - p.y);
				// Ties go to the lower edge index so the answer never depends on scan order.
				if (d2 < ws->bestD2 || (d2 == ws->bestD2 && (int32_t)ei < ws->bestEdge))
				{
					ws->bestD2 = d2;
					ws->bestEdge = (int32_t)ei;
					ws->bestPoint = n;
				}
			}
		}
		c += WW_CANDIDATE_WORDS + WW_SEG_WORDS * segCount;
	}
}

// The search's best wall as a hit; false when it found none.
static bool ww_FillHit(const wwLevel* level, const wwWallSearch* ws, wwWallHit* hit)
{
	if (ws->bestEdge < 0)
		return false;
	hit->distance = sqrt(ws->bestD2);
	hit->point = ws->bestPoint;
	hit->edgeIndex = ws->bestEdge;
	hit->sector = level->edges[ws->bestEdge].sector;
	return true;
}

static int32_t ww_ClampIndex(double v, int32_t n)
{
	if (!(v >= 0.0))
		return 0;
	return v >= (double)n ? n - 1 : (int32_t)v;
}

// Ring search: scan cells at Chebyshev distance k from p's cell; any unseen edge lies
// outside the scanned rectangle, hence farther than the distance from p to the
// nearest rectangle side that is not the grid border.
static bool ww_FindNearestWall(const wwLevel* level, wwVec2 p, int32_t sector, const wwBody* body, wwWallHit* hit)
{
	const wwGrid* g = &level->grid;
	if (level->edgeCount == 0 || !isfinite(p.x) || !isfinite(p.y))
		return false;
	int32_t cx = ww_ClampIndex((p.x - g->originX) * g->invCellSize, g->width);
	int32_t cy = ww_ClampIndex((p.y - g->originY) * g->invCellSize, g->height);
	wwWallSearch ws = { INFINITY, -1, { 0.0, 0.0 } };
	int32_t maxRing = g->width > g->height ? g->width : g->height;
	for (int32_t k = 0; k <= maxRing; ++k)
	{
		int32_t i0 = cx - k, i1 = cx + k, j0 = cy - k, j1 = cy + k;
		for (int32_t j = j0; j <= j1; ++j)
		{
			if (j < 0 || j >= g->height)
				continue;
			bool edgeRow = j == j0 || j == j1;
			for (int32_t i = i0; i <= i1; i += (edgeRow ? 1 : i1 - i0))
			{
				if (i >= 0 && i < g->width)
					ww_ScanCell(level, g->cells[j * g->width + i], p, sector, body, &ws);
				if (i1 == i0)
					break;
			}
		}
		double bound = INFINITY;
		double s = g->cellSize;
		if (i0 > 0)
			bound = fmin(bound, p.x - (g->originX + i0 * s));
		if (i1 < g->width - 1)
			bound = fmin(bound, g->originX + (i1 + 1) * s - p.x);
		if (j0 > 0)
			bound = fmin(bound, p.y - (g->originY + j0 * s));
		if (j1 < g->height - 1)
			bound = fmin(bound, g->originY + (j1 + 1) * s - p.y);
		if (bound == INFINITY || (ws.bestEdge >= 0 && ws.bestD2 <= bound * bound))
			break;
	}
	return ww_FillHit(level, &ws, hit);
}

bool ww_NearestWallWithin(const wwLevel* level, wwVec2 p, double maxDistance, const wwBody* body, wwWallHit* hit)
{
	const wwGrid* g = &level->grid;
	if (level->edgeCount == 0)
		return false;
	int32_t i0 = ww_ClampIndex((p.x - maxDistance - g->originX) * g->invCellSize, g->width);
	int32_t i1 = ww_ClampIndex((p.x + maxDistance - g->originX) * g->invCellSize, g->width);
	int32_t j0 = ww_ClampIndex((p.y - maxDistance - g->originY) * g->invCellSize, g->height);
	int32_t j1 = ww_ClampIndex((p.y + maxDistance - g->originY) * g->invCellSize, g->height);
	wwWallSearch ws = { maxDistance * maxDistance, -1, { 0.0, 0.0 } };
	for (int32_t j = j0; j <= j1; ++j)
	{
		for (int32_t i = i0; i <= i1; ++i)
			ww_ScanCell(level, g->cells[j * g->width + i], p, -1, body, &ws);
	}
	return ww_FillHit(level, &ws, hit);
}

bool wwLevel_NearestWall(const wwContext* context, wwLevelId id, wwVec2 point, int32_t sector, wwWallHit* hit)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || hit == NULL || sector < WW_ALL_SECTORS || (sector >= 0 && (uint32_t)sector >= level->sectorCount))
		return false;
	if (sector == WW_SECTOR_AT_POINT)
		sector = ww_LocateIndexed(level, point.x, point.y); // -1 outside: all walls
	return ww_FindNearestWall(level, point, sector < 0 ? -1 : sector, NULL, hit);
}

// Push the circle out of every wall closer than radius (nearest first, a few rounds),
// removing the into-wall part of the remaining motion so it slides.
static wwVec2 ww_Resolve(
	const wwLevel* level, const wwBody* body, wwVec2 pos, wwVec2 previous, double radius, wwVec2* remaining, int32_t* contacts)
{
	for (int iter = 0; iter < 8; ++iter)
	{
		wwWallHit hit;
		// Only walls within radius matter: a search bounded by it costs the cells the circle
		// covers, where the unbounded ring search could walk the whole grid to a far wall.
		if (!ww_NearestWallWithin(level, pos, radius, body, &hit))
			break;
		wwVec2 away = wwSub2(pos, hit.point);
		double len = sqrt(wwDot2(away, away));
		if (len == 0.0)
		{
			away = wwSub2(previous, hit.point); // exactly on the wall: back out the way we came
			len = sqrt(wwDot2(away, away));
			if (len == 0.0)
				break;
		}
		wwVec2 normal = wwScale2(1.0 / len, away);
		pos = wwAdd2(hit.point, wwScale2(radius, normal));
		double into = wwDot2(*remaining, normal);
		if (into < 0.0)
			*remaining = wwSub2(*remaining, wwScale2(into, normal));
		*contacts += 1;
	}
	return pos;
}

// Discs a sliding circle keeps out of, and whether one cut its move short.
typedef struct wwDiscs
{
	const wwDisc* discs;
	uint32_t count;
	bool blocked;
} wwDiscs;

// Pushes pos out of every disc it entered (to arm's length, as a wall does) and takes the
// part of the remaining move that points into the disc away: the circle slides round it.
// A circle already inside a disc (a unit made on top of it) may move away from it.
static void ww_ResolveDiscs(wwDiscs* d, wwVec2* pos, wwVec2 previous, double radius, wwVec2* remaining)
{
	for (uint32_t i = 0; i < d->count; ++i)
	{
		const wwDisc* c = d->discs + i;
		double reach = c->radius + radius;
		wwVec2 away = { pos->x - c->x, pos->y - c->y };
		double d2 = wwDot2(away, away);
		if (d2 >= reach * reach)
			continue;
		wwVec2 before = { previous.x - c->x, previous.y - c->y };
		if (wwDot2(before, before) < reach * reach && d2 >= wwDot2(before, before))
			continue;
		double len = sqrt(d2);
		if (len == 0.0)
		{
			away = before;
			len = sqrt(wwDot2(away, away));
			if (len == 0.0)
				continue;
		}
		wwVec2 normal = wwScale2(1.0 / len, away);
		*pos = wwMakeVec2(c->x + normal.x * reach, c->y + normal.y * reach);
		double into = wwDot2(*remaining, normal);
		if (into < 0.0)
			*remaining = wwSub2(*remaining, wwScale2(into, normal));
		d->blocked = true;
	}
}

// True when pos is inside a disc and closer to it than previous was.
static bool ww_IntoDisc(const wwDiscs* d, wwVec2 pos, wwVec2 previous, double radius)
{
	for (uint32_t i = 0; i < d->count; ++i)
	{
		const wwDisc* c = d->discs + i;
		double reach = c->radius + radius;
		wwVec2 away = { pos.x - c->x, pos.y - c->y };
		wwVec2 before = { previous.x - c->x, previous.y - c->y };
		double d2 = wwDot2(away, away);
		if (d2 < reach * reach * (1.0 - 1e-12) && d2 < wwDot2(before, before))
			return true;
	}
	return false;
}

// Moves a circle by delta in steps no longer than radius/2, which keeps the center
// from crossing a wall between two resolves; the floor keeps the step count finite
// for tiny radii, and longer moves are truncated rather than allowed to tunnel.
// With discs (the player among units), each sub-step also slides round them; a sub-step
// that would end closer to a disc than arm's length after the walls pushed it back
// (caught between a unit and a wall, or two units) is not taken, and the move ends.
static wwVec2 ww_SlideBody(
	const wwLevel* level, const wwBody* body, wwVec2 start, wwVec2 delta, double radius, wwDiscs* discs, int32_t* contacts)
{
	radius = radius > 0.0 ? radius : 0.0;
	double stepLength = fmax(radius * 0.5, 1.0 / 64.0);
	double length = sqrt(wwDot2(delta, delta));
	double stepCount = ceil(length / stepLength);
	if (stepCount > WW_MAX_SLIDE_STEPS)
	{
		delta = wwScale2(WW_MAX_SLIDE_STEPS * stepLength / length, delta);
		stepCount = WW_MAX_SLIDE_STEPS;
	}
	int32_t steps = stepCount < 1.0 ? 1 : (int32_t)stepCount;
	wwVec2 remaining = delta;
	wwVec2 pos = radius > 0.0 ? ww_Resolve(level, body, start, start, radius, &remaining, contacts) : start;
	for (int32_t i = 0; i < steps; ++i)
	{
		wwVec2 move = wwScale2(1.0 / (double)(steps - i), remaining);
		wwVec2 previous = pos;
		pos = wwAdd2(pos, move);
		remaining = wwSub2(remaining, move);
		if (discs != NULL && discs->count > 0)
			ww_ResolveDiscs(discs, &pos, previous, radius, &remaining);
		if (radius > 0.0)
			pos = ww_Resolve(level, body, pos, previous, radius, &remaining, contacts);
		if (discs != NULL && discs->count > 0 && ww_IntoDisc(discs, pos, previous, radius))
		{
			discs->blocked = true;
			return previous; // pinched: stay where the last free sub-step ended
		}
	}
	return pos;
}

bool wwLevel_Slide(const wwContext* context, wwLevelId id, wwVec2 start, wwVec2 delta, double radius, wwSlideResult* result)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || result == NULL || !isfinite(start.x) || !isfinite(start.y) || !isfinite(delta.x) || !isfinite(delta.y) ||
		!isfinite(radius))
		return false;
	int32_t contacts = 0;
	wwVec2 pos = ww_SlideBody(level, NULL, start, delta, radius, NULL, &contacts);
	result->position = pos;
	result->sector = ww_LocateIndexed(level, pos.x, pos.y);
	result->contacts = contacts;
	return true;
}

wwWalkerDef wwDefaultWalkerDef(void)
{
	wwWalkerDef def;
	def.radius = 16.0;
	def.height = 56.0;
	def.stepHeight = 24.0;
	def.gravity = 1225.0;
	return def;
}

static bool ww_WalkerDefValid(const wwWalkerDef* def)
{
	return def != NULL && isfinite(def->radius) && def->radius >= 0.0 && isfinite(def->height) && def->height > 0.0 &&
		isfinite(def->stepHeight) && def->stepHeight >= 0.0 && isfinite(def->gravity) && def->gravity >= 0.0;
}

bool wwLevel_Walk(const wwContext* context, wwLevelId id, const wwWalkerDef* def, wwWalkerState* state, wwVec2 move, double dt)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || state == NULL || !ww_WalkerDefValid(def) || !isfinite(move.x) || !isfinite(move.y) || !isfinite(dt) ||
		dt < 0.0 || !isfinite(state->position.x) || !isfinite(state->position.y) || !isfinite(state->feet) ||
		!isfinite(state->verticalSpeed))
		return false;
	ww_Walk(level, NULL, def, state, move, dt, NULL, 0, NULL);
	return true;
}

void ww_Walk(const wwLevel* level, const wwHeights* heights, const wwWalkerDef* def, wwWalkerState* state, wwVec2 move, double dt,
	const wwDisc* discs, uint32_t discCount, bool* blocked)
{
	int32_t here = ww_LocateIndexed(level, state->position.x, state->position.y);
	if (here < 0)
	{
		// Outside every sector (dropped in the void, or the level was edited under
		// it): nothing to stand on or collide with, so the walker does not move.
		state->sector = -1;
		state->onGround = false;
		return;
	}
	wwBody body = { state->feet, def->height, def->stepHeight, heights };
	int32_t contacts = 0;
	wwDiscs others = { discs, discCount, false };
	wwVec2 next = ww_SlideBody(level, &body, state->position, move, def->radius, &others, &contacts);
	if (blocked != NULL)
		*blocked = others.blocked;
	int32_t there = ww_LocateIndexed(level, next.x, next.y);
	if (there < 0)
	{
		next = state->position; // the walls should prevent this; never step into the void
		there = here;
	}
	double floor = ww_FloorOf(level, heights, there), ceiling = ww_CeilingOf(level, heights, there);
	double feet = state->feet, speed = state->verticalSpeed;
	if (feet <= floor)
	{
		feet = floor; // stepped up (at most stepHeight: higher floors were walls)
		speed = 0.0;
	}
	else
	{
		speed -= def->gravity * dt;
		feet += speed * dt;
		if (feet <= floor)
		{
			feet = floor;
			speed = 0.0;
		}
	}
	if (feet + def->height > ceiling)
	{
		feet = fmax(floor, ceiling - def->height); // a lowered ceiling pushes the walker down
		speed = fmin(speed, 0.0);
	}
	state->position = next;
	state->feet = feet;
	state->verticalSpeed = speed;
	state->sector = there;
	state->onGround = feet <= floor;
	state->contacts = contacts;
}
