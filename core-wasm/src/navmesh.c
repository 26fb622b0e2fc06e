// The navigation mesh: each sector cut into triangles by ear clipping, its holes first
// bridged into their outer loop (Eberly, "Triangulation by Ear Clipping"), every test on
// the level's integer coordinates in exact 64-bit arithmetic. Triangles are joined along
// the cuts inside a sector and along portal edges to the triangle on the twin edge of the
// neighbour sector. A rebuild keeps the triangles of every sector whose outline did not
// change, so a patch that moves one vertex cuts only the sectors at that vertex again.
#include "navmesh.h"

#include <math.h>

// Polygon vertex of the ear clipper: a circular doubly linked list. `info` says what the
// polygon side leaving this vertex is: a level edge, one half of a hole bridge, or a cut
// already made (a triangle's side, joined when the next triangle takes it).
typedef struct wwEarVertex
{
	int64_t x, y;
	uint32_t prev, next;
	uint32_t info;
	uint32_t solid; // a wall edge ends or starts here
} wwEarVertex;

#define WW_INFO_BRIDGE 0x40000000u
#define WW_INFO_CUT 0x80000000u
#define WW_INFO_MASK 0x3fffffffu

typedef struct wwCutter
{
	wwContext* context;
	wwNavTri* tris;
	uint32_t count, capacity;
	wwEarVertex* v;
	uint32_t vCount, vCapacity;
	uint32_t* bridgeSide; // per bridge: the first triangle side that took one half (tri * 3 + side)
	uint32_t bridgeCount, bridgeCapacity;
	uint32_t* depth; // per loop of the sector being cut: how many of its other loops hold it
	uint32_t depthCapacity;
	bool failed;
} wwCutter;

static int64_t ww_Cross3(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy)
{
	return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

static int64_t ww_EarCross(const wwEarVertex* v, uint32_t a, uint32_t b, uint32_t c)
{
	return ww_Cross3(v[a].x, v[a].y, v[b].x, v[b].y, v[c].x, v[c].y);
}

static bool ww_Grow(wwCutter* c, void** array, uint32_t* capacity, uint32_t needed, size_t size)
{
	if (needed <= *capacity)
		return true;
	uint32_t next = *capacity ? *capacity : 64;
	while (next < needed)
		next *= 2;
	void* grown = ww_Alloc(c->context, size * next);
	if (grown == NULL)
	{
		c->failed = true;
		return false;
	}
	if (*array != NULL)
	{
		memcpy(grown, *array, size * *capacity);
		ww_Free(c->context, *array);
	}
	*array = grown;
	*capacity = next;
	return true;
}

static uint32_t ww_AddVertex(wwCutter* c, int64_t x, int64_t y, uint32_t info)
{
	if (!ww_Grow(c, (void**)&c->v, &c->vCapacity, c->vCount + 1, sizeof(wwEarVertex)))
		return WW_NAV_NONE;
	wwEarVertex* e = c->v + c->vCount;
	e->x = x;
	e->y = y;
	e->info = info;
	e->solid = 0;
	e->prev = e->next = c->vCount;
	return c->vCount++;
}

// A triangle side takes a polygon side: a level edge stays unjoined (portals are joined
// later, across sectors); a cut or a bridge half is joined to the side that took its other half.
static void ww_TakeSide(wwCutter* c, uint32_t tri, uint32_t side, uint32_t info)
{
	wwNavTri* t = c->tris + tri;
	t->next[side] = WW_NAV_NONE;
	t->edge[side] = WW_NAV_NONE;
	uint32_t other = WW_NAV_NONE;
	if (info & WW_INFO_CUT)
		other = info & ~WW_INFO_CUT;
	else if (info & WW_INFO_BRIDGE)
	{
		uint32_t k = info & WW_INFO_MASK;
		if (c->bridgeSide[k] == WW_NAV_NONE)
			c->bridgeSide[k] = tri * 3 + side;
		else
			other = c->bridgeSide[k];
	}
	else
		t->edge[side] = info;
	if (other != WW_NAV_NONE)
	{
		t->next[side] = other / 3;
		c->tris[other / 3].next[other % 3] = tri;
	}
}

// A polygon vertex on a wall: a side into it or out of it is a solid edge (or a blocking one).
static bool ww_CornerSolid(const wwCutter* c, uint32_t i)
{
	return c->v[i].solid != 0;
}

// Emits triangle (a, b, d) of the polygon (b is the ear's tip) and removes b; `last`: the
// polygon's last triangle, whose third side is the polygon's side d -> a, not a new cut.
static void ww_ClipEar(wwCutter* c, int32_t sector, uint32_t a, uint32_t b, uint32_t d, bool last)
{
	if (!ww_Grow(c, (void**)&c->tris, &c->capacity, c->count + 1, sizeof(wwNavTri)))
		return;
	wwEarVertex* v = c->v;
	uint32_t tri = c->count++;
	wwNavTri* t = c->tris + tri;
	t->x[0] = (int32_t)v[a].x;
	t->y[0] = (int32_t)v[a].y;
	t->x[1] = (int32_t)v[b].x;
	t->y[1] = (int32_t)v[b].y;
	t->x[2] = (int32_t)v[d].x;
	t->y[2] = (int32_t)v[d].y;
	t->sector = sector;
	t->solid = (uint32_t)ww_CornerSolid(c, a) | (uint32_t)ww_CornerSolid(c, b) << 1 | (uint32_t)ww_CornerSolid(c, d) << 2;
	ww_TakeSide(c, tri, 0, v[a].info);
	ww_TakeSide(c, tri, 1, v[b].info);
	if (last)
	{
		ww_TakeSide(c, tri, 2, v[d].info);
		return;
	}
	t->next[2] = WW_NAV_NONE;
	t->edge[2] = WW_NAV_NONE;
	v[a].next = d;
	v[d].prev = a;
	v[a].info = WW_INFO_CUT | (tri * 3 + 2);
}

static bool ww_SamePoint(const wwEarVertex* p, const wwEarVertex* q)
{
	return p->x == q->x && p->y == q->y;
}

// Is q strictly inside the corner of triangle (p0, p1, p2) at p1 (counter-clockwise)?
static bool ww_InCorner(const wwEarVertex* p0, const wwEarVertex* p1, const wwEarVertex* p2, const wwEarVertex* q)
{
	return ww_Cross3(p0->x, p0->y, p1->x, p1->y, q->x, q->y) > 0 && ww_Cross3(p1->x, p1->y, p2->x, p2->y, q->x, q->y) > 0;
}

// Is b (between a and d) an ear? strict 0: no other vertex inside the triangle or on its
// sides; 1: none strictly inside (touching loops); 2: any convex corner will do (the data
// is not a simple polygon: the area check tells). Every vertex is tested, convex ones too:
// where holes touch the outline (a weakly simple polygon) a convex vertex can be inside
// with no reflex one. A vertex at one of the corners (a bridge's copy, a touching hole)
// must not have a side leaving into the triangle's corner there.
static bool ww_IsEar(const wwEarVertex* v, uint32_t a, uint32_t b, uint32_t d, int mode)
{
	if (ww_EarCross(v, a, b, d) <= 0)
		return false;
	if (mode == 2)
		return true;
	for (uint32_t p = v[d].next; p != a; p = v[p].next)
	{
		const wwEarVertex* q = v + p;
		const wwEarVertex* corner[3][3] = { { v + d, v + a, v + b }, { v + a, v + b, v + d }, { v + b, v + d, v + a } };
		bool at = false;
		for (int k = 0; k < 3; ++k)
		{
			if (!ww_SamePoint(q, corner[k][1]))
				continue;
			at = true;
			const wwEarVertex *qp = v + q->prev, *qn = v + q->next;
			if (ww_InCorner(corner[k][0], corner[k][1], corner[k][2], qp) ||
				ww_InCorner(corner[k][0], corner[k][1], corner[k][2], qn))
				return false;
			// Its sides run back along the triangle's two sides there: the polygon folds onto itself (no area).
			if (ww_SamePoint(qp, corner[k][2]) && ww_SamePoint(qn, corner[k][0]))
				return false;
		}
		if (at)
			continue;
		int64_t d1 = ww_Cross3(v[a].x, v[a].y, v[b].x, v[b].y, q->x, q->y);
		int64_t d2 = ww_Cross3(v[b].x, v[b].y, v[d].x, v[d].y, q->x, q->y);
		int64_t d3 = ww_Cross3(v[d].x, v[d].y, v[a].x, v[a].y, q->x, q->y);
		if (mode == 0 ? (d1 >= 0 && d2 >= 0 && d3 >= 0) : (d1 > 0 && d2 > 0 && d3 > 0))
			return false;
	}
	return true;
}

// The side info's triangle side (tri * 3 + side), WW_NAV_NONE for a level edge or an
// untaken bridge half.
static uint32_t ww_InfoSide(const wwCutter* c, uint32_t info)
{
	if (info & WW_INFO_CUT)
		return info & ~WW_INFO_CUT;
	if (info & WW_INFO_BRIDGE)
		return c->bridgeSide[info & WW_INFO_MASK];
	return WW_NAV_NONE;
}

// What is left has no area: sides lying on each other in opposite directions. Each pair is
// one segment: two cuts join their triangles; a cut on a level edge is that edge.
static void ww_ZipRemainder(wwCutter* c, uint32_t start)
{
	wwEarVertex* v = c->v;
	for (uint32_t p = start;; p = v[p].next)
	{
		for (uint32_t q = v[p].next; q != start; q = v[q].next)
		{
			if (!ww_SamePoint(v + q, v + v[p].next) || !ww_SamePoint(v + v[q].next, v + p))
				continue;
			uint32_t sp = ww_InfoSide(c, v[p].info), sq = ww_InfoSide(c, v[q].info);
			if (sp != WW_NAV_NONE && sq != WW_NAV_NONE)
			{
				c->tris[sp / 3].next[sp % 3] = sq / 3;
				c->tris[sq / 3].next[sq % 3] = sp / 3;
			}
			else if (sp != WW_NAV_NONE && !(v[q].info & (WW_INFO_CUT | WW_INFO_BRIDGE)))
				c->tris[sp / 3].edge[sp % 3] = v[q].info;
			else if (sq != WW_NAV_NONE && !(v[p].info & (WW_INFO_CUT | WW_INFO_BRIDGE)))
				c->tris[sq / 3].edge[sq % 3] = v[p].info;
			break;
		}
		if (v[p].next == start)
			break;
	}
}

static int64_t ww_RingDoubleArea(const wwEarVertex* v, uint32_t start)
{
	int64_t sum = 0;
	uint32_t p = start;
	do
	{
		sum += v[p].x * v[v[p].next].y - v[v[p].next].x * v[p].y;
		p = v[p].next;
	} while (p != start);
	return sum;
}

// Cuts the polygon starting at `start` (n vertices, counter-clockwise) into triangles.
static void ww_CutPolygon(wwCutter* c, int32_t sector, uint32_t start, uint32_t n)
{
	wwEarVertex* v = c->v;
	uint32_t b = start, stall = 0;
	int mode = 0;
	while (n > 3 && !c->failed)
	{
		uint32_t a = v[b].prev, d = v[b].next;
		bool ear = ww_IsEar(v, a, b, d, mode);
		// Last resort: a corner going straight on (all left are collinear) leaves as a flat triangle.
		if (!ear && mode == 3 && ww_EarCross(v, a, b, d) == 0)
			ear = true;
		if (ear)
		{
			ww_ClipEar(c, sector, a, b, d, false);
			v = c->v;
			n -= 1;
			b = d;
			stall = 0;
			if (mode >= 2)
				mode = 0; // a forced cut: look for proper ears again
			continue;
		}
		b = d;
		if (++stall > n)
		{
			if (ww_RingDoubleArea(v, b) == 0)
			{
				ww_ZipRemainder(c, b);
				return;
			}
			if (mode == 3)
				return; // nothing left to cut (the area check marks the sector)
			mode += 1;
			stall = 0;
		}
	}
	if (n == 3 && !c->failed)
	{
		uint32_t a = v[b].prev, d = v[b].next;
		if (ww_EarCross(v, a, b, d) >= 0)
			ww_ClipEar(c, sector, a, b, d, true);
	}
}

// ---- one sector ----

// Even-odd crossing test of point (px, py) / 2 (doubled coordinates) against one loop.
static bool ww_LoopContains2(const wwLevel* level, const wwLoop* loop, int64_t px, int64_t py)
{
	bool odd = false;
	for (uint32_t k = 0; k < loop->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + loop->firstEdge + k;
		int64_t ax = 2 * (int64_t)e->ax, ay = 2 * (int64_t)e->ay, bx = 2 * (int64_t)e->bx, by = 2 * (int64_t)e->by;
		if ((ay > py) != (by > py))
		{
			// x of the crossing > px  <=>  (px - ax) * (by - ay) < (py - ay) * (bx - ax), signs by the edge's direction
			int64_t lhs = (px - ax) * (by - ay), rhs = (py - ay) * (bx - ax);
			if (by > ay ? lhs < rhs : lhs > rhs)
				odd = !odd;
		}
	}
	return odd;
}

static int64_t ww_LoopDoubleArea(const wwLevel* level, const wwLoop* loop)
{
	int64_t sum = 0;
	for (uint32_t k = 0; k < loop->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + loop->firstEdge + k;
		sum += (int64_t)e->ax * e->by - (int64_t)e->bx * e->ay;
	}
	return sum;
}

// Adds loop l's vertices as a ring, counter-clockwise for an outer loop (flip = the
// level's loops wind the other way), returns the ring's first vertex and writes its
// vertex of least x (ties: least y) to *leftmost.
static uint32_t ww_AddRing(wwCutter* c, const wwLevel* level, const wwLoop* loop, bool flip, uint32_t* leftmost)
{
	uint32_t first = c->vCount, n = loop->edgeCount;
	for (uint32_t k = 0; k < n; ++k)
	{
		// Reversed: vertex k is edge (n - 1 - k)'s b end, and its side is that edge.
		const wwEdge* e = level->edges + loop->firstEdge + (flip ? n - 1 - k : k);
		uint32_t info = loop->firstEdge + (flip ? n - 1 - k : k);
		if (ww_AddVertex(c, flip ? e->bx : e->ax, flip ? e->by : e->ay, info) == WW_NAV_NONE)
			return WW_NAV_NONE;
	}
	wwEarVertex* v = c->v;
	uint32_t best = first;
	for (uint32_t k = 0; k < n; ++k)
	{
		uint32_t i = first + k;
		// The edge leaving this vertex and the one arriving (the ring's previous side).
		const wwEdge* out = level->edges + v[i].info;
		const wwEdge* in = level->edges + v[first + (k + n - 1) % n].info;
		v[i].solid = out->isWall || in->isWall;
		v[i].next = first + (k + 1) % n;
		v[i].prev = first + (k + n - 1) % n;
		if (v[i].x < v[best].x || (v[i].x == v[best].x && v[i].y < v[best].y))
			best = i;
	}
	*leftmost = best;
	return first;
}

// The bridge's sector test: can a cut leave vertex a toward b (b inside the corner at a)?
static bool ww_LocallyInside(const wwEarVertex* v, uint32_t a, int64_t bx, int64_t by)
{
	uint32_t p = v[a].prev, n = v[a].next;
	if (ww_EarCross(v, p, a, n) >= 0)
		return ww_Cross3(v[a].x, v[a].y, bx, by, v[n].x, v[n].y) <= 0 && ww_Cross3(v[a].x, v[a].y, v[p].x, v[p].y, bx, by) <= 0;
	return ww_Cross3(v[a].x, v[a].y, bx, by, v[p].x, v[p].y) > 0 || ww_Cross3(v[a].x, v[a].y, v[n].x, v[n].y, bx, by) > 0;
}

// The outer ring's vertex to bridge hole vertex h to: cast a ray from h to -x, take the
// nearest crossed side going down (the ring's left boundary), then among the ring's
// vertices inside the triangle h, crossing, side end the one nearest the ray in angle.
static uint32_t ww_FindBridge(const wwEarVertex* v, uint32_t outer, uint32_t h)
{
	int64_t hx = v[h].x, hy = v[h].y;
	double best = -INFINITY;
	uint32_t m = WW_NAV_NONE, p = outer;
	do
	{
		uint32_t q = v[p].next;
		if (hy <= v[p].y && hy >= v[q].y && v[q].y != v[p].y)
		{
			double x = (double)v[p].x + (double)(hy - v[p].y) * (double)(v[q].x - v[p].x) / (double)(v[q].y - v[p].y);
			if (x <= (double)hx && x > best)
			{
				best = x;
				m = v[p].x < v[q].x ? p : q;
			}
		}
		p = q;
	} while (p != outer);
	if (m == WW_NAV_NONE)
		return WW_NAV_NONE;
	// Vertices inside the triangle (h, crossing, m): the one with the least angle to the ray wins.
	int64_t mx = v[m].x, my = v[m].y;
	uint32_t stop = m;
	int64_t bestDy = -1, bestDx = 1;
	p = m;
	do
	{
		int64_t px = v[p].x, py = v[p].y;
		if (hx >= px && px >= mx && hx != px)
		{
			// Inside (or on) the triangle with corners h, (best, hy), m, either winding.
			double ax = (double)hx, ay = (double)hy, bx = best, by = (double)hy, cx = (double)mx, cy = (double)my;
			double d1 = (bx - ax) * ((double)py - ay) - (by - ay) * ((double)px - ax);
			double d2 = (cx - bx) * ((double)py - by) - (cy - by) * ((double)px - bx);
			double d3 = (ax - cx) * ((double)py - cy) - (ay - cy) * ((double)px - cx);
			bool inside = (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
			if (inside && ww_LocallyInside(v, p, hx, hy))
			{
				int64_t dy = py > hy ? py - hy : hy - py, dx = hx - px; // tan = dy / dx
				bool better = bestDy < 0 || dy * bestDx < bestDy * dx ||
					(dy * bestDx == bestDy * dx && (px > v[m].x || (px == v[m].x && p != m)));
				if (better)
				{
					m = p;
					bestDy = dy;
					bestDx = dx;
				}
			}
		}
		p = v[p].next;
	} while (p != stop);
	return m;
}

// Splices the hole's ring (through h) into the outer ring at m: m -> h -> ... -> h' -> m' -> m.next.
static void ww_Bridge(wwCutter* c, uint32_t m, uint32_t h)
{
	if (!ww_Grow(c, (void**)&c->bridgeSide, &c->bridgeCapacity, c->bridgeCount + 1, sizeof(uint32_t)))
		return;
	uint32_t k = c->bridgeCount++;
	c->bridgeSide[k] = WW_NAV_NONE;
	uint32_t h2 = ww_AddVertex(c, c->v[h].x, c->v[h].y, WW_INFO_BRIDGE | k);
	uint32_t m2 = ww_AddVertex(c, c->v[m].x, c->v[m].y, c->v[m].info);
	if (h2 == WW_NAV_NONE || m2 == WW_NAV_NONE)
		return;
	wwEarVertex* v = c->v;
	v[h2].solid = v[h].solid;
	v[m2].solid = v[m].solid;
	uint32_t mNext = v[m].next, hPrev = v[h].prev;
	v[m].info = WW_INFO_BRIDGE | k;
	v[m].next = h;
	v[h].prev = m;
	v[hPrev].next = h2;
	v[h2].prev = hPrev;
	v[h2].next = m2;
	v[m2].prev = h2;
	v[m2].next = mNext;
	v[mNext].prev = m2;
}

#define WW_NAV_MAX_HOLES 256 // per outer loop; past it the sector is left out (its area check fails)

typedef struct wwHole
{
	uint32_t loop, leftmost;
} wwHole;

// Triangles of sector s appended to c->tris (joined among themselves). Loops are taken by
// their nesting, as the even-odd rule does (not by their winding): a loop inside an even
// number of the sector's other loops is an outer boundary, inside an odd number a hole of
// the loop just around it. Returns twice the even-odd area the triangles should cover.
static int64_t ww_CutSector(wwCutter* c, const wwLevel* level, int32_t s, uint32_t* depth)
{
	const wwSector* sec = level->sectors + s;
	int64_t expected = 0;
	for (uint32_t l = 0; l < sec->loopCount; ++l)
	{
		const wwLoop* loop = level->loops + sec->firstLoop + l;
		const wwEdge* e = level->edges + loop->firstEdge;
		int64_t px = (int64_t)e->ax + e->bx, py = (int64_t)e->ay + e->by;
		depth[l] = 0;
		for (uint32_t o = 0; o < sec->loopCount; ++o)
			depth[l] += o != l && ww_LoopContains2(level, level->loops + sec->firstLoop + o, px, py);
		int64_t area = ww_LoopDoubleArea(level, loop);
		area = area < 0 ? -area : area;
		expected += depth[l] % 2 == 0 ? area : -area;
	}
	wwHole holes[WW_NAV_MAX_HOLES];
	for (uint32_t l = 0; l < sec->loopCount && !c->failed; ++l)
	{
		const wwLoop* outer = level->loops + sec->firstLoop + l;
		int64_t area = ww_LoopDoubleArea(level, outer);
		if (depth[l] % 2 != 0 || area == 0)
			continue; // a hole: taken with its outer loop
		c->vCount = 0;
		c->bridgeCount = 0;
		uint32_t leftmost;
		uint32_t ring = ww_AddRing(c, level, outer, area < 0, &leftmost);
		if (ring == WW_NAV_NONE)
			return expected;
		uint32_t n = outer->edgeCount, holeCount = 0;
		for (uint32_t h = 0; h < sec->loopCount && holeCount < WW_NAV_MAX_HOLES; ++h)
		{
			const wwLoop* hole = level->loops + sec->firstLoop + h;
			int64_t holeArea = ww_LoopDoubleArea(level, hole);
			if (depth[h] != depth[l] + 1 || holeArea == 0)
				continue;
			const wwEdge* e = level->edges + hole->firstEdge;
			if (!ww_LoopContains2(level, outer, (int64_t)e->ax + e->bx, (int64_t)e->ay + e->by))
				continue;
			if (ww_AddRing(c, level, hole, holeArea > 0, &holes[holeCount].leftmost) == WW_NAV_NONE)
				return expected;
			holes[holeCount].loop = h;
			n += hole->edgeCount;
			holeCount++;
		}
		// Bridge the holes from the leftmost one (each bridge sees the holes bridged before).
		for (uint32_t i = 1; i < holeCount; ++i)
		{
			wwHole x = holes[i];
			uint32_t j = i;
			const wwEarVertex* v = c->v;
			while (j > 0 &&
				(v[holes[j - 1].leftmost].x > v[x.leftmost].x ||
					(v[holes[j - 1].leftmost].x == v[x.leftmost].x && v[holes[j - 1].leftmost].y > v[x.leftmost].y)))
			{
				holes[j] = holes[j - 1];
				j--;
			}
			holes[j] = x;
		}
		for (uint32_t i = 0; i < holeCount && !c->failed; ++i)
		{
			uint32_t m = ww_FindBridge(c->v, ring, holes[i].leftmost);
			if (m == WW_NAV_NONE)
				continue; // not inside after all: left out (the area check tells)
			ww_Bridge(c, m, holes[i].leftmost);
			n += 2;
		}
		if (!c->failed)
			ww_CutPolygon(c, s, ring, n);
	}
	return expected;
}

// ---- the whole mesh ----

static uint64_t ww_SectorSignature(const wwLevel* level, const wwSector* sec)
{
	// The first edge's index too: the triangles name their edges by index.
	uint64_t h = 0xcbf29ce484222325ull;
	h = (h ^ sec->firstEdge) * 0x100000001b3ull;
	h = (h ^ sec->loopCount) * 0x100000001b3ull;
	for (uint32_t l = 0; l < sec->loopCount; ++l)
		h = (h ^ level->loops[sec->firstLoop + l].edgeCount) * 0x100000001b3ull;
	for (uint32_t k = 0; k < sec->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + sec->firstEdge + k;
		h = (h ^ (uint32_t)e->ax) * 0x100000001b3ull;
		h = (h ^ (uint32_t)e->ay) * 0x100000001b3ull;
	}
	return h;
}

// What the joins across a sector's edges depend on: each edge's neighbour and whether it blocks.
static uint64_t ww_SectorLinkSignature(const wwLevel* level, const wwSector* sec)
{
	uint64_t h = 0xcbf29ce484222325ull;
	for (uint32_t k = 0; k < sec->edgeCount; ++k)
	{
		const wwEdge* e = level->edges + sec->firstEdge + k;
		h = (h ^ (uint32_t)e->neighbor) * 0x100000001b3ull;
		h = (h ^ e->isWall) * 0x100000001b3ull;
	}
	return h;
}

void ww_DestroyNavMesh(wwContext* context, wwNavMesh* m)
{
	ww_Free(context, m->linkSignature);
	ww_Free(context, m->tris);
	ww_Free(context, m->sectorFirst);
	ww_Free(context, m->signature);
	ww_Free(context, m->meshed);
	ww_Free(context, m->node);
	ww_Free(context, m->heap);
	ww_Free(context, m->sectorMark);
	ww_Free(context, m->corridorList);
	ww_NavClearLandmarks(context, m);
	memset(m, 0, sizeof(*m));
}

int64_t ww_NavSectorDoubleArea(const wwNavMesh* m, int32_t s)
{
	if (s < 0 || (uint32_t)s >= m->sectorCount)
		return -1;
	int64_t sum = 0;
	for (uint32_t t = m->sectorFirst[s]; t < m->sectorFirst[s + 1]; ++t)
	{
		const wwNavTri* tri = m->tris + t;
		sum += ww_Cross3(tri->x[0], tri->y[0], tri->x[1], tri->y[1], tri->x[2], tri->y[2]);
	}
	return sum;
}

// Is side k of tri on a level edge that a neighbour sector shares and nothing blocks?
static bool ww_PortalSide(const wwLevel* level, const wwNavTri* tri, uint32_t k)
{
	if (tri->edge[k] == WW_NAV_NONE)
		return false;
	const wwEdge* e = level->edges + tri->edge[k];
	return e->neighbor >= 0 && !e->isWall;
}

// Joins each of the `count` portal sides listed (tri * 3 + side, in ascending order, their
// links cleared) to the side on its twin edge among them (the same segment, reversed, in
// the neighbour sector) through an open-addressing table of the sides' end points.
static bool ww_JoinSides(wwContext* context, wwNavMesh* m, const wwLevel* level, const uint32_t* list, uint32_t count)
{
	if (count == 0)
		return true;
	uint32_t size = 16;
	while (size < 2 * count)
		size *= 2;
	uint32_t* table = ww_Alloc(context, sizeof(uint32_t) * size);
	if (table == NULL)
		return false;
	memset(table, 0xff, sizeof(uint32_t) * size);
	for (uint32_t n = 0; n < count; ++n)
	{
		uint32_t t = list[n] / 3, k = list[n] % 3;
		const wwNavTri* tri = m->tris + t;
		const wwEdge* e = level->edges + tri->edge[k];
		uint32_t k1 = (k + 1) % 3;
		int32_t ax = tri->x[k], ay = tri->y[k], bx = tri->x[k1], by = tri->y[k1];
		// Look for the twin (b -> a in the neighbour), else file this side under a -> b.
		uint64_t twinKey = ((uint64_t)(uint32_t)bx * 0x9e3779b1u) ^ ((uint64_t)(uint32_t)by * 0x85ebca77u) ^
			((uint64_t)(uint32_t)ax * 0xc2b2ae3du) ^ ((uint64_t)(uint32_t)ay * 0x27d4eb2fu);
		uint64_t ownKey = ((uint64_t)(uint32_t)ax * 0x9e3779b1u) ^ ((uint64_t)(uint32_t)ay * 0x85ebca77u) ^
			((uint64_t)(uint32_t)bx * 0xc2b2ae3du) ^ ((uint64_t)(uint32_t)by * 0x27d4eb2fu);
		bool joined = false;
		for (uint32_t i = (uint32_t)(twinKey ^ (twinKey >> 29)) & (size - 1); table[i] != WW_NAV_NONE; i = (i + 1) & (size - 1))
		{
			uint32_t u = table[i] / 3, j = table[i] % 3, j1 = (j + 1) % 3;
			wwNavTri* o = m->tris + u;
			if (o->next[j] == WW_NAV_NONE && o->x[j] == bx && o->y[j] == by && o->x[j1] == ax && o->y[j1] == ay &&
				o->sector == e->neighbor && level->edges[o->edge[j]].neighbor == tri->sector)
			{
				o->next[j] = t;
				m->tris[t].next[k] = u;
				joined = true;
				break;
			}
		}
		if (joined)
			continue;
		uint32_t i = (uint32_t)(ownKey ^ (ownKey >> 29)) & (size - 1);
		while (table[i] != WW_NAV_NONE)
			i = (i + 1) & (size - 1);
		table[i] = t * 3 + k;
	}
	ww_Free(context, table);
	return true;
}

// Portal sides left without a twin.
static uint32_t ww_CountUnlinked(const wwNavMesh* m, const wwLevel* level)
{
	uint32_t unlinked = 0;
	for (uint32_t t = 0; t < m->triCount; ++t)
		for (uint32_t k = 0; k < 3; ++k)
			unlinked += m->tris[t].next[k] == WW_NAV_NONE && ww_PortalSide(level, m->tris + t, k);
	return unlinked;
}

// Joins every portal side of the mesh.
static bool ww_LinkPortals(wwContext* context, wwNavMesh* m, const wwLevel* level)
{
	uint32_t count = 0;
	for (uint32_t t = 0; t < m->triCount; ++t)
		for (uint32_t k = 0; k < 3; ++k)
			if (m->tris[t].edge[k] != WW_NAV_NONE)
			{
				m->tris[t].next[k] = WW_NAV_NONE;
				count += ww_PortalSide(level, m->tris + t, k);
			}
	uint32_t* list = ww_Alloc(context, sizeof(uint32_t) * (count + 1));
	if (list == NULL)
		return false;
	uint32_t n = 0;
	for (uint32_t t = 0; t < m->triCount; ++t)
		for (uint32_t k = 0; k < 3; ++k)
			if (ww_PortalSide(level, m->tris + t, k))
				list[n++] = t * 3 + k;
	bool ok = ww_JoinSides(context, m, level, list, n);
	ww_Free(context, list);
	m->unlinked = ww_CountUnlinked(m, level);
	return ok;
}

// The clearances a search checks per side and per turn (path.c: ww_SidePassable,
// ww_TurnFits), worked out once the triangles are joined: a wall side is one with no
// triangle beyond or a blocking level edge.
static void ww_NavClearances(wwNavMesh* m, const wwLevel* level, uint32_t first, uint32_t end)
{
	for (uint32_t t = first; t < end; ++t)
	{
		wwNavTri* tri = m->tris + t;
		for (uint32_t k = 0; k < 3; ++k)
		{
			uint32_t k1 = (k + 1) % 3, k2 = (k + 2) % 3;
			tri->cutClear2[k] = INFINITY;
			if (tri->edge[k] == WW_NAV_NONE && (tri->solid >> k & 1u) && (tri->solid >> k1 & 1u))
			{
				double dx = (double)tri->x[k1] - tri->x[k], dy = (double)tri->y[k1] - tri->y[k];
				tri->cutClear2[k] = dx * dx + dy * dy;
			}
			// Corner k and the side opposite it, k + 1 (from corner k + 1 to k + 2).
			tri->turnClear2[k] = INFINITY;
			bool wall = tri->next[k1] == WW_NAV_NONE || (tri->edge[k1] != WW_NAV_NONE && level->edges[tri->edge[k1]].isWall);
			if ((tri->solid >> k & 1u) && wall)
			{
				wwVec2 c = wwMakeVec2(tri->x[k], tri->y[k]);
				wwVec2 q = wwNearestPointOnSegment(wwMakeVec2(tri->x[k1], tri->y[k1]), wwMakeVec2(tri->x[k2], tri->y[k2]), c);
				tri->turnClear2[k] = (q.x - c.x) * (q.x - c.x) + (q.y - c.y) * (q.y - c.y);
			}
		}
	}
}

bool ww_BuildNavMesh(wwContext* context, wwNavMesh* m, const wwNavMesh* previous, const wwLevel* level)
{
	memset(m, 0, sizeof(*m));
	uint32_t S = level->sectorCount;
	m->sectorCount = S;
	m->sectorFirst = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	m->signature = ww_Alloc(context, sizeof(uint64_t) * (S + 1));
	m->linkSignature = ww_Alloc(context, sizeof(uint64_t) * (S + 1));
	m->meshed = ww_Alloc(context, S + 1);
	wwCutter c = { .context = context };
	if (m->sectorFirst == NULL || m->signature == NULL || m->linkSignature == NULL || m->meshed == NULL)
		goto fail;
	for (uint32_t s = 0; s < S && !c.failed; ++s)
	{
		const wwSector* sec = level->sectors + s;
		m->sectorFirst[s] = c.count;
		m->signature[s] = ww_SectorSignature(level, sec);
		m->linkSignature[s] = ww_SectorLinkSignature(level, sec);
		if (previous != NULL && s < previous->sectorCount && previous->signature[s] == m->signature[s])
		{
			// Unchanged outline: the same triangles, their cuts moved to the new numbering.
			uint32_t from = previous->sectorFirst[s], n = previous->sectorFirst[s + 1] - from;
			if (!ww_Grow(&c, (void**)&c.tris, &c.capacity, c.count + n, sizeof(wwNavTri)))
				break;
			for (uint32_t t = 0; t < n; ++t)
			{
				wwNavTri tri = previous->tris[from + t];
				for (int k = 0; k < 3; ++k)
					tri.next[k] =
						tri.edge[k] == WW_NAV_NONE && tri.next[k] != WW_NAV_NONE ? tri.next[k] - from + c.count : WW_NAV_NONE;
				c.tris[c.count + t] = tri;
			}
			c.count += n;
			m->meshed[s] = previous->meshed[s];
			continue;
		}
		m->rebuilt += 1;
		int64_t expected = -1;
		if (sec->edgeCount <= WW_NAV_MAX_SECTOR_EDGES &&
			ww_Grow(&c, (void**)&c.depth, &c.depthCapacity, sec->loopCount, sizeof(uint32_t)))
			expected = ww_CutSector(&c, level, (int32_t)s, c.depth);
		uint32_t first = m->sectorFirst[s];
		int64_t area = 0;
		for (uint32_t t = first; t < c.count; ++t)
			area += ww_Cross3(c.tris[t].x[0], c.tris[t].y[0], c.tris[t].x[1], c.tris[t].y[1], c.tris[t].x[2], c.tris[t].y[2]);
		m->meshed[s] = c.count > first && area == expected;
		if (!m->meshed[s])
			c.count = first; // no triangles rather than wrong ones: paths there stay straight
	}
	if (c.failed)
		goto fail;
	m->sectorFirst[S] = c.count;
	m->tris = c.tris;
	m->triCount = c.count;
	c.tris = NULL;
	for (uint32_t s = 0; s < S; ++s)
		m->unmeshed += !m->meshed[s];
	uint32_t T = m->triCount + 1;
	m->node = ww_Alloc(context, sizeof(wwNavNode) * T);
	m->heap = ww_Alloc(context, sizeof(wwNavOpen) * T);
	m->sectorMark = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	m->corridorList = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	if (m->sectorMark)
		memset(m->sectorMark, 0, sizeof(uint32_t) * (S + 1));
	if (!m->sectorMark || !m->corridorList || !m->node || !m->heap || !ww_LinkPortals(context, m, level))
		goto fail;
	ww_NavClearances(m, level, 0, m->triCount);
	memset(m->node, 0, sizeof(wwNavNode) * T);
	ww_Free(context, c.v);
	ww_Free(context, c.bridgeSide);
	ww_Free(context, c.depth);
	return true;
fail:
	ww_Free(context, c.tris);
	ww_Free(context, c.v);
	ww_Free(context, c.bridgeSide);
	ww_Free(context, c.depth);
	ww_DestroyNavMesh(context, m);
	return false;
}

// ---- patching in place ----

#define WW_NAV_PATCH_MAX_SECTORS 64 // more sectors changed than this: a whole build is as quick

static void ww_FreeCutter(wwCutter* c)
{
	ww_Free(c->context, c->tris);
	ww_Free(c->context, c->v);
	ww_Free(c->context, c->bridgeSide);
	ww_Free(c->context, c->depth);
}

// Triangles of the sectors whose outline changed, cut into c (sector i's from first[i]);
// false unless each sector gets as many triangles as it had (then they fit in place).
static bool ww_RecutInto(wwCutter* c, const wwNavMesh* m, const wwLevel* level, const uint32_t* list, const uint64_t* signature,
	uint32_t n, uint32_t* first)
{
	for (uint32_t i = 0; i < n; ++i)
	{
		uint32_t s = list[i];
		const wwSector* sec = level->sectors + s;
		first[i] = c->count;
		if (signature[i] == m->signature[s])
			continue;
		int64_t expected = -1;
		if (sec->edgeCount <= WW_NAV_MAX_SECTOR_EDGES &&
			ww_Grow(c, (void**)&c->depth, &c->depthCapacity, sec->loopCount, sizeof(uint32_t)))
			expected = ww_CutSector(c, level, (int32_t)s, c->depth);
		if (c->failed)
			return false;
		int64_t area = 0;
		for (uint32_t t = first[i]; t < c->count; ++t)
			area +=
				ww_Cross3(c->tris[t].x[0], c->tris[t].y[0], c->tris[t].x[1], c->tris[t].y[1], c->tris[t].x[2], c->tris[t].y[2]);
		if (!(c->count > first[i] && area == expected))
			c->count = first[i];
		if (c->count - first[i] != m->sectorFirst[s + 1] - m->sectorFirst[s])
			return false;
	}
	first[n] = c->count;
	return true;
}

// Sorts the few sectors listed (insertion sort: at most a few hundred).
static void ww_SortSectors(uint32_t* list, uint32_t n)
{
	for (uint32_t i = 1; i < n; ++i)
	{
		uint32_t x = list[i], j = i;
		while (j > 0 && list[j - 1] > x)
		{
			list[j] = list[j - 1];
			j--;
		}
		list[j] = x;
	}
}

bool ww_PatchNavMesh(wwContext* context, wwNavMesh* m, const wwLevel* level)
{
	uint32_t S = level->sectorCount;
	if (m->tris == NULL || m->sectorCount != S)
		return false;
	uint32_t changed[WW_NAV_PATCH_MAX_SECTORS + 1], n = 0;
	uint64_t signature[WW_NAV_PATCH_MAX_SECTORS], link[WW_NAV_PATCH_MAX_SECTORS];
	for (uint32_t s = 0; s < S; ++s)
	{
		uint64_t sig = ww_SectorSignature(level, level->sectors + s), ls = ww_SectorLinkSignature(level, level->sectors + s);
		if (sig == m->signature[s] && ls == m->linkSignature[s])
			continue;
		if (n == WW_NAV_PATCH_MAX_SECTORS)
			return false;
		changed[n] = s;
		signature[n] = sig;
		link[n++] = ls;
	}
	m->rebuilt = 0;
	if (n == 0)
		return true;
	ww_NavClearLandmarks(context, m);
	// Cut first and gather what is to be joined again: nothing in the mesh changes until all fits.
	wwCutter c = { .context = context };
	uint32_t first[WW_NAV_PATCH_MAX_SECTORS + 1];
	uint8_t* mark = ww_Alloc(context, S + 1); // 1 changed, 2 a neighbour of one
	uint32_t* around = ww_Alloc(context, sizeof(uint32_t) * (S + 1)); // changed sectors and their neighbours
	bool ok = mark != NULL && around != NULL && ww_RecutInto(&c, m, level, changed, signature, n, first);
	uint32_t count = 0, sideCount = 0;
	if (ok)
	{
		memset(mark, 0, S + 1);
		for (uint32_t i = 0; i < n; ++i)
		{
			mark[changed[i]] = 1;
			around[count++] = changed[i];
		}
		for (uint32_t i = 0; i < n; ++i)
		{
			const wwSector* sec = level->sectors + changed[i];
			for (uint32_t k = 0; k < sec->edgeCount; ++k)
			{
				int32_t nb = level->edges[sec->firstEdge + k].neighbor;
				if (nb >= 0 && (uint32_t)nb < S && mark[nb] == 0)
				{
					mark[nb] = 2;
					around[count++] = (uint32_t)nb;
				}
			}
		}
		ww_SortSectors(around, count);
		for (uint32_t i = 0; i < count; ++i)
			sideCount += 3 * (m->sectorFirst[around[i] + 1] - m->sectorFirst[around[i]]);
	}
	uint32_t* sides = ok ? ww_Alloc(context, sizeof(uint32_t) * (sideCount + 1)) : NULL;
	if (sides == NULL)
	{
		ww_FreeCutter(&c);
		ww_Free(context, mark);
		ww_Free(context, around);
		return false;
	}
	// Commit: the new triangles in place, their cuts moved to the mesh's numbering.
	for (uint32_t i = 0; i < n; ++i)
	{
		uint32_t s = changed[i], to = m->sectorFirst[s];
		if (signature[i] != m->signature[s])
			m->rebuilt += 1;
		for (uint32_t t = first[i]; t < first[i + 1]; ++t)
		{
			wwNavTri tri = c.tris[t];
			for (int k = 0; k < 3; ++k)
				if (tri.edge[k] == WW_NAV_NONE && tri.next[k] != WW_NAV_NONE)
					tri.next[k] = tri.next[k] - first[i] + to;
			m->tris[to + t - first[i]] = tri;
		}
		m->signature[s] = signature[i];
		m->linkSignature[s] = link[i];
	}
	// Join again every side on an edge of a changed sector, from either side.
	uint32_t listed = 0;
	for (uint32_t i = 0; i < count; ++i)
		for (uint32_t t = m->sectorFirst[around[i]]; t < m->sectorFirst[around[i] + 1]; ++t)
			for (uint32_t k = 0; k < 3; ++k)
			{
				wwNavTri* tri = m->tris + t;
				if (tri->edge[k] == WW_NAV_NONE)
					continue;
				int32_t nb = level->edges[tri->edge[k]].neighbor;
				if (mark[tri->sector] != 1 && !(nb >= 0 && (uint32_t)nb < S && mark[nb] == 1))
					continue;
				tri->next[k] = WW_NAV_NONE;
				if (ww_PortalSide(level, tri, k))
					sides[listed++] = t * 3 + k;
			}
	ok = ww_JoinSides(context, m, level, sides, listed);
	for (uint32_t i = 0; i < count; ++i)
		ww_NavClearances(m, level, m->sectorFirst[around[i]], m->sectorFirst[around[i] + 1]);
	m->unlinked = ww_CountUnlinked(m, level);
	ww_FreeCutter(&c);
	ww_Free(context, mark);
	ww_Free(context, around);
	ww_Free(context, sides);
	return ok;
}

// ---- queries ----

static bool ww_TriContains(const wwNavTri* t, double x, double y)
{
	for (int k = 0; k < 3; ++k)
	{
		int k1 = (k + 1) % 3;
		double c = ((double)t->x[k1] - t->x[k]) * (y - t->y[k]) - ((double)t->y[k1] - t->y[k]) * (x - t->x[k]);
		if (c < 0.0)
			return false;
	}
	return true;
}

static double ww_TriDistance2(const wwNavTri* t, double x, double y)
{
	double best = INFINITY;
	for (int k = 0; k < 3; ++k)
	{
		int k1 = (k + 1) % 3;
		wwVec2 c = wwNearestPointOnSegment(wwMakeVec2(t->x[k], t->y[k]), wwMakeVec2(t->x[k1], t->y[k1]), wwMakeVec2(x, y));
		double d2 = (c.x - x) * (c.x - x) + (c.y - y) * (c.y - y);
		best = d2 < best ? d2 : best;
	}
	return best;
}

uint32_t ww_NavTriangleAt(const wwNavMesh* m, int32_t sector, double x, double y)
{
	if (sector < 0 || (uint32_t)sector >= m->sectorCount)
		return WW_NAV_NONE;
	// Containment first (three cross products a triangle), distances only for a point outside them all.
	for (uint32_t t = m->sectorFirst[sector]; t < m->sectorFirst[sector + 1]; ++t)
		if (ww_TriContains(m->tris + t, x, y))
			return t;
	uint32_t best = WW_NAV_NONE;
	double bestD2 = INFINITY;
	for (uint32_t t = m->sectorFirst[sector]; t < m->sectorFirst[sector + 1]; ++t)
	{
		double d2 = ww_TriDistance2(m->tris + t, x, y);
		if (d2 < bestD2)
		{
			bestD2 = d2;
			best = t;
		}
	}
	return best;
}

// ---- landmarks ----

typedef struct wwLandmarkOpen
{
	double d;
	uint32_t side;
} wwLandmarkOpen;

typedef struct wwLandmarkHeap
{
	wwLandmarkOpen* item;
	uint32_t size;
} wwLandmarkHeap;

static bool ww_LandmarkLess(wwLandmarkOpen a, wwLandmarkOpen b)
{
	return a.d < b.d || (a.d == b.d && a.side < b.side);
}

static void ww_LandmarkPush(wwLandmarkHeap* h, double d, uint32_t side)
{
	wwLandmarkOpen x = { d, side };
	uint32_t i = h->size++;
	while (i > 0 && ww_LandmarkLess(x, h->item[(i - 1) / 2]))
	{
		h->item[i] = h->item[(i - 1) / 2];
		i = (i - 1) / 2;
	}
	h->item[i] = x;
}

static wwLandmarkOpen ww_LandmarkPop(wwLandmarkHeap* h)
{
	wwLandmarkOpen top = h->item[0], x = h->item[--h->size];
	uint32_t i = 0;
	for (;;)
	{
		uint32_t l = 2 * i + 1, best = l;
		if (l >= h->size)
			break;
		if (l + 1 < h->size && ww_LandmarkLess(h->item[l + 1], h->item[l]))
			best = l + 1;
		if (!ww_LandmarkLess(h->item[best], x))
			break;
		h->item[i] = h->item[best];
		i = best;
	}
	if (h->size > 0)
		h->item[i] = x;
	return top;
}

static double ww_SideMidDistance(const wwNavTri* t, uint32_t a, uint32_t b)
{
	double ax = 0.5 * ((double)t->x[a] + t->x[(a + 1) % 3]), ay = 0.5 * ((double)t->y[a] + t->y[(a + 1) % 3]);
	double bx = 0.5 * ((double)t->x[b] + t->x[(b + 1) % 3]), by = 0.5 * ((double)t->y[b] + t->y[(b + 1) % 3]);
	return sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

// The side of triangle `to` that is side k of `from` seen from the other side (the same
// segment reversed), WW_NAV_NONE when there is none.
static uint32_t ww_TwinSide(const wwNavMesh* m, uint32_t from, uint32_t k)
{
	const wwNavTri *t = m->tris + from, *u = m->tris + t->next[k];
	uint32_t k1 = (k + 1) % 3;
	for (uint32_t j = 0; j < 3; ++j)
	{
		uint32_t j1 = (j + 1) % 3;
		if (u->next[j] == from && u->x[j] == t->x[k1] && u->y[j] == t->y[k1] && u->x[j1] == t->x[k] && u->y[j1] == t->y[k])
			return t->next[k] * 3 + j;
	}
	return WW_NAV_NONE;
}

// Dijkstra from side `source` over the sides with a triangle beyond: to the twin side for
// nothing, to the other sides of the same triangle by the distance between the middles.
static void ww_LandmarkDistances(
	const wwNavMesh* m, const uint8_t* open, const uint32_t* twin, uint32_t source, double* d, wwLandmarkHeap* h)
{
	uint32_t sides = 3 * m->triCount;
	for (uint32_t i = 0; i < sides; ++i)
		d[i] = INFINITY;
	h->size = 0;
	d[source] = 0.0;
	ww_LandmarkPush(h, 0.0, source);
	while (h->size > 0)
	{
		wwLandmarkOpen o = ww_LandmarkPop(h);
		if (o.d > d[o.side])
			continue;
		uint32_t t = o.side / 3, k = o.side % 3;
		const wwNavTri* tri = m->tris + t;
		uint32_t tw = twin[o.side];
		if (tw != WW_NAV_NONE && (open[t] >> k & 1u) && o.d < d[tw])
		{
			d[tw] = o.d;
			ww_LandmarkPush(h, o.d, tw);
		}
		for (uint32_t j = 0; j < 3; ++j)
		{
			uint32_t corner = (k + 1) % 3 == j ? j : k; // as path.c's ww_TurnFits
			if (j == k || tri->next[j] == WW_NAV_NONE || !(open[t] >> (3 + corner) & 1u))
				continue;
			double nd = o.d + ww_SideMidDistance(tri, k, j);
			if (nd < d[t * 3 + j])
			{
				d[t * 3 + j] = nd;
				ww_LandmarkPush(h, nd, t * 3 + j);
			}
		}
	}
}

void ww_NavClearLandmarks(wwContext* context, wwNavMesh* m)
{
	for (uint32_t i = 0; i < WW_NAV_LANDMARK_BODIES; ++i)
	{
		ww_Free(context, m->landmarks[i].d);
		ww_Free(context, m->landmarks[i].fit);
		m->landmarks[i].d = NULL;
		m->landmarks[i].fit = NULL;
		m->landmarks[i].lane = NULL;
		ww_Free(context, m->landmarks[i].gates);
		m->landmarks[i].gates = NULL;
		m->landmarks[i].gateCount = 0;
	}
}

// Labels the sides joined to side `from` through what `open` allows with `label`
// (`stack`: room for every side); returns how many.
static uint32_t ww_FloodSides(
	const wwNavMesh* m, const uint8_t* open, const uint32_t* twin, uint32_t from, uint32_t label, uint32_t* mark, uint32_t* stack)
{
	uint32_t top = 0, count = 0;
	mark[from] = label;
	stack[top++] = from;
	while (top > 0)
	{
		uint32_t i = stack[--top], t = i / 3, k = i % 3;
		count++;
		uint32_t near[3] = { twin[i] != WW_NAV_NONE && (open[t] >> k & 1u) ? twin[i] : WW_NAV_NONE, WW_NAV_NONE, WW_NAV_NONE };
		for (uint32_t j = 0, n = 1; j < 3; ++j)
		{
			uint32_t corner = (k + 1) % 3 == j ? j : k;
			if (j != k && m->tris[t].next[j] != WW_NAV_NONE && (open[t] >> (3 + corner) & 1u))
				near[n++] = t * 3 + j;
		}
		for (uint32_t n = 0; n < 3; ++n)
			if (near[n] != WW_NAV_NONE && mark[near[n]] != label)
			{
				mark[near[n]] = label;
				stack[top++] = near[n];
			}
	}
	return count;
}

// Landmarks spread by farthest points over the largest part of the level the body can
// roam (doors shut at the level's own heights cut a level into rooms): the first is that
// part's side whose middle is leftmost, each next the side of it farthest from those
// chosen. Searches elsewhere use the straight distance alone.
bool ww_NavLandmarks(wwContext* context, const wwNavMesh* m, const uint8_t* open, wwNavLandmarks* table)
{
	uint32_t sides = 3 * m->triCount;
	ww_Free(context, table->d);
	table->d = NULL;
	uint16_t* out = ww_Alloc(context, sizeof(uint16_t) * WW_NAV_LANDMARKS * sides + 1);
	uint32_t* twin = ww_Alloc(context, sizeof(uint32_t) * (sides + 1));
	uint32_t* mark = ww_Alloc(context, sizeof(uint32_t) * (sides + 1));
	uint32_t* stack = ww_Alloc(context, sizeof(uint32_t) * (3 * sides + 1));
	double* d = ww_Alloc(context, sizeof(double) * (sides + 1));
	double* nearest = ww_Alloc(context, sizeof(double) * (sides + 1)); // distance to the nearest landmark chosen
	wwLandmarkHeap h = { ww_Alloc(context, sizeof(wwLandmarkOpen) * (4 * sides + 1)), 0 }; // each relaxation pushes once
	bool ok = out && twin && mark && stack && d && nearest && h.item;
	uint32_t source = WW_NAV_NONE;
	if (ok)
	{
		for (uint32_t i = 0; i < sides; ++i)
		{
			twin[i] = m->tris[i / 3].next[i % 3] != WW_NAV_NONE ? ww_TwinSide(m, i / 3, i % 3) : WW_NAV_NONE;
			mark[i] = WW_NAV_NONE;
		}
		uint32_t best = 0, bestLabel = WW_NAV_NONE;
		for (uint32_t i = 0; i < sides; ++i)
			if (m->tris[i / 3].next[i % 3] != WW_NAV_NONE && mark[i] == WW_NAV_NONE)
			{
				uint32_t n = ww_FloodSides(m, open, twin, i, i, mark, stack);
				if (n > best)
				{
					best = n;
					bestLabel = i;
				}
			}
		double left = INFINITY, low = INFINITY;
		for (uint32_t i = 0; i < sides && bestLabel != WW_NAV_NONE; ++i)
		{
			const wwNavTri* t = m->tris + i / 3;
			uint32_t k = i % 3, k1 = (k + 1) % 3;
			double x = (double)t->x[k] + t->x[k1], y = (double)t->y[k] + t->y[k1];
			if (mark[i] == bestLabel && (x < left || (x == left && y < low)))
			{
				left = x;
				low = y;
				source = i;
			}
		}
		ok = source != WW_NAV_NONE;
	}
	if (ok)
	{
		for (uint32_t l = 0; l < WW_NAV_LANDMARKS; ++l)
		{
			uint32_t far = source;
			for (uint32_t i = 0; l > 0 && i < sides; ++i)
				if (isfinite(nearest[i]) && nearest[i] > nearest[far])
					far = i;
			ww_LandmarkDistances(m, open, twin, far, d, &h);
			for (uint32_t i = 0; i < sides; ++i)
			{
				out[i * WW_NAV_LANDMARKS + l] = d[i] < (double)WW_NAV_FAR ? (uint16_t)d[i] : (uint16_t)WW_NAV_FAR;
				nearest[i] = l == 0 || d[i] < nearest[i] ? d[i] : nearest[i];
			}
		}
		table->d = out;
	}
	else
		ww_Free(context, out);
	ww_Free(context, twin);
	ww_Free(context, mark);
	ww_Free(context, stack);
	ww_Free(context, d);
	ww_Free(context, nearest);
	ww_Free(context, h.item);
	return ok;
}
