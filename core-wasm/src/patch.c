// In-place level patches (wwLevel_Patch, docs/compiled-level.md "Patches"): the
// sector and edge fields that no index depends on, and vertex moves, which update
// the edges, sector areas and ranks and rebuild only the grid rows that changed.
//
// Why rows: a grid row depends on nothing but the edges touching its cells, the
// sector ranks and its offset in the stream (grid.c). So the rows crossed by a
// moved edge, at its old and new position, are all that can change, plus, when
// two sectors swap rank order, the rows of the sector whose area changed (the only
// cells where the pair can meet). Everything else is copied, so the patched grid
// is the one a fresh load of the patched blob would build, byte for byte.
#include "core.h"

// Blob layout and limits, as level.c reads and checks them.
#define WW_PATCH_HEADER_SIZE 32u
#define WW_PATCH_VERTEX_SIZE 8u
#define WW_PATCH_SECTOR_SIZE 24u
#define WW_PATCH_COORD_LIMIT (1 << 20)

static wwLoadError ww_PatchFail(wwLoadResult* r, wwLoadError code, uint32_t offset, const char* text, int64_t value,
	const char* detail, int64_t limit, const char* where)
{
	if (r != NULL)
	{
		r->code = code;
		r->byteOffset = offset;
		wwStr s = { r->message, WW_MAX_ERROR_MESSAGE, 0 };
		r->message[0] = 0;
		ww_StrAppend(&s, text);
		if (detail != NULL)
		{
			ww_StrAppendInt(&s, value);
			ww_StrAppend(&s, detail);
			ww_StrAppendInt(&s, limit);
			ww_StrAppend(&s, ")");
		}
		if (where != NULL)
		{
			ww_StrAppend(&s, where);
			ww_StrAppendInt(&s, offset);
		}
	}
	return code;
}

static bool ww_CoordInRange(int32_t v)
{
	return v >= -WW_PATCH_COORD_LIMIT && v <= WW_PATCH_COORD_LIMIT;
}

// Every record is checked before anything changes, with the loader's messages.
static wwLoadError ww_ValidatePatch(const wwLevel* level, const wwLevelPatch* p, wwLoadResult* r)
{
	if ((p->sectors == NULL && p->sectorCount > 0) || (p->edges == NULL && p->edgeCount > 0) ||
		(p->vertices == NULL && p->vertexCount > 0))
		return ww_PatchFail(r, WW_LOAD_TRUNCATED, 0, "patch array is null but its count is not 0", 0, NULL, 0, NULL);
	uint32_t sectorsAt = WW_PATCH_HEADER_SIZE + WW_PATCH_VERTEX_SIZE * level->vertexCount;
	for (uint32_t k = 0; k < p->sectorCount; ++k)
	{
		const wwSectorPatch* q = p->sectors + k;
		if (q->sector >= level->sectorCount)
			return ww_PatchFail(r, WW_LOAD_BAD_PATCH_INDEX, k, "patch sector index ", q->sector,
				" out of range (S = ", level->sectorCount, " in sector record ");
		uint32_t at = sectorsAt + WW_PATCH_SECTOR_SIZE * q->sector;
		if (!ww_CoordInRange(q->floor))
			return ww_PatchFail(r, WW_LOAD_VALUE_OUT_OF_RANGE, at, "sector floor ", q->floor, " out of range (limit ",
				WW_PATCH_COORD_LIMIT, " at byte ");
		if (!ww_CoordInRange(q->ceiling))
			return ww_PatchFail(r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 4, "sector ceiling ", q->ceiling, " out of range (limit ",
				WW_PATCH_COORD_LIMIT, " at byte ");
		if (q->light > 255)
			return ww_PatchFail(
				r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 8, "sector light ", q->light, " out of range (max ", 255, " at byte ");
	}
	for (uint32_t k = 0; k < p->edgeCount; ++k)
	{
		if (p->edges[k].edge >= level->edgeCount)
			return ww_PatchFail(r, WW_LOAD_BAD_PATCH_INDEX, k, "patch edge index ", p->edges[k].edge,
				" out of range (E = ", level->edgeCount, " in edge record ");
	}
	for (uint32_t k = 0; k < p->vertexCount; ++k)
	{
		const wwVertexMove* q = p->vertices + k;
		if (q->vertex >= level->vertexCount)
			return ww_PatchFail(r, WW_LOAD_BAD_PATCH_INDEX, k, "patch vertex index ", q->vertex,
				" out of range (V = ", level->vertexCount, " in vertex record ");
		uint32_t at = WW_PATCH_HEADER_SIZE + WW_PATCH_VERTEX_SIZE * q->vertex;
		if (!ww_CoordInRange(q->x))
			return ww_PatchFail(
				r, WW_LOAD_VALUE_OUT_OF_RANGE, at, "vertex x ", q->x, " out of range (limit ", WW_PATCH_COORD_LIMIT, " at byte ");
		if (!ww_CoordInRange(q->y))
			return ww_PatchFail(r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 4, "vertex y ", q->y, " out of range (limit ",
				WW_PATCH_COORD_LIMIT, " at byte ");
	}
	return WW_LOAD_OK;
}

// Scratch of one vertex patch; everything needed to undo it.
typedef struct wwMoveScratch
{
	uint32_t* touched; // edges whose coordinates changed
	uint32_t touchedCount;
	int32_t* saved; // their old ax, ay, bx, by
	uint8_t* edgeMark; // per edge: in `touched`
	uint8_t* sectorMark; // per sector: in `changed`
	uint32_t* changed; // sectors owning a touched edge
	uint32_t changedCount;
	int64_t* oldArea; // per changed sector
	uint32_t* oldRank; // per sector
	uint8_t* rowMark; // per grid row: rebuild it
	int32_t bounds[4]; // old minX, minY, maxX, maxY
} wwMoveScratch;

static void ww_FreeMoveScratch(wwContext* context, wwMoveScratch* m)
{
	ww_Free(context, m->touched);
	ww_Free(context, m->saved);
	ww_Free(context, m->edgeMark);
	ww_Free(context, m->sectorMark);
	ww_Free(context, m->changed);
	ww_Free(context, m->oldArea);
	ww_Free(context, m->oldRank);
	ww_Free(context, m->rowMark);
}

static bool ww_AllocMoveScratch(wwContext* context, const wwLevel* level, const wwLevelPatch* p, wwMoveScratch* m)
{
	memset(m, 0, sizeof(*m));
	size_t ends = 0;
	for (uint32_t k = 0; k < p->vertexCount; ++k)
	{
		uint32_t v = p->vertices[k].vertex;
		ends += level->vertexEndStart[v + 1] - level->vertexEndStart[v];
	}
	size_t E = level->edgeCount, S = level->sectorCount;
	ends = ends < E ? ends : E;
	m->touched = ww_Alloc(context, sizeof(uint32_t) * (ends + 1));
	m->saved = ww_Alloc(context, sizeof(int32_t) * 4 * (ends + 1));
	m->edgeMark = ww_Alloc(context, E + 1);
	m->sectorMark = ww_Alloc(context, S + 1);
	m->changed = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	m->oldArea = ww_Alloc(context, sizeof(int64_t) * (S + 1));
	m->oldRank = ww_Alloc(context, sizeof(uint32_t) * (S + 1));
	m->rowMark = ww_Alloc(context, (size_t)level->grid.height + 1);
	if (!m->touched || !m->saved || !m->edgeMark || !m->sectorMark || !m->changed || !m->oldArea || !m->oldRank || !m->rowMark)
		return false;
	memset(m->edgeMark, 0, E + 1);
	memset(m->sectorMark, 0, S + 1);
	memset(m->rowMark, 0, (size_t)level->grid.height + 1);
	return true;
}

// Moves the edge ends (later records win) and keeps the edges that really moved.
static void ww_ApplyMoves(wwLevel* level, const wwLevelPatch* p, wwMoveScratch* m)
{
	for (uint32_t k = 0; k < p->vertexCount; ++k)
	{
		const wwVertexMove* q = p->vertices + k;
		for (uint32_t t = level->vertexEndStart[q->vertex]; t < level->vertexEndStart[q->vertex + 1]; ++t)
		{
			uint32_t ei = level->vertexEnds[t] >> 1;
			wwEdge* e = level->edges + ei;
			if (!m->edgeMark[ei])
			{
				m->edgeMark[ei] = 1;
				int32_t* s = m->saved + 4 * m->touchedCount;
				s[0] = e->ax, s[1] = e->ay, s[2] = e->bx, s[3] = e->by;
				m->touched[m->touchedCount++] = ei;
			}
			if (level->vertexEnds[t] & 1u)
				e->bx = q->x, e->by = q->y;
			else
				e->ax = q->x, e->ay = q->y;
		}
	}
	uint32_t kept = 0;
	for (uint32_t k = 0; k < m->touchedCount; ++k)
	{
		const wwEdge* e = level->edges + m->touched[k];
		const int32_t* s = m->saved + 4 * k;
		m->edgeMark[m->touched[k]] = 0;
		if (e->ax == s[0] && e->ay == s[1] && e->bx == s[2] && e->by == s[3])
			continue;
		m->touched[kept] = m->touched[k];
		memmove(m->saved + 4 * kept, s, sizeof(int32_t) * 4);
		kept++;
	}
	m->touchedCount = kept;
}

static void ww_UndoMoves(wwLevel* level, wwMoveScratch* m)
{
	for (uint32_t k = 0; k < m->touchedCount; ++k)
	{
		wwEdge* e = level->edges + m->touched[k];
		const int32_t* s = m->saved + 4 * k;
		e->ax = s[0], e->ay = s[1], e->bx = s[2], e->by = s[3];
	}
	for (uint32_t k = 0; k < m->changedCount; ++k)
		level->sectors[m->changed[k]].doubleArea = m->oldArea[k];
	level->minX = m->bounds[0], level->minY = m->bounds[1], level->maxX = m->bounds[2], level->maxY = m->bounds[3];
	for (uint32_t s = 0; s < level->sectorCount; ++s)
		level->sectors[s].rank = m->oldRank[s];
}

// New areas of the sectors owning moved edges; true when one of them changed.
static bool ww_UpdateAreas(wwLevel* level, wwMoveScratch* m)
{
	bool any = false;
	for (uint32_t k = 0; k < m->touchedCount; ++k)
	{
		uint32_t s = (uint32_t)level->edges[m->touched[k]].sector;
		if (m->sectorMark[s])
			continue;
		m->sectorMark[s] = 1;
		m->oldArea[m->changedCount] = level->sectors[s].doubleArea;
		m->changed[m->changedCount++] = s;
		level->sectors[s].doubleArea = ww_SectorDoubleArea(level, level->sectors + s);
		any = any || level->sectors[s].doubleArea != m->oldArea[m->changedCount - 1];
	}
	return any;
}

// (|area|, index) order, as ww_RankSectors sorts.
static bool ww_RanksBefore(const wwLevel* level, uint32_t a, uint32_t b)
{
	int64_t x = level->sectors[a].doubleArea, y = level->sectors[b].doubleArea;
	return x < y || (x == y && a < b);
}

// New ranks when only the changed sectors' areas moved: the others keep their
// order, so merging them with the changed ones (sorted) gives the order a full
// sort would, in O(S + k log k) instead of O(S log S).
static bool ww_Rerank(wwContext* context, wwLevel* level, const wwMoveScratch* m)
{
	uint32_t n = level->sectorCount, k = m->changedCount;
	uint32_t* order = ww_Alloc(context, sizeof(uint32_t) * (n + 1));
	uint32_t* moved = ww_Alloc(context, sizeof(uint32_t) * (k + 1));
	if (order == NULL || moved == NULL)
	{
		ww_Free(context, order);
		ww_Free(context, moved);
		return false;
	}
	for (uint32_t s = 0; s < n; ++s)
		order[m->oldRank[s]] = s;
	for (uint32_t i = 0; i < k; ++i)
	{
		// Insertion sort: a patch changes few sectors.
		uint32_t s = m->changed[i], at = i;
		while (at > 0 && ww_RanksBefore(level, s, moved[at - 1]))
		{
			moved[at] = moved[at - 1];
			at--;
		}
		moved[at] = s;
	}
	uint32_t rank = 0, next = 0;
	for (uint32_t r = 0; r < n; ++r)
	{
		uint32_t s = order[r];
		if (m->sectorMark[s])
			continue; // placed from `moved`
		while (next < k && ww_RanksBefore(level, moved[next], s))
			level->sectors[moved[next++]].rank = rank++;
		level->sectors[s].rank = rank++;
	}
	while (next < k)
		level->sectors[moved[next++]].rank = rank++;
	ww_Free(context, order);
	ww_Free(context, moved);
	return true;
}

static void ww_MarkEdgeRows(const wwGrid* g, const wwEdge* e, uint8_t* rowMark)
{
	int32_t j0, j1;
	ww_EdgeRowRange(g, e, &j0, &j1);
	for (int32_t j = j0; j <= j1; ++j)
		rowMark[j] = 1;
}

// Rows to rebuild: every moved edge at its old and new position, and every changed
// sector that swapped rank order with another sector.
static uint32_t ww_MarkRows(const wwLevel* level, wwMoveScratch* m, bool ranksChanged)
{
	const wwGrid* g = &level->grid;
	for (uint32_t k = 0; k < m->touchedCount; ++k)
	{
		wwEdge old = level->edges[m->touched[k]];
		const int32_t* s = m->saved + 4 * k;
		old.ax = s[0], old.ay = s[1], old.bx = s[2], old.by = s[3];
		ww_MarkEdgeRows(g, &old, m->rowMark);
		ww_MarkEdgeRows(g, level->edges + m->touched[k], m->rowMark);
	}
	for (uint32_t k = 0; ranksChanged && k < m->changedCount; ++k)
	{
		uint32_t x = m->changed[k];
		const wwSector* sx = level->sectors + x;
		bool swapped = false;
		for (uint32_t y = 0; y < level->sectorCount && !swapped; ++y)
			swapped = (m->oldRank[x] < m->oldRank[y]) != (sx->rank < level->sectors[y].rank);
		for (uint32_t i = 0; swapped && i < sx->edgeCount; ++i)
			ww_MarkEdgeRows(g, level->edges + sx->firstEdge + i, m->rowMark);
	}
	uint32_t rows = 0;
	for (int32_t j = 0; j < g->height; ++j)
		rows += m->rowMark[j];
	return rows;
}

static wwLoadError ww_GridFailure(wwLoadResult* r)
{
	return ww_PatchFail(
		r, WW_LOAD_OUT_OF_MEMORY, 0, "out of memory (or degenerate geometry) building the spatial index", 0, NULL, 0, NULL);
}

static wwLoadError ww_MoveVertices(wwContext* context, wwLevel* level, const wwLevelPatch* p, wwLoadResult* r)
{
	wwMoveScratch m;
	if (!ww_AllocMoveScratch(context, level, p, &m))
	{
		ww_FreeMoveScratch(context, &m);
		return ww_PatchFail(r, WW_LOAD_OUT_OF_MEMORY, 0, "out of memory patching the level", 0, NULL, 0, NULL);
	}
	m.bounds[0] = level->minX, m.bounds[1] = level->minY, m.bounds[2] = level->maxX, m.bounds[3] = level->maxY;
	for (uint32_t s = 0; s < level->sectorCount; ++s)
		m.oldRank[s] = level->sectors[s].rank;
	ww_ApplyMoves(level, p, &m);
	bool areasChanged = ww_UpdateAreas(level, &m);
	wwLoadError error = WW_LOAD_OK;
	if (areasChanged && !ww_Rerank(context, level, &m))
	{
		error = ww_PatchFail(r, WW_LOAD_OUT_OF_MEMORY, 0, "out of memory ranking the sectors", 0, NULL, 0, NULL);
		goto done;
	}
	bool ranksChanged = false;
	for (uint32_t s = 0; s < level->sectorCount && !ranksChanged; ++s)
		ranksChanged = level->sectors[s].rank != m.oldRank[s];
	int32_t b[4];
	ww_ComputeBounds(level, &b[0], &b[1], &b[2], &b[3]);
	bool full = memcmp(b, m.bounds, sizeof(b)) != 0;
	uint32_t rows = full ? 0 : ww_MarkRows(level, &m, ranksChanged);
	// Past a quarter of the rows, a fresh build of the whole grid costs about the same.
	full = full || rows > (uint32_t)level->grid.height / 4;
	if (!full && rows > 0)
	{
		wwGridPatchResult outcome = ww_PatchGrid(context, level, m.rowMark);
		if (outcome == WW_GRID_FAILED)
		{
			error = ww_GridFailure(r);
			goto done;
		}
		full = outcome == WW_GRID_NEEDS_FULL;
	}
	if (full)
	{
		level->minX = b[0], level->minY = b[1], level->maxX = b[2], level->maxY = b[3];
		if (!ww_RebuildGrid(context, level))
		{
			error = ww_GridFailure(r);
			goto done;
		}
		rows = (uint32_t)level->grid.height;
		level->patchFullRebuilds += 1;
	}
	level->patchRows = rows;
done:
	if (error != WW_LOAD_OK)
		ww_UndoMoves(level, &m);
	ww_FreeMoveScratch(context, &m);
	return error;
}

wwLoadError wwLevel_Patch(wwContext* context, wwLevelId id, const wwLevelPatch* patch, wwLoadResult* result)
{
	if (result != NULL)
	{
		result->code = WW_LOAD_OK;
		result->byteOffset = 0;
		result->message[0] = 0;
	}
	wwLevel* level = ww_GetMutableLevel(context, id);
	if (level == NULL)
		return ww_PatchFail(result, WW_LOAD_INVALID_LEVEL, 0, "level handle ", wwStoreLevelId(id),
			" is null or stale (no level in slot ", id.index1, NULL);
	if (patch == NULL)
		return ww_PatchFail(result, WW_LOAD_TRUNCATED, 0, "null patch", 0, NULL, 0, NULL);
	wwLoadError error = ww_ValidatePatch(level, patch, result);
	if (error != WW_LOAD_OK)
		return error;
	// Vertex moves can still fail (memory); the fields below cannot, so they go last.
	if (patch->vertexCount > 0)
	{
		error = ww_MoveVertices(context, level, patch, result);
		if (error != WW_LOAD_OK)
			return error;
	}
	else
	{
		level->patchRows = 0;
	}
	for (uint32_t k = 0; k < patch->sectorCount; ++k)
	{
		wwSector* s = level->sectors + patch->sectors[k].sector;
		s->floor = patch->sectors[k].floor;
		s->ceiling = patch->sectors[k].ceiling;
		s->light = patch->sectors[k].light;
	}
	for (uint32_t k = 0; k < patch->edgeCount; ++k)
	{
		wwEdge* e = level->edges + patch->edges[k].edge;
		e->flags = patch->edges[k].flags;
		e->isWall = (e->neighbor < 0 || (e->flags & WW_EDGE_FLAG_BLOCKING) != 0) ? 1u : 0u;
	}
	return WW_LOAD_OK;
}

// ---- state hash ----

#define WW_HASH_OFFSET 0xcbf29ce484222325ull
#define WW_HASH_PRIME 0x100000001b3ull

static uint64_t ww_HashWords(uint64_t h, const uint32_t* words, size_t count)
{
	for (size_t i = 0; i < count; ++i)
	{
		for (int k = 0; k < 4; ++k)
		{
			h ^= (words[i] >> (8 * k)) & 0xffu;
			h *= WW_HASH_PRIME;
		}
	}
	return h;
}

static uint64_t ww_HashValue(uint64_t h, int64_t value)
{
	uint32_t w[2] = { (uint32_t)((uint64_t)value & 0xffffffffu), (uint32_t)((uint64_t)value >> 32) };
	return ww_HashWords(h, w, 2);
}

static uint64_t ww_HashDouble(uint64_t h, double value)
{
	int64_t bits;
	memcpy(&bits, &value, sizeof(bits));
	return ww_HashValue(h, bits);
}

uint64_t wwLevel_Hash(const wwContext* context, wwLevelId id)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL)
		return 0;
	uint64_t h = WW_HASH_OFFSET;
	const int64_t counts[] = { level->vertexCount, level->sectorCount, level->loopCount, level->edgeCount, level->minX,
		level->minY, level->maxX, level->maxY };
	for (size_t i = 0; i < sizeof(counts) / sizeof(counts[0]); ++i)
		h = ww_HashValue(h, counts[i]);
	for (uint32_t i = 0; i < level->sectorCount; ++i)
	{
		const wwSector* s = level->sectors + i;
		const int64_t f[] = { s->floor, s->ceiling, s->light, s->firstLoop, s->loopCount, s->firstEdge, s->edgeCount, s->rank,
			s->doubleArea };
		for (size_t k = 0; k < sizeof(f) / sizeof(f[0]); ++k)
			h = ww_HashValue(h, f[k]);
	}
	for (uint32_t i = 0; i < level->loopCount; ++i)
		h = ww_HashValue(h, (int64_t)level->loops[i].firstEdge << 32 | level->loops[i].edgeCount);
	for (uint32_t i = 0; i < level->edgeCount; ++i)
	{
		const wwEdge* e = level->edges + i;
		const int64_t f[] = { e->ax, e->ay, e->bx, e->by, e->sector, e->neighbor, e->flags, e->isWall };
		for (size_t k = 0; k < sizeof(f) / sizeof(f[0]); ++k)
			h = ww_HashValue(h, f[k]);
	}
	h = ww_HashWords(h, level->vertexEndStart, (size_t)level->vertexCount + 1);
	h = ww_HashWords(h, level->vertexEnds, 2 * (size_t)level->edgeCount);
	const wwGrid* g = &level->grid;
	h = ww_HashDouble(h, g->originX);
	h = ww_HashDouble(h, g->originY);
	h = ww_HashDouble(h, g->invCellSize);
	h = ww_HashDouble(h, g->cellsPerEdge);
	const int64_t gf[] = { g->cellSize, g->width, g->height, g->streamUsed, g->mixedCount, g->candidateCount, g->entryCount };
	for (size_t k = 0; k < sizeof(gf) / sizeof(gf[0]); ++k)
		h = ww_HashValue(h, gf[k]);
	ww_HashGrid(g, &h, ww_HashWords);
	return h;
}
