// libFuzzer target: the blob loader plus every query on whatever loads. Checks that
// loading never crashes, answers stay in range, the indexed query agrees with both
// brute-force tests at points off the edges, and no memory leaks.
#include "ww/level.h"

#include <stdlib.h>
#include <string.h>

static uint32_t get32(const uint8_t* p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

// Exact for the dyadic points used below. Blob already validated.
static int onAnyEdge(const uint8_t* b, double x, double y)
{
	uint32_t v = get32(b + 12), s = get32(b + 16), l = get32(b + 20);
	const uint8_t* verts = b + 32;
	const uint8_t* loops = verts + 8 * v + 24 * s;
	const uint8_t* edges = loops + 8 * l;
	for (uint32_t li = 0; li < l; ++li)
	{
		uint32_t first = get32(loops + 8 * li), n = get32(loops + 8 * li + 4);
		for (uint32_t k = 0; k < n; ++k)
		{
			uint32_t ia = get32(edges + 12 * (first + k)), ib = get32(edges + 12 * (first + (k + 1) % n));
			double ax = (int32_t)get32(verts + 8 * ia), ay = (int32_t)get32(verts + 8 * ia + 4);
			double bx = (int32_t)get32(verts + 8 * ib), by = (int32_t)get32(verts + 8 * ib + 4);
			double o = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
			if (o == 0.0 && x >= (ax < bx ? ax : bx) && x <= (ax < bx ? bx : ax) && y >= (ay < by ? ay : by) &&
				y <= (ay < by ? by : ay))
				return 1;
		}
	}
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	wwContextDef cdef = wwDefaultContextDef();
	cdef.memoryLimit = 48u << 20;
	wwContext* context = wwCreateContext(&cdef);
	// Copy to an exact-size buffer so ASan catches any over-read.
	uint8_t* blob = malloc(size ? size : 1);
	memcpy(blob, data, size);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = size;
	wwLoadResult r;
	wwLevelId id = wwCreateLevel(context, &def, &r);
	if ((id.index1 != 0) != (r.code == WW_LOAD_OK) || strlen(r.message) >= WW_MAX_ERROR_MESSAGE)
		abort();
	if (id.index1 != 0)
	{
		wwLevelStats st = wwLevel_GetStats(context, id);
		uint64_t seed = size * 0x9e3779b97f4a7c15ull;
		uint32_t edges = st.edgeCount;
		int queries = edges > 2000 ? 4 : 24;
		for (int q = 0; q < queries; ++q)
		{
			seed = seed * 6364136223846793005ull + 1442695040888963407ull;
			double w = (double)st.boundsMaxX - st.boundsMinX + 2, h = (double)st.boundsMaxY - st.boundsMinY + 2;
			// Dyadic points (1/1024 steps): every predicate is exact on them.
			double x = st.boundsMinX - 1 + (double)((seed >> 11) % 1048576) / 1048576.0 * w;
			double y = st.boundsMinY - 1 + (double)((seed >> 33) % 1048576) / 1048576.0 * h;
			x = (double)(int64_t)(x * 1024) / 1024, y = (double)(int64_t)(y * 1024) / 1024;
			wwVec2 p = { x, y };
			int32_t a = wwLevel_SectorAt(context, id, p);
			if (a < -1 || a >= (int32_t)st.sectorCount)
				abort();
			if (edges <= 4000 && !onAnyEdge(blob, x, y))
			{
				int32_t b = wwLevel_SectorAtMethod(context, id, p, WW_LOCATE_BRUTE_CROSSING);
				int32_t c = wwLevel_SectorAtMethod(context, id, p, WW_LOCATE_BRUTE_QUADRANT);
				if (a != b || b != c)
					abort();
			}
			wwWallHit hit;
			wwLevel_NearestWall(context, id, p, -1, &hit);
			wwSlideResult sr;
			wwLevel_Slide(context, id, p, wwMakeVec2((double)(seed % 200) - 100, (double)((seed >> 8) % 200) - 100),
				4 + (double)(seed % 16), &sr);
		}
		wwDestroyLevel(context, id);
	}
	if (wwContext_GetMemoryStats(context).allocationCount != 1)
		abort(); // leak
	wwDestroyContext(context);
	free(blob);
	return 0;
}
