// Landmarks for the portal graph's A* (ALT: Goldberg and Harrelson, "Computing the shortest
// path: A* search meets graph theory", 2005), as the triangle search has its own (navmesh.c).
// For a body size, every portal's distance to each of WW_NAV_LANDMARKS landmark portals,
// measured as the portal search measures it (straight between the midpoints of two portals
// of one sector), through the portals that body may cross either way on the level's own
// heights. By the triangle inequality |d(landmark, q) - d(landmark, goal)| bounds the cost
// left from q, so the search's straight-distance bound is raised without ever
// overestimating where the level's heights hold (a mover that opens a way the table does
// not have only makes the bound weak there: the table rules nothing out).
#include "world_core.h"

#include <math.h>
#include <string.h>

static double ww_LinkDist(double ax, double ay, double bx, double by)
{
	return sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

// An indexed binary heap on (distance, portal): Dijkstra lowers a portal's key in place, so
// the heap never holds more than the portals.
typedef struct wwPortalHeap
{
	wwNavOpen* item;
	uint32_t* pos; // WW_NO_INDEX: not in the heap
	uint32_t size;
} wwPortalHeap;

static bool ww_PortalLess(wwNavOpen a, wwNavOpen b)
{
	return a.f < b.f || (a.f == b.f && a.tri < b.tri);
}

static void ww_PortalHeapUp(wwPortalHeap* h, uint32_t i)
{
	wwNavOpen x = h->item[i];
	while (i > 0 && ww_PortalLess(x, h->item[(i - 1) / 2]))
	{
		h->item[i] = h->item[(i - 1) / 2];
		h->pos[h->item[i].tri] = i;
		i = (i - 1) / 2;
	}
	h->item[i] = x;
	h->pos[x.tri] = i;
}

static wwNavOpen ww_PortalHeapPop(wwPortalHeap* h)
{
	wwNavOpen top = h->item[0], x = h->item[--h->size];
	h->pos[top.tri] = WW_NO_INDEX;
	if (h->size == 0)
		return top;
	uint32_t i = 0;
	for (;;)
	{
		uint32_t l = 2 * i + 1, best = l;
		if (l >= h->size)
			break;
		if (l + 1 < h->size && ww_PortalLess(h->item[l + 1], h->item[l]))
			best = l + 1;
		if (!ww_PortalLess(h->item[best], x))
			break;
		h->item[i] = h->item[best];
		h->pos[h->item[i].tri] = i;
		i = best;
	}
	h->item[i] = x;
	h->pos[x.tri] = i;
	return top;
}

// Dijkstra from portal `source` over the open portals: d[q] for every portal (INFINITY: not
// joined to it).
static void ww_PortalDistances(const wwNavGraph* g, const uint8_t* open, uint32_t source, double* d, wwPortalHeap* h)
{
	for (uint32_t i = 0; i < g->portalCount; ++i)
	{
		d[i] = INFINITY;
		h->pos[i] = WW_NO_INDEX;
	}
	h->size = 0;
	d[source] = 0.0;
	h->item[h->size] = (wwNavOpen){ 0.0, source };
	ww_PortalHeapUp(h, h->size++);
	while (h->size > 0)
	{
		uint32_t p = ww_PortalHeapPop(h).tri;
		const wwNavPortal* np = g->portals + p;
		int32_t sides[2] = { np->s0, np->s1 };
		for (int s = 0; s < 2; ++s)
			for (uint32_t k = g->sectorFirst[sides[s]]; k < g->sectorFirst[sides[s] + 1]; ++k)
			{
				const wwNavLink* link = g->links + k;
				uint32_t q = link->portal;
				if (q == p || !open[q])
					continue;
				double nd = d[p] + ww_LinkDist(np->mx, np->my, link->mx, link->my);
				if (!(nd < d[q]))
					continue;
				bool queued = isfinite(d[q]);
				if (queued && h->pos[q] == WW_NO_INDEX)
					continue; // settled already (only rounding could come back to it)
				d[q] = nd;
				uint32_t at = queued ? h->pos[q] : h->size++;
				h->item[at] = (wwNavOpen){ nd, q };
				ww_PortalHeapUp(h, at);
			}
	}
}

// The largest set of open portals joined through sectors (labels in `mark`, WW_NO_INDEX
// closed): the landmarks are spread over it, the first its portal whose midpoint is
// leftmost (the lowest of those). WW_NO_INDEX when no portal is open.
static uint32_t ww_FirstLandmark(const wwNavGraph* g, const uint8_t* open, uint32_t* mark, uint32_t* stack)
{
	uint32_t bestLabel = WW_NO_INDEX, bestCount = 0;
	for (uint32_t i = 0; i < g->portalCount; ++i)
		mark[i] = WW_NO_INDEX;
	for (uint32_t i = 0; i < g->portalCount; ++i)
	{
		if (!open[i] || mark[i] != WW_NO_INDEX)
			continue;
		uint32_t top = 0, count = 0;
		mark[i] = i;
		stack[top++] = i;
		while (top > 0)
		{
			const wwNavPortal* np = g->portals + stack[--top];
			count++;
			int32_t sides[2] = { np->s0, np->s1 };
			for (int s = 0; s < 2; ++s)
				for (uint32_t k = g->sectorFirst[sides[s]]; k < g->sectorFirst[sides[s] + 1]; ++k)
				{
					uint32_t q = g->links[k].portal;
					if (open[q] && mark[q] == WW_NO_INDEX)
					{
						mark[q] = i;
						stack[top++] = q;
					}
				}
		}
		if (count > bestCount)
		{
			bestCount = count;
			bestLabel = i;
		}
	}
	uint32_t first = WW_NO_INDEX;
	for (uint32_t i = 0; i < g->portalCount && bestLabel != WW_NO_INDEX; ++i)
	{
		const wwNavPortal* np = g->portals + i;
		if (mark[i] == bestLabel &&
			(first == WW_NO_INDEX || np->mx < g->portals[first].mx ||
				(np->mx == g->portals[first].mx && np->my < g->portals[first].my)))
			first = i;
	}
	return first;
}

// Works the table out into `table` (its body fields set by the caller); false when out of
// memory or no portal is open (the table stays empty and the search keeps the straight bound).
static bool ww_PortalLandmarks(wwContext* context, const wwLevel* level, const wwNavGraph* g, wwPortalLandmarks* table)
{
	uint32_t n = g->portalCount;
	ww_Free(context, table->d);
	table->d = NULL;
	double* out = ww_Alloc(context, sizeof(double) * WW_NAV_LANDMARKS * n + 1);
	uint8_t* open = ww_Alloc(context, n + 1);
	uint32_t* mark = ww_Alloc(context, sizeof(uint32_t) * (n + 1));
	uint32_t* stack = ww_Alloc(context, sizeof(uint32_t) * (n + 1));
	double* d = ww_Alloc(context, sizeof(double) * (n + 1));
	double* nearest = ww_Alloc(context, sizeof(double) * (n + 1)); // distance to the nearest landmark chosen
	wwPortalHeap h = { ww_Alloc(context, sizeof(wwNavOpen) * (n + 1)), ww_Alloc(context, sizeof(uint32_t) * (n + 1)), 0 };
	bool ok = out && open && mark && stack && d && nearest && h.item && h.pos;
	uint32_t source = WW_NO_INDEX;
	if (ok)
	{
		for (uint32_t i = 0; i < n; ++i)
		{
			const wwNavPortal* p = g->portals + i;
			open[i] = ww_Passable(level, NULL, p, p->s0, p->s1, table->radius, table->height, table->step) ||
				ww_Passable(level, NULL, p, p->s1, p->s0, table->radius, table->height, table->step);
		}
		source = ww_FirstLandmark(g, open, mark, stack);
		ok = source != WW_NO_INDEX;
	}
	for (uint32_t l = 0; ok && l < WW_NAV_LANDMARKS; ++l)
	{
		uint32_t far = source;
		for (uint32_t i = 0; l > 0 && i < n; ++i)
			if (isfinite(nearest[i]) && nearest[i] > nearest[far])
				far = i;
		ww_PortalDistances(g, open, far, d, &h);
		for (uint32_t i = 0; i < n; ++i)
		{
			out[i * WW_NAV_LANDMARKS + l] = d[i];
			nearest[i] = l == 0 || d[i] < nearest[i] ? d[i] : nearest[i];
		}
	}
	if (ok)
		table->d = out;
	else
		ww_Free(context, out);
	ww_Free(context, open);
	ww_Free(context, mark);
	ww_Free(context, stack);
	ww_Free(context, d);
	ww_Free(context, nearest);
	ww_Free(context, h.item);
	ww_Free(context, h.pos);
	return ok;
}

const double* ww_PortalLandmarksFor(wwWorld* w, const wwLevel* level, double radius, double height, double step)
{
	wwNavGraph* g = &w->nav;
	wwPortalLandmarks* slot = g->landmarks;
	g->landmarkClock += 1;
	for (uint32_t i = 0; i < WW_NAV_LANDMARK_BODIES; ++i)
	{
		wwPortalLandmarks* t = g->landmarks + i;
		if (t->d != NULL && t->radius == radius && t->height == height && t->step == step)
		{
			t->used = g->landmarkClock;
			return t->d;
		}
		if (slot->d != NULL && (t->d == NULL || t->used < slot->used))
			slot = t;
	}
	slot->radius = radius;
	slot->height = height;
	slot->step = step;
	slot->used = g->landmarkClock;
	return ww_PortalLandmarks(w->context, level, g, slot) ? slot->d : NULL;
}

void ww_FreePortalLandmarks(wwContext* context, wwNavGraph* g)
{
	for (uint32_t i = 0; i < WW_NAV_LANDMARK_BODIES; ++i)
	{
		ww_Free(context, g->landmarks[i].d);
		g->landmarks[i].d = NULL;
	}
}
