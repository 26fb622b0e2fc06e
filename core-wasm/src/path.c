// Pathfinding across sectors: a navigation graph whose nodes are portals (shared
// edges that are not blocking), A* over portal midpoints that skips portals too
// narrow for the unit's diameter, floors more than a step apart and openings lower
// than the unit, then string pulling through the portal segments (the funnel
// algorithm). Requests queue in order and share a per-tick expansion budget.
#include "world_core.h"

#include <math.h>

// Sector interior lies to the left of its edges when its loops wind counter-clockwise.
static bool ww_LeftIsInside(const wwLevel* level, uint32_t s)
{
	const wwSector* sec = level->sectors + s;
	int64_t sum = 0;
	for (uint32_t k = 0; k < sec->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + sec->firstEdge + k;
		sum += (int64_t)e->ax * e->by - (int64_t)e->bx * e->ay;
	}
	return sum >= 0;
}

void ww_DestroyNavGraph(wwWorld* w)
{
	wwNavGraph* g = &w->nav;
	ww_Free(w->context, g->portals);
	ww_Free(w->context, g->sectorFirst);
	ww_Free(w->context, g->sectorPortals);
	ww_Free(w->context, g->g);
	ww_Free(w->context, g->parent);
	ww_Free(w->context, g->heap);
	ww_Free(w->context, g->heapPos);
	ww_Free(w->context, g->visit);
	memset(g, 0, sizeof(*g));
}

// One node per portal edge seen from the lower-numbered sector; an edge whose twin is
// missing (one-sided neighbour data) still gets a node from the side that has it.
bool ww_BuildNavGraph(wwWorld* w, const wwLevel* level)
{
	wwNavGraph* g = &w->nav;
	memset(g, 0, sizeof(*g));
	uint32_t S = level->sectorCount;
	uint32_t count = 0;
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		const wwEdge* ed = level->edges + e;
		if (ed->neighbor >= 0 && ed->neighbor != ed->sector)
			count++;
	}
	g->sectorCount = S;
	g->portals = ww_Alloc(w->context, sizeof(wwNavPortal) * (count + 1));
	g->sectorFirst = ww_Alloc(w->context, sizeof(uint32_t) * (S + 2));
	g->sectorPortals = ww_Alloc(w->context, sizeof(uint32_t) * (2 * count + 1));
	if (!g->portals || !g->sectorFirst || !g->sectorPortals)
		return false;
	// Keep the lower sector's copy of each shared edge; keep the higher's only if no twin exists.
	uint32_t n = 0;
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		const wwEdge* ed = level->edges + e;
		if (ed->neighbor < 0 || ed->neighbor == ed->sector)
			continue;
		if (ed->sector > ed->neighbor)
		{
			bool twin = false;
			const wwSector* ns = level->sectors + ed->neighbor;
			for (uint32_t k = 0; k < ns->edgeCount && !twin; ++k)
			{
				const wwEdge* t = level->edges + ns->firstEdge + k;
				twin = t->neighbor == ed->sector && t->ax == ed->bx && t->ay == ed->by && t->bx == ed->ax && t->by == ed->ay;
			}
			if (twin)
				continue;
		}
		wwNavPortal* p = g->portals + n++;
		bool left = ww_LeftIsInside(level, (uint32_t)ed->sector);
		p->ax = ed->ax;
		p->ay = ed->ay;
		p->bx = ed->bx;
		p->by = ed->by;
		p->s0 = left ? ed->sector : ed->neighbor;
		p->s1 = left ? ed->neighbor : ed->sector;
		p->mx = 0.5 * (p->ax + p->bx);
		p->my = 0.5 * (p->ay + p->by);
		p->width = sqrt((p->bx - p->ax) * (p->bx - p->ax) + (p->by - p->ay) * (p->by - p->ay));
		p->blocking = ed->isWall;
	}
	g->portalCount = n;
	memset(g->sectorFirst, 0, sizeof(uint32_t) * (S + 2));
	for (uint32_t i = 0; i < n; ++i)
	{
		g->sectorFirst[g->portals[i].s0 + 1] += 1;
		g->sectorFirst[g->portals[i].s1 + 1] += 1;
	}
	for (uint32_t s = 0; s < S; ++s)
		g->sectorFirst[s + 1] += g->sectorFirst[s];
	uint32_t* cursor = ww_Alloc(w->context, sizeof(uint32_t) * (S + 1));
	if (!cursor)
		return false;
	memcpy(cursor, g->sectorFirst, sizeof(uint32_t) * (S + 1));
	for (uint32_t i = 0; i < n; ++i)
	{
		g->sectorPortals[cursor[g->portals[i].s0]++] = i;
		g->sectorPortals[cursor[g->portals[i].s1]++] = i;
	}
	ww_Free(w->context, cursor);
	g->g = ww_Alloc(w->context, sizeof(double) * (n + 1));
	g->parent = ww_Alloc(w->context, sizeof(uint32_t) * (n + 1));
	g->heap = ww_Alloc(w->context, sizeof(uint32_t) * (n + 2));
	g->heapPos = ww_Alloc(w->context, sizeof(uint32_t) * (n + 1));
	g->visit = ww_Alloc(w->context, sizeof(uint32_t) * (n + 1));
	if (!g->g || !g->parent || !g->heap || !g->heapPos || !g->visit)
		return false;
	memset(g->visit, 0, sizeof(uint32_t) * (n + 1));
	return true;
}

// Can a body cross portal p into sector `to` from sector `from`?
// The heights are the world's (a closed door closes its portals, a raised lift opens or
// closes its steps).
static bool ww_Passable(const wwLevel* level, const wwHeights* heights, const wwNavPortal* p, int32_t from, int32_t to,
	double radius, double height, double step)
{
	if (p->blocking || p->width < 2.0 * radius)
		return false;
	double floorA = ww_FloorOf(level, heights, from), floorB = ww_FloorOf(level, heights, to);
	if (floorB - floorA > step || floorA - floorB > step)
		return false;
	double ceilingA = ww_CeilingOf(level, heights, from), ceilingB = ww_CeilingOf(level, heights, to);
	double top = ww_Min(ceilingA, ceilingB), bottom = ww_Max(floorA, floorB);
	return top - bottom >= height && ceilingB - floorB >= height;
}

uint64_t ww_SectorPassSignature(const wwWorld* w, const wwLevel* level, int32_t sector, double height, double step)
{
	const wwNavGraph* g = &w->nav;
	if (sector < 0 || (uint32_t)sector >= g->sectorCount)
		return 0;
	uint64_t signature = 0, bit = 0;
	for (uint32_t k = g->sectorFirst[sector]; k < g->sectorFirst[sector + 1]; ++k)
	{
		const wwNavPortal* p = g->portals + g->sectorPortals[k];
		int32_t other = p->s0 == sector ? p->s1 : p->s0;
		bool out = ww_Passable(level, ww_WorldHeights(w), p, sector, other, 0.0, height, step);
		bool in = ww_Passable(level, ww_WorldHeights(w), p, other, sector, 0.0, height, step);
		// Past 32 portals the bits fold over: a flip there may go unnoticed only if another flips with it.
		signature ^= ((uint64_t)out << (bit & 63)) ^ ((uint64_t)in << ((bit + 1) & 63));
		bit += 2;
	}
	return signature;
}

// ---- A* over portals (binary heap keyed by f, ties by portal index) ----

typedef struct wwSearch
{
	wwNavGraph* g;
	double* f;
	uint32_t size;
} wwSearch;

static bool ww_HeapLess(const wwSearch* s, const double* f, uint32_t a, uint32_t b)
{
	(void)s;
	return f[a] < f[b] || (f[a] == f[b] && a < b);
}

static void ww_HeapUp(wwSearch* s, const double* f, uint32_t i)
{
	uint32_t* h = s->g->heap;
	while (i > 0)
	{
		uint32_t parent = (i - 1) / 2;
		if (!ww_HeapLess(s, f, h[i], h[parent]))
			break;
		uint32_t t = h[i];
		h[i] = h[parent];
		h[parent] = t;
		s->g->heapPos[h[i]] = i;
		s->g->heapPos[h[parent]] = parent;
		i = parent;
	}
}

static void ww_HeapDown(wwSearch* s, const double* f, uint32_t i)
{
	uint32_t* h = s->g->heap;
	for (;;)
	{
		uint32_t l = 2 * i + 1, r = l + 1, m = i;
		if (l < s->size && ww_HeapLess(s, f, h[l], h[m]))
			m = l;
		if (r < s->size && ww_HeapLess(s, f, h[r], h[m]))
			m = r;
		if (m == i)
			break;
		uint32_t t = h[i];
		h[i] = h[m];
		h[m] = t;
		s->g->heapPos[h[i]] = i;
		s->g->heapPos[h[m]] = m;
		i = m;
	}
}

static double ww_Dist(double ax, double ay, double bx, double by)
{
	return sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

static double ww_Cross(double ax, double ay, double bx, double by, double cx, double cy)
{
	return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// Funnel (string pulling) through `count` portals given as left/right points.
static uint32_t ww_Funnel(const double* lx, const double* ly, const double* rx, const double* ry, uint32_t count, double sx,
	double sy, double* outX, double* outY, uint32_t capacity)
{
	uint32_t n = 0;
	double ax = sx, ay = sy;
	double flx = lx[0], fly = ly[0], frx = rx[0], fry = ry[0];
	uint32_t li = 0, ri = 0;
	for (uint32_t i = 1; i < count && n < capacity; ++i)
	{
		// Right side: tighten when the new right point is inside the funnel.
		if (ww_Cross(ax, ay, frx, fry, rx[i], ry[i]) >= 0.0)
		{
			if ((ax == frx && ay == fry) || ww_Cross(ax, ay, flx, fly, rx[i], ry[i]) < 0.0)
			{
				frx = rx[i];
				fry = ry[i];
				ri = i;
			}
			else
			{
				// Crossed over the left: the left point is a corner.
				outX[n] = flx;
				outY[n] = fly;
				n++;
				ax = flx;
				ay = fly;
				i = li;
				flx = frx = ax;
				fly = fry = ay;
				ri = li;
				continue;
			}
		}
		if (ww_Cross(ax, ay, flx, fly, lx[i], ly[i]) <= 0.0)
		{
			if ((ax == flx && ay == fly) || ww_Cross(ax, ay, frx, fry, lx[i], ly[i]) > 0.0)
			{
				flx = lx[i];
				fly = ly[i];
				li = i;
			}
			else
			{
				outX[n] = frx;
				outY[n] = fry;
				n++;
				ax = frx;
				ay = fry;
				i = ri;
				flx = frx = ax;
				fly = fry = ay;
				li = ri;
				continue;
			}
		}
	}
	return n;
}

#define WW_MAX_FUNNEL 1024

bool ww_FindPath(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, double radius, double height, double step,
	double* cornerX, double* cornerY, uint32_t* cornerCount, bool* partial, uint64_t* sectorMask, uint32_t* expanded,
	double minPortalWidth, uint32_t* narrowCorner)
{
	wwNavGraph* g = &w->nav;
	*expanded = 1;
	*partial = false;
	*cornerCount = 0;
	if (narrowCorner)
		*narrowCorner = WW_NO_INDEX;
	int32_t ss = ww_LocateIndexed(level, start.x, start.y);
	int32_t gs = ww_LocateIndexed(level, goal.x, goal.y);
	if (ss < 0 || gs < 0)
		return false;
	*sectorMask = (1ull << (ss & 63)) | (1ull << (gs & 63));
	if (ss == gs)
	{
		cornerX[0] = goal.x;
		cornerY[0] = goal.y;
		*cornerCount = 1;
		return true;
	}
	// Search: g[p] = cost to reach portal p's midpoint; parent[p] = previous portal (or none).
	g->stamp += 1;
	if (g->stamp == 0)
	{
		memset(g->visit, 0, sizeof(uint32_t) * (g->portalCount + 1));
		g->stamp = 1;
	}
	double* f = ww_Alloc(w->context, sizeof(double) * (g->portalCount + 1));
	uint8_t* closed = ww_Alloc(w->context, g->portalCount + 1);
	int32_t* into = ww_Alloc(w->context, sizeof(int32_t) * (g->portalCount + 1)); // sector entered through p
	if (!f || !closed || !into)
	{
		ww_Free(w->context, f);
		ww_Free(w->context, closed);
		ww_Free(w->context, into);
		return false;
	}
	wwSearch s = { g, f, 0 };
	for (uint32_t k = g->sectorFirst[ss]; k < g->sectorFirst[ss + 1]; ++k)
	{
		uint32_t p = g->sectorPortals[k];
		const wwNavPortal* np = g->portals + p;
		int32_t to = np->s0 == ss ? np->s1 : np->s0;
		if (!ww_Passable(level, ww_WorldHeights(w), np, ss, to, radius, height, step))
			continue;
		if (g->visit[p] == g->stamp)
			continue;
		g->visit[p] = g->stamp;
		closed[p] = 0;
		g->g[p] = ww_Dist(start.x, start.y, np->mx, np->my);
		f[p] = g->g[p] + ww_Dist(np->mx, np->my, goal.x, goal.y);
		g->parent[p] = WW_NO_INDEX;
		into[p] = to;
		g->heap[s.size] = p;
		g->heapPos[p] = s.size;
		s.size++;
		ww_HeapUp(&s, f, s.size - 1);
	}
	uint32_t best = WW_NO_INDEX;
	double bestCost = INFINITY;
	uint32_t expansions = 0;
	while (s.size > 0)
	{
		uint32_t p = g->heap[0];
		if (f[p] >= bestCost)
			break;
		s.size--;
		if (s.size > 0)
		{
			g->heap[0] = g->heap[s.size];
			g->heapPos[g->heap[0]] = 0;
			ww_HeapDown(&s, f, 0);
		}
		closed[p] = 1;
		expansions++;
		const wwNavPortal* np = g->portals + p;
		int32_t t = into[p];
		if (t == gs)
		{
			double cost = g->g[p] + ww_Dist(np->mx, np->my, goal.x, goal.y);
			if (cost < bestCost)
			{
				bestCost = cost;
				best = p;
			}
			continue;
		}
		for (uint32_t k = g->sectorFirst[t]; k < g->sectorFirst[t + 1]; ++k)
		{
			uint32_t q = g->sectorPortals[k];
			if (q == p)
				continue;
			const wwNavPortal* nq = g->portals + q;
			int32_t to = nq->s0 == t ? nq->s1 : nq->s0;
			if (!ww_Passable(level, ww_WorldHeights(w), nq, t, to, radius, height, step))
				continue;
			double cost = g->g[p] + ww_Dist(np->mx, np->my, nq->mx, nq->my);
			if (g->visit[q] == g->stamp)
			{
				if (closed[q] || cost >= g->g[q])
					continue;
				g->g[q] = cost;
				f[q] = cost + ww_Dist(nq->mx, nq->my, goal.x, goal.y);
				g->parent[q] = p;
				into[q] = to;
				ww_HeapUp(&s, f, g->heapPos[q]);
				continue;
			}
			g->visit[q] = g->stamp;
			closed[q] = 0;
			g->g[q] = cost;
			f[q] = cost + ww_Dist(nq->mx, nq->my, goal.x, goal.y);
			g->parent[q] = p;
			into[q] = to;
			g->heap[s.size] = q;
			g->heapPos[q] = s.size;
			s.size++;
			ww_HeapUp(&s, f, s.size - 1);
		}
	}
	*expanded = expansions > 0 ? expansions : 1;
	bool found = best != WW_NO_INDEX;
	if (found)
	{
		// Portal chain from start to goal.
		uint32_t chain[WW_MAX_FUNNEL];
		uint32_t len = 0;
		for (uint32_t p = best; p != WW_NO_INDEX && len < WW_MAX_FUNNEL; p = g->parent[p])
			chain[len++] = p;
		// Portals as left/right in travel order, shrunk by the radius; start and goal close the funnel.
		double* lx = ww_Alloc(w->context, sizeof(double) * 4 * (len + 2));
		if (lx == NULL)
		{
			ww_Free(w->context, f);
			ww_Free(w->context, closed);
			ww_Free(w->context, into);
			return false;
		}
		double* ly = lx + (len + 2);
		double* rx = ly + (len + 2);
		double* ry = rx + (len + 2);
		uint32_t m = 0;
		lx[m] = rx[m] = start.x;
		ly[m] = ry[m] = start.y;
		m++;
		int32_t from = ss;
		uint32_t narrowAt = WW_NO_INDEX;
		for (uint32_t i = len; i-- > 0;)
		{
			const wwNavPortal* np = g->portals + chain[i];
			bool fromLeft = np->s0 == from; // leaving the sector on the left of a->b
			double px0 = fromLeft ? np->bx : np->ax, py0 = fromLeft ? np->by : np->ay; // left
			double px1 = fromLeft ? np->ax : np->bx, py1 = fromLeft ? np->ay : np->by; // right
			double inset = np->width > 2.0 * radius ? radius / np->width : 0.5;
			lx[m] = px0 + (px1 - px0) * inset;
			ly[m] = py0 + (py1 - py0) * inset;
			rx[m] = px1 + (px0 - px1) * inset;
			ry[m] = py1 + (py0 - py1) * inset;
			if (narrowAt == WW_NO_INDEX && np->width < minPortalWidth)
				narrowAt = m;
			m++;
			from = np->s0 == from ? np->s1 : np->s0;
			*sectorMask |= 1ull << (from & 63);
		}
		lx[m] = rx[m] = goal.x;
		ly[m] = ry[m] = goal.y;
		m++;
		double tmpX[WW_MAX_PATH_POINTS], tmpY[WW_MAX_PATH_POINTS];
		uint32_t n = ww_Funnel(lx, ly, rx, ry, m, start.x, start.y, tmpX, tmpY, WW_MAX_PATH_POINTS - 1);
		if (narrowAt != WW_NO_INDEX && narrowCorner)
		{
			// Where the path crosses the narrow portal: mark it by inserting the portal midpoint.
			double mx = 0.5 * (lx[narrowAt] + rx[narrowAt]), my = 0.5 * (ly[narrowAt] + ry[narrowAt]);
			uint32_t at = 0;
			double best2 = INFINITY;
			double px = start.x, py = start.y;
			for (uint32_t k = 0; k <= n; ++k)
			{
				double qx = k < n ? tmpX[k] : goal.x, qy = k < n ? tmpY[k] : goal.y;
				wwVec2 c = wwNearestPointOnSegment(wwMakeVec2(px, py), wwMakeVec2(qx, qy), wwMakeVec2(mx, my));
				double d2 = (c.x - mx) * (c.x - mx) + (c.y - my) * (c.y - my);
				if (d2 < best2)
				{
					best2 = d2;
					at = k;
				}
				px = qx;
				py = qy;
			}
			if (n < WW_MAX_PATH_POINTS - 1)
			{
				for (uint32_t k = n; k > at; --k)
				{
					tmpX[k] = tmpX[k - 1];
					tmpY[k] = tmpY[k - 1];
				}
				tmpX[at] = mx;
				tmpY[at] = my;
				n++;
				*narrowCorner = at;
			}
		}
		for (uint32_t k = 0; k < n; ++k)
		{
			cornerX[k] = tmpX[k];
			cornerY[k] = tmpY[k];
		}
		if (n + 1 <= WW_MAX_PATH_POINTS)
		{
			cornerX[n] = goal.x;
			cornerY[n] = goal.y;
			n++;
		}
		else
			*partial = true;
		*cornerCount = n;
		ww_Free(w->context, lx);
	}
	ww_Free(w->context, f);
	ww_Free(w->context, closed);
	ww_Free(w->context, into);
	return found;
}

// Serve queued requests in order until this tick's expansion budget is spent. A
// request is solved whole once started (so a snapshot never holds half a search).
void ww_ServicePaths(wwWorld* w, const wwLevel* level)
{
	uint32_t budget = w->pathBudget;
	while (w->s.requestCount > 0 && budget > 0)
	{
		wwPathRequest r = w->requests[w->s.requestHead];
		w->s.requestHead = (w->s.requestHead + 1) % w->requestCapacity;
		w->s.requestCount -= 1;
		uint32_t expanded = 1;
		if (r.unit & 0x80000000u)
		{
			uint32_t gi = r.unit & 0x7fffffffu;
			if (gi < w->s.groupCount && w->groups[gi].alive && w->groups[gi].pathPending)
				ww_GroupPathReady(w, gi, level, &expanded);
		}
		else if (r.unit < w->s.unitCount)
		{
			wwUnit* u = w->units + r.unit;
			wwUnitPath* p = w->paths + r.unit;
			if (u->alive && u->orderSerial == r.serial && u->state == WW_UNIT_WAITING_FOR_PATH && p->orderCount > 0)
			{
				bool partial;
				wwVec2 goal = wwMakeVec2(p->orderX[p->orderIndex], p->orderY[p->orderIndex]);
				double cx[WW_MAX_PATH_POINTS], cy[WW_MAX_PATH_POINTS];
				bool ok = ww_FindPath(w, level, wwMakeVec2(u->x, u->y), goal, u->hard, u->height, u->stepHeight, cx, cy,
					&p->cornerCount, &partial, &p->sectorMask, &expanded, 0.0, NULL);
				for (uint32_t k = 0; k < p->cornerCount; ++k)
					p->corners[k] = wwMakeVec2(cx[k], cy[k]);
				p->cornerIndex = 0;
				u->pathPartial = (uint8_t)partial;
				u->state = ok ? WW_UNIT_MOVING : WW_UNIT_PATH_FAILED;
				u->predDirty = 1;
				w->counters.pathsSolved += 1;
			}
		}
		w->counters.nodesExpanded += expanded;
		budget = expanded >= budget ? 0 : budget - expanded;
	}
}
