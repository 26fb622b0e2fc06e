// Scene builders (see scenes.h). Blobs follow docs/compiled-level.md exactly.
#include "scenes.h"

#include <stdlib.h>
#include <string.h>

static void* ww_Grow(void* p, uint32_t* capacity, uint32_t needed, size_t itemSize)
{
	if (needed <= *capacity)
		return p;
	uint32_t c = *capacity ? *capacity : 16;
	while (c < needed)
		c *= 2;
	*capacity = c;
	void* q = realloc(p, (size_t)c * itemSize);
	if (q == NULL)
		abort();
	return q;
}

void wwScene_Init(wwSceneBuilder* b)
{
	memset(b, 0, sizeof(*b));
}

void wwScene_Free(wwSceneBuilder* b)
{
	free(b->vertices);
	free(b->sectors);
	free(b->loops);
	free(b->edges);
	memset(b, 0, sizeof(*b));
}

int32_t wwScene_BeginSector(wwSceneBuilder* b, int32_t floor, int32_t ceiling, uint32_t light)
{
	b->sectors = ww_Grow(b->sectors, &b->sectorCapacity, b->sectorCount + 1, 6 * sizeof(uint32_t));
	uint32_t* s = b->sectors + 6 * b->sectorCount;
	s[0] = (uint32_t)floor;
	s[1] = (uint32_t)ceiling;
	s[2] = light;
	s[3] = b->loopCount;
	s[4] = 0;
	s[5] = 0;
	return (int32_t)b->sectorCount++;
}

void wwScene_AddLoop(wwSceneBuilder* b, const int32_t* xy, uint32_t n, const int32_t* neighbors, const uint32_t* flags)
{
	b->vertices = ww_Grow(b->vertices, &b->vertexCapacity, b->vertexCount + n, 2 * sizeof(int32_t));
	b->loops = ww_Grow(b->loops, &b->loopCapacity, b->loopCount + 1, 2 * sizeof(uint32_t));
	b->edges = ww_Grow(b->edges, &b->edgeCapacity, b->edgeCount + n, 3 * sizeof(uint32_t));
	b->loops[2 * b->loopCount] = b->edgeCount;
	b->loops[2 * b->loopCount + 1] = n;
	b->loopCount++;
	b->sectors[6 * (b->sectorCount - 1) + 4] += 1;
	for (uint32_t i = 0; i < n; ++i)
	{
		b->vertices[2 * b->vertexCount] = xy[2 * i];
		b->vertices[2 * b->vertexCount + 1] = xy[2 * i + 1];
		uint32_t* e = b->edges + 3 * b->edgeCount;
		e[0] = b->vertexCount;
		e[1] = (uint32_t)(neighbors ? neighbors[i] : -1);
		e[2] = flags ? flags[i] : 0;
		b->vertexCount++;
		b->edgeCount++;
	}
}

void wwScene_AddRect(wwSceneBuilder* b, int32_t x0, int32_t y0, int32_t x1, int32_t y1, int cw)
{
	int32_t ccw[8] = { x0, y0, x1, y0, x1, y1, x0, y1 };
	int32_t rev[8] = { x0, y0, x0, y1, x1, y1, x1, y0 };
	wwScene_AddLoop(b, cw ? rev : ccw, 4, NULL, NULL);
}

static void ww_Put32(uint8_t* p, uint32_t v)
{
	p[0] = (uint8_t)v;
	p[1] = (uint8_t)(v >> 8);
	p[2] = (uint8_t)(v >> 16);
	p[3] = (uint8_t)(v >> 24);
}

uint8_t* wwScene_Finish(const wwSceneBuilder* b, size_t* size)
{
	size_t total =
		32 + 8 * (size_t)b->vertexCount + 24 * (size_t)b->sectorCount + 8 * (size_t)b->loopCount + 12 * (size_t)b->edgeCount;
	uint8_t* blob = calloc(1, total);
	if (blob == NULL)
		abort();
	memcpy(blob, "WWLV", 4);
	blob[4] = 1;
	blob[6] = 32;
	ww_Put32(blob + 8, (uint32_t)total);
	ww_Put32(blob + 12, b->vertexCount);
	ww_Put32(blob + 16, b->sectorCount);
	ww_Put32(blob + 20, b->loopCount);
	ww_Put32(blob + 24, b->edgeCount);
	uint8_t* p = blob + 32;
	for (uint32_t i = 0; i < 2 * b->vertexCount; ++i, p += 4)
		ww_Put32(p, (uint32_t)b->vertices[i]);
	for (uint32_t i = 0; i < 6 * b->sectorCount; ++i, p += 4)
		ww_Put32(p, b->sectors[i]);
	for (uint32_t i = 0; i < 2 * b->loopCount; ++i, p += 4)
		ww_Put32(p, b->loops[i]);
	for (uint32_t i = 0; i < 3 * b->edgeCount; ++i, p += 4)
		ww_Put32(p, b->edges[i]);
	*size = total;
	return blob;
}

uint8_t* wwSceneTwoRooms(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	int32_t left[8] = { 0, 0, 100, 0, 100, 100, 0, 100 };
	int32_t leftN[4] = { -1, 1, -1, -1 };
	int32_t right[8] = { 100, 0, 200, 0, 200, 100, 100, 100 };
	int32_t rightN[4] = { -1, -1, -1, 0 };
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, left, 4, leftN, NULL);
	wwScene_BeginSector(&b, 16, 128, 200);
	wwScene_AddLoop(&b, right, 4, rightN, NULL);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint8_t* wwSceneConcaveC(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	// C: outer 0..300, with a notch from x = 100..300, y = 100..200 cut out.
	int32_t c[16] = { 0, 0, 300, 0, 300, 100, 100, 100, 100, 200, 300, 200, 300, 300, 0, 300 };
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, c, 8, NULL, NULL);
	// Sector 1: the room around it, holding the C as a hole (even-odd).
	wwScene_BeginSector(&b, 0, 256, 160);
	wwScene_AddRect(&b, -100, -100, 400, 400, 0);
	wwScene_AddLoop(&b, c, 8, NULL, NULL);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint8_t* wwSceneHoleIsland(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160); // ring
	wwScene_AddRect(&b, 0, 0, 400, 400, 0);
	wwScene_AddRect(&b, 100, 100, 300, 300, 1);
	wwScene_BeginSector(&b, 32, 128, 160); // island with a solid pillar hole
	wwScene_AddRect(&b, 100, 100, 300, 300, 0);
	wwScene_AddRect(&b, 180, 180, 220, 220, 1);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint8_t* wwSceneMultiPolygon(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 50, 50, 0);
	wwScene_AddRect(&b, 200, 0, 260, 70, 0);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 90, 0, 150, 40, 0);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint8_t* wwSceneOverlap(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 0, 0, 1000, 1000, 0);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 100, 100, 400, 400, 0);
	wwScene_BeginSector(&b, 0, 128, 160); // same area as sector 1, clockwise
	wwScene_AddRect(&b, 250, 250, 550, 550, 1);
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddRect(&b, 300, 300, 350, 350, 0);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint8_t* wwSceneVertexFan(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	// A comb: many teeth whose tips and notches sit on the same horizontal lines,
	// plus vertices stacked on the same vertical lines.
	int32_t xy[128];
	uint32_t n = 0;
	xy[2 * n] = 0, xy[2 * n + 1] = 0, n++;
	for (int t = 0; t < 8; ++t)
	{
		xy[2 * n] = 40 * t + 20, xy[2 * n + 1] = 0, n++;
		xy[2 * n] = 40 * t + 20, xy[2 * n + 1] = 100, n++;
		xy[2 * n] = 40 * t + 40, xy[2 * n + 1] = 100, n++;
		xy[2 * n] = 40 * t + 40, xy[2 * n + 1] = 20, n++;
	}
	xy[2 * n] = 340, xy[2 * n + 1] = 20, n++;
	xy[2 * n] = 340, xy[2 * n + 1] = 140, n++;
	xy[2 * n] = 0, xy[2 * n + 1] = 140, n++;
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, xy, n, NULL, NULL);
	// A diamond sharing vertex coordinates with the comb's lines.
	int32_t diamond[8] = { 200, 160, 240, 200, 200, 240, 160, 200 };
	wwScene_BeginSector(&b, 0, 128, 160);
	wwScene_AddLoop(&b, diamond, 4, NULL, NULL);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

static uint32_t ww_Hash(uint32_t a, uint32_t b, uint32_t c)
{
	uint32_t h = a * 0x9e3779b1u ^ b * 0x85ebca77u ^ c * 0xc2b2ae3du;
	h ^= h >> 16;
	h *= 0x7feb352du;
	h ^= h >> 15;
	h *= 0x846ca68bu;
	h ^= h >> 16;
	return h;
}

#define WW_SYN_SPACING 190
#define WW_SYN_JITTER 30
#define WW_SYN_BUMP 16

static void ww_SynCorner(int32_t i, int32_t j, int32_t* x, int32_t* y)
{
	*x = i * WW_SYN_SPACING + (int32_t)(ww_Hash((uint32_t)i, (uint32_t)j, 1) % (2 * WW_SYN_JITTER + 1)) - WW_SYN_JITTER;
	*y = j * WW_SYN_SPACING + (int32_t)(ww_Hash((uint32_t)i, (uint32_t)j, 2) % (2 * WW_SYN_JITTER + 1)) - WW_SYN_JITTER;
}

// Points of a lattice side from corner (i0, j0) to (i1, j1) excluding the end corner;
// `kind` separates horizontal (0) from vertical (1) sides. Returns the count.
static uint32_t ww_SynSide(int32_t i0, int32_t j0, int32_t i1, int32_t j1, int kind, int32_t* out)
{
	int32_t ax, ay, bx, by;
	ww_SynCorner(i0, j0, &ax, &ay);
	ww_SynCorner(i1, j1, &bx, &by);
	uint32_t h = ww_Hash((uint32_t)i0, (uint32_t)j0, 10 + (uint32_t)kind);
	uint32_t m = h % 3 == 0 ? 2 : 1;
	out[0] = ax, out[1] = ay;
	for (uint32_t k = 1; k <= m; ++k)
	{
		int32_t bump = (int32_t)(ww_Hash(h, k, 3) % (2 * WW_SYN_BUMP + 1)) - WW_SYN_BUMP;
		// Perpendicular of the lattice direction: sides are nearly axis-aligned.
		int32_t px = ax + (int32_t)((int64_t)(bx - ax) * (int32_t)k / (int32_t)(m + 1));
		int32_t py = ay + (int32_t)((int64_t)(by - ay) * (int32_t)k / (int32_t)(m + 1));
		if (kind == 0)
			py += bump;
		else
			px += bump;
		out[2 * k] = px, out[2 * k + 1] = py;
	}
	return m + 1;
}

uint8_t* wwSceneSynthetic(int32_t cols, int32_t rows, size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	for (int32_t j = 0; j < rows; ++j)
	{
		for (int32_t i = 0; i < cols; ++i)
		{
			int32_t self = j * cols + i;
			int32_t xy[64], side[16], rev[16];
			int32_t nb[32];
			uint32_t fl[32];
			uint32_t n = 0;
			// Sides: bottom (forward), right (forward), top (reversed), left (reversed).
			int32_t neighbor[4] = { j > 0 ? self - cols : -1, i + 1 < cols ? self + 1 : -1, j + 1 < rows ? self + cols : -1,
				i > 0 ? self - 1 : -1 };
			uint32_t blocking[4] = { ww_Hash((uint32_t)i, (uint32_t)j, 20) % 9 == 0,
				ww_Hash((uint32_t)i + 1, (uint32_t)j, 21) % 9 == 0, ww_Hash((uint32_t)i, (uint32_t)j + 1, 20) % 9 == 0,
				ww_Hash((uint32_t)i, (uint32_t)j, 21) % 9 == 0 };
			for (int s = 0; s < 4; ++s)
			{
				uint32_t m;
				if (s == 0)
					m = ww_SynSide(i, j, i + 1, j, 0, side);
				else if (s == 1)
					m = ww_SynSide(i + 1, j, i + 1, j + 1, 1, side);
				else if (s == 2)
					m = ww_SynSide(i, j + 1, i + 1, j + 1, 0, rev);
				else
					m = ww_SynSide(i, j, i, j + 1, 1, rev);
				if (s >= 2)
				{
					// Reverse the side: start at its far corner, then its interior points backwards.
					int32_t ex, ey;
					if (s == 2)
						ww_SynCorner(i + 1, j + 1, &ex, &ey);
					else
						ww_SynCorner(i, j + 1, &ex, &ey);
					side[0] = ex, side[1] = ey;
					for (uint32_t k = 1; k < m; ++k)
						side[2 * k] = rev[2 * (m - k)], side[2 * k + 1] = rev[2 * (m - k) + 1];
				}
				for (uint32_t k = 0; k < m; ++k)
				{
					xy[2 * n] = side[2 * k], xy[2 * n + 1] = side[2 * k + 1];
					nb[n] = neighbor[s];
					fl[n] = neighbor[s] >= 0 && blocking[s] ? 1u : 0u;
					n++;
				}
			}
			wwScene_BeginSector(&b, (int32_t)(ww_Hash((uint32_t)i, (uint32_t)j, 30) % 64), 256, 160);
			wwScene_AddLoop(&b, xy, n, nb, fl);
			if (ww_Hash((uint32_t)i, (uint32_t)j, 40) % 5 == 0)
			{
				int32_t x0, y0, x1, y1;
				ww_SynCorner(i, j, &x0, &y0);
				ww_SynCorner(i + 1, j + 1, &x1, &y1);
				int32_t cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
				wwScene_AddRect(&b, cx - 18, cy - 18, cx + 18, cy + 18, 1);
			}
		}
	}
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

uint32_t wwRandom_Next(wwRandom* r)
{
	// PCG-style LCG with an xorshift output: deterministic on every platform.
	r->state = r->state * 6364136223846793005ull + 1442695040888963407ull;
	uint64_t x = r->state;
	return (uint32_t)((x ^ (x >> 22)) >> (22 + (x >> 61)));
}

double wwRandom_Range(wwRandom* r, double lo, double hi)
{
	double u = (double)wwRandom_Next(r) / 4294967296.0;
	return lo + (hi - lo) * u;
}

static uint32_t ww_Get32(const uint8_t* p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

wwSceneSegment* wwScene_ReadSegments(const uint8_t* blob, uint32_t* count)
{
	uint32_t v = ww_Get32(blob + 12), s = ww_Get32(blob + 16), l = ww_Get32(blob + 20), e = ww_Get32(blob + 24);
	const uint8_t* verts = blob + 32;
	const uint8_t* sectors = verts + 8 * v;
	const uint8_t* loops = sectors + 24 * s;
	const uint8_t* edges = loops + 8 * l;
	wwSceneSegment* out = calloc(e ? e : 1, sizeof(wwSceneSegment));
	for (uint32_t si = 0; si < s; ++si)
	{
		uint32_t firstLoop = ww_Get32(sectors + 24 * si + 12), loopCount = ww_Get32(sectors + 24 * si + 16);
		for (uint32_t li = firstLoop; li < firstLoop + loopCount; ++li)
		{
			uint32_t first = ww_Get32(loops + 8 * li), n = ww_Get32(loops + 8 * li + 4);
			for (uint32_t k = 0; k < n; ++k)
			{
				uint32_t a = ww_Get32(edges + 12 * (first + k)), b = ww_Get32(edges + 12 * (first + (k + 1) % n));
				wwSceneSegment* g = out + first + k;
				g->ax = (int32_t)ww_Get32(verts + 8 * a), g->ay = (int32_t)ww_Get32(verts + 8 * a + 4);
				g->bx = (int32_t)ww_Get32(verts + 8 * b), g->by = (int32_t)ww_Get32(verts + 8 * b + 4);
				g->sector = (int32_t)si;
				g->neighbor = (int32_t)ww_Get32(edges + 12 * (first + k) + 4);
				g->flags = ww_Get32(edges + 12 * (first + k) + 8);
			}
		}
	}
	*count = e;
	return out;
}
