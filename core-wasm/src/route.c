// The narrowest portal on the widest route (wwWorld_GetRouteNarrowest): what the editor
// warns about before a unit too wide for its route fails its path, or a formation breaks.
//
// The portal graph is undirected for passability at width 0 (the step rule and the
// ceiling overlap hold both ways, see ww_Passable), so the widest route is the route in a
// maximum spanning forest: portals are joined widest first (Kruskal with union-find)
// until start and goal share a tree; the portal that joined them is the narrowest on that
// route, and no route has a wider narrowest portal.

#include "world_core.h"

#include <math.h>
#include <stdlib.h>

typedef struct wwWidthOrder
{
	double width;
	uint32_t portal;
} wwWidthOrder;

// Widest first; equal widths by portal index, so the answer never depends on qsort.
static int ww_CompareWidth(const void* a, const void* b)
{
	const wwWidthOrder* x = a;
	const wwWidthOrder* y = b;
	if (x->width != y->width)
		return x->width > y->width ? -1 : 1;
	return x->portal < y->portal ? -1 : x->portal > y->portal;
}

static uint32_t ww_Root(uint32_t* parent, uint32_t s)
{
	while (parent[s] != s)
	{
		parent[s] = parent[parent[s]]; // halve the path
		s = parent[s];
	}
	return s;
}

bool wwWorld_GetRouteNarrowest(
	const wwContext* context, wwWorldId world, wwVec2 start, wwVec2 goal, double height, double stepHeight, wwRouteNarrowest* out)
{
	const wwWorld* w = ww_GetWorld(context, world);
	const wwLevel* level = w != NULL ? ww_GetLevel(context, w->level) : NULL;
	if (level == NULL || out == NULL || !(height >= 0.0) || !(stepHeight >= 0.0))
		return false;
	int32_t ss = ww_LocateIndexed(level, start.x, start.y);
	int32_t gs = ww_LocateIndexed(level, goal.x, goal.y);
	if (ss < 0 || gs < 0)
		return false;
	out->width = INFINITY;
	out->sectorA = out->sectorB = -1;
	out->at = goal;
	if (ss == gs)
		return true;
	const wwNavGraph* g = &w->nav;
	if ((uint32_t)ss >= g->sectorCount || (uint32_t)gs >= g->sectorCount)
		return false;
	wwWidthOrder* order = ww_Alloc(w->context, sizeof(wwWidthOrder) * (g->portalCount + 1));
	uint32_t* parent = ww_Alloc(w->context, sizeof(uint32_t) * (g->sectorCount + 1));
	bool found = false;
	if (order != NULL && parent != NULL)
	{
		uint32_t n = 0;
		for (uint32_t p = 0; p < g->portalCount; ++p)
		{
			const wwNavPortal* np = g->portals + p;
			if (ww_Passable(level, ww_WorldHeights(w), np, np->s0, np->s1, 0.0, height, stepHeight))
				order[n++] = (wwWidthOrder){ np->width, p };
		}
		qsort(order, n, sizeof(wwWidthOrder), ww_CompareWidth);
		for (uint32_t s = 0; s < g->sectorCount; ++s)
			parent[s] = s;
		for (uint32_t k = 0; k < n && !found; ++k)
		{
			const wwNavPortal* np = g->portals + order[k].portal;
			uint32_t a = ww_Root(parent, (uint32_t)np->s0), b = ww_Root(parent, (uint32_t)np->s1);
			if (a == b)
				continue;
			parent[a] = b;
			if (ww_Root(parent, (uint32_t)ss) != ww_Root(parent, (uint32_t)gs))
				continue;
			found = true;
			out->width = np->width;
			out->sectorA = np->s0;
			out->sectorB = np->s1;
			out->at = wwMakeVec2(np->mx, np->my);
		}
	}
	ww_Free(w->context, order);
	ww_Free(w->context, parent);
	return found;
}
