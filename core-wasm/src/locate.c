// Sector at point: the indexed query (hot path) and the two whole-sector tests of
// the article, used brute force over all sectors for cross-checking.
#include "core.h"

// Parity of crossings of segment p->r with one candidate's segments; P = (p - r) * 256
// and the segments are stored relative to r in the same units, oriented so that r is
// left of a->b. Vertices are classified against the line p->r with one half-open
// rule (on the line counts as the non-positive side), identical for both segments
// sharing a vertex, so a segment through a vertex is counted exactly once. A crossing
// also needs p on the other side of a->b than r (op <= 0); p exactly on the edge may
// go either way. r is on no edge by construction.
static uint32_t ww_CrossingParity(const int32_t* seg, uint32_t count, double px, double py)
{
	uint32_t parity = 0;
	for (uint32_t k = 0; k < count; ++k, seg += WW_SEG_WORDS)
	{
		double ax = seg[0], ay = seg[1], bx = seg[2], by = seg[3];
		bool sideA = ax * py - ay * px > 0.0; // cross(a - r, p - r)
		bool sideB = bx * py - by * px > 0.0;
		if (sideA == sideB)
			continue;
		double op = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
		parity ^= (uint32_t)(op <= 0.0);
	}
	return parity;
}

// The grid word of the cell holding (x, y); false outside the vertex bounds, where
// no sector can contain the point (the comparisons also reject NaN).
static inline bool ww_CellWord(const wwLevel* level, double x, double y, uint32_t* word)
{
	if (!(x >= level->minX && x <= level->maxX && y >= level->minY && y <= level->maxY))
		return false;
	const wwGrid* g = &level->grid;
	int32_t cx = (int32_t)((x - g->originX) * g->invCellSize);
	int32_t cy = (int32_t)((y - g->originY) * g->invCellSize);
	cx = cx < g->width ? cx : g->width - 1;
	cy = cy < g->height ? cy : g->height - 1;
	*word = g->cells[cy * g->width + cx];
	return true;
}

int64_t ww_MixedRecordAt(const wwLevel* level, double x, double y)
{
	uint32_t word;
	if (!ww_CellWord(level, x, y, &word))
		return -1;
	return (word & WW_CELL_MIXED) ? (int64_t)(word & ~WW_CELL_MIXED) : -1;
}

int32_t ww_LocateIndexed(const wwLevel* level, double x, double y)
{
	uint32_t word;
	if (!ww_CellWord(level, x, y, &word))
		return -1;
	const wwGrid* g = &level->grid;
	if ((word & WW_CELL_MIXED) == 0)
		return (int32_t)word - 1;

	const int32_t* h = (const int32_t*)g->stream + (word & ~WW_CELL_MIXED);
	double px = x * 256.0 - h[0], py = y * 256.0 - h[1];
	int32_t background = h[2];
	uint32_t count = (uint32_t)h[3] & 0xffff, before = (uint32_t)h[3] >> 16;
	const int32_t* c = h + WW_MIXED_HEADER_WORDS;
	// Candidates are in rank order, so the first one found inside is the answer,
	// unless the background sector outranks the rest.
	for (uint32_t k = 0; k < count; ++k)
	{
		if (k == before && background >= 0)
			return background;
		uint32_t segCount = (uint32_t)c[1] & 0xffff, inside = (uint32_t)c[1] >> 16;
		if ((inside ^ ww_CrossingParity(c + WW_CANDIDATE_WORDS, segCount, px, py)) != 0)
			return c[0];
		c += WW_CANDIDATE_WORDS + WW_SEG_WORDS * segCount;
	}
	return background;
}

// Ray-crossing test (the article's Listing 2, Graphics Gems IV): a ray from p to +x;
// an edge counts when its ends are on different sides of y = py (a vertex with
// y <= py counts as below) and the divide-free x-intercept comparison says the
// crossing is to the right. Even-odd over all loops of the sector = parity of the
// total crossing count, since every edge of every loop is visited once.
bool ww_CrossingContains(const wwLevel* level, int32_t sector, double px, double py)
{
	const wwSector* s = level->sectors + sector;
	const wwEdge* e = level->edges + s->firstEdge;
	bool inside = false;
	for (uint32_t k = 0; k < s->edgeCount; ++k, ++e)
	{
		bool aAbove = e->ay > py, bAbove = e->by > py;
		if (aAbove == bAbove)
			continue;
		// Right of p when (b.y - p.y)(a.x - b.x) compares with (b.x - p.x)(a.y - b.y)
		// the way b's side says: the intercept's divide folded into the comparison.
		double lhs = ((double)e->by - py) * ((double)e->ax - e->bx);
		double rhs = ((double)e->bx - px) * ((double)e->ay - e->by);
		if ((lhs > rhs) == bAbove)
			inside = !inside;
	}
	return inside;
}

// Quadrant of v around p, counter-clockwise 0..3 (x == px counts as left, y == py as
// below: a half-open rule applied to every vertex alike).
static int ww_Quadrant(double vx, double vy, double px, double py)
{
	if (vx > px)
		return vy > py ? 0 : 3;
	return vy > py ? 1 : 2;
}

// Quadrant winding test (the article's Listing 1): each edge adds the signed number
// of quadrants it sweeps around p; a diagonal jump (2 quadrants) takes its sign from
// the exact orientation of p against the edge instead of the x-intercept divide.
// A loop sums to 4 * winding. Even-odd over loops: inside when the sum of all loop
// windings is odd (for simple loops: an odd number of loops wind around p).
bool ww_QuadrantContains(const wwLevel* level, int32_t sector, double px, double py)
{
	const wwSector* s = level->sectors + sector;
	int64_t total = 0;
	for (uint32_t li = 0; li < s->loopCount; ++li)
	{
		const wwLoop* loop = level->loops + s->firstLoop + li;
		const wwEdge* e = level->edges + loop->firstEdge;
		int q = ww_Quadrant(e->ax, e->ay, px, py);
		for (uint32_t k = 0; k < loop->edgeCount; ++k, ++e)
		{
			int next = ww_Quadrant(e->bx, e->by, px, py);
			int delta = next - q;
			if (delta == 3)
				delta = -1;
			else if (delta == -3)
				delta = 1;
			else if (delta == 2 || delta == -2)
			{
				double o = ((double)e->bx - e->ax) * (py - e->ay) - ((double)e->by - e->ay) * (px - e->ax);
				delta = o > 0.0 ? 2 : -2;
			}
			total += delta;
			q = next;
		}
	}
	return ((total / 4) & 1) != 0;
}

int32_t ww_LocateBrute(const wwLevel* level, double x, double y, wwLocateMethod method)
{
	int32_t best = -1;
	for (uint32_t s = 0; s < level->sectorCount; ++s)
	{
		bool inside = method == WW_LOCATE_BRUTE_QUADRANT ? ww_QuadrantContains(level, (int32_t)s, x, y)
														 : ww_CrossingContains(level, (int32_t)s, x, y);
		if (inside && (best < 0 || level->sectors[s].rank < level->sectors[best].rank))
			best = (int32_t)s;
	}
	return best;
}

int32_t wwLevel_SectorAt(const wwContext* context, wwLevelId id, wwVec2 point)
{
	const wwLevel* level = ww_GetLevel(context, id);
	return level ? ww_LocateIndexed(level, point.x, point.y) : -1;
}

int32_t wwLevel_SectorAtMethod(const wwContext* context, wwLevelId id, wwVec2 point, wwLocateMethod method)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL)
		return -1;
	switch (method)
	{
		case WW_LOCATE_INDEXED:
			return ww_LocateIndexed(level, point.x, point.y);
		case WW_LOCATE_BRUTE_CROSSING:
		case WW_LOCATE_BRUTE_QUADRANT:
			return ww_LocateBrute(level, point.x, point.y, method);
		default:
			return -1;
	}
}

uint32_t wwLevel_SectorAtBatch(const wwContext* context, wwLevelId id, const double* xy, uint32_t count, int32_t* out)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || xy == NULL || out == NULL)
		return 0;
	for (uint32_t i = 0; i < count; ++i)
	{
		out[i] = ww_LocateIndexed(level, xy[2 * i], xy[2 * i + 1]);
	}
	return count;
}

bool wwLevel_SectorContains(const wwContext* context, wwLevelId id, int32_t sector, wwVec2 point, wwLocateMethod method)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || sector < 0 || (uint32_t)sector >= level->sectorCount)
		return false;
	if (method == WW_LOCATE_BRUTE_QUADRANT)
		return ww_QuadrantContains(level, sector, point.x, point.y);
	return ww_CrossingContains(level, sector, point.x, point.y);
}

bool wwLevel_GetCellReference(const wwContext* context, wwLevelId id, wwVec2 point, wwVec2* reference)
{
	const wwLevel* level = ww_GetLevel(context, id);
	int64_t offset = level ? ww_MixedRecordAt(level, point.x, point.y) : -1;
	if (offset < 0)
		return false;
	const int32_t* h = (const int32_t*)level->grid.stream + offset;
	reference->x = h[0] / 256.0;
	reference->y = h[1] / 256.0;
	return true;
}
