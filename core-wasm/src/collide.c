// Bounding spheres, axis-aligned boxes and the separating-edge test with caching.
#include "ww/collide.h"

#include <string.h>

wwSatCache wwDefaultSatCache(void)
{
	wwSatCache cache;
	memset(&cache, 0, sizeof(cache));
	for (int i = 0; i < WW_SAT_CACHE_SIZE; ++i)
		cache.entries[i].owner = -1;
	return cache;
}

bool wwSphere_Overlaps(wwSphere a, wwSphere b)
{
	// Compare squared distances: no square root on the fast path.
	double dx = a.center.x - b.center.x, dy = a.center.y - b.center.y, dz = a.center.z - b.center.z;
	double r = a.radius + b.radius;
	return dx * dx + dy * dy + dz * dz <= r * r;
}

bool wwSphere_ContainsPoint(wwSphere s, wwVec3 p)
{
	double dx = p.x - s.center.x, dy = p.y - s.center.y, dz = p.z - s.center.z;
	return dx * dx + dy * dy + dz * dz <= s.radius * s.radius;
}

bool wwAABB2_ContainsPoint(wwAABB2 box, wwVec2 p)
{
	return p.x >= box.lower.x && p.x <= box.upper.x && p.y >= box.lower.y && p.y <= box.upper.y;
}

bool wwAABB3_ContainsPoint(wwAABB3 box, wwVec3 p)
{
	return p.x >= box.lower.x && p.x <= box.upper.x && p.y >= box.lower.y && p.y <= box.upper.y && p.z >= box.lower.z &&
		   p.z <= box.upper.z;
}

bool wwAABB2_Overlaps(wwAABB2 a, wwAABB2 b)
{
	return a.lower.x <= b.upper.x && b.lower.x <= a.upper.x && a.lower.y <= b.upper.y && b.lower.y <= a.upper.y;
}

bool wwAABB3_Overlaps(wwAABB3 a, wwAABB3 b)
{
	return a.lower.x <= b.upper.x && b.lower.x <= a.upper.x && a.lower.y <= b.upper.y && b.lower.y <= a.upper.y &&
		   a.lower.z <= b.upper.z && b.lower.z <= a.upper.z;
}

// Edge `edge` of `poly` separates when every point of `other` is strictly outside it
// (to the right of a counter-clockwise edge).
static bool ww_EdgeSeparates(const wwPolygon* poly, int32_t edge, const wwPolygon* other)
{
	wwVec2 a = poly->points[edge];
	wwVec2 b = poly->points[edge + 1 == poly->count ? 0 : edge + 1];
	for (int32_t i = 0; i < other->count; ++i)
	{
		if (wwOrient2(a, b, other->points[i]) >= 0.0)
			return false;
	}
	return true;
}

static uint32_t ww_PairSlot(uint32_t keyA, uint32_t keyB)
{
	uint32_t h = keyA * 0x9e3779b1u ^ (keyB + 0x7f4a7c15u) * 0x85ebca6bu;
	return (h ^ (h >> 15)) % WW_SAT_CACHE_SIZE;
}

bool wwPolygonsOverlap(const wwPolygon* a, uint32_t keyA, const wwPolygon* b, uint32_t keyB, wwSatCache* cache)
{
	// Order the pair so (a, b) and (b, a) share one cache entry.
	if (keyB < keyA)
	{
		const wwPolygon* t = a;
		a = b;
		b = t;
		uint32_t k = keyA;
		keyA = keyB;
		keyB = k;
	}
	const wwPolygon* polys[2] = { a, b };
	uint64_t tests = 0;
	wwSatCacheEntry* entry = NULL;
	if (cache != NULL)
	{
		entry = cache->entries + ww_PairSlot(keyA, keyB);
		bool match = entry->owner >= 0 && entry->keyA == keyA && entry->keyB == keyB;
		if (match && entry->edge < polys[entry->owner]->count)
		{
			tests += 1;
			if (ww_EdgeSeparates(polys[entry->owner], entry->edge, polys[1 - entry->owner]))
			{
				cache->edgeTests += tests;
				cache->hits += 1;
				return false;
			}
		}
	}
	for (int32_t owner = 0; owner < 2; ++owner)
	{
		for (int32_t edge = 0; edge < polys[owner]->count; ++edge)
		{
			tests += 1;
			if (ww_EdgeSeparates(polys[owner], edge, polys[1 - owner]))
			{
				if (entry != NULL)
				{
					entry->keyA = keyA;
					entry->keyB = keyB;
					entry->owner = owner;
					entry->edge = edge;
					cache->edgeTests += tests;
				}
				return false;
			}
		}
	}
	if (cache != NULL)
		cache->edgeTests += tests;
	return true;
}
