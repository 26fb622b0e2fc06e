// Uniform grid index over the level bounds, built once at load time.
//
// Each cell is either *uniform* (no edge touches it: one answer, computed once) or
// *mixed* (record layout in core.h): it stores a reference point r inside the cell
// lying on no edge, the best sector containing r among sectors with no edge in the
// cell ("background"), and the candidate sectors that do have edges in the cell,
// each with its even-odd status at r and its edges that touch this cell. A query p in the cell flips each
// candidate's status by the parity of crossings of segment p->r with its edges:
// segment p->r stays inside the (slightly expanded) cell, so no other edge matters.
//
// Sizing: cellSize = ceil(sqrt(area / (cellsPerEdge * E))) so there are about
// cellsPerEdge cells per edge, capped at WW_MAX_GRID_CELLS; if long edges make the
// (cell, edge) entry count exceed a budget the cell size doubles and we retry.
//
// Statuses at the reference points come from one exact ray sweep per row (all
// reference points of a row share y), so building costs O(entries + crossings log W).
#include "core.h"

#include <math.h>

// Edges are assigned to every cell their segment touches, expanded by this margin
// (map units), so a query point that rounds into a neighbouring cell is still covered.
#define WW_CELL_MARGIN (1.0 / 64.0)
#define WW_MAX_REF_TRIES 64

typedef struct wwGridBuild
{
	wwContext* context;
	wwLevel* level;
	wwGrid* g;
	uint32_t* cellStart; // CSR over cells: entries[cellStart[c] .. cellStart[c+1])
	uint32_t* entries; // edge indices, ascending (so grouped by sector)
	uint32_t entryCount;
	// Row j's cells sit at CSR rows rowSlot[j] (a patch holds only the rows it
	// rebuilds); NULL: CSR row j is grid row j.
	const int32_t* rowSlot;
} wwGridBuild;

// CSR index of cell (i, j).
static inline uint32_t ww_CsrCell(const wwGridBuild* b, int32_t j, int32_t i)
{
	int32_t row = b->rowSlot != NULL ? b->rowSlot[j] : j;
	return (uint32_t)row * (uint32_t)b->g->width + (uint32_t)i;
}

static int32_t ww_ClampCell(double v, int32_t n)
{
	if (!(v >= 0.0))
		return 0;
	if (v >= (double)n)
		return n - 1;
	return (int32_t)v;
}

// Cell columns touched by edge e within row j (expanded by the margin).
static void ww_EdgeRowSpan(const wwGrid* g, const wwEdge* e, int32_t j, int32_t* i0, int32_t* i1)
{
	double lo = g->originY + (double)j * g->cellSize - WW_CELL_MARGIN;
	double hi = g->originY + (double)(j + 1) * g->cellSize + WW_CELL_MARGIN;
	double xlo, xhi;
	if (e->ay == e->by)
	{
		xlo = e->ax < e->bx ? e->ax : e->bx;
		xhi = e->ax < e->bx ? e->bx : e->ax;
	}
	else
	{
		double dy = (double)e->by - e->ay;
		double t0 = (lo - e->ay) / dy, t1 = (hi - e->ay) / dy;
		t0 = t0 < 0.0 ? 0.0 : (t0 > 1.0 ? 1.0 : t0);
		t1 = t1 < 0.0 ? 0.0 : (t1 > 1.0 ? 1.0 : t1);
		double x0 = e->ax + t0 * ((double)e->bx - e->ax);
		double x1 = e->ax + t1 * ((double)e->bx - e->ax);
		xlo = x0 < x1 ? x0 : x1;
		xhi = x0 < x1 ? x1 : x0;
	}
	*i0 = ww_ClampCell((xlo - WW_CELL_MARGIN - g->originX) * g->invCellSize, g->width);
	*i1 = ww_ClampCell((xhi + WW_CELL_MARGIN - g->originX) * g->invCellSize, g->width);
}

static void ww_EdgeRows(const wwGrid* g, const wwEdge* e, int32_t* j0, int32_t* j1)
{
	double ylo = e->ay < e->by ? e->ay : e->by;
	double yhi = e->ay < e->by ? e->by : e->ay;
	*j0 = ww_ClampCell((ylo - WW_CELL_MARGIN - g->originY) * g->invCellSize, g->height);
	*j1 = ww_ClampCell((yhi + WW_CELL_MARGIN - g->originY) * g->invCellSize, g->height);
}

void ww_EdgeRowRange(const wwGrid* g, const wwEdge* e, int32_t* j0, int32_t* j1)
{
	ww_EdgeRows(g, e, j0, j1);
}

// Counts (cell, edge) entries into counts[] (if given); returns the total, or
// UINT64_MAX as soon as it passes `budget`.
static uint64_t ww_CountEntries(const wwLevel* level, const wwGrid* g, uint32_t* counts, uint64_t budget)
{
	uint64_t total = 0;
	for (uint32_t ei = 0; ei < level->edgeCount; ++ei)
	{
		const wwEdge* e = level->edges + ei;
		int32_t j0, j1;
		ww_EdgeRows(g, e, &j0, &j1);
		for (int32_t j = j0; j <= j1; ++j)
		{
			int32_t i0, i1;
			ww_EdgeRowSpan(g, e, j, &i0, &i1);
			total += (uint64_t)(i1 - i0 + 1);
			if (total > budget)
				return UINT64_MAX;
			if (counts != NULL)
			{
				for (int32_t i = i0; i <= i1; ++i)
					counts[j * g->width + i] += 1;
			}
		}
	}
	return total;
}

static void ww_SetGridSize(wwGrid* g, const wwLevel* level, int64_t cellSize)
{
	int64_t w = (int64_t)level->maxX - level->minX, h = (int64_t)level->maxY - level->minY;
	g->cellSize = (int32_t)cellSize;
	g->invCellSize = 1.0 / (double)cellSize;
	g->width = (int32_t)(w / cellSize + 1);
	g->height = (int32_t)(h / cellSize + 1);
	g->originX = level->minX;
	g->originY = level->minY;
}

// The first cell size tried: about cellsPerEdge cells per edge over the bounds.
static int64_t ww_InitialCellSize(const wwLevel* level, double cellsPerEdge)
{
	double w = (double)level->maxX - level->minX, h = (double)level->maxY - level->minY;
	w = w < 1.0 ? 1.0 : w;
	h = h < 1.0 ? 1.0 : h;
	double target = cellsPerEdge * (double)(level->edgeCount > 0 ? level->edgeCount : 1);
	target = target > (double)WW_MAX_GRID_CELLS ? (double)WW_MAX_GRID_CELLS : (target < 1.0 ? 1.0 : target);
	int64_t s = (int64_t)ceil(sqrt(w * h / target));
	return s < 1 ? 1 : s;
}

// Most (cell, edge) entries a cell size may produce before the size doubles.
static uint64_t ww_EntryBudget(const wwLevel* level)
{
	return 12ull * level->edgeCount + 4096;
}

// Pick the cell size; returns the entry count (fits the budget).
static uint32_t ww_ChooseCellSize(wwGrid* g, const wwLevel* level, double cellsPerEdge)
{
	int64_t s = ww_InitialCellSize(level, cellsPerEdge);
	uint64_t budget = ww_EntryBudget(level);
	for (;;)
	{
		ww_SetGridSize(g, level, s);
		if ((uint64_t)g->width * (uint64_t)g->height <= WW_MAX_GRID_CELLS)
		{
			uint64_t total = ww_CountEntries(level, g, NULL, budget);
			if (total != UINT64_MAX)
				return (uint32_t)total;
		}
		s *= 2; // long edges or too many cells: coarser grid
	}
}

// r lies on edge e (exact: r has 8 fractional bits, the products stay below 2^53).
static bool ww_PointOnEdge(const wwEdge* e, double rx, double ry)
{
	double o = ((double)e->bx - e->ax) * (ry - e->ay) - ((double)e->by - e->ay) * (rx - e->ax);
	if (o != 0.0)
		return false;
	double xlo = e->ax < e->bx ? e->ax : e->bx, xhi = e->ax < e->bx ? e->bx : e->ax;
	double ylo = e->ay < e->by ? e->ay : e->by, yhi = e->ay < e->by ? e->by : e->ay;
	return rx >= xlo && rx <= xhi && ry >= ylo && ry <= yhi;
}

// Reference x for try k: inside [x0, x0 + s), never an integer, distinct per try.
static double ww_RefX(double x0, int32_t s, int k)
{
	int f = (k * 97 + 131) % 256;
	return x0 + floor((double)s * f / 256.0) + (double)(2 * ((k * 37 + 45) % 127) + 1) / 256.0;
}

// Reference y of row j: never an integer, so it is on no horizontal edge and at no vertex.
static double ww_RefY(const wwGrid* g, int32_t j)
{
	return g->originY + (double)j * g->cellSize + floor((double)g->cellSize * 149.0 / 256.0) + 77.0 / 256.0;
}

// Ray r -> +x crosses edge e, given the edge straddles y = ry (half-open rule).
static bool ww_RayCrosses(const wwEdge* e, double rx, double ry)
{
	double o = ((double)e->bx - e->ax) * (ry - e->ay) - ((double)e->by - e->ay) * (rx - e->ax);
	return e->by > e->ay ? o > 0.0 : o < 0.0;
}

// Candidate while building: a run of same-sector entries in a cell.
typedef struct wwBuildCandidate
{
	int32_t sector;
	uint32_t firstEntry, count, inside;
} wwBuildCandidate;

typedef struct wwRowScratch
{
	uint32_t* crossings; // edges straddling the row's reference line
	uint32_t crossingCount;
	uint32_t* edgeStamp; // per edge: row + 1 when already collected
	uint8_t* parity; // per sector
	uint32_t* inside; // sectors with parity 1 (unordered set)
	uint32_t insideCount;
	uint32_t* insidePos; // per sector: index in `inside`
	double* refX; // per cell of the row: reference x
	uint32_t* threshold; // per crossing: first cell whose r is right of the crossing
	uint32_t* bucketStart; // crossings bucketed by threshold (width + 2)
	uint32_t* bucket;
	uint32_t* candStamp; // per sector: cell + 1 when a candidate of that cell
	wwBuildCandidate* candidates; // one cell's candidates
} wwRowScratch;

static void ww_CollectRowCrossings(wwGridBuild* b, wwRowScratch* rs, int32_t j, double ry)
{
	const wwGrid* g = b->g;
	rs->crossingCount = 0;
	for (int32_t i = 0; i < g->width; ++i)
	{
		uint32_t c = ww_CsrCell(b, j, i);
		for (uint32_t k = b->cellStart[c]; k < b->cellStart[c + 1]; ++k)
		{
			uint32_t ei = b->entries[k];
			const wwEdge* e = b->level->edges + ei;
			if (rs->edgeStamp[ei] == (uint32_t)j + 1 || ((e->ay > ry) == (e->by > ry)))
				continue;
			rs->edgeStamp[ei] = (uint32_t)j + 1;
			rs->crossings[rs->crossingCount++] = ei;
		}
	}
}

static void ww_Toggle(wwRowScratch* rs, uint32_t sector)
{
	if (rs->parity[sector] == 0)
	{
		rs->insidePos[sector] = rs->insideCount;
		rs->inside[rs->insideCount++] = sector;
	}
	else
	{
		uint32_t last = rs->inside[--rs->insideCount];
		rs->inside[rs->insidePos[sector]] = last;
		rs->insidePos[last] = rs->insidePos[sector];
	}
	rs->parity[sector] ^= 1;
}

// First cell i in [0, width] whose reference point is not left of the crossing.
// Exact and monotone: the reference x grow along the row and the orientation is
// linear in x.
static uint32_t ww_Threshold(const wwEdge* e, const double* refX, uint32_t width, double ry)
{
	uint32_t lo = 0, hi = width;
	while (lo < hi)
	{
		uint32_t mid = (lo + hi) / 2;
		if (ww_RayCrosses(e, refX[mid], ry))
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo;
}

// Best sector (lowest rank) inside at r, skipping candidates of `cellStamp`.
static int32_t ww_BestInside(const wwLevel* level, const wwRowScratch* rs, uint32_t cellStamp)
{
	int32_t best = -1;
	for (uint32_t k = 0; k < rs->insideCount; ++k)
	{
		uint32_t s = rs->inside[k];
		if (cellStamp != 0 && rs->candStamp[s] == cellStamp)
			continue;
		if (best < 0 || level->sectors[s].rank < level->sectors[best].rank)
			best = (int32_t)s;
	}
	return best;
}

// Returns false only for adversarial geometry: 64 edges through the 64 tried points.
static bool ww_ChooseRefX(const wwGridBuild* b, uint32_t c, double x0, double ry, double* rx)
{
	for (int k = 0; k < WW_MAX_REF_TRIES; ++k)
	{
		*rx = ww_RefX(x0, b->g->cellSize, k);
		bool onEdge = false;
		for (uint32_t q = b->cellStart[c]; q < b->cellStart[c + 1] && !onEdge; ++q)
			onEdge = ww_PointOnEdge(b->level->edges + b->entries[q], *rx, ry);
		if (!onEdge)
			return true;
	}
	return false;
}

static void ww_EmitSeg(wwGrid* g, const wwEdge* e, int32_t rx256, int32_t ry256)
{
	// Relative to r in 1/256 units: exact integers below 2^30.
	int32_t ax = e->ax * 256 - rx256, ay = e->ay * 256 - ry256;
	int32_t bx = e->bx * 256 - rx256, by = e->by * 256 - ry256;
	// Orient so r is to the left of a->b: cross(b - a, r - a) = cross(a, b) > 0.
	double o = (double)ax * by - (double)ay * bx;
	uint32_t* w = g->stream + g->streamLength;
	if (o > 0.0)
	{
		w[0] = (uint32_t)ax, w[1] = (uint32_t)ay, w[2] = (uint32_t)bx, w[3] = (uint32_t)by;
	}
	else
	{
		w[0] = (uint32_t)bx, w[1] = (uint32_t)by, w[2] = (uint32_t)ax, w[3] = (uint32_t)ay;
	}
	g->streamLength += WW_SEG_WORDS;
}

// Cell c of the grid, whose edges are CSR cell csr.
static void ww_BuildMixedCell(wwGridBuild* b, wwRowScratch* rs, uint32_t c, uint32_t csr, double rx, double ry)
{
	wwGrid* g = b->g;
	const wwLevel* level = b->level;
	uint32_t stamp = c + 1;
	wwBuildCandidate* cand = rs->candidates;
	uint32_t n = 0;
	// Candidates: one per run of same-sector entries (entries ascend by edge index).
	for (uint32_t q = b->cellStart[csr]; q < b->cellStart[csr + 1];)
	{
		int32_t s = level->edges[b->entries[q]].sector;
		uint32_t end = q;
		while (end < b->cellStart[csr + 1] && level->edges[b->entries[end]].sector == s)
			end++;
		wwBuildCandidate bc = { s, q, end - q, rs->parity[s] };
		cand[n++] = bc;
		rs->candStamp[s] = stamp;
		q = end;
	}
	int32_t background = ww_BestInside(level, rs, stamp);
	// Insertion sort by rank: cells hold few candidates.
	for (uint32_t i = 1; i < n; ++i)
	{
		wwBuildCandidate t = cand[i];
		uint32_t k = i;
		while (k > 0 && level->sectors[cand[k - 1].sector].rank > level->sectors[t.sector].rank)
		{
			cand[k] = cand[k - 1];
			k--;
		}
		cand[k] = t;
	}
	uint32_t before = 0;
	while (before < n && (background < 0 || level->sectors[cand[before].sector].rank < level->sectors[background].rank))
		before++;

	int32_t rx256 = (int32_t)(rx * 256.0), ry256 = (int32_t)(ry * 256.0);
	uint32_t offset = g->streamLength;
	uint32_t* h = g->stream + offset;
	h[0] = (uint32_t)rx256;
	h[1] = (uint32_t)ry256;
	h[2] = (uint32_t)background;
	h[3] = n | (before << 16);
	g->streamLength += WW_MIXED_HEADER_WORDS;
	for (uint32_t i = 0; i < n; ++i)
	{
		uint32_t* w = g->stream + g->streamLength;
		w[0] = (uint32_t)cand[i].sector;
		w[1] = cand[i].count | (cand[i].inside << 16);
		w[2] = g->segCount;
		g->streamLength += WW_CANDIDATE_WORDS;
		for (uint32_t k = 0; k < cand[i].count; ++k)
		{
			uint32_t ei = b->entries[cand[i].firstEntry + k];
			ww_EmitSeg(g, level->edges + ei, rx256, ry256);
			g->segEdge[g->segCount++] = ei;
		}
	}
	g->candidateCount += n;
	g->cells[c] = WW_CELL_MIXED | offset;
	g->mixedCount++;
}

// One row: reference points share y; each crossing edge of the row's reference line
// is right of the reference points of cells [0, threshold), so a left-to-right sweep
// toggles sector parities once per crossing instead of re-casting a ray per cell.
static bool ww_BuildRow(wwGridBuild* b, wwRowScratch* rs, int32_t j)
{
	wwGrid* g = b->g;
	uint32_t width = (uint32_t)g->width;
	double ry = ww_RefY(g, j);
	ww_CollectRowCrossings(b, rs, j, ry);
	for (uint32_t i = 0; i < width; ++i)
	{
		uint32_t csr = ww_CsrCell(b, j, (int32_t)i);
		double x0 = g->originX + (double)i * g->cellSize;
		rs->refX[i] = ww_RefX(x0, g->cellSize, 0);
		if (b->cellStart[csr + 1] > b->cellStart[csr] && !ww_ChooseRefX(b, csr, x0, ry, &rs->refX[i]))
			return false;
	}
	memset(rs->bucketStart, 0, sizeof(uint32_t) * (width + 2));
	for (uint32_t k = 0; k < rs->crossingCount; ++k)
	{
		const wwEdge* e = b->level->edges + rs->crossings[k];
		rs->threshold[k] = ww_Threshold(e, rs->refX, width, ry);
		rs->bucketStart[rs->threshold[k] + 1] += 1;
		if (rs->threshold[k] > 0)
			ww_Toggle(rs, (uint32_t)e->sector); // right of cell 0's reference point
	}
	for (uint32_t i = 0; i <= width; ++i)
		rs->bucketStart[i + 1] += rs->bucketStart[i];
	for (uint32_t k = 0; k < rs->crossingCount; ++k)
		rs->bucket[rs->bucketStart[rs->threshold[k]]++] = rs->crossings[k];
	// bucketStart[t] now ends bucket t; bucket t starts at bucketStart[t - 1] (0 for t = 0).
	for (uint32_t i = 0; i < width; ++i)
	{
		if (i > 0)
		{
			// Crossings with threshold == i are left of r_i: they no longer count.
			for (uint32_t q = rs->bucketStart[i - 1]; q < rs->bucketStart[i]; ++q)
				ww_Toggle(rs, (uint32_t)b->level->edges[rs->bucket[q]].sector);
		}
		uint32_t c = (uint32_t)j * width + i;
		uint32_t csr = ww_CsrCell(b, j, (int32_t)i);
		if (b->cellStart[csr + 1] > b->cellStart[csr])
			ww_BuildMixedCell(b, rs, c, csr, rs->refX[i], ry);
		else
			g->cells[c] = (uint32_t)(ww_BestInside(b->level, rs, 0) + 1);
	}
	// Crossings with threshold == width never left the set: clear them.
	while (rs->insideCount > 0)
		ww_Toggle(rs, rs->inside[rs->insideCount - 1]);
	return true;
}

// Per-cell candidate count: number of runs of same-sector entries.
static uint32_t ww_CountCandidates(const wwGridBuild* b, uint32_t cellCount, bool* tooMany)
{
	uint32_t total = 0;
	*tooMany = false;
	for (uint32_t c = 0; c < cellCount; ++c)
	{
		int32_t last = -1;
		uint32_t n = 0;
		for (uint32_t q = b->cellStart[c]; q < b->cellStart[c + 1]; ++q)
		{
			int32_t s = b->level->edges[b->entries[q]].sector;
			n += s != last;
			last = s;
			if (q - b->cellStart[c] >= 0xffff)
				*tooMany = true;
		}
		total += n;
	}
	return total;
}

static void ww_FreeScratch(wwContext* context, wwGridBuild* b, wwRowScratch* rs)
{
	ww_Free(context, b->cellStart);
	ww_Free(context, b->entries);
	ww_Free(context, rs->crossings);
	ww_Free(context, rs->edgeStamp);
	ww_Free(context, rs->parity);
	ww_Free(context, rs->inside);
	ww_Free(context, rs->insidePos);
	ww_Free(context, rs->refX);
	ww_Free(context, rs->threshold);
	ww_Free(context, rs->bucketStart);
	ww_Free(context, rs->bucket);
	ww_Free(context, rs->candStamp);
	ww_Free(context, rs->candidates);
}

// The per-row sweep scratch (sized by the level and the grid width), zeroed where
// the sweep relies on it; false on allocation failure (free with ww_FreeScratch).
static bool ww_AllocRowScratch(wwContext* context, const wwLevel* level, const wwGrid* g, wwRowScratch* rs)
{
	uint32_t S = level->sectorCount, E = level->edgeCount;
	rs->crossings = ww_Alloc(context, sizeof(uint32_t) * (E + 1));
	rs->edgeStamp = ww_Alloc(context, sizeof(uint32_t) * (E + 1));
	rs->parity = ww_Alloc(context, S + 1);
	rs->inside = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	rs->insidePos = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	rs->refX = ww_Alloc(context, sizeof(double) * (size_t)g->width);
	rs->threshold = ww_Alloc(context, sizeof(uint32_t) * (E + 1));
	rs->bucketStart = ww_Alloc(context, sizeof(uint32_t) * ((size_t)g->width + 2));
	rs->bucket = ww_Alloc(context, sizeof(uint32_t) * (E + 1));
	rs->candStamp = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	if (!rs->crossings || !rs->edgeStamp || !rs->parity || !rs->inside || !rs->insidePos || !rs->refX || !rs->threshold ||
		!rs->bucketStart || !rs->bucket || !rs->candStamp)
		return false;
	memset(rs->edgeStamp, 0, sizeof(uint32_t) * (E + 1));
	memset(rs->parity, 0, S + 1);
	memset(rs->candStamp, 0, sizeof(uint32_t) * (S + 1));
	return true;
}

// Stream words the CSR's cells need: headers, candidates and segments.
static uint64_t ww_StreamWords(uint32_t mixed, uint32_t candidates, uint32_t entries)
{
	return (uint64_t)WW_MIXED_HEADER_WORDS * mixed + (uint64_t)WW_CANDIDATE_WORDS * candidates + (uint64_t)WW_SEG_WORDS * entries;
}

// Mixed cells and the largest entry count of a cell of the CSR.
static uint32_t ww_CountMixed(const wwGridBuild* b, uint32_t cellCount, uint32_t* maxPerCell)
{
	uint32_t mixed = 0;
	*maxPerCell = 0;
	for (uint32_t c = 0; c < cellCount; ++c)
	{
		uint32_t n = b->cellStart[c + 1] - b->cellStart[c];
		mixed += n > 0;
		*maxPerCell = n > *maxPerCell ? n : *maxPerCell;
	}
	return mixed;
}

// The grid arrays: cells, mixed-record stream and segment edges with room for
// `words` and `segs`, and the row table.
static bool ww_AllocGridArrays(wwContext* context, wwLevel* level, wwGrid* g, uint64_t words, uint32_t segs)
{
	size_t heapBefore = level->heapBytes;
	uint32_t cellCount = (uint32_t)g->width * (uint32_t)g->height;
	g->cells = ww_LevelAlloc(context, level, sizeof(uint32_t) * cellCount);
	g->stream = ww_LevelAlloc(context, level, sizeof(uint32_t) * (size_t)words);
	g->segEdge = ww_LevelAlloc(context, level, sizeof(uint32_t) * segs);
	g->rows = ww_LevelAlloc(context, level, sizeof(wwGridRow) * (size_t)g->height);
	g->streamCapacity = (uint32_t)words;
	g->segCapacity = segs;
	g->bytes = level->heapBytes - heapBefore;
	return g->cells && g->stream && g->segEdge && g->rows;
}

static void ww_FreeGridArrays(wwContext* context, wwGrid* g)
{
	ww_Free(context, g->cells);
	ww_Free(context, g->stream);
	ww_Free(context, g->segEdge);
	ww_Free(context, g->rows);
}

// Frees a grid's arrays and takes their bytes off the level.
static void ww_ReleaseGrid(wwContext* context, wwLevel* level, wwGrid* g)
{
	ww_FreeGridArrays(context, g);
	level->heapBytes -= g->bytes;
	memset(g, 0, sizeof(*g));
}

// Builds row j at the stream's and segEdge's write cursors and records where it went.
static bool ww_PlaceRow(wwGridBuild* b, wwRowScratch* rs, int32_t j)
{
	wwGrid* g = b->g;
	wwGridRow* row = g->rows + j;
	row->streamStart = g->streamLength;
	row->segStart = g->segCount;
	bool ok = ww_BuildRow(b, rs, j);
	row->streamLength = g->streamLength - row->streamStart;
	row->segLength = g->segCount - row->segStart;
	return ok;
}

// A row laid out with no room to spare (fresh builds and compaction).
static bool ww_PlaceRowTight(wwGridBuild* b, wwRowScratch* rs, int32_t j)
{
	bool ok = ww_PlaceRow(b, rs, j);
	b->g->rows[j].streamRoom = b->g->rows[j].streamLength;
	b->g->rows[j].segRoom = b->g->rows[j].segLength;
	return ok;
}

bool ww_BuildGrid(wwContext* context, wwLevel* level, double cellsPerEdge)
{
	wwGrid* g = &level->grid;
	memset(g, 0, sizeof(*g));
	g->cellsPerEdge = cellsPerEdge;
	wwGridBuild b = { context, level, g, NULL, NULL, 0, NULL };
	wwRowScratch rs;
	memset(&rs, 0, sizeof(rs));
	b.entryCount = ww_ChooseCellSize(g, level, cellsPerEdge);
	uint32_t cellCount = (uint32_t)g->width * (uint32_t)g->height;
	uint32_t E = level->edgeCount;

	b.cellStart = ww_Alloc(context, sizeof(uint32_t) * (cellCount + 1));
	b.entries = ww_Alloc(context, sizeof(uint32_t) * (b.entryCount + 1));
	uint32_t* cursor = ww_Alloc(context, sizeof(uint32_t) * (cellCount + 1));
	if (!ww_AllocRowScratch(context, level, g, &rs) || !b.cellStart || !b.entries || !cursor)
	{
		ww_Free(context, cursor);
		ww_FreeScratch(context, &b, &rs);
		return false;
	}

	// CSR fill: count per cell, prefix sum, then place edges in ascending order.
	memset(b.cellStart, 0, sizeof(uint32_t) * (cellCount + 1));
	ww_CountEntries(level, g, b.cellStart + 1, UINT64_MAX - 1);
	for (uint32_t c = 0; c < cellCount; ++c)
		b.cellStart[c + 1] += b.cellStart[c];
	memcpy(cursor, b.cellStart, sizeof(uint32_t) * cellCount);
	for (uint32_t ei = 0; ei < E; ++ei)
	{
		int32_t j0, j1;
		ww_EdgeRows(g, level->edges + ei, &j0, &j1);
		for (int32_t j = j0; j <= j1; ++j)
		{
			int32_t i0, i1;
			ww_EdgeRowSpan(g, level->edges + ei, j, &i0, &i1);
			for (int32_t i = i0; i <= i1; ++i)
				b.entries[cursor[j * g->width + i]++] = ei;
		}
	}
	ww_Free(context, cursor);

	bool tooMany;
	uint32_t candidateTotal = ww_CountCandidates(&b, cellCount, &tooMany);
	uint32_t maxPerCell;
	uint32_t mixedTotal = ww_CountMixed(&b, cellCount, &maxPerCell);
	uint64_t words = ww_StreamWords(mixedTotal, candidateTotal, b.entryCount);
	if (tooMany || words >= WW_CELL_MIXED)
	{
		ww_FreeScratch(context, &b, &rs);
		return false;
	}
	rs.candidates = ww_Alloc(context, sizeof(wwBuildCandidate) * (maxPerCell + 1));
	if (!ww_AllocGridArrays(context, level, g, words, b.entryCount) || !rs.candidates)
	{
		ww_FreeScratch(context, &b, &rs);
		return false;
	}
	bool ok = true;
	for (int32_t j = 0; j < g->height && ok; ++j)
		ok = ww_PlaceRowTight(&b, &rs, j);
	g->streamUsed = g->streamLength;
	g->entryCount = g->segCount;
	ww_FreeScratch(context, &b, &rs);
	// The counting passes sized the arrays; the fill must land exactly on them.
	WW_ASSERT(context, !ok || (g->streamLength == words && g->segCount == b.entryCount && g->candidateCount == candidateTotal));
	return ok;
}

void ww_DestroyGrid(wwContext* context, wwLevel* level)
{
	wwGrid* g = &level->grid;
	ww_FreeGridArrays(context, g);
	memset(g, 0, sizeof(*g));
}

bool ww_RebuildGrid(wwContext* context, wwLevel* level)
{
	wwGrid old = level->grid;
	size_t heapBefore = level->heapBytes;
	if (!ww_BuildGrid(context, level, old.cellsPerEdge))
	{
		ww_DestroyGrid(context, level);
		level->grid = old;
		level->heapBytes = heapBefore;
		return false;
	}
	ww_ReleaseGrid(context, level, &old);
	return true;
}

// ---- incremental rebuild (wwLevel_Patch) ----

// CSR over the cells of the marked rows only (row j at CSR row rowSlot[j]).
static bool ww_BuildBandCsr(wwGridBuild* b, uint32_t slotCount)
{
	const wwGrid* g = b->g;
	const wwLevel* level = b->level;
	uint32_t cellCount = slotCount * (uint32_t)g->width;
	b->cellStart = ww_Alloc(b->context, sizeof(uint32_t) * (cellCount + 1));
	uint32_t* cursor = ww_Alloc(b->context, sizeof(uint32_t) * (cellCount + 1));
	if (b->cellStart == NULL || cursor == NULL)
	{
		ww_Free(b->context, cursor);
		return false;
	}
	// The edges touching a marked row, ascending (so each cell's entries ascend too).
	uint32_t* band = ww_Alloc(b->context, sizeof(uint32_t) * (level->edgeCount + 1));
	if (band == NULL)
	{
		ww_Free(b->context, cursor);
		return false;
	}
	uint32_t bandCount = 0;
	for (uint32_t ei = 0; ei < level->edgeCount; ++ei)
	{
		int32_t j0, j1;
		ww_EdgeRows(g, level->edges + ei, &j0, &j1);
		bool touches = false;
		for (int32_t j = j0; j <= j1 && !touches; ++j)
			touches = b->rowSlot[j] >= 0;
		if (touches)
			band[bandCount++] = ei;
	}
	memset(b->cellStart, 0, sizeof(uint32_t) * (cellCount + 1));
	for (int pass = 0; pass < 2; ++pass)
	{
		for (uint32_t k = 0; k < bandCount; ++k)
		{
			uint32_t ei = band[k];
			const wwEdge* e = level->edges + ei;
			int32_t j0, j1;
			ww_EdgeRows(g, e, &j0, &j1);
			for (int32_t j = j0; j <= j1; ++j)
			{
				if (b->rowSlot[j] < 0)
					continue;
				int32_t i0, i1;
				ww_EdgeRowSpan(g, e, j, &i0, &i1);
				for (int32_t i = i0; i <= i1; ++i)
				{
					uint32_t c = ww_CsrCell(b, j, i);
					if (pass == 0)
						b->cellStart[c + 1] += 1;
					else
						b->entries[cursor[c]++] = ei;
				}
			}
		}
		if (pass == 0)
		{
			for (uint32_t c = 0; c < cellCount; ++c)
				b->cellStart[c + 1] += b->cellStart[c];
			memcpy(cursor, b->cellStart, sizeof(uint32_t) * cellCount);
			b->entryCount = b->cellStart[cellCount];
			b->entries = ww_Alloc(b->context, sizeof(uint32_t) * (b->entryCount + 1));
			if (b->entries == NULL)
			{
				ww_Free(b->context, cursor);
				ww_Free(b->context, band);
				return false;
			}
		}
	}
	ww_Free(b->context, cursor);
	ww_Free(b->context, band);
	return true;
}

// Visits the mixed records of row j: their candidates' first segment indices move
// by segShift (mod 2^32); returns the row's candidate count.
static uint32_t ww_ShiftRowCandidates(uint32_t* stream, const uint32_t* cells, uint32_t width, int32_t j, uint32_t segShift)
{
	uint32_t candidates = 0;
	for (uint32_t i = 0; i < width; ++i)
	{
		uint32_t word = cells[(uint32_t)j * width + i];
		if ((word & WW_CELL_MIXED) == 0)
			continue;
		uint32_t* h = stream + (word & ~WW_CELL_MIXED);
		uint32_t n = h[3] & 0xffff;
		candidates += n;
		uint32_t* cand = h + WW_MIXED_HEADER_WORDS;
		for (uint32_t k = 0; k < n; ++k)
		{
			cand[2] += segShift;
			cand += WW_CANDIDATE_WORDS + WW_SEG_WORDS * (cand[1] & 0xffff);
		}
	}
	return candidates;
}

// Copies row j of `old` into `next` at next's write cursors, moving the mixed-cell
// offsets and the candidates' first segment indices with it.
static void ww_CopyRow(const wwGrid* old, wwGrid* next, int32_t j)
{
	const wwGridRow* from = old->rows + j;
	wwGridRow* to = next->rows + j;
	uint32_t streamShift = next->streamLength - from->streamStart, segShift = next->segCount - from->segStart; // mod 2^32
	memcpy(next->stream + next->streamLength, old->stream + from->streamStart, sizeof(uint32_t) * from->streamLength);
	memcpy(next->segEdge + next->segCount, old->segEdge + from->segStart, sizeof(uint32_t) * from->segLength);
	uint32_t width = (uint32_t)old->width;
	for (uint32_t i = 0; i < width; ++i)
	{
		uint32_t c = (uint32_t)j * width + i;
		uint32_t word = old->cells[c];
		next->cells[c] = (word & WW_CELL_MIXED) ? (WW_CELL_MIXED | ((word & ~WW_CELL_MIXED) + streamShift)) : word;
		next->mixedCount += (word & WW_CELL_MIXED) != 0;
	}
	next->candidateCount += ww_ShiftRowCandidates(next->stream, next->cells, width, j, segShift);
	to->streamStart = next->streamLength;
	to->streamLength = from->streamLength;
	to->segStart = next->segCount;
	to->segLength = from->segLength;
	to->streamRoom = from->streamLength;
	to->segRoom = from->segLength;
	next->streamLength += from->streamLength;
	next->segCount += from->segLength;
}

// Whether a fresh load would pick this grid's cell size for the current edges:
// the first size of the doubling sequence whose entries fit the budget.
static bool ww_SameCellSizeChoice(const wwLevel* level, const wwGrid* g, uint64_t entries)
{
	uint64_t budget = ww_EntryBudget(level);
	if (entries > budget)
		return false;
	for (int64_t s = ww_InitialCellSize(level, g->cellsPerEdge); s < g->cellSize; s *= 2)
	{
		wwGrid probe;
		ww_SetGridSize(&probe, level, s);
		if ((uint64_t)probe.width * (uint64_t)probe.height <= WW_MAX_GRID_CELLS &&
			ww_CountEntries(level, &probe, NULL, budget) != UINT64_MAX)
			return false;
	}
	return true;
}

// Mixed cells and candidates of row j as it stands.
static void ww_RowCounts(const wwGrid* g, int32_t j, uint32_t* mixed, uint32_t* candidates)
{
	for (int32_t i = 0; i < g->width; ++i)
	{
		uint32_t word = g->cells[j * g->width + i];
		if (word & WW_CELL_MIXED)
		{
			*mixed += 1;
			*candidates += g->stream[(word & ~WW_CELL_MIXED) + 3] & 0xffff;
		}
	}
}

// Stream words and segments row j needs, from the band CSR.
static void ww_BandRowNeed(const wwGridBuild* b, int32_t j, uint32_t* words, uint32_t* segs)
{
	uint32_t mixed = 0, candidates = 0, entries = 0;
	for (int32_t i = 0; i < b->g->width; ++i)
	{
		uint32_t c = ww_CsrCell(b, j, i);
		int32_t last = -1;
		for (uint32_t q = b->cellStart[c]; q < b->cellStart[c + 1]; ++q)
		{
			int32_t sector = b->level->edges[b->entries[q]].sector;
			candidates += sector != last;
			last = sector;
		}
		entries += b->cellStart[c + 1] - b->cellStart[c];
		mixed += b->cellStart[c + 1] > b->cellStart[c];
	}
	*words = (uint32_t)ww_StreamWords(mixed, candidates, entries);
	*segs = entries;
}

// Whether every mixed cell of the marked rows finds a reference point (the only
// way a row build can fail), checked before a row is overwritten.
static bool ww_BandReferencesExist(const wwGridBuild* b)
{
	for (int32_t j = 0; j < b->g->height; ++j)
	{
		if (b->rowSlot[j] < 0)
			continue;
		double ry = ww_RefY(b->g, j);
		for (int32_t i = 0; i < b->g->width; ++i)
		{
			uint32_t c = ww_CsrCell(b, j, i);
			double rx;
			if (b->cellStart[c + 1] > b->cellStart[c] &&
				!ww_ChooseRefX(b, c, b->g->originX + (double)i * b->g->cellSize, ry, &rx))
				return false;
		}
	}
	return true;
}

// Room given to a row written at the end: a quarter to spare, so it is rebuilt in
// its own place next time even if it grows a little.
static uint32_t ww_RowRoom(uint32_t need)
{
	return need + need / 4 + 4;
}

// Moves the stream and segEdge into larger arrays, every offset unchanged (cheaper
// than laying the rows out anew); false, changing nothing, when out of memory.
static bool ww_GrowGrid(wwContext* context, wwLevel* level, uint64_t words, uint64_t segs)
{
	wwGrid* g = &level->grid;
	size_t heapBefore = level->heapBytes;
	uint32_t* stream = ww_LevelAlloc(context, level, sizeof(uint32_t) * (size_t)words);
	uint32_t* segEdge = ww_LevelAlloc(context, level, sizeof(uint32_t) * (size_t)segs);
	if (stream == NULL || segEdge == NULL)
	{
		ww_Free(context, stream);
		ww_Free(context, segEdge);
		level->heapBytes = heapBefore;
		return false;
	}
	memcpy(stream, g->stream, sizeof(uint32_t) * g->streamLength);
	memcpy(segEdge, g->segEdge, sizeof(uint32_t) * g->segCount);
	ww_Free(context, g->stream);
	ww_Free(context, g->segEdge);
	size_t oldBytes = sizeof(uint32_t) * ((size_t)g->streamCapacity + g->segCapacity);
	level->heapBytes -= oldBytes;
	g->bytes += level->heapBytes - heapBefore;
	g->stream = stream;
	g->segEdge = segEdge;
	g->streamCapacity = (uint32_t)words;
	g->segCapacity = (uint32_t)segs;
	return true;
}

// Rebuilds the marked rows where the grid lies: in the row's own room when it fits,
// else at the end of the stream with room to spare (its old place becomes a gap),
// growing the arrays when needed while they stay under half as large again as the
// rows (`words`, `segs`) need. Returns false, changing nothing, otherwise.
static bool ww_PatchRowsInPlace(
	wwGridBuild* b, wwRowScratch* rs, uint32_t oldMixed, uint32_t oldCandidates, uint64_t words, uint64_t segs)
{
	wwGrid* g = b->g;
	uint64_t endWords = g->streamLength, endSegs = g->segCount;
	for (int32_t j = 0; j < g->height; ++j)
	{
		if (b->rowSlot[j] < 0)
			continue;
		uint32_t words, segs;
		ww_BandRowNeed(b, j, &words, &segs);
		if (words > g->rows[j].streamRoom || segs > g->rows[j].segRoom)
		{
			endWords += ww_RowRoom(words);
			endSegs += ww_RowRoom(segs);
		}
	}
	if (endWords > g->streamCapacity || endSegs > g->segCapacity)
	{
		uint64_t wordRoom = endWords + words / 4 + 64, segRoom = endSegs + segs / 4 + 16;
		if (wordRoom >= WW_CELL_MIXED || wordRoom > words + words / 2 + 64 || segRoom > segs + segs / 2 + 16)
			return false;
		if (!ww_GrowGrid(b->context, b->level, wordRoom, segRoom))
			return false;
	}
	g->mixedCount -= oldMixed;
	g->candidateCount -= oldCandidates;
	for (int32_t j = 0; j < g->height; ++j)
	{
		if (b->rowSlot[j] < 0)
			continue;
		uint32_t words, segs;
		ww_BandRowNeed(b, j, &words, &segs);
		wwGridRow* row = g->rows + j;
		uint32_t endStream = g->streamLength, endSeg = g->segCount;
		bool own = words <= row->streamRoom && segs <= row->segRoom;
		if (own)
		{
			g->streamLength = row->streamStart;
			g->segCount = row->segStart;
		}
		bool ok = ww_PlaceRow(b, rs, j);
		WW_ASSERT(b->context, ok); // the references were found beforehand
		if (own)
		{
			g->streamLength = endStream;
			g->segCount = endSeg;
		}
		else
		{
			row->streamRoom = ww_RowRoom(words);
			row->segRoom = ww_RowRoom(segs);
			g->streamLength = row->streamStart + row->streamRoom;
			g->segCount = row->segStart + row->segRoom;
		}
	}
	return true;
}

// Lays out every row in order into new arrays with some room to spare: the copied
// rows as they are, the marked rows rebuilt.
static wwGridPatchResult ww_PatchRowsCompacting(wwGridBuild* b, wwRowScratch* rs, uint64_t words, uint32_t segs)
{
	wwContext* context = b->context;
	wwLevel* level = b->level;
	wwGrid* g = &level->grid;
	wwGrid next = *g;
	next.cells = next.stream = next.segEdge = NULL;
	next.rows = NULL;
	next.streamLength = next.segCount = next.mixedCount = next.candidateCount = 0;
	size_t heapBefore = level->heapBytes;
	// A quarter to spare for rows that outgrow their place in later patches.
	uint64_t wordRoom = words + words / 4 + 64, segRoom = (uint64_t)segs + segs / 4 + 16;
	wordRoom = wordRoom < WW_CELL_MIXED ? wordRoom : WW_CELL_MIXED - 1;
	bool ok = ww_AllocGridArrays(context, level, &next, wordRoom, (uint32_t)segRoom);
	b->g = &next;
	for (int32_t j = 0; j < g->height && ok; ++j)
	{
		if (b->rowSlot[j] >= 0)
			ok = ww_PlaceRowTight(b, rs, j);
		else
			ww_CopyRow(g, &next, j);
	}
	b->g = g;
	if (!ok)
	{
		ww_FreeGridArrays(context, &next);
		level->heapBytes = heapBefore;
		return WW_GRID_FAILED;
	}
	WW_ASSERT(context, next.streamLength == words && next.segCount == segs);
	next.streamUsed = next.streamLength;
	next.entryCount = next.segCount;
	ww_ReleaseGrid(context, level, g);
	*g = next;
	return WW_GRID_PATCHED;
}

wwGridPatchResult ww_PatchGrid(wwContext* context, wwLevel* level, const uint8_t* rowMark)
{
	wwGrid* g = &level->grid;
	int32_t* rowSlot = ww_Alloc(context, sizeof(int32_t) * (size_t)g->height);
	if (rowSlot == NULL)
		return WW_GRID_FAILED;
	uint32_t slotCount = 0, oldMixed = 0, oldCandidates = 0;
	uint64_t oldWords = 0, oldSegs = 0;
	for (int32_t j = 0; j < g->height; ++j)
	{
		rowSlot[j] = rowMark[j] ? (int32_t)slotCount++ : -1;
		if (rowMark[j])
		{
			oldWords += g->rows[j].streamLength;
			oldSegs += g->rows[j].segLength;
			ww_RowCounts(g, j, &oldMixed, &oldCandidates);
		}
	}
	wwGridBuild b = { context, level, g, NULL, NULL, 0, rowSlot };
	wwRowScratch rs;
	memset(&rs, 0, sizeof(rs));
	wwGridPatchResult outcome = WW_GRID_FAILED;
	if (!ww_BuildBandCsr(&b, slotCount) || !ww_AllocRowScratch(context, level, g, &rs))
		goto done;
	bool tooMany;
	uint32_t bandCells = slotCount * (uint32_t)g->width;
	uint32_t candidates = ww_CountCandidates(&b, bandCells, &tooMany);
	uint32_t maxPerCell;
	uint32_t mixed = ww_CountMixed(&b, bandCells, &maxPerCell);
	uint64_t bandWords = ww_StreamWords(mixed, candidates, b.entryCount);
	uint64_t words = g->streamUsed - oldWords + bandWords;
	uint64_t segs = g->entryCount - oldSegs + b.entryCount;
	if (!ww_SameCellSizeChoice(level, g, segs))
	{
		outcome = WW_GRID_NEEDS_FULL;
		goto done;
	}
	// The same limits as a fresh build, which would fail on this geometry too.
	if (tooMany || words >= WW_CELL_MIXED)
		goto done;
	rs.candidates = ww_Alloc(context, sizeof(wwBuildCandidate) * (maxPerCell + 1));
	if (rs.candidates == NULL)
		goto done;
	if (!ww_BandReferencesExist(&b))
		goto done;
	// In place while the rows fit the arrays, which stay under half as large again
	// as the rows need; else everything is laid out anew.
	bool slim = g->streamCapacity <= words + words / 2 + 64 && g->segCapacity <= segs + segs / 2 + 16;
	if (slim && ww_PatchRowsInPlace(&b, &rs, oldMixed, oldCandidates, words, segs))
	{
		g->streamUsed = (uint32_t)words;
		g->entryCount = (uint32_t)segs;
		outcome = WW_GRID_PATCHED;
	}
	else
	{
		outcome = ww_PatchRowsCompacting(&b, &rs, words, (uint32_t)segs);
	}
done:
	ww_FreeScratch(context, &b, &rs);
	ww_Free(context, rowSlot);
	return outcome;
}

void ww_HashGrid(const wwGrid* g, uint64_t* h, uint64_t (*words)(uint64_t, const uint32_t*, size_t))
{
	uint32_t width = (uint32_t)g->width;
	for (int32_t j = 0; j < g->height; ++j)
	{
		const wwGridRow* row = g->rows + j;
		for (uint32_t i = 0; i < width; ++i)
		{
			uint32_t word = g->cells[(uint32_t)j * width + i];
			if ((word & WW_CELL_MIXED) == 0)
			{
				*h = words(*h, &word, 1);
				continue;
			}
			// Offsets relative to the row: the same wherever the row lies.
			uint32_t at = word & ~WW_CELL_MIXED;
			uint32_t relative = WW_CELL_MIXED | (at - row->streamStart);
			*h = words(*h, &relative, 1);
			const uint32_t* rec = g->stream + at;
			uint32_t n = rec[3] & 0xffff;
			*h = words(*h, rec, WW_MIXED_HEADER_WORDS);
			const uint32_t* cand = rec + WW_MIXED_HEADER_WORDS;
			for (uint32_t k = 0; k < n; ++k)
			{
				uint32_t first = cand[2] - row->segStart;
				*h = words(*h, cand, 2);
				*h = words(*h, &first, 1);
				*h = words(*h, cand + WW_CANDIDATE_WORDS, WW_SEG_WORDS * (size_t)(cand[1] & 0xffff));
				cand += WW_CANDIDATE_WORDS + WW_SEG_WORDS * (cand[1] & 0xffff);
			}
		}
		uint32_t lengths[2] = { row->streamLength, row->segLength };
		*h = words(*h, lengths, 2);
		*h = words(*h, g->segEdge + row->segStart, row->segLength);
	}
}
