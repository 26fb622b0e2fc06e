// Compiled level loading: validation of every byte (docs/compiled-level.md), then
// building the in-memory level and its grid; the level handle pool.
#include "core.h"
#include "script_core.h"

#define WW_HEADER_SIZE 32u
#define WW_VERTEX_SIZE 8u
#define WW_SECTOR_SIZE 24u
#define WW_LOOP_SIZE 8u
#define WW_EDGE_SIZE 12u
#define WW_COORD_LIMIT (1 << 20)

wwLevelDef wwDefaultLevelDef(void)
{
	wwLevelDef def;
	def.blob = NULL;
	def.size = 0;
	def.cellsPerEdge = WW_DEFAULT_CELLS_PER_EDGE;
	return def;
}

// ---- validation ----

// Fill the result: text, then optionally n1Label n1, then optionally n2Label n2 ")",
// then " at byte <offset>" (except for out-of-memory, which has no offset).
static wwLoadError ww_Fail(wwLoadResult* result, wwLoadError code, uint32_t offset, const char* text, const char* n1Label,
	int64_t n1, const char* n2Label, int64_t n2)
{
	if (result != NULL)
	{
		result->code = code;
		result->byteOffset = offset;
		wwStr s = { result->message, WW_MAX_ERROR_MESSAGE, 0 };
		result->message[0] = 0;
		ww_StrAppend(&s, text);
		if (n1Label != NULL)
		{
			ww_StrAppend(&s, n1Label);
			ww_StrAppendInt(&s, n1);
		}
		if (n2Label != NULL)
		{
			ww_StrAppend(&s, n2Label);
			ww_StrAppendInt(&s, n2);
			ww_StrAppend(&s, ")");
		}
		if (code != WW_LOAD_OUT_OF_MEMORY)
		{
			ww_StrAppend(&s, " at byte ");
			ww_StrAppendInt(&s, offset);
		}
	}
	return code;
}

static bool ww_InRange(int32_t v)
{
	return v >= -WW_COORD_LIMIT && v <= WW_COORD_LIMIT;
}

typedef struct wwCounts
{
	uint32_t v, s, l, e;
	uint32_t vertexOffset, sectorOffset, loopOffset, edgeOffset;
	uint32_t scriptOffset, scriptSize; // version 2: the script section after the edges (0 bytes: none)
} wwCounts;

static wwLoadError ww_ValidateHeader(const uint8_t* b, size_t size, wwCounts* c, wwLoadResult* r)
{
	if (size < WW_HEADER_SIZE)
	{
		return ww_Fail(r, WW_LOAD_TRUNCATED, (uint32_t)size, "blob too small for the header: ", "", (int64_t)size,
			" bytes (need ", WW_HEADER_SIZE);
	}
	if (b[0] != 'W' || b[1] != 'W' || b[2] != 'L' || b[3] != 'V')
	{
		return ww_Fail(r, WW_LOAD_BAD_MAGIC, 0, "bad magic (expected WWLV)", NULL, 0, NULL, 0);
	}
	uint16_t version = ww_ReadU16(b + 4);
	if (version != 1 && version != 2)
	{
		return ww_Fail(r, WW_LOAD_BAD_VERSION, 4, "unsupported version ", "", version, " (supported up to ", 2);
	}
	uint16_t headerSize = ww_ReadU16(b + 6);
	if (headerSize != WW_HEADER_SIZE)
	{
		return ww_Fail(r, WW_LOAD_BAD_VERSION, 6, "unsupported header size ", "", headerSize, " (expected ", WW_HEADER_SIZE);
	}
	uint32_t totalSize = ww_ReadU32(b + 8);
	if (totalSize > size)
	{
		return ww_Fail(
			r, WW_LOAD_TRUNCATED, 8, "blob truncated: totalSize ", "", totalSize, " exceeds blob length (", (int64_t)size);
	}
	if (totalSize < size)
	{
		return ww_Fail(r, WW_LOAD_SIZE_MISMATCH, 8, "totalSize ", "", totalSize, " differs from blob length (", (int64_t)size);
	}
	static const uint32_t limits[4] = { 1u << 20, 1u << 20, 1u << 22, 1u << 23 };
	static const char* names[4] = { "vertexCount ", "sectorCount ", "loopCount ", "edgeCount " };
	uint32_t counts[4];
	for (int i = 0; i < 4; ++i)
	{
		counts[i] = ww_ReadU32(b + 12 + 4 * i);
		if (counts[i] > limits[i])
		{
			return ww_Fail(
				r, WW_LOAD_COUNT_OVER_LIMIT, 12 + 4 * (uint32_t)i, names[i], "", counts[i], " over limit (max ", limits[i]);
		}
	}
	// Version 1: reserved, 0. Version 2: the byte size of the script section.
	uint32_t scriptSize = ww_ReadU32(b + 28);
	if (version == 1 && scriptSize != 0)
	{
		return ww_Fail(r, WW_LOAD_RESERVED_NOT_ZERO, 28, "reserved header field is ", "", scriptSize, " (expected ", 0);
	}
	if (scriptSize % 4 != 0)
	{
		return ww_Fail(r, WW_LOAD_SIZE_MISMATCH, 28, "script section size ", "", scriptSize, " not a multiple of 4 (", 4);
	}
	uint64_t expected = (uint64_t)WW_HEADER_SIZE + (uint64_t)WW_VERTEX_SIZE * counts[0] + (uint64_t)WW_SECTOR_SIZE * counts[1] +
		(uint64_t)WW_LOOP_SIZE * counts[2] + (uint64_t)WW_EDGE_SIZE * counts[3] + scriptSize;
	if (expected != totalSize)
	{
		return ww_Fail(
			r, WW_LOAD_SIZE_MISMATCH, 8, "totalSize ", "", totalSize, " does not match the counts (expected ", (int64_t)expected);
	}
	c->v = counts[0];
	c->s = counts[1];
	c->l = counts[2];
	c->e = counts[3];
	c->vertexOffset = WW_HEADER_SIZE;
	c->sectorOffset = c->vertexOffset + WW_VERTEX_SIZE * c->v;
	c->loopOffset = c->sectorOffset + WW_SECTOR_SIZE * c->s;
	c->edgeOffset = c->loopOffset + WW_LOOP_SIZE * c->l;
	c->scriptOffset = c->edgeOffset + WW_EDGE_SIZE * c->e;
	c->scriptSize = scriptSize;
	return WW_LOAD_OK;
}

static wwLoadError ww_ValidateVertices(const uint8_t* b, const wwCounts* c, wwLoadResult* r)
{
	for (uint32_t i = 0; i < c->v; ++i)
	{
		uint32_t at = c->vertexOffset + WW_VERTEX_SIZE * i;
		for (uint32_t k = 0; k < 2; ++k)
		{
			int32_t value = ww_ReadI32(b + at + 4 * k);
			if (!ww_InRange(value))
			{
				return ww_Fail(r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 4 * k, k == 0 ? "vertex x " : "vertex y ", "", value,
					" out of range (limit ", WW_COORD_LIMIT);
			}
		}
	}
	return WW_LOAD_OK;
}

static wwLoadError ww_ValidateSectors(const uint8_t* b, const wwCounts* c, wwLoadResult* r)
{
	uint32_t nextLoop = 0;
	for (uint32_t i = 0; i < c->s; ++i)
	{
		uint32_t at = c->sectorOffset + WW_SECTOR_SIZE * i;
		int32_t floor = ww_ReadI32(b + at), ceiling = ww_ReadI32(b + at + 4);
		if (!ww_InRange(floor))
		{
			return ww_Fail(
				r, WW_LOAD_VALUE_OUT_OF_RANGE, at, "sector floor ", "", floor, " out of range (limit ", WW_COORD_LIMIT);
		}
		if (!ww_InRange(ceiling))
		{
			return ww_Fail(
				r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 4, "sector ceiling ", "", ceiling, " out of range (limit ", WW_COORD_LIMIT);
		}
		uint32_t light = ww_ReadU32(b + at + 8);
		if (light > 255)
		{
			return ww_Fail(r, WW_LOAD_VALUE_OUT_OF_RANGE, at + 8, "sector light ", "", light, " out of range (max ", 255);
		}
		uint32_t firstLoop = ww_ReadU32(b + at + 12);
		if (firstLoop != nextLoop)
		{
			return ww_Fail(
				r, WW_LOAD_BAD_SECTOR_LOOPS, at + 12, "sector firstLoop ", "", firstLoop, " not contiguous (expected ", nextLoop);
		}
		uint32_t loopCount = ww_ReadU32(b + at + 16);
		if (loopCount > c->l - nextLoop)
		{
			return ww_Fail(r, WW_LOAD_BAD_SECTOR_LOOPS, at + 16, "sector loopCount ", "", loopCount, " invalid (loops left ",
				c->l - nextLoop);
		}
		nextLoop += loopCount;
		uint32_t flags = ww_ReadU32(b + at + 20);
		if (flags != 0)
		{
			return ww_Fail(r, WW_LOAD_RESERVED_NOT_ZERO, at + 20, "sector flags ", "", flags, " (expected ", 0);
		}
	}
	if (nextLoop != c->l)
	{
		uint32_t at = c->s > 0 ? c->sectorOffset + WW_SECTOR_SIZE * (c->s - 1) + 16 : 20;
		return ww_Fail(r, WW_LOAD_BAD_SECTOR_LOOPS, at, "sector loops end at ", "", nextLoop, " instead of L (L = ", c->l);
	}
	return WW_LOAD_OK;
}

static wwLoadError ww_ValidateLoops(const uint8_t* b, const wwCounts* c, wwLoadResult* r)
{
	uint32_t nextEdge = 0;
	for (uint32_t i = 0; i < c->l; ++i)
	{
		uint32_t at = c->loopOffset + WW_LOOP_SIZE * i;
		uint32_t firstEdge = ww_ReadU32(b + at);
		if (firstEdge != nextEdge)
		{
			return ww_Fail(
				r, WW_LOAD_BAD_LOOP_EDGES, at, "loop firstEdge ", "", firstEdge, " not contiguous (expected ", nextEdge);
		}
		uint32_t edgeCount = ww_ReadU32(b + at + 4);
		if (edgeCount < 3 || edgeCount > c->e - nextEdge)
		{
			return ww_Fail(
				r, WW_LOAD_BAD_LOOP_EDGES, at + 4, "loop edgeCount ", "", edgeCount, " invalid (edges left ", c->e - nextEdge);
		}
		nextEdge += edgeCount;
	}
	if (nextEdge != c->e)
	{
		uint32_t at = c->l > 0 ? c->loopOffset + WW_LOOP_SIZE * (c->l - 1) + 4 : 24;
		return ww_Fail(r, WW_LOAD_BAD_LOOP_EDGES, at, "loop edges end at ", "", nextEdge, " instead of E (E = ", c->e);
	}
	return WW_LOAD_OK;
}

static wwLoadError ww_ValidateEdges(const uint8_t* b, const wwCounts* c, wwLoadResult* r)
{
	for (uint32_t i = 0; i < c->e; ++i)
	{
		uint32_t at = c->edgeOffset + WW_EDGE_SIZE * i;
		uint32_t vertex = ww_ReadU32(b + at);
		if (vertex >= c->v)
		{
			return ww_Fail(r, WW_LOAD_BAD_VERTEX_INDEX, at, "vertex index ", "", vertex, " out of range (V = ", c->v);
		}
		int32_t neighbor = ww_ReadI32(b + at + 4);
		if (neighbor < -1 || (neighbor >= 0 && (uint32_t)neighbor >= c->s))
		{
			return ww_Fail(r, WW_LOAD_BAD_NEIGHBOR, at + 4, "neighbor ", "", neighbor, " out of range (S = ", c->s);
		}
	}
	// Zero-length needs the next edge's vertex, so it runs after all indices are known good.
	for (uint32_t li = 0; li < c->l; ++li)
	{
		uint32_t first = ww_ReadU32(b + c->loopOffset + WW_LOOP_SIZE * li);
		uint32_t count = ww_ReadU32(b + c->loopOffset + WW_LOOP_SIZE * li + 4);
		for (uint32_t k = 0; k < count; ++k)
		{
			uint32_t at = c->edgeOffset + WW_EDGE_SIZE * (first + k);
			uint32_t nextAt = c->edgeOffset + WW_EDGE_SIZE * (first + (k + 1 == count ? 0 : k + 1));
			uint32_t vertex = ww_ReadU32(b + at);
			if (vertex == ww_ReadU32(b + nextAt))
			{
				return ww_Fail(
					r, WW_LOAD_ZERO_LENGTH_EDGE, at, "zero-length edge ", "", first + k, " (both ends vertex ", vertex);
			}
		}
	}
	return WW_LOAD_OK;
}

static wwLoadError ww_Validate(wwContext* context, const uint8_t* b, size_t size, wwCounts* c, wwLoadResult* r)
{
	if (r != NULL)
	{
		r->code = WW_LOAD_OK;
		r->byteOffset = 0;
		r->message[0] = 0;
	}
	if (b == NULL && size != 0)
	{
		return ww_Fail(r, WW_LOAD_TRUNCATED, 0, "null blob", NULL, 0, NULL, 0);
	}
	wwLoadError e = ww_ValidateHeader(b, size, c, r);
	if (e == WW_LOAD_OK)
		e = ww_ValidateVertices(b, c, r);
	if (e == WW_LOAD_OK)
		e = ww_ValidateSectors(b, c, r);
	if (e == WW_LOAD_OK)
		e = ww_ValidateLoops(b, c, r);
	if (e == WW_LOAD_OK)
		e = ww_ValidateEdges(b, c, r);
	if (e == WW_LOAD_OK && c->scriptSize > 0)
		e = ww_ScriptValidate(context, b + c->scriptOffset, c->scriptSize, c->s, c->v, c->scriptOffset, r);
	return e;
}

wwLoadError wwValidateLevelBlob(const void* blob, size_t size, wwLoadResult* result)
{
	wwCounts c;
	// The script check needs scratch memory: a context of its own.
	wwContextDef def = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&def);
	if (context == NULL)
		return ww_Fail(result, WW_LOAD_OUT_OF_MEMORY, 0, "out of memory", NULL, 0, NULL, 0);
	wwLoadError e = ww_Validate(context, blob, size, &c, result);
	wwDestroyContext(context);
	return e;
}

// ---- building ----

void* ww_LevelAlloc(wwContext* context, wwLevel* level, size_t size)
{
	void* p = ww_Alloc(context, size == 0 ? 1 : size);
	if (p != NULL)
	{
		level->heapBytes += size == 0 ? 1 : size;
	}
	return p;
}

static void ww_FreeLevel(wwContext* context, wwLevel* level)
{
	ww_DestroyGrid(context, level);
	ww_Free(context, level->sectors);
	ww_Free(context, level->loops);
	ww_Free(context, level->edges);
	ww_Free(context, level->vertexEndStart);
	ww_Free(context, level->vertexEnds);
	ww_Free(context, level->script);
	ww_Free(context, level);
}

// Sum of signed loop areas, doubled, exact in 64 bits for any sane map; wraps (no UB)
// for adversarial self-overlapping loops.
int64_t ww_SectorDoubleArea(const wwLevel* level, const wwSector* s)
{
	uint64_t sum = 0;
	for (uint32_t i = 0; i < s->edgeCount; ++i)
	{
		const wwEdge* e = level->edges + s->firstEdge + i;
		int64_t term = (int64_t)e->ax * e->by - (int64_t)e->bx * e->ay;
		sum += (uint64_t)term;
	}
	int64_t area = (int64_t)sum;
	return area < 0 ? -area : area;
}

// Ranks order sectors by (|area|, index): the smallest area wins an overlap.
static bool ww_RankSectors(wwContext* context, wwLevel* level)
{
	uint32_t n = level->sectorCount;
	uint32_t* order = ww_Alloc(context, sizeof(uint32_t) * (n + 1));
	uint32_t* scratch = ww_Alloc(context, sizeof(uint32_t) * (n + 1));
	if (order == NULL || scratch == NULL)
	{
		ww_Free(context, order);
		ww_Free(context, scratch);
		return false;
	}
	for (uint32_t i = 0; i < n; ++i)
	{
		order[i] = i;
	}
	// Bottom-up merge sort: stable, so equal areas keep index order.
	for (uint32_t width = 1; width < n; width *= 2)
	{
		for (uint32_t lo = 0; lo < n; lo += 2 * width)
		{
			uint32_t mid = lo + width < n ? lo + width : n;
			uint32_t hi = lo + 2 * width < n ? lo + 2 * width : n;
			uint32_t i = lo, j = mid, k = lo;
			while (i < mid && j < hi)
			{
				if (level->sectors[order[j]].doubleArea < level->sectors[order[i]].doubleArea)
					scratch[k++] = order[j++];
				else
					scratch[k++] = order[i++];
			}
			while (i < mid)
				scratch[k++] = order[i++];
			while (j < hi)
				scratch[k++] = order[j++];
		}
		memcpy(order, scratch, sizeof(uint32_t) * n);
	}
	for (uint32_t i = 0; i < n; ++i)
	{
		level->sectors[order[i]].rank = i;
	}
	ww_Free(context, order);
	ww_Free(context, scratch);
	return true;
}

static void ww_ReadLevel(const uint8_t* b, const wwCounts* c, wwLevel* level)
{
	level->minX = level->minY = INT32_MAX;
	level->maxX = level->maxY = INT32_MIN;
	for (uint32_t si = 0; si < c->s; ++si)
	{
		const uint8_t* p = b + c->sectorOffset + WW_SECTOR_SIZE * si;
		wwSector* s = level->sectors + si;
		s->floor = ww_ReadI32(p);
		s->ceiling = ww_ReadI32(p + 4);
		s->light = ww_ReadU32(p + 8);
		s->firstLoop = ww_ReadU32(p + 12);
		s->loopCount = ww_ReadU32(p + 16);
		if (s->loopCount == 0)
		{
			// An empty sector (e.g. a Doom sector whose lines enclose no area) keeps its index but holds nothing.
			s->firstEdge = 0;
			s->edgeCount = 0;
			s->doubleArea = 0;
			continue;
		}
		s->firstEdge = ww_ReadU32(b + c->loopOffset + WW_LOOP_SIZE * s->firstLoop);
		uint32_t lastLoop = s->firstLoop + s->loopCount - 1;
		const uint8_t* lp = b + c->loopOffset + WW_LOOP_SIZE * lastLoop;
		s->edgeCount = ww_ReadU32(lp) + ww_ReadU32(lp + 4) - s->firstEdge;
		for (uint32_t li = s->firstLoop; li <= lastLoop; ++li)
		{
			const uint8_t* q = b + c->loopOffset + WW_LOOP_SIZE * li;
			wwLoop* loop = level->loops + li;
			loop->firstEdge = ww_ReadU32(q);
			loop->edgeCount = ww_ReadU32(q + 4);
			for (uint32_t k = 0; k < loop->edgeCount; ++k)
			{
				uint32_t ei = loop->firstEdge + k;
				uint32_t ni = loop->firstEdge + (k + 1 == loop->edgeCount ? 0 : k + 1);
				const uint8_t* ep = b + c->edgeOffset + WW_EDGE_SIZE * ei;
				uint32_t va = ww_ReadU32(ep);
				uint32_t vb = ww_ReadU32(b + c->edgeOffset + WW_EDGE_SIZE * ni);
				wwEdge* e = level->edges + ei;
				e->ax = ww_ReadI32(b + c->vertexOffset + WW_VERTEX_SIZE * va);
				e->ay = ww_ReadI32(b + c->vertexOffset + WW_VERTEX_SIZE * va + 4);
				e->bx = ww_ReadI32(b + c->vertexOffset + WW_VERTEX_SIZE * vb);
				e->by = ww_ReadI32(b + c->vertexOffset + WW_VERTEX_SIZE * vb + 4);
				e->sector = (int32_t)si;
				e->neighbor = ww_ReadI32(ep + 4);
				e->flags = ww_ReadU32(ep + 8);
				e->isWall = (e->neighbor < 0 || (e->flags & WW_EDGE_FLAG_BLOCKING) != 0) ? 1u : 0u;
				level->minX = e->ax < level->minX ? e->ax : level->minX;
				level->minY = e->ay < level->minY ? e->ay : level->minY;
				level->maxX = e->ax > level->maxX ? e->ax : level->maxX;
				level->maxY = e->ay > level->maxY ? e->ay : level->maxY;
			}
		}
		s->doubleArea = ww_SectorDoubleArea(level, s);
	}
	if (c->e == 0)
	{
		level->minX = level->minY = level->maxX = level->maxY = 0;
	}
}

void ww_ComputeBounds(const wwLevel* level, int32_t* minX, int32_t* minY, int32_t* maxX, int32_t* maxY)
{
	int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
	for (uint32_t i = 0; i < level->edgeCount; ++i)
	{
		const wwEdge* e = level->edges + i;
		x0 = e->ax < x0 ? e->ax : x0;
		y0 = e->ay < y0 ? e->ay : y0;
		x1 = e->ax > x1 ? e->ax : x1;
		y1 = e->ay > y1 ? e->ay : y1;
	}
	if (level->edgeCount == 0)
		x0 = y0 = x1 = y1 = 0;
	*minX = x0, *minY = y0, *maxX = x1, *maxY = y1;
}

// The vertex -> edge ends index (see wwLevel.vertexEnds), from the blob's edge records.
static bool ww_IndexVertexEnds(wwContext* context, const uint8_t* b, const wwCounts* c, wwLevel* level)
{
	level->vertexEndStart = ww_LevelAlloc(context, level, sizeof(uint32_t) * ((size_t)c->v + 1));
	level->vertexEnds = ww_LevelAlloc(context, level, sizeof(uint32_t) * 2 * (size_t)c->e);
	if (level->vertexEndStart == NULL || level->vertexEnds == NULL)
		return false;
	uint32_t* start = level->vertexEndStart;
	memset(start, 0, sizeof(uint32_t) * ((size_t)c->v + 1));
	for (int pass = 0; pass < 2; ++pass)
	{
		for (uint32_t li = 0; li < c->l; ++li)
		{
			uint32_t first = ww_ReadU32(b + c->loopOffset + WW_LOOP_SIZE * li);
			uint32_t count = ww_ReadU32(b + c->loopOffset + WW_LOOP_SIZE * li + 4);
			for (uint32_t k = 0; k < count; ++k)
			{
				uint32_t ei = first + k, ni = first + (k + 1 == count ? 0 : k + 1);
				uint32_t va = ww_ReadU32(b + c->edgeOffset + WW_EDGE_SIZE * ei);
				uint32_t vb = ww_ReadU32(b + c->edgeOffset + WW_EDGE_SIZE * ni);
				if (pass == 0)
				{
					start[va + 1] += 1;
					start[vb + 1] += 1;
				}
				else
				{
					level->vertexEnds[start[va]++] = ei << 1;
					level->vertexEnds[start[vb]++] = ei << 1 | 1u;
				}
			}
		}
		if (pass == 0)
		{
			for (uint32_t v = 0; v < c->v; ++v)
				start[v + 1] += start[v];
		}
		else
		{
			// The fill advanced each start to the next vertex's: shift back.
			for (uint32_t v = c->v; v > 0; --v)
				start[v] = start[v - 1];
			start[0] = 0;
		}
	}
	return true;
}

static void ww_LogLoaded(const wwContext* context, const wwLevel* level)
{
	char text[160];
	wwStr s = { text, sizeof(text), 0 };
	ww_StrAppend(&s, "level loaded: ");
	ww_StrAppendInt(&s, level->sectorCount);
	ww_StrAppend(&s, " sectors, ");
	ww_StrAppendInt(&s, level->edgeCount);
	ww_StrAppend(&s, " edges, grid ");
	ww_StrAppendInt(&s, level->grid.width);
	ww_StrAppend(&s, "x");
	ww_StrAppendInt(&s, level->grid.height);
	ww_StrAppend(&s, " cells of ");
	ww_StrAppendInt(&s, level->grid.cellSize);
	ww_StrAppend(&s, " units, ");
	ww_StrAppendInt(&s, (int64_t)level->heapBytes);
	ww_StrAppend(&s, " bytes");
	ww_Log(context, text);
}

static int ww_FindFreeSlot(const wwContext* context)
{
	for (int i = 0; i < WW_MAX_LEVELS; ++i)
	{
		if (context->slots[i].level == NULL)
			return i;
	}
	return -1;
}

static wwLevelId ww_OutOfMemory(wwLoadResult* result, const char* what)
{
	ww_Fail(result, WW_LOAD_OUT_OF_MEMORY, 0, what, NULL, 0, NULL, 0);
	return wwNullLevelId;
}

wwLevelId wwCreateLevel(wwContext* context, const wwLevelDef* def, wwLoadResult* result)
{
	wwCounts c;
	const uint8_t* b = def->blob;
	if (ww_Validate(context, b, def->size, &c, result) != WW_LOAD_OK)
	{
		return wwNullLevelId;
	}
	int slot = ww_FindFreeSlot(context);
	if (slot < 0)
	{
		return ww_OutOfMemory(result, "level pool full (WW_MAX_LEVELS)");
	}
	wwLevel* level = ww_Alloc(context, sizeof(wwLevel));
	if (level == NULL)
	{
		return ww_OutOfMemory(result, "out of memory allocating the level");
	}
	memset(level, 0, sizeof(*level));
	level->heapBytes = sizeof(wwLevel);
	level->vertexCount = c.v;
	level->sectorCount = c.s;
	level->loopCount = c.l;
	level->edgeCount = c.e;
	level->sectors = ww_LevelAlloc(context, level, sizeof(wwSector) * c.s);
	level->loops = ww_LevelAlloc(context, level, sizeof(wwLoop) * c.l);
	level->edges = ww_LevelAlloc(context, level, sizeof(wwEdge) * c.e);
	if (level->sectors == NULL || level->loops == NULL || level->edges == NULL)
	{
		ww_FreeLevel(context, level);
		return ww_OutOfMemory(result, "out of memory allocating level arrays");
	}
	ww_ReadLevel(b, &c, level);
	if (!ww_IndexVertexEnds(context, b, &c, level))
	{
		ww_FreeLevel(context, level);
		return ww_OutOfMemory(result, "out of memory allocating level arrays");
	}
	double cellsPerEdge = def->cellsPerEdge > 0.0 ? def->cellsPerEdge : WW_DEFAULT_CELLS_PER_EDGE;
	if (!ww_RankSectors(context, level) || !ww_BuildGrid(context, level, cellsPerEdge))
	{
		ww_FreeLevel(context, level);
		return ww_OutOfMemory(result, "out of memory (or degenerate geometry) building the spatial index");
	}
	if (c.scriptSize > 0)
	{
		level->script = ww_LevelAlloc(context, level, c.scriptSize);
		if (level->script == NULL)
		{
			ww_FreeLevel(context, level);
			return ww_OutOfMemory(result, "out of memory copying the script section");
		}
		memcpy(level->script, b + c.scriptOffset, c.scriptSize);
		level->scriptSize = c.scriptSize;
		uint64_t h = 0xcbf29ce484222325ull;
		for (uint32_t i = 0; i < c.scriptSize; ++i)
			h = (h ^ level->script[i]) * 0x100000001b3ull;
		level->scriptHash = h;
	}
	context->slots[slot].level = level;
	wwLevelId id = { (uint16_t)(slot + 1), context->slots[slot].generation };
	ww_LogLoaded(context, level);
	return id;
}

const wwLevel* ww_GetLevel(const wwContext* context, wwLevelId id)
{
	if (context == NULL || id.index1 == 0 || id.index1 > WW_MAX_LEVELS)
	{
		return NULL;
	}
	const wwLevelSlot* slot = context->slots + (id.index1 - 1);
	if (slot->level == NULL || slot->generation != id.generation)
	{
		return NULL;
	}
	return slot->level;
}

wwLevel* ww_GetMutableLevel(wwContext* context, wwLevelId id)
{
	return ww_GetLevel(context, id) != NULL ? context->slots[id.index1 - 1].level : NULL;
}

void wwDestroyLevel(wwContext* context, wwLevelId id)
{
	if (ww_GetLevel(context, id) == NULL)
	{
		return;
	}
	wwLevelSlot* slot = context->slots + (id.index1 - 1);
	ww_FreeLevel(context, slot->level);
	slot->level = NULL;
	// 15-bit generations keep packed ids positive as JavaScript int32 too.
	slot->generation = (uint16_t)(slot->generation == 0x7fff ? 1 : slot->generation + 1);
}

bool wwLevel_IsValid(const wwContext* context, wwLevelId id)
{
	return ww_GetLevel(context, id) != NULL;
}

int32_t wwLevel_GetSectorCount(const wwContext* context, wwLevelId id)
{
	const wwLevel* level = ww_GetLevel(context, id);
	return level ? (int32_t)level->sectorCount : 0;
}

int64_t wwLevel_GetSectorDoubleArea(const wwContext* context, wwLevelId id, int32_t sector)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || sector < 0 || (uint32_t)sector >= level->sectorCount)
	{
		return -1;
	}
	return level->sectors[sector].doubleArea;
}

bool wwLevel_GetSector(const wwContext* context, wwLevelId id, int32_t sector, wwSectorInfo* info)
{
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL || info == NULL || sector < 0 || (uint32_t)sector >= level->sectorCount)
		return false;
	const wwSector* s = level->sectors + sector;
	info->floor = s->floor;
	info->ceiling = s->ceiling;
	info->light = s->light;
	info->loopCount = s->loopCount;
	info->edgeCount = s->edgeCount;
	info->doubleArea = s->doubleArea;
	return true;
}

wwLevelStats wwLevel_GetStats(const wwContext* context, wwLevelId id)
{
	wwLevelStats s;
	memset(&s, 0, sizeof(s));
	const wwLevel* level = ww_GetLevel(context, id);
	if (level == NULL)
	{
		return s;
	}
	s.sectorCount = level->sectorCount;
	s.loopCount = level->loopCount;
	s.edgeCount = level->edgeCount;
	s.gridWidth = (uint32_t)level->grid.width;
	s.gridHeight = (uint32_t)level->grid.height;
	s.cellSize = (uint32_t)level->grid.cellSize;
	s.mixedCells = level->grid.mixedCount;
	s.cellEdgeEntries = level->grid.entryCount;
	s.candidateEntries = level->grid.candidateCount;
	s.heapBytes = level->heapBytes;
	s.boundsMinX = level->minX;
	s.boundsMinY = level->minY;
	s.boundsMaxX = level->maxX;
	s.boundsMaxY = level->maxY;
	s.patchRows = level->patchRows;
	s.patchFullRebuilds = level->patchFullRebuilds;
	return s;
}
