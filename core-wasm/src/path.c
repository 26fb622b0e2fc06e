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

// The portal arrays and the A* scratch (the mesh is kept: a rebuild reuses its triangles).
static void ww_FreePortals(wwWorld* w)
{
	wwNavGraph* g = &w->nav;
	ww_Free(w->context, g->portals);
	ww_Free(w->context, g->sectorFirst);
	ww_Free(w->context, g->sectorPortals);
	ww_Free(w->context, g->links);
	ww_Free(w->context, g->edgePortal);
	ww_Free(w->context, g->node);
	ww_Free(w->context, g->heap);
	ww_FreePortalLandmarks(w->context, g);
	wwNavMesh mesh = g->mesh;
	memset(g, 0, sizeof(*g));
	g->mesh = mesh;
}

#define WW_TWIN_MARK 0x80000000u

void ww_DestroyNavGraph(wwWorld* w)
{
	ww_FreePortals(w);
	ww_DestroyNavMesh(w->context, &w->nav.mesh);
}

static uint64_t ww_EdgeKey(int32_t ax, int32_t ay, int32_t bx, int32_t by)
{
	uint64_t k = ((uint64_t)(uint32_t)ax * 0x9e3779b1u) ^ ((uint64_t)(uint32_t)ay * 0x85ebca77u) ^
		((uint64_t)(uint32_t)bx * 0xc2b2ae3du) ^ ((uint64_t)(uint32_t)by * 0x27d4eb2fu);
	return k ^ (k >> 29);
}

// Per edge of a sector above its neighbour: the neighbour's twin edge (the same segment
// reversed, pointing back), its first in the neighbour's edge order; WW_NO_INDEX none.
// One hash table of the `count` portal edges by their end points: O(E), where scanning
// the neighbour's edges was O(E x edges per sector). NULL when out of memory.
static uint32_t* ww_FindTwinEdges(wwContext* context, const wwLevel* level, uint32_t count)
{
	uint32_t* twins = ww_Alloc(context, sizeof(uint32_t) * (level->edgeCount + 1));
	uint32_t size = 16;
	while (size < 2 * count)
		size *= 2;
	uint32_t* table = ww_Alloc(context, sizeof(uint32_t) * size);
	if (twins == NULL || table == NULL)
	{
		ww_Free(context, twins);
		ww_Free(context, table);
		return NULL;
	}
	memset(twins, 0xff, sizeof(uint32_t) * (level->edgeCount + 1));
	memset(table, 0xff, sizeof(uint32_t) * size);
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		const wwEdge* ed = level->edges + e;
		if (ed->neighbor < 0 || ed->neighbor == ed->sector || ed->sector > ed->neighbor)
			continue;
		uint32_t i = (uint32_t)ww_EdgeKey(ed->ax, ed->ay, ed->bx, ed->by) & (size - 1);
		while (table[i] != WW_NO_INDEX)
			i = (i + 1) & (size - 1);
		table[i] = e;
	}
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		const wwEdge* ed = level->edges + e;
		if (ed->neighbor < 0 || ed->neighbor == ed->sector || ed->sector < ed->neighbor)
			continue;
		uint32_t best = WW_NO_INDEX;
		for (uint32_t i = (uint32_t)ww_EdgeKey(ed->bx, ed->by, ed->ax, ed->ay) & (size - 1); table[i] != WW_NO_INDEX;
			i = (i + 1) & (size - 1))
		{
			const wwEdge* t = level->edges + table[i];
			if (t->sector == ed->neighbor && t->neighbor == ed->sector && t->ax == ed->bx && t->ay == ed->by && t->bx == ed->ax &&
				t->by == ed->ay && table[i] < best)
				best = table[i];
		}
		twins[e] = best;
	}
	ww_Free(context, table);
	return twins;
}

// One node per portal edge seen from the lower-numbered sector; an edge whose twin is
// missing (one-sided neighbour data) still gets a node from the side that has it.
bool ww_BuildNavGraph(wwWorld* w, const wwLevel* level)
{
	wwNavGraph* g = &w->nav;
	ww_FreePortals(w);
	if (!ww_PatchNavMesh(w->context, &g->mesh, level))
	{
		wwNavMesh mesh;
		bool meshed = ww_BuildNavMesh(w->context, &mesh, &g->mesh, level);
		ww_DestroyNavMesh(w->context, &g->mesh);
		if (!meshed)
			return false;
		g->mesh = mesh;
	}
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
	g->edgePortal = ww_Alloc(w->context, sizeof(uint32_t) * (level->edgeCount + 1));
	if (!g->portals || !g->sectorFirst || !g->sectorPortals || !g->edgePortal)
		return false;
	memset(g->edgePortal, 0xff, sizeof(uint32_t) * (level->edgeCount + 1));
	uint32_t* twins = ww_FindTwinEdges(w->context, level, count);
	uint8_t* left = ww_Alloc(w->context, S + 1); // per sector: its inside is left of its edges
	if (twins == NULL || left == NULL)
	{
		ww_Free(w->context, twins);
		ww_Free(w->context, left);
		return false;
	}
	for (uint32_t s = 0; s < S; ++s)
		left[s] = ww_LeftIsInside(level, s);
	// Keep the lower sector's copy of each shared edge; keep the higher's only if no twin exists.
	uint32_t n = 0;
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		const wwEdge* ed = level->edges + e;
		if (ed->neighbor < 0 || ed->neighbor == ed->sector)
			continue;
		if (ed->sector > ed->neighbor && twins[e] != WW_NO_INDEX)
		{
			g->edgePortal[e] = WW_TWIN_MARK | twins[e]; // resolved below, once the twin has its portal
			continue;
		}
		g->edgePortal[e] = n;
		wwNavPortal* p = g->portals + n++;
		bool inLeft = left[ed->sector];
		p->ax = ed->ax;
		p->ay = ed->ay;
		p->bx = ed->bx;
		p->by = ed->by;
		p->s0 = inLeft ? ed->sector : ed->neighbor;
		p->s1 = inLeft ? ed->neighbor : ed->sector;
		p->mx = 0.5 * (p->ax + p->bx);
		p->my = 0.5 * (p->ay + p->by);
		p->width = sqrt((p->bx - p->ax) * (p->bx - p->ax) + (p->by - p->ay) * (p->by - p->ay));
		p->blocking = ed->isWall;
	}
	g->portalCount = n;
	ww_Free(w->context, twins);
	ww_Free(w->context, left);
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		if (g->edgePortal[e] != WW_NO_INDEX && (g->edgePortal[e] & WW_TWIN_MARK))
			g->edgePortal[e] = g->edgePortal[g->edgePortal[e] & ~WW_TWIN_MARK];
	}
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
	g->links = ww_Alloc(w->context, sizeof(wwNavLink) * (2 * n + 1));
	g->node = ww_Alloc(w->context, sizeof(wwNavPortalNode) * (n + 1));
	g->heap = ww_Alloc(w->context, sizeof(wwNavOpen) * (n + 2));
	if (!g->links || !g->node || !g->heap)
		return false;
	memset(g->node, 0, sizeof(wwNavPortalNode) * (n + 1));
	for (uint32_t s = 0; s < S; ++s)
		for (uint32_t k = g->sectorFirst[s]; k < g->sectorFirst[s + 1]; ++k)
		{
			const wwNavPortal* p = g->portals + g->sectorPortals[k];
			bool leavesS0 = p->s0 == (int32_t)s;
			g->links[k] = (wwNavLink){ p->mx, p->my, g->sectorPortals[k], leavesS0 ? p->s1 : p->s0, leavesS0 ? 1 : 2, { 0 } };
		}
	return true;
}

// Can a body cross portal p into sector `to` from sector `from`?
// The heights are the world's (a closed door closes its portals, a raised lift opens or
// closes its steps).
bool ww_Passable(const wwLevel* level, const wwHeights* heights, const wwNavPortal* p, int32_t from, int32_t to, double radius,
	double height, double step)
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

// The heap holds (f, portal) pairs, so a comparison reads the two entries it compares; a
// sift moves the hole and writes the entry once where it lands. (The triangle search's
// open list, below, orders its (f, triangle) pairs the same way.)
static bool ww_OpenLess(wwNavOpen a, wwNavOpen b)
{
	return a.f < b.f || (a.f == b.f && a.tri < b.tri);
}

// The lesser child of i (size > 2 i + 1), picked without a branch: which child wins is a
// coin toss the branch predictor loses half the time, while whether the entry sinks on is
// mostly yes (it came from the bottom), so the loops below predict well.
static uint32_t ww_LesserChild(const wwNavOpen* heap, uint32_t size, uint32_t i)
{
	uint32_t l = 2 * i + 1, r = l + 1;
	uint32_t rc = r < size ? r : l; // no right child: compare the left with itself (not less)
	wwNavOpen a = heap[rc], b = heap[l];
	uint32_t rightLess = (uint32_t)(a.f < b.f) | ((uint32_t)(a.f == b.f) & (uint32_t)(a.tri < b.tri));
	return l + rightLess;
}

static void ww_HeapUp(wwNavGraph* g, uint32_t i)
{
	wwNavOpen x = g->heap[i];
	while (i > 0)
	{
		uint32_t parent = (i - 1) / 2;
		if (!ww_OpenLess(x, g->heap[parent]))
			break;
		g->heap[i] = g->heap[parent];
		g->node[g->heap[i].tri].heapPos = i;
		i = parent;
	}
	g->heap[i] = x;
	g->node[x.tri].heapPos = i;
}

static void ww_HeapDown(wwNavGraph* g, uint32_t size, uint32_t i)
{
	wwNavOpen x = g->heap[i];
	while (2 * i + 1 < size)
	{
		uint32_t best = ww_LesserChild(g->heap, size, i);
		if (!ww_OpenLess(g->heap[best], x))
			break;
		g->heap[i] = g->heap[best];
		g->node[g->heap[i].tri].heapPos = i;
		i = best;
	}
	g->heap[i] = x;
	g->node[x.tri].heapPos = i;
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
	double sy, double* outX, double* outY, uint32_t capacity, bool* cut)
{
	uint32_t n = 0;
	*cut = false;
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
				*cut = n == capacity;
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
				*cut = n == capacity;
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

// Corners from the funnel through m left/right portal points (the first is the start, the
// last the goal), the goal appended; a narrow portal's middle inserted as a corner (groups
// break there), its index in *narrowCorner.
static void ww_PullString(const double* lx, const double* ly, const double* rx, const double* ry, uint32_t m, wwVec2 start,
	wwVec2 goal, uint32_t narrowAt, double* cornerX, double* cornerY, uint32_t* cornerCount, bool* partial,
	uint32_t* narrowCorner)
{
	double tmpX[WW_MAX_PATH_POINTS], tmpY[WW_MAX_PATH_POINTS];
	bool cut;
	uint32_t n = ww_Funnel(lx, ly, rx, ry, m, start.x, start.y, tmpX, tmpY, WW_MAX_PATH_POINTS - 1, &cut);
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
	if (n + 1 <= WW_MAX_PATH_POINTS && !cut)
	{
		cornerX[n] = goal.x;
		cornerY[n] = goal.y;
		n++;
	}
	else
		*partial = true;
	*cornerCount = n;
}

// Adds a sector to the corridor the mesh search keeps to first.
static void ww_MarkCorridor(wwNavMesh* mesh, int32_t sector)
{
	if (mesh->sectorMark[sector] != mesh->corridor)
	{
		mesh->sectorMark[sector] = mesh->corridor;
		mesh->corridorList[mesh->corridorCount++] = (uint32_t)sector;
	}
}

// What the portal landmarks bound the cost left with, for one goal: per landmark the least of
// (its distance to a portal of the goal's sector + that portal's midpoint to the goal) and the
// most of (its distance - the same); from a portal at distance d from landmark l the cost
// left is at least lo[l] - d and d - hi[l] (triangle inequality).
typedef struct wwPortalGoal
{
	double lo[WW_NAV_LANDMARKS], hi[WW_NAV_LANDMARKS];
	const double* d; // the table; NULL: the straight distance alone
} wwPortalGoal;

static void ww_PortalGoalOf(const wwNavGraph* g, const double* table, int32_t gs, wwVec2 goal, wwPortalGoal* pg)
{
	pg->d = table;
	for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l)
	{
		pg->lo[l] = INFINITY;
		pg->hi[l] = -INFINITY;
	}
	for (uint32_t k = g->sectorFirst[gs]; table != NULL && k < g->sectorFirst[gs + 1]; ++k)
	{
		const wwNavLink* link = g->links + k;
		double e = ww_Dist(link->mx, link->my, goal.x, goal.y);
		const double* d = table + (size_t)link->portal * WW_NAV_LANDMARKS;
		for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l)
		{
			if (isinf(d[l]))
				continue;
			pg->lo[l] = d[l] + e < pg->lo[l] ? d[l] + e : pg->lo[l];
			pg->hi[l] = d[l] - e > pg->hi[l] ? d[l] - e : pg->hi[l];
		}
	}
	for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l)
		if (isinf(pg->lo[l]))
		{
			pg->lo[l] = -INFINITY; // no portal of the goal's sector reached: both bounds below any h
			pg->hi[l] = INFINITY;
		}
}

// A lower bound of the cost on from portal q (midpoint (mx, my)) to the goal: the straight
// distance, raised by the landmarks that reach both q and the goal's sector.
static double ww_PortalBound(const wwPortalGoal* pg, uint32_t q, double mx, double my, wwVec2 goal)
{
	double h = ww_Dist(mx, my, goal.x, goal.y);
	if (pg->d == NULL)
		return h;
	const double* d = pg->d + (size_t)q * WW_NAV_LANDMARKS;
	for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l) // a fixed count: unrolled, selects, no branches
	{
		double b0 = pg->lo[l] - d[l], b1 = d[l] - pg->hi[l];
		double b = b0 > b1 ? b0 : b1;
		b = isinf(d[l]) ? -INFINITY : b; // not joined to that landmark
		h = b > h ? b : h;
	}
	return h;
}

// The path over the portal graph: A* over portal midpoints, string-pulled through the
// portals (straight inside each sector).
static bool ww_PortalPath(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, double radius, double height, double step,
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
	wwNavMesh* mesh = &g->mesh;
	if (mesh->sectorMark != NULL)
	{
		if (++mesh->corridor == 0)
		{
			memset(mesh->sectorMark, 0, sizeof(uint32_t) * (mesh->sectorCount + 1));
			mesh->corridor = 1;
		}
		mesh->corridorCount = 0;
		ww_MarkCorridor(mesh, ss);
		ww_MarkCorridor(mesh, gs);
	}
	if (ss == gs)
	{
		cornerX[0] = goal.x;
		cornerY[0] = goal.y;
		*cornerCount = 1;
		return true;
	}
	// Search: node[p].g = cost to reach portal p's midpoint; .parent = previous portal (or none).
	g->stamp += 1;
	if (g->stamp == 0)
	{
		memset(g->node, 0, sizeof(wwNavPortalNode) * (g->portalCount + 1));
		g->stamp = 1;
	}
	const uint32_t stamp = g->stamp;
	const wwHeights* heights = ww_WorldHeights(w);
	wwNavPortalNode* node = g->node;
	wwPortalGoal bound;
	ww_PortalGoalOf(g, ww_PortalLandmarksFor(w, level, radius, height, step), gs, goal, &bound);
	uint32_t size = 0;
	for (uint32_t k = g->sectorFirst[ss]; k < g->sectorFirst[ss + 1]; ++k)
	{
		const wwNavLink* link = g->links + k;
		uint32_t p = link->portal;
		wwNavPortalNode* pn = node + p;
		if (!ww_Passable(level, heights, g->portals + p, ss, link->to, radius, height, step))
			continue;
		if (pn->visit == stamp)
			continue;
		pn->visit = stamp;
		pn->closed = 0;
		pn->g = ww_Dist(start.x, start.y, link->mx, link->my);
		pn->parent = WW_NO_INDEX;
		pn->into = link->to;
		g->heap[size] = (wwNavOpen){ pn->g + ww_PortalBound(&bound, p, link->mx, link->my, goal), p };
		ww_HeapUp(g, size++);
	}
	uint32_t best = WW_NO_INDEX;
	double bestCost = INFINITY;
	uint32_t expansions = 0;
	while (size > 0)
	{
		uint32_t p = g->heap[0].tri;
		if (g->heap[0].f >= bestCost)
			break;
		if (--size > 0)
		{
			g->heap[0] = g->heap[size];
			ww_HeapDown(g, size, 0);
		}
		wwNavPortalNode* pn = node + p;
		pn->closed = 1;
		expansions++;
		const wwNavPortal* np = g->portals + p;
		int32_t t = pn->into;
		double gp = pn->g, pmx = np->mx, pmy = np->my;
		if (t == gs)
		{
			double cost = gp + ww_Dist(pmx, pmy, goal.x, goal.y);
			if (cost < bestCost)
			{
				bestCost = cost;
				best = p;
			}
			continue;
		}
		for (uint32_t k = g->sectorFirst[t], end = g->sectorFirst[t + 1]; k < end; ++k)
		{
			const wwNavLink* link = g->links + k;
			uint32_t q = link->portal;
			if (q == p)
				continue;
			wwNavPortalNode* qn = node + q;
			bool seen = qn->visit == stamp;
			if (seen && qn->closed)
				continue;
			bool asked = qn->refusedStamp == stamp;
			if (asked && (qn->refused & link->way))
				continue; // refused this way already in this search
			double cost = gp + ww_Dist(pmx, pmy, link->mx, link->my);
			if (seen && cost >= qn->g)
				continue;
			// Passability last: most portals met are already settled or no better this way.
			if (!ww_Passable(level, heights, g->portals + q, t, link->to, radius, height, step))
			{
				qn->refused = (uint8_t)((asked ? qn->refused : 0) | link->way);
				qn->refusedStamp = stamp;
				continue;
			}
			uint32_t at = seen ? qn->heapPos : size++;
			if (!seen)
			{
				qn->visit = stamp;
				qn->closed = 0;
			}
			qn->g = cost;
			qn->parent = p;
			qn->into = link->to;
			g->heap[at] = (wwNavOpen){ cost + ww_PortalBound(&bound, q, link->mx, link->my, goal), q };
			ww_HeapUp(g, at); // a lower cost, the same bound: f only falls
		}
	}
	*expanded = expansions > 0 ? expansions : 1;
	bool found = best != WW_NO_INDEX;
	if (found)
	{
		// Portal chain from start to goal.
		uint32_t chain[WW_MAX_FUNNEL];
		uint32_t len = 0;
		for (uint32_t p = best; p != WW_NO_INDEX && len < WW_MAX_FUNNEL; p = node[p].parent)
			chain[len++] = p;
		// Portals as left/right in travel order, shrunk by the radius; start and goal close the funnel.
		double* lx = ww_Alloc(w->context, sizeof(double) * 4 * (len + 2));
		if (lx == NULL)
			return false;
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
			if (mesh->sectorMark != NULL)
				ww_MarkCorridor(mesh, from);
			*sectorMask |= 1ull << (from & 63);
		}
		lx[m] = rx[m] = goal.x;
		ly[m] = ry[m] = goal.y;
		m++;
		ww_PullString(lx, ly, rx, ry, m, start, goal, narrowAt, cornerX, cornerY, cornerCount, partial, narrowCorner);
		ww_Free(w->context, lx);
	}
	return found;
}

// ---- paths inside sectors: A* over the navmesh's triangles ----

// The room a body has in a triangle (a wwNavLandmarks fit byte): bit k (0..2) side k, when it
// is a cut, does not join two corners closer than the diameter that block the body; bit 3 + k
// a turn round corner k keeps the diameter from the side opposite it, when both block it.
// A corner blocks a body when an edge of its sector ending there does (a wall, or a portal
// into a sector it cannot stand in: a floor too high to step on, an opening too low), so
// the gap between two raised floors narrower than the unit is no way through.
#define WW_FIT_ALL 0x3fu

// The fit of walls alone (the level's blocking edges), for any body of that radius: what is
// used when no table could be made (out of memory).
static uint8_t ww_WallFit(const wwNavTri* t, double radius)
{
	uint8_t bits = 0;
	for (uint32_t k = 0; k < 3; ++k)
	{
		bits |= (uint8_t)(t->cutClear2[k] >= 4.0 * radius * radius ? 1u << k : 0u);
		bits |= (uint8_t)(t->turnClear2[k] >= 4.0 * radius * radius ? 1u << (3 + k) : 0u);
	}
	return bits;
}

static uint8_t ww_FitOf(const wwNavLandmarks* table, const wwNavMesh* m, uint32_t t, double radius)
{
	if (radius <= 0.0)
		return WW_FIT_ALL;
	return table != NULL ? table->fit[t] : ww_WallFit(m->tris + t, radius);
}

// Can a body cross triangle side k of t (into the triangle beyond)? Cuts where the body has
// room (`fit`, t's); level edges by the portal rules (a self-referencing edge unless blocking).
static bool ww_SidePassable(const wwWorld* w, const wwLevel* level, const wwHeights* heights, const wwNavTri* t, uint32_t k,
	uint8_t fit, double radius, double height, double step)
{
	uint32_t to = t->next[k];
	if (to == WW_NAV_NONE)
		return false;
	if (t->edge[k] == WW_NAV_NONE)
		return (fit >> k & 1u) != 0; // a cut between two blocking corners closer than the diameter: no room
	const wwEdge* e = level->edges + t->edge[k];
	if (e->neighbor == e->sector)
		return !e->isWall;
	uint32_t p = w->nav.edgePortal[t->edge[k]];
	if (p == WW_NO_INDEX)
		return false;
	return ww_Passable(level, heights, w->nav.portals + p, t->sector, w->nav.mesh.tris[to].sector, radius, height, step);
}

// Crossing triangle t from side `in` to side `out` passes between their common corner and
// the third side. A blocking corner closer to a blocking side than the diameter leaves no
// room (a pillar's corner by a wall: the cut may be long, the gap is not).
static bool ww_TurnFits(uint8_t fit, uint32_t in, uint32_t out)
{
	if (in == WW_NAV_NONE || in == out)
		return true;
	uint32_t corner = (in + 1) % 3 == out ? out : in; // side k runs from corner k to k + 1; the third side is opposite
	return (fit >> (3 + corner) & 1u) != 0;
}

// The side of t that leads back to triangle `from` (WW_NAV_NONE: none, the search's start).
static uint32_t ww_SideTo(const wwNavTri* t, uint32_t from)
{
	// Selects, not a loop of branches: which side it is, is a coin toss for the predictor.
	uint32_t k = t->next[2] == from ? 2u : WW_NAV_NONE;
	k = t->next[1] == from ? 1u : k;
	k = t->next[0] == from ? 0u : k;
	return from == WW_NAV_NONE ? WW_NAV_NONE : k;
}

// The squared distance from (px, py) to the segment a -> b.
static double ww_SegmentDist2(double ax, double ay, double bx, double by, double px, double py)
{
	double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
	double t = len2 > 0.0 ? ((px - ax) * ex + (py - ay) * ey) / len2 : 0.0;
	t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
	double dx = ax + ex * t - px, dy = ay + ey * t - py;
	return dx * dx + dy * dy;
}

// Walks the mesh from triangle *tri (holding a) along a -> b: true when b is reached
// without crossing a wall or a portal the body may not cross (*tri is then b's triangle).
// With a radius, the leg also keeps (all but a hair of) it from both ends of every side it
// crosses, as the mesh path's corners do (its sides are shrunk by the radius at both
// ends): a portal path's leg grazing a pillar in a door (two 8-unit pillars 32 apart,
// MAP12) crossed no side it may not, and a unit of radius 16 pressed against the pillar
// for good.
static bool ww_LegClear(const wwWorld* w, const wwLevel* level, const wwNavLandmarks* table, uint32_t* tri, double ax, double ay,
	double bx, double by, double radius, double height, double step)
{
	const wwNavMesh* m = &w->nav.mesh;
	uint32_t t = *tri, from = WW_NAV_NONE;
	for (uint32_t guard = 0; guard < 4 * m->triCount + 8; ++guard)
	{
		const wwNavTri* tr = m->tris + t;
		uint32_t exit = WW_NAV_NONE;
		for (uint32_t k = 0; k < 3 && exit == WW_NAV_NONE; ++k)
		{
			uint32_t k1 = (k + 1) % 3;
			if (tr->next[k] == from && from != WW_NAV_NONE)
				continue;
			double x0 = tr->x[k], y0 = tr->y[k], x1 = tr->x[k1], y1 = tr->y[k1];
			if (ww_Cross(x0, y0, x1, y1, bx, by) >= 0.0)
				continue; // b is not beyond this side
			double s0 = ww_Cross(ax, ay, bx, by, x0, y0), s1 = ww_Cross(ax, ay, bx, by, x1, y1);
			if ((s0 <= 0.0 && s1 >= 0.0) || (s0 >= 0.0 && s1 <= 0.0))
				exit = k;
		}
		if (exit == WW_NAV_NONE)
		{
			*tri = t; // b is in t (or on its sides)
			return true;
		}
		uint8_t fit = ww_FitOf(table, m, t, radius);
		if (!ww_SidePassable(w, level, ww_WorldHeights(w), tr, exit, fit, radius, height, step) ||
			!ww_TurnFits(fit, ww_SideTo(tr, from), exit))
			return false;
		uint32_t e1 = (exit + 1) % 3;
		double keep2 = 0.98 * radius * radius; // (0.99 r)^2
		if (radius > 0.0 &&
			(ww_SegmentDist2(ax, ay, bx, by, tr->x[exit], tr->y[exit]) < keep2 ||
				ww_SegmentDist2(ax, ay, bx, by, tr->x[e1], tr->y[e1]) < keep2))
			return false;
		from = t;
		t = tr->next[exit];
	}
	return false;
}

// Does the polyline start, corners[0..n) keep inside the mesh? True also when the start is
// in no triangle (a sector without a mesh: nothing better is known).
static bool ww_CornersClear(const wwWorld* w, const wwLevel* level, const wwNavLandmarks* table, wwVec2 start, const double* cx,
	const double* cy, uint32_t n, double radius, double height, double step)
{
	const wwNavMesh* m = &w->nav.mesh;
	uint32_t t = ww_NavTriangleAt(m, ww_LocateIndexed(level, start.x, start.y), start.x, start.y);
	if (t == WW_NAV_NONE)
		return true;
	double ax = start.x, ay = start.y;
	for (uint32_t k = 0; k < n; ++k)
	{
		if (!ww_LegClear(w, level, table, &t, ax, ay, cx[k], cy[k], radius, height, step))
			return false;
		ax = cx[k];
		ay = cy[k];
	}
	return true;
}

static void ww_MeshHeapUp(wwNavMesh* m, uint32_t i)
{
	wwNavOpen x = m->heap[i];
	while (i > 0)
	{
		uint32_t parent = (i - 1) / 2;
		if (!ww_OpenLess(x, m->heap[parent]))
			break;
		m->heap[i] = m->heap[parent];
		m->node[m->heap[i].tri].heapPos = i;
		i = parent;
	}
	m->heap[i] = x;
	m->node[x.tri].heapPos = i;
}

static void ww_MeshHeapDown(wwNavMesh* m, uint32_t size, uint32_t i)
{
	wwNavOpen x = m->heap[i];
	while (2 * i + 1 < size)
	{
		uint32_t best = ww_LesserChild(m->heap, size, i);
		if (!ww_OpenLess(m->heap[best], x))
			break;
		m->heap[i] = m->heap[best];
		m->node[m->heap[i].tri].heapPos = i;
		i = best;
	}
	m->heap[i] = x;
	m->node[x.tri].heapPos = i;
}

// What the landmarks bound a search's remaining cost with, for one goal: per landmark the
// least of (its distance to a side of the goal's triangle + that side's middle to the
// goal) and the most of (its distance - the same); the remaining cost from a side at
// distance d from landmark l is at least lo[l] - d and d - hi[l] (triangle inequality).
typedef struct wwLandmarkGoal
{
	double lo[WW_NAV_LANDMARKS], hi[WW_NAV_LANDMARKS];
	const uint16_t* d; // the table
	uint32_t count;
} wwLandmarkGoal;

static void ww_LandmarkGoalOf(const wwNavMesh* m, const uint16_t* table, uint32_t gt, wwVec2 goal, wwLandmarkGoal* lg)
{
	lg->count = table != NULL ? WW_NAV_LANDMARKS : 0;
	lg->d = table;
	const wwNavTri* t = m->tris + gt;
	for (uint32_t l = 0; l < lg->count; ++l)
	{
		lg->lo[l] = INFINITY;
		lg->hi[l] = -INFINITY;
		for (uint32_t k = 0; k < 3; ++k)
		{
			if (t->next[k] == WW_NAV_NONE)
				continue;
			uint32_t k1 = (k + 1) % 3;
			double e = ww_Dist(0.5 * ((double)t->x[k] + t->x[k1]), 0.5 * ((double)t->y[k] + t->y[k1]), goal.x, goal.y);
			uint16_t d = table[(gt * 3 + k) * WW_NAV_LANDMARKS + l];
			if (d == WW_NAV_FAR)
				continue;
			// Stored rounded down: the side is between d and d + 1 from the landmark.
			lg->lo[l] = d + e < lg->lo[l] ? d + e : lg->lo[l];
			lg->hi[l] = d + 1.0 - e > lg->hi[l] ? d + 1.0 - e : lg->hi[l];
		}
		if (isinf(lg->lo[l]))
		{
			lg->lo[l] = -INFINITY; // no side of the goal's triangle reached: both bounds below any h
			lg->hi[l] = INFINITY;
		}
	}
}

// A lower bound of the cost on from the middle of `side` (tri * 3 + k) at (mx, my): the
// straight distance, raised by the landmarks that reach both the side and the goal.
static double ww_RemainingBound(const wwLandmarkGoal* lg, uint32_t side, double mx, double my, wwVec2 goal)
{
	double h = ww_Dist(mx, my, goal.x, goal.y);
	if (lg->count == 0)
		return h;
	const uint16_t* d = lg->d + (size_t)side * WW_NAV_LANDMARKS;
	for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l) // a fixed count: unrolled, selects, no branches
	{
		// The side is between d and d + 1 from the landmark (rounded down when stored).
		double b0 = lg->lo[l] - (d[l] + 1.0), b1 = d[l] - lg->hi[l];
		double b = b0 > b1 ? b0 : b1;
		b = d[l] == WW_NAV_FAR ? -INFINITY : b; // not joined to that landmark
		h = b > h ? b : h;
	}
	return h;
}

// Does level edge e block a body standing in its own sector (level heights)?
static bool ww_EdgeBlocks(const wwLevel* level, uint32_t e, double height, double step)
{
	const wwEdge* ed = level->edges + e;
	wwBody body = { (double)level->sectors[ed->sector].floor, height, step, NULL };
	return ww_BlocksBody(level, ed, &body);
}

static uint32_t ww_CornerHash(int32_t sector, int32_t x, int32_t y, uint32_t mask)
{
	uint32_t h = (uint32_t)x * 73856093u ^ (uint32_t)y * 19349663u ^ (uint32_t)sector * 83492791u;
	return (h ^ (h >> 15)) & mask;
}

// The blocking corners of a body: per (sector, x, y), up to WW_CORNER_EDGES of that sector's
// edges ending there that block it.
#define WW_CORNER_EDGES 4

typedef struct wwBlockingCorner
{
	int32_t sector, x, y; // sector -1: a free entry
	uint32_t count;
	uint32_t edge[WW_CORNER_EDGES];
} wwBlockingCorner;

static wwBlockingCorner* ww_CornerAt(wwBlockingCorner* set, uint32_t cap, int32_t sector, int32_t x, int32_t y)
{
	uint32_t h = ww_CornerHash(sector, x, y, cap - 1);
	while (set[h].sector >= 0 && !(set[h].sector == sector && set[h].x == x && set[h].y == y))
		h = (h + 1) & (cap - 1);
	return set + h;
}

// The least squared distance from p to the corner's blocking edges (INFINITY: none).
static double ww_CornerEdgesDist2(const wwLevel* level, const wwBlockingCorner* c, int32_t px, int32_t py)
{
	double best = INFINITY;
	wwVec2 p = wwMakeVec2(px, py);
	for (uint32_t i = 0; c->sector >= 0 && i < c->count; ++i)
	{
		const wwEdge* e = level->edges + c->edge[i];
		wwVec2 q = wwNearestPointOnSegment(wwMakeVec2(e->ax, e->ay), wwMakeVec2(e->bx, e->by), p);
		double d2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
		best = d2 < best ? d2 : best;
	}
	return best;
}

// The fit bytes (see WW_FIT_ALL) of every triangle for a body, on the level's own heights;
// NULL when out of memory. A cut between two blocking corners has room when they are as far
// apart as the diameter and neither comes nearer than that to the other's blocking edges (a
// raised floor's corner facing the long side of another: the cut may be long, the gap is not).
static uint8_t* ww_BodyFit(
	wwContext* context, const wwNavMesh* m, const wwLevel* level, double radius, double height, double step)
{
	uint32_t blocking = 0;
	for (uint32_t e = 0; e < level->edgeCount; ++e)
		blocking += ww_EdgeBlocks(level, e, height, step);
	uint32_t cap = 16;
	while (cap < 4 * blocking + 16)
		cap *= 2;
	wwBlockingCorner* set = ww_Alloc(context, sizeof(wwBlockingCorner) * cap);
	uint8_t* fit = ww_Alloc(context, 2 * (m->triCount + 1)); // the fit bytes, then the lane bytes
	if (set == NULL || fit == NULL)
	{
		ww_Free(context, set);
		ww_Free(context, fit);
		return NULL;
	}
	for (uint32_t i = 0; i < cap; ++i)
		set[i].sector = -1;
	for (uint32_t e = 0; e < level->edgeCount; ++e)
	{
		if (!ww_EdgeBlocks(level, e, height, step))
			continue;
		const wwEdge* ed = level->edges + e;
		for (int end = 0; end < 2; ++end)
		{
			int32_t x = end ? ed->bx : ed->ax, y = end ? ed->by : ed->ay;
			wwBlockingCorner* c = ww_CornerAt(set, cap, ed->sector, x, y);
			if (c->sector < 0)
				*c = (wwBlockingCorner){ ed->sector, x, y, 0, { 0 } };
			if (c->count < WW_CORNER_EDGES)
				c->edge[c->count++] = e;
		}
	}
	double room2 = 4.0 * radius * radius, abreast2 = 4.0 * room2;
	uint8_t* lane = fit + m->triCount + 1;
	for (uint32_t t = 0; t < m->triCount; ++t)
	{
		const wwNavTri* tr = m->tris + t;
		const wwBlockingCorner* corner[3];
		bool solid[3], wall[3];
		for (uint32_t k = 0; k < 3; ++k)
		{
			corner[k] = ww_CornerAt(set, cap, tr->sector, tr->x[k], tr->y[k]);
			solid[k] = corner[k]->sector >= 0 || (tr->solid >> k & 1u);
			wall[k] =
				tr->next[k] == WW_NAV_NONE || (tr->edge[k] != WW_NAV_NONE && ww_EdgeBlocks(level, tr->edge[k], height, step));
		}
		uint8_t bits = WW_FIT_ALL, narrow = 0;
		for (uint32_t k = 0; k < 3; ++k)
		{
			uint32_t k1 = (k + 1) % 3, k2 = (k + 2) % 3;
			double dx = (double)tr->x[k1] - tr->x[k], dy = (double)tr->y[k1] - tr->y[k];
			if (tr->edge[k] == WW_NAV_NONE && solid[k] && solid[k1])
			{
				double gap2 = dx * dx + dy * dy, a = ww_CornerEdgesDist2(level, corner[k1], tr->x[k], tr->y[k]),
					   b = ww_CornerEdgesDist2(level, corner[k], tr->x[k1], tr->y[k1]);
				gap2 = a < gap2 ? a : gap2;
				gap2 = b < gap2 ? b : gap2;
				if (gap2 < room2)
					bits &= (uint8_t)~(1u << k);
				else if (gap2 < abreast2)
					narrow |= (uint8_t)(1u << k);
			}
			if (solid[k] && wall[k1])
			{
				wwVec2 c = wwMakeVec2(tr->x[k], tr->y[k]);
				wwVec2 q = wwNearestPointOnSegment(wwMakeVec2(tr->x[k1], tr->y[k1]), wwMakeVec2(tr->x[k2], tr->y[k2]), c);
				if ((q.x - c.x) * (q.x - c.x) + (q.y - c.y) * (q.y - c.y) < room2)
					bits &= (uint8_t)~(1u << (3 + k));
			}
		}
		fit[t] = bits;
		lane[t] = narrow;
	}
	ww_Free(context, set);
	return fit;
}

// The table's lane sides as gates (each cut once, from the lower of its two triangles); none
// when out of memory (the units then take no turns).
static void ww_ListGates(wwContext* context, const wwNavMesh* m, wwNavLandmarks* table)
{
	uint32_t count = 0;
	for (uint32_t t = 0; t < m->triCount; ++t)
		for (uint32_t k = 0; k < 3; ++k)
			count += (table->lane[t] >> k & 1u) != 0 && m->tris[t].next[k] > t;
	if (count == 0 || (table->gates = ww_Alloc(context, sizeof(double) * 4 * count)) == NULL)
		return;
	for (uint32_t t = 0; t < m->triCount; ++t)
		for (uint32_t k = 0; k < 3; ++k)
			if ((table->lane[t] >> k & 1u) != 0 && m->tris[t].next[k] > t)
			{
				const wwNavTri* tr = m->tris + t;
				double* g = table->gates + 4 * table->gateCount++;
				g[0] = tr->x[k];
				g[1] = tr->y[k];
				g[2] = tr->x[(k + 1) % 3];
				g[3] = tr->y[(k + 1) % 3];
			}
}

// The tables for this body size (its fit bytes and landmark distances), worked out when no
// slot holds them (in the least recently used slot); NULL when out of memory.
static const wwNavLandmarks* ww_LandmarksFor(wwWorld* w, const wwLevel* level, double radius, double height, double step)
{
	wwNavMesh* m = &w->nav.mesh;
	wwNavLandmarks* slot = m->landmarks;
	m->landmarkClock += 1;
	for (uint32_t i = 0; i < WW_NAV_LANDMARK_BODIES; ++i)
	{
		wwNavLandmarks* t = m->landmarks + i;
		if (t->fit != NULL && t->radius == radius && t->height == height && t->step == step)
		{
			t->used = m->landmarkClock;
			return t;
		}
		if (slot->fit != NULL && (t->fit == NULL || t->used < slot->used))
			slot = t;
	}
	ww_Free(w->context, slot->fit);
	ww_Free(w->context, slot->gates);
	slot->gates = NULL;
	slot->gateCount = 0;
	slot->fit = ww_BodyFit(w->context, m, level, radius, height, step);
	slot->lane = slot->fit != NULL ? slot->fit + m->triCount + 1 : NULL;
	if (slot->fit != NULL)
		ww_ListGates(w->context, m, slot);
	uint8_t* open = ww_Alloc(w->context, m->triCount + 1);
	if (open == NULL || slot->fit == NULL)
	{
		ww_Free(w->context, open);
		ww_Free(w->context, slot->fit);
		slot->fit = NULL;
		slot->lane = NULL;
		return NULL;
	}
	for (uint32_t t = 0; t < m->triCount; ++t)
	{
		const wwNavTri* tr = m->tris + t;
		uint8_t fit = ww_FitOf(slot, m, t, radius), bits = 0;
		for (uint32_t k = 0; k < 3; ++k)
		{
			uint32_t u = tr->next[k];
			if (u != WW_NAV_NONE &&
				(ww_SidePassable(w, level, NULL, tr, k, fit, radius, height, step) ||
					ww_SidePassable(w, level, NULL, m->tris + u, ww_SideTo(m->tris + u, t), ww_FitOf(slot, m, u, radius), radius,
						height, step)))
				bits |= (uint8_t)(1u << k);
		}
		open[t] = (uint8_t)(bits | (fit & 0x38u));
	}
	slot->radius = radius;
	slot->height = height;
	slot->step = step;
	slot->used = m->landmarkClock;
	ww_NavLandmarks(w->context, m, open, slot);
	ww_Free(w->context, open);
	return slot;
}

// The gates for a body of this size (see wwNavLandmarks), x0 y0 x1 y1 each; 0 when none.
// Every moving unit asks every tick (ww_GiveWayAtGate), most of them for the body the last
// one asked for: that slot is tried first (its own fields say whether it still holds it).
uint32_t ww_NavGates(wwWorld* w, const wwLevel* level, double radius, double height, double step, const double** gates)
{
	wwNavMesh* m = &w->nav.mesh;
	if (m->triCount == 0 || radius <= 0.0)
		return 0;
	const wwNavLandmarks* table = m->landmarks + m->gateSlot;
	if (table->fit == NULL || table->radius != radius || table->height != height || table->step != step)
	{
		table = ww_LandmarksFor(w, level, radius, height, step);
		if (table == NULL)
			return 0;
		m->gateSlot = (uint32_t)(table - m->landmarks);
	}
	*gates = table->gates;
	return table->gateCount;
}

#ifndef WW_NARROW_DETOUR
#define WW_NARROW_DETOUR 12.0
#endif

// A* over triangles from st to gt, costs between the middles of the sides crossed, the
// straight distance raised by the landmarks as the heuristic; the parents chain gt back
// to st. Returns false when gt cannot be reached.
static bool ww_MeshSearch(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, uint32_t st, uint32_t gt, double radius,
	double height, double step, bool corridor, uint32_t* expanded)
{
	wwNavMesh* m = &w->nav.mesh;
	wwLandmarkGoal lg;
	const wwNavLandmarks* table = ww_LandmarksFor(w, level, radius, height, step);
	ww_LandmarkGoalOf(m, table != NULL ? table->d : NULL, gt, goal, &lg);
	m->stamp += 1;
	if (m->stamp == 0)
	{
		memset(m->node, 0, sizeof(wwNavNode) * (m->triCount + 1));
		m->stamp = 1;
	}
	uint32_t size = 0;
	wwNavNode* sn = m->node + st;
	sn->visit = m->stamp;
	sn->closed = 0;
	sn->g = 0.0;
	sn->ex = start.x;
	sn->ey = start.y;
	sn->parent = WW_NAV_NONE;
	m->heap[size] = (wwNavOpen){ ww_Dist(start.x, start.y, goal.x, goal.y), st };
	sn->heapPos = size++;
	uint32_t expansions = 0;
	bool found = false;
	// A gap one body wide costs as much as a detour of WW_NARROW_DETOUR radii: where there is
	// a way round, the crowd takes it (two ways through one lane jam: MAP12's pillared hall).
	double narrowCost = WW_NARROW_DETOUR * radius;
	while (size > 0)
	{
		uint32_t t = m->heap[0].tri;
		if (--size > 0)
		{
			m->heap[0] = m->heap[size];
			ww_MeshHeapDown(m, size, 0);
		}
		wwNavNode* tn = m->node + t;
		tn->closed = 1;
		expansions++;
		if (t == gt)
		{
			found = true;
			break;
		}
		const wwNavTri* tr = m->tris + t;
		uint32_t in = ww_SideTo(tr, tn->parent);
		// The start's triangle by every side: the unit stands there, so it fits its way out (a
		// crowd may push it into a pocket whose cuts are narrower than it, between a raised
		// floor's corner and a wall; its paths all failed there, and it stopped for good).
		uint8_t fit = t == st ? WW_FIT_ALL : ww_FitOf(table, m, t, radius), lane = table != NULL ? table->lane[t] : 0;
		for (uint32_t k = 0; k < 3; ++k)
		{
			uint32_t u = tr->next[k];
			// A cut joins two triangles of one sector: only a side on a level edge can leave the
			// corridor (and only those read the triangle beyond, a cache miss, for its sector).
			if (u == WW_NAV_NONE || (corridor && tr->edge[k] != WW_NAV_NONE && m->sectorMark[m->tris[u].sector] != m->corridor))
				continue;
			wwNavNode* un = m->node + u;
			bool seen = un->visit == m->stamp;
			if (seen && un->closed)
				continue;
			uint32_t k1 = (k + 1) % 3;
			double mx = 0.5 * ((double)tr->x[k] + tr->x[k1]), my = 0.5 * ((double)tr->y[k] + tr->y[k1]);
			double cost = tn->g + ww_Dist(tn->ex, tn->ey, mx, my) + (lane >> k & 1u ? narrowCost : 0.0);
			// The side's and the turn's rules last: most triangles met are settled or no better this way.
			if ((seen && cost >= un->g) || !ww_TurnFits(fit, in, k) ||
				!ww_SidePassable(w, level, ww_WorldHeights(w), tr, k, fit, radius, height, step))
				continue;
			double h = ww_RemainingBound(&lg, t * 3 + k, mx, my, goal);
			uint32_t at;
			if (seen)
				at = un->heapPos;
			else
			{
				un->visit = m->stamp;
				un->closed = 0;
				at = size++;
			}
			un->g = cost;
			un->ex = mx;
			un->ey = my;
			un->parent = t;
			// The bound is the entry side's: a cheaper way in by another side may still rank later.
			bool later = seen && cost + h > m->heap[at].f;
			m->heap[at] = (wwNavOpen){ cost + h, u };
			if (later)
				ww_MeshHeapDown(m, size, at);
			else
				ww_MeshHeapUp(m, at);
		}
	}
	*expanded += expansions;
	return found;
}

// Is the segment a -> b inside the mesh (no wall crossed)? Unknown (a outside it): no.
// *tri: a's triangle, found here when WW_NAV_NONE; on success b's (the next leg starts there).
static bool ww_PointLegClear(
	const wwWorld* w, const wwLevel* level, uint32_t* tri, double ax, double ay, double bx, double by, double height, double step)
{
	if (*tri == WW_NAV_NONE)
		*tri = ww_NavTriangleAt(&w->nav.mesh, ww_LocateIndexed(level, ax, ay), ax, ay);
	return *tri != WW_NAV_NONE && ww_LegClear(w, level, NULL, tri, ax, ay, bx, by, 0.0, height, step);
}

static void ww_KeepFromWalls(
	const wwWorld* w, const wwLevel* level, double* x, double* y, double radius, double height, double step)
{
	int32_t sector = ww_LocateIndexed(level, *x, *y);
	if (sector < 0 || radius <= 0.0)
		return;
	wwBody body = { ww_FloorOf(level, ww_WorldHeights(w), sector), height, step, ww_WorldHeights(w) };
	double reach = 1.01 * radius; // a hair beyond, so the unit's own push does not hold it short
	for (int iter = 0; iter < 4; ++iter)
	{
		wwWallHit hit;
		if (!ww_NearestWallWithin(level, wwMakeVec2(*x, *y), reach, &body, &hit) || hit.distance <= 0.0)
			return;
		double nx = hit.point.x + (*x - hit.point.x) / hit.distance * reach,
			   ny = hit.point.y + (*y - hit.point.y) / hit.distance * reach;
		if (ww_LocateIndexed(level, nx, ny) < 0)
			return;
		bool still = nx == *x && ny == *y;
		*x = nx;
		*y = ny;
		if (still)
			return; // the next round would ask the same question and get the same answer
	}
}

// The path through the mesh, string-pulled through the sides crossed, each shrunk by the
// radius at both ends (so corners keep the radius off the walls they round).
static bool ww_MeshPath(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, double radius, double height, double step,
	double* cornerX, double* cornerY, uint32_t* cornerCount, bool* partial, uint64_t* sectorMask, uint32_t* expanded,
	double minPortalWidth, uint32_t* narrowCorner)
{
	wwNavMesh* m = &w->nav.mesh;
	uint32_t st = ww_NavTriangleAt(m, ww_LocateIndexed(level, start.x, start.y), start.x, start.y);
	uint32_t gt = ww_NavTriangleAt(m, ww_LocateIndexed(level, goal.x, goal.y), goal.x, goal.y);
	// First within the sectors of the portal path (a few triangles), then anywhere (the
	// portal path may lead through a room too narrow inside for the body), the landmarks
	// guiding it; its expansions are counted against the tick's budget. (A middle try, the
	// corridor and the sectors next to it, found a way for 1 in 6 of the MAP12 queries
	// that got that far and cost more than the whole-mesh search that follows now.)
	if (st == WW_NAV_NONE || gt == WW_NAV_NONE)
		return false;
	bool found = ww_MeshSearch(w, level, start, goal, st, gt, radius, height, step, true, expanded);
	if (!found && !ww_MeshSearch(w, level, start, goal, st, gt, radius, height, step, false, expanded))
		return false;
	uint32_t len = 0;
	for (uint32_t t = gt; t != st; t = m->node[t].parent)
		len++;
	double* lx = ww_Alloc(w->context, sizeof(double) * 4 * (len + 2));
	if (lx == NULL)
		return false;
	double *ly = lx + (len + 2), *rx = ly + (len + 2), *ry = rx + (len + 2);
	// Walk the chain backwards into the arrays (travel order), start and goal closing the funnel.
	uint32_t at = len + 1;
	lx[at] = rx[at] = goal.x;
	ly[at] = ry[at] = goal.y;
	lx[0] = rx[0] = start.x;
	ly[0] = ry[0] = start.y;
	uint32_t narrowAt = WW_NO_INDEX;
	*sectorMask = 0;
	for (uint32_t t = gt; t != st; t = m->node[t].parent)
	{
		const wwNavTri* p = m->tris + m->node[t].parent;
		*sectorMask |= 1ull << (m->tris[t].sector & 63);
		uint32_t k = 0;
		while (k < 2 && p->next[k] != t)
			k++;
		uint32_t k1 = (k + 1) % 3;
		// Leaving p (counter-clockwise) through side k: corner k is on the right, k + 1 on the left.
		double px0 = p->x[k1], py0 = p->y[k1], px1 = p->x[k], py1 = p->y[k];
		double width = ww_Dist(px0, py0, px1, py1);
		double inset = width > 2.0 * radius ? radius / width : 0.5;
		at--;
		lx[at] = px0 + (px1 - px0) * inset;
		ly[at] = py0 + (py1 - py0) * inset;
		rx[at] = px1 + (px0 - px1) * inset;
		ry[at] = py1 + (py0 - py1) * inset;
		if (p->edge[k] != WW_NAV_NONE && minPortalWidth > 0.0)
		{
			uint32_t portal = w->nav.edgePortal[p->edge[k]];
			if (portal != WW_NO_INDEX && w->nav.portals[portal].width < minPortalWidth)
				narrowAt = at; // the first one on the way is the last one seen here
		}
	}
	*sectorMask |= 1ull << (m->tris[st].sector & 63);
	*partial = false;
	if (narrowCorner)
		*narrowCorner = WW_NO_INDEX;
	ww_PullString(lx, ly, rx, ry, len + 2, start, goal, narrowAt, cornerX, cornerY, cornerCount, partial, narrowCorner);
	ww_Free(w->context, lx);
	// The funnel may give a corner twice (the goal, where the last sides close on it): once is enough.
	uint32_t kept = 0;
	for (uint32_t k = 0; k < *cornerCount; ++k)
	{
		if (kept > 0 && cornerX[k] == cornerX[kept - 1] && cornerY[k] == cornerY[kept - 1])
		{
			if (narrowCorner && *narrowCorner != WW_NO_INDEX && *narrowCorner >= kept)
				*narrowCorner -= 1;
			continue;
		}
		cornerX[kept] = cornerX[k];
		cornerY[kept] = cornerY[k];
		kept++;
	}
	*cornerCount = kept;
	// A corner inset along a side can still be nearer than the radius to another wall (a
	// sharp corner, a jamb across a sliver): the unit, kept at arm's length from walls,
	// could never reach it. Push each corner but the goal out to the radius, as the unit is
	// (the last one too when the path is a first piece).
	// A push that would make a leg cross a wall is undone (the funnel's legs are clear).
	// The legs are walked on from triangle to triangle (pt: the previous corner's, reached by the last leg).
	double px = start.x, py = start.y;
	uint32_t pt = st;
	for (uint32_t k = 0; k + 1 < *cornerCount || (k < *cornerCount && *partial); ++k)
	{
		double x = cornerX[k], y = cornerY[k];
		ww_KeepFromWalls(w, level, &x, &y, radius, height, step);
		double nx = k + 1 < *cornerCount ? cornerX[k + 1] : x, ny = k + 1 < *cornerCount ? cornerY[k + 1] : y;
		uint32_t t = pt;
		if (x == cornerX[k] && y == cornerY[k])
			pt = WW_NAV_NONE; // not moved: nothing to check (the funnel's legs are clear)
		else if (ww_PointLegClear(w, level, &t, px, py, x, y, height, step))
		{
			uint32_t reached = t;
			if (ww_PointLegClear(w, level, &t, x, y, nx, ny, height, step))
			{
				cornerX[k] = x;
				cornerY[k] = y;
				pt = reached;
			}
			else
				pt = WW_NAV_NONE;
		}
		else
			pt = WW_NAV_NONE;
		px = cornerX[k];
		py = cornerY[k];
	}
	return true;
}

// Portal graph first: where its legs stay inside the mesh (convex sectors, the common
// case) that path stands. Where a leg would leave the walkable area (a concave sector, a
// hole in the way) the path goes through the mesh instead; when the mesh knows the whole
// level and finds no way, there is none.
bool ww_FindPath(wwWorld* w, const wwLevel* level, wwVec2 start, wwVec2 goal, double radius, double height, double step,
	double* cornerX, double* cornerY, uint32_t* cornerCount, bool* partial, uint64_t* sectorMask, uint32_t* expanded,
	double minPortalWidth, uint32_t* narrowCorner)
{
	bool found = ww_PortalPath(w, level, start, goal, radius, height, step, cornerX, cornerY, cornerCount, partial, sectorMask,
		expanded, minPortalWidth, narrowCorner);
	if (!found || w->nav.mesh.triCount == 0 ||
		ww_CornersClear(w, level, radius > 0.0 ? ww_LandmarksFor(w, level, radius, height, step) : NULL, start, cornerX, cornerY,
			*cornerCount, radius, height, step))
		return found;
	double cx[WW_MAX_PATH_POINTS], cy[WW_MAX_PATH_POINTS];
	uint32_t count, narrow = WW_NO_INDEX;
	bool cut;
	uint64_t mask;
	if (ww_MeshPath(w, level, start, goal, radius, height, step, cx, cy, &count, &cut, &mask, expanded, minPortalWidth,
			narrowCorner ? &narrow : NULL))
	{
		memcpy(cornerX, cx, sizeof(double) * count);
		memcpy(cornerY, cy, sizeof(double) * count);
		*cornerCount = count;
		*partial = cut;
		*sectorMask = mask;
		if (narrowCorner)
			*narrowCorner = narrow;
		return true;
	}
	if (!ww_NavMeshComplete(&w->nav.mesh))
		return true; // the mesh does not know every sector or portal : keep the portal path
	*cornerCount = 0;
	return false;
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

wwNavMeshInfo wwWorld_GetNavMeshInfo(const wwContext* context, wwWorldId world)
{
	wwNavMeshInfo info = { 0, 0, 0, 0 };
	const wwWorld* w = ww_GetWorld(context, world);
	if (w != NULL)
	{
		info.triangleCount = w->nav.mesh.triCount;
		info.unmeshedSectors = w->nav.mesh.unmeshed;
		info.unlinkedPortals = w->nav.mesh.unlinked;
		info.rebuiltSectors = w->nav.mesh.rebuilt;
	}
	return info;
}

int64_t wwWorld_GetNavSectorDoubleArea(const wwContext* context, wwWorldId world, int32_t sector)
{
	const wwWorld* w = ww_GetWorld(context, world);
	return w != NULL ? ww_NavSectorDoubleArea(&w->nav.mesh, sector) : -1;
}

uint32_t wwWorld_FindPath(wwContext* context, wwWorldId world, wwVec2 start, wwVec2 goal, double radius, double height,
	double stepHeight, wwVec2* out, uint32_t capacity)
{
	wwWorld* w = ww_GetWorld(context, world);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || out == NULL || !(radius >= 0.0) || !(height >= 0.0) || !(stepHeight >= 0.0) || !isfinite(start.x) ||
		!isfinite(start.y) || !isfinite(goal.x) || !isfinite(goal.y))
		return 0;
	double cx[WW_MAX_PATH_POINTS], cy[WW_MAX_PATH_POINTS];
	uint32_t count = 0, expanded = 0;
	bool partial;
	uint64_t mask;
	if (!ww_FindPath(w, level, start, goal, radius, height, stepHeight, cx, cy, &count, &partial, &mask, &expanded, 0.0, NULL))
		return 0;
	uint32_t n = count < capacity ? count : capacity;
	for (uint32_t k = 0; k < n; ++k)
		out[k] = wwMakeVec2(cx[k], cy[k]);
	return n;
}
